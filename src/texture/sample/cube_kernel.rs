//! The cube map chunk kernel (`k_cube`; see the design note of texture/sample/mod.rs) and seamless LINEAR.
//!
//! Per chunk: project every direction to (face, s, t) (cube.rs), λ from the face-coordinate
//! derivatives when mipmapped, then the 2D level functions on each face's fragments (one
//! face: the whole chunk; several: a batch per face, gathered and scattered back), or
//! fragment by fragment where a batch cannot be used (seamless footprints off the face).
//! The body is compiled at every level by `simd::multiversion!` and runs at the sampler's
//! level (`Inner::isa`): the projection then runs eight or sixteen lanes wide with the same float operations lane for
//! lane (Rust never contracts a·b + c into an FMA), so every instance gives the same bits
//! (test `cube_kernel_instances_match_baseline_and_per_fragment`). The AVX-512 instance
//! batches faces by compress / expand and, for LINEAR without λ and not seamless, samples a
//! chunk on several faces in one pass (`Inner::joint`, simd/avx512/sample.rs; the face batches: simd/avx512/cube.rs).

// Kernels index several parallel per-fragment arrays by one index.
#![allow(clippy::needless_range_loop)]

use super::kernels::whole_chunk;
use super::*;

/// The cube kernel's per-chunk arrays, kept per thread: built fresh (zeroed) for every
/// 64-fragment chunk they cost a 5 KB memset each time, ~6 % of a reflection frame. Every
/// element a chunk reads below `n` is written first; lanes past `n` may hold an earlier
/// chunk's values, which the level functions read only as clamped, ignored SIMD lanes.
pub(crate) struct CubeScratch {
    fc: TexCoords,
    sub: TexCoords,
    face: [u8; CHUNK],
    lam: [f32; CHUNK],
    idx: [[u8; CHUNK]; 6],
    sl: [f32; CHUNK],
    so: [u32; CHUNK],
}

impl Default for CubeScratch {
    fn default() -> Self {
        CubeScratch {
            fc: TexCoords::default(),
            sub: TexCoords::default(),
            face: [0; CHUNK],
            lam: [0.0; CHUNK],
            idx: [[0; CHUNK]; 6],
            sl: [0.0; CHUNK],
            so: [0; CHUNK],
        }
    }
}

thread_local! {
    static CUBE_SCRATCH: std::cell::RefCell<Box<CubeScratch>> = std::cell::RefCell::new(Box::default());
}

/// One fragment's filtered sample on a cube face: (inner, face, λ, s, t); the per-fragment
/// fallback of the cube kernel, which is all that depends on the wrap modes.
pub(crate) type SlowFn = fn(&Inner, usize, f32, f32, f32) -> u32;

/// Cube maps: face selection per fragment, λ from the face-coordinate derivatives, by the
/// instance of [`cube_chunk`] of the sampler's level (`Inner::isa`).
pub(super) fn k_cube<const WS: u8, const WT: u8, const POT: bool, const SEAM: bool, const LOD: bool>(
    k: &Inner,
    c: &TexCoords,
    n: usize,
    bias: f32,
    out: &mut [u32; CHUNK],
) {
    let slow: SlowFn = filtered::<WS, WT, POT, true, SEAM>;
    let mut run = |sc: &mut CubeScratch| cube_chunk_at::<SEAM, LOD>(k.isa, k, c, n, bias, out, sc, slow);
    // The thread's scratch; a fresh one if it is somehow in use (never re-entered today).
    let done = CUBE_SCRATCH.try_with(|cell| cell.try_borrow_mut().map(|mut g| run(&mut g)).is_ok()).unwrap_or(false);
    if !done {
        run(&mut CubeScratch::default());
    }
}

crate::simd::multiversion! {
    /// [`cube_chunk`] at each level: AVX2 and AVX-512 run the projection eight or sixteen
    /// lanes wide with the baseline's float operations lane for lane, so the same bits (the
    /// cube tests compare the levels); AVX-512 also batches faces by compress / expand.
    fn cube_chunk_at<const SEAM: bool, const LOD: bool>(k: &Inner, c: &TexCoords, n: usize, bias: f32, out: &mut [u32; CHUNK], sc: &mut CubeScratch, slow: SlowFn) = cube_chunk;
}

#[inline(always)]
fn cube_chunk<const SEAM: bool, const LOD: bool>(
    k: &Inner,
    c: &TexCoords,
    n: usize,
    bias: f32,
    out: &mut [u32; CHUNK],
    sc: &mut CubeScratch,
    slow: SlowFn,
) {
    let size = k.faces[0][0].wf;
    let n = n.min(CHUNK);
    let CubeScratch { fc, sub, face, lam, idx, sl, so } = sc;
    // Whole blocks of 16 lanes, each straight-line code (no scalar remainder for short
    // spans; the early exit keeps the block loop from being vectorised with gathers).
    // Lanes n.. project stale directions into lanes nobody reads (faces stay in 0..5).
    for b in 0..CHUNK / 16 {
        if 16 * b >= n {
            break;
        }
        let r = 16 * b..16 * b + 16;
        cube::project_chunk_body(&c.s[r.clone()], &c.t[r.clone()], &c.r[r.clone()], &mut face[r.clone()], &mut fc.s[r.clone()], &mut fc.t[r]);
    }
    // λ only with LOD: without, nothing reads `lam` (the per-fragment fallback gets λ = 0;
    // zeroing it was a memset call per chunk).
    if LOD {
        for i in 0..n {
            let r = [c.s[i], c.t[i], c.r[i]];
            let f = face[i] as usize;
            let (sx, tx) = cube::face_derivative(f, r, [c.dx[0][i], c.dx[1][i], c.dx[2][i]]);
            let (sy, ty) = cube::face_derivative(f, r, [c.dy[0][i], c.dy[1][i], c.dy[2][i]]);
            let rho2 = ((sx * sx + tx * tx).max(sy * sy + ty * ty)) * (size * size);
            lam[i] = lambda(k, rho2, bias);
        }
    }
    let lam_at = |lam: &[f32; CHUNK], i: usize| if LOD { lam[i] } else { 0.0 };
    // One face for the whole chunk (a sky box quad, say): the 2D level functions.
    let f0 = face[0];
    if n > 0 && face[..n].iter().fold(true, |a, &f| a & (f == f0)) {
        if face_batch(k, f0 as usize, fc, lam, n, out, SEAM, LOD) {
            return;
        }
        for i in 0..n {
            out[i] = slow(k, face[i] as usize, lam_at(lam, i), fc.s[i], fc.t[i]);
        }
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if let Some(t) = k.isa.avx512() {
        // No λ, not seamless, LINEAR: all faces in one pass (`select_joint`), the same
        // texels and weights as a batch per face.
        if let (false, false, Some((joint, off))) = (LOD, SEAM, &k.joint) {
            joint(&k.faces, off, face, fc, n, out);
            return;
        }
        crate::simd::avx512::cube::faces(t, k, fc, face, lam, n, out, sub, sl, so, SEAM, LOD, slow);
        return;
    }
    // Several faces (a curved mirror): the fragments of each face gathered into a batch of
    // their own, sampled by the 2D level functions, and scattered back — the same texels and
    // weights as one fragment at a time.
    let mut cnt = [0usize; 6];
    for i in 0..n {
        let f = face[i] as usize;
        idx[f][cnt[f]] = i as u8;
        cnt[f] += 1;
    }
    for f in 0..6 {
        let m = cnt[f];
        if m == 0 {
            continue;
        }
        let ix = &idx[f][..m];
        for (j, &i) in ix.iter().enumerate() {
            let i = i as usize;
            (sub.s[j], sub.t[j], sl[j]) = (fc.s[i], fc.t[i], lam[i]);
        }
        if face_batch(k, f, sub, sl, m, so, SEAM, LOD) {
            for (j, &i) in ix.iter().enumerate() {
                out[i as usize] = so[j];
            }
        } else {
            for &i in ix {
                let i = i as usize;
                out[i] = slow(k, f, lam_at(lam, i), fc.s[i], fc.t[i]);
            }
        }
    }
}

/// Fragments 0..n all on face `f` (face coordinates in `fc`) through [`whole_chunk`]; with
/// seamless filtering only when no footprint leaves the face: u = s·n within [½, n − ½] on
/// every level used, where CLAMP_TO_EDGE's clamp does nothing and the seamless fetch would
/// stay on the face — the same texels and weights. False: not done, sample one by one.
pub(crate) fn face_batch(k: &Inner, f: usize, fc: &TexCoords, lam: &[f32; CHUNK], n: usize, out: &mut [u32; CHUNK], seam: bool, lod: bool) -> bool {
    let levels = &k.faces[f];
    // The footprint's bounds matter only to seamless filtering.
    let mm = |v: &[f32]| v.iter().fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let bounds = seam.then(|| (mm(&fc.s[..n]), mm(&fc.t[..n])));
    let inside = |d: usize| {
        let Some(((s0, s1), (t0, t1))) = bounds else { return true };
        let nf = levels[d].wf;
        s0 * nf >= 0.5 && s1 * nf <= nf - 0.5 && t0 * nf >= 0.5 && t1 * nf <= nf - 0.5
    };
    if !lod {
        // No λ (MIN = MAG, no mipmaps): level 0 with that filter, what `whole_chunk` does
        // with every λ = 0, without its scan.
        if !inside(0) {
            return false;
        }
        (if k.mag == Filter::Linear { k.lin } else { k.near })(&levels[0], k.border, fc, n, out);
        return true;
    }
    whole_chunk(k, f, &lam[..n], fc, n, out, inside)
}

/// Seamless LINEAR on cube face `f`, level `d`: texels past an edge come from the adjacent
/// face; a corner texel (past two edges) is the average of the three real ones.
pub(super) fn seamless_linear(k: &Inner, f: usize, d: usize, s: f32, t: f32) -> u32 {
    let l = &k.faces[f][d];
    let n = l.w;
    let axis = |s: f32| {
        let v = fixed8(s.max(0.0).min(1.0) * l.wf) - 128;
        (v >> 8, (v >> 8) + 1, (v & 255) as u32)
    };
    let (i0, i1, ws) = axis(s);
    let (j0, j1, wt) = axis(t);
    let out = |i: i32| i < 0 || i >= n;
    let get = |i: i32, j: i32| -> Option<u32> {
        match (out(i), out(j)) {
            (false, false) => Some(l.fetch(i, j, k.border, false, false)),
            (true, true) => None,
            _ => {
                let (g, gi, gj) = cube::neighbour(f, i, j, n as u32);
                Some(k.faces[g][d].fetch(gi, gj, k.border, false, false))
            }
        }
    };
    let mut t4 = [get(i0, j0), get(i1, j0), get(i0, j1), get(i1, j1)];
    if let Some(corner) = t4.iter().position(|v| v.is_none()) {
        // The other three: sum per lane (≤ 3·255 fits 16 bits), divide rounding to nearest.
        let sum: u64 = t4.iter().flatten().map(|&v| spread(v)).sum();
        let lanes = [0, 16, 32, 48].map(|sh| ((((sum >> sh) & 0xFFFF) + 1) / 3) << sh);
        t4[corner] = Some(pack(lanes.iter().sum()));
    }
    let [a, b, c, e] = t4.map(|v| v.unwrap_or(k.border));
    bilerp(a, b, c, e, ws, wt)
}
