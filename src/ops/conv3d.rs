//! conv3d (torch.nn.functional.conv3d: stride, padding, dilation, groups, bias) composed from the
//! conv2d kernels: the depth taps are strided slices of the depth-padded input, each a conv2d
//! over (N OD, Cin, H, W) with that tap's (KH, KW) weight slice, summed. Its gradients come from
//! the conv2d, slice, pad and permute backward kernels. A dedicated 3-D implicit-GEMM kernel
//! (the (17, 1, 1) and 7 x 7 x 7 aggregation layers) is future work.
use super::conv::Padding;
use crate::error::{arg_err, shape_err, Result};
use crate::tensor::Tensor;

impl Tensor {
    /// torch.nn.functional.conv3d(input, weight, bias, stride, padding, dilation, groups) with
    /// input (N, Cin, D, H, W) and weight (Cout, Cin / groups, KD, KH, KW).
    pub fn conv3d(
        &self,
        weight: &Tensor,
        bias: Option<&Tensor>,
        stride: [usize; 3],
        padding: [usize; 3],
        dilation: [usize; 3],
        groups: usize,
    ) -> Result<Tensor> {
        let op = "conv3d";
        let (x, w) = (self.shape().to_vec(), weight.shape().to_vec());
        if x.len() != 5 || w.len() != 5 {
            return shape_err(op, format!("input must be (N, C, D, H, W) and weight (Cout, Cin/groups, KD, KH, KW); got {x:?} and {w:?}"));
        }
        if stride.contains(&0) || dilation.contains(&0) {
            return arg_err(op, "stride and dilation must be positive");
        }
        if groups == 0 || x[1] != w[1] * groups || w[0] % groups != 0 {
            return shape_err(op, format!("weight {w:?} with groups={groups} does not fit {} input channels", x[1]));
        }
        let span = (x[2] + 2 * padding[0]) as i64 - (dilation[0] * (w[2] - 1) + 1) as i64;
        if span < 0 {
            return shape_err(
                op,
                format!("kernel depth {} (dilation {}) is larger than the padded input depth {}", w[2], dilation[0], x[2] + 2 * padding[0]),
            );
        }
        let od = span as usize / stride[0] + 1;
        let (n, cin, h, wd) = (x[0], x[1], x[3], x[4]);
        let xp = if padding[0] > 0 {
            self.pad(&[0, 0, 0, 0, padding[0] as i64, padding[0] as i64], super::PadMode::Constant, 0.0)?
        } else {
            self.clone()
        };
        let mut acc: Option<Tensor> = None;
        for kz in 0..w[2] {
            let start = kz * dilation[0];
            let end = start + (od - 1) * stride[0] + 1;
            // (N, Cin, OD, H, W) -> (N OD, Cin, H, W)
            let xs = xp.slice(2, start as i64, end as i64, stride[0])?.permute(&[0, 2, 1, 3, 4])?.reshape(&[n * od, cin, h, wd])?;
            let wk = weight.slice(2, kz as i64, kz as i64 + 1, 1)?.reshape(&[w[0], w[1], w[3], w[4]])?;
            let b = if kz == 0 { bias } else { None };
            let y =
                xs.conv2d(&wk, b, [stride[1], stride[2]], Padding::Explicit([padding[1], padding[2]]), [dilation[1], dilation[2]], groups)?;
            acc = Some(match acc {
                Some(a) => a.add(&y)?,
                None => y,
            });
        }
        let y = acc.expect("kernel depth >= 1");
        let (oh, ow) = (y.shape()[2], y.shape()[3]);
        y.reshape(&[n, od, w[0], oh, ow])?.permute(&[0, 2, 1, 3, 4])
    }
}
