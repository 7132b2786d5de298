//! The accumulation buffer (§4.2.3–4.2.4) in both storage modes (src/accum.rs): overflow
//! past ±1, 1000 ACCUM passes (drift and banding), NaN/Inf op values, MULT by 0, RETURN
//! under a colour mask and the scissor.
//!
//! Ground truth is a model written here from the documented arithmetic: float mode is f32
//! with RETURN clamping (NaN → 0) and rounding half to even; Mesa mode is Mesa's SNORM16
//! (`(GLshort)` of a float as x86-64 computes it: truncation, out-of-range and NaN → 0x8000_0000
//! whose low 16 bits are 0; wrapping 16-bit adds). rig/tests/accum.rs checks that model
//! against llvmpipe bit for bit; here it predicts every pixel of every hostile sequence.

use crate::*;
use glemu::internals::accum::AccumMode;
use glemu::internals::framebuffer::pack_rgba;
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, ContextConfig};

fn actx(mode: AccumMode, w: u32, h: u32) -> Context {
    Context::new(ContextConfig { accum_bits: 16, accum_mode: mode, ..Default::default() }, w, h)
}

/// C's (GLshort) of a float on x86-64 (cvttss2si, low 16 bits).
fn c_short(x: f32) -> i16 {
    let i = if x.is_nan() || !(-2147483648.0..2147483648.0).contains(&x) { i32::MIN } else { x as i32 };
    i as i16
}

/// Clamp to [0, 1] with NaN → 0, ×255, round half to even.
fn unorm8(x: f32) -> u8 {
    let x = if x > 0.0 { x } else { 0.0 };
    let x = if x < 1.0 { x } else { 1.0 };
    (x * 255.0).round_ties_even() as u8
}

#[derive(Clone, Copy, Debug)]
enum Op {
    ClearAccum(f32),
    Load(f32),
    Accum(f32),
    Mult(f32),
    Add(f32),
    Return(f32),
}

fn cmds(ops: &[Op]) -> Vec<Cmd> {
    let mut v = Vec::new();
    for &op in ops {
        match op {
            Op::ClearAccum(x) => {
                v.push(Cmd::ClearAccum([x; 4]));
                v.push(Cmd::Clear(gl::ACCUM_BUFFER_BIT));
            }
            Op::Load(x) => v.push(Cmd::Accum(gl::LOAD, x)),
            Op::Accum(x) => v.push(Cmd::Accum(gl::ACCUM, x)),
            Op::Mult(x) => v.push(Cmd::Accum(gl::MULT, x)),
            Op::Add(x) => v.push(Cmd::Accum(gl::ADD, x)),
            Op::Return(x) => v.push(Cmd::Accum(gl::RETURN, x)),
        }
    }
    v
}

/// The model: one channel of colour byte `k` through `ops`; the byte after the last RETURN.
fn model(mode: AccumMode, k: u8, ops: &[Op]) -> u8 {
    let c = k as f32 * (1.0 / 255.0);
    let mut out = k;
    match mode {
        AccumMode::Float => {
            let mut a = 0.0f32;
            for &op in ops {
                match op {
                    Op::ClearAccum(x) => a = x.clamp(-1.0, 1.0),
                    Op::Load(v) => a = c * v,
                    Op::Accum(v) => a += c * v,
                    Op::Mult(v) => a *= v,
                    Op::Add(v) => a += v,
                    Op::Return(v) => out = unorm8(a * v),
                }
            }
        }
        AccumMode::Mesa => {
            let mut a = 0i16;
            for &op in ops {
                match op {
                    Op::ClearAccum(x) => a = ((((65535.0 * x.clamp(-1.0, 1.0)) as i32) - 1) / 2) as i16,
                    Op::Load(v) => a = c_short(c * (v * 32767.0)),
                    Op::Accum(v) => a = a.wrapping_add(c_short(c * (v * 32767.0))),
                    Op::Mult(v) => a = c_short(a as f32 * v),
                    Op::Add(v) => a = a.wrapping_add(c_short(v * 32767.0)),
                    Op::Return(v) => out = unorm8(a as f32 * (v / 32767.0)),
                }
            }
        }
    }
    out
}

const KS: [u8; 4] = [0, 64, 200, 255];

/// A 4×1 buffer with colours (k, k, k, k) for k in KS, then `ops`, rendered twice; checks
/// every pixel against the model and the accumulation buffer's values (Mesa mode: 16-bit
/// integers; float mode: whatever f32 gives, NaN included, compared by `twice`).
fn check(mode: AccumMode, ops: &[Op]) {
    let mut c = twice(|| {
        let mut c = actx(mode, 4, 1);
        for (i, &k) in KS.iter().enumerate() {
            c.framebuffer_mut().color[i] = pack_rgba([k; 4]);
        }
        ok(&mut c, &cmds(ops));
        c
    });
    for (i, &k) in KS.iter().enumerate() {
        let want = model(mode, k, ops);
        assert_eq!(px(&mut c, i as u32, 0), [want; 4], "{mode:?} k = {k}: {ops:?}");
    }
    if mode == AccumMode::Mesa {
        let acc = c.framebuffer().accum.clone().unwrap();
        assert!(acc.iter().all(|a| a.fract() == 0.0 && (-32768.0..=32767.0).contains(a)), "{acc:?}");
    }
}

const MODES: [AccumMode; 2] = [AccumMode::Float, AccumMode::Mesa];

#[test]
fn overflow_past_plus_and_minus_one() {
    use Op::*;
    let seqs: [&[Op]; 7] = [
        &[Load(1.0), Accum(1.0), Return(1.0)],
        &[Load(1.0), Accum(1.0), Return(0.5)],
        &[Load(1.0), Add(1.0), Return(0.5)],
        &[Load(1.0), Mult(3.0), Return(0.25)],
        &[Load(-1.0), Add(-1.0), Mult(-1.0), Return(0.5)],
        &[ClearAccum(1.0), Accum(1.0), Return(0.5)],
        &[Load(1.0), Add(1e6), Add(-1e6), Return(1.0)],
    ];
    for mode in MODES {
        for ops in seqs {
            check(mode, ops);
        }
    }
    // Anchors (README, probed on llvmpipe): LOAD 1 + ACCUM 1 of white returns white in
    // float mode and black in Mesa mode (32767 + 32767 wraps to −2).
    let white2 = [Op::Load(1.0), Op::Accum(1.0), Op::Return(1.0)];
    assert_eq!(model(AccumMode::Float, 255, &white2), 255);
    assert_eq!(model(AccumMode::Mesa, 255, &white2), 0);
    // ½ of (2 × 200/255) in float mode is 200 again; Mesa wraps: 2 · 25698 = 51396 → −14140.
    assert_eq!(model(AccumMode::Float, 200, &white2[..2].iter().copied().chain([Op::Return(0.5)]).collect::<Vec<_>>()), 200);
    assert_eq!(model(AccumMode::Mesa, 200, &white2[..2].iter().copied().chain([Op::Return(0.5)]).collect::<Vec<_>>()), 0);
}

#[test]
fn a_thousand_accum_passes_drift_and_banding() {
    // 256×1, pixel x has colour x; 1000 × ACCUM(0.001), RETURN 1.
    let n = 1000;
    let run_mode = |mode: AccumMode| {
        let mut c = actx(mode, 256, 1);
        for k in 0..256 {
            c.framebuffer_mut().color[k] = pack_rgba([k as u8; 4]);
        }
        ok(&mut c, &[Cmd::Clear(gl::ACCUM_BUFFER_BIT)]);
        for _ in 0..n {
            c.submit(Cmd::Accum(gl::ACCUM, 0.001));
        }
        let acc = c.framebuffer().accum.clone().unwrap();
        ok(&mut c, &[Cmd::Accum(gl::RETURN, 1.0)]);
        (c, acc)
    };
    // Float: n f32 additions of terms below 1/1000 to a sum below 1, each rounding by at most
    // half an ulp of the sum (2⁻²⁵), so |acc − 1000 · c · 0.001f32| ≤ 1000 · 2⁻²⁵ ≈ 3.0e-5
    // (0.0076 of 1/255, far from the ½ LSB that would change the returned byte): every
    // value comes back exactly.
    let (mut c, acc) = run_mode(AccumMode::Float);
    let mut worst = 0.0f64;
    for k in 0..256 {
        let ideal = (k as f32 * (1.0 / 255.0)) as f64 * (0.001f32 as f64) * n as f64;
        let e = (acc[4 * k] as f64 - ideal).abs();
        worst = worst.max(e);
        assert_eq!(px(&mut c, k as u32, 0), [k as u8; 4], "float k = {k}");
    }
    assert!(worst <= 1000.0 * 2f64.powi(-25), "{worst}");
    eprintln!("1000 passes, float: worst |error| {worst:.3e} = {:.5} of 1/255", worst * 255.0);
    // Mesa: each pass adds trunc(c · 32.767) (0.001 · 32767 in f32): up to 1 unit of 1/32767
    // lost per pass, 1000 in all = 7.8/255; no wrap (1000 · 32 < 32767). The model gives the
    // exact bytes; the drift is always downwards.
    let (mut c, _) = run_mode(AccumMode::Mesa);
    let ops: Vec<Op> = std::iter::repeat_n(Op::Accum(0.001), n).chain([Op::Return(1.0)]).collect();
    let mut drift = Vec::new();
    for k in 0..256 {
        let want = model(AccumMode::Mesa, k as u8, &ops);
        assert_eq!(px(&mut c, k as u32, 0), [want; 4], "mesa k = {k}");
        drift.push(k - want as i32);
    }
    assert!(drift.iter().all(|&d| (0..=8).contains(&d)), "{drift:?}");
    let max = *drift.iter().max().unwrap();
    let flat = (1..256).filter(|&k| model(AccumMode::Mesa, k as u8, &ops) == model(AccumMode::Mesa, k as u8 - 1, &ops)).count();
    eprintln!("1000 passes, Mesa: drift 0..={max} LSB (mean {:.2}); {flat} of 255 ramp steps flattened (bands)", drift.iter().sum::<i32>() as f64 / 256.0);
    assert!(max >= 4, "truncation drift is visible: {max}");
    // Banding: each pass adds an integer 0..=32 units of 1/32767 (trunc of c · 32.767), so
    // the 256 input levels come back as only 33 output levels, 7.8 LSB apart.
    let levels: std::collections::BTreeSet<u8> = (0..256).map(|k| model(AccumMode::Mesa, k as u8, &ops)).collect();
    assert_eq!(levels.len(), 33, "{levels:?}");
    assert_eq!(flat, 255 - 32);
    // Deterministic: a second run gives the same bytes.
    let (mut c2, _) = run_mode(AccumMode::Mesa);
    assert!(snapshot(&mut c) == snapshot(&mut c2));
}

#[test]
fn nan_and_infinite_values_for_every_op() {
    use Op::*;
    for mode in MODES {
        for v in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 3.0e38] {
            check(mode, &[Load(v), Return(1.0)]);
            check(mode, &[Load(0.5), Accum(v), Return(1.0)]);
            check(mode, &[Load(0.5), Mult(v), Return(1.0)]);
            check(mode, &[Load(0.5), Add(v), Return(1.0)]);
            check(mode, &[Load(0.5), Return(v)]);
            check(mode, &[Load(0.5), Add(v), Mult(0.0), Return(1.0)]);
        }
        // glClearAccum(NaN): 0 in float mode, −1 in Mesa mode (README); RETURN gives black.
        let mut c = twice(|| {
            let mut c = actx(mode, 2, 1);
            ok(&mut c, &[Cmd::ClearAccum([f32::NAN; 4]), Cmd::Clear(gl::ACCUM_BUFFER_BIT), Cmd::Accum(gl::RETURN, -1.0)]);
            c
        });
        let want = if mode == AccumMode::Mesa { 255 } else { 0 }; // −1 · −1 = 1 in Mesa mode
        assert_eq!(px(&mut c, 0, 0), [want; 4], "{mode:?}");
        // The stored clear value as glGet reports it: finite (Mesa: −1).
        let got: Vec<f32> = c.get(gl::ACCUM_CLEAR_VALUE).unwrap().to_floats().collect();
        assert_eq!(got, vec![if mode == AccumMode::Mesa { -1.0 } else { 0.0 }; 4], "{mode:?}");
        // Float mode keeps a NaN LOAD in the accumulation buffer (values outside [−1, 1]
        // are undefined and kept); RETURN turns it into 0, so it never reaches a pixel.
        let mut c = actx(mode, 2, 1);
        c.framebuffer_mut().color.fill(pack_rgba([200; 4]));
        ok(&mut c, &[Cmd::Accum(gl::LOAD, f32::NAN)]);
        let nan_stored = c.framebuffer().accum.as_ref().unwrap().iter().all(|a| a.is_nan());
        assert_eq!(nan_stored, mode == AccumMode::Float, "{mode:?}");
        ok(&mut c, &[Cmd::Accum(gl::RETURN, 1.0)]);
        assert_eq!(px(&mut c, 1, 0), [0; 4]);
    }
}

#[test]
fn nan_and_inf_agree_with_llvmpipe_in_mesa_mode() {
    // Probed on llvmpipe (Mesa 22.3.6, 16-bit accumulation, colours 0, 64, 200, 255; a C
    // program reading back with glReadPixels): the bytes of each sequence; no GL error.
    use Op::*;
    let inf = f32::INFINITY;
    let probed: [(&[Op], [u8; 4]); 8] = [
        (&[Load(f32::NAN), Return(1.0)], [0, 0, 0, 0]),
        (&[Load(0.5), Accum(inf), Return(1.0)], [0, 32, 100, 127]),
        (&[Load(0.5), Mult(f32::NAN), Return(1.0)], [0, 0, 0, 0]),
        (&[Load(0.5), Add(-inf), Return(1.0)], [0, 32, 100, 127]),
        (&[Load(0.5), Return(inf)], [0, 255, 255, 255]),
        (&[Load(0.5), Return(f32::NAN)], [0, 0, 0, 0]),
        (&[Load(1.0), Mult(3e38), Return(1.0)], [0, 0, 0, 0]),
        (&[Load(-1.0), Mult(-0.0), Return(inf)], [0, 0, 0, 0]),
    ];
    for (ops, want) in probed {
        for (i, &k) in KS.iter().enumerate() {
            assert_eq!(model(AccumMode::Mesa, k, ops), want[i], "model, k = {k}: {ops:?}");
        }
        check(AccumMode::Mesa, ops);
    }
}

#[test]
fn mult_by_zero() {
    use Op::*;
    for mode in MODES {
        for z in [0.0f32, -0.0] {
            check(mode, &[Load(1.0), Mult(z), Return(1.0)]);
            check(mode, &[Load(1.0), Mult(z), Accum(1.0), Return(1.0)]);
            check(mode, &[Load(-1.0), Mult(z), Return(f32::INFINITY)]);
        }
        // MULT 0 leaves black whatever was loaded.
        assert!(KS.iter().all(|&k| model(mode, k, &[Load(1.0), Mult(0.0), Return(1.0)]) == 0));
    }
}

#[test]
fn return_under_colour_mask_and_scissor() {
    for mode in MODES {
        let mut c = twice(|| {
            let mut c = actx(mode, 8, 8);
            for y in 0..8u32 {
                for x in 0..8u32 {
                    c.framebuffer_mut().color[(y * 8 + x) as usize] = pack_rgba([(x * 30) as u8, (y * 30) as u8, 100, 200]);
                }
            }
            ok(&mut c, &[
                Cmd::Accum(gl::LOAD, 1.0),
                Cmd::ClearColor([10.0 / 255.0, 20.0 / 255.0, 30.0 / 255.0, 40.0 / 255.0]),
                Cmd::Clear(gl::COLOR_BUFFER_BIT),
                Cmd::Scissor(2, 3, 4, 2),
                Cmd::Enable(gl::SCISSOR_TEST),
                // ACCUM under the scissor: only the box doubles.
                Cmd::Accum(gl::ACCUM, 1.0),
                Cmd::ColorMask([true, false, true, false]),
                Cmd::Accum(gl::RETURN, 0.5),
            ]);
            c
        });
        for y in 0..8u32 {
            for x in 0..8u32 {
                let inside = (2..6).contains(&x) && (3..5).contains(&y);
                let p = px(&mut c, x, y);
                if inside {
                    // ACCUM read the cleared buffer: (c + clear) · ½, an integer byte for
                    // red (15x + 5) and blue (65); Mesa's truncation loses < 2/32767, far
                    // below ½ LSB, and nothing wraps (sums ≤ 160/255). Green and alpha
                    // are masked: the clear colour stays.
                    assert_eq!(p, [(x * 15 + 5) as u8, 20, 65, 40], "{mode:?} ({x},{y})");
                } else {
                    assert_eq!(p, [10, 20, 30, 40], "{mode:?} ({x},{y})");
                }
            }
        }
        // Outside the box the accumulation buffer still holds the LOAD (c, not c + clear).
        let acc = c.framebuffer().accum.clone().unwrap();
        let unit = if mode == AccumMode::Mesa { 32767.0 } else { 1.0 };
        let red = |x: u32, y: u32| acc[4 * (y * 8 + x) as usize] / unit;
        assert!((red(7, 0) - 210.0 / 255.0).abs() < 1e-4, "{}", red(7, 0));
        assert!((red(5, 4) - 160.0 / 255.0).abs() < 1e-4, "{}", red(5, 4));
    }
}
