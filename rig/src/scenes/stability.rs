//! Pictures of the stability matrix's cases (tests/README.md, "Stability matrix"), rendered
//! through every implementation for the HTML report. They are pictures, not conformance
//! assertions: most cases are undefined or unspecified, and Mesa may legitimately differ
//! (the matrix says where). The assertions are tests/stability/*.rs, through glemu's Rust API.
//!
//! Each scene cuts the window into panels (`panel`: viewport + scissor + a cleared background
//! of its own grey, so an empty panel is visibly empty) and draws one case per panel. Every
//! scene is deterministic, sets all state it uses, puts it back, and raises no GL error on
//! glemu or Mesa (the error-raising cases of the matrix — near = far, negative viewports — are
//! left to the tests). `stab_accum` needs an accumulation buffer (`CASES` says so).

mod maps;
mod planes;

use super::Scene;
use crate::gl::{self, Gl};
use maps::{cube_seams, cube_ties, sphere_map, texgen_normals};
use planes::{accum, geometry, shadows, viewport};

pub const STABILITY_SCENES: &[Scene] = &[
    Scene {
        name: "stab_sphere_map",
        run: sphere_map,
    },
    Scene {
        name: "stab_cube_ties",
        run: cube_ties,
    },
    Scene {
        name: "stab_cube_seams",
        run: cube_seams,
    },
    Scene {
        name: "stab_texgen_normals",
        run: texgen_normals,
    },
    Scene {
        name: "stab_accum",
        run: accum,
    },
    Scene {
        name: "stab_shadows",
        run: shadows,
    },
    Scene {
        name: "stab_geometry",
        run: geometry,
    },
    Scene {
        name: "stab_viewport",
        run: viewport,
    },
];

/// A stability picture: its scene, the accumulation bits it needs, and what its panels show
/// (the matrix rows, left to right and top to bottom).
pub struct Case {
    pub scene: &'static str,
    pub accum_bits: u32,
    pub shows: &'static str,
}

pub const CASES: &[Case] = &[
    Case {
        scene: "stab_sphere_map",
        accum_bits: 0,
        shows: "sphere map of rings (centre white, rim red/blue by side): a triangle straddling the rim — the smear through the centre; a fan whose centre vertex is on the view axis with n ⟂ u (r = (0, 0, −1), m = 0: undefined); a sphere at grazing angles; the same sphere moved off the axis (view dependence)",
    },
    Case {
        scene: "stab_cube_ties",
        accum_bits: 0,
        shows: "glTexCoord3f straight into a NEAREST cube map with 2² faces (hue = face, shade = texel): top rows the ties |x| = |y|, |x| = |z|, |y| = |z|, |x| = |y| = |z| with every sign; bottom row ±0.0 components, the zero vector, NaN and Inf directions",
    },
    Case {
        scene: "stab_cube_seams",
        accum_bits: 0,
        shows: "a LINEAR 4² cube map (CLAMP_TO_EDGE) sampled along directions sweeping across the +X | +Z edge: top seamless off (each face filtered alone: a jump), bottom GL_TEXTURE_CUBE_MAP_SEAMLESS (filtered across the edge); right: a sphere reflecting NEAREST_MIPMAP_NEAREST levels coloured per level (λ at face edges)",
    },
    Case {
        scene: "stab_texgen_normals",
        accum_bits: 0,
        shows: "zero normal: NORMAL_MAP, REFLECTION_MAP (cube, hue = face), SPHERE_MAP (ring map); lit spheres under glScale(0.5): NORMALIZE off (normals of length 2), NORMALIZE on, and glScale(0.5, 0.5, 1) with RESCALE_NORMAL (exact only for uniform scales)",
    },
    Case {
        scene: "stab_accum",
        accum_bits: 16,
        shows: "bands, bottom up, over a grey ramp: LOAD 1 + ACCUM 1, RETURN 1 (overflow to 2: float keeps it, Mesa's SNORM16 wraps); LOAD 1 + ACCUM 1, RETURN 0.5; LOAD 0.75, MULT 3, RETURN 0.5; 1000 × ACCUM 0.001, RETURN 1 (drift and banding); LOAD 0.5 + ACCUM Inf, RETURN 1; LOAD 0.5, MULT 0, ADD 0.25, RETURN 1; LOAD 0.6, RETURN 1 under colour mask (green off) and a narrower scissor",
    },
    Case {
        scene: "stab_shadows",
        accum_bits: 0,
        shows: "planar shadow matrix onto z = 0 (grey receiver, white occluder outline, yellow light): light above the plane (the shadow); light on the plane (rank-1 matrix, zero area); light below the plane (w′ < 0, clipped); −M with the light below (the false shadow); a triangle reaching past the light's height (the part behind the light clipped)",
    },
    Case {
        scene: "stab_geometry",
        accum_bits: 0,
        shows: "a triangle, a line loop and points each with one NaN or Inf vertex (only the finite parts drawn); a w = 0 vertex (the half-infinite strip); an apex at 10³⁰; a quad at ±10³⁰ (clipping cancels in f32); slivers and zero-area triangles; z = 10³⁰ and (0, 0, 0, 0) vertices",
    },
    Case {
        scene: "stab_viewport",
        accum_bits: 0,
        shows: "glViewport 0×0 (a point at the origin, quads and lines nothing), 0×h and w×0 with lines; a 16384² viewport and a 2³⁰² one (clamped to the same) centred on the panel; glDepthRange(0.5, 0.5) with LESS: the nearer green quad fails on the equal depth, red stays",
    },
];

/// The accumulation bits `scene` needs (0 when it is not a stability scene or needs none).
pub fn accum_bits(scene: &str) -> u32 {
    CASES
        .iter()
        .find(|c| c.scene == scene)
        .map_or(0, |c| c.accum_bits)
}
/// Selects panel `i` of a `cols` × `rows` grid (row 0 at the top): viewport and scissor on
/// it, cleared to a grey that alternates with `i`. Returns its (x, y, width, height).
pub(super) fn panel(g: &Gl, w: i32, h: i32, cols: i32, rows: i32, i: i32) -> (i32, i32, i32, i32) {
    let (c, r) = (i % cols, rows - 1 - i / cols);
    let (x0, x1) = (w * c / cols, w * (c + 1) / cols);
    let (y0, y1) = (h * r / rows, h * (r + 1) / rows);
    let grey = if i % 2 == 0 { 0.16 } else { 0.24 };
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Enable(gl::SCISSOR_TEST);
        g.Scissor(x0, y0, x1 - x0, y1 - y0);
        g.Viewport(x0, y0, x1 - x0, y1 - y0);
        g.ClearColor(grey, grey, grey + 0.04, 1.0);
        g.Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    }
    (x0, y0, x1 - x0, y1 - y0)
}

/// Projection and modelview: glFrustum with the eye at the origin looking down −z, `half`
/// the vertical half-extent at the near plane, widened by the current viewport's aspect.
pub(super) fn frustum(g: &Gl, half: f64) {
    let a = aspect(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Frustum(-half * a, half * a, -half, half, 1.0, 20.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
    }
}

/// Width over height of the current viewport (1 for an empty one).
pub(super) fn aspect(g: &Gl) -> f64 {
    let mut v = [0i32; 4];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe { g.GetIntegerv(gl::VIEWPORT, v.as_mut_ptr()) };
    if v[2] > 0 && v[3] > 0 {
        v[2] as f64 / v[3] as f64
    } else {
        1.0
    }
}

/// Projection glOrtho(±r vertically, widened by the viewport's aspect), identity modelview.
pub(super) fn ortho_square(g: &Gl, r: f64) {
    let a = aspect(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Ortho(-r * a, r * a, -r, r, -10.0, 10.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
    }
}

/// Projection glOrtho(±r), identity modelview.
pub(super) fn ortho(g: &Gl, r: f64) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Ortho(-r, r, -r, r, -10.0, 10.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
    }
}

pub(super) use super::envmaps::texgen_all as texgen;

/// Quad (x0, y0)–(x1, y1) at z with constant normal n.
pub(super) unsafe fn quad(g: &Gl, x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        g.Begin(gl::QUADS);
        g.Vertex3f(x0, y0, z);
        g.Vertex3f(x1, y0, z);
        g.Vertex3f(x1, y1, z);
        g.Vertex3f(x0, y1, z);
        g.End();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_scene_has_its_case_and_back() {
        assert_eq!(STABILITY_SCENES.len(), CASES.len());
        for (s, c) in STABILITY_SCENES.iter().zip(CASES) {
            assert_eq!(s.name, c.scene);
            assert!(!c.shows.is_empty());
        }
        assert_eq!(accum_bits("stab_accum"), 16);
        assert_eq!(accum_bits("stab_geometry"), 0);
        assert!(
            crate::scenes::SCENES
                .iter()
                .all(|s| !s.name.starts_with("stab_")),
            "not conformance scenes"
        );
    }
}
