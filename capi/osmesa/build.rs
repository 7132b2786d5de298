//! The shared library is a drop-in libOSMesa.so.8: give it that soname. (rustc's own
//! version script already exports only the `#[no_mangle]` functions — gl* and OSMesa*;
//! tests/exports.rs checks that.)

fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libOSMesa.so.8");
    println!("cargo:rerun-if-changed=build.rs");
}
