//! glTexGen / glGetTexGen (§2.11.4): errors, defaults, the three query types, the eye
//! plane's capture under the modelview (also replayed from a display list), GL_TEXTURE_BIT,
//! and generated coordinates as glRasterPos reports them. Values marked "Mesa" were read
//! from Mesa 22.3.6 llvmpipe with the same calls.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, P4};

fn tg(coord: u32, pname: u32, p: P4, vector: bool) -> Cmd {
    Cmd::TexGen { coord, pname, p, vector }
}
fn mode(coord: u32, m: u32) -> Cmd {
    tg(coord, gl::TEXTURE_GEN_MODE, P4::I([m as i32, 0, 0, 0]), false)
}
fn plane(coord: u32, which: u32, p: [f32; 4]) -> Cmd {
    tg(coord, which, P4::F(p), true)
}
fn floats(c: &mut Context, coord: u32, pname: u32) -> Vec<f32> {
    c.get_tex_gen(coord, pname).unwrap().to_floats().collect()
}

#[test]
fn error_cases() {
    let mut c = ctx(4, 4);
    let cases = [
        (mode(gl::S + 4, gl::EYE_LINEAR), gl::INVALID_ENUM),
        (mode(gl::R, gl::SPHERE_MAP), gl::INVALID_ENUM),
        (mode(gl::Q, gl::SPHERE_MAP), gl::INVALID_ENUM),
        (mode(gl::Q, gl::REFLECTION_MAP), gl::INVALID_ENUM),
        (mode(gl::Q, gl::NORMAL_MAP), gl::INVALID_ENUM),
        (mode(gl::S, gl::ADD), gl::INVALID_ENUM),
        (tg(gl::S, gl::TEXTURE_ENV_MODE, P4::I([gl::EYE_LINEAR as i32, 0, 0, 0]), false), gl::INVALID_ENUM),
        (tg(gl::S, gl::EYE_PLANE, P4::F([1.0, 0.0, 0.0, 0.0]), false), gl::INVALID_ENUM),
        (tg(gl::S, gl::OBJECT_PLANE, P4::I([1, 0, 0, 0]), false), gl::INVALID_ENUM),
        (mode(gl::R, gl::NORMAL_MAP), gl::NO_ERROR),
        (mode(gl::R, gl::REFLECTION_MAP), gl::NO_ERROR),
        (mode(gl::T, gl::SPHERE_MAP), gl::NO_ERROR),
        (mode(gl::Q, gl::OBJECT_LINEAR), gl::NO_ERROR),
        (tg(gl::S, gl::TEXTURE_GEN_MODE, P4::F([gl::OBJECT_LINEAR as f32, 0.0, 0.0, 0.0]), true), gl::NO_ERROR),
    ];
    for (cmd, want) in cases {
        assert_eq!(run(&mut c, &[cmd.clone()]), want, "{cmd:?}");
    }
    // A failed call changes nothing.
    assert_eq!(floats(&mut c, gl::R, gl::TEXTURE_GEN_MODE), vec![gl::REFLECTION_MAP as f32]);
    assert!(c.get_tex_gen(gl::S, gl::TEXTURE_ENV_MODE).is_none());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert!(c.get_tex_gen(0, gl::TEXTURE_GEN_MODE).is_none());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // Between Begin and End (the error flag is read after End).
    assert_eq!(run(&mut c, &[Cmd::Begin(gl::POINTS), mode(gl::S, gl::EYE_LINEAR), Cmd::End]), gl::INVALID_OPERATION);
    c.submit(Cmd::Begin(gl::POINTS));
    assert!(c.get_tex_gen(gl::S, gl::TEXTURE_GEN_MODE).is_none());
    assert_eq!(run(&mut c, &[Cmd::End]), gl::INVALID_OPERATION);
    assert_eq!(floats(&mut c, gl::S, gl::TEXTURE_GEN_MODE), vec![gl::OBJECT_LINEAR as f32]);
}

#[test]
fn defaults_and_query_types() {
    let mut c = ctx(4, 4);
    for coord in [gl::S, gl::T, gl::R, gl::Q] {
        // Table 6.29 (Mesa too): EYE_LINEAR.
        let m: Vec<i32> = c.get_tex_gen(coord, gl::TEXTURE_GEN_MODE).unwrap().to_ints().collect();
        assert_eq!(m, vec![gl::EYE_LINEAR as i32]);
    }
    assert_eq!(floats(&mut c, gl::S, gl::OBJECT_PLANE), vec![1.0, 0.0, 0.0, 0.0]);
    assert_eq!(floats(&mut c, gl::T, gl::EYE_PLANE), vec![0.0, 1.0, 0.0, 0.0]);
    assert_eq!(floats(&mut c, gl::R, gl::OBJECT_PLANE), vec![0.0; 4]);
    assert_eq!(floats(&mut c, gl::Q, gl::EYE_PLANE), vec![0.0; 4]);
    run(&mut c, &[plane(gl::R, gl::OBJECT_PLANE, [1.25, -2.6, 3.0, 1e10])]);
    let g = c.get_tex_gen(gl::R, gl::OBJECT_PLANE).unwrap();
    assert_eq!(g.to_doubles().collect::<Vec<_>>(), vec![1.25, -2.6f32 as f64, 3.0, 1e10f32 as f64]);
    // Integers round (§6.1.2) and saturate.
    assert_eq!(g.to_ints().collect::<Vec<_>>(), vec![1, -3, 3, i32::MAX]);
    // Integer planes are taken as is (not normalised).
    run(&mut c, &[tg(gl::Q, gl::OBJECT_PLANE, P4::I([7, -8, 0, 1]), true)]);
    assert_eq!(floats(&mut c, gl::Q, gl::OBJECT_PLANE), vec![7.0, -8.0, 0.0, 1.0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn eye_plane_uses_modelview_at_call_and_at_replay() {
    let mut c = ctx(4, 4);
    // Mesa: (1,1,1,1) under translate(1,2,3)·scale(2,-1,1) reads back 0.5 -1 1 -0.5.
    run(&mut c, &[Cmd::Translate([1.0, 2.0, 3.0]), Cmd::Scale([2.0, -1.0, 1.0]), plane(gl::S, gl::EYE_PLANE, [1.0; 4])]);
    assert_eq!(floats(&mut c, gl::S, gl::EYE_PLANE), vec![0.5, -1.0, 1.0, -0.5]);
    // Changing the modelview afterwards does not move the stored plane.
    run(&mut c, &[Cmd::LoadIdentity]);
    assert_eq!(floats(&mut c, gl::S, gl::EYE_PLANE), vec![0.5, -1.0, 1.0, -0.5]);
    // Compiled under the identity, replayed under scale(2,1,1): transformed at replay
    // (Mesa: 0.5 0 0 0).
    let l = c.gen_lists(1);
    c.new_list(l, gl::COMPILE);
    c.submit(plane(gl::T, gl::EYE_PLANE, [1.0, 0.0, 0.0, 0.0]));
    c.end_list();
    assert_eq!(floats(&mut c, gl::T, gl::EYE_PLANE), vec![0.0, 1.0, 0.0, 0.0], "compile only");
    run(&mut c, &[Cmd::Scale([2.0, 1.0, 1.0]), Cmd::CallList(l)]);
    assert_eq!(floats(&mut c, gl::T, gl::EYE_PLANE), vec![0.5, 0.0, 0.0, 0.0]);
    // The object plane ignores the modelview.
    run(&mut c, &[plane(gl::T, gl::OBJECT_PLANE, [1.0, 0.0, 0.0, 0.0])]);
    assert_eq!(floats(&mut c, gl::T, gl::OBJECT_PLANE), vec![1.0, 0.0, 0.0, 0.0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn active_unit_and_texture_bit() {
    let mut c = ctx(4, 4);
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE3), mode(gl::S, gl::SPHERE_MAP), Cmd::Enable(gl::TEXTURE_GEN_S)]);
    run(&mut c, &[Cmd::PushAttrib(gl::TEXTURE_BIT)]);
    run(&mut c, &[
        mode(gl::S, gl::OBJECT_LINEAR),
        plane(gl::S, gl::EYE_PLANE, [9.0; 4]),
        Cmd::Disable(gl::TEXTURE_GEN_S),
        Cmd::ActiveTexture(gl::TEXTURE0),
        mode(gl::T, gl::NORMAL_MAP),
    ]);
    run(&mut c, &[Cmd::PopAttrib]);
    // Mesa: SPHERE_MAP and TEXTURE_GEN_S on again after the pop.
    assert_eq!(c.get(gl::ACTIVE_TEXTURE).unwrap().to_ints().next(), Some(gl::TEXTURE3 as i32));
    assert_eq!(floats(&mut c, gl::S, gl::TEXTURE_GEN_MODE), vec![gl::SPHERE_MAP as f32]);
    assert_eq!(floats(&mut c, gl::S, gl::EYE_PLANE), vec![1.0, 0.0, 0.0, 0.0]);
    assert!(c.is_enabled(gl::TEXTURE_GEN_S));
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE0)]);
    assert_eq!(floats(&mut c, gl::T, gl::TEXTURE_GEN_MODE), vec![gl::EYE_LINEAR as f32]);
    // Other groups do not restore texgen.
    run(&mut c, &[Cmd::PushAttrib(gl::LIGHTING_BIT), mode(gl::T, gl::NORMAL_MAP), Cmd::PopAttrib]);
    assert_eq!(floats(&mut c, gl::T, gl::TEXTURE_GEN_MODE), vec![gl::NORMAL_MAP as f32]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

fn raster_tex(c: &mut Context) -> Vec<f32> {
    c.get(gl::CURRENT_RASTER_TEXTURE_COORDS).unwrap().to_floats().collect()
}

#[test]
fn generated_coordinates_reach_the_raster_position() {
    let mut c = ctx(8, 8);
    run(&mut c, &[
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::Ortho([-10.0, 10.0, -10.0, 10.0, -10.0, 10.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        mode(gl::S, gl::SPHERE_MAP),
        mode(gl::T, gl::SPHERE_MAP),
        Cmd::Enable(gl::TEXTURE_GEN_S),
        Cmd::Enable(gl::TEXTURE_GEN_T),
        Cmd::Normal([0.0, 0.0, 1.0]),
        Cmd::RasterPos([1.0, 0.0, -5.0, 1.0]),
    ]);
    // Mesa: 0.549269 0.5 0 1 (r and q are the current coordinates).
    let t = raster_tex(&mut c);
    assert!((t[0] - 0.549269).abs() < 1e-6, "{t:?}");
    assert_eq!(&t[1..], &[0.5, 0.0, 1.0]);
    // EYE_LINEAR plane captured under a translation, then the texture matrix.
    run(&mut c, &[
        Cmd::Disable(gl::TEXTURE_GEN_T),
        mode(gl::S, gl::EYE_LINEAR),
        plane(gl::S, gl::EYE_PLANE, [1.0, 0.0, 0.0, 0.0]),
        Cmd::Translate([5.0, 0.0, 0.0]),
        Cmd::MatrixMode(gl::TEXTURE),
        Cmd::Scale([0.5, 1.0, 1.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::TexCoord(gl::TEXTURE0, [0.0, 2.0, 3.0, 4.0]),
        Cmd::RasterPos([1.0, 1.0, 1.0, 1.0]),
    ]);
    // x_eye = 6; the texture matrix halves s.
    assert_eq!(raster_tex(&mut c), vec![3.0, 2.0, 3.0, 4.0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}
