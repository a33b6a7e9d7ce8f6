//! Adapter choice (real GPU first, CPU adapter such as lavapipe as fallback), device creation with the
//! adapter's real limits, and the error channel from the driver.
use super::pipeline::PipelineCache;
use super::pool::{MemStats, Pool};
use super::profiler::{Profile, Profiler};
use crate::error::{Error, Result};
use std::cell::{Cell, RefCell};
use std::rc::Rc;
use std::sync::{Arc, Mutex};

/// A GPU device with its queue, buffer pool and pipeline cache. Cheap to clone (shared handle).
#[derive(Clone)]
pub struct Device {
    pub(crate) inner: Rc<DeviceInner>,
}

pub(crate) struct DeviceInner {
    pub(crate) device: wgpu::Device,
    pub(crate) queue: wgpu::Queue,
    pub(crate) info: wgpu::AdapterInfo,
    pub(crate) limits: wgpu::Limits,
    pub(crate) features: wgpu::Features,
    pub(crate) pool: RefCell<Pool>,
    pub(crate) pipelines: RefCell<PipelineCache>,
    pub(crate) profiler: RefCell<Option<Profiler>>,
    /// The path of the scopes being recorded in (`Device::scope`), None outside every scope.
    pub(crate) scope: RefCell<Option<Rc<str>>>,
    /// >0 while inside `no_grad` / inference mode: ops record no backward state.
    pub(crate) no_grad_depth: Cell<u32>,
    pub(crate) errors: Arc<Mutex<Vec<String>>>,
    pub(crate) next_id: Cell<u64>,
    pub(crate) submissions: Cell<u64>,
    /// Multiply-add FLOPs (x2) of the conv, matmul and attention nodes recorded so far.
    pub(crate) flops: Cell<f64>,
    pub(crate) simd_subgroups: Cell<bool>,
    /// The workgroup-memory tiled kernels (GPUs; see `Device::set_tiled_kernels`).
    pub(crate) tiled_kernels: Cell<bool>,
    /// The subgroup kernels that read their operands from packed textures (see
    /// `Device::set_texture_kernels`).
    pub(crate) texture_kernels: Cell<bool>,
    /// Activations folded into the kernel before them where no gradient is tracked (see
    /// `Device::set_epilogue_fusion`).
    pub(crate) epilogue_fusion: Cell<bool>,
    /// Threads that compile a submission's new pipelines (GEOSTEREO_COMPILE_THREADS, default the
    /// cores up to 8; 1 compiles each on first use).
    pub(crate) compile_threads: usize,
}

/// What `geostereo info` prints.
#[derive(Debug, Clone)]
pub struct AdapterReport {
    pub name: String,
    pub backend: String,
    pub device_type: String,
    pub driver: String,
    pub driver_info: String,
    pub limits: Vec<(&'static str, u64)>,
    pub features: Vec<String>,
}

/// Features we use when the adapter has them; none is required.
fn wanted_features() -> wgpu::Features {
    wgpu::Features::SHADER_F16
        | wgpu::Features::SUBGROUP
        | wgpu::Features::TIMESTAMP_QUERY
        | wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS
        | wgpu::Features::TIMESTAMP_QUERY_INSIDE_PASSES
}

fn backends_from_env() -> Result<wgpu::Backends> {
    match std::env::var("GEOSTEREO_BACKEND") {
        Ok(v) => match v.to_ascii_lowercase().as_str() {
            "vulkan" => Ok(wgpu::Backends::VULKAN),
            "metal" => Ok(wgpu::Backends::METAL),
            "dx12" => Ok(wgpu::Backends::DX12),
            "gl" => Err(Error::Device(
                "GEOSTEREO_BACKEND=gl: this build has no GL backend (wgpu's gles feature is not compiled in; use vulkan, metal or dx12)"
                    .into(),
            )),
            "all" => Ok(wgpu::Backends::all()),
            other => Err(Error::Device(format!("GEOSTEREO_BACKEND={other} is not one of vulkan, metal, dx12, all"))),
        },
        // Explicit per platform so that nothing silently falls back to GL.
        Err(_) => Ok(if cfg!(target_os = "macos") {
            wgpu::Backends::METAL
        } else if cfg!(windows) {
            wgpu::Backends::DX12 | wgpu::Backends::VULKAN
        } else {
            wgpu::Backends::VULKAN
        }),
    }
}

/// Why the subgroup-tiled kernels (`_sg` entry points: matmul, conv2d, attention) cannot run on
/// an adapter, None where they can: they are written for subgroups of exactly 8 lanes (one
/// workgroup of 8 = one subgroup), so any other size, or a size the driver may vary, would
/// compute wrong results.
pub(crate) fn simd_refusal(info: &wgpu::AdapterInfo, features: wgpu::Features) -> Option<String> {
    if !features.contains(wgpu::Features::SUBGROUP) {
        return Some("no SUBGROUP feature".into());
    }
    let (lo, hi) = (info.subgroup_min_size, info.subgroup_max_size);
    (lo != 8 || hi != 8).then(|| format!("its subgroups have {lo} to {hi} lanes, the kernels need exactly 8"))
}

/// Which of the adapters (sorted by `type_rank`) a data-parallel rank with this node-local rank
/// opens: the ranks go round the adapters of the best kind (4 ranks on 2 GPUs: 0, 1, 0, 1), never
/// onto a worse kind (a CPU adapter beside the GPUs).
fn rank_adapter(sorted_kinds: &[wgpu::DeviceType], local_rank: usize) -> usize {
    let best = sorted_kinds.first().map(|&t| type_rank(t));
    let peers = sorted_kinds.iter().take_while(|&&t| Some(type_rank(t)) == best).count();
    local_rank % peers.max(1)
}

fn type_rank(t: wgpu::DeviceType) -> u32 {
    match t {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Cpu => 3,
        wgpu::DeviceType::Other => 4,
    }
}

impl Device {
    /// Picks an adapter (GEOSTEREO_ADAPTER = name substring, GEOSTEREO_BACKEND = vulkan|metal|dx12|all)
    /// and opens it with its real limits.
    pub fn new() -> Result<Device> {
        Self::open(0)
    }

    /// The adapter of a data-parallel rank: the `local_rank`-th (cyclically) of this machine's
    /// adapters of the best kind (discrete GPUs first), unless GEOSTEREO_ADAPTER names one.
    pub fn for_local_rank(local_rank: usize) -> Result<Device> {
        Self::open(local_rank)
    }

    fn open(local_rank: usize) -> Result<Device> {
        let backends = backends_from_env()?;
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = backends;
        let instance = wgpu::Instance::new(desc);
        let mut adapters = pollster::block_on(instance.enumerate_adapters(backends));
        if adapters.is_empty() {
            return Err(Error::Device(format!(
                "no adapter found for backends {backends:?} (on Linux without a GPU install mesa-vulkan-drivers for lavapipe)"
            )));
        }
        if let Ok(want) = std::env::var("GEOSTEREO_ADAPTER") {
            let w = want.to_ascii_lowercase();
            let names: Vec<String> = adapters.iter().map(|a| a.get_info().name).collect();
            adapters.retain(|a| a.get_info().name.to_ascii_lowercase().contains(&w));
            if adapters.is_empty() {
                return Err(Error::Device(format!("GEOSTEREO_ADAPTER={want} matches none of the adapters: {}", names.join(", "))));
            }
        }
        adapters.sort_by_key(|a| type_rank(a.get_info().device_type));
        let kinds: Vec<wgpu::DeviceType> = adapters.iter().map(|a| a.get_info().device_type).collect();
        let adapter = adapters.remove(rank_adapter(&kinds, local_rank));
        let info = adapter.get_info();
        let limits = adapter.limits();
        let features = adapter.features() & wanted_features();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("geostereo"),
            required_features: features,
            required_limits: limits.clone(),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| Error::Device(format!("request_device on {}: {e}", info.name)))?;
        // CPU adapters (lavapipe) run a workgroup of 8 as one SIMD register: with subgroups of
        // exactly 8 lanes the subgroup-tiled kernels apply. GEOSTEREO_NO_SUBGROUPS=1 turns them off.
        let simd = simd_refusal(&info, features).is_none()
            && info.device_type == wgpu::DeviceType::Cpu
            && std::env::var_os("GEOSTEREO_NO_SUBGROUPS").is_none();
        // GPUs get the workgroup-memory tiled kernels; CPU adapters gain nothing from workgroup
        // memory and run their own. GEOSTEREO_TILED=1 / 0 forces them on / off (tests, benches).
        let tiled = match std::env::var("GEOSTEREO_TILED").ok().as_deref() {
            Some("1") => true,
            Some("0") => false,
            _ => matches!(info.device_type, wgpu::DeviceType::DiscreteGpu | wgpu::DeviceType::IntegratedGpu),
        };
        // GEOSTEREO_NO_TEXTURES=1: the subgroup kernels read storage buffers (tests, benches).
        let textures = std::env::var_os("GEOSTEREO_NO_TEXTURES").is_none();
        let errors = Arc::new(Mutex::new(Vec::new()));
        let sink = errors.clone();
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            sink.lock().unwrap().push(e.to_string());
        }));
        Ok(Device {
            inner: Rc::new(DeviceInner {
                device,
                queue,
                info,
                limits,
                features,
                pool: RefCell::new(Pool::default()),
                pipelines: RefCell::new(PipelineCache::default()),
                profiler: RefCell::new(None),
                scope: RefCell::new(None),
                no_grad_depth: Cell::new(0),
                errors,
                next_id: Cell::new(1),
                submissions: Cell::new(0),
                flops: Cell::new(0.0),
                compile_threads: compile_threads(),
                simd_subgroups: Cell::new(simd),
                tiled_kernels: Cell::new(tiled),
                texture_kernels: Cell::new(textures),
                epilogue_fusion: Cell::new(std::env::var_os("GEOSTEREO_FUSION").is_none_or(|v| v != "0")),
            }),
        })
    }

    pub fn limits(&self) -> &wgpu::Limits {
        &self.inner.limits
    }

    pub fn features(&self) -> wgpu::Features {
        self.inner.features
    }

    pub fn adapter_name(&self) -> &str {
        &self.inner.info.name
    }

    pub fn is_cpu(&self) -> bool {
        self.inner.info.device_type == wgpu::DeviceType::Cpu
    }

    pub fn report(&self) -> AdapterReport {
        let l = &self.inner.limits;
        let info = &self.inner.info;
        AdapterReport {
            name: info.name.clone(),
            backend: format!("{:?}", info.backend),
            device_type: format!("{:?}", info.device_type),
            driver: info.driver.clone(),
            driver_info: info.driver_info.clone(),
            limits: vec![
                ("max_buffer_size", l.max_buffer_size),
                ("max_storage_buffer_binding_size", l.max_storage_buffer_binding_size),
                ("max_uniform_buffer_binding_size", l.max_uniform_buffer_binding_size),
                ("max_compute_workgroup_storage_size", l.max_compute_workgroup_storage_size as u64),
                ("max_compute_invocations_per_workgroup", l.max_compute_invocations_per_workgroup as u64),
                ("max_compute_workgroup_size_x", l.max_compute_workgroup_size_x as u64),
                ("max_compute_workgroups_per_dimension", l.max_compute_workgroups_per_dimension as u64),
                ("max_storage_buffers_per_shader_stage", l.max_storage_buffers_per_shader_stage as u64),
                ("max_bind_groups", l.max_bind_groups as u64),
                ("min_storage_buffer_offset_alignment", l.min_storage_buffer_offset_alignment as u64),
            ],
            features: self.inner.features.iter_names().map(|(n, _)| n.to_string()).collect(),
        }
    }

    /// Memory counters of the buffer pool.
    pub fn mem_stats(&self) -> MemStats {
        self.inner.pool.borrow().stats.clone()
    }

    /// Resets the peak counter (e.g. before measuring one forward pass).
    pub fn reset_peak(&self) {
        let mut p = self.inner.pool.borrow_mut();
        p.stats.peak_in_use_bytes = p.stats.in_use_bytes;
    }

    /// Returns every pooled free buffer to the driver.
    pub fn trim_pool(&self) {
        self.inner.pool.borrow_mut().trim();
    }

    /// Runs `f` with autodiff recording off (inference mode): ops keep no backward state,
    /// so intermediates are freed as soon as their last user has run.
    pub fn no_grad<T>(&self, f: impl FnOnce() -> T) -> T {
        let d = &self.inner.no_grad_depth;
        d.set(d.get() + 1);
        let out = f();
        d.set(d.get() - 1);
        out
    }

    /// Runs `f` with autodiff recording on, also inside `no_grad` or a backward pass (activation
    /// checkpointing recomputes a block this way).
    pub fn enable_grad<T>(&self, f: impl FnOnce() -> T) -> T {
        let d = &self.inner.no_grad_depth;
        let old = d.replace(0);
        let out = f();
        d.set(old);
        out
    }

    pub fn grad_enabled(&self) -> bool {
        self.inner.no_grad_depth.get() == 0
    }

    /// Runs `f` with the ops it records inside the scope `name` (within the scopes around this
    /// call: their path joined by `profiler::SCOPE_SEPARATOR`). The profile (`take_profile`)
    /// totals each scope's dispatches beside each kernel's; outside profiling a scope only
    /// labels the nodes. Like `torch.profiler.record_function`.
    pub fn scope<T>(&self, name: &str, f: impl FnOnce() -> T) -> T {
        let path: Rc<str> = match &*self.inner.scope.borrow() {
            Some(outer) => format!("{outer}{}{name}", super::profiler::SCOPE_SEPARATOR).into(),
            None => name.into(),
        };
        // Restored on the way out, a panic inside `f` included.
        struct Restore<'a>(&'a RefCell<Option<Rc<str>>>, Option<Rc<str>>);
        impl Drop for Restore<'_> {
            fn drop(&mut self) {
                *self.0.borrow_mut() = self.1.take();
            }
        }
        let _restore = Restore(&self.inner.scope, self.inner.scope.replace(Some(path)));
        f()
    }

    /// The path of the scopes being recorded in (`scope`), None outside every scope.
    pub fn current_scope(&self) -> Option<Rc<str>> {
        self.inner.scope.borrow().clone()
    }

    /// Turns per-kernel timestamp profiling on (each dispatch in its own timed pass) or off.
    pub fn set_profiling(&self, on: bool) -> Result<()> {
        if on && !self.inner.features.contains(wgpu::Features::TIMESTAMP_QUERY) {
            return Err(Error::Device(format!("{} has no TIMESTAMP_QUERY feature", self.inner.info.name)));
        }
        *self.inner.profiler.borrow_mut() = if on { Some(Profiler::default()) } else { None };
        Ok(())
    }

    /// Per-kernel profiling by the wall clock: each dispatch is submitted alone and waited for
    /// (no timestamps needed; slower, but it measures what the work costs on drivers whose
    /// timestamps do not wait for it). `take_profile` reads it as with `set_profiling`.
    pub fn set_profiling_wall_clock(&self, on: bool) {
        *self.inner.profiler.borrow_mut() = on.then(Profiler::wall_clock);
    }

    pub fn has_timestamps(&self) -> bool {
        self.inner.features.contains(wgpu::Features::TIMESTAMP_QUERY)
    }

    /// Takes the accumulated per-kernel timings (profiling must be on).
    pub fn take_profile(&self) -> Profile {
        self.inner.profiler.borrow_mut().as_mut().map(|p| p.take()).unwrap_or_default()
    }

    /// Chooses between the subgroup-tiled CPU kernels and the portable ones (on by default on CPU
    /// adapters with 8-lane subgroups; turning it on where they would compute wrong results, any
    /// other subgroup size or no SUBGROUP feature, is refused).
    pub fn set_simd_subgroups(&self, on: bool) -> Result<()> {
        if on {
            if let Some(why) = simd_refusal(&self.inner.info, self.inner.features) {
                return Err(Error::Device(format!("the subgroup-tiled kernels cannot run on {}: {why}", self.inner.info.name)));
            }
        }
        self.inner.simd_subgroups.set(on);
        Ok(())
    }

    /// The adapter's subgroup sizes (min, max) as it reports them.
    pub fn subgroup_sizes(&self) -> (u32, u32) {
        (self.inner.info.subgroup_min_size, self.inner.info.subgroup_max_size)
    }

    pub fn simd_subgroups(&self) -> bool {
        self.inner.simd_subgroups.get()
    }

    /// Chooses the workgroup-memory tiled kernels (matmul's and conv2d's `forward_tiled`), on by
    /// default on discrete and integrated GPUs. Plain WGSL, correct on any adapter: the tests
    /// force them on lavapipe. The subgroup-tiled CPU kernels, where on, take precedence.
    pub fn set_tiled_kernels(&self, on: bool) {
        self.inner.tiled_kernels.set(on);
    }

    pub fn tiled_kernels(&self) -> bool {
        self.inner.tiled_kernels.get()
    }

    /// Chooses whether the subgroup kernels that have a texture variant (conv2d's `forward_tex`)
    /// pack their operands into textures first (on by default): lavapipe fetches a texel as one
    /// vectorized gather but loads storage-buffer elements lane by lane. Off, they read the
    /// buffers (`forward_sg`); the tests run both.
    pub fn set_texture_kernels(&self, on: bool) {
        self.inner.texture_kernels.set(on);
    }

    pub fn texture_kernels(&self) -> bool {
        self.inner.texture_kernels.get()
    }

    /// Chooses whether an activation (relu, relu6, leaky_relu, silu) recorded on the pending
    /// output of a kernel that can apply it before its store (the norms) runs inside that kernel
    /// where no gradient is tracked: inference saves a read and a write of the tensor. On by
    /// default (GEOSTEREO_FUSION=0 turns it off); the results are the same either way.
    pub fn set_epilogue_fusion(&self, on: bool) {
        self.inner.epilogue_fusion.set(on);
    }

    pub fn epilogue_fusion(&self) -> bool {
        self.inner.epilogue_fusion.get()
    }

    /// FLOPs (2 per multiply-add) of the conv2d, matmul and attention nodes recorded so far, the
    /// benchmark's work count for whole models. Backward kernels are not counted.
    pub fn flops(&self) -> f64 {
        self.inner.flops.get()
    }

    pub(crate) fn count_flops(&self, f: f64) {
        self.inner.flops.set(self.inner.flops.get() + f);
    }

    /// Queue submissions made so far (the executor makes one per realization).
    pub fn submissions(&self) -> u64 {
        self.inner.submissions.get()
    }

    /// Compute pipelines compiled so far (each shader variant once).
    pub fn pipelines_compiled(&self) -> usize {
        self.inner.pipelines.borrow().len()
    }

    /// Wall-clock seconds spent compiling those pipelines (included in the first run of each).
    pub fn pipeline_compile_seconds(&self) -> f64 {
        self.inner.pipelines.borrow().compile_seconds()
    }

    /// Blocks until all submitted work has finished.
    pub fn wait(&self) -> Result<()> {
        self.inner.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| Error::Device(format!("poll: {e}")))?;
        self.inner.check_errors()
    }
}

impl DeviceInner {
    /// Turns errors the driver reported since the last check into an `Error`.
    pub(crate) fn check_errors(&self) -> Result<()> {
        let mut errs = self.errors.lock().unwrap();
        if errs.is_empty() {
            return Ok(());
        }
        let msg = errs.join("; ");
        errs.clear();
        Err(Error::Device(msg))
    }

    pub(crate) fn fresh_id(&self) -> u64 {
        let id = self.next_id.get();
        self.next_id.set(id + 1);
        id
    }
}

fn compile_threads() -> usize {
    let cores = crate::parallel::cores().min(8);
    std::env::var("GEOSTEREO_COMPILE_THREADS").ok().and_then(|v| v.parse().ok()).unwrap_or(cores).max(1)
}

#[cfg(test)]
mod rank_tests {
    use super::rank_adapter;
    use wgpu::DeviceType::{Cpu, DiscreteGpu, IntegratedGpu};

    #[test]
    fn ranks_go_round_the_adapters_of_the_best_kind() {
        let two_gpus_and_lavapipe = [DiscreteGpu, DiscreteGpu, Cpu];
        let picks: Vec<usize> = (0..5).map(|r| rank_adapter(&two_gpus_and_lavapipe, r)).collect();
        assert_eq!(picks, [0, 1, 0, 1, 0]);
        assert_eq!(rank_adapter(&[IntegratedGpu, Cpu], 1), 0);
        assert_eq!(rank_adapter(&[Cpu], 3), 0);
    }
}
