//! The shared library is a drop-in libglut.so.3 (freeglut's soname): programs linked with
//! `-lglut` against it record that name.

fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libglut.so.3");
    println!("cargo:rerun-if-changed=build.rs");
}
