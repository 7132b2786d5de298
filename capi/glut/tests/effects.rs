//! The seed's multi-pass effects as classic GLUT programs (examples/glut/): antialiasing by a
//! jittered frustum and by a jittered ortho, motion blur, a decaying trail, depth of field,
//! projected planar shadows and soft shadows. Each is built as a user builds it
//! (`cc prog.c -I include -L<dir> -lglut -lGLU -lGL -lm`), run headless with this crate's
//! libglut.so.3 over glemu and — the very same binary and libglut — over Mesa's libOSMesa
//! (llvmpipe), and the two pictures must meet the project's goal: ≥ 99.9 % of pixels within
//! ±2/255 on every channel, mean ≤ 0.25/255. `-- --nocapture` prints the figures.
//!
//! Tolerances and their reasons:
//! - ±2 LSB / 0.1 %: lighting and interpolation in two single-precision pipelines round
//!   differently by one LSB; an edge pixel's coverage can flip on such a difference.
//! - The accumulation buffer: Mesa's is RGBA SNORM16 and truncates every ACCUM toward zero
//!   (up to 1/32767 per pass), glemu's default keeps f32 and rounds once at RETURN. With n
//!   passes Mesa's average ends up to n/32767·255 LSB low (0.5 LSB at 64 passes), so a pixel
//!   near a rounding boundary differs by 1 and the mean grows with n (measured: 0.16/255 for
//!   soft_shadows at 64 passes). Every sum here stays within [−1, 1], where both agree to ±1;
//!   the 64-pass soft-shadow run is also made with `GLEMU_ACCUM=mesa` (Mesa's arithmetic),
//!   which must then come much closer (mean ≤ 0.02/255).
//!
//! Library folders and runs are as in tests/programs.rs (target/glut-effects/{glemu,mesa}-lib);
//! a failed comparison writes target/glut-effects/<label>-vs-llvmpipe.png
//! = "glemu | llvmpipe | difference ×16".

mod harness;

/// This file's folder under target/ (libraries, binaries, pictures).
const OUT_SUBDIR: &str = "glut-effects";

use glemu_rig::compare::compare;
use glemu_rig::picture::Picture;
use harness::*;
use std::process::Command;

/// Renders `prog args` on both and checks the goal; returns (glemu, llvmpipe) pictures.
/// The programs of this file.
const EFFECTS: [&str; 7] = [
    "aa_frustum",
    "aa_ortho",
    "motion_blur",
    "trail",
    "dof",
    "shadows",
    "soft_shadows",
];

/// Renders `prog args` on both and checks the goal; returns the pictures and glemu's run.
fn compare_program(prog: &str, args: &[&str], label: &str) -> (Picture, Picture, Run) {
    let (mesa, _) = must(render(prog, args, Lib::Llvmpipe, &[], label));
    let (ours, run) = must(render(prog, args, Lib::Glemu, &[], label));
    check_pair(label, &ours, &mesa);
    (ours, mesa, run)
}

/// The averaging must be visible: `multi` differs from the single pass `single` in a
/// range of pixels typical of the effect, and has more colours.
fn assert_effect(label: &str, single: &Picture, multi: &Picture, pct: (f64, f64)) {
    let c = changed_pct(single, multi);
    let (k1, kn) = (colours(single), colours(multi));
    println!("{label}: {c:.1}% of pixels changed by the passes; colours {k1} → {kn}");
    assert!(
        c >= pct.0 && c <= pct.1,
        "{label}: {c:.1}% of pixels changed, expected {}–{}%",
        pct.0,
        pct.1
    );
    assert!(
        kn > k1,
        "{label}: the average has no more colours ({kn}) than one pass ({k1})"
    );
}

// ---------------------------------------------------------------------------------------------

/// jitter.h's patterns are generated; tools/jitter_quality.c (which includes it) prints their
/// quality, and the rows quoted in jitter.h's comment must be exactly what it prints. Every
/// set is centred (mean 0), stays within the pixel but for a documented sliver, and the
/// rotated grids have evenly spaced projections.
#[test]
fn jitter_patterns_have_the_documented_quality() {
    let tool = out_dir().join("bin").join("jitter_quality");
    std::fs::create_dir_all(tool.parent().unwrap()).unwrap();
    must(run_tool(
        Command::new(cc())
            .args(CFLAGS)
            .arg("-O2")
            .arg(format!("-I{}", repo_root().join("examples/glut").display()))
            .arg(repo_root().join("tools/jitter_quality.c"))
            .args(["-lm", "-o"])
            .arg(&tool),
        "building tools/jitter_quality.c",
    ));
    let out = Command::new(&tool).output().expect("run jitter_quality");
    assert!(out.status.success());
    let printed = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<Vec<String>> = printed
        .lines()
        .filter(|l| l.starts_with("JITTER_TABLE"))
        .map(|l| l.split_whitespace().map(String::from).collect())
        .collect();
    // Every n of 2..66 for R2 and Halton, the squares 4..64 for the grid.
    assert_eq!(rows.len(), 65 + 65 + 7, "rows printed:\n{printed}");
    for r in &rows {
        let (n, gap, ext): (usize, f64, f64) = (
            r[2].parse().unwrap(),
            r[5].parse().unwrap(),
            r[6].parse().unwrap(),
        );
        assert!(ext <= 0.53, "{r:?}: a sample far outside the pixel");
        if r[1] == "grid" {
            assert!(
                gap == 1.0,
                "{r:?}: the rotated grid's projections are not even"
            );
            let dstar: f64 = r[3].parse().unwrap();
            assert!(dstar * n as f64 <= 3.0, "{r:?}: grid discrepancy above 3/n");
        }
    }
    let mean: f64 = printed
        .lines()
        .find_map(|l| l.strip_prefix("max |mean| "))
        .expect("mean line")
        .parse()
        .unwrap();
    assert!(mean < 1e-6, "a jitter set is not centred: |mean| {mean}");
    let header = std::fs::read_to_string(repo_root().join("examples/glut/jitter.h")).unwrap();
    let quoted: Vec<Vec<String>> = header
        .lines()
        .filter_map(|l| l.trim_start_matches(" * ").strip_prefix("JITTER_TABLE "))
        .filter(|l| !l.starts_with("pattern"))
        .map(|l| {
            std::iter::once("JITTER_TABLE".to_string())
                .chain(l.split_whitespace().map(String::from))
                .collect()
        })
        .collect();
    assert!(quoted.len() >= 15, "jitter.h quotes {} rows", quoted.len());
    for q in &quoted {
        assert!(
            rows.contains(q),
            "jitter.h documents {q:?}, the tool prints otherwise"
        );
    }
}

#[test]
fn aa_frustum_matches_mesa() {
    let (one, ..) = compare_program("aa_frustum", &["1"], "aa_frustum-1");
    for n in ["8", "16", "66"] {
        let (ours, ..) = compare_program("aa_frustum", &[n], &format!("aa_frustum-{n}"));
        assert_effect(&format!("aa_frustum-{n}"), &one, &ours, (2.0, 25.0));
    }
}

#[test]
fn aa_ortho_matches_mesa() {
    let (one, ..) = compare_program("aa_ortho", &["1"], "aa_ortho-1");
    for n in ["4", "16", "32"] {
        let (ours, ..) = compare_program("aa_ortho", &[n], &format!("aa_ortho-{n}"));
        assert_effect(&format!("aa_ortho-{n}"), &one, &ours, (2.0, 25.0));
    }
}

#[test]
fn motion_blur_matches_mesa() {
    let (one, ..) = compare_program("motion_blur", &["1"], "motion_blur-1");
    let (ours, ..) = compare_program("motion_blur", &["12"], "motion_blur-12");
    assert_effect("motion_blur-12", &one, &ours, (5.0, 40.0));
}

/// The trail lives in the accumulation buffer across frames (MULT, ADD, RETURN, LOAD each
/// frame): every one of 12 frames must meet the goal, and the trail must grow.
#[test]
fn trail_matches_mesa_frame_by_frame() {
    const FRAMES: usize = 12;
    let mut pictures = Vec::new();
    for lib in [Lib::Llvmpipe, Lib::Glemu] {
        let name = |k: usize| picture_path(&format!("trail-{}-{k}", lib.name()));
        for k in 0..=FRAMES {
            let _ = std::fs::remove_file(name(k));
        }
        let pattern = picture_path(&format!("trail-{}-%d", lib.name()));
        let env = [
            ("GLEMU_GLUT_OUT", pattern.display().to_string()),
            ("GLEMU_GLUT_FRAMES", FRAMES.to_string()),
        ];
        let r = must(run("trail", &[], lib, &env));
        assert!(
            r.stderr.contains(&format!("trail: frame {}", FRAMES - 1)),
            "{}",
            r.stderr
        );
        let frames: Vec<Picture> = (0..FRAMES)
            .map(|k| must(Picture::load_png(&name(k))))
            .collect();
        assert!(
            !name(FRAMES).exists(),
            "{}: more frames than asked",
            lib.name()
        );
        pictures.push(frames);
    }
    let (mesa, ours) = (&pictures[0], &pictures[1]);
    for k in 0..FRAMES {
        check_pair(&format!("trail frame {k}"), &ours[k], &mesa[k]);
    }
    let lit = |p: &Picture| {
        p.rgba
            .chunks_exact(4)
            .filter(|q| q[..3] != [0, 0, 0])
            .count()
    };
    let (first, last) = (lit(&ours[0]), lit(&ours[FRAMES - 1]));
    println!(
        "trail: {first} lit pixels in frame 0, {last} in frame {}",
        FRAMES - 1
    );
    assert!(
        last > 3 * first,
        "the trail does not build up: {first} → {last} lit pixels"
    );
}

#[test]
fn depth_of_field_matches_mesa() {
    let (one, ..) = compare_program("dof", &["1"], "dof-1");
    for n in ["8", "24"] {
        let (ours, ..) = compare_program("dof", &[n], &format!("dof-{n}"));
        assert_effect(&format!("dof-{n}"), &one, &ours, (5.0, 60.0));
    }
}

/// Planar shadows on two general planes, stencilled so each pixel darkens once (a stencil or
/// blending difference would show against llvmpipe); the window must have 8 stencil bits,
/// and moving the light (key L, second frame) must move the shadows.
#[test]
fn planar_shadows_match_mesa() {
    let (ours, _, r) = compare_program("shadows", &[], "shadows");
    assert!(r.stderr.contains("stencil bits 8"), "{}", r.stderr);
    // Moving the light (key L) moves the shadows: the pictures differ.
    let env = [
        (
            "GLEMU_GLUT_OUT",
            picture_path("shadows-moved-%d").display().to_string(),
        ),
        ("GLEMU_GLUT_KEYS", "L".to_string()),
    ];
    must(run("shadows", &[], Lib::Glemu, &env));
    let moved = must(Picture::load_png(&picture_path("shadows-moved-1")));
    let c = changed_pct(&ours, &moved);
    println!("shadows: moving the light changes {c:.1}% of pixels");
    assert!(c > 2.0, "moving the light changed only {c:.1}%");
}

#[test]
fn soft_shadows_match_mesa() {
    let (one, ..) = compare_program("soft_shadows", &["1"], "soft_shadows-1");
    let (ours, ..) = compare_program("soft_shadows", &["16"], "soft_shadows-16");
    assert_effect("soft_shadows-16", &one, &ours, (2.0, 40.0));
    // 64 passes: float mode within the goal; Mesa mode reproduces Mesa's truncations.
    let (_, mesa, _) = compare_program("soft_shadows", &["64"], "soft_shadows-64");
    let (same, _) = must(render(
        "soft_shadows",
        &["64"],
        Lib::Glemu,
        &[("GLEMU_ACCUM", "mesa")],
        "soft_shadows-64-accum-mesa",
    ));
    let d = compare(&same, &mesa).unwrap();
    println!(
        "soft_shadows-64 (GLEMU_ACCUM=mesa): glemu vs llvmpipe: {}",
        figures(&d)
    );
    assert!(
        d.within2_pct >= GOAL_WITHIN2_PCT && d.mean_abs <= 0.02,
        "{}",
        figures(&d)
    );
}

/// The classic-program claim: textbook GLUT programs — GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM |
/// GLUT_DEPTH, reshape, display and keyboard callbacks — build with the plain command and no
/// source change, and their keyboard works: space cycles aa_frustum's pattern (16 passes:
/// auto = grid, grid, R2), Esc exits 0 after the frames before it were written.
#[test]
fn classic_programs_build_unchanged_and_take_keys() {
    for prog in EFFECTS {
        assert_classic_source(
            prog,
            &["GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH", "glutReshapeFunc(reshape)", "glutDisplayFunc(display)", "glutKeyboardFunc(keyboard)", "glutMainLoop()"],
        );
    }
    let mut frames_by_lib = Vec::new();
    for lib in [Lib::Llvmpipe, Lib::Glemu] {
        let name = |k: usize| picture_path(&format!("keys-aa_frustum-{}-{k}", lib.name()));
        for k in 0..6 {
            let _ = std::fs::remove_file(name(k));
        }
        let env = [
            (
                "GLEMU_GLUT_OUT",
                picture_path(&format!("keys-aa_frustum-{}-%d", lib.name()))
                    .display()
                    .to_string(),
            ),
            ("GLEMU_GLUT_KEYS", "space | space | esc".to_string()),
            ("GLEMU_GLUT_FRAMES", "6".to_string()),
        ];
        let r = must(run_plain("aa_frustum", &["16"], lib, &env));
        for p in ["auto", "grid", "r2"] {
            let line = format!("aa_frustum: 16 passes, pattern {p}");
            assert!(
                r.stderr.lines().any(|l| l == line),
                "{}: no {line:?}:\n{}",
                lib.name(),
                r.stderr
            );
        }
        let frames: Vec<Picture> = (0..3).map(|k| must(Picture::load_png(&name(k)))).collect();
        assert!(!name(3).exists(), "{}: a frame after Esc", lib.name());
        assert!(
            compare(&frames[0], &frames[1]).unwrap().identical(),
            "auto and grid are one pattern at 16"
        );
        assert!(
            !compare(&frames[0], &frames[2]).unwrap().identical(),
            "{}: R2 gave the grid's picture",
            lib.name()
        );
        frames_by_lib.push(frames);
    }
    for (k, (ours, mesa)) in frames_by_lib[1].iter().zip(&frames_by_lib[0]).enumerate() {
        check_pair(&format!("keys aa_frustum frame {k}"), ours, mesa);
    }
}
