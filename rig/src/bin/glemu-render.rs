//! glemu-render: renders one scene through any libOSMesa and writes the picture.
//!
//! usage: glemu-render --lib PATH --scene NAME --size W H --out FILE.png|FILE.rgba
//!                     [--frames N --warmup K] [--accum-bits N]
//!
//! Prints `renderer: <GL_RENDERER>` on stdout; with --frames, also one JSON line with the
//! milliseconds of each of the N timed frames (after K warm-up frames; each frame is the scene
//! followed by glFinish). The picture written is the last frame, rows top to bottom.

use glemu_rig::gl::{self, Gl};
use glemu_rig::{picture::Picture, scenes};
use osmesa_sys::{OsMesa, OSMESA_RGBA};
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::Instant;

struct Args {
    lib: PathBuf,
    scene: String,
    width: i32,
    height: i32,
    out: PathBuf,
    frames: Option<usize>,
    warmup: usize,
    accum_bits: i32,
}

const USAGE: &str =
    "usage: glemu-render --lib PATH --scene NAME --size W H --out FILE.png|FILE.rgba \
                     [--frames N --warmup K] [--accum-bits N]";

fn parse_args() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let (mut lib, mut scene, mut size, mut out) = (None, None, None, None);
    let (mut frames, mut warmup, mut accum_bits) = (None, 2usize, 0i32);
    fn num<T: std::str::FromStr>(v: Option<String>, what: &str) -> Result<T, String> {
        v.as_deref()
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| format!("{what} needs a number\n{USAGE}"))
    }
    while let Some(a) = it.next() {
        match a.as_str() {
            "--lib" => lib = it.next().map(PathBuf::from),
            "--scene" => scene = it.next(),
            "--size" => {
                size = Some((
                    num::<i32>(it.next(), "--size")?,
                    num::<i32>(it.next(), "--size")?,
                ))
            }
            "--out" => out = it.next().map(PathBuf::from),
            "--frames" => frames = Some(num(it.next(), "--frames")?),
            "--warmup" => warmup = num(it.next(), "--warmup")?,
            "--accum-bits" => accum_bits = num(it.next(), "--accum-bits")?,
            "--list" => {
                println!("{}", scenes::names().join("\n"));
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other}\n{USAGE}")),
        }
    }
    let (width, height) = size.ok_or(USAGE)?;
    if !(1..=8192).contains(&width) || !(1..=8192).contains(&height) {
        return Err(format!("size {width}x{height} out of range"));
    }
    Ok(Args {
        lib: lib.ok_or(USAGE)?,
        scene: scene.ok_or(USAGE)?,
        width,
        height,
        out: out.ok_or(USAGE)?,
        frames,
        warmup,
        accum_bits,
    })
}


fn main() {
    if let Err(e) = run() {
        eprintln!("glemu-render: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let args = parse_args()?;
    let scene = scenes::resolve(&args.scene).ok_or_else(|| {
        format!(
            "unknown scene {:?}; scenes: {}",
            args.scene,
            scenes::names().join(", ")
        )
    })?;
    let osm = OsMesa::open(&args.lib)
        .map_err(|e| format!("cannot load {}: {e:?}", args.lib.display()))?;
    let (w, h) = (args.width, args.height);
    let mut color = vec![0u8; w as usize * h as usize * 4];
    // SAFETY: OSMesa and GL calls of the library loaded above; `color` holds the w × h RGBA
    // buffer bound by OSMesaMakeCurrent and outlives the context's use of it.
    unsafe {
        let ctx =
            (osm.OSMesaCreateContextExt)(OSMESA_RGBA, 24, 8, args.accum_bits, std::ptr::null_mut());
        if ctx.is_null() {
            return Err("OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accum) returned NULL".into());
        }
        if (osm.OSMesaMakeCurrent)(ctx, color.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, w, h) == 0 {
            return Err("OSMesaMakeCurrent failed".into());
        }

        // Remember which entry points the library lacks, to name them if a scene needs one.
        let missing = Arc::new(Mutex::new(Vec::<String>::new()));
        let g = Gl::load_with(|name| {
            let c = CString::new(name).expect("GL names have no NUL");
            match (osm.OSMesaGetProcAddress)(c.as_ptr()) {
                Some(f) => f as *const c_void,
                None => {
                    missing.lock().unwrap().push(name.to_string());
                    std::ptr::null()
                }
            }
        });
        let missing_for_hook = missing.clone();
        let default_hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            default_hook(info);
            let m = missing_for_hook
                .lock()
                .map(|m| m.join(" "))
                .unwrap_or_default();
            eprintln!("glemu-render: functions the library does not provide: {m}");
        }));

        let renderer = gl_string(&g, gl::RENDERER);
        println!("renderer: {renderer}");
        eprintln!("version: {}", gl_string(&g, gl::VERSION));

        let mut times = Vec::new();
        match args.frames {
            None => {
                scene(&g, w, h);
                g.Finish();
            }
            Some(n) => {
                for i in 0..args.warmup + n {
                    let t0 = Instant::now();
                    scene(&g, w, h);
                    g.Finish();
                    if i >= args.warmup {
                        times.push(t0.elapsed().as_secs_f64() * 1e3);
                    }
                }
            }
        }
        let err = g.GetError();
        if err != gl::NO_ERROR {
            eprintln!(
                "glemu-render: glGetError after scene {}: 0x{err:04x}",
                args.scene
            );
        }

        let mut rows = vec![0u8; color.len()];
        g.PixelStorei(gl::PACK_ALIGNMENT, 4);
        g.ReadPixels(
            0,
            0,
            w,
            h,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            rows.as_mut_ptr().cast(),
        );
        g.Finish();
        let pic = Picture::from_gl_rows(w as u32, h as u32, &rows);
        pic.save(&args.out)?;

        if args.frames.is_some() {
            let ms: Vec<String> = times.iter().map(|t| format!("{t:.4}")).collect();
            println!(
                "{{\"scene\":{},\"width\":{w},\"height\":{h},\"renderer\":{},\"warmup\":{},\"frames_ms\":[{}]}}",
                glemu_rig::json::string(&args.scene),
                glemu_rig::json::string(&renderer),
                args.warmup,
                ms.join(",")
            );
        }
        (osm.OSMesaMakeCurrent)(
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            gl::UNSIGNED_BYTE,
            0,
            0,
        );
        (osm.OSMesaDestroyContext)(ctx);
    }
    // Keep the library mapped until exit: unloading a GL driver mid-exit is a classic crash.
    std::mem::forget(osm);
    Ok(())
}

unsafe fn gl_string(g: &Gl, name: gl::types::GLenum) -> String {
    // SAFETY: a GL call on the current context (this function's contract); glGetString gives NULL
    // or a NUL-terminated string that stays valid while the context lives.
    unsafe {
        let p = g.GetString(name);
        if p.is_null() {
            return "(null)".into();
        }
        CStr::from_ptr(p as *const c_char)
            .to_string_lossy()
            .into_owned()
    }
}
