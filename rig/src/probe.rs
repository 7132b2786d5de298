//! The C probe programs of rig/tests/c/: each prints what it finds, line by line, and a test
//! runs it on Mesa and on glemu and compares. This builds one (strict C89 against glemu's
//! headers, linked to `libOSMesa.so.8` by soname, so the library path picks the
//! implementation) and runs it on one side, checking that GL_RENDERER (its "renderer: "
//! line on stderr) names that side.

use crate::impls::{self, run_with_timeout};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// Compile `rig/tests/c/<name>.c` for the running test binary (its `target/<profile>/`);
/// returns the program.
pub fn build(name: &str) -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let lib = impls::glemu_lib_dir(&impls::profile_dir(&exe))?;
    let dir = impls::target_dir(&exe).join("probes");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let bin = dir.join(format!("{name}.{}", std::process::id()));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror"])
        .arg(format!("-I{}", root.join("../include").display()))
        .arg(root.join(format!("tests/c/{name}.c")))
        .arg(format!("-L{}", lib.display()))
        .args(["-l:libOSMesa.so.8", "-o"])
        .arg(&bin)
        .output()
        .map_err(|e| format!("cc: {e} (apt-get install build-essential)"))?;
    if !out.status.success() {
        return Err(format!("building {name}.c: {}", String::from_utf8_lossy(&out.stderr)));
    }
    Ok(bin)
}

/// Run probe `bin` (built by [`build`]) on Mesa's `driver` ("llvmpipe", "softpipe"; the
/// library path cleared) or, with None, on glemu; its stdout lines.
pub fn run(bin: &Path, driver: Option<&str>) -> Result<Vec<String>, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let mut cmd = Command::new(bin);
    for k in ["LD_LIBRARY_PATH", "LD_PRELOAD", "GALLIUM_DRIVER"] {
        cmd.env_remove(k);
    }
    match driver {
        Some(d) => cmd.env("GALLIUM_DRIVER", d),
        None => cmd.env("LD_LIBRARY_PATH", impls::glemu_lib_dir(&impls::profile_dir(&exe))?),
    };
    let o = run_with_timeout(cmd, Duration::from_secs(60))?;
    let stderr = String::from_utf8_lossy(&o.stderr);
    if !o.status.success() {
        return Err(format!("{}: {}\n{stderr}", bin.display(), o.status));
    }
    let renderer = stderr.lines().find_map(|l| l.strip_prefix("renderer: ")).unwrap_or("");
    let want = driver.unwrap_or("glemu");
    if !renderer.contains(want) || (driver.is_some() && renderer.contains("glemu")) {
        return Err(format!("{want} expected, GL_RENDERER is {renderer:?}"));
    }
    let out = String::from_utf8(o.stdout).map_err(|e| e.to_string())?;
    Ok(out.lines().map(str::to_string).collect())
}

/// [`run`]'s lines as "key: value" pairs, split at the first ':' (the value as printed).
pub fn run_keyed(bin: &Path, driver: Option<&str>) -> Result<std::collections::BTreeMap<String, String>, String> {
    run(bin, driver)?
        .iter()
        .map(|l| l.split_once(':').map(|(k, v)| (k.to_string(), v.to_string())).ok_or_else(|| format!("no ':' in {l:?}")))
        .collect()
}
