//! `in_parallel`: a few independent jobs of the host (pipeline compiles, output files) over
//! scoped threads, so that a process does not run them one after another on one core.
use std::sync::atomic::{AtomicUsize, Ordering};

/// `f` of each item, results in the items' order, over up to `threads` scoped threads. Each
/// thread takes the next item not yet taken, so that a few long jobs do not wait behind one
/// thread's share of short ones.
pub(crate) fn in_parallel<T: Sync, R: Send>(items: &[T], threads: usize, f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = threads.min(items.len()).max(1);
    let next = AtomicUsize::new(0);
    let mut all: Vec<(usize, R)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                let (f, next) = (&f, &next);
                s.spawn(move || {
                    let mut done = Vec::new();
                    loop {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        let Some(x) = items.get(i) else { break done };
                        done.push((i, f(x)));
                    }
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    });
    all.sort_by_key(|(i, _)| *i);
    all.into_iter().map(|(_, r)| r).collect()
}

/// The host's cores, at least 1.
pub(crate) fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

#[cfg(test)]
mod tests {
    use super::in_parallel;

    /// Every item runs once, the results come back in the items' order, whatever the threads.
    #[test]
    fn results_keep_the_items_order() {
        let items: Vec<u64> = (0..37).collect();
        for threads in [0, 1, 2, 5, 64] {
            let runs = std::sync::atomic::AtomicUsize::new(0);
            let got = in_parallel(&items, threads, |x| {
                runs.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                // Uneven jobs, so that the threads finish out of order.
                std::thread::sleep(std::time::Duration::from_micros(if x % 7 == 0 { 500 } else { 10 }));
                x * x
            });
            assert_eq!(got, items.iter().map(|x| x * x).collect::<Vec<_>>(), "{threads} threads");
            assert_eq!(runs.into_inner(), items.len(), "{threads} threads");
        }
        assert!(in_parallel(&[] as &[u8], 4, |x| *x).is_empty());
    }
}
