//! Size-bucketed buffer pool: buffers are never destroyed when a tensor dies, they go back to a free
//! list keyed by (kind, bucket size), so a steady-state forward or training step creates no buffers;
//! a request takes a free buffer of its bucket or one up to `REUSE_RATIO` times larger first.
//! Scratch textures (the packed inputs of the texture kernels) are pooled the same way, keyed by
//! their extent: a fresh one costs the driver an allocation and the first touch of its pages (on
//! lavapipe, host memory), for every conv of every forward.
//!
//! Reuse inside one unsubmitted command encoder is safe: WebGPU orders dispatches in submission order,
//! and uploads (`queue.write_buffer`) only happen outside the executor, never into a buffer that the
//! pending encoder still reads.
use super::DeviceInner;
use std::collections::{BTreeMap, HashMap};
use std::rc::Rc;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum BufKind {
    /// Tensor storage: STORAGE | COPY_SRC | COPY_DST.
    Storage,
    /// Readback staging: MAP_READ | COPY_DST.
    Staging,
    /// Kernel parameters: UNIFORM | COPY_DST.
    Uniform,
}

impl BufKind {
    fn usage(self) -> wgpu::BufferUsages {
        use wgpu::BufferUsages as U;
        match self {
            BufKind::Storage => U::STORAGE | U::COPY_SRC | U::COPY_DST,
            BufKind::Staging => U::MAP_READ | U::COPY_DST,
            BufKind::Uniform => U::UNIFORM | U::COPY_DST,
        }
    }
}

/// Counters of device memory held by the pool (bytes).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MemStats {
    /// Buffers ever created by the pool.
    pub buffers_created: u64,
    /// Bytes of all live buffers, in use or free in the pool.
    pub allocated_bytes: u64,
    /// Bytes held by live tensors and staging.
    pub in_use_bytes: u64,
    /// Highest `in_use_bytes` since the last `reset_peak`.
    pub peak_in_use_bytes: u64,
    /// Highest `allocated_bytes` ever.
    pub peak_allocated_bytes: u64,
}

#[derive(Default)]
pub(crate) struct Pool {
    /// Free buffers by (kind, size): a request takes the smallest free one of its bucket up to
    /// `REUSE_RATIO` times larger before it makes one, so that the phases of a model (stereo branch,
    /// matching step, normal branch), each with its own tensor sizes, share the memory.
    free: BTreeMap<(BufKind, u64), Vec<wgpu::Buffer>>,
    free_textures: HashMap<TextureExtent, Vec<wgpu::Texture>>,
    pub(crate) stats: MemStats,
}

/// A scratch texture's width, height and array layers (rgba32float texels).
pub(crate) type TextureExtent = (u32, u32, u32);

fn texture_bytes((w, h, l): TextureExtent) -> u64 {
    w as u64 * h as u64 * l as u64 * 16
}

/// Rounds a request up to a bucket: a multiple of 256 below 4 KiB, else the next of
/// 2^k * {1, 1.25, 1.5, 1.75} (at most 25 % slack).
pub(crate) fn bucket(bytes: u64) -> u64 {
    let b = bytes.max(16);
    if b <= 4096 {
        return b.div_ceil(256) * 256;
    }
    let p = 63 - b.leading_zeros() as u64; // 2^p <= b
    let base = 1u64 << p;
    let quarter = base / 4;
    let steps = (b - base).div_ceil(quarter);
    base + steps * quarter
}

/// Bytes a storage buffer holds past its tensor, so that a view at any 4-byte offset inside the
/// tensor can be rounded up to 16 bytes (the vec4 kernels bind whole vec4s) and stay inside.
pub(crate) const VIEW_SLACK: u64 = 16;

/// The buffer size for a request of `bytes` on a device whose buffers hold at most `max_buffer`
/// bytes: the bucket of `bytes` plus `VIEW_SLACK` for storage, never over the limit (requests
/// over it are refused before: `Tensor::check_size`), never under the request.
pub(crate) fn bucket_within(bytes: u64, kind: BufKind, max_buffer: u64) -> u64 {
    let want = if kind == BufKind::Storage { bytes + VIEW_SLACK } else { bytes };
    let cap = max_buffer / 16 * 16;
    bucket(want).min(cap).max(bytes.div_ceil(4) * 4)
}

/// How much larger than its bucket a reused free buffer may be.
const REUSE_RATIO: u64 = 2;

impl Pool {
    /// The smallest free buffer of `kind` within [size, REUSE_RATIO * size], and its size.
    fn reuse(&mut self, size: u64, kind: BufKind) -> Option<(wgpu::Buffer, u64)> {
        let e = self.free.range_mut((kind, size)..=(kind, size.saturating_mul(REUSE_RATIO))).find(|(_, v)| !v.is_empty())?;
        let size = e.0 .1;
        let b = e.1.pop()?;
        Some((b, size))
    }

    pub(crate) fn take(&mut self, device: &wgpu::Device, bytes: u64, kind: BufKind) -> (wgpu::Buffer, u64) {
        let size = bucket_within(bytes, kind, device.limits().max_buffer_size);
        let (buf, size) = match self.reuse(size, kind) {
            Some(found) => found,
            None => {
                self.stats.buffers_created += 1;
                self.stats.allocated_bytes += size;
                self.stats.peak_allocated_bytes = self.stats.peak_allocated_bytes.max(self.stats.allocated_bytes);
                let b = device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("geostereo-pool"),
                    size,
                    usage: kind.usage(),
                    mapped_at_creation: false,
                });
                (b, size)
            }
        };
        self.stats.in_use_bytes += size;
        self.stats.peak_in_use_bytes = self.stats.peak_in_use_bytes.max(self.stats.in_use_bytes);
        (buf, size)
    }

    pub(crate) fn give(&mut self, buf: wgpu::Buffer, size: u64, kind: BufKind) {
        self.stats.in_use_bytes -= size;
        self.free.entry((kind, size)).or_default().push(buf);
    }

    /// A scratch rgba32float 2-D array texture (sampled, storage and copy target) of `extent`.
    pub(crate) fn take_texture(&mut self, device: &wgpu::Device, extent: TextureExtent) -> wgpu::Texture {
        let bytes = texture_bytes(extent);
        let t = match self.free_textures.get_mut(&extent).and_then(|v| v.pop()) {
            Some(t) => t,
            None => {
                self.stats.allocated_bytes += bytes;
                self.stats.peak_allocated_bytes = self.stats.peak_allocated_bytes.max(self.stats.allocated_bytes);
                let (width, height, depth_or_array_layers) = extent;
                device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("geostereo-scratch"),
                    size: wgpu::Extent3d { width, height, depth_or_array_layers },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: wgpu::TextureFormat::Rgba32Float,
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::STORAGE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                })
            }
        };
        self.stats.in_use_bytes += bytes;
        self.stats.peak_in_use_bytes = self.stats.peak_in_use_bytes.max(self.stats.in_use_bytes);
        t
    }

    pub(crate) fn give_texture(&mut self, t: wgpu::Texture, extent: TextureExtent) {
        self.stats.in_use_bytes -= texture_bytes(extent);
        self.free_textures.entry(extent).or_default().push(t);
    }

    pub(crate) fn trim(&mut self) {
        for (_, v) in std::mem::take(&mut self.free) {
            for b in v {
                self.stats.allocated_bytes -= b.size();
                b.destroy();
            }
        }
        for (extent, v) in self.free_textures.drain() {
            for t in v {
                self.stats.allocated_bytes -= texture_bytes(extent);
                t.destroy();
            }
        }
    }
}

/// A scratch texture on loan from the pool; it goes back when dropped.
pub(crate) struct PooledTexture {
    pub(crate) texture: wgpu::Texture,
    extent: TextureExtent,
    dev: Rc<DeviceInner>,
}

impl PooledTexture {
    pub(crate) fn new(dev: &Rc<DeviceInner>, extent: TextureExtent) -> PooledTexture {
        let texture = dev.pool.borrow_mut().take_texture(&dev.device, extent);
        PooledTexture { texture, extent, dev: dev.clone() }
    }
}

impl Drop for PooledTexture {
    fn drop(&mut self) {
        self.dev.pool.borrow_mut().give_texture(self.texture.clone(), self.extent);
    }
}

/// A buffer on loan from the pool; it goes back when the last handle drops.
pub(crate) struct PooledBuffer {
    pub(crate) buffer: wgpu::Buffer,
    pub(crate) size: u64,
    kind: BufKind,
    dev: Rc<DeviceInner>,
}

impl PooledBuffer {
    pub(crate) fn new(dev: &Rc<DeviceInner>, bytes: u64, kind: BufKind) -> PooledBuffer {
        let (buffer, size) = dev.pool.borrow_mut().take(&dev.device, bytes, kind);
        PooledBuffer { buffer, size, kind, dev: dev.clone() }
    }
}

impl Drop for PooledBuffer {
    fn drop(&mut self) {
        let buf = self.buffer.clone();
        self.dev.pool.borrow_mut().give(buf, self.size, self.kind);
    }
}

#[cfg(test)]
mod tests {
    use super::{bucket, bucket_within, BufKind, VIEW_SLACK};

    /// Fake limits: DX12 reports max_buffer_size = i32::MAX; a 1.75-2 GiB tensor used to get a
    /// 2 GiB bucket, over the limit. Views at any 4-byte offset rounded up to 16 bytes stay inside.
    #[test]
    fn buckets_stay_within_the_buffer_limit_and_hold_rounded_views() {
        for max in [i32::MAX as u64, 1 << 28, (1 << 20) + 4] {
            // Requests are whole f32 / f16 pairs (multiples of 4 bytes) within the limit.
            for n in [4u64, 100, 4096, (max / 8) * 7, max / 4 * 4 - 64, max / 4 * 4 - 4, max / 4 * 4] {
                for kind in [BufKind::Storage, BufKind::Staging] {
                    let b = bucket_within(n, kind, max);
                    assert!(b >= n && b <= max, "max {max}, {n} bytes -> bucket {b}");
                    assert!(b.is_multiple_of(4), "{b}");
                }
                let b = bucket_within(n, BufKind::Storage, max);
                if n + VIEW_SLACK <= max / 16 * 16 {
                    for off in (0..64).step_by(4).filter(|o| *o < n) {
                        let size = n - off;
                        assert!(off + size.div_ceil(16) * 16 <= b, "max {max}, {n} bytes: view at {off} overruns {b}");
                    }
                }
            }
        }
    }

    #[test]
    fn buckets_cover_the_request_with_bounded_slack() {
        for n in [1u64, 255, 256, 257, 4095, 4096, 4097, 5000, 1 << 20, (1 << 20) + 1, 123_456_789] {
            let b = bucket(n);
            assert!(b >= n, "{n} -> {b}");
            assert!(b <= (n.max(256) as f64 * 1.26) as u64 + 256, "{n} -> {b}");
        }
    }
}
