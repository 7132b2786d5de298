//! Deferred fragment work: spans are recorded as primitives are rasterized and rendered
//! later, band by band, on one or more threads.
//!
//! ## Why
//! Fragments are cheap; reaching the depth and colour buffers is not: a 1024² frame's
//! buffers are 8 MB, and consecutive spans of a triangle are a whole row apart, which the
//! hardware prefetchers do not follow. Rendering the frame in bands of rows keeps one
//! band's depth and colour (a few hundred KB) in the core's cache while every primitive
//! touching it is drawn, and bands are independent, so two cores can share them.
//!
//! ## Why the pixels do not change
//! A band is rendered by one thread, and within it the spans run in submission order, each
//! with the fragment path (GL state) of its draw call and the planes its primitive had. Every
//! pixel therefore sees the same fragments in the same order, with the same arithmetic, as
//! when each span is rendered the moment it is produced; only the order *between* pixels
//! changes, and no fragment op reads another pixel. `GLEMU_THREADS=0` (or
//! [`Queue::set_threads`]`(0)`) renders immediately, and the tests compare 0, 1 and 2 threads.
//!
//! glClear's colour, depth and stencil fills join the queue the same way (one entry in each
//! band they reach), so a frame's clear, its primitives and the copy to the client buffer
//! ([`Queue::flush_with`]) happen band by band while the band is in the cache.
//!
//! ## When
//! The queue is flushed before anything else touches the framebuffer: every command that
//! is not known to leave the pixels alone (`Cmd::needs_framebuffer`: accumulation, …), pixel
//! reads, the copy to the client buffer, resizing and the framebuffer accessors, reading an
//! occlusion query's result (its counter is complete only then); and when it grows large. Work below [`PARALLEL_MIN_PIXELS`] fragments is rendered on the calling
//! thread only: starting a thread costs more.
//!
//! With two or more threads, what a draw call or glAccum leaves recorded is also handed to
//! a helper as a background batch while the caller records the next ones (`overlap.rs`):
//! the vertex work of one draw call then runs alongside the fragment work of the previous
//! ones, in the same band order — when the caller records slowly enough for that to pay
//! (each batch is one more pass over the bands).
//!
//! Because a band's entries run in order, a triangle whose every fragment would fail the
//! depth test against what the band already holds can be skipped whole (`hiz.rs`). A
//! triangle kept as edges is walked row by row in the band; constant-colour ones and the
//! common opaque textured ones go through a whole-triangle function instead of the span
//! stages (simd/avx512/flat.rs and tex_poly.rs, at the AVX-512 level).

use super::clear::{self, ClearOp};
use crate::accum::RowOp;
use crate::raster::ClipRect;
use super::stages::Chunk;
use super::workers;
use super::FragmentPath;
use crate::framebuffer::{export_block, ClientFormat, FbView, Framebuffer};
use crate::raster::edge::{self, Edge};
use crate::raster::{var, Plane, Planes, SpanSink, MAX_VARYINGS};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

mod hiz;
mod overlap;
use overlap::InFlight;

/// Fragments (estimated: clears count a tenth per pixel, triangles half their bounding box)
/// below which a flush stays on the calling thread, where handing work over costs more than
/// it saves (doc/tuning.md).
pub const PARALLEL_MIN_PIXELS: usize = 100_000;

/// Largest number of threads used.
pub const MAX_THREADS: usize = 8;

/// Queue limits: flushed at the end of a draw call once it holds this many spans.
const MAX_SPANS: usize = 1 << 20;

/// The thread count when `GLEMU_THREADS` is not set: the machine's parallelism (capped).
fn default_threads() -> usize {
    static T: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *T.get_or_init(|| {
        match std::env::var("GLEMU_THREADS").ok().and_then(|v| v.trim().parse::<usize>().ok()) {
            Some(n) => n.min(MAX_THREADS),
            None => std::thread::available_parallelism().map_or(1, |n| n.get()).min(MAX_THREADS),
        }
    })
}

/// log2 of the rows per band for a framebuffer `width` pixels wide: a power of two near
/// 16 384 / width rows, i.e. about 128 KB of depth + colour per band (a fraction of the
/// core's L2, and enough bands for two threads to share the work evenly).
fn band_shift(width: u32) -> u32 {
    (16_384 / width.max(1)).clamp(4, 256).ilog2()
}

/// Triangle parts skipped by the coarse depth test (for the tests).
#[cfg(test)]
pub(crate) static HIZ_SKIPS: AtomicUsize = AtomicUsize::new(0);

/// `SpanRec::prim` of a clear: this bit, and the index of the [`ClearOp`].
const CLEAR: u32 = 1 << 31;
/// `SpanRec::prim` of a triangle kept as edges: this bit, and the index of the [`Poly`].
const EDGES: u32 = 1 << 30;
/// `SpanRec::prim` of a glAccum operation: this bit, and the index into `Queue::accums`.
const ACCUM: u32 = 1 << 29;

/// A triangle recorded as its edges (rasterized by the band's thread, rows of the band only).
struct Poly {
    edges: [Edge; 3],
    bounds: (i32, i32, i32, i32),
    prim: u32,
}

/// One recorded span: pixels x0..x1 of row y, of primitive `prim` (or a clear, see [`CLEAR`]).
#[derive(Clone, Copy)]
struct SpanRec {
    y: i32,
    x0: i32,
    x1: i32,
    prim: u32,
}

/// A primitive's planes and the fragment path of its draw call. The planes are stored
/// compactly in [`Recorded::planes`]: depth, 1/w and the varyings up to the last one that
/// is not all zero (`n` of them; the rest of a [`Planes`] is zeros, and comes back as
/// zeros — [`Recorded::load_planes`] rebuilds the very same struct). A full `Planes` is
/// 30 planes (360 bytes); a lit, flat-shaded triangle needs 11, and copying and later
/// reading a few hundred bytes per triangle was a measurable part of small-triangle frames.
struct Prim {
    /// Index of its depth plane in `Recorded::planes`.
    at: u32,
    /// Varying planes stored.
    n: u8,
    n_var: u8,
    front_facing: bool,
    path: u32,
    /// The triangle's colour when provably constant (`FragmentPath::flat_color`).
    flat: Option<u32>,
}

/// What a queue records between flushes: moved as a whole to a background batch
/// (`overlap.rs`), and its emptied vectors reused.
#[derive(Default)]
pub(super) struct Recorded {
    paths: Vec<FragmentPath>,
    prims: Vec<Prim>,
    clears: Vec<ClearOp>,
    /// glAccum operations and their rectangles (`crate::accum::RowOp`).
    accums: Vec<(RowOp, ClipRect)>,
    polys: Vec<Poly>,
    /// Every primitive's planes (see [`Prim`]).
    planes: Vec<Plane>,
    /// Spans by band, each in submission order.
    bands: Vec<Vec<SpanRec>>,
}

impl Recorded {
    /// Empty every vector, keeping the allocations and the band count.
    pub(super) fn clear(&mut self) {
        for b in &mut self.bands {
            b.clear();
        }
        self.paths.clear();
        self.prims.clear();
        self.clears.clear();
        self.accums.clear();
        self.polys.clear();
        self.planes.clear();
    }

    /// Record primitive `planes` for `path`.
    fn push_prim(&mut self, planes: &Planes, path: u32) {
        let n_var = planes.n_var.min(MAX_VARYINGS);
        // Trailing all-zero varyings (bit for bit: −0.0 is kept) are not stored.
        let zero = |p: &Plane| p.a.to_bits() | p.b.to_bits() | p.c.to_bits() == 0;
        let n = planes.var.iter().rposition(|p| !zero(p)).map_or(0, |i| i + 1);
        let at = self.planes.len() as u32;
        self.planes.push(planes.z);
        self.planes.push(planes.inv_w);
        self.planes.extend_from_slice(&planes.var[..n]);
        self.prims.push(Prim { at, n: n as u8, n_var: n_var as u8, front_facing: planes.front_facing, path, flat: None });
    }

    /// Primitive `i`'s planes as stored: depth, 1/w, then its first varyings (the rest
    /// are zero; see [`Prim`]).
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))] // read by the x86-64 levels
    pub(super) fn compact_planes(&self, i: usize) -> &[Plane] {
        self.prims.get(i).and_then(|p| self.planes.get(p.at as usize..p.at as usize + 2 + p.n as usize)).unwrap_or(&[])
    }

    /// Primitive `i`'s planes into `out`, whose varyings past `*loaded` were left as they
    /// were by the last call (`*loaded` counts the varyings that may be nonzero): the same
    /// struct as recorded.
    fn load_planes(&self, i: usize, out: &mut Planes, loaded: &mut usize) {
        let p = &self.prims[i];
        let (at, n) = (p.at as usize, p.n as usize);
        let src = &self.planes[at..at + 2 + n];
        out.z = src[0];
        out.inv_w = src[1];
        out.var[..n].copy_from_slice(&src[2..]);
        if *loaded > n {
            out.var[n..*loaded].fill(Plane::default());
        }
        *loaded = n;
        out.n_var = p.n_var as usize;
        out.front_facing = p.front_facing;
    }
}

/// The deferred spans of the framebuffer (see the module note).
pub struct Queue {
    threads: usize,
    /// What was recorded since the last flush or background dispatch.
    rec: Recorded,
    /// The vectors of the last finished background batch, emptied, for the next dispatch.
    spare: Option<Recorded>,
    /// The batch rendering in the background, if any (`overlap.rs`).
    in_flight: Option<InFlight>,
    /// Background batches dispatched since the last flush (for the tests).
    pub(super) dispatched: usize,
    /// Fragments (estimated) dispatched to the background since the last flush.
    pub(super) dispatched_pixels: usize,
    /// Recorded work from which a background batch is dispatched (`overlap.rs`; the tests
    /// lower it to get several batches out of a small scene).
    pub(super) overlap_min: usize,
    /// Whether a kick waits for an unfinished batch instead of recording on (the tests
    /// set it to get batches back to back deterministically).
    pub(super) overlap_wait: bool,
    /// Recording time per estimated fragment a batch needs (`overlap.rs`; 0 in the tests,
    /// whose batches must not depend on the machine's speed).
    pub(super) overlap_ns_per_fragment: f64,
    /// Rows per band: 1 << shift.
    shift: u32,
    width: u32,
    height: u32,
    spans: usize,
    pixels: usize,
    /// When the first entry since the last flush or dispatch was recorded (`overlap.rs`).
    pub(super) recording_since: Option<std::time::Instant>,
}

impl Default for Queue {
    fn default() -> Self {
        Queue {
            threads: default_threads(),
            rec: Recorded::default(),
            spare: None,
            in_flight: None,
            dispatched: 0,
            dispatched_pixels: 0,
            overlap_min: overlap::OVERLAP_MIN_PIXELS,
            overlap_wait: false,
            overlap_ns_per_fragment: overlap::OVERLAP_MIN_NS_PER_FRAGMENT,
            shift: 0,
            width: 0,
            height: 0,
            spans: 0,
            pixels: 0,
            recording_since: None,
        }
    }
}

impl Queue {
    /// Whether spans are recorded (threads ≥ 1) or rendered when produced (0).
    pub fn deferring(&self) -> bool {
        self.threads > 0
    }
    /// Change the thread count (the caller flushes first).
    pub fn set_threads(&mut self, threads: usize) {
        debug_assert!(self.spans == 0);
        self.threads = threads.min(MAX_THREADS);
    }
    /// Nothing recorded and nothing rendering in the background.
    pub fn is_empty(&self) -> bool {
        self.spans == 0 && self.in_flight.is_none()
    }
    /// Whether the queue should be flushed now to bound its memory.
    pub fn full(&self) -> bool {
        self.spans >= MAX_SPANS
    }

    /// Start recording a draw call's spans, drawn with `path` into a `w` × `h` framebuffer.
    pub fn begin_batch(&mut self, path: &FragmentPath, w: u32, h: u32) {
        self.begin(w, h);
        if !self.rec.paths.last().is_some_and(|p| p.same_as(path)) {
            self.rec.paths.push(path.clone());
        }
    }

    /// Set the bands up for a `w` × `h` framebuffer when the queue is empty.
    fn begin(&mut self, w: u32, h: u32) {
        if self.spans == 0 {
            if self.recording_since.is_none() {
                self.recording_since = Some(std::time::Instant::now());
            }
            self.rec.clear();
            if (w, h) != (self.width, self.height) {
                self.width = w;
                self.height = h;
                self.shift = band_shift(w);
            }
            // The band count of this size (a reused `spare` may come from another size).
            let n = h.div_ceil(1 << self.shift) as usize;
            if self.rec.bands.len() != n {
                self.rec.bands.clear();
                self.rec.bands.resize_with(n, Vec::new);
            }
        }
        debug_assert_eq!((w, h), (self.width, self.height), "resizing flushes the queue");
    }

    /// Record a clear of a `w` × `h` framebuffer: one entry in every band it reaches.
    pub fn record_clear(&mut self, op: ClearOp, w: u32, h: u32) {
        let rect = op.rect;
        let id = CLEAR | self.rec.clears.len() as u32;
        // A fill costs about a tenth of a fragment per pixel.
        if self.record_rect(rect, id, 10, w, h) {
            self.rec.clears.push(op);
        }
    }

    /// Record a glAccum operation over `rect` of a `w` × `h` framebuffer: one entry in every
    /// band it reaches, run in order with that band's spans and clears.
    pub fn record_accum(&mut self, op: RowOp, rect: ClipRect, w: u32, h: u32) {
        let id = ACCUM | self.rec.accums.len() as u32;
        // A pass over 16–20 bytes per pixel costs about a third of a fragment.
        if self.record_rect(rect, id, 3, w, h) {
            // `RowOp::rows` clips it to each band.
            self.rec.accums.push((op, rect));
        }
    }

    /// One entry `id` in every band `rect` (clipped to the `w` × `h` framebuffer) reaches,
    /// counting its pixels as 1/`cost_div` fragment each; false (nothing recorded) when the
    /// clipped rectangle is empty.
    fn record_rect(&mut self, rect: ClipRect, id: u32, cost_div: usize, w: u32, h: u32) -> bool {
        self.begin(w, h);
        let r = rect.intersect(&ClipRect { x0: 0, y0: 0, x1: w as i32, y1: h as i32 });
        if r.is_empty() {
            return false;
        }
        for b in (r.y0 as u32 >> self.shift)..=((r.y1 - 1) as u32 >> self.shift) {
            self.rec.bands[b as usize].push(SpanRec { y: 0, x0: 0, x1: 0, prim: id });
            self.spans += 1;
        }
        self.pixels += (r.x1 - r.x0) as usize * (r.y1 - r.y0) as usize / cost_div;
        true
    }

    /// Wait for the batch a helper is rendering (if any) and put its pixels back into `fb`;
    /// what is recorded stays recorded.
    pub fn finish_background(&mut self, fb: &mut Framebuffer) {
        self.finish_in_flight(fb);
    }

    /// Render every recorded span into `fb` and empty the queue.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        self.flush_with(fb, None);
    }

    /// [`Queue::flush`], copying each band into `export` once it is rendered (the whole
    /// colour buffer is copied, as [`Framebuffer::export`] does).
    pub fn flush_with(&mut self, fb: &mut Framebuffer, export: Option<ExportTarget>) {
        // A frame whose last draw call went to the background leaves nothing recorded; its
        // copy to the client buffer then still runs band by band on every thread below
        // (the bands have no entries), not as one pass on this one.
        let after_batch = self.in_flight.is_some() && (fb.width(), fb.height()) == (self.width, self.height);
        self.finish_in_flight(fb);
        self.dispatched = 0;
        self.dispatched_pixels = 0;
        if self.spans == 0 && !(after_batch && export.is_some()) {
            if let Some(e) = export {
                let row_length = e.stride / e.fmt.bytes_per_pixel();
                let _ = fb.export(e.out, e.fmt, row_length, e.y_up);
            }
            return;
        }
        debug_assert_eq!((fb.width(), fb.height()), (self.width, self.height));
        // The copy to the client buffer is band work too (a quarter of a fragment per pixel:
        // the last glAccum(GL_RETURN) and the copy of an antialiased 512² frame then share
        // the two cores instead of running on one).
        let export_px = if export.is_some() { (self.width as usize * self.height as usize) / 4 } else { 0 };
        let threads = if self.pixels + export_px >= PARALLEL_MIN_PIXELS { self.threads.max(1) } else { 1 };
        let (w, h, rows) = (fb.width() as usize, fb.height() as usize, 1usize << self.shift);
        let fmt = export.as_ref().map(|e| (e.fmt, e.stride, e.y_up));
        let mut outs = match export {
            Some(e) => band_slices(e.out, h, rows, e.stride, e.y_up).into_iter().map(Some).collect(),
            None => Vec::new(),
        };
        outs.resize_with(h.div_ceil(rows), || None);
        let jobs: Vec<Band> = fb.bands_mut(rows as u32).into_iter().zip(outs).map(|(view, out)| Band { view, out }).collect();
        let work = Work { rec: &self.rec, rows, width: w, fmt };
        if threads <= 1 || jobs.len() < 2 {
            let mut scratch = Scratch::new();
            for (b, mut job) in jobs.into_iter().enumerate() {
                work.band(b, &mut job, &mut scratch);
            }
        } else {
            // Bands are handed out to whichever thread is free (`ClaimOrder`); each band is
            // drawn by one thread, so the assignment does not change any pixel.
            let jobs: Vec<Mutex<Option<Band>>> = jobs.into_iter().map(|j| Mutex::new(Some(j))).collect();
            let views = &jobs;
            let next = AtomicUsize::new(0);
            let caller = std::thread::current().id();
            let run = || {
                let mut scratch = Scratch::new();
                let mut mine = ClaimOrder::new(views.len(), std::thread::current().id() == caller, &next);
                while let Some((b, mut job)) = mine.next(|b| views.get(b).and_then(|slot| slot.lock().unwrap_or_else(|e| e.into_inner()).take())) {
                    work.band(b, &mut job, &mut scratch);
                }
            };
            // A panic on a helper is raised again here, on the calling thread (the C
            // boundary catches it there).
            workers::run(threads.min(views.len()) - 1, &run);
        }
        self.rec.clear();
        self.spans = 0;
        self.pixels = 0;
        self.recording_since = None;
    }
}

/// The bands one thread claims, in order: a helper the next band of a shared counter
/// (from the first band on), the calling thread from the last band back, each stopping
/// at the first band the other side has taken (everything between is taken then: each side
/// claims its bands in order). So from flush to flush a band is mostly drawn by the same
/// core: with every thread taking the next band of one counter, a band's colour and depth
/// rows (128 KB) moved between the cores' caches from batch to batch, and in the 2-thread
/// 512² sphere frames the clears of those rows, which then wait for each line to come over
/// from the other core, took ten times their 1-thread time (perf).
pub(super) struct ClaimOrder<'a> {
    n: usize,
    from_last: bool,
    next: &'a AtomicUsize,
    back: usize,
    done: bool,
}

impl<'a> ClaimOrder<'a> {
    pub(super) fn new(n: usize, from_last: bool, next: &'a AtomicUsize) -> ClaimOrder<'a> {
        ClaimOrder { n, from_last, next, back: n, done: false }
    }

    /// The next band and what `claim` gave for it; `claim(b)` takes band b, None when the
    /// other side has.
    pub(super) fn next<T>(&mut self, claim: impl FnOnce(usize) -> Option<T>) -> Option<(usize, T)> {
        if self.done {
            return None;
        }
        let b = if self.from_last {
            self.back = self.back.checked_sub(1)?;
            self.back
        } else {
            self.next.fetch_add(1, Ordering::Relaxed)
        };
        let got = if b < self.n { claim(b) } else { None };
        self.done = got.is_none();
        Some(b).zip(got)
    }
}

/// A client buffer the colour is copied into after rendering (see
/// [`Framebuffer::export`] for the layout; `stride` already checked against the buffer).
pub struct ExportTarget<'a> {
    pub out: &'a mut [u8],
    pub fmt: ClientFormat,
    /// Bytes from one row to the next.
    pub stride: usize,
    pub y_up: bool,
}

/// The client memory of each band's rows (band order), disjoint: with `y_up` memory row y
/// is GL row y, otherwise row h − 1 − y; the last band in memory keeps the rest.
fn band_slices(mut out: &mut [u8], h: usize, rows: usize, stride: usize, y_up: bool) -> Vec<&mut [u8]> {
    let nb = h.div_ceil(rows);
    let mut v = Vec::with_capacity(nb);
    for k in 0..nb {
        let b = if y_up { k } else { nb - 1 - k };
        let r = rows.min(h - b * rows);
        let take = if k + 1 == nb { out.len() } else { (r * stride).min(out.len()) };
        let (a, rest) = std::mem::take(&mut out).split_at_mut(take);
        v.push(a);
        out = rest;
    }
    if !y_up {
        v.reverse();
    }
    v
}

/// One band's rows of the framebuffer and, when exporting, of the client buffer.
pub(super) struct Band<'a, 'b> {
    pub(super) view: FbView<'a>,
    pub(super) out: Option<&'b mut [u8]>,
}

/// What the band renderers share (read only).
pub(super) struct Work<'a> {
    pub(super) rec: &'a Recorded,
    pub(super) rows: usize,
    pub(super) width: usize,
    /// Client format, stride and row order of the export, if any.
    pub(super) fmt: Option<(ClientFormat, usize, bool)>,
}

/// One thread's scratch for rendering bands.
pub(super) struct Scratch {
    chunk: Box<Chunk>,
    hiz: hiz::HiZ,
}

impl Scratch {
    pub(super) fn new() -> Box<Scratch> {
        Box::new(Scratch { chunk: Box::new(Chunk::new()), hiz: hiz::HiZ::default() })
    }
}

impl Work<'_> {
    pub(super) fn band(&self, b: usize, job: &mut Band, scratch: &mut Scratch) {
        let Scratch { chunk, hiz } = scratch;
        let chunk = &mut **chunk;
        hiz.begin(self.width, (b * self.rows) as i32, job.view.rows as usize);
        // The planes of primitive `cur` (see `Recorded::load_planes`).
        let mut planes = Planes::default();
        let (mut cur, mut loaded) = (usize::MAX, MAX_VARYINGS);
        let mut load = |i: usize, planes: &mut Planes| {
            if i != cur {
                self.rec.load_planes(i, planes, &mut loaded);
                cur = i;
            }
        };
        if let Some(spans) = self.rec.bands.get(b) {
            for s in spans {
                if s.prim & CLEAR != 0 {
                    let op = &self.rec.clears[(s.prim & !CLEAR) as usize];
                    clear::apply(&mut job.view, op);
                    if let (Some(v), false) = (op.depth, job.view.depth.is_empty()) {
                        hiz.clear(op.rect.x0, op.rect.y0, op.rect.x1, op.rect.y1, v);
                    }
                    continue;
                }
                if s.prim & ACCUM != 0 {
                    let (op, rect) = &self.rec.accums[(s.prim & !ACCUM) as usize];
                    let v = &mut job.view;
                    op.rows(rect, v.accum, v.color, self.width, v.y0, v.rows);
                    continue;
                }
                if s.prim & EDGES != 0 {
                    // The triangle's spans in this band's rows, as the rasterizer would
                    // have produced them.
                    let poly = &self.rec.polys[(s.prim & !EDGES) as usize];
                    let prim = &self.rec.prims[poly.prim as usize];
                    let path = &self.rec.paths[prim.path as usize];
                    let (x0, y0, x1, y1) = poly.bounds;
                    let band_y0 = (b * self.rows) as i32;
                    let rows = (y0.max(band_y0), y1.min(band_y0 + self.rows as i32 - 1));
                    let view = &mut job.view;
                    let bounds = (x0, rows.0, x1, rows.1);
                    let writes = hiz::Writes::of(&path.k);
                    if let (Some(v), Some((flat_poly, k))) = (prim.flat, path.flat_poly()) {
                        // Only the depth plane is needed. (Not tested against the tiles:
                        // its fragments cost little more than the test would.)
                        let z = &self.rec.planes[prim.at as usize];
                        flat_poly(k, z, v, &poly.edges, bounds, view);
                        hiz.wrote(x0, rows.0, x1, rows.1, writes);
                        continue;
                    }
                    // Tested: back-facing parts (the far side of closed meshes) and large
                    // front-facing ones; small front-facing parts are rarely hidden whole, and
                    // their test would cost more than it saves. (Which parts are tested
                    // changes no pixel.)
                    let tested = !prim.front_facing || (x1 - x0 + 1) * (rows.1 - rows.0 + 1) >= hiz::FRONT_MIN_AREA;
                    if let Some((strict, maxf)) = hiz::test_of(&path.k).filter(|_| tested) {
                        let z = &self.rec.planes[prim.at as usize];
                        let lo = hiz::depth_lower_bound(z, x0.max(0), rows.0, x1.min(self.width as i32 - 1), rows.1, maxf);
                        if lo.is_some_and(|lo| hiz.all_below(view.depth, (x0, rows.0, x1, rows.1), lo, strict)) {
                            #[cfg(test)]
                            HIZ_SKIPS.fetch_add(1, Ordering::Relaxed);
                            continue;
                        }
                    }
                    hiz.wrote(x0, rows.0, x1, rows.1, writes);
                    #[cfg(target_arch = "x86_64")]
                    if let Some((tex_poly, k)) = path.tex_poly() {
                        // The few planes it reads, from the compact storage (no copy).
                        tex_poly(k, self.rec.compact_planes(poly.prim as usize), &poly.edges, bounds, view);
                        continue;
                    }
                    load(poly.prim as usize, &mut planes);
                    chunk.flat = prim.flat;
                    let planes = &planes;
                    edge::for_each_span(&poly.edges, bounds, |y, sx0, sx1| {
                        path.span(view, chunk, planes, y, sx0, sx1)
                    });
                    continue;
                }
                let prim = &self.rec.prims[s.prim as usize];
                chunk.flat = prim.flat;
                load(s.prim as usize, &mut planes);
                let path = &self.rec.paths[prim.path as usize];
                hiz.wrote(s.x0, s.y, s.x1 - 1, s.y, hiz::Writes::of(&path.k));
                path.span(&mut job.view, chunk, &planes, s.y, s.x0, s.x1);
            }
        }
        if let (Some(out), Some((fmt, stride, y_up))) = (job.out.as_deref_mut(), self.fmt) {
            export_block(job.view.color, self.width, out, fmt, stride, y_up);
        }
    }
}

impl Queue {
    /// Mark the last primitive (a triangle with these `bounds`) of constant colour if it is.
    fn set_flat(&mut self, planes: &Planes, bounds: (i32, i32, i32, i32)) {
        let (Some(prim), Some(path)) = (self.rec.prims.last_mut(), self.rec.paths.last()) else { return };
        prim.flat = path.flat_color(planes, bounds);
    }
}

/// Whether two primitives' planes give the same fragments: the same bits in every plane
/// the fragment path can read (depth, 1/w, the varyings up to `n_var` and at least the
/// colours and fog coordinate, which the shade stage reads). Debug builds check with it
/// that every span comes with the planes of the last [`SpanSink::primitive`] call.
fn same_planes(a: &Planes, b: &Planes) -> bool {
    let bits = |p: &crate::raster::Plane| [p.a.to_bits(), p.b.to_bits(), p.c.to_bits()];
    let n = a.n_var.clamp(var::FOG + 1, MAX_VARYINGS);
    a.n_var == b.n_var
        && a.front_facing == b.front_facing
        && bits(&a.z) == bits(&b.z)
        && bits(&a.inv_w) == bits(&b.inv_w)
        && a.var[..n].iter().zip(&b.var[..n]).all(|(p, q)| bits(p) == bits(q))
}

impl SpanSink for Queue {
    fn edges(&mut self, planes: &Planes, edges: &[Edge], bounds: (i32, i32, i32, i32)) {
        let (Ok(edges), true) = (<[Edge; 3]>::try_from(edges), bounds.1 >= 0 && (bounds.3 as u32) < self.height) else {
            // Not a triangle inside the buffer: its spans, now.
            self.primitive(planes);
            self.set_flat(planes, bounds);
            edge::for_each_span(edges, bounds, |y, x0, x1| self.span(planes, y, x0, x1));
            return;
        };
        self.primitive(planes);
        self.set_flat(planes, bounds);
        let id = EDGES | self.rec.polys.len() as u32;
        self.rec.polys.push(Poly { edges, bounds, prim: (self.rec.prims.len() - 1) as u32 });
        let (x0, y0, x1, y1) = bounds;
        for b in (y0 as u32 >> self.shift)..=(y1 as u32 >> self.shift) {
            self.rec.bands[b as usize].push(SpanRec { y: 0, x0: 0, x1: 0, prim: id });
            self.spans += 1;
        }
        // About half the bounding box is covered.
        self.pixels += ((x1 - x0 + 1) as usize * (y1 - y0 + 1) as usize).div_ceil(2);
    }

    fn primitive(&mut self, planes: &Planes) {
        let path = (self.rec.paths.len() - 1) as u32;
        self.rec.push_prim(planes, path);
    }

    fn span(&mut self, planes: &Planes, y: i32, x0: i32, x1: i32) {
        debug_assert!(
            {
                let mut last = Planes::default();
                let n = self.rec.prims.len();
                n > 0 && {
                    let mut loaded = MAX_VARYINGS;
                    self.rec.load_planes(n - 1, &mut last, &mut loaded);
                    same_planes(&last, planes)
                }
            },
            "span without its primitive"
        );
        let _ = planes;
        if y < 0 || y as u32 >= self.height {
            return;
        }
        let (x0, x1) = (x0.max(0), x1.min(self.width as i32));
        if x0 >= x1 {
            return;
        }
        let prim = (self.rec.prims.len() - 1) as u32;
        self.rec.bands[(y as u32 >> self.shift) as usize].push(SpanRec { y, x0, x1, prim });
        self.spans += 1;
        self.pixels += (x1 - x0) as usize;
    }
}

#[cfg(test)]
mod tests;
