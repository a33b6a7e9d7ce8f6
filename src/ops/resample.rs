//! interpolate (shaders/resample.wgsl) with torch.nn.functional.interpolate's semantics for
//! nearest, linear, bilinear, bicubic and trilinear: separable 1-D passes over the spatial dims.
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::entries;
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::{numel, Tensor};
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    outer: u32,
    lin: u32,
    lout: u32,
    inner: u32,
    scale: f32,
    pad: [u32; 3],
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Mode {
    Nearest = 0,
    Linear = 1,
    Cubic = 2,
}

#[derive(Clone)]
struct Resample1d {
    shape: Vec<usize>,
    dim: usize,
    lout: usize,
    mode: Mode,
    align: bool,
    scale: f32,
}

impl Resample1d {
    fn params(&self) -> Params {
        let s = &self.shape;
        Params {
            outer: numel(&s[..self.dim]) as u32,
            lin: s[self.dim] as u32,
            lout: self.lout as u32,
            inner: numel(&s[self.dim + 1..]) as u32,
            scale: self.scale,
            pad: [0; 3],
        }
    }
    fn consts(&self) -> [(&'static str, f64); 2] {
        [("MODE", self.mode as u32 as f64), ("ALIGN", self.align as u32 as f64)]
    }
}

impl Kernel for Resample1d {
    fn name(&self) -> &'static str {
        "interpolate"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = self.params();
        let n = p.outer as u64 * p.lout as u64 * p.inner as u64;
        ctx.dispatch("interpolate", entries::resample::FORWARD, &self.consts(), &[&ins[0], out], &p, grid(n, 64))
    }
    fn backward(&self, _: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let k = Rc::new(Resample1dBackward(self.clone()));
        Ok(vec![Some(Tensor::record(k, vec![grad.clone()], self.shape.clone())?)])
    }
}

struct Resample1dBackward(Resample1d);

impl Kernel for Resample1dBackward {
    fn name(&self) -> &'static str {
        "interpolate_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let p = self.0.params();
        let n = p.outer as u64 * p.lin as u64 * p.inner as u64;
        ctx.dispatch("interpolate_backward", entries::resample::BACKWARD, &self.0.consts(), &[&ins[0], out], &p, grid(n, 64))
    }
}

impl Tensor {
    /// torch.nn.functional.interpolate(input, size, scale_factor, mode, align_corners) for modes
    /// nearest, linear, bilinear, bicubic, trilinear (recompute_scale_factor=None, antialias=False).
    pub fn interpolate(
        &self,
        size: Option<&[usize]>,
        scale_factor: Option<&[f64]>,
        mode: &str,
        align_corners: Option<bool>,
    ) -> Result<Tensor> {
        let op = "interpolate";
        let sp = self.rank().saturating_sub(2);
        let (m, want) = match mode {
            "nearest" => (Mode::Nearest, None),
            "linear" => (Mode::Linear, Some(1)),
            "bilinear" => (Mode::Linear, Some(2)),
            "trilinear" => (Mode::Linear, Some(3)),
            "bicubic" => (Mode::Cubic, Some(2)),
            other => return arg_err(op, format!("mode must be nearest, linear, bilinear, bicubic or trilinear, got '{other}'")),
        };
        if sp == 0 || want.is_some_and(|w| w != sp) {
            return shape_err(op, format!("mode {mode} does not fit input of shape {:?}", self.shape()));
        }
        if m == Mode::Nearest && align_corners.is_some() {
            return arg_err(op, "align_corners can only be set with the linear and cubic modes");
        }
        let align = align_corners.unwrap_or(false);
        let expand = |v: &[f64]| -> Result<Vec<f64>> {
            match v.len() {
                1 => Ok(vec![v[0]; sp]),
                n if n == sp => Ok(v.to_vec()),
                _ => arg_err(op, format!("expected 1 or {sp} values, got {}", v.len())),
            }
        };
        let ins = &self.shape()[2..];
        let (outs, factors): (Vec<usize>, Option<Vec<f64>>) = match (size, scale_factor) {
            (Some(s), None) => (expand(&s.iter().map(|&x| x as f64).collect::<Vec<_>>())?.iter().map(|&x| x as usize).collect(), None),
            (None, Some(f)) => {
                let f = expand(f)?;
                if f.iter().any(|&x| !(x.is_finite() && x > 0.0)) {
                    return arg_err(op, format!("scale_factor {f:?} must be positive"));
                }
                (ins.iter().zip(&f).map(|(&i, &s)| (i as f64 * s).floor() as usize).collect(), Some(f))
            }
            _ => return arg_err(op, "exactly one of size and scale_factor must be given"),
        };
        if outs.contains(&0) || ins.contains(&0) {
            return shape_err(op, format!("input {:?} to size {outs:?} has an empty spatial dim", self.shape()));
        }
        let mut t = self.clone();
        for d in 0..sp {
            let (lin, lout) = (ins[d], outs[d]);
            let scale = if align && m != Mode::Nearest {
                if lout > 1 {
                    (lin - 1) as f32 / (lout - 1) as f32
                } else {
                    0.0
                }
            } else {
                match &factors {
                    Some(f) => (1.0 / f[d]) as f32,
                    None => lin as f32 / lout as f32,
                }
            };
            if lin == lout && factors.is_none() && !align {
                continue; // identity along this dim (PyTorch copies)
            }
            let k = Resample1d { shape: t.shape().to_vec(), dim: 2 + d, lout, mode: m, align, scale };
            let mut os = t.shape().to_vec();
            os[2 + d] = lout;
            t = Tensor::record(Rc::new(k), vec![t], os)?;
        }
        if Rc::ptr_eq(&t.0, &self.0) {
            return self.reshape(self.shape());
        }
        Ok(t)
    }
}
