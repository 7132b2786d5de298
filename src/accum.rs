//! The accumulation buffer (GL 2.1 §4.2.3–4.2.4): glAccum's five operations and the
//! value glClear(GL_ACCUM_BUFFER_BIT) stores, in one of two storage modes chosen when the
//! context is created ([`AccumMode`], a [`crate::ContextConfig`] field).
//!
//! # The two modes
//! - **Float** (the default): one `f32` per channel, the nominal [−1, 1] range held as is.
//!   LOAD / ACCUM store `c·value` / add it (`c` = the colour component as fixed point,
//!   `k / (2^bits − 1)`), MULT and ADD multiply / add in f32, nothing wraps or truncates, and
//!   values outside [−1, 1] are kept (the spec leaves them undefined). RETURN computes
//!   `acc·value`, clamps to [0, 1] (NaN → 0, +Inf → 1) and rounds to the colour buffer's bits,
//!   half to even. GL_ACCUM_{RED,GREEN,BLUE,ALPHA}_BITS report 32.
//! - **Mesa** (`GLEMU_ACCUM=mesa`, or the OSMesaCreateContextAttribs attribute
//!   `GLEMU_ACCUM_MODE` = `GLEMU_ACCUM_MESA` of include/GL/glemu.h): the arithmetic of Mesa's
//!   RGBA SNORM16 accumulation buffer (src/mesa/main/accum.c, the same for llvmpipe and
//!   softpipe), bit for bit, probed on Mesa 22.3.6:
//!   LOAD `acc = s16(c·(value·32767))`; ACCUM `acc = wrap16(acc + s16(c·(value·32767)))`;
//!   MULT `acc = s16(acc·value)`; ADD `acc = wrap16(acc + s16(value·32767))`;
//!   RETURN `acc·(value/32767)`, clamped, round half to even, NaN → 0; glClear stores
//!   `((i32)(65535·x) − 1) / 2` (so ClearAccum(0.5) + RETURN 1 gives 127, not 128). All
//!   products are f32 in Mesa's order; `c = k · (1/(2^bits − 1))` in f32. `s16` is C's
//!   `(GLshort)` of a float as x86-64 does it: truncate to i32 (out of range and NaN give
//!   `INT_MIN`), keep the low 16 bits — so LOAD 1.22074 of white wraps to −25537 and LOAD 1e6 gives 0.
//!   ADD 0, MULT 1 and ACCUM 0 are no-ops as in Mesa (they would not change a value anyway).
//!   The integers are kept in the same `f32` lanes (each i16 is exact in f32), so the
//!   framebuffer has one accumulation storage type. The ACCUM bits report 16, as Mesa's.
//!
//! Where they differ (tests/README.md): only when the Mesa arithmetic loses information —
//! overflow beyond ±1 wraps in Mesa mode (LOAD 1 + ACCUM 1 of white returns black) and is kept
//! in float mode (returns white); Mesa mode truncates every step to 1/32767 (8 passes of
//! ACCUM 1/8 can end 1 LSB low) where float mode rounds once, at RETURN; ClearAccum(0.5)
//! returns 128 in float mode. glClearAccum(NaN) stores 0, or −1 in Mesa mode (as Mesa).
//!
//! # Selecting the mode
//! [`crate::ContextConfig::accum_mode`] in Rust. Through the C ABI: the attribute
//! `GLEMU_ACCUM_MODE` (0x7E00) of OSMesaCreateContextAttribs with `GLEMU_ACCUM_FLOAT`
//! (0x7E01) or `GLEMU_ACCUM_MESA` (0x7E02) wins; otherwise the environment variable
//! `GLEMU_ACCUM` = `mesa` | `float` (any case) read when the context is created; otherwise
//! float. Other values of the variable are ignored.
//!
//! # Rules every op follows
//! The scissor box (when enabled) limits every op; LOAD / ACCUM read the read buffer and
//! RETURN writes the draw buffer (OSMesa is single-buffered: both are the one colour buffer;
//! DrawBuffer(NONE) makes RETURN write nothing); RETURN honours the colour mask and writes the
//! colour format's bits (RGB565 rounds to 5/6/5 bits and re-expands as the buffer is read).
//!
//! # Speed
//! Each op is one elementwise pass over the rectangle's part of each row — the colour row seen
//! as bytes R G B A, the same order as the accumulation channels — in branch-free code LLVM
//! vectorises (u8 → f32 widening; RETURN rounds with the 1.5·2²³ trick: the rounded integer
//! is the low mantissa bits, no per-pixel branch or int conversion). Each kernel is compiled
//! for the baseline target and for AVX2, chosen per call by run-time detection; both run the
//! same IEEE operations (no FMA), so results are identical (a test runs both). Rectangles of
//! at least [`PARALLEL_MIN_PIXELS`] are cut into bands of whole rows that one thread per core
//! (`std::thread::scope`) takes in turn, so a thread the shared machine does not schedule
//! leaves its bands to the others; the ops are per pixel, so banding cannot change a result
//! (a test compares 1 thread with many). glemu-accum-bench measures the ops against Mesa.
//!
//! With deferred drawing (the default) glAccum does not run at once: [`RowOp`] joins the
//! band queue of `fragment::deferred` like glClear, so an accumulated frame — clear, draw,
//! ACCUM, eight or thirty-two times, then RETURN — is rendered band by band with the band's
//! colour, depth and accumulation rows in the cache for all its passes (rig/tests/threads.rs
//! checks the pixels equal immediate execution, both modes).

mod kernels;
mod rgb565;
#[cfg(test)]
mod tests;
mod wide;

use crate::framebuffer::{ColorFormat, Framebuffer};
use crate::gl_enums as gl;
use crate::raster::ClipRect;

/// How the accumulation buffer stores and computes (see the module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AccumMode {
    /// 32-bit float per channel.
    #[default]
    Float,
    /// Mesa's RGBA SNORM16 arithmetic, bit-exact.
    Mesa,
}

/// The environment variable read at context creation by the C ABI.
pub const ENV_VAR: &str = "GLEMU_ACCUM";

impl AccumMode {
    /// `mesa` or `float`, any case.
    pub fn parse(s: &str) -> Option<AccumMode> {
        match s.trim().to_ascii_lowercase().as_str() {
            "mesa" => Some(AccumMode::Mesa),
            "float" => Some(AccumMode::Float),
            _ => None,
        }
    }
    /// The mode `GLEMU_ACCUM` asks for, if it is set to a known value.
    pub fn from_env() -> Option<AccumMode> {
        std::env::var(ENV_VAR).ok().as_deref().and_then(AccumMode::parse)
    }
    /// GL_ACCUM_{RED,GREEN,BLUE,ALPHA}_BITS of a context with an accumulation buffer.
    pub fn channel_bits(self) -> u32 {
        match self {
            AccumMode::Float => 32,
            AccumMode::Mesa => 16,
        }
    }
    /// What glClear stores for the (already clamped) clear value.
    pub fn clear_value(self, c: [f32; 4]) -> [f32; 4] {
        match self {
            AccumMode::Float => c,
            // Mesa's FLOAT_TO_SHORT: ((int)(65535·x) − 1) / 2, C division (toward zero).
            AccumMode::Mesa => c.map(|x| ((((65535.0 * x) as i32) - 1) / 2) as f32),
        }
    }
}

/// glAccum's operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccumOp {
    Accum,
    Load,
    Return,
    Mult,
    Add,
}

impl AccumOp {
    pub fn from_gl(op: u32) -> Option<AccumOp> {
        Some(match op {
            gl::ACCUM => AccumOp::Accum,
            gl::LOAD => AccumOp::Load,
            gl::RETURN => AccumOp::Return,
            gl::MULT => AccumOp::Mult,
            gl::ADD => AccumOp::Add,
            _ => return None,
        })
    }
}

/// Where RETURN writes: the colour mask, and whether there is a draw buffer at all.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReturnTarget {
    pub color_mask: [bool; 4],
    pub draws: bool,
}

/// Rectangles with at least this many pixels are split into row bands over the cores; below,
/// a thread start costs about as much as the pass (doc/tuning.md).
pub const PARALLEL_MIN_PIXELS: usize = 1 << 20;

/// Pixels per band handed to a thread.
const BAND_PIXELS: usize = 1 << 16;

/// Threads used for large rectangles: `GLEMU_THREADS` when set (0 and 1 both mean the
/// calling thread only, as for deferred drawing), else one per core; at most 8.
pub fn default_threads() -> usize {
    static N: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *N.get_or_init(|| {
        let env = std::env::var("GLEMU_THREADS").ok().and_then(|v| v.trim().parse::<usize>().ok());
        env.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())).clamp(1, 8)
    })
}

/// Run one glAccum operation on `fb` (which must have an accumulation buffer; without one
/// this does nothing) over `rect` ∩ the framebuffer.
pub fn apply(fb: &mut Framebuffer, mode: AccumMode, op: AccumOp, value: f32, rect: ClipRect, target: ReturnTarget) {
    let all = ClipRect { x0: 0, y0: 0, x1: fb.width() as i32, y1: fb.height() as i32 };
    let r = rect.intersect(&all);
    let pixels = if r.is_empty() { 0 } else { (r.x1 - r.x0) as usize * (r.y1 - r.y0) as usize };
    let threads = if pixels >= PARALLEL_MIN_PIXELS { default_threads() } else { 1 };
    apply_with_threads(fb, mode, op, value, rect, target, threads);
}

/// [`apply`] on `threads` row bands (1 = on the calling thread), whatever the size.
pub fn apply_with_threads(
    fb: &mut Framebuffer,
    mode: AccumMode,
    op: AccumOp,
    value: f32,
    rect: ClipRect,
    target: ReturnTarget,
    threads: usize,
) {
    let Some(k) = RowOp::new(mode, op, value, target, fb.color_format()) else { return };
    if fb.color_format().is_wide() {
        return apply_wide(fb, &k, rect, target);
    }
    Rows::new(fb, rect, threads).each(|a, c| k.row(a, c));
}

/// [`apply_with_threads`] for a 16-bit or float colour buffer (`accum/wide.rs`).
fn apply_wide(fb: &mut Framebuffer, k: &RowOp, rect: ClipRect, target: ReturnTarget) {
    let (w, h) = (fb.width() as usize, fb.height() as usize);
    let r = rect.intersect(&ClipRect { x0: 0, y0: 0, x1: w as i32, y1: h as i32 });
    let store = crate::framebuffer::wide::Store::new(fb.color_format(), fb.color_clamp);
    let (Some(acc), false) = (fb.accum.as_mut(), r.is_empty()) else { return };
    if acc.len() < 4 * w * h || fb.wide.len() < w * h {
        return;
    }
    let (x0, x1) = (r.x0 as usize, r.x1 as usize);
    for y in r.y0 as usize..r.y1 as usize {
        let (a, c) = (&mut acc[4 * (y * w + x0)..4 * (y * w + x1)], &mut fb.wide[y * w + x0..y * w + x1]);
        wide::row(k.mode, k.op, k.value, a, c, target.color_mask, &store);
    }
}

/// One glAccum operation, ready to run on any rows: the kernel and its constants are chosen
/// once ([`RowOp::new`]); [`RowOp::row`] runs it on one row's part of the rectangle. Whole
/// rectangles go through [`apply`]; deferred drawing (`fragment::deferred`) runs the op band
/// by band in order with the spans, so the buffers stay in the cache between passes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RowOp {
    mode: AccumMode,
    op: AccumOp,
    value: f32,
    /// Per-byte colour mask of RETURN (0xff: keep the byte).
    keep: [u8; 4],
    format: ColorFormat,
}

impl RowOp {
    /// None when the op changes nothing: ADD 0, ACCUM 0 and MULT 1 (Mesa skips these; in float
    /// mode they change nothing either), RETURN with nothing to draw to.
    pub fn new(mode: AccumMode, op: AccumOp, value: f32, target: ReturnTarget, format: ColorFormat) -> Option<RowOp> {
        let noop = match op {
            AccumOp::Add | AccumOp::Accum => value == 0.0,
            AccumOp::Mult => value == 1.0,
            AccumOp::Load => false,
            AccumOp::Return => !target.draws,
        };
        if noop {
            return None;
        }
        // Per-byte colour mask; RGB8 stores alpha 255 always, so RETURN leaves alpha alone.
        let mut keep = [0u8; 4];
        for (k, on) in target.color_mask.iter().enumerate() {
            keep[k] = if *on { 0 } else { 0xff };
        }
        if format == ColorFormat::Rgb8 {
            keep[3] = 0xff;
        }
        Some(RowOp { mode, op, value, keep, format })
    }

    /// Whether the op writes the colour buffer (RETURN) rather than only reading it.
    #[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
    pub fn writes_color(&self) -> bool {
        self.op == AccumOp::Return
    }

    /// Run on one row: `a` the accumulation channels and `c` the colour pixels of the same
    /// pixels (4 floats per pixel).
    #[inline]
    pub fn row(&self, a: &mut [f32], c: &mut [u32]) {
        use kernels::*;
        let (mode, op, value) = (self.mode, self.op, self.value);
        if self.format == ColorFormat::Rgb565 {
            let mask = !u32::from_le_bytes(self.keep);
            return rgb565::row(mode, op, value, a, c, mask, self.format.quantize());
        }
        let scale = value * 32767.0;
        match (mode, op) {
            (AccumMode::Float, AccumOp::Load) => float_load(a, c, value),
            (AccumMode::Float, AccumOp::Accum) => float_accum(a, c, value),
            (AccumMode::Float, AccumOp::Mult) => float_mult(a, value),
            (AccumMode::Float, AccumOp::Add) => float_add(a, value),
            (AccumMode::Mesa, AccumOp::Load) => mesa_load(a, c, scale),
            (AccumMode::Mesa, AccumOp::Accum) => mesa_accum(a, c, scale),
            (AccumMode::Mesa, AccumOp::Mult) => mesa_mult(a, value),
            (AccumMode::Mesa, AccumOp::Add) => mesa_add(a, s16(scale)),
            (_, AccumOp::Return) => {
                let s = if mode == AccumMode::Mesa { value / 32767.0 } else { value };
                if self.keep == [0; 4] {
                    ret_all(a, c, s)
                } else {
                    ret_masked(a, c, s, self.keep)
                }
            }
        }
    }

    /// Run on the rows of `rect` that a view of rows `y0 .. y0 + rows` (width `w`) holds.
    pub fn rows(&self, rect: &ClipRect, acc: &mut [f32], color: &mut [u32], w: usize, y0: u32, rows: u32) {
        let band = ClipRect { x0: 0, y0: y0 as i32, x1: w as i32, y1: (y0 + rows) as i32 };
        let r = rect.intersect(&band);
        if r.is_empty() || acc.len() < 4 * w * rows as usize || color.len() < w * rows as usize {
            return;
        }
        let (x0, x1) = (r.x0 as usize, r.x1 as usize);
        for y in (r.y0 - y0 as i32) as usize..(r.y1 - y0 as i32) as usize {
            self.row(&mut acc[4 * (y * w + x0)..4 * (y * w + x1)], &mut color[y * w + x0..y * w + x1]);
        }
    }
}

/// The rows of a rectangle of the accumulation and colour buffers, and how many threads
/// may share them.
struct Rows<'a> {
    acc: &'a mut [f32],
    color: &'a mut [u32],
    width: usize,
    x0: usize,
    x1: usize,
    threads: usize,
}

impl<'a> Rows<'a> {
    fn new(fb: &'a mut Framebuffer, rect: ClipRect, threads: usize) -> Rows<'a> {
        let (w, h) = (fb.width() as usize, fb.height() as usize);
        let all = ClipRect { x0: 0, y0: 0, x1: w as i32, y1: h as i32 };
        let r = rect.intersect(&all);
        let empty = r.is_empty();
        let (x0, y0, x1, y1) = if empty { (0, 0, 0, 0) } else { (r.x0 as usize, r.y0 as usize, r.x1 as usize, r.y1 as usize) };
        let acc = match fb.accum.as_mut() {
            Some(a) if !empty && a.len() >= 4 * w * h && fb.color.len() >= w * h => &mut a[4 * y0 * w..4 * y1 * w],
            _ => &mut [],
        };
        let color = if acc.is_empty() { &mut [] } else { &mut fb.color[y0 * w..y1 * w] };
        Rows { acc, color, width: w, x0, x1, threads }
    }

    /// Call `f` on the rectangle's part of every row (accumulation channels, colour pixels),
    /// in `threads` bands of whole rows on as many threads.
    fn each<F: Fn(&mut [f32], &mut [u32]) + Sync>(self, f: F) {
        let Rows { acc, color, width: w, x0, x1, threads } = self;
        if acc.is_empty() || w == 0 || x0 >= x1 {
            return;
        }
        let band = |acc: &mut [f32], color: &mut [u32]| {
            for (a, c) in acc.chunks_exact_mut(4 * w).zip(color.chunks_exact_mut(w)) {
                f(&mut a[4 * x0..4 * x1], &mut c[x0..x1]);
            }
        };
        let rows = color.len() / w;
        let threads = threads.min(rows);
        if threads <= 1 {
            return band(acc, color);
        }
        // Bands of about BAND_PIXELS handed out one at a time: a thread that the (shared)
        // machine does not schedule promptly leaves its bands to the others instead of
        // holding the op up.
        let per = (BAND_PIXELS / w).clamp(1, rows.div_ceil(threads));
        let parts = std::sync::Mutex::new(acc.chunks_mut(4 * w * per).zip(color.chunks_mut(w * per)));
        let work = || loop {
            let next = parts.lock().map(|mut p| p.next()).unwrap_or(None);
            match next {
                Some((a, c)) => band(a, c),
                None => break,
            }
        };
        std::thread::scope(|s| {
            for _ in 1..threads {
                s.spawn(work);
            }
            work();
        });
    }
}
