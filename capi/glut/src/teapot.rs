//! The teapot, as freeglut 3.4 builds it: the Utah teapot's Bézier patches evaluated on the
//! CPU — an 8×8 grid per patch for the solid (with normals from the two partial derivatives
//! and (u, v) texture coordinates, drawn with one glDrawElements(GL_TRIANGLES, 9408)) and a
//! 10×10 grid of line strips for the wire teapot.
//!
//! Data: the Utah teapot (Newell's published patches) in its one-quadrant form — 10 patches
//! over 129 control points: rim, body (2), lid (2) and bottom are rotated into the four
//! quadrants, handle (2) and spout (2) are mirrored across the x-y plane — giving 32 patches,
//! in the order and orientation freeglut uses, so the vertices come out in the same order.
//! The model is turned upright (z up → y up), centred (z offset 1.575) and scaled by size/2
//! in the control points; evaluation sums in the same order with f32 arithmetic.
//! The normals of the lid's top row and the bottom's centre row (degenerate patches) are set
//! to ±y. Normals are computed once, at the first size used, as freeglut caches them.

use crate::gl::GL_LINE_STRIP;
use crate::shapes::{draw_solid, draw_wire};
use std::sync::Mutex;

const SOLID_N: usize = 8;
const WIRE_N: usize = 10;
const PATCHES: usize = 32;
const Z_OFFSET: f32 = 1.575;

/// Control point indices of the 10 input patches (rows of 4).
const PATCH_DATA: [[u8; 16]; 10] = [
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],
    [
        12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
    ],
    [
        24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39,
    ],
    [
        40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51,
    ],
    [
        48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63,
    ],
    [
        64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36,
    ],
    [
        73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88,
    ],
    [
        85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100,
    ],
    [
        101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116,
    ],
    [
        113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128,
    ],
];

/// The 129 control points (x, y, z with z up).
#[rustfmt::skip]
const CONTROL_POINTS: [[f32; 3]; 129] = [
    [1.40000, 0.00000, 2.40000], [1.40000, -0.78400, 2.40000], [0.78400, -1.40000, 2.40000], [0.00000, -1.40000, 2.40000],
    [1.33750, 0.00000, 2.53125], [1.33750, -0.74900, 2.53125], [0.74900, -1.33750, 2.53125], [0.00000, -1.33750, 2.53125],
    [1.43750, 0.00000, 2.53125], [1.43750, -0.80500, 2.53125], [0.80500, -1.43750, 2.53125], [0.00000, -1.43750, 2.53125],
    [1.50000, 0.00000, 2.40000], [1.50000, -0.84000, 2.40000], [0.84000, -1.50000, 2.40000], [0.00000, -1.50000, 2.40000],
    [1.75000, 0.00000, 1.87500], [1.75000, -0.98000, 1.87500], [0.98000, -1.75000, 1.87500], [0.00000, -1.75000, 1.87500],
    [2.00000, 0.00000, 1.35000], [2.00000, -1.12000, 1.35000], [1.12000, -2.00000, 1.35000], [0.00000, -2.00000, 1.35000],
    [2.00000, 0.00000, 0.90000], [2.00000, -1.12000, 0.90000], [1.12000, -2.00000, 0.90000], [0.00000, -2.00000, 0.90000],
    [2.00000, 0.00000, 0.45000], [2.00000, -1.12000, 0.45000], [1.12000, -2.00000, 0.45000], [0.00000, -2.00000, 0.45000],
    [1.50000, 0.00000, 0.22500], [1.50000, -0.84000, 0.22500], [0.84000, -1.50000, 0.22500], [0.00000, -1.50000, 0.22500],
    [1.50000, 0.00000, 0.15000], [1.50000, -0.84000, 0.15000], [0.84000, -1.50000, 0.15000], [0.00000, -1.50000, 0.15000],
    [0.00000, 0.00000, 3.15000], [0.00000, -0.00200, 3.15000], [0.00200, 0.00000, 3.15000], [0.80000, 0.00000, 3.15000],
    [0.80000, -0.45000, 3.15000], [0.45000, -0.80000, 3.15000], [0.00000, -0.80000, 3.15000], [0.00000, 0.00000, 2.85000],
    [0.20000, 0.00000, 2.70000], [0.20000, -0.11200, 2.70000], [0.11200, -0.20000, 2.70000], [0.00000, -0.20000, 2.70000],
    [0.40000, 0.00000, 2.55000], [0.40000, -0.22400, 2.55000], [0.22400, -0.40000, 2.55000], [0.00000, -0.40000, 2.55000],
    [1.30000, 0.00000, 2.55000], [1.30000, -0.72800, 2.55000], [0.72800, -1.30000, 2.55000], [0.00000, -1.30000, 2.55000],
    [1.30000, 0.00000, 2.40000], [1.30000, -0.72800, 2.40000], [0.72800, -1.30000, 2.40000], [0.00000, -1.30000, 2.40000],
    [0.00000, 0.00000, 0.00000], [0.00000, -1.42500, 0.00000], [0.79800, -1.42500, 0.00000], [1.42500, -0.79800, 0.00000],
    [1.42500, 0.00000, 0.00000], [0.00000, -1.50000, 0.07500], [0.84000, -1.50000, 0.07500], [1.50000, -0.84000, 0.07500],
    [1.50000, 0.00000, 0.07500], [-1.60000, 0.00000, 2.02500], [-1.60000, -0.30000, 2.02500], [-1.50000, -0.30000, 2.25000],
    [-1.50000, 0.00000, 2.25000], [-2.30000, 0.00000, 2.02500], [-2.30000, -0.30000, 2.02500], [-2.50000, -0.30000, 2.25000],
    [-2.50000, 0.00000, 2.25000], [-2.70000, 0.00000, 2.02500], [-2.70000, -0.30000, 2.02500], [-3.00000, -0.30000, 2.25000],
    [-3.00000, 0.00000, 2.25000], [-2.70000, 0.00000, 1.80000], [-2.70000, -0.30000, 1.80000], [-3.00000, -0.30000, 1.80000],
    [-3.00000, 0.00000, 1.80000], [-2.70000, 0.00000, 1.57500], [-2.70000, -0.30000, 1.57500], [-3.00000, -0.30000, 1.35000],
    [-3.00000, 0.00000, 1.35000], [-2.50000, 0.00000, 1.12500], [-2.50000, -0.30000, 1.12500], [-2.65000, -0.30000, 0.93750],
    [-2.65000, 0.00000, 0.93750], [-2.00000, 0.00000, 0.90000], [-2.00000, -0.30000, 0.90000], [-1.90000, -0.30000, 0.60000],
    [-1.90000, 0.00000, 0.60000], [1.70000, 0.00000, 1.42500], [1.70000, -0.66000, 1.42500], [1.70000, -0.66000, 0.60000],
    [1.70000, 0.00000, 0.60000], [2.60000, 0.00000, 1.42500], [2.60000, -0.66000, 1.42500], [3.10000, -0.66000, 0.82500],
    [3.10000, 0.00000, 0.82500], [2.30000, 0.00000, 2.10000], [2.30000, -0.25000, 2.10000], [2.40000, -0.25000, 2.02500],
    [2.40000, 0.00000, 2.02500], [2.70000, 0.00000, 2.40000], [2.70000, -0.25000, 2.40000], [3.30000, -0.25000, 2.40000],
    [3.30000, 0.00000, 2.40000], [2.80000, 0.00000, 2.47500], [2.80000, -0.25000, 2.47500], [3.52500, -0.25000, 2.49375],
    [3.52500, 0.00000, 2.49375], [2.90000, 0.00000, 2.47500], [2.90000, -0.15000, 2.47500], [3.45000, -0.15000, 2.51250],
    [3.45000, 0.00000, 2.51250], [2.80000, 0.00000, 2.40000], [2.80000, -0.15000, 2.40000], [3.20000, -0.15000, 2.40000],
    [3.20000, 0.00000, 2.40000],
];

/// Bernstein basis value and derivative of degree 3, term `i`, at `x` (freeglut's factoring).
fn bernstein3(i: usize, x: f32) -> (f32, f32) {
    let invx = 1.0 - x;
    match i {
        0 => {
            let t = invx * invx;
            (invx * t, -3.0 * t)
        }
        1 => {
            let t = invx * invx;
            (3.0 * x * t, 3.0 * t - 6.0 * x * invx)
        }
        2 => {
            let t = x * x;
            (3.0 * t * invx, 6.0 * x * invx - 3.0 * t)
        }
        _ => {
            let t = x * x;
            (x * t, 3.0 * t)
        }
    }
}

type Basis = Vec<[f32; 4]>;

fn basis(n: usize) -> (Basis, Basis) {
    let mut b0 = vec![[0.0; 4]; n];
    let mut b1 = vec![[0.0; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        for i in 0..4 {
            (b0[s][i], b1[s][i]) = bernstein3(i, x);
        }
    }
    (b0, b1)
}

/// Copies the first patch's `vals` (n×n×3) into its 3 rotations about y (flag 4) or its
/// mirror across the x-y plane with rows reversed to keep the winding (flag 2).
fn rotate_or_mirror(flag: usize, n: usize, vals: &mut [f32]) {
    let nv = n * n * 3;
    if flag == 4 {
        for o in (0..nv).step_by(3) {
            let (a, b, c) = (vals[o], vals[o + 1], vals[o + 2]);
            vals[nv + o..nv + o + 3].copy_from_slice(&[c, b, -a]);
            vals[2 * nv + o..2 * nv + o + 3].copy_from_slice(&[-a, b, -c]);
            vals[3 * nv + o..3 * nv + o + 3].copy_from_slice(&[-c, b, a]);
        }
    } else if flag == 2 {
        for u in 0..n {
            let from = (n - u - 1) * n * 3;
            let to = nv + u * n * 3;
            for i in (0..n * 3).step_by(3) {
                let (a, b, c) = (vals[from + i], vals[from + i + 1], vals[from + i + 2]);
                vals[to + i..to + i + 3].copy_from_slice(&[a, b, -c]);
            }
        }
    }
}

/// Evaluates one patch into `verts` (and `norms` when given), then its copies.
fn eval_patch(
    cp: &[[[f32; 3]; 4]; 4],
    n: usize,
    b: &(Basis, Basis),
    flag: usize,
    normal_fix: u8,
    verts: &mut [f32],
    norms: Option<&mut [f32]>,
) {
    let (b0, b1) = b;
    let mut nrm = vec![0.0f32; n * n * 3];
    let mut o = 0;
    for u in 0..n {
        for v in 0..n {
            let (mut t1, mut t2) = ([0.0f32; 3], [0.0f32; 3]);
            for i in 0..4 {
                let (mut p0, mut p1) = ([0.0f32; 3], [0.0f32; 3]);
                for j in 0..4 {
                    for k in 0..3 {
                        p0[k] += b0[v][j] * cp[i][j][k];
                        p1[k] += b1[v][j] * cp[i][j][k];
                    }
                }
                for k in 0..3 {
                    verts[o + k] += b0[u][i] * p0[k];
                    t1[k] += b0[u][i] * p1[k];
                    t2[k] += b1[u][i] * p0[k];
                }
            }
            let nx = t1[1] * t2[2] - t1[2] * t2[1];
            let ny = t1[2] * t2[0] - t1[0] * t2[2];
            let nz = t1[0] * t2[1] - t1[1] * t2[0];
            let len = ((nx * nx + ny * ny + nz * nz) as f64).sqrt() as f32;
            nrm[o..o + 3].copy_from_slice(&[nx / len, ny / len, nz / len]);
            o += 3;
        }
    }
    rotate_or_mirror(flag, n, verts);
    if let Some(norms) = norms {
        if normal_fix != 0 {
            let y = if normal_fix == 1 { 1.0 } else { -1.0 };
            for o in (0..n * 3).step_by(3) {
                nrm[o..o + 3].copy_from_slice(&[0.0, y, 0.0]);
            }
        }
        norms[..n * n * 3].copy_from_slice(&nrm);
        rotate_or_mirror(flag, n, norms);
    }
}

struct Teapot {
    scale: f32,
    verts: Vec<f32>,
    norms: Vec<f32>,
    texcs: Vec<f32>,
    idx: Vec<u16>,
}

/// Vertices for `scale` into `t.verts` (normals too when `with_normals`).
fn evaluate(t: &mut Teapot, n: usize, scale: f32, with_normals: bool) {
    let b = basis(n);
    t.verts.iter_mut().for_each(|v| *v = 0.0);
    let mut o = 0;
    for (p, patch) in PATCH_DATA.iter().enumerate() {
        let flag = if p < 6 { 4 } else { 2 };
        let normal_fix = match p {
            3 => 1,
            5 => 2,
            _ => 0,
        };
        let mut cp = [[[0.0f32; 3]; 4]; 4];
        for (i, &k) in patch.iter().enumerate() {
            let c = CONTROL_POINTS[k as usize];
            cp[i / 4][i % 4] = [
                c[0] * scale / 2.0,
                (c[2] - Z_OFFSET) * scale / 2.0,
                -c[1] * scale / 2.0,
            ];
        }
        let len = n * n * 3 * flag;
        let norms = if with_normals {
            Some(&mut t.norms[o..o + len])
        } else {
            None
        };
        eval_patch(
            &cp,
            n,
            &b,
            flag,
            normal_fix,
            &mut t.verts[o..o + len],
            norms,
        );
        o += len;
    }
    t.scale = scale;
}

fn build(n: usize, scale: f32, solid: bool) -> Teapot {
    let nverts = n * n * PATCHES;
    let mut t = Teapot {
        scale,
        verts: vec![0.0; nverts * 3],
        norms: vec![0.0; nverts * 3],
        texcs: Vec::new(),
        idx: Vec::new(),
    };
    evaluate(&mut t, n, scale, true);
    let grid = n * n;
    if solid {
        for _ in 0..PATCHES {
            for r in 0..n {
                for c in 0..n {
                    t.texcs
                        .extend([r as f32 / (n as f32 - 1.0), c as f32 / (n as f32 - 1.0)]);
                }
            }
        }
        for p in 0..PATCHES {
            for r in 0..n - 1 {
                for c in 0..n - 1 {
                    let row1 = (grid * p + r * n + c) as u16;
                    let row2 = row1 + n as u16;
                    t.idx
                        .extend([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1]);
                }
            }
        }
    } else {
        for p in 0..PATCHES {
            for c in 0..n {
                for r in 0..n {
                    t.idx.push((grid * p + r * n + c) as u16);
                }
            }
        }
        for p in 0..PATCHES {
            for r in 0..n {
                for c in 0..n {
                    t.idx.push((grid * p + r * n + c) as u16);
                }
            }
        }
    }
    t
}

static SOLID: Mutex<Option<Teapot>> = Mutex::new(None);
static WIRE: Mutex<Option<Teapot>> = Mutex::new(None);

fn cached(
    cache: &Mutex<Option<Teapot>>,
    n: usize,
    scale: f32,
    solid: bool,
    draw: impl FnOnce(&Teapot),
) {
    let mut guard = cache.lock().unwrap_or_else(|e| e.into_inner());
    match guard.as_mut() {
        Some(t) if t.scale == scale => {}
        Some(t) => evaluate(t, n, scale, false),
        None => *guard = Some(build(n, scale, solid)),
    }
    draw(guard.as_ref().expect("built"));
}

pub fn solid(size: f32) {
    cached(&SOLID, SOLID_N, size, true, |t| {
        draw_solid(
            &t.verts,
            &t.norms,
            Some(&t.texcs),
            Some(&t.idx),
            1,
            t.idx.len(),
        );
    });
}

pub fn wire(size: f32) {
    cached(&WIRE, WIRE_N, size, false, |t| {
        draw_wire(
            &t.verts,
            &t.norms,
            Some(&t.idx),
            PATCHES * WIRE_N * 2,
            WIRE_N,
            GL_LINE_STRIP,
            None,
            0,
            0,
        );
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solid_teapot_has_9408_indices_and_unit_normals() {
        let t = build(SOLID_N, 1.0, true);
        assert_eq!(t.idx.len(), 9408);
        assert_eq!(t.verts.len(), 2048 * 3);
        assert_eq!(t.texcs.len(), 2048 * 2);
        assert!(t.idx.iter().all(|&i| (i as usize) < 2048));
        for n in t.norms.chunks_exact(3) {
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((l - 1.0).abs() < 1e-3, "normal length {l}");
        }
        // Upright and centred: y spans the lid knob (3.15) to the bottom (0) less 1.575, /2.
        let ys = t.verts.chunks_exact(3).map(|v| v[1]);
        let (lo, hi) = ys.fold((f32::MAX, f32::MIN), |(a, b), y| (a.min(y), b.max(y)));
        assert!(
            (lo + 0.7875).abs() < 1e-4 && (hi - 0.7875).abs() < 1e-4,
            "{lo} {hi}"
        );
    }

    #[test]
    fn rescaling_keeps_normals_and_scales_vertices() {
        let a = build(SOLID_N, 1.0, true);
        let mut b = build(SOLID_N, 1.0, true);
        evaluate(&mut b, SOLID_N, 2.0, false);
        assert_eq!(a.norms, b.norms);
        for (x, y) in a.verts.iter().zip(&b.verts) {
            assert!((2.0 * x - y).abs() < 1e-5);
        }
    }

    #[test]
    fn wire_teapot_strips() {
        let t = build(WIRE_N, 1.0, false);
        assert_eq!(t.idx.len(), PATCHES * WIRE_N * 2 * WIRE_N);
    }
}
