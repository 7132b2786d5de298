//! glemu-accum-bench: the speed of glAccum(GL_ACCUM) and glAccum(GL_RETURN) in glemu (float
//! and Mesa modes) and in Mesa llvmpipe, side by side, with the machine's streaming bound.
//!
//! usage: glemu-accum-bench [--sizes 512,1024,2048] [--rounds 3] [--frames 20] [--warmup 3]
//!
//! Each measurement is a child process (this program with `--child`, started like
//! glemu-render: Mesa by absolute path without LD_LIBRARY_PATH, glemu through
//! `target/<profile>/glemu-lib`) that makes a `size`² RGBA context with a 16-bit accumulation
//! buffer, fills colour and accumulation buffers with glClear, and times `frames` glAccum
//! calls one by one (after `warmup` untimed ones) with a monotonic clock; both
//! implementations run glAccum synchronously on the calling thread (glemu on its row-band
//! threads as well). The table gives the median and the fastest call of rounds × frames calls,
//! rounds rotating the order of the implementations.
//! "bound" is the time to stream the same bytes with no arithmetic (best of 1 and 2 threads),
//! measured here: ACCUM reads the colour (4 B/px) and reads and writes the
//! accumulation buffer (2 × 16 B/px) = 36 B/px; RETURN reads 16 and writes 4 = 20 B/px.
//! llvmpipe's glAccum is Mesa's single-threaded common code (src/mesa/main/accum.c), so
//! LP_NUM_THREADS does not matter for it; it runs with 2.
//!
//! Build both in release first: cargo build --release -p glemu-osmesa -p glemu-rig

use glemu_rig::impls::{self, Impl};
use std::path::Path;
use std::time::Instant;

struct Variant {
    label: &'static str,
    imp: Impl,
    env: Option<&'static str>,
}

const VARIANTS: [Variant; 3] = [
    Variant { label: "glemu float", imp: Impl::Glemu, env: Some("float") },
    Variant { label: "glemu mesa", imp: Impl::Glemu, env: Some("mesa") },
    Variant { label: "llvmpipe", imp: Impl::Llvmpipe, env: None },
];

/// The ops timed, with the bytes per pixel each moves.
const OPS: [(&str, usize); 2] = [("ACCUM", 36), ("RETURN", 20)];

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// Milliseconds to move the op's bytes over `px` pixels with no arithmetic to speak of, best
/// of 15 on 1 thread and on 2 (bands of 64K pixels taken in turn, as glemu does): ACCUM reads
/// the colour and reads and writes the accumulation buffer in place (36 B/px); RETURN reads
/// the accumulation buffer and writes the colour (20 B/px).
fn bound_ms(px: usize, op: &str) -> f64 {
    let mut acc = vec![1.0f32; 4 * px];
    let mut color = vec![7u32; px];
    let accum = op == "ACCUM";
    let band = |a: &mut [f32], c: &mut [u32]| {
        if accum {
            let sum = c.iter().fold(0u32, |x, &y| x ^ y);
            a.iter_mut().for_each(|x| *x = -*x);
            std::hint::black_box(sum);
        } else {
            for (o, q) in c.iter_mut().zip(a.chunks_exact(4)) {
                *o = q[0].to_bits() ^ q[3].to_bits();
            }
        }
    };
    let mut best = f64::MAX;
    for threads in [1, 2] {
        for _ in 0..15 {
            let t = Instant::now();
            let n = 1 << 16;
            let parts = std::sync::Mutex::new(acc.chunks_mut(4 * n).zip(color.chunks_mut(n)));
            let work = || loop {
                let next = parts.lock().unwrap().next();
                match next {
                    Some((a, c)) => band(a, c),
                    None => break,
                }
            };
            std::thread::scope(|s| {
                if threads == 2 {
                    s.spawn(work);
                }
                work();
            });
            best = best.min(t.elapsed().as_secs_f64() * 1e3);
        }
    }
    std::hint::black_box((&acc, &color));
    best
}

/// `--child LIB SIZE OP FRAMES WARMUP`: time glAccum calls in this process; prints
/// `renderer: …` and `ms: t1,t2,…`.
fn child(args: &[String]) -> Result<(), String> {
    use glemu_rig::gl::{self, Gl};
    use osmesa_sys::{OsMesa, OSMESA_RGBA};
    let [lib, size, op, frames, warmup] = args else { return Err("child arguments".into()) };
    let n: i32 = size.parse().map_err(|_| "size")?;
    let frames: usize = frames.parse().map_err(|_| "frames")?;
    let warmup: usize = warmup.parse().map_err(|_| "warmup")?;
    let (op, value) = match op.as_str() {
        "ACCUM" => (gl::ACCUM, 0.125),
        _ => (gl::RETURN, 1.0),
    };
    let osm = OsMesa::open(Path::new(lib)).map_err(|e| format!("cannot load {lib}: {e:?}"))?;
    let mut color = vec![0u8; n as usize * n as usize * 4];
    // SAFETY: OSMesa and GL calls of the library loaded above; `color` holds the n × n RGBA
    // buffer bound by OSMesaMakeCurrent and outlives the context's use of it.
    unsafe {
        let ctx = (osm.OSMesaCreateContextExt)(OSMESA_RGBA, 0, 0, 16, std::ptr::null_mut());
        if ctx.is_null() || (osm.OSMesaMakeCurrent)(ctx, color.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, n, n) == 0 {
            return Err("context creation failed".into());
        }
        let g = Gl::load_with(|name| {
            let c = std::ffi::CString::new(name).expect("no NUL");
            (osm.OSMesaGetProcAddress)(c.as_ptr()).map_or(std::ptr::null(), |f| f as *const std::ffi::c_void)
        });
        let r = g.GetString(gl::RENDERER);
        let r = if r.is_null() { "(null)".into() } else { std::ffi::CStr::from_ptr(r.cast()).to_string_lossy().into_owned() };
        println!("renderer: {r}");
        g.ClearColor(0.2, 0.4, 0.6, 0.8);
        g.ClearAccum(0.1, 0.2, 0.3, 0.4);
        g.Clear(gl::COLOR_BUFFER_BIT | gl::ACCUM_BUFFER_BIT);
        g.Finish();
        let mut ms = Vec::new();
        for i in 0..warmup + frames {
            let t = Instant::now();
            g.Accum(op, value);
            if i >= warmup {
                ms.push(t.elapsed().as_secs_f64() * 1e3);
            }
        }
        g.Finish();
        if g.GetError() != gl::NO_ERROR {
            return Err("GL error".into());
        }
        println!("ms: {}", ms.iter().map(|t| format!("{t:.4}")).collect::<Vec<_>>().join(","));
    }
    std::mem::forget(osm);
    Ok(())
}

/// Runs one child; returns its renderer and call times.
fn measure(imp: Impl, env: Option<&str>, size: u32, op: &str, frames: usize, warmup: usize) -> Result<(String, Vec<f64>), String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let mut cmd = impls::command(imp, &exe, Some(2))?;
    // `command` put `--lib PATH` first; the child reads it back from there.
    cmd.arg("--child").arg(size.to_string()).arg(op).arg(frames.to_string()).arg(warmup.to_string());
    if let Some(m) = env {
        cmd.env("GLEMU_ACCUM", m);
    }
    let out = cmd.output().map_err(|e| format!("spawn: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    if !out.status.success() {
        return Err(format!("child failed: {text}{}", String::from_utf8_lossy(&out.stderr)));
    }
    let renderer = text.lines().find_map(|l| l.strip_prefix("renderer: ")).unwrap_or_default().to_string();
    let ms = text
        .lines()
        .find_map(|l| l.strip_prefix("ms: "))
        .map(|l| l.split(',').filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_default();
    Ok((renderer, ms))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() == 7 && args[0] == "--lib" && args[2] == "--child" {
        let a = [args[1].clone(), args[3].clone(), args[4].clone(), args[5].clone(), args[6].clone()];
        if let Err(e) = child(&a) {
            eprintln!("glemu-accum-bench child: {e}");
            std::process::exit(1);
        }
        return;
    }
    let mut sizes = vec![512u32, 1024, 2048];
    let (mut rounds, mut frames, mut warmup) = (3usize, 20usize, 3usize);
    let mut it = args.into_iter();
    while let Some(a) = it.next() {
        let v = it.next().unwrap_or_default();
        match a.as_str() {
            "--sizes" => sizes = v.split(',').filter_map(|s| s.parse().ok()).collect(),
            "--rounds" => rounds = v.parse().unwrap_or(3).max(1),
            "--frames" => frames = v.parse().unwrap_or(20).max(1),
            "--warmup" => warmup = v.parse().unwrap_or(3),
            _ => {
                eprintln!("usage: glemu-accum-bench [--sizes 512,1024,2048] [--rounds 3] [--frames 20] [--warmup 3]");
                std::process::exit(2);
            }
        }
    }
    let mut failed = false;
    println!("| op | size | bound ms | glemu float ms | glemu mesa ms | llvmpipe ms | float / bound | llvmpipe / float | llvmpipe / mesa |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for &size in &sizes {
        for (op, _) in OPS {
            let mut times = vec![Vec::<f64>::new(); VARIANTS.len()];
            for round in 0..rounds {
                for k in 0..VARIANTS.len() {
                    let i = (k + round) % VARIANTS.len();
                    let v = &VARIANTS[i];
                    eprintln!("[round {}/{rounds}] {op} {size}² {} ...", round + 1, v.label);
                    match measure(v.imp, v.env, size, op, frames, warmup) {
                        Ok((r, ms)) if r.contains(v.imp.renderer_tag()) && !ms.is_empty() => times[i].extend(ms),
                        Ok((r, _)) => {
                            eprintln!("  GL_RENDERER {r:?} does not name {} (or no times)", v.imp.renderer_tag());
                            failed = true;
                        }
                        Err(e) => {
                            eprintln!("  error: {e}");
                            failed = true;
                        }
                    }
                }
            }
            let m: Vec<(f64, f64)> =
                times.iter_mut().map(|t| (median(t), t.iter().copied().fold(f64::INFINITY, f64::min))).collect();
            let b = bound_ms(size as usize * size as usize, op);
            let cell = |x: (f64, f64)| format!("{:.3} ({:.3})", x.0, x.1);
            println!(
                "| {op} | {size}² | {b:.3} | {} | {} | {} | {:.2}× ({:.2}×) | {:.1}× ({:.1}×) | {:.1}× ({:.1}×) |",
                cell(m[0]),
                cell(m[1]),
                cell(m[2]),
                m[0].0 / b,
                m[0].1 / b,
                m[2].0 / m[0].0,
                m[2].1 / m[0].1,
                m[2].0 / m[1].0,
                m[2].1 / m[1].1,
            );
        }
    }
    println!(
        "\nms per glAccum call: median (fastest) of {rounds} rounds × {frames} calls; bound: streaming the op's bytes, best of 1 and 2 threads (ACCUM 36 B/px, RETURN 20 B/px)."
    );
    if failed {
        std::process::exit(1);
    }
}
