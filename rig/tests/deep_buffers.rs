//! 16-bit and float OSMesa buffers against Mesa: `rig/tests/c/osm_deep.c` (a lit strip,
//! alpha and additive blending, a clear colour outside [0, 1], a texture, a colour mask and
//! glAccum, 64×64) for every layout × GL_UNSIGNED_SHORT / GL_FLOAT, on glemu and on Mesa's
//! libOSMesa (llvmpipe), compared value by value — the client buffer as OSMesa left it after
//! glFinish, and glReadPixels(GL_RGBA, GL_FLOAT).
//!
//! One binary, built against our headers and linked to the soname libOSMesa.so.8, runs on
//! Mesa with LD_LIBRARY_PATH removed (the loader finds Debian's library) and on glemu with
//! LD_LIBRARY_PATH = target/<profile>/glemu-lib; GL_RENDERER proves which (llvmpipe / glemu).
//!
//! The reference for each case, and why (tests/README.md, "16-bit and float buffers"):
//! - BGRA and ARGB: Mesa 22.3 writes these types in RGBA order whatever the layout (its
//!   `osmesa_choose_format` maps them to R16G16B16A16 / R32G32B32A32); glemu writes the order
//!   the layout names. Mesa's buffer is read in RGBA order, and the test checks that it is
//!   byte for byte its RGBA buffer, so the reference is what it claims to be.
//! - RGB with GL_UNSIGNED_SHORT: llvmpipe's R16G16B16 target renders wrongly; the reference is
//!   Mesa's RGBA buffer's RGB. BGR: Mesa refuses it (checked); the reference is Mesa's RGB
//!   (float) or RGBA (16-bit) buffer.
//! - glemu runs with GLEMU_ACCUM=mesa (Mesa's SNORM16 accumulation arithmetic; glemu's default
//!   float accumulation does not wrap where Mesa's does, so the accumulated rectangle differs
//!   by design); a second run in the default mode is compared outside that rectangle.
//!
//! Tolerances (the largest differences measured, 2026-12-24):
//! - 16-bit: 2/65535 per channel — float rounding of lighting, interpolation and the SNORM16
//!   accumulation between two single-precision pipelines moves a value by at most 2 steps of
//!   16 bits (measured: 2);
//! - float: 1.6e-6 absolute — the same rounding without a 16-bit quantisation (measured
//!   1.55e-6, in the specular highlight).

use glemu_rig::impls::{self, run_with_timeout};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

const W: usize = 64;
const H: usize = 64;
const U16_TOL: f64 = 2.0 / 65535.0;
const F32_TOL: f64 = 1.6e-6;
/// The accumulation rectangle of osm_deep.c (glScissor(16, 4, 32, 20)).
const ACCUM_RECT: (usize, usize, usize, usize) = (16, 4, 48, 24);

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Ty {
    U16,
    F32,
}

impl Ty {
    fn arg(self) -> &'static str {
        match self {
            Ty::U16 => "u16",
            Ty::F32 => "f32",
        }
    }
    fn size(self) -> usize {
        match self {
            Ty::U16 => 2,
            Ty::F32 => 4,
        }
    }
    fn tol(self) -> f64 {
        match self {
            Ty::U16 => U16_TOL,
            Ty::F32 => F32_TOL,
        }
    }
}

/// Memory channel k holds RGBA channel order[k].
fn order(layout: &str) -> &'static [usize] {
    match layout {
        "RGBA" => &[0, 1, 2, 3],
        "BGRA" => &[2, 1, 0, 3],
        "ARGB" => &[3, 0, 1, 2],
        "RGB" => &[0, 1, 2],
        "BGR" => &[2, 1, 0],
        _ => unreachable!(),
    }
}

/// Built once per test process (both tests run it; rebuilding under a running binary fails).
fn binary() -> PathBuf {
    static BIN: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BIN.get_or_init(build).clone()
}

fn build() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile = impls::profile_dir(&exe);
    let lib = impls::glemu_lib_dir(&profile).expect("glemu-lib");
    let dir = impls::target_dir(&exe).join("deep-buffers");
    std::fs::create_dir_all(&dir).unwrap();
    let bin = dir.join(format!("osm_deep.{}", std::process::id()));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-std=c89", "-pedantic", "-Wall", "-Wextra", "-Werror"])
        .arg(format!("-I{}", root.join("../include").display()))
        .arg(root.join("tests/c/osm_deep.c"))
        .arg(format!("-L{}", lib.display()))
        .args(["-l:libOSMesa.so.8", "-lm", "-o"])
        .arg(&bin)
        .output()
        .expect("cc runs (apt-get install build-essential)");
    assert!(out.status.success(), "building osm_deep.c: {}", String::from_utf8_lossy(&out.stderr));
    bin
}

/// What one run left: the client buffer as RGBA values (alpha None for 3-channel layouts),
/// the float read-back, and stderr.
struct Run {
    client: Vec<[Option<f64>; 4]>,
    back: Vec<[f64; 4]>,
}

enum Lib {
    Mesa,
    Glemu { accum: &'static str },
}

/// Runs `bin layout ty`; `read_as` is the layout its client buffer is decoded with. None
/// when OSMesaMakeCurrent refused the buffer (exit 3).
fn run(bin: &Path, lib: &Lib, layout: &str, ty: Ty, read_as: &str) -> Option<Run> {
    let who = match lib {
        Lib::Mesa => "mesa",
        Lib::Glemu { accum } => accum,
    };
    let out_file = bin.with_extension(format!("{layout}-{}.{who}", ty.arg()));
    let mut cmd = Command::new(bin);
    cmd.args([layout, ty.arg()]).arg(&out_file);
    for k in ["LD_LIBRARY_PATH", "LD_PRELOAD", "GALLIUM_DRIVER", "GLEMU_ACCUM"] {
        cmd.env_remove(k);
    }
    let exe = std::env::current_exe().unwrap();
    match lib {
        Lib::Mesa => {
            cmd.env("GALLIUM_DRIVER", "llvmpipe");
        }
        Lib::Glemu { accum } => {
            cmd.env("LD_LIBRARY_PATH", impls::glemu_lib_dir(&impls::profile_dir(&exe)).unwrap()).env("GLEMU_ACCUM", accum);
        }
    }
    let o = run_with_timeout(cmd, Duration::from_secs(60)).expect("osm_deep runs");
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    if o.status.code() == Some(3) {
        return None;
    }
    assert!(o.status.success(), "osm_deep {layout} {}: {}\n{stderr}", ty.arg(), o.status);
    let renderer = stderr.lines().find_map(|l| l.strip_prefix("renderer: ")).unwrap_or("");
    match lib {
        Lib::Mesa => assert!(renderer.contains("llvmpipe") && !renderer.contains("glemu"), "the reference must be Mesa's llvmpipe: {renderer:?}"),
        Lib::Glemu { .. } => assert!(renderer.contains("glemu"), "{renderer:?}"),
    }
    let data = std::fs::read(&out_file).unwrap();
    let _ = std::fs::remove_file(&out_file);
    let ord = order(read_as);
    let bpp = ord.len() * ty.size();
    assert_eq!(data.len(), W * H * (bpp + 16), "osm_deep's output size");
    let (buf, back) = data.split_at(W * H * bpp);
    let chan = |b: &[u8]| match ty {
        Ty::U16 => u16::from_ne_bytes([b[0], b[1]]) as f64 / 65535.0,
        Ty::F32 => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as f64,
    };
    let client = buf
        .chunks_exact(bpp)
        .map(|p| {
            let mut v = [None; 4];
            for (k, c) in p.chunks_exact(ty.size()).enumerate() {
                v[ord[k]] = Some(chan(c));
            }
            v
        })
        .collect();
    let back = back
        .chunks_exact(16)
        .map(|p| std::array::from_fn(|c| f32::from_ne_bytes(p[4 * c..4 * c + 4].try_into().unwrap()) as f64))
        .collect();
    Some(Run { client, back })
}

/// Largest difference over the channels both hold, and where; `skip` leaves pixels out.
fn worst(a: &Run, b: &Run, skip: impl Fn(usize, usize) -> bool) -> (f64, String) {
    let mut w = (0.0, String::new());
    for (i, (p, q)) in a.client.iter().zip(&b.client).enumerate() {
        let (x, y) = (i % W, i / W);
        if skip(x, y) {
            continue;
        }
        for c in 0..4 {
            if let (Some(u), Some(v)) = (p[c], q[c]) {
                let d = (u - v).abs();
                if d > w.0 || d.is_nan() {
                    w = (d, format!("client ({x},{y}) channel {c}: {u} vs {v}"));
                }
            }
        }
        // Alpha is read back only where both buffers hold it (a 3-channel one reads 1).
        let n = if p[3].is_some() && q[3].is_some() { 4 } else { 3 };
        for c in 0..n {
            let d = (a.back[i][c] - b.back[i][c]).abs();
            if d > w.0 || d.is_nan() {
                w = (d, format!("glReadPixels ({x},{y}) channel {c}: {} vs {}", a.back[i][c], b.back[i][c]));
            }
        }
    }
    w
}

fn in_accum(x: usize, y: usize) -> bool {
    let (x0, y0, x1, y1) = ACCUM_RECT;
    (x0..x1).contains(&x) && (y0..y1).contains(&y)
}

fn check(ty: Ty) {
    let bin = binary();
    let mesa = |layout: &str, read_as: &str| run(&bin, &Lib::Mesa, layout, ty, read_as);
    let rgba = mesa("RGBA", "RGBA").expect("Mesa takes RGBA");
    // The reference holds what the scene puts beyond 8 bits (else this proves little): values
    // between the 8-bit steps, and for float values outside [0, 1].
    let fine = rgba.client.iter().flatten().flatten().filter(|v| ((*v * 255.0) - (*v * 255.0).round()).abs() > 0.01).count();
    assert!(fine > 1000, "Mesa's {ty:?} buffer holds only {fine} values between 8-bit steps");
    let beyond = rgba.client.iter().flatten().flatten().filter(|v| !(0.0..=1.0).contains(*v)).count();
    assert_eq!(beyond > 0, ty == Ty::F32, "values outside [0, 1] in Mesa's {ty:?} buffer: {beyond}");
    assert!(mesa("BGR", "BGR").is_none(), "Mesa 22.3 refuses OSMESA_BGR");
    let rgb = mesa("RGB", "RGB").expect("Mesa takes RGB");
    for layout in ["BGRA", "ARGB"] {
        let m = mesa(layout, "RGBA").expect("Mesa takes the layout");
        assert!(m.client == rgba.client, "Mesa's {layout} {ty:?} buffer is its RGBA buffer (RGBA order)");
    }
    let mut report = Vec::new();
    for layout in ["RGBA", "BGRA", "ARGB", "RGB", "BGR"] {
        let reference = match (layout, ty) {
            ("RGB", Ty::F32) | ("BGR", Ty::F32) => &rgb,
            _ => &rgba,
        };
        let ours = run(&bin, &Lib::Glemu { accum: "mesa" }, layout, ty, layout).expect("glemu takes every layout");
        let (d, at) = worst(&ours, reference, |_, _| false);
        report.push(format!("{layout}/{ty:?}: max {:.3e} ({:.2}/65535) at {at}", d, d * 65535.0));
        assert!(d <= ty.tol(), "{layout} {ty:?} against Mesa: {d:e} > {:e} at {at}", ty.tol());
        let float_accum = run(&bin, &Lib::Glemu { accum: "float" }, layout, ty, layout).unwrap();
        let (d, at) = worst(&float_accum, reference, in_accum);
        assert!(d <= ty.tol(), "{layout} {ty:?}, float accumulation, outside the accumulated rectangle: {d:e} at {at}");
    }
    println!("{}", report.join("\n"));
}

#[test]
fn sixteen_bit_buffers_match_mesa() {
    check(Ty::U16);
}

#[test]
fn float_buffers_match_mesa() {
    check(Ty::F32);
}
