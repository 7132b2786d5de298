//! [`Stages`]: the plan chosen for one state (`Stages::select`, once per state change) and
//! the loop that runs it over a span's chunks (`Stages::run`).
//!
//! One function decides (Mesa's `_swrast_choose_triangle` is the model): the span plan is
//! the first of [`SpanPlan`]'s kinds that fits the state, and beside it the whole-triangle
//! paths a primitive may take instead of its spans (constant colour, one bilinear texture),
//! when the state and the level have them.

use super::*;

/// How a span's chunks are rendered: the first kind that fits the state, in this order.
#[derive(Clone, Copy)]
enum SpanPlan {
    /// The common opaque state (depth LESS / LEQUAL with writes, ≤ 24 bits, no alpha or
    /// stencil test, no fog, no texture, no blending, every channel written) in one stage
    /// ([`fused`]); `flat`: its variant for primitives of constant colour ([`fused_flat`]).
    Fused { f: FusedFn, flat: Option<FusedFlatFn> },
    /// Texels written as they are ([`texturing::TexK::is_direct`]), after the depth /
    /// stencil stage if any.
    Direct { zs: Option<ZsFn> },
    /// No alpha test: depth / stencil first (colour cannot change them), then shading and
    /// the write; a span the depth test rejects whole needs no other row part.
    EarlyZ { zs: Option<ZsFn>, shade: Option<ShadeFn>, write: WriteFn },
    /// With an alpha test: shading, the alpha test, depth / stencil and the write, in the
    /// spec's order.
    Staged { shade: Option<ShadeFn>, alpha: AlphaFn, zs: Option<ZsFn>, write: WriteFn },
}

/// The plan for one state: how spans are rendered, and the whole-triangle paths.
#[derive(Clone, Copy)]
pub(crate) struct Stages {
    plan: SpanPlan,
    /// With a constant-colour fused variant: the same for a whole triangle at once (AVX-512).
    flat_poly: Option<FlatPolyFn>,
    /// The whole-triangle textured path for this state, if it fits (simd/avx512/tex_poly.rs).
    #[cfg(target_arch = "x86_64")]
    tex_poly: Option<crate::simd::avx512::tex_poly::TexPolyFn>,
    /// The level the stages were chosen for, passed to every per-level stage.
    isa: Isa,
    names: [&'static str; 4],
}

impl std::fmt::Debug for Stages {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.describe())
    }
}

impl Stages {
    pub fn describe(&self) -> String {
        let early_z = !matches!(self.plan, SpanPlan::Staged { .. });
        format!("{}{}", if early_z { "early-z " } else { "" }, self.names.join(" "))
    }

    pub fn select(k: &Consts) -> Stages {
        Stages::select_at(k, crate::simd::isa())
    }

    /// [`Stages::select`] at level `isa` (the tests compare the levels).
    pub fn select_at(k: &Consts, isa: Isa) -> Stages {
        #[cfg(target_arch = "x86_64")]
        let avx512 = isa.avx512();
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
                CompareFunc::Never => alpha::alpha::<0>,
                CompareFunc::Less => alpha::alpha::<1>,
                CompareFunc::Equal => alpha::alpha::<2>,
                CompareFunc::Lequal => alpha::alpha::<3>,
                CompareFunc::Greater => alpha::alpha::<4>,
                CompareFunc::Notequal => alpha::alpha::<5>,
                CompareFunc::Gequal => alpha::alpha::<6>,
                CompareFunc::Always => alpha::alpha::<7>,
            }
        });
        let zs: Option<ZsFn> = if k.stencil.is_some() {
            Some(stencil::stencil_depth)
        } else {
            k.depth.and_then(|d| -> Option<ZsFn> {
                if d.func == CompareFunc::Always && !d.write {
                    return None;
                }
                Some(if d.max <= NARROW_MAX as f64 { depth::depth_fn::<true>(d.func, d.write) } else { depth::depth_fn::<false>(d.func, d.write) })
            })
        };
        let bmode = match (&k.logic, &k.blend) {
            (Some(_), _) => blend::mode::LOGIC,
            (None, None) => blend::mode::REPLACE,
            (None, Some(b)) => blend::classify_blend(b),
        };
        let masked = k.color_mask != u32::MAX;
        let write: WriteFn = match (k.color_mask == 0, bmode, masked) {
            (true, _, _) => write::write_none,
            (_, blend::mode::REPLACE, false) => write::write::<{ blend::mode::REPLACE }, false>,
            (_, blend::mode::REPLACE, true) => write::write::<{ blend::mode::REPLACE }, true>,
            (_, blend::mode::ALPHA, false) => write::write::<{ blend::mode::ALPHA }, false>,
            (_, blend::mode::ALPHA, true) => write::write::<{ blend::mode::ALPHA }, true>,
            (_, blend::mode::ADD, false) => write::write::<{ blend::mode::ADD }, false>,
            (_, blend::mode::ADD, true) => write::write::<{ blend::mode::ADD }, true>,
            (_, blend::mode::PREMUL, false) => write::write::<{ blend::mode::PREMUL }, false>,
            (_, blend::mode::PREMUL, true) => write::write::<{ blend::mode::PREMUL }, true>,
            (_, blend::mode::MODULATE, false) => write::write::<{ blend::mode::MODULATE }, false>,
            (_, blend::mode::MODULATE, true) => write::write::<{ blend::mode::MODULATE }, true>,
            (_, blend::mode::LOGIC, false) => write::write_logic::<false>,
            (_, blend::mode::LOGIC, true) => write::write_logic::<true>,
            (_, _, false) => write::write::<{ blend::mode::GENERAL }, false>,
            (_, _, true) => write::write::<{ blend::mode::GENERAL }, true>,
        };
        // REPLACE by hand on AVX-512 (simd/avx512/write.rs): masked tails.
        #[cfg(target_arch = "x86_64")]
        let write: WriteFn = match (k.color_mask == 0, bmode, avx512) {
            (false, blend::mode::REPLACE, Some(t)) => crate::simd::avx512::write::replace(t, masked),
            _ => write,
        };
        let textured = k.tex.is_some();
        let modulate = fog == 0 && !k.color_sum && k.tex.as_ref().is_some_and(|t| t.0.is_modulate());
        let shade: ShadeFn = match (textured, modulate) {
            (true, true) => shade_modulate,
            (true, false) => shade_tex,
            _ => shade,
        };
        let needs_color = k.color_mask != 0 || alpha.is_some();
        let names = [
            match (needs_color, textured, fog > 0) {
                (false, _, _) => "-",
                (true, true, _) if modulate => "shade+tex(modulate)",
                (true, true, _) => "shade+tex",
                (true, false, true) => "shade+fog",
                (true, false, false) => "shade",
            },
            if alpha.is_some() { "alpha" } else { "-" },
            if k.stencil.is_some() { "stencil+depth" } else if zs.is_some() { "depth" } else { "-" },
            match (k.color_mask == 0, bmode) {
                (true, _) => "no-write",
                (_, blend::mode::REPLACE) => "write",
                (_, blend::mode::GENERAL) => "blend-general",
                (_, blend::mode::LOGIC) => "logic-op",
                _ => "blend-fixed",
            },
        ];
        // The fused path: plain depth test that writes (≤ 24 bits), no alpha or stencil
        // test, no fog, no blending, every colour channel written.
        let plain_write = alpha.is_none() && k.stencil.is_none() && fog == 0 && bmode == blend::mode::REPLACE && !masked;
        let plain = plain_write && !textured;
        let fused: Option<FusedFn> = match (k.depth, plain) {
            (Some(d), true) if d.write && d.max <= NARROW_MAX as f64 => {
                let quant = k.quant != ColorFormat::Rgba8.quantize();
                fused_fn(d.func, k.color_sum, quant)
            }
            _ => None,
        };
        let fused_flat = if fused.is_some() { k.depth.and_then(|d| fused_flat_fn(isa, d.func, k.quant != ColorFormat::Rgba8.quantize())) } else { None };
        let mut names = names;
        if fused.is_some() {
            let level = match isa.level() {
                crate::simd::Level::Avx512 => "fused-avx512",
                crate::simd::Level::Avx2 => "fused-avx2",
                _ => "fused",
            };
            names = [level, "shade", "depth", "write"];
        }
        let direct = textured && k.tex.as_ref().is_some_and(|t| t.0.is_direct()) && alpha.is_none() && !k.color_sum && fog == 0 && bmode == blend::mode::REPLACE && !masked;
        if direct {
            names[0] = "texel-direct";
            names[3] = "write";
        }
        #[cfg(target_arch = "x86_64")]
        let flat_poly = match (fused_flat.is_some(), avx512, k.depth) {
            (true, Some(t), Some(d)) => crate::simd::avx512::flat::flat_poly_fn(t, d.func, k.quant != ColorFormat::Rgba8.quantize()),
            _ => None,
        };
        #[cfg(not(target_arch = "x86_64"))]
        let flat_poly = None;
        #[cfg(target_arch = "x86_64")]
        let tex_poly = {
            // The texture part: one 2D unit sampled by one bilinear level, its texel or MODULATE.
            use crate::texture::Target;
            let unit = k.tex.as_ref().and_then(|t| match t.0.units.as_slice() {
                [u] if u.target == Target::T2D && (direct || modulate) => u.sampler.block16().map(|(w, _)| (w, false)),
                [u] if u.target == Target::Cube && (direct || modulate) => u.sampler.cube_block16().map(|(w, ..)| (w, true)),
                _ => None,
            });
            let opaque = plain_write && !k.color_sum && k.quant == ColorFormat::Rgba8.quantize();
            match (unit, k.depth) {
                (Some((w, cube)), Some(d)) if opaque && d.write && d.max <= NARROW_MAX as f64 => match avx512 {
                    Some(t) => crate::simd::avx512::tex_poly::tex_poly_fn(t, d.func, w, cube, modulate),
                    None => None,
                },
                _ => None,
            }
        };
        let shade = needs_color.then_some(shade);
        let plan = match (fused, direct, alpha) {
            (Some(f), _, _) => SpanPlan::Fused { f, flat: fused_flat },
            (None, true, _) => SpanPlan::Direct { zs },
            (None, false, None) => SpanPlan::EarlyZ { zs, shade, write },
            (None, false, Some(alpha)) => SpanPlan::Staged { shade, alpha, zs, write },
        };
        Stages {
            plan,
            flat_poly,
            #[cfg(target_arch = "x86_64")]
            tex_poly,
            isa,
            names,
        }
    }

    /// The whole-triangle textured path, when this state has one (simd/avx512/tex_poly.rs).
    #[cfg(target_arch = "x86_64")]
    pub fn tex_poly(&self) -> Option<crate::simd::avx512::tex_poly::TexPolyFn> {
        self.tex_poly
    }

    /// The whole-triangle form of the constant-colour path, when there is one (see
    /// `simd::avx512::flat::flat_poly_fn`).
    pub fn flat_poly(&self) -> Option<FlatPolyFn> {
        self.flat_poly
    }

    /// Whether primitives of constant colour have their own path.
    pub fn has_flat(&self) -> bool {
        matches!(self.plan, SpanPlan::Fused { flat: Some(_), .. })
    }

    #[allow(clippy::too_many_arguments)]
    pub fn run(&self, k: &Consts, p: &Planes, fb: &mut FbView, c: &mut Chunk, off: usize, y: i32, x0: i32, x1: i32) {
        let isa = self.isa;
        if let (Some(v), SpanPlan::Fused { flat: Some(ff), .. }) = (c.flat, self.plan) {
            let rz = row_part(&p.z, y as f32 + 0.5);
            let mut x = x0;
            while x < x1 {
                let n = ((x1 - x) as usize).min(CHUNK);
                c.x0 = x;
                c.n = n;
                let o = off + x as usize;
                x += n as i32;
                ff(isa, k, p, rz, v, c, &mut fb.depth[o..o + n], &mut fb.color[o..o + n]);
            }
            return;
        }
        // Early depth: a span the depth test rejects whole (the far side of a closed mesh)
        // needs the depth plane only, so the other row parts wait for a survivor; the
        // direct texel path never needs them.
        let lazy = matches!(self.plan, SpanPlan::Direct { .. } | SpanPlan::EarlyZ { zs: Some(_), .. });
        let mut r = if lazy { Rows::depth_only(p, y) } else { Rows::new(p, y) };
        let mut complete = !lazy;
        let face = if p.front_facing { 0 } else { 1 };
        let mut x = x0;
        while x < x1 {
            let n = ((x1 - x) as usize).min(CHUNK);
            c.x0 = x;
            c.n = n;
            // The whole array (one vector store, no memset call); lanes n.. are never read.
            c.alive = [true; CHUNK];
            let o = off + x as usize;
            let (drow, srow): (&mut [u32], &mut [u8]) = (
                if fb.depth.is_empty() { &mut [] } else { &mut fb.depth[o..o + n] },
                if fb.stencil.is_empty() { &mut [] } else { &mut fb.stencil[o..o + n] },
            );
            x += n as i32;
            let row = &mut fb.color[o..o + n];
            match self.plan {
                SpanPlan::Fused { f, .. } => f(isa, k, p, &r, c, drow, row),
                SpanPlan::Direct { zs } => {
                    if zs.is_none_or(|zs| zs(isa, k, p, &r, c, drow, srow, face)) {
                        // The texel is the colour: no row part but y is read (`write_direct`).
                        write::write_direct(isa, k, p, &r, c, row);
                    }
                }
                SpanPlan::EarlyZ { zs, shade, write } => {
                    if zs.is_some_and(|zs| !zs(isa, k, p, &r, c, drow, srow, face)) {
                        continue;
                    }
                    if !complete {
                        r.complete(p);
                        complete = true;
                    }
                    if let Some(sh) = shade {
                        sh(isa, k, p, &r, c);
                    }
                    write(isa, k, c, row);
                }
                SpanPlan::Staged { shade, alpha, zs, write } => {
                    if let Some(sh) = shade {
                        sh(isa, k, p, &r, c);
                    }
                    alpha(k, c);
                    if let Some(zs) = zs {
                        let _ = zs(isa, k, p, &r, c, drow, srow, face);
                    }
                    write(isa, k, c, row);
                }
            }
        }
    }
}

/// The fused instance for `func` (LESS and LEQUAL have one), the colour sum and whether
/// writes are quantised.
fn fused_fn(func: CompareFunc, spec: bool, quant: bool) -> Option<FusedFn> {
    match (func, spec, quant) {
        (CompareFunc::Less, false, false) => Some(fused::<1, false, false>),
        (CompareFunc::Less, false, true) => Some(fused::<1, false, true>),
        (CompareFunc::Less, true, false) => Some(fused::<1, true, false>),
        (CompareFunc::Less, true, true) => Some(fused::<1, true, true>),
        (CompareFunc::Lequal, false, false) => Some(fused::<3, false, false>),
        (CompareFunc::Lequal, false, true) => Some(fused::<3, false, true>),
        (CompareFunc::Lequal, true, false) => Some(fused::<3, true, false>),
        (CompareFunc::Lequal, true, true) => Some(fused::<3, true, true>),
        _ => None,
    }
}

/// The constant-colour fused instance for `func` (LESS, LEQUAL) and quantisation: at
/// AVX-512 the hand-written one (simd/avx512/flat.rs).
fn fused_flat_fn(isa: Isa, func: CompareFunc, quant: bool) -> Option<FusedFlatFn> {
    #[cfg(target_arch = "x86_64")]
    if let Some(t) = isa.avx512() {
        return crate::simd::avx512::flat::fused_flat_fn(t, func, quant);
    }
    let _ = isa;
    match (func, quant) {
        (CompareFunc::Less, false) => Some(fused_flat::<1, false>),
        (CompareFunc::Less, true) => Some(fused_flat::<1, true>),
        (CompareFunc::Lequal, false) => Some(fused_flat::<3, false>),
        (CompareFunc::Lequal, true) => Some(fused_flat::<3, true>),
        _ => None,
    }
}
