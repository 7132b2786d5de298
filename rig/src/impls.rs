//! The implementations under comparison and how a child `glemu-render` process is started for
//! each. They differ only by the libOSMesa the child loads:
//! - Mesa (llvmpipe, softpipe): Debian's libOSMesa.so.8 by absolute path, with LD_LIBRARY_PATH
//!   removed (cargo puts target/ on it, where our own libOSMesa.so lives) and GALLIUM_DRIVER set;
//!   LP_NUM_THREADS is inherited unless the caller sets it.
//! - glemu: the cdylib `libOSMesa.so` of package glemu-osmesa, found beside the render binary
//!   (`target/<profile>/` or `target/<profile>/deps/`), reached through `target/<profile>/glemu-lib/`
//!   whose libOSMesa.so.8, libOSMesa.so, libGL.so.1, libGL.so symlink to it; that folder is the
//!   child's whole LD_LIBRARY_PATH.

use crate::picture::Picture;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

pub const MESA_OSMESA: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Impl {
    Glemu,
    Llvmpipe,
    Softpipe,
}

impl Impl {
    pub const ALL: [Impl; 3] = [Impl::Glemu, Impl::Llvmpipe, Impl::Softpipe];

    pub fn name(self) -> &'static str {
        match self {
            Impl::Glemu => "glemu",
            Impl::Llvmpipe => "llvmpipe",
            Impl::Softpipe => "softpipe",
        }
    }

    pub fn parse(s: &str) -> Option<Impl> {
        Impl::ALL.into_iter().find(|i| i.name() == s)
    }

    /// What GL_RENDERER must contain for this implementation.
    pub fn renderer_tag(self) -> &'static str {
        self.name()
    }
}

/// Options of one render.
#[derive(Clone, Debug)]
pub struct RenderJob<'a> {
    pub scene: &'a str,
    pub width: u32,
    pub height: u32,
    pub out: PathBuf,
    /// `Some((frames, warmup))` asks for per-frame timings.
    pub frames: Option<(usize, usize)>,
    pub accum_bits: u32,
    /// LP_NUM_THREADS for llvmpipe; `None` inherits the caller's.
    pub lp_threads: Option<u32>,
    pub timeout: Duration,
    /// Extra environment variables for the child (e.g. GLEMU_ACCUM=mesa).
    pub env: Vec<(String, String)>,
}

impl<'a> RenderJob<'a> {
    pub fn new(scene: &'a str, width: u32, height: u32, out: PathBuf) -> Self {
        RenderJob {
            scene,
            width,
            height,
            out,
            frames: None,
            accum_bits: 0,
            lp_threads: None,
            timeout: Duration::from_secs(180),
            env: Vec::new(),
        }
    }
}

#[derive(Clone, Debug)]
pub struct Rendered {
    pub renderer: String,
    /// GL_VERSION (empty if the child did not print it).
    pub version: String,
    pub picture: Picture,
    pub frames_ms: Vec<f64>,
    /// The child's `glGetError after scene …` line, if the scene left a GL error.
    pub gl_error: Option<String>,
}

/// `target/<profile>/` for a binary living in it (or in its deps/).
pub fn profile_dir(bin: &Path) -> PathBuf {
    let dir = bin.parent().unwrap_or(Path::new(".")).to_path_buf();
    if dir.file_name().is_some_and(|n| n == "deps") {
        dir.parent().unwrap_or(&dir).to_path_buf()
    } else {
        dir
    }
}

/// The cargo target directory (parent of the profile dir).
pub fn target_dir(bin: &Path) -> PathBuf {
    let p = profile_dir(bin);
    p.parent().unwrap_or(&p).to_path_buf()
}

/// Newest non-symlink `<stem>.so` (or cargo's hashed `<stem>-*.so`) in `target/<profile>/`
/// or its deps/; `None` when there is none.
pub fn find_newest_lib(profile: &Path, stem: &str) -> Option<PathBuf> {
    let mut best: Option<(std::time::SystemTime, PathBuf)> = None;
    for dir in [profile.to_path_buf(), profile.join("deps")] {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            let is_lib = name == format!("{stem}.so") || (name.starts_with(&format!("{stem}-")) && name.ends_with(".so"));
            if !is_lib || e.path().is_symlink() {
                continue;
            }
            let t = e.metadata().and_then(|m| m.modified()).unwrap_or(std::time::UNIX_EPOCH);
            if best.as_ref().is_none_or(|(bt, _)| t > *bt) {
                best = Some((t, e.path()));
            }
        }
    }
    best.map(|(_, p)| p)
}

/// Newest `libOSMesa.so` in `target/<profile>/` or its deps/.
pub fn find_glemu_so(profile: &Path) -> Result<PathBuf, String> {
    find_newest_lib(profile, "libOSMesa").ok_or_else(|| {
        format!(
            "glemu's libOSMesa.so not found in {} or its deps/ (build it: cargo build -p glemu-osmesa, same profile)",
            profile.display()
        )
    })
}

/// Run a build or helper command; its output in the error when it fails.
pub fn run_tool(cmd: &mut std::process::Command, what: &str) -> Result<(), String> {
    let out = cmd.output().map_err(|e| format!("{what}: cannot run {cmd:?}: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{what} failed ({}):\n{cmd:?}\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(())
}

/// Makes `target/<profile>/glemu-lib/` with the four symlinks to glemu's library; returns it.
pub fn glemu_lib_dir(profile: &Path) -> Result<PathBuf, String> {
    static LOCK: Mutex<()> = Mutex::new(());
    let _guard = LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let so = find_glemu_so(profile)?;
    let so = so
        .canonicalize()
        .map_err(|e| format!("{}: {e}", so.display()))?;
    let dir = profile.join("glemu-lib");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for name in ["libOSMesa.so.8", "libOSMesa.so", "libGL.so.1", "libGL.so"] {
        let link = dir.join(name);
        if std::fs::read_link(&link).is_ok_and(|t| t == so) {
            continue;
        }
        // Atomic replace: another process may be starting a child through this folder.
        let tmp = dir.join(format!(".{name}.{}", std::process::id()));
        let _ = std::fs::remove_file(&tmp);
        std::os::unix::fs::symlink(&so, &tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, &link).map_err(|e| format!("{}: {e}", link.display()))?;
    }
    Ok(dir)
}

/// The child command for `imp`, without scene arguments.
pub fn command(imp: Impl, render_bin: &Path, lp_threads: Option<u32>) -> Result<Command, String> {
    let mut cmd = Command::new(render_bin);
    cmd.env_remove("LD_LIBRARY_PATH")
        .env_remove("GALLIUM_DRIVER")
        .env_remove("LD_PRELOAD");
    match imp {
        Impl::Glemu => {
            let dir = glemu_lib_dir(&profile_dir(render_bin))?;
            cmd.env("LD_LIBRARY_PATH", &dir)
                .arg("--lib")
                .arg(dir.join("libOSMesa.so.8"));
        }
        Impl::Llvmpipe | Impl::Softpipe => {
            cmd.env("GALLIUM_DRIVER", imp.name())
                .arg("--lib")
                .arg(MESA_OSMESA);
        }
    }
    if let Some(n) = lp_threads {
        cmd.env("LP_NUM_THREADS", n.to_string());
    }
    Ok(cmd)
}

/// Runs one render in a child process and reads back its picture and report.
pub fn render(imp: Impl, render_bin: &Path, job: &RenderJob) -> Result<Rendered, String> {
    let mut cmd = command(imp, render_bin, job.lp_threads)?;
    cmd.arg("--scene").arg(job.scene);
    cmd.arg("--size")
        .arg(job.width.to_string())
        .arg(job.height.to_string());
    cmd.arg("--out").arg(&job.out);
    cmd.arg("--accum-bits").arg(job.accum_bits.to_string());
    for (k, v) in &job.env {
        cmd.env(k, v);
    }
    if let Some((frames, warmup)) = job.frames {
        cmd.arg("--frames")
            .arg(frames.to_string())
            .arg("--warmup")
            .arg(warmup.to_string());
    }
    let _ = std::fs::remove_file(&job.out);
    let what = format!("{} {} {}x{}", imp.name(), job.scene, job.width, job.height);
    let out = run_with_timeout(cmd, job.timeout).map_err(|e| format!("{what}: {e}"))?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        return Err(format!(
            "{what}: render failed ({}):\n{stdout}{stderr}",
            out.status
        ));
    }
    let renderer = stdout
        .lines()
        .chain(stderr.lines())
        .find_map(|l| l.strip_prefix("renderer: "))
        .ok_or_else(|| format!("{what}: no `renderer:` line in output:\n{stdout}{stderr}"))?
        .to_string();
    let version = stdout
        .lines()
        .chain(stderr.lines())
        .find_map(|l| l.strip_prefix("version: "))
        .unwrap_or_default()
        .to_string();
    let frames_ms = stdout.lines().find_map(parse_frames_ms).unwrap_or_default();
    let gl_error = stderr
        .lines()
        .find(|l| l.contains("glGetError after scene"))
        .map(str::to_string);
    let picture = if job.out.extension().is_some_and(|e| e == "png") {
        Picture::load_png(&job.out)?
    } else {
        Picture::load_raw(&job.out, job.width, job.height)?
    };
    Ok(Rendered {
        renderer,
        version,
        picture,
        frames_ms,
        gl_error,
    })
}

/// Run `cmd` with its output captured, killing it after `timeout`.
pub fn run_with_timeout(
    mut cmd: Command,
    timeout: Duration,
) -> Result<std::process::Output, String> {
    cmd.stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let mut child = cmd.spawn().map_err(|e| format!("spawn: {e}"))?;
    // Read pipes on threads so a chatty child cannot block on a full pipe.
    let mut so = child.stdout.take().expect("piped");
    let mut se = child.stderr.take().expect("piped");
    let t_out = std::thread::spawn(move || {
        let mut v = Vec::new();
        std::io::Read::read_to_end(&mut so, &mut v).ok();
        v
    });
    let t_err = std::thread::spawn(move || {
        let mut v = Vec::new();
        std::io::Read::read_to_end(&mut se, &mut v).ok();
        v
    });
    let start = Instant::now();
    let status = loop {
        match child.try_wait().map_err(|e| format!("wait: {e}"))? {
            Some(s) => break s,
            None if start.elapsed() > timeout => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(format!("timed out after {timeout:?}"));
            }
            None => std::thread::sleep(Duration::from_millis(5)),
        }
    };
    let stdout = t_out.join().unwrap_or_default();
    let stderr = t_err.join().unwrap_or_default();
    Ok(std::process::Output {
        status,
        stdout,
        stderr,
    })
}

/// Extracts the `"frames_ms":[...]` array from the render binary's JSON line.
pub fn parse_frames_ms(line: &str) -> Option<Vec<f64>> {
    let rest = &line[line.find("\"frames_ms\":[")? + "\"frames_ms\":[".len()..];
    let body = &rest[..rest.find(']')?];
    body.split(',')
        .filter(|s| !s.trim().is_empty())
        .map(|s| s.trim().parse().ok())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_line_parses() {
        let l = r#"{"scene":"x","frames_ms":[1.5, 2,3.25]}"#;
        assert_eq!(parse_frames_ms(l), Some(vec![1.5, 2.0, 3.25]));
        assert_eq!(parse_frames_ms("renderer: llvmpipe"), None);
    }

    #[test]
    fn profile_dir_strips_deps() {
        assert_eq!(
            profile_dir(Path::new("/t/debug/deps/x")),
            PathBuf::from("/t/debug")
        );
        assert_eq!(
            profile_dir(Path::new("/t/release/glemu-render")),
            PathBuf::from("/t/release")
        );
        assert_eq!(
            target_dir(Path::new("/t/release/glemu-render")),
            PathBuf::from("/t")
        );
    }
}
