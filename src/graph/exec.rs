//! Realizes pending tensors: topological order, pooled outputs, one encoder, one submission.
//! A node's inputs are released as soon as the node is encoded, so an intermediate whose last
//! handle was its consumer's input goes back to the pool for the rest of the batch (so do the
//! node's scratch buffers and textures).
use super::kernel::{BufView, Dispatch, EncodeCtx, TextureCopy};
use crate::error::{Error, Result};
use crate::gpu::{BufKind, Device, PipelineKey, PooledBuffer};
use crate::tensor::{DType, State, Tensor};
use std::collections::HashSet;
use std::rc::Rc;

/// Pending tensors reachable from `roots`, inputs before users.
fn schedule(roots: &[&Tensor]) -> Vec<Tensor> {
    let mut order = Vec::new();
    let mut seen = HashSet::new();
    // Iterative post-order DFS: (tensor, inputs expanded?)
    let mut stack: Vec<(Tensor, bool)> = roots.iter().map(|t| ((*t).clone(), false)).collect();
    while let Some((t, expanded)) = stack.pop() {
        if expanded {
            order.push(t);
            continue;
        }
        if !seen.insert(t.id()) {
            continue;
        }
        let inputs: Vec<Tensor> = match &*t.0.state.borrow() {
            State::Pending(n) => n.inputs.clone(),
            _ => continue,
        };
        stack.push((t, true));
        for i in inputs.into_iter().rev() {
            if !seen.contains(&i.id()) {
                stack.push((i, false));
            }
        }
    }
    order
}

fn view(t: &Tensor) -> Result<BufView> {
    match t.buffer() {
        Some(b) => Ok(BufView { buffer: b.buffer.clone(), offset: t.0.offset.get(), size: t.nbytes().max(4) }),
        None => Err(Error::Device(format!("internal: input {t:?} not computed before its user"))),
    }
}

/// Computes everything pending behind `roots` and `reads`, then returns the values of `reads`.
pub(crate) fn execute(dev: &Device, roots: &[&Tensor], reads: &[&Tensor]) -> Result<Vec<Vec<f32>>> {
    let inner = &dev.inner;
    let all: Vec<&Tensor> = roots.iter().chain(reads.iter()).copied().collect();
    let order = schedule(&all);
    let mut ctx = EncodeCtx { dev: inner.clone(), dispatches: Vec::new(), temps: Vec::new(), textures: Vec::new(), copies: Vec::new() };
    // Consumed as it goes: the schedule's handle on a tensor drops after its node is encoded, so
    // that the tensor's buffer returns to the pool once its last consumer is encoded too.
    for t in order {
        let t = &t;
        let node = match std::mem::replace(&mut *t.0.state.borrow_mut(), State::Running) {
            State::Pending(n) => n,
            other => {
                *t.0.state.borrow_mut() = other;
                continue;
            }
        };
        let result = (|| {
            if node.kernel.is_alias() {
                let src = &node.inputs[0];
                t.0.offset.set(src.0.offset.get() + node.kernel.alias_offset());
                return src.buffer().ok_or_else(|| Error::Device("internal: alias input not computed".into()));
            }
            let ins = node.inputs.iter().map(view).collect::<Result<Vec<_>>>()?;
            let out = Rc::new(PooledBuffer::new(inner, t.nbytes(), BufKind::Storage));
            let ov = BufView { buffer: out.buffer.clone(), offset: 0, size: t.nbytes().max(4) };
            let first = ctx.dispatches.len();
            let (temps, textures) = (ctx.temps.len(), ctx.textures.len());
            node.kernel.encode(&mut ctx, &ins, &ov)?;
            // The node's scratch buffers and textures go back to the pool, like its inputs.
            ctx.temps.truncate(temps);
            ctx.textures.truncate(textures);
            for d in &mut ctx.dispatches[first..] {
                d.scope.clone_from(&node.scope);
            }
            Ok(out)
        })();
        match result {
            Ok(buf) => *t.0.state.borrow_mut() = State::Ready(buf),
            Err(e) => {
                *t.0.state.borrow_mut() = State::Pending(node);
                return Err(e);
            }
        }
        // `node` drops here: inputs whose last handle it held return to the pool.
    }
    submit(dev, ctx, reads)
}

fn submit(dev: &Device, ctx: EncodeCtx, reads: &[&Tensor]) -> Result<Vec<Vec<f32>>> {
    let inner = &dev.inner;
    let device = &inner.device;
    let align = inner.limits.min_uniform_buffer_offset_alignment as usize;
    // One uniform arena for every dispatch's parameters.
    let mut arena: Vec<u8> = Vec::new();
    let mut offsets = Vec::with_capacity(ctx.dispatches.len());
    for d in &ctx.dispatches {
        let off = arena.len().div_ceil(align) * align;
        arena.resize(off, 0);
        arena.extend_from_slice(&d.params);
        let padded = off + d.params.len().max(16).div_ceil(16) * 16;
        arena.resize(padded, 0);
        offsets.push(off as u32);
    }
    let arena_buf = PooledBuffer::new(inner, arena.len().max(256) as u64, BufKind::Uniform);
    if !arena.is_empty() {
        inner.queue.write_buffer(&arena_buf.buffer, 0, &arena);
    }
    let mut pipes = Vec::with_capacity(ctx.dispatches.len());
    let mut groups = Vec::with_capacity(ctx.dispatches.len());
    {
        let mut cache = inner.pipelines.borrow_mut();
        let keys: Vec<&PipelineKey> = ctx.dispatches.iter().map(|d| &d.key).collect();
        cache.prepare(device, &keys, inner.compile_threads)?;
        for d in &ctx.dispatches {
            let pipe = cache.pipeline(device, &d.key)?;
            let bgl = cache.bind_group_layout(device, &d.key);
            let psize = d.params.len().max(16).div_ceil(16) * 16;
            let mut entries = vec![wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &arena_buf.buffer,
                    offset: 0,
                    size: wgpu::BufferSize::new(psize as u64),
                }),
            }];
            for (i, b) in d.buffers.iter().enumerate() {
                entries.push(wgpu::BindGroupEntry {
                    binding: i as u32 + 1,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &b.buffer,
                        offset: b.offset,
                        size: wgpu::BufferSize::new(b.size),
                    }),
                });
            }
            for (i, t) in d.textures.iter().enumerate() {
                entries.push(wgpu::BindGroupEntry {
                    binding: d.key.textures.binding(i as u32),
                    resource: wgpu::BindingResource::TextureView(t),
                });
            }
            groups.push(device.create_bind_group(&wgpu::BindGroupDescriptor { label: Some(d.label), layout: &bgl, entries: &entries }));
            pipes.push(pipe);
        }
    }
    let wall = inner.profiler.borrow().as_ref().is_some_and(|p| p.wall);
    if wall {
        // Wall-clock profiling: each dispatch submitted alone and waited for.
        let detail = std::env::var_os("GEOSTEREO_PROFILE_GRID").is_some_and(|v| v == "1");
        for (i, d) in ctx.dispatches.iter().enumerate() {
            let mut enc = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(d.label) });
            encode_copies(&mut enc, &ctx.copies, i);
            {
                let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some(d.label), timestamp_writes: None });
                pass.set_pipeline(&pipes[i]);
                pass.set_bind_group(0, &groups[i], &[offsets[i]]);
                pass.dispatch_workgroups(d.groups[0], d.groups[1], d.groups[2]);
            }
            let t0 = std::time::Instant::now();
            inner.queue.submit([enc.finish()]);
            device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| Error::Device(format!("poll: {e}")))?;
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            if let Some(p) = inner.profiler.borrow_mut().as_mut() {
                p.add(&profile_label(d, detail), d.scope.as_deref(), ms);
            }
        }
    }
    let mut enc = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("geostereo") });
    let profiling = inner.profiler.borrow().is_some() && !wall && !ctx.dispatches.is_empty();
    let mut query: Option<(wgpu::QuerySet, wgpu::Buffer, PooledBuffer, u32)> = None;
    if profiling {
        let n = (ctx.dispatches.len() * 2).min(4096) as u32;
        let qs = device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("geostereo-timestamps"),
            ty: wgpu::QueryType::Timestamp,
            count: n,
        });
        let resolve = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("timestamps"),
            size: n as u64 * 8,
            usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let staging = PooledBuffer::new(inner, n as u64 * 8, BufKind::Staging);
        for (i, d) in ctx.dispatches.iter().enumerate() {
            let timed = (2 * i as u32 + 1) < n;
            encode_copies(&mut enc, &ctx.copies, i);
            let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some(d.label),
                timestamp_writes: timed.then(|| wgpu::ComputePassTimestampWrites {
                    query_set: &qs,
                    beginning_of_pass_write_index: Some(2 * i as u32),
                    end_of_pass_write_index: Some(2 * i as u32 + 1),
                }),
            });
            pass.set_pipeline(&pipes[i]);
            pass.set_bind_group(0, &groups[i], &[offsets[i]]);
            pass.dispatch_workgroups(d.groups[0], d.groups[1], d.groups[2]);
        }
        enc.resolve_query_set(&qs, 0..n, &resolve, 0);
        enc.copy_buffer_to_buffer(&resolve, 0, &staging.buffer, 0, n as u64 * 8);
        // Profiling only: the query set and resolve buffer are made per execution, not pooled.
        query = Some((qs, resolve, staging, n));
    } else if !ctx.dispatches.is_empty() && !wall {
        let desc = wgpu::ComputePassDescriptor { label: Some("geostereo"), timestamp_writes: None };
        let mut pass = enc.begin_compute_pass(&desc).forget_lifetime();
        for (i, d) in ctx.dispatches.iter().enumerate() {
            if ctx.copies.iter().any(|c| c.before == i) {
                // Copies are outside compute passes: this one ends, the next begins after them.
                drop(pass);
                encode_copies(&mut enc, &ctx.copies, i);
                pass = enc.begin_compute_pass(&desc).forget_lifetime();
            }
            pass.set_pipeline(&pipes[i]);
            pass.set_bind_group(0, &groups[i], &[offsets[i]]);
            pass.dispatch_workgroups(d.groups[0], d.groups[1], d.groups[2]);
        }
    }
    let mut stagings = Vec::with_capacity(reads.len());
    for t in reads {
        let bytes = t.nbytes();
        let st = PooledBuffer::new(inner, bytes.max(4), BufKind::Staging);
        if bytes > 0 {
            let src = t.buffer().ok_or_else(|| Error::Device("internal: read of an uncomputed tensor".into()))?;
            // A view starts at its offset (aligned to the storage offset alignment, so to 4 bytes).
            enc.copy_buffer_to_buffer(&src.buffer, t.0.offset.get(), &st.buffer, 0, bytes);
        }
        stagings.push((st, bytes, t.dtype(), t.numel()));
    }
    inner.queue.submit([enc.finish()]);
    inner.submissions.set(inner.submissions.get() + 1);
    inner.check_errors()?;
    drop(ctx.temps);
    drop(ctx.textures);
    drop(ctx.copies);
    if stagings.is_empty() && query.is_none() {
        return Ok(Vec::new());
    }
    // Map everything, wait once.
    for (st, bytes, _, _) in &stagings {
        if *bytes > 0 {
            st.buffer.map_async(wgpu::MapMode::Read, 0..*bytes, |_| {});
        }
    }
    if let Some((_, _, st, n)) = &query {
        st.buffer.map_async(wgpu::MapMode::Read, 0..*n as u64 * 8, |_| {});
    }
    device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| Error::Device(format!("poll: {e}")))?;
    inner.check_errors()?;
    if let Some((_, _, st, n)) = query {
        let period = inner.queue.get_timestamp_period() as f64;
        {
            let data = st.buffer.get_mapped_range(0..n as u64 * 8).map_err(|e| Error::Device(e.to_string()))?;
            let ts: &[u64] = bytemuck::cast_slice(&data);
            let mut prof = inner.profiler.borrow_mut();
            let detail = std::env::var_os("GEOSTEREO_PROFILE_GRID").is_some_and(|v| v == "1");
            if let Some(p) = prof.as_mut() {
                for (i, d) in ctx.dispatches.iter().enumerate() {
                    if 2 * i + 1 < n as usize {
                        let dt = ts[2 * i + 1].saturating_sub(ts[2 * i]) as f64 * period / 1e6;
                        p.add(&profile_label(d, detail), d.scope.as_deref(), dt);
                    }
                }
            }
        }
        st.buffer.unmap();
    }
    let mut out = Vec::with_capacity(stagings.len());
    for (st, bytes, dtype, n) in stagings {
        if bytes == 0 {
            out.push(Vec::new());
            continue;
        }
        let v = {
            let data = st.buffer.get_mapped_range(0..bytes).map_err(|e| Error::Device(e.to_string()))?;
            match dtype {
                DType::F32 => bytemuck::cast_slice::<u8, f32>(&data).to_vec(),
                DType::F16 => bytemuck::cast_slice::<u8, half::f16>(&data)[..n].iter().map(|h| h.to_f32()).collect(),
            }
        };
        st.buffer.unmap();
        out.push(v);
    }
    Ok(out)
}

/// The buffer-to-texture copies recorded before dispatch `i`.
fn encode_copies(enc: &mut wgpu::CommandEncoder, copies: &[TextureCopy], i: usize) {
    for c in copies.iter().filter(|c| c.before == i) {
        enc.copy_buffer_to_texture(
            wgpu::TexelCopyBufferInfo {
                buffer: &c.src.buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: c.src.offset,
                    bytes_per_row: Some(c.bytes_per_row),
                    rows_per_image: Some(c.size.height),
                },
            },
            wgpu::TexelCopyTextureInfo {
                texture: &c.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            c.size,
        );
    }
}

/// A dispatch's row in the profile: label and entry point, with the grid and the scope it was
/// recorded in when `detail` (GEOSTEREO_PROFILE_GRID=1: tells the calls of one kernel apart).
fn profile_label(d: &Dispatch, detail: bool) -> String {
    if detail {
        format!("{}:{} grid {:?} in {}", d.label, d.key.entry, d.groups, d.scope.as_deref().unwrap_or("-"))
    } else {
        format!("{}:{}", d.label, d.key.entry)
    }
}

/// Reading a tensor back realizes it: these live beside the executor, as `backward` lives beside
/// autodiff.
impl Tensor {
    /// Computes the tensor (if pending) and reads it back.
    pub fn to_vec(&self) -> Result<Vec<f32>> {
        Ok(execute(self.device(), &[], &[self])?.remove(0))
    }

    /// The single value of a one-element tensor.
    pub fn item(&self) -> Result<f32> {
        if self.numel() != 1 {
            return crate::error::shape_err("item", format!("tensor of shape {:?} has {} elements, not 1", self.shape(), self.numel()));
        }
        Ok(self.to_vec()?[0])
    }
}

impl Device {
    /// Computes every pending tensor behind `tensors` in one submission (e.g. the parameters after an
    /// optimizer step) without reading anything back.
    pub fn run(&self, tensors: &[&Tensor]) -> Result<()> {
        execute(self, tensors, &[]).map(|_| ())
    }

    /// Computes and reads back several tensors in one submission.
    pub fn read(&self, tensors: &[&Tensor]) -> Result<Vec<Vec<f32>>> {
        execute(self, &[], tensors)
    }

    /// Computes `run` and `read` in one submission and reads back only `read` (a training step:
    /// realize the updated parameters, read the loss).
    pub fn run_and_read(&self, run: &[&Tensor], read: &[&Tensor]) -> Result<Vec<Vec<f32>>> {
        execute(self, run, read)
    }
}
