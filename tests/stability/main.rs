//! The stability matrix of issue 6: every method's failure point (sphere-map singularity,
//! cube-map ties and seams, texgen with degenerate normals and w ≠ 1, accumulation overflow
//! and drift, degenerate shadow matrices, hostile geometry) driven through the safe Rust API.
//!
//! Every case asserts: no panic; the same bytes when rendered twice in fresh contexts
//! ([`twice`]); depth and stencil values inside their range ([`assert_valid`]); the GL error
//! the spec gives; and, where the spec or ground truth defines the result, the exact pixels.
//! tests/README.md ("Stability matrix") tabulates spec → Mesa → glemu for each case.

mod accum;
mod cube_map;
mod geometry;
mod shadows;
mod sphere_map;
mod texgen;

use glemu::gl_enums as gl;
use glemu::{Cmd, Context, ContextConfig, P4};

pub fn ctx(w: u32, h: u32) -> Context {
    Context::new(ContextConfig::default(), w, h)
}

/// Run commands, then return the error flag (and clear it).
pub fn run(c: &mut Context, cmds: &[Cmd]) -> u32 {
    for cmd in cmds {
        c.submit(cmd.clone());
    }
    c.get_error()
}

/// Run commands that must raise no error.
pub fn ok(c: &mut Context, cmds: &[Cmd]) {
    assert_eq!(run(c, cmds), gl::NO_ERROR, "{cmds:?}");
}

pub fn i1(v: u32) -> P4 {
    P4::I([v as i32; 4])
}

/// Everything a render leaves: colour, depth, stencil and the accumulation buffer's bits
/// (NaN compared by its bits, so a NaN that is deterministic compares equal).
pub fn snapshot(c: &mut Context) -> Vec<u32> {
    let fb = c.framebuffer();
    let mut v = fb.color.to_vec();
    v.extend_from_slice(&fb.depth);
    v.extend(fb.stencil.iter().map(|&s| s as u32));
    if let Some(a) = &fb.accum {
        v.extend(a.iter().map(|x| x.to_bits()));
    }
    v
}

/// Depth and stencil hold values of their range (the colour buffer is packed bytes: any
/// value is a colour, so colour validity is checked by each case against its expectation).
pub fn assert_valid(c: &mut Context) {
    let fb = c.framebuffer();
    let dmax = fb.depth_max();
    assert!(fb.depth.iter().all(|&d| d <= dmax), "depth beyond its range");
    let smax = fb.stencil_max();
    assert!(fb.stencil.iter().all(|&s| s <= smax), "stencil beyond its range");
}

/// Render with `f` twice, each in a fresh context: the same bytes both times, valid depth
/// and stencil; returns the first context for the case's own assertions.
pub fn twice(f: impl Fn() -> Context) -> Context {
    let mut a = f();
    let mut b = f();
    assert!(snapshot(&mut a) == snapshot(&mut b), "two renders of the same case differ");
    assert_valid(&mut a);
    a
}

pub fn px(c: &mut Context, x: u32, y: u32) -> [u8; 4] {
    c.framebuffer().pixel(x, y).unwrap()
}

/// Pixels different from `bg`.
pub fn drawn(c: &mut Context, bg: [u8; 4]) -> Vec<(u32, u32)> {
    let fb = c.framebuffer();
    let mut v = Vec::new();
    for y in 0..fb.height() {
        for x in 0..fb.width() {
            if fb.pixel(x, y) != Some(bg) {
                v.push((x, y));
            }
        }
    }
    v
}

pub const BLACK: [u8; 4] = [0, 0, 0, 255];

/// Clear to opaque black, with an orthographic projection in which eye (x, y) at integers
/// lands on the centre of pixel (x + w/2, y + h/2), eye z from −100 to 100 visible.
pub fn setup_ortho(c: &mut Context, w: u32, h: u32) {
    let (hw, hh) = (w as f64 / 2.0, h as f64 / 2.0);
    ok(c, &[
        Cmd::ClearColor([0.0, 0.0, 0.0, 1.0]),
        Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT),
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::LoadIdentity,
        Cmd::Ortho([-hw - 0.5, hw - 0.5, -hh - 0.5, hh - 0.5, -100.0, 100.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::LoadIdentity,
    ]);
}

/// A 256×256 NEAREST, CLAMP_TO_EDGE, REPLACE texture whose texel (i, j) is (i, j, 255, 255) (blue: never the black background):
/// a pixel's red and green are ⌊256 s⌋ and ⌊256 t⌋ clamped (§3.8.8 NEAREST).
pub fn ramp_texture(c: &mut Context) {
    let mut px = Vec::with_capacity(256 * 256 * 4);
    for j in 0..256u32 {
        for i in 0..256u32 {
            px.extend_from_slice(&[i as u8, j as u8, 255, 255]);
        }
    }
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 256, 256, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    ok(c, &[
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, i1(gl::NEAREST), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, i1(gl::NEAREST), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, i1(gl::CLAMP_TO_EDGE), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, i1(gl::CLAMP_TO_EDGE), false),
        Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: i1(gl::REPLACE), vector: false },
        Cmd::Enable(gl::TEXTURE_2D),
    ]);
}

/// The ramp texel a coordinate selects: ⌊256 s⌋ clamped to [0, 255].
pub fn ramp_index(s: f64) -> u8 {
    (s * 256.0).floor().clamp(0.0, 255.0) as u8
}

/// Texgen mode for the given coordinates, and enable them.
pub fn texgen(coords: &[u32], mode: u32) -> Vec<Cmd> {
    let mut v = Vec::new();
    for &c in coords {
        v.push(Cmd::TexGen { coord: c, pname: gl::TEXTURE_GEN_MODE, p: i1(mode), vector: false });
        v.push(Cmd::Enable(gl::TEXTURE_GEN_S + (c - gl::S)));
    }
    v
}

/// One GL_POINTS vertex with its normal.
pub fn point(pos: [f32; 4], normal: [f32; 3]) -> Vec<Cmd> {
    vec![Cmd::Normal(normal), Cmd::Begin(gl::POINTS), Cmd::Vertex(pos), Cmd::End]
}
