//! Per-kernel GPU time from timestamp queries: when profiling is on, the executor puts each dispatch
//! in its own pass with begin/end timestamps and adds the elapsed time to the kernel's label. In
//! wall-clock mode it submits each dispatch alone and waits for it instead: slower, but true where
//! a driver writes timestamps before the work is done (lavapipe, once textures are bound).
//! Each dispatch also counts towards the scope its node was recorded in (`Device::scope`), and
//! towards every scope around that one, as `torch.profiler`'s `record_function` ranges do.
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
    /// Each scope path ("normal branch/U-Net") with the dispatches recorded inside it, its
    /// inner scopes' included, as a tree in the order the scopes first ran (a scope before the
    /// scopes inside it). Empty when nothing ran inside a scope.
    pub scopes: Vec<KernelTiming>,
}

/// Between a scope and the scope inside it in a scope path.
pub const SCOPE_SEPARATOR: char = '/';

impl Profile {
    pub fn total_ms(&self) -> f64 {
        self.kernels.iter().map(|k| k.total_ms).sum()
    }
}

#[derive(Default)]
pub(crate) struct Profiler {
    acc: HashMap<String, (u64, f64)>,
    /// Per scope path: (dispatches, ms, the order it first ran in).
    scopes: HashMap<String, (u64, f64, usize)>,
    /// Time each dispatch by the wall clock around its own submit and wait.
    pub(crate) wall: bool,
}

impl Profiler {
    pub(crate) fn wall_clock() -> Profiler {
        Profiler { wall: true, ..Default::default() }
    }

    /// One dispatch of kernel `label` that took `ms`, recorded in scope path `scope`.
    pub(crate) fn add(&mut self, label: &str, scope: Option<&str>, ms: f64) {
        let e = self.acc.entry(label.to_string()).or_insert((0, 0.0));
        e.0 += 1;
        e.1 += ms;
        if let Some(path) = scope {
            // The path and each scope around it: "a/b/c" counts to "a", "a/b" and "a/b/c".
            for (i, _) in path.match_indices(SCOPE_SEPARATOR).chain([(path.len(), "")]) {
                let next = self.scopes.len();
                let e = self.scopes.entry(path[..i].to_string()).or_insert((0, 0.0, next));
                e.0 += 1;
                e.1 += ms;
            }
        }
    }

    pub(crate) fn take(&mut self) -> Profile {
        let mut kernels: Vec<KernelTiming> =
            self.acc.drain().map(|(label, (calls, total_ms))| KernelTiming { label, calls, total_ms }).collect();
        kernels.sort_by(|a, b| b.total_ms.total_cmp(&a.total_ms));
        // A tree: each path sorts by the first-run orders of its prefixes ("a" < "a/x" < "b").
        let order = |path: &str| -> Vec<usize> {
            path.match_indices(SCOPE_SEPARATOR).map(|(i, _)| i).chain([path.len()]).map(|i| self.scopes[&path[..i]].2).collect()
        };
        let mut scopes: Vec<(Vec<usize>, KernelTiming)> = self
            .scopes
            .iter()
            .map(|(label, &(calls, total_ms, _))| (order(label), KernelTiming { label: label.clone(), calls, total_ms }))
            .collect();
        scopes.sort_by(|a, b| a.0.cmp(&b.0));
        self.scopes.clear();
        Profile { kernels, scopes: scopes.into_iter().map(|(_, s)| s).collect() }
    }
}

/// The profile's scopes as an indented table (one line each, `indent` before it and two spaces
/// per level, each scope's share of the profile's total), or "" without scopes.
pub fn scope_table(p: &Profile, indent: &str) -> String {
    let total = p.total_ms().max(1e-9);
    let mut out = String::new();
    if p.scopes.is_empty() {
        return out;
    }
    out += &format!("{indent}by scope (each includes the scopes inside it):\n");
    for s in &p.scopes {
        let depth = s.label.matches(SCOPE_SEPARATOR).count();
        let name = s.label.rsplit(SCOPE_SEPARATOR).next().unwrap_or(&s.label);
        let pad = 36usize.saturating_sub(2 * depth);
        out += &format!(
            "{indent}  {:w$}{name:<pad$} {:>5} calls {:>10.3} ms {:>5.1}%\n",
            "",
            s.calls,
            s.total_ms,
            100.0 * s.total_ms / total,
            w = 2 * depth
        );
    }
    out
}
