//! The typed API from outside the workspace: a crate of its own in a temporary directory,
//! depending on glemu by path and built into its own target directory, compiles the
//! example program (examples/typed_scene.rs) and a main that checks its pixels and moves
//! the context across threads. What it uses is only what glemu exports: the build fails
//! if the example reaches into anything private.

use std::path::Path;
use std::process::Command;

const MAIN: &str = r#"
mod scene;
use glemu::typed::*;

fn main() {
    let size = 64;
    let mut gl = scene::context(size);
    let list = scene::setup(&mut gl, size as i32).expect("setup");
    scene::pass(&mut gl, size as i32, list, [0.375, 0.25], 0.5).expect("pass");
    // The rest of the frame on another thread: the context moves with its list and texture.
    let mut gl = std::thread::spawn(move || {
        scene::pass(&mut gl, size as i32, list, [0.625, 0.75], 0.5).expect("pass");
        gl.accum(AccumOp::Return, 1.0).expect("accum");
        gl
    })
    .join()
    .expect("thread");
    let bg = gl.pixel(0, 0).expect("in the buffer");
    assert!(bg[0] == bg[1] && bg[1] == bg[2] && (25..=26).contains(&bg[0]), "background {bg:?}");
    let (mut orange, mut blue) = (0, 0);
    for y in 20..44 {
        for x in 20..44 {
            let p = gl.pixel(x, y).expect("in the buffer");
            orange += (p[0] > 150 && p[2] < 30) as u32;
            blue += (p[2] > 120 && p[0] < 60) as u32;
        }
    }
    assert!(orange > 100 && blue > 100, "{orange} orange, {blue} blue");
    assert_eq!(Capability::try_from(glemu::gl::TRIANGLES), Err(glemu::ErrorCode::InvalidEnum));
    assert_eq!(gl.pop_matrix().unwrap_err().to_string(), "GL_STACK_UNDERFLOW in glPopMatrix");
    println!("external crate: ok");
}
"#;

#[test]
fn a_crate_outside_the_workspace_uses_the_typed_api() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("glemu-external-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("src")).unwrap();
    let manifest = format!(
        "[package]\nname = \"glemu-user\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n[dependencies]\nglemu = {{ path = {:?} }}\n\n[workspace]\n",
        root
    );
    std::fs::write(dir.join("Cargo.toml"), manifest).unwrap();
    // The example's own main (writing a PNG) needs the image crate; the module keeps the
    // scene functions only.
    let example = std::fs::read_to_string(root.join("examples/typed_scene.rs")).unwrap();
    let scene = &example[..example.find("#[allow(dead_code)]\nfn main()").expect("the example ends with its main")];
    std::fs::write(dir.join("src/scene.rs"), scene).unwrap();
    std::fs::write(dir.join("src/main.rs"), MAIN).unwrap();
    // Offline: the workspace's build has fetched glemu's dependencies already.
    let out = Command::new(env!("CARGO"))
        .args(["run", "--quiet", "--offline"])
        .current_dir(&dir)
        .env("CARGO_TARGET_DIR", dir.join("target"))
        .env_remove("RUSTFLAGS")
        .output()
        .expect("cargo runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && stdout.contains("external crate: ok"), "{}\n{}", stdout, String::from_utf8_lossy(&out.stderr));
    std::fs::remove_dir_all(&dir).ok();
}
