//! What an op implements to take part in the graph: `encode` (its forward dispatches) and
//! `backward` (the ops, usually its own backward kernels, that map the output gradient to inputs).
use crate::error::{arg_err, Error, Result};
use crate::gpu::{BufKind, DeviceInner, Entry, PipelineKey, PooledBuffer, PooledTexture, TexBindings};
use crate::tensor::Tensor;
use std::rc::Rc;

/// A window of a buffer, in bytes.
#[derive(Clone)]
pub struct BufView {
    pub(crate) buffer: wgpu::Buffer,
    pub offset: u64,
    pub size: u64,
}

impl BufView {
    /// A sub-window [offset, offset + size) of this view.
    pub fn window(&self, offset: u64, size: u64) -> BufView {
        BufView { buffer: self.buffer.clone(), offset: self.offset + offset, size }
    }
    /// This view with its size rounded up to whole vec4s, for the kernels that bind
    /// array<vec4<f32>>: storage buffers hold `VIEW_SLACK` bytes past their tensor for this; it
    /// is clamped to the buffer in any case.
    pub fn padded16(&self) -> BufView {
        let room = self.buffer.size().saturating_sub(self.offset);
        self.window(0, (self.size.div_ceil(16) * 16).min(room))
    }
}

/// A dispatch's bindings against the device's limits: each storage binding within
/// max_storage_buffer_binding_size, and their count within max_storage_buffers_per_shader_stage.
pub(crate) fn check_bindings(label: &str, sizes: &[u64], limits: &wgpu::Limits) -> Result<()> {
    let max = limits.max_storage_buffer_binding_size;
    if let Some(&big) = sizes.iter().find(|&&s| s > max) {
        return Err(Error::Limit { op: label.into(), limit: "max_storage_buffer_binding_size", requested: big, max });
    }
    let most = limits.max_storage_buffers_per_shader_stage;
    if sizes.len() as u64 > most as u64 {
        return Err(Error::Device(format!(
            "{label}: the kernel binds {} storage buffers but this device allows {most} per shader stage (max_storage_buffers_per_shader_stage)",
            sizes.len()
        )));
    }
    Ok(())
}

pub(crate) struct Dispatch {
    pub key: PipelineKey,
    pub buffers: Vec<BufView>,
    pub textures: Vec<wgpu::TextureView>,
    pub params: Vec<u8>,
    pub groups: [u32; 3],
    pub label: &'static str,
    /// The scope path of the node that encoded it (`Device::scope`).
    pub scope: Option<std::rc::Rc<str>>,
}

/// A buffer-to-texture copy encoded just before dispatch `before` (`EncodeCtx::copy_to_texture`).
pub(crate) struct TextureCopy {
    pub before: usize,
    pub src: BufView,
    pub texture: wgpu::Texture,
    pub bytes_per_row: u32,
    pub size: wgpu::Extent3d,
}

/// Collects the dispatches of one execution.
pub struct EncodeCtx {
    pub(crate) dev: Rc<DeviceInner>,
    pub(crate) dispatches: Vec<Dispatch>,
    pub(crate) temps: Vec<PooledBuffer>,
    /// Scratch textures (see `temp_texture`): back to the pool with the temps once the node that
    /// made them is encoded (later dispatches of the same encoder may reuse them: WebGPU orders
    /// dispatches and copies as recorded).
    pub(crate) textures: Vec<PooledTexture>,
    /// Copies into scratch textures, in order, each before the dispatch it names.
    pub(crate) copies: Vec<TextureCopy>,
}

/// Workgroup counts covering `n` invocations of `wg`-sized groups, folded into x and y so that no
/// dimension exceeds 65535. Kernels recover the linear index as gid.x + gid.y * nwg.x * wg.
pub fn grid(n: u64, wg: u32) -> [u32; 3] {
    let groups = n.div_ceil(wg as u64).max(1);
    if groups <= 65535 {
        [groups as u32, 1, 1]
    } else {
        let y = groups.div_ceil(65535);
        let x = groups.div_ceil(y);
        [x as u32, y as u32, 1]
    }
}

impl EncodeCtx {
    pub fn max_binding(&self) -> u64 {
        self.dev.limits.max_storage_buffer_binding_size
    }

    /// Whether the kernels that treat a workgroup of 8 as one SIMD register apply
    /// (see `Device::set_simd_subgroups`).
    pub fn simd_subgroups(&self) -> bool {
        self.dev.simd_subgroups.get()
    }

    /// Whether the workgroup-memory tiled kernels apply (see `Device::set_tiled_kernels`).
    pub fn tiled_kernels(&self) -> bool {
        self.dev.tiled_kernels.get()
    }

    /// Whether the subgroup kernels read packed textures (see `Device::set_texture_kernels`).
    pub fn texture_kernels(&self) -> bool {
        self.dev.texture_kernels.get()
    }

    pub fn offset_alignment(&self) -> u64 {
        self.dev.limits.min_storage_buffer_offset_alignment as u64
    }

    /// Records one dispatch of `entry` with override `constants`, storage `buffers` bound at 1..=n
    /// and `params` as the uniform block at binding 0.
    pub fn dispatch<P: bytemuck::Pod>(
        &mut self,
        label: &'static str,
        entry: Entry,
        constants: &[(&'static str, f64)],
        buffers: &[&BufView],
        params: &P,
        groups: [u32; 3],
    ) -> Result<()> {
        self.dispatch_textures(label, entry, constants, buffers, (TexBindings::NONE, &[]), params, groups)
    }

    /// `dispatch` with textures: `tex.0` counts the sampled ones (bound from `TEXTURE_BINDING`)
    /// and says whether one written storage texture follows (`STORAGE_TEXTURE_BINDING`); the
    /// views, in that order, come from `temp_texture` or `copy_to_texture`.
    #[allow(clippy::too_many_arguments)]
    pub fn dispatch_textures<P: bytemuck::Pod>(
        &mut self,
        label: &'static str,
        entry: Entry,
        constants: &[(&'static str, f64)],
        buffers: &[&BufView],
        tex: (TexBindings, &[&wgpu::TextureView]),
        params: &P,
        groups: [u32; 3],
    ) -> Result<()> {
        check_bindings(label, &buffers.iter().map(|b| b.size).collect::<Vec<_>>(), &self.dev.limits)?;
        debug_assert_eq!(tex.0.count() as usize, tex.1.len(), "{label}: texture bindings");
        if groups.contains(&0) {
            return Ok(());
        }
        self.dispatches.push(Dispatch {
            key: PipelineKey {
                shader: entry.module,
                entry: entry.name,
                constants: constants.iter().map(|(n, v)| (*n, v.to_bits())).collect(),
                n_storage: buffers.len() as u32,
                textures: tex.0,
            },
            buffers: buffers.iter().map(|b| (*b).clone()).collect(),
            textures: tex.1.iter().map(|t| (*t).clone()).collect(),
            params: bytemuck::bytes_of(params).to_vec(),
            groups,
            label,
            scope: None,
        });
        Ok(())
    }

    /// Whether a scratch texture of `width` x `height` x `layers` fits this device's limits.
    pub fn texture_fits(&self, width: usize, height: usize, layers: usize) -> bool {
        let l = &self.dev.limits;
        let d2 = l.max_texture_dimension_2d as usize;
        width >= 1 && height >= 1 && layers >= 1 && width <= d2 && height <= d2 && layers <= l.max_texture_array_layers as usize
    }

    /// A scratch rgba32float 2-D array texture (sampled and storage) for the dispatches of the
    /// node being encoded: what a packing kernel writes and the next kernel reads. Check
    /// `texture_fits` first.
    pub fn temp_texture(&mut self, width: usize, height: usize, layers: usize) -> wgpu::TextureView {
        array_view(&self.scratch_texture(width, height, layers))
    }

    /// `src` copied, as it lies, into a scratch rgba32float texture of `width` texels (4 floats
    /// each) x `height` rows x `layers`, before the next dispatch: a memcpy on lavapipe, where a
    /// kernel pays a per-lane load for every buffer element. None where the copy's rules (rows of a
    /// multiple of 256 bytes, a 16-byte aligned start) or the texture limits do not allow it.
    pub fn copy_to_texture(&mut self, src: &BufView, width: usize, height: usize, layers: usize) -> Option<wgpu::TextureView> {
        let bytes_per_row = width * 16;
        let fits = self.texture_fits(width, height, layers) && (width * height * layers * 16) as u64 <= src.size;
        if !fits || !bytes_per_row.is_multiple_of(256) || !src.offset.is_multiple_of(16) {
            return None;
        }
        let texture = self.scratch_texture(width, height, layers);
        let view = array_view(&texture);
        let size = wgpu::Extent3d { width: width as u32, height: height as u32, depth_or_array_layers: layers as u32 };
        self.copies.push(TextureCopy {
            before: self.dispatches.len(),
            src: src.clone(),
            texture,
            bytes_per_row: bytes_per_row as u32,
            size,
        });
        Some(view)
    }

    fn scratch_texture(&mut self, width: usize, height: usize, layers: usize) -> wgpu::Texture {
        let t = PooledTexture::new(&self.dev, (width as u32, height as u32, layers as u32));
        let texture = t.texture.clone();
        self.textures.push(t);
        texture
    }

    /// A scratch buffer for the dispatches of the node being encoded (it returns to the pool when
    /// the node is encoded, as its inputs do).
    pub fn temp(&mut self, bytes: u64) -> BufView {
        let b = PooledBuffer::new(&self.dev, bytes, BufKind::Storage);
        let v = BufView { buffer: b.buffer.clone(), offset: 0, size: bytes.max(4) };
        self.temps.push(b);
        v
    }
}

/// The whole texture as the 2-D array view every texture kernel binds.
fn array_view(t: &wgpu::Texture) -> wgpu::TextureView {
    t.create_view(&wgpu::TextureViewDescriptor { dimension: Some(wgpu::TextureViewDimension::D2Array), ..Default::default() })
}

/// The error of a backward through a kernel that has none (a gradient kernel: no second order).
pub(crate) fn no_second_order<T>(op: &str) -> Result<T> {
    arg_err(op, "this result has no gradient (second-order gradients are not supported)")
}

pub trait Kernel: 'static {
    /// The op name, used in errors and in the profiler.
    fn name(&self) -> &'static str;
    /// Records the dispatches that compute `output` from `inputs` (all ready).
    fn encode(&self, ctx: &mut EncodeCtx, inputs: &[BufView], output: &BufView) -> Result<()>;
    /// Gradients w.r.t. each input, given the output and its gradient (recorded lazily). The
    /// default is for gradient kernels themselves: no second-order gradients.
    fn backward(&self, _inputs: &[Tensor], _output: &Tensor, _grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        no_second_order(self.name())
    }
    /// True when the output shares the buffer of input 0 (reshape, detach): no dispatch.
    fn is_alias(&self) -> bool {
        false
    }
    /// For an alias: where its data starts in the input's buffer, in bytes from the input's start.
    fn alias_offset(&self) -> u64 {
        0
    }
    /// True for kernels that read f16 storage themselves; every other kernel gets f32 inputs.
    fn accepts_f16(&self) -> bool {
        false
    }
    /// The same kernel applying `e` to each output before it stores it, where it can: an
    /// elementwise activation recorded on a pending output with no gradient to track takes its
    /// place (`Tensor::unary`), a pass over the tensor saved. The fused kernel has no backward.
    fn with_epilogue(&self, _e: Epilogue) -> Option<Rc<dyn Kernel>> {
        None
    }
}

/// An activation a kernel can apply before its store (`Kernel::with_epilogue`): `UnaryOp`'s code
/// and scalar (`UnaryOp::epilogue`), which the shaders' override constants ACT and SLOPE carry to
/// the prelude's `activation`, the function unary.wgsl runs too.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Epilogue {
    pub(crate) code: u32,
    pub(crate) alpha: f32,
}

impl Epilogue {
    /// ACT and SLOPE of `e` (none: ACT 0, the identity).
    pub(crate) fn constants(e: Option<Epilogue>) -> [(&'static str, f64); 2] {
        let e = e.unwrap_or(Epilogue { code: 0, alpha: 0.0 });
        [("ACT", e.code as f64), ("SLOPE", e.alpha as f64)]
    }
}

/// Same data, new shape or identity.
pub(crate) struct Alias;

impl Kernel for Alias {
    fn name(&self) -> &'static str {
        "alias"
    }
    fn encode(&self, _: &mut EncodeCtx, _: &[BufView], _: &BufView) -> Result<()> {
        Ok(())
    }
    fn backward(&self, inputs: &[Tensor], _: &Tensor, grad: &Tensor) -> Result<Vec<Option<Tensor>>> {
        Ok(vec![Some(grad.reshape(inputs[0].shape())?)])
    }
    fn is_alias(&self) -> bool {
        true
    }
    fn accepts_f16(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::check_bindings;

    /// Fake limits: a device with 8 storage buffers per stage (the WebGPU default) refuses a
    /// kernel binding more, by name and count; bindings over the size limit are refused too.
    #[test]
    fn bindings_are_checked_against_the_limits() {
        let limits =
            wgpu::Limits { max_storage_buffers_per_shader_stage: 8, max_storage_buffer_binding_size: 1 << 20, ..Default::default() };
        check_bindings("matmul", &[16; 8], &limits).unwrap();
        let e = check_bindings("attention", &[16; 15], &limits).unwrap_err().to_string();
        assert!(e.contains("attention") && e.contains("15 storage buffers") && e.contains("allows 8"), "{e}");
        let e = check_bindings("conv2d", &[16, (1 << 20) + 4], &limits).unwrap_err().to_string();
        assert!(e.contains("max_storage_buffer_binding_size") && e.contains("1048580"), "{e}");
    }
}
