//! Cube map face selection (§3.8.6, Table 3.19) and the face adjacency used by seamless
//! filtering (ARB_seamless_cube_map).
//!
//! ## Face selection
//! The major axis is the component of largest magnitude. Ties are broken as llvmpipe does
//! (probed with 2×2 faces and GL_POINTS: (1,1,0) → +Y, (1,1,1) → +Z, (1,−1,0.5) → −Y,
//! (0,−1,−1) → −Z, texels as Table 3.19 predicts): Z wins over Y, Y over X. The face is
//! negative only for a major component < 0, so ±0.0 both count as positive: the zero vector
//! (also sent as (0,0,−0.0), which llvmpipe's interpolation turns into +0.0) selects +Z and,
//! since sc/|ma| is 0/0, gets the face centre (s, t) = (0.5, 0.5) — llvmpipe's result
//! (probe: texel (1, 1) of +Z). Any NaN component makes every comparison
//! false: the face is then chosen by the comparisons that remain (deterministic) and a NaN
//! face coordinate is replaced by 0.5, so no NaN leaves this module. Infinite components:
//! Inf/Inf is NaN → 0.5 as well; finite/Inf → 0 → coordinate 0.5.
//!
//! Faces are numbered as GL orders the targets: 0 = +X, 1 = −X, 2 = +Y, 3 = −Y, 4 = +Z, 5 = −Z.
//!
//! ## Seamless adjacency
//! [`neighbour`] maps a texel position just outside a face (one of i, j equal to −1 or size)
//! to the texel of the adjacent face it stands for, by going through 3D: the texel centre on
//! the face's plane, extended past the edge, has its largest component on the neighbour's
//! axis; projecting it by Table 3.19 lands inside the neighbour's edge row (the index
//! arithmetic is exact: see the test `neighbour_round_trips`).

/// Face numbers in GL target order.
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub const POS_X: usize = 0;
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub const NEG_X: usize = 1;
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub const POS_Y: usize = 2;
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub const NEG_Y: usize = 3;
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub const POS_Z: usize = 4;
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub const NEG_Z: usize = 5;

/// For each face: (sc, tc, ma) as (component index, sign) of r (Table 3.19).
const TABLE: [[(usize, f32); 3]; 6] = [
    [(2, -1.0), (1, -1.0), (0, 1.0)], // +X: sc = −rz, tc = −ry, ma = rx
    [(2, 1.0), (1, -1.0), (0, 1.0)],  // −X: sc = +rz, tc = −ry, ma = rx
    [(0, 1.0), (2, 1.0), (1, 1.0)],   // +Y: sc = +rx, tc = +rz, ma = ry
    [(0, 1.0), (2, -1.0), (1, 1.0)],  // −Y: sc = +rx, tc = −rz, ma = ry
    [(0, 1.0), (1, -1.0), (2, 1.0)],  // +Z: sc = +rx, tc = −ry, ma = rz
    [(0, -1.0), (1, -1.0), (2, 1.0)], // −Z: sc = −rx, tc = −ry, ma = rz
];

/// The face of direction r (see the module note for ties, zeros and NaN).
#[inline]
pub fn face_of(r: [f32; 3]) -> usize {
    let (ax, ay, az) = (r[0].abs(), r[1].abs(), r[2].abs());
    let (axis, v) = if az >= ay && az >= ax {
        (2, r[2])
    } else if ay >= ax {
        (1, r[1])
    } else {
        (0, r[0])
    };
    2 * axis + (v < 0.0) as usize
}

/// (sc, tc, ma) of r for face `f` (Table 3.19).
#[inline]
pub fn face_components(f: usize, r: [f32; 3]) -> (f32, f32, f32) {
    let [a, b, c] = TABLE[f];
    (a.1 * r[a.0], b.1 * r[b.0], c.1 * r[c.0])
}

/// Face and (s, t) of direction r: s = ½(sc/|ma| + 1), t = ½(tc/|ma| + 1).
#[inline]
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub fn project(r: [f32; 3]) -> (usize, f32, f32) {
    let f = face_of(r);
    let (sc, tc, ma) = face_components(f, r);
    let inv = 1.0 / ma.abs();
    (f, fix(0.5 * (sc * inv + 1.0)), fix(0.5 * (tc * inv + 1.0)))
}

#[inline]
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
fn fix(v: f32) -> f32 {
    if v.is_nan() {
        0.5
    } else {
        v
    }
}

/// Derivative of the face coordinates (s, t) of face `f` at r along the direction change `d`
/// (quotient rule on s = ½(sc/|ma| + 1)). Non-finite results are possible for ma = 0; the
/// λ computation turns them into a finite λ.
#[inline]
pub fn face_derivative(f: usize, r: [f32; 3], d: [f32; 3]) -> (f32, f32) {
    let (sc, tc, ma) = face_components(f, r);
    let (dsc, dtc, dma) = face_components(f, d);
    let am = ma.abs();
    let dam = if ma < 0.0 { -dma } else { dma };
    let k = 0.5 / (ma * ma);
    ((dsc * am - sc * dam) * k, (dtc * am - tc * dam) * k)
}

/// The texel of an adjacent face that (i, j) on face `f` stands for, for a `size`×`size`
/// face when exactly one of i, j is −1 or `size` (the other in 0..size). Returns
/// (face, i, j) with i, j in 0..size.
pub fn neighbour(f: usize, i: i32, j: i32, size: u32) -> (usize, i32, i32) {
    let n = size as f64;
    let a = (2.0 * i as f64 + 1.0) / n - 1.0;
    let b = (2.0 * j as f64 + 1.0) / n - 1.0;
    // Point on face f's plane (|ma| = 1): r[sc] = a·sign, r[tc] = b·sign, r[ma] = ±1.
    let [ts, tt, tm] = TABLE[f];
    let mut r = [0f64; 3];
    r[ts.0] = a * ts.1 as f64;
    r[tt.0] = b * tt.1 as f64;
    r[tm.0] = if f & 1 == 0 { 1.0 } else { -1.0 };
    let rf = [r[0] as f32, r[1] as f32, r[2] as f32];
    // The component past the edge has magnitude 1 + 1/n > 1: the face choice has no tie.
    let g = face_of(rf);
    let [gs, gt, gm] = TABLE[g];
    let ma = r[gm.0].abs();
    let s = 0.5 * (gs.1 as f64 * r[gs.0] / ma + 1.0);
    let t = 0.5 * (gt.1 as f64 * r[gt.0] / ma + 1.0);
    let clampi = |v: f64| ((v * n).floor() as i32).clamp(0, size as i32 - 1);
    (g, clampi(s), clampi(t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worked_example() {
        let (f, s, t) = project([5.0, -1.0, 2.0]);
        assert_eq!(f, POS_X);
        assert!((s - 0.3).abs() < 1e-6 && (t - 0.6).abs() < 1e-6, "{s} {t}");
    }

    #[test]
    fn every_row_of_table_3_19() {
        // r with major axis of magnitude 2 and minor components (0.5, −1) in some order:
        // (face, r, expected sc, tc).
        let rows: [(usize, [f32; 3], f32, f32); 6] = [
            (POS_X, [2.0, 0.5, -1.0], 1.0, -0.5),  // sc = −rz, tc = −ry
            (NEG_X, [-2.0, 0.5, -1.0], -1.0, -0.5), // sc = +rz, tc = −ry
            (POS_Y, [0.5, 2.0, -1.0], 0.5, -1.0),  // sc = +rx, tc = +rz
            (NEG_Y, [0.5, -2.0, -1.0], 0.5, 1.0),  // sc = +rx, tc = −rz
            (POS_Z, [0.5, -1.0, 2.0], 0.5, 1.0),   // sc = +rx, tc = −ry
            (NEG_Z, [0.5, -1.0, -2.0], -0.5, 1.0), // sc = −rx, tc = −ry
        ];
        for (face, r, sc, tc) in rows {
            let (f, s, t) = project(r);
            assert_eq!(f, face, "{r:?}");
            assert_eq!((s, t), (0.5 * (sc / 2.0 + 1.0), 0.5 * (tc / 2.0 + 1.0)), "{r:?}");
        }
    }

    #[test]
    fn ties_zero_and_nan() {
        assert_eq!(face_of([1.0, 1.0, 0.0]), POS_Y);
        assert_eq!(face_of([1.0, 1.0, 1.0]), POS_Z);
        assert_eq!(face_of([-1.0, 0.0, 1.0]), POS_Z);
        assert_eq!(face_of([1.0, -1.0, 0.5]), NEG_Y);
        assert_eq!(project([0.0, 0.0, 0.0]), (POS_Z, 0.5, 0.5));
        assert_eq!(project([0.0, 0.0, -0.0]), (POS_Z, 0.5, 0.5));
        assert_eq!(face_of([0.0, -0.0, -0.0]), POS_Z);
        assert_eq!(face_of([0.0, -1.0, -1.0]), NEG_Z);
        assert_eq!(face_of([-0.0, 0.0, 0.0]), POS_Z);
        for r in [[f32::NAN; 3], [f32::NAN, 1.0, 0.0], [f32::INFINITY, 1.0, f32::NEG_INFINITY], [1e30, -1e30, 0.0]] {
            let (f, s, t) = project(r);
            assert!(f < 6 && s.is_finite() && t.is_finite(), "{r:?}: {f} {s} {t}");
        }
    }

    #[test]
    fn neighbour_round_trips() {
        // Stepping off an edge and back must land on the texel we started from, and the
        // neighbour texel must be on its face's edge row/column.
        for size in [1u32, 2, 3, 4, 7, 16] {
            let n = size as i32;
            for f in 0..6 {
                for k in 0..n {
                    for (i, j) in [(-1, k), (n, k), (k, -1), (k, n)] {
                        let (g, gi, gj) = neighbour(f, i, j, size);
                        assert!(g != f && g / 2 != f / 2, "{f} {i} {j} → {g}");
                        assert!(gi == 0 || gi == n - 1 || gj == 0 || gj == n - 1);
                        // Step from (gi, gj) outward towards f: find the out-of-face
                        // position on g that maps back to (f, ·).
                        let back = [(gi - 1, gj), (gi + 1, gj), (gi, gj - 1), (gi, gj + 1)]
                            .into_iter()
                            .filter(|&(x, y)| x < 0 || x >= n || y < 0 || y >= n)
                            .filter(|&(x, y)| (x < 0 || x >= n) != (y < 0 || y >= n))
                            .map(|(x, y)| neighbour(g, x, y, size))
                            .any(|(h, hi, hj)| {
                                h == f && (hi, hj) == (i.clamp(0, n - 1), j.clamp(0, n - 1))
                            });
                        assert!(back, "size {size} face {f} ({i},{j}) → {g} ({gi},{gj})");
                    }
                }
            }
        }
    }

    #[test]
    fn derivative_matches_finite_difference() {
        let r = [0.3f32, -0.2, 0.9];
        let d = [0.01f32, 0.02, -0.005];
        let f = face_of(r);
        let (ds, dt) = face_derivative(f, r, d);
        let (_, s0, t0) = project(r);
        let h = 1e-2f32;
        let (_, s1, t1) = project([r[0] + h * d[0], r[1] + h * d[1], r[2] + h * d[2]]);
        assert!(((s1 - s0) / h - ds).abs() < 1e-4 && ((t1 - t0) / h - dt).abs() < 1e-4);
    }
}

/// [`project`] for fragments 0..n of a chunk at once, written without branches so the loop
/// vectorises: the same comparisons (ties: Z, then Y, then X; a face is negative only when
/// its major component is < 0), the same products and the same NaN rule, hence the same
/// faces and coordinates bit for bit (tested against `project`).
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub fn project_chunk(x: &[f32], y: &[f32], z: &[f32], face: &mut [u8], s: &mut [f32], t: &mut [f32]) {
    project_chunk_body(x, y, z, face, s, t)
}

/// [`project_chunk`] inlined into its caller, so that a caller compiled for AVX2 or
/// AVX-512 (the cube kernel's `simd::multiversion!` instances) vectorises it at that width:
/// the same operations lane for lane (Rust never fuses a·b + c), so the same bits.
#[inline(always)]
pub(crate) fn project_chunk_body(x: &[f32], y: &[f32], z: &[f32], face: &mut [u8], s: &mut [f32], t: &mut [f32]) {
    let n = x.len().min(y.len()).min(z.len()).min(face.len()).min(s.len()).min(t.len());
    for i in 0..n {
        let (rx, ry, rz) = (x[i], y[i], z[i]);
        let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
        let zm = az >= ay && az >= ax;
        let ym = !zm && ay >= ax;
        let ma = if zm { rz } else if ym { ry } else { rx };
        let neg = ma < 0.0;
        // Table 3.19 per major axis and sign.
        let sc = if zm {
            if neg { -rx } else { rx }
        } else if ym {
            rx
        } else if neg {
            rz
        } else {
            -rz
        };
        let tc = if ym {
            if neg { -rz } else { rz }
        } else {
            -ry
        };
        let axis = if zm { 2u8 } else if ym { 1 } else { 0 };
        face[i] = 2 * axis + neg as u8;
        let inv = 1.0 / ma.abs();
        let (fs, ft) = (0.5 * (sc * inv + 1.0), 0.5 * (tc * inv + 1.0));
        s[i] = if fs.is_nan() { 0.5 } else { fs };
        t[i] = if ft.is_nan() { 0.5 } else { ft };
    }
}

#[cfg(test)]
mod chunk_tests {
    use super::*;

    /// Every interesting component value (ties, ±0, NaN, ±Inf, huge and tiny) in every
    /// combination: the chunk projection gives `project`'s bits.
    #[test]
    // 0.7071 is a component value near a face diagonal, not 1/√2 itself.
    #[allow(clippy::approx_constant)]
    fn project_chunk_matches_project() {
        let vals = [0.0f32, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0, -3.0, 1e30, -1e-30, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 0.7071, -0.7071];
        let mut rs = Vec::new();
        for &a in &vals {
            for &b in &vals {
                for &c in &vals {
                    rs.push([a, b, c]);
                }
            }
        }
        let (x, y, z): (Vec<f32>, Vec<f32>, Vec<f32>) = (rs.iter().map(|r| r[0]).collect(), rs.iter().map(|r| r[1]).collect(), rs.iter().map(|r| r[2]).collect());
        let mut face = vec![0u8; rs.len()];
        let (mut s, mut t) = (vec![0f32; rs.len()], vec![0f32; rs.len()]);
        project_chunk(&x, &y, &z, &mut face, &mut s, &mut t);
        for (i, r) in rs.iter().enumerate() {
            let (f, ps, pt) = project(*r);
            assert_eq!((face[i] as usize, s[i].to_bits(), t[i].to_bits()), (f, ps.to_bits(), pt.to_bits()), "{r:?}");
        }
    }
}
