//! PyOpenGL's osmesa platform on glemu (issue: real clients). PyOpenGL (from PyPI, installed
//! into a virtual environment under target/) loads `libOSMesa.so` and takes every gl* function
//! from it, and GLUT's font handles as data symbols of `libglut.so`. `tests/py/pyopengl_osmesa.py`
//! renders a lit, textured and blended frame; with LD_LIBRARY_PATH = glemu-lib it must run on
//! glemu (GL_RENDERER), find the 9×15 font (width 9), leave no GL error, and give the
//! picture Mesa's libOSMesa gives the same script (LD_LIBRARY_PATH removed: the loader finds
//! Debian's libOSMesa.so; GL_RENDERER names llvmpipe) within the project's goal.
//! Needs python3-venv and PyPI (tools/deps installs the first).

mod harness;
use glemu_rig::compare::compare;
use glemu_rig::picture::Picture;
use harness::*;
use std::path::{Path, PathBuf};
use std::process::Command;

const OUT_SUBDIR: &str = "glut-pyopengl";
/// The PyOpenGL release the test installs (pinned so the test means the same thing each run).
const PYOPENGL: &str = "PyOpenGL==4.0.0";

fn venv_python() -> PathBuf {
    let venv = out_dir().join("venv");
    let py = venv.join("bin/python");
    let stamp = venv.join(".pyopengl-installed");
    if std::fs::read_to_string(&stamp).is_ok_and(|s| s == PYOPENGL) {
        return py;
    }
    let ok = Command::new("python3").args(["-m", "venv"]).arg(&venv).status().expect("python3 runs");
    assert!(ok.success(), "python3 -m venv failed (apt-get install python3-venv)");
    let out = Command::new(venv.join("bin/pip")).args(["install", "--quiet", "--disable-pip-version-check", PYOPENGL]).output().expect("pip runs");
    assert!(out.status.success(), "pip install {PYOPENGL}: {}", String::from_utf8_lossy(&out.stderr));
    std::fs::write(&stamp, PYOPENGL).unwrap();
    py
}

fn render(py: &Path, lib: Option<&Path>, label: &str) -> (Picture, String) {
    let out = out_dir().join(format!("{label}.rgba"));
    let mut cmd = Command::new(py);
    cmd.arg(repo_root().join("capi/glut/tests/py/pyopengl_osmesa.py")).arg(&out);
    for k in ["LD_LIBRARY_PATH", "LD_PRELOAD", "GALLIUM_DRIVER", "PYOPENGL_PLATFORM"] {
        cmd.env_remove(k);
    }
    match lib {
        Some(dir) => cmd.arg("fonts").env("LD_LIBRARY_PATH", dir),
        None => cmd.env("GALLIUM_DRIVER", "llvmpipe"),
    };
    let o = cmd.output().expect("python runs");
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{label}: {stderr}");
    let rgba = std::fs::read(&out).unwrap();
    assert_eq!(rgba.len(), 64 * 64 * 4, "{label}");
    (Picture { width: 64, height: 64, rgba }, stderr)
}

#[test]
fn pyopengl_osmesa_platform_renders_on_glemu() {
    let py = venv_python();
    let (mesa, mesa_err) = render(&py, None, "mesa");
    assert!(mesa_err.contains("renderer: llvmpipe"), "{mesa_err}");
    let glemu_lib = must(lib_dir(Lib::Glemu));
    let (ours, ours_err) = render(&py, Some(&glemu_lib), "glemu");
    assert!(ours_err.lines().any(|l| l.starts_with("renderer: glemu")), "{ours_err}");
    assert!(ours_err.contains("font 9x15 width of A: 9"), "GLUT fonts as data symbols of our libglut: {ours_err}");
    assert!(ours_err.contains("error: 0x0"), "{ours_err}");
    let d = compare(&ours, &mesa).unwrap();
    println!("PyOpenGL frame vs llvmpipe: {}", figures(&d));
    check_pair("pyopengl", &ours, &mesa);
}
