//! Data-parallel training over MPI (`mpirun -n N geostereo train`, cargo feature `mpi`).
//!
//! Every rank holds the whole model and trains on its shard of each global batch (`batch` pairs:
//! rank r takes pairs r*b .. (r+1)*b of the step, b = batch / N). The gradients are summed once per
//! step in a fixed order: rank r gathers chunk r of every rank's gradients (an all-to-all), sums
//! them in rank order 0, 1, .., N-1, and an all-gather hands the sums back. Every rank so gets the
//! same bits whatever the timing or the MPI library's own reduction algorithm, and the sum is the
//! one a single process accumulating the same pairs in order computes (bit for bit when each rank
//! has one pair). Parameters and AdamW moments then stay identical on every rank; a checksum
//! compares them every `sync_check_every` steps.
//!
//! Failures stop the whole job within a bounded time: an error in a rank's step is exchanged
//! before the gradients and rank 0 reports it; a crashed rank makes mpirun end the job; a rank that
//! waits longer than `dist_timeout` seconds for the others exits with an error (mpirun then stops
//! the rest). Without the feature, or outside mpirun, `Comm::single()` makes every collective a
//! no-op.
use crate::error::{Error, Result};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The process group of a training run: this process's rank among `size`.
pub struct Comm {
    rank: usize,
    size: usize,
    local_rank: usize,
    watch: Arc<Watch>,
    /// The gradient all-reduces so far: seconds inside them and bytes this rank sent.
    reduced: std::cell::Cell<(f64, u64)>,
    #[cfg(feature = "mpi")]
    mpi: Option<Mpi>,
}

#[cfg(feature = "mpi")]
struct Mpi {
    world: mpi::topology::SimpleCommunicator,
    // Finalizes MPI when the communicator is dropped (declared after `world`, so dropped last).
    _universe: mpi::environment::Universe,
}

/// Environment variables by which MPI launchers (Open MPI, MPICH / Hydra, PMIx, Slurm) tell a
/// process its world size.
const LAUNCHER_SIZE_VARS: [&str; 4] = ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_NTASKS"];

fn launched_size() -> Option<usize> {
    LAUNCHER_SIZE_VARS.iter().find_map(|v| std::env::var(v).ok()?.parse().ok())
}

fn dist_err(msg: impl Into<String>) -> Error {
    Error::Distributed(msg.into())
}

impl Comm {
    /// One process: every collective is the identity.
    pub fn single() -> Comm {
        Comm {
            rank: 0,
            size: 1,
            local_rank: 0,
            watch: Arc::new(Watch::default()),
            reduced: Default::default(),
            #[cfg(feature = "mpi")]
            mpi: None,
        }
    }

    /// MPI's world when this process was started by an MPI launcher (mpirun, srun) with more than
    /// one rank, else `single()`. A build without the `mpi` feature refuses to run as one of
    /// several ranks (they would all train alone and write the same files).
    pub fn from_env() -> Result<Comm> {
        match launched_size() {
            Some(n) if n > 1 => Self::mpi_world(n),
            _ => Ok(Self::single()),
        }
    }

    #[cfg(not(feature = "mpi"))]
    fn mpi_world(n: usize) -> Result<Comm> {
        Err(dist_err(format!(
            "started as one of {n} MPI ranks, but this build has no MPI support: rebuild with `cargo build --release --features mpi`"
        )))
    }

    #[cfg(feature = "mpi")]
    fn mpi_world(_: usize) -> Result<Comm> {
        use mpi::traits::*;
        let universe = mpi::initialize().ok_or_else(|| dist_err("MPI was already initialized"))?;
        let world = universe.world();
        let (rank, size) = (world.rank() as usize, world.size() as usize);
        // The ranks sharing this node (MPI-3's shared-memory split), numbered by world rank.
        let local_rank = world.split_shared(world.rank()).rank() as usize;
        let mpi = Some(Mpi { world, _universe: universe });
        let comm = Comm { rank, size, local_rank, watch: Arc::new(Watch::default()), reduced: Default::default(), mpi };
        comm.watch.start(rank);
        Ok(comm)
    }

    pub fn rank(&self) -> usize {
        self.rank
    }
    pub fn size(&self) -> usize {
        self.size
    }
    /// This rank's index among the ranks on its node: which adapter it uses.
    pub fn local_rank(&self) -> usize {
        self.local_rank
    }
    /// Rank 0 writes the logs, checkpoints and the model folder.
    pub fn is_root(&self) -> bool {
        self.rank == 0
    }

    /// A rank that waits longer than this inside a collective ends the job.
    pub fn set_timeout(&self, t: Duration) {
        self.watch.timeout_ms.store(t.as_millis() as u64, Ordering::Relaxed);
    }

    /// This rank's pairs of a global batch: [lo, hi) within the step.
    pub fn shard(&self, batch: usize) -> Result<(usize, usize)> {
        if batch == 0 || !batch.is_multiple_of(self.size) {
            return Err(dist_err(format!("the global batch ({batch}) must be a positive multiple of the number of ranks ({})", self.size)));
        }
        let b = batch / self.size;
        Ok((self.rank * b, (self.rank + 1) * b))
    }

    /// Element-wise sum over the ranks in rank order (see the module comment); every rank ends
    /// with the same values.
    pub fn all_reduce_sum(&self, data: &mut [f32], what: &str) -> Result<()> {
        let t0 = Instant::now();
        self.watched(what, || self.ordered_sum(data))?;
        // Each rank sends (N - 1) / N of the buffer in the all-to-all and again in the all-gather.
        let sent = 2 * (self.size as u64 - 1) * (4 * data.len() as u64) / self.size as u64;
        let (secs, bytes) = self.reduced.get();
        self.reduced.set((secs + t0.elapsed().as_secs_f64(), bytes + sent));
        Ok(())
    }

    /// Seconds spent in `all_reduce_sum` and bytes this rank sent there, since the start.
    pub fn reduced(&self) -> (f64, u64) {
        self.reduced.get()
    }

    /// Every rank's `value`, by rank.
    pub fn all_gather_u64(&self, value: u64, what: &str) -> Result<Vec<u64>> {
        self.watched(what, || self.gather_u64(value))
    }

    /// Exchanges every rank's outcome of a step (before the gradients): Ok on every rank, or an
    /// error naming each failed rank and its message, the same on every rank.
    pub fn agree(&self, outcome: Result<()>, step: usize) -> Result<()> {
        if self.size == 1 {
            return outcome;
        }
        let mine = outcome.as_ref().err().map(|e| e.to_string());
        let mut flags = vec![0f32; self.size];
        flags[self.rank] = mine.is_some() as u8 as f32;
        // Not counted in `reduced`: that is the gradients' sum (this one absorbs the wait for the
        // slowest rank).
        self.watched(&format!("the outcome of step {step}"), || self.ordered_sum(&mut flags))?;
        if flags.iter().all(|&f| f == 0.0) {
            return Ok(());
        }
        let msgs = self.watched("the error messages", || self.gather_text(mine.as_deref().unwrap_or("")))?;
        let failed: Vec<String> = msgs
            .iter()
            .enumerate()
            .filter(|(r, _)| flags[*r] != 0.0)
            .map(|(r, m)| format!("rank {r} failed at step {step}: {m}"))
            .collect();
        Err(dist_err(failed.join("; ")))
    }

    /// Waits for every rank (unwatched: the others may validate or write checkpoints meanwhile).
    pub fn barrier(&self) {
        #[cfg(feature = "mpi")]
        if let Some(m) = &self.mpi {
            use mpi::traits::*;
            m.world.barrier();
        }
    }

    /// Ends every rank of the job now (after an error this rank cannot report collectively).
    pub fn abort(&self, code: i32) {
        #[cfg(feature = "mpi")]
        if let Some(m) = &self.mpi {
            use mpi::traits::*;
            m.world.abort(code);
        }
        let _ = code;
    }

    fn watched<T>(&self, what: &str, f: impl FnOnce() -> T) -> T {
        if self.size == 1 {
            return f();
        }
        self.watch.enter(what);
        let r = f();
        self.watch.leave();
        r
    }

    #[cfg(not(feature = "mpi"))]
    fn ordered_sum(&self, _: &mut [f32]) -> Result<()> {
        Ok(())
    }
    #[cfg(not(feature = "mpi"))]
    fn gather_u64(&self, value: u64) -> Result<Vec<u64>> {
        Ok(vec![value])
    }
    #[cfg(not(feature = "mpi"))]
    fn gather_text(&self, s: &str) -> Result<Vec<String>> {
        Ok(vec![s.to_string()])
    }

    #[cfg(feature = "mpi")]
    fn ordered_sum(&self, data: &mut [f32]) -> Result<()> {
        use mpi::datatype::{Partition, PartitionMut};
        use mpi::traits::*;
        let Some(m) = &self.mpi else { return Ok(()) };
        let n = self.size;
        // MPI counts are i32: long buffers go in segments.
        let seg = (1usize << 28) * n;
        for part in data.chunks_mut(seg) {
            let len = part.len();
            let bound = |r: usize| len * r / n;
            let counts: Vec<i32> = (0..n).map(|r| (bound(r + 1) - bound(r)) as i32).collect();
            let displs: Vec<i32> = (0..n).map(|r| bound(r) as i32).collect();
            let mine = counts[self.rank] as usize;
            let mut chunks = vec![0f32; mine * n];
            {
                let send = Partition::new(&part[..], &counts[..], &displs[..]);
                let (rc, rd): (Vec<i32>, Vec<i32>) = (0..n).map(|k| (mine as i32, (k * mine) as i32)).unzip();
                let mut recv = PartitionMut::new(&mut chunks[..], rc, rd);
                m.world.all_to_all_varcount_into(&send, &mut recv);
            }
            let mut sum = chunks[..mine].to_vec();
            for k in 1..n {
                for (s, v) in sum.iter_mut().zip(&chunks[k * mine..(k + 1) * mine]) {
                    *s += v;
                }
            }
            let mut recv = PartitionMut::new(part, &counts[..], &displs[..]);
            m.world.all_gather_varcount_into(&sum[..], &mut recv);
        }
        Ok(())
    }

    #[cfg(feature = "mpi")]
    fn gather_u64(&self, value: u64) -> Result<Vec<u64>> {
        use mpi::traits::*;
        let Some(m) = &self.mpi else { return Ok(vec![value]) };
        let mut all = vec![0u64; self.size];
        m.world.all_gather_into(&value, &mut all[..]);
        Ok(all)
    }

    #[cfg(feature = "mpi")]
    fn gather_text(&self, s: &str) -> Result<Vec<String>> {
        use mpi::traits::*;
        const LEN: usize = 1024;
        let Some(m) = &self.mpi else { return Ok(vec![s.to_string()]) };
        let mut mine = [0u8; LEN];
        let bytes = &s.as_bytes()[..s.len().min(LEN)];
        mine[..bytes.len()].copy_from_slice(bytes);
        let mut all = vec![0u8; LEN * self.size];
        m.world.all_gather_into(&mine[..], &mut all[..]);
        Ok(all.chunks(LEN).map(|c| String::from_utf8_lossy(c).trim_end_matches('\0').to_string()).collect())
    }
}

/// The watchdog of the collectives: a rank inside one for longer than the timeout ends the
/// process (and so the job) with an error naming what it waited for.
struct Watch {
    timeout_ms: AtomicU64,
    since: Mutex<Option<(Instant, String)>>,
}

impl Default for Watch {
    fn default() -> Watch {
        // The training config's dist_timeout replaces this (`Comm::set_timeout`).
        Watch { timeout_ms: AtomicU64::new(900_000), since: Mutex::new(None) }
    }
}

impl Watch {
    #[cfg(feature = "mpi")]
    fn start(self: &Arc<Self>, rank: usize) {
        let w = self.clone();
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(200));
            let timeout = Duration::from_millis(w.timeout_ms.load(Ordering::Relaxed));
            if let Some((t0, what)) = w.since.lock().unwrap().as_ref() {
                if t0.elapsed() > timeout {
                    eprintln!(
                        "error: distributed training: rank {rank} waited {:.0} s for the other ranks in {what} \
                         (a rank stopped or hangs; dist_timeout is {:.0} s): ending the job",
                        t0.elapsed().as_secs_f64(),
                        timeout.as_secs_f64()
                    );
                    std::process::exit(3);
                }
            }
        });
    }

    fn enter(&self, what: &str) {
        *self.since.lock().unwrap() = Some((Instant::now(), what.to_string()));
    }

    fn leave(&self) {
        *self.since.lock().unwrap() = None;
    }
}

/// FNV-1a over the bits of `values`, chained from `h` (the checksum of the replicated state).
pub fn fnv1a(mut h: u64, values: &[f32]) -> u64 {
    for v in values {
        for b in v.to_bits().to_le_bytes() {
            h = (h ^ b as u64).wrapping_mul(0x100_0000_01b3);
        }
    }
    h
}

pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// Test hook: `GEOSTEREO_FAULT=rank:step:kind` makes `rank` fail at `step` with kind `error` (an
/// error in its step), `abort` (the process dies) or `hang` (it stops answering).
pub fn injected_fault(rank: usize, step: usize) -> Result<()> {
    let Ok(spec) = std::env::var("GEOSTEREO_FAULT") else { return Ok(()) };
    let parts: Vec<&str> = spec.split(':').collect();
    let (Some(r), Some(s), Some(kind)) = (parts.first(), parts.get(1), parts.get(2)) else {
        return Err(dist_err(format!("GEOSTEREO_FAULT={spec}: expected rank:step:error|abort|hang")));
    };
    if r.parse() != Ok(rank) || s.parse() != Ok(step) {
        return Ok(());
    }
    match *kind {
        "error" => Err(Error::Argument { op: "GEOSTEREO_FAULT".into(), msg: "injected fault".into() }),
        "abort" => std::process::abort(),
        "hang" => loop {
            std::thread::sleep(Duration::from_secs(3600));
        },
        _ => Err(dist_err(format!("GEOSTEREO_FAULT={spec}: the kind must be error, abort or hang"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_single_process_shards_the_whole_batch_and_reduces_to_itself() {
        let c = Comm::single();
        assert_eq!(c.shard(3).unwrap(), (0, 3));
        assert!(c.shard(0).is_err());
        let mut v = vec![1.5, -2.0];
        c.all_reduce_sum(&mut v, "test").unwrap();
        assert_eq!(v, [1.5, -2.0]);
        assert_eq!(c.all_gather_u64(7, "test").unwrap(), [7]);
        assert!(c.agree(Err(dist_err("x")), 0).is_err());
    }

    #[cfg(not(feature = "mpi"))]
    #[test]
    fn a_build_without_mpi_refuses_to_run_as_one_of_several_ranks() {
        match Comm::mpi_world(2) {
            Err(Error::Distributed(m)) => assert!(m.contains("one of 2 MPI ranks") && m.contains("--features mpi"), "{m}"),
            other => panic!("{:?}", other.map(|c| c.size())),
        }
    }

    #[test]
    fn the_checksum_sees_every_bit() {
        let a = fnv1a(FNV_OFFSET, &[1.0, 2.0]);
        assert_ne!(a, fnv1a(FNV_OFFSET, &[2.0, 1.0]));
        assert_ne!(a, fnv1a(FNV_OFFSET, &[1.0, f32::from_bits(2.0f32.to_bits() ^ 1)]));
        assert_eq!(a, fnv1a(fnv1a(FNV_OFFSET, &[1.0]), &[2.0]));
    }
}
