//! MuJoCo as a client of any libOSMesa: the pinned PyPI packages in a virtual environment, the
//! scenes of `capi/glut/tests/py/mujoco/` and one run of `capi/glut/tests/py/mujoco_render.py`
//! (its note says what a run does). Used by the MuJoCo tests (capi/glut/tests/mujoco.rs, the
//! pictures) and by `glemu-bench --scenes mujoco:NAME,…` (the frame times).
//!
//! How a side is chosen: MuJoCo's OSMesa GLContext is PyOpenGL's osmesa platform, which loads
//! `libOSMesa.so` from the library path, and libmujoco's glad takes every GL function from it
//! through `OSMesaGetProcAddress`. So LD_LIBRARY_PATH = a folder holding glemu's libOSMesa.so
//! gives glemu, and LD_LIBRARY_PATH removed gives Debian's libOSMesa (Mesa's llvmpipe or
//! softpipe by GALLIUM_DRIVER).
//!
//! Mesa runs with `MESA_EXTENSION_OVERRIDE=-GL_ARB_clip_control`: MuJoCo draws differently when
//! GL_EXTENSIONS names ARB_clip_control (a GL 4.5 feature llvmpipe has and glemu, a GL 2.1
//! implementation, does not): it calls glClipControl(LOWER_LEFT, ZERO_TO_ONE), maps depth to
//! [1, 0] and offsets its shadow pass by glPolygonOffset(−1.5, −4) instead of (−16, −512), so
//! the two would be two different programs. Every run checks that neither side reports it.

use crate::picture::Picture;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

/// What is installed, pinned so a run means the same thing each time: MuJoCo 4.2.0 (its
/// wheel is libmujoco with glad, and the Python bindings with the osmesa GLContext), the
/// PyOpenGL release the pyopengl test uses, and the numpy MuJoCo was checked with.
pub const PACKAGES: [&str; 3] = ["mujoco==4.2.0", "PyOpenGL==4.0.0", "numpy==2.4.6"];

/// A scene of `capi/glut/tests/py/mujoco/` and the size it is rendered at.
#[derive(Clone, Copy, Debug)]
pub struct Scene {
    pub name: &'static str,
    pub width: u32,
    pub height: u32,
}

/// Every scene: a textured ground, a gradient skybox, shadows from two lights, a reflective
/// floor, fog, a text overlay, a few hundred bodies.
pub const SCENES: [Scene; 7] = [
    Scene { name: "ground", width: 320, height: 240 },
    Scene { name: "skybox", width: 320, height: 240 },
    Scene { name: "shadows", width: 400, height: 300 },
    Scene { name: "reflection", width: 320, height: 240 },
    Scene { name: "fog", width: 320, height: 240 },
    Scene { name: "text", width: 320, height: 240 },
    Scene { name: "bodies", width: 480, height: 360 },
];

/// The scene called `name`.
pub fn scene(name: &str) -> Option<&'static Scene> {
    SCENES.iter().find(|s| s.name == name)
}

/// The repository's root (this crate is `rig/` in it).
fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The virtual environment of a target folder (`target/`): the tests and the bench share it.
pub fn venv_of(target: &Path) -> PathBuf {
    target.join("mujoco-venv")
}

/// The python of the virtual environment `venv` with [`PACKAGES`] installed (made on first
/// use; needs python3-venv and PyPI).
pub fn venv_python(venv: &Path) -> Result<PathBuf, String> {
    static INSTALL: Mutex<()> = Mutex::new(());
    let _g = INSTALL.lock().unwrap_or_else(|e| e.into_inner());
    let py = venv.join("bin/python");
    let stamp = venv.join(".mujoco-installed");
    let want = PACKAGES.join(" ");
    if std::fs::read_to_string(&stamp).is_ok_and(|s| s == want) {
        return Ok(py);
    }
    let ok = Command::new("python3").args(["-m", "venv"]).arg(venv).status().map_err(|e| format!("python3: {e}"))?;
    if !ok.success() {
        return Err("python3 -m venv failed (apt-get install python3-venv)".into());
    }
    let out = Command::new(venv.join("bin/pip"))
        .args(["install", "--quiet", "--disable-pip-version-check"])
        .args(PACKAGES)
        .output()
        .map_err(|e| format!("pip: {e}"))?;
    if !out.status.success() {
        return Err(format!("pip install {want}: {}", String::from_utf8_lossy(&out.stderr)));
    }
    std::fs::write(&stamp, &want).map_err(|e| format!("{}: {e}", stamp.display()))?;
    Ok(py)
}

/// Which libOSMesa a run loads.
#[derive(Clone, Debug)]
pub enum Side {
    /// glemu: the folder holding its `libOSMesa.so`, the run's whole LD_LIBRARY_PATH.
    Glemu(PathBuf),
    /// Debian's Mesa with GALLIUM_DRIVER = `driver` ("llvmpipe" or "softpipe") and, when
    /// given, LP_NUM_THREADS.
    Mesa { driver: &'static str, lp_threads: Option<u32> },
}

impl Side {
    /// What GL_RENDERER must begin with.
    pub fn renderer_tag(&self) -> &'static str {
        match self {
            Side::Glemu(_) => "glemu",
            Side::Mesa { driver, .. } => driver,
        }
    }
}

/// What one run gave: frames by (scene, frame), seconds per frame, the renderers, stderr.
#[derive(Debug)]
pub struct Run {
    pub frames: BTreeMap<(String, usize), Picture>,
    pub times: BTreeMap<(String, usize), f64>,
    pub renderers: Vec<String>,
    pub stderr: String,
}

/// Renders `scenes` on `side` with `frames` frames each (60 physics steps between frames),
/// the frames written under `dir`; `basic` sets every model's shadowsize and offsamples to 0.
/// An error unless the run succeeded, each scene had its GL context on the right renderer,
/// no GL error was left, ARB_clip_control was not reported, and every frame was written and
/// timed.
pub fn render(py: &Path, side: &Side, scenes: &[&Scene], frames: usize, dir: &Path, basic: bool) -> Result<Run, String> {
    let label = dir.display();
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).map_err(|e| format!("{label}: {e}"))?;
    let mut cmd = Command::new(py);
    cmd.arg(repo_root().join("capi/glut/tests/py/mujoco_render.py")).arg(dir);
    for s in scenes {
        cmd.arg(format!("{}:{}x{}", s.name, s.width, s.height));
    }
    for k in ["LD_LIBRARY_PATH", "LD_PRELOAD", "GALLIUM_DRIVER", "PYOPENGL_PLATFORM", "MUJOCO_GL", "GLEMU_MUJOCO_BASIC", "LP_NUM_THREADS"] {
        cmd.env_remove(k);
    }
    cmd.env("FRAMES", frames.to_string()).env("STEPS", "60");
    if basic {
        cmd.env("GLEMU_MUJOCO_BASIC", "1");
    }
    match side {
        Side::Glemu(lib) => cmd.env("LD_LIBRARY_PATH", lib),
        Side::Mesa { driver, lp_threads } => {
            if let Some(n) = lp_threads {
                cmd.env("LP_NUM_THREADS", n.to_string());
            }
            cmd.env("GALLIUM_DRIVER", driver).env("MESA_EXTENSION_OVERRIDE", "-GL_ARB_clip_control")
        }
    };
    let o = cmd.output().map_err(|e| format!("{}: {e}", py.display()))?;
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    if !o.status.success() {
        return Err(format!("{label}: {stderr}"));
    }
    let mut run = Run { frames: BTreeMap::new(), times: BTreeMap::new(), renderers: Vec::new(), stderr };
    for line in run.stderr.lines() {
        if let Some(r) = line.strip_prefix("renderer: ") {
            run.renderers.push(r.to_string());
        } else if let Some(t) = line.strip_prefix("time ") {
            let f: Vec<&str> = t.split(' ').collect();
            let parsed = match f[..] {
                [s, n, secs] => n.parse().ok().zip(secs.parse().ok()).map(|(n, secs)| (s.to_string(), n, secs)),
                _ => None,
            };
            let (s, n, secs) = parsed.ok_or_else(|| format!("{label}: bad line {line:?}"))?;
            run.times.insert((s, n), secs);
        } else if let Some(c) = line.strip_prefix("clip_control: ") {
            if c != "False" {
                return Err(format!("{label}: GL_ARB_clip_control reported (module note)"));
            }
        } else if let Some(e) = line.strip_prefix("error ") {
            if !e.ends_with(" 0x0") {
                return Err(format!("{label}: GL error after the frames: {line}"));
            }
        }
    }
    if run.renderers.len() != scenes.len() {
        return Err(format!("{label}: one GL context per scene: {}", run.stderr));
    }
    let want = side.renderer_tag();
    if let Some(r) = run.renderers.iter().find(|r| !r.starts_with(want)) {
        return Err(format!("{label}: GL_RENDERER {r:?} should name {want}"));
    }
    for s in scenes {
        for f in 0..frames {
            let path = dir.join(format!("{}-{f}.rgb", s.name));
            let rgb = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            let n = (s.width * s.height) as usize;
            if rgb.len() != n * 3 {
                return Err(format!("{}: {} bytes, not {}", path.display(), rgb.len(), n * 3));
            }
            let rgba: Vec<u8> = rgb.chunks_exact(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect();
            run.frames.insert((s.name.to_string(), f), Picture::from_gl_rows(s.width, s.height, &rgba));
            if !run.times.contains_key(&(s.name.to_string(), f)) {
                return Err(format!("{label}: no time for {} frame {f}", s.name));
            }
        }
    }
    Ok(run)
}
