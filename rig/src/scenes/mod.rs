//! The scene table. Each scene is `fn(&Gl, w, h)`: it sets every piece of state it depends on
//! (`begin_frame` puts the toggles back to their defaults first), so running it again on the same
//! context — the benchmark's frame loop — draws the same picture. Scenes avoid exact pixel-centre
//! ties by using nonintegral offsets, so rounding-rule differences do not decide whole edges.

use crate::gl::{self, types::GLenum, Gl};
use crate::shapes::Mesh;
use std::sync::OnceLock;

mod aa;
pub mod accum;
mod bitmaps;
mod blend_stencil;
mod clipping;
mod fbo;
mod gl14;
mod lines_points;
mod lit;
mod lod_blend;
mod npot;
mod paths;
mod polygon_modes;
mod quads;
mod shadow_map;
mod spot;
mod sprites;
pub mod chart;
pub mod envmaps;
mod irradiance;
pub mod stability;
pub mod textures;

pub type SceneFn = fn(&Gl, i32, i32);

pub struct Scene {
    pub name: &'static str,
    pub run: SceneFn,
}

pub const SCENES: &[Scene] = &[
    Scene {
        name: "lit_flat",
        run: lit::lit_flat,
    },
    Scene {
        name: "lit_smooth",
        run: lit::lit_smooth,
    },
    Scene {
        name: "flat_ties",
        run: lit::flat_ties,
    },
    Scene {
        name: "spot_twoside",
        run: spot::spot_twoside,
    },
    Scene {
        name: "clipping",
        run: clipping::clipping,
    },
    Scene {
        name: "lines_points",
        run: lines_points::lines_points,
    },
    Scene {
        name: "blend_stencil",
        run: blend_stencil::blend_stencil,
    },
    Scene {
        name: "paths_immediate",
        run: paths::paths_immediate,
    },
    Scene {
        name: "paths_arrays",
        run: paths::paths_arrays,
    },
    Scene {
        name: "paths_list",
        run: paths::paths_list,
    },
    Scene {
        name: "polygon_modes",
        run: polygon_modes::polygon_modes,
    },
    Scene {
        name: "quad_split",
        run: quads::quad_split,
    },
    Scene {
        name: "quad_split_clipped",
        run: quads::quad_split_clipped,
    },
    Scene {
        name: "bitmaps",
        run: bitmaps::bitmaps,
    },
    Scene { name: "tex_filters", run: textures::tex_filters },
    Scene { name: "tex_env_formats", run: textures::tex_env_formats },
    Scene { name: "tex_combine", run: textures::tex_combine },
    Scene { name: "texgen_stripes", run: textures::texgen_stripes },
    Scene { name: "cube_reflect", run: envmaps::cube_reflect },
    Scene { name: "sphere_map", run: envmaps::sphere_map },
    Scene { name: "cube_normal", run: envmaps::cube_normal },
    Scene { name: "cube_dynamic", run: envmaps::cube_dynamic },
    Scene { name: "mirror_ortho", run: envmaps::mirror_ortho },
    Scene { name: "cube_seams", run: envmaps::cube_seams },
    Scene { name: "cube_seamless", run: envmaps::cube_seamless },
    Scene { name: "irradiance", run: irradiance::irradiance },
    Scene { name: "paraboloid", run: irradiance::paraboloid },
    Scene { name: "color_sum", run: gl14::color_sum },
    Scene { name: "fog_coord", run: gl14::fog_coord },
    Scene { name: "point_params", run: gl14::point_params },
    Scene { name: "point_sprites", run: sprites::point_sprites },
    Scene { name: "fbo_chain", run: fbo::fbo_chain },
    Scene { name: "shadow_map", run: shadow_map::shadow_map },
    Scene { name: "shadow_copy", run: shadow_map::shadow_copy },
    Scene { name: "npot_textures", run: npot::npot_textures },
    Scene { name: "lod_bias", run: lod_blend::lod_bias },
    Scene { name: "blend_equations", run: lod_blend::blend_equations },
];

/// The textures issue's benchmark frames (glemu-bench `--scenes bench_reflect,…`).
pub const BENCH_SCENES: &[Scene] = &[
    Scene { name: "bench_reflect", run: envmaps::bench_reflect },
    Scene { name: "bench_spheremap", run: envmaps::bench_spheremap },
    Scene { name: "bench_bilinear", run: envmaps::bench_bilinear },
];

/// Scenes that need an accumulation buffer (`--accum-bits 16`); rig/tests/accum.rs runs
/// `accum_ops`, not the conformance table; `aa8` / `aa32` are the antialiasing benchmark
/// frames of glemu-bench (`--scenes aa8,aa32`).
pub const ACCUM_SCENES: &[Scene] = &[
    Scene {
        name: "accum_ops",
        run: accum::accum_ops,
    },
    Scene {
        name: "aa8",
        run: aa::aa8,
    },
    Scene {
        name: "aa32",
        run: aa::aa32,
    },
];

/// Scenes where llvmpipe departs from the spec and softpipe follows it: glemu follows the
/// spec, so softpipe is its reference there (rig/tests/conformance.rs, glemu-report); every
/// other scene's reference is llvmpipe. Each entry says why (tests/README.md, divergences).
pub const SOFTPIPE_REFERENCE: &[(&str, &str)] = &[(
    "cube_seams",
    "§3.8.7: cube faces are filtered with the application's wrap mode (REPEAT here); llvmpipe always clamps cube maps to the edge",
)];

pub fn find(name: &str) -> Option<&'static Scene> {
    SCENES
        .iter()
        .chain(ACCUM_SCENES)
        .chain(BENCH_SCENES)
        .chain(stability::STABILITY_SCENES)
        .find(|s| s.name == name)
}

/// A scene to run: a table entry, or a parametrised one (`chart::scene`, e.g.
/// `chart_aa:r2:16`) built from its name.
pub type Runner = Box<dyn Fn(&Gl, i32, i32)>;

/// The scene called `name`, from the tables or from its parameters.
pub fn resolve(name: &str) -> Option<Runner> {
    if let Some(s) = find(name) {
        let f = s.run;
        return Some(Box::new(move |g: &Gl, w: i32, h: i32| f(g, w, h)));
    }
    chart::scene(name)
}

pub fn names() -> Vec<&'static str> {
    SCENES.iter().map(|s| s.name).collect()
}

/// Meshes shared by the scenes, built once per process (not per frame, so the benchmark times GL).
pub struct Meshes {
    pub torus: Mesh,
    pub cube: Mesh,
    pub sphere: Mesh,
    pub octahedron: Mesh,
    pub fine_sphere: Mesh,
    pub fine_torus: Mesh,
    pub color_torus: Mesh,
    pub tube: Mesh,
    pub floor: Mesh,
}

pub fn meshes() -> &'static Meshes {
    static M: OnceLock<Meshes> = OnceLock::new();
    M.get_or_init(|| Meshes {
        torus: Mesh::torus(0.275, 0.85, 16, 16),
        cube: Mesh::cube(1.5),
        sphere: Mesh::sphere(1.0, 16, 16),
        octahedron: Mesh::octahedron(),
        fine_sphere: Mesh::sphere(1.0, 24, 16),
        fine_torus: Mesh::torus(0.3, 0.8, 20, 30),
        color_torus: Mesh::torus(0.22, 0.55, 16, 24).with_position_colors(),
        tube: Mesh::tube(0.6, 1.6, 24, 4),
        floor: Mesh::grid(2.5, 20),
    })
}

/// Capabilities some scene enables; `begin_frame` disables them all.
const TOGGLES: &[GLenum] = &[
    gl::LIGHTING,
    gl::LIGHT0,
    gl::LIGHT1,
    gl::DEPTH_TEST,
    gl::BLEND,
    gl::STENCIL_TEST,
    gl::SCISSOR_TEST,
    gl::CULL_FACE,
    gl::FOG,
    gl::NORMALIZE,
    gl::COLOR_MATERIAL,
    gl::CLIP_PLANE0,
    gl::CLIP_PLANE1,
    gl::POLYGON_OFFSET_FILL,
    gl::POLYGON_OFFSET_LINE,
    gl::POLYGON_OFFSET_POINT,
    gl::COLOR_SUM,
];

/// Resets the state the scenes touch, sets the viewport and clears colour, depth and stencil.
pub fn begin_frame(g: &Gl, w: i32, h: i32, clear: [f32; 4]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for &cap in TOGGLES {
            g.Disable(cap);
        }
        g.ColorMask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);
        g.DepthMask(gl::TRUE);
        g.StencilMask(0xff);
        g.PolygonMode(gl::FRONT_AND_BACK, gl::FILL);
        g.FrontFace(gl::CCW);
        g.CullFace(gl::BACK);
        g.ShadeModel(gl::SMOOTH);
        g.DepthFunc(gl::LESS);
        g.BlendEquation(gl::FUNC_ADD);
        g.BlendFunc(gl::ONE, gl::ZERO);
        g.LineWidth(1.0);
        g.PointSize(1.0);
        g.Fogi(gl::FOG_COORD_SRC, gl::FRAGMENT_DEPTH as i32);
        g.Viewport(0, 0, w, h);
        g.ClearColor(clear[0], clear[1], clear[2], clear[3]);
        g.ClearDepth(1.0);
        g.ClearStencil(0);
        g.Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
    }
}

/// glFrustum for a vertical field of view in degrees and the viewport's aspect ratio.
pub fn perspective(g: &Gl, fovy_deg: f64, aspect: f64, near: f64, far: f64) {
    let top = near * (fovy_deg.to_radians() / 2.0).tan();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Frustum(-top * aspect, top * aspect, -top, top, near, far);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
    }
}

/// A complete material for `face`: every parameter set, so nothing leaks between objects.
pub struct Material {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
}

impl Material {
    pub const fn new(
        ambient: [f32; 4],
        diffuse: [f32; 4],
        specular: [f32; 4],
        shininess: f32,
    ) -> Self {
        Material {
            ambient,
            diffuse,
            specular,
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess,
        }
    }

    pub fn apply(&self, g: &Gl, face: GLenum) {
        // SAFETY: GL calls on the context the harness made current; every pointer passed points to
        // live local data of the length the call reads.
        unsafe {
            g.Materialfv(face, gl::AMBIENT, self.ambient.as_ptr());
            g.Materialfv(face, gl::DIFFUSE, self.diffuse.as_ptr());
            g.Materialfv(face, gl::SPECULAR, self.specular.as_ptr());
            g.Materialfv(face, gl::EMISSION, self.emission.as_ptr());
            g.Materialf(face, gl::SHININESS, self.shininess);
        }
    }
}

/// glLightfv for a vector parameter.
pub fn light(g: &Gl, light: GLenum, pname: GLenum, v: [f32; 4]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe { g.Lightfv(light, pname, v.as_ptr()) }
}
