use super::{linear_env, max_diff};
use crate::envmap::conversions::*;
use crate::envmap::cube::{normalize, CubeMap, Face};
use crate::envmap::maps::{DualParaboloid, EnvMap, LatLongMap, SphereMap};
use crate::envmap::image::EnvImage;

/// A narrow bright lobe exp(400(d·d0 − 1)) around d0 (about 3° wide): finds where d0 lands.
fn lobe(d0: [f32; 3]) -> impl Fn([f32; 3]) -> [f32; 4] {
    let d0 = normalize(d0);
    move |d| {
        let v = (400.0 * (d[0] * d0[0] + d[1] * d0[1] + d[2] * d0[2] - 1.0)).exp();
        [v, v, v, 1.0]
    }
}

fn argmax(img: &EnvImage) -> (u32, u32) {
    let mut best = (0, 0, f32::MIN);
    for y in 0..img.height {
        for x in 0..img.width {
            let v = img.texel(x, y)[0];
            if v > best.2 {
                best = (x, y, v);
            }
        }
    }
    (best.0, best.1)
}

#[test]
fn known_directions_land_on_known_texels() {
    // d0 = (1, 0.5, 0.3)/|…|; the expected texels worked out from the formulas by hand:
    //   sphere: m = 2√(rx² + ry² + (rz + 1)²) = 3.17384, (s, t) = (0.77218, 0.63609) → 64² texel (49, 40)
    //   latlong: φ = atan2(rx, −rz) = 1.86089, θ = asin(ry) = 0.44671,
    //            (s, t) = (0.79617, 0.64219) → 128×64 texel (101, 41)
    //   paraboloid (front, rz ≥ 0): (rx, ry)/(1 + rz) = (0.68608, 0.34304),
    //            (s, t) = (0.84304, 0.67152) → 64² texel (53, 42)
    //   cube: +X, sc = −rz/rx = −0.3, tc = −0.5, (s, t) = (0.35, 0.25) → 32² texel (11, 8)
    let d0 = [1.0, 0.5, 0.3];
    let cube = CubeMap::from_fn(64, lobe(d0));
    assert_eq!(argmax(&cube_to_sphere(&cube, 64, 1).0), (49, 40));
    assert_eq!(argmax(&cube_to_latlong(&cube, 128, 64, 1).0), (101, 41));
    let p = cube_to_paraboloid(&cube, 64, 1);
    assert_eq!(argmax(&p.front), (53, 42));
    // The back image inside its disc holds rz < 0 only (its corners continue into the front
    // hemisphere and may show the lobe).
    let inside = |x: u32, y: u32| ((x as f32 + 0.5) / 32.0 - 1.0).powi(2) + ((y as f32 + 0.5) / 32.0 - 1.0).powi(2) < 1.0;
    let back_max = (0..64 * 64).filter(|i| inside(i % 64, i / 64)).map(|i| p.back.data[i as usize][0]).fold(0.0, f32::max);
    assert!(back_max < 1e-3, "the lobe is in the front hemisphere: {back_max}");
    let small = CubeMap::from_env(&SphereMap::from_env(&cube, 128, 1), 32, 1);
    let (f, x, y) = small.texel_for_direction(d0);
    assert_eq!((f, x, y), (Face::PosX, 11, 8));
    assert_eq!(argmax(small.face(Face::PosX)), (11, 8));
}

#[test]
fn cube_to_sphere_to_cube_away_from_the_rim() {
    let cube = CubeMap::from_fn(32, linear_env);
    let back = sphere_to_cube(&cube_to_sphere(&cube, 128, 1), 32, 1);
    // Two bilinear resamplings of a function linear in the direction: each errs by the
    // function's curvature in texel coordinates, ≤ h²|f''|/8 per axis, about 5e−4 for a 32²
    // cube (h = 2/32 in face units, |f''| ≲ 1). Measured 0.0014 for rz > −0.5; bound 0.002.
    // The sphere map's texels grow without bound towards the rim (rz → −1), where the error
    // measured 0.025. A mirrored or rotated face would be off by up to 1.
    let e = max_diff(&cube, &back, |d| d[2] > -0.5);
    assert!(e < 0.002, "away from the rim: {e}");
    let rim = max_diff(&cube, &back, |_| true);
    println!("cube→sphere→cube: {e} (rz > −0.5), {rim} (all)");
    assert!(rim > e, "the rim loses resolution");
}

#[test]
fn cube_to_latlong_to_cube() {
    let cube = CubeMap::from_fn(32, linear_env);
    let back = latlong_to_cube(&cube_to_latlong(&cube, 128, 64, 1), 32, 1);
    // As above (two bilinear resamplings, ~5e−4 each): measured 0.0015 everywhere, poles and
    // the +z seam included (s wraps); bound 0.002.
    let e = max_diff(&cube, &back, |_| true);
    println!("cube→latlong→cube: {e}");
    assert!(e < 0.002, "{e}");
}

#[test]
fn cube_to_paraboloid_to_cube() {
    let cube = CubeMap::from_fn(32, linear_env);
    let back = paraboloid_to_cube(&cube_to_paraboloid(&cube, 64, 1), 32, 1);
    // As above: measured 0.0015 everywhere (the paraboloid's sampling rate varies only 4:1
    // over the disc, no rim singularity); bound 0.002.
    let e = max_diff(&cube, &back, |_| true);
    println!("cube→paraboloid→cube: {e}");
    assert!(e < 0.002, "{e}");
}

#[test]
fn supersampling_averages_the_footprint() {
    // A cube map black except +X white, to a 4×2 latlong map: texel (2, 1) spans
    // φ ∈ [0, π/2], θ ∈ [0, π/2], partly +X, partly +Y and −Z. Its centre direction
    // (½, √½, −½) is on +Y, so n = 1 gives 0 (nearest-centre only); n = 8 averages 64 samples
    // of which a fraction (strictly between 0 and 1) lie on +X.
    let mut cube = CubeMap::new(8);
    cube.faces[Face::PosX.index()] = EnvImage::filled(8, 8, [1.0; 4]);
    let one = cube_to_latlong(&cube, 4, 2, 1);
    let ss = cube_to_latlong(&cube, 4, 2, 8);
    let (a, b) = (one.0.texel(2, 1)[0], ss.0.texel(2, 1)[0]);
    assert!(a == 0.0 || a == 1.0, "{a}");
    assert!(b > 0.1 && b < 0.9, "{b}");
    // The mean over all of the map's texels weighted by their solid angle is the fraction of
    // the sphere +X covers, 1/6: with supersampling 8 it is within 1% (measured 0.1666).
    let big = cube_to_latlong(&cube, 64, 32, 8);
    let mut m = 0.0;
    for y in 0..32 {
        let w = ((y + 1) as f32 / 32.0 * std::f32::consts::PI - std::f32::consts::FRAC_PI_2).sin() - (y as f32 / 32.0 * std::f32::consts::PI - std::f32::consts::FRAC_PI_2).sin();
        for x in 0..64 {
            m += big.0.texel(x, y)[0] * w / 2.0 / 64.0;
        }
    }
    assert!((m - 1.0 / 6.0).abs() < 0.01 / 6.0, "{m}");
}

#[test]
fn every_map_samples_a_constant_exactly() {
    let c = [0.25, 0.5, 0.75, 1.0];
    let cube = CubeMap::from_fn(4, |_| c);
    let maps: [Box<dyn EnvMap>; 3] = [
        Box::new(cube_to_sphere(&cube, 16, 2)),
        Box::new(cube_to_latlong(&cube, 16, 8, 2)),
        Box::new(cube_to_paraboloid(&cube, 16, 2)),
    ];
    for m in &maps {
        for d in [[0.0, 0.0, -1.0], [1.0, 2.0, 3.0], [-0.3, -0.9, 0.1], [0.0, 0.0, 0.0]] {
            let p = m.sample(d);
            // Sums of bilinear weights: 1 within f32 rounding.
            assert!(p.iter().zip(c).all(|(a, b)| (a - b).abs() < 1e-5), "{d:?} {p:?}");
        }
    }
    let _ = DualParaboloid::coords([0.0; 3]);
    let _ = LatLongMap::coords([f32::NAN; 3]);
}
