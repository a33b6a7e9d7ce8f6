//! grid_sample (shaders/grid_sample.wgsl), 2-D, with PyTorch's semantics for bilinear / nearest,
//! zeros / border padding and both align_corners. Gradients to the input and to the grid.
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::entries;
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::Tensor;
use std::rc::Rc;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    c: u32,
    h: u32,
    w: u32,
    ho: u32,
    wo: u32,
    pad: [u32; 2],
}

#[derive(Clone)]
struct GridSample {
    x: [usize; 4],
    ho: usize,
    wo: usize,
    nearest: bool,
    border: bool,
    align: bool,
}

impl GridSample {
    fn params(&self) -> Params {
        let x = self.x;
        Params { n: x[0] as u32, c: x[1] as u32, h: x[2] as u32, w: x[3] as u32, ho: self.ho as u32, wo: self.wo as u32, pad: [0; 2] }
    }
    fn consts(&self) -> [(&'static str, f64); 3] {
        [("MODE", self.nearest as u32 as f64), ("PAD", self.border as u32 as f64), ("ALIGN", self.align as u32 as f64)]
    }
}

impl Kernel for GridSample {
    fn name(&self) -> &'static str {
        "grid_sample"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let d = ctx.temp(16);
        let n = self.x[0] * self.x[1] * self.ho * self.wo;
        ctx.dispatch(
            "grid_sample",
            entries::grid_sample::FORWARD,
            &self.consts(),
            &[&ins[0], &ins[1], out, &d],
            &self.params(),
            grid(n as u64, 64),
        )
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, g: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let ins = vec![inputs[0].clone(), inputs[1].clone(), g.clone()];
        let gi = if inputs[0].requires_grad() {
            Some(Tensor::record(Rc::new(GridSampleBackward { f: self.clone(), to_grid: false }), ins.clone(), self.x.to_vec())?)
        } else {
            None
        };
        let gg = if inputs[1].requires_grad() {
            Some(Tensor::record(Rc::new(GridSampleBackward { f: self.clone(), to_grid: true }), ins, inputs[1].shape().to_vec())?)
        } else {
            None
        };
        Ok(vec![gi, gg])
    }
}

struct GridSampleBackward {
    f: GridSample,
    to_grid: bool,
}

impl Kernel for GridSampleBackward {
    fn name(&self) -> &'static str {
        "grid_sample_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let f = &self.f;
        let (entry, n) = if self.to_grid {
            (entries::grid_sample::BACKWARD_GRID, f.x[0] * f.ho * f.wo)
        } else {
            (entries::grid_sample::BACKWARD_INPUT, f.x[0] * f.x[1])
        };
        ctx.dispatch("grid_sample_backward", entry, &f.consts(), &[&ins[0], &ins[1], &ins[2], out], &f.params(), grid(n as u64, 64))
    }
}

impl Tensor {
    /// torch.nn.functional.grid_sample(input, grid, mode, padding_mode, align_corners) for 4-D
    /// input; mode "bilinear" or "nearest", padding_mode "zeros" or "border".
    pub fn grid_sample(&self, grid: &Tensor, mode: &str, padding_mode: &str, align_corners: bool) -> Result<Tensor> {
        let op = "grid_sample";
        let (x, g) = (self.shape(), grid.shape());
        if x.len() != 4 || g.len() != 4 || g[3] != 2 || g[0] != x[0] {
            return shape_err(op, format!("input must be (N, C, H, W) and grid (N, Ho, Wo, 2); got {x:?} and {g:?}"));
        }
        let nearest = match mode {
            "bilinear" => false,
            "nearest" => true,
            other => return arg_err(op, format!("mode must be bilinear or nearest, got '{other}'")),
        };
        let border = match padding_mode {
            "zeros" => false,
            "border" => true,
            other => return arg_err(op, format!("padding_mode must be zeros or border, got '{other}'")),
        };
        let k = GridSample { x: [x[0], x[1], x[2], x[3]], ho: g[1], wo: g[2], nearest, border, align: align_corners };
        Tensor::record(Rc::new(k), vec![self.clone(), grid.clone()], vec![x[0], x[1], g[1], g[2]])
    }
}
