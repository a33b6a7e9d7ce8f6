//! Pipelines compiled once per (shader, entry point, override constants) and cached; bind group
//! layouts cached per number of storage bindings. Binding 0 is always the kernel's uniform parameter
//! block (dynamic offset into one per-submission arena); bindings 1..=n are read-write storage.
use super::shaders;
use crate::error::{Error, Result};
use std::collections::HashMap;
use std::rc::Rc;

#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(crate) struct PipelineKey {
    pub shader: &'static str,
    pub entry: &'static str,
    /// Override constants as (name, f64 bits) so the key is hashable.
    pub constants: Vec<(&'static str, u64)>,
    pub n_storage: u32,
}

#[derive(Default)]
pub(crate) struct PipelineCache {
    modules: HashMap<&'static str, Rc<wgpu::ShaderModule>>,
    layouts: HashMap<u32, (Rc<wgpu::BindGroupLayout>, Rc<wgpu::PipelineLayout>)>,
    pipelines: HashMap<PipelineKey, Rc<wgpu::ComputePipeline>>,
}

impl PipelineCache {
    pub(crate) fn bind_group_layout(&mut self, device: &wgpu::Device, n_storage: u32) -> Rc<wgpu::BindGroupLayout> {
        self.layout(device, n_storage).0
    }

    fn layout(&mut self, device: &wgpu::Device, n: u32) -> (Rc<wgpu::BindGroupLayout>, Rc<wgpu::PipelineLayout>) {
        self.layouts
            .entry(n)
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
        let module = match self.modules.get(key.shader) {
            Some(m) => m.clone(),
            None => {
                let src = shaders::source(key.shader).ok_or_else(|| Error::Device(format!("no shader named {}", key.shader)))?;
                let m = Rc::new(device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(key.shader),
                    source: wgpu::ShaderSource::Wgsl(src.into()),
                }));
                self.modules.insert(key.shader, m.clone());
                m
            }
        };
        let (_, layout) = self.layout(device, key.n_storage);
        let constants: Vec<(&str, f64)> = key.constants.iter().map(|(n, b)| (*n, f64::from_bits(*b))).collect();
        let p = Rc::new(device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(key.entry),
            layout: Some(&layout),
            module: &module,
            entry_point: Some(key.entry),
            compilation_options: wgpu::PipelineCompilationOptions { constants: &constants, zero_initialize_workgroup_memory: false },
            cache: None,
        }));
        self.pipelines.insert(key.clone(), p.clone());
        Ok(p)
    }

    pub(crate) fn len(&self) -> usize {
        self.pipelines.len()
    }
}
