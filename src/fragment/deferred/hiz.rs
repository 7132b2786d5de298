//! Coarse depth rejection of whole triangles within a band ("hierarchical Z").
//!
//! ## Why
//! A closed mesh drawn without face culling sends its far side through rasterization,
//! span setup and the depth test only to have every fragment fail: in the benchmark
//! spheres that is about half of all spans (the mesh's far hemisphere comes after its near
//! one). A band renders its entries in order, so when a triangle comes up, every earlier
//! depth write to the band's rows has happened: if no fragment of the triangle can pass
//! the depth test against what the band holds now, the triangle's part of the band can
//! be skipped whole.
//!
//! ## The bound
//! The band is cut into tiles of [`TILE_W`] × [`TILE_H`] pixels, each with an upper bound
//! of the depth values it holds (`zmax`) and whether that bound may be loose (`stale`).
//! Bounds start unknown (the maximum, stale). A depth clear sets covered tiles exactly;
//! depth writes by LESS or LEQUAL only lower values, so they leave the bound valid and
//! mark it stale; writes under any other function may raise values and reset the tile to
//! unknown. A triangle's fragments have depths of at least `lo`, a lower bound of its
//! depth plane over its bounding box in this band, taken with margins for the f32
//! evaluation and converted by the fragment stages' own conversion (which is monotonic).
//! Under LESS the triangle is skipped when every tile it reaches has zmax ≤ lo (each
//! fragment then has z ≥ lo ≥ the stored value and fails), under LEQUAL when zmax < lo.
//! A stale tile that stops the test is recomputed from the buffer (then exact) before the
//! test gives up.
//!
//! ## Why the pixels do not change
//! Skipping happens only when every fragment of the part would fail the depth test, and
//! only on paths where a failing fragment changes nothing: depth test on with LESS or
//! LEQUAL, no stencil test (whose depth-fail operation writes), and buffers of at most 24
//! bits (whose conversion is the exact f32 one). Fragments that fail the depth test write
//! neither colour nor depth. The deferred tests compare rendering with and without it.

use crate::fragment::convert::{depth_fixed_narrow, NARROW_MAX};
use crate::fragment::Consts;
use crate::raster::Plane;
use crate::state::fragment::CompareFunc;

/// Tile width in pixels (one 16-lane vector of depth values per row).
pub(super) const TILE_W: usize = 16;
/// Tile height in rows.
pub(super) const TILE_H: usize = 8;

/// The depth bounds of one band's tiles (see the module note).
#[derive(Default)]
pub(in crate::fragment) struct HiZ {
    width: usize,
    rows: usize,
    y0: i32,
    tx: usize,
    zmax: Vec<u32>,
    stale: Vec<bool>,
}

/// Bounding-box area (pixels, in one band) from which front-facing triangle parts are
/// tested too.
pub(super) const FRONT_MIN_AREA: i32 = 1024;

/// How a path's depth writes affect the bounds.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(in crate::fragment) enum Writes {
    /// No depth writes.
    None,
    /// LESS or LEQUAL writes: values only go down.
    Lower,
    /// Writes under another function.
    Any,
}

impl Writes {
    /// How the path with constants `k` writes depth.
    pub fn of(k: &Consts) -> Writes {
        match &k.depth {
            Some(d) if d.write => match d.func {
                CompareFunc::Less | CompareFunc::Lequal => Writes::Lower,
                _ => Writes::Any,
            },
            _ => Writes::None,
        }
    }
}

/// Whether triangles of the path with constants `k` may be skipped (module note), and if
/// so (LEQUAL: the bounds must be strictly below, the buffer's `maxf` = 2^bits − 1).
pub(in crate::fragment) fn test_of(k: &Consts) -> Option<(bool, f32)> {
    let d = k.depth.as_ref()?;
    if k.stencil.is_some() || d.max > NARROW_MAX as f64 {
        return None;
    }
    match d.func {
        CompareFunc::Less => Some((false, d.max as f32)),
        CompareFunc::Lequal => Some((true, d.max as f32)),
        _ => None,
    }
}

impl HiZ {
    /// Start a band of `rows` rows of `width` pixels from row `y0`: every bound unknown.
    pub fn begin(&mut self, width: usize, y0: i32, rows: usize) {
        self.width = width;
        self.rows = rows;
        self.y0 = y0;
        self.tx = width.div_ceil(TILE_W);
        let n = self.tx * rows.div_ceil(TILE_H);
        self.zmax.clear();
        self.zmax.resize(n, u32::MAX);
        self.stale.clear();
        self.stale.resize(n, true);
    }

    /// Tiles of pixels x0..=x1, rows y0..=y1 (window rows; clipped to the band), as
    /// (column range, row range); None when nothing of it is in the band.
    fn tiles(&self, x0: i32, y0: i32, x1: i32, y1: i32) -> Option<(std::ops::Range<usize>, std::ops::Range<usize>)> {
        let (ly0, ly1) = ((y0 - self.y0).max(0), (y1 - self.y0).min(self.rows as i32 - 1));
        let (x0, x1) = (x0.max(0), x1.min(self.width as i32 - 1));
        if ly0 > ly1 || x0 > x1 {
            return None;
        }
        Some(((x0 as usize / TILE_W)..(x1 as usize / TILE_W + 1), (ly0 as usize / TILE_H)..(ly1 as usize / TILE_H + 1)))
    }

    /// A clear of pixels x0..x1, rows y0..y1 (exclusive ends) to `value`.
    pub fn clear(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, value: u32) {
        let Some((cols, rows)) = self.tiles(x0, y0, x1 - 1, y1 - 1) else { return };
        for ty in rows {
            for tx in cols.clone() {
                let (px0, py0) = ((tx * TILE_W) as i32, self.y0 + (ty * TILE_H) as i32);
                let px1 = (px0 + TILE_W as i32).min(self.width as i32);
                let py1 = (py0 + TILE_H as i32).min(self.y0 + self.rows as i32);
                let i = ty * self.tx + tx;
                if x0 <= px0 && px1 <= x1 && y0 <= py0 && py1 <= y1 {
                    self.zmax[i] = value;
                    self.stale[i] = false;
                } else {
                    self.zmax[i] = self.zmax[i].max(value);
                    self.stale[i] = true;
                }
            }
        }
    }

    /// Depth writes anywhere in pixels x0..=x1, rows y0..=y1.
    pub fn wrote(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, w: Writes) {
        if w == Writes::None {
            return;
        }
        let Some((cols, rows)) = self.tiles(x0, y0, x1, y1) else { return };
        for ty in rows {
            for i in cols.clone() {
                let i = ty * self.tx + i;
                if w == Writes::Any {
                    self.zmax[i] = u32::MAX;
                }
                self.stale[i] = true;
            }
        }
    }

    /// Whether every value in pixels x0..=x1, rows y0..=y1 (`rect`) of the band's `depth` is ≤ `lo`
    /// (`strict`: < lo), by the bounds, recomputing stale ones that are in the way.
    pub fn all_below(&mut self, depth: &[u32], (x0, y0, x1, y1): (i32, i32, i32, i32), lo: u32, strict: bool) -> bool {
        let Some((cols, rows)) = self.tiles(x0, y0, x1, y1) else { return false };
        let ok = |z: u32| if strict { z < lo } else { z <= lo };
        // Exact bounds first: one that stops the test ends it without touching the buffer.
        for ty in rows.clone() {
            for tx in cols.clone() {
                let i = ty * self.tx + tx;
                if !self.stale[i] && !ok(self.zmax[i]) {
                    return false;
                }
            }
        }
        for ty in rows {
            for tx in cols.clone() {
                let i = ty * self.tx + tx;
                if ok(self.zmax[i]) {
                    continue;
                }
                if !self.stale[i] {
                    return false;
                }
                self.zmax[i] = self.tile_max(depth, tx, ty);
                self.stale[i] = false;
                if !ok(self.zmax[i]) {
                    return false;
                }
            }
        }
        true
    }

    /// The largest value of tile (tx, ty) in `depth` (the band's rows). Compiled for AVX2
    /// too (x86-64's baseline SSE2 has no 32-bit max: the compiler emulated it with
    /// compares and masks, which made this a visible share of the frame).
    fn tile_max(&self, depth: &[u32], tx: usize, ty: usize) -> u32 {
        tile_max_at(crate::simd::isa(), self, depth, tx, ty)
    }

    #[inline(always)]
    fn tile_max_body(&self, depth: &[u32], tx: usize, ty: usize) -> u32 {
        let x0 = tx * TILE_W;
        let x1 = (x0 + TILE_W).min(self.width);
        let r0 = ty * TILE_H;
        let r1 = (r0 + TILE_H).min(self.rows);
        #[inline(always)]
        fn max_into<'a>(m: &mut [u32; TILE_W], row: impl IntoIterator<Item = &'a u32>) {
            for (a, &b) in m.iter_mut().zip(row) {
                *a = (*a).max(b);
            }
        }
        let mut m = [0u32; TILE_W];
        for r in r0..r1 {
            let Some(row) = depth.get(r * self.width + x0..r * self.width + x1) else { return u32::MAX };
            // Whole tile rows as arrays (a length known when compiling: one vector max);
            // the short last column of tiles as a slice.
            match <&[u32; TILE_W]>::try_from(row) {
                Ok(row) => max_into(&mut m, row),
                Err(_) => max_into(&mut m, row),
            }
        }
        m.into_iter().fold(0, u32::max)
    }
}

/// A lower bound of the fixed-point depth (buffers of ≤ 24 bits, `maxf` = 2^bits − 1) of
/// every fragment the depth plane `z` gives at pixel centres of x0..=x1, rows y0..=y1; None
/// when the plane is not finite there.
pub(in crate::fragment) fn depth_lower_bound(z: &Plane, x0: i32, y0: i32, x1: i32, y1: i32, maxf: f32) -> Option<u32> {
    let (a, b, c) = (z.a as f64, z.b as f64, z.c as f64);
    let xs = [x0 as f64 + 0.5, x1 as f64 + 0.5];
    let ys = [y0 as f64 + 0.5, y1 as f64 + 0.5];
    // A plane's minimum over a rectangle is at a corner.
    let mut lo = f64::INFINITY;
    for x in xs {
        for y in ys {
            lo = lo.min(a * x + b * y + c);
        }
    }
    // The fragment stages evaluate a·x + (b·y + c) in f32: three roundings, each within
    // half an ulp of a value no larger than |a·x| + |b·y| + |c|; 2^-20 of that covers them
    // with a wide margin.
    let mag = a.abs() * xs[1].abs().max(xs[0].abs()) + b.abs() * ys[1].abs().max(ys[0].abs()) + c.abs();
    let lo = lo - mag * (1.0 / 1_048_576.0);
    if !lo.is_finite() {
        return None;
    }
    // To f32 rounding down (sat01 clamps to [0, 1] anyway), then the stages' conversion,
    // which is monotonic in z.
    let lo = lo.clamp(-1.0, 2.0);
    let lo32 = lo as f32;
    let lo32 = if lo32 as f64 > lo { lo32.next_down() } else { lo32 };
    Some(depth_fixed_narrow(lo32, maxf))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bound never exceeds a fragment's depth as the stages compute it.
    #[test]
    fn lower_bound_is_below_every_fragment() {
        let maxf = ((1u32 << 24) - 1) as f32;
        let mut seed = 0x1234_5678u32;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed as f32 / u32::MAX as f32
        };
        for _ in 0..2000 {
            let z = Plane { a: (rnd() - 0.5) * 0.01, b: (rnd() - 0.5) * 0.01, c: rnd() * 1.2 - 0.1 };
            let (x0, y0) = ((rnd() * 900.0) as i32, (rnd() * 900.0) as i32);
            let (x1, y1) = (x0 + (rnd() * 60.0) as i32, y0 + (rnd() * 60.0) as i32);
            let lo = depth_lower_bound(&z, x0, y0, x1, y1, maxf).unwrap();
            for y in y0..=y1 {
                let row = z.b * (y as f32 + 0.5) + z.c;
                for x in x0..=x1 {
                    let d = depth_fixed_narrow(z.a * (x as f32 + 0.5) + row, maxf);
                    assert!(d >= lo, "{z:?} ({x}, {y}): {d} < {lo}");
                }
            }
        }
        let nan = Plane { a: f32::NAN, b: 0.0, c: 0.5 };
        assert_eq!(depth_lower_bound(&nan, 0, 0, 3, 3, maxf), None);
    }

    #[test]
    fn bounds_follow_clears_and_writes() {
        let (w, rows) = (40usize, 12usize);
        let mut depth = vec![100u32; w * rows];
        let mut h = HiZ::default();
        h.begin(w, 24, rows);
        // Unknown at first: recomputed from the buffer.
        assert!(h.all_below(&depth, (0, 24, 39, 35), 100, false));
        assert!(!h.all_below(&depth, (0, 24, 39, 35), 100, true));
        // A clear of everything to 50: exact, no buffer read needed (the buffer says 100).
        h.clear(0, 24, 40, 36, 50);
        assert!(h.all_below(&depth, (0, 24, 39, 35), 60, true));
        // LESS writes keep the bound valid but stale: a recompute finds the buffer.
        depth.fill(40);
        h.wrote(0, 24, 39, 35, Writes::Lower);
        assert!(h.all_below(&depth, (0, 24, 39, 35), 45, true));
        // Writes under another function: unknown again.
        depth[5 * w + 20] = 90;
        h.wrote(20, 29, 20, 29, Writes::Any);
        assert!(!h.all_below(&depth, (0, 24, 39, 35), 45, true));
        assert!(h.all_below(&depth, (0, 24, 15, 35), 45, true), "tiles left of x = 16 unaffected");
        // Outside the band: nothing to test.
        assert!(!h.all_below(&depth, (0, 0, 39, 10), u32::MAX, false));
    }
}

#[inline(always)]
fn tile_max_of(h: &HiZ, depth: &[u32], tx: usize, ty: usize) -> u32 {
    h.tile_max_body(depth, tx, ty)
}

crate::simd::multiversion! {
    /// [`HiZ::tile_max`] at each level.
    fn tile_max_at(h: &HiZ, depth: &[u32], tx: usize, ty: usize) -> u32 = tile_max_of;
}
