//! The accumulation ops against the spec's rules and against Mesa 22.3.6 figures probed with
//! small C programs on llvmpipe (read back with glReadPixels after glFinish). The bit-exact
//! comparison of whole op sequences with Mesa is rig/tests/accum.rs.

use super::kernels::s16;
use super::*;
use crate::command::Cmd;
use crate::context::{Context, ContextConfig};
use crate::framebuffer::{pack_rgba, unpack_rgba, ClientFormat};

fn ctx(mode: AccumMode, w: u32, h: u32) -> Context {
    Context::new(ContextConfig { accum_bits: 16, accum_mode: mode, ..Default::default() }, w, h)
}

fn run(c: &mut Context, cmds: &[Cmd]) {
    for cmd in cmds {
        c.execute(cmd.clone());
        assert_eq!(c.get_error(), gl::NO_ERROR, "{cmd:?}");
    }
}

fn fill(c: &mut Context, rgba: [u8; 4]) {
    c.framebuffer_mut().color.fill(pack_rgba(rgba));
}

/// A pixel after every deferred op (glAccum joins the deferred queue).
fn px(c: &mut Context, x: u32, y: u32) -> [u8; 4] {
    c.framebuffer().pixel(x, y).unwrap()
}

/// One 1×1 Mesa-mode sequence: colour `rgba`, then `cmds`; the pixel afterwards.
fn mesa1(rgba: [u8; 4], cmds: &[Cmd]) -> [u8; 4] {
    let mut c = ctx(AccumMode::Mesa, 1, 1);
    fill(&mut c, rgba);
    run(&mut c, cmds);
    px(&mut c, 0, 0)
}

use Cmd::{Accum as A, Clear, ClearAccum};
const ACB: u32 = gl::ACCUM_BUFFER_BIT;

#[test]
fn mode_parsing_and_bits() {
    assert_eq!(AccumMode::parse("mesa"), Some(AccumMode::Mesa));
    assert_eq!(AccumMode::parse(" MESA\n"), Some(AccumMode::Mesa));
    assert_eq!(AccumMode::parse("Float"), Some(AccumMode::Float));
    assert_eq!(AccumMode::parse("snorm"), None);
    assert_eq!(AccumMode::default(), AccumMode::Float);
    for (mode, bits) in [(AccumMode::Float, 32.0), (AccumMode::Mesa, 16.0)] {
        let mut c = ctx(mode, 1, 1);
        for p in [gl::ACCUM_RED_BITS, gl::ACCUM_GREEN_BITS, gl::ACCUM_BLUE_BITS, gl::ACCUM_ALPHA_BITS] {
            assert_eq!(c.get(p).unwrap().values(), &[bits]);
        }
        let mut none = Context::new(ContextConfig { accum_mode: mode, ..Default::default() }, 1, 1);
        assert_eq!(none.get(gl::ACCUM_RED_BITS).unwrap().values(), &[0.0]);
    }
}

#[test]
fn mesa_clear_value_and_short_conversion() {
    // FLOAT_TO_SHORT: ((int)(65535x) − 1) / 2 with C's division toward zero.
    let v = AccumMode::Mesa.clear_value([0.5, 1.0, -1.0, 0.0]);
    assert_eq!(v, [16383.0, 32767.0, -32768.0, 0.0]);
    assert_eq!(AccumMode::Mesa.clear_value([0.9, -0.5, -1e-5, -3e-5]), [29490.0, -16384.0, 0.0, -1.0]);
    assert_eq!(AccumMode::Float.clear_value([0.5, -1.0, 0.25, 1.0]), [0.5, -1.0, 0.25, 1.0]);
    // x86-64 (GLshort)(float): truncate, wrap the low 16 bits; outside i32 (and NaN) → 0.
    assert_eq!(s16(-4914.9), -4914);
    assert_eq!(s16(39999.6), 39999u32 as i16);
    assert_eq!(s16(65534.0), -2);
    assert_eq!(s16(3.2767e10), 0);
    assert_eq!(s16(-3.0e9), 0);
    assert_eq!(s16(f32::NAN), 0);
    assert_eq!(s16(f32::INFINITY), 0);
    assert_eq!(s16(2_147_483_520.0), (2_147_483_520i64 as i32) as i16);
}

/// Each figure was read back from Mesa 22.3.6 llvmpipe running the same calls.
#[test]
fn mesa_mode_matches_probed_figures() {
    let white = [255; 4];
    // LOAD 1 then ACCUM 1 of white: 32767 + 32767 wraps to −2 → black.
    assert_eq!(mesa1(white, &[A(gl::LOAD, 1.0), A(gl::ACCUM, 1.0), A(gl::RETURN, 1.0)]), [0; 4]);
    // LOAD 40000/32767 → (short)39999 = −25537 → RETURN −1 gives 199 (wrapped, not saturated).
    assert_eq!(mesa1(white, &[A(gl::LOAD, 1.22074), A(gl::RETURN, -1.0)]), [199; 4]);
    assert_eq!(mesa1(white, &[A(gl::LOAD, -1.22074), A(gl::RETURN, 1.0)]), [199; 4]);
    // 1e6·32767 is outside i32: the short is 0.
    assert_eq!(mesa1(white, &[A(gl::LOAD, 1e6), A(gl::RETURN, 1e9)]), [0; 4]);
    assert_eq!(mesa1(white, &[A(gl::LOAD, f32::NAN), A(gl::RETURN, -1e9)]), [0; 4]);
    // Clear colour 0.5 → 128; LOAD 1 → 16447; MULT 3 → 49341 wraps to −16195; RETURN −1 → 126.
    assert_eq!(mesa1([128; 4], &[A(gl::LOAD, 1.0), A(gl::MULT, 3.0), A(gl::RETURN, -1.0)]), [126; 4]);
    // ClearAccum 0.9 → 29490; ADD 0.5 (+16383) wraps to −19663; RETURN −1 → 153.
    let ca = |x: f32| [ClearAccum([x; 4]), Clear(ACB)];
    assert_eq!(mesa1([0; 4], &[&ca(0.9)[..], &[A(gl::ADD, 0.5), A(gl::RETURN, -1.0)]].concat()), [153; 4]);
    // ADD 1e6 adds 0; 29490/32767·255 = 229.4995 → 229.
    assert_eq!(mesa1([0; 4], &[&ca(0.9)[..], &[A(gl::ADD, 1e6), A(gl::RETURN, 1.0)]].concat()), [229; 4]);
    // MULT truncates toward zero: 16383·(−0.3) = −4914.9 → −4914 → RETURN −1 → 38.
    assert_eq!(mesa1([0; 4], &[&ca(0.5)[..], &[A(gl::MULT, -0.3), A(gl::RETURN, -1.0)]].concat()), [38; 4]);
    // ClearAccum(0.5) + RETURN 1 gives 127, not 128.
    assert_eq!(mesa1([0; 4], &[&ca(0.5)[..], &[A(gl::RETURN, 1.0)]].concat()), [127; 4]);
    // RETURN of 1 with a scale making acc·scale·255 exactly k + ½: half to even (0, 2, 2, 4).
    for (r, want) in [(64.24902, 0), (192.74706, 2), (321.24512, 2), (449.74313, 4)] {
        let seq = [&ca(0.0)[..], &[A(gl::ADD, 4.5777e-5), A(gl::RETURN, r)]].concat();
        assert_eq!(mesa1([9; 4], &seq), [want; 4], "RETURN {r}");
    }
    // Inf · 0 = NaN → 0; Inf · positive → 255.
    assert_eq!(mesa1(white, &[A(gl::LOAD, 1.0), A(gl::RETURN, f32::INFINITY)]), [255; 4]);
    assert_eq!(mesa1(white, &[&ca(0.0)[..], &[A(gl::RETURN, f32::INFINITY)]].concat()), [0; 4]);
    assert_eq!(mesa1(white, &[A(gl::LOAD, 1.0), A(gl::RETURN, f32::NAN)]), [0; 4]);
}

#[test]
fn float_mode_keeps_what_mesa_wraps() {
    let mut c = ctx(AccumMode::Float, 1, 1);
    fill(&mut c, [255; 4]);
    run(&mut c, &[A(gl::LOAD, 1.0), A(gl::ACCUM, 1.0)]);
    assert_eq!(c.accum_buffer().unwrap()[..4], [2.0; 4]);
    run(&mut c, &[A(gl::RETURN, 1.0)]);
    assert_eq!(px(&mut c, 0, 0), [255; 4], "2.0 clamps to 1 on RETURN; Mesa mode wraps to black");
    run(&mut c, &[A(gl::RETURN, 0.5)]);
    assert_eq!(px(&mut c, 0, 0), [255; 4]);
    // ClearAccum(0.5) returns 128 (0.5·255 = 127.5 → 128, half to even) where Mesa gives 127.
    run(&mut c, &[ClearAccum([0.5; 4]), Clear(ACB), A(gl::RETURN, 1.0)]);
    assert_eq!(px(&mut c, 0, 0), [128; 4]);
}

#[test]
fn float_ops_follow_the_spec() {
    let mut c = ctx(AccumMode::Float, 2, 1);
    c.framebuffer_mut().color[0] = pack_rgba([51, 102, 204, 255]);
    c.framebuffer_mut().color[1] = pack_rgba([0, 255, 17, 34]);
    let acc = |c: &mut Context| c.accum_buffer().unwrap().clone();
    let k = |v: u8| v as f32 * (1.0 / 255.0);
    run(&mut c, &[A(gl::LOAD, 0.5)]);
    assert_eq!(acc(&mut c)[..4], [k(51) * 0.5, k(102) * 0.5, k(204) * 0.5, 0.5]);
    run(&mut c, &[A(gl::ACCUM, 0.25)]);
    assert_eq!(acc(&mut c)[4..], [0.0, 0.75, k(17) * 0.5 + k(17) * 0.25, k(34) * 0.5 + k(34) * 0.25]);
    run(&mut c, &[A(gl::MULT, -2.0)]);
    assert_eq!(acc(&mut c)[5], -1.5);
    run(&mut c, &[A(gl::ADD, 2.0)]);
    assert_eq!(acc(&mut c)[5], 0.5);
    assert_eq!(acc(&mut c)[4], 2.0);
    // RETURN: ×value, clamp to [0, 1], round to nearest.
    run(&mut c, &[A(gl::RETURN, 1.0)]);
    let a = acc(&mut c);
    let want: Vec<u8> = a[..4].iter().map(|&v| (v.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8).collect();
    assert_eq!(px(&mut c, 0, 0)[..], want[..]);
    assert_eq!(px(&mut c, 1, 0)[..2], [255, 128]);
    // RETURN −1: everything positive clamps to 0.
    run(&mut c, &[A(gl::RETURN, -1.0)]);
    assert_eq!(px(&mut c, 1, 0), [0; 4]);
}

#[test]
fn scissor_limits_every_op() {
    for mode in [AccumMode::Float, AccumMode::Mesa] {
        let mut c = ctx(mode, 5, 4);
        fill(&mut c, [200, 100, 50, 25]);
        run(&mut c, &[ClearAccum([0.25; 4]), Clear(ACB)]);
        let before = c.accum_buffer().unwrap().clone();
        run(&mut c, &[Cmd::Scissor(1, 1, 3, 2), Cmd::Enable(gl::SCISSOR_TEST)]);
        for op in [A(gl::LOAD, 1.0), A(gl::ACCUM, 0.5), A(gl::MULT, 0.5), A(gl::ADD, 0.125)] {
            run(&mut c, &[op]);
        }
        fill(&mut c, [1, 2, 3, 4]);
        run(&mut c, &[A(gl::RETURN, 1.0)]);
        let after = c.accum_buffer().unwrap().clone();
        for y in 0..4 {
            for x in 0..5 {
                let inside = (1..4).contains(&x) && (1..3).contains(&y);
                let i = c.fb.index(x, y);
                let (a, b) = (&after[4 * i..4 * i + 4], &before[4 * i..4 * i + 4]);
                if inside {
                    assert_ne!(a, b, "{mode:?} ({x},{y}) changed");
                    assert_ne!(px(&mut c, x, y), [1, 2, 3, 4]);
                } else {
                    assert_eq!(a, b, "{mode:?} ({x},{y}) untouched");
                    assert_eq!(px(&mut c, x, y), [1, 2, 3, 4]);
                }
            }
        }
        // An empty box does nothing (and does not fail).
        run(&mut c, &[Cmd::Scissor(2, 2, 0, 5), A(gl::LOAD, 1.0), A(gl::RETURN, 0.0)]);
        assert_eq!(c.accum_buffer().unwrap().clone(), after);
        // A box outside the buffer likewise.
        run(&mut c, &[Cmd::Scissor(-100, 50, 10, 10), A(gl::RETURN, 0.0)]);
        assert_eq!(px(&mut c, 2, 2), px(&mut c, 1, 1));
    }
}

#[test]
fn return_honours_colour_mask_and_draw_buffer() {
    for mode in [AccumMode::Float, AccumMode::Mesa] {
        let mut c = ctx(mode, 3, 2);
        run(&mut c, &[ClearAccum([1.0, 0.0, 1.0, 0.0]), Clear(ACB)]);
        fill(&mut c, [10, 20, 30, 40]);
        run(&mut c, &[Cmd::ColorMask([true, false, false, true]), A(gl::RETURN, 1.0)]);
        assert_eq!(px(&mut c, 2, 1), [255, 20, 30, 0], "{mode:?}");
        run(&mut c, &[Cmd::ColorMask([true; 4]), Cmd::DrawBuffer(gl::NONE), A(gl::RETURN, 0.0)]);
        assert_eq!(px(&mut c, 0, 0), [255, 20, 30, 0], "DrawBuffer(NONE): RETURN writes nothing");
        run(&mut c, &[Cmd::DrawBuffer(gl::FRONT), A(gl::RETURN, 0.0)]);
        assert_eq!(px(&mut c, 0, 0), [0; 4]);
    }
}

#[test]
fn nan_and_inf_never_crash() {
    let vals = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, f32::MAX, -f32::MAX, 1e-45, 0.0, -0.0];
    for mode in [AccumMode::Float, AccumMode::Mesa] {
        let mut c = ctx(mode, 7, 3);
        fill(&mut c, [255, 128, 1, 0]);
        for &v in &vals {
            for op in [gl::LOAD, gl::ACCUM, gl::MULT, gl::ADD, gl::RETURN] {
                run(&mut c, &[A(op, v)]);
            }
            run(&mut c, &[ClearAccum([v; 4]), Clear(ACB)]);
        }
        // Whatever the buffer holds now, RETURN gives defined bytes.
        run(&mut c, &[A(gl::MULT, f32::INFINITY), A(gl::RETURN, 1.0)]);
    }
    // Float mode: NaN returns 0, +Inf 255, −Inf 0.
    let mut c = ctx(AccumMode::Float, 3, 1);
    c.accum_buffer().unwrap()[..12].copy_from_slice(&[
        f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.5, //
        -0.0, 1e30, -1e30, 1.0, //
        0.0, 0.0, 0.0, 0.0,
    ]);
    run(&mut c, &[A(gl::RETURN, 1.0)]);
    assert_eq!(px(&mut c, 0, 0), [0, 255, 0, 128]);
    assert_eq!(px(&mut c, 1, 0), [0, 255, 0, 255]);
}

/// A scalar model of the ops written from the module documentation, one channel at a time.
fn model(mode: AccumMode, op: AccumOp, v: f32, acc: f32, color: u8, mask: bool) -> (f32, u8) {
    let c = color as f32 * (1.0f32 / 255.0);
    let rnd = |x: f32| {
        let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        (x * 255.0).round_ties_even() as u8
    };
    let ret = |s: f32| (acc, if mask { rnd(acc * s) } else { color });
    match (mode, op) {
        (AccumMode::Float, AccumOp::Load) => (c * v, color),
        (AccumMode::Float, AccumOp::Accum) => (acc + c * v, color),
        (AccumMode::Float, AccumOp::Mult) => (acc * v, color),
        (AccumMode::Float, AccumOp::Add) => (acc + v, color),
        (AccumMode::Float, AccumOp::Return) => ret(v),
        (AccumMode::Mesa, AccumOp::Load) => (s16(c * (v * 32767.0)) as f32, color),
        (AccumMode::Mesa, AccumOp::Accum) => (((acc as i32 + s16(c * (v * 32767.0)) as i32) as i16) as f32, color),
        (AccumMode::Mesa, AccumOp::Mult) => (s16(acc * v) as f32, color),
        (AccumMode::Mesa, AccumOp::Add) => (((acc as i32 + s16(v * 32767.0) as i32) as i16) as f32, color),
        (AccumMode::Mesa, AccumOp::Return) => ret(v / 32767.0),
    }
}

/// A deterministic pseudo-random sequence (xorshift).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn f(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * (self.next() % 1_000_001) as f32 / 1e6
    }
}

/// Every op on random buffers, odd widths and sub-rectangles, against the scalar model, and
/// banded over several threads against one thread: bit-identical throughout.
#[test]
fn kernels_equal_scalar_model_and_threads_do_not_matter() {
    random_sequences();
}

/// The AVX2 and the baseline builds of the kernels give the same bits (both also checked
/// against the scalar model). Other tests may run meanwhile on either build: same results.
#[test]
fn avx2_and_baseline_kernels_agree() {
    use std::sync::atomic::Ordering;
    super::kernels::BASELINE_ONLY.store(true, Ordering::Relaxed);
    let base = random_sequences();
    super::kernels::BASELINE_ONLY.store(false, Ordering::Relaxed);
    let wide = random_sequences();
    assert_eq!(base, wide);
}

/// Runs the random op sequences; returns the final colour and accumulation bits of each.
fn random_sequences() -> Vec<(Vec<u32>, Vec<u32>)> {
    let mut results = Vec::new();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let ops = [AccumOp::Load, AccumOp::Accum, AccumOp::Mult, AccumOp::Add, AccumOp::Return];
    for mode in [AccumMode::Float, AccumMode::Mesa] {
        for &(w, h) in &[(1u32, 1u32), (3, 2), (13, 7), (301, 230)] {
            let mut fb = Framebuffer::new(w, h, crate::framebuffer::FbConfig { depth_bits: 0, stencil_bits: 0, accum_bits: 16 });
            for p in fb.color.iter_mut() {
                *p = rng.next() as u32;
            }
            for a in fb.accum.as_mut().unwrap().iter_mut() {
                *a = match mode {
                    AccumMode::Float => rng.f(-1.5, 1.5),
                    AccumMode::Mesa => (rng.next() as i16) as f32,
                };
            }
            for step in 0..12 {
                let op = ops[(rng.next() % 5) as usize];
                let v = [rng.f(-2.0, 2.0), 1.0 / 8.0, 1.0, 0.0, rng.f(-40000.0, 40000.0)][step % 5];
                let mask = [rng.next().is_multiple_of(2), true, !rng.next().is_multiple_of(3), true];
                let rect = if step % 3 == 0 {
                    ClipRect { x0: -5, y0: -5, x1: w as i32 + 5, y1: h as i32 + 5 }
                } else {
                    let x0 = (rng.next() % w as u64) as i32;
                    let y0 = (rng.next() % h as u64) as i32;
                    ClipRect { x0, y0, x1: x0 + 1 + (rng.next() % w as u64) as i32, y1: y0 + 1 + (rng.next() % h as u64) as i32 }
                };
                let target = ReturnTarget { color_mask: mask, draws: true };
                let mut one = fb.clone();
                apply_with_threads(&mut one, mode, op, v, rect, target, 1);
                let mut many = fb.clone();
                // One band per row, each on 3 threads (more threads than rows).
                let r = rect.intersect(&ClipRect { x0: 0, y0: 0, x1: w as i32, y1: h as i32 });
                if !r.is_empty() {
                    for y in r.y0..r.y1 {
                        let band = ClipRect { y0: y, y1: y + 1, ..r };
                        apply_with_threads(&mut many, mode, op, v, band, target, 3);
                    }
                }
                let mut threaded = fb.clone();
                apply_with_threads(&mut threaded, mode, op, v, rect, target, 4);
                for y in 0..h {
                    for x in 0..w {
                        let i = fb.index(x, y);
                        let inside = x as i32 >= r.x0 && (x as i32) < r.x1 && y as i32 >= r.y0 && (y as i32) < r.y1;
                        let old = unpack_rgba(fb.color[i]);
                        for k in 0..4 {
                            let a0 = fb.accum.as_ref().unwrap()[4 * i + k];
                            let (wa, wc) = if inside { model(mode, op, v, a0, old[k], mask[k]) } else { (a0, old[k]) };
                            let got_a = one.accum.as_ref().unwrap()[4 * i + k];
                            let got_c = unpack_rgba(one.color[i])[k];
                            assert!(
                                got_a.to_bits() == wa.to_bits() || (got_a.is_nan() && wa.is_nan()),
                                "{mode:?} {op:?} {v} ({x},{y})[{k}]: acc {got_a} want {wa}"
                            );
                            assert_eq!(got_c, wc, "{mode:?} {op:?} {v} ({x},{y})[{k}] colour");
                        }
                    }
                }
                assert_eq!(one.color, many.color);
                assert_eq!(one.color, threaded.color);
                let bits = |f: &Framebuffer| f.accum.as_ref().unwrap().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&one), bits(&many), "{mode:?} {op:?} row-by-row");
                assert_eq!(bits(&one), bits(&threaded), "{mode:?} {op:?} 4 threads");
                fb = one;
            }
            let bits = fb.accum.as_ref().unwrap().iter().map(|x| x.to_bits()).collect();
            results.push((fb.color.to_vec(), bits));
        }
    }
    results
}

#[test]
fn rgb565_reads_and_writes_its_own_bits() {
    let mut c = ctx(AccumMode::Float, 2, 1);
    c.set_color_format(ClientFormat::Rgb565.color_format());
    // Stored 565 pixel (1, 1, 31) reads as (1/31, 1/63, 1) in fixed point, alpha 1.
    c.framebuffer_mut().color[0] = pack_rgba([8, 4, 255, 255]);
    run(&mut c, &[A(gl::LOAD, 1.0)]);
    let a = c.accum_buffer().unwrap().clone();
    assert_eq!(a[..4], [1.0 / 31.0, 1.0 / 63.0, 1.0, 1.0]);
    // RETURN rounds to 5/6/5 bits (half to even) and re-expands as the buffer reads back:
    // 0.5·31 = 15.5 → 16 → 132; 0.5·63 = 31.5 → 32 → 130; alpha stays 255.
    run(&mut c, &[ClearAccum([0.5, 0.5, 0.0, 0.0]), Clear(ACB), A(gl::RETURN, 1.0)]);
    assert_eq!(px(&mut c, 0, 0), [132, 130, 0, 255]);
    // RGB8: alpha reads 1 and stays 255.
    let mut c = ctx(AccumMode::Float, 1, 1);
    c.set_color_format(ClientFormat::Rgb.color_format());
    run(&mut c, &[Cmd::ClearColor([0.0; 4]), Clear(gl::COLOR_BUFFER_BIT), A(gl::LOAD, 0.5)]);
    assert_eq!(c.accum_buffer().unwrap()[3], 0.5);
    run(&mut c, &[A(gl::RETURN, 0.0)]);
    assert_eq!(px(&mut c, 0, 0), [0, 0, 0, 255]);
}

#[test]
fn accum_bit_clear_uses_mode_and_scissor() {
    let mut c = ctx(AccumMode::Mesa, 3, 1);
    run(&mut c, &[ClearAccum([2.0, 0.5, -0.5, 0.0]), Cmd::Scissor(1, 0, 1, 1), Cmd::Enable(gl::SCISSOR_TEST), Clear(ACB)]);
    assert_eq!(c.accum_buffer().unwrap()[..8], [0.0, 0.0, 0.0, 0.0, 32767.0, 16383.0, -16384.0, 0.0]);
    // NaN: Mesa's clamp yields −1 (probed: glGetFloatv reads −1.0, RETURN −1e9 gives 255);
    // float mode stores 0.
    run(&mut c, &[ClearAccum([f32::NAN, 0.5, 0.0, 0.0])]);
    assert_eq!(c.get(gl::ACCUM_CLEAR_VALUE).unwrap().values()[0], -1.0);
    run(&mut c, &[Clear(ACB), A(gl::RETURN, -1e9)]);
    assert_eq!(px(&mut c, 1, 0)[0], 255);
    let mut f = ctx(AccumMode::Float, 1, 1);
    run(&mut f, &[ClearAccum([f32::NAN, 0.5, 0.0, 0.0])]);
    assert_eq!(f.get(gl::ACCUM_CLEAR_VALUE).unwrap().values()[0], 0.0);
}

/// RGB565 in Mesa mode, against Mesa 22.3.6 llvmpipe (OSMESA_RGB_565 context, colours drawn
/// then LOAD 0.7, ACCUM 0.4, RETURN 1.1, read back with glReadPixels).
#[test]
fn rgb565_mesa_mode_matches_probe() {
    let stored = [[33, 36, 33, 255], [99, 101, 99, 255], [206, 203, 206, 255], [255; 4], [33, 219, 16, 255], [206, 52, 99, 255]];
    let mesa = [[41, 44, 41, 255], [123, 121, 123, 255], [247, 243, 247, 255], [0, 0, 0, 255], [41, 255, 16, 255], [247, 65, 123, 255]];
    let mut c = ctx(AccumMode::Mesa, 6, 1);
    c.set_color_format(ClientFormat::Rgb565.color_format());
    for (i, s) in stored.iter().enumerate() {
        c.framebuffer_mut().color[i] = pack_rgba(*s);
    }
    run(&mut c, &[A(gl::LOAD, 0.7), A(gl::ACCUM, 0.4), A(gl::RETURN, 1.1)]);
    for (i, want) in mesa.iter().enumerate() {
        assert_eq!(px(&mut c, i as u32, 0), *want, "pixel {i}");
    }
}
