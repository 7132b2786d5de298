//! Primitive assembly and the path from a vertex batch to fragments (§2.6.1, §2.12–2.13, §3.5):
//! per-vertex stages → decompose into triangles / lines / points → clip → divide by w and
//! viewport → facing and culling → polygon mode → rasterize → fragment path.
//!
//! Decomposition (the spec leaves the diagonal of a quad open; smooth colours across it
//! depend on the choice) matches llvmpipe as probed on Mesa 22.3.6 (tests/README.md):
//! a quad is split along v0–v2, (0,1,2)(0,2,3), except quads drawn by glDrawElements /
//! glDrawRangeElements or replayed from a display list, which Mesa draws indexed and splits
//! along v1–v3, (0,1,3)(1,2,3), and every quad of a batch in which any vertex lies outside
//! the clip volume (llvmpipe's clipping pipeline splits along v1–v3; probed: an unclipped
//! quad drawn in the same glBegin/glEnd as a clipped one splits v1–v3 too). Quad strips split along 2i–2i+3, polygons fan from vertex 0,
//! triangle strips keep the winding with (i+(i&1), i+1−(i&1), i+2). Flat shading takes the
//! colour of Table 2.12's provoking vertex whatever the split.

use crate::context::Context;
use crate::derived::Derived;
use crate::fragment::clear::ClearOp;
use crate::fragment::deferred::ExportTarget;
use crate::fragment::FragmentSink;
use crate::framebuffer::{ClientFormat, CopyError};
use crate::raster::{self, SpanSink, WinVertex};
use crate::state::polygon::PolygonFill;
use crate::state::State;
use crate::tnl::{clip, slot, ClipVertex};
use crate::vertex::{Primitive, VertexIn};

/// A triangle of the decomposed batch: vertex indices, the provoking vertex, and which of
/// its edges (v0→v1, v1→v2, v2→v0) lie on the original primitive's boundary.
#[derive(Clone, Copy)]
struct Tri {
    v: [usize; 3],
    provoking: usize,
    boundary: [bool; 3],
    /// Whether the line stipple counter restarts at this triangle when its edges are drawn
    /// as lines (glPolygonMode LINE): at every independent triangle and strip or fan
    /// triangle, at the first triangle of each quad and of a polygon (Mesa's decomposition,
    /// which llvmpipe's unfilled polygons go through).
    reset: bool,
}

/// How a batch of quads is split (see the module note).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuadSplit {
    /// Along v0–v2: immediate mode and glDrawArrays.
    Fan,
    /// Along v1–v3: indexed draws and display-list replay.
    Indexed,
    /// Polygons drawn as lines or points (glPolygonMode LINE / POINT on either face), which
    /// llvmpipe sends through Mesa's draw pipeline: quads split along v1–v3 as
    /// (0, 1, 3), (1, 2, 3), quad strips as (2i + 2, 2i, 2i + 3), (2i, 2i + 1, 2i + 3),
    /// the stipple counter restarting once per quad (see [`Tri::reset`]).
    Unfilled,
}

fn decompose_triangles(prim: Primitive, n: usize, split: QuadSplit, out: &mut Vec<Tri>) {
    let t = |a, b, c, p, e: [bool; 3]| Tri { v: [a, b, c], provoking: p, boundary: e, reset: true };
    let cont = |a, b, c, p, e: [bool; 3]| Tri { v: [a, b, c], provoking: p, boundary: e, reset: false };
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
                    out.push(cont(i, i + 2, i + 3, i + 3, [false, true, true]));
                } else {
                    out.push(t(i, i + 1, i + 3, i + 3, [true, false, true]));
                    out.push(cont(i + 1, i + 2, i + 3, i + 3, [true, true, false]));
                }
            }
        }
        Primitive::QuadStrip => {
            let mut i = 0;
            while i + 3 < n {
                if split == QuadSplit::Unfilled {
                    out.push(t(i + 2, i, i + 3, i + 3, [true, false, true]));
                    out.push(cont(i, i + 1, i + 3, i + 3, [true, true, false]));
                } else {
                    out.push(t(i, i + 1, i + 3, i + 3, [true, true, false]));
                    out.push(cont(i, i + 3, i + 2, i + 3, [false, true, true]));
                }
                i += 2;
            }
        }
        Primitive::Polygon => {
            if n >= 3 {
                for i in 0..n - 2 {
                    let tri = if i == 0 { t } else { cont };
                    out.push(tri(i + 1, i + 2, 0, 0, [true, i + 3 == n, i == 0]));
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
    /// Window vertices of the polygon being drawn.
    win: Vec<WinVertex>,
    /// `clip::outcode` of every vertex of `clip_verts` (triangles share vertices).
    codes: Vec<u8>,
}

/// What drawing a primitive reads besides its vertices (borrowed apart from the sink, which
/// holds the framebuffer or the deferred queue).
struct DrawEnv<'a> {
    st: &'a State,
    d: &'a Derived,
    depth_bits: u32,
    /// The top of the modelview stack: attenuated points need their eye distance (§3.4).
    modelview: &'a glam::Mat4,
    /// The inverse projection, when points are attenuated: the eye position of a polygon's
    /// (possibly clipped) vertex drawn as a point (glPolygonMode POINT) from its clip position.
    inv_projection: Option<glam::Mat4>,
    /// In selection mode (§5.2): the hit gathered so far (least and greatest window z).
    /// Primitives that survive clipping and culling add their vertices' z here and are not
    /// rasterized.
    hits: Option<&'a std::cell::Cell<Option<(f32, f32)>>>,
}

/// A selection hit at window depth `z` into `h`.
fn add_hit(h: &std::cell::Cell<Option<(f32, f32)>>, z: f32) {
    h.set(crate::select::widen(h.get(), z));
}

/// The sink of selection mode: no fragments.
struct NoSpans;

impl SpanSink for NoSpans {
    fn span(&mut self, _: &raster::Planes, _: i32, _: i32, _: i32) {}
}

impl Context {
    /// Draw one batch of vertices of one primitive type.
    ///
    /// Spans go to the fragment path directly, or, when rendering is deferred (the default,
    /// see `fragment::deferred`), into the queue that renders them by bands on several
    /// threads when the framebuffer is next needed ([`Context::flush_deferred`]).
    pub(crate) fn draw_batch(&mut self, prim: Primitive, verts: &[VertexIn]) {
        self.validate();
        if verts.is_empty() || self.fb.width() == 0 || self.fb.height() == 0 {
            return;
        }
        // Transformed and lit once; a multisample framebuffer rasterizes the clip-space
        // vertices once per sample plane (only the viewport offset differs).
        let mut sc = std::mem::take(&mut self.derived.scratch);
        sc.clip_verts.clear();
        if let Some(tnl) = &self.derived.tnl {
            tnl.run(&self.st, verts, &mut sc.clip_verts);
        }
        self.derived.scratch = sc;
        if self.selecting() {
            self.select_batch(prim, verts);
        } else if self.fbo.planes.is_empty() {
            self.draw_batch_once(prim, verts);
        } else {
            self.for_each_sample(|c| c.draw_batch_once(prim, verts));
        }
    }

    /// Run `draw` once per sample of the multisample draw framebuffer, with that sample's
    /// plane as `Context::fb` (see `api/framebuffers.rs`, "Multisampling"): with
    /// GL_MULTISAMPLE enabled, window coordinates moved so that sample k's position is at
    /// the pixel centre; disabled, unmoved (every sample gets the single-sample fragments,
    /// GL 2.1 §3.2.1). Each plane's deferred work is rendered before the next is swapped in.
    fn for_each_sample(&mut self, mut draw: impl FnMut(&mut Context)) {
        self.validate();
        let shapes = self.st.enables.multisample;
        let base = self.derived.vp_offset;
        for k in 0..=self.fbo.planes.len() {
            if k > 0 {
                std::mem::swap(&mut self.fb, &mut self.fbo.planes[k - 1]);
            }
            let pos = crate::api::framebuffers::SAMPLE_POSITIONS[k % 4];
            let d = if shapes { [0.5 - pos[0], 0.5 - pos[1]] } else { [0.0; 2] };
            self.derived.vp_offset = [base[0] + d[0], base[1] + d[1], base[2]];
            self.derived.sample_shift = d;
            self.derived.sample_shapes = shapes;
            draw(self);
            self.flush_deferred();
            if k > 0 {
                std::mem::swap(&mut self.fb, &mut self.fbo.planes[k - 1]);
            }
        }
        self.derived.vp_offset = base;
        self.derived.sample_shift = [0.0; 2];
        self.derived.sample_shapes = false;
    }

    /// Selection mode: the batch's primitives clipped and culled as for drawing, their
    /// vertices' window z gathered as a hit (`crate::select`), nothing rasterized.
    fn select_batch(&mut self, prim: Primitive, verts: &[VertexIn]) {
        let mut sc = std::mem::take(&mut self.derived.scratch);
        let hits = std::cell::Cell::new(None);
        let env = DrawEnv {
            st: &self.st,
            d: &self.derived,
            depth_bits: self.fb.depth_bits(),
            modelview: self.mats.modelview.top(),
            inv_projection: None,
            hits: Some(&hits),
        };
        let split = if self.asm.indexed || self.lists.replaying() { QuadSplit::Indexed } else { QuadSplit::Fan };
        primitives(&env, &mut sc, prim, verts, split, &mut NoSpans);
        self.derived.scratch = sc;
        if let Some((lo, hi)) = hits.get() {
            self.select.hit(lo);
            self.select.hit(hi);
        }
    }

    /// Rasterize one batch whose clip-space vertices [`Context::draw_batch`] left in the
    /// scratch buffers into `Context::fb`.
    fn draw_batch_once(&mut self, prim: Primitive, verts: &[VertexIn]) {
        self.validate();
        let Some(path) = self.derived.fragment.take() else { return };
        let mut sc = std::mem::take(&mut self.derived.scratch);
        let mut queue = std::mem::take(&mut self.derived.queue);
        let split = if self.asm.indexed || self.lists.replaying() { QuadSplit::Indexed } else { QuadSplit::Fan };
        let inv_projection = self.st.point.attenuated().then(|| crate::matrix::inverse(self.mats.projection.top()).unwrap_or(glam::Mat4::IDENTITY));
        let env = DrawEnv {
            st: &self.st,
            d: &self.derived,
            depth_bits: self.fb.depth_bits(),
            modelview: self.mats.modelview.top(),
            inv_projection,
            hits: None,
        };
        let mut direct;
        let sink: &mut dyn SpanSink = if queue.deferring() && !path.is_wide() {
            queue.begin_batch(&path, self.fb.width(), self.fb.height());
            &mut queue
        } else {
            direct = FragmentSink::new(&path, &mut self.fb);
            &mut direct
        };
        primitives(&env, &mut sc, prim, verts, split, sink);
        queue.kick(&mut self.fb);
        self.derived.queue = queue;
        self.derived.scratch = sc;
        self.derived.fragment = Some(path);
    }

    /// Run `emit` with the span sink draws use (the deferred queue or the fragment path
    /// directly) and the derived state, for drawing that is not a vertex batch (glBitmap).
    pub(crate) fn draw_spans(&mut self, emit: impl Fn(&Derived, &mut dyn SpanSink)) {
        if self.fbo.planes.is_empty() {
            self.draw_spans_once(&emit);
        } else {
            // Bitmap fragments cover every sample (§3.7): the same spans in every plane.
            self.for_each_sample(|c| c.draw_spans_once(&emit));
        }
    }

    fn draw_spans_once(&mut self, emit: &impl Fn(&Derived, &mut dyn SpanSink)) {
        self.validate();
        if self.fb.width() == 0 || self.fb.height() == 0 {
            return;
        }
        let Some(path) = self.derived.fragment.take() else { return };
        let mut queue = std::mem::take(&mut self.derived.queue);
        let mut direct;
        let sink: &mut dyn SpanSink = if queue.deferring() && !path.is_wide() {
            queue.begin_batch(&path, self.fb.width(), self.fb.height());
            &mut queue
        } else {
            direct = FragmentSink::new(&path, &mut self.fb);
            &mut direct
        };
        emit(&self.derived, sink);
        queue.kick(&mut self.fb);
        self.derived.queue = queue;
        self.derived.fragment = Some(path);
    }

    /// Whether drawing, clears and glAccum are recorded for the band renderer: with threads
    /// (`fragment::deferred`), and for RGBA8 storage only (16-bit and float colour buffers
    /// are drawn at once by the general path, `fragment/wide.rs`).
    pub(crate) fn defers(&self) -> bool {
        self.derived.queue.deferring() && !self.fb.color_format().is_wide()
    }

    /// Render every deferred span into the framebuffer. Everything that reads or writes the
    /// framebuffer other than drawing calls this first.
    pub(crate) fn flush_deferred(&mut self) {
        self.derived.queue.flush(&mut self.fb);
    }

    /// Copy the colour buffer into a client buffer ([`crate::framebuffer::Framebuffer::export`]'s layout and
    /// errors). Deferred spans are rendered first, each band copied as soon as it is done
    /// (while it is in the cache, and on the band's thread).
    pub fn export_color(&mut self, out: &mut [u8], fmt: ClientFormat, row_length: usize, y_up: bool) -> Result<(), CopyError> {
        if self.fbo.current != 0 {
            // A framebuffer object is the target: the window's pixels are all rendered.
            self.flush_deferred();
            return self.window_fb_mut().export(out, fmt, row_length, y_up);
        }
        let stride = match self.fb.client_rows(out.len(), fmt, row_length) {
            Ok(s) => s,
            Err(e) => {
                self.flush_deferred();
                return Err(e);
            }
        };
        if self.derived.queue.is_empty() {
            return self.fb.export(out, fmt, row_length, y_up);
        }
        let target = ExportTarget { out, fmt, stride, y_up };
        self.derived.queue.flush_with(&mut self.fb, Some(target));
        Ok(())
    }

    /// glClear's colour, depth and stencil part: into the queue when drawing is deferred (so
    /// it is applied band by band, in order with the spans), otherwise now.
    pub(crate) fn clear_buffers(&mut self, op: ClearOp) {
        if op.is_noop() {
            return;
        }
        if !self.fbo.planes.is_empty() {
            // Every sample of a multisample framebuffer.
            self.flush_deferred();
            crate::fragment::clear::apply(&mut self.fb.view_mut(), &op);
            for p in &mut self.fbo.planes {
                crate::fragment::clear::apply(&mut p.view_mut(), &op);
            }
        } else if self.defers() {
            self.derived.queue.record_clear(op, self.fb.width(), self.fb.height());
        } else {
            crate::fragment::clear::apply(&mut self.fb.view_mut(), &op);
        }
    }

    /// Threads that render deferred spans (`GLEMU_THREADS` sets the default): 1 renders
    /// them on the calling thread, 0 renders every span when it is produced (no deferral).
    /// The pixels are the same for every value.
    pub fn set_render_threads(&mut self, threads: usize) {
        self.flush_deferred();
        self.derived.queue.set_threads(threads);
    }
}

/// The batch's primitives of type `prim` from the clip-space vertices in `sc`, to `sink`.
fn primitives(env: &DrawEnv, sc: &mut DrawScratch, prim: Primitive, verts: &[VertexIn], split: QuadSplit, sink: &mut dyn SpanSink) {
    match prim {
        Primitive::Points => draw_points(env, sc, verts, sink),
        Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => {
            sc.segs.clear();
            decompose_lines(prim, sc.clip_verts.len(), &mut sc.segs);
            draw_lines(env, sc, prim == Primitive::Lines, sink);
        }
        _ => {
            sc.codes.clear();
            sc.codes.extend(sc.clip_verts.iter().map(clip::outcode));
            // llvmpipe splits every quad of a batch along v1–v3 once any vertex of the
            // batch needs clipping (its clipping pipeline decomposes quads that way).
            let p = &env.st.polygon;
            let split = if p.mode(true) != PolygonFill::Fill || p.mode(false) != PolygonFill::Fill {
                QuadSplit::Unfilled
            } else if prim == Primitive::Quads && sc.codes.iter().any(|&c| c != 0) {
                QuadSplit::Indexed
            } else {
                split
            };
            sc.tris.clear();
            decompose_triangles(prim, sc.clip_verts.len(), split, &mut sc.tris);
            draw_tris(env, sc, sink);
        }
    }
}

/// Window position (x, y, z, 1/w) of a clip-space vertex; varyings zero.
fn win_pos(d: &Derived, v: &ClipVertex) -> WinVertex {
    let [x, y, z, w] = v.clip;
    let iw = 1.0 / w;
    WinVertex {
        x: (x * iw) * d.vp_scale[0] + d.vp_offset[0],
        y: (y * iw) * d.vp_scale[1] + d.vp_offset[1],
        z: (z * iw) * d.vp_scale[2] + d.vp_offset[2],
        inv_w: iw,
        ..WinVertex::default()
    }
}

/// The varyings of `v` packed for one face; colours from `flat_src` when flat shading.
fn win_vars(d: &Derived, out: &mut WinVertex, v: &ClipVertex, back: bool, flat_src: Option<&ClipVertex>) {
    let csrc = flat_src.unwrap_or(v);
    let (c, s) = if back { (slot::BACK, slot::BACK_SPEC) } else { (slot::FRONT, slot::FRONT_SPEC) };
    out.var[raster::var::COLOR..raster::var::COLOR + 4].copy_from_slice(&csrc.attr[c..c + 4]);
    out.var[raster::var::SPEC..raster::var::SPEC + 4].copy_from_slice(&csrc.attr[s..s + 4]);
    out.var[raster::var::FOG] = v.attr[slot::FOG];
    let nt = d.n_tex_units;
    out.var[raster::var::TEX..raster::var::TEX + 4 * nt].copy_from_slice(&v.attr[slot::TEX..slot::TEX + 4 * nt]);
}

/// Clip coordinates → window coordinates, with the varyings packed for one face.
fn to_window(d: &Derived, v: &ClipVertex, back: bool, flat_src: Option<&ClipVertex>) -> WinVertex {
    let mut out = win_pos(d, v);
    win_vars(d, &mut out, v, back, flat_src);
    out
}

/// Points (§3.4): `verts[i]` is the vertex `sc.clip_verts[i]` was made from; with a distance
/// attenuation each point's size comes from its eye-space distance to the eye (the origin).
fn draw_points(env: &DrawEnv, sc: &DrawScratch, verts: &[VertexIn], sink: &mut dyn SpanSink) {
    let d = env.d;
    let pt = &env.st.point;
    let (mask, size, n_var, rect) = (d.user_clip_mask, pt.draw_size(), d.n_var, d.clip_rect);
    let attenuated = pt.attenuated();
    let sprite = sprite_of(env);
    for (i, v) in sc.clip_verts.iter().enumerate() {
        if let Some(h) = env.hits {
            // Selection counts points inside the whole view volume (§5.2, §2.12).
            if clip::point_inside(v, mask) {
                add_hit(h, win_pos(d, v).z);
            }
            continue;
        }
        if !clip::point_visible(v, mask) {
            continue;
        }
        let size = match verts.get(i) {
            Some(vi) if attenuated => pt.derived_size(eye_distance(env.modelview, vi.pos)),
            _ => size,
        };
        let wv = to_window(d, v, false, None);
        draw_point_in(d, &wv, size, sprite.as_ref(), n_var, &rect, sink);
    }
}

/// [`draw_point`], or a multisample point: a square of side `size` centred on the point
/// (GL 2.1 §3.3.3, the square of llvmpipe, which has no round multisample points).
fn draw_point_in(d: &Derived, v: &WinVertex, size: f32, sprite: Option<&raster::point::Sprite>, n_var: usize, rect: &raster::ClipRect, sink: &mut dyn SpanSink) {
    if !d.sample_shapes || sprite.is_some() {
        return draw_point(v, size, sprite, n_var, rect, sink);
    }
    let h = if size.is_nan() { 0.5 } else { size.clamp(1.0, raster::point::MAX_SIZE) * 0.5 };
    let corner = |sx: f32, sy: f32| WinVertex { x: v.x + sx * h, y: v.y + sy * h, ..*v };
    let q = [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)];
    sample_quad(d, &q, n_var, rect, sink);
}

/// A multisample line: the rectangle of width `width` centred on a–b, from end to end
/// (GL 2.1 §3.4.4; llvmpipe's rectangular lines).
fn draw_line_in(d: &Derived, a: &WinVertex, b: &WinVertex, width: f32, n_var: usize, rect: &raster::ClipRect, sink: &mut dyn SpanSink) {
    if !d.sample_shapes {
        return raster::line::rasterize_line(a, b, width, n_var, rect, sink);
    }
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len = (dx * dx + dy * dy).sqrt();
    if len == 0.0 || !len.is_finite() {
        return;
    }
    let h = if width.is_nan() { 0.5 } else { width.clamp(1.0, raster::line::MAX_WIDTH) * 0.5 };
    let (nx, ny) = (-dy / len * h, dx / len * h);
    let at = |v: &WinVertex, s: f32| WinVertex { x: v.x + s * nx, y: v.y + s * ny, ..*v };
    sample_quad(d, &[at(a, -1.0), at(b, -1.0), at(b, 1.0), at(a, 1.0)], n_var, rect, sink);
}

/// The quad q0 q1 q2 q3 (either winding) as two triangles, shaded at pixel centres.
fn sample_quad(d: &Derived, q: &[WinVertex; 4], n_var: usize, rect: &raster::ClipRect, sink: &mut dyn SpanSink) {
    let p = raster::triangle::TriParams { n_var, shade_shift: d.sample_shift, ..Default::default() };
    raster::triangle::rasterize(&[q[0], q[1], q[2]], &p, rect, sink);
    raster::triangle::rasterize(&[q[0], q[2], q[3]], &p, rect, sink);
}

/// The point sprite state when POINT_SPRITE is enabled (§3.4.1).
fn sprite_of(env: &DrawEnv) -> Option<raster::point::Sprite> {
    let pt = &env.st.point;
    env.st.enables.point_sprite.then(|| raster::point::Sprite {
        replace: (0..crate::state::MAX_TEXTURE_UNITS).fold(0u8, |m, u| if pt.coord_replace[u] { m | 1 << u } else { m }),
        upper_left: pt.sprite_upper_left,
        n_var: env.d.n_var,
        depth_bits: env.depth_bits,
    })
}

/// One point: a sprite, or the legacy square.
fn draw_point(v: &WinVertex, size: f32, sprite: Option<&raster::point::Sprite>, n_var: usize, rect: &raster::ClipRect, sink: &mut dyn SpanSink) {
    match sprite {
        Some(s) => raster::point::rasterize_sprite(v, size, s, rect, sink),
        None => raster::point::rasterize_point(v, size, n_var, rect, sink),
    }
}

/// The distance from the eye to object-space position `pos` (|(x, y, z) / w| in eye space;
/// |(x, y, z)| for w = 0).
fn eye_distance(modelview: &glam::Mat4, pos: [f32; 4]) -> f32 {
    eye_length(*modelview * glam::Vec4::from_array(pos))
}

/// |(x, y, z) / w| of an eye-space position (|(x, y, z)| for w = 0).
fn eye_length(e: glam::Vec4) -> f32 {
    let l = e.truncate().length();
    if e.w == 0.0 { l } else { l / e.w.abs() }
}

fn draw_lines(env: &DrawEnv, sc: &DrawScratch, independent: bool, sink: &mut dyn SpanSink) {
    let d = env.d;
    let (mask, width, n_var, rect, flat) = (d.user_clip_mask, env.st.line.draw_width(), d.n_var, d.clip_rect, d.flat);
    // Line stipple (§3.4.2, raster/stipple.rs): the counter starts with the primitive and
    // again with each segment of GL_LINES.
    let mut stipple = stipple_of(env);
    for &(ia, ib) in &sc.segs {
        if independent {
            if let Some(s) = &mut stipple {
                s.reset();
            }
        }
        let (a, b) = (&sc.clip_verts[ia], &sc.clip_verts[ib]);
        if let Some(h) = env.hits {
            // Selection clips against the whole view volume (§5.2, §2.12).
            if let Some((a, b)) = clip::clip_line_all(a, b, mask) {
                add_hit(h, win_pos(d, &a).z);
                add_hit(h, win_pos(d, &b).z);
            }
            continue;
        }
        let Some((a, b)) = clip::clip_line(a, b, mask) else { continue };
        let provoking = &sc.clip_verts[ib];
        let fs = flat.then_some(provoking);
        let (wa, wb) = (to_window(d, &a, false, fs), to_window(d, &b, false, fs));
        match &mut stipple {
            Some(s) => s.segment(&wa, &wb, |p, q| draw_line_in(d, p, q, width, n_var, &rect, sink)),
            None => draw_line_in(d, &wa, &wb, width, n_var, &rect, sink),
        }
    }
}

/// The line stipple of the state, when LINE_STIPPLE is enabled.
fn stipple_of(env: &DrawEnv) -> Option<raster::stipple::Stipple> {
    let l = &env.st.line;
    env.st.enables.line_stipple.then(|| raster::stipple::Stipple::new(l.stipple_pattern, l.stipple_factor))
}

fn draw_tris(env: &DrawEnv, sc: &mut DrawScratch, sink: &mut dyn SpanSink) {
    // The same operations compiled for AVX2 (the window vertices' varyings eight at a time).
    draw_tris_at(crate::simd::isa(), env, sc, sink)
}

crate::simd::multiversion! {
    fn draw_tris_at(env: &DrawEnv, sc: &mut DrawScratch, sink: &mut dyn SpanSink) = draw_tris_body;
}

#[inline(always)]
fn draw_tris_body(env: &DrawEnv, sc: &mut DrawScratch, sink: &mut dyn SpanSink) {
    let mask = env.d.user_clip_mask;
    // The line stipple counter of edges drawn as lines, carried from triangle to triangle.
    let mut stipple = stipple_of(env);
    // `sc.codes` holds every vertex's outcode (draw_batch).
    for k in 0..sc.tris.len() {
        let t = sc.tris[k];
        let vs = t.v.map(|i| &sc.clip_verts[i]);
        let provoking = &sc.clip_verts[t.provoking];
        let codes = t.v.map(|i| sc.codes[i]);
        if codes[0] & codes[1] & codes[2] & 0x3f != 0 {
            continue; // all outside one plane
        }
        if codes[0] | codes[1] | codes[2] == 0 {
            let edge = [vs[0].edge & t.boundary[0], vs[1].edge & t.boundary[1], vs[2].edge & t.boundary[2]];
            let edges = Edges { flag: |i| edge[i], reset: t.reset, clipped: false };
            draw_polygon(env, &mut sc.win, 3, |i| vs[i], edges, &mut stipple, provoking, sink);
            continue;
        }
        sc.poly_in.clear();
        for (v, e) in vs.iter().zip(t.boundary) {
            let mut v = **v;
            v.edge &= e;
            sc.poly_in.push(v);
        }
        sc.poly_out.clear();
        clip::clip_polygon(&sc.poly_in, mask, &mut sc.poly_out);
        if sc.poly_out.len() < 3 {
            continue;
        }
        let out = &sc.poly_out;
        let edges = Edges { flag: |i| out[i].edge, reset: true, clipped: true };
        draw_polygon(env, &mut sc.win, out.len(), |i| &out[i], edges, &mut stipple, provoking, sink);
    }
}

/// How a polygon's edges are drawn in glPolygonMode LINE / POINT: `flag(i)` for edge i → i+1
/// (and vertex i), and for line stipple whether the counter restarts with this polygon and
/// whether it came out of the clipper. As Mesa's unfilled stage: an unclipped triangle's
/// edges in the order 2→0, 0→1, 1→2; a clipped polygon's (which Mesa's clipper fans from
/// its first vertex, restarting the counter) 0→1, 1→2, …, (n−1)→0.
struct Edges<F: Fn(usize) -> bool> {
    flag: F,
    reset: bool,
    clipped: bool,
}

/// A convex polygon in clip space (inside the view volume) of `n` vertices `vert(i)` with
/// edge flags `edges.flag(i)`: facing, culling, polygon mode, then triangles fanned from
/// vertex 0.
/// Each window position is computed once; the varyings are packed when the face (and so
/// the colours) is known.
#[allow(clippy::too_many_arguments)]
fn draw_polygon<'v>(
    env: &DrawEnv,
    win: &mut Vec<WinVertex>,
    n: usize,
    vert: impl Fn(usize) -> &'v ClipVertex,
    edges: Edges<impl Fn(usize) -> bool>,
    stipple: &mut Option<raster::stipple::Stipple>,
    provoking: &ClipVertex,
    sink: &mut dyn SpanSink,
) {
    let edge = &edges.flag;
    let (st, d) = (env.st, env.d);
    win.clear();
    win.extend((0..n).map(|i| win_pos(d, vert(i))));
    // Facing from the snapped window-space area of the whole polygon. A triangle is
    // snapped once, for its area and its rasterization, and not copied.
    let tri: Option<&[WinVertex; 3]> = if n == 3 { win[..3].try_into().ok() } else { None };
    let snapped = tri.and_then(raster::triangle::snap_triangle);
    let mut area = 0.0;
    if tri.is_some() {
        area = raster::triangle::area_of(snapped.as_ref());
    } else {
        for i in 1..n - 1 {
            area += raster::triangle::snapped_area(&[win[0], win[i], win[i + 1]]);
        }
    }
    let front = st.polygon.front_face.is_front(area);
    if let Some(h) = env.hits {
        // A hit unless culled (§5.2); zero-area polygons hit, as in Mesa, whose culling
        // (only when enabled) takes a zero area as clockwise and drops NaN areas.
        let culled = st.enables.cull_face && (!area.is_finite() || st.polygon.cull_face_mode.culls(front));
        let drawn = st.polygon.mode(front) == PolygonFill::Fill || (0..n).any(&edge);
        if !culled && drawn {
            for w in win.iter() {
                add_hit(h, w.z);
            }
        }
        return;
    }
    if area == 0.0 || !area.is_finite() {
        return;
    }
    if st.enables.cull_face && st.polygon.cull_face_mode.culls(front) {
        return;
    }
    let back_colors = !front && d.two_side;
    let fs = d.flat.then_some(provoking);
    for (i, w) in win.iter_mut().enumerate() {
        win_vars(d, w, vert(i), back_colors, fs);
    }
    let mode = st.polygon.mode(front);
    let rect = d.clip_rect;
    let n_var = d.n_var;
    match mode {
        PolygonFill::Fill => {
            let mut params = tri_params(env, front, st.enables.polygon_offset_fill);
            // Flat shading: every vertex now has the provoking vertex's colours.
            if fs.is_some() {
                let c = &win[0].var[raster::var::COLOR..raster::var::COLOR + 8];
                params.flat_colors = Some(std::array::from_fn(|i| c[i]));
            }
            if let Some(t) = win[..].first_chunk::<3>().filter(|_| n == 3) {
                raster::triangle::rasterize_snapped(t, snapped, &params, &rect, sink);
            } else {
                for i in 1..n - 1 {
                    raster::triangle::rasterize(&[win[0], win[i], win[i + 1]], &params, &rect, sink);
                }
            }
        }
        PolygonFill::Line | PolygonFill::Point => {
            let (is_line, offset_on) = match mode {
                PolygonFill::Line => (true, st.enables.polygon_offset_line),
                _ => (false, st.enables.polygon_offset_point),
            };
            // Polygon offset (§3.5.5) moves the edges and vertices by the polygon's offset.
            if offset_on {
                let off = raster::triangle::PolygonOffset { factor: st.polygon.offset_factor, units: st.polygon.offset_units };
                let o = raster::triangle::polygon_offset(&[win[0], win[1], win[2]], off, env.depth_bits);
                for v in win.iter_mut() {
                    v.z = (v.z + o).clamp(0.0, 1.0);
                }
            }
            let width = st.line.draw_width();
            // Vertices drawn as points take the point state (§3.5.4): the derived size
            // (the eye position from the clip position) and sprites.
            let size = st.point.draw_size();
            let sprite = if is_line { None } else { sprite_of(env) };
            if let (true, Some(s)) = (edges.reset, stipple.as_mut()) {
                s.reset();
            }
            for k in 0..n {
                let i = if edges.clipped { k } else { (k + n - 1) % n };
                if !edge(i) {
                    continue;
                }
                if is_line {
                    let j = (i + 1) % n;
                    match stipple {
                        Some(s) => s.segment(&win[i], &win[j], |p, q| draw_line_in(d, p, q, width, n_var, &rect, sink)),
                        None => draw_line_in(d, &win[i], &win[j], width, n_var, &rect, sink),
                    }
                } else {
                    let size = match &env.inv_projection {
                        Some(ip) => {
                            let e = *ip * glam::Vec4::from_array(vert(i).clip);
                            st.point.derived_size(eye_length(e))
                        }
                        None => size,
                    };
                    draw_point_in(d, &win[i], size, sprite.as_ref(), n_var, &rect, sink);
                }
            }
        }
    }
}

fn tri_params(env: &DrawEnv, front: bool, offset_on: bool) -> raster::triangle::TriParams {
    let p = &env.st.polygon;
    raster::triangle::TriParams {
        n_var: env.d.n_var,
        offset: offset_on.then_some(raster::triangle::PolygonOffset { factor: p.offset_factor, units: p.offset_units }),
        depth_bits: env.depth_bits,
        front_facing: front,
        flat_colors: None,
        shade_shift: env.d.sample_shift,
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
