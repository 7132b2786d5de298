//! `quad_split`: quads, quad strips and polygons with inconsistent corner colours, so the
//! diagonal an implementation splits them along shows in the interpolated colours. Drawn by
//! glBegin/glEnd, glDrawArrays, glDrawElements, glDrawRangeElements and a display list, smooth
//! and flat. The spec leaves the split open; this pins glemu to what llvmpipe does.

use super::begin_frame;
use crate::gl::{self, Gl};

const COLORS: [[f32; 3]; 4] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];

/// A 4-vertex quad in a cell of a 4 × 3 grid (window units), slightly irregular.
fn corners(cell: usize) -> [[f32; 2]; 4] {
    let (cx, cy) = ((cell % 4) as f32 * 0.25 + 0.0217, (cell / 4) as f32 * 0.3333 + 0.0131);
    [[cx, cy], [cx + 0.2, cy + 0.013], [cx + 0.21, cy + 0.29], [cx - 0.004, cy + 0.27]]
}

fn immediate(g: &Gl, prim: u32, v: &[[f32; 2]; 4], order: &[usize]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Begin(prim);
        for &i in order {
            g.Color3fv(COLORS[i].as_ptr());
            g.Vertex2fv(v[i].as_ptr());
        }
        g.End();
    }
}

pub fn quad_split(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.1, 1.0]);
    let quad = [0usize, 1, 2, 3];
    let strip = [0usize, 1, 3, 2];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.Ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
        g.MatrixMode(gl::MODELVIEW);
        for (half, shade) in [(0usize, gl::SMOOTH), (1, gl::FLAT)] {
            g.ShadeModel(shade);
            let base = half * 6;
            immediate(g, gl::QUADS, &corners(base), &quad);
            immediate(g, gl::QUAD_STRIP, &corners(base + 1), &strip);
            immediate(g, gl::POLYGON, &corners(base + 2), &quad);
            // Arrays: the same quad through DrawArrays, DrawElements, DrawRangeElements.
            for (k, how) in [(3usize, 0), (4, 1), (5, 2)] {
                let v = corners(base + k);
                let pos: Vec<f32> = v.iter().flatten().copied().collect();
                let col: Vec<f32> = COLORS.iter().flatten().copied().collect();
                let idx: [u16; 4] = [0, 1, 2, 3];
                g.EnableClientState(gl::VERTEX_ARRAY);
                g.EnableClientState(gl::COLOR_ARRAY);
                g.VertexPointer(2, gl::FLOAT, 0, pos.as_ptr().cast());
                g.ColorPointer(3, gl::FLOAT, 0, col.as_ptr().cast());
                match how {
                    0 => g.DrawArrays(gl::QUADS, 0, 4),
                    1 => g.DrawElements(gl::QUADS, 4, gl::UNSIGNED_SHORT, idx.as_ptr().cast()),
                    _ => g.DrawRangeElements(gl::QUADS, 0, 3, 4, gl::UNSIGNED_SHORT, idx.as_ptr().cast()),
                }
                g.DisableClientState(gl::VERTEX_ARRAY);
                g.DisableClientState(gl::COLOR_ARRAY);
            }
        }
        // A display list of quads replayed, translated into the gaps between the cells.
        let l = g.GenLists(1);
        g.NewList(l, gl::COMPILE);
        immediate(g, gl::QUADS, &corners(0), &quad);
        g.EndList();
        g.ShadeModel(gl::SMOOTH);
        g.Translatef(0.0, 0.66, 0.0);
        g.CallList(l);
        g.DeleteLists(l, 1);
    }
}

/// `quad_split_clipped`: the same two quads with inconsistent corner colours in two
/// viewports, each drawn in one glBegin(GL_QUADS) batch: on the left both lie inside the
/// clip volume, on the right the batch also holds a third quad that crosses the viewport's
/// right edge. llvmpipe splits every quad of a batch that needs clipping along v1–v3 (its
/// clipping pipeline), otherwise along v0–v2, so the two halves differ inside the unclipped
/// quads; a perspective floor of large quads (clipped by the frustum) below them.
pub fn quad_split_clipped(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.1, 1.0]);
    let quad = [0usize, 1, 2, 3];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for half in 0..2 {
            g.Viewport(half * w / 2, h / 2, w / 2, h / 2);
            g.MatrixMode(gl::PROJECTION);
            g.LoadIdentity();
            g.Ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
            g.MatrixMode(gl::MODELVIEW);
            g.LoadIdentity();
            g.Begin(gl::QUADS);
            for cell in [0usize, 5] {
                let v = corners(cell);
                let v = v.map(|[x, y]| [x * 1.9, y * 1.4]);
                for &i in &quad {
                    g.Color3fv(COLORS[i].as_ptr());
                    g.Vertex2fv(v[i].as_ptr());
                }
            }
            if half == 1 {
                let v = [[0.8f32, 0.8], [1.3, 0.82], [1.25, 0.99], [0.79, 0.97]];
                for &i in &quad {
                    g.Color3fv(COLORS[i].as_ptr());
                    g.Vertex2fv(v[i].as_ptr());
                }
            }
            g.End();
        }
        // A floor of 4 × 4 large quads in perspective, per-vertex colours varying across it.
        g.Viewport(0, 0, w, h / 2);
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Frustum(-0.6, 0.6, -0.3, 0.3, 1.0, 20.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
        g.Translatef(0.1, -1.2, -3.0);
        g.Rotatef(23.0, 0.0, 1.0, 0.0);
        g.Begin(gl::QUADS);
        for j in 0..4 {
            for i in 0..4 {
                for (dx, dz) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                    let (x, z) = ((i + dx) as f32 * 1.5 - 3.0, 2.0 - (j + dz) as f32 * 1.5);
                    let c = COLORS[((i + dx) * 3 + (j + dz) * 5) % 4];
                    g.Color3fv(c.as_ptr());
                    g.Vertex3f(x, 0.0, z);
                }
            }
        }
        g.End();
    }
}
