//! The typed API (`glemu::Gl`): the example program's lit, textured, accumulated scene
//! against values computed here from the spec's formulas, errors as values, and a context
//! that moves between threads mid-frame.

#[path = "../../examples/typed_scene.rs"]
#[allow(dead_code)]
mod typed_scene;

use glemu::typed::*;
use glemu::{ErrorCode, Gl, GlError};
use typed_scene::{context, pass, render, setup, JITTER4};

const SIZE: i32 = 128;

fn frame(gl: &mut Gl) -> Vec<u8> {
    gl.read_rgba().2
}

/// The lit colour of the quad, computed from §2.14.1 for the example's state: scene
/// ambient 0.2 × material 0.8, plus light 0's diffuse 1 × material 0.8 × N·L, with N the
/// quad's normal rotated by the modelview (Rz(20°) leaves it alone, Rx(−35°) tilts it)
/// and L = (1, 1, 2)/√6; the texture modulates it.
fn lit_factor() -> f32 {
    let a = (-35.0f32).to_radians();
    let n = [0.0, -a.sin(), a.cos()];
    let l = [1.0, 1.0, 2.0].map(|c: f32| c / 6.0f32.sqrt());
    let ndotl = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
    0.2 * 0.8 + 0.8 * ndotl
}

#[test]
fn the_example_scene_is_lit_textured_and_antialiased() {
    let mut gl = context(SIZE as u32);
    render(&mut gl, SIZE, &JITTER4).unwrap();
    let px = |gl: &mut Gl, x, y| gl.pixel(x, y).unwrap();
    // The clear colour 0.1 (→ 25.5) outside the quad, through the 16-bit accumulation.
    let bg = px(&mut gl, 1, 1);
    assert!(bg[0] == bg[1] && bg[1] == bg[2] && (25..=26).contains(&bg[0]), "{bg:?}");
    // Inside: orange and blue texels times the lit factor (±2: the accumulation buffer's
    // 16-bit steps and the texel's 8-bit rounding).
    let f = lit_factor();
    let (orange, blue) = ([255.0 * f, 140.0 * f, 0.0], [30.0 * f, 60.0 * f, 200.0 * f]);
    let near = |p: [u8; 4], c: [f32; 3]| (0..3).all(|i| (p[i] as f32 - c[i]).abs() <= 2.0);
    let (mut n_orange, mut n_blue) = (0, 0);
    for y in 40..90 {
        for x in 40..90 {
            let p = px(&mut gl, x, y);
            n_orange += near(p, orange) as u32;
            n_blue += near(p, blue) as u32;
        }
    }
    assert!(n_orange > 800 && n_blue > 800, "checker squares: {n_orange} orange, {n_blue} blue (factor {f})");
    // Antialiasing: one unjittered pass has exactly three colours (background, lit orange,
    // lit blue); four jittered passes add the edge mixes — ¼, ½ and ¾ of background with
    // each texel colour and of the two texel colours at the checker's edges — so at least
    // 3 + 9.
    let distinct = |v: &[u8]| v.chunks(4).collect::<std::collections::BTreeSet<_>>().len();
    let aa = distinct(&frame(&mut gl));
    let mut one = context(SIZE as u32);
    render(&mut one, SIZE, &[[0.0, 0.0]]).unwrap();
    let single = distinct(&frame(&mut one));
    assert!(single == 3 && aa >= 12, "{single} colours in one pass, {aa} with four");
}

#[test]
fn errors_are_values_that_name_the_call() {
    let mut gl = Gl::new(8, 8);
    let e = gl.tex_parameter(TextureTarget::Texture2D, TexParam::MagFilter(Filter::LinearMipmapLinear)).unwrap_err();
    assert_eq!(e, GlError { code: ErrorCode::InvalidEnum, call: "glTexParameter" });
    assert_eq!(gl.light(8, LightParam::SpotExponent(1.0)).unwrap_err().code, ErrorCode::InvalidEnum);
    assert_eq!(gl.light(0, LightParam::SpotExponent(200.0)).unwrap_err().code, ErrorCode::InvalidValue);
    assert_eq!(gl.tex_env(TexEnv::SourceRgb(3, CombineSource::Texture)).unwrap_err().code, ErrorCode::InvalidEnum);
    gl.begin(Primitive::Triangles).unwrap();
    let e = gl.enable(Capability::Lighting).unwrap_err();
    assert_eq!(e.to_string(), "GL_INVALID_OPERATION in glEnable");
    gl.end().unwrap();
    // The failed glEnable changed nothing (§2.5), and the error was not left in the flag.
    assert_eq!(gl.is_enabled(Capability::Lighting), Ok(false));
    assert_eq!(gl.context_mut().get_error(), glemu::gl::NO_ERROR);
    assert_eq!(gl.pop_matrix().unwrap_err().code, ErrorCode::StackUnderflow);
    let short = gl.tex_image_2d(ImageTarget::Texture2D, 0, InternalFormat::Rgba, 4, 4, PixelFormat::Rgba, PixelType::UnsignedByte, &[0; 63]);
    assert_eq!(short.unwrap_err(), GlError { code: ErrorCode::InvalidValue, call: "glTexImage2D" });
    let boxed: Box<dyn std::error::Error> = Box::new(e);
    assert_eq!(boxed.to_string(), "GL_INVALID_OPERATION in glEnable");
}

#[test]
fn a_context_moves_between_threads_mid_frame() {
    // Texture, display list and the first two passes on one thread; the other two and the
    // result on another: the same bytes as one thread doing all.
    let mut gl = context(SIZE as u32);
    let list = setup(&mut gl, SIZE).unwrap();
    for &j in &JITTER4[..2] {
        pass(&mut gl, SIZE, list, j, 0.25).unwrap();
    }
    let moved = std::thread::spawn(move || {
        for &j in &JITTER4[2..] {
            pass(&mut gl, SIZE, list, j, 0.25).unwrap();
        }
        gl.accum(AccumOp::Return, 1.0).unwrap();
        gl.finish().unwrap();
        gl
    })
    .join()
    .unwrap();
    let mut moved = moved;
    let mut here = context(SIZE as u32);
    render(&mut here, SIZE, &JITTER4).unwrap();
    assert!(frame(&mut moved) == frame(&mut here));
}

#[path = "../../examples/raw_scene.rs"]
#[allow(dead_code)]
mod raw_scene;

#[test]
fn the_raw_program_draws_the_same_bytes() {
    let mut gl = context(SIZE as u32);
    render(&mut gl, SIZE, &JITTER4).unwrap();
    let mut raw = raw_scene::context(SIZE as u32);
    assert_eq!(raw_scene::render(&mut raw, SIZE, &JITTER4), glemu::gl::NO_ERROR);
    let mut raw = Gl::from(raw);
    assert!(frame(&mut gl) == frame(&mut raw));
}

#[test]
fn reads_copies_strings_and_hints() {
    let mut gl = Gl::new(8, 8);
    assert!(gl.get_string(StringName::Renderer).unwrap().contains("glemu"));
    gl.hint(HintTarget::PerspectiveCorrection, HintMode::Nicest).unwrap();
    assert_eq!(gl.clip_plane(6, [0.0; 4]).unwrap_err().code, ErrorCode::InvalidEnum);
    gl.clear_color([1.0, 0.0, 0.0, 1.0]).unwrap();
    gl.clear(ClearMask::COLOR).unwrap();
    // Green over the left half; glReadPixels of one row, then a copy into a texture read
    // back as the texture's level 0.
    gl.color([0.0, 1.0, 0.0, 1.0]).unwrap();
    gl.rect(-1.0, -1.0, 0.0, 1.0).unwrap();
    let row = gl.read_pixels(0, 3, 8, 1, PixelFormat::Rgb, PixelType::UnsignedByte).unwrap();
    assert_eq!(row.len(), 24);
    assert_eq!((&row[..3], &row[21..]), (&[0, 255, 0][..], &[255, 0, 0][..]));
    let t = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(TextureTarget::Texture2D, t).unwrap();
    gl.copy_tex_image_2d(ImageTarget::Texture2D, 0, InternalFormat::Rgb8, 2, 2, 4, 4).unwrap();
    gl.tex_sub_image_2d(ImageTarget::Texture2D, 0, 0, 0, 1, 1, PixelFormat::Rgb, PixelType::UnsignedByte, &[0, 0, 255]).unwrap();
    let img = gl.tex_image_to_image(ImageTarget::Texture2D, 0).unwrap().expect("level 0");
    // Image rows are top-down: texel (0, 0) of GL is the image's bottom-left.
    assert_eq!(img.get_pixel(0, 3).0, [0, 0, 255, 255]);
    assert_eq!(img.get_pixel(1, 0).0, [0, 255, 0, 255], "window x = 3: green");
    assert_eq!(img.get_pixel(3, 0).0, [255, 0, 0, 255], "window x = 5: red");
}

#[test]
fn arrays_draw_from_slices_and_refuse_short_ones() {
    let mut gl = Gl::new(16, 16);
    // The left half by glDrawArrays (two triangles), coloured per vertex.
    let left = [-1.0, -1.0, 0.0, -1.0, 0.0, 1.0, -1.0, -1.0, 0.0, 1.0, -1.0, 1.0];
    let green = [0.0, 1.0, 0.0, 1.0].repeat(6);
    let arrays = Arrays { vertex: &left, vertex_size: 2, color: Some(&green), ..Default::default() };
    gl.draw_arrays(Primitive::Triangles, 0, 6, &arrays).unwrap();
    // The right half by glDrawElements over a quad's corners, without colours (current colour).
    gl.color([0.0, 0.0, 1.0, 1.0]).unwrap();
    let corners = [0.0, -1.0, 1.0, -1.0, 1.0, 1.0, 0.0, 1.0];
    let quad = Arrays { vertex: &corners, vertex_size: 2, ..Default::default() };
    gl.draw_elements(Primitive::Triangles, &[0, 1, 2, 0, 2, 3], &quad).unwrap();
    assert_eq!(gl.pixel(3, 8), Some([0, 255, 0, 255]));
    assert_eq!(gl.pixel(12, 8), Some([0, 0, 255, 255]));
    // Past the arrays: an error, and nothing drawn.
    assert_eq!(gl.draw_arrays(Primitive::Triangles, 4, 3, &arrays).unwrap_err().code, ErrorCode::InvalidValue);
    assert_eq!(gl.draw_elements(Primitive::Points, &[4], &quad).unwrap_err().code, ErrorCode::InvalidValue);
    let short = Arrays { color: Some(&green[..8]), ..arrays };
    assert_eq!(gl.draw_arrays(Primitive::Triangles, 0, 3, &short).unwrap_err(), GlError { code: ErrorCode::InvalidValue, call: "glDrawArrays" });
}

#[test]
fn a_multisample_framebuffer_resolves_into_a_texture() {
    let mut gl = Gl::new(8, 8);
    let tex = gl.gen_textures(1).unwrap()[0];
    gl.bind_texture(TextureTarget::Texture2D, tex).unwrap();
    gl.tex_image_2d(ImageTarget::Texture2D, 0, InternalFormat::Rgba8, 8, 8, PixelFormat::Rgba, PixelType::UnsignedByte, &[0; 256]).unwrap();
    let fbo = gl.gen_framebuffers(2).unwrap();
    let rb = gl.gen_renderbuffers(1).unwrap()[0];
    gl.bind_renderbuffer(rb).unwrap();
    gl.renderbuffer_storage(4, RenderbufferFormat::Rgba8, 8, 8).unwrap();
    gl.bind_framebuffer(FramebufferTarget::Framebuffer, fbo[0]).unwrap();
    assert_eq!(gl.check_framebuffer_status(FramebufferTarget::Framebuffer), Ok(FramebufferStatus::IncompleteMissingAttachment));
    gl.framebuffer_renderbuffer(FramebufferTarget::Framebuffer, Attachment::Color0, rb).unwrap();
    assert_eq!(gl.check_framebuffer_status(FramebufferTarget::Framebuffer), Ok(FramebufferStatus::Complete));
    gl.clear_color([1.0, 0.0, 1.0, 1.0]).unwrap();
    gl.clear(ClearMask::COLOR).unwrap();
    // Resolve into a framebuffer drawing into the texture.
    gl.bind_framebuffer(FramebufferTarget::Draw, fbo[1]).unwrap();
    gl.framebuffer_texture_2d(FramebufferTarget::Draw, Attachment::Color0, ImageTarget::Texture2D, tex, 0).unwrap();
    gl.blit_framebuffer([0, 0, 8, 8], [0, 0, 8, 8], ClearMask::COLOR, Filter::Nearest).unwrap();
    gl.bind_framebuffer(FramebufferTarget::Framebuffer, 0).unwrap();
    let img = gl.tex_image_to_image(ImageTarget::Texture2D, 0).unwrap().unwrap();
    assert!(img.pixels().all(|p| p.0 == [255, 0, 255, 255]));
    // ARB_framebuffer_object binds only names glGenFramebuffers made.
    assert_eq!(gl.bind_framebuffer(FramebufferTarget::Framebuffer, 99).unwrap_err().code, ErrorCode::InvalidOperation);
}

#[test]
fn typed_arrays_ignore_a_buffer_bound_through_the_raw_context() {
    let mut gl = Gl::new(8, 8);
    let c = gl.context_mut();
    let mut b = [0u32; 1];
    c.gen_buffers(1, &mut b);
    c.bind_buffer(glemu::gl::ARRAY_BUFFER, b[0]);
    c.bind_buffer(glemu::gl::ELEMENT_ARRAY_BUFFER, b[0]);
    gl.color([1.0, 1.0, 0.0, 1.0]).unwrap();
    let full = [-1.0, -1.0, 3.0, -1.0, -1.0, 3.0];
    let a = Arrays { vertex: &full, vertex_size: 2, ..Default::default() };
    gl.draw_arrays(Primitive::Triangles, 0, 3, &a).unwrap();
    assert_eq!(gl.pixel(4, 4), Some([255, 255, 0, 255]));
    gl.context_mut().bind_buffer(glemu::gl::ARRAY_BUFFER, b[0]);
    gl.color([0.0, 1.0, 1.0, 1.0]).unwrap();
    gl.draw_elements(Primitive::Triangles, &[0, 1, 2], &a).unwrap();
    assert_eq!(gl.pixel(4, 4), Some([0, 255, 255, 255]));
}
