//! The accumulation buffer against Mesa: scene `accum_ops` (rig/src/scenes/accum.rs: 16 bands,
//! each a sequence of glAccum ops over all 256 values of every channel, overflow included)
//! rendered by Mesa llvmpipe and softpipe and by glemu in both accumulation modes, every
//! context with `--accum-bits 16`.
//!
//! - glemu with GLEMU_ACCUM=mesa must equal llvmpipe bit for bit (no tolerance): Mesa mode
//!   reproduces Mesa's SNORM16 arithmetic exactly. llvmpipe and softpipe must agree too
//!   (glAccum is Mesa's common code), or the reference itself would be in doubt.
//! - glemu in float mode differs exactly where Mesa loses information; the test pins where and
//!   how much (see `FLOAT_BANDS`), and that LOAD 1 + ACCUM 1 of 255 gives 255 in float mode
//!   where Mesa wraps to 0.
//!
//! Pictures: target/conformance/frames/accum_ops-<impl>.png.

use glemu_rig::compare::compare;
use glemu_rig::impls::{self, Impl, RenderJob, Rendered};
use glemu_rig::picture::Picture;
use glemu_rig::scenes::accum::{band_rows, column_color, BANDS, SEQUENCES};
use std::path::{Path, PathBuf};

const RENDER: &str = env!("CARGO_BIN_EXE_glemu-render");
const SIZE: u32 = 256;

fn render(imp: Impl, mode: Option<&str>) -> Rendered {
    let tag = mode.map_or(String::new(), |m| format!("-{m}"));
    let out: PathBuf =
        impls::target_dir(Path::new(RENDER)).join("conformance").join("frames").join(format!("accum_ops-{}{tag}.png", imp.name()));
    let mut job = RenderJob::new("accum_ops", SIZE, SIZE, out);
    job.accum_bits = 16;
    if let Some(m) = mode {
        job.env.push(("GLEMU_ACCUM".into(), m.into()));
    }
    let r = impls::render(imp, Path::new(RENDER), &job).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.renderer.contains(imp.renderer_tag()), "{}: GL_RENDERER {:?}", imp.name(), r.renderer);
    if imp != Impl::Glemu {
        assert!(r.version.contains("Mesa") && !r.renderer.contains("glemu"), "not Mesa: {} / {}", r.renderer, r.version);
    }
    r
}

/// Largest channel difference inside band `k`.
fn band_max(a: &Picture, b: &Picture, k: usize) -> u8 {
    let (y0, y1) = band_rows(k, SIZE as i32);
    let mut m = 0;
    for gy in y0..y1 {
        let y = SIZE - 1 - gy as u32;
        for x in 0..SIZE {
            let (p, q) = (a.pixel(x, y), b.pixel(x, y));
            for c in 0..4 {
                m = m.max(p[c].abs_diff(q[c]));
            }
        }
    }
    m
}

/// Float mode vs Mesa, band by band: the largest difference allowed, and why.
/// 0 / 1 where both compute the same value and only Mesa's truncation to 1/32767 per step can
/// move a rounding by one LSB; `None` where Mesa's result is an artefact of its 16-bit storage
/// (wrap-around or a dropped huge value) and float mode keeps the mathematically right value.
const FLOAT_BANDS: [(Option<u8>, &str); BANDS] = [
    (Some(1), "LOAD 1, RETURN 1: one truncation"),
    (None, "LOAD 1 + ACCUM 1 = 2c: Mesa wraps every c > 0.5"),
    (Some(1), "8 × ACCUM 1/8: 8 truncations"),
    (Some(1), "LOAD/MULT/ADD truncations"),
    (None, "blue: ClearAccum 1 + ACCUM 0.3 wraps in Mesa (alpha −1 + 0.3c and red 16383/32767 agree)"),
    (None, "LOAD 1.22: Mesa wraps c > 0.82"),
    (Some(1), "LOAD −0.7, RETURN −1.2"),
    (None, "ClearAccum 0.9 + ADD 0.5 = 1.4 wraps in Mesa"),
    (None, "MULT 3 wraps in Mesa"),
    (Some(1), "colour mask"),
    (Some(1), "LOAD 1, ACCUM −1.5, MULT −0.9"),
    (Some(1), "32 × ACCUM 1/32: 32 truncations toward zero (up to 32/32767 low)"),
    (None, "LOAD 2 wraps in Mesa"),
    (None, "ADD 1e6 is dropped by Mesa (s16 of 3.3e10 = 0)"),
    (Some(1), "RETURN then ACCUM of what it wrote"),
    (None, "MULT −1 of ClearAccum −1 = 32768 wraps to −32768 in Mesa"),
];

#[test]
fn mesa_mode_is_bit_exact_and_float_mode_differs_only_where_mesa_wraps() {
    assert_eq!(SEQUENCES.len(), BANDS);
    let llvm = render(Impl::Llvmpipe, None);
    let soft = render(Impl::Softpipe, None);
    let d = compare(&llvm.picture, &soft.picture).unwrap();
    assert!(d.identical(), "llvmpipe and softpipe disagree on glAccum: {d:?}");

    let mesa_mode = render(Impl::Glemu, Some("mesa"));
    let d = compare(&mesa_mode.picture, &llvm.picture).unwrap();
    let per_band: Vec<u8> = (0..BANDS).map(|k| band_max(&mesa_mode.picture, &llvm.picture, k)).collect();
    assert!(d.identical(), "glemu GLEMU_ACCUM=mesa vs llvmpipe: {d:?}; max per band {per_band:?}");

    let float = render(Impl::Glemu, Some("float"));
    let mut table = String::from("| band | float vs llvmpipe max | allowed | why |\n|---|---|---|---|\n");
    let mut bad = Vec::new();
    for (k, (allowed, why)) in FLOAT_BANDS.iter().enumerate() {
        let m = band_max(&float.picture, &llvm.picture, k);
        table += &format!("| {k} | {m} | {} | {why} |\n", allowed.map_or("any".into(), |a| a.to_string()));
        match allowed {
            Some(a) if m > *a => bad.push(k),
            None if m < 16 => bad.push(k), // a wrap-around band must really differ
            _ => {}
        }
    }
    println!("{table}");
    assert!(bad.is_empty(), "float-mode bands outside their expectation: {bad:?}\n{table}");

    // Band 1, LOAD 1 + ACCUM 1: a channel holding 255 returns 255 in float mode, 0 in Mesa.
    let (y0, _) = band_rows(1, SIZE as i32);
    let y = SIZE - 1 - y0 as u32;
    let mut seen = 0;
    for x in 0..SIZE {
        let c = column_color(x as i32, 1);
        for (ch, &v) in c.iter().enumerate() {
            if v == 255 {
                assert_eq!(llvm.picture.pixel(x, y)[ch], 0, "Mesa wraps ({x}, channel {ch})");
                assert_eq!(mesa_mode.picture.pixel(x, y)[ch], 0);
                assert_eq!(float.picture.pixel(x, y)[ch], 255, "float keeps 2.0 → 255");
                seen += 1;
            }
        }
    }
    assert_eq!(seen, 4, "one 255 per channel in the band");
}
