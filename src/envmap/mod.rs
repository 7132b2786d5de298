//! Environment-map tools beyond GL: cube maps made from the scene, conversions between
//! parameterisations, irradiance and glossy prefiltering.
//!
//! ```text
//!  image.rs        EnvImage: float RGBA, row 0 = t = 0 (as glTexImage2D reads), bilinear
//!  cube.rs         CubeMap: GL face order/orientation (Table 3.19), texel ↔ direction,
//!                  exact texel solid angles, seamless bilinear lookup
//!  maps.rs         SphereMap (GL SPHERE_MAP), LatLongMap, DualParaboloid; the EnvMap trait
//!  conversions.rs  any EnvMap → any map: bilinear at texel centres, n×n supersampled
//!  irradiance.rs   brute-force irradiance: (1/π) Σ L max(0, n·ω) Ω over every texel
//!  sh9.rs          Ramamoorthi–Hanrahan 9-term SH irradiance (error bound vs brute force)
//!  glossy.rs       cosine-power prefiltered map Σ L max(0, r·ω)^k Ω / Σ max(0, r·ω)^k Ω
//!  capture.rs      capture_cube: six 90° renders through the Context, read back
//! ```
//!
//! Directions are in the cube map's frame; for a map looked up through texgen that is eye
//! space (REFLECTION_MAP, NORMAL_MAP and SPHERE_MAP all produce eye-space vectors). Every
//! conversion and filter works on all four channels alike. The C functions are
//! include/GL/glemu_envmap.h (capi/osmesa/src/envmap.rs).
//!
//! ```
//! use glemu::envmap::{cube_to_sphere, CubeMap, Face, Sh9};
//!
//! // A sky: white above the horizon, dark grey below.
//! let sky = CubeMap::from_fn(32, |d| if d[1] > 0.0 { [1.0; 4] } else { [0.2, 0.2, 0.2, 1.0] });
//! // Table 3.19: r = (5, −1, 2) looks up +X at (s, t) = (0.3, 0.6), texel (9, 19) of 32².
//! assert_eq!(sky.texel_for_direction([5.0, -1.0, 2.0]), (Face::PosX, 9, 19));
//! // For GL_SPHERE_MAP texgen (2×2 supersampled): +z is the centre, and it is above-horizon
//! // white there.
//! let sphere = cube_to_sphere(&sky, 128, 2);
//! assert!((sphere.0.texel(64, 80)[0] - 1.0).abs() < 1e-6);
//! // Irradiance: a surface facing up sees the whole sky, E = 1; facing sideways half of
//! // each, E = 0.6 (to the texel sum's quadrature, ~1e−4).
//! let sh = Sh9::project(&sky);
//! assert!((sh.irradiance([0.0, 1.0, 0.0])[0] - 1.0).abs() < 1e-3);
//! assert!((sh.irradiance([1.0, 0.0, 0.0])[0] - 0.6).abs() < 1e-3);
//! // As a cube map for GL_NORMAL_MAP texgen:
//! let diffuse = sh.irradiance_cube(16);
//! ```

pub mod capture;
pub mod conversions;
pub mod cube;
pub mod glossy;
pub mod image;
pub mod irradiance;
pub mod maps;
mod par;
pub mod sh9;
#[cfg(test)]
mod tests;

pub use capture::capture_cube;
pub use conversions::{cube_to_latlong, cube_to_paraboloid, cube_to_sphere, latlong_to_cube, paraboloid_to_cube, sphere_to_cube};
pub use cube::{direction_to_face, face_to_direction, texel_solid_angle, CubeMap, Face};
pub use glossy::prefilter_glossy;
pub use image::{EnvImage, Wrap};
pub use irradiance::irradiance_brute_force;
pub use maps::{paraboloid_texture_matrix, DualParaboloid, EnvMap, LatLongMap, SphereMap};
pub use sh9::{irradiance_sh9, Sh9};
