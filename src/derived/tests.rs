//! Rebuilding only what a change invalidates must give the pictures of rebuilding
//! everything: random state sequences drawn by two contexts, one with the partial rebuild
//! and one with `full_rebuild`, compared pixel for pixel (and GL error for GL error) after
//! every draw; and the rebuild counts of single changes.

use crate::command::{Cmd, P4};
use crate::context::{Context, ContextConfig};
use crate::gl_enums as gl;

/// A small deterministic generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 32) as u32
    }
    fn below(&mut self, n: u32) -> u32 {
        self.next() % n
    }
    fn pick<T: Clone>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len() as u32) as usize].clone()
    }
    fn f(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * (self.next() as f32 / u32::MAX as f32)
    }
    fn v4(&mut self, lo: f32, hi: f32) -> [f32; 4] {
        [self.f(lo, hi), self.f(lo, hi), self.f(lo, hi), self.f(lo, hi)]
    }
}

const W: usize = 40;
const SEEDS: u64 = 200;
const CAPS: &[u32] = &[
    gl::LIGHTING, gl::LIGHT0, gl::LIGHT1, gl::COLOR_MATERIAL, gl::NORMALIZE, gl::RESCALE_NORMAL,
    gl::TEXTURE_1D, gl::TEXTURE_2D, gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::FOG, gl::COLOR_SUM,
    gl::DEPTH_TEST, gl::STENCIL_TEST, gl::ALPHA_TEST, gl::BLEND, gl::SCISSOR_TEST, gl::CULL_FACE,
    gl::CLIP_PLANE0, gl::POLYGON_OFFSET_FILL, gl::DITHER, gl::MULTISAMPLE, gl::POINT_SPRITE,
];
const FUNCS: &[u32] = &[gl::NEVER, gl::LESS, gl::EQUAL, gl::LEQUAL, gl::GREATER, gl::NOTEQUAL, gl::GEQUAL, gl::ALWAYS];
const FACTORS: &[u32] = &[gl::ZERO, gl::ONE, gl::SRC_ALPHA, gl::DST_ALPHA, gl::ONE_MINUS_DST_ALPHA, gl::DST_COLOR, gl::CONSTANT_COLOR];
const STENCIL_OPS: &[u32] = &[gl::KEEP, gl::ZERO, gl::REPLACE, gl::INCR, gl::DECR, gl::INVERT];

/// Both contexts: two 2D textures and a 1D one, a framebuffer object drawing into the
/// second, which has no alpha (so the window's path would blend with the wrong
/// destination alpha there).
fn setup(c: &mut Context) {
    let mut names = [0u32; 3];
    c.gen_textures(3, &mut names);
    for (i, &n) in names.iter().enumerate() {
        let (t, dims, h) = if i == 2 { (gl::TEXTURE_1D, 1, 1) } else { (gl::TEXTURE_2D, 2, 8) };
        c.submit(Cmd::BindTexture(t, n));
        let texels: Vec<u8> = (0..8 * h as usize * 4).map(|k| (k * 37 + i * 91) as u8).collect();
        let internal = if i == 1 { gl::RGB } else { gl::RGBA };
        c.tex_image(dims, t, 0, internal as i32, 8, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&texels));
        // Complete without mipmaps.
        c.submit(Cmd::TexParameter(t, gl::TEXTURE_MIN_FILTER, P4::I([gl::NEAREST as i32, 0, 0, 0]), false));
    }
    c.submit(Cmd::BindTexture(gl::TEXTURE_2D, names[0]));
    let mut fbo = [0u32; 1];
    c.gen_framebuffers(1, &mut fbo);
    c.bind_framebuffer(gl::FRAMEBUFFER, fbo[0]);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, names[1], 0);
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    let mut q = [0u32; 1];
    c.gen_queries(1, &mut q);
    // A visible specular term, so that the colour sum (a fragment input lighting
    // decides) shows.
    c.submit(Cmd::Material(gl::FRONT_AND_BACK, gl::SPECULAR, P4::F([0.9, 0.8, 0.7, 1.0])));
    c.submit(Cmd::LightModel(gl::LIGHT_MODEL_COLOR_CONTROL, P4::I([gl::SEPARATE_SPECULAR_COLOR as i32, 0, 0, 0])));
}

/// One random step: a state change of some attribute group, a draw, or a clear.
fn step(r: &mut Rng, c: &mut Context, counts: &mut Vec<(u32, Option<u64>, u32)>) -> bool {
    let f = |r: &mut Rng| P4::F(r.v4(-1.0, 1.0));
    let cmd = match r.below(72) {
        0..=4 => {
            let cap = r.pick(CAPS);
            if r.below(2) == 0 { Cmd::Enable(cap) } else { Cmd::Disable(cap) }
        }
        5 => Cmd::DepthFunc(r.pick(FUNCS)),
        6 => Cmd::DepthMask(r.below(2) == 0),
        7 => Cmd::StencilFuncSeparate(gl::FRONT_AND_BACK, r.pick(FUNCS), r.below(4) as i32, 0xff),
        8 => Cmd::StencilOpSeparate(gl::FRONT_AND_BACK, r.pick(STENCIL_OPS), r.pick(STENCIL_OPS), r.pick(STENCIL_OPS)),
        9 => Cmd::AlphaFunc(r.pick(FUNCS), r.f(0.0, 1.0)),
        10 => Cmd::BlendFuncSeparate(r.pick(FACTORS), r.pick(FACTORS), r.pick(FACTORS), r.pick(FACTORS)),
        11 => Cmd::BlendEquationSeparate(r.pick(&[gl::FUNC_ADD, gl::FUNC_SUBTRACT, gl::MIN, gl::MAX]), gl::FUNC_ADD),
        12 => Cmd::ColorMask([r.below(4) != 0, r.below(4) != 0, true, r.below(2) == 0]),
        13 => match r.below(3) {
            0 => Cmd::Fog(gl::FOG_MODE, P4::I([r.pick(&[gl::LINEAR, gl::EXP, gl::EXP2]) as i32, 0, 0, 0])),
            1 => Cmd::Fog(gl::FOG_COORD_SRC, P4::I([r.pick(&[gl::FOG_COORD, gl::FRAGMENT_DEPTH]) as i32, 0, 0, 0])),
            _ => Cmd::Fog(r.pick(&[gl::FOG_DENSITY, gl::FOG_COLOR, gl::FOG_END]), P4::F(r.v4(0.0, 1.0))),
        },
        14 => Cmd::Light(gl::LIGHT0 + r.below(2), r.pick(&[gl::POSITION, gl::DIFFUSE, gl::SPECULAR, gl::AMBIENT]), f(r)),
        15 => Cmd::Material(gl::FRONT_AND_BACK, r.pick(&[gl::DIFFUSE, gl::SPECULAR, gl::EMISSION]), P4::F(r.v4(0.0, 1.0))),
        16 => Cmd::LightModel(
            r.pick(&[gl::LIGHT_MODEL_TWO_SIDE, gl::LIGHT_MODEL_COLOR_CONTROL]),
            P4::I([r.pick(&[0, 1, gl::SEPARATE_SPECULAR_COLOR as i32, gl::SEPARATE_SPECULAR_COLOR as i32, gl::SINGLE_COLOR as i32]), 0, 0, 0]),
        ),
        17 => Cmd::ShadeModel(r.pick(&[gl::FLAT, gl::SMOOTH])),
        18 => Cmd::TexEnv {
            target: gl::TEXTURE_ENV,
            pname: gl::TEXTURE_ENV_MODE,
            p: P4::I([r.pick(&[gl::MODULATE, gl::REPLACE, gl::DECAL, gl::ADD, gl::BLEND]) as i32, 0, 0, 0]),
            vector: false,
        },
        19 => Cmd::TexGen {
            coord: r.pick(&[gl::S, gl::T]),
            pname: gl::TEXTURE_GEN_MODE,
            p: P4::I([r.pick(&[gl::OBJECT_LINEAR, gl::EYE_LINEAR, gl::SPHERE_MAP]) as i32, 0, 0, 0]),
            vector: false,
        },
        20 => Cmd::BindTexture(gl::TEXTURE_2D, 1 + r.below(2)),
        21 => Cmd::TexParameter(gl::TEXTURE_2D, r.pick(&[gl::TEXTURE_MIN_FILTER, gl::TEXTURE_MAG_FILTER]), P4::I([r.pick(&[gl::NEAREST, gl::LINEAR]) as i32, 0, 0, 0]), false),
        22 => Cmd::MatrixMode(r.pick(&[gl::MODELVIEW, gl::PROJECTION, gl::TEXTURE])),
        23 => Cmd::Translate([r.f(-0.3, 0.3), r.f(-0.3, 0.3), r.f(-0.3, 0.3)]),
        24 => Cmd::Rotate(r.f(-90.0, 90.0), [r.f(-1.0, 1.0), r.f(-1.0, 1.0), 1.0]),
        25 => r.pick(&[Cmd::PushMatrix, Cmd::PopMatrix, Cmd::LoadIdentity]),
        26 => Cmd::Viewport(r.below(10) as i32, r.below(10) as i32, 20 + r.below(30) as i32, 20 + r.below(30) as i32),
        27 => Cmd::Scissor(r.below(20) as i32, r.below(20) as i32, r.below(40) as i32, r.below(40) as i32),
        28 => Cmd::ClipPlane(gl::CLIP_PLANE0, [r.f(-1.0, 1.0) as f64, r.f(-1.0, 1.0) as f64, 0.0, 0.2]),
        29 => match r.below(5) {
            0 => Cmd::CullFace(r.pick(&[gl::FRONT, gl::BACK])),
            1 => Cmd::FrontFace(r.pick(&[gl::CW, gl::CCW])),
            2 => Cmd::PolygonMode(gl::FRONT_AND_BACK, r.pick(&[gl::FILL, gl::LINE, gl::POINT])),
            3 => Cmd::PolygonOffset(r.f(-2.0, 2.0), r.f(-2.0, 2.0)),
            _ => Cmd::PointSize(r.f(1.0, 4.0)),
        },
        30 => Cmd::DepthRange(r.f(0.0, 0.5) as f64, r.f(0.5, 1.0) as f64),
        31 => r.pick(&[Cmd::PushAttrib(gl::ALL_ATTRIB_BITS), Cmd::PopAttrib]),
        32 => Cmd::ActiveTexture(gl::TEXTURE0 + r.below(2)),
        33 | 36 => Cmd::BeginQuery(gl::SAMPLES_PASSED, 1),
        37 | 38 => {
            {
                c.submit(Cmd::EndQuery(gl::SAMPLES_PASSED));
                // The count is compared between the two contexts (it is 0 if never begun).
                let e = c.get_error();
                let n = c.get_query_object(1, gl::QUERY_RESULT);
                counts.push((e, n, c.get_error()));
                return false;
            }
        },
        34 => {
            // The framebuffer object draws into texture 2, or the window.
            c.bind_framebuffer(gl::FRAMEBUFFER, r.below(2));
            return false;
        }
        35 => Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT),
        _ => {
            let mode = r.pick(&[gl::TRIANGLES, gl::TRIANGLE_STRIP, gl::QUADS, gl::LINES, gl::POINTS]);
            c.submit(Cmd::Begin(mode));
            for _ in 0..4 + r.below(5) {
                c.submit(Cmd::Color(r.v4(0.0, 1.0)));
                c.submit(Cmd::Normal([r.f(-1.0, 1.0), r.f(-1.0, 1.0), 1.0]));
                c.submit(Cmd::FogCoord(r.f(0.0, 1.0)));
                c.submit(Cmd::TexCoord(gl::TEXTURE0, r.v4(-1.0, 2.0)));
                c.submit(Cmd::TexCoord(gl::TEXTURE1, r.v4(-1.0, 2.0)));
                c.submit(Cmd::Vertex([r.f(-1.2, 1.2), r.f(-1.2, 1.2), r.f(-1.0, 1.0), 1.0]));
            }
            c.submit(Cmd::End);
            return true;
        }
    };
    c.submit(cmd);
    false
}

fn pixels(c: &mut Context) -> Vec<u8> {
    let mut out = vec![0u8; W * W * 4];
    c.read_pixels(0, 0, W as i32, W as i32, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
    out
}

#[test]
fn partial_rebuild_draws_what_a_full_rebuild_draws() {
    let (mut draws, mut changed, mut counted) = (0, 0, 0);
    for seed in 1..=SEEDS {
        let mut a = Context::new(ContextConfig::default(), W as u32, W as u32);
        let mut b = Context::new(ContextConfig::default(), W as u32, W as u32);
        b.full_rebuild = true;
        setup(&mut a);
        setup(&mut b);
        let (mut ra, mut rb) = (Rng(seed * 0x9e37_79b9), Rng(seed * 0x9e37_79b9));
        let mut last = pixels(&mut a);
        let (mut qa, mut qb) = (Vec::new(), Vec::new());
        for i in 0..120 {
            let drew = step(&mut ra, &mut a, &mut qa);
            step(&mut rb, &mut b, &mut qb);
            assert_eq!(qa, qb, "seed {seed} step {i}: occlusion query results");
            assert_eq!(a.get_error(), b.get_error(), "seed {seed} step {i}: errors");
            if drew {
                draws += 1;
                let p = pixels(&mut a);
                assert!(p == pixels(&mut b), "seed {seed} step {i}: pixels differ");
                changed += usize::from(p != last);
                last = p;
            }
        }
        counted += qa.iter().filter(|q| q.1.is_some_and(|n| n > 0)).count();
        assert!(a.derived.rebuilds.fragment < b.derived.rebuilds.fragment, "seed {seed}: the partial rebuild saved nothing");
    }
    // The sequences draw, and most draws change the picture (a generator whose state
    // hid every draw would prove nothing).
    assert!(draws > SEEDS as usize * 50 && changed * 2 > draws && counted > 100, "{draws} draws, {changed} changed pixels, {counted} queries");
}

#[test]
fn a_change_rebuilds_only_what_reads_its_group() {
    let mut c = Context::new(ContextConfig::default(), W as u32, W as u32);
    let draw = |c: &mut Context| c.submit(Cmd::Rect([-0.5, -0.5, 0.5, 0.5]));
    draw(&mut c);
    let counts = |c: &Context| (c.derived.rebuilds.tnl, c.derived.rebuilds.fragment);
    let base = counts(&c);
    // Matrices: the vertex setup only.
    for k in 1..=5 {
        c.submit(Cmd::Translate([0.01, 0.0, 0.0]));
        draw(&mut c);
        assert_eq!(counts(&c), (base.0 + k, base.1));
    }
    // Viewport, polygon offset, point size: neither.
    c.submit(Cmd::Viewport(1, 1, 30, 30));
    c.submit(Cmd::PolygonOffset(1.0, 1.0));
    c.submit(Cmd::PointSize(3.0));
    draw(&mut c);
    assert_eq!(counts(&c), (base.0 + 5, base.1));
    // A per-fragment operation: the fragment path only.
    c.submit(Cmd::DepthFunc(gl::GREATER));
    draw(&mut c);
    assert_eq!(counts(&c), (base.0 + 5, base.1 + 1));
    // Setting a value it already has changes nothing.
    c.submit(Cmd::DepthFunc(gl::GREATER));
    c.submit(Cmd::Disable(gl::LIGHTING));
    draw(&mut c);
    assert_eq!(counts(&c), (base.0 + 5, base.1 + 1));
    // Lighting: both (the colour sum is a fragment input).
    c.submit(Cmd::Enable(gl::LIGHTING));
    draw(&mut c);
    assert_eq!(counts(&c), (base.0 + 6, base.1 + 2));
}
