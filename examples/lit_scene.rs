//! Render the accpersp-style lit scene (torus, cube, sphere, octahedron; one positional
//! light; shininess 50) headless through glemu's C ABI, and write it as a PNG.
//!
//! This is how a Rust program uses glemu as an OSMesa: create a context, make it current on
//! a buffer of its own, load GL 2.1 compatibility bindings (generated with gl_generator — the
//! `gl` crate is core-profile only) through `OSMesaGetProcAddress`, draw, `glFinish`: the
//! buffer now holds the picture.
//!
//! ```text
//! cargo run --release --example lit_scene -- [out.png] [width height] [flat|smooth]
//! ```

use OSMesa as osmesa; // the glemu-osmesa crate (its library is named after the .so it builds)
use glemu_rig::gl::{self, Gl};
use std::ffi::{c_void, CString};

/// The rig's `lit_flat` or `lit_smooth` scene at `w` × `h` through the C ABI: RGBA rows
/// bottom-up, as OSMesa leaves them.
pub fn render(w: i32, h: i32, scene_name: &str) -> Vec<u8> {
    let scene = glemu_rig::scenes::find(scene_name).expect("the rig has the lit scenes");
    let mut buffer = vec![0u8; (w * h * 4) as usize];
    // SAFETY: the OSMesa contract — `buffer` holds w × h RGBA pixels and outlives the context's
    // use of it (the context is destroyed below, before `buffer` is dropped).
    unsafe {
        let ctx = osmesa::OSMesaCreateContextExt(gl::RGBA, 24, 8, 0, std::ptr::null_mut());
        assert!(!ctx.is_null(), "OSMesaCreateContextExt failed");
        let ok = osmesa::OSMesaMakeCurrent(ctx, buffer.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, w, h);
        assert!(ok != 0, "OSMesaMakeCurrent failed");
        let g = Gl::load_with(|name| {
            let c = CString::new(name).expect("GL names have no NUL");
            osmesa::OSMesaGetProcAddress(c.as_ptr()).map_or(std::ptr::null(), |f| f as *const c_void)
        });
        (scene.run)(&g, w, h);
        g.Finish();
        osmesa::OSMesaDestroyContext(ctx);
    }
    buffer
}

#[allow(dead_code)]
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = args.first().cloned().unwrap_or_else(|| "lit_scene.png".into());
    let w: i32 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(512);
    let h: i32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(512);
    let scene_name = match args.get(3).map(String::as_str) {
        Some("flat") => "lit_flat",
        _ => "lit_smooth",
    };
    let buffer = render(w, h, scene_name);
    // OSMesa's default is Y_UP: the first row in memory is the bottom of the picture.
    let mut img = image::RgbaImage::from_raw(w as u32, h as u32, buffer).expect("buffer size");
    image::imageops::flip_vertical_in_place(&mut img);
    img.save(&out).expect("write PNG");
    println!("wrote {out} ({w}×{h}, {scene_name})");
}
