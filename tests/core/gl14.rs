//! GL 1.4 vertex attributes: secondary colour (§2.7, §3.9) and fog coordinate (§2.7, §3.10):
//! current values, arrays and their errors, glPushAttrib groups, display lists, and the
//! pixels the colour sum and fog coordinate give.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::internals::vertex::arrays::{ArrayKind, ArraySlices};
use glemu::{Cmd, P4};

fn floats(c: &mut glemu::Context, pname: u32) -> Vec<f32> {
    c.get(pname).unwrap().to_floats().collect()
}
fn int(c: &mut glemu::Context, pname: u32) -> i32 {
    c.get(pname).unwrap().to_ints().next().unwrap()
}

#[test]
fn initial_state_table_6_5_and_6_8() {
    let mut c = ctx(4, 4);
    assert_eq!(floats(&mut c, gl::CURRENT_SECONDARY_COLOR), vec![0.0, 0.0, 0.0, 1.0]);
    assert_eq!(floats(&mut c, gl::CURRENT_FOG_COORD), vec![0.0]);
    assert!(!c.is_enabled(gl::COLOR_SUM));
    assert!(!c.is_enabled(gl::SECONDARY_COLOR_ARRAY));
    assert!(!c.is_enabled(gl::FOG_COORD_ARRAY));
    assert_eq!(int(&mut c, gl::SECONDARY_COLOR_ARRAY_SIZE), 3);
    assert_eq!(int(&mut c, gl::SECONDARY_COLOR_ARRAY_TYPE), gl::FLOAT as i32);
    assert_eq!(int(&mut c, gl::SECONDARY_COLOR_ARRAY_STRIDE), 0);
    assert_eq!(int(&mut c, gl::FOG_COORD_ARRAY_TYPE), gl::FLOAT as i32);
    assert_eq!(int(&mut c, gl::FOG_COORD_ARRAY_STRIDE), 0);
    assert_eq!(c.get_pointer(gl::SECONDARY_COLOR_ARRAY_POINTER), Some(0));
    assert_eq!(c.get_pointer(gl::FOG_COORD_ARRAY_POINTER), Some(0));
    assert_eq!(int(&mut c, gl::FOG_COORD_SRC), gl::FRAGMENT_DEPTH as i32);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn current_values_inside_begin_end_and_in_lists() {
    let mut c = ctx(4, 4);
    let e = run(&mut c, &[
        Cmd::Begin(gl::POINTS),
        Cmd::SecondaryColor([0.25, 0.5, 0.75]),
        Cmd::FogCoord(-2.5),
        Cmd::End,
    ]);
    assert_eq!(e, gl::NO_ERROR, "both are vertex commands, allowed between Begin and End (§2.6.3)");
    assert_eq!(floats(&mut c, gl::CURRENT_SECONDARY_COLOR), vec![0.25, 0.5, 0.75, 1.0]);
    assert_eq!(floats(&mut c, gl::CURRENT_FOG_COORD), vec![-2.5]);
    // Compiled (COMPILE: not executed), then executed by glCallList.
    c.new_list(1, gl::COMPILE);
    run(&mut c, &[Cmd::SecondaryColor([1.0, 0.0, 0.5]), Cmd::FogCoord(7.0)]);
    c.end_list();
    assert_eq!(floats(&mut c, gl::CURRENT_FOG_COORD), vec![-2.5], "COMPILE does not execute");
    run(&mut c, &[Cmd::CallList(1)]);
    assert_eq!(floats(&mut c, gl::CURRENT_SECONDARY_COLOR), vec![1.0, 0.0, 0.5, 1.0]);
    assert_eq!(floats(&mut c, gl::CURRENT_FOG_COORD), vec![7.0]);
    // Integer queries of the secondary colour map [-1, 1] like CURRENT_COLOR (§6.1.2).
    assert_eq!(int(&mut c, gl::CURRENT_SECONDARY_COLOR), i32::MAX);
}

#[test]
fn pointer_errors_section_2_8() {
    let mut c = ctx(4, 4);
    let p = 0x1000usize;
    c.array_pointer(ArrayKind::SecondaryColor, 4, gl::FLOAT, 0, p);
    assert_eq!(c.get_error(), gl::INVALID_VALUE, "secondary colour size must be 3");
    c.array_pointer(ArrayKind::SecondaryColor, 3, gl::FLOAT, -1, p);
    assert_eq!(c.get_error(), gl::INVALID_VALUE, "negative stride");
    c.array_pointer(ArrayKind::SecondaryColor, 3, gl::BGRA, 0, p);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.array_pointer(ArrayKind::FogCoord, 1, gl::INT, 0, p);
    assert_eq!(c.get_error(), gl::INVALID_ENUM, "fog coordinates are FLOAT or DOUBLE");
    c.array_pointer(ArrayKind::FogCoord, 1, gl::FLOAT, -4, p);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    assert_eq!(c.get_pointer(gl::FOG_COORD_ARRAY_POINTER), Some(0), "failed calls change nothing");
    c.array_pointer(ArrayKind::SecondaryColor, 3, gl::UNSIGNED_SHORT, 8, p);
    c.array_pointer(ArrayKind::FogCoord, 1, gl::DOUBLE, 16, p + 8);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::SECONDARY_COLOR_ARRAY_TYPE), gl::UNSIGNED_SHORT as i32);
    assert_eq!(int(&mut c, gl::SECONDARY_COLOR_ARRAY_STRIDE), 8);
    assert_eq!(int(&mut c, gl::FOG_COORD_ARRAY_TYPE), gl::DOUBLE as i32);
    assert_eq!(int(&mut c, gl::FOG_COORD_ARRAY_STRIDE), 16);
    assert_eq!(c.get_pointer(gl::SECONDARY_COLOR_ARRAY_POINTER), Some(p));
    assert_eq!(c.get_pointer(gl::FOG_COORD_ARRAY_POINTER), Some(p + 8));
    c.set_client_state(gl::SECONDARY_COLOR_ARRAY, true);
    c.set_client_state(gl::FOG_COORD_ARRAY, true);
    assert!(c.is_enabled(gl::SECONDARY_COLOR_ARRAY) && c.is_enabled(gl::FOG_COORD_ARRAY));
    // glInterleavedArrays disables both (§2.8).
    c.interleaved_arrays(gl::V3F, 0, p);
    assert!(!c.is_enabled(gl::SECONDARY_COLOR_ARRAY) && !c.is_enabled(gl::FOG_COORD_ARRAY));
    // glFog FOG_COORD_SRC takes only FOG_COORD and FRAGMENT_DEPTH.
    assert_eq!(run(&mut c, &[Cmd::Fog(gl::FOG_COORD_SRC, P4::I([gl::LINEAR as i32, 0, 0, 0]))]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::Fog(gl::FOG_COORD_SRC, P4::I([gl::FOG_COORD as i32, 0, 0, 0]))]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::FOG_COORD_SRC), gl::FOG_COORD as i32);
}

#[test]
fn attribute_groups_table_6_5_6_8_6_11() {
    let mut c = ctx(4, 4);
    run(&mut c, &[
        Cmd::SecondaryColor([0.5, 0.5, 0.5]),
        Cmd::FogCoord(3.0),
        Cmd::PushAttrib(gl::CURRENT_BIT),
        Cmd::SecondaryColor([1.0, 1.0, 1.0]),
        Cmd::FogCoord(9.0),
        Cmd::PopAttrib,
    ]);
    assert_eq!(floats(&mut c, gl::CURRENT_SECONDARY_COLOR), vec![0.5, 0.5, 0.5, 1.0], "CURRENT_BIT");
    assert_eq!(floats(&mut c, gl::CURRENT_FOG_COORD), vec![3.0], "CURRENT_BIT");
    // COLOR_SUM: attribute group fog/enable (Table 6.11).
    for bit in [gl::FOG_BIT, gl::ENABLE_BIT] {
        run(&mut c, &[
            Cmd::PushAttrib(bit),
            Cmd::Enable(gl::COLOR_SUM),
            Cmd::PopAttrib,
        ]);
        assert!(!c.is_enabled(gl::COLOR_SUM), "{bit:#x} restores COLOR_SUM");
    }
    run(&mut c, &[
        Cmd::PushAttrib(gl::FOG_BIT),
        Cmd::Fog(gl::FOG_COORD_SRC, P4::I([gl::FOG_COORD as i32, 0, 0, 0])),
        Cmd::PopAttrib,
    ]);
    assert_eq!(int(&mut c, gl::FOG_COORD_SRC), gl::FRAGMENT_DEPTH as i32, "FOG_BIT");
    run(&mut c, &[Cmd::PushAttrib(gl::LIGHTING_BIT), Cmd::Enable(gl::COLOR_SUM), Cmd::PopAttrib]);
    assert!(c.is_enabled(gl::COLOR_SUM), "LIGHTING_BIT does not hold COLOR_SUM");
    // The arrays: CLIENT_VERTEX_ARRAY_BIT.
    c.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
    c.set_client_state(gl::SECONDARY_COLOR_ARRAY, true);
    c.array_pointer(ArrayKind::FogCoord, 1, gl::DOUBLE, 8, 0x40);
    c.pop_client_attrib();
    assert!(!c.is_enabled(gl::SECONDARY_COLOR_ARRAY));
    assert_eq!(int(&mut c, gl::FOG_COORD_ARRAY_TYPE), gl::FLOAT as i32);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// One pixel: a quad covering the 1×1 buffer with primary (0.25, 0.25, 0.25) and
/// secondary (0.5, 0.25, 0) — what the colour sum and fog coordinate give, exactly.
fn one_pixel(c: &mut glemu::Context, cmds: &[Cmd]) -> [u8; 4] {
    run(c, cmds);
    run(c, &[
        Cmd::Begin(gl::QUADS),
        Cmd::Color([0.25, 0.25, 0.25, 1.0]),
        Cmd::SecondaryColor([0.5, 0.25, 0.0]),
        Cmd::Vertex([-1.0, -1.0, 0.0, 1.0]),
        Cmd::Vertex([1.0, -1.0, 0.0, 1.0]),
        Cmd::Vertex([1.0, 1.0, 0.0, 1.0]),
        Cmd::Vertex([-1.0, 1.0, 0.0, 1.0]),
        Cmd::End,
    ]);
    let mut px = [0u8; 4];
    c.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    px
}

#[test]
fn colour_sum_adds_rgb_when_enabled_and_unlit() {
    let mut c = ctx(1, 1);
    assert_eq!(one_pixel(&mut c, &[]), [64, 64, 64, 255], "COLOR_SUM off: primary only");
    assert_eq!(one_pixel(&mut c, &[Cmd::Enable(gl::COLOR_SUM)]), [191, 128, 64, 255], "0.75, 0.5, 0.25");
    // Lighting on: the sum always applies but the secondary colour is the lit one (zero
    // without SEPARATE_SPECULAR_COLOR): no ambient light, no lights → emission only (0).
    let lit = one_pixel(&mut c, &[Cmd::Enable(gl::LIGHTING), Cmd::LightModel(gl::LIGHT_MODEL_AMBIENT, P4::F([0.0; 4]))]);
    assert_eq!(&lit[..3], &[0, 0, 0]);
}

#[test]
fn fog_coordinate_source() {
    let mut c = ctx(1, 1);
    let fog = [
        Cmd::Enable(gl::FOG),
        Cmd::Fog(gl::FOG_MODE, P4::I([gl::LINEAR as i32, 0, 0, 0])),
        Cmd::Fog(gl::FOG_START, P4::F([0.0; 4])),
        Cmd::Fog(gl::FOG_END, P4::F([4.0, 0.0, 0.0, 0.0])),
        Cmd::Fog(gl::FOG_COLOR, P4::F([1.0, 1.0, 1.0, 1.0])),
        Cmd::FogCoord(3.0),
    ];
    // FRAGMENT_DEPTH: z_eye = 0 → f = 1, no fog.
    assert_eq!(one_pixel(&mut c, &fog), [64, 64, 64, 255]);
    // FOG_COORD 3: f = (4 − 3) / 4 = 0.25 → 0.25·0.25 + 0.75·1 = 0.8125.
    let src = Cmd::Fog(gl::FOG_COORD_SRC, P4::I([gl::FOG_COORD as i32, 0, 0, 0]));
    assert_eq!(one_pixel(&mut c, &[src.clone()]), [207, 207, 207, 255]);
    // The coordinate as given (§3.10), not its absolute value (Mesa's): −3 → f = 7/4,
    // clamped to 1: no fog (Mesa fogs as for 3).
    assert_eq!(one_pixel(&mut c, &[src, Cmd::FogCoord(-3.0)]), [64, 64, 64, 255]);
}

#[test]
fn arrays_feed_secondary_colour_and_fog_coordinate() {
    let mut c = ctx(1, 1);
    run(&mut c, &[
        Cmd::Enable(gl::COLOR_SUM),
        Cmd::Enable(gl::FOG),
        Cmd::Fog(gl::FOG_MODE, P4::I([gl::LINEAR as i32, 0, 0, 0])),
        Cmd::Fog(gl::FOG_START, P4::F([0.0; 4])),
        Cmd::Fog(gl::FOG_END, P4::F([2.0, 0.0, 0.0, 0.0])),
        Cmd::Fog(gl::FOG_COLOR, P4::F([0.0, 0.0, 0.0, 1.0])),
        Cmd::Fog(gl::FOG_COORD_SRC, P4::I([gl::FOG_COORD as i32, 0, 0, 0])),
        Cmd::Color([0.0, 0.0, 0.0, 1.0]),
    ]);
    let pos: [f32; 8] = [-1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
    let sec: [u8; 12] = [255, 0, 102, 255, 0, 102, 255, 0, 102, 255, 0, 102];
    let fogc: [f64; 4] = [1.0; 4];
    // SAFETY: called with pointers to the local arrays above and their byte lengths.
    let bytes = |p: *const u8, n: usize| unsafe { std::slice::from_raw_parts(p, n) };
    let s = ArraySlices::default()
        .set(ArrayKind::Vertex, bytes(pos.as_ptr().cast(), 32))
        .set(ArrayKind::SecondaryColor, &sec)
        .set(ArrayKind::FogCoord, bytes(fogc.as_ptr().cast(), 32));
    c.array_pointer(ArrayKind::Vertex, 2, gl::FLOAT, 0, pos.as_ptr() as usize);
    c.array_pointer(ArrayKind::SecondaryColor, 3, gl::UNSIGNED_BYTE, 0, sec.as_ptr() as usize);
    c.array_pointer(ArrayKind::FogCoord, 1, gl::DOUBLE, 0, fogc.as_ptr() as usize);
    for a in [gl::VERTEX_ARRAY, gl::SECONDARY_COLOR_ARRAY, gl::FOG_COORD_ARRAY] {
        c.set_client_state(a, true);
    }
    c.draw_arrays(gl::QUADS, 0, 4, &s);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // (1, 0, 0.4) fogged by f = 0.5 towards black.
    let mut px = [0u8; 4];
    c.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    assert_eq!(px, [128, 0, 51, 255]);
}
