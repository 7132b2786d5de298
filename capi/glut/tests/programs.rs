//! The GLUT programs of examples/glut/ built as a user would build them —
//! `cc prog.c -I include -L<dir> -lglut -lGLU -lGL -lm`, strict C89 — and run headless with
//! this crate's libglut.so.3 over glemu and, the very same libglut, over Mesa's libOSMesa.
//!
//! Library folders (under target/glut-programs/):
//! - `glemu-lib/`: libglut.so.3 (and libglut.so) → our libglut; libOSMesa.so.8, libOSMesa.so,
//!   libGL.so.1, libGL.so and libOpenGL.so.0 → glemu's libOSMesa.so. Programs link here.
//! - `mesa-lib/`: libglut.so.3 → our libglut; libGL.so.1 and libOpenGL.so.0 → Mesa's
//!   libOSMesa.so.8 (it exports every gl* function). Debian's libGLU needs libOpenGL.so.0
//!   (GLVND); pointing that at OSMesa keeps GLVND, which needs GLX, out of the process.
//!   libOSMesa.so.8 itself then resolves to Mesa's in /usr/lib.
//!
//! Each run is a child with only LD_LIBRARY_PATH set to one folder (GALLIUM_DRIVER=llvmpipe for
//! Mesa). Every program prints GL_RENDERER on stderr; a run must name glemu or llvmpipe, which
//! is how it proves which GL it got. Pictures are PNG files written by GLUT (GLEMU_GLUT_OUT),
//! in target/glut-programs/out/; a failed comparison also writes
//! `<name>-vs-llvmpipe.png` = "glemu | llvmpipe | difference ×16".
//!
//! The goal is the project's accuracy goal: ≥ 99.9 % of pixels within ±2/255 on every channel,
//! mean absolute difference ≤ 0.25/255 (±2 LSB covers float rounding differences of lighting
//! and interpolation between two single-precision pipelines; 0.1 % of pixels may differ more:
//! edge pixels whose coverage flips on a rounding difference).
//! `cargo test -p glemu-glut --test programs -- --nocapture` prints the figures.

use glemu_rig::compare::{compare, write_side_by_side};
use harness::*;
use glemu_rig::picture::Picture;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;

mod harness;

/// This file's folder under target/ (libraries, binaries, pictures).
const OUT_SUBDIR: &str = "glut-programs";

/// A picture differing from its background in fewer than this fraction of pixels drew
/// (nearly) nothing: comparing it would prove nothing.
const MIN_COVERED_PROGRAMS: f64 = 0.03;
/// The same for wire shapes: one-pixel lines of a small polyhedron in a 200×200 window
/// cover about 1 % of it.
const MIN_COVERED_WIRE: f64 = 0.005;

/// glemu's picture must meet the goal against llvmpipe's, which must show a drawn scene.
fn check_program_pair(label: &str, ours: &Picture, mesa: &Picture) {
    let min = if label.contains("wire") { MIN_COVERED_WIRE } else { MIN_COVERED_PROGRAMS };
    check_pair_min(label, ours, mesa, min);
}

fn compare_program(prog: &str, args: &[&str], label: &str) {
    let (mesa, _) = must(render(prog, args, Lib::Llvmpipe, &[], label));
    let (ours, _) = must(render(prog, args, Lib::Glemu, &[], label));
    check_program_pair(label, &ours, &mesa);
}

// ---------------------------------------------------------------------------------------------

#[test]
fn header_compiles_strictly_as_c89_and_cxx98() {
    let dir = out_dir().join("header");
    std::fs::create_dir_all(&dir).unwrap();
    let body = "#include <GL/glut.h>\n\
        static void show(void) { glutSwapBuffers(); }\n\
        static void key(unsigned char k, int x, int y) { (void)k; (void)x; (void)y; }\n\
        int main(int argc, char **argv) {\n\
          glutInit(&argc, argv);\n\
          glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL | GLUT_ACCUM);\n\
          glutCreateWindow(\"x\"); glutDisplayFunc(show); glutKeyboardFunc(key);\n\
          glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);\n\
          glutBitmapCharacter(GLUT_BITMAP_8_BY_13, 'a'); glutStrokeCharacter(GLUT_STROKE_ROMAN, 'a');\n\
          return glutGet(GLUT_ELAPSED_TIME) + (glutGetProcAddress(\"glFlush\") == 0);\n\
        }\n";
    let c = dir.join("h.c");
    let cpp = dir.join("h.cpp");
    std::fs::write(&c, body).unwrap();
    std::fs::write(&cpp, body).unwrap();
    let include = format!("-I{}", repo_root().join("include").display());
    let mut ran = 0;
    for (compiler, src, std) in [
        ("gcc", &c, "-std=c89"),
        ("clang", &c, "-std=c89"),
        ("g++", &cpp, "-std=c++98"),
        ("clang++", &cpp, "-std=c++98"),
    ] {
        if Command::new(compiler).arg("--version").output().is_err() {
            println!("{compiler}: not installed, skipped");
            continue;
        }
        let obj = dir.join(format!("h-{compiler}.o"));
        must(run_tool(
            Command::new(compiler)
                .args([
                    std,
                    "-pedantic",
                    "-Wall",
                    "-Wextra",
                    "-Werror",
                    &include,
                    "-c",
                ])
                .arg(src)
                .arg("-o")
                .arg(&obj),
            &format!("{compiler} {std}"),
        ));
        ran += 1;
    }
    assert!(
        ran >= 2,
        "fewer than two compilers available to check the header"
    );
}

#[test]
fn lit_spheres_match_mesa() {
    compare_program("glut_lit", &[], "glut_lit");
}

/// The display callback calls exit(0) after glFlush: the frame must still be written (by
/// GLUT's atexit handler, which must run before the GL library's own teardown — Mesa stops its
/// threads in an atexit handler), and be the same picture as a normal run.
#[test]
fn exit_from_display_leaves_the_frame() {
    for lib in [Lib::Glemu, Lib::Llvmpipe] {
        let (normal, _) = must(render("glut_lit", &[], lib, &[], "glut_lit-normal"));
        let (exited, _) = must(render("glut_lit", &["exit"], lib, &[], "glut_lit-exit"));
        let d = compare(&exited, &normal).unwrap();
        assert!(
            d.identical(),
            "exit() in display on {}: {}",
            lib.name(),
            figures(&d)
        );
    }
}

#[test]
fn ortho2d_polygons_and_stroke_text_match_mesa() {
    compare_program("glut_ortho", &[], "glut_ortho");
}

/// accpersp-style: GLUT_ACCUM, eight jittered passes, glAccum. Needs glemu's accumulation
/// buffer (issue 3).
#[test]
fn accumulation_antialiasing_matches_mesa() {
    compare_program("glut_accum", &[], "glut_accum");
}

/// A glad-style loader: dlopen("libGL.so.1") and every entry point through its
/// glXGetProcAddressARB. On glemu the loader must be found (a real glad loader fails without
/// it); over Mesa, where libGL.so.1 is Mesa's libOSMesa and has no such symbol, the program
/// takes every name by dlsym to draw the reference.
#[test]
fn glad_style_loader_gets_gl_through_glx_get_proc_address() {
    let (mesa, mesa_run) = must(render("glut_glad", &[], Lib::Llvmpipe, &[], "glut_glad"));
    let (ours, ours_run) = must(render("glut_glad", &[], Lib::Glemu, &[], "glut_glad"));
    assert!(ours_run.stderr.contains("loader: glXGetProcAddressARB"), "{}", ours_run.stderr);
    assert!(mesa_run.stderr.contains("loader: dlsym"), "{}", mesa_run.stderr);
    for r in [&ours_run, &mesa_run] {
        assert!(r.stderr.contains("error: 0x0"), "{}", r.stderr);
    }
    check_program_pair("glut_glad", &ours, &mesa);
}

macro_rules! shape_tests {
    ($($name:ident),* $(,)?) => { $(
        #[test]
        fn $name() {
            let shape = stringify!($name).trim_start_matches("shape_");
            compare_program("glut_shapes", &[shape], &format!("shape-{shape}"));
        }
    )* };
}

shape_tests!(
    shape_cylinder,
    shape_wire_cylinder,
    shape_wire_rhombic,
    shape_sphere,
    shape_cube,
    shape_cone,
    shape_torus,
    shape_teapot,
    shape_octahedron,
    shape_tetrahedron,
    shape_dodecahedron,
    shape_icosahedron,
    shape_rhombic,
    shape_wire_sphere,
    shape_wire_cube,
    shape_wire_cone,
    shape_wire_torus,
    shape_wire_teapot,
    shape_wire_octahedron,
    shape_wire_tetrahedron,
    shape_wire_dodecahedron,
    shape_wire_icosahedron,
);

/// Scripted input between frames, -geometry, glutGet, a timer on the virtual clock, and one
/// PNG per frame from glutSwapBuffers (double-buffered).
#[test]
fn scripted_input_drives_frames_on_both() {
    let script = "r | shift+right | click:left:10:20 | move:5:5 x";
    let mut pictures: HashMap<Lib, Vec<Picture>> = HashMap::new();
    for lib in [Lib::Llvmpipe, Lib::Glemu] {
        let pattern = picture_path(&format!("glut_keys-{}-%d", lib.name()));
        for k in 0..8 {
            let _ = std::fs::remove_file(picture_path(&format!("glut_keys-{}-{k}", lib.name())));
        }
        let env = [
            ("GLEMU_GLUT_OUT", pattern.display().to_string()),
            ("GLEMU_GLUT_KEYS", script.to_string()),
            ("GLEMU_GLUT_FRAMES", "8".to_string()),
        ];
        let r = must(run_in(
            "glut_keys",
            &["-geometry", "160x120+3+4", "extra"],
            lib,
            &env,
            None,
        ));
        for line in [
            "window 160 x 120, double 1, rgba 1, depth 24, args left 2",
            "reshape 160 120",
            "key 114 at 0 0 modifiers 0",
            "special 102 at 0 0 modifiers 1",
            "mouse 0 0 at 10 20",
            "mouse 0 1 at 10 20",
            "key 120 at 5 5 modifiers 0",
            "timer 7 at 1000 ms",
        ] {
            assert!(
                r.stderr.lines().any(|l| l == line),
                "{}: no line {line:?} in:\n{}",
                lib.name(),
                r.stderr
            );
        }
        // Frames: the first, one per redisplaying event ('r', right, click), the timer's;
        // 'x' and the move redisplay nothing, and then nothing is pending: 5 of the 8 asked.
        let frames: Vec<Picture> = (0..8)
            .map(|k| picture_path(&format!("glut_keys-{}-{k}", lib.name())))
            .take_while(|p| p.exists())
            .map(|p| must(Picture::load_png(&p)))
            .collect();
        assert_eq!(frames.len(), 5, "{}: frames written", lib.name());
        for (k, pair) in frames.windows(2).enumerate() {
            assert!((pair[0].width, pair[0].height) == (160, 120));
            assert!(
                !compare(&pair[0], &pair[1]).unwrap().identical(),
                "{}: frame {} = frame {k}",
                lib.name(),
                k + 1
            );
        }
        pictures.insert(lib, frames);
    }
    for (k, (ours, mesa)) in pictures[&Lib::Glemu]
        .iter()
        .zip(&pictures[&Lib::Llvmpipe])
        .enumerate()
    {
        check_program_pair(&format!("glut_keys frame {k}"), ours, mesa);
    }
}

/// No window size, no -geometry, no GLEMU_GLUT_OUT: GLUT's 300×300 default, written to
/// `<program name>.png` in the current directory.
#[test]
fn defaults_size_and_file_name() {
    let dir = out_dir().join("cwd-defaults");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    must(run_in("glut_keys", &[], Lib::Glemu, &[], Some(&dir)));
    let p = must(Picture::load_png(&dir.join("glut_keys.png")));
    assert_eq!((p.width, p.height), (300, 300));
    assert!(covered(&p) > MIN_COVERED_PROGRAMS);
}

/// Bitmap text is drawn with glBitmap at glRasterPos2i: the text shows on Mesa (in both fonts'
/// rows), and glemu's frame matches Mesa's.
#[test]
fn bitmap_text_matches_mesa() {
    let (mesa, r) = must(render("glut_text", &[], Lib::Llvmpipe, &[], "glut_text"));
    assert!(
        r.stderr
            .contains("8x13 width 8 height 14 length 40; stroke width 105"),
        "{}",
        r.stderr
    );
    let ink_rows = |p: &Picture, y0: u32, y1: u32| {
        let bg = p.pixel(0, 0);
        (y0..y1)
            .flat_map(|y| (0..p.width).map(move |x| (x, y)))
            .filter(|&(x, y)| p.pixel(x, y) != bg)
            .count()
    };
    // Rows are top-down: the 8×13 line stands at y = 60 (row 39 from the top), the 9×15 one at 30.
    assert!(ink_rows(&mesa, 27, 41) > 100, "no 8x13 text on llvmpipe");
    assert!(ink_rows(&mesa, 55, 74) > 100, "no 9x15 text on llvmpipe");
    let (ours, r) = must(render("glut_text", &[], Lib::Glemu, &[], "glut_text"));
    assert!(
        r.stderr
            .contains("8x13 width 8 height 14 length 40; stroke width 105"),
        "{}",
        r.stderr
    );
    assert_eq!((ours.width, ours.height), (200, 100));
    assert!(ink_rows(&ours, 27, 41) > 100, "no 8x13 text on glemu");
    assert!(ink_rows(&ours, 55, 74) > 100, "no 9x15 text on glemu");
    check_program_pair("glut_text", &ours, &mesa);
    // No interpolation is involved (every fragment is the raster colour at an integer
    // position), so nothing but identical pictures is right.
    let d = compare(&ours, &mesa).unwrap();
    assert!(
        d.identical(),
        "glut_text differs from llvmpipe: {}",
        figures(&d)
    );
}

// ---------------------------------------------------------------------------------------------
// Against the real freeglut 3.4 (Debian's freeglut3-dev) under Xvfb with Mesa's GLX (llvmpipe):
// the same program built against freeglut, its frame read back by tests/harness/capture.c
// (LD_PRELOAD, wraps glFlush / glutSwapBuffers). Compared with our GLUT over Mesa's OSMesa —
// the same llvmpipe — the pictures must be identical: that is what "tessellated vertex for
// vertex as freeglut" means. Needs `apt-get install xvfb xauth freeglut3-dev`.

/// Builds `prog` against freeglut (system headers and library) and the capture library, once
/// per test process.
fn freeglut_binary(prog: &str) -> Result<(PathBuf, PathBuf), String> {
    type Built = HashMap<String, Result<(PathBuf, PathBuf), String>>;
    static BUILT: Mutex<Option<Built>> = Mutex::new(None);
    let mut g = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    let cache = g.get_or_insert_with(HashMap::new);
    if let Some(r) = cache.get(prog) {
        return r.clone();
    }
    let r = (|| {
        let dir = out_dir().join("freeglut");
        std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
        let shim = dir.join("capture.so");
        if !cache_has_shim(&dir) {
            let tmp = dir.join(format!(".capture.{}.so", std::process::id()));
            run_tool(
                Command::new(cc())
                    .args(["-shared", "-fPIC", "-Wall", "-Werror"])
                    .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/harness/capture.c"))
                    .args(["-ldl", "-o"])
                    .arg(&tmp),
                "building the capture library",
            )?;
            std::fs::rename(&tmp, &shim).map_err(|e| e.to_string())?;
        }
        let bin = dir.join(prog);
        let tmp = dir.join(format!(".{prog}.{}", std::process::id()));
        let src = repo_root().join("examples/glut").join(format!("{prog}.c"));
        run_tool(
            Command::new(cc())
                .args(CFLAGS)
                .arg(&src)
                .args(["-lglut", "-lGLU", "-lGL", "-lm", "-o"])
                .arg(&tmp),
            &format!("building {prog}.c against freeglut"),
        )?;
        std::fs::rename(&tmp, &bin).map_err(|e| e.to_string())?;
        Ok((bin, shim))
    })();
    cache.insert(prog.to_string(), r.clone());
    r
}

/// The capture library is built once per test process (first caller).
fn cache_has_shim(dir: &Path) -> bool {
    static DONE: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
    DONE.swap(true, std::sync::atomic::Ordering::SeqCst) && dir.join("capture.so").exists()
}

fn freeglut_render(prog: &str, args: &[&str], label: &str) -> Result<Picture, String> {
    let (bin, shim) = freeglut_binary(prog)?;
    let ppm = out_dir().join("out").join(format!("{label}-freeglut.ppm"));
    std::fs::create_dir_all(ppm.parent().unwrap()).map_err(|e| e.to_string())?;
    let _ = std::fs::remove_file(&ppm);
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 640x480x24", "env"])
        .arg(format!("CAPTURE_OUT={}", ppm.display()))
        .arg(format!("LD_PRELOAD={}", shim.display()))
        .args(["LIBGL_ALWAYS_SOFTWARE=1", "GALLIUM_DRIVER=llvmpipe"])
        .arg(&bin)
        .args(args)
        .env_remove("LD_LIBRARY_PATH")
        .stdin(Stdio::null())
        .output()
        .map_err(|e| format!("xvfb-run: {e} (apt-get install xvfb xauth)"))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() || !stderr.contains("renderer: llvmpipe") {
        return Err(format!("{label} under freeglut: {}\n{stderr}", out.status));
    }
    read_ppm(&ppm)
}

/// Reads the capture library's output: "P6\n<w> <h>\n255\n" then RGB rows, top row first.
fn read_ppm(path: &Path) -> Result<Picture, String> {
    let data = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let bad = || format!("{}: not a P6 PPM of the capture library", path.display());
    let mut fields = Vec::new();
    let mut i = 0;
    while fields.len() < 4 {
        let start = i;
        while i < data.len() && !data[i].is_ascii_whitespace() {
            i += 1;
        }
        fields.push(
            std::str::from_utf8(&data[start..i])
                .map_err(|_| bad())?
                .to_string(),
        );
        i += 1;
    }
    let (w, h): (u32, u32) = (
        fields[1].parse().map_err(|_| bad())?,
        fields[2].parse().map_err(|_| bad())?,
    );
    let body = &data[i.min(data.len())..];
    if fields[0] != "P6" || fields[3] != "255" || body.len() != (w * h * 3) as usize {
        return Err(bad());
    }
    let rgba = body
        .chunks_exact(3)
        .flat_map(|p| [p[0], p[1], p[2], 255])
        .collect();
    Ok(Picture {
        width: w,
        height: h,
        rgba,
    })
}

#[test]
fn same_pictures_as_freeglut_on_llvmpipe() {
    let mut cases: Vec<(String, Vec<String>)> = [
        "sphere",
        "cube",
        "cone",
        "torus",
        "teapot",
        "octahedron",
        "tetrahedron",
        "dodecahedron",
        "icosahedron",
        "rhombic",
        "cylinder",
    ]
    .iter()
    .flat_map(|s| [s.to_string(), format!("wire_{s}")])
    .map(|s| ("glut_shapes".to_string(), vec![s]))
    .collect();
    // (glut_accum is left out: Mesa's own GLX and OSMesa accumulation buffers already round
    // differently at the antialiased edges — up to 50/255 on 2 % of pixels — which says
    // nothing about GLUT.)
    cases.push(("glut_lit".to_string(), vec![]));
    let mut failures = Vec::new();
    for (prog, args) in &cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let label = format!("fg-{prog}-{}", args.join("-"));
        let reference = must(freeglut_render(prog, &args, &label));
        let (ours, _) = must(render(prog, &args, Lib::Llvmpipe, &[], &label));
        // Our PNGs are RGB (no GLUT_ALPHA): alpha 255, as the PPM read back.
        let d = compare(&ours, &reference).unwrap();
        println!(
            "{label}: our GLUT vs freeglut, both llvmpipe: {}",
            figures(&d)
        );
        if !d.identical() {
            let path = out_dir().join(format!("{label}-vs-freeglut.png"));
            write_side_by_side(&ours, &reference, &path).unwrap();
            failures.push(format!("{label}: {} (see {})", figures(&d), path.display()));
        }
    }
    assert!(
        failures.is_empty(),
        "differs from freeglut:\n{}",
        failures.join("\n")
    );
}

/// Drop-in: programs built against freeglut's own headers and library (Debian's
/// freeglut3-dev: font handles are addresses of its data symbols, the binary records
/// libglut.so.3.12) run unchanged on our libglut through LD_LIBRARY_PATH, and give the same
/// pictures as when built against our header.
#[test]
fn freeglut_built_binaries_run_on_our_glut() {
    for (prog, args) in [
        ("glut_text", vec![]),
        ("glut_shapes", vec!["teapot"]),
        ("glut_lit", vec![]),
    ] {
        let (bin, _) = must(freeglut_binary(prog));
        for lib in [Lib::Glemu, Lib::Llvmpipe] {
            let label = format!("dropin-{prog}-{}", lib.name());
            let path = picture_path(&label);
            let _ = std::fs::remove_file(&path);
            let env = [("GLEMU_GLUT_OUT", path.display().to_string())];
            must(run_bin(&bin, prog, &args, lib, &env, None));
            let theirs = must(Picture::load_png(&path));
            let (ours, _) = must(render(prog, &args, lib, &[], &format!("dropin-ref-{prog}")));
            let d = compare(&theirs, &ours).unwrap();
            println!(
                "{label}: freeglut-built vs our-header-built: {}",
                figures(&d)
            );
            assert!(d.identical(), "{label}: {}", figures(&d));
        }
    }
}

/// Several windows, each with its own callbacks, display mode, size and files (`-w<id>`);
/// glutDestroyWindow, glutSetWindow, glutReshapeWindow from idle, menus accepted, and
/// glutLeaveMainLoop returning from glutMainLoop (GLUT_ACTION_GLUTMAINLOOP_RETURNS).
#[test]
fn windows_keep_their_own_callbacks_and_files() {
    for lib in [Lib::Glemu, Lib::Llvmpipe] {
        let name = |f: &str| picture_path(&format!("glut_windows-{}-{f}", lib.name()));
        for f in ["0", "1", "2", "0-w2", "1-w2", "2-w2", "0-w3"] {
            let _ = std::fs::remove_file(name(f));
        }
        let pattern = picture_path(&format!("glut_windows-{}-%d", lib.name()));
        let env = [
            ("GLEMU_GLUT_OUT", pattern.display().to_string()),
            ("GLEMU_GLUT_FRAMES", "10".to_string()),
        ];
        let r = must(run("glut_windows", &[], lib, &env));
        for line in [
            "menu items 2",
            "windows 1 2 3, current after destroy 0",
            "current 1, size 64 x 48, double 0",
            "visibility 1 of window 1",
            "visibility 1 of window 2",
            "reshape1 64 48",
            "reshape1 80 60",
            "display2 in window 2",
            "main loop returned after 5 idle calls",
        ] {
            assert!(
                r.stderr.lines().any(|l| l == line),
                "{}: no line {line:?} in:\n{}",
                lib.name(),
                r.stderr
            );
        }
        assert_eq!(
            r.stderr.matches("display1 in window 1").count(),
            2,
            "{}",
            r.stderr
        );
        assert_eq!(
            r.stderr.matches("display2 in window 2").count(),
            2,
            "{}",
            r.stderr
        );
        let expect = [
            ("0", (64, 48), [255, 0, 0, 255]),
            ("1", (80, 60), [255, 0, 0, 255]),
            ("0-w2", (32, 32), [0, 255, 0, 255]),
            ("1-w2", (32, 32), [0, 128, 0, 255]),
        ];
        for (f, size, px) in expect {
            let p = must(Picture::load_png(&name(f)));
            assert_eq!((p.width, p.height), size, "{} {f}", lib.name());
            assert!(
                p.rgba.chunks_exact(4).all(|q| q == px),
                "{} {f}: not all {px:?}",
                lib.name()
            );
        }
        for f in ["2", "2-w2", "0-w3"] {
            assert!(!name(f).exists(), "{}: unexpected frame {f}", lib.name());
        }
    }
}
