//! Per-kernel GPU time from timestamp queries: when profiling is on, the executor puts each dispatch
//! in its own pass with begin/end timestamps and adds the elapsed time to the kernel's label. In
//! wall-clock mode it submits each dispatch alone and waits for it instead: slower, but true where
//! a driver writes timestamps before the work is done (lavapipe, once textures are bound).
use std::collections::HashMap;

#[derive(Debug, Clone, Default)]
pub struct KernelTiming {
    pub label: String,
    pub calls: u64,
    pub total_ms: f64,
}

#[derive(Debug, Clone, Default)]
pub struct Profile {
    /// Sorted by total time, largest first.
    pub kernels: Vec<KernelTiming>,
}

impl Profile {
    pub fn total_ms(&self) -> f64 {
        self.kernels.iter().map(|k| k.total_ms).sum()
    }
}

#[derive(Default)]
pub(crate) struct Profiler {
    acc: HashMap<String, (u64, f64)>,
    /// Time each dispatch by the wall clock around its own submit and wait.
    pub(crate) wall: bool,
}

impl Profiler {
    pub(crate) fn wall_clock() -> Profiler {
        Profiler { wall: true, ..Default::default() }
    }

    pub(crate) fn add(&mut self, label: &str, ms: f64) {
        let e = self.acc.entry(label.to_string()).or_insert((0, 0.0));
        e.0 += 1;
        e.1 += ms;
    }

    pub(crate) fn take(&mut self) -> Profile {
        let mut kernels: Vec<KernelTiming> =
            self.acc.drain().map(|(label, (calls, total_ms))| KernelTiming { label, calls, total_ms }).collect();
        kernels.sort_by(|a, b| b.total_ms.partial_cmp(&a.total_ms).unwrap());
        Profile { kernels }
    }
}
