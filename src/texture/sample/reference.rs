//! Reference sampler for the tests: slow, f64, written straight from the spec text
//! (§3.8.7–3.8.9) with exact (unquantised) weights, so the fast kernels can be checked
//! against it within the stated fixed-point tolerances. Shares with the fast path only the
//! documented choices that are not arithmetic: llvmpipe's log2 approximation for λ (in f64)
//! and cube.rs's face choice / seamless adjacency (tested on their own in cube.rs).

use super::super::cube;
use super::super::{BaseFormat, Filter, Level, LevelRef, Params, Target, Wrap};

pub(crate) struct RefTex {
    pub target: Target,
    pub params: Params,
    pub levels: Vec<Vec<LevelRef>>,
    pub seamless: bool,
}

/// Result of a reference sample: RGBA in 0..=255 (unrounded), and the λ used.
pub(crate) struct RefOut {
    pub rgba: [f64; 4],
    pub lambda: f64,
    /// NEAREST texel coordinate (u, v) of the chosen level nearest an integer: distance.
    pub edge_dist: f64,
}

fn unpack(t: u32) -> [f64; 4] {
    [0, 8, 16, 24].map(|sh| ((t >> sh) & 255) as f64)
}

fn log2_approx(x: f64) -> f64 {
    if x == 0.0 {
        return -127.0;
    }
    let (m, e) = frexp(x);
    (e - 1) as f64 + (2.0 * m - 1.0)
}

fn frexp(x: f64) -> (f64, i32) {
    let e = x.abs().log2().floor() as i32 + 1;
    let m = x / 2f64.powi(e);
    // Correct for log2 rounding at exact powers of two.
    if m.abs() >= 1.0 {
        (m / 2.0, e + 1)
    } else if m.abs() < 0.5 {
        (m * 2.0, e - 1)
    } else {
        (m, e)
    }
}

impl RefTex {
    fn border(&self, base: BaseFormat) -> [f64; 4] {
        let c = self.params.border_color.map(|v| (v.clamp(0.0, 1.0) as f64 * 255.0).round());
        match base {
            BaseFormat::Alpha => [0.0, 0.0, 0.0, c[3]],
            BaseFormat::Luminance => [c[0], c[0], c[0], 255.0],
            BaseFormat::LuminanceAlpha => [c[0], c[0], c[0], c[3]],
            BaseFormat::Intensity => [c[0]; 4],
            BaseFormat::Rgb => [c[0], c[1], c[2], 255.0],
            BaseFormat::Rgba | BaseFormat::Depth => c,
        }
    }

    /// Texel (i, j) of `l` in inner coordinates, border texels at −1 and n; beyond → None.
    fn texel(l: &Level, i: i64, j: i64) -> Option<[f64; 4]> {
        let b = l.border as i64;
        let bt = if l.height <= 1 { 0 } else { b };
        let (w, h) = (l.inner_width() as i64, l.inner_height() as i64);
        if i < -b || i >= w + b || j < -bt || j >= h + bt {
            return None;
        }
        Some(unpack(l.texels[((j + bt) * l.width as i64 + i + b) as usize]))
    }

    /// s after the wrap mode's reduction/clamp (§3.8.7), as a fraction of the size n.
    fn wrap(mode: Wrap, s: f64, n: f64) -> f64 {
        let edge = |s: f64| s.max(0.5 / n).min(1.0 - 0.5 / n);
        match mode {
            Wrap::Repeat => s - s.floor(),
            Wrap::Clamp => s.clamp(0.0, 1.0),
            Wrap::ClampToEdge => edge(s),
            Wrap::ClampToBorder => s.max(-0.5 / n).min(1.0 + 0.5 / n),
            Wrap::MirroredRepeat => {
                let fl = s.floor();
                let f = s - fl;
                edge(if fl.rem_euclid(2.0) == 1.0 { 1.0 - f } else { f })
            }
        }
    }

    fn sample_level(&self, face: usize, d: usize, linear: bool, s: f64, t: f64, edge_dist: &mut f64) -> [f64; 4] {
        let l = &*self.levels[face][d];
        let d2 = self.target != Target::T1D;
        let (n, m) = (l.inner_width() as i64, l.inner_height() as i64);
        let cube_seam = self.target == Target::Cube && self.seamless;
        let wrap = |k: usize| if cube_seam || (k == 1 && !d2) { Wrap::ClampToEdge } else { self.params.wrap[k] };
        let (mut us, mut vt) = (Self::wrap(wrap(0), s, n as f64) * n as f64, if d2 { Self::wrap(wrap(1), t, m as f64) * m as f64 } else { 0.5 });
        if cube_seam && linear {
            // ARB_seamless_cube_map: no wrap; the 2×2 footprint may leave the face.
            (us, vt) = (s.clamp(0.0, 1.0) * n as f64, t.clamp(0.0, 1.0) * m as f64);
        }
        let bc = self.border(l.base);
        let idx = |i: i64, size: i64, mode: Wrap| match mode {
            Wrap::Repeat => i.rem_euclid(size),
            Wrap::ClampToEdge | Wrap::MirroredRepeat => i.clamp(0, size - 1),
            _ => i,
        };
        if !linear {
            *edge_dist = edge_dist.min((us - us.round()).abs()).min(if d2 { (vt - vt.round()).abs() } else { 1.0 });
            let i = (us.floor() as i64).min(if wrap(0) == Wrap::ClampToBorder { n } else { n - 1 });
            let j = (vt.floor() as i64).min(if wrap(1) == Wrap::ClampToBorder { m } else { m - 1 });
            let (i, j) = (idx(i, n, wrap(0)), if d2 { idx(j, m, wrap(1)) } else { 0 });
            return Self::texel(l, i, j).unwrap_or(bc);
        }
        let (a, b) = (us - 0.5, vt - 0.5);
        let (i0, j0) = (a.floor() as i64, if d2 { b.floor() as i64 } else { 0 });
        let (al, be) = (a - a.floor(), if d2 { b - b.floor() } else { 0.0 });
        let get = |i: i64, j: i64| -> [f64; 4] {
            if cube_seam {
                let out = |v: i64, sz: i64| v < 0 || v >= sz;
                return match (out(i, n), out(j, m)) {
                    (false, false) => Self::texel(l, i, j).unwrap(),
                    (true, true) => {
                        let three = [(i.clamp(0, n - 1), j), (i, j.clamp(0, m - 1)), (i.clamp(0, n - 1), j.clamp(0, m - 1))];
                        let mut acc = [0.0; 4];
                        for (x, y) in three {
                            let v = if out(x, n) || out(y, m) {
                                let (g, gi, gj) = cube::neighbour(face, x as i32, y as i32, n as u32);
                                Self::texel(&self.levels[g][d], gi as i64, gj as i64).unwrap()
                            } else {
                                Self::texel(l, x, y).unwrap()
                            };
                            for c in 0..4 {
                                acc[c] += v[c] / 3.0;
                            }
                        }
                        acc
                    }
                    _ => {
                        let (g, gi, gj) = cube::neighbour(face, i as i32, j as i32, n as u32);
                        Self::texel(&self.levels[g][d], gi as i64, gj as i64).unwrap()
                    }
                };
            }
            let i = idx(i, n, wrap(0));
            let j = if d2 { idx(j, m, wrap(1)) } else { 0 };
            Self::texel(l, i, j).unwrap_or(bc)
        };
        let mut out = [0.0; 4];
        let wts = [((0, 0), (1.0 - al) * (1.0 - be)), ((1, 0), al * (1.0 - be)), ((0, 1), (1.0 - al) * be), ((1, 1), al * be)];
        for ((di, dj), w) in wts {
            if w == 0.0 {
                continue;
            }
            let v = get(i0 + di, j0 + dj);
            for c in 0..4 {
                out[c] += w * v[c];
            }
        }
        out
    }

    /// Sample at (s, t, r) with the per-fragment derivatives and the unit's bias.
    pub fn sample(&self, str_: [f32; 3], dx: [f32; 3], dy: [f32; 3], unit_bias: f32) -> RefOut {
        let p = &self.params;
        let (face, s, t, rho2) = if self.target == Target::Cube {
            let r = str_.map(|v| v as f64);
            let f = cube::face_of(str_);
            let (sc, tc, ma) = comps(f, r);
            let s = 0.5 * (sc / ma.abs() + 1.0);
            let t = 0.5 * (tc / ma.abs() + 1.0);
            let (s, t) = (if s.is_nan() { 0.5 } else { s }, if t.is_nan() { 0.5 } else { t });
            let size = self.levels[0][0].inner_width() as f64;
            let fd = |d: [f32; 3]| {
                // Numeric-free quotient rule on the f64 face components.
                let (dsc, dtc, dma) = comps(f, d.map(|v| v as f64));
                let dam = dma * ma.signum();
                let am = ma.abs();
                let ds = 0.5 * (dsc * am - sc * dam) / (am * am);
                let dt = 0.5 * (dtc * am - tc * dam) / (am * am);
                (ds * size).powi(2) + (dt * size).powi(2)
            };
            (f, s, t, fd(dx).max(fd(dy)))
        } else {
            let l = &self.levels[0][0];
            let w = l.inner_width() as f64;
            let h = if self.target == Target::T2D { l.inner_height() as f64 } else { 0.0 };
            let len = |d: [f32; 3]| (d[0] as f64 * w).powi(2) + (d[1] as f64 * h).powi(2);
            (0, str_[0] as f64, str_[1] as f64, len(dx).max(len(dy)))
        };
        let bias = (p.lod_bias as f64 + unit_bias as f64).clamp(-16.0, 16.0);
        let lambda = (0.5 * log2_approx(rho2) + bias).max(p.min_lod as f64).min(p.max_lod as f64);
        let mag_lin = p.mag_filter != Filter::Nearest;
        let c = if mag_lin && matches!(p.min_filter, Filter::NearestMipmapNearest | Filter::NearestMipmapLinear) { 0.5 } else { 0.0 };
        let q = self.levels[face].len() - 1;
        let mut ed = 1.0f64;
        let rgba = if lambda <= c {
            self.sample_level(face, 0, mag_lin, s, t, &mut ed)
        } else {
            match p.min_filter {
                Filter::Nearest => self.sample_level(face, 0, false, s, t, &mut ed),
                Filter::Linear => self.sample_level(face, 0, true, s, t, &mut ed),
                Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
                    let d = if lambda <= 0.5 { 0 } else { ((lambda + 0.5).ceil() - 1.0) as usize };
                    self.sample_level(face, d.min(q), p.min_filter == Filter::LinearMipmapNearest, s, t, &mut ed)
                }
                Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
                    let lin = p.min_filter == Filter::LinearMipmapLinear;
                    let d = lambda.floor() as usize;
                    if d >= q {
                        self.sample_level(face, q, lin, s, t, &mut ed)
                    } else {
                        let f = lambda - lambda.floor();
                        let a = self.sample_level(face, d, lin, s, t, &mut ed);
                        let b = self.sample_level(face, d + 1, lin, s, t, &mut ed);
                        [0, 1, 2, 3].map(|k| a[k] * (1.0 - f) + b[k] * f)
                    }
                }
            }
        };
        RefOut { rgba, lambda, edge_dist: ed }
    }
}

fn comps(f: usize, r: [f64; 3]) -> (f64, f64, f64) {
    let [x, y, z] = r;
    match f {
        cube::POS_X => (-z, -y, x),
        cube::NEG_X => (z, -y, x),
        cube::POS_Y => (x, z, y),
        cube::NEG_Y => (x, -z, y),
        cube::POS_Z => (x, -y, z),
        _ => (-x, -y, z),
    }
}
