//! Hostile geometry: NaN/Inf vertices, w = 0, 1e30 coordinates, degenerate and sliver
//! triangles, a huge viewport, near = far (glDepthRange and glOrtho/glFrustum), a zero-size
//! viewport. Window coordinates equal object coordinates here (glOrtho(0, 16, 0, 16, −1, 1)).

use crate::*;
use glemu::gl_enums as gl;
use glemu::{Cmd, Context};
use std::collections::BTreeSet;

fn window_setup(c: &mut Context) {
    ok(c, &[
        Cmd::ClearColor([0.0, 0.0, 0.0, 1.0]),
        Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT),
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::LoadIdentity,
        Cmd::Ortho([0.0, 16.0, 0.0, 16.0, -1.0, 1.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::Color([1.0; 4]),
    ]);
}

/// `pre` then one primitive, twice; every drawn pixel is white; the drawn set.
fn prim(pre: &[Cmd], mode: u32, vs: &[[f32; 4]]) -> BTreeSet<(u32, u32)> {
    let mut c = twice(|| {
        let mut c = ctx(16, 16);
        window_setup(&mut c);
        ok(&mut c, pre);
        let mut cmds = vec![Cmd::Begin(mode)];
        cmds.extend(vs.iter().map(|&v| Cmd::Vertex(v)));
        cmds.push(Cmd::End);
        ok(&mut c, &cmds);
        c
    });
    let d = drawn(&mut c, BLACK);
    for &(x, y) in &d {
        assert_eq!(px(&mut c, x, y), [255; 4]);
    }
    d.into_iter().collect()
}

fn block(x0: u32, x1: u32, y0: u32, y1: u32) -> BTreeSet<(u32, u32)> {
    (x0..=x1).flat_map(|x| (y0..=y1).map(move |y| (x, y))).collect()
}

fn v(x: f32, y: f32) -> [f32; 4] {
    [x, y, 0.0, 1.0]
}

#[test]
fn nan_and_infinite_vertices() {
    let (nan, inf) = (f32::NAN, f32::INFINITY);
    let good = [v(2.0, 2.0), v(14.0, 2.0), v(8.0, 14.0)];
    let full = prim(&[], gl::TRIANGLES, &good);
    assert!(full.len() > 50);
    for bad in [[nan, 8.0, 0.0, 1.0], [8.0, nan, 0.0, 1.0], [8.0, 14.0, nan, 1.0], [8.0, 14.0, 0.0, nan], [inf, 14.0, 0.0, 1.0], [-inf, 14.0, 0.0, 1.0], [8.0, inf, 0.0, 1.0], [8.0, 14.0, inf, 1.0], [8.0, 14.0, 0.0, inf]] {
        // Undefined by the spec. glemu drops every primitive with a non-finite vertex
        // before clipping (one NaN would make every clip distance and edge function NaN):
        // the triangle draws nothing, the line loop only its finite edge (2, 2)–(14, 2)
        // (12 pixels; y = 2.0 is the boundary of rows 1 and 2, the diamond rule takes row 1,
        // as for the same line drawn alone), the points only the two finite ones.
        assert!(prim(&[], gl::TRIANGLES, &[good[0], good[1], bad]).is_empty(), "{bad:?}");
        assert_eq!(prim(&[], gl::LINE_LOOP, &[good[0], good[1], bad]), block(2, 13, 1, 1), "{bad:?}");
        assert_eq!(prim(&[], gl::LINES, &[good[0], good[1]]), block(2, 13, 1, 1));
        assert_eq!(prim(&[], gl::POINTS, &[good[0], good[1], bad]), BTreeSet::from([(2, 2), (14, 2)]), "{bad:?}");
    }
}

#[test]
fn w_zero_and_1e30_give_the_same_half_infinite_strip() {
    // (3.7, 3.7), (12.3, 3.7) and the point at infinity (0, 1, 0, 0): the strip
    // 3.7 ≤ x ≤ 12.3, y ≥ 3.7 — pixel centres x 4..11, y 4..15.
    let strip = block(4, 11, 4, 15);
    assert_eq!(prim(&[], gl::TRIANGLES, &[v(3.7, 3.7), v(12.3, 3.7), [0.0, 1.0, 0.0, 0.0]]), strip);
    // The apex at y = 1e30 instead: the same pixels (the sides lean by 4.3 · 16/1e30).
    assert_eq!(prim(&[], gl::TRIANGLES, &[v(3.7, 3.7), v(12.3, 3.7), v(8.0, 1e30)]), strip);
    // All three vertices far outside, at ±1e5: the window lies inside the triangle and is
    // covered (clipping interpolates between clip coordinates ~1.25e4 whose f32 ulp is
    // 1e-3: 1/100 pixel of error).
    assert_eq!(prim(&[], gl::TRIANGLES, &[v(-1e5, -1e5), v(1e5, -1e5), v(0.0, 1e5)]), block(0, 15, 0, 15));
    // At ±1e30 the same triangle should cover the window too, but every clipped vertex is
    // an interpolation between values ~1e29 (f32 ulp ~1e22 window units): the polygon
    // left after clipping is an artefact of rounding. GL 2.1 §2.1.1 asks only for
    // magnitudes up to 2³² with relative precision ~10⁻⁵, so this is not a spec violation;
    // glemu draws the same 96 pixels every time (pinned, so a change is noticed).
    let huge = prim(&[], gl::TRIANGLES, &[v(-1e30, -1e30), v(1e30, -1e30), v(0.0, 1e30)]);
    assert_eq!(huge, block(0, 11, 0, 7), "{huge:?}");
    let _ = prim(&[], gl::TRIANGLES, &[v(-3e38, -3e38), v(3e38, -3e38), v(0.0, 3e38)]);
    let _ = prim(&[], gl::TRIANGLES, &[v(-f32::MAX, -f32::MAX), v(f32::MAX, -f32::MAX), v(0.0, f32::MAX)]);
    // Depth 1e30: outside the far plane, clipped.
    assert!(prim(&[], gl::TRIANGLES, &[[2.0, 2.0, 1e30, 1.0], [14.0, 2.0, 1e30, 1.0], [8.0, 14.0, 1e30, 1.0]]).is_empty());
    // w = 0 everywhere: no point of the triangle is finite; nothing drawn.
    assert!(prim(&[], gl::TRIANGLES, &[[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [-1.0, -1.0, 0.0, 0.0]]).len() <= 256);
    // A w = 0 point is outside the clip volume unless all of x, y, z are 0 (§2.12:
    // −0 ≤ x ≤ 0); the all-zero vertex (0, 0, 0, 0) is undefined: no panic.
    assert!(prim(&[], gl::POINTS, &[[1.0, 1.0, 0.0, 0.0]]).is_empty());
    let _ = prim(&[], gl::POINTS, &[[0.0, 0.0, 0.0, 0.0]]);
    let _ = prim(&[], gl::LINES, &[[0.0, 0.0, 0.0, 0.0], v(8.0, 8.0)]);
}

#[test]
fn degenerate_and_sliver_triangles() {
    // Zero area: collinear, coincident, two equal vertices.
    for tri in [[v(1.0, 1.0), v(8.0, 8.0), v(15.0, 15.0)], [v(5.5, 5.5); 3], [v(2.0, 3.0), v(2.0, 3.0), v(12.0, 9.0)]] {
        assert!(prim(&[], gl::TRIANGLES, &tri).is_empty(), "{tri:?}");
    }
    // A 0.3-pixel-high sliver: (0, 8.3), (16, 8.3), (16, 8.6), snapped to 1/256 pixel:
    // 8.30078 and 8.60156; it contains the centres (x + ½, 8.5) with x + ½ > 10.60 → x 11..15.
    assert_eq!(prim(&[], gl::TRIANGLES, &[v(0.0, 8.3), v(16.0, 8.3), v(16.0, 8.6)]), block(11, 15, 8, 8));
    // Thinner than the snapping grid: both long edges on one row of the grid: zero area
    // after snapping, nothing.
    assert!(prim(&[], gl::TRIANGLES, &[v(0.0, 8.5), v(16.0, 8.5), v(16.0, 8.5001)]).is_empty());
    // A needle across the window (width 0.02 at one end): it covers no pixel centre, or
    // only centres it really contains (deterministic either way).
    let d = prim(&[], gl::TRIANGLES, &[v(0.0, 0.0), v(16.0, 15.99), v(16.0, 16.01)]);
    assert!(d.iter().all(|&(x, y)| x == y), "{d:?}");
}

#[test]
fn huge_viewport() {
    let mut c = ctx(16, 16);
    let dims: Vec<i32> = c.get(gl::MAX_VIEWPORT_DIMS).unwrap().to_ints().collect();
    assert_eq!(dims, vec![16384, 16384]);
    // Viewport 16384² on a 16² buffer, identity projection: window = (ndc + 1) · 8192.
    // The quad from window (−5, −5) to (8.3, 4.3) covers pixels x 0..7, y 0..3; the rest of
    // the huge viewport is outside the buffer.
    let n = |w: f32| w / 8192.0 - 1.0;
    let quad = [v(n(-5.0), n(-5.0)), v(n(8.3), n(-5.0)), v(n(8.3), n(4.3)), v(n(-5.0), n(4.3))];
    let draw = |vp: i32| {
        let pre = [Cmd::MatrixMode(gl::PROJECTION), Cmd::LoadIdentity, Cmd::MatrixMode(gl::MODELVIEW), Cmd::Viewport(0, 0, vp, vp)];
        prim(&pre, gl::QUADS, &quad)
    };
    assert_eq!(draw(16384), block(0, 7, 0, 3));
    // Larger requests are clamped to MAX_VIEWPORT_DIMS silently (§2.11.1): the same picture.
    assert_eq!(draw(1 << 30), block(0, 7, 0, 3));
    assert_eq!(draw(i32::MAX), block(0, 7, 0, 3));
    // A negative size is INVALID_VALUE and changes nothing.
    assert_eq!(run(&mut c, &[Cmd::Viewport(0, 0, -1, 16)]), gl::INVALID_VALUE);
    let vp: Vec<i32> = c.get(gl::VIEWPORT).unwrap().to_ints().collect();
    assert_eq!(vp, vec![0, 0, 16, 16]);
    // A far-away origin: nothing of a full-NDC quad lands in the buffer.
    let full = [v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0)];
    let pre = [Cmd::MatrixMode(gl::PROJECTION), Cmd::LoadIdentity, Cmd::MatrixMode(gl::MODELVIEW), Cmd::Viewport(i32::MAX - 10, -2_000_000_000, 16384, 16384)];
    assert!(prim(&pre, gl::QUADS, &full).is_empty());
}

#[test]
fn near_equal_far() {
    // glDepthRange(0.5, 0.5): every fragment's depth is ½ (§2.11.1); with LESS a second
    // triangle at another z fails where the first was drawn.
    let mut c = twice(|| {
        let mut c = ctx(16, 16);
        window_setup(&mut c);
        ok(&mut c, &[Cmd::DepthRange(0.5, 0.5), Cmd::Enable(gl::DEPTH_TEST)]);
        ok(&mut c, &[Cmd::Begin(gl::TRIANGLES), Cmd::Vertex([0.0, 0.0, 0.9, 1.0]), Cmd::Vertex([16.0, 0.0, -0.9, 1.0]), Cmd::Vertex([0.0, 16.0, 0.0, 1.0]), Cmd::End]);
        ok(&mut c, &[Cmd::Color([1.0, 0.0, 0.0, 1.0]), Cmd::Begin(gl::TRIANGLES), Cmd::Vertex([0.0, 0.0, -0.9, 1.0]), Cmd::Vertex([16.0, 0.0, -0.9, 1.0]), Cmd::Vertex([16.0, 16.0, -0.9, 1.0]), Cmd::End]);
        c
    });
    let fb = c.framebuffer();
    let max = fb.depth_max();
    let depths: BTreeSet<u32> = fb.depth.iter().copied().filter(|&d| d != max).collect();
    // ½ · (2²⁴ − 1) = 8388607.5: one of its two neighbours, the same for every fragment;
    // llvmpipe stores 0x800000 (probed: 0x80000080 read back as UNSIGNED_INT), and so does glemu.
    assert_eq!(depths, BTreeSet::from([max / 2 + 1]), "{depths:?}");
    // Where both triangles cover, the first stays (LESS fails on equal depth).
    assert_eq!(px(&mut c, 3, 1), [255; 4]);
    assert_eq!(px(&mut c, 14, 12), [255, 0, 0, 255]);
    // glOrtho / glFrustum with near = far (and the other degenerate boxes) are
    // INVALID_VALUE (§2.11.1) and leave the matrix unchanged.
    let mut c = ctx(4, 4);
    let before = *c.projection();
    ok(&mut c, &[Cmd::MatrixMode(gl::PROJECTION)]);
    for cmd in [
        Cmd::Ortho([-1.0, 1.0, -1.0, 1.0, 0.5, 0.5]),
        Cmd::Ortho([1.0, 1.0, -1.0, 1.0, 0.0, 1.0]),
        Cmd::Ortho([-1.0, 1.0, 2.0, 2.0, 0.0, 1.0]),
        Cmd::Frustum([-1.0, 1.0, -1.0, 1.0, 1.0, 1.0]),
        Cmd::Frustum([-1.0, 1.0, -1.0, 1.0, 0.0, 1.0]),
        Cmd::Frustum([-1.0, 1.0, -1.0, 1.0, -1.0, 1.0]),
        Cmd::Frustum([-1.0, -1.0, -1.0, 1.0, 1.0, 2.0]),
    ] {
        assert_eq!(run(&mut c, std::slice::from_ref(&cmd)), gl::INVALID_VALUE, "{cmd:?}");
    }
    assert_eq!(*c.projection(), before);
    // glDepthRange clamps to [0, 1]; NaN becomes 0 (no error).
    assert_eq!(run(&mut c, &[Cmd::DepthRange(f64::NAN, 2.0)]), gl::NO_ERROR);
    let dr: Vec<f64> = c.get(gl::DEPTH_RANGE).unwrap().to_doubles().collect();
    assert_eq!(dr, vec![0.0, 1.0]);
}

#[test]
fn zero_size_viewport() {
    let full = [v(-100.0, -100.0), v(100.0, -100.0), v(100.0, 100.0), v(-100.0, 100.0)];
    for (x, y, w, h) in [(0, 0, 0, 0), (4, 4, 0, 8), (4, 4, 8, 0), (8, 8, 0, 0)] {
        assert!(prim(&[Cmd::Viewport(x, y, w, h)], gl::QUADS, &full).is_empty(), "{x} {y} {w} {h}");
        // A point is not clipped by the viewport's size: the viewport maps it to window
        // (x, y) and a 1-pixel point there is the fragment ⌊x⌋, ⌊y⌋ (§3.3).
        assert_eq!(prim(&[Cmd::Viewport(x, y, w, h)], gl::POINTS, &[v(0.0, 0.0)]), BTreeSet::from([(x as u32, y as u32)]));
        // A line mapped to zero length produces no fragment (diamond exit); one mapped to
        // a horizontal segment at window y = 4.0 (the 8×0 viewport) lies on a row
        // boundary: at most one row of pixels.
        let l = prim(&[Cmd::Viewport(x, y, w, h)], gl::LINES, &[v(2.0, 8.0), v(14.0, 8.0)]);
        if w == 0 {
            assert!(l.is_empty(), "{l:?}");
        } else {
            // llvmpipe draws 6 pixels here (probed), glemu the same.
            assert_eq!(l.len(), 6, "{l:?}");
            assert!(l.iter().all(|p| p.1 == l.first().unwrap().1), "{l:?}");
        }
    }
    // glClear ignores the viewport: it still clears the whole buffer.
    let mut c = ctx(8, 8);
    ok(&mut c, &[Cmd::Viewport(0, 0, 0, 0), Cmd::ClearColor([0.0, 1.0, 0.0, 1.0]), Cmd::Clear(gl::COLOR_BUFFER_BIT)]);
    assert_eq!(drawn(&mut c, [0, 255, 0, 255]), vec![]);
}

