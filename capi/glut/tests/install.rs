//! `tools/install PREFIX` and `tools/install --uninstall PREFIX` (the README's "install glemu
//! as the system's OSMesa / libGL"): into a temporary prefix, with this test's own build of
//! the libraries (GLEMU_INSTALL_FROM). A classic GLUT program is then built with nothing but
//! `pkg-config --cflags --libs glut gl osmesa` (and -lGLU -lm) and run without
//! LD_LIBRARY_PATH: its GL_RENDERER must name glemu and its frame must be written.

mod harness;
use harness::*;
use std::path::Path;
use std::process::Command;

const OUT_SUBDIR: &str = "glut-install";

fn pkg_config(prefix: &Path, args: &[&str]) -> String {
    let out = Command::new("pkg-config")
        .env("PKG_CONFIG_PATH", prefix.join("lib/pkgconfig"))
        .env_remove("PKG_CONFIG_LIBDIR")
        .args(args)
        .output()
        .expect("pkg-config runs (apt-get install pkg-config)");
    assert!(out.status.success(), "pkg-config {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap().trim().to_string()
}

#[test]
fn install_builds_against_pkg_config_and_uninstall_removes_it() {
    let root = repo_root();
    let prefix = std::env::temp_dir().join(format!("glemu-install-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&prefix);
    let from = must(lib_dir(Lib::Glemu));
    let status = Command::new(root.join("tools/install")).arg(&prefix).env("GLEMU_INSTALL_FROM", &from).status().expect("tools/install runs");
    assert!(status.success(), "tools/install {}", prefix.display());
    for f in ["lib/libOSMesa.so.8", "lib/libGL.so.1", "lib/libOpenGL.so.0", "lib/libglut.so.3", "include/GL/gl.h", "include/GL/osmesa.h", "include/GL/glut.h", "include/GL/glemu_glx.h"] {
        assert!(prefix.join(f).exists(), "{f} installed");
    }
    assert_eq!(pkg_config(&prefix, &["--modversion", "osmesa", "gl", "glut"]), "8.0.0\n1.2\n3.4.0");

    let flags = pkg_config(&prefix, &["--cflags", "--libs", "glut", "gl", "osmesa"]);
    assert!(flags.contains(&format!("-I{}", prefix.join("include").display())), "{flags}");
    let dir = prefix.join("work");
    std::fs::create_dir_all(&dir).unwrap();
    let bin = dir.join("glut_lit");
    let cc = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .arg(root.join("examples/glut/glut_lit.c"))
        .arg("-o")
        .arg(&bin)
        .args(flags.split_whitespace())
        .args(["-lGLU", "-lm"])
        .output()
        .expect("cc runs");
    assert!(cc.status.success(), "cc with pkg-config flags {flags}: {}", String::from_utf8_lossy(&cc.stderr));
    let png = dir.join("frame.png");
    let run = Command::new(&bin)
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("LD_PRELOAD")
        .env("GLEMU_GLUT_OUT", &png)
        .output()
        .expect("the program runs");
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    assert!(stderr.lines().any(|l| l.starts_with("renderer: ") && l.contains("glemu")), "not glemu without LD_LIBRARY_PATH: {stderr}");
    let frame = must(glemu_rig::picture::Picture::load_png(&png));
    assert!(covered(&frame) > 0.03, "the frame shows the lit spheres");
    // The same bytes as the program built the tests' way (-L glemu-lib, LD_LIBRARY_PATH): GLU's
    // calls reached glemu too (DT_RPATH serves libGLU's libOpenGL.so.0).
    let (reference, _) = must(render("glut_lit", &[], Lib::Glemu, &[], "glut_lit-install"));
    assert!(glemu_rig::compare::compare(&frame, &reference).unwrap().identical(), "installed build differs from the LD_LIBRARY_PATH build");

    let status = Command::new(root.join("tools/install")).arg("--uninstall").arg(&prefix).status().unwrap();
    assert!(status.success());
    for f in ["lib/libOSMesa.so.8", "lib/libGL.so.1", "lib/libglut.so.3", "include/GL/gl.h", "lib/pkgconfig/osmesa.pc", "share/glemu/installed"] {
        assert!(!prefix.join(f).exists(), "{f} removed");
    }
    let _ = std::fs::remove_dir_all(&prefix);
}

/// tools/deps (run by the README's two commands) without root and without sudo: it cannot
/// install, so it fails with the exact `apt-get install` line of what is missing.
#[test]
fn deps_without_root_or_sudo_names_the_packages() {
    let dir = std::env::temp_dir().join(format!("glemu-deps-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let tool = |name: &str, body: &str| {
        let p = dir.join(name);
        std::fs::write(&p, format!("#!/bin/sh\n{body}\n")).unwrap();
        std::fs::set_permissions(&p, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    };
    // Every package "missing" except build-essential; not root; no sudo on PATH.
    tool("dpkg", r#"[ "$2" = build-essential ]"#);
    tool("id", "echo 1000");
    for t in ["bash", "env"] {
        let _ = std::os::unix::fs::symlink(format!("/usr/bin/{t}"), dir.join(t));
    }
    let out = Command::new(repo_root().join("tools/deps")).arg("render").env("PATH", &dir).output().expect("tools/deps runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("install these packages first: apt-get install libglu1-mesa-dev"), "{stderr}");
    tool("dpkg", "exit 0");
    let out = Command::new(repo_root().join("tools/deps")).arg("test").env("PATH", &dir).output().unwrap();
    assert!(out.status.success() && out.stderr.is_empty(), "nothing missing: nothing to do");
    let _ = std::fs::remove_dir_all(&dir);
}
