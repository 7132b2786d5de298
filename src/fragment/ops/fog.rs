//! Fog (§3.11): C = f·C_fragment + (1 − f)·C_fog for R, G and B; alpha is unchanged.
//!
//! The fog coordinate c comes from the FOG varying (the vertex stage writes the eye distance
//! or the fog coordinate there, per GL_FOG_COORD_SRC), interpolated perspective-correctly.
//! f is computed per fragment, as llvmpipe's fixed-function fragment shader does, and
//! clamped to [0, 1]:
//! - LINEAR: f = (end − c) / (end − start) (end = start: scale 1, as Mesa's `update_fog_scale`);
//! - EXP:    f = e^(−density·c);
//! - EXP2:   f = e^(−(density·c)²).

use crate::state::fragment::{FogMode, FogState};

/// Fog constants precomputed from [`FogState`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogK {
    pub mode: FogMode,
    pub density: f32,
    pub end: f32,
    /// 1 / (end − start), or 1 when end = start.
    pub scale: f32,
    pub color: [f32; 3],
}

impl FogK {
    pub fn new(s: &FogState) -> FogK {
        let d = s.end - s.start;
        FogK {
            mode: s.mode,
            density: s.density,
            end: s.end,
            scale: if d == 0.0 { 1.0 } else { 1.0 / d },
            color: [s.color[0], s.color[1], s.color[2]],
        }
    }
}

/// The fog factor f for fog coordinate `c`, in [0, 1] (NaN → 0, i.e. full fog colour).
#[inline(always)]
pub fn factor(mode: FogMode, k: &FogK, c: f32) -> f32 {
    let f = match mode {
        FogMode::Linear => (k.end - c) * k.scale,
        FogMode::Exp => (-k.density * c).exp(),
        FogMode::Exp2 => {
            let d = k.density * c;
            (-(d * d)).exp()
        }
    };
    crate::fragment::convert::sat01(f)
}

/// Blend `rgba` toward the fog colour by fog factor f.
#[inline(always)]
pub fn apply(k: &FogK, f: f32, rgba: &mut [f32; 4]) {
    for (c, fc) in rgba.iter_mut().zip(k.color) {
        *c = f * *c + (1.0 - f) * fc;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn k(mode: FogMode, density: f32, start: f32, end: f32) -> FogK {
        FogK::new(&FogState { mode, density, start, end, color: [1.0, 0.5, 0.0, 1.0], ..Default::default() })
    }

    #[test]
    fn factors_by_hand() {
        let lin = k(FogMode::Linear, 1.0, 2.0, 10.0);
        assert_eq!(factor(FogMode::Linear, &lin, 2.0), 1.0);
        assert_eq!(factor(FogMode::Linear, &lin, 6.0), 0.5);
        assert_eq!(factor(FogMode::Linear, &lin, 10.0), 0.0);
        assert_eq!(factor(FogMode::Linear, &lin, 20.0), 0.0, "clamped below");
        assert_eq!(factor(FogMode::Linear, &lin, 0.0), 1.0, "clamped above");
        let e = k(FogMode::Exp, 0.5, 0.0, 1.0);
        assert!((factor(FogMode::Exp, &e, 2.0) - (-1.0f32).exp()).abs() < 1e-7);
        let e2 = k(FogMode::Exp2, 0.5, 0.0, 1.0);
        assert!((factor(FogMode::Exp2, &e2, 4.0) - (-4.0f32).exp()).abs() < 1e-7);
        // end = start: scale 1, f = end − c.
        let same = k(FogMode::Linear, 1.0, 3.0, 3.0);
        assert_eq!(factor(FogMode::Linear, &same, 2.5), 0.5);
        assert_eq!(factor(FogMode::Exp, &e, f32::NAN), 0.0);
    }

    #[test]
    fn apply_mixes_rgb_only() {
        let lin = k(FogMode::Linear, 1.0, 0.0, 1.0);
        let mut c = [0.0, 1.0, 0.5, 0.25];
        apply(&lin, 0.25, &mut c);
        assert_eq!(c, [0.75, 0.625, 0.125, 0.25]);
    }
}
