//! Pipelines compiled once per (shader, entry point, override constants) and cached; bind group
//! layouts cached per (number of storage bindings, texture bindings). Binding 0 is always the
//! kernel's uniform parameter block (dynamic offset into one per-submission arena); bindings 1..=n
//! are read-write storage; textures (rgba32float 2-D arrays) at `TEXTURE_BINDING` and on, or
//! a written one at `STORAGE_TEXTURE_BINDING`.
use super::shaders;
use crate::error::{Error, Result};
use crate::parallel::in_parallel;
use std::collections::HashMap;
use std::rc::Rc;

#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(crate) struct PipelineKey {
    pub shader: &'static str,
    pub entry: &'static str,
    /// Override constants as (name, f64 bits) so the key is hashable.
    pub constants: Vec<(&'static str, u64)>,
    pub n_storage: u32,
    pub textures: TexBindings,
}

/// The first binding of a kernel's sampled textures (after every storage binding any module
/// declares), and the binding of a written storage texture (apart, so one module declares both).
pub const TEXTURE_BINDING: u32 = 16;
pub const STORAGE_TEXTURE_BINDING: u32 = 24;

/// The texture bindings of a dispatch: `read` sampled rgba32float 2-D arrays that the kernel reads
/// with textureLoad (bindings TEXTURE_BINDING..), and optionally one write-only storage texture of
/// that format (STORAGE_TEXTURE_BINDING), which the packing kernels fill. Views are passed in that
/// order: the sampled ones, then the written one.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct TexBindings {
    pub read: u32,
    pub write: bool,
}

impl TexBindings {
    pub const NONE: TexBindings = TexBindings { read: 0, write: false };

    /// The binding and the layout entry type of view i.
    fn entry(self, i: u32) -> (u32, wgpu::BindingType) {
        if i < self.read {
            let ty = wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: false },
                view_dimension: wgpu::TextureViewDimension::D2Array,
                multisampled: false,
            };
            (TEXTURE_BINDING + i, ty)
        } else {
            let ty = wgpu::BindingType::StorageTexture {
                access: wgpu::StorageTextureAccess::WriteOnly,
                format: wgpu::TextureFormat::Rgba32Float,
                view_dimension: wgpu::TextureViewDimension::D2Array,
            };
            (STORAGE_TEXTURE_BINDING, ty)
        }
    }

    /// The binding of view i.
    pub(crate) fn binding(self, i: u32) -> u32 {
        self.entry(i).0
    }

    pub(crate) fn count(self) -> u32 {
        self.read + self.write as u32
    }
}

#[derive(Default)]
pub(crate) struct PipelineCache {
    modules: HashMap<&'static str, Rc<wgpu::ShaderModule>>,
    layouts: HashMap<(u32, TexBindings), (Rc<wgpu::BindGroupLayout>, Rc<wgpu::PipelineLayout>)>,
    pipelines: HashMap<PipelineKey, Rc<wgpu::ComputePipeline>>,
    /// Wall-clock seconds spent creating shader modules and pipelines (WGSL translation and the
    /// driver's compile, or its cache lookup): what a process pays once before its first result.
    compile_s: f64,
}

impl PipelineCache {
    pub(crate) fn bind_group_layout(&mut self, device: &wgpu::Device, key: &PipelineKey) -> Rc<wgpu::BindGroupLayout> {
        self.layout(device, key.n_storage, key.textures).0
    }

    fn layout(&mut self, device: &wgpu::Device, n: u32, tex: TexBindings) -> (Rc<wgpu::BindGroupLayout>, Rc<wgpu::PipelineLayout>) {
        self.layouts
            .entry((n, tex))
            .or_insert_with(|| {
                let mut entries = vec![wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: true,
                        min_binding_size: None,
                    },
                    count: None,
                }];
                for i in 1..=n {
                    entries.push(wgpu::BindGroupLayoutEntry {
                        binding: i,
                        visibility: wgpu::ShaderStages::COMPUTE,
                        ty: wgpu::BindingType::Buffer {
                            ty: wgpu::BufferBindingType::Storage { read_only: false },
                            has_dynamic_offset: false,
                            min_binding_size: None,
                        },
                        count: None,
                    });
                }
                for i in 0..tex.count() {
                    let (binding, ty) = tex.entry(i);
                    entries.push(wgpu::BindGroupLayoutEntry { binding, visibility: wgpu::ShaderStages::COMPUTE, ty, count: None });
                }
                let bgl =
                    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some("geostereo-bgl"), entries: &entries });
                let pl = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some("geostereo-pl"),
                    bind_group_layouts: &[Some(&bgl)],
                    immediate_size: 0,
                });
                (Rc::new(bgl), Rc::new(pl))
            })
            .clone()
    }

    pub(crate) fn pipeline(&mut self, device: &wgpu::Device, key: &PipelineKey) -> Result<Rc<wgpu::ComputePipeline>> {
        if let Some(p) = self.pipelines.get(key) {
            return Ok(p.clone());
        }
        let t = std::time::Instant::now();
        if !self.modules.contains_key(key.shader) {
            let m = shader_module(device, key.shader)?;
            self.modules.insert(key.shader, Rc::new(m));
        }
        let (_, layout) = self.layout(device, key.n_storage, key.textures);
        let p = Rc::new(compute_pipeline(device, key, &self.modules[key.shader], &layout));
        self.pipelines.insert(key.clone(), p.clone());
        self.compile_s += t.elapsed().as_secs_f64();
        Ok(p)
    }

    /// Compiles the pipelines of `keys` that are not cached yet on up to `threads` threads (shader
    /// modules, then pipelines), so that a process's first submission does not translate and
    /// compile dozens of kernels one after another on one core. wgpu's device is thread-safe;
    /// the cache itself stays on the caller's thread.
    pub(crate) fn prepare(&mut self, device: &wgpu::Device, keys: &[&PipelineKey], threads: usize) -> Result<()> {
        let mut missing: Vec<&PipelineKey> = Vec::new();
        for &k in keys {
            if !self.pipelines.contains_key(k) && !missing.contains(&k) {
                missing.push(k);
            }
        }
        if missing.len() < 2 || threads < 2 {
            return Ok(());
        }
        let t = std::time::Instant::now();
        let mut shaders: Vec<&'static str> = missing.iter().map(|k| k.shader).filter(|s| !self.modules.contains_key(s)).collect();
        shaders.sort_unstable();
        shaders.dedup();
        for (name, m) in shaders.iter().zip(in_parallel(&shaders, threads, |s| shader_module(device, s))) {
            self.modules.insert(name, Rc::new(m?));
        }
        let layouts: Vec<Rc<wgpu::PipelineLayout>> = missing.iter().map(|k| self.layout(device, k.n_storage, k.textures).1).collect();
        let jobs: Vec<(&PipelineKey, &wgpu::ShaderModule, &wgpu::PipelineLayout)> =
            missing.iter().zip(&layouts).map(|(k, l)| (*k, &*self.modules[k.shader], &**l)).collect();
        let built = in_parallel(&jobs, threads, |(k, m, l)| compute_pipeline(device, k, m, l));
        for (k, p) in missing.into_iter().zip(built) {
            self.pipelines.insert(k.clone(), Rc::new(p));
        }
        self.compile_s += t.elapsed().as_secs_f64();
        Ok(())
    }

    pub(crate) fn compile_seconds(&self) -> f64 {
        self.compile_s
    }

    pub(crate) fn len(&self) -> usize {
        self.pipelines.len()
    }
}

fn shader_module(device: &wgpu::Device, shader: &'static str) -> Result<wgpu::ShaderModule> {
    let src = shaders::source(shader).ok_or_else(|| Error::Device(format!("no shader named {shader}")))?;
    Ok(device.create_shader_module(wgpu::ShaderModuleDescriptor { label: Some(shader), source: wgpu::ShaderSource::Wgsl(src.into()) }))
}

fn compute_pipeline(
    device: &wgpu::Device,
    key: &PipelineKey,
    module: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
) -> wgpu::ComputePipeline {
    let constants: Vec<(&str, f64)> = key.constants.iter().map(|(n, b)| (*n, f64::from_bits(*b))).collect();
    device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(key.entry),
        layout: Some(layout),
        module,
        entry_point: Some(key.entry),
        compilation_options: wgpu::PipelineCompilationOptions { constants: &constants, zero_initialize_workgroup_memory: false },
        cache: None,
    })
}
