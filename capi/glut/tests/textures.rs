//! The textures issue's classic GLUT programs (examples/glut/tex_*.c): cube-map texgen
//! (NORMAL_MAP / REFLECTION_MAP into a checker cube map), linear texgen on a 1D stripe
//! texture (OBJECT_LINEAR / EYE_LINEAR, two planes), SPHERE_MAP on lit objects, a dynamic cube
//! map copied from the framebuffer with glCopyTexImage2D, and multitexture (a lit base checker
//! on unit 0, a REFLECTION_MAP cube map combined on unit 1 by INTERPOLATE / ADD_SIGNED).
//! Each is built as a user builds it and strictly (C89 -pedantic -Werror), run headless with
//! this crate's libglut.so.3 over glemu and — the very same binary and libglut — over Mesa's
//! libOSMesa (llvmpipe); every frame of a scripted key sequence must meet the project's goal
//! (≥ 99.9 % of pixels within ±2/255, mean ≤ 0.25/255), every key must change the picture,
//! and no picture may be flat. `-- --nocapture` prints the figures.
//!
//! Tolerances and their reasons: ±2 LSB / 0.1 % as in tests/programs.rs (lighting and
//! interpolation in two single-precision pipelines round differently by one LSB; an edge
//! pixel's coverage can flip on such a difference, and so can the texel a filter picks).
//! The thresholds of the sanity checks (colours, changed pixels) are a fraction of what the
//! scenes show (printed), set so a blank, untextured or unswitched picture fails.
//!
//! Library folders and runs are as in tests/programs.rs (target/glut-textures/…); a failed
//! comparison writes target/glut-textures/<label>-vs-llvmpipe.png
//! = "glemu | llvmpipe | difference ×16".

mod harness;

/// This file's folder under target/ (libraries, binaries, pictures).
const OUT_SUBDIR: &str = "glut-textures";

use glemu_rig::picture::Picture;
use harness::*;

/// The programs of this file, the key script each runs, and the stderr line each frame prints.
const PROGRAMS: [(&str, &str, &[&str]); 5] = [
    (
        "tex_cubemap",
        "n",
        &["tex_cubemap: reflection map", "tex_cubemap: normal map"],
    ),
    (
        "tex_texgen",
        "e | p | o",
        &[
            "tex_texgen: object linear, x plane",
            "tex_texgen: eye linear, x plane",
            "tex_texgen: eye linear, slanted plane",
            "tex_texgen: object linear, slanted plane",
        ],
    ),
    (
        "tex_spheremap",
        "l",
        &["tex_spheremap: lighting on", "tex_spheremap: lighting off"],
    ),
    (
        "tex_dynamic",
        "o",
        &[
            "tex_dynamic: objects at 0 degrees",
            "tex_dynamic: objects at 30 degrees",
        ],
    ),
    (
        "tex_multi",
        "a | b",
        &[
            "tex_multi: interpolate",
            "tex_multi: add signed",
            "tex_multi: base only",
        ],
    ),
];

/// Runs `prog` with the key script `keys` on `lib`; returns one picture per frame and checks
/// the frame's stderr lines, in order, and that no extra frame was written.
fn frames(prog: &str, keys: &str, lines: &[&str], lib: Lib) -> Vec<Picture> {
    let n = lines.len();
    let name = |k: usize| picture_path(&format!("{prog}-{}-{k}", lib.name()));
    for k in 0..=n {
        let _ = std::fs::remove_file(name(k));
    }
    let env = [
        (
            "GLEMU_GLUT_OUT",
            picture_path(&format!("{prog}-{}-%d", lib.name()))
                .display()
                .to_string(),
        ),
        ("GLEMU_GLUT_KEYS", keys.to_string()),
    ];
    let r = must(run(prog, &[], lib, &env));
    let printed: Vec<&str> = r
        .stderr
        .lines()
        .filter(|l| l.starts_with(&format!("{prog}: ")))
        .collect();
    assert_eq!(printed, lines, "{prog} on {}: frames drawn", lib.name());
    assert!(!name(n).exists(), "{prog} on {}: an extra frame", lib.name());
    (0..n).map(|k| must(Picture::load_png(&name(k)))).collect()
}

/// Every frame of `prog`'s key script meets the goal against llvmpipe, has at least
/// `min_colours` colours, and each key changes at least `min_changed` % of the pixels.
fn check_program(prog: &str, min_colours: usize, min_changed: f64) -> Vec<Picture> {
    let (_, keys, lines) = PROGRAMS.iter().find(|p| p.0 == prog).unwrap();
    let mesa = frames(prog, keys, lines, Lib::Llvmpipe);
    let ours = frames(prog, keys, lines, Lib::Glemu);
    for (k, line) in lines.iter().enumerate() {
        let label = format!("{prog}-{k}");
        check_pair(&label, &ours[k], &mesa[k]);
        let c = colours(&ours[k]);
        println!("{label} ({line}): {c} colours");
        assert!(
            c >= min_colours,
            "{label}: only {c} colours (a flat picture?)"
        );
        if k > 0 {
            let d = changed_pct(&ours[k - 1], &ours[k]);
            println!("{label}: the key changed {d:.1}% of pixels");
            assert!(
                d >= min_changed,
                "{label}: the key changed only {d:.1}% of pixels"
            );
        }
    }
    ours
}

/// Pixels of exactly colour `c` (a checker square's interior under LINEAR + REPLACE keeps
/// the texel's value exactly).
fn count_colour(p: &Picture, c: [u8; 3]) -> usize {
    p.rgba.chunks_exact(4).filter(|q| q[..3] == c).count()
}

#[test]
fn tex_cubemap_matches_mesa() {
    let ours = check_program("tex_cubemap", 300, 5.0);
    // NORMAL_MAP on front-facing surfaces: eye-space normals point at the viewer, so +Z and
    // the four side faces show up, −Z (normals pointing away) cannot.
    let face_colour: [[u8; 3]; 6] = [
        [220, 40, 40],
        [40, 200, 60],
        [50, 80, 230],
        [230, 210, 40],
        [200, 60, 210],
        [40, 200, 210],
    ];
    let counts: Vec<usize> = face_colour
        .iter()
        .map(|c| count_colour(&ours[1], *c))
        .collect();
    println!("tex_cubemap normal map: pixels per face colour +X…−Z {counts:?}");
    for (f, n) in counts.iter().enumerate().take(5) {
        assert!(*n >= 50, "normal map: face {f} shows in only {n} pixels");
    }
    assert!(
        counts[5] * 20 < counts[4],
        "normal map: −Z shows about as much as +Z"
    );
}

#[test]
fn tex_texgen_matches_mesa() {
    check_program("tex_texgen", 300, 3.0);
}

#[test]
fn tex_spheremap_matches_mesa() {
    check_program("tex_spheremap", 300, 5.0);
}

#[test]
fn tex_dynamic_matches_mesa() {
    check_program("tex_dynamic", 300, 3.0);
}

#[test]
fn tex_multi_matches_mesa() {
    check_program("tex_multi", 300, 5.0);
}

/// `cc prog.c -I include -L<dir> -lglut -lGLU -lGL -lm` builds every program unchanged, and
/// each is a textbook GLUT program (reshape, display and keyboard callbacks).
#[test]
fn texture_programs_build_unchanged() {
    for (prog, ..) in PROGRAMS {
        assert_classic_source(
            prog,
            &["#include <GL/glut.h>", "gluPerspective", "glutReshapeFunc(reshape)", "glutDisplayFunc(display)", "glutKeyboardFunc(keyboard)", "glutMainLoop()"],
        );
    }
}
