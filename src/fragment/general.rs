//! The general path: one fragment at a time, in spec order, every op decided from
//! [`Consts`] at run time. It is the reference the specialised stages are tested against,
//! and the fallback for anything they do not cover. Its last step, blending, the colour
//! mask and the write, is the colour buffer's ([`ColorOut`]): RGBA8 here, 16-bit and float
//! buffers in `wide.rs`; the choice is made with the path, not per pixel. It returns the
//! number of fragments that passed the depth test (every test before blending), which
//! occlusion queries count.

use super::blend;
use super::convert::unorm8x4;
use super::ops::depth::frag_depth;
use super::stages::{shade_pixel, shade_tex, Chunk, Rows};
use super::Consts;
use crate::framebuffer::{pack_rgba, unpack_rgba, FbView};
use crate::raster::Planes;

/// Blending (§4.1.8), the colour mask (§4.2.2) and the write of one fragment that passed
/// every test, for one kind of colour buffer.
pub(crate) trait ColorOut {
    fn write(k: &Consts, fb: &mut FbView, i: usize, rgba: [f32; 4]);
}

/// The RGBA8 colour buffer: the fragment colour to unorm8, blending in 8-bit unorm
/// arithmetic as llvmpipe (`ops/blend.rs`) or the logical operation (`ops/logic.rs`), then
/// quantised to the colour format.
pub(crate) struct Rgba8Out;

impl ColorOut for Rgba8Out {
    #[inline(always)]
    fn write(k: &Consts, fb: &mut FbView, i: usize, rgba: [f32; 4]) {
        let old = fb.color[i];
        let s = unorm8x4(rgba);
        let v = match (&k.logic, &k.blend) {
            (Some(m), _) => super::ops::logic::apply(m, k.quant.apply(pack_rgba(s)), old),
            (None, Some(bk)) => pack_rgba(blend::blend(bk, s, unpack_rgba(old))),
            (None, None) => pack_rgba(s),
        };
        fb.color[i] = k.quant.apply((v & k.color_mask) | (old & !k.color_mask));
    }
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn span<C: ColorOut>(k: &Consts, p: &Planes, fb: &mut FbView, off: usize, y: i32, x0: i32, x1: i32) -> u64 {
    let mut passed = 0u64;
    let r = Rows::new(p, y);
    let face = if p.front_facing { 0 } else { 1 };
    let no_fog = super::fog::FogK::new(&Default::default());
    let fk = k.fog.as_ref().unwrap_or(&no_fog);
    // Textured fragments are shaded one at a time through a one-pixel chunk.
    let mut chunk = k.tex.is_some().then(|| Box::new(Chunk::new()));
    for x in x0..x1 {
        let i = off + x as usize;
        let xc = x as f32 + 0.5;
        let rgba = match chunk.as_deref_mut() {
            Some(c) => {
                c.x0 = x;
                c.n = 1;
                shade_tex(crate::simd::Isa::SCALAR, k, p, &r, c);
                [c.rgba[0][0], c.rgba[1][0], c.rgba[2][0], c.rgba[3][0]]
            }
            None => shade_pixel(k, p, &r, xc, k.color_sum, k.fog.map(|f| f.mode), fk),
        };
        // Alpha test (§4.1.4).
        if let Some((func, reference)) = k.alpha {
            if !func.test(rgba[3], reference) {
                continue;
            }
        }
        // Stencil test (§4.1.5).
        let sk = k.stencil.as_ref().map(|s| &s[face]);
        if let Some(sk) = sk {
            if !sk.test(fb.stencil[i]) {
                fb.stencil[i] = sk.update(sk.sfail, fb.stencil[i]);
                continue;
            }
        }
        // Depth test (§4.1.6); disabled or without a buffer it passes and writes nothing.
        let mut pass = true;
        if let Some(dk) = k.depth {
            let z = frag_depth(p, &r, xc, dk.max);
            pass = crate::fragment::ops::depth::test_one(dk.func, dk.write, true, z, &mut fb.depth[i]);
        }
        if let Some(sk) = sk {
            let op = if pass { sk.dppass } else { sk.dpfail };
            fb.stencil[i] = sk.update(op, fb.stencil[i]);
        }
        if !pass {
            continue;
        }
        passed += 1;
        C::write(k, fb, i, rgba);
    }
    passed
}
