//! valgrind memcheck over the C example programs (examples/c/*.c), built against our headers
//! (include/) and linked to the libOSMesa.so of this build through its soname, run with only
//! that library on LD_LIBRARY_PATH (the "renderer:" line they print proves glemu ran).
//!
//! Each program runs under `valgrind --error-exitcode=99 --leak-check=full
//! --errors-for-leak-kinds=definite`; the test asserts exit status 0, "ERROR SUMMARY: 0
//! errors" and "definitely lost: 0 bytes" (or valgrind's "no leaks are possible").
//! "still reachable" and "possibly lost" are not asserted: glemu's deferred renderer keeps
//! helper threads parked for the life of the process (src/fragment/workers.rs), whose
//! stacks and shared state are still reachable at exit by design — and they are reported
//! in the failure message for inspection.
//!
//! The programs draw 256×256 (fixed in their sources); under valgrind that takes seconds
//! each. Without valgrind the tests print "SKIPPED: valgrind not found" and pass.

use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The cdylib of this build: deps/ next to the test binary, or target/<profile>/.
fn library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let so = [deps.join("libOSMesa.so"), deps.parent().unwrap().join("libOSMesa.so")]
        .into_iter()
        .find(|p| p.exists())
        .unwrap_or_else(|| deps.join("libOSMesa.so"));
    assert!(so.exists(), "{} not built", so.display());
    so
}

fn valgrind() -> Option<PathBuf> {
    let ok = Command::new("valgrind").arg("--version").output().map(|o| o.status.success()).unwrap_or(false);
    ok.then(|| PathBuf::from("valgrind"))
}

/// The numbers of valgrind's leak summary line `label: N bytes in M blocks`, if present.
fn leak(stderr: &str, label: &str) -> Option<u64> {
    let line = stderr.lines().find(|l| l.contains(label))?;
    let rest = &line[line.find(label)? + label.len()..];
    rest.split_whitespace().next()?.replace(',', "").parse().ok()
}

/// Build `prog` into a fresh folder holding libOSMesa.so.8 → our library; returns the
/// folder and the executable.
fn build(prog: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("glemu-valgrind-{prog}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let link = dir.join("libOSMesa.so.8");
    std::os::unix::fs::symlink(library(), &link).unwrap();
    let bin = dir.join(prog);
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(&cc)
        .args(["-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror", "-g"])
        .arg("-I")
        .arg(root().join("include"))
        .arg(root().join("examples/c").join(format!("{prog}.c")))
        .arg(&link)
        .arg("-lm")
        .arg("-o")
        .arg(&bin)
        .output()
        .unwrap_or_else(|e| panic!("C compiler `{cc}`: {e}"));
    assert!(out.status.success(), "{cc} {prog}.c failed:\n{}", String::from_utf8_lossy(&out.stderr));
    (dir, bin)
}

fn memcheck(prog: &str) {
    let Some(vg) = valgrind() else {
        println!("SKIPPED: valgrind not found (memcheck of examples/c/{prog}.c not run)");
        return;
    };
    let (dir, bin) = build(prog);
    let picture = dir.join("out.img");
    let run = Command::new(vg)
        .args(["--error-exitcode=99", "--leak-check=full", "--errors-for-leak-kinds=definite", "--num-callers=30"])
        .arg(&bin)
        .arg(&picture)
        .env("LD_LIBRARY_PATH", &dir)
        .output()
        .expect("valgrind runs");
    let err = String::from_utf8_lossy(&run.stderr).to_string();
    let ctx = format!("valgrind {prog}: exit {:?}\n{err}", run.status);
    assert!(err.contains("renderer: ") && err.contains("glemu"), "not glemu's library: {ctx}");
    assert!(err.contains("ERROR SUMMARY: 0 errors"), "memcheck errors: {ctx}");
    let no_leaks = err.contains("All heap blocks were freed -- no leaks are possible");
    assert!(no_leaks || leak(&err, "definitely lost:") == Some(0), "definite leak: {ctx}");
    assert!(run.status.success(), "{ctx}");
    assert!(picture.metadata().map(|m| m.len() > 0).unwrap_or(false), "no picture written: {ctx}");
    // The figures, for the closing note.
    let fig = |l| leak(&err, l).map_or("0".to_string(), |n| n.to_string());
    println!(
        "{prog}: 0 errors; definitely lost {} B, indirectly {} B, possibly {} B, still reachable {} B",
        fig("definitely lost:"),
        fig("indirectly lost:"),
        fig("possibly lost:"),
        fig("still reachable:")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn osm_arrays_is_clean_under_memcheck() {
    memcheck("osm_arrays");
}

#[test]
fn osm_blend_is_clean_under_memcheck() {
    memcheck("osm_blend");
}

#[test]
fn osm_formats_is_clean_under_memcheck() {
    memcheck("osm_formats");
}

#[test]
fn osm_lit_is_clean_under_memcheck() {
    memcheck("osm_lit");
}

/// Buffer objects: mapped stores written by the program, pack/unpack buffers.
#[test]
fn osm_vbo_is_clean_under_memcheck() {
    memcheck("osm_vbo");
}

#[test]
fn osm_occlusion_is_clean_under_memcheck() {
    memcheck("osm_occlusion");
}

/// Framebuffer objects: renderbuffer storage moved in and out of the drawing target,
/// texture images copied in and written back, blits.
#[test]
fn osm_fbo_is_clean_under_memcheck() {
    memcheck("osm_fbo");
}

/// Multisample renderbuffers (one plane per sample) and their resolving blit.
#[test]
fn osm_msaa_is_clean_under_memcheck() {
    memcheck("osm_msaa");
}

/// Framebuffers rendering into a 1D texture, cube faces and mip levels, and a 4-sample
/// colour + DEPTH24_STENCIL8 framebuffer resolved by one blit.
#[test]
fn osm_fbo_targets_is_clean_under_memcheck() {
    memcheck("osm_fbo_targets");
}

/// The sixteen logical operations, their state, 16-bit and float buffers.
#[test]
fn osm_logicop_is_clean_under_memcheck() {
    memcheck("osm_logicop");
}

/// Stippled lines, strips, loops, wide and smooth lines, polygon edges and perspective.
#[test]
fn osm_stipple_is_clean_under_memcheck() {
    memcheck("osm_stipple");
}

/// Depth textures rendered into through a framebuffer (their texels lent to it and given
/// back) and copied from the window's depth buffer, then compared while sampled.
#[test]
fn osm_shadow_is_clean_under_memcheck() {
    memcheck("osm_shadow");
}

/// sRGB textures and their decoded copies.
#[test]
fn osm_srgb_is_clean_under_memcheck() {
    memcheck("osm_srgb");
}

/// Every example program is covered above.
#[test]
fn every_example_is_checked() {
    let mut found: Vec<String> = std::fs::read_dir(root().join("examples/c"))
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            (p.extension() == Some("c".as_ref())).then(|| p.file_stem().unwrap().to_string_lossy().into_owned())
        })
        .collect();
    found.sort();
    assert_eq!(found, ["osm_arrays", "osm_blend", "osm_fbo", "osm_fbo_targets", "osm_formats", "osm_lit", "osm_logicop", "osm_msaa", "osm_occlusion", "osm_shadow", "osm_srgb", "osm_stipple", "osm_vbo"], "update tests/valgrind.rs");
}
