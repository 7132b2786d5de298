//! The specialised stage functions and their selection from [`Consts`].
//!
//! Every stage loops over one chunk of a span. Const generic parameters carry the GL state
//! the loop depends on (a `u8` holds an enum's discriminant, 0 often meaning "off"); the
//! shared op functions take those as runtime enums and are inlined, so each instance
//! compiles to a loop without state tests. Selection (`Stages::select`) runs once per state
//! change; only the combinations listed there are instantiated, everything else uses a
//! runtime-parameterised variant of the same stage.

use super::blend::{self, BlendK};
use super::convert::{depth_fixed, unorm8x4};
use super::fog::{self, FogK};
use super::{eval, row_part, texture_hook, Consts, CHUNK};
use crate::framebuffer::{pack_rgba, unpack_rgba, FbView};
use crate::raster::{var, Planes};
use crate::state::fragment::{BlendEquation, BlendFactor, CompareFunc, FogMode};

/// Row parts (b·yc + c) of every plane a span needs.
pub(crate) struct Rows {
    pub yc: f32,
    pub z: f32,
    pub inv_w: f32,
    pub col: [f32; 8],
    pub fog: f32,
}

impl Rows {
    #[inline]
    pub fn new(p: &Planes, y: i32) -> Rows {
        let yc = y as f32 + 0.5;
        let mut col = [0.0; 8];
        for (i, c) in col.iter_mut().enumerate() {
            *c = row_part(&p.var[var::COLOR + i], yc);
        }
        Rows { yc, z: row_part(&p.z, yc), inv_w: row_part(&p.inv_w, yc), col, fog: row_part(&p.var[var::FOG], yc) }
    }
}

/// Colour of one fragment: primary colour (perspective-correct), texturing hook, colour sum,
/// clamp to [0, 1] (§3.9), fog.
#[inline(always)]
pub(crate) fn shade_pixel(k: &Consts, p: &Planes, r: &Rows, xc: f32, color_sum: bool, fog_mode: Option<FogMode>, fk: &FogK) -> [f32; 4] {
    let w = 1.0 / eval(&p.inv_w, xc, r.inv_w);
    let mut c = [0.0f32; 4];
    for (i, ci) in c.iter_mut().enumerate() {
        *ci = eval(&p.var[var::COLOR + i], xc, r.col[i]) * w;
    }
    texture_hook(k, p, xc, r.yc, w, &mut c);
    if color_sum {
        for (i, ci) in c.iter_mut().enumerate().take(3) {
            *ci += eval(&p.var[var::SPEC + i], xc, r.col[4 + i]) * w;
        }
    }
    for ci in c.iter_mut() {
        *ci = super::convert::sat01(*ci);
    }
    if let Some(mode) = fog_mode {
        let fc = eval(&p.var[var::FOG], xc, r.fog) * w;
        fog::apply(fk, fog::factor(mode, fk, fc), &mut c);
    }
    c
}

/// Window depth of a fragment in the buffer's fixed point.
#[inline(always)]
pub(crate) fn frag_depth(p: &Planes, r: &Rows, xc: f32, max: f64) -> u32 {
    depth_fixed(eval(&p.z, xc, r.z), max)
}

/// One chunk of a span: pixels x0 .. x0 + n of row y.
pub(crate) struct Chunk {
    pub x0: i32,
    pub n: usize,
    pub alive: [bool; CHUNK],
    pub rgba: [[f32; 4]; CHUNK],
}

impl Chunk {
    #[inline(always)]
    fn xc(&self, i: usize) -> f32 {
        (self.x0 + i as i32) as f32 + 0.5
    }
    fn any_alive(&self) -> bool {
        self.alive[..self.n].iter().any(|&a| a)
    }
}

const FOG_NONE: FogK = FogK { mode: FogMode::Exp, density: 0.0, end: 0.0, scale: 0.0, color: [0.0; 3] };

type ShadeFn = fn(&Consts, &Planes, &Rows, &mut Chunk);
type AlphaFn = fn(&Consts, &mut Chunk);
/// (consts, planes, rows, chunk, depth row, stencil row, face: 0 front / 1 back)
type ZsFn = fn(&Consts, &Planes, &Rows, &mut Chunk, &mut [u32], &mut [u8], usize);
type WriteFn = fn(&Consts, &Chunk, &mut [u32]);

/// FOG: 0 = off, 1 + FogMode discriminant.
fn shade<const SPEC: bool, const FOG: u8>(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk) {
    let mode = if FOG == 0 { None } else { Some(FogMode::from_u8(FOG - 1)) };
    let fk = k.fog.as_ref().unwrap_or(&FOG_NONE);
    for i in 0..c.n {
        if c.alive[i] {
            c.rgba[i] = shade_pixel(k, p, r, c.xc(i), SPEC, mode, fk);
        }
    }
}

fn alpha<const F: u8>(k: &Consts, c: &mut Chunk) {
    let f = CompareFunc::from_u8(F);
    let reference = k.alpha.map_or(0.0, |a| a.1);
    for i in 0..c.n {
        c.alive[i] &= f.test(c.rgba[i][3], reference);
    }
}

fn depth<const F: u8, const WRITE: bool>(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], _s: &mut [u8], _face: usize) {
    let f = CompareFunc::from_u8(F);
    let max = k.depth.map_or(0.0, |d| d.max);
    for i in 0..c.n {
        if c.alive[i] {
            let z = frag_depth(p, r, c.xc(i), max);
            if f.test(z, d[i]) {
                if WRITE {
                    d[i] = z;
                }
            } else {
                c.alive[i] = false;
            }
        }
    }
}

/// Stencil test, then the depth test if enabled, then the stencil update (§4.1.5–4.1.6).
/// Runtime stencil state (the face is chosen per span): the stencil path is the general one.
pub(crate) fn stencil_depth(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], s: &mut [u8], face: usize) {
    let Some(faces) = &k.stencil else { return };
    let sk = &faces[face];
    match k.depth {
        Some(dk) => {
            for i in 0..c.n {
                if c.alive[i] {
                    if !sk.test(s[i]) {
                        s[i] = sk.update(sk.sfail, s[i]);
                        c.alive[i] = false;
                        continue;
                    }
                    let z = frag_depth(p, r, c.xc(i), dk.max);
                    if dk.func.test(z, d[i]) {
                        if dk.write {
                            d[i] = z;
                        }
                        s[i] = sk.update(sk.dppass, s[i]);
                    } else {
                        s[i] = sk.update(sk.dpfail, s[i]);
                        c.alive[i] = false;
                    }
                }
            }
        }
        None => {
            for i in 0..c.n {
                if c.alive[i] {
                    if sk.test(s[i]) {
                        s[i] = sk.update(sk.dppass, s[i]);
                    } else {
                        s[i] = sk.update(sk.sfail, s[i]);
                        c.alive[i] = false;
                    }
                }
            }
        }
    }
}

/// Blend modes with their own instances; `GENERAL` reads the factors from `Consts`.
mod mode {
    pub const REPLACE: u8 = 0;
    /// SRC_ALPHA, ONE_MINUS_SRC_ALPHA, FUNC_ADD for RGB and alpha.
    pub const ALPHA: u8 = 1;
    /// ONE, ONE, FUNC_ADD.
    pub const ADD: u8 = 2;
    /// ONE, ONE_MINUS_SRC_ALPHA, FUNC_ADD (premultiplied alpha).
    pub const PREMUL: u8 = 3;
    /// DST_COLOR, ZERO, FUNC_ADD (modulate).
    pub const MODULATE: u8 = 4;
    pub const GENERAL: u8 = 5;
}

fn fixed_blend(b: u8, color: [u8; 4]) -> BlendK {
    use BlendFactor::*;
    let (s, d) = match b {
        mode::ALPHA => (SrcAlpha, OneMinusSrcAlpha),
        mode::ADD => (One, One),
        mode::PREMUL => (One, OneMinusSrcAlpha),
        _ => (DstColor, Zero),
    };
    BlendK { src_rgb: s, dst_rgb: d, src_alpha: s, dst_alpha: d, eq_rgb: BlendEquation::Add, eq_alpha: BlendEquation::Add, color }
}

fn write<const B: u8, const MASKED: bool>(k: &Consts, c: &Chunk, row: &mut [u32]) {
    let bk = match (B, &k.blend) {
        (mode::GENERAL, Some(b)) => *b,
        _ => fixed_blend(B, k.blend.map_or([0; 4], |b| b.color)),
    };
    let (m, q) = (k.color_mask, k.quant);
    for i in 0..c.n {
        if c.alive[i] {
            let s = unorm8x4(c.rgba[i]);
            let v = if B == mode::REPLACE { pack_rgba(s) } else { pack_rgba(blend::blend(&bk, s, unpack_rgba(row[i]))) };
            row[i] = q.apply(if MASKED { (v & m) | (row[i] & !m) } else { v });
        }
    }
}

fn write_none(_: &Consts, _: &Chunk, _: &mut [u32]) {}

/// The stage functions chosen for one state.
#[derive(Clone, Copy)]
pub(crate) struct Stages {
    shade: Option<ShadeFn>,
    alpha: Option<AlphaFn>,
    zs: Option<ZsFn>,
    write: WriteFn,
    early_z: bool,
    names: [&'static str; 4],
}

impl std::fmt::Debug for Stages {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.describe())
    }
}

impl Stages {
    pub fn describe(&self) -> String {
        format!("{}{}", if self.early_z { "early-z " } else { "" }, self.names.join(" "))
    }

    pub fn select(k: &Consts) -> Stages {
        let fog = k.fog.map_or(0, |f| 1 + f.mode as u8);
        let shade: ShadeFn = match (k.color_sum, fog) {
            (false, 0) => shade::<false, 0>,
            (false, 1) => shade::<false, 1>,
            (false, 2) => shade::<false, 2>,
            (false, _) => shade::<false, 3>,
            (true, 0) => shade::<true, 0>,
            (true, 1) => shade::<true, 1>,
            (true, 2) => shade::<true, 2>,
            (true, _) => shade::<true, 3>,
        };
        let alpha: Option<AlphaFn> = k.alpha.map(|(f, _)| -> AlphaFn {
            match f {
                CompareFunc::Never => alpha::<0>,
                CompareFunc::Less => alpha::<1>,
                CompareFunc::Equal => alpha::<2>,
                CompareFunc::Lequal => alpha::<3>,
                CompareFunc::Greater => alpha::<4>,
                CompareFunc::Notequal => alpha::<5>,
                CompareFunc::Gequal => alpha::<6>,
                CompareFunc::Always => alpha::<7>,
            }
        });
        let zs: Option<ZsFn> = if k.stencil.is_some() {
            Some(stencil_depth)
        } else {
            k.depth.and_then(|d| -> Option<ZsFn> {
                Some(match (d.func, d.write) {
                    (CompareFunc::Always, false) => return None,
                    (CompareFunc::Never, _) => depth::<0, false>,
                    (CompareFunc::Less, false) => depth::<1, false>,
                    (CompareFunc::Less, true) => depth::<1, true>,
                    (CompareFunc::Equal, false) => depth::<2, false>,
                    (CompareFunc::Equal, true) => depth::<2, true>,
                    (CompareFunc::Lequal, false) => depth::<3, false>,
                    (CompareFunc::Lequal, true) => depth::<3, true>,
                    (CompareFunc::Greater, false) => depth::<4, false>,
                    (CompareFunc::Greater, true) => depth::<4, true>,
                    (CompareFunc::Notequal, false) => depth::<5, false>,
                    (CompareFunc::Notequal, true) => depth::<5, true>,
                    (CompareFunc::Gequal, false) => depth::<6, false>,
                    (CompareFunc::Gequal, true) => depth::<6, true>,
                    (CompareFunc::Always, true) => depth::<7, true>,
                })
            })
        };
        let bmode = match &k.blend {
            None => mode::REPLACE,
            Some(b) => classify_blend(b),
        };
        let masked = k.color_mask != u32::MAX;
        let write: WriteFn = match (k.color_mask == 0, bmode, masked) {
            (true, _, _) => write_none,
            (_, mode::REPLACE, false) => write::<{ mode::REPLACE }, false>,
            (_, mode::REPLACE, true) => write::<{ mode::REPLACE }, true>,
            (_, mode::ALPHA, false) => write::<{ mode::ALPHA }, false>,
            (_, mode::ALPHA, true) => write::<{ mode::ALPHA }, true>,
            (_, mode::ADD, false) => write::<{ mode::ADD }, false>,
            (_, mode::ADD, true) => write::<{ mode::ADD }, true>,
            (_, mode::PREMUL, false) => write::<{ mode::PREMUL }, false>,
            (_, mode::PREMUL, true) => write::<{ mode::PREMUL }, true>,
            (_, mode::MODULATE, false) => write::<{ mode::MODULATE }, false>,
            (_, mode::MODULATE, true) => write::<{ mode::MODULATE }, true>,
            (_, _, false) => write::<{ mode::GENERAL }, false>,
            (_, _, true) => write::<{ mode::GENERAL }, true>,
        };
        let needs_color = k.color_mask != 0 || alpha.is_some();
        let names = [
            if needs_color { if fog > 0 { "shade+fog" } else { "shade" } } else { "-" },
            if alpha.is_some() { "alpha" } else { "-" },
            if k.stencil.is_some() { "stencil+depth" } else if zs.is_some() { "depth" } else { "-" },
            match (k.color_mask == 0, bmode) {
                (true, _) => "no-write",
                (_, mode::REPLACE) => "write",
                (_, mode::GENERAL) => "blend-general",
                _ => "blend-fixed",
            },
        ];
        Stages { shade: needs_color.then_some(shade), alpha, zs, write, early_z: alpha.is_none(), names }
    }

    #[allow(clippy::too_many_arguments)]
    pub fn run(&self, k: &Consts, p: &Planes, fb: &mut FbView, off: usize, y: i32, x0: i32, x1: i32) {
        let r = Rows::new(p, y);
        let face = if p.front_facing { 0 } else { 1 };
        let mut c = Chunk { x0, n: 0, alive: [true; CHUNK], rgba: [[0.0; 4]; CHUNK] };
        let mut x = x0;
        while x < x1 {
            let n = ((x1 - x) as usize).min(CHUNK);
            c.x0 = x;
            c.n = n;
            c.alive[..n].fill(true);
            let o = off + x as usize;
            let (drow, srow): (&mut [u32], &mut [u8]) = (
                if fb.depth.is_empty() { &mut [] } else { &mut fb.depth[o..o + n] },
                if fb.stencil.is_empty() { &mut [] } else { &mut fb.stencil[o..o + n] },
            );
            x += n as i32;
            if self.early_z {
                if let Some(zs) = self.zs {
                    zs(k, p, &r, &mut c, drow, srow, face);
                    if !c.any_alive() {
                        continue;
                    }
                }
                if let Some(sh) = self.shade {
                    sh(k, p, &r, &mut c);
                }
            } else {
                if let Some(sh) = self.shade {
                    sh(k, p, &r, &mut c);
                }
                if let Some(a) = self.alpha {
                    a(k, &mut c);
                }
                if let Some(zs) = self.zs {
                    zs(k, p, &r, &mut c, drow, srow, face);
                }
            }
            (self.write)(k, &c, &mut fb.color[o..o + n]);
        }
    }
}

/// Which blend instance fits `b`.
fn classify_blend(b: &BlendK) -> u8 {
    use BlendFactor::*;
    let same = b.src_rgb == b.src_alpha && b.dst_rgb == b.dst_alpha;
    let add = b.eq_rgb == BlendEquation::Add && b.eq_alpha == BlendEquation::Add;
    if !(same && add) {
        return mode::GENERAL;
    }
    match (b.src_rgb, b.dst_rgb) {
        (One, Zero) => mode::REPLACE,
        (SrcAlpha, OneMinusSrcAlpha) => mode::ALPHA,
        (One, One) => mode::ADD,
        (One, OneMinusSrcAlpha) => mode::PREMUL,
        (DstColor, Zero) => mode::MODULATE,
        _ => mode::GENERAL,
    }
}
