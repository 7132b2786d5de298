//! The chunk kernels of [`super::Sampler`] and their selection (see sample.rs's design note).
//!
//! λ kernels first compute λ for the whole chunk; when every fragment magnifies, or every
//! fragment minifies with λ spanning at most `MAX_PASSES` levels, each level needed goes
//! through the whole-chunk level functions (SIMD where available) once, and each fragment
//! picks (or, for *_MIPMAP_LINEAR, blends) its own; otherwise each fragment takes its own
//! path (`filtered`). The results are the same either way.

// Kernels index several parallel per-fragment arrays by one index.
#![allow(clippy::needless_range_loop)]

use super::*;

/// Whole-chunk sampling of one level with a fixed filter (`LIN`: LINEAR).
fn level_fn<const LIN: bool, const WS: u8, const WT: u8, const POT: bool, const D2: bool>(
    l: &Lvl,
    bc: u32,
    c: &TexCoords,
    n: usize,
    out: &mut [u32; CHUNK],
) {
    for i in 0..n {
        out[i] = if LIN { linear::<WS, WT, POT, D2>(l, bc, c.s[i], c.t[i]) } else { nearest::<WS, WT, POT, D2>(l, bc, c.s[i], c.t[i]) };
    }
}

/// Fixed filter on level 0 (no λ).
fn k_fixed<const LIN: bool>(k: &Inner, c: &TexCoords, n: usize, _bias: f32, out: &mut [u32; CHUNK]) {
    let f = if LIN { k.lin } else { k.near };
    f(&k.faces[0][0], k.border, c, n, out)
}

/// 1D/2D with λ from the derivatives.
fn k_lod<const WS: u8, const WT: u8, const POT: bool, const D2: bool>(
    k: &Inner,
    c: &TexCoords,
    n: usize,
    bias: f32,
    out: &mut [u32; CHUNK],
) {
    let l0 = &k.faces[0][0];
    let (w, h) = (l0.wf, if D2 { l0.hf } else { 0.0 });
    let mut lam = [0f32; CHUNK];
    for i in 0..n {
        let (ux, vx, uy, vy) = (c.dx[0][i] * w, c.dx[1][i] * h, c.dy[0][i] * w, c.dy[1][i] * h);
        lam[i] = lambda(k, (ux * ux + vx * vx).max(uy * uy + vy * vy), bias);
    }
    if n > 0 && whole_chunk(k, 0, &lam[..n], c, n, out, |_| true) {
        return;
    }
    for i in 0..n {
        out[i] = filtered::<WS, WT, POT, D2, false>(k, 0, lam[i], c.s[i], c.t[i]);
    }
}

/// At most this many whole-chunk passes (levels) per chunk before falling back to per
/// fragment sampling (a chunk whose λ spans more levels is cheaper fragment by fragment).
const MAX_PASSES: usize = 4;

/// The chunk on face `face` when all its fragments take one path (see the module note) and
/// `ok(level)` allows the level functions on the level(s) it needs; false otherwise.
fn whole_chunk(k: &Inner, face: usize, lam: &[f32], c: &TexCoords, n: usize, out: &mut [u32; CHUNK], ok: impl Fn(usize) -> bool) -> bool {
    let levels = &k.faces[face];
    let (lo, hi) = lam.iter().fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let by = |lin: bool| if lin { k.lin } else { k.near };
    if hi <= k.c {
        if !ok(0) {
            return false;
        }
        by(k.mag == Filter::Linear)(&levels[0], k.border, c, n, out);
        return true;
    }
    if lo <= k.c {
        return false;
    }
    let q = levels.len() - 1;
    match k.min {
        Filter::Nearest | Filter::Linear => {
            if !ok(0) {
                return false;
            }
            by(k.min == Filter::Linear)(&levels[0], k.border, c, n, out)
        }
        Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
            // Levels ⌈λ + ½⌉ − 1 lie in d(lo)..=d(hi) (monotonic in λ): each level once for
            // the whole chunk, then each fragment picks its own.
            let d = |l: f32| if l <= 0.5 { 0 } else { mip_nearest(l).min(q) };
            let (d0, d1) = (d(lo), d(hi));
            if d1 - d0 >= MAX_PASSES || !(d0..=d1).all(&ok) {
                return false;
            }
            let f = by(k.min == Filter::LinearMipmapNearest);
            if d0 == d1 {
                f(&levels[d0], k.border, c, n, out);
                return true;
            }
            let mut buf = [[0u32; CHUNK]; MAX_PASSES];
            for (b, l) in buf.iter_mut().zip(&levels[d0..=d1]) {
                f(l, k.border, c, n, b);
            }
            for i in 0..n {
                out[i] = buf[d(lam[i]) - d0][i];
            }
        }
        Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
            // Fragment i blends levels d_i and d_i + 1 (or takes q alone): levels
            // d(lo)..=d(hi) + 1, capped at q, each once for the chunk.
            let fx = |l: f32| (l.max(0.0) * 256.0) as i32;
            let d = |l: f32| (fx(l) >> 8) as usize;
            let (d0, d1) = (d(lo).min(q), (d(hi) + 1).min(q));
            if d1 - d0 >= MAX_PASSES || !(d0..=d1).all(&ok) {
                return false;
            }
            let f = by(k.min == Filter::LinearMipmapLinear);
            let mut buf = [[0u32; CHUNK]; MAX_PASSES];
            for (b, l) in buf.iter_mut().zip(&levels[d0..=d1]) {
                f(l, k.border, c, n, b);
            }
            for i in 0..n {
                let di = d(lam[i]);
                out[i] = if di >= q {
                    buf[q - d0][i]
                } else {
                    let w = (fx(lam[i]) & 255) as u32;
                    pack(lerp(spread(buf[di - d0][i]), spread(buf[di + 1 - d0][i]), w))
                };
            }
        }
    }
    true
}

/// The cube kernel's per-chunk arrays, kept per thread: built fresh (zeroed) for every
/// 64-fragment chunk they cost a 5 KB memset each time, ~6 % of a reflection frame. Every
/// element a chunk reads below `n` is written first; lanes past `n` may hold an earlier
/// chunk's values, which the level functions read only as clamped, ignored SIMD lanes.
struct CubeScratch {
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

/// Cube maps: face selection per fragment, λ from the face-coordinate derivatives.
fn k_cube<const WS: u8, const WT: u8, const POT: bool, const SEAM: bool, const LOD: bool>(
    k: &Inner,
    c: &TexCoords,
    n: usize,
    bias: f32,
    out: &mut [u32; CHUNK],
) {
    let mut run = |sc: &mut CubeScratch| cube_chunk::<WS, WT, POT, SEAM, LOD>(k, c, n, bias, out, sc);
    // The thread's scratch; a fresh one if it is somehow in use (never re-entered today).
    let done = CUBE_SCRATCH.try_with(|cell| cell.try_borrow_mut().map(|mut g| run(&mut g)).is_ok()).unwrap_or(false);
    if !done {
        run(&mut CubeScratch::default());
    }
}

fn cube_chunk<const WS: u8, const WT: u8, const POT: bool, const SEAM: bool, const LOD: bool>(
    k: &Inner,
    c: &TexCoords,
    n: usize,
    bias: f32,
    out: &mut [u32; CHUNK],
    sc: &mut CubeScratch,
) {
    let size = k.faces[0][0].wf;
    let CubeScratch { fc, sub, face, lam, idx, sl, so } = sc;
    cube::project_chunk(&c.s[..n], &c.t[..n], &c.r[..n], &mut face[..n], &mut fc.s[..n], &mut fc.t[..n]);
    for i in 0..n {
        if LOD {
            let r = [c.s[i], c.t[i], c.r[i]];
            let f = face[i] as usize;
            let (sx, tx) = cube::face_derivative(f, r, [c.dx[0][i], c.dx[1][i], c.dx[2][i]]);
            let (sy, ty) = cube::face_derivative(f, r, [c.dy[0][i], c.dy[1][i], c.dy[2][i]]);
            let rho2 = ((sx * sx + tx * tx).max(sy * sy + ty * ty)) * (size * size);
            lam[i] = lambda(k, rho2, bias);
        } else {
            lam[i] = 0.0;
        }
    }
    // One face for the whole chunk (a sky box quad, say): the 2D level functions.
    let f0 = face[0];
    if n > 0 && face[..n].iter().all(|&f| f == f0) {
        if face_batch(k, f0 as usize, fc, lam, n, out, SEAM, LOD) {
            return;
        }
        for i in 0..n {
            out[i] = filtered::<WS, WT, POT, true, SEAM>(k, face[i] as usize, lam[i], fc.s[i], fc.t[i]);
        }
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
                out[i] = filtered::<WS, WT, POT, true, SEAM>(k, f, lam[i], fc.s[i], fc.t[i]);
            }
        }
    }
}

/// Fragments 0..n all on face `f` (face coordinates in `fc`) through [`whole_chunk`]; with
/// seamless filtering only when no footprint leaves the face: u = s·n within [½, n − ½] on
/// every level used, where CLAMP_TO_EDGE's clamp does nothing and the seamless fetch would
/// stay on the face — the same texels and weights. False: not done, sample one by one.
fn face_batch(k: &Inner, f: usize, fc: &TexCoords, lam: &[f32; CHUNK], n: usize, out: &mut [u32; CHUNK], seam: bool, lod: bool) -> bool {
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

// ---- kernel selection ----

/// `wrap2!(Type; ws, wt, f, [pre generics], [post generics])`: `f::<pre, WS, WT, post>` as
/// `Type`, for the runtime wrap codes ws and wt (all 25 pairs instantiated).
macro_rules! wrap2 {
    ($ty:ident; $ws:expr, $wt:expr, $f:ident, $pre:tt, $post:tt) => {
        wrap2!(@s $ty; $ws, $wt, $f, $pre, $post, REPEAT CLAMP EDGE BORDER MIRROR)
    };
    (@s $ty:ident; $ws:expr, $wt:expr, $f:ident, $pre:tt, $post:tt, $($s:ident)*) => {
        match $ws {
            $( $s => wrap2!(@t $ty; $wt, $f, $pre, $s, $post, REPEAT CLAMP EDGE BORDER MIRROR), )*
            _ => unreachable!(),
        }
    };
    (@t $ty:ident; $wt:expr, $f:ident, $pre:tt, $s:ident, $post:tt, $($t:ident)*) => {
        match $wt {
            $( $t => wrap2!(@call $ty; $f, $pre, $s, $t, $post), )*
            _ => unreachable!(),
        }
    };
    (@call $ty:ident; $f:ident, [$($pre:tt)*], $s:ident, $t:ident, [$($post:tt)*]) => {
        $f::<$($pre)* $s, $t, $($post)*> as $ty
    };
}

macro_rules! pot {
    ($pot:expr, $body:ident) => {
        if $pot {
            $body!(true)
        } else {
            $body!(false)
        }
    };
}

/// (chunk kernel, NEAREST level fn, LINEAR level fn) for this state.
#[allow(clippy::too_many_arguments)]
pub(super) fn select_kernel(target: Target, needs: bool, mag_lin: bool, ws: u8, wt: u8, pot: bool, seamless: bool, border0: bool) -> (Kernel, LevelFn, LevelFn) {
    let d2 = target != Target::T1D;
    // Seamless cube maps ignore the wrap modes: their level functions clamp to the edge.
    let (ws, wt) = if target == Target::Cube && seamless { (EDGE, EDGE) } else { (ws, wt) };
    macro_rules! lv {
        ($lin:tt, $p:tt) => {
            if d2 {
                wrap2!(LevelFn; ws, wt, level_fn, [$lin,], [$p, true])
            } else {
                wrap2!(LevelFn; ws, EDGE, level_fn, [$lin,], [$p, false])
            }
        };
    }
    let (mut near, mut lin): (LevelFn, LevelFn) = if pot { (lv!(false, true), lv!(true, true)) } else { (lv!(false, false), lv!(true, false)) };
    #[cfg(target_arch = "x86_64")]
    if target != Target::T1D && border0 {
        let avx2 = simd::have_avx2();
        if ws == REPEAT && wt == REPEAT {
            if avx2 {
                (near, lin) = if pot {
                    (simd::level_nearest_avx2::<true, false> as LevelFn, simd::level_bilinear_avx2::<true, false> as LevelFn)
                } else {
                    (simd::level_nearest_avx2::<true, true> as LevelFn, simd::level_bilinear_avx2::<true, true> as LevelFn)
                };
            } else if pot {
                lin = simd::level_bilinear::<true>;
            }
        } else if ws == EDGE && wt == EDGE {
            if avx2 {
                (near, lin) = (simd::level_nearest_avx2::<false, false>, simd::level_bilinear_avx2::<false, false>);
            } else {
                lin = simd::level_bilinear::<false>;
            }
        }
        if simd512::have_avx512() {
            match (ws, wt) {
                (REPEAT, REPEAT) if pot => lin = simd512::level_bilinear_avx512::<true, false>,
                (REPEAT, REPEAT) => lin = simd512::level_bilinear_avx512::<true, true>,
                (EDGE, EDGE) => lin = simd512::level_bilinear_avx512::<false, false>,
                _ => {}
            }
        }
    }
    let _ = (border0, &mut lin, &mut near);
    let kernel: Kernel = match target {
        Target::Cube if seamless => {
            // ARB_seamless_cube_map: wrap modes are ignored (CLAMP_TO_EDGE for NEAREST).
            match (pot, needs) {
                (true, true) => k_cube::<EDGE, EDGE, true, true, true>,
                (true, false) => k_cube::<EDGE, EDGE, true, true, false>,
                (false, true) => k_cube::<EDGE, EDGE, false, true, true>,
                (false, false) => k_cube::<EDGE, EDGE, false, true, false>,
            }
        }
        Target::Cube => {
            macro_rules! body {
                ($p:tt) => {
                    if needs {
                        wrap2!(Kernel; ws, wt, k_cube, [], [$p, false, true])
                    } else {
                        wrap2!(Kernel; ws, wt, k_cube, [], [$p, false, false])
                    }
                };
            }
            pot!(pot, body)
        }
        _ if !needs => {
            if mag_lin {
                k_fixed::<true>
            } else {
                k_fixed::<false>
            }
        }
        _ => {
            macro_rules! body {
                ($p:tt) => {
                    if d2 {
                        wrap2!(Kernel; ws, wt, k_lod, [], [$p, true])
                    } else {
                        wrap2!(Kernel; ws, EDGE, k_lod, [], [$p, false])
                    }
                };
            }
            pot!(pot, body)
        }
    };
    (kernel, near, lin)
}
