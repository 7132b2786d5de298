//! Rasterization (§3.3–3.5): window-space primitives → spans of fragments.
//!
//! Coordinates are GL window coordinates: origin at the lower-left corner, y up, pixel
//! (px, py) covers [px, px+1) × [py, py+1) and its centre is (px + ½, py + ½).
//!
//! A primitive is turned into plane equations (attribute = a·x + b·y + c, evaluated at pixel
//! centres) and a list of horizontal spans. The fragment stage (`crate::fragment`) receives the
//! planes once per primitive and evaluates them per pixel: depth is linear in window space,
//! the other attributes are perspective-correct (the planes hold attribute/w and 1/w).
//!
//! Only spans inside the given [`ClipRect`] are produced: the framebuffer bounds, the scissor
//! box when enabled and, when rendering in bands on several threads, the band.

pub mod bitmap;
pub mod edge;
pub mod line;
pub mod point;
pub mod stipple;
pub mod triangle;

/// Varying slots of a window vertex. Colours are already front/back selected.
pub mod var {
    pub const COLOR: usize = 0;
    /// Secondary (separate specular) colour.
    pub const SPEC: usize = 4;
    /// Fog coordinate (eye-space distance).
    pub const FOG: usize = 8;
    /// Texture unit `i` uses TEX + 4·i .. TEX + 4·i + 4 (s, t, r, q).
    pub const TEX: usize = 12;
}
pub const MAX_VARYINGS: usize = 28;

/// A vertex after clipping, division by w and the viewport transform.
#[derive(Clone, Copy, Debug)]
pub struct WinVertex {
    pub x: f32,
    pub y: f32,
    /// Window depth in [0, 1] (after glDepthRange).
    pub z: f32,
    /// 1 / w_clip.
    pub inv_w: f32,
    pub var: [f32; MAX_VARYINGS],
}

impl Default for WinVertex {
    fn default() -> Self {
        WinVertex { x: 0.0, y: 0.0, z: 0.0, inv_w: 1.0, var: [0.0; MAX_VARYINGS] }
    }
}

/// value(x, y) = a·x + b·y + c, x and y in window coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane {
    pub a: f32,
    pub b: f32,
    pub c: f32,
}

impl Plane {
    #[inline]
    pub fn at(&self, x: f32, y: f32) -> f32 {
        self.a * x + self.b * y + self.c
    }
    pub fn constant(c: f32) -> Plane {
        Plane { a: 0.0, b: 0.0, c }
    }
}

/// Everything the fragment stage needs to evaluate one primitive's fragments.
#[derive(Clone, Debug)]
pub struct Planes {
    /// Window depth in [0, 1], linear in window space (polygon offset already added).
    pub z: Plane,
    /// 1/w, linear in window space.
    pub inv_w: Plane,
    /// var[i]/w for the first `n_var` varyings.
    pub var: [Plane; MAX_VARYINGS],
    pub n_var: usize,
    /// Whether the primitive is front facing (points and lines are).
    pub front_facing: bool,
    /// A flat-shaded triangle's colour varyings (COLOR and SPEC, 8 values): every vertex
    /// carries the provoking vertex's, so every fragment's colour is exactly these
    /// (`FragmentPath::flat_color`). None otherwise. Used when the primitive is recorded.
    pub flat_colors: Option<[f32; 8]>,
}

impl Default for Planes {
    fn default() -> Self {
        Planes {
            z: Plane::default(),
            inv_w: Plane::constant(1.0),
            var: [Plane::default(); MAX_VARYINGS],
            n_var: 0,
            front_facing: true,
            flat_colors: None,
        }
    }
}

/// Receives spans: fragments at pixels x0..x1 (exclusive) of row y.
///
/// A rasterizer calls `primitive` once with a primitive's planes, then `span` for each of
/// its spans with those same planes (a sink that keeps spans for later, such as
/// `fragment::deferred::Queue`, copies the planes once per primitive and relies on this).
/// Triangles hand over their edges instead ([`SpanSink::edges`]).
pub trait SpanSink {
    fn primitive(&mut self, _planes: &Planes) {}
    fn span(&mut self, planes: &Planes, y: i32, x0: i32, x1: i32);
    /// A convex primitive given by its edge functions and the pixel bounds of
    /// [`edge::pixel_bounds`]: its spans are those of [`edge::for_each_span`]. The default
    /// produces them now; a sink may keep the edges and produce them later, row range by
    /// row range (the spans of each row do not depend on the others).
    fn edges(&mut self, planes: &Planes, edges: &[edge::Edge], bounds: (i32, i32, i32, i32)) {
        self.primitive(planes);
        edge::for_each_span(edges, bounds, |y, x0, x1| self.span(planes, y, x0, x1));
    }
}

/// The rectangle fragments may be produced in: x0 ≤ x < x1, y0 ≤ y < y1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClipRect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl ClipRect {
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }
    pub fn intersect(&self, o: &ClipRect) -> ClipRect {
        ClipRect {
            x0: self.x0.max(o.x0),
            y0: self.y0.max(o.y0),
            x1: self.x1.min(o.x1),
            y1: self.y1.min(o.y1),
        }
    }
}
