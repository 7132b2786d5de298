//! Planar projected shadows where the matrix fails. For the receiver plane n·p + D = 0
//! (P = (n, D)) and a point light L = (Lx, Ly, Lz, 1), the shadow matrix is
//!
//! ```text
//!   M = (P·L) I − L Pᵀ,   M_ij = (P·L) δ_ij − L_i P_j      (P·L = n·L + D)
//! ```
//!
//! so that M v = (P·L) v − (P·v) L lies on the plane (P·(Mv) = 0) and on the line from L
//! through v. Here the plane is z = 0 (P = (0, 0, 1, 0)), the view orthographic straight down
//! −z (eye = window − 8.5: integer x ↔ pixel x + 8), and M is the modelview:
//! - light above the plane (P·L > 0): w' = P·L − Lw (P·v) > 0 for points below the light;
//! - light on the plane (P·L = 0): M = −L Pᵀ has rank 1, every vertex maps to the multiple
//!   −z·L of L: the shadow is a single point (zero area, nothing drawn);
//! - light below the plane, object above (P·L < 0): w' < 0 for every vertex: outside the
//!   clip volume, nothing drawn; −M (the same projective map) draws the "false shadow";
//! - vertices farther from the plane than the light (P·v > P·L): w' < 0, clipped (§2.12).

use crate::*;
use glemu::gl_enums as gl;
use glemu::Cmd;
use std::collections::BTreeSet;

const PLANE: [f32; 4] = [0.0, 0.0, 1.0, 0.0];

/// The shadow matrix, column-major for glLoadMatrixf (m[4·col + row] = M[row][col]).
fn shadow_matrix(p: [f32; 4], l: [f32; 4]) -> [f32; 16] {
    let pl = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
    let mut m = [0.0; 16];
    for row in 0..4 {
        for col in 0..4 {
            m[4 * col + row] = if row == col { pl } else { 0.0 } - l[row] * p[col];
        }
    }
    m
}

/// Draw `prims` (mode, vertices) under modelview `m`, twice; the drawn pixels.
fn draw(m: [f32; 16], prims: &[(u32, Vec<[f32; 3]>)]) -> BTreeSet<(u32, u32)> {
    let mut c = twice(|| {
        let mut c = ctx(16, 16);
        setup_ortho(&mut c, 16, 16);
        ok(&mut c, &[Cmd::LoadMatrix(m), Cmd::Color([1.0; 4])]);
        for (mode, vs) in prims {
            let mut cmds = vec![Cmd::Begin(*mode)];
            cmds.extend(vs.iter().map(|v| Cmd::Vertex([v[0], v[1], v[2], 1.0])));
            cmds.push(Cmd::End);
            ok(&mut c, &cmds);
        }
        c
    });
    for (x, y) in drawn(&mut c, BLACK) {
        assert_eq!(px(&mut c, x, y), [255; 4]);
    }
    drawn(&mut c, BLACK).into_iter().collect()
}

fn square(h: f32, z: f32) -> (u32, Vec<[f32; 3]>) {
    (gl::QUADS, vec![[-h, -h, z], [h, -h, z], [h, h, z], [-h, h, z]])
}

fn block(x0: u32, x1: u32, y0: u32, y1: u32) -> BTreeSet<(u32, u32)> {
    (x0..=x1).flat_map(|x| (y0..=y1).map(move |y| (x, y))).collect()
}

#[test]
fn the_matrix_as_written() {
    // L = (0, 0, 4, 1): P·L = 4; M = diag(4, 4, 0, 4) with M_32 = −1: x' = 4x, y' = 4y,
    // z' = 0, w' = 4 − z.
    let m = shadow_matrix(PLANE, [0.0, 0.0, 4.0, 1.0]);
    assert_eq!(m, [4.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 4.0]);
    // A square of half-size 1.1 at z = 2 casts one of half-size 2.2 (×4/2): eye −2..2 → pixels 6..10.
    assert_eq!(draw(m, &[square(1.1, 2.0)]), block(6, 10, 6, 10));
}

#[test]
fn light_on_the_receiver_plane_degenerates() {
    for l in [[0.0, 0.0, 0.0, 1.0], [1.0, -2.0, 0.0, 1.0]] {
        let m = shadow_matrix(PLANE, l);
        // Rank 1: only the third column (P's z) is non-zero, and it is −L.
        let nonzero: Vec<usize> = (0..16).filter(|&i| m[i] != 0.0).collect();
        assert!(nonzero.iter().all(|&i| (8..12).contains(&i)), "{m:?}");
        // Objects above (w' = −z < 0: clipped) and below (w' > 0: every vertex at L's
        // point, zero area) draw nothing, and raise no error.
        assert!(draw(m, &[square(1.1, 2.0)]).is_empty(), "{l:?} above");
        assert!(draw(m, &[square(1.1, -2.0)]).is_empty(), "{l:?} below");
        assert!(draw(m, &[(gl::TRIANGLES, vec![[-3.0, -3.0, 1.0], [3.0, -3.0, 2.0], [0.0, 3.0, -1.0]])]).is_empty(), "{l:?} straddling");
    }
}

#[test]
fn light_below_the_plane() {
    // L = (0, 0, −4, 1), object at z = 2 on the other side of the plane: P·L = −4,
    // w' = −4 − z = −6 < 0 for every vertex: outside the clip volume, nothing drawn.
    let l = [0.0, 0.0, -4.0, 1.0];
    let m = shadow_matrix(PLANE, l);
    assert!(draw(m, &[square(3.1, 2.0)]).is_empty());
    // −M is the same projective map with w' > 0: the plane point between light and object,
    // x' / w' = 4x/6: half-size 3.1 → 2.07, pixels 6..10 — the "false shadow" a sign
    // convention draws.
    let neg = m.map(|x| -x);
    assert_eq!(draw(neg, &[square(3.1, 2.0)]), block(6, 10, 6, 10));
}

#[test]
fn vertices_behind_the_light_are_clipped() {
    let m = shadow_matrix(PLANE, [0.0, 0.0, 4.0, 1.0]);
    // Points: z = 3 (w' = 1, drawn at 4x) and z = 5 (w' = −1: outside the clip volume).
    assert_eq!(draw(m, &[(gl::POINTS, vec![[0.5, 0.25, 3.0]])]), BTreeSet::from([(10, 9)]));
    assert!(draw(m, &[(gl::POINTS, vec![[0.5, 0.25, 5.0]])]).is_empty());
    // A triangle straddling z = 4: its part below the light projects towards infinity, its
    // part above must be clipped away (not drawn through a division by a negative w).
    // Compare with the part z ≤ 3.99 cut in object space (what remains beyond projects
    // more than 100 pixels off screen): the same pixels except where the two clipped
    // polygons' snapped vertices (1/256 pixel) put a pixel centre on the other side of a
    // shared edge.
    let tri = (gl::TRIANGLES, vec![[-1.0, -1.0, 3.0], [1.0, -1.0, 3.0], [0.0, 0.5, 5.0]]);
    let t = 0.495f32; // z = 3 + 2t = 3.99 on both long edges
    let cut = (gl::QUADS, vec![[-1.0, -1.0, 3.0], [1.0, -1.0, 3.0], [1.0 - t, -1.0 + 1.5 * t, 3.99], [-1.0 + t, -1.0 + 1.5 * t, 3.99]]);
    let a = draw(m, &[tri]);
    let b = draw(m, &[cut]);
    let diff = a.symmetric_difference(&b).count();
    assert!(a.len() > 30 && diff <= 4, "{} vs {} pixels, {diff} differ", a.len(), b.len());
    // The near part stretches downwards from the bottom edge y' = −4 (pixel row 4) and off
    // screen (y < 0 on both long edges at z = 4); the far part's "anti-image" — what a
    // division by the negative w would draw, e.g. the apex (0, 0.5, 5) at (0, −2), pixel
    // (8, 6) — is absent.
    assert!(a.iter().all(|&(_, y)| y <= 4), "{a:?}");
    assert_eq!(a.len(), 16 * 4 - 4, "rows 0..3, less the corners outside the long edges: {a:?}");
}
