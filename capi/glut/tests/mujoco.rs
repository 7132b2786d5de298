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
//! multisampling are missing). `mujoco_frame_times` times each frame on both, alternating
//! rounds. Needs python3-venv and PyPI (tools/deps installs the first).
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
use glemu_rig::picture::Picture;
use harness::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

const OUT_SUBDIR: &str = "glut-mujoco";
/// What the test installs, pinned so the test means the same thing each run: MuJoCo 4.2.0
/// (its wheel is libmujoco with glad, and the Python bindings with the osmesa GLContext),
/// the PyOpenGL release the pyopengl test uses, and the numpy MuJoCo was checked with.
const PACKAGES: [&str; 3] = ["mujoco==4.2.0", "PyOpenGL==4.0.0", "numpy==2.4.6"];
const FRAMES: usize = 2;

/// One process renders at a time (the scene tests and the timing run share the two cores;
/// a frame timed while another test renders would measure the other test).
static RENDER: Mutex<()> = Mutex::new(());

struct Scene {
    name: &'static str,
    width: u32,
    height: u32,
    /// Largest channel difference allowed on any pixel, at the level measured.
    max: u8,
    /// Where the worst pixels are and why.
    why: &'static str,
}

const SCENES: [Scene; 7] = [
    Scene {
        name: "ground",
        width: 320,
        height: 240,
        max: 4,
        why: "11 pixels of 76 800 off by 3–4, all on the top face of the box with the builtin \
              gradient cube map (texgen-addressed cube-map sampling at a grazing angle: face \
              coordinates and level of detail round differently); the box untextured gives \
              max 1, and the checker floor is within 1",
    },
    Scene {
        name: "skybox",
        width: 320,
        height: 240,
        max: 1,
        why: "float rounding of lighting and texture filtering (±1)",
    },
    Scene {
        name: "shadows",
        width: 400,
        height: 300,
        max: 1,
        why: "float rounding (±1) of lighting, fog and the shadow-map coordinates: two \
              lights' 4096² DEPTH24_STENCIL8 shadow maps compared NEAREST, GEQUAL; measured \
              100 % within ±2, max 1",
    },
    Scene {
        name: "reflection",
        width: 320,
        height: 240,
        max: 1,
        why: "float rounding (±1) of the mirrored pass and the blended floor",
    },
    Scene {
        name: "fog",
        width: 320,
        height: 240,
        max: 1,
        why: "float rounding (±1) of the fog factor",
    },
    Scene {
        name: "text",
        width: 320,
        height: 240,
        max: 0,
        why: "glBitmap text and blended rectangles over a plain scene: identical bytes",
    },
    Scene {
        name: "bodies",
        width: 480,
        height: 360,
        max: 34,
        why: "2 pixels of 172 800 in the first frame (max 34 and 16), each taking the colour \
              of its shadowed neighbours on one side and of its lit neighbours on the other: \
              the pixel's NEAREST lookup in the 4096² shadow map falls on the other side of a \
              texel boundary (one lookup per pixel, so a whole pixel flips, not a sample); \
              every other pixel within 2, the second frame max 2, with 4x multisampling",
    },
];

fn venv_python() -> PathBuf {
    static INSTALL: Mutex<()> = Mutex::new(());
    let _g = INSTALL.lock().unwrap_or_else(|e| e.into_inner());
    let venv = out_dir().join("venv");
    let py = venv.join("bin/python");
    let stamp = venv.join(".mujoco-installed");
    let want = PACKAGES.join(" ");
    if std::fs::read_to_string(&stamp).is_ok_and(|s| s == want) {
        return py;
    }
    let ok = Command::new("python3").args(["-m", "venv"]).arg(&venv).status().expect("python3 runs");
    assert!(ok.success(), "python3 -m venv failed (apt-get install python3-venv)");
    let out = Command::new(venv.join("bin/pip"))
        .args(["install", "--quiet", "--disable-pip-version-check"])
        .args(PACKAGES)
        .output()
        .expect("pip runs");
    assert!(out.status.success(), "pip install {want}: {}", String::from_utf8_lossy(&out.stderr));
    std::fs::write(&stamp, &want).unwrap();
    py
}

/// What one run of the script gave: frames by (scene, frame), seconds per frame, stderr.
struct Run {
    frames: BTreeMap<(String, usize), Picture>,
    times: BTreeMap<(String, usize), f64>,
    renderers: Vec<String>,
    stderr: String,
}

fn basic() -> bool {
    std::env::var("GLEMU_MUJOCO_BASIC").is_ok_and(|v| v == "1")
}

/// Renders `scenes` on `lib` (glemu: LD_LIBRARY_PATH = glemu-lib; llvmpipe: LD_LIBRARY_PATH
/// removed, GALLIUM_DRIVER=llvmpipe) with `frames` frames each.
fn render(py: &Path, lib: Lib, scenes: &[&Scene], frames: usize, label: &str) -> Run {
    let dir = out_dir().join(label);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut cmd = Command::new(py);
    cmd.arg(repo_root().join("capi/glut/tests/py/mujoco_render.py")).arg(&dir);
    for s in scenes {
        cmd.arg(format!("{}:{}x{}", s.name, s.width, s.height));
    }
    for k in ["LD_LIBRARY_PATH", "LD_PRELOAD", "GALLIUM_DRIVER", "PYOPENGL_PLATFORM", "MUJOCO_GL", "GLEMU_MUJOCO_BASIC"] {
        cmd.env_remove(k);
    }
    cmd.env("FRAMES", frames.to_string()).env("STEPS", "60");
    if basic() {
        cmd.env("GLEMU_MUJOCO_BASIC", "1");
    }
    match lib {
        Lib::Glemu => cmd.env("LD_LIBRARY_PATH", must(lib_dir(Lib::Glemu))),
        Lib::Llvmpipe => cmd.env("GALLIUM_DRIVER", "llvmpipe").env("MESA_EXTENSION_OVERRIDE", "-GL_ARB_clip_control"),
    };
    let o = {
        let _g = RENDER.lock().unwrap_or_else(|e| e.into_inner());
        cmd.output().expect("python runs")
    };
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{label}: {stderr}");
    let mut run = Run { frames: BTreeMap::new(), times: BTreeMap::new(), renderers: Vec::new(), stderr };
    for line in run.stderr.lines() {
        if let Some(r) = line.strip_prefix("renderer: ") {
            run.renderers.push(r.to_string());
        } else if let Some(t) = line.strip_prefix("time ") {
            let f: Vec<&str> = t.split(' ').collect();
            run.times.insert((f[0].to_string(), f[1].parse().unwrap()), f[2].parse().unwrap());
        } else if let Some(c) = line.strip_prefix("clip_control: ") {
            assert_eq!(c, "False", "{label}: GL_ARB_clip_control reported (module note)");
        } else if let Some(e) = line.strip_prefix("error ") {
            assert!(e.ends_with(" 0x0"), "{label}: GL error after the frames: {line}");
        }
    }
    assert_eq!(run.renderers.len(), scenes.len(), "{label}: one GL context per scene: {}", run.stderr);
    let want = match lib {
        Lib::Glemu => "glemu",
        Lib::Llvmpipe => "llvmpipe",
    };
    for r in &run.renderers {
        assert!(r.starts_with(want), "{label}: GL_RENDERER {r:?} should name {want}");
    }
    for s in scenes {
        for f in 0..frames {
            let path = dir.join(format!("{}-{f}.rgb", s.name));
            let rgb = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let n = (s.width * s.height) as usize;
            assert_eq!(rgb.len(), n * 3, "{}", path.display());
            let rgba: Vec<u8> = rgb.chunks_exact(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect();
            run.frames.insert((s.name.to_string(), f), Picture::from_gl_rows(s.width, s.height, &rgba));
            assert!(run.times.contains_key(&(s.name.to_string(), f)), "{label}: no time for {} frame {f}", s.name);
        }
    }
    run
}

fn scene(name: &str) -> &'static Scene {
    SCENES.iter().find(|s| s.name == name).expect("scene")
}

/// Renders `name` on Mesa and glemu and compares every frame.
fn check_scene(name: &str) {
    let s = scene(name);
    let py = venv_python();
    let mesa = render(&py, Lib::Llvmpipe, &[s], FRAMES, &format!("{name}-llvmpipe"));
    let ours = render(&py, Lib::Glemu, &[s], FRAMES, &format!("{name}-glemu"));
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

/// Times every scene's frames on glemu and on llvmpipe, one process per side and round,
/// alternating glemu, llvmpipe, glemu, llvmpipe (GLEMU_MUJOCO_ROUNDS, default 2) so load on
/// the machine falls on both alike; frame 0 is left out (llvmpipe compiles its shaders then).
/// Prints each scene's median frame time and the ratio glemu / llvmpipe; the glemu library is
/// this test's profile (debug under plain `cargo test`; `--release` for figures that mean
/// something). Asserts only that every frame ran and was timed on the right renderer.
#[test]
fn mujoco_frame_times() {
    let rounds: usize = std::env::var("GLEMU_MUJOCO_ROUNDS").ok().and_then(|v| v.parse().ok()).unwrap_or(2);
    let frames = 3;
    let py = venv_python();
    let all: Vec<&Scene> = SCENES.iter().collect();
    let mut times: BTreeMap<(&str, &str), Vec<f64>> = BTreeMap::new();
    for _ in 0..rounds {
        for lib in [Lib::Glemu, Lib::Llvmpipe] {
            let run = render(&py, lib, &all, frames, &format!("times-{}", lib.name()));
            for s in &all {
                for f in 1..frames {
                    times.entry((s.name, lib.name())).or_default().push(run.times[&(s.name.to_string(), f)]);
                }
            }
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    println!("| scene | size | glemu ms | llvmpipe ms | glemu / llvmpipe |\n|---|---|---|---|---|");
    let (mut sum_g, mut sum_m) = (0.0, 0.0);
    for s in &all {
        let g = median(times.get_mut(&(s.name, "glemu")).unwrap());
        let m = median(times.get_mut(&(s.name, "llvmpipe")).unwrap());
        assert!(g > 0.0 && m > 0.0, "{}: frame times {g} {m}", s.name);
        sum_g += g;
        sum_m += m;
        println!("| {} | {}×{} | {:.2} | {:.2} | {:.2} |", s.name, s.width, s.height, 1e3 * g, 1e3 * m, g / m);
    }
    println!("| all | | {:.2} | {:.2} | {:.2} |", 1e3 * sum_g, 1e3 * sum_m, sum_g / sum_m);
}
