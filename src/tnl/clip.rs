//! Clipping in homogeneous clip space (§2.12), after Mesa's draw module (draw_pipe_clip.c),
//! which llvmpipe uses.
//!
//! Planes, in the order they are applied (bit i of the clip mask):
//! 0: w − x ≥ 0, 1: x + w ≥ 0, 2: w − y ≥ 0, 3: y + w ≥ 0, 4: z + w ≥ 0 (near),
//! 5: w − z ≥ 0 (far), 6 + i: user plane i (`ClipVertex::user[i]` ≥ 0).
//! Only planes some input vertex is outside of are applied.
//!
//! Polygons (Sutherland–Hodgman, as Mesa):
//! - A new vertex is interpolated from whichever end of the edge is nearer the plane
//!   (the inside one on a tie): `base + t·(other − base)`, t = d_base / (d_base − d_other).
//!   This is symmetric, so the two polygons sharing an edge get bit-identical new vertices.
//! - Edge flags (for glPolygonMode LINE/POINT): an edge leaving across a frustum plane gets
//!   flag false (no line along the view-volume boundary); across a user plane it gets true
//!   (the cut is outlined — Mesa copies NVIDIA here); an edge coming back inside keeps the
//!   flag of the edge it is part of.
//! - Any non-finite clip coordinate or distance drops the primitive; output vertices with
//!   w ≤ 0 (possible only for degenerate input) drop it too.
//! - Flat shading: the caller keeps the provoking vertex's colour; clipping does not track it.
//!
//! Lines and points follow llvmpipe, which sets the draw module's "guard band" for points and
//! lines: they are clipped against near/far and the user planes only, not x/y (the rasterizer
//! limits them to the framebuffer and scissor box). A line entirely outside one x/y plane, or
//! with both ends at w ≤ 0, is dropped; a point outside near/far/user planes is dropped, one
//! outside only x/y planes is kept when w > 0 (so a wide point partly on screen is drawn).

use super::{slot, ClipVertex};
use crate::state::MAX_CLIP_PLANES;

/// Outcode bit: outside some enabled user plane (disabled planes have distance 0).
pub const OUT_USER: u8 = 1 << 6;
/// Outcode bit: a clip coordinate or user distance is NaN or infinite.
pub const OUT_NONFINITE: u8 = 1 << 7;
/// The x/y frustum bits.
pub const OUT_XY: u8 = 0x0f;
/// All frustum bits.
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub const OUT_FRUSTUM: u8 = 0x3f;

/// Signed distance to plane `k` (see the module note); ≥ 0 is inside.
#[inline]
fn dist(v: &ClipVertex, k: usize) -> f32 {
    let [x, y, z, w] = v.clip;
    match k {
        0 => w - x,
        1 => x + w,
        2 => w - y,
        3 => y + w,
        4 => z + w,
        5 => w - z,
        _ => v.user[k - 6],
    }
}

fn finite(v: &ClipVertex) -> bool {
    v.clip.iter().chain(v.user.iter()).all(|c| c.is_finite())
}

/// Bits 0–5: outside that frustum plane; [`OUT_USER`]: outside a user plane; [`OUT_NONFINITE`].
/// A primitive whose vertices' outcodes OR to 0 needs no clipping.
#[inline]
pub fn outcode(v: &ClipVertex) -> u8 {
    if !finite(v) {
        return OUT_NONFINITE;
    }
    let mut c = 0u8;
    for k in 0..6 {
        if dist(v, k) < 0.0 {
            c |= 1 << k;
        }
    }
    if v.user.iter().any(|&d| d < 0.0) {
        c |= OUT_USER;
    }
    c
}

/// The full clip mask (bit 6 + i per user plane i in `user_mask`). `None` if non-finite.
fn clip_mask(v: &ClipVertex, user_mask: u8) -> Option<u16> {
    if !finite(v) {
        return None;
    }
    let mut m = 0u16;
    for k in 0..6 + MAX_CLIP_PLANES {
        let enabled = k < 6 || user_mask & (1 << (k - 6)) != 0;
        if enabled && dist(v, k) < 0.0 {
            m |= 1 << k;
        }
    }
    Some(m)
}

/// `base + t·(other − base)` for everything that is interpolated.
fn interp(t: f32, base: &ClipVertex, other: &ClipVertex) -> ClipVertex {
    let lerp = |b: f32, o: f32| b + t * (o - b);
    let mut r = *base;
    for i in 0..4 {
        r.clip[i] = lerp(base.clip[i], other.clip[i]);
    }
    for i in 0..MAX_CLIP_PLANES {
        r.user[i] = lerp(base.user[i], other.user[i]);
    }
    for i in 0..slot::COUNT {
        r.attr[i] = lerp(base.attr[i], other.attr[i]);
    }
    r
}

/// Clip the convex polygon `poly` (edge i runs from vertex i to i + 1, its flag on vertex i)
/// against the view volume and the user planes in `user_mask`. `out` receives the clipped
/// polygon (empty when nothing is left); fan it from `out[0]`.
pub fn clip_polygon(poly: &[ClipVertex], user_mask: u8, out: &mut Vec<ClipVertex>) {
    out.clear();
    if poly.len() < 3 {
        return;
    }
    let (mut any, mut all) = (0u16, u16::MAX);
    for v in poly {
        let Some(m) = clip_mask(v, user_mask) else { return };
        any |= m;
        all &= m;
    }
    if any == 0 {
        out.extend_from_slice(poly);
        return;
    }
    if all != 0 {
        return;
    }
    // Each plane adds at most one vertex to a convex polygon; more means garbage input.
    let cap = poly.len() + 2 * (6 + MAX_CLIP_PLANES);
    let mut cur: Vec<ClipVertex> = poly.to_vec();
    let mut next: Vec<ClipVertex> = Vec::with_capacity(cap);
    let mut planes = any;
    while planes != 0 && cur.len() >= 3 {
        let k = planes.trailing_zeros() as usize;
        planes &= planes - 1;
        let user_plane = k >= 6;
        next.clear();
        let n = cur.len();
        let mut prev = cur[0];
        let mut dp_prev = dist(&prev, k);
        if !dp_prev.is_finite() {
            return;
        }
        for i in 1..=n {
            let v = cur[i % n];
            let dp = dist(&v, k);
            if !dp.is_finite() || next.len() + 2 > cap {
                return;
            }
            let crossing = if dp_prev >= 0.0 {
                next.push(prev);
                dp < 0.0
            } else {
                dp >= 0.0
            };
            if crossing {
                let denom = dp - dp_prev;
                let nv = if dp < 0.0 {
                    // Leaving: interpolate from the nearer end.
                    let mut nv = if -dp < dp_prev {
                        interp(dp / denom, &v, &prev)
                    } else {
                        interp(-dp_prev / denom, &prev, &v)
                    };
                    nv.edge = user_plane;
                    nv
                } else {
                    let mut nv = if -dp_prev < dp {
                        interp(-dp_prev / denom, &prev, &v)
                    } else {
                        interp(dp / denom, &v, &prev)
                    };
                    nv.edge = prev.edge;
                    nv
                };
                next.push(nv);
            }
            prev = v;
            dp_prev = dp;
        }
        std::mem::swap(&mut cur, &mut next);
    }
    if cur.len() >= 3 && cur.iter().all(|v| v.clip[3] > 0.0 && v.clip.iter().all(|c| c.is_finite()))
    {
        out.extend_from_slice(&cur);
    }
}

/// Clip a line (see the module note: near/far and user planes only, as llvmpipe).
/// `None` when nothing is left.
pub fn clip_line(a: &ClipVertex, b: &ClipVertex, user_mask: u8) -> Option<(ClipVertex, ClipVertex)> {
    clip_line_to(a, b, user_mask, false)
}

/// Clip a line against the whole view volume and the user planes (§2.12), x and y too:
/// what selection counts (Mesa clips there as the spec does).
pub fn clip_line_all(a: &ClipVertex, b: &ClipVertex, user_mask: u8) -> Option<(ClipVertex, ClipVertex)> {
    clip_line_to(a, b, user_mask, true)
}

fn clip_line_to(a: &ClipVertex, b: &ClipVertex, user_mask: u8, xy: bool) -> Option<(ClipVertex, ClipVertex)> {
    let ma = clip_mask(a, user_mask)?;
    let mb = clip_mask(b, user_mask)?;
    if ma & mb != 0 {
        return None;
    }
    let mask = if xy { ma | mb } else { (ma | mb) & !(OUT_XY as u16) };
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    let mut planes = mask;
    while planes != 0 {
        let k = planes.trailing_zeros() as usize;
        planes &= planes - 1;
        let (d0, d1) = (dist(a, k), dist(b, k));
        if d1 < 0.0 {
            t1 = t1.max(d1 / (d1 - d0));
        }
        if d0 < 0.0 {
            t0 = t0.max(d0 / (d0 - d1));
        }
        if t0 + t1 >= 1.0 {
            return None;
        }
    }
    let na = if ma & mask != 0 { interp(t0, a, b) } else { *a };
    let nb = if mb & mask != 0 { interp(t1, b, a) } else { *b };
    // Ends at w ≤ 0 remain only for degenerate input (w = z = 0); drop them.
    if !(na.clip[3] > 0.0 && nb.clip[3] > 0.0) {
        return None;
    }
    Some((na, nb))
}

/// Whether a point lies inside the whole view volume and the user planes (§2.12): what
/// selection counts.
pub fn point_inside(v: &ClipVertex, user_mask: u8) -> bool {
    clip_mask(v, user_mask) == Some(0) && v.clip[3] > 0.0
}

/// Whether a point survives clipping (see the module note).
pub fn point_visible(v: &ClipVertex, user_mask: u8) -> bool {
    match clip_mask(v, user_mask) {
        None => false,
        Some(0) => true,
        Some(m) => m & !(OUT_XY as u16) == 0 && v.clip[3] > 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cv(clip: [f32; 4], r: f32) -> ClipVertex {
        let mut v = ClipVertex { clip, ..ClipVertex::default() };
        v.attr[slot::FRONT] = r;
        v
    }

    /// Every vertex is inside every frustum plane, allowing float rounding of the clip
    /// computation (1e-6 relative to w).
    fn assert_inside(poly: &[ClipVertex]) {
        for v in poly {
            let [x, y, z, w] = v.clip;
            let e = 1e-6 * w.abs().max(1.0);
            assert!(
                w > 0.0 && x.abs() <= w + e && y.abs() <= w + e && z.abs() <= w + e,
                "{:?}",
                v.clip
            );
        }
    }

    #[test]
    fn outcodes() {
        assert_eq!(outcode(&cv([0.0, 0.0, 0.0, 1.0], 0.0)), 0);
        assert_eq!(outcode(&cv([2.0, 0.0, 0.0, 1.0], 0.0)), 1);
        assert_eq!(outcode(&cv([0.0, 0.0, -2.0, 1.0], 0.0)), 1 << 4);
        let mut v = cv([0.0, 0.0, 0.0, 1.0], 0.0);
        v.user[3] = -0.5;
        assert_eq!(outcode(&v), OUT_USER);
        assert_eq!(outcode(&cv([f32::NAN, 0.0, 0.0, 1.0], 0.0)), OUT_NONFINITE);
    }

    #[test]
    fn triangle_crossing_the_near_plane() {
        let a = cv([0.0, 0.0, -2.0, 1.0], 1.0); // z + w = −1: outside near
        let b = cv([0.0, 0.5, 0.0, 1.0], 0.0);
        let c = cv([0.5, 0.0, 0.0, 1.0], 0.0);
        let mut out = Vec::new();
        clip_polygon(&[a, b, c], 0, &mut out);
        assert_eq!(out.len(), 4);
        assert_inside(&out);
        // New vertices on the near plane, halfway along AB and CA (|d| equal at both ends).
        assert_eq!(out[0].clip, [0.0, 0.25, -1.0, 1.0]);
        assert_eq!(out[0].attr[slot::FRONT], 0.5);
        assert_eq!(out[3].clip, [0.25, 0.0, -1.0, 1.0]);
        assert_eq!((out[1].clip, out[2].clip), (b.clip, c.clip));
        // Edge flags: the cut along the near plane is not an edge; the rest keep theirs.
        assert_eq!(out.iter().map(|v| v.edge).collect::<Vec<_>>(), vec![true, true, true, false]);
    }

    #[test]
    fn shared_edges_get_identical_new_vertices() {
        let p = cv([0.3, 0.1, -3.0, 1.0], 0.7);
        let q = cv([-0.2, 0.4, 0.5, 1.0], 0.1);
        let r = cv([0.6, -0.5, 0.2, 1.0], 0.0);
        let s = cv([-0.7, -0.6, 0.1, 1.0], 0.0);
        let (mut o1, mut o2) = (Vec::new(), Vec::new());
        clip_polygon(&[p, q, r], 0, &mut o1); // edge p→q
        clip_polygon(&[q, p, s], 0, &mut o2); // edge q→p
        let on_plane = |o: &[ClipVertex]| -> Vec<ClipVertex> {
            o.iter()
                .filter(|v| {
                    v.clip != p.clip && v.clip != q.clip && v.clip != r.clip && v.clip != s.clip
                })
                .copied()
                .collect()
        };
        let n1 = on_plane(&o1);
        let n2 = on_plane(&o2);
        let shared = |v: &ClipVertex| n2.iter().any(|w| w.clip == v.clip && w.attr == v.attr);
        assert!(n1.iter().any(shared), "{n1:?} vs {n2:?}");
    }

    #[test]
    fn polygon_entirely_outside_is_dropped() {
        let mut out = vec![ClipVertex::default()];
        let t = [
            cv([2.0, 0.0, 0.0, 1.0], 0.0),
            cv([3.0, 1.0, 0.0, 1.0], 0.0),
            cv([2.5, -1.0, 0.0, 1.0], 0.0),
        ];
        clip_polygon(&t, 0, &mut out);
        assert!(out.is_empty());
        // Outside different planes, yet the triangle misses the volume (corner case).
        let t = [
            cv([2.2, 0.0, 0.0, 1.0], 0.0),
            cv([0.0, 2.2, 0.0, 1.0], 0.0),
            cv([3.0, 3.0, 0.0, 1.0], 0.0),
        ];
        clip_polygon(&t, 0, &mut out);
        assert!(out.is_empty(), "{out:?}");
    }

    #[test]
    fn negative_w_vertex_is_clipped_away() {
        let t = [
            cv([0.0, 0.0, 0.0, -1.0], 1.0),
            cv([0.5, 0.0, 0.0, 1.0], 0.0),
            cv([0.0, 0.5, 0.0, 1.0], 0.0),
        ];
        let mut out = Vec::new();
        clip_polygon(&t, 0, &mut out);
        assert!(out.len() >= 3);
        assert_inside(&out);
        assert!(out.iter().all(|v| (0.0..=1.0).contains(&v.attr[slot::FRONT])));
        // All vertices behind the eye: nothing.
        let t = [
            cv([0.0, 0.0, 0.0, -1.0], 0.0),
            cv([0.5, 0.0, 0.0, -1.0], 0.0),
            cv([0.0, 0.5, 0.0, -1.0], 0.0),
        ];
        clip_polygon(&t, 0, &mut out);
        assert!(out.is_empty());
    }

    #[test]
    fn user_plane_clips_and_marks_the_cut_as_an_edge() {
        let mut t = [
            cv([0.0, 0.0, 0.0, 1.0], 0.0),
            cv([0.5, 0.0, 0.0, 1.0], 0.0),
            cv([0.0, 0.5, 0.0, 1.0], 0.0),
        ];
        t[0].user[2] = -1.0;
        t[1].user[2] = 1.0;
        t[2].user[2] = 3.0;
        let mut out = Vec::new();
        clip_polygon(&t, 0, &mut out);
        assert_eq!(out.len(), 3, "plane 2 disabled: untouched");
        clip_polygon(&t, 1 << 2, &mut out);
        assert_eq!(out.len(), 4);
        assert!(out.iter().all(|v| v.user[2] >= 0.0));
        // Leaving across the user plane (C → A) the new vertex's edge runs along the cut.
        let cut = out.iter().position(|v| v.user[2] == 0.0 && v.clip[1] > 0.0).unwrap();
        assert!(out[cut].edge);
        assert_eq!(out[cut].clip, [0.0, 0.125, 0.0, 1.0]);
    }

    #[test]
    fn nan_and_inf_drop_the_primitive() {
        let good = cv([0.0, 0.0, 0.0, 1.0], 0.0);
        let bad = cv([f32::NAN, 0.0, 0.0, 1.0], 0.0);
        let inf = cv([0.0, f32::INFINITY, 0.0, 1.0], 0.0);
        let mut out = Vec::new();
        for v in [bad, inf] {
            clip_polygon(&[good, v, cv([0.5, 0.5, 0.0, 1.0], 0.0)], 0, &mut out);
            assert!(out.is_empty());
            assert!(clip_line(&good, &v, 0).is_none());
            assert!(!point_visible(&v, 0));
        }
        let mut nan_user = good;
        nan_user.user[0] = f32::NAN;
        assert!(!point_visible(&nan_user, 1));
    }

    #[test]
    fn lines_clip_against_near_but_not_x() {
        let a = cv([0.0, 0.0, -3.0, 1.0], 1.0); // near distance −2
        let b = cv([0.0, 0.0, 0.0, 1.0], 0.0); // near distance 1
        let (na, nb) = clip_line(&a, &b, 0).unwrap();
        assert_eq!(na.clip, [0.0, 0.0, -1.0, 1.0]);
        assert!((na.attr[slot::FRONT] - 1.0 / 3.0).abs() < 1e-6);
        assert_eq!(nb, b);
        // Outside x only: kept whole (llvmpipe's guard band for lines).
        let c = cv([2.0, 0.0, 0.0, 1.0], 0.0);
        assert_eq!(clip_line(&c, &b, 0), Some((c, b)));
        // Both outside the same plane: dropped.
        assert!(clip_line(&c, &cv([3.0, 0.5, 0.0, 1.0], 0.0), 0).is_none());
        // Both ends behind the near plane by different planes' measure: dropped.
        assert!(clip_line(&cv([0.0, 0.0, 0.0, -1.0], 0.0), &cv([0.0, 0.0, -2.0, 1.0], 0.0), 0)
            .is_none());
    }

    #[test]
    fn points() {
        assert!(point_visible(&cv([0.0, 0.0, 0.0, 1.0], 0.0), 0));
        assert!(
            point_visible(&cv([1.5, 0.0, 0.0, 1.0], 0.0), 0),
            "outside x only: kept as llvmpipe"
        );
        assert!(!point_visible(&cv([0.0, 0.0, 1.5, 1.0], 0.0), 0), "beyond far");
        assert!(!point_visible(&cv([0.0, 0.0, 0.0, -1.0], 0.0), 0));
        let mut v = cv([0.0, 0.0, 0.0, 1.0], 0.0);
        v.user[5] = -1.0;
        assert!(point_visible(&v, 0));
        assert!(!point_visible(&v, 1 << 5));
    }
}
