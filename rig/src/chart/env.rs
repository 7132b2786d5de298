//! The environment-map family: a mirror sphere reflecting the analytic environment
//! (`scenes::envmaps::env`: sky gradient, gridded ground, sun, marker) through a cube map
//! (REFLECTION_MAP, seamless filtering off or on), a sphere map (SPHERE_MAP) or a
//! dual-paraboloid map (REFLECTION_MAP + the Heidrich–Seidel texture matrix, two passes), at
//! map sizes 16…1024 with NEAREST, LINEAR or LINEAR_MIPMAP_LINEAR, REPLACE, and its ground
//! truth.
//!
//! Maps: every texel is the 2 × 2-supersampled box filter of the analytic environment over
//! the texel's footprint (`glemu::envmap::*::from_env`), mip levels the 2 × 2 box average of
//! the level above, so every implementation gets the same texels and differs only in how it
//! samples them.
//!
//! Truth, independent of the GL pipeline: per pixel 4 × 4 stratified rays from the eye
//! through the pixel, intersected with the exact sphere; at each hit the exact reflection
//! vector r = u − 2 (n·u) n (u the unit view direction, n the exact normal) looks up the
//! analytic environment itself, and the pixel is the mean. Only pixels whose 16 rays all
//! hit the sphere of radius `MASK_RADIUS` = 0.85 (same centre) are scored, so the polygonal
//! silhouette of a coarse tessellation does not count as an environment-map error.

use crate::gl::{self, types::GLenum, Gl};
use crate::scenes::envmaps::{env, texgen_all};
use crate::scenes::textures::{image_2d, reset_units, texture, NAME_BASE};
use crate::scenes::{begin_frame, perspective, Runner};
use crate::shapes::Mesh;
use glemu::envmap::{maps::paraboloid_texture_matrix, CubeMap, DualParaboloid, EnvImage, EnvMap, SphereMap};

pub const FOVY_DEG: f64 = 40.0;
pub const CENTRE: [f64; 3] = [0.011, 0.007, -3.2];
/// Inside the silhouette of the coarsest tessellation charted (8 slices × 4 stacks, the
/// pole towards the eye): its outline is the equatorial octagon, whose edge midpoints lie at
/// cos 22.5° = 0.924 and subtend atan(0.924 / 3.2) = 16.1°; the 0.85 sphere's rim subtends
/// asin(0.85 / 3.2) = 15.4°, so every scored ray meets the polygons.
pub const MASK_RADIUS: f64 = 0.85;

/// The environment as an `EnvMap` (linear 0–1).
pub struct Analytic;

impl EnvMap for Analytic {
    fn sample(&self, d: [f32; 3]) -> [f32; 4] {
        env(d).map(|v| v as f32 / 255.0)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    Cube,
    CubeSeamless,
    Sphere,
    Paraboloid,
}

impl MapKind {
    pub const ALL: [MapKind; 4] = [MapKind::Cube, MapKind::CubeSeamless, MapKind::Sphere, MapKind::Paraboloid];

    pub fn name(self) -> &'static str {
        match self {
            MapKind::Cube => "cube",
            MapKind::CubeSeamless => "cubeseam",
            MapKind::Sphere => "sphere",
            MapKind::Paraboloid => "parab",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            MapKind::Cube => "cube map",
            MapKind::CubeSeamless => "cube map, seamless",
            MapKind::Sphere => "sphere map",
            MapKind::Paraboloid => "dual paraboloid",
        }
    }

    pub fn parse(s: &str) -> Option<MapKind> {
        MapKind::ALL.into_iter().find(|m| m.name() == s)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    Nearest,
    Linear,
    Mipmap,
}

impl Filter {
    pub const ALL: [Filter; 3] = [Filter::Nearest, Filter::Linear, Filter::Mipmap];

    pub fn name(self) -> &'static str {
        match self {
            Filter::Nearest => "nearest",
            Filter::Linear => "linear",
            Filter::Mipmap => "mipmap",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Filter::Nearest => "NEAREST",
            Filter::Linear => "LINEAR",
            Filter::Mipmap => "LINEAR_MIPMAP_LINEAR",
        }
    }

    pub fn parse(s: &str) -> Option<Filter> {
        Filter::ALL.into_iter().find(|f| f.name() == s)
    }

    fn gl(self) -> (GLenum, GLenum) {
        match self {
            Filter::Nearest => (gl::NEAREST, gl::NEAREST),
            Filter::Linear => (gl::LINEAR, gl::LINEAR),
            Filter::Mipmap => (gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR),
        }
    }
}

/// The 2 × 2 box average of an image (odd sizes: the last row/column counted once).
fn half(img: &EnvImage) -> EnvImage {
    let (w, h) = ((img.width / 2).max(1), (img.height / 2).max(1));
    EnvImage::from_fn(w, h, |x, y| {
        let mut acc = [0.0f32; 4];
        let xs = [2 * x, (2 * x + 1).min(img.width - 1)];
        let ys = [2 * y, (2 * y + 1).min(img.height - 1)];
        for &yy in &ys {
            for &xx in &xs {
                let t = img.texel(xx, yy);
                for c in 0..4 {
                    acc[c] += t[c] / 4.0;
                }
            }
        }
        acc
    })
}

/// The level chain of `img`: level 0 alone, or down to 1 × 1.
fn levels(img: EnvImage, mip: bool) -> Vec<EnvImage> {
    let mut v = vec![img];
    while mip && (v.last().unwrap().width > 1 || v.last().unwrap().height > 1) {
        let next = half(v.last().unwrap());
        v.push(next);
    }
    v
}

/// Alpha 1 inside a paraboloid image's disc, 0 outside (the mask of each pass).
pub fn disc_alpha(mut img: EnvImage) -> EnvImage {
    let n = img.width as f32;
    for y in 0..img.height {
        for x in 0..img.width {
            let (u, v) = (2.0 * (x as f32 + 0.5) / n - 1.0, 2.0 * (y as f32 + 0.5) / n - 1.0);
            let mut c = img.texel(x, y);
            c[3] = if u * u + v * v <= 1.0 { 1.0 } else { 0.0 };
            img.set(x, y, c);
        }
    }
    img
}

fn upload(g: &Gl, target: GLenum, chain: &[EnvImage]) {
    for (level, img) in chain.iter().enumerate() {
        image_2d(g, target, level as i32, gl::RGBA, img.width as usize, img.height as usize, gl::RGBA, &img.to_rgba8());
    }
}

fn filters_and_wrap(g: &Gl, target: GLenum, f: Filter, wrap: GLenum) {
    let (min, mag) = f.gl();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.TexParameteri(target, gl::TEXTURE_MIN_FILTER, min as i32);
        g.TexParameteri(target, gl::TEXTURE_MAG_FILTER, mag as i32);
        for p in [gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T, gl::TEXTURE_WRAP_R] {
            g.TexParameteri(target, p, wrap as i32);
        }
    }
}


const STR: [GLenum; 3] = [gl::S, gl::T, gl::R];

/// The chart scene `chart_env:<map>:<size>:<filter>:<slices>`: the maps are built here, once
/// per process; the frame uploads them the first time and then only draws.
pub fn scene(kind: MapKind, size: u32, filter: Filter, slices: usize) -> Option<Runner> {
    if !(1..=4096).contains(&size) || !size.is_power_of_two() || !(3..=1024).contains(&slices) {
        return None;
    }
    let mip = filter == Filter::Mipmap;
    let mesh = Mesh::sphere(1.0, slices, (slices / 2).max(2));
    let images: Vec<Vec<EnvImage>> = match kind {
        MapKind::Cube | MapKind::CubeSeamless => {
            let cube = CubeMap::from_env(&Analytic, size, 2);
            cube.faces.into_iter().map(|f| levels(f, mip)).collect()
        }
        MapKind::Sphere => vec![levels(SphereMap::from_env(&Analytic, size, 2).0, mip)],
        MapKind::Paraboloid => {
            let p = DualParaboloid::from_env(&Analytic, size, 2);
            vec![levels(disc_alpha(p.front), mip), levels(disc_alpha(p.back), mip)]
        }
    };
    let name = NAME_BASE + 200;
    Some(Box::new(move |g: &Gl, w: i32, h: i32| {
        begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
        reset_units(g);
        // SAFETY: GL calls on the context the harness made current; every pointer passed points to
        // live local data of the length the call reads.
        unsafe {
            perspective(g, FOVY_DEG, w as f64 / h as f64, 1.0, 20.0);
            g.Enable(gl::DEPTH_TEST);
            g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.Translated(CENTRE[0], CENTRE[1], CENTRE[2]);
            match kind {
                MapKind::Cube | MapKind::CubeSeamless => {
                    texture(g, gl::TEXTURE_CUBE_MAP, name, |g| {
                        for (face, chain) in crate::scenes::envmaps::FACES.iter().zip(&images) {
                            upload(g, *face, chain);
                        }
                        filters_and_wrap(g, gl::TEXTURE_CUBE_MAP, filter, gl::CLAMP_TO_EDGE);
                    });
                    if kind == MapKind::CubeSeamless {
                        g.Enable(crate::scenes::envmaps::TEXTURE_CUBE_MAP_SEAMLESS);
                    }
                    g.Enable(gl::TEXTURE_CUBE_MAP);
                    texgen_all(g, gl::REFLECTION_MAP, &STR);
                    mesh.draw_arrays(g);
                    g.Disable(crate::scenes::envmaps::TEXTURE_CUBE_MAP_SEAMLESS);
                }
                MapKind::Sphere => {
                    texture(g, gl::TEXTURE_2D, name, |g| {
                        upload(g, gl::TEXTURE_2D, &images[0]);
                        filters_and_wrap(g, gl::TEXTURE_2D, filter, gl::CLAMP_TO_EDGE);
                    });
                    g.Enable(gl::TEXTURE_2D);
                    texgen_all(g, gl::SPHERE_MAP, &STR[..2]);
                    mesh.draw_arrays(g);
                }
                MapKind::Paraboloid => {
                    g.DepthFunc(gl::LEQUAL);
                    g.Enable(gl::ALPHA_TEST);
                    g.AlphaFunc(gl::GREATER, 0.5);
                    g.Enable(gl::TEXTURE_2D);
                    texgen_all(g, gl::REFLECTION_MAP, &STR);
                    for (k, front) in [true, false].into_iter().enumerate() {
                        texture(g, gl::TEXTURE_2D, name + 1 + k as u32, |g| {
                            upload(g, gl::TEXTURE_2D, &images[k]);
                            filters_and_wrap(g, gl::TEXTURE_2D, filter, gl::CLAMP_TO_BORDER);
                            g.TexParameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, [0.0f32; 4].as_ptr());
                        });
                        g.MatrixMode(gl::TEXTURE);
                        g.LoadMatrixf(paraboloid_texture_matrix(front).as_ptr());
                        g.MatrixMode(gl::MODELVIEW);
                        mesh.draw_arrays(g);
                    }
                    g.Disable(gl::ALPHA_TEST);
                    g.DepthFunc(gl::LESS);
                }
            }
        }
        reset_units(g);
    }))
}

/// The ground truth at `w` × `h` (row 0 at the bottom) and the mask of scored pixels.
pub fn truth(w: u32, h: u32) -> (Vec<[f32; 3]>, Vec<bool>) {
    let side = 4u32;
    let top = (FOVY_DEG.to_radians() / 2.0).tan();
    let right = top * w as f64 / h as f64;
    let mut colour = Vec::with_capacity((w * h) as usize);
    let mut mask = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let (mut acc, mut all_inner) = ([0.0f64; 3], true);
            for j in 0..side {
                for i in 0..side {
                    let xn = 2.0 * (x as f64 + (i as f64 + 0.5) / side as f64) / w as f64 - 1.0;
                    let yn = 2.0 * (y as f64 + (j as f64 + 0.5) / side as f64) / h as f64 - 1.0;
                    let (hit, inner) = reflect(normalize([xn * right, yn * top, -1.0]));
                    all_inner &= inner;
                    let Some(r) = hit else { continue };
                    let e = env([r[0] as f32, r[1] as f32, r[2] as f32]);
                    for ch in 0..3 {
                        acc[ch] += e[ch] as f64 / 255.0;
                    }
                }
            }
            let n = (side * side) as f64;
            colour.push(acc.map(|v| (v / n) as f32));
            mask.push(all_inner);
        }
    }
    (colour, mask)
}

/// The exact reflection vector of the eye ray along unit `d` off the sphere (`None` when it
/// misses), and whether the ray hits the sphere of radius `MASK_RADIUS`.
pub fn reflect(d: [f64; 3]) -> (Option<[f64; 3]>, bool) {
    let c = CENTRE;
    // |t d − c|² = ρ²: t² − 2 t (d·c) + |c|² − ρ² = 0, the nearer root.
    let b = dot(d, c);
    let disc = b * b - dot(c, c) + 1.0;
    let inner = b * b - dot(c, c) + MASK_RADIUS * MASK_RADIUS >= 0.0;
    if disc < 0.0 {
        return (None, inner);
    }
    let t = b - disc.sqrt();
    let n = [t * d[0] - c[0], t * d[1] - c[1], t * d[2] - c[2]];
    let k = 2.0 * dot(n, d);
    (Some([d[0] - k * n[0], d[1] - k * n[1], d[2] - k * n[2]]), inner)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalize(a: [f64; 3]) -> [f64; 3] {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

#[cfg(test)]
mod tests {
    use super::{dot, normalize, reflect, truth, CENTRE, MASK_RADIUS};

    #[test]
    fn reflection_obeys_the_mirror_law() {
        // Along the line to the centre the ray comes straight back.
        let d = normalize(CENTRE);
        let (r, inner) = reflect(d);
        let r = r.expect("hits");
        assert!(inner);
        for k in 0..3 {
            assert!((r[k] + d[k]).abs() < 1e-12, "{r:?}");
        }
        // Off-centre rays: |r| = 1, and r and d make equal angles with the normal.
        for (x, y) in [(0.1, 0.05), (-0.2, 0.13), (0.05, -0.25)] {
            let d = normalize([x, y, -1.0]);
            let (Some(r), _) = reflect(d) else { panic!("({x}, {y}) misses") };
            assert!((dot(r, r) - 1.0).abs() < 1e-12);
            let b = dot(d, CENTRE);
            let t = b - (b * b - dot(CENTRE, CENTRE) + 1.0).sqrt();
            let n = [t * d[0] - CENTRE[0], t * d[1] - CENTRE[1], t * d[2] - CENTRE[2]];
            assert!((dot(n, n) - 1.0).abs() < 1e-12, "the hit is on the unit sphere");
            assert!((dot(r, n) + dot(d, n)).abs() < 1e-12);
        }
        // A ray past the silhouette misses.
        assert!(reflect(normalize([0.5, 0.0, -1.0])).0.is_none());
    }

    #[test]
    fn the_scored_disc_is_the_inner_sphere() {
        let n = 65;
        let (rgb, mask) = truth(n, n);
        assert!(mask[(n / 2 * n + n / 2) as usize]);
        // Corners see no sphere: black and unscored.
        assert_eq!(rgb[0], [0.0; 3]);
        assert!(!mask[0]);
        // The silhouette of a sphere of radius ρ at distance D subtends asin(ρ / D); the
        // disc's radius in pixels is tan(asin(ρ / D)) / tan(20°) · n / 2. Pixels whose 16 rays
        // all hit are those well inside: between the disc of radius R − 1 and R.
        let dist = (CENTRE[0].powi(2) + CENTRE[1].powi(2) + CENTRE[2].powi(2)).sqrt();
        let radius = (MASK_RADIUS / dist).asin().tan() / 20f64.to_radians().tan() * n as f64 / 2.0;
        let scored = mask.iter().filter(|&&m| m).count() as f64;
        let pi = std::f64::consts::PI;
        assert!(scored <= pi * radius * radius && scored >= pi * (radius - 1.0).powi(2), "{scored} vs radius {radius}");
    }
}
