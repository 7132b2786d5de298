//! Texturing in the fragment stage (§3.8.10, 3.8.13–3.8.16): which unit textures with what,
//! multitexture order, the crossbar, and the direct texel path against the float path.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, P4};

fn i4(v: u32) -> P4 {
    P4::I([v as i32; 4])
}

/// A 2×2 RGBA texture of one colour, NEAREST, on the bound target `target` (a 2D target or
/// a cube face target; `faces` lists them).
fn solid(c: &mut Context, targets: &[u32], param_target: u32, rgba: [u8; 4]) {
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    let px: Vec<u8> = [rgba; 4].concat();
    for &t in targets {
        c.tex_image(2, t, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    }
    run(c, &[
        Cmd::TexParameter(param_target, gl::TEXTURE_MIN_FILTER, i4(gl::NEAREST), false),
        Cmd::TexParameter(param_target, gl::TEXTURE_MAG_FILTER, i4(gl::NEAREST), false),
    ]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

const FACES: [u32; 6] = [
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_X,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Y,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Z,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
];

/// An 8×8 window-filling quad with colour `color` and coordinates (0.25, 0.25, 1) on every
/// unit (a +Z cube direction too); returns pixel (3, 3).
fn quad(c: &mut Context, color: [f32; 4]) -> [u8; 4] {
    let mut cmds = vec![Cmd::MatrixMode(gl::PROJECTION), Cmd::LoadIdentity, Cmd::Ortho([0.0, 8.0, 0.0, 8.0, -1.0, 1.0]), Cmd::MatrixMode(gl::MODELVIEW), Cmd::Color(color)];
    for u in 0..4 {
        cmds.push(Cmd::TexCoord(gl::TEXTURE0 + u, [0.25, 0.25, 1.0, 1.0]));
    }
    cmds.push(Cmd::Begin(gl::QUADS));
    for (x, y) in [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)] {
        cmds.push(Cmd::Vertex([x, y, 0.0, 1.0]));
    }
    cmds.push(Cmd::End);
    assert_eq!(run(c, &cmds), gl::NO_ERROR);
    c.framebuffer().pixel(3, 3).unwrap()
}

#[test]
fn precedence_cube_over_2d_over_1d_and_incomplete_disables_the_unit() {
    let mut c = ctx(8, 8);
    run(&mut c, &[Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: i4(gl::REPLACE), vector: false }]);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    c.tex_image(1, gl::TEXTURE_1D, 0, gl::RGBA as i32, 2, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[0, 0, 255, 255, 0, 0, 255, 255]));
    run(&mut c, &[Cmd::TexParameter(gl::TEXTURE_1D, gl::TEXTURE_MIN_FILTER, i4(gl::NEAREST), false)]);
    solid(&mut c, &[gl::TEXTURE_2D], gl::TEXTURE_2D, [0, 255, 0, 255]);
    let white = [1.0; 4];
    assert_eq!(quad(&mut c, white), [255, 255, 255, 255], "nothing enabled");
    run(&mut c, &[Cmd::Enable(gl::TEXTURE_1D)]);
    assert_eq!(quad(&mut c, white), [0, 0, 255, 255], "1D");
    run(&mut c, &[Cmd::Enable(gl::TEXTURE_2D)]);
    assert_eq!(quad(&mut c, white), [0, 255, 0, 255], "2D over 1D");
    // The cube map is enabled but incomplete (no faces yet): the unit is as if disabled —
    // it does not fall back to the 2D texture (§3.8.10, §3.8.16).
    run(&mut c, &[Cmd::Enable(gl::TEXTURE_CUBE_MAP)]);
    assert_eq!(quad(&mut c, white), [255, 255, 255, 255], "incomplete cube map");
    // Five faces: still incomplete; the sixth makes it cube complete.
    solid(&mut c, &FACES[..5], gl::TEXTURE_CUBE_MAP, [255, 0, 0, 255]);
    assert_eq!(quad(&mut c, white), [255, 255, 255, 255], "five faces");
    solid(&mut c, &FACES[5..], gl::TEXTURE_CUBE_MAP, [255, 0, 0, 255]);
    assert_eq!(quad(&mut c, white), [255, 0, 0, 255], "cube over 2D");
}

#[test]
fn units_apply_in_order_and_the_crossbar_reads_other_units() {
    let mut c = ctx(8, 8);
    solid(&mut c, &[gl::TEXTURE_2D], gl::TEXTURE_2D, [200, 100, 50, 255]);
    run(&mut c, &[Cmd::Enable(gl::TEXTURE_2D), Cmd::ActiveTexture(gl::TEXTURE1)]);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, 5)]);
    solid(&mut c, &[gl::TEXTURE_2D], gl::TEXTURE_2D, [128, 128, 128, 128]);
    run(&mut c, &[Cmd::Enable(gl::TEXTURE_2D)]);
    // Unit 0 MODULATE by white, unit 1 MODULATE: (200, 100, 50)·128/255.
    let m = |v: f32| (v * 128.0 / 255.0).round() as u8;
    assert_eq!(quad(&mut c, [1.0; 4]), [m(200.0), m(100.0), m(50.0), 128]);
    // Unit 1 COMBINE REPLACE with source TEXTURE0: unit 0's texel whatever the previous is.
    let env = |pname, v| Cmd::TexEnv { target: gl::TEXTURE_ENV, pname, p: i4(v), vector: false };
    run(&mut c, &[env(gl::TEXTURE_ENV_MODE, gl::COMBINE), env(gl::COMBINE_RGB, gl::REPLACE), env(gl::SOURCE0_RGB, gl::TEXTURE0), env(gl::COMBINE_ALPHA, gl::REPLACE), env(gl::SOURCE0_ALPHA, gl::TEXTURE1)]);
    assert_eq!(quad(&mut c, [0.5, 0.5, 0.5, 0.5]), [200, 100, 50, 128]);
    // A crossbar reference to a unit that does not texture (unit 2): zeros here (the spec
    // leaves the result undefined).
    run(&mut c, &[env(gl::SOURCE0_RGB, gl::TEXTURE2)]);
    assert_eq!(quad(&mut c, [0.5, 0.5, 0.5, 0.5]), [0, 0, 0, 128]);
}

/// A REPLACE RGBA texture is written directly (no float round trip); the float path (forced
/// by an always-passing alpha test) must give the very same bytes for every texel value.
#[test]
fn direct_texel_path_matches_the_float_path() {
    let mut c = ctx(64, 4);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    let mut px = Vec::new();
    for i in 0..64u32 {
        px.extend_from_slice(&[(i * 4) as u8, (i * 4 + 1) as u8, (255 - i * 4) as u8, (i * 4 + 3) as u8]);
    }
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 64, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    let env = Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: i4(gl::REPLACE), vector: false };
    run(&mut c, &[
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, i4(gl::NEAREST), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, i4(gl::NEAREST), false),
        Cmd::Enable(gl::TEXTURE_2D),
        env,
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::Ortho([0.0, 64.0, 0.0, 4.0, -1.0, 1.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
    ]);
    let draw = |c: &mut Context| -> Vec<[u8; 4]> {
        let mut cmds = vec![Cmd::Begin(gl::QUADS)];
        for (x, y) in [(0.0, 0.0), (64.0, 0.0), (64.0, 4.0), (0.0, 4.0)] {
            cmds.push(Cmd::TexCoord(gl::TEXTURE0, [x / 64.0, y / 4.0, 0.0, 1.0]));
            cmds.push(Cmd::Vertex([x, y, 0.0, 1.0]));
        }
        cmds.push(Cmd::End);
        assert_eq!(run(c, &cmds), gl::NO_ERROR);
        let fb = c.framebuffer();
        (0..64).map(|x| fb.pixel(x, 2).unwrap()).collect()
    };
    let direct = draw(&mut c);
    assert_eq!(direct[5], [20, 21, 235, 23], "texel 5 as uploaded");
    run(&mut c, &[Cmd::AlphaFunc(gl::GEQUAL, 0.0), Cmd::Enable(gl::ALPHA_TEST)]);
    assert_eq!(draw(&mut c), direct);
}
