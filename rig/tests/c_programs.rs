//! The C programs of examples/c/ (classic OSMesa style: a malloc'ed client buffer, glFinish, the
//! buffer written as PPM/PAM) built with `cc` and run against Mesa and against glemu.
//!
//! Builds, under target/c-programs/ (obj/, bin/): every program is compiled twice with
//! `-std=c89 -pedantic -Wall -Wextra -Werror` — against our headers (include/) and against the
//! system's (Mesa's, /usr/include) — and linked three ways:
//! - `sys`: Mesa's headers, Mesa's libOSMesa (the program as its author would build it);
//! - `ours-mesa`: our headers, Mesa's libOSMesa;
//! - `ours-glemu`: our headers, glemu's libOSMesa (target/<profile>/glemu-lib).
//!
//! Runs (children get a clean LD_LIBRARY_PATH; each program prints GL_RENDERER on stderr, which
//! is how a run proves which library it got, without ldd):
//! - `<prog>::mesa` — `sys` and `ours-mesa` with LD_LIBRARY_PATH removed and
//!   GALLIUM_DRIVER=llvmpipe: the renderer must name llvmpipe and the version Mesa, and the two
//!   pictures must be bit-identical (our headers give Mesa the same calls as Mesa's headers).
//! - `<prog>::glemu` — `ours-glemu` with LD_LIBRARY_PATH=glemu-lib: renderer names glemu; the
//!   picture meets the accuracy goal against the llvmpipe picture.
//! - `<prog>::drop_in` — the `sys` binary (built against Mesa's headers and library) with only
//!   LD_LIBRARY_PATH changed to glemu-lib: renderer names glemu; same goal.
//!
//! Pictures: target/c-programs/out/<prog>-<run>.png; when a comparison fails also
//! target/c-programs/<prog>-<run>-vs-llvmpipe.png = "glemu | llvmpipe | difference ×16".
//! `cargo test -p glemu-rig --test c_programs -- --nocapture` prints the figures.
//! A missing `cc` fails every test with a message saying so.

use glemu_rig::compare::{compare, write_side_by_side, Diff};
use glemu_rig::impls::{self, run_with_timeout, MESA_OSMESA};
use glemu_rig::picture::Picture;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::time::Duration;

/// The core issue's accuracy goal, the same one the conformance scenes are held to: ≥ 99.9 % of
/// pixels within ±2/255 on every channel against llvmpipe, mean absolute difference ≤ 0.25/255.
/// ±2 LSB covers float-vs-float rounding of lighting, interpolation and blending between two
/// single-precision pipelines; 0.1 % of pixels may differ more (edge pixels whose coverage
/// flips on a rounding difference).
const GOAL_WITHIN2_PCT: f64 = 99.9;
const GOAL_MEAN_ABS: f64 = 0.25;

/// A program whose Mesa picture differs from its clear colour in fewer than 5 % of pixels drew
/// (nearly) nothing: the program or the rig is broken, and comparing against it proves nothing.
const MIN_COVERED: f64 = 0.05;

/// osm_formats draws five panels of this width side by side (see the program).
const FORMAT_PANEL_W: u32 = 120;
const FORMAT_PANELS: [&str; 5] = ["RGBA", "BGRA", "ARGB", "RGB", "BGR"];

const CFLAGS: [&str; 5] = ["-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror"];
const RUN_TIMEOUT: Duration = Duration::from_secs(120);

// ---------------------------------------------------------------------------------------------
// Paths

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("rig/ has a parent")
        .to_path_buf()
}

/// target/<profile>/ of this test binary (target/<profile>/deps/c_programs-…).
fn profile_dir() -> PathBuf {
    impls::profile_dir(&std::env::current_exe().expect("current_exe"))
}

fn out_dir() -> PathBuf {
    impls::target_dir(&std::env::current_exe().expect("current_exe")).join("c-programs")
}

fn source(prog: &str) -> PathBuf {
    repo_root().join("examples/c").join(format!("{prog}.c"))
}

/// The picture file a program writes: PAM for RGBA programs, PPM for osm_formats (RGB panels).
fn picture_ext(prog: &str) -> &'static str {
    if prog == "osm_formats" {
        "ppm"
    } else {
        "pam"
    }
}

// ---------------------------------------------------------------------------------------------
// Building

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Headers {
    Ours,
    System,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Build {
    Sys,
    OursMesa,
    OursGlemu,
}

impl Build {
    fn name(self) -> &'static str {
        match self {
            Build::Sys => "sys",
            Build::OursMesa => "ours-mesa",
            Build::OursGlemu => "ours-glemu",
        }
    }
    fn headers(self) -> Headers {
        match self {
            Build::Sys => Headers::System,
            Build::OursMesa | Build::OursGlemu => Headers::Ours,
        }
    }
}

fn cc() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".to_string())
}

/// Fails with a clear message when there is no C compiler.
fn require_cc() -> Result<(), String> {
    match Command::new(cc()).arg("--version").output() {
        Ok(o) if o.status.success() => Ok(()),
        Ok(o) => Err(format!(
            "`{} --version` failed ({}): the C-program tests need a working C compiler",
            cc(),
            o.status
        )),
        Err(e) => Err(format!(
            "C compiler `{}` not found ({e}): the C-program tests build examples/c/*.c with it; \
             install one (e.g. apt-get install gcc) or set CC",
            cc()
        )),
    }
}

use glemu_rig::impls::run_tool;

/// A folder holding only `libOSMesa.so` → Mesa's library, so `-lOSMesa` finds Mesa even where
/// the development symlink is not installed.
fn mesa_link_dir() -> Result<PathBuf, String> {
    let dir = out_dir().join("mesa-lib");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let link = dir.join("libOSMesa.so");
    if std::fs::read_link(&link).map_or(true, |t| t != Path::new(MESA_OSMESA)) {
        let tmp = dir.join(format!(".libOSMesa.so.{}", std::process::id()));
        let _ = std::fs::remove_file(&tmp);
        std::os::unix::fs::symlink(MESA_OSMESA, &tmp).map_err(|e| format!("{e}"))?;
        std::fs::rename(&tmp, &link).map_err(|e| format!("{e}"))?;
    }
    Ok(dir)
}

/// Compiles `prog` against one header set to obj/<prog>-<headers>.o and checks, from the
/// compiler's dependency list, that the intended GL/osmesa.h and GL/gl.h were the ones read.
fn compile(prog: &str, headers: Headers) -> Result<PathBuf, String> {
    let tag = match headers {
        Headers::Ours => "ours",
        Headers::System => "sys",
    };
    let obj_dir = out_dir().join("obj");
    std::fs::create_dir_all(&obj_dir).map_err(|e| format!("{}: {e}", obj_dir.display()))?;
    let obj = obj_dir.join(format!("{prog}-{tag}.o"));
    let dep = obj_dir.join(format!("{prog}-{tag}.d"));
    let tmp = obj_dir.join(format!(".{prog}-{tag}.{}.o", std::process::id()));
    let mut cmd = Command::new(cc());
    cmd.args(CFLAGS);
    if headers == Headers::Ours {
        cmd.arg(format!("-I{}", repo_root().join("include").display()));
    }
    cmd.arg("-MD").arg("-MF").arg(&dep);
    cmd.arg("-c").arg(source(prog)).arg("-o").arg(&tmp);
    run_tool(
        &mut cmd,
        &format!("compiling {prog}.c against {tag} headers"),
    )?;
    std::fs::rename(&tmp, &obj).map_err(|e| format!("{}: {e}", obj.display()))?;

    let deps = std::fs::read_to_string(&dep).map_err(|e| format!("{}: {e}", dep.display()))?;
    let ours = repo_root().join("include/GL");
    for h in ["osmesa.h", "gl.h"] {
        let our_h = ours.join(h).display().to_string();
        let sys_h = format!("/usr/include/GL/{h}");
        let (want, not) = match headers {
            Headers::Ours => (our_h, sys_h),
            Headers::System => (sys_h, our_h),
        };
        if !deps.contains(&want) || deps.contains(&not) {
            return Err(format!(
                "{prog}.c ({tag} headers) did not read {want} (or also read {not}); dependencies:\n{deps}"
            ));
        }
    }
    Ok(obj)
}

fn link(prog: &str, build: Build, obj: &Path) -> Result<PathBuf, String> {
    let lib_dir = match build {
        Build::Sys | Build::OursMesa => mesa_link_dir()?,
        Build::OursGlemu => impls::glemu_lib_dir(&profile_dir())?,
    };
    let bin_dir = out_dir().join("bin");
    std::fs::create_dir_all(&bin_dir).map_err(|e| format!("{}: {e}", bin_dir.display()))?;
    let bin = bin_dir.join(format!("{prog}-{}", build.name()));
    let tmp = bin_dir.join(format!(".{prog}-{}.{}", build.name(), std::process::id()));
    let mut cmd = Command::new(cc());
    cmd.arg(obj)
        .arg("-o")
        .arg(&tmp)
        .arg(format!("-L{}", lib_dir.display()))
        .arg("-lOSMesa")
        .arg("-lm");
    run_tool(
        &mut cmd,
        &format!(
            "linking {prog} ({}) with -L{}",
            build.name(),
            lib_dir.display()
        ),
    )?;
    // Atomic replace: a test in another process may be running the previous binary.
    std::fs::rename(&tmp, &bin).map_err(|e| format!("{}: {e}", bin.display()))?;
    Ok(bin)
}

/// Builds (once per test process) and returns the binary of `prog` for `build`.
fn binary(prog: &str, build: Build) -> Result<PathBuf, String> {
    type Cache = HashMap<String, Result<PathBuf, String>>;
    static BUILT: Mutex<Option<Cache>> = Mutex::new(None);
    let mut guard = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    let cache = guard.get_or_insert_with(HashMap::new);
    require_cc()?;
    let obj_key = format!("{prog}.o.{:?}", build.headers());
    if !cache.contains_key(&obj_key) {
        let r = compile(prog, build.headers());
        cache.insert(obj_key.clone(), r);
    }
    let obj = cache[&obj_key].clone()?;
    let key = format!("{prog}.{}", build.name());
    if !cache.contains_key(&key) {
        let r = link(prog, build, &obj);
        cache.insert(key.clone(), r);
    }
    cache[&key].clone()
}

// ---------------------------------------------------------------------------------------------
// Running

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Lib {
    Llvmpipe,
    Softpipe,
    Glemu,
}

impl Lib {
    fn name(self) -> &'static str {
        match self {
            Lib::Llvmpipe => "llvmpipe",
            Lib::Softpipe => "softpipe",
            Lib::Glemu => "glemu",
        }
    }
}

#[derive(Clone, Debug)]
struct Run {
    renderer: String,
    version: String,
    stderr: String,
    picture: Picture,
}

/// Runs `bin OUT` with the environment that selects `lib`, and reads the picture it wrote.
/// `label` names the output file (out/<prog>-<label>.<ext>, plus a .png copy to look at).
fn run(prog: &str, bin: &Path, lib: Lib, label: &str) -> Result<Run, String> {
    run_env(prog, bin, lib, label, &[])
}

/// [`run`] with extra environment variables (`GLEMU_THREADS`, …).
fn run_env(prog: &str, bin: &Path, lib: Lib, label: &str, env: &[(&str, &str)]) -> Result<Run, String> {
    let dir = out_dir().join("out");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let out = dir.join(format!("{prog}-{label}.{}", picture_ext(prog)));
    let _ = std::fs::remove_file(&out);
    let mut cmd = Command::new(bin);
    cmd.arg(&out)
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("LD_PRELOAD")
        .env_remove("GALLIUM_DRIVER");
    for (k, v) in env {
        cmd.env(k, v);
    }
    match lib {
        Lib::Llvmpipe | Lib::Softpipe => {
            cmd.env("GALLIUM_DRIVER", lib.name());
        }
        Lib::Glemu => {
            cmd.env("LD_LIBRARY_PATH", impls::glemu_lib_dir(&profile_dir())?);
        }
    }
    let what = format!("{} on {}", bin.display(), lib.name());
    let o = run_with_timeout(cmd, RUN_TIMEOUT).map_err(|e| format!("{what}: {e}"))?;
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    let stdout = String::from_utf8_lossy(&o.stdout);
    if !o.status.success() {
        return Err(format!("{what}: exit {}:\n{stdout}{stderr}", o.status));
    }
    let field = |key: &str| {
        stderr
            .lines()
            .find_map(|l| l.strip_prefix(key))
            .map(str::to_string)
    };
    let renderer =
        field("renderer: ").ok_or_else(|| format!("{what}: no `renderer:` line:\n{stderr}"))?;
    let version = field("version: ").unwrap_or_default();
    let lib_ok = match lib {
        Lib::Glemu => renderer.contains("glemu"),
        Lib::Llvmpipe | Lib::Softpipe => {
            renderer.contains(lib.name()) && version.contains("Mesa") && !renderer.contains("glemu")
        }
    };
    if !lib_ok {
        return Err(format!(
            "{what}: loaded the wrong library: GL_RENDERER {renderer:?}, GL_VERSION {version:?}"
        ));
    }
    let picture = load_pnm(&out)?;
    picture.save(&dir.join(format!("{prog}-{label}.png")))?;
    Ok(Run {
        renderer,
        version,
        stderr,
        picture,
    })
}


/// Reads the binary PPM (P6) or PAM (P7, RGB or RGB_ALPHA) the programs write, to RGBA8.
fn load_pnm(path: &Path) -> Result<Picture, String> {
    let data = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let bad = |why: &str| {
        format!(
            "{}: not a picture the programs write: {why}",
            path.display()
        )
    };
    let (width, height, channels, body) = if data.starts_with(b"P6") {
        // "P6" w h maxval, whitespace-separated, one whitespace byte before the pixels.
        let mut fields = Vec::new();
        let mut i = 2;
        while fields.len() < 3 {
            while i < data.len() && data[i].is_ascii_whitespace() {
                i += 1;
            }
            let start = i;
            while i < data.len() && data[i].is_ascii_digit() {
                i += 1;
            }
            if start == i {
                return Err(bad("P6 header"));
            }
            let text = std::str::from_utf8(&data[start..i]).map_err(|_| bad("P6 header"))?;
            fields.push(text.parse::<u32>().map_err(|_| bad("P6 header"))?);
        }
        if fields[2] != 255 {
            return Err(bad("maxval is not 255"));
        }
        (fields[0], fields[1], 3usize, &data[i + 1..])
    } else if data.starts_with(b"P7\n") {
        let end = data
            .windows(7)
            .position(|w| w == b"ENDHDR\n")
            .ok_or_else(|| bad("no ENDHDR"))?;
        let header = std::str::from_utf8(&data[3..end]).map_err(|_| bad("PAM header"))?;
        let mut kv = HashMap::new();
        for line in header.lines() {
            if let Some((k, v)) = line.split_once(' ') {
                kv.insert(k, v.trim());
            }
        }
        let num = |k: &str| -> Result<u32, String> {
            kv.get(k)
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| bad(&format!("no {k}")))
        };
        if num("MAXVAL")? != 255 {
            return Err(bad("MAXVAL is not 255"));
        }
        let depth = num("DEPTH")? as usize;
        if depth != 3 && depth != 4 {
            return Err(bad("DEPTH is not 3 or 4"));
        }
        (num("WIDTH")?, num("HEIGHT")?, depth, &data[end + 7..])
    } else {
        return Err(bad("neither P6 nor P7"));
    };
    let n = width as usize * height as usize;
    if body.len() != n * channels {
        return Err(bad(&format!(
            "{} pixel bytes for {width}x{height}x{channels}",
            body.len()
        )));
    }
    let rgba = if channels == 4 {
        body.to_vec()
    } else {
        body.chunks_exact(3)
            .flat_map(|p| [p[0], p[1], p[2], 255])
            .collect()
    };
    Ok(Picture {
        width,
        height,
        rgba,
    })
}

// ---------------------------------------------------------------------------------------------
// Checks

fn crop(p: &Picture, x0: u32, w: u32) -> Picture {
    let mut rgba = Vec::with_capacity((w * p.height * 4) as usize);
    for y in 0..p.height {
        let i = ((y * p.width + x0) * 4) as usize;
        rgba.extend_from_slice(&p.rgba[i..i + (w * 4) as usize]);
    }
    Picture {
        width: w,
        height: p.height,
        rgba,
    }
}

fn panel(p: &Picture, k: usize) -> Picture {
    crop(p, k as u32 * FORMAT_PANEL_W, FORMAT_PANEL_W)
}

/// `panel` repeated across the width of a five-panel osm_formats picture.
fn tile(panel: &Picture, times: u32) -> Picture {
    let mut rgba = Vec::with_capacity(panel.rgba.len() * times as usize);
    for row in panel.rgba.chunks_exact(panel.width as usize * 4) {
        for _ in 0..times {
            rgba.extend_from_slice(row);
        }
    }
    Picture {
        width: panel.width * times,
        height: panel.height,
        rgba,
    }
}

/// The llvmpipe picture of the `sys` build, run once per test process.
///
/// For osm_formats it is llvmpipe's RGBA panel repeated five times: Mesa 22.3's gallium OSMesa
/// has no BGR layout (OSMesaMakeCurrent refuses it) and llvmpipe renders OSMESA_RGB (a 3-byte
/// R8G8B8 render target) wrongly, so Mesa's own panels 4 and 5 are no reference. Panels 1–3
/// (RGBA, BGRA with Y_UP 0, ARGB with a row length) are checked equal in `check_mesa`.
fn mesa_reference(prog: &str) -> Result<Picture, String> {
    static REFS: Mutex<Option<HashMap<String, Result<Picture, String>>>> = Mutex::new(None);
    let mut guard = REFS.lock().unwrap_or_else(|e| e.into_inner());
    let cache = guard.get_or_insert_with(HashMap::new);
    if let Some(r) = cache.get(prog) {
        return r.clone();
    }
    let r = binary(prog, Build::Sys)
        .and_then(|bin| run(prog, &bin, Lib::Llvmpipe, "reference-llvmpipe"))
        .map(|r| {
            if prog == "osm_formats" {
                tile(&panel(&r.picture, 0), FORMAT_PANELS.len() as u32)
            } else {
                r.picture
            }
        });
    cache.insert(prog.to_string(), r.clone());
    r
}

fn must<T>(r: Result<T, String>) -> T {
    r.unwrap_or_else(|e| panic!("{e}"))
}

fn figures(d: &Diff) -> String {
    format!(
        "{:.3}% within ±2, mean {:.4}/255, max {}, {} pixels off by >8",
        d.within2_pct, d.mean_abs, d.max, d.over8
    )
}

/// Mesa half: both header sets give bit-identical llvmpipe pictures that show a drawn scene.
fn check_mesa(prog: &str) {
    let sys =
        must(binary(prog, Build::Sys).and_then(|b| run(prog, &b, Lib::Llvmpipe, "sys-llvmpipe")));
    let ours = must(
        binary(prog, Build::OursMesa)
            .and_then(|b| run(prog, &b, Lib::Llvmpipe, "ours-mesa-llvmpipe")),
    );
    println!(
        "{prog}: Mesa renderer {:?}, version {:?}",
        sys.renderer, sys.version
    );
    let covered = sys.picture.covered_fraction();
    assert!(
        covered > MIN_COVERED,
        "{prog}: llvmpipe picture covers only {:.1}% of pixels",
        100.0 * covered
    );
    // llvmpipe draws OSMESA_RGB striped, and not the same way from run to run (a Mesa 22.3
    // bug; the RGB panel and BGR, which Mesa refuses, follow RGBA/BGRA/ARGB): compare only the
    // layouts it renders.
    let (ours_p, sys_p) = if prog == "osm_formats" {
        (crop(&ours.picture, 0, 3 * FORMAT_PANEL_W), crop(&sys.picture, 0, 3 * FORMAT_PANEL_W))
    } else {
        (ours.picture.clone(), sys.picture.clone())
    };
    let d = compare(&ours_p, &sys_p).expect("same size");
    if !d.identical() {
        let path = out_dir().join(format!("{prog}-ours-headers-vs-mesa-headers.png"));
        write_side_by_side(&ours.picture, &sys.picture, &path).expect("write difference picture");
        panic!(
            "{prog}: built against our headers it renders differently on llvmpipe than built \
             against Mesa's ({}); see {}",
            figures(&d),
            path.display()
        );
    }
    if prog == "osm_formats" {
        check_mesa_formats(&sys);
    }
}

/// Panels 1..`count` of an osm_formats picture must equal its RGBA panel exactly: every layout
/// holds the same 8-bit colours, so any difference means a layout was stored or read wrongly.
/// On failure writes target/c-programs/osm_formats-<label>-<panel>-vs-RGBA.png.
fn assert_panels_match_rgba(p: &Picture, count: usize, label: &str) {
    let first = panel(p, 0);
    for (k, name) in FORMAT_PANELS.iter().enumerate().take(count).skip(1) {
        let other = panel(p, k);
        let d = compare(&other, &first).expect("same size");
        if !d.identical() {
            let path = out_dir().join(format!("osm_formats-{label}-{name}-vs-RGBA.png"));
            write_side_by_side(&other, &first, &path).expect("write difference picture");
            panic!(
                "osm_formats ({label}): panel {name} differs from RGBA ({}); see {}",
                figures(&d),
                path.display()
            );
        }
    }
}

fn unsupported_layouts(r: &Run) -> Vec<&str> {
    r.stderr
        .lines()
        .filter(|l| l.starts_with("unsupported: "))
        .collect()
}

/// osm_formats on Mesa: the layouts llvmpipe renders agree, which checks the program's reading of
/// BGRA with Y_UP 0 and ARGB with a row length; softpipe, which renders OSMESA_RGB correctly,
/// also checks its reading of RGB. (BGR cannot be checked on Mesa 22.3: it has no such layout.)
fn check_mesa_formats(llvm: &Run) {
    assert_panels_match_rgba(&llvm.picture, 3, "sys-llvmpipe");
    let soft = must(
        binary("osm_formats", Build::Sys)
            .and_then(|b| run("osm_formats", &b, Lib::Softpipe, "sys-softpipe")),
    );
    assert_panels_match_rgba(&soft.picture, 4, "sys-softpipe");
    println!(
        "osm_formats: llvmpipe {:?}, softpipe {:?}",
        unsupported_layouts(llvm),
        unsupported_layouts(&soft)
    );
}

/// glemu half: `build` run on glemu must meet the goal against the llvmpipe picture.
fn check_glemu(prog: &str, build: Build, label: &str) {
    let reference = must(mesa_reference(prog));
    let ours = must(binary(prog, build).and_then(|b| run(prog, &b, Lib::Glemu, label)));
    println!(
        "{prog} ({label}): renderer {:?}, version {:?}",
        ours.renderer, ours.version
    );
    if prog == "osm_formats" {
        let unsupported = unsupported_layouts(&ours);
        assert!(
            unsupported.is_empty(),
            "osm_formats on glemu ({label}): {unsupported:?}"
        );
        assert_panels_match_rgba(&ours.picture, FORMAT_PANELS.len(), label);
    }
    if prog == "osm_vbo" {
        // ARB_vertex_buffer_object: drawing from a mapped buffer is INVALID_OPERATION. Mesa's
        // llvmpipe draws (no error); glemu follows the spec (tests/README.md, divergences).
        assert!(
            ours.stderr.contains("drawing from a mapped buffer: error 0x0502"),
            "osm_vbo on glemu ({label}): {}",
            ours.stderr
        );
    }
    let d = match compare(&ours.picture, &reference) {
        Ok(d) => d,
        Err(e) => panic!("{prog} ({label}): picture size differs from llvmpipe's: {e}"),
    };
    println!("{prog} ({label}) vs llvmpipe: {}", figures(&d));
    if d.within2_pct < GOAL_WITHIN2_PCT || d.mean_abs > GOAL_MEAN_ABS {
        let path = out_dir().join(format!("{prog}-{label}-vs-llvmpipe.png"));
        write_side_by_side(&ours.picture, &reference, &path).expect("write difference picture");
        panic!(
            "{prog} ({label}) misses the goal (≥{GOAL_WITHIN2_PCT}% within ±2, mean ≤{GOAL_MEAN_ABS}/255): {}; see {}",
            figures(&d),
            path.display()
        );
    }
}

macro_rules! program_tests {
    ($($prog:ident),* $(,)?) => {
        const PROGRAMS: &[&str] = &[$(stringify!($prog)),*];
        $(
            mod $prog {
                /// Both header sets, Mesa's library, llvmpipe.
                #[test]
                fn mesa() {
                    super::check_mesa(stringify!($prog));
                }
                /// Our headers, linked against glemu's library.
                #[test]
                fn glemu() {
                    super::check_glemu(stringify!($prog), super::Build::OursGlemu, "ours-glemu");
                }
                /// Mesa's headers and library at link time; glemu by LD_LIBRARY_PATH only.
                #[test]
                fn drop_in() {
                    super::check_glemu(stringify!($prog), super::Build::Sys, "sys-on-glemu");
                }
            }
        )*
    };
}

program_tests!(osm_lit, osm_arrays, osm_blend, osm_formats, osm_vbo, osm_occlusion, osm_fbo, osm_fbo_targets, osm_shadow, osm_msaa, osm_srgb, osm_logicop, osm_stipple);

/// osm_logicop's 16-bit and float buffers (XOR with blending also enabled): the stored values
/// equal llvmpipe's — the operation on unorm16 values with llvmpipe's conversion of the
/// fragment colour, none on float (the plain colour, not blended).
#[test]
fn osm_logicop_wide_values_equal_mesa() {
    let prog = "osm_logicop";
    let lines = |r: &Run| -> Vec<String> { r.stderr.lines().filter(|l| l.starts_with("wide ")).map(str::to_string).collect() };
    let mesa = must(binary(prog, Build::OursMesa).and_then(|b| run(prog, &b, Lib::Llvmpipe, "wide-llvmpipe")));
    let ours = must(binary(prog, Build::OursGlemu).and_then(|b| run(prog, &b, Lib::Glemu, "wide-glemu")));
    let want = lines(&mesa);
    assert_eq!(want.len(), 2, "{want:?}");
    assert_eq!(lines(&ours), want);
}

/// The lines osm_occlusion prints about its queries (counts, availability, CURRENT_QUERY,
/// QUERY_COUNTER_BITS, glIsQuery), in order.
fn query_lines(r: &Run) -> Vec<String> {
    r.stderr
        .lines()
        .filter(|l| !l.starts_with("renderer: ") && !l.starts_with("version: "))
        .map(str::to_string)
        .collect()
}

/// Occlusion queries (GL 1.5 §4.1.7) count exactly what llvmpipe counts — overlapping
/// triangles with and without the depth test, a masked visibility test, a hidden box (0),
/// stencil, wide lines and points, a bitmap, display lists, a reused name — and the same at
/// every thread count: `GLEMU_THREADS` = 0 (immediate), 1 and 2 (deferred bands, helpers).
#[test]
fn osm_occlusion_counts_equal_mesa_at_every_thread_count() {
    let prog = "osm_occlusion";
    let mesa = must(binary(prog, Build::OursMesa).and_then(|b| run(prog, &b, Lib::Llvmpipe, "counts-llvmpipe")));
    let want = query_lines(&mesa);
    assert!(want.iter().filter(|l| l.starts_with("samples ")).count() == 11, "{want:?}");
    assert!(want.iter().any(|l| l.starts_with("samples layers: ") && !l.starts_with("samples layers: 0 ")));
    let bin = must(binary(prog, Build::OursGlemu));
    for t in ["0", "1", "2"] {
        let ours = must(run_env(prog, &bin, Lib::Glemu, &format!("counts-glemu-t{t}"), &[("GLEMU_THREADS", t)]));
        let got = query_lines(&ours);
        println!("GLEMU_THREADS={t}:\n{}", got.join("\n"));
        assert_eq!(got, want, "GLEMU_THREADS={t}: glemu's query results against llvmpipe's");
    }
}

#[test]
fn every_program_is_tested() {
    let mut found: Vec<String> = std::fs::read_dir(repo_root().join("examples/c"))
        .expect("examples/c")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter_map(|n| n.strip_suffix(".c").map(str::to_string))
        .collect();
    found.sort();
    let mut tested: Vec<String> = PROGRAMS.iter().map(|s| s.to_string()).collect();
    tested.sort();
    assert_eq!(
        found, tested,
        "examples/c/*.c vs the programs this test runs"
    );
}

#[test]
fn pnm_reader_round_trips() {
    let dir = out_dir().join("out");
    std::fs::create_dir_all(&dir).unwrap();
    let ppm = dir.join("reader-test.ppm");
    std::fs::write(&ppm, b"P6\n2 1\n255\n\x01\x02\x03\x04\x05\x06").unwrap();
    let p = load_pnm(&ppm).unwrap();
    assert_eq!((p.width, p.height), (2, 1));
    assert_eq!(p.rgba, [1, 2, 3, 255, 4, 5, 6, 255]);
    let pam = dir.join("reader-test.pam");
    std::fs::write(
        &pam,
        b"P7\nWIDTH 1\nHEIGHT 2\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n\x01\x02\x03\x04\x05\x06\x07\x08",
    )
    .unwrap();
    let p = load_pnm(&pam).unwrap();
    assert_eq!((p.width, p.height), (1, 2));
    assert_eq!(p.rgba, [1, 2, 3, 4, 5, 6, 7, 8]);
    std::fs::write(
        &pam,
        b"P7\nWIDTH 1\nHEIGHT 2\nDEPTH 4\nMAXVAL 255\nENDHDR\n\x01",
    )
    .unwrap();
    assert!(load_pnm(&pam).is_err(), "short pixel data must be refused");
}
