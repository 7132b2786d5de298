//! The 2D parameterisations of the sphere of directions: sphere map, latitude/longitude map
//! and dual paraboloid, each with its direction ↔ (s, t) functions and a bilinear lookup
//! ([`EnvMap::sample`]). All directions are in the cube map's own frame (for a sphere map,
//! GL's eye space).
//!
//! Sphere map (GL's SPHERE_MAP, §2.11.4): the map as a mirrored ball seen by a viewer looking
//! down −z. A unit direction r is at m = 2√(rx² + ry² + (rz + 1)²), s = rx/m + ½,
//! t = ry/m + ½. Inverse: (u, v) = (2s − 1, 2t − 1) is the ball's normal h = (u, v,
//! √(1 − u² − v²)), and r reflects the view ray (0, 0, −1) about it: r = (2h_z·u, 2h_z·v,
//! 2h_z² − 1). +z (towards the viewer) is the centre, −z the whole rim. Outside the disc
//! u² + v² > 1 the direction is −z, the rim's limit, so bilinear taps there agree with the
//! rim. r = −z exactly (m = 0) looks up (1, ½), a point of the rim.
//!
//! Latitude/longitude (equirectangular) map, W × H (typically W = 2H): longitude
//! φ = atan2(rx, −rz) ∈ (−π, π] measured from −z towards +x, latitude θ = asin(ry);
//! s = ½ + φ/2π, t = ½ + θ/π. So −z is the centre (½, ½), +x is s = ¾, +z the left/right
//! edge s = 0 ≡ 1, +y the top row (t = 1), −y the bottom row (t = 0, row 0). Inverse:
//! r = (cos θ sin φ, sin θ, −cos θ cos φ). Lookups wrap (REPEAT) in s and clamp in t.
//!
//! Dual paraboloid (Heidrich–Seidel 1998), two N × N images. Front, for rz ≥ 0:
//! s = (rx/(1 + rz) + 1)/2, t = (ry/(1 + rz) + 1)/2; back, for rz < 0:
//! s = (rx/(1 − rz) + 1)/2, t = (ry/(1 − rz) + 1)/2 — the front's formula for r mirrored in
//! z = 0, so a direction on the rim (rz = 0) has the same (s, t) in both images and the
//! images are seen from +z (the back one is not flipped). Inverse on an image, with
//! (u, v) = (2s − 1, 2t − 1), ρ² = u² + v²: r = (2u, 2v, ±(1 − ρ²))/(1 + ρ²) (+ front,
//! − back). Beyond the unit disc this continues into the other hemisphere, so the corners
//! hold the true colours of those directions. In fixed function the front image is reached
//! with REFLECTION_MAP texgen on s, t, r and a texture matrix giving
//! (½rx + ½rz + ½, ½ry + ½rz + ½, ·, 1 + rz) (q divides).

use super::cube::{dot, normalize, CubeMap};
use super::image::{EnvImage, Wrap};

/// Anything that can be looked up by direction (not necessarily unit length).
pub trait EnvMap: Sync {
    /// The map's filtered value towards `dir` (bilinear; see each type).
    fn sample(&self, dir: [f32; 3]) -> [f32; 4];
}

impl EnvMap for CubeMap {
    /// Seamless bilinear ([`CubeMap::sample`]).
    fn sample(&self, dir: [f32; 3]) -> [f32; 4] {
        CubeMap::sample(self, dir)
    }
}

/// A GL sphere map (see the module note).
#[derive(Clone, Debug, PartialEq)]
pub struct SphereMap(pub EnvImage);

impl SphereMap {
    /// (s, t) of a direction.
    pub fn coords(dir: [f32; 3]) -> [f32; 2] {
        let r = normalize(dir);
        let m = 2.0 * (r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0) * (r[2] + 1.0)).sqrt();
        if m.is_nan() || m <= 1e-6 {
            return [1.0, 0.5];
        }
        [r[0] / m + 0.5, r[1] / m + 0.5]
    }

    /// The unit direction shown at (s, t); −z outside the disc.
    pub fn direction(s: f32, t: f32) -> [f32; 3] {
        let (u, v) = (2.0 * s - 1.0, 2.0 * t - 1.0);
        let rr = u * u + v * v;
        if rr.is_nan() || rr >= 1.0 {
            return [0.0, 0.0, -1.0];
        }
        let hz = (1.0 - rr).sqrt();
        normalize([2.0 * hz * u, 2.0 * hz * v, 2.0 * hz * hz - 1.0])
    }
}

impl EnvMap for SphereMap {
    /// Bilinear (CLAMP_TO_EDGE) at [`SphereMap::coords`].
    fn sample(&self, dir: [f32; 3]) -> [f32; 4] {
        let [s, t] = SphereMap::coords(dir);
        self.0.sample_bilinear(s, t, Wrap::ClampToEdge, Wrap::ClampToEdge)
    }
}

/// A latitude/longitude map (see the module note).
#[derive(Clone, Debug, PartialEq)]
pub struct LatLongMap(pub EnvImage);

impl LatLongMap {
    /// The map's (s, t) of a direction.
    pub fn coords(dir: [f32; 3]) -> [f32; 2] {
        let r = normalize(dir);
        let phi = r[0].atan2(-r[2]);
        let theta = r[1].clamp(-1.0, 1.0).asin();
        [0.5 + phi / (2.0 * std::f32::consts::PI), 0.5 + theta / std::f32::consts::PI]
    }

    /// The direction map point (s, t) stands for.
    pub fn direction(s: f32, t: f32) -> [f32; 3] {
        let phi = (s - 0.5) * 2.0 * std::f32::consts::PI;
        let theta = ((t - 0.5) * std::f32::consts::PI).clamp(-std::f32::consts::FRAC_PI_2, std::f32::consts::FRAC_PI_2);
        [theta.cos() * phi.sin(), theta.sin(), -theta.cos() * phi.cos()]
    }
}

impl EnvMap for LatLongMap {
    /// Bilinear, REPEAT in s, CLAMP_TO_EDGE in t.
    fn sample(&self, dir: [f32; 3]) -> [f32; 4] {
        let [s, t] = LatLongMap::coords(dir);
        self.0.sample_bilinear(s, t, Wrap::Repeat, Wrap::ClampToEdge)
    }
}

/// A dual-paraboloid map: `front` for rz ≥ 0, `back` for rz < 0 (see the module note).
#[derive(Clone, Debug, PartialEq)]
pub struct DualParaboloid {
    /// The front (+z) hemisphere's map.
    pub front: EnvImage,
    /// The back (−z) hemisphere's map.
    pub back: EnvImage,
}

impl DualParaboloid {
    /// (front?, s, t) of a direction.
    pub fn coords(dir: [f32; 3]) -> (bool, f32, f32) {
        let r = normalize(dir);
        let front = r[2] >= 0.0;
        let d = 1.0 + r[2].abs();
        (front, (r[0] / d + 1.0) / 2.0, (r[1] / d + 1.0) / 2.0)
    }

    /// The unit direction at (s, t) of the front or back image.
    pub fn direction(front: bool, s: f32, t: f32) -> [f32; 3] {
        let (u, v) = (2.0 * s - 1.0, 2.0 * t - 1.0);
        let rr = u * u + v * v;
        let z = if front { 1.0 - rr } else { rr - 1.0 };
        normalize([2.0 * u, 2.0 * v, z])
    }
}

impl EnvMap for DualParaboloid {
    /// Bilinear (CLAMP_TO_EDGE) in the image the direction selects.
    fn sample(&self, dir: [f32; 3]) -> [f32; 4] {
        let (front, s, t) = DualParaboloid::coords(dir);
        let img = if front { &self.front } else { &self.back };
        img.sample_bilinear(s, t, Wrap::ClampToEdge, Wrap::ClampToEdge)
    }
}

/// The texture matrix (column-major, for glLoadMatrixf in TEXTURE mode) that turns the
/// (s, t, r, q) = (rx, ry, rz, 1) of REFLECTION_MAP texgen into the front (or back)
/// paraboloid image's coordinates: (½rx ± ½rz + ½, ½ry ± ½rz + ½, 0, 1 ± rz), so that after
/// the division by q, (s, t) = [`DualParaboloid::coords`] (the Heidrich–Seidel method in
/// fixed function). Directions of the other hemisphere land beyond the disc (q → 0 at the
/// far pole): draw each half with its own pass and mask, e.g. an alpha of 0 outside the
/// disc and the alpha test.
pub fn paraboloid_texture_matrix(front: bool) -> [f32; 16] {
    let z = if front { 0.5 } else { -0.5 };
    // Rows: s' = (½, 0, z, ½), t' = (0, ½, z, ½), r' = 0, q' = (0, 0, 2z, 1).
    let rows = [[0.5, 0.0, z, 0.5], [0.0, 0.5, z, 0.5], [0.0; 4], [0.0, 0.0, 2.0 * z, 1.0]];
    let mut m = [0.0f32; 16];
    for (r, row) in rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            m[c * 4 + r] = *v;
        }
    }
    m
}

/// Angle between two directions, radians (for tests and error reports).
pub fn angle_between(a: [f32; 3], b: [f32; 3]) -> f32 {
    dot(normalize(a), normalize(b)).clamp(-1.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close2(a: [f32; 2], b: [f32; 2], tol: f32) -> bool {
        (a[0] - b[0]).abs() <= tol && (a[1] - b[1]).abs() <= tol
    }

    #[test]
    fn sphere_map_formula_at_known_directions() {
        // +z → centre; +x: m = 2√2, s = ½ + 1/(2√2); +y likewise in t.
        assert_eq!(SphereMap::coords([0.0, 0.0, 1.0]), [0.5, 0.5]);
        let k = 0.5 + 1.0 / (2.0 * 2f32.sqrt());
        assert!(close2(SphereMap::coords([1.0, 0.0, 0.0]), [k, 0.5], 1e-6));
        assert!(close2(SphereMap::coords([0.0, -3.0, 0.0]), [0.5, 1.0 - k], 1e-6));
        // Almost −z: near the rim (|(u, v)| → 1), and exactly −z: the rim point (1, ½).
        let [s, t] = SphereMap::coords([0.01, 0.0, -1.0]);
        assert!(s > 0.99 && (t - 0.5).abs() < 1e-6, "{s}");
        assert_eq!(SphereMap::coords([0.0, 0.0, -1.0]), [1.0, 0.5]);
        // Inverse: coords(direction(s, t)) = (s, t) inside the disc.
        for (s, t) in [(0.5, 0.5), (0.8, 0.3), (0.1, 0.6), (0.52, 0.97)] {
            let d = SphereMap::direction(s, t);
            assert!(close2(SphereMap::coords(d), [s, t], 1e-5), "{s} {t} {d:?}");
        }
        assert_eq!(SphereMap::direction(0.0, 0.0), [0.0, 0.0, -1.0]);
    }

    #[test]
    fn latlong_convention() {
        assert!(close2(LatLongMap::coords([0.0, 0.0, -1.0]), [0.5, 0.5], 1e-6));
        assert!(close2(LatLongMap::coords([1.0, 0.0, 0.0]), [0.75, 0.5], 1e-6));
        assert!(close2(LatLongMap::coords([-1.0, 0.0, 0.0]), [0.25, 0.5], 1e-6));
        assert_eq!(LatLongMap::coords([0.0, 1.0, 0.0])[1], 1.0, "+y: the top row (any longitude)");
        assert!(close2(LatLongMap::coords([0.0, -1.0, -1.0]), [0.5, 0.25], 1e-6));
        let [s, _] = LatLongMap::coords([0.0, 0.0, 1.0]);
        assert!((s - 1.0).abs() < 1e-6 || s.abs() < 1e-6, "+z is the seam: {s}");
        for (s, t) in [(0.5, 0.5), (0.8, 0.3), (0.1, 0.6), (0.33, 0.97)] {
            assert!(close2(LatLongMap::coords(LatLongMap::direction(s, t)), [s, t], 1e-5), "{s} {t}");
        }
    }

    #[test]
    fn paraboloid_convention() {
        assert_eq!(DualParaboloid::coords([0.0, 0.0, 1.0]), (true, 0.5, 0.5));
        assert_eq!(DualParaboloid::coords([0.0, 0.0, -1.0]), (false, 0.5, 0.5));
        // Rim directions: same (s, t) in both images; +x at (1, ½).
        assert_eq!(DualParaboloid::coords([1.0, 0.0, 0.0]), (true, 1.0, 0.5));
        assert_eq!(DualParaboloid::coords([1.0, 0.0, -1e-9]).1, 1.0);
        // 45° from +z towards +y: t = (sin45/(1 + cos45) + 1)/2 = (tan 22.5° + 1)/2.
        let (f, s, t) = DualParaboloid::coords([0.0, 1.0, 1.0]);
        assert!(f && s == 0.5 && (t - (1.0 + (std::f32::consts::PI / 8.0).tan()) / 2.0).abs() < 1e-6);
        for front in [true, false] {
            for (s, t) in [(0.5, 0.5), (0.8, 0.3), (0.1, 0.6)] {
                let (f, s2, t2) = DualParaboloid::coords(DualParaboloid::direction(front, s, t));
                assert!(f == front && close2([s2, t2], [s, t], 1e-5), "{front} {s} {t}");
            }
        }
        // A corner is beyond the disc: the other hemisphere.
        assert!(DualParaboloid::direction(true, 0.0, 0.0)[2] < 0.0);
    }

    #[test]
    fn paraboloid_texture_matrix_gives_the_coordinates() {
        for (d, front) in [([0.3f32, -0.5, 0.81], true), ([0.0, 0.0, 1.0], true), ([-0.6, 0.2, -0.77], false)] {
            let r = normalize(d);
            let m = paraboloid_texture_matrix(front);
            let v = [r[0], r[1], r[2], 1.0];
            let o: [f32; 4] = std::array::from_fn(|row| (0..4).map(|c| m[c * 4 + row] * v[c]).sum());
            let (f, s, t) = DualParaboloid::coords(r);
            assert_eq!(f, front);
            assert!((o[0] / o[3] - s).abs() < 1e-6 && (o[1] / o[3] - t).abs() < 1e-6, "{d:?}");
        }
    }
}
