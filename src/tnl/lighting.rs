//! Per-vertex lighting (§2.14.1), in eye space and float32, following the order of operations
//! of the vertex program Mesa 22.3 generates for fixed function (src/mesa/main/ffvertex_prog.c),
//! so that results agree with llvmpipe to well under 1/255.
//!
//! Design: [`LightSetup::new`] runs when state changes. It folds everything constant into
//! per-light values (normalized directions, half vectors of infinite lights, light × material
//! products, scene colours) and picks one monomorphized routine — one-sided or two-sided, with
//! or without colour material — so the per-vertex loop has no branches on GL state except the
//! per-light kind (directional / positional, spot, attenuation), which is fixed per light.
//!
//! Mesa behaviours matched (spec-conformant unless noted):
//! - Normalizing is `v * rsq(v·v)`; the distance to a positional light is `1 / rsq(d·d)`.
//! - A light is directional iff its eye position has w == 0; for positional lights the vector
//!   is `P.xyz/P.w − V.xyz`: the vertex's eye w is ignored (checked against llvmpipe: a light
//!   at (0,0,2,2) acts at (0,0,1); a vertex (4,0,0,2) is lit as if at (4,0,0)).
//! - Infinite lights with a non-local viewer use a half vector precomputed on the CPU:
//!   normalize(normalize(P) + (0,0,1)).
//! - Spot: lit only when `cos(cutoff) < −VP·ŝ` strictly; cos(cutoff) computed in double and
//!   clamped to ≥ 0; factor `pow(−VP·ŝ, exponent)`; applied to ambient, diffuse and specular,
//!   also for directional lights. Skipped entirely when cutoff is 180.
//! - Distance attenuation only when (k0, k1, k2) ≠ (1, 0, 0) and the light is positional:
//!   `1 / (k0 + k1·d + k2·d²)`.
//! - LIT: diffuse `max(n·L, 0)`, specular `n·L ≤ 0 ? 0 : pow(max(n·h, 0), clamp(s, ±128))`,
//!   with pow(0, y) = 0 (llvmpipe's pow). n·h is clamped at 0, not 1.
//! - Shininess zero on all lit faces ("shininess_is_zero" in Mesa): no half vector; without
//!   attenuation the specular factor is `n·L > 0 ? 1 : 0`. With spot or distance attenuation
//!   Mesa feeds n·L as the LIT exponent, so the specular factor becomes `(n·L)^(n·L)` —
//!   a Mesa quirk (the spec says 1) that is reproduced here.
//! - Two-sided: the back colour uses −n·L, −n·h and the back shininess.
//! - Scene colour: emission + ambient_model · ambient_material; alpha = diffuse alpha.
//! - Colour material replaces the chosen material colours by the vertex colour (the light ×
//!   material products are then formed per vertex).
//! - Colours are clamped to [0, 1] afterwards (NaN becomes 0).

use crate::state::lighting::{
    ColorControl, LightingState, MAT_AMBIENT, MAT_DIFFUSE, MAT_EMISSION, MAT_SPECULAR,
};
use crate::state::State;
use glam::{Vec3, Vec4};

/// What lighting needs of one vertex.
#[derive(Clone, Copy, Debug)]
pub struct LitInput {
    /// Eye-space position.
    pub eye: Vec4,
    /// Eye-space normal after NORMALIZE / RESCALE_NORMAL.
    pub normal: Vec3,
    /// The vertex colour (for colour material).
    pub color: Vec4,
}

/// Lit colours, clamped to [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitOutput {
    pub front: [f32; 4],
    pub back: [f32; 4],
    pub front_spec: [f32; 4],
    pub back_spec: [f32; 4],
}

#[derive(Clone, Copy, Debug)]
enum Kind {
    /// Normalized direction to the light and the infinite-viewer half vector.
    Directional {
        vp: Vec3,
        half: Vec3,
    },
    Positional {
        pos: Vec3,
    },
}

#[derive(Clone, Copy, Debug)]
struct Spot {
    dir: Vec3,
    cos_cutoff: f32,
    exponent: f32,
}

#[derive(Clone, Copy, Debug)]
struct LightConst {
    kind: Kind,
    spot: Option<Spot>,
    atten: Option<Vec3>,
    /// Light ambient, diffuse, specular (rgb), for products formed per vertex.
    color: [Vec3; 3],
    /// light × material products (ambient, diffuse, specular) for front and back.
    prod: [[Vec3; 3]; 2],
}

/// Per-face constants.
#[derive(Clone, Copy, Debug)]
struct FaceConst {
    /// emission + model ambient × ambient (rgb) and diffuse alpha.
    scene: Vec4,
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
    emission: Vec4,
    shininess: f32,
    /// MAT_* bits replaced by the vertex colour (colour material).
    cm: u8,
}

type Routine = fn(&LightSetup, &LitInput) -> LitOutput;

/// Lighting prepared for the current state (only built when LIGHTING is enabled).
pub struct LightSetup {
    lights: Vec<LightConst>,
    faces: [FaceConst; 2],
    model_ambient: Vec3,
    local_viewer: bool,
    shininess_zero: bool,
    separate: bool,
    routine: Routine,
}

/// NORMALIZE_3FV as Mesa does it on the CPU: v / |v| unless |v| is 0.
fn normalize_cpu(v: Vec3) -> Vec3 {
    let len = v.dot(v).sqrt();
    if len != 0.0 {
        v * (1.0 / len)
    } else {
        v
    }
}

/// The shader's normalize: v · rsq(v·v).
#[inline]
fn normalize_rsq(v: Vec3) -> Vec3 {
    v * (1.0 / v.dot(v).sqrt())
}

/// llvmpipe's pow: exp2(y·log2 x), and 0 when x is 0.
#[inline]
fn pow(x: f32, y: f32) -> f32 {
    if x == 0.0 {
        0.0
    } else {
        x.powf(y)
    }
}

/// The LIT instruction's diffuse and specular factors.
#[inline]
fn lit(nl: f32, nh: f32, s: f32) -> (f32, f32) {
    let d = nl.max(0.0);
    let sp = if 0.0 >= nl { 0.0 } else { pow(nh.max(0.0), s.clamp(-128.0, 128.0)) };
    (d, sp)
}

fn v3(c: [f32; 4]) -> Vec3 {
    Vec3::new(c[0], c[1], c[2])
}

fn clamp4(c: Vec4) -> [f32; 4] {
    // max/min return the non-NaN operand, so NaN becomes 0.
    c.to_array().map(|x| x.max(0.0).min(1.0))
}

impl LightSetup {
    pub fn new(st: &State) -> LightSetup {
        let ls: &LightingState = &st.lighting;
        let two = ls.model.two_side;
        let cm_on = st.enables.color_material;
        let cm = |side: usize| if cm_on { ls.color_material_bits(side) } else { 0 };
        let faces: [FaceConst; 2] = std::array::from_fn(|side| {
            let m = &ls.materials[side];
            let amb = v3(ls.model.ambient) * v3(m.ambient) + v3(m.emission);
            FaceConst {
                scene: amb.extend(m.diffuse[3]),
                ambient: Vec4::from_array(m.ambient),
                diffuse: Vec4::from_array(m.diffuse),
                specular: Vec4::from_array(m.specular),
                emission: Vec4::from_array(m.emission),
                shininess: m.shininess,
                cm: cm(side),
            }
        });
        let lights = (0..crate::state::MAX_LIGHTS)
            .filter(|&i| st.enables.light[i])
            .map(|i| {
                let l = &ls.lights[i];
                let p = v3(l.position);
                let directional = l.position[3] == 0.0;
                let kind = if directional {
                    let vp = normalize_cpu(p);
                    Kind::Directional { vp, half: normalize_cpu(vp + Vec3::Z) }
                } else {
                    Kind::Positional { pos: p / l.position[3] }
                };
                let spot = (l.spot_cutoff != 180.0).then(|| Spot {
                    dir: normalize_cpu(Vec3::from_array(l.spot_direction)),
                    cos_cutoff: ((l.spot_cutoff as f64).to_radians().cos() as f32).max(0.0),
                    exponent: l.spot_exponent,
                });
                let attenuated = l.attenuation != [1.0, 0.0, 0.0];
                let atten = (attenuated && !directional).then(|| Vec3::from_array(l.attenuation));
                let color = [v3(l.ambient), v3(l.diffuse), v3(l.specular)];
                let prod = std::array::from_fn(|side| {
                    let m = &ls.materials[side];
                    [color[0] * v3(m.ambient), color[1] * v3(m.diffuse), color[2] * v3(m.specular)]
                });
                LightConst { kind, spot, atten, color, prod }
            })
            .collect();
        let shininess_zero =
            ls.materials[0].shininess == 0.0 && (!two || ls.materials[1].shininess == 0.0);
        let any_cm = faces[0].cm != 0 || (two && faces[1].cm != 0);
        let routine: Routine = match (two, any_cm) {
            (false, false) => light_vertex::<false, false>,
            (false, true) => light_vertex::<false, true>,
            (true, false) => light_vertex::<true, false>,
            (true, true) => light_vertex::<true, true>,
        };
        LightSetup {
            lights,
            faces,
            model_ambient: v3(ls.model.ambient),
            local_viewer: ls.model.local_viewer,
            shininess_zero,
            separate: ls.model.color_control == ColorControl::SeparateSpecular,
            routine,
        }
    }

    /// Light one vertex.
    #[inline]
    pub fn light(&self, input: &LitInput) -> LitOutput {
        (self.routine)(self, input)
    }
}

/// One face's material colours for this vertex (colour material applied).
struct FaceVals {
    scene: Vec4,
    mat: [Vec3; 3],
}

fn face_vals<const CM: bool>(s: &LightSetup, f: &FaceConst, color: Vec4) -> FaceVals {
    if !CM || f.cm == 0 {
        return FaceVals {
            scene: f.scene,
            mat: [f.ambient.truncate(), f.diffuse.truncate(), f.specular.truncate()],
        };
    }
    let pick = |bit: u8, m: Vec4| if f.cm & bit != 0 { color } else { m };
    let amb = pick(MAT_AMBIENT, f.ambient);
    let dif = pick(MAT_DIFFUSE, f.diffuse);
    let spe = pick(MAT_SPECULAR, f.specular);
    let emi = pick(MAT_EMISSION, f.emission);
    let scene = (s.model_ambient * amb.truncate() + emi.truncate()).extend(dif.w);
    FaceVals { scene, mat: [amb.truncate(), dif.truncate(), spe.truncate()] }
}

/// Accumulate one light into one face (`c` colour, `sc` separate specular).
#[inline]
#[allow(clippy::too_many_arguments)]
fn accumulate(
    separate: bool,
    prod: [Vec3; 3],
    att: Option<f32>,
    use_lit: bool,
    nl: f32,
    nh: f32,
    shin: f32,
    c: &mut Vec3,
    sc: &mut Vec3,
) {
    let (mut d, mut sp) = if use_lit {
        lit(nl, nh, shin)
    } else {
        // Mesa's "degenerate lit": no attenuation and zero shininess.
        (nl.max(0.0), if 0.0 < nl { 1.0 } else { 0.0 })
    };
    match att {
        Some(a) => {
            d *= a;
            sp *= a;
            *c += prod[0] * a;
        }
        None => *c += prod[0],
    }
    *c += prod[1] * d;
    if separate {
        *sc += prod[2] * sp;
    } else {
        *c += prod[2] * sp;
    }
}

fn light_vertex<const TWO: bool, const CM: bool>(s: &LightSetup, inp: &LitInput) -> LitOutput {
    let n = inp.normal;
    let v = inp.eye.truncate();
    let front = face_vals::<CM>(s, &s.faces[0], inp.color);
    let back = if TWO {
        face_vals::<CM>(s, &s.faces[1], inp.color)
    } else {
        FaceVals { scene: Vec4::ZERO, mat: [Vec3::ZERO; 3] }
    };
    let mut c0 = front.scene.truncate();
    let mut s0 = Vec3::ZERO;
    let mut c1 = back.scene.truncate();
    let mut s1 = Vec3::ZERO;
    let eye_hat = if s.local_viewer && !s.shininess_zero { normalize_rsq(v) } else { Vec3::ZERO };
    let (shin_f, shin_b) = (s.faces[0].shininess, s.faces[1].shininess);

    for l in &s.lights {
        let (vp, inv_dist, half_inf) = match l.kind {
            Kind::Directional { vp, half } => (vp, None, half),
            Kind::Positional { pos } => {
                let d = pos - v;
                let r = 1.0 / d.dot(d).sqrt();
                (d * r, Some(r), Vec3::ZERO)
            }
        };
        let spot = l.spot.map(|sp| {
            let cos_a = (-vp).dot(sp.dir);
            if sp.cos_cutoff < cos_a {
                pow(cos_a, sp.exponent)
            } else {
                0.0
            }
        });
        let dist_att = match (l.atten, inv_dist) {
            (Some(k), Some(r)) => {
                let d = 1.0 / r;
                Some(1.0 / (k.x + d * k.y + d * d * k.z))
            }
            _ => None,
        };
        let att = match (dist_att, spot) {
            (Some(a), Some(b)) => Some(a * b),
            (a, b) => a.or(b),
        };
        let nl = n.dot(vp);
        // With zero shininess Mesa replicates n·L into every LIT operand (see the note above).
        let (nh, wf, wb) = if s.shininess_zero {
            (nl, nl, -nl)
        } else {
            let h = if s.local_viewer {
                normalize_rsq(vp - eye_hat)
            } else if inv_dist.is_none() {
                half_inf
            } else {
                normalize_rsq(vp + Vec3::Z)
            };
            (n.dot(h), shin_f, shin_b)
        };
        let use_lit = att.is_some() || !s.shininess_zero;
        let prod_f = if CM && s.faces[0].cm != 0 { mul3(l.color, front.mat) } else { l.prod[0] };
        accumulate(s.separate, prod_f, att, use_lit, nl, nh, wf, &mut c0, &mut s0);
        if TWO {
            let prod_b = if CM && s.faces[1].cm != 0 { mul3(l.color, back.mat) } else { l.prod[1] };
            accumulate(s.separate, prod_b, att, use_lit, -nl, -nh, wb, &mut c1, &mut s1);
        }
    }

    let spec_a = if s.separate { 1.0 } else { 0.0 };
    let front_c = clamp4(c0.extend(front.scene.w));
    let front_s = clamp4(s0.extend(spec_a));
    if TWO {
        LitOutput {
            front: front_c,
            back: clamp4(c1.extend(back.scene.w)),
            front_spec: front_s,
            back_spec: clamp4(s1.extend(spec_a)),
        }
    } else {
        LitOutput { front: front_c, back: front_c, front_spec: front_s, back_spec: front_s }
    }
}

#[inline]
fn mul3(a: [Vec3; 3], b: [Vec3; 3]) -> [Vec3; 3] {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

#[cfg(test)]
mod tests;
