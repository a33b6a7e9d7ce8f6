//! scaled_dot_product_attention (shaders/attention.wgsl) with PyTorch's semantics: optional
//! additive float mask broadcast to (B, H, L, S), is_causal, scale (default 1 / sqrt(D)).
//! Streaming softmax forward and backward: memory is O(L + S) per head, never O(L S).
use super::binary::broadcast_strides;
use crate::error::{arg_err, shape_err, Result};
use crate::gpu::entries::{self, attention::named};
use crate::gpu::Entry;
use crate::graph::{grid, BufView, EncodeCtx, Kernel};
use crate::tensor::{DType, Tensor};
use std::rc::Rc;

/// The shader keeps one row of D (and Dv) accumulators per invocation.
pub const MAX_HEAD_DIM: usize = 256;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    b: u32,
    h: u32,
    l: u32,
    s: u32,
    d: u32,
    dv: u32,
    scale: f32,
    pad: u32,
    ms: [u32; 4],
}

#[derive(Clone)]
struct Geo {
    b: usize,
    h: usize,
    l: usize,
    s: usize,
    d: usize,
    dv: usize,
    scale: f32,
    causal: bool,
    mask: Option<Vec<usize>>,
}

impl Geo {
    fn params(&self) -> Params {
        let ms = match &self.mask {
            Some(m) => {
                let st = broadcast_strides(m, &[self.b, self.h, self.l, self.s]);
                [st[0] as u32, st[1] as u32, st[2] as u32, st[3] as u32]
            }
            None => [0; 4],
        };
        Params {
            b: self.b as u32,
            h: self.h as u32,
            l: self.l as u32,
            s: self.s as u32,
            d: self.d as u32,
            dv: self.dv as u32,
            scale: self.scale,
            pad: 0,
            ms,
        }
    }
    fn consts(&self) -> [(&'static str, f64); 2] {
        [("CAUSAL", self.causal as u32 as f64), ("HAS_MASK", self.mask.is_some() as u32 as f64)]
    }
}

/// Binds (q, k, v, mask, b5, b6, b7), filling absent ones with a dummy.
fn bufs<'a>(ins: &'a [BufView], has_mask: bool, rest: [Option<&'a BufView>; 3], d: &'a BufView) -> [&'a BufView; 7] {
    [&ins[0], &ins[1], &ins[2], if has_mask { &ins[3] } else { d }, rest[0].unwrap_or(d), rest[1].unwrap_or(d), rest[2].unwrap_or(d)]
}

struct Sdpa {
    g: Geo,
    /// q, k and v are f16 storage (forward_sg_f16_<D4>); accumulation stays f32.
    f16: bool,
}

/// Entry points of the kernels unrolled for one head dim D = Dv = 4 * d4: `lanes` (forward, row
/// statistics, query gradient, key/value gradient; shaders/gen/attention_lanes.py) and `sg`, the
/// subgroup versions (forward in f32 and f16 storage, row statistics, query gradient, key/value
/// gradient; shaders/gen/attention_sg.py).
struct Unrolled {
    d4: usize,
    lanes: [Entry; 4],
    sg: [Entry; 5],
}

macro_rules! unrolled {
    ($($d:literal),*) => {
        [$(Unrolled {
            d4: $d,
            lanes: [
                named(concat!("forward_lanes_", $d)),
                named(concat!("row_stats_lanes_", $d)),
                named(concat!("backward_q_lanes_", $d)),
                named(concat!("backward_kv_lanes_", $d)),
            ],
            sg: [
                named(concat!("forward_sg_", $d)),
                named(concat!("forward_sg_f16_", $d)),
                named(concat!("row_stats_sg_", $d)),
                named(concat!("backward_q_sg_", $d)),
                named(concat!("backward_kv_sg_", $d)),
            ],
        }),*]
    };
}

const UNROLLED: [Unrolled; 5] = unrolled!(2, 4, 8, 10, 16);

/// Rows per workgroup of the subgroup kernels (8 lanes x RB, RB_BWD in shaders/gen/attention_sg.py):
/// forward and row statistics, then the two gradient kernels.
const SG_ROWS: usize = 32;
const SG_ROWS_BWD: usize = 16;

/// Whether the lanes kernels apply at all: no mask, head dims multiples of 4 up to 64, grids in range.
fn lanes_ok(g: &Geo) -> bool {
    g.mask.is_none()
        && g.d.is_multiple_of(4)
        && g.dv.is_multiple_of(4)
        && g.d <= 64
        && g.dv <= 64
        && g.l.div_ceil(8) <= 65535
        && g.s.div_ceil(8) <= 65535
}

/// Whether the flash-style `forward_tiled` applies: head dims multiples of 4 up to 64 (masks too).
fn tiled_ok(g: &Geo) -> bool {
    g.d.is_multiple_of(4) && g.dv.is_multiple_of(4) && g.d <= 64 && g.dv <= 64 && g.l.div_ceil(64) <= 65535
}

/// The unrolled entries when D == Dv is one of the generated head dims.
fn lanes_unrolled(g: &Geo) -> Option<&'static Unrolled> {
    if !lanes_ok(g) || g.d != g.dv {
        return None;
    }
    UNROLLED.iter().find(|u| u.d4 == g.d / 4)
}

/// The unrolled head dim to pad D = Dv up to when D itself is not one (at most 1.5 x the work).
fn padded_head_dim(g: &Geo) -> Option<usize> {
    if !lanes_ok(g) || g.d != g.dv || lanes_unrolled(g).is_some() {
        return None;
    }
    UNROLLED.iter().map(|u| 4 * u.d4).find(|&dp| dp > g.d && 2 * dp <= 3 * g.d)
}

impl Geo {
    /// Lanes grid: 8 rows of one head per workgroup, heads folded over y and z.
    fn lanes_grid(&self, rows: usize, per_group: usize) -> [u32; 3] {
        let bh = self.b * self.h;
        [rows.div_ceil(per_group) as u32, bh.min(65535) as u32, bh.div_ceil(65535) as u32]
    }
    fn lanes_consts(&self) -> [(&'static str, f64); 4] {
        let c = self.consts();
        [c[0], c[1], ("D4", (self.d / 4) as f64), ("DV4", (self.dv / 4) as f64)]
    }
}

impl Kernel for Sdpa {
    fn name(&self) -> &'static str {
        "scaled_dot_product_attention"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let g = &self.g;
        let d = ctx.temp(16);
        let b = bufs(ins, g.mask.is_some(), [Some(out), None, None], &d);
        if ctx.tiled_kernels() && !ctx.simd_subgroups() && !self.f16 && tiled_ok(g) {
            // Flash-style through workgroup memory (GPUs): 64 query rows per workgroup.
            let (q4, k4, vv4, o4) = (ins[0].padded16(), ins[1].padded16(), ins[2].padded16(), out.padded16());
            let all = [b[0], b[1], b[2], b[3], b[4], b[5], b[6], &q4, &k4, &vv4, &o4];
            return ctx.dispatch(self.name(), entries::attention::FORWARD_TILED, &g.consts(), &all, &g.params(), g.lanes_grid(g.l, 64));
        }
        if lanes_ok(g) {
            let (q4, k4, vv4, o4) = (ins[0].padded16(), ins[1].padded16(), ins[2].padded16(), out.padded16());
            // f16 storage was chosen at record time for the subgroup kernel: it must run there.
            if let Some(u) = lanes_unrolled(g).filter(|_| self.f16 || ctx.simd_subgroups()) {
                let all = [b[0], b[1], b[2], b[3], b[4], b[5], b[6], &q4, &k4, &vv4, &o4, &q4, &k4, &vv4];
                let entry = if self.f16 { u.sg[1] } else { u.sg[0] };
                return ctx.dispatch(self.name(), entry, &g.lanes_consts(), &all, &g.params(), g.lanes_grid(g.l, SG_ROWS));
            }
            let all = [b[0], b[1], b[2], b[3], b[4], b[5], b[6], &q4, &k4, &vv4, &o4];
            let entry = lanes_unrolled(g).map_or(entries::attention::FORWARD_LANES, |u| u.lanes[0]);
            return ctx.dispatch(self.name(), entry, &g.lanes_consts(), &all, &g.params(), g.lanes_grid(g.l, 8));
        }
        ctx.dispatch(self.name(), entries::attention::FORWARD, &g.consts(), &b, &g.params(), grid((g.b * g.h * g.l) as u64, 64))
    }
    fn accepts_f16(&self) -> bool {
        self.f16
    }
    fn backward(&self, inputs: &[Tensor], output: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        let g = &self.g;
        let nk = g.b * g.h * g.s;
        // Gradients are f32; f16 operands are widened for the backward kernels (which inputs need
        // a gradient is asked of the originals: the widened copies are recorded without autodiff).
        let wide = super::cast::widen_all(inputs)?;
        // The per-row (log-sum-exp, dO . O) are computed once and shared by both gradient kernels.
        let mut ins = wide.clone();
        ins.push(output.clone());
        ins.push(grad.clone());
        let stats = Tensor::record(Rc::new(SdpaRowStats { g: g.clone() }), ins, vec![g.b * g.h * g.l, 2])?;
        let mut ins = wide;
        ins.push(grad.clone());
        ins.push(stats);
        let gq = if inputs[0].requires_grad() {
            Some(Tensor::record(Rc::new(SdpaBackward { g: g.clone(), kv: false }), ins.clone(), inputs[0].shape().to_vec())?)
        } else {
            None
        };
        let (mut gk, mut gv) = (None, None);
        if inputs[1].requires_grad() || inputs[2].requires_grad() {
            let both = Tensor::record(Rc::new(SdpaBackward { g: g.clone(), kv: true }), ins, vec![nk * (g.d + g.dv)])?;
            gk = Some(both.slice(0, 0, (nk * g.d) as i64, 1)?.reshape(inputs[1].shape())?);
            gv = Some(both.slice(0, (nk * g.d) as i64, (nk * (g.d + g.dv)) as i64, 1)?.reshape(inputs[2].shape())?);
        }
        let mut out = vec![gq, gk, gv];
        if g.mask.is_some() {
            // The mask's gradient is the scores' gradient, summed over its broadcast dims: dS = P *
            // (dO V^T - rowsum(dO * O)), materialized (the mask is (L, S)-sized anyway).
            let m = &inputs[3];
            out.push(if m.requires_grad() { Some(mask_grad(g, &super::cast::widen_all(inputs)?, output, grad)?) } else { None });
        }
        Ok(out)
    }
}

/// Inputs (q, k, v, [mask], output, grad output) -> per query row (log-sum-exp, sum_j dO_j O_j).
struct SdpaRowStats {
    g: Geo,
}

impl Kernel for SdpaRowStats {
    fn name(&self) -> &'static str {
        "sdpa_row_stats"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let g = &self.g;
        let m = g.mask.is_some() as usize;
        let (o, go) = (&ins[3 + m], &ins[4 + m]);
        let d = ctx.temp(16);
        if let Some(u) = lanes_unrolled(g) {
            // The unrolled entries read O in the `v4` slot and dO in the `o4` slot.
            let b = [
                &ins[0],
                &ins[1],
                &ins[2],
                &d,
                &d,
                out,
                &d,
                &ins[0].padded16(),
                &ins[1].padded16(),
                &o.padded16(),
                &go.padded16(),
                &d,
                &d,
                &d,
                &d,
            ];
            if ctx.simd_subgroups() {
                return ctx.dispatch(self.name(), u.sg[2], &g.lanes_consts(), &b, &g.params(), g.lanes_grid(g.l, SG_ROWS));
            }
            return ctx.dispatch(self.name(), u.lanes[1], &g.lanes_consts(), &b[..11], &g.params(), g.lanes_grid(g.l, 8));
        }
        // The generic entry reads O through binding 3 (the `v` slot).
        let b = [&ins[0], &ins[1], o, if m == 1 { &ins[3] } else { &d }, go, out, &d];
        ctx.dispatch(self.name(), entries::attention::ROW_STATS, &g.consts(), &b, &g.params(), grid((g.b * g.h * g.l) as u64, 64))
    }
}

/// Inputs (q, k, v, [mask], grad output, row stats). kv = false: grad of Q; true: grads of K and V.
struct SdpaBackward {
    g: Geo,
    kv: bool,
}

impl Kernel for SdpaBackward {
    fn name(&self) -> &'static str {
        "sdpa_backward"
    }
    fn encode(&self, ctx: &mut EncodeCtx, ins: &[BufView], out: &BufView) -> Result<()> {
        let g = &self.g;
        let m = g.mask.is_some() as usize;
        let (go, stats) = (&ins[3 + m], &ins[4 + m]);
        let d = ctx.temp(16);
        let rows = if self.kv { g.s } else { g.l };
        if let Some(u) = lanes_unrolled(g) {
            // Lanes own rows (query rows for dQ, key rows for dK and dV).
            let b = [
                &ins[0],
                &ins[1],
                &ins[2],
                &d,
                &d,
                stats,
                out,
                &ins[0].padded16(),
                &ins[1].padded16(),
                &ins[2].padded16(),
                &go.padded16(),
                &d,
                &d,
                &d,
                &out.padded16(),
            ];
            if ctx.simd_subgroups() {
                let entry = if self.kv { u.sg[4] } else { u.sg[3] };
                return ctx.dispatch(self.name(), entry, &g.lanes_consts(), &b, &g.params(), g.lanes_grid(rows, SG_ROWS_BWD));
            }
            let entry = if self.kv { u.lanes[3] } else { u.lanes[2] };
            return ctx.dispatch(self.name(), entry, &g.lanes_consts(), &b[..11], &g.params(), g.lanes_grid(rows, 8));
        }
        let b = bufs(ins, m == 1, [Some(go), Some(stats), Some(out)], &d);
        let entry = if self.kv { entries::attention::BACKWARD_KV } else { entries::attention::BACKWARD_Q };
        ctx.dispatch(self.name(), entry, &g.consts(), &b, &g.params(), grid((g.b * g.h * rows) as u64, 64))
    }
}

/// The gradient of an additive attention mask, shaped as the mask: dS = P (dP - rowsum(dO O))
/// with P = softmax(q k^T scale + mask) and dP = dO V^T, summed to the mask's shape.
fn mask_grad(g: &Geo, ins: &[Tensor], output: &Tensor, grad: &Tensor) -> Result<Tensor> {
    let (q, k, v, m) = (&ins[0], &ins[1], &ins[2], &ins[3]);
    let p = q.matmul(&k.transpose(2, 3)?)?.mul_scalar(g.scale)?.add(m)?.softmax(-1)?;
    let dp = grad.matmul(&v.transpose(2, 3)?)?;
    let rows = grad.mul(output)?.sum_dims(&[-1], true)?;
    p.mul(&dp.sub(&rows)?)?.sum_to_shape(m.shape())
}

impl Tensor {
    /// torch.nn.functional.scaled_dot_product_attention(query, key, value, attn_mask, dropout_p=0,
    /// is_causal, scale) for 4-D (B, H, L, D) operands; `attn_mask` is additive (float).
    pub fn scaled_dot_product_attention(
        &self,
        key: &Tensor,
        value: &Tensor,
        attn_mask: Option<&Tensor>,
        is_causal: bool,
        scale: Option<f32>,
    ) -> Result<Tensor> {
        let op = "scaled_dot_product_attention";
        let (q, k, v) = (self.shape(), key.shape(), value.shape());
        if q.len() != 4 || k.len() != 4 || v.len() != 4 {
            return shape_err(op, format!("query, key and value must be 4-D (B, H, L, D); got {q:?}, {k:?}, {v:?}"));
        }
        if k[..2] != q[..2] || v[..3] != k[..3] || k[3] != q[3] {
            return shape_err(op, format!("query {q:?}, key {k:?} and value {v:?} do not match"));
        }
        if is_causal && attn_mask.is_some() {
            return arg_err(op, "attn_mask and is_causal cannot both be set");
        }
        if q[3] > MAX_HEAD_DIM || v[3] > MAX_HEAD_DIM {
            // The kernels keep a query row in registers; wider heads (the SD VAE's single 512-wide
            // head) take the materialized form: softmax(q k^T scale + mask) v, (L, S) scores in memory.
            if is_causal {
                return shape_err(op, format!("is_causal with head dims {} / {} over {MAX_HEAD_DIM} is not supported", q[3], v[3]));
            }
            let sc = scale.unwrap_or(1.0 / (q[3] as f32).sqrt());
            let mut scores = self.to_dtype(DType::F32)?.matmul(&key.to_dtype(DType::F32)?.transpose(2, 3)?)?.mul_scalar(sc)?;
            if let Some(m) = attn_mask {
                scores = scores.add(&m.to_dtype(DType::F32)?)?;
            }
            return scores.softmax(-1)?.matmul(&value.to_dtype(DType::F32)?);
        }
        let full = [q[0], q[1], q[2], k[2]];
        if let Some(m) = attn_mask {
            let b = super::binary::broadcast_shape(op, m.shape(), &full)?;
            if b != full || m.rank() > 4 {
                return shape_err(op, format!("attn_mask {:?} does not broadcast to {full:?}", m.shape()));
            }
        }
        let g = Geo {
            b: q[0],
            h: q[1],
            l: q[2],
            s: k[2],
            d: q[3],
            dv: v[3],
            scale: scale.unwrap_or(1.0 / (q[3] as f32).sqrt()),
            causal: is_causal,
            mask: attn_mask.map(|m| m.shape().to_vec()),
        };
        // A head dim between the unrolled ones (24 = 96 channels / 4 heads) would take the generic
        // lanes kernel, many times slower: zero-padding q, k and v to the next unrolled dim is
        // exact (the padded lanes add 0 to q . k and give 0 outputs, sliced off) with the scale of
        // the true dim, and runs the unrolled kernel.
        if let Some(dp) = padded_head_dim(&g) {
            let pad = |t: &Tensor| t.to_dtype(DType::F32)?.pad(&[0, (dp - g.d) as i64], super::PadMode::Constant, 0.0);
            let out = pad(self)?.scaled_dot_product_attention(&pad(key)?, &pad(value)?, attn_mask, is_causal, Some(g.scale))?;
            return out.slice(3, 0, g.dv as i64, 1);
        }
        // f16 storage runs on its own kernel when q, k and v are all f16 and the subgroup kernel
        // applies; otherwise f16 operands are widened to f32 first.
        let all16 = [self, key, value].iter().all(|t| t.dtype() == DType::F16);
        let f16 = all16 && self.device().simd_subgroups() && lanes_unrolled(&g).is_some();
        let widen = |t: &Tensor| if f16 { Ok(t.clone()) } else { t.to_dtype(DType::F32) };
        let mut ins = vec![widen(self)?, widen(key)?, widen(value)?];
        ins.extend(attn_mask.map(|m| m.to_dtype(DType::F32)).transpose()?);
        // QK^T and PV: 2 (D + Dv) multiply-adds per (query, key) pair.
        self.device().count_flops(2.0 * (g.b * g.h * g.l * g.s * (g.d + g.dv)) as f64);
        Tensor::record(Rc::new(Sdpa { g, f16 }), ins, vec![q[0], q[1], q[2], v[3]])
    }
}
