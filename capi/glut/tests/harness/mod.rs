//! Building and running the GLUT C programs of examples/glut/ over glemu and over Mesa, shared by
//! tests/programs.rs and tests/effects.rs. Each names its own folder under target/
//! (`OUT_SUBDIR`: glut-programs/, glut-effects/) so the two test binaries can run at once:
//! - `glemu-lib/`: libglut.so.3 (and libglut.so) → our libglut; libOSMesa.so.8, libOSMesa.so,
//!   libGL.so.1, libGL.so and libOpenGL.so.0 → glemu's libOSMesa.so. Programs link here.
//! - `mesa-lib/`: libglut.so.3 → our libglut; libGL.so.1 and libOpenGL.so.0 → Mesa's
//!   libOSMesa.so.8 (it exports every gl* function; Debian's libGLU needs libOpenGL.so.0).
//!
//! Each run is a child with only LD_LIBRARY_PATH set to one folder (GALLIUM_DRIVER=llvmpipe
//! for Mesa); every program prints `renderer: <GL_RENDERER>` on stderr, which must name glemu
//! or llvmpipe — that is how a run proves which GL it got.

#![allow(dead_code)]

use glemu_rig::compare::{compare, write_side_by_side, Diff};
use glemu_rig::impls::{self, MESA_OSMESA};
use glemu_rig::picture::Picture;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// The project's goal (see tests/programs.rs for the reasons of ±2 and 0.1 %).
pub const GOAL_WITHIN2_PCT: f64 = 99.9;
pub const GOAL_MEAN_ABS: f64 = 0.25;
/// A llvmpipe picture differing from its background in fewer pixels drew (nearly) nothing
/// (1 %: the trail's first frame shows only a small ball and cube).
pub const MIN_COVERED: f64 = 0.01;
pub const CFLAGS: [&str; 5] = ["-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror"];
const RUN_TIMEOUT: Duration = Duration::from_secs(120);

pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repo root")
}

pub fn exe() -> PathBuf {
    std::env::current_exe().expect("current_exe")
}

/// target/<OUT_SUBDIR>/: each test file that includes this module names its own folder.
pub fn out_dir() -> PathBuf {
    impls::target_dir(&exe()).join(super::OUT_SUBDIR)
}

pub fn must<T>(r: Result<T, String>) -> T {
    r.unwrap_or_else(|e| panic!("{e}"))
}

pub fn cc() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".to_string())
}

/// Newest non-symlink `libglut.so` in `target/<profile>/` or its deps/.
fn find_libglut(profile: &Path) -> Result<PathBuf, String> {
    impls::find_newest_lib(profile, "libglut")
        .ok_or_else(|| format!("libglut.so not found in {} (cargo build -p glemu-glut)", profile.display()))
}

fn link_all(dir: &Path, target: &Path, names: &[&str]) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for name in names {
        let link = dir.join(name);
        if std::fs::read_link(&link).is_ok_and(|t| t == target) {
            continue;
        }
        let tmp = dir.join(format!(".{name}.{}", std::process::id()));
        let _ = std::fs::remove_file(&tmp);
        std::os::unix::fs::symlink(target, &tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, &link).map_err(|e| format!("{}: {e}", link.display()))?;
    }
    Ok(())
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lib {
    Glemu,
    Llvmpipe,
}

impl Lib {
    pub fn name(self) -> &'static str {
        match self {
            Lib::Glemu => "glemu",
            Lib::Llvmpipe => "llvmpipe",
        }
    }
}

/// The two library folders, made once per test process.
pub fn lib_dir(lib: Lib) -> Result<PathBuf, String> {
    static DIRS: Mutex<Option<Result<(PathBuf, PathBuf), String>>> = Mutex::new(None);
    let mut g = DIRS.lock().unwrap_or_else(|e| e.into_inner());
    let dirs = g.get_or_insert_with(|| {
        let profile = impls::profile_dir(&exe());
        let glut = find_libglut(&profile)?
            .canonicalize()
            .map_err(|e| e.to_string())?;
        let osmesa = impls::find_glemu_so(&profile)?
            .canonicalize()
            .map_err(|e| e.to_string())?;
        let (glemu, mesa) = (out_dir().join("glemu-lib"), out_dir().join("mesa-lib"));
        // libglut.so.3.12: the soname of Debian 12's freeglut, which binaries built against
        // it record; the link lets them run unchanged on our libglut.
        link_all(&glemu, &glut, &["libglut.so.3", "libglut.so", "libglut.so.3.12"])?;
        link_all(
            &glemu,
            &osmesa,
            &[
                "libOSMesa.so.8",
                "libOSMesa.so",
                "libGL.so.1",
                "libGL.so",
                "libOpenGL.so.0",
            ],
        )?;
        link_all(&mesa, &glut, &["libglut.so.3", "libglut.so.3.12"])?;
        link_all(
            &mesa,
            Path::new(MESA_OSMESA),
            &["libGL.so.1", "libOpenGL.so.0"],
        )?;
        Ok((glemu, mesa))
    });
    let (glemu, mesa) = dirs.clone()?;
    Ok(match lib {
        Lib::Glemu => glemu,
        Lib::Llvmpipe => mesa,
    })
}

pub use impls::run_tool;

/// Compiles and links examples/glut/<prog>.c once per test process — strictly (C89,
/// -pedantic -Wall -Wextra -Werror) or, `plain`, with the user's command
/// `cc prog.c -I include -L<dir> -lglut -lGLU -lGL -lm` and no other flag but `-MD -MF`,
/// whose dependency list shows that our GL/glut.h and GL/gl.h were the headers read.
fn build(prog: &str, plain: bool) -> Result<PathBuf, String> {
    type Built = HashMap<(String, bool), Result<PathBuf, String>>;
    static BUILT: Mutex<Option<Built>> = Mutex::new(None);
    let mut g = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    let cache = g.get_or_insert_with(HashMap::new);
    if let Some(r) = cache.get(&(prog.to_string(), plain)) {
        return r.clone();
    }
    let r = (|| {
        let bin_dir = out_dir().join(if plain { "bin-plain" } else { "bin" });
        std::fs::create_dir_all(&bin_dir).map_err(|e| e.to_string())?;
        let bin = bin_dir.join(prog);
        let tmp = bin_dir.join(format!(".{prog}.{}", std::process::id()));
        let dep = bin_dir.join(format!("{prog}.d"));
        let src = repo_root().join("examples/glut").join(format!("{prog}.c"));
        let mut cmd = Command::new(cc());
        if !plain {
            cmd.args(CFLAGS);
        }
        cmd.arg(&src)
            .arg(format!("-I{}", repo_root().join("include").display()))
            .arg(format!("-L{}", lib_dir(Lib::Glemu)?.display()))
            .args(["-lglut", "-lGLU", "-lGL", "-lm", "-o"])
            .arg(&tmp)
            .args(["-MD", "-MF"])
            .arg(&dep);
        run_tool(&mut cmd, &format!("building {prog}.c"))?;
        let deps = std::fs::read_to_string(&dep).map_err(|e| e.to_string())?;
        for h in ["glut.h", "gl.h"] {
            let ours = repo_root().join("include/GL").join(h).display().to_string();
            if !deps.contains(&ours) || deps.contains(&format!("/usr/include/GL/{h}")) {
                return Err(format!(
                    "{prog}.c did not read {ours} alone; dependencies:\n{deps}"
                ));
            }
        }
        std::fs::rename(&tmp, &bin).map_err(|e| e.to_string())?;
        Ok(bin)
    })();
    cache.insert((prog.to_string(), plain), r.clone());
    r
}

pub fn plain_binary(prog: &str) -> Result<PathBuf, String> {
    build(prog, true)
}

/// The strictly built binary of examples/glut/<prog>.c.
pub fn binary(prog: &str) -> Result<PathBuf, String> {
    build(prog, false)
}

pub struct Run {
    pub stderr: String,
}

/// Runs the strictly built `prog args` on `lib` with the extra environment `env`.
pub fn run(prog: &str, args: &[&str], lib: Lib, env: &[(&str, String)]) -> Result<Run, String> {
    run_bin(&build(prog, false)?, prog, args, lib, env, None)
}

/// The same in the working directory `cwd` (where a program without GLEMU_GLUT_OUT writes).
pub fn run_in(
    prog: &str,
    args: &[&str],
    lib: Lib,
    env: &[(&str, String)],
    cwd: Option<&Path>,
) -> Result<Run, String> {
    run_bin(&build(prog, false)?, prog, args, lib, env, cwd)
}

/// The same with the plainly built binary.
pub fn run_plain(
    prog: &str,
    args: &[&str],
    lib: Lib,
    env: &[(&str, String)],
) -> Result<Run, String> {
    run_bin(&build(prog, true)?, prog, args, lib, env, None)
}

/// Runs `bin args` on `lib` with the extra environment `env`; checks exit status 0 and that
/// GL_RENDERER names the GL asked for.
pub fn run_bin(
    bin: &Path,
    prog: &str,
    args: &[&str],
    lib: Lib,
    env: &[(&str, String)],
    cwd: Option<&Path>,
) -> Result<Run, String> {
    let mut cmd = Command::new(bin);
    cmd.args(args);
    for k in [
        "LD_LIBRARY_PATH",
        "LD_PRELOAD",
        "GALLIUM_DRIVER",
        "GLEMU_ACCUM",
        "GLEMU_GLUT_FRAMES",
        "GLEMU_GLUT_OUT",
        "GLEMU_GLUT_KEYS",
        "GLEMU_GLUT_FRAME_MS",
        "AA_PASSES",
        "BLUR_PASSES",
        "DOF_PASSES",
        "SOFT_PASSES",
    ] {
        cmd.env_remove(k);
    }
    cmd.env("LD_LIBRARY_PATH", lib_dir(lib)?);
    if lib == Lib::Llvmpipe {
        cmd.env("GALLIUM_DRIVER", "llvmpipe");
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    if let Some(d) = cwd {
        cmd.current_dir(d);
    }
    cmd.stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let what = format!("{prog} {args:?} on {}", lib.name());
    let mut child = cmd.spawn().map_err(|e| format!("{what}: spawn: {e}"))?;
    let start = Instant::now();
    let status = loop {
        match child.try_wait().map_err(|e| e.to_string())? {
            Some(s) => break s,
            None if start.elapsed() > RUN_TIMEOUT => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(format!("{what}: timed out"));
            }
            None => std::thread::sleep(Duration::from_millis(5)),
        }
    };
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    if !status.success() {
        return Err(format!("{what}: exit {status}:\n{stderr}"));
    }
    let renderer = stderr
        .lines()
        .find_map(|l| l.strip_prefix("renderer: "))
        .ok_or_else(|| format!("{what}: no `renderer:` line:\n{stderr}"))?;
    let ok = match lib {
        Lib::Glemu => renderer.contains("glemu"),
        Lib::Llvmpipe => renderer.contains("llvmpipe") && !renderer.contains("glemu"),
    };
    if !ok {
        return Err(format!(
            "{what}: loaded the wrong GL: GL_RENDERER {renderer:?}"
        ));
    }
    Ok(Run { stderr })
}

pub fn picture_path(label: &str) -> PathBuf {
    out_dir().join("out").join(format!("{label}.png"))
}

/// Runs `prog args` on `lib` (one frame, extra environment `env`) and loads its picture,
/// `<label>-<lib>.png`.
pub fn render(
    prog: &str,
    args: &[&str],
    lib: Lib,
    env: &[(&str, &str)],
    label: &str,
) -> Result<(Picture, Run), String> {
    let path = picture_path(&format!("{label}-{}", lib.name()));
    let _ = std::fs::remove_file(&path);
    let mut e: Vec<(&str, String)> = env.iter().map(|(k, v)| (*k, v.to_string())).collect();
    e.push(("GLEMU_GLUT_OUT", path.display().to_string()));
    let r = run(prog, args, lib, &e)?;
    Ok((Picture::load_png(&path)?, r))
}

pub fn figures(d: &Diff) -> String {
    format!(
        "{:.3}% within ±2, mean {:.4}/255, max {}, {} pixels off by >8",
        d.within2_pct, d.mean_abs, d.max, d.over8
    )
}

/// Fraction of pixels that differ from the bottom-left pixel (the clear colour).
pub fn covered(p: &Picture) -> f64 {
    let bg = p.pixel(0, p.height - 1);
    let n = p.rgba.chunks_exact(4).filter(|px| *px != bg).count();
    n as f64 / (p.width as f64 * p.height as f64)
}

/// glemu's picture must meet the goal against llvmpipe's, which must show a drawn scene.
pub fn check_pair(label: &str, ours: &Picture, mesa: &Picture) -> Diff {
    check_pair_min(label, ours, mesa, MIN_COVERED)
}

/// [`check_pair`] with the least fraction `min` of pixels llvmpipe's picture must cover.
pub fn check_pair_min(label: &str, ours: &Picture, mesa: &Picture, min: f64) -> Diff {
    let c = covered(mesa);
    assert!(
        c > min,
        "{label}: llvmpipe picture covers only {:.1}% of pixels",
        100.0 * c
    );
    let d = compare(ours, mesa).unwrap_or_else(|e| panic!("{label}: {e}"));
    println!("{label}: glemu vs llvmpipe: {}", figures(&d));
    if d.within2_pct < GOAL_WITHIN2_PCT || d.mean_abs > GOAL_MEAN_ABS {
        let path = out_dir().join(format!("{label}-vs-llvmpipe.png"));
        write_side_by_side(ours, mesa, &path).expect("write difference picture");
        panic!(
            "{label} misses the goal (≥{GOAL_WITHIN2_PCT}% within ±2, mean ≤{GOAL_MEAN_ABS}/255): {}; see {}",
            figures(&d),
            path.display()
        );
    }
    d
}

/// Percentage of pixels that differ between two pictures of the same size.
pub fn changed_pct(a: &Picture, b: &Picture) -> f64 {
    let n = a.rgba.chunks_exact(4).zip(b.rgba.chunks_exact(4)).filter(|(p, q)| p != q).count();
    100.0 * n as f64 / (a.width as f64 * a.height as f64)
}

/// Distinct colours in a picture (a multi-pass average has many more than one pass).
pub fn colours(p: &Picture) -> usize {
    let mut v: Vec<&[u8]> = p.rgba.chunks_exact(4).collect();
    v.sort_unstable();
    v.dedup();
    v.len()
}

/// The example `prog` is written like the textbook programs (its source has every one of
/// `needles`) and builds unchanged with `cc prog.c -lglut -lGLU -lGL -lm`.
pub fn assert_classic_source(prog: &str, needles: &[&str]) {
    let src = std::fs::read_to_string(repo_root().join(format!("examples/glut/{prog}.c"))).unwrap();
    for needle in needles {
        assert!(src.contains(needle), "{prog}.c has no {needle:?}");
    }
    must(plain_binary(prog));
}
