use crate::envmap::capture::{capture_cube, face_view_matrix};
use crate::envmap::cube::{CubeMap, Face};
use crate::gl_enums as gl;
use crate::{Cmd, Context, ContextConfig};

const COLORS: [[f32; 4]; 6] = [
    [1.0, 0.0, 0.0, 1.0], // +X red
    [0.0, 1.0, 1.0, 1.0], // −X cyan
    [0.0, 1.0, 0.0, 1.0], // +Y green
    [1.0, 0.0, 1.0, 1.0], // −Y magenta
    [0.0, 0.0, 1.0, 1.0], // +Z blue
    [1.0, 1.0, 0.0, 1.0], // −Z yellow
];
const WHITE: [f32; 4] = [1.0; 4];
const GREY: [f32; 4] = [128.0 / 255.0, 128.0 / 255.0, 128.0 / 255.0, 1.0];

fn quad(ctx: &mut Context, c: [f32; 4], v: [[f32; 3]; 4]) {
    ctx.submit(Cmd::Color(c));
    ctx.submit(Cmd::Begin(gl::QUADS));
    for p in v {
        ctx.submit(Cmd::Vertex([p[0], p[1], p[2], 1.0]));
    }
    ctx.submit(Cmd::End);
}

/// The walls of the box [−1, 1]³ around `o`, one colour per axis direction, plus two
/// markers: white on the +X wall around (1, 0.5, −0.25) and grey on the +Y wall around
/// (0.3, 1, 0.5).
fn scene(ctx: &mut Context, o: [f32; 3]) {
    ctx.submit(Cmd::ClearColor([0.0, 0.0, 0.0, 0.0]));
    ctx.submit(Cmd::Clear(gl::COLOR_BUFFER_BIT));
    ctx.submit(Cmd::PushMatrix);
    ctx.submit(Cmd::Translate(o));
    for (i, c) in COLORS.iter().enumerate() {
        let axis = i / 2;
        let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
        let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
        let corner = |u: f32, v: f32| {
            let mut p = [0.0; 3];
            p[axis] = sign;
            p[a] = u;
            p[b] = v;
            p
        };
        quad(ctx, *c, [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)]);
    }
    // Markers just in front of the walls (no depth buffer needed: drawn last).
    quad(ctx, WHITE, [[0.99, 0.4, -0.35], [0.99, 0.6, -0.35], [0.99, 0.6, -0.15], [0.99, 0.4, -0.15]]);
    quad(ctx, GREY, [[0.2, 0.99, 0.4], [0.4, 0.99, 0.4], [0.4, 0.99, 0.6], [0.2, 0.99, 0.6]]);
    ctx.submit(Cmd::PopMatrix);
}

fn capture(ctx: &mut Context, o: [f32; 3], size: u32) -> CubeMap {
    capture_cube(ctx, o, size, 0.1, 10.0, &mut |c| scene(c, o))
}

#[test]
fn six_walls_land_on_their_faces_and_markers_where_table_3_19_says() {
    let mut ctx = Context::new(ContextConfig::default(), 32, 32);
    ctx.submit(Cmd::Viewport(3, 4, 20, 10));
    ctx.submit(Cmd::MatrixMode(gl::PROJECTION));
    ctx.submit(Cmd::Ortho([0.0, 1.0, 0.0, 1.0, -1.0, 1.0]));
    ctx.submit(Cmd::MatrixMode(gl::TEXTURE));
    let proj = *ctx.projection();
    let cube = capture(&mut ctx, [0.0; 3], 32);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    for f in Face::ALL {
        let img = cube.face(f);
        // Far from the markers every texel is the wall's colour (corners included: the
        // neighbouring walls are seen exactly edge-on).
        for (x, y) in [(0, 0), (31, 0), (0, 31), (31, 31), (16, 16), (3, 28)] {
            if f == Face::PosX && (x, y) == (16, 16) {
                continue;
            }
            assert_eq!(img.texel(x, y), COLORS[f.index()], "{f:?} ({x}, {y})");
        }
    }
    // White marker, direction (0.99, 0.5, −0.25): +X, sc = −rz/rx = 0.2525, tc = −ry/rx = −0.5051,
    // (s, t) = (0.626, 0.247) → texel (20, 7). Mirrored or flipped orientations would put it
    // at (11, 7), (20, 24) or (11, 24), which must stay red.
    let d = [0.99, 0.5, -0.25];
    assert_eq!(cube.texel_for_direction(d), (Face::PosX, 20, 7));
    assert_eq!(cube.sample_nearest(d), WHITE);
    let px = cube.face(Face::PosX);
    assert_eq!(px.texel(20, 7), WHITE);
    for (x, y) in [(11, 7), (20, 24), (11, 24)] {
        assert_eq!(px.texel(x, y), COLORS[0], "({x}, {y})");
    }
    // Grey marker, direction (0.3, 0.99, 0.5): +Y, sc = rx/ry = 0.303, tc = +rz/ry = 0.505,
    // (s, t) = (0.652, 0.753) → texel (20, 24); the flip of t (tc = −rz on −Y) would be row 7.
    let d = [0.3, 0.99, 0.5];
    assert_eq!(cube.texel_for_direction(d), (Face::PosY, 20, 24));
    assert_eq!(cube.sample_nearest(d), GREY);
    assert_eq!(cube.face(Face::PosY).texel(20, 7), COLORS[2]);
    // Restored: viewport, matrix mode (TEXTURE), projection.
    assert_eq!((ctx.st.viewport.x, ctx.st.viewport.y, ctx.st.viewport.w, ctx.st.viewport.h), (3, 4, 20, 10));
    assert_eq!(ctx.st.transform.matrix_mode, crate::state::transform::MatrixMode::Texture);
    assert_eq!(*ctx.projection(), proj);
}

#[test]
fn small_framebuffers_are_tiled_and_off_centre_captures_work() {
    // A 12×7 framebuffer captures a 32² cube map in tiles: identical to the 32×32 capture.
    let mut big = Context::new(ContextConfig::default(), 32, 32);
    let mut small = Context::new(ContextConfig::default(), 12, 7);
    let o = [5.0, -2.0, 3.0];
    let a = capture(&mut big, o, 32);
    let b = capture(&mut small, o, 32);
    assert_eq!(a, b);
    assert_eq!(a.face(Face::NegZ).texel(5, 5), COLORS[5]);
    assert_eq!(a.texel_for_direction([0.99, 0.5, -0.25]), (Face::PosX, 20, 7));
    assert_eq!(a.sample_nearest([0.99, 0.5, -0.25]), WHITE);
}

#[test]
fn view_matrix_maps_the_face_axes() {
    // +X: the direction (1, −0.5, −0.25) from the centre c = (1, 2, 3) is, in eye space,
    // x = S·d = 0.25, y = T·d = 0.5, z = −M·d = −1 (in front of the camera).
    let m = glam::Mat4::from_cols_array(&face_view_matrix(Face::PosX, [1.0, 2.0, 3.0]));
    let e = m * glam::Vec4::new(2.0, 1.5, 2.75, 1.0);
    assert!((e - glam::Vec4::new(0.25, 0.5, -1.0, 1.0)).length() < 1e-6, "{e}");
}
