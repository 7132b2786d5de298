//! A C program built against include/GL and linked to the built libOSMesa.so through its
//! soname, run with only that library on LD_LIBRARY_PATH (so Mesa's libOSMesa.so.8 cannot
//! be picked up instead; the renderer string proves which one ran).

use std::path::PathBuf;
use std::process::Command;

#[test]
fn c_program_renders_through_the_shared_library() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().unwrap();
    // `cargo test` leaves the cdylib in deps/ (next to this test); `cargo build` also copies
    // it up to target/<profile>/.
    let deps = exe.parent().unwrap();
    let so = [deps.join("libOSMesa.so"), deps.parent().unwrap().join("libOSMesa.so")]
        .into_iter()
        .find(|p| p.exists())
        .unwrap_or_else(|| deps.join("libOSMesa.so"));
    assert!(so.exists(), "{} not built", so.display());

    let dir = std::env::temp_dir().join(format!("glemu-osmesa-c-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let link = dir.join("libOSMesa.so.8");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&so, &link).unwrap();
    let bin = dir.join("smoke");
    let cc = Command::new("gcc")
        .args(["-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror"])
        .arg("-I")
        .arg(root.join("../../include"))
        .arg(root.join("tests/c/smoke.c"))
        .arg(&link)
        .arg("-o")
        .arg(&bin)
        .output()
        .expect("gcc runs");
    assert!(cc.status.success(), "gcc failed: {}", String::from_utf8_lossy(&cc.stderr));

    let run = Command::new(&bin).env("LD_LIBRARY_PATH", &dir).output().expect("runs");
    let out = String::from_utf8_lossy(&run.stdout).to_string();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(run.status.success(), "exit {:?}\n{out}{}", run.status, String::from_utf8_lossy(&run.stderr));
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines[0].starts_with("renderer=") && lines[0].contains("glemu"), "{out}");
    assert_eq!(
        &lines[1..],
        ["size=4x3", "direct=0,0,255,255", "proc=255,0,0,255", "unsupported=0x502", "error=0x0", "done"],
        "{out}"
    );
}
