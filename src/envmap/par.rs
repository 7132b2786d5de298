//! Splitting independent per-texel work over the machine's cores (std::thread::scope).

/// `f(0..n)` in order, computed on up to `available_parallelism()` threads (at most 8), each
/// taking one contiguous range. Work below `min_per_thread` items stays on this thread.
pub(crate) fn par_map<T: Send>(n: usize, min_per_thread: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get()).min(8);
    let threads = cores.min(n / min_per_thread.max(1)).max(1);
    if threads == 1 {
        return (0..n).map(f).collect();
    }
    let chunk = n.div_ceil(threads);
    let f = &f;
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|k| s.spawn(move || (k * chunk..((k + 1) * chunk).min(n)).map(f).collect::<Vec<T>>()))
            .collect();
        // A panic in a worker is re-raised here (the C boundary catches it).
        handles.into_iter().flat_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    })
}
