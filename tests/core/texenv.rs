//! glTexEnv / glGetTexEnv (§3.8.13–3.8.14) and the texture limits: errors, defaults
//! (Table 6.27), query types, units, GL_TEXTURE_BIT and display lists. Values marked "Mesa"
//! were read from Mesa 22.3.6 llvmpipe with the same calls.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, P4};

fn env(pname: u32, v: u32) -> Cmd {
    Cmd::TexEnv { target: gl::TEXTURE_ENV, pname, p: P4::I([v as i32, 0, 0, 0]), vector: false }
}
fn envf(pname: u32, v: f32) -> Cmd {
    Cmd::TexEnv { target: gl::TEXTURE_ENV, pname, p: P4::F([v, 0.0, 0.0, 0.0]), vector: false }
}
fn bias(v: f32) -> Cmd {
    Cmd::TexEnv { target: gl::TEXTURE_FILTER_CONTROL, pname: gl::TEXTURE_LOD_BIAS, p: P4::F([v, 0.0, 0.0, 0.0]), vector: true }
}
fn color(p: P4) -> Cmd {
    Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_COLOR, p, vector: true }
}
fn geti(c: &mut Context, pname: u32) -> i32 {
    c.get_tex_env(gl::TEXTURE_ENV, pname).unwrap().to_ints().next().unwrap()
}
fn getf(c: &mut Context, target: u32, pname: u32) -> Vec<f32> {
    c.get_tex_env(target, pname).unwrap().to_floats().collect()
}

#[test]
fn defaults() {
    let mut c = ctx(4, 4);
    let want = [
        (gl::TEXTURE_ENV_MODE, gl::MODULATE),
        (gl::COMBINE_RGB, gl::MODULATE),
        (gl::COMBINE_ALPHA, gl::MODULATE),
        (gl::SRC0_RGB, gl::TEXTURE),
        (gl::SRC1_RGB, gl::PREVIOUS),
        (gl::SRC2_RGB, gl::CONSTANT),
        (gl::SRC0_ALPHA, gl::TEXTURE),
        (gl::SRC1_ALPHA, gl::PREVIOUS),
        (gl::SRC2_ALPHA, gl::CONSTANT),
        (gl::OPERAND0_RGB, gl::SRC_COLOR),
        (gl::OPERAND1_RGB, gl::SRC_COLOR),
        (gl::OPERAND2_RGB, gl::SRC_ALPHA),
        (gl::OPERAND0_ALPHA, gl::SRC_ALPHA),
        (gl::OPERAND1_ALPHA, gl::SRC_ALPHA),
        (gl::OPERAND2_ALPHA, gl::SRC_ALPHA),
        (gl::RGB_SCALE, 1),
        (gl::ALPHA_SCALE, 1),
    ];
    for (pname, v) in want {
        assert_eq!(geti(&mut c, pname), v as i32, "pname {pname:#x}");
    }
    assert_eq!(getf(&mut c, gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR), vec![0.0; 4]);
    assert_eq!(getf(&mut c, gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS), vec![0.0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn error_cases() {
    let mut c = ctx(4, 4);
    let bad_target = Cmd::TexEnv { target: gl::TEXTURE_2D, pname: gl::TEXTURE_ENV_MODE, p: P4::I([gl::ADD as i32, 0, 0, 0]), vector: false };
    let sprite = Cmd::TexEnv { target: gl::POINT_SPRITE, pname: gl::COORD_REPLACE, p: P4::I([2, 0, 0, 0]), vector: false };
    let sprite_mode = Cmd::TexEnv { target: gl::POINT_SPRITE, pname: gl::TEXTURE_ENV_MODE, p: P4::I([gl::ADD as i32, 0, 0, 0]), vector: false };
    let filter_mode = Cmd::TexEnv { target: gl::TEXTURE_FILTER_CONTROL, pname: gl::TEXTURE_ENV_MODE, p: P4::I([gl::ADD as i32, 0, 0, 0]), vector: false };
    let cases = [
        (bad_target, gl::INVALID_ENUM),
        (sprite, gl::INVALID_VALUE),
        (sprite_mode, gl::INVALID_ENUM),
        (filter_mode, gl::INVALID_ENUM),
        (envf(gl::TEXTURE_LOD_BIAS, 1.0), gl::INVALID_ENUM),
        (env(gl::TEXTURE_ENV_MODE, gl::SUBTRACT), gl::INVALID_ENUM),
        (env(gl::TEXTURE_ENV_MODE, gl::DOT3_RGB), gl::INVALID_ENUM),
        (env(gl::COMBINE_RGB, gl::DECAL), gl::INVALID_ENUM),
        (env(gl::COMBINE_ALPHA, gl::DOT3_RGB), gl::INVALID_ENUM),
        (env(gl::COMBINE_ALPHA, gl::DOT3_RGBA), gl::INVALID_ENUM),
        (env(gl::SRC0_RGB, gl::TEXTURE0 + 4), gl::INVALID_ENUM),
        (env(gl::SRC1_ALPHA, gl::ZERO), gl::INVALID_ENUM),
        (env(gl::SRC2_RGB, gl::SRC_COLOR), gl::INVALID_ENUM),
        (env(gl::OPERAND0_RGB, gl::CONSTANT), gl::INVALID_ENUM),
        (env(gl::OPERAND0_ALPHA, gl::SRC_COLOR), gl::INVALID_ENUM),
        (env(gl::OPERAND2_ALPHA, gl::ONE_MINUS_SRC_COLOR), gl::INVALID_ENUM),
        (env(gl::SRC0_RGB + 3, gl::TEXTURE), gl::INVALID_ENUM),
        (envf(gl::TEXTURE_ENV_COLOR, 1.0), gl::INVALID_ENUM),
        (envf(gl::RGB_SCALE, 3.0), gl::INVALID_VALUE),
        (envf(gl::RGB_SCALE, 2.5), gl::INVALID_VALUE),
        (envf(gl::ALPHA_SCALE, 0.0), gl::INVALID_VALUE),
        (envf(gl::ALPHA_SCALE, f32::NAN), gl::INVALID_VALUE),
        (env(gl::RGB_SCALE, 2), gl::NO_ERROR),
        (envf(gl::ALPHA_SCALE, 4.0), gl::NO_ERROR),
        (env(gl::COMBINE_ALPHA, gl::SUBTRACT), gl::NO_ERROR),
        (env(gl::COMBINE_RGB, gl::DOT3_RGBA), gl::NO_ERROR),
        (env(gl::SRC0_RGB, gl::TEXTURE3), gl::NO_ERROR),
        (env(gl::OPERAND1_ALPHA, gl::ONE_MINUS_SRC_ALPHA), gl::NO_ERROR),
        (env(gl::SOURCE0_RGB, gl::PREVIOUS), gl::NO_ERROR),
    ];
    for (cmd, want) in cases {
        assert_eq!(run(&mut c, &[cmd.clone()]), want, "{cmd:?}");
    }
    // Failed calls changed nothing; the accepted ones did (Mesa agrees on each code above,
    // except ZERO as a source, which Mesa takes as an extension).
    assert_eq!(geti(&mut c, gl::TEXTURE_ENV_MODE), gl::MODULATE as i32);
    assert_eq!(geti(&mut c, gl::RGB_SCALE), 2);
    assert_eq!(geti(&mut c, gl::ALPHA_SCALE), 4);
    assert_eq!(geti(&mut c, gl::COMBINE_ALPHA), gl::SUBTRACT as i32);
    assert_eq!(geti(&mut c, gl::SRC0_RGB), gl::PREVIOUS as i32);
    assert_eq!(geti(&mut c, gl::SRC1_ALPHA), gl::PREVIOUS as i32);
    assert_eq!(geti(&mut c, gl::OPERAND1_ALPHA), gl::ONE_MINUS_SRC_ALPHA as i32);
    for (t, p) in [(gl::TEXTURE_2D, gl::TEXTURE_ENV_MODE), (gl::TEXTURE_ENV, gl::TEXTURE_LOD_BIAS), (gl::POINT_SPRITE, gl::TEXTURE_ENV_MODE)] {
        assert!(c.get_tex_env(t, p).is_none());
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
    }
    // Between Begin and End (the error flag is read after End).
    assert_eq!(run(&mut c, &[Cmd::Begin(gl::POINTS), env(gl::TEXTURE_ENV_MODE, gl::ADD), Cmd::End]), gl::INVALID_OPERATION);
    c.submit(Cmd::Begin(gl::POINTS));
    assert!(c.get_tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE).is_none());
    assert_eq!(run(&mut c, &[Cmd::End]), gl::INVALID_OPERATION);
    assert_eq!(geti(&mut c, gl::TEXTURE_ENV_MODE), gl::MODULATE as i32);
}

#[test]
fn color_conversions_and_lod_bias() {
    let mut c = ctx(4, 4);
    // Mesa: these integers read back as floats 1 2.32830644e-10 0 0.5 and as integers
    // 2147483647 0 0 1073741823.
    run(&mut c, &[color(P4::I([i32::MAX, 0, i32::MIN, 0x4000_0000]))]);
    let f = getf(&mut c, gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR);
    assert_eq!(f[0], 1.0);
    assert_eq!(f[1], 2.32830644e-10);
    assert_eq!(f[2], 0.0);
    assert!((f[3] - 0.5).abs() < 1e-9, "{f:?}");
    let i: Vec<i32> = c.get_tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR).unwrap().to_ints().collect();
    assert_eq!(&i[..3], &[i32::MAX, 0, 0]);
    // ±1: 0.5 · (2³¹ − 1) is half-way between two integers (glemu rounds; Mesa 1073741823).
    assert!((i[3] - 1_073_741_823).abs() <= 1, "{i:?}");
    // Floats clamp to [0, 1] (Mesa: 1 0 0.5 0.25).
    run(&mut c, &[color(P4::F([2.0, -1.0, 0.5, 0.25]))]);
    assert_eq!(getf(&mut c, gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR), vec![1.0, 0.0, 0.5, 0.25]);
    // The LOD bias is stored unclamped (Mesa: 100 reads back 100).
    run(&mut c, &[bias(100.0)]);
    assert_eq!(getf(&mut c, gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS), vec![100.0]);
    run(&mut c, &[bias(1.6)]);
    let d: Vec<f64> = c.get_tex_env(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS).unwrap().to_doubles().collect();
    assert_eq!(d, vec![1.6f32 as f64]);
    let i: Vec<i32> = c.get_tex_env(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS).unwrap().to_ints().collect();
    assert_eq!(i, vec![2], "rounded (§6.1.2); Mesa truncates to 1");
    // Enums as floats are truncated (Mesa: ADD).
    run(&mut c, &[envf(gl::TEXTURE_ENV_MODE, gl::ADD as f32)]);
    assert_eq!(geti(&mut c, gl::TEXTURE_ENV_MODE), gl::ADD as i32);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn limits() {
    let mut c = ctx(4, 4);
    for (pname, v) in [
        (gl::MAX_TEXTURE_UNITS, 4.0),
        (gl::MAX_TEXTURE_COORDS, 4.0),
        (gl::MAX_TEXTURE_IMAGE_UNITS, 4.0),
        (gl::MAX_TEXTURE_LOD_BIAS, 16.0),
        (gl::ACTIVE_TEXTURE, gl::TEXTURE0 as f64),
        (gl::CLIENT_ACTIVE_TEXTURE, gl::TEXTURE0 as f64),
    ] {
        assert_eq!(c.get(pname).unwrap().to_doubles().next(), Some(v), "pname {pname:#x}");
    }
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn units_push_pop_and_lists() {
    let mut c = ctx(4, 4);
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE2), env(gl::TEXTURE_ENV_MODE, gl::DECAL), bias(-2.0)]);
    run(&mut c, &[Cmd::PushAttrib(gl::TEXTURE_BIT)]);
    run(&mut c, &[env(gl::TEXTURE_ENV_MODE, gl::BLEND), bias(3.0), Cmd::ActiveTexture(gl::TEXTURE0), env(gl::COMBINE_RGB, gl::ADD)]);
    run(&mut c, &[Cmd::PopAttrib]);
    // Mesa restores the environment with GL_TEXTURE_BIT.
    assert_eq!(geti(&mut c, gl::TEXTURE_ENV_MODE), gl::DECAL as i32, "unit 2 active again");
    assert_eq!(getf(&mut c, gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS), vec![-2.0]);
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE0)]);
    assert_eq!(geti(&mut c, gl::COMBINE_RGB), gl::MODULATE as i32);
    assert_eq!(geti(&mut c, gl::TEXTURE_ENV_MODE), gl::MODULATE as i32, "units are separate");
    // Compiled, not executed; executed on the unit active at replay.
    let l = c.gen_lists(1);
    c.new_list(l, gl::COMPILE);
    c.submit(env(gl::TEXTURE_ENV_MODE, gl::REPLACE));
    c.submit(color(P4::F([0.25, 0.5, 0.75, 1.0])));
    c.end_list();
    assert_eq!(geti(&mut c, gl::TEXTURE_ENV_MODE), gl::MODULATE as i32);
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE1), Cmd::CallList(l)]);
    assert_eq!(geti(&mut c, gl::TEXTURE_ENV_MODE), gl::REPLACE as i32);
    assert_eq!(getf(&mut c, gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR), vec![0.25, 0.5, 0.75, 1.0]);
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE0)]);
    assert_eq!(geti(&mut c, gl::TEXTURE_ENV_MODE), gl::MODULATE as i32);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}
