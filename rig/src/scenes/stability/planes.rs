//! The other families of the stability pictures: accumulation overflow and drift, planar
//! shadows where the shadow matrix fails, non-finite and degenerate geometry, zero-size and
//! huge viewports.

use super::{ortho, ortho_square, panel, quad};
use crate::gl::{self, Gl};
use crate::scenes::begin_frame;

/// `stab_accum` (16-bit accumulation buffer): one sequence per band over a grey ramp.
pub fn accum(g: &Gl, w: i32, h: i32) {
    const BANDS: i32 = 7;
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        crate::scenes::textures::pixel_ortho(g, w, h);
        g.DrawBuffer(gl::FRONT);
        g.ReadBuffer(gl::FRONT);
        g.ShadeModel(gl::FLAT);
        // A ramp of pixel-aligned columns (glColor4ub: every implementation stores the bytes).
        g.Begin(gl::QUADS);
        for x in 0..w {
            let v = (x * 255 / (w - 1).max(1)) as u8;
            g.Color4ub(v, v / 2 + 64, 255 - v, 255);
            let (x0, x1) = (x as f32, x as f32 + 1.0);
            g.Vertex2f(x0, 0.0);
            g.Vertex2f(x1, 0.0);
            g.Vertex2f(x1, h as f32);
            g.Vertex2f(x0, h as f32);
        }
        g.End();
        g.ShadeModel(gl::SMOOTH);
        g.Enable(gl::SCISSOR_TEST);
        g.ClearAccum(0.0, 0.0, 0.0, 0.0);
        for k in 0..BANDS {
            let (y0, y1) = (h * k / BANDS, h * (k + 1) / BANDS);
            g.Scissor(0, y0, w, y1 - y0);
            g.Clear(gl::ACCUM_BUFFER_BIT);
            match k {
                0 => {
                    g.Accum(gl::LOAD, 1.0);
                    g.Accum(gl::ACCUM, 1.0);
                    g.Accum(gl::RETURN, 1.0);
                }
                1 => {
                    g.Accum(gl::LOAD, 1.0);
                    g.Accum(gl::ACCUM, 1.0);
                    g.Accum(gl::RETURN, 0.5);
                }
                2 => {
                    g.Accum(gl::LOAD, 0.75);
                    g.Accum(gl::MULT, 3.0);
                    g.Accum(gl::RETURN, 0.5);
                }
                3 => {
                    for _ in 0..1000 {
                        g.Accum(gl::ACCUM, 0.001);
                    }
                    g.Accum(gl::RETURN, 1.0);
                }
                4 => {
                    g.Accum(gl::LOAD, 0.5);
                    g.Accum(gl::ACCUM, f32::INFINITY);
                    g.Accum(gl::RETURN, 1.0);
                }
                5 => {
                    g.Accum(gl::LOAD, 0.5);
                    g.Accum(gl::MULT, 0.0);
                    g.Accum(gl::ADD, 0.25);
                    g.Accum(gl::RETURN, 1.0);
                }
                _ => {
                    g.Accum(gl::LOAD, 0.6);
                    g.ColorMask(gl::TRUE, gl::FALSE, gl::TRUE, gl::TRUE);
                    g.Scissor(w / 4, y0 + (y1 - y0) / 4, w / 2, (y1 - y0) / 2);
                    g.Accum(gl::RETURN, 1.0);
                    g.ColorMask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);
                }
            }
        }
        g.Disable(gl::SCISSOR_TEST);
    }
}

/// The shadow matrix onto plane P from light L, column-major (m[4·col + row]).
fn shadow_matrix(p: [f32; 4], l: [f32; 4]) -> [f32; 16] {
    let pl: f32 = (0..4).map(|i| p[i] * l[i]).sum();
    let mut m = [0.0; 16];
    for row in 0..4 {
        for col in 0..4 {
            m[4 * col + row] = if row == col { pl } else { 0.0 } - l[row] * p[col];
        }
    }
    m
}

/// `stab_shadows`: five panels of a square occluder over the plane z = 0, seen from above.
pub fn shadows(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    let plane = [0.0, 0.0, 1.0, 0.0];
    let cases: [([f32; 4], bool, f32); 5] = [
        ([1.0, 0.7, 4.0, 1.0], false, 1.0),  // light above
        ([1.0, 0.7, 0.0, 1.0], false, 1.0),  // light on the plane
        ([1.0, 0.7, -3.0, 1.0], false, 1.0), // light below
        ([1.0, 0.7, -3.0, 1.0], true, 1.0),  // −M
        ([0.5, 0.4, 2.5, 1.0], false, 3.5),  // occluder reaching above the light
    ];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for (i, (l, negate, top)) in cases.iter().enumerate() {
            panel(g, w, h, 3, 2, i as i32);
            ortho_square(g, 5.5);
            // The receiver.
            g.Color3f(0.45, 0.45, 0.45);
            quad(g, -5.0, -5.0, 5.0, 5.0, -1.0);
            // The shadow: the occluder (a square at z = 2, or a triangle from z = 1 to `top`).
            let mut m = shadow_matrix(plane, *l);
            if *negate {
                m = m.map(|v| -v);
            }
            g.PushMatrix();
            g.MultMatrixf(m.as_ptr());
            g.Color3f(0.05, 0.05, 0.05);
            occluder(g, *top);
            g.PopMatrix();
            // The occluder's outline and the light.
            g.Color3f(1.0, 1.0, 1.0);
            g.PushMatrix();
            g.Translatef(0.0, 0.0, 3.0);
            g.Scalef(1.0, 1.0, 0.0);
            g.PolygonMode(gl::FRONT_AND_BACK, gl::LINE);
            occluder(g, *top);
            g.PolygonMode(gl::FRONT_AND_BACK, gl::FILL);
            g.PopMatrix();
            g.PointSize(4.0);
            g.Color3f(1.0, 0.9, 0.1);
            g.Begin(gl::POINTS);
            g.Vertex3f(l[0], l[1], 4.0);
            g.End();
            g.PointSize(1.0);
        }
        panel(g, w, h, 3, 2, 5);
        g.Disable(gl::SCISSOR_TEST);
    }
}

unsafe fn occluder(g: &Gl, top: f32) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        if top == 1.0 {
            quad(g, -1.1, -1.1, 1.1, 1.1, 2.0);
        } else {
            g.Begin(gl::TRIANGLES);
            g.Vertex3f(-1.6, -1.3, 1.0);
            g.Vertex3f(1.4, -1.1, 1.0);
            g.Vertex3f(-0.2, 1.7, top);
            g.End();
        }
    }
}

/// `stab_geometry`: six panels of non-finite, infinite and degenerate vertices.
pub fn geometry(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    let (nan, inf) = (f32::NAN, f32::INFINITY);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        // 1. NaN / Inf vertices: a triangle (nothing), a line loop (its finite edge), points.
        panel(g, w, h, 3, 2, 0);
        ortho(g, 1.0);
        g.Color3f(1.0, 0.3, 0.3);
        g.Begin(gl::TRIANGLES);
        g.Vertex2f(-0.9, -0.9);
        g.Vertex2f(0.9, -0.9);
        g.Vertex2f(nan, 0.9);
        g.End();
        g.Color3f(0.3, 1.0, 0.3);
        g.Begin(gl::LINE_LOOP);
        g.Vertex2f(-0.8, 0.2);
        g.Vertex2f(0.8, 0.21);
        g.Vertex3f(0.0, 0.8, inf);
        g.End();
        g.PointSize(3.0);
        g.Color3f(0.3, 0.6, 1.0);
        g.Begin(gl::POINTS);
        g.Vertex2f(-0.5, -0.5);
        g.Vertex4f(0.0, -0.5, 0.0, nan);
        g.Vertex2f(0.5, -0.5);
        g.Vertex2f(-inf, 0.5);
        g.End();
        g.PointSize(1.0);

        // 2. A w = 0 vertex: the point at infinity along +y, a half-infinite strip.
        panel(g, w, h, 3, 2, 1);
        ortho(g, 1.0);
        g.Color3f(1.0, 0.8, 0.2);
        g.Begin(gl::TRIANGLES);
        g.Vertex4f(-0.3, -0.8, 0.0, 1.0);
        g.Vertex4f(0.31, -0.8, 0.0, 1.0);
        g.Vertex4f(0.0, 1.0, 0.0, 0.0);
        g.End();

        // 3. An apex at 10³⁰.
        panel(g, w, h, 3, 2, 2);
        ortho(g, 1.0);
        g.Color3f(0.8, 0.4, 1.0);
        g.Begin(gl::TRIANGLES);
        g.Vertex2f(-0.5, -0.8);
        g.Vertex2f(0.5, -0.8);
        g.Vertex2f(0.013, 1e30);
        g.End();

        // 4. A quad at ±10³⁰ (should cover the panel; f32 clipping cancels).
        panel(g, w, h, 3, 2, 3);
        ortho(g, 1.0);
        g.Color3f(0.2, 0.9, 0.9);
        quad(g, -1e30, -1e30, 1e30, 1e30, 0.0);

        // 5. Slivers and zero-area triangles.
        panel(g, w, h, 3, 2, 4);
        ortho(g, 1.0);
        g.Color3f(1.0, 1.0, 1.0);
        g.Begin(gl::TRIANGLES);
        for k in 0..6 {
            let y = -0.8 + 0.3 * k as f32 + 0.011;
            g.Vertex2f(-0.9, y);
            g.Vertex2f(0.9, y + 0.002 * k as f32);
            g.Vertex2f(0.9, y + 0.02 * k as f32);
        }
        g.Vertex2f(-0.5, -0.5);
        g.Vertex2f(0.0, 0.0);
        g.Vertex2f(0.5, 0.5); // collinear: zero area
        g.Vertex2f(0.2, 0.2);
        g.Vertex2f(0.2, 0.2);
        g.Vertex2f(0.2, 0.2); // a single point
        g.End();

        // 6. z = 10³⁰ (clipped), a w = 0 point and (0, 0, 0, 0): nothing; a finite marker.
        panel(g, w, h, 3, 2, 5);
        ortho(g, 1.0);
        g.Color3f(1.0, 0.2, 0.6);
        g.Begin(gl::TRIANGLES);
        g.Vertex3f(-0.8, -0.8, 1e30);
        g.Vertex3f(0.8, -0.8, 1e30);
        g.Vertex3f(0.0, 0.8, 1e30);
        g.End();
        g.PointSize(3.0);
        g.Begin(gl::POINTS);
        g.Vertex4f(0.3, 0.3, 0.0, 0.0);
        g.Vertex4f(0.0, 0.0, 0.0, 0.0);
        g.Vertex2f(-0.6, 0.6);
        g.End();
        g.PointSize(1.0);
        g.Disable(gl::SCISSOR_TEST);
    }
}

/// `stab_viewport`: zero-size, huge and clamped viewports, and a zero-width depth range.
pub fn viewport(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        let draw_all = |g: &Gl| {
            g.Color3f(1.0, 0.4, 0.2);
            quad(g, -0.9, -0.9, 0.9, 0.9, 0.0);
            g.Color3f(0.3, 1.0, 0.3);
            g.Begin(gl::LINES);
            g.Vertex2f(-0.9, -0.7);
            g.Vertex2f(0.9, 0.7);
            g.End();
            g.Color3f(1.0, 1.0, 1.0);
            g.PointSize(3.0);
            g.Begin(gl::POINTS);
            g.Vertex2f(0.0, 0.0);
            g.End();
            g.PointSize(1.0);
        };
        // 1. 0×0, 2. 0×h, 3. w×0 at the panel's centre (the scissor still bounds the panel).
        for (i, (fw, fh)) in [(0, 0), (0, 1), (1, 0)].into_iter().enumerate() {
            let (x, y, pw, ph) = panel(g, w, h, 3, 2, i as i32);
            ortho(g, 1.0);
            g.Viewport(x + pw / 2, y + ph / 2, fw * pw / 2, fh * ph / 2);
            draw_all(g);
        }
        // 4. 16384² and 5. 2³⁰² (clamped to MAX_VIEWPORT_DIMS) centred on the panel: the
        // triangle is ±24/16384 of NDC, about 24 pixels.
        for (i, size) in [(3, 16384), (4, 1 << 30)] {
            let (x, y, pw, ph) = panel(g, w, h, 3, 2, i);
            ortho(g, 1.0);
            let mut max = [0i32; 2];
            g.GetIntegerv(gl::MAX_VIEWPORT_DIMS, max.as_mut_ptr());
            let side = size.min(max[0].min(max[1]));
            g.Viewport(x + pw / 2 - side / 2, y + ph / 2 - side / 2, size, size);
            let e = 24.0 / 16384.0 * (pw.min(ph) as f32 / 64.0);
            g.Color3f(0.9, 0.9, 0.3);
            g.Begin(gl::TRIANGLES);
            g.Vertex2f(-e, -e);
            g.Vertex2f(e, -e * 0.9);
            g.Vertex2f(0.1 * e, e);
            g.End();
        }
        // 6. glDepthRange(0.5, 0.5), LESS: the second (nearer) quad fails on the equal depth.
        panel(g, w, h, 3, 2, 5);
        ortho(g, 1.0);
        g.DepthRange(0.5, 0.5);
        g.Enable(gl::DEPTH_TEST);
        g.Color3f(0.9, 0.1, 0.1);
        quad(g, -0.8, -0.8, 0.5, 0.5, 0.5);
        g.Color3f(0.1, 0.9, 0.1);
        quad(g, -0.5, -0.5, 0.8, 0.8, -0.5);
        g.Disable(gl::DEPTH_TEST);
        g.DepthRange(0.0, 1.0);
        g.Disable(gl::SCISSOR_TEST);
        g.Viewport(0, 0, w, h);
    }
}
