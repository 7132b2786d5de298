//! Tests of the deferred queue: threads, bands, batches and the whole-triangle paths give
//! the pixels of immediate rendering.

use super::*;
use crate::command::P4;
use crate::gl_enums as gl;
use crate::{Cmd, Context, ContextConfig};

/// Deterministic pseudo-random numbers (xorshift32).
struct Rng(u32);
impl Rng {
    fn f(&mut self, lo: f32, hi: f32) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 17;
        self.0 ^= self.0 << 5;
        lo + (hi - lo) * (self.0 >> 8) as f32 / (1u32 << 24) as f32
    }
}

/// Random RGBA8 `w` × `h` images for `images` (targets) of the bound `target`, LINEAR
/// filtering.
fn random_images(c: &mut Context, r: &mut Rng, target: u32, images: &[u32], w: i32, h: i32) {
    for &t in images {
        let texels: Vec<u8> = (0..w * h * 4).map(|_| (r.f(0.0, 256.0) as u32).min(255) as u8).collect();
        c.tex_image(2, t, 0, gl::RGBA as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&texels));
    }
    tex_parameters(c, target, &[gl::TEXTURE_MIN_FILTER, gl::TEXTURE_MAG_FILTER], gl::LINEAR);
}

/// glTexParameteri(target, p, value) for every p of `pnames`.
fn tex_parameters(c: &mut Context, target: u32, pnames: &[u32], value: u32) {
    for &p in pnames {
        c.submit(Cmd::TexParameter(target, p, P4::I([value as i32, 0, 0, 0]), false));
    }
}

fn tex_env_mode(c: &mut Context, mode: u32) {
    c.submit(Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: P4::I([mode as i32, 0, 0, 0]), vector: false });
}

/// A scene that exercises every kind of deferred work: many overlapping smooth
/// triangles (depth-tested, some blended, some stencilled, some flat), lines, points,
/// a polygon in GL_LINE mode, scissored parts, a clear in the middle, and perspective.
fn scene(c: &mut Context, w: i32, h: i32) {
    let mut r = Rng(0x1234_5678);
    c.submit(Cmd::Viewport(0, 0, w, h));
    c.submit(Cmd::ClearColor([0.1, 0.2, 0.3, 0.4]));
    c.submit(Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT));
    c.submit(Cmd::MatrixMode(gl::PROJECTION));
    c.submit(Cmd::Frustum([-1.0, 1.0, -1.0, 1.0, 1.0, 10.0]));
    c.submit(Cmd::MatrixMode(gl::MODELVIEW));
    c.submit(Cmd::Enable(gl::DEPTH_TEST));
    for pass in 0..16 {
        match pass {
            1 => {
                // A clear between draws (the queue must keep the order).
                c.submit(Cmd::Clear(gl::DEPTH_BUFFER_BIT));
                c.submit(Cmd::Enable(gl::BLEND));
                c.submit(Cmd::BlendFuncSeparate(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ZERO));
            }
            2 => {
                c.submit(Cmd::Disable(gl::BLEND));
                c.submit(Cmd::Enable(gl::STENCIL_TEST));
                c.submit(Cmd::StencilFuncSeparate(gl::FRONT_AND_BACK, gl::ALWAYS, 1, 0xff));
                c.submit(Cmd::StencilOpSeparate(gl::FRONT_AND_BACK, gl::KEEP, gl::INCR, gl::INCR));
                c.submit(Cmd::ShadeModel(gl::FLAT));
            }
            3 => {
                c.submit(Cmd::Disable(gl::STENCIL_TEST));
                c.submit(Cmd::ShadeModel(gl::SMOOTH));
                c.submit(Cmd::Enable(gl::SCISSOR_TEST));
                c.submit(Cmd::Scissor(w / 5, h / 4, w / 2, h / 2));
                c.submit(Cmd::DepthFunc(gl::LEQUAL));
            }
            4 => {
                c.submit(Cmd::Disable(gl::SCISSOR_TEST));
                c.submit(Cmd::PolygonMode(gl::FRONT_AND_BACK, gl::LINE));
            }
            5 => c.submit(Cmd::PolygonMode(gl::FRONT_AND_BACK, gl::FILL)),
            6 => {
                // Flat shading on the plain opaque path: constant-colour triangles
                // (simd/avx512/flat.rs's whole-triangle path when deferred on AVX-512).
                c.submit(Cmd::ShadeModel(gl::FLAT));
                c.submit(Cmd::DepthFunc(gl::LESS));
            }
            7 | 8 => {
                // A smooth wall in front of everything, then (below) triangles behind
                // it: whole triangle parts the coarse depth test skips (hiz.rs). The
                // second time under LEQUAL, at the wall's own depth: it must pass.
                c.submit(Cmd::ShadeModel(gl::SMOOTH));
                c.submit(Cmd::DepthFunc(if pass == 7 { gl::LESS } else { gl::LEQUAL }));
                c.submit(Cmd::Begin(gl::QUADS));
                for (k, (x, y)) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].into_iter().enumerate() {
                    c.submit(Cmd::Color([0.25 * k as f32, 0.3 * pass as f32 - 1.9, 0.5, 1.0]));
                    c.submit(Cmd::Vertex([1.2 * x, 1.2 * y, -1.1 - 0.05 * x, 1.0]));
                }
                c.submit(Cmd::End);
            }
            // Depth writes that may raise values, then LESS again: the tiles' bounds
            // from the walls no longer hold.
            9 => c.submit(Cmd::DepthFunc(gl::ALWAYS)),
            10 => {
                // And a depth clear of part of some tiles (bounds: the larger value).
                c.submit(Cmd::DepthFunc(gl::LESS));
                c.submit(Cmd::Enable(gl::SCISSOR_TEST));
                c.submit(Cmd::Scissor(w / 3 + 5, h / 3 + 3, w / 3, h / 3));
                c.submit(Cmd::ClearDepth(0.3));
                c.submit(Cmd::Clear(gl::DEPTH_BUFFER_BIT));
                c.submit(Cmd::Disable(gl::SCISSOR_TEST));
            }
            11..=13 => {
                // Textured triangles, bilinear on one level (`tex_poly`'s whole-triangle
                // path when deferred on AVX-512): a power-of-two texture under REPEAT
                // and MODULATE, then a 24 × 10 one under REPEAT and REPLACE (LEQUAL), then
                // CLAMP_TO_EDGE and MODULATE; the depth cleared first.
                let (name, tw, th) = if pass == 11 { (7, 32, 32) } else { (8, 24, 10) };
                c.submit(Cmd::ClearDepth(1.0));
                c.submit(Cmd::Clear(gl::DEPTH_BUFFER_BIT));
                c.submit(Cmd::BindTexture(gl::TEXTURE_2D, name));
                if pass != 13 {
                    random_images(c, &mut r, gl::TEXTURE_2D, &[gl::TEXTURE_2D], tw, th);
                } else {
                    tex_parameters(c, gl::TEXTURE_2D, &[gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T], gl::CLAMP_TO_EDGE);
                }
                c.submit(Cmd::Enable(gl::TEXTURE_2D));
                tex_env_mode(c, if pass == 12 { gl::REPLACE } else { gl::MODULATE });
                c.submit(Cmd::DepthFunc(if pass == 12 { gl::LEQUAL } else { gl::LESS }));
                // 1/(q/w): as the 1/w plane (q = 1, pass 11), once per row (orthographic,
                // pass 12, q = 1.7), per pixel (q of its own, pass 13).
                c.submit(Cmd::MatrixMode(gl::PROJECTION));
                c.submit(Cmd::LoadIdentity);
                if pass == 12 {
                    c.submit(Cmd::Ortho([-3.0, 3.0, -3.0, 3.0, 1.0, 10.0]));
                } else {
                    c.submit(Cmd::Frustum([-1.0, 1.0, -1.0, 1.0, 1.0, 10.0]));
                }
                c.submit(Cmd::MatrixMode(gl::MODELVIEW));
            }
            14 | 15 => {
                // A cube map (direction = (s, t, r)): blocks on one face and on several,
                // REPEAT then CLAMP_TO_EDGE, REPLACE then MODULATE.
                c.submit(Cmd::ClearDepth(1.0));
                c.submit(Cmd::Clear(gl::DEPTH_BUFFER_BIT));
                c.submit(Cmd::Disable(gl::TEXTURE_2D));
                c.submit(Cmd::BindTexture(gl::TEXTURE_CUBE_MAP, 9));
                if pass == 14 {
                    let faces: Vec<u32> = (0..6).map(|f| gl::TEXTURE_CUBE_MAP_POSITIVE_X + f).collect();
                    random_images(c, &mut r, gl::TEXTURE_CUBE_MAP, &faces, 8, 8);
                } else {
                    tex_parameters(c, gl::TEXTURE_CUBE_MAP, &[gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T], gl::CLAMP_TO_EDGE);
                }
                c.submit(Cmd::Enable(gl::TEXTURE_CUBE_MAP));
                tex_env_mode(c, if pass == 14 { gl::REPLACE } else { gl::MODULATE });
            }
            _ => {}
        }
        let textured = pass >= 11;
        let cube = pass >= 14;
        let tex_coord = |c: &mut Context, r: &mut Rng| {
            if textured {
                let rc = if cube { r.f(-2.0, 2.0) } else { 0.0 };
                let q = match pass {
                    12 => 1.7,
                    13 => r.f(0.5, 2.0),
                    _ => 1.0,
                };
                c.submit(Cmd::TexCoord(gl::TEXTURE0, [r.f(-1.5, 2.5), r.f(-1.5, 2.5), rc, q]));
            }
        };
        c.submit(Cmd::Begin(gl::TRIANGLES));
        for _ in 0..150 {
            c.submit(Cmd::Color([r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.2, 1.0)]));
            let (cx, cy, cz) = (r.f(-2.5, 2.5), r.f(-2.5, 2.5), r.f(-8.0, -1.5));
            tex_coord(c, &mut r);
            c.submit(Cmd::Vertex([cx + r.f(-1.5, 1.5), cy + r.f(-1.5, 1.5), cz + r.f(-1.0, 1.0), 1.0]));
            tex_coord(c, &mut r);
            c.submit(Cmd::Vertex([cx + r.f(-1.5, 1.5), cy + r.f(-1.5, 1.5), cz + r.f(-1.0, 1.0), 1.0]));
            c.submit(Cmd::Color([r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.2, 1.0)]));
            tex_coord(c, &mut r);
            c.submit(Cmd::Vertex([cx + r.f(-1.5, 1.5), cy + r.f(-1.5, 1.5), cz + r.f(-1.0, 1.0), 1.0]));
        }
        c.submit(Cmd::End);
        c.submit(Cmd::PointSize(3.0));
        c.submit(Cmd::Begin(gl::POINTS));
        for _ in 0..20 {
            c.submit(Cmd::Vertex([r.f(-3.0, 3.0), r.f(-3.0, 3.0), r.f(-6.0, -1.5), 1.0]));
        }
        c.submit(Cmd::End);
        c.submit(Cmd::Begin(gl::LINE_STRIP));
        for _ in 0..10 {
            c.submit(Cmd::Vertex([r.f(-3.0, 3.0), r.f(-3.0, 3.0), r.f(-6.0, -1.5), 1.0]));
        }
        c.submit(Cmd::End);
    }
}

/// Renders `scene` with `threads` (0 = no deferral) and returns colour, depth, stencil
/// and the client-buffer copy (y-down, padded rows, so band slicing is exercised).
fn render(threads: usize, w: u32, h: u32) -> (Vec<u32>, Vec<u32>, Vec<u8>, Vec<u8>, usize, usize) {
    let mut c = Context::new(ContextConfig::default(), w, h);
    c.set_render_threads(threads);
    // Batches from 20 000 estimated fragments: several in this scene, back to back
    // with 2 threads (each kick waits for the last batch), as the timing gives with 3.
    c.derived.queue.overlap_min = 20_000;
    c.derived.queue.overlap_wait = threads == 2;
    c.derived.queue.overlap_ns_per_fragment = 0.0;
    scene(&mut c, w as i32, h as i32);
    // Recorded since the last flush: still queued, or handed to a helper (overlap.rs).
    let q = &c.derived.queue;
    let (pending, batches) = (q.pixels + q.dispatched_pixels, q.dispatched);
    assert_eq!(pending == 0, threads == 0, "spans are deferred exactly when threads > 0");
    let row_length = w as usize + 3;
    let mut client = vec![0xAAu8; row_length * 4 * h as usize];
    c.export_color(&mut client, ClientFormat::Rgba, row_length, false).unwrap();
    let fb = c.framebuffer();
    (fb.color.to_vec(), fb.depth.clone(), fb.stencil.clone(), client, pending, batches)
}

#[test]
fn every_thread_count_gives_the_pixels_of_immediate_rendering() {
    // 197 × 133: bands of 64 rows → 3 bands, the last one short; 420 × 70: 32-row bands.
    for (w, h) in [(197, 133), (420, 70)] {
        let want = render(0, w, h);
        // The direct copy of the immediate rendering is the reference for the fused one.
        let mut direct = vec![0xAAu8; (w as usize + 3) * 4 * h as usize];
        let mut fb = Framebuffer::new(w, h, Default::default());
        fb.color = want.0.clone().into();
        fb.export(&mut direct, ClientFormat::Rgba, w as usize + 3, false).unwrap();
        assert_eq!(want.3, direct);
        for threads in [1, 2, 3] {
            #[cfg(target_arch = "x86_64")]
            let before = crate::simd::avx512::flat::FLAT_POLYS.load(Ordering::Relaxed);
            #[cfg(target_arch = "x86_64")]
            let tex_before = crate::simd::avx512::tex_poly::TEX_POLYS.load(Ordering::Relaxed);
            #[cfg(target_arch = "x86_64")]
            let joint_before = crate::simd::avx512::tex_poly::JOINT_BLOCKS.load(Ordering::Relaxed);
            let skips = HIZ_SKIPS.load(Ordering::Relaxed);
            let got = render(threads, w, h);
            assert!(HIZ_SKIPS.load(Ordering::Relaxed) > skips, "the coarse depth test skipped triangles");
            #[cfg(target_arch = "x86_64")]
            if crate::simd::isa().avx512().is_some() {
                assert!(crate::simd::avx512::flat::FLAT_POLYS.load(Ordering::Relaxed) > before, "the whole-triangle flat path ran");
                assert!(crate::simd::avx512::tex_poly::TEX_POLYS.load(Ordering::Relaxed) > tex_before, "the whole-triangle textured path ran");
                assert!(crate::simd::avx512::tex_poly::JOINT_BLOCKS.load(Ordering::Relaxed) > joint_before, "cube blocks on several faces ran");
            }
            assert!(got.4 >= PARALLEL_MIN_PIXELS, "the scene must be large enough to use threads ({})", got.4);
            // Two or more threads render batches in the background while recording
            // goes on.
            let batches = match threads {
                1 => 0,
                2 => 2,
                _ => 1,
            };
            assert!(if batches == 0 { got.5 == 0 } else { got.5 >= batches }, "{} background batches with {threads} threads", got.5);
            assert!(got.0 == want.0, "colour differs with {threads} threads at {w}×{h}");
            assert!(got.1 == want.1, "depth differs with {threads} threads at {w}×{h}");
            assert!(got.2 == want.2, "stencil differs with {threads} threads at {w}×{h}");
            assert!(got.3 == want.3, "client copy differs with {threads} threads at {w}×{h}");
        }
    }
}

/// Helpers from the first band, the caller from the last, in random interleavings of
/// their steps: every band is taken (and by one side only: a claim of a taken band
/// fails).
#[test]
fn claim_order_gives_every_band_to_one_thread() {
    let mut rnd = crate::texture::sample::tests::xorshift(0x5EED_C1A1);
    for n in 0..12usize {
        for helpers in 1..=3 {
            for _ in 0..200 {
                let next = AtomicUsize::new(0);
                let taken: Vec<std::cell::Cell<u32>> = (0..n).map(|_| Default::default()).collect();
                let mut sides: Vec<ClaimOrder> = (0..=helpers).map(|k| ClaimOrder::new(n, k == helpers, &next)).collect();
                let mut live: Vec<usize> = (0..sides.len()).collect();
                while !live.is_empty() {
                    let k = live[rnd() as usize % live.len()];
                    let got = sides[k].next(|b| {
                        let t = &taken[b];
                        (t.get() == 0).then(|| t.set(k as u32 + 1))
                    });
                    if got.is_none() {
                        live.retain(|&j| j != k);
                    }
                }
                assert!(taken.iter().all(|t| t.get() != 0), "{n} bands, {helpers} helpers: a band was left");
            }
        }
    }
}

/// Compact planes come back as the very struct recorded, in any order of loads (each
/// load clears what the previous, longer one left).
#[test]
fn compact_planes_round_trip() {
    let bits = |p: &Planes| {
        let f = |q: &Plane| [q.a.to_bits(), q.b.to_bits(), q.c.to_bits()];
        (f(&p.z), f(&p.inv_w), p.var.iter().map(f).collect::<Vec<_>>(), p.n_var, p.front_facing)
    };
    let mut r = Rng(0x9e37_79b9);
    let mut rec = Recorded::default();
    let mut all = Vec::new();
    for i in 0..200 {
        let mut p = Planes { n_var: i % 29, front_facing: i % 3 == 0, ..Planes::default() };
        p.z = Plane { a: r.f(-1.0, 1.0), b: r.f(-1.0, 1.0), c: r.f(0.0, 1.0) };
        p.inv_w = Plane { a: 0.0, b: r.f(0.0, 2.0), c: 1.0 };
        let last = (r.f(0.0, 28.99)) as usize;
        for (k, v) in p.var.iter_mut().enumerate().take(last) {
            *v = match k % 4 {
                0 => Plane::default(),
                1 => Plane { a: -0.0, b: 0.0, c: 0.0 },
                _ => Plane { a: r.f(-9.0, 9.0), b: r.f(-9.0, 9.0), c: r.f(-9.0, 9.0) },
            };
        }
        rec.push_prim(&p, 0);
        all.push(p);
    }
    let mut out = Planes::default();
    let mut loaded = MAX_VARYINGS;
    let mut order: Vec<usize> = (0..all.len()).collect();
    order.extend((0..all.len()).rev().step_by(3));
    for i in order {
        rec.load_planes(i, &mut out, &mut loaded);
        assert_eq!(bits(&out), bits(&all[i]), "primitive {i}");
    }
    // Only up to the last varying with a nonzero bit is stored.
    let nonzero = |q: &Plane| q.a.to_bits() != 0 || q.b.to_bits() != 0 || q.c.to_bits() != 0;
    let want: usize = all.iter().map(|p| 2 + (0..MAX_VARYINGS).filter(|&k| nonzero(&p.var[k])).max().map_or(0, |k| k + 1)).sum();
    assert_eq!(rec.planes.len(), want);
    assert!(want < all.len() * (2 + MAX_VARYINGS) * 2 / 3);
}

#[test]
fn band_slices_cover_the_client_rows_once() {
    for y_up in [true, false] {
        let (h, rows, stride, w4) = (11usize, 4usize, 10usize, 8usize);
        let mut buf = vec![0u8; (h - 1) * stride + w4];
        let n = buf.len();
        let slices = band_slices(&mut buf, h, rows, stride, y_up);
        assert_eq!(slices.len(), 3);
        assert_eq!(slices.iter().map(|s| s.len()).sum::<usize>(), n);
        for (b, s) in slices.into_iter().enumerate() {
            s.fill(b as u8 + 1);
        }
        for y in 0..h {
            let my = if y_up { y } else { h - 1 - y };
            assert_eq!(buf[my * stride], (y / rows) as u8 + 1, "row {y} y_up={y_up}");
        }
    }
}

#[test]
fn small_flushes_stay_on_the_calling_thread_and_threads_are_capped() {
    let mut q = Queue::default();
    q.set_threads(99);
    assert_eq!(q.threads, MAX_THREADS);
    q.set_threads(0);
    assert!(!q.deferring());
    assert_eq!(band_shift(1024), 4);
    assert_eq!(band_shift(1), 8);
    assert_eq!(band_shift(100_000), 2);
}
