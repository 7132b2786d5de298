//! GL 1.4 per-vertex attributes against llvmpipe:
//! - `color_sum`: secondary colours (glSecondaryColor3*, glSecondaryColorPointer, display
//!   lists) added by GL_COLOR_SUM with lighting off (§3.9), untextured and after a MODULATE
//!   texture, smooth and flat; beside them the same triangles with COLOR_SUM off and with
//!   lighting on (where the sum always applies and the secondary colour is the lit one, §2.14.1).
//! - `fog_coord`: fog from glFogCoord (FOG_COORD_SRC = FOG_COORD, §3.10) in LINEAR, EXP and EXP2,
//!   from immediate mode, FLOAT and DOUBLE fog coordinate arrays and a display list, next to
//!   FRAGMENT_DEPTH fog of the same quads.

use super::begin_frame;
use crate::gl::{self, Gl};

/// A triangle in a cell of a 4 × 4 grid of the unit square, slightly irregular.
fn tri(cell: usize) -> [[f32; 2]; 3] {
    let (cx, cy) = ((cell % 4) as f32 * 0.25 + 0.0173, (cell / 4) as f32 * 0.25 + 0.0119);
    [[cx, cy], [cx + 0.221, cy + 0.031], [cx + 0.087, cy + 0.223]]
}

const PRIMARY: [[f32; 3]; 3] = [[0.6, 0.1, 0.1], [0.1, 0.5, 0.1], [0.1, 0.1, 0.4]];
const SECONDARY: [[f32; 3]; 3] = [[0.1, 0.5, 0.7], [0.8, 0.1, 0.5], [0.3, 0.6, 0.05]];

fn immediate_tri(g: &Gl, cell: usize) {
    let v = tri(cell);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Begin(gl::TRIANGLES);
        for i in 0..3 {
            g.Color3fv(PRIMARY[i].as_ptr());
            g.SecondaryColor3fv(SECONDARY[i].as_ptr());
            g.TexCoord2f(v[i][0] * 6.0, v[i][1] * 6.0);
            g.Vertex2fv(v[i].as_ptr());
        }
        g.End();
    }
}

fn checker(g: &Gl) -> u32 {
    let mut tex = 0;
    let mut data = [0u8; 8 * 8 * 3];
    for (i, t) in data.chunks_exact_mut(3).enumerate() {
        let on = ((i % 8) + (i / 8)) % 2 == 0;
        t.copy_from_slice(if on { &[230, 220, 200] } else { &[90, 120, 160] });
    }
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.GenTextures(1, &mut tex);
        g.BindTexture(gl::TEXTURE_2D, tex);
        g.TexParameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.TexParameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        g.TexImage2D(gl::TEXTURE_2D, 0, gl::RGB as i32, 8, 8, 0, gl::RGB, gl::UNSIGNED_BYTE, data.as_ptr().cast());
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    }
    tex
}

pub fn color_sum(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.05, 0.05, 0.08, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.Ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
        g.MatrixMode(gl::MODELVIEW);
        // Row 0: immediate mode; COLOR_SUM on (smooth, flat), off, and on with lighting.
        g.Enable(gl::COLOR_SUM);
        immediate_tri(g, 0);
        g.ShadeModel(gl::FLAT);
        immediate_tri(g, 1);
        g.ShadeModel(gl::SMOOTH);
        g.Disable(gl::COLOR_SUM);
        immediate_tri(g, 2);
        g.Enable(gl::COLOR_SUM);
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        g.Enable(gl::COLOR_MATERIAL);
        g.Normal3f(0.0, 0.0, 1.0);
        immediate_tri(g, 3);
        g.Disable(gl::COLOR_MATERIAL);
        g.Disable(gl::LIGHTING);
        g.Disable(gl::LIGHT0);
        // Row 1: arrays, the secondary colour as UNSIGNED_BYTE, FLOAT, SHORT and DOUBLE.
        let col: Vec<f32> = PRIMARY.iter().flatten().copied().collect();
        let sec_f: Vec<f32> = SECONDARY.iter().flatten().copied().collect();
        let sec_ub: Vec<u8> = sec_f.iter().map(|x| (x * 255.0) as u8).collect();
        let sec_s: Vec<i16> = sec_f.iter().map(|x| (x * 32767.0) as i16).collect();
        let sec_d: Vec<f64> = sec_f.iter().map(|&x| x as f64).collect();
        g.EnableClientState(gl::VERTEX_ARRAY);
        g.EnableClientState(gl::COLOR_ARRAY);
        g.EnableClientState(gl::SECONDARY_COLOR_ARRAY);
        g.ColorPointer(3, gl::FLOAT, 0, col.as_ptr().cast());
        for (k, (ty, ptr)) in [
            (gl::UNSIGNED_BYTE, sec_ub.as_ptr().cast()),
            (gl::FLOAT, sec_f.as_ptr().cast()),
            (gl::SHORT, sec_s.as_ptr().cast()),
            (gl::DOUBLE, sec_d.as_ptr().cast::<std::ffi::c_void>()),
        ]
        .into_iter()
        .enumerate()
        {
            let pos: Vec<f32> = tri(4 + k).iter().flatten().copied().collect();
            g.VertexPointer(2, gl::FLOAT, 0, pos.as_ptr().cast());
            g.SecondaryColorPointer(3, ty, 0, ptr);
            if k % 2 == 0 {
                g.DrawArrays(gl::TRIANGLES, 0, 3);
            } else {
                let idx: [u16; 3] = [0, 1, 2];
                g.DrawElements(gl::TRIANGLES, 3, gl::UNSIGNED_SHORT, idx.as_ptr().cast());
            }
        }
        g.DisableClientState(gl::SECONDARY_COLOR_ARRAY);
        g.DisableClientState(gl::COLOR_ARRAY);
        g.DisableClientState(gl::VERTEX_ARRAY);
        // Row 2: textured (MODULATE, then the sum), immediate; the integer forms.
        let tex = checker(g);
        g.Enable(gl::TEXTURE_2D);
        immediate_tri(g, 8);
        g.Disable(gl::COLOR_SUM);
        immediate_tri(g, 9);
        g.Enable(gl::COLOR_SUM);
        g.Disable(gl::TEXTURE_2D);
        let v = tri(10);
        g.Begin(gl::TRIANGLES);
        g.Color3f(0.2, 0.2, 0.2);
        g.SecondaryColor3ub(200, 30, 90);
        g.Vertex2fv(v[0].as_ptr());
        g.SecondaryColor3us(10000, 50000, 20000);
        g.Vertex2fv(v[1].as_ptr());
        // GLbyte is gl_generator's c_char, unsigned on AArch64: the signed byte by its bits.
        g.SecondaryColor3b(100, 20, -50i8 as _);
        g.Vertex2fv(v[2].as_ptr());
        g.End();
        let v = tri(11);
        g.Begin(gl::TRIANGLES);
        g.Color3f(0.3, 0.1, 0.2);
        g.SecondaryColor3i(i32::MAX / 2, i32::MAX / 5, 0);
        g.Vertex2fv(v[0].as_ptr());
        g.SecondaryColor3ui(u32::MAX / 3, 0, u32::MAX);
        g.Vertex2fv(v[1].as_ptr());
        g.SecondaryColor3d(0.9, 0.2, 0.4);
        g.Vertex2fv(v[2].as_ptr());
        g.End();
        // Row 3: a display list of secondary-coloured triangles, and the current secondary
        // colour (set outside glBegin) captured by every vertex.
        let l = g.GenLists(1);
        g.NewList(l, gl::COMPILE);
        immediate_tri(g, 12);
        g.EndList();
        g.CallList(l);
        g.DeleteLists(l, 1);
        g.SecondaryColor3s(8000, 20000, 30000);
        let v = tri(13);
        g.Begin(gl::TRIANGLES);
        for (i, p) in v.iter().enumerate() {
            g.Color3fv(PRIMARY[i].as_ptr());
            g.Vertex2fv(p.as_ptr());
        }
        g.End();
        // A big quad: enough fragments for the band renderer's helpers.
        g.Begin(gl::QUADS);
        g.Color3f(0.1, 0.2, 0.3);
        g.SecondaryColor3f(0.5, 0.0, 0.2);
        g.Vertex2f(0.52, 0.77);
        g.SecondaryColor3f(0.0, 0.4, 0.3);
        g.Vertex2f(0.98, 0.77);
        g.SecondaryColor3f(0.2, 0.2, 0.6);
        g.Vertex2f(0.98, 0.99);
        g.SecondaryColor3f(0.7, 0.6, 0.0);
        g.Vertex2f(0.52, 0.99);
        g.End();
        g.Disable(gl::COLOR_SUM);
        g.SecondaryColor3f(0.0, 0.0, 0.0);
        g.DeleteTextures(1, &tex);
    }
}

/// A quad in row `row`, column `col` of a 4 × 4 grid with fog coordinates `f` at its corners.
fn fog_quad(row: usize, col: usize) -> [[f32; 3]; 4] {
    let (x, y) = (col as f32 * 0.25 + 0.013, row as f32 * 0.25 + 0.017);
    [[x, y, -1.3], [x + 0.227, y, -3.1], [x + 0.227, y + 0.221, -6.4], [x, y + 0.221, -2.2]]
}

const FOG_COORDS: [f32; 4] = [0.5, 3.0, 9.5, 5.0];

pub fn fog_coord(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.1, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.Ortho(0.0, 1.0, 0.0, 1.0, 0.0, 10.0);
        g.MatrixMode(gl::MODELVIEW);
        g.Enable(gl::FOG);
        g.Fogfv(gl::FOG_COLOR, [0.8f32, 0.7, 0.3, 1.0].as_ptr());
        g.Fogf(gl::FOG_START, 1.0);
        g.Fogf(gl::FOG_END, 8.5);
        let modes = [(gl::LINEAR, 0.0f32), (gl::EXP, 0.25), (gl::EXP2, 0.18)];
        let list = g.GenLists(1);
        for (row, &(mode, density)) in modes.iter().enumerate() {
            g.Fogi(gl::FOG_MODE, mode as i32);
            g.Fogf(gl::FOG_DENSITY, density);
            // Column 0: immediate mode glFogCoordf; column 1: FLOAT array; column 2: DOUBLE
            // array through glDrawElements; column 3: the same quad with FRAGMENT_DEPTH.
            g.Fogi(gl::FOG_COORD_SRC, gl::FOG_COORD as i32);
            let q = fog_quad(row, 0);
            g.Begin(gl::QUADS);
            for (i, p) in q.iter().enumerate() {
                g.Color3f(0.2 + 0.2 * i as f32, 0.3, 0.9 - 0.2 * i as f32);
                if i == 3 {
                    g.FogCoordd(FOG_COORDS[i] as f64);
                } else {
                    g.FogCoordf(FOG_COORDS[i]);
                }
                g.Vertex3fv(p.as_ptr());
            }
            g.End();
            let pos: Vec<f32> = fog_quad(row, 1).iter().flatten().copied().collect();
            g.Color3f(0.1, 0.6, 0.3);
            g.EnableClientState(gl::VERTEX_ARRAY);
            g.EnableClientState(gl::FOG_COORD_ARRAY);
            g.VertexPointer(3, gl::FLOAT, 0, pos.as_ptr().cast());
            g.FogCoordPointer(gl::FLOAT, 0, FOG_COORDS.as_ptr().cast());
            g.DrawArrays(gl::QUADS, 0, 4);
            let pos: Vec<f32> = fog_quad(row, 2).iter().flatten().copied().collect();
            let fd: Vec<f64> = FOG_COORDS.iter().rev().map(|&f| f as f64).collect();
            g.VertexPointer(3, gl::FLOAT, 0, pos.as_ptr().cast());
            g.FogCoordPointer(gl::DOUBLE, 0, fd.as_ptr().cast());
            let idx: [u8; 4] = [0, 1, 2, 3];
            g.DrawElements(gl::QUADS, 4, gl::UNSIGNED_BYTE, idx.as_ptr().cast());
            g.DisableClientState(gl::FOG_COORD_ARRAY);
            g.DisableClientState(gl::VERTEX_ARRAY);
            g.Fogi(gl::FOG_COORD_SRC, gl::FRAGMENT_DEPTH as i32);
            let q = fog_quad(row, 3);
            g.Begin(gl::QUADS);
            g.Color3f(0.9, 0.3, 0.5);
            for p in &q {
                g.FogCoordf(0.0);
                g.Vertex3fv(p.as_ptr());
            }
            g.End();
        }
        // Row 3: a display list with fog coordinates (LINEAR), a large quad for the band
        // renderer's helpers, and the current fog coordinate set outside glBegin.
        g.Fogi(gl::FOG_MODE, gl::LINEAR as i32);
        g.Fogi(gl::FOG_COORD_SRC, gl::FOG_COORD as i32);
        g.NewList(list, gl::COMPILE);
        g.Begin(gl::QUADS);
        g.Color3f(0.3, 0.4, 0.9);
        for (i, p) in fog_quad(3, 0).iter().enumerate() {
            g.FogCoordf(FOG_COORDS[3 - i]);
            g.Vertex3fv(p.as_ptr());
        }
        g.End();
        g.EndList();
        g.CallList(list);
        g.DeleteLists(list, 1);
        g.FogCoordf(4.25);
        g.Begin(gl::QUADS);
        g.Color3f(0.2, 0.9, 0.9);
        g.Vertex3f(0.27, 0.77, -1.0);
        g.Vertex3f(0.98, 0.77, -1.0);
        g.Color3f(0.9, 0.2, 0.9);
        g.Vertex3f(0.98, 0.99, -1.0);
        g.Vertex3f(0.27, 0.99, -1.0);
        g.End();
        g.Fogi(gl::FOG_COORD_SRC, gl::FRAGMENT_DEPTH as i32);
        g.FogCoordf(0.0);
        g.Disable(gl::FOG);
    }
}

/// Derived point size (§3.4) for the scene's choice of depths (f64; sizes within 0.05 of a
/// rounding boundary, k + ½, are avoided by moving the point).
fn derived(size: f64, att: [f64; 3], min: f64, max: f64, d: f64) -> f64 {
    (size * (1.0 / (att[0] + att[1] * d + att[2] * d * d)).sqrt()).max(min).min(max)
}

/// A depth near `z0` (negative) whose derived size is not near a rounding boundary.
fn safe_z(size: f64, att: [f64; 3], min: f64, max: f64, z0: f64) -> f64 {
    let mut z = z0;
    for _ in 0..200 {
        let s = derived(size, att, min, max, -z);
        if ((s - s.floor()) - 0.5).abs() > 0.08 {
            break;
        }
        z -= 0.013;
    }
    z
}

/// `point_params`: attenuated points (glPointParameter, §3.4) in an 8 × 8 grid of 32² viewports,
/// each point at eye (0, 0, z) in its own viewport so its distance from the eye is |z| (Mesa
/// uses |z_eye|, the spec the radial distance; there they agree) and every point smaller than
/// its viewport (llvmpipe clips wide points to the viewport). Rows: no attenuation (sizes
/// clamped to the implementation range), quadratic, quadratic with POINT_SIZE_MIN/MAX, all
/// three terms, integer parameters, a display list, glDrawArrays, and blended points with a
/// large fade threshold (no fade without multisampling).
pub fn point_params(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.08, 0.08, 0.1, 1.0]);
    let (cw, ch) = (w / 8, h / 8);
    let rows: [(f64, [f64; 3], f64, f64); 8] = [
        (1.0, [1.0, 0.0, 0.0], 0.0, 255.0),
        (28.0, [0.0, 0.0, 1.0 / 9.0], 0.0, 255.0),
        (28.0, [0.0, 0.0, 1.0 / 9.0], 6.0, 14.0),
        (26.0, [0.5, 0.1, 0.02], 0.0, 255.0),
        (24.0, [1.0, 1.0, 0.0], 0.0, 255.0),
        (22.0, [0.0, 0.3, 0.0], 2.0, 255.0),
        (27.0, [0.2, 0.0, 0.05], 0.0, 20.0),
        (25.0, [0.0, 0.0, 0.08], 0.0, 255.0),
    ];
    let pos: Vec<f32> = vec![0.0; 8 * 3];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        super::perspective(g, 90.0, 1.0, 1.0, 30.0);
        let list = g.GenLists(1);
        for (row, &(size, att, min, max)) in rows.iter().enumerate() {
            let attf = att.map(|x| x as f32);
            let set = |g: &Gl| {
                if row == 4 {
                    let ai = att.map(|x| x as i32);
                    g.PointParameteriv(gl::POINT_DISTANCE_ATTENUATION, ai.as_ptr());
                    g.PointParameteri(gl::POINT_SIZE_MIN, min as i32);
                    g.PointParameteri(gl::POINT_SIZE_MAX, max as i32);
                } else {
                    g.PointParameterfv(gl::POINT_DISTANCE_ATTENUATION, attf.as_ptr());
                    g.PointParameterf(gl::POINT_SIZE_MIN, min as f32);
                    g.PointParameterf(gl::POINT_SIZE_MAX, max as f32);
                }
            };
            if row == 5 {
                g.NewList(list, gl::COMPILE);
                set(g);
                g.EndList();
                g.CallList(list);
            } else {
                set(g);
            }
            if row == 7 {
                g.Enable(gl::BLEND);
                g.BlendFunc(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
                g.PointParameterf(gl::POINT_FADE_THRESHOLD_SIZE, 40.0);
            }
            g.PointSize(if row == 0 { 1.0 } else { size as f32 });
            for col in 0..8 {
                let z = if row == 0 { -2.0 } else { safe_z(size, att, min, max, -3.3 - 2.4 * col as f64) };
                g.Viewport(col * cw, row as i32 * ch, cw, ch);
                if row == 0 {
                    // Sizes 1.2 … 28.6 (below the cell size: llvmpipe clips wide points to
                    // the viewport, see tests/README.md).
                    g.PointSize(1.2 + 3.9 * col as f32 + if col % 2 == 1 { 0.1 } else { 0.0 });
                }
                g.Color4f(0.3 + 0.09 * col as f32, 0.9 - 0.1 * row as f32, 0.5, if row == 7 { 0.6 } else { 1.0 });
                if row == 6 {
                    let mut p = pos.clone();
                    p[3 * col as usize + 2] = z as f32;
                    g.EnableClientState(gl::VERTEX_ARRAY);
                    g.VertexPointer(3, gl::FLOAT, 0, p.as_ptr().cast());
                    g.DrawArrays(gl::POINTS, col, 1);
                    g.DisableClientState(gl::VERTEX_ARRAY);
                } else {
                    g.Begin(gl::POINTS);
                    g.Vertex3f(0.0, 0.0, z as f32);
                    g.End();
                }
            }
        }
        g.DeleteLists(list, 1);
        g.Disable(gl::BLEND);
        g.PointSize(1.0);
        g.PointParameterfv(gl::POINT_DISTANCE_ATTENUATION, [1.0f32, 0.0, 0.0].as_ptr());
        g.PointParameterf(gl::POINT_SIZE_MIN, 0.0);
        g.PointParameterf(gl::POINT_SIZE_MAX, 255.0);
        g.PointParameterf(gl::POINT_FADE_THRESHOLD_SIZE, 1.0);
        g.Viewport(0, 0, w, h);
    }
}
