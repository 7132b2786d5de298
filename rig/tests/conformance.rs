//! Conformance: every scene rendered by glemu, llvmpipe and softpipe at 256×256 through the same
//! `glemu-render` program; glemu is held to the accuracy goal against llvmpipe, and
//! llvmpipe-vs-softpipe is printed beside it as Mesa's own noise floor.
//!
//! Pictures: target/conformance/frames/<scene>-<impl>.png; on a failed comparison also
//! target/conformance/<scene>-<reference>.png = "glemu | llvmpipe | difference ×16";
//! a per-scene figure table in target/conformance/<scene>.md.
//! Run with `cargo test -p glemu-rig --test conformance -- --nocapture` to see the tables.
//!
//! The glemu comparisons need target/<profile>/(deps/)libOSMesa.so from package glemu-osmesa
//! (a dev-dependency, so `cargo test -p glemu-rig` builds it). If it is missing they fail.

use glemu_rig::compare::{compare, write_side_by_side, Diff, TABLE_HEADER};
use glemu_rig::impls::{self, Impl, RenderJob, Rendered};
use glemu_rig::scenes::{self, SOFTPIPE_REFERENCE};
use std::path::{Path, PathBuf};

const RENDER: &str = env!("CARGO_BIN_EXE_glemu-render");
const SIZE: u32 = 256;

/// The accuracy goal: ≥ 99.9 % of pixels within ±2/255 on every channel against
/// llvmpipe, and mean absolute difference ≤ 0.25/255. Both llvmpipe and glemu snap vertices to
/// 8 sub-pixel bits, so coverage should agree exactly; ±2 LSB covers float-vs-float rounding of
/// lighting, interpolation and blending between two different single-precision pipelines.
const GOAL_WITHIN2_PCT: f64 = 99.9;
const GOAL_MEAN_ABS: f64 = 0.25;

/// A scene whose reference picture differs from its clear colour in fewer than 5 % of pixels
/// draws (nearly) nothing: the rig or the scene is broken, not glemu.
const MIN_COVERED: f64 = 0.05;

fn out_dir() -> PathBuf {
    impls::target_dir(Path::new(RENDER)).join("conformance")
}

fn render(imp: Impl, scene: &str) -> Result<Rendered, String> {
    render_as(imp, scene, "")
}

/// Renders to frames/<scene>-<impl><tag>.png (tests running at the same time use distinct tags).
fn render_as(imp: Impl, scene: &str, tag: &str) -> Result<Rendered, String> {
    let out = out_dir()
        .join("frames")
        .join(format!("{scene}-{}{tag}.png", imp.name()));
    let r = impls::render(
        imp,
        Path::new(RENDER),
        &RenderJob::new(scene, SIZE, SIZE, out),
    )?;
    if !r.renderer.contains(imp.renderer_tag()) {
        return Err(format!(
            "{} render of {scene}: GL_RENDERER is {:?}, expected it to name {}",
            imp.name(),
            r.renderer,
            imp.renderer_tag()
        ));
    }
    if imp != Impl::Glemu && (r.renderer.contains("glemu") || !r.version.contains("Mesa")) {
        return Err(format!(
            "{} render of {scene} is not Mesa: renderer {:?}, version {:?}",
            imp.name(),
            r.renderer,
            r.version
        ));
    }
    Ok(r)
}

fn must(r: Result<Rendered, String>) -> Rendered {
    r.unwrap_or_else(|e| panic!("{e}"))
}

fn row(pair: &str, d: &Diff) -> String {
    format!("| {pair} | {d} |")
}

fn conformance(scene: &str) {
    let llvm = must(render(Impl::Llvmpipe, scene));
    let soft = must(render(Impl::Softpipe, scene));
    let covered = llvm.picture.covered_fraction();
    assert!(
        covered > MIN_COVERED,
        "{scene}: llvmpipe picture covers only {:.1}% of pixels",
        100.0 * covered
    );
    let mesa = compare(&llvm.picture, &soft.picture).expect("same size");

    let mut table = format!("### {scene} ({SIZE}×{SIZE})\n{TABLE_HEADER}\n");
    let glemu = render(Impl::Glemu, scene);
    let ours = glemu
        .as_ref()
        .map(|g| compare(&g.picture, &llvm.picture).expect("same size"));
    match &ours {
        Ok(d) => table += &format!("{}\n", row("glemu vs llvmpipe", d)),
        Err(_) => table += "| glemu vs llvmpipe | (no glemu render) | | | | |\n",
    }
    table += &format!("{}\n", row("softpipe vs llvmpipe", &mesa));
    println!("{table}");
    std::fs::create_dir_all(out_dir()).ok();
    std::fs::write(out_dir().join(format!("{scene}.md")), &table).ok();

    let d = match ours {
        Ok(d) => d,
        Err(e) => panic!("{e}"),
    };
    let glemu = glemu.expect("rendered");
    let (d, reference, llvm) = match SOFTPIPE_REFERENCE.iter().find(|(s, _)| *s == scene) {
        Some((_, why)) => {
            let vs_soft = compare(&glemu.picture, &soft.picture).expect("same size");
            println!("{}\n(reference: softpipe — {why})\n", row("glemu vs softpipe", &vs_soft));
            (vs_soft, "softpipe", soft)
        }
        None => (d, "llvmpipe", llvm),
    };
    let pass = d.within2_pct >= GOAL_WITHIN2_PCT && d.mean_abs <= GOAL_MEAN_ABS;
    if !pass {
        let path = out_dir().join(format!("{scene}-{reference}.png"));
        write_side_by_side(&glemu.picture, &llvm.picture, &path).expect("write difference picture");
        panic!(
            "{scene}: glemu vs {reference} misses the goal (≥{GOAL_WITHIN2_PCT}% within ±2, mean ≤{GOAL_MEAN_ABS}/255): \
             {:.3}% within ±2, mean {:.4}/255, {} pixels off by >8; see {}",
            d.within2_pct,
            d.mean_abs,
            d.over8,
            path.display()
        );
    }
}

macro_rules! scene_tests {
    ($($name:ident),* $(,)?) => {
        const TESTED: &[&str] = &[$(stringify!($name)),*];
        $( #[test] fn $name() { conformance(stringify!($name)); } )*
    };
}

scene_tests!(
    lit_flat,
    lit_smooth,
    flat_ties,
    spot_twoside,
    clipping,
    lines_points,
    blend_stencil,
    paths_immediate,
    paths_arrays,
    paths_list,
    polygon_modes,
    quad_split,
    quad_split_clipped,
    bitmaps,
    tex_filters,
    tex_env_formats,
    tex_combine,
    texgen_stripes,
    cube_reflect,
    sphere_map,
    cube_normal,
    cube_dynamic,
    mirror_ortho,
    cube_seams,
    cube_seamless,
    irradiance,
    paraboloid,
    color_sum,
    fog_coord,
    point_params,
    point_sprites,
    fbo_chain,
    shadow_map,
    shadow_copy,
    npot_textures,
    lod_bias,
    blend_equations,
);

/// Flat shading gives every fragment the provoking vertex's colour exactly (§2.14.7), as
/// llvmpipe's constant interpolation does: the `flat_ties` triangles, coloured a few ulps
/// from unorm8 rounding ties under a steep perspective, must match llvmpipe byte for byte
/// (no tolerance: coverage is llvmpipe's rule, and the colour is one rounding of the same
/// f32 value). Interpolating c·(1/w) per pixel instead missed 11 464 bytes of 512².
#[test]
fn flat_shading_is_the_provoking_colour_exactly() {
    let llvm = must(render_as(Impl::Llvmpipe, "flat_ties", "-exact"));
    let ours = must(render_as(Impl::Glemu, "flat_ties", "-exact"));
    assert!(llvm.picture.covered_fraction() > 0.3, "the scene draws its triangles");
    let d = compare(&ours.picture, &llvm.picture).expect("same size");
    assert_eq!(d.max, 0, "glemu vs llvmpipe on flat_ties: {d}");
}

#[test]
fn every_scene_has_a_conformance_test() {
    let mut table = scenes::names();
    let mut tested = TESTED.to_vec();
    table.sort();
    tested.sort();
    assert_eq!(table, tested);
}

/// glBegin/glEnd, glDrawElements/glDrawArrays and a display list submit the same vertices, so
/// glemu must produce bit-identical pictures for the three paths (no tolerance).
#[test]
fn paths_give_identical_glemu_pixels() {
    let scenes = ["paths_immediate", "paths_arrays", "paths_list"];
    // Mesa first: if Mesa itself differed between paths, the scenes would not test what they claim.
    let mesa: Vec<_> = scenes
        .iter()
        .map(|s| must(render_as(Impl::Llvmpipe, s, "-paths")).picture)
        .collect();
    for (s, p) in scenes.iter().zip(&mesa).skip(1) {
        let d = compare(&mesa[0], p).unwrap();
        assert!(
            d.identical(),
            "llvmpipe: {s} differs from paths_immediate: {d:?}"
        );
    }
    let ours: Vec<_> = scenes
        .iter()
        .map(|s| must(render_as(Impl::Glemu, s, "-paths")).picture)
        .collect();
    for (s, p) in scenes.iter().zip(&ours).skip(1) {
        let d = compare(&ours[0], p).unwrap();
        assert!(
            d.identical(),
            "glemu: {s} differs from paths_immediate: {d:?}"
        );
    }
}

/// Sanity of the rig itself: the reference really is Mesa, the driver switch works, a render is
/// repeatable, and scenes are distinguishable (flat differs from smooth).
#[test]
fn rig_sanity_reference_is_mesa() {
    let a = must(render_as(Impl::Llvmpipe, "lit_smooth", "-sanity1"));
    let b = must(render_as(Impl::Llvmpipe, "lit_smooth", "-sanity2"));
    assert!(
        a.renderer.contains("llvmpipe") && a.version.contains("Mesa"),
        "{} / {}",
        a.renderer,
        a.version
    );
    assert_eq!(
        compare(&a.picture, &b.picture).unwrap().max,
        0,
        "two llvmpipe renders differ"
    );
    let s = must(render_as(Impl::Softpipe, "lit_smooth", "-sanity"));
    assert!(
        s.renderer.contains("softpipe"),
        "GALLIUM_DRIVER=softpipe gave {:?}",
        s.renderer
    );
    let flat = must(render_as(Impl::Llvmpipe, "lit_flat", "-sanity"));
    assert!(
        compare(&a.picture, &flat.picture).unwrap().over8 > 100,
        "flat and smooth look alike"
    );
}
