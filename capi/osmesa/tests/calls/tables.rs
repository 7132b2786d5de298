//! The argument tables the call decoder picks from: valid enums and values, with invalid
//! ones (`BAD`, 0, out-of-range numbers) mixed in.

use super::PIX;
use glemu::gl_enums as gl;

pub const BAD: u32 = 0xdead;

pub const CAPS: &[u32] = &[
    gl::ALPHA_TEST, gl::AUTO_NORMAL, gl::BLEND, gl::CLIP_PLANE0, gl::CLIP_PLANE0 + 5, gl::COLOR_MATERIAL,
    gl::CULL_FACE, gl::DEPTH_TEST, gl::DITHER, gl::FOG, gl::LIGHT0, gl::LIGHT0 + 1, gl::LIGHT0 + 7,
    gl::LIGHTING, gl::LINE_SMOOTH, gl::LINE_STIPPLE, gl::COLOR_LOGIC_OP, gl::NORMALIZE, gl::POINT_SMOOTH,
    gl::POLYGON_OFFSET_FILL, gl::POLYGON_OFFSET_LINE, gl::POLYGON_SMOOTH, gl::POLYGON_STIPPLE,
    gl::SCISSOR_TEST, gl::STENCIL_TEST, gl::TEXTURE_1D, gl::TEXTURE_2D, gl::TEXTURE_3D, gl::TEXTURE_CUBE_MAP,
    gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R, gl::TEXTURE_GEN_Q, gl::RESCALE_NORMAL,
    gl::COLOR_SUM, gl::POINT_SPRITE, gl::MULTISAMPLE, gl::SAMPLE_ALPHA_TO_COVERAGE, gl::VERTEX_ARRAY, 0, BAD, gl::LIGHT0 + 8,
];
pub const FUNCS: &[u32] = &[
    gl::NEVER, gl::LESS, gl::EQUAL, gl::LEQUAL, gl::GREATER, gl::NOTEQUAL, gl::GEQUAL, gl::ALWAYS, 0, BAD,
];
pub const BLEND_FACTORS: &[u32] = &[
    gl::ZERO, gl::ONE, gl::SRC_COLOR, gl::ONE_MINUS_SRC_COLOR, gl::DST_COLOR, gl::ONE_MINUS_DST_COLOR,
    gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::DST_ALPHA, gl::ONE_MINUS_DST_ALPHA, gl::SRC_ALPHA_SATURATE,
    gl::CONSTANT_COLOR, gl::ONE_MINUS_CONSTANT_ALPHA, BAD,
];
pub const BLEND_EQS: &[u32] = &[gl::FUNC_ADD, gl::FUNC_SUBTRACT, gl::FUNC_REVERSE_SUBTRACT, gl::MIN, gl::MAX, BAD];
pub const STENCIL_OPS: &[u32] =
    &[gl::KEEP, gl::ZERO, gl::REPLACE, gl::INCR, gl::DECR, gl::INVERT, gl::INCR_WRAP, gl::DECR_WRAP, BAD];
pub const TEX_TARGETS: &[u32] =
    &[gl::TEXTURE_2D, gl::TEXTURE_2D, gl::TEXTURE_1D, gl::TEXTURE_3D, gl::TEXTURE_CUBE_MAP, gl::PROXY_TEXTURE_2D, BAD];
pub const TEX_PARAMS: &[(u32, &[i32])] = &[
    (gl::TEXTURE_MIN_FILTER, &[gl::NEAREST as i32, gl::LINEAR as i32, gl::NEAREST_MIPMAP_NEAREST as i32, gl::LINEAR_MIPMAP_LINEAR as i32, gl::LINEAR_MIPMAP_NEAREST as i32, 7]),
    (gl::TEXTURE_MAG_FILTER, &[gl::NEAREST as i32, gl::LINEAR as i32, gl::LINEAR_MIPMAP_LINEAR as i32]),
    (gl::TEXTURE_WRAP_S, &[gl::REPEAT as i32, gl::CLAMP as i32, gl::CLAMP_TO_EDGE as i32, gl::MIRRORED_REPEAT as i32, gl::CLAMP_TO_BORDER as i32, 3]),
    (gl::TEXTURE_WRAP_T, &[gl::REPEAT as i32, gl::CLAMP as i32, gl::CLAMP_TO_EDGE as i32, gl::MIRRORED_REPEAT as i32, gl::CLAMP_TO_BORDER as i32]),
    (gl::TEXTURE_WRAP_R, &[gl::REPEAT as i32, gl::CLAMP as i32]),
    (gl::TEXTURE_BASE_LEVEL, &[0, 1, 3, -1, 1000]),
    (gl::TEXTURE_MAX_LEVEL, &[0, 1, 2, 1000, -2]),
    (gl::TEXTURE_MIN_LOD, &[-1000, 0, 2]),
    (gl::TEXTURE_MAX_LOD, &[1000, 0, -3]),
    (gl::GENERATE_MIPMAP, &[0, 1, 2]),
    (gl::TEXTURE_PRIORITY, &[0, 1]),
    (gl::DEPTH_TEXTURE_MODE, &[gl::LUMINANCE as i32, gl::ALPHA as i32, gl::INTENSITY as i32, 0]),
    (gl::TEXTURE_COMPARE_MODE, &[0, gl::COMPARE_R_TO_TEXTURE as i32]),
    (BAD, &[0, 1]),
];
pub const TEXENV_PARAMS: &[(u32, &[i32])] = &[
    (gl::TEXTURE_ENV_MODE, &[gl::MODULATE as i32, gl::DECAL as i32, gl::BLEND as i32, gl::REPLACE as i32, gl::ADD as i32, gl::COMBINE as i32, 5]),
    (gl::COMBINE_RGB, &[gl::REPLACE as i32, gl::MODULATE as i32, gl::ADD as i32, gl::ADD_SIGNED as i32, gl::INTERPOLATE as i32, gl::SUBTRACT as i32, gl::DOT3_RGB as i32, gl::DOT3_RGBA as i32, 9]),
    (gl::COMBINE_ALPHA, &[gl::REPLACE as i32, gl::MODULATE as i32, gl::INTERPOLATE as i32, gl::DOT3_RGB as i32]),
    (gl::SOURCE0_RGB, &[gl::TEXTURE as i32, gl::CONSTANT as i32, gl::PRIMARY_COLOR as i32, gl::PREVIOUS as i32, gl::TEXTURE0 as i32 + 1, 1]),
    (gl::SOURCE1_ALPHA, &[gl::TEXTURE as i32, gl::CONSTANT as i32, gl::PREVIOUS as i32]),
    (gl::OPERAND0_RGB, &[gl::SRC_COLOR as i32, gl::ONE_MINUS_SRC_COLOR as i32, gl::SRC_ALPHA as i32, 0]),
    (gl::OPERAND2_ALPHA, &[gl::SRC_ALPHA as i32, gl::ONE_MINUS_SRC_ALPHA as i32, gl::SRC_COLOR as i32]),
    (gl::RGB_SCALE, &[1, 2, 4, 3]),
    (gl::ALPHA_SCALE, &[1, 2, 4, 0]),
    (gl::COORD_REPLACE, &[0, 1, 2]),
    (BAD, &[0]),
];
pub const TEXENV_TARGETS: &[u32] = &[gl::TEXTURE_ENV, gl::TEXTURE_ENV, gl::TEXTURE_FILTER_CONTROL, gl::POINT_SPRITE, BAD];
pub const TEXGEN_COORDS: &[u32] = &[gl::S, gl::T, gl::R, gl::Q, BAD];
pub const TEXGEN_MODES: &[i32] = &[
    gl::OBJECT_LINEAR as i32, gl::EYE_LINEAR as i32, gl::SPHERE_MAP as i32, gl::NORMAL_MAP as i32,
    gl::REFLECTION_MAP as i32, 0,
];
pub const LIGHTS: &[u32] = &[gl::LIGHT0, gl::LIGHT0, gl::LIGHT0 + 1, gl::LIGHT0 + 7, gl::LIGHT0 + 8, BAD];
pub const LIGHT_PARAMS: &[u32] = &[
    gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::POSITION, gl::SPOT_DIRECTION, gl::SPOT_EXPONENT,
    gl::SPOT_CUTOFF, gl::CONSTANT_ATTENUATION, gl::LINEAR_ATTENUATION, gl::QUADRATIC_ATTENUATION, BAD,
];
pub const FACES: &[u32] = &[gl::FRONT, gl::BACK, gl::FRONT_AND_BACK, gl::LEFT, BAD];
pub const MATERIAL_PARAMS: &[u32] = &[
    gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION, gl::SHININESS, gl::AMBIENT_AND_DIFFUSE,
    gl::COLOR_INDEXES, BAD,
];
pub const LIGHT_MODEL: &[u32] = &[
    gl::LIGHT_MODEL_AMBIENT, gl::LIGHT_MODEL_LOCAL_VIEWER, gl::LIGHT_MODEL_TWO_SIDE,
    gl::LIGHT_MODEL_COLOR_CONTROL, BAD,
];
pub const PRIMS: &[u32] = &[
    gl::POINTS, gl::LINES, gl::LINE_LOOP, gl::LINE_STRIP, gl::TRIANGLES, gl::TRIANGLE_STRIP,
    gl::TRIANGLE_FAN, gl::QUADS, gl::QUAD_STRIP, gl::POLYGON, gl::TRIANGLES, gl::TRIANGLES, 10, BAD,
];
pub const MATRIX_MODES: &[u32] = &[gl::MODELVIEW, gl::PROJECTION, gl::TEXTURE, gl::COLOR, BAD];
pub const ATTRIB_MASKS: &[u32] = &[
    gl::ALL_ATTRIB_BITS, gl::ENABLE_BIT, gl::COLOR_BUFFER_BIT, gl::DEPTH_BUFFER_BIT, gl::LIGHTING_BIT,
    gl::TEXTURE_BIT, gl::TRANSFORM_BIT, gl::VIEWPORT_BIT, gl::CURRENT_BIT, gl::POLYGON_BIT, gl::PIXEL_MODE_BIT,
    gl::STENCIL_BUFFER_BIT | gl::FOG_BIT, 0,
];
pub const ACCUM_OPS: &[u32] = &[gl::ACCUM, gl::LOAD, gl::RETURN, gl::MULT, gl::ADD, BAD];
pub const CLEAR_MASKS: &[u32] = &[
    gl::COLOR_BUFFER_BIT, gl::DEPTH_BUFFER_BIT, gl::STENCIL_BUFFER_BIT, gl::ACCUM_BUFFER_BIT,
    gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT, 0, 0x8,
];
pub const INTERNAL_FORMATS: &[i32] = &[
    1, 2, 3, 4, gl::RGB as i32, gl::RGBA as i32, gl::ALPHA as i32, gl::LUMINANCE as i32,
    gl::LUMINANCE_ALPHA as i32, gl::INTENSITY as i32, gl::RGB8 as i32, gl::RGBA8 as i32, gl::RGB5 as i32,
    gl::RGBA4 as i32, gl::DEPTH_COMPONENT as i32, gl::ALPHA8 as i32, 0, 5, BAD as i32,
];
pub const FORMATS: &[u32] = &[
    gl::RGBA, gl::RGB, gl::ALPHA, gl::LUMINANCE, gl::LUMINANCE_ALPHA, gl::BGRA, gl::BGR, gl::RED, gl::GREEN,
    gl::BLUE, gl::COLOR_INDEX, gl::DEPTH_COMPONENT, gl::STENCIL_INDEX, 0, BAD,
];
pub const TYPES: &[u32] = &[
    gl::UNSIGNED_BYTE, gl::UNSIGNED_BYTE, gl::BYTE, gl::UNSIGNED_SHORT, gl::SHORT, gl::INT, gl::UNSIGNED_INT,
    gl::FLOAT, gl::UNSIGNED_SHORT_5_6_5, gl::UNSIGNED_SHORT_4_4_4_4, gl::UNSIGNED_SHORT_1_5_5_5_REV,
    gl::UNSIGNED_INT_8_8_8_8, gl::UNSIGNED_INT_8_8_8_8_REV, gl::UNSIGNED_BYTE_3_3_2, gl::BITMAP, 0, BAD,
];
pub const STORE_PARAMS: &[(u32, &[i32])] = &[
    (gl::UNPACK_ALIGNMENT, &[1, 2, 4, 8, 3, 0]),
    (gl::PACK_ALIGNMENT, &[1, 2, 4, 8, 16]),
    (gl::UNPACK_ROW_LENGTH, &[0, 5, 20, 32, -1]),
    (gl::PACK_ROW_LENGTH, &[0, 7, 32, -4]),
    (gl::UNPACK_SKIP_ROWS, &[0, 1, 4]),
    (gl::UNPACK_SKIP_PIXELS, &[0, 3, 4]),
    (gl::PACK_SKIP_ROWS, &[0, 2, 4]),
    (gl::PACK_SKIP_PIXELS, &[0, 1, 4]),
    (gl::UNPACK_SWAP_BYTES, &[0, 1]),
    (gl::PACK_LSB_FIRST, &[0, 1]),
    (BAD, &[0]),
];
pub const ARRAYS: &[u32] =
    &[gl::VERTEX_ARRAY, gl::NORMAL_ARRAY, gl::COLOR_ARRAY, gl::TEXTURE_COORD_ARRAY, gl::EDGE_FLAG_ARRAY, gl::SECONDARY_COLOR_ARRAY, gl::FOG_COORD_ARRAY, BAD];
pub const ARRAY_TYPES: &[u32] = &[gl::FLOAT, gl::FLOAT, gl::DOUBLE, gl::SHORT, gl::INT, gl::UNSIGNED_BYTE, BAD];
pub const STRIDES: &[i32] = &[0, 0, 16, 32, 64, -4];
pub const INDEX_TYPES: &[u32] = &[gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::UNSIGNED_INT, gl::INT];
pub const BUFFER_TARGETS: &[u32] =
    &[gl::ARRAY_BUFFER, gl::ARRAY_BUFFER, gl::ELEMENT_ARRAY_BUFFER, gl::PIXEL_PACK_BUFFER, gl::PIXEL_UNPACK_BUFFER, BAD];
pub const BUFFER_USAGES: &[u32] = &[gl::STATIC_DRAW, gl::STREAM_DRAW, gl::DYNAMIC_COPY, gl::STATIC_READ, BAD];
pub const BUFFER_ACCESS: &[u32] = &[gl::READ_ONLY, gl::WRITE_ONLY, gl::READ_WRITE, BAD];
pub const BUFFER_PARAMS: &[u32] = &[gl::BUFFER_SIZE, gl::BUFFER_USAGE, gl::BUFFER_ACCESS, gl::BUFFER_MAPPED, gl::BUFFER_MAP_POINTER, BAD];
/// Byte offsets handed in place of pointers while a buffer is bound (some past any store).
pub const BUFFER_OFFSETS: &[usize] = &[0, 0, 4, 16, 64, 1000, 5000];
/// glBufferData sizes: at most [`PIX`], the bytes of the source buffer.
pub const BUFFER_SIZES: &[isize] = &[0, 16, 256, 1024, 4096, PIX as isize, -1];
pub const FOG_PARAMS: &[(u32, &[i32])] = &[
    (gl::FOG_MODE, &[gl::LINEAR as i32, gl::EXP as i32, gl::EXP2 as i32, 0]),
    (gl::FOG_COORD_SRC, &[gl::FOG_COORD as i32, gl::FRAGMENT_DEPTH as i32, 1]),
    (gl::FOG_START, &[0, -5, 1]),
    (gl::FOG_END, &[0, 1, 100]),
    (gl::FOG_DENSITY, &[-1, 0, 2]),
    (BAD, &[0]),
];

/// The client buffer's component types a run may switch to (`Call::MakeCurrent`).
pub const BUFFER_TYPES: &[u32] = &[gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::FLOAT];
pub const POINT_PARAMS: &[u32] = &[
    gl::POINT_SIZE_MIN, gl::POINT_SIZE_MAX, gl::POINT_FADE_THRESHOLD_SIZE, gl::POINT_DISTANCE_ATTENUATION,
    gl::POINT_SPRITE_COORD_ORIGIN, BAD,
];
/// glDrawBuffers entries: the window's, a framebuffer object's, names not allowed in the list, bad.
pub const DRAW_BUFFERS: &[u32] = &[
    gl::NONE, gl::FRONT_LEFT, gl::FRONT_LEFT, gl::COLOR_ATTACHMENT0, gl::FRONT, gl::BACK, gl::BACK_LEFT, gl::COLOR_ATTACHMENT1,
    gl::AUX0, BAD,
];
pub const FB_TARGETS: &[u32] = &[gl::FRAMEBUFFER, gl::FRAMEBUFFER, gl::DRAW_FRAMEBUFFER, gl::READ_FRAMEBUFFER, BAD];
pub const FB_ATTACHMENTS: &[u32] = &[
    gl::COLOR_ATTACHMENT0, gl::COLOR_ATTACHMENT0, gl::DEPTH_ATTACHMENT, gl::STENCIL_ATTACHMENT, gl::DEPTH_STENCIL_ATTACHMENT,
    gl::COLOR_ATTACHMENT1, gl::FRONT_LEFT, gl::DEPTH, BAD,
];
pub const FB_ATTACHMENT_PARAMS: &[u32] = &[
    gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL,
    gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE, gl::FRAMEBUFFER_ATTACHMENT_RED_SIZE, gl::FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
    gl::FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, BAD,
];
pub const RB_FORMATS: &[u32] = &[
    gl::RGBA8, gl::RGBA8, gl::RGB, gl::RGBA4, gl::DEPTH_COMPONENT16, gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT32,
    gl::STENCIL_INDEX8, gl::DEPTH24_STENCIL8, gl::LUMINANCE, 0, BAD,
];
pub const RB_PARAMS: &[u32] = &[
    gl::RENDERBUFFER_WIDTH, gl::RENDERBUFFER_HEIGHT, gl::RENDERBUFFER_INTERNAL_FORMAT, gl::RENDERBUFFER_RED_SIZE,
    gl::RENDERBUFFER_DEPTH_SIZE, gl::RENDERBUFFER_STENCIL_SIZE, gl::RENDERBUFFER_SAMPLES, BAD,
];
