//! MuJoCo as a test client (issue 16). MuJoCo (from PyPI, pinned, installed into a virtual
//! environment under target/) renders the MJCF scenes of `tests/py/mujoco/` with
//! `MUJOCO_GL=osmesa`: MuJoCo's own OSMesa GLContext is PyOpenGL's osmesa platform, which loads
//! `libOSMesa.so` from the library path (RTLD_GLOBAL); libmujoco's glad then finds
//! `OSMesaGetProcAddress` in the process's global scope (dlsym on the default handle, as
//! `LD_DEBUG=bindings` shows) and takes every GL function from that one library. So
//! LD_LIBRARY_PATH = glemu-lib gives glemu, and LD_LIBRARY_PATH removed gives Debian's
//! `/usr/lib/x86_64-linux-gnu/libOSMesa.so` (libosmesa6-dev, llvmpipe). Both sides print
//! GL_RENDERER from PyOpenGL's glGetString once the context is current.
//!
//! Each scene test renders its frames (two, the physics stepped 60 times between them) on
//! Mesa and on glemu with `tests/py/mujoco_render.py` and asks for the project's goal on
//! every frame (≥ 99.9 % of pixels within ±2 LSB, mean ≤ 0.25/255, llvmpipe's picture
//! covering > 1 %), no GL error on either side, and the worst channel difference at most the
//! scene's bound, which states where the worst pixels are and why. The scenes use MuJoCo's
//! default shadow-map size and 4x multisampled offscreen buffer where the scene is about
//! them (shadows, bodies); `GLEMU_MUJOCO_BASIC=1` in the test's environment sets shadowsize
//! and offsamples to 0 in every model (a check of everything else while depth textures or
//! multisampling are missing). The frame times are the bench runner's: `glemu-bench --scenes
//! mujoco:ground,…` (rig/src/mujoco.rs runs the script for both). Needs python3-venv and PyPI
//! (tools/deps installs the first).
//!
//! Mesa runs with `MESA_EXTENSION_OVERRIDE=-GL_ARB_clip_control`. MuJoCo draws differently
//! when GL_EXTENSIONS names ARB_clip_control (a GL 4.5 feature llvmpipe has and glemu, a GL
//! 2.1 implementation, does not): it calls glClipControl(LOWER_LEFT, ZERO_TO_ONE), maps depth
//! to [1, 0] instead of [1, −1] and offsets its shadow pass by glPolygonOffset(−1.5, −4)
//! instead of (−16, −512). Compared as they come, the two renders are two different programs
//! (measured: the shadows scene 99.927 % within ±2 with max 56, every one of the 87 pixels off
//! by more than 2 brighter on glemu: smaller shadows from the larger offset; bodies 99.867 %,
//! 229 of 230 brighter). With the extension hidden from Mesa both take MuJoCo's path for GL
//! without clip control, and every run asserts that neither side reports it.

mod harness;
use glemu_rig::mujoco::{self, Side};
use harness::*;
use std::sync::Mutex;

const OUT_SUBDIR: &str = "glut-mujoco";
const FRAMES: usize = 2;

/// One process renders at a time (each run is a Python process with its own GL threads; the
/// scene tests share the two cores).
static RENDER: Mutex<()> = Mutex::new(());

/// The bounds of a scene of `glemu_rig::mujoco::SCENES` (which gives its size).
struct Scene {
    name: &'static str,
    /// Largest channel difference allowed on any pixel, at the level measured.
    max: u8,
    /// Where the worst pixels are and why.
    why: &'static str,
}

const SCENES: [Scene; 7] = [
    Scene {
        name: "ground",
        max: 4,
        why: "11 pixels of 76 800 off by 3–4, all on the top face of the box with the builtin \
              gradient cube map (texgen-addressed cube-map sampling at a grazing angle: face \
              coordinates and level of detail round differently); the box untextured gives \
              max 1, and the checker floor is within 1",
    },
    Scene {
        name: "skybox",
        max: 1,
        why: "float rounding of lighting and texture filtering (±1)",
    },
    Scene {
        name: "shadows",
        max: 1,
        why: "float rounding (±1) of lighting, fog and the shadow-map coordinates: two \
              lights' 4096² DEPTH24_STENCIL8 shadow maps compared NEAREST, GEQUAL; measured \
              100 % within ±2, max 1",
    },
    Scene {
        name: "reflection",
        max: 1,
        why: "float rounding (±1) of the mirrored pass and the blended floor",
    },
    Scene {
        name: "fog",
        max: 1,
        why: "float rounding (±1) of the fog factor",
    },
    Scene {
        name: "text",
        max: 0,
        why: "glBitmap text and blended rectangles over a plain scene: identical bytes",
    },
    Scene {
        name: "bodies",
        max: 34,
        why: "2 pixels of 172 800 in the first frame (max 34 and 16), each taking the colour \
              of its shadowed neighbours on one side and of its lit neighbours on the other: \
              the pixel's NEAREST lookup in the 4096² shadow map falls on the other side of a \
              texel boundary (one lookup per pixel, so a whole pixel flips, not a sample); \
              every other pixel within 2, the second frame max 2, with 4x multisampling",
    },
];

fn basic() -> bool {
    std::env::var("GLEMU_MUJOCO_BASIC").is_ok_and(|v| v == "1")
}

/// Renders `scene` on `lib` (glemu: LD_LIBRARY_PATH = glemu-lib; llvmpipe: LD_LIBRARY_PATH
/// removed, GALLIUM_DRIVER=llvmpipe), one render at a time.
fn render(py: &std::path::Path, lib: Lib, scene: &mujoco::Scene, frames: usize, label: &str) -> mujoco::Run {
    let side = match lib {
        Lib::Glemu => Side::Glemu(must(lib_dir(Lib::Glemu))),
        Lib::Llvmpipe => Side::Mesa { driver: "llvmpipe", lp_threads: None },
    };
    let _g = RENDER.lock().unwrap_or_else(|e| e.into_inner());
    must(mujoco::render(py, &side, &[scene], frames, &out_dir().join(label), basic()))
}

fn scene(name: &str) -> &'static Scene {
    SCENES.iter().find(|s| s.name == name).expect("scene")
}

/// Renders `name` on Mesa and glemu and compares every frame.
fn check_scene(name: &str) {
    let s = scene(name);
    let size = mujoco::scene(name).expect("a scene of rig/src/mujoco.rs");
    let py = must(mujoco::venv_python(&mujoco::venv_of(&glemu_rig::impls::target_dir(&exe()))));
    let mesa = render(&py, Lib::Llvmpipe, size, FRAMES, &format!("{name}-llvmpipe"));
    let ours = render(&py, Lib::Glemu, size, FRAMES, &format!("{name}-glemu"));
    for f in 0..FRAMES {
        let key = (name.to_string(), f);
        let (o, m) = (&ours.frames[&key], &mesa.frames[&key]);
        let label = format!("mujoco-{name}-{f}");
        o.save(&out_dir().join(format!("{label}-glemu.png"))).unwrap();
        m.save(&out_dir().join(format!("{label}-llvmpipe.png"))).unwrap();
        let d = check_pair(&label, o, m);
        assert!(
            d.max <= s.max,
            "{label}: worst channel difference {} > {} ({}): {}",
            d.max,
            s.max,
            s.why,
            figures(&d)
        );
        println!(
            "{label}: glemu {:.1} ms, llvmpipe {:.1} ms",
            1e3 * ours.times[&key],
            1e3 * mesa.times[&key]
        );
    }
    // The frames show the scene moving where it has free bodies (the physics ran between them).
    if matches!(name, "bodies" | "reflection") {
        let (a, b) = (&mesa.frames[&(name.to_string(), 0)], &mesa.frames[&(name.to_string(), 1)]);
        assert!(changed_pct(a, b) > 1.0, "{name}: frame 1 should differ from frame 0");
    }
}

#[test]
fn every_scene_has_its_bounds() {
    let bounded: std::collections::BTreeSet<&str> = SCENES.iter().map(|s| s.name).collect();
    let rendered: std::collections::BTreeSet<&str> = mujoco::SCENES.iter().map(|s| s.name).collect();
    assert_eq!(bounded, rendered);
}

#[test]
fn mujoco_textured_ground() {
    check_scene("ground");
}

#[test]
fn mujoco_gradient_skybox() {
    check_scene("skybox");
}

#[test]
fn mujoco_shadows_from_two_lights() {
    check_scene("shadows");
}

#[test]
fn mujoco_reflective_floor() {
    check_scene("reflection");
}

#[test]
fn mujoco_fog() {
    check_scene("fog");
}

#[test]
fn mujoco_text_overlay() {
    check_scene("text");
}

#[test]
fn mujoco_hundreds_of_bodies() {
    check_scene("bodies");
}
