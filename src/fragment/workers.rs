//! Helper threads kept for the deferred renderer (`deferred.rs`).
//!
//! Starting and joining a thread for every flush costs a few percent of a 512² frame
//! (doc/tuning.md); helpers started once and parked on a condition variable between flushes
//! are woken instead.
//!
//! [`run`] lends a borrowed closure to the helpers, so its lifetime is erased when it is
//! handed over; that is sound because `run` does not return, or unwind, before every helper
//! has reported that it finished with the closure (the wait is in a guard's `Drop`, and no
//! step of it can panic).
//!
//! [`spawn`] gives an owned task to one helper and returns at once (the deferred queue's
//! background batches, `deferred/overlap.rs`); the [`Detached`] handle keeps the task alive
//! and waits for the helper (in `wait`, or when dropped) before it lets go of it.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};

/// A borrowed task with its lifetime erased (see the module note).
#[derive(Clone, Copy)]
struct Task(*const (dyn Fn() + Sync + 'static));
// SAFETY: the pointee is `Sync` and outlives every use (see the module note).
unsafe impl Send for Task {}

#[derive(Default)]
struct Slot {
    task: Option<Task>,
    /// Set by the helper when it finished the task (`Some(panicked)`), cleared by `run`.
    done: Option<bool>,
}

/// The slot, its condition variable, and flags mirroring `task.is_some()` and
/// `done.is_some()` that the waits poll before they sleep (see [`SPIN`]).
struct Shared(Mutex<Slot>, Condvar, AtomicBool, AtomicBool);

struct Helper {
    shared: Arc<Shared>,
}

/// How long each side of a hand-over polls before it sleeps on the condition variable: a
/// helper for its next task after finishing one, the caller for a helper's result. Waking a
/// sleeping thread costs the scheduler's latency (tens of µs on the 2-vCPU VM), paid twice
/// per flush — a few percent of a 512² frame; a program that draws frames back to back
/// hands the next flush over within this time. Polling is bounded, so an idle program
/// stops using the CPU this long after its last flush.
const SPIN: Duration = Duration::from_micros(300);

/// Poll `ready` until it is set or [`SPIN`] has passed; whether it was set.
fn spin_until(ready: &AtomicBool) -> bool {
    let t0 = Instant::now();
    loop {
        for _ in 0..64 {
            if ready.load(Ordering::Acquire) {
                return true;
            }
            std::hint::spin_loop();
        }
        if t0.elapsed() >= SPIN {
            return ready.load(Ordering::Acquire);
        }
    }
}

fn lock(m: &Mutex<Slot>) -> MutexGuard<'_, Slot> {
    // A helper never panics while holding the lock; ignore poisoning rather than panic.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Helper {
    fn spawn() -> Option<Helper> {
        let shared = Arc::new(Shared(Mutex::new(Slot::default()), Condvar::new(), AtomicBool::new(false), AtomicBool::new(false)));
        let theirs = shared.clone();
        std::thread::Builder::new()
            .name("glemu-raster".into())
            .spawn(move || loop {
                let Shared(m, cv, has_task, done) = &*theirs;
                spin_until(has_task);
                let task = {
                    let mut s = lock(m);
                    loop {
                        if let Some(t) = s.task.take() {
                            has_task.store(false, Ordering::Relaxed);
                            break t;
                        }
                        s = cv.wait(s).unwrap_or_else(|e| e.into_inner());
                    }
                };
                // SAFETY: `run` keeps the closure alive until `done` is set below.
                let r = catch_unwind(AssertUnwindSafe(|| unsafe { (*task.0)() }));
                let mut s = lock(m);
                s.done = Some(r.is_err());
                done.store(true, Ordering::Release);
                cv.notify_all();
            })
            .ok()?;
        Some(Helper { shared })
    }

    fn start(&self, t: Task) {
        let Shared(m, cv, has_task, done) = &*self.shared;
        let mut s = lock(m);
        s.done = None;
        done.store(false, Ordering::Relaxed);
        s.task = Some(t);
        has_task.store(true, Ordering::Release);
        cv.notify_all();
    }

    /// Wait until the task given to `start` is finished; whether it panicked.
    fn wait(&self) -> bool {
        let Shared(m, cv, _, done) = &*self.shared;
        spin_until(done);
        let mut s = lock(m);
        loop {
            if let Some(p) = s.done.take() {
                return p;
            }
            s = cv.wait(s).unwrap_or_else(|e| e.into_inner());
        }
    }
}

/// Parked helpers (shared by every context in the process).
static IDLE: Mutex<Vec<Helper>> = Mutex::new(Vec::new());

/// Waits for the started helpers when dropped, also while unwinding.
struct Join<'a> {
    helpers: &'a [Helper],
    panicked: bool,
}

impl Join<'_> {
    /// Wait for every helper; whether one panicked.
    fn finish(&mut self) -> bool {
        for h in std::mem::take(&mut self.helpers) {
            self.panicked |= h.wait();
        }
        self.panicked
    }
}

impl Drop for Join<'_> {
    fn drop(&mut self) {
        self.finish();
    }
}

/// Run `f` on the calling thread and on up to `extra` helper threads at the same time;
/// returns when every one of them has returned. Fewer helpers run when threads cannot be
/// started. A panic in any of them is raised again here, after all have finished.
pub fn run(extra: usize, f: &(dyn Fn() + Sync)) {
    let mut helpers: Vec<Helper> = {
        let mut idle = IDLE.lock().unwrap_or_else(|e| e.into_inner());
        let keep = idle.len().saturating_sub(extra);
        idle.split_off(keep)
    };
    while helpers.len() < extra {
        match Helper::spawn() {
            Some(h) => helpers.push(h),
            None => break,
        }
    }
    // SAFETY: (lifetime erasure): `join` below waits for every helper before this function
    // returns or unwinds, so `f` outlives their use of it.
    let task = Task(unsafe { std::mem::transmute::<*const (dyn Fn() + Sync + '_), *const (dyn Fn() + Sync + 'static)>(f) });
    let mut join = Join { helpers: &helpers, panicked: false };
    for h in join.helpers {
        h.start(task);
    }
    let mine = catch_unwind(AssertUnwindSafe(f));
    let helper_panicked = join.finish();
    drop(join);
    IDLE.lock().unwrap_or_else(|e| e.into_inner()).extend(helpers);
    if let Err(p) = mine {
        resume_unwind(p);
    }
    if helper_panicked {
        panic!("a glemu render helper panicked");
    }
}

/// A task running on one helper thread, started by [`spawn`]. The helper is waited for
/// (and goes back to the pool) by [`Detached::wait`] or when the handle is dropped.
pub struct Detached {
    helper: Option<Helper>,
    /// The task, alive until the helper has finished with it (see `finish`).
    _task: Arc<dyn Fn() + Send + Sync>,
}

/// Run `f` once on a helper thread and return without waiting; None (and `f` not run)
/// when no thread can be started.
pub fn spawn(f: Arc<dyn Fn() + Send + Sync>) -> Option<Detached> {
    let parked = IDLE.lock().unwrap_or_else(|e| e.into_inner()).pop();
    let helper = parked.or_else(Helper::spawn)?;
    let p: *const (dyn Fn() + Send + Sync) = Arc::as_ptr(&f);
    // SAFETY: (lifetime erasure): the `Detached` below owns an `Arc` of the task and waits
    // for the helper before dropping it (`finish`, also run by `Drop`).
    let task = Task(unsafe { std::mem::transmute::<*const (dyn Fn() + Send + Sync + '_), *const (dyn Fn() + Sync + 'static)>(p) });
    helper.start(task);
    Some(Detached { helper: Some(helper), _task: f })
}

impl Detached {
    /// Wait for the task; whether it panicked.
    pub fn wait(mut self) -> bool {
        self.finish()
    }

    /// Whether the task has returned (then `wait` does not block).
    pub fn is_finished(&self) -> bool {
        self.helper.as_ref().is_none_or(|h| lock(&h.shared.0).done.is_some())
    }

    fn finish(&mut self) -> bool {
        let Some(h) = self.helper.take() else { return false };
        let panicked = h.wait();
        IDLE.lock().unwrap_or_else(|e| e.into_inner()).push(h);
        panicked
    }
}

impl Drop for Detached {
    fn drop(&mut self) {
        // Before the fields (the task) are dropped.
        self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicUsize;

    #[test]
    fn every_thread_runs_the_task_and_helpers_are_reused() {
        for round in 0..50 {
            let n = AtomicUsize::new(0);
            let extra = round % 3;
            run(extra, &|| {
                n.fetch_add(1, Ordering::Relaxed);
            });
            assert_eq!(n.load(Ordering::Relaxed), extra + 1, "round {round}");
        }
        // Helpers went back to the pool (other tests may hold some at the same time).
        assert!(!IDLE.lock().unwrap().is_empty());
    }

    #[test]
    fn a_spawned_task_runs_once_and_its_panic_is_reported() {
        let n = Arc::new(AtomicUsize::new(0));
        let m = n.clone();
        let d = spawn(Arc::new(move || {
            std::thread::sleep(std::time::Duration::from_millis(10));
            m.fetch_add(1, Ordering::SeqCst);
        }))
        .expect("a helper thread");
        assert!(!d.is_finished(), "still sleeping");
        std::thread::sleep(std::time::Duration::from_millis(50));
        assert!(d.is_finished(), "returned");
        assert!(!d.wait(), "no panic");
        assert_eq!(n.load(Ordering::SeqCst), 1, "ran once, finished before wait returned");
        let d = spawn(Arc::new(|| panic!("boom"))).expect("a helper thread");
        assert!(d.wait(), "the panic is reported");
        // Dropping the handle waits too.
        let k = n.clone();
        drop(spawn(Arc::new(move || {
            std::thread::sleep(std::time::Duration::from_millis(10));
            k.fetch_add(1, Ordering::SeqCst);
        })));
        assert_eq!(n.load(Ordering::SeqCst), 2);
    }

    #[test]
    fn a_panicking_helper_is_reported_after_all_finished() {
        let n = AtomicUsize::new(0);
        let first = AtomicUsize::new(0);
        let r = catch_unwind(AssertUnwindSafe(|| {
            run(1, &|| {
                // Exactly one of the two threads panics; the other counts.
                if first.fetch_add(1, Ordering::SeqCst) == 0 {
                    panic!("boom");
                }
                std::thread::sleep(std::time::Duration::from_millis(20));
                n.fetch_add(1, Ordering::SeqCst);
            })
        }));
        assert!(r.is_err(), "the panic is raised on the calling thread");
        assert_eq!(n.load(Ordering::SeqCst), 1, "the other thread finished first");
        // The pool still works.
        let m = AtomicUsize::new(0);
        run(1, &|| {
            m.fetch_add(1, Ordering::SeqCst);
        });
        assert_eq!(m.load(Ordering::SeqCst), 2);
    }
}
