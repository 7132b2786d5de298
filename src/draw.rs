//! Primitive assembly and the path from a vertex batch to fragments (§2.6.1, §2.12–2.13, §3.5):
//! per-vertex stages → decompose into triangles / lines / points → clip → divide by w and
//! viewport → facing and culling → polygon mode → rasterize → fragment path.
//!
//! Decomposition (the spec leaves the diagonal of a quad open; smooth colours across it
//! depend on the choice) matches llvmpipe as probed on Mesa 22.3.6 (tests/README.md):
//! a quad is split along v0–v2, (0,1,2)(0,2,3), except quads drawn by glDrawElements /
//! glDrawRangeElements or replayed from a display list, which Mesa draws indexed and splits
//! along v1–v3, (0,1,3)(1,2,3). Quad strips split along 2i–2i+3, polygons fan from vertex 0,
//! triangle strips keep the winding with (i+(i&1), i+1−(i&1), i+2). Flat shading takes the
//! colour of Table 2.12's provoking vertex whatever the split.

use crate::context::Context;
use crate::fragment::{FragmentPath, FragmentSink};
use crate::raster::{self, WinVertex};
use crate::state::polygon::PolygonFill;
use crate::tnl::{clip, slot, ClipVertex};
use crate::vertex::{Primitive, VertexIn};

/// A triangle of the decomposed batch: vertex indices, the provoking vertex, and which of
/// its edges (v0→v1, v1→v2, v2→v0) lie on the original primitive's boundary.
#[derive(Clone, Copy)]
struct Tri {
    v: [usize; 3],
    provoking: usize,
    boundary: [bool; 3],
}

/// How a batch of quads is split (see the module note).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuadSplit {
    /// Along v0–v2: immediate mode and glDrawArrays.
    Fan,
    /// Along v1–v3: indexed draws and display-list replay.
    Indexed,
}

fn decompose_triangles(prim: Primitive, n: usize, split: QuadSplit, out: &mut Vec<Tri>) {
    let t = |a, b, c, p, e: [bool; 3]| Tri { v: [a, b, c], provoking: p, boundary: e };
    match prim {
        Primitive::Triangles => {
            for i in (0..n / 3 * 3).step_by(3) {
                out.push(t(i, i + 1, i + 2, i + 2, [true; 3]));
            }
        }
        Primitive::TriangleStrip => {
            for i in 0..n.saturating_sub(2) {
                let o = i & 1;
                out.push(t(i + o, i + 1 - o, i + 2, i + 2, [true; 3]));
            }
        }
        Primitive::TriangleFan => {
            for i in 1..n.saturating_sub(1) {
                out.push(t(0, i, i + 1, i + 1, [true; 3]));
            }
        }
        Primitive::Quads => {
            for i in (0..n / 4 * 4).step_by(4) {
                if split == QuadSplit::Fan {
                    out.push(t(i, i + 1, i + 2, i + 3, [true, true, false]));
                    out.push(t(i, i + 2, i + 3, i + 3, [false, true, true]));
                } else {
                    out.push(t(i, i + 1, i + 3, i + 3, [true, false, true]));
                    out.push(t(i + 1, i + 2, i + 3, i + 3, [true, true, false]));
                }
            }
        }
        Primitive::QuadStrip => {
            let mut i = 0;
            while i + 3 < n {
                out.push(t(i, i + 1, i + 3, i + 3, [true, true, false]));
                out.push(t(i, i + 3, i + 2, i + 3, [false, true, true]));
                i += 2;
            }
        }
        Primitive::Polygon => {
            if n >= 3 {
                for i in 0..n - 2 {
                    out.push(t(i + 1, i + 2, 0, 0, [true, i + 3 == n, i == 0]));
                }
            }
        }
        _ => {}
    }
}

/// Line segments of a batch: (a, b), the second vertex provokes (Table 2.12).
fn decompose_lines(prim: Primitive, n: usize, out: &mut Vec<(usize, usize)>) {
    match prim {
        Primitive::Lines => out.extend((0..n / 2).map(|i| (2 * i, 2 * i + 1))),
        Primitive::LineStrip | Primitive::LineLoop if n >= 2 => {
            out.extend((0..n - 1).map(|i| (i, i + 1)));
            if prim == Primitive::LineLoop {
                out.push((n - 1, 0));
            }
        }
        _ => {}
    }
}

/// Scratch buffers reused from draw to draw (no allocation in the steady state).
#[derive(Default)]
pub struct DrawScratch {
    clip_verts: Vec<ClipVertex>,
    tris: Vec<Tri>,
    segs: Vec<(usize, usize)>,
    poly_in: Vec<ClipVertex>,
    poly_out: Vec<ClipVertex>,
}

impl Context {
    /// Draw one batch of vertices of one primitive type.
    pub(crate) fn draw_batch(&mut self, prim: Primitive, verts: &[VertexIn]) {
        self.validate();
        if verts.is_empty() || self.fb.width() == 0 || self.fb.height() == 0 {
            return;
        }
        let Some(path) = self.derived.fragment.take() else { return };
        let mut sc = std::mem::take(&mut self.derived.scratch);
        sc.clip_verts.clear();
        if let Some(tnl) = &self.derived.tnl {
            tnl.run(&self.st, verts, &mut sc.clip_verts);
        }
        match prim {
            Primitive::Points => self.draw_points(&mut sc, &path),
            Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => {
                sc.segs.clear();
                decompose_lines(prim, sc.clip_verts.len(), &mut sc.segs);
                self.draw_lines(&mut sc, &path);
            }
            _ => {
                sc.tris.clear();
                let split = if self.asm.indexed || self.lists.replaying() { QuadSplit::Indexed } else { QuadSplit::Fan };
                decompose_triangles(prim, sc.clip_verts.len(), split, &mut sc.tris);
                self.draw_tris(&mut sc, &path);
            }
        }
        self.derived.scratch = sc;
        self.derived.fragment = Some(path);
    }

    /// Clip coordinates → window coordinates, with the varyings packed for one face.
    fn to_window(&self, v: &ClipVertex, back: bool, flat_src: Option<&ClipVertex>) -> WinVertex {
        let d = &self.derived;
        let [x, y, z, w] = v.clip;
        let iw = 1.0 / w;
        let mut out = WinVertex {
            x: (x * iw) * d.vp_scale[0] + d.vp_offset[0],
            y: (y * iw) * d.vp_scale[1] + d.vp_offset[1],
            z: (z * iw) * d.vp_scale[2] + d.vp_offset[2],
            inv_w: iw,
            ..WinVertex::default()
        };
        let csrc = flat_src.unwrap_or(v);
        let (c, s) = if back { (slot::BACK, slot::BACK_SPEC) } else { (slot::FRONT, slot::FRONT_SPEC) };
        out.var[raster::var::COLOR..raster::var::COLOR + 4].copy_from_slice(&csrc.attr[c..c + 4]);
        out.var[raster::var::SPEC..raster::var::SPEC + 4].copy_from_slice(&csrc.attr[s..s + 4]);
        out.var[raster::var::FOG] = v.attr[slot::FOG];
        let nt = d.n_tex_units;
        out.var[raster::var::TEX..raster::var::TEX + 4 * nt]
            .copy_from_slice(&v.attr[slot::TEX..slot::TEX + 4 * nt]);
        out
    }

    fn draw_points(&mut self, sc: &mut DrawScratch, path: &FragmentPath) {
        let d = &self.derived;
        let (mask, size, n_var, rect) = (d.user_clip_mask, self.st.point.draw_size(), d.n_var, d.clip_rect);
        for i in 0..sc.clip_verts.len() {
            let v = sc.clip_verts[i];
            if !clip::point_visible(&v, mask) {
                continue;
            }
            let wv = self.to_window(&v, false, None);
            let mut sink = FragmentSink::new(path, &mut self.fb);
            raster::point::rasterize_point(&wv, size, n_var, &rect, &mut sink);
        }
    }

    fn draw_lines(&mut self, sc: &mut DrawScratch, path: &FragmentPath) {
        let d = &self.derived;
        let (mask, width, n_var, rect, flat) = (d.user_clip_mask, self.st.line.draw_width(), d.n_var, d.clip_rect, d.flat);
        for k in 0..sc.segs.len() {
            let (ia, ib) = sc.segs[k];
            let (a, b) = (sc.clip_verts[ia], sc.clip_verts[ib]);
            let Some((a, b)) = clip::clip_line(&a, &b, mask) else { continue };
            let provoking = sc.clip_verts[ib];
            let fs = flat.then_some(&provoking);
            let (wa, wb) = (self.to_window(&a, false, fs), self.to_window(&b, false, fs));
            let mut sink = FragmentSink::new(path, &mut self.fb);
            raster::line::rasterize_line(&wa, &wb, width, n_var, &rect, &mut sink);
        }
    }

    fn draw_tris(&mut self, sc: &mut DrawScratch, path: &FragmentPath) {
        let mask = self.derived.user_clip_mask;
        for k in 0..sc.tris.len() {
            let t = sc.tris[k];
            let vs = t.v.map(|i| sc.clip_verts[i]);
            let provoking = sc.clip_verts[t.provoking];
            let codes = vs.map(|v| clip::outcode(&v));
            if codes[0] & codes[1] & codes[2] & 0x3f != 0 {
                continue; // all outside one plane
            }
            if codes[0] | codes[1] | codes[2] == 0 {
                let mut vs = vs;
                for (v, e) in vs.iter_mut().zip(t.boundary) {
                    v.edge &= e;
                }
                self.draw_polygon(&vs, &provoking, path);
                continue;
            }
            sc.poly_in.clear();
            for (v, e) in vs.iter().zip(t.boundary) {
                let mut v = *v;
                v.edge &= e;
                sc.poly_in.push(v);
            }
            sc.poly_out.clear();
            clip::clip_polygon(&sc.poly_in, mask, &mut sc.poly_out);
            let n = sc.poly_out.len();
            if n < 3 {
                continue;
            }
            let out = std::mem::take(&mut sc.poly_out);
            self.draw_polygon(&out, &provoking, path);
            sc.poly_out = out;
        }
    }

    /// A convex polygon in clip space (inside the view volume): facing, culling, polygon
    /// mode, then triangles fanned from vertex 0.
    fn draw_polygon(&mut self, poly: &[ClipVertex], provoking: &ClipVertex, path: &FragmentPath) {
        let n = poly.len();
        // Facing from the snapped window-space area of the whole polygon.
        let front_win: Vec<WinVertex> = poly.iter().map(|v| self.to_window(v, false, None)).collect();
        let mut area = 0.0;
        for i in 1..n - 1 {
            area += raster::triangle::snapped_area(&[front_win[0], front_win[i], front_win[i + 1]]);
        }
        if area == 0.0 || !area.is_finite() {
            return;
        }
        let d = &self.derived;
        let ccw = area > 0.0;
        let _ = ccw;
        let front = self.st.polygon.front_face.is_front(area);
        if self.st.enables.cull_face && self.st.polygon.cull_face_mode.culls(front) {
            return;
        }
        let back_colors = !front && d.two_side;
        let flat = d.flat;
        let fs = flat.then_some(provoking);
        let win: Vec<WinVertex> = if back_colors || flat {
            poly.iter().map(|v| self.to_window(v, back_colors, fs)).collect()
        } else {
            front_win
        };
        let mode = self.st.polygon.mode(front);
        let d = &self.derived;
        let rect = d.clip_rect;
        let n_var = d.n_var;
        match mode {
            PolygonFill::Fill => {
                let params = self.tri_params(front, self.st.enables.polygon_offset_fill);
                let mut sink = FragmentSink::new(path, &mut self.fb);
                for i in 1..n - 1 {
                    raster::triangle::rasterize(&[win[0], win[i], win[i + 1]], &params, &rect, &mut sink);
                }
            }
            PolygonFill::Line | PolygonFill::Point => {
                let (is_line, offset_on) = match mode {
                    PolygonFill::Line => (true, self.st.enables.polygon_offset_line),
                    _ => (false, self.st.enables.polygon_offset_point),
                };
                // Polygon offset (§3.5.5) moves the edges and vertices by the polygon's offset.
                let mut win = win;
                if offset_on {
                    let off = raster::triangle::PolygonOffset {
                        factor: self.st.polygon.offset_factor,
                        units: self.st.polygon.offset_units,
                    };
                    let o = raster::triangle::polygon_offset(&[win[0], win[1], win[2]], off, self.fb.depth_bits());
                    for v in win.iter_mut() {
                        v.z = (v.z + o).clamp(0.0, 1.0);
                    }
                }
                let width = self.st.line.draw_width();
                let size = self.st.point.draw_size();
                let mut sink = FragmentSink::new(path, &mut self.fb);
                for i in 0..n {
                    if !poly[i].edge {
                        continue;
                    }
                    if is_line {
                        let j = (i + 1) % n;
                        raster::line::rasterize_line(&win[i], &win[j], width, n_var, &rect, &mut sink);
                    } else {
                        raster::point::rasterize_point(&win[i], size, n_var, &rect, &mut sink);
                    }
                }
            }
        }
    }

    fn tri_params(&self, front: bool, offset_on: bool) -> raster::triangle::TriParams {
        let p = &self.st.polygon;
        raster::triangle::TriParams {
            n_var: self.derived.n_var,
            offset: offset_on.then_some(raster::triangle::PolygonOffset {
                factor: p.offset_factor,
                units: p.offset_units,
            }),
            depth_bits: self.fb.depth_bits(),
            front_facing: front,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quads_split_so_the_last_vertex_provokes() {
        let mut out = Vec::new();
        decompose_triangles(Primitive::Quads, 8, QuadSplit::Fan, &mut out);
        assert_eq!(out.len(), 4);
        assert_eq!(out[0].v, [0, 1, 2]);
        assert_eq!(out[1].v, [0, 2, 3]);
        assert!(out.iter().all(|t| t.provoking % 4 == 3));
        out.clear();
        decompose_triangles(Primitive::Quads, 4, QuadSplit::Indexed, &mut out);
        assert_eq!(out[0].v, [0, 1, 3]);
        assert_eq!(out[1].v, [1, 2, 3]);
    }

    #[test]
    fn polygon_fans_with_the_first_vertex_provoking_and_marks_boundary_edges() {
        let mut out = Vec::new();
        decompose_triangles(Primitive::Polygon, 5, QuadSplit::Fan, &mut out);
        assert_eq!(out.len(), 3);
        assert!(out.iter().all(|t| t.provoking == 0));
        let boundary: usize = out.iter().map(|t| t.boundary.iter().filter(|&&b| b).count()).sum();
        assert_eq!(boundary, 5);
    }

    #[test]
    fn strips_keep_winding() {
        let mut out = Vec::new();
        decompose_triangles(Primitive::TriangleStrip, 5, QuadSplit::Fan, &mut out);
        assert_eq!(out[0].v, [0, 1, 2]);
        assert_eq!(out[1].v, [2, 1, 3]);
        assert_eq!(out[2].v, [2, 3, 4]);
        let mut lines = Vec::new();
        decompose_lines(Primitive::LineLoop, 3, &mut lines);
        assert_eq!(lines, vec![(0, 1), (1, 2), (2, 0)]);
    }
}
