//! Generates GL 2.1 compatibility-profile bindings (the `gl` crate only offers core profile, which
//! lacks glBegin, glLightfv, display lists and the other fixed-function entry points the scenes use),
//! plus ARB_framebuffer_object for the framebuffer scenes (`scenes/fbo.rs`, `scenes/shadow_map.rs`):
//! glGenFramebuffers, glBlitFramebuffer… load through OSMesaGetProcAddress like the rest.
use gl_generator::{Api, Fallbacks, Profile, Registry, StructGenerator};
use std::{env, fs::File, path::Path};

fn main() {
    let out = env::var("OUT_DIR").expect("OUT_DIR");
    let mut file = File::create(Path::new(&out).join("gl_bindings.rs")).expect("create bindings");
    Registry::new(Api::Gl, (2, 1), Profile::Compatibility, Fallbacks::All, ["GL_ARB_framebuffer_object"])
        .write_bindings(StructGenerator, &mut file)
        .expect("write bindings");
    println!("cargo:rerun-if-changed=build.rs");
}
