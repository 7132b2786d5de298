//! Fragment pipeline tests: the specialised stages against the general path, and each op
//! through the whole pipeline against hand computation.

use super::*;
use crate::framebuffer::{pack_rgba, unpack_rgba, FbConfig, Framebuffer};
use crate::raster::{var, Plane, Planes, SpanSink};
use crate::state::fragment::{BlendEquation, BlendFactor, CompareFunc, FogMode, StencilOp};
use crate::state::State;

/// xorshift64*: deterministic pseudo-random numbers for the equivalence test.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn f(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn bool(&mut self) -> bool {
        self.next() & 1 == 1
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len() as u64) as usize]
    }
}

const W: u32 = 70;
const H: u32 = 6;

fn cfg() -> FbConfig {
    FbConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 0 }
}

fn filled_fb(rng: &mut Rng, c: FbConfig) -> Framebuffer {
    let mut fb = Framebuffer::new(W, H, c);
    for p in fb.color.iter_mut() {
        *p = rng.next() as u32;
    }
    let max = fb.depth_max() as u64;
    for d in fb.depth.iter_mut() {
        *d = (rng.next() % (max + 1)) as u32;
    }
    for s in fb.stencil.iter_mut() {
        // Few distinct values so stencil EQUAL / NOTEQUAL both happen.
        *s = rng.pick(&[0u8, 1, 2, 255, 254, 128]);
    }
    fb
}

fn random_planes(rng: &mut Rng) -> Planes {
    let mut p = Planes::default();
    let small = |r: &mut Rng| r.f(-0.02, 0.02);
    p.inv_w = Plane { a: small(rng) * 0.1, b: small(rng) * 0.1, c: rng.f(0.5, 2.0) };
    p.z = Plane { a: rng.f(-0.03, 0.03), b: rng.f(-0.05, 0.05), c: rng.f(-0.05, 1.05) };
    for i in 0..12 {
        p.var[i] = Plane { a: small(rng), b: small(rng), c: rng.f(-0.2, 1.3) };
    }
    p.var[var::FOG] = Plane { a: rng.f(-0.05, 0.1), b: rng.f(-0.1, 0.1), c: rng.f(-1.0, 12.0) };
    p.n_var = 12;
    p.front_facing = rng.bool();
    p
}

fn random_state(rng: &mut Rng) -> (State, FragmentInputs) {
    use BlendFactor::*;
    let mut st = State::default();
    let funcs = CompareFunc::ALL;
    let ops = [
        StencilOp::Keep,
        StencilOp::Zero,
        StencilOp::Replace,
        StencilOp::Incr,
        StencilOp::Decr,
        StencilOp::Invert,
        StencilOp::IncrWrap,
        StencilOp::DecrWrap,
    ];
    let factors = [
        Zero, One, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor, SrcAlpha, OneMinusSrcAlpha, DstAlpha,
        OneMinusDstAlpha, ConstantColor, OneMinusConstantColor, ConstantAlpha, OneMinusConstantAlpha, SrcAlphaSaturate,
    ];
    let eqs = [BlendEquation::Add, BlendEquation::Subtract, BlendEquation::ReverseSubtract, BlendEquation::Min, BlendEquation::Max];
    let e = &mut st.enables;
    e.depth_test = rng.below(4) != 0;
    e.stencil_test = rng.below(3) == 0;
    e.alpha_test = rng.below(3) == 0;
    e.blend = rng.bool();
    e.fog = rng.bool();
    // The logical operation (§4.1.10) now and then, over blending or not; any of the sixteen.
    e.color_logic_op = rng.below(5) == 0;
    st.color.logic_op = crate::state::fragment::LogicOp::from_gl(crate::gl_enums::CLEAR + rng.below(16) as u32).unwrap();
    st.depth.func = rng.pick(&funcs);
    st.depth.write = rng.below(4) != 0;
    for f in [&mut st.stencil.front, &mut st.stencil.back] {
        f.func = rng.pick(&funcs);
        f.reference = rng.pick(&[0, 1, 2, 128, 255, 300]);
        f.value_mask = rng.pick(&[!0, 0xff, 0x0f, 0x80]);
        f.write_mask = rng.pick(&[!0, 0xff, 0xf0, 0]);
        f.sfail = rng.pick(&ops);
        f.dpfail = rng.pick(&ops);
        f.dppass = rng.pick(&ops);
    }
    let c = &mut st.color;
    c.alpha_func = rng.pick(&funcs);
    c.alpha_ref = rng.f(0.0, 1.0);
    // Half the time one of the fixed blend modes, otherwise anything.
    if rng.bool() {
        let (s, d) = rng.pick(&[(SrcAlpha, OneMinusSrcAlpha), (One, One), (One, OneMinusSrcAlpha), (DstColor, Zero), (One, Zero)]);
        (c.src_rgb, c.dst_rgb, c.src_alpha, c.dst_alpha) = (s, d, s, d);
    } else {
        c.src_rgb = rng.pick(&factors);
        c.dst_rgb = rng.pick(&factors);
        c.src_alpha = rng.pick(&factors);
        c.dst_alpha = rng.pick(&factors);
        c.eq_rgb = rng.pick(&eqs);
        c.eq_alpha = rng.pick(&eqs);
    }
    c.blend_color = [rng.f(0.0, 1.0), rng.f(0.0, 1.0), rng.f(0.0, 1.0), rng.f(0.0, 1.0)];
    c.color_mask = if rng.bool() { [true; 4] } else { [rng.bool(), rng.bool(), rng.bool(), rng.bool()] };
    let f = &mut st.fog;
    f.mode = rng.pick(&[FogMode::Linear, FogMode::Exp, FogMode::Exp2]);
    f.density = rng.f(0.0, 0.5);
    f.start = rng.f(-1.0, 3.0);
    f.end = f.start + rng.pick(&[0.0, 1.0, 8.0]);
    f.color = [rng.f(0.0, 1.0), rng.f(0.0, 1.0), rng.f(0.0, 1.0), 1.0];
    (st, FragmentInputs { color_sum: rng.bool(), ..Default::default() })
}

fn draw(path: &FragmentPath, fb: &mut Framebuffer, planes: &Planes, spans: &[(i32, i32, i32)]) {
    let mut sink = FragmentSink::new(path, fb);
    for &(y, x0, x1) in spans {
        sink.span(planes, y, x0, x1);
    }
}

#[test]
fn specialised_paths_match_general_path() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut names = std::collections::BTreeSet::new();
    for case in 0..3000 {
        let (st, inp) = random_state(&mut rng);
        let c = if case % 7 == 0 { FbConfig { depth_bits: 16, stencil_bits: 0, accum_bits: 0 } } else { cfg() };
        let mut fb0 = filled_fb(&mut rng, c);
        if case % 5 == 0 {
            use crate::framebuffer::ColorFormat;
            fb0.set_color_format(rng.pick(&[ColorFormat::Rgb8, ColorFormat::Rgb565]));
        }
        let fast = FragmentPath::new(&st, &fb0, &inp);
        let scalar = FragmentPath::new_at(&st, &fb0, &inp, crate::simd::Isa::SCALAR);
        let general = FragmentPath::general(&st, &fb0, &inp);
        names.insert(fast.describe());
        names.insert(scalar.describe());
        // Two overlapping primitives so the second sees the first's depth/stencil writes.
        let spans: Vec<(i32, i32, i32)> = (0..H as i32).map(|y| (y, y * 3 - 4, W as i32 - y)).collect();
        let (p1, p2) = (random_planes(&mut rng), random_planes(&mut rng));
        let (mut a, mut b, mut c) = (fb0.clone(), fb0.clone(), fb0.clone());
        for p in [&p1, &p2] {
            draw(&fast, &mut a, p, &spans);
            draw(&general, &mut b, p, &spans);
            draw(&scalar, &mut c, p, &spans);
        }
        for (x, name) in [(&a, fast.describe()), (&c, scalar.describe())] {
            let ctx = format!("case {case}: {name} state {:?}", fast.k);
            let first = |x: &[u32], y: &[u32]| x.iter().zip(y).position(|(p, q)| p != q);
            assert_eq!(first(&x.color, &b.color), None, "colour differs, {ctx}");
            assert_eq!(first(&x.depth, &b.depth), None, "depth differs, {ctx}");
            assert_eq!(x.stencil.iter().zip(&b.stencil).position(|(p, q)| p != q), None, "stencil differs, {ctx}");
        }
    }
    // The random states reach many distinct stage combinations.
    assert!(names.len() > 40, "only {} combinations: {names:?}", names.len());
}

/// The fused opaque path (LESS / LEQUAL depth test with writes, 16 or 24 bits, optional
/// colour sum, RGBA / RGB / 565 buffers), at every SIMD level up to the run-time one, against the general path.
#[test]
fn fused_path_matches_general_path() {
    let mut rng = Rng(0x5EED_F00D);
    let mut seen = std::collections::BTreeSet::new();
    for case in 0..400 {
        let mut st = State::default();
        st.enables.depth_test = true;
        st.depth.func = if rng.bool() { CompareFunc::Less } else { CompareFunc::Lequal };
        let inp = FragmentInputs { color_sum: rng.bool(), ..Default::default() };
        let c = FbConfig { depth_bits: if case % 3 == 0 { 16 } else { 24 }, stencil_bits: 8, accum_bits: 0 };
        let mut fb0 = filled_fb(&mut rng, c);
        if case % 4 == 0 {
            use crate::framebuffer::ColorFormat;
            fb0.set_color_format(rng.pick(&[ColorFormat::Rgb8, ColorFormat::Rgb565]));
        }
        let paths: Vec<FragmentPath> = crate::simd::isa().levels().into_iter().map(|l| FragmentPath::new_at(&st, &fb0, &inp, l)).collect();
        let general = FragmentPath::general(&st, &fb0, &inp);
        // Spans of every length from 1 to W (vector bodies and scalar tails).
        let spans: Vec<(i32, i32, i32)> = (0..H as i32).map(|y| (y, (case as i32 * 7 + y * 11) % W as i32, W as i32)).collect();
        let (p1, p2) = (random_planes(&mut rng), random_planes(&mut rng));
        let mut want = fb0.clone();
        for p in [&p1, &p2] {
            draw(&general, &mut want, p, &spans);
        }
        for path in &paths {
            assert!(path.describe().contains("fused"), "{}", path.describe());
            seen.insert(path.describe());
            let mut got = fb0.clone();
            for p in [&p1, &p2] {
                draw(path, &mut got, p, &spans);
            }
            assert_eq!(got.color, want.color, "case {case}: {}", path.describe());
            assert_eq!(got.depth, want.depth, "case {case}: {}", path.describe());
        }
    }
    assert!(seen.iter().any(|n| n.contains("fused ")) && seen.len() >= 1, "{seen:?}");
}

/// A flat fragment source: colour `rgba`, depth `z`, w = 1.
fn flat(rgba: [f32; 4], z: f32) -> Planes {
    let mut p = Planes::default();
    for i in 0..4 {
        p.var[var::COLOR + i] = Plane::constant(rgba[i]);
    }
    p.z = Plane::constant(z);
    p.n_var = 4;
    p
}

/// Draw pixel (0, 0) with both the specialised and the general path; they must agree.
fn one_pixel(st: &State, fb: &mut Framebuffer, p: &Planes, inp: FragmentInputs) {
    let mut fast = fb.clone();
    draw(&FragmentPath::new(st, fb, &inp), &mut fast, p, &[(0, 0, 1)]);
    let general = FragmentPath::general(st, fb, &inp);
    draw(&general, fb, p, &[(0, 0, 1)]);
    assert_eq!((&fast.color, &fast.depth, &fast.stencil), (&fb.color, &fb.depth, &fb.stencil));
}

#[test]
fn every_depth_func() {
    let stored = 0x80_0000u32; // 0.5 in 24 bits (8388607.5 rounds to even 8388608)
    for (z, expect) in [(0.25f32, [false, true, false, true, false, true, false, true]),
                        (0.5, [false, false, true, true, false, false, true, true]),
                        (0.75, [false, false, false, false, true, true, true, true])] {
        for (fi, f) in CompareFunc::ALL.iter().enumerate() {
            let mut st = State::default();
            st.enables.depth_test = true;
            st.depth.func = *f;
            let mut fb = Framebuffer::new(1, 1, cfg());
            fb.depth[0] = stored;
            one_pixel(&st, &mut fb, &flat([1.0, 0.0, 0.0, 1.0], z), FragmentInputs::default());
            let passed = fb.color[0] != 0;
            assert_eq!(passed, expect[fi], "{f:?} z = {z}");
            let want_depth = if passed { super::convert::depth_fixed(z, 16_777_215.0) } else { stored };
            assert_eq!(fb.depth[0], want_depth, "{f:?} z = {z}: depth written iff passed");
        }
    }
    // Write mask off: passes but keeps the stored depth; test disabled: never writes.
    let mut st = State::default();
    st.enables.depth_test = true;
    st.depth.write = false;
    let mut fb = Framebuffer::new(1, 1, cfg());
    fb.depth[0] = stored;
    one_pixel(&st, &mut fb, &flat([1.0; 4], 0.1), FragmentInputs::default());
    assert_eq!((fb.color[0], fb.depth[0]), (u32::MAX, stored));
    st.enables.depth_test = false;
    st.depth.write = true;
    one_pixel(&st, &mut fb, &flat([1.0; 4], 0.9), FragmentInputs::default());
    assert_eq!(fb.depth[0], stored, "disabled depth test does not write depth");
    // 16 and 32 bits.
    for bits in [16, 32] {
        let mut st = State::default();
        st.enables.depth_test = true;
        let mut fb = Framebuffer::new(1, 1, FbConfig { depth_bits: bits, ..cfg() });
        fb.depth[0] = fb.depth_max();
        one_pixel(&st, &mut fb, &flat([1.0; 4], 0.5), FragmentInputs::default());
        let want = (0.5 * fb.depth_max() as f64).round_ties_even() as u32;
        assert_eq!(fb.depth[0], want, "{bits} bits");
    }
}

#[test]
fn stencil_ops_and_faces() {
    let mut st = State::default();
    st.enables.stencil_test = true;
    st.enables.depth_test = true;
    st.depth.func = CompareFunc::Less;
    let f = &mut st.stencil.front;
    (f.func, f.reference, f.sfail, f.dpfail, f.dppass) = (CompareFunc::Equal, 5, StencilOp::Invert, StencilOp::DecrWrap, StencilOp::IncrWrap);
    let b = &mut st.stencil.back;
    (b.func, b.reference, b.sfail, b.dpfail, b.dppass) = (CompareFunc::Always, 9, StencilOp::Zero, StencilOp::Replace, StencilOp::Incr);
    // (stored stencil, stored depth, front facing, fragment z) → (stencil after, coloured?)
    let cases = [
        (5u8, 0.5f32, true, 0.25f32, 6u8, true),   // stencil pass, depth pass → INCR_WRAP
        (250, 0.5, true, 0.25, 5, false),            // stencil fail (250 ≠ 5) → INVERT
        (5, 0.5, true, 0.75, 4, false),              // depth fail → DECR_WRAP
        (0, 0.5, true, 0.75, 255, false),            // stencil fail (0 ≠ 5) → INVERT
        (77, 0.5, false, 0.25, 78, true),            // back face: ALWAYS, pass → INCR
        (77, 0.5, false, 0.75, 9, false),            // back face depth fail → REPLACE 9
    ];
    for (i, &(s0, d0, front, z, s1, coloured)) in cases.iter().enumerate() {
        let mut fb = Framebuffer::new(1, 1, cfg());
        fb.stencil[0] = s0;
        fb.depth[0] = super::convert::depth_fixed(d0, 16_777_215.0);
        let mut p = flat([0.0, 1.0, 0.0, 1.0], z);
        p.front_facing = front;
        one_pixel(&st, &mut fb, &p, FragmentInputs::default());
        assert_eq!(fb.stencil[0], s1, "case {i}");
        assert_eq!(fb.color[0] != 0, coloured, "case {i}");
    }
}

#[test]
fn blending_through_the_pipeline() {
    let mut st = State::default();
    st.enables.blend = true;
    st.color.src_rgb = BlendFactor::SrcAlpha;
    st.color.src_alpha = BlendFactor::SrcAlpha;
    st.color.dst_rgb = BlendFactor::OneMinusSrcAlpha;
    st.color.dst_alpha = BlendFactor::OneMinusSrcAlpha;
    let mut fb = Framebuffer::new(1, 1, cfg());
    fb.color[0] = pack_rgba([0, 0, 255, 255]);
    // Source (1, 0, 0, 0.5): alpha 0.5 → 128 (tie to even); red 255·128/255 = 128,
    // blue 255·127/255 = 127; alpha 128·128/255 = 64.25 → 64, + 255·127/255 = 127 → 191.
    one_pixel(&st, &mut fb, &flat([1.0, 0.0, 0.0, 0.5], 0.5), FragmentInputs::default());
    assert_eq!(unpack_rgba(fb.color[0]), [128, 0, 127, 191]);
    // Subtract with the constant colour.
    st.color.eq_rgb = BlendEquation::ReverseSubtract;
    st.color.src_rgb = BlendFactor::ConstantColor;
    st.color.dst_rgb = BlendFactor::One;
    st.color.blend_color = [1.0, 0.5, 0.0, 0.0];
    fb.color[0] = pack_rgba([200, 200, 200, 255]);
    // dst − src·const: 200 − 100 = 100, 200 − 50·128/255 (25) = 175, 200 − 0 = 200.
    one_pixel(&st, &mut fb, &flat([100.0 / 255.0, 50.0 / 255.0, 1.0, 1.0], 0.5), FragmentInputs::default());
    assert_eq!(&unpack_rgba(fb.color[0])[..3], &[100, 175, 200]);
}

#[test]
fn colour_mask_and_draw_buffer_none() {
    let mut st = State::default();
    st.color.color_mask = [true, false, true, false];
    let mut fb = Framebuffer::new(1, 1, cfg());
    fb.color[0] = pack_rgba([1, 2, 3, 4]);
    one_pixel(&st, &mut fb, &flat([1.0; 4], 0.5), FragmentInputs::default());
    assert_eq!(unpack_rgba(fb.color[0]), [255, 2, 255, 4]);
    st.color.color_mask = [true; 4];
    st.color.draw_buffer = crate::gl_enums::NONE;
    one_pixel(&st, &mut fb, &flat([0.0; 4], 0.5), FragmentInputs::default());
    assert_eq!(unpack_rgba(fb.color[0]), [255, 2, 255, 4]);
}

#[test]
fn fog_alpha_test_and_colour_sum() {
    let mut st = State::default();
    st.enables.fog = true;
    st.fog.mode = FogMode::Linear;
    (st.fog.start, st.fog.end) = (0.0, 4.0);
    st.fog.color = [0.0, 0.0, 1.0, 1.0];
    let mut p = flat([1.0, 0.0, 0.0, 1.0], 0.5);
    p.var[var::FOG] = Plane::constant(1.0); // f = 3/4
    let mut fb = Framebuffer::new(1, 1, cfg());
    one_pixel(&st, &mut fb, &p, FragmentInputs::default());
    // R 0.75 → 191.25 → 191; B 0.25 → 63.75 → 64.
    assert_eq!(unpack_rgba(fb.color[0]), [191, 0, 64, 255]);
    st.fog.mode = FogMode::Exp2;
    st.fog.density = 0.5;
    p.var[var::FOG] = Plane::constant(2.0); // f = e^-1
    one_pixel(&st, &mut fb, &p, FragmentInputs::default());
    let f = (-1.0f32).exp();
    assert_eq!(unpack_rgba(fb.color[0]), [super::convert::unorm8(f), 0, super::convert::unorm8(1.0 - f), 255]);
    // Colour sum adds the secondary RGB (clamped), not its alpha.
    let mut st = State::default();
    let mut p = flat([0.5, 0.25, 0.9, 0.5], 0.5);
    for (i, v) in [0.25f32, 0.5, 0.5, 0.5].iter().enumerate() {
        p.var[var::SPEC + i] = Plane::constant(*v);
    }
    p.n_var = 8;
    let mut fb = Framebuffer::new(1, 1, cfg());
    one_pixel(&st, &mut fb, &p, FragmentInputs { color_sum: true, ..Default::default() });
    assert_eq!(unpack_rgba(fb.color[0]), [191, 191, 255, 128]);
    // Alpha test GREATER 0.5: alpha 0.5 fails, 0.6 passes.
    st.enables.alpha_test = true;
    st.color.alpha_func = CompareFunc::Greater;
    st.color.alpha_ref = 0.5;
    fb.color[0] = 0;
    one_pixel(&st, &mut fb, &flat([1.0, 1.0, 1.0, 0.5], 0.5), FragmentInputs::default());
    assert_eq!(fb.color[0], 0);
    one_pixel(&st, &mut fb, &flat([1.0, 1.0, 1.0, 0.6], 0.5), FragmentInputs::default());
    assert_eq!(unpack_rgba(fb.color[0]), [255, 255, 255, 153]);
}

#[test]
fn perspective_correct_colour_and_spans_clipped() {
    // Colour 0 at x = 0 (w = 1) to 1 at x = 10 (w = 4): the planes hold c/w and 1/w.
    let (w0, w1) = (1.0f32, 4.0f32);
    let mut p = Planes::default();
    p.inv_w = Plane { a: (1.0 / w1 - 1.0 / w0) / 10.0, b: 0.0, c: 1.0 / w0 };
    p.var[var::COLOR] = Plane { a: (1.0 / w1) / 10.0, b: 0.0, c: 0.0 };
    p.var[var::COLOR + 3] = Plane { a: (1.0 / w1 - 1.0 / w0) / 10.0, b: 0.0, c: 1.0 / w0 };
    p.n_var = 4;
    let st = State::default();
    let mut fb = Framebuffer::new(10, 1, cfg());
    let path = FragmentPath::new(&st, &fb, &FragmentInputs::default());
    // Spans beyond the buffer are clipped, never a panic.
    draw(&path, &mut fb, &p, &[(0, -5, 100), (1, 0, 10), (-1, 0, 10)]);
    for x in 0..10 {
        let t = (x as f32 + 0.5) / 10.0;
        // Perspective-correct: c = (t/w1) / ((1−t)/w0 + t/w1).
        let want = (t / w1) / ((1.0 - t) / w0 + t / w1);
        let got = unpack_rgba(fb.color[x]);
        assert!((got[0] as f32 - want * 255.0).abs() <= 0.5 + 1e-3, "x {x}: {} vs {}", got[0], want * 255.0);
        assert_eq!(got[3], 255, "alpha plane is 1/w: alpha = 1");
    }
}

#[test]
fn bands_render_like_the_whole_buffer() {
    let mut rng = Rng(42);
    let (st, inp) = random_state(&mut rng);
    let fb0 = filled_fb(&mut rng, cfg());
    let path = FragmentPath::new(&st, &fb0, &inp);
    let planes = random_planes(&mut rng);
    let spans: Vec<_> = (0..H as i32).map(|y| (y, 0, W as i32)).collect();
    let mut whole = fb0.clone();
    draw(&path, &mut whole, &planes, &spans);
    let mut banded = fb0.clone();
    for band in banded.bands_mut(4) {
        let mut sink = FragmentSink::with_view(&path, band);
        for &(y, x0, x1) in &spans {
            sink.span(&planes, y, x0, x1);
        }
    }
    assert_eq!(whole.color, banded.color);
    assert_eq!(whole.depth, banded.depth);
}

#[test]
fn nan_and_infinite_planes_do_not_panic() {
    let mut rng = Rng(99);
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.0] {
        for _ in 0..20 {
            let (mut st, inp) = random_state(&mut rng);
            st.enables.depth_test = true;
            let mut p = random_planes(&mut rng);
            p.inv_w = Plane::constant(bad); // 0 gives w = ∞
            p.z.a = bad;
            p.var[var::FOG].c = bad;
            p.var[var::COLOR + 1].b = bad;
            let fb0 = filled_fb(&mut rng, cfg());
            let (mut a, mut b) = (fb0.clone(), fb0.clone());
            draw(&FragmentPath::new(&st, &fb0, &inp), &mut a, &p, &[(0, 0, W as i32), (3, 10, 20)]);
            draw(&FragmentPath::general(&st, &fb0, &inp), &mut b, &p, &[(0, 0, W as i32), (3, 10, 20)]);
            assert_eq!((a.color, a.depth, a.stencil), (b.color, b.depth, b.stencil), "{bad}");
        }
    }
}

#[test]
fn rgb565_and_rgb_buffers_quantise_writes() {
    use crate::framebuffer::ColorFormat;
    // Probed on Mesa 22.3.6 llvmpipe (OSMESA_RGB_565): (10, 100, 200)/255 reads back
    // (8, 101, 206, 255); on OSMESA_RGB, DST_ALPHA blending of white over any colour gives
    // white (destination alpha is 1).
    let st = State::default();
    let mut fb = Framebuffer::new(1, 1, cfg());
    fb.set_color_format(ColorFormat::Rgb565);
    one_pixel(&st, &mut fb, &flat([10.0 / 255.0, 100.0 / 255.0, 200.0 / 255.0, 0.3], 0.5), FragmentInputs::default());
    assert_eq!(unpack_rgba(fb.color[0]), [8, 101, 206, 255]);
    let mut st = State::default();
    st.enables.blend = true;
    st.color.src_rgb = BlendFactor::DstAlpha;
    let mut fb = Framebuffer::new(1, 1, cfg());
    fb.color[0] = pack_rgba([51, 102, 153, 76]);
    fb.set_color_format(ColorFormat::Rgb8);
    one_pixel(&st, &mut fb, &flat([1.0; 4], 0.5), FragmentInputs::default());
    assert_eq!(unpack_rgba(fb.color[0]), [255; 4]);
}

/// Flat-shaded perspective triangles (every vertex carries the provoking colour, 1/w
/// varies): the constant-colour fused variant (taken when `flat.rs` proves the colour
/// constant) gives the pixels of the general path, which shades every fragment. Colours on
/// and near unorm8 rounding ties are included, so the refusals are exercised too.
#[test]
fn constant_colour_triangles_match_general_path() {
    use crate::raster::triangle::{rasterize, TriParams};
    use crate::raster::{ClipRect, WinVertex};
    let mut rng = Rng(0xF1A7_C0DE);
    let (mut flat_tris, mut refused) = (0, 0);
    let clip = ClipRect { x0: 0, y0: 0, x1: W as i32, y1: H as i32 };
    for case in 0..300 {
        let mut st = State::default();
        st.enables.depth_test = true;
        st.depth.func = if rng.bool() { CompareFunc::Less } else { CompareFunc::Lequal };
        let inp = FragmentInputs { color_sum: case % 3 == 0, ..Default::default() };
        let mut fb0 = filled_fb(&mut rng, cfg());
        if case % 4 == 0 {
            use crate::framebuffer::ColorFormat;
            fb0.set_color_format(rng.pick(&[ColorFormat::Rgb8, ColorFormat::Rgb565]));
        }
        let colour = |r: &mut Rng| match r.below(12) {
            // On a tie (k + ½)/255, a few ulps off one, or anywhere (also outside [0, 1]).
            0 => (r.below(255) as f32 + 0.5) / 255.0,
            1 => f32::from_bits(((r.below(255) as f32 + 0.5) / 255.0).to_bits().wrapping_add(r.below(9) as u32).wrapping_sub(4)),
            _ => r.f(-0.1, 1.1),
        };
        let tris: Vec<[WinVertex; 3]> = (0..4)
            .map(|_| {
                let mut c = [0.0f32; 8];
                c.iter_mut().for_each(|v| *v = colour(&mut rng));
                [0, 1, 2].map(|_| {
                    let mut v = WinVertex { x: rng.f(-10.0, W as f32 + 10.0), y: rng.f(-3.0, H as f32 + 3.0), z: rng.f(0.0, 1.0), ..Default::default() };
                    v.inv_w = rng.f(0.3, 1.0);
                    v.var[..8].copy_from_slice(&c);
                    v
                })
            })
            .collect();
        let p = TriParams { n_var: 12, ..Default::default() };
        let general = FragmentPath::general(&st, &fb0, &inp);
        let mut want = fb0.clone();
        for t in &tris {
            rasterize(t, &p, &clip, &mut FragmentSink::new(&general, &mut want));
        }
        for path in crate::simd::isa().levels().into_iter().map(|l| FragmentPath::new_at(&st, &fb0, &inp, l)) {
            assert!(path.flat_spec().is_some(), "{}", path.describe());
            let mut got = fb0.clone();
            for t in &tris {
                let planes = crate::raster::triangle::triangle_planes(t, &p);
                match path.flat_color(&planes, (0, 0, W as i32 - 1, H as i32 - 1)) {
                    Some(_) => flat_tris += 1,
                    None => refused += 1,
                }
                rasterize(t, &p, &clip, &mut FragmentSink::new(&path, &mut got));
            }
            assert_eq!(got.color, want.color, "case {case}: {}", path.describe());
            assert_eq!(got.depth, want.depth, "case {case}: {}", path.describe());
        }
    }
    // Most triangles take the constant path; the ties are refused (counts over every level).
    let paths = crate::simd::isa().levels().len();
    assert!(flat_tris > 450 * paths && refused > 150 * paths, "{flat_tris} constant, {refused} refused over {paths} levels");
}

/// Textured shading, one unit: the fused MODULATE pass (`stages::shade_modulate`) and the
/// chunked `shade_tex` (other environments, fog, colour sum) against the general path, with
/// random textures, filters, perspective and states.
#[test]
fn textured_paths_match_general_path() {
    use crate::fragment::texturing::{ClassicMode, CombineK, TexK, TexRef, UnitK};
    use crate::texture::sample::Sampler;
    use crate::texture::{BaseFormat, Filter, Level, Params, Target, Wrap};
    use std::sync::Arc;
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    let mut names = std::collections::BTreeMap::new();
    for case in 0..600 {
        let (mut st, mut inp) = random_state(&mut rng);
        // Mostly the lit textured surface: no fog, no colour sum, MODULATE.
        if rng.below(4) != 0 {
            st.enables.fog = false;
            inp.color_sum = false;
        }
        let (w, h) = (rng.pick(&[1u32, 4, 8, 16]), rng.pick(&[1u32, 8]));
        let base = rng.pick(&[BaseFormat::Rgba, BaseFormat::Rgb, BaseFormat::Luminance]);
        let texels = (0..w * h).map(|_| rng.next() as u32).collect();
        let level = Arc::new(Level { width: w, height: h, border: 0, internal_format: 0x1908, base, texels });
        let filter = rng.pick(&[Filter::Nearest, Filter::Linear]);
        let wrap = rng.pick(&[Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat]);
        let params = Params { min_filter: filter, mag_filter: filter, wrap: [wrap; 3], ..Params::default() };
        let sampler = Sampler::new(Target::T2D, &params, vec![vec![level]], false);
        let mode = if rng.below(5) != 0 { ClassicMode::Modulate } else { rng.pick(&[ClassicMode::Replace, ClassicMode::Decal, ClassicMode::Add]) };
        let env = CombineK::classic(mode, base, [0.3, 0.6, 0.9, 0.5]);
        inp.tex = Some(TexRef(Arc::new(TexK { units: vec![UnitK { unit: 0, target: Target::T2D, sampler, env, bias: 0.0 }], needs_primary: false })));
        let fb0 = filled_fb(&mut rng, cfg());
        let fast = FragmentPath::new(&st, &fb0, &inp);
        let general = FragmentPath::general(&st, &fb0, &inp);
        *names.entry(fast.describe()).or_insert(0) += 1;
        let spans: Vec<(i32, i32, i32)> = (0..H as i32).map(|y| (y, y * 3 - 4, W as i32 - y)).collect();
        let (mut a, mut b) = (fb0.clone(), fb0.clone());
        for _ in 0..2 {
            let mut p = random_planes(&mut rng);
            // Texture coordinates (over w): a few texels per pixel or a fraction, q = 1 (the
            // 1/w plane) or perspective of its own.
            for k in 0..2 {
                p.var[var::TEX + k] = Plane { a: rng.f(-0.08, 0.08), b: rng.f(-0.08, 0.08), c: rng.f(-1.5, 2.5) };
            }
            p.var[var::TEX + 3] = if rng.bool() { p.inv_w } else { Plane { a: rng.f(-0.01, 0.01), b: rng.f(-0.01, 0.01), c: rng.f(0.5, 2.0) } };
            p.n_var = var::TEX + 4;
            draw(&fast, &mut a, &p, &spans);
            draw(&general, &mut b, &p, &spans);
        }
        let first = |x: &[u32], y: &[u32]| x.iter().zip(y).position(|(p, q)| p != q);
        assert_eq!(first(&a.color, &b.color), None, "colour differs, case {case}: {} {:?} {mode:?} {filter:?} {wrap:?} {w}×{h}", fast.describe(), base);
        assert_eq!(first(&a.depth, &b.depth), None, "depth differs, case {case}: {}", fast.describe());
    }
    let modulate: usize = names.iter().filter(|(n, _)| n.contains("modulate")).map(|(_, c)| c).sum();
    assert!(modulate > 100, "the fused MODULATE pass ran in {modulate} cases: {names:?}");
}
