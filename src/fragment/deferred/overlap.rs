//! Background batches: rendering what was recorded while the caller records more.
//!
//! ## Why
//! The vertex work of a draw call (transform, lighting, clipping, triangle setup) runs on the
//! calling thread as it records spans. With everything rendered at the flush, the helper
//! thread idles during all of it: in the 8-pass antialiased 512² frame that is about 40 % of
//! the frame (perf: the calling thread 64 % of the samples, the helper 36 %). So at the end
//! of a draw call or glAccum that leaves enough recorded work ([`Queue::kick`]), the queue
//! hands it to a helper as a *batch* and goes on recording. At the next such point, if the
//! helper is still at work the caller simply records on (taking bands itself would delay
//! the recording, and with it the helper's next batch); once the helper has finished, the
//! caller takes the batch's unclaimed bands, if any (from the last band back,
//! `ClaimOrder`), and hands over what it recorded meanwhile. A flush finishes the batch in
//! flight, the caller taking unclaimed bands and waiting if it must, before it renders the
//! rest.
//!
//! ## Why the pixels do not change
//! Batches are rendered one after another (one is dispatched only when the previous one has
//! finished), each as a flush renders it: every band's entries in submission order, each
//! band by one thread. Every pixel therefore sees the same fragments in the same order with
//! the same arithmetic. The deferred tests compare 0, 1, 2 and 3 threads with batches in
//! flight.
//!
//! ## Ownership of the pixels
//! The framebuffer's pixel storage moves out of it ([`Framebuffer::take_pixels`]) into the
//! batch in flight and is put back when the batch has finished. Everything that reads or
//! writes pixels flushes the queue first (the invariant of the deferred queue), and the
//! flush finishes the batch, so nothing sees the storage while it is out; a mistake there
//! would find empty buffers (a panic the C boundary catches), not shared memory. The
//! batch's threads write band rows through pointers into that storage: each band is
//! claimed once (a flag per band), and bands are disjoint row ranges, so no element
//! is ever reachable from two threads; the storage is not touched otherwise until every
//! thread has finished with it (the helper waited for, the caller's part returned).

use super::{Band, ClaimOrder, Queue, Recorded, Scratch, Work};
#[cfg(doc)]
use super::PARALLEL_MIN_PIXELS;
use crate::fragment::workers;
use crate::framebuffer::{FbView, Framebuffer, Pixels};
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// Recorded work (estimated fragments, as [`Queue`] counts them) from which a batch is
/// handed to a helper: enough to keep it busy while the caller records the rest (the
/// measurements: doc/tuning.md).
pub(super) const OVERLAP_MIN_PIXELS: usize = 80_000;

/// Recording time (ns, since the last dispatch or flush) per estimated fragment below which
/// a batch stays queued: batches split the frame into passes that find the bands out of the
/// cache, which pays only while the caller is slow to record (doc/tuning.md).
pub(super) const OVERLAP_MIN_NS_PER_FRAGMENT: f64 = 0.25;

/// Start and length of one buffer of the storage in flight.
#[derive(Clone, Copy)]
struct RawBuf<T>(*mut T, usize);

impl<T> RawBuf<T> {
    fn of(v: &mut [T]) -> RawBuf<T> {
        RawBuf(v.as_mut_ptr(), v.len())
    }

    /// Elements `start .. start + n` (clipped to the buffer; empty past its end).
    ///
    /// # Safety
    /// The buffer is alive for `'a` and no other reference to these elements exists then.
    unsafe fn part<'a>(self, start: usize, n: usize) -> &'a mut [T] {
        if start >= self.1 {
            return &mut [];
        }
        // SAFETY: inside the buffer (start < len, n clipped); exclusive by the caller's promise.
        unsafe { std::slice::from_raw_parts_mut(self.0.add(start), n.min(self.1 - start)) }
    }
}

/// The storage of a batch in flight (see the module note).
struct Raw {
    color: RawBuf<u32>,
    depth: RawBuf<u32>,
    stencil: RawBuf<u8>,
    accum: RawBuf<f32>,
}

// SAFETY: the pointers are only turned into slices of disjoint bands, one thread per band
// (module note); the element types are plain data.
unsafe impl Send for Raw {}
// SAFETY: as for Send: each band's slices are used by one thread.
unsafe impl Sync for Raw {}

impl Raw {
    fn of(p: &mut Pixels) -> Raw {
        Raw { color: RawBuf::of(&mut p.color), depth: RawBuf::of(&mut p.depth), stencil: RawBuf::of(&mut p.stencil), accum: RawBuf::of(&mut p.accum) }
    }

    /// Band `b` (rows b·rows .. of a `w` × `h` buffer), as `Framebuffer::bands_mut` cuts it.
    ///
    /// # Safety
    /// Band `b` is held by one thread at a time and the storage outlives the view.
    unsafe fn band<'a>(&self, b: usize, rows: usize, w: usize, h: usize) -> FbView<'a> {
        let y0 = b * rows;
        let r = rows.min(h.saturating_sub(y0));
        let (s, n) = (y0 * w, r * w);
        // SAFETY: the caller's promise; bands do not overlap.
        unsafe {
            FbView {
                y0: y0 as u32,
                rows: r as u32,
                width: w as u32,
                color: self.color.part(s, n),
                // Wide colour buffers are never deferred (`Context::defers`).
                wide: &mut [],
                depth: self.depth.part(s, n),
                stencil: self.stencil.part(s, n),
                accum: self.accum.part(4 * s, 4 * n),
            }
        }
    }
}

/// What the threads of a batch share.
struct Shared {
    rec: Recorded,
    raw: Raw,
    rows: usize,
    width: usize,
    height: usize,
    /// The next band for the helper to claim (it goes from the first band on).
    next: AtomicUsize,
    /// Claimed bands: the helper takes them from the first, the caller from the last
    /// (`ClaimOrder`).
    claimed: Vec<AtomicBool>,
}

impl Shared {
    /// Render bands until none is left unclaimed (run by the helper, `from_last` false,
    /// and by the caller, true).
    fn work(&self, from_last: bool) {
        let work = Work { rec: &self.rec, rows: self.rows, width: self.width, fmt: None };
        let mut scratch: Option<Box<Scratch>> = None;
        let claim = |b: usize| self.claimed.get(b).filter(|c| !c.swap(true, Ordering::Relaxed)).map(|_| ());
        let mut mine = ClaimOrder::new(self.rec.bands.len(), from_last, &self.next);
        while let Some((b, ())) = mine.next(claim) {
            let scratch = scratch.get_or_insert_with(Scratch::new);
            // SAFETY: band b was claimed by this thread alone just now; the storage is kept
            // by the `InFlight` until every thread has finished (module note).
            let view = unsafe { self.raw.band(b, self.rows, self.width, self.height) };
            work.band(b, &mut Band { view, out: None }, scratch);
        }
    }
}

/// A batch rendering in the background, with the framebuffer's storage.
pub(super) struct InFlight {
    shared: Option<Arc<Shared>>,
    helper: Option<workers::Detached>,
    pixels: Option<Pixels>,
}

impl Drop for InFlight {
    fn drop(&mut self) {
        // The helper first: only then may the storage go.
        if let Some(h) = self.helper.take() {
            h.wait();
        }
    }
}

impl Queue {
    /// At the end of a draw call or glAccum: bound the queue's memory, and when enough work
    /// is recorded and a helper may be used, render it in the background (module note).
    pub fn kick(&mut self, fb: &mut Framebuffer) {
        if self.full() {
            self.flush(fb);
            return;
        }
        if self.threads < 2 || self.pixels < self.overlap_min || self.spans == 0 {
            return;
        }
        let recording_ns = self.recording_since.map_or(0, |t| t.elapsed().as_nanos()) as f64;
        if recording_ns < self.overlap_ns_per_fragment * self.pixels as f64 {
            return;
        }
        // While the helper works, record on: taking its bands here would delay the
        // recording, and with it the helper's next batch (module note). The tests wait
        // instead (`overlap_wait`), for batches back to back.
        if let Some(f) = &self.in_flight {
            if !self.overlap_wait && f.helper.as_ref().is_some_and(|h| !h.is_finished()) {
                return;
            }
        }
        self.finish_in_flight(fb);
        debug_assert_eq!((fb.width(), fb.height()), (self.width, self.height));
        let mut pixels = fb.take_pixels();
        let raw = Raw::of(&mut pixels);
        let rec = std::mem::replace(&mut self.rec, self.spare.take().unwrap_or_default());
        let claimed = (0..rec.bands.len()).map(|_| AtomicBool::new(false)).collect();
        let shared = Arc::new(Shared { rec, raw, rows: 1 << self.shift, width: self.width as usize, height: self.height as usize, next: AtomicUsize::new(0), claimed });
        let theirs = shared.clone();
        let helper = workers::spawn(Arc::new(move || theirs.work(false)));
        self.dispatched += 1;
        self.dispatched_pixels += self.pixels;
        self.spans = 0;
        self.pixels = 0;
        self.recording_since = None;
        let no_helper = helper.is_none();
        self.in_flight = Some(InFlight { shared: Some(shared), helper, pixels: Some(pixels) });
        if no_helper {
            // No thread could be started: render it now.
            self.finish_in_flight(fb);
        }
    }

    /// Help the batch in flight to its end, wait for its helper and put the storage back.
    /// A panic of either thread is raised again here, after the storage is back.
    pub(super) fn finish_in_flight(&mut self, fb: &mut Framebuffer) {
        let Some(mut f) = self.in_flight.take() else { return };
        let shared = f.shared.take().expect("a batch in flight has its shared state");
        let mine = catch_unwind(AssertUnwindSafe(|| shared.work(true)));
        let helper_panicked = f.helper.take().is_some_and(|h| h.wait());
        if let Some(p) = f.pixels.take() {
            fb.put_pixels(p);
        }
        // Every other reference went with the helper's task: keep the vectors for reuse.
        if let Ok(mut sh) = Arc::try_unwrap(shared) {
            sh.rec.clear();
            self.spare = Some(sh.rec);
        }
        if let Err(p) = mine {
            resume_unwind(p);
        }
        if helper_panicked {
            panic!("a glemu render helper panicked");
        }
    }
}
