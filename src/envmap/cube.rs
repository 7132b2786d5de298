//! [`CubeMap`]: six square [`EnvImage`] faces in GL's order and orientation, with direction ↔
//! texel functions both ways, exact texel solid angles and a seamless bilinear lookup.
//!
//! Face orientation is GL's Table 3.19 (§3.8.6): for a direction r the face is the major axis
//! (the component of largest magnitude, ma), then
//!
//! ```text
//!  face  sc   tc   ma        s = (sc/|ma| + 1)/2,  t = (tc/|ma| + 1)/2
//!   +X  −rz  −ry   rx        and t = 0 is the first row glTexImage2D reads (row 0 here),
//!   −X  +rz  −ry   rx        so face texel (x, y) has centre s = (x + ½)/N, t = (y + ½)/N.
//!   +Y  +rx  +rz   ry
//!   −Y  +rx  −rz   ry
//!   +Z  +rx  −ry   rz
//!   −Z  −rx  −ry   rz
//! ```
//!
//! Written as three unit vectors per face, S, T and the outward axis M: sc = S·r, tc = T·r,
//! |ma| = M·r, and the point (s, t) of a face is the direction M + (2s − 1)·S + (2t − 1)·T.
//! (S, T, −M) is a right-handed basis for every face, so a camera with x = S, y = T looking
//! along M renders the face as GL reads it (`capture.rs`).
//!
//! Ties (|rx| = |ry| etc.) go to Z, then Y, then X (as llvmpipe; the spec leaves them to the
//! implementation), the sign by `>= 0.0` (so −0.0 counts as positive). The zero vector gives
//! +Z at (½, ½). Non-finite directions give an unspecified face and texel, never a panic.
//!
//! Solid angle of a texel: a face point (a, b) ∈ [−1, 1]² (a = 2s − 1, b = 2t − 1) at unit
//! distance subtends dΩ = (1 + a² + b²)^(−3/2) da db, whose integral over [0, a] × [0, b] is
//! F(a, b) = atan2(a·b, √(1 + a² + b²)); a texel [a₀, a₁] × [b₀, b₁] covers
//! F(a₁, b₁) − F(a₀, b₁) − F(a₁, b₀) + F(a₀, b₀), exactly (computed in f64; the six faces
//! sum to 4π to rounding).

use super::image::EnvImage;

/// A cube map face, in GL's order (TEXTURE_CUBE_MAP_POSITIVE_X + index).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Face {
    /// The +X face (GL_TEXTURE_CUBE_MAP_POSITIVE_X).
    PosX = 0,
    /// The −X face.
    NegX = 1,
    /// The +Y face.
    PosY = 2,
    /// The −Y face.
    NegY = 3,
    /// The +Z face.
    PosZ = 4,
    /// The −Z face.
    NegZ = 5,
}

impl Face {
    /// The faces in GL's target order.
    pub const ALL: [Face; 6] = [Face::PosX, Face::NegX, Face::PosY, Face::NegY, Face::PosZ, Face::NegZ];

    /// The face's index in GL's target order (0 = +X … 5 = −Z).
    pub fn index(self) -> usize {
        self as usize
    }

    /// GL_TEXTURE_CUBE_MAP_POSITIVE_X + index.
    pub fn gl_target(self) -> u32 {
        crate::gl_enums::TEXTURE_CUBE_MAP_POSITIVE_X + self as u32
    }

    /// (S, T, M) of Table 3.19: sc = S·r, tc = T·r, |ma| = M·r (see the module note).
    pub fn axes(self) -> [[f32; 3]; 3] {
        match self {
            Face::PosX => [[0.0, 0.0, -1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]],
            Face::NegX => [[0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0]],
            Face::PosY => [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]],
            Face::NegY => [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]],
            Face::PosZ => [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]],
            Face::NegZ => [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
        }
    }
}

pub(crate) fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn normalize(v: [f32; 3]) -> [f32; 3] {
    let l = dot(v, v).sqrt();
    if l > 0.0 {
        v.map(|c| c / l)
    } else {
        v
    }
}

/// The face a direction selects: the sampler's rule (`texture::cube::face_of`: major axis,
/// ties Z, Y, X, ±0 positive).
pub fn select_face(r: [f32; 3]) -> Face {
    Face::ALL[crate::texture::cube::face_of(r)]
}

/// Table 3.19: the face and (s, t) a direction (any length) looks up.
pub fn direction_to_face(r: [f32; 3]) -> (Face, f32, f32) {
    let f = select_face(r);
    let [sv, tv, mv] = f.axes();
    let ma = dot(mv, r);
    if ma == 0.0 {
        return (f, 0.5, 0.5);
    }
    (f, 0.5 * (dot(sv, r) / ma + 1.0), 0.5 * (dot(tv, r) / ma + 1.0))
}

/// The direction (not normalised, |ma| = 1) of point (s, t) of `face`; s, t beyond [0, 1]
/// extend the face's plane.
pub fn face_to_direction(face: Face, s: f32, t: f32) -> [f32; 3] {
    let [sv, tv, mv] = face.axes();
    let (a, b) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    [0, 1, 2].map(|i| mv[i] + a * sv[i] + b * tv[i])
}

/// Exact solid angle of texel (x, y) of an N × N face (see the module note).
pub fn texel_solid_angle(size: u32, x: u32, y: u32) -> f32 {
    let f = |a: f64, b: f64| (a * b).atan2((1.0 + a * a + b * b).sqrt());
    let n = size as f64;
    let (a0, a1) = (2.0 * x as f64 / n - 1.0, 2.0 * (x + 1) as f64 / n - 1.0);
    let (b0, b1) = (2.0 * y as f64 / n - 1.0, 2.0 * (y + 1) as f64 / n - 1.0);
    (f(a1, b1) - f(a0, b1) - f(a1, b0) + f(a0, b0)) as f32
}

/// Six square faces, `faces[Face::index()]`, each `size` × `size`, oriented as GL reads them.
#[derive(Clone, Debug, PartialEq)]
pub struct CubeMap {
    /// Width and height of every face.
    pub size: u32,
    /// The faces in GL's target order.
    pub faces: [EnvImage; 6],
}

impl CubeMap {
    /// A black cube map.
    pub fn new(size: u32) -> CubeMap {
        CubeMap { size, faces: std::array::from_fn(|_| EnvImage::new(size, size)) }
    }

    /// A cube map whose texels are `f(unit direction of the texel centre)`.
    pub fn from_fn(size: u32, f: impl Fn([f32; 3]) -> [f32; 4]) -> CubeMap {
        let faces = Face::ALL.map(|face| EnvImage::from_fn(size, size, |x, y| f(texel_direction(size, face, x, y))));
        CubeMap { size, faces }
    }

    /// Face `f`.
    pub fn face(&self, f: Face) -> &EnvImage {
        &self.faces[f.index()]
    }

    /// Face `f`, mutably.
    pub fn face_mut(&mut self, f: Face) -> &mut EnvImage {
        &mut self.faces[f.index()]
    }

    /// The unit direction through the centre of texel (x, y) of `face`.
    pub fn texel_direction(&self, face: Face, x: u32, y: u32) -> [f32; 3] {
        texel_direction(self.size, face, x, y)
    }

    /// The texel GL's NEAREST picks for a direction: (⌊s·N⌋, ⌊t·N⌋) clamped to the face.
    pub fn texel_for_direction(&self, r: [f32; 3]) -> (Face, u32, u32) {
        let (f, s, t) = direction_to_face(r);
        let n = self.size as f32;
        let i = |v: f32| ((v * n).floor().max(0.0) as u32).min(self.size.saturating_sub(1));
        (f, i(s), i(t))
    }

    /// NEAREST lookup.
    pub fn sample_nearest(&self, r: [f32; 3]) -> [f32; 4] {
        let (f, x, y) = self.texel_for_direction(r);
        self.face(f).texel(x, y)
    }

    /// Seamless bilinear lookup: GL's LINEAR within the selected face, and a tap that falls
    /// beyond the face's edge is the texel whose centre direction it is, continued into the
    /// face's plane — that is, the nearest texel of the adjacent face (GL 3.2's
    /// TEXTURE_CUBE_MAP_SEAMLESS in spirit; at a cube corner the fourth tap is the corner
    /// texel of one of the two neighbours).
    pub fn sample(&self, r: [f32; 3]) -> [f32; 4] {
        let (f, s, t) = direction_to_face(r);
        let n = self.size as i64;
        let u = s * self.size as f32 - 0.5;
        let v = t * self.size as f32 - 0.5;
        let (fu, fv) = (u.floor(), v.floor());
        let (a, b) = (u - fu, v - fv);
        let (i0, j0) = (fu as i64, fv as i64);
        let mut out = [0.0f32; 4];
        for (j, wy) in [(j0, 1.0 - b), (j0 + 1, b)] {
            for (i, wx) in [(i0, 1.0 - a), (i0 + 1, a)] {
                let w = wx * wy;
                if w == 0.0 {
                    continue;
                }
                let p = if (0..n).contains(&i) && (0..n).contains(&j) {
                    self.face(f).texel(i as u32, j as u32)
                } else {
                    let sz = self.size as f32;
                    self.sample_nearest(face_to_direction(f, (i as f32 + 0.5) / sz, (j as f32 + 0.5) / sz))
                };
                for c in 0..4 {
                    out[c] += w * p[c];
                }
            }
        }
        out
    }
}

/// The unit direction through the centre of texel (x, y) of an N × N `face`.
pub fn texel_direction(size: u32, face: Face, x: u32, y: u32) -> [f32; 3] {
    let n = size as f32;
    normalize(face_to_direction(face, (x as f32 + 0.5) / n, (y as f32 + 0.5) / n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worked_example_and_every_row_of_table_3_19() {
        // gl21-facts.md: r = (5, −1, 2) → +X, sc = −2, tc = 1, (s, t) = (0.3, 0.6).
        let (f, s, t) = direction_to_face([5.0, -1.0, 2.0]);
        assert_eq!(f, Face::PosX);
        assert!((s - 0.3).abs() < 1e-6 && (t - 0.6).abs() < 1e-6, "{s} {t}");
        // Each row with r = major axis·2 + (0.2, 0.4) on the other two, via Table 3.19 directly.
        let rows: [([f32; 3], Face, f32, f32); 6] = [
            ([2.0, 0.4, 0.2], Face::PosX, -0.2 / 2.0, -0.4 / 2.0),
            ([-2.0, 0.4, 0.2], Face::NegX, 0.2 / 2.0, -0.4 / 2.0),
            ([0.2, 2.0, 0.4], Face::PosY, 0.2 / 2.0, 0.4 / 2.0),
            ([0.2, -2.0, 0.4], Face::NegY, 0.2 / 2.0, -0.4 / 2.0),
            ([0.2, 0.4, 2.0], Face::PosZ, 0.2 / 2.0, -0.4 / 2.0),
            ([0.2, 0.4, -2.0], Face::NegZ, -0.2 / 2.0, -0.4 / 2.0),
        ];
        for (r, face, sc, tc) in rows {
            let (f, s, t) = direction_to_face(r);
            assert_eq!(f, face, "{r:?}");
            assert!((s - (sc + 1.0) / 2.0).abs() < 1e-6 && (t - (tc + 1.0) / 2.0).abs() < 1e-6, "{face:?} {s} {t}");
            // And back: the point (s, t) of the face is r / |ma|.
            let d = face_to_direction(f, s, t);
            for i in 0..3 {
                assert!((d[i] - r[i] / 2.0).abs() < 1e-6, "{face:?} {d:?}");
            }
        }
        assert_eq!(select_face([1.0, 1.0, 1.0]), Face::PosZ, "ties: Z first");
        assert_eq!(select_face([1.0, -1.0, 0.5]), Face::NegY, "then Y");
        assert_eq!(direction_to_face([0.0; 3]), (Face::PosZ, 0.5, 0.5));
        let _ = direction_to_face([f32::NAN, 1.0, f32::INFINITY]); // no panic
    }

    #[test]
    fn bases_are_right_handed() {
        // det(S, T, −M) = S · (T × −M) = +1 for every face.
        for f in Face::ALL {
            let [s, t, m] = f.axes();
            let nm = m.map(|c| -c);
            let cross = [t[1] * nm[2] - t[2] * nm[1], t[2] * nm[0] - t[0] * nm[2], t[0] * nm[1] - t[1] * nm[0]];
            assert_eq!(dot(s, cross), 1.0, "{f:?}");
        }
    }

    #[test]
    fn texel_directions_round_trip_and_solid_angles_sum_to_4pi() {
        let c = CubeMap::new(5);
        let mut total = 0.0f64;
        for f in Face::ALL {
            for y in 0..5 {
                for x in 0..5 {
                    assert_eq!(c.texel_for_direction(c.texel_direction(f, x, y)), (f, x, y));
                    total += texel_solid_angle(5, x, y) as f64;
                }
            }
        }
        assert!((total - 4.0 * std::f64::consts::PI).abs() < 1e-5, "{total}");
        // Centre texel of a large face ≈ (2/N)² steradians; a corner texel covers about
        // (1 + 1 + 1)^(−3/2) = 1/5.196 of that (gl21-facts.md) — exactly, to the midpoint
        // rule's O(h²), the density at its centre a = b = 1 − 1/N: (1 + 2a²)^(−3/2) = 1/5.1758.
        let n = 512;
        let centre = texel_solid_angle(n, n / 2, n / 2) as f64;
        let corner = texel_solid_angle(n, 0, 0) as f64;
        let a = 1.0 - 1.0 / n as f64;
        assert!((centre / (2.0 / n as f64).powi(2) - 1.0).abs() < 1e-4, "{centre}");
        assert!((centre / corner / (1.0 + 2.0 * a * a).powf(1.5) - 1.0).abs() < 1e-4, "{}", centre / corner);
    }

    #[test]
    fn seamless_bilinear_blends_across_a_face_edge() {
        // +X red, +Z green, all else black; a 4² cube.
        let mut c = CubeMap::new(4);
        c.faces[Face::PosX.index()] = EnvImage::filled(4, 4, [1.0, 0.0, 0.0, 1.0]);
        c.faces[Face::PosZ.index()] = EnvImage::filled(4, 4, [0.0, 1.0, 0.0, 1.0]);
        // Exactly on the +X/+Z edge (a tie, +Z is selected): half of each.
        let p = c.sample([1.0, 0.0, 1.0]);
        assert!((p[0] - 0.5).abs() < 1e-6 && (p[1] - 0.5).abs() < 1e-6, "{p:?}");
        // A texel centre gives its texel alone.
        let p = c.sample(c.texel_direction(Face::PosX, 1, 2));
        assert_eq!(p, [1.0, 0.0, 0.0, 1.0]);
        // Constant maps stay constant everywhere, corners included.
        let k = CubeMap::from_fn(3, |_| [0.25, 0.5, 0.75, 1.0]);
        for d in [[1.0, 1.0, 1.0], [-1.0, 0.999, -1.0], [0.3, -0.2, 0.9]] {
            let p = k.sample(d);
            // Weights (1 − α)(1 − β) + … sum to 1 within f32 rounding.
            assert!(p.iter().zip([0.25, 0.5, 0.75, 1.0]).all(|(a, b)| (a - b).abs() < 1e-6), "{d:?} {p:?}");
        }
    }
}
