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
        if let Some(y) = super::unbatched(self, 5, |x| x.conv3d(weight, bias, stride, padding, dilation, groups))? {
            return Ok(y);
        }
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
        // Depth moves next to the batch once, (N, Cin, Dp, H, W) -> (N, Dp, Cin, H, W), so that each
        // tap's input is one slice along it (a contiguous block when N = 1 and stride 1).
        let xp = xp.permute(&[0, 2, 1, 3, 4])?;
        let mut acc: Option<Tensor> = None;
        for kz in 0..w[2] {
            let start = kz * dilation[0];
            let end = start + (od - 1) * stride[0] + 1;
            // (N, OD, Cin, H, W) -> (N OD, Cin, H, W)
            let xs = xp.slice(1, start as i64, end as i64, stride[0])?.reshape(&[n * od, cin, h, wd])?;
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

impl Tensor {
    /// torch.nn.functional.conv_transpose3d(input, weight, bias, stride, padding, output_padding,
    /// groups, dilation) with weight (Cin, Cout / groups, KD, KH, KW), composed from
    /// conv_transpose2d: depth tap kz of input depth i lands at output depth i s - p + kz d, so
    /// each tap's 2-D result is spread by zero insertion (s - 1 zeros), shifted and cropped, and
    /// the taps are summed.
    #[allow(clippy::too_many_arguments)]
    pub fn conv_transpose3d(
        &self,
        weight: &Tensor,
        bias: Option<&Tensor>,
        stride: [usize; 3],
        padding: [usize; 3],
        output_padding: [usize; 3],
        groups: usize,
        dilation: [usize; 3],
    ) -> Result<Tensor> {
        let op = "conv_transpose3d";
        if let Some(y) = super::unbatched(self, 5, |x| x.conv_transpose3d(weight, bias, stride, padding, output_padding, groups, dilation))?
        {
            return Ok(y);
        }
        let (x, w) = (self.shape().to_vec(), weight.shape().to_vec());
        if x.len() != 5 || w.len() != 5 {
            return shape_err(op, format!("input must be (N, C, D, H, W) and weight (Cin, Cout/groups, KD, KH, KW); got {x:?} and {w:?}"));
        }
        if stride.contains(&0) || dilation.contains(&0) {
            return arg_err(op, "stride and dilation must be positive");
        }
        if groups == 0 || w[0] != x[1] || x[1] % groups != 0 {
            return shape_err(op, format!("weight {w:?} with groups={groups} does not fit {} input channels", x[1]));
        }
        if output_padding[0] >= stride[0] && output_padding[0] >= dilation[0] {
            return arg_err(op, format!("output_padding {output_padding:?} must be smaller than stride or dilation"));
        }
        let (n, id, h, wd) = (x[0], x[2], x[3], x[4]);
        let od =
            (id as i64 - 1) * stride[0] as i64 - 2 * padding[0] as i64 + (dilation[0] * (w[2] - 1)) as i64 + output_padding[0] as i64 + 1;
        if od <= 0 {
            return shape_err(op, format!("output depth {od} is not positive"));
        }
        let od = od as usize;
        // (N, Cin, D, H, W) -> (N D, Cin, H, W)
        let x2 = self.permute(&[0, 2, 1, 3, 4])?.reshape(&[n * id, x[1], h, wd])?;
        let mut acc: Option<Tensor> = None;
        for kz in 0..w[2] {
            let wk = weight.slice(2, kz as i64, kz as i64 + 1, 1)?.reshape(&[w[0], w[1], w[3], w[4]])?;
            let y = x2.conv_transpose2d(
                &wk,
                None,
                [stride[1], stride[2]],
                [padding[1], padding[2]],
                [output_padding[1], output_padding[2]],
                groups,
                [dilation[1], dilation[2]],
            )?;
            let (co, oh, ow) = (y.shape()[1], y.shape()[2], y.shape()[3]);
            // (N, D, Cout, OH, OW) with depth spread to stride s: insert s - 1 zero slices after each.
            let y = y.reshape(&[n, id, 1, co, oh, ow])?;
            let spread = if stride[0] > 1 {
                let z = Tensor::zeros(self.device(), &[n, id, stride[0] - 1, co, oh, ow])?;
                Tensor::cat(&[y, z], 2)?.reshape(&[n, id * stride[0], co, oh, ow])?
            } else {
                y.reshape(&[n, id, co, oh, ow])?
            };
            // Place input depth 0 at kz d - p and crop to [0, od): a constant pad with negative sides crops.
            let lo = (kz * dilation[0]) as i64 - padding[0] as i64;
            let hi = od as i64 - lo - (id * stride[0]) as i64;
            let placed = spread.pad(&[0, 0, 0, 0, 0, 0, lo, hi], super::PadMode::Constant, 0.0)?;
            acc = Some(match acc {
                Some(a) => a.add(&placed)?,
                None => placed,
            });
        }
        let y = acc.expect("kernel depth >= 1").permute(&[0, 2, 1, 3, 4])?;
        match bias {
            Some(b) => {
                if b.shape() != [y.shape()[1]] {
                    return shape_err(op, format!("bias {:?} for {} output channels", b.shape(), y.shape()[1]));
                }
                y.add(&b.reshape(&[y.shape()[1], 1, 1, 1])?)
            }
            None => Ok(y),
        }
    }
}

impl Tensor {
    /// torch.nn.functional.avg_pool3d(input, kernel_size, stride=kernel_size, padding) with the
    /// defaults ceil_mode=False, count_include_pad=True: then every window's divisor is kd kh kw,
    /// so the op is a depthwise conv3d with a constant kernel (whose backward gives the gradient).
    pub fn avg_pool3d(&self, kernel_size: [usize; 3], stride: Option<[usize; 3]>, padding: [usize; 3]) -> Result<Tensor> {
        let op = "avg_pool3d";
        if let Some(y) = super::unbatched(self, 5, |x| x.avg_pool3d(kernel_size, stride, padding))? {
            return Ok(y);
        }
        let x = self.shape().to_vec();
        if x.len() != 5 {
            return shape_err(op, format!("input must be (N, C, D, H, W), got {x:?}"));
        }
        if kernel_size.contains(&0) {
            return arg_err(op, "kernel_size must be positive");
        }
        if (0..3).any(|i| padding[i] * 2 > kernel_size[i]) {
            return arg_err(op, format!("padding {padding:?} should be at most half of kernel_size {kernel_size:?}"));
        }
        let c = x[1];
        let kn: usize = kernel_size.iter().product();
        let w = Tensor::full(self.device(), &[c, 1, kernel_size[0], kernel_size[1], kernel_size[2]], 1.0 / kn as f32)?;
        self.conv3d(&w, None, stride.unwrap_or(kernel_size), padding, [1, 1, 1], c)
    }
}
