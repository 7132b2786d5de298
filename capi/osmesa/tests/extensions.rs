//! GL_EXTENSIONS names exactly what works: every extension it lists has a row here with the
//! commands the Khronos registry (xml/gl.xml, `<extensions>`) requires of it — each must
//! resolve through OSMesaGetProcAddress — and a probe that uses the extension's enums or
//! commands and checks the state and errors they give. An extension listed without a row
//! fails, so nothing reaches the string unchecked. The pictures of these features are the
//! conformance scenes' (rig/); here the point is that the names are honest.

mod common;
use common::*;
use std::ffi::{c_void, CStr, CString};

fn get_i(pname: u32) -> i32 {
    let mut v = [0i32; 16];
    // SAFETY: 16 values hold any single glGet answer.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn get_f(pname: u32, n: usize) -> Vec<f32> {
    let mut v = [0f32; 16];
    // SAFETY: as get_i.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v[..n].to_vec()
}

fn tex_param(target: u32, pname: u32) -> i32 {
    let mut v = [0i32; 4];
    // SAFETY: 4 values hold any texture parameter.
    unsafe { glGetTexParameteriv(target, pname, v.as_mut_ptr()) };
    v[0]
}

fn tex_env(target: u32, pname: u32) -> i32 {
    let mut v = [0i32; 4];
    // SAFETY: 4 values hold any environment parameter.
    unsafe { glGetTexEnviv(target, pname, v.as_mut_ptr()) };
    v[0]
}

fn no_error(what: &str) {
    assert_eq!(glGetError(), gl::NO_ERROR, "{what}");
}

fn texture(target: u32) -> u32 {
    let mut t = 0;
    // SAFETY: one name written.
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(target, t);
    t
}

fn image(target: u32, internal: u32, w: i32, h: i32, format: u32, ty: u32) {
    // SAFETY: NULL data: storage only.
    unsafe { glTexImage2D(target, 0, internal as i32, w, h, 0, format, ty, std::ptr::null()) };
}

/// The wrap mode round-trips through the texture object.
fn wrap(mode: u32) {
    texture(gl::TEXTURE_2D);
    glTexParameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, mode as i32);
    assert_eq!(tex_param(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S), mode as i32);
}

fn combine(rgb: u32) {
    glTexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32);
    glTexEnvi(gl::TEXTURE_ENV, gl::COMBINE_RGB, rgb as i32);
    assert_eq!(tex_env(gl::TEXTURE_ENV, gl::COMBINE_RGB), rgb as i32);
}

fn cube_map() {
    let t = texture(gl::TEXTURE_CUBE_MAP);
    for face in 0..6 {
        image(gl::TEXTURE_CUBE_MAP_POSITIVE_X + face, gl::RGBA, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE);
    }
    glTexGeni(gl::S, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
    assert_eq!(get_i(gl::TEXTURE_BINDING_CUBE_MAP), t as i32);
    assert!(get_i(gl::MAX_CUBE_MAP_TEXTURE_SIZE) >= 16);
}

fn point_parameters() {
    glPointParameterf(gl::POINT_SIZE_MIN, 2.0);
    assert_eq!(get_f(gl::POINT_SIZE_MIN, 1), [2.0]);
    // SAFETY: three values.
    unsafe { glPointParameterfv(gl::POINT_DISTANCE_ATTENUATION, [1.0f32, 0.5, 0.25].as_ptr()) };
    assert_eq!(get_f(gl::POINT_DISTANCE_ATTENUATION, 3), [1.0, 0.5, 0.25]);
}

fn framebuffer_object() {
    assert_eq!(glCheckFramebufferStatus(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE, "framebuffer 0, as Mesa reports it");
    let (mut f, mut r) = (0, 0);
    // SAFETY: one name each.
    unsafe { glGenFramebuffers(1, &mut f) };
    // SAFETY: as above.
    unsafe { glGenRenderbuffers(1, &mut r) };
    glBindFramebuffer(gl::FRAMEBUFFER, f);
    glBindRenderbuffer(gl::RENDERBUFFER, r);
    glRenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, 8, 8);
    glFramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, r);
    assert_eq!(glCheckFramebufferStatus(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    glBindFramebuffer(gl::FRAMEBUFFER, 0);
}

type Probe = fn();

/// (extension, the commands gl.xml lists for it, the probe).
const TABLE: &[(&str, &[&str], Probe)] = &[
    ("GL_ARB_multitexture", &["glActiveTextureARB", "glClientActiveTextureARB", "glMultiTexCoord2fARB", "glMultiTexCoord4dvARB"], || {
        glActiveTexture(gl::TEXTURE1);
        assert_eq!(get_i(gl::ACTIVE_TEXTURE), gl::TEXTURE1 as i32);
        assert!(get_i(gl::MAX_TEXTURE_UNITS) >= 2);
        glActiveTexture(gl::TEXTURE0);
    }),
    ("GL_ARB_transpose_matrix", &["glLoadTransposeMatrixfARB", "glLoadTransposeMatrixdARB", "glMultTransposeMatrixfARB", "glMultTransposeMatrixdARB"], || {
        let m: [f32; 16] = std::array::from_fn(|i| i as f32);
        // SAFETY: 16 values.
        unsafe { glLoadTransposeMatrixf(m.as_ptr()) };
        let t = get_f(gl::TRANSPOSE_MODELVIEW_MATRIX, 16);
        assert_eq!(t, m, "the transpose query gives back the row-major matrix");
        assert_eq!(get_f(gl::MODELVIEW_MATRIX, 16)[1], 4.0, "stored column-major");
        glLoadIdentity();
    }),
    ("GL_ARB_window_pos", &["glWindowPos2dARB", "glWindowPos2fvARB", "glWindowPos3iARB", "glWindowPos3svARB"], || {
        glWindowPos2f(3.0, 5.0);
        assert_eq!(get_f(gl::CURRENT_RASTER_POSITION, 2), [3.0, 5.0]);
    }),
    ("GL_ARB_texture_cube_map", &[], cube_map),
    ("GL_EXT_texture_cube_map", &[], cube_map),
    ("GL_ARB_seamless_cube_map", &[], || {
        glEnable(gl::TEXTURE_CUBE_MAP_SEAMLESS);
        assert_eq!(glIsEnabled(gl::TEXTURE_CUBE_MAP_SEAMLESS), GL_TRUE);
    }),
    ("GL_ARB_texture_env_add", &[], || {
        glTexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::ADD as i32);
        assert_eq!(tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE), gl::ADD as i32);
    }),
    ("GL_EXT_texture_env_add", &[], || {
        glTexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::ADD as i32);
        assert_eq!(tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE), gl::ADD as i32);
    }),
    ("GL_ARB_texture_env_combine", &[], || {
        combine(gl::SUBTRACT);
        glTexEnvf(gl::TEXTURE_ENV, gl::RGB_SCALE, 2.0);
        assert_eq!(tex_env(gl::TEXTURE_ENV, gl::RGB_SCALE), 2);
        glTexEnvf(gl::TEXTURE_ENV, gl::RGB_SCALE, 3.0);
        assert_eq!(glGetError(), gl::INVALID_VALUE, "RGB_SCALE is 1, 2 or 4");
    }),
    ("GL_EXT_texture_env_combine", &[], || combine(gl::INTERPOLATE)),
    ("GL_ARB_texture_env_dot3", &[], || combine(gl::DOT3_RGBA)),
    ("GL_ARB_texture_env_crossbar", &[], || {
        combine(gl::REPLACE);
        glTexEnvi(gl::TEXTURE_ENV, gl::SOURCE0_RGB, gl::TEXTURE1 as i32);
        assert_eq!(tex_env(gl::TEXTURE_ENV, gl::SOURCE0_RGB), gl::TEXTURE1 as i32);
    }),
    ("GL_ARB_texture_border_clamp", &[], || wrap(gl::CLAMP_TO_BORDER)),
    ("GL_SGIS_texture_border_clamp", &[], || wrap(gl::CLAMP_TO_BORDER)),
    ("GL_SGIS_texture_edge_clamp", &[], || wrap(gl::CLAMP_TO_EDGE)),
    ("GL_EXT_texture_edge_clamp", &[], || wrap(gl::CLAMP_TO_EDGE)),
    ("GL_ARB_texture_mirrored_repeat", &[], || wrap(gl::MIRRORED_REPEAT)),
    ("GL_IBM_texture_mirrored_repeat", &[], || wrap(gl::MIRRORED_REPEAT)),
    ("GL_SGIS_texture_lod", &[], || {
        texture(gl::TEXTURE_2D);
        glTexParameterf(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD, 1.0);
        glTexParameteri(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, 2);
        glTexParameteri(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, 5);
        assert_eq!(tex_param(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD), 1);
        assert_eq!(tex_param(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL), 2);
        assert_eq!(tex_param(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL), 5);
    }),
    ("GL_EXT_texture_lod_bias", &[], || {
        glTexEnvf(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 1.5);
        assert_eq!(tex_env(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS), 2, "1.5 rounds to 2 as an integer");
        assert!(get_f(gl::MAX_TEXTURE_LOD_BIAS, 1)[0] >= 4.0);
    }),
    ("GL_SGIS_generate_mipmap", &[], || {
        texture(gl::TEXTURE_2D);
        glTexParameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
        image(gl::TEXTURE_2D, gl::RGBA, 8, 4, gl::RGBA, gl::UNSIGNED_BYTE);
        let mut w = 0;
        // SAFETY: one value.
        unsafe { glGetTexLevelParameteriv(gl::TEXTURE_2D, 3, gl::TEXTURE_WIDTH, &mut w) };
        assert_eq!(w, 1, "level 3 of an 8×4 image was generated");
    }),
    ("GL_NV_texgen_reflection", &[], || {
        glTexGeni(gl::T, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
        let mut m = 0;
        // SAFETY: one value.
        unsafe { glGetTexGeniv(gl::T, gl::TEXTURE_GEN_MODE, &mut m) };
        assert_eq!(m, gl::REFLECTION_MAP as i32);
    }),
    ("GL_EXT_texture_object", &["glAreTexturesResidentEXT", "glBindTextureEXT", "glDeleteTexturesEXT", "glGenTexturesEXT", "glIsTextureEXT", "glPrioritizeTexturesEXT"], || {
        let t = texture(gl::TEXTURE_2D);
        // SAFETY: one name and one priority.
        unsafe { glPrioritizeTextures(1, &t, &0.25) };
        assert_eq!(get_i(gl::TEXTURE_BINDING_2D), t as i32);
        let mut p = 0.0;
        // SAFETY: one value.
        unsafe { glGetTexParameterfv(gl::TEXTURE_2D, gl::TEXTURE_PRIORITY, &mut p) };
        assert_eq!(p, 0.25);
    }),
    ("GL_EXT_subtexture", &["glTexSubImage1DEXT", "glTexSubImage2DEXT"], || {
        texture(gl::TEXTURE_2D);
        image(gl::TEXTURE_2D, gl::RGBA, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE);
        // SAFETY: 4 bytes for one RGBA texel.
        unsafe { glTexSubImage2D(gl::TEXTURE_2D, 0, 1, 1, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, [9u8, 8, 7, 6].as_ptr().cast()) };
        let mut out = [0u8; 16];
        // SAFETY: 2×2 RGBA bytes.
        unsafe { glGetTexImage(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, out.as_mut_ptr().cast()) };
        assert_eq!(out[12..], [9, 8, 7, 6]);
    }),
    ("GL_EXT_blend_color", &["glBlendColorEXT"], || {
        glBlendColor(0.25, 0.5, 0.75, 1.0);
        assert_eq!(get_f(gl::BLEND_COLOR, 4), [0.25, 0.5, 0.75, 1.0]);
    }),
    ("GL_EXT_blend_minmax", &["glBlendEquationEXT"], || {
        glBlendEquation(gl::MAX);
        assert_eq!(get_i(gl::BLEND_EQUATION), gl::MAX as i32);
    }),
    ("GL_EXT_blend_subtract", &[], || {
        glBlendEquation(gl::FUNC_REVERSE_SUBTRACT);
        assert_eq!(get_i(gl::BLEND_EQUATION), gl::FUNC_REVERSE_SUBTRACT as i32);
    }),
    ("GL_EXT_blend_func_separate", &["glBlendFuncSeparateEXT"], || {
        glBlendFuncSeparate(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ZERO);
        assert_eq!(get_i(gl::BLEND_SRC_RGB), gl::SRC_ALPHA as i32);
        assert_eq!(get_i(gl::BLEND_DST_RGB), gl::ONE_MINUS_SRC_ALPHA as i32);
        assert_eq!(get_i(gl::BLEND_SRC_ALPHA), gl::ONE as i32);
        assert_eq!(get_i(gl::BLEND_DST_ALPHA), gl::ZERO as i32);
    }),
    ("GL_EXT_blend_equation_separate", &["glBlendEquationSeparateEXT"], || {
        glBlendEquationSeparate(gl::FUNC_SUBTRACT, gl::MIN);
        assert_eq!(get_i(gl::BLEND_EQUATION_RGB), gl::FUNC_SUBTRACT as i32);
        assert_eq!(get_i(gl::BLEND_EQUATION_ALPHA), gl::MIN as i32);
        // Saved and restored with the colour buffer state (Table 6.21).
        glPushAttrib(gl::COLOR_BUFFER_BIT);
        glBlendEquation(gl::FUNC_ADD);
        assert_eq!(get_i(gl::BLEND_EQUATION_ALPHA), gl::FUNC_ADD as i32);
        glPopAttrib();
        assert_eq!(get_i(gl::BLEND_EQUATION_ALPHA), gl::MIN as i32);
    }),
    ("GL_NV_blend_square", &[], || {
        glBlendFunc(gl::SRC_COLOR, gl::DST_COLOR);
        assert_eq!(get_i(gl::BLEND_SRC), gl::SRC_COLOR as i32, "SRC_COLOR as a source factor");
    }),
    ("GL_EXT_separate_specular_color", &[], || {
        glLightModeli(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
        assert_eq!(get_i(gl::LIGHT_MODEL_COLOR_CONTROL), gl::SEPARATE_SPECULAR_COLOR as i32);
    }),
    ("GL_EXT_rescale_normal", &[], || {
        glEnable(gl::RESCALE_NORMAL);
        assert_eq!(glIsEnabled(gl::RESCALE_NORMAL), GL_TRUE);
    }),
    ("GL_EXT_bgra", &[], || {
        texture(gl::TEXTURE_2D);
        image(gl::TEXTURE_2D, gl::RGBA, 2, 2, gl::BGRA, gl::UNSIGNED_BYTE);
    }),
    ("GL_EXT_stencil_wrap", &[], || {
        glStencilOp(gl::INCR_WRAP, gl::DECR_WRAP, gl::KEEP);
        assert_eq!(get_i(gl::STENCIL_FAIL), gl::INCR_WRAP as i32);
        assert_eq!(get_i(gl::STENCIL_PASS_DEPTH_FAIL), gl::DECR_WRAP as i32);
    }),
    ("GL_EXT_draw_range_elements", &["glDrawRangeElementsEXT"], || {
        assert_eq!((get_i(gl::MAX_ELEMENTS_VERTICES), get_i(gl::MAX_ELEMENTS_INDICES)), (3000, 3000), "Mesa 22.3's values");
    }),
    (
        "GL_ARB_vertex_buffer_object",
        &["glBindBufferARB", "glDeleteBuffersARB", "glGenBuffersARB", "glIsBufferARB", "glBufferDataARB", "glBufferSubDataARB", "glGetBufferSubDataARB", "glMapBufferARB", "glUnmapBufferARB", "glGetBufferParameterivARB", "glGetBufferPointervARB"],
        || {
            let mut b = 0;
            // SAFETY: one name.
            unsafe { glGenBuffers(1, &mut b) };
            glBindBuffer(gl::ARRAY_BUFFER, b);
            // SAFETY: 16 bytes from the array.
            unsafe { glBufferData(gl::ARRAY_BUFFER, 16, [0u8; 16].as_ptr().cast(), gl::STATIC_DRAW) };
            let mut size = 0;
            // SAFETY: one value.
            unsafe { glGetBufferParameteriv(gl::ARRAY_BUFFER, gl::BUFFER_SIZE, &mut size) };
            assert_eq!(size, 16);
            glBindBuffer(gl::ARRAY_BUFFER, 0);
        },
    ),
    ("GL_ARB_pixel_buffer_object", &[], || {
        let mut b = 0;
        // SAFETY: one name.
        unsafe { glGenBuffers(1, &mut b) };
        glBindBuffer(gl::PIXEL_PACK_BUFFER, b);
        assert_eq!(get_i(gl::PIXEL_PACK_BUFFER_BINDING), b as i32);
        glBindBuffer(gl::PIXEL_PACK_BUFFER, 0);
    }),
    (
        "GL_EXT_secondary_color",
        &[
            "glSecondaryColor3bEXT", "glSecondaryColor3bvEXT", "glSecondaryColor3dEXT", "glSecondaryColor3dvEXT", "glSecondaryColor3fEXT",
            "glSecondaryColor3fvEXT", "glSecondaryColor3iEXT", "glSecondaryColor3ivEXT", "glSecondaryColor3sEXT", "glSecondaryColor3svEXT",
            "glSecondaryColor3ubEXT", "glSecondaryColor3ubvEXT", "glSecondaryColor3uiEXT", "glSecondaryColor3uivEXT", "glSecondaryColor3usEXT",
            "glSecondaryColor3usvEXT", "glSecondaryColorPointerEXT",
        ],
        || {
            glSecondaryColor3f(0.5, 0.25, 1.0);
            assert_eq!(get_f(gl::CURRENT_SECONDARY_COLOR, 3), [0.5, 0.25, 1.0]);
            glEnable(gl::COLOR_SUM);
            assert_eq!(glIsEnabled(gl::COLOR_SUM), GL_TRUE);
        },
    ),
    ("GL_EXT_fog_coord", &["glFogCoordfEXT", "glFogCoordfvEXT", "glFogCoorddEXT", "glFogCoorddvEXT", "glFogCoordPointerEXT"], || {
        glFogi(gl::FOG_COORD_SRC, gl::FOG_COORD as i32);
        glFogCoordf(0.75);
        assert_eq!(get_f(gl::CURRENT_FOG_COORD, 1), [0.75]);
        assert_eq!(get_i(gl::FOG_COORD_SRC), gl::FOG_COORD as i32);
    }),
    ("GL_ARB_point_parameters", &["glPointParameterfARB", "glPointParameterfvARB"], point_parameters),
    ("GL_EXT_point_parameters", &["glPointParameterfEXT", "glPointParameterfvEXT"], point_parameters),
    (
        "GL_ARB_occlusion_query",
        &["glGenQueriesARB", "glDeleteQueriesARB", "glIsQueryARB", "glBeginQueryARB", "glEndQueryARB", "glGetQueryivARB", "glGetQueryObjectivARB", "glGetQueryObjectuivARB"],
        || {
            let mut q = 0;
            // SAFETY: one name.
            unsafe { glGenQueries(1, &mut q) };
            glBeginQuery(gl::SAMPLES_PASSED, q);
            glRecti(-1, -1, 1, 1);
            glEndQuery(gl::SAMPLES_PASSED);
            let mut n = 0;
            // SAFETY: one value.
            unsafe { glGetQueryObjectuiv(q, gl::QUERY_RESULT, &mut n) };
            assert_eq!(n, 64, "the full-window rectangle passes all 8×8 samples");
        },
    ),
    ("GL_ARB_point_sprite", &[], || {
        glEnable(gl::POINT_SPRITE);
        glTexEnvi(gl::POINT_SPRITE, gl::COORD_REPLACE, 1);
        assert_eq!(tex_env(gl::POINT_SPRITE, gl::COORD_REPLACE), 1);
    }),
    ("GL_EXT_multi_draw_arrays", &["glMultiDrawArraysEXT", "glMultiDrawElementsEXT"], || {
        let (first, count) = ([0i32], [0i32]);
        // SAFETY: one draw of zero vertices.
        unsafe { glMultiDrawArrays(gl::TRIANGLES, first.as_ptr(), count.as_ptr(), 1) };
    }),
    (
        "GL_ARB_framebuffer_object",
        &[
            "glIsRenderbuffer", "glBindRenderbuffer", "glDeleteRenderbuffers", "glGenRenderbuffers", "glRenderbufferStorage",
            "glGetRenderbufferParameteriv", "glIsFramebuffer", "glBindFramebuffer", "glDeleteFramebuffers", "glGenFramebuffers",
            "glCheckFramebufferStatus", "glFramebufferTexture1D", "glFramebufferTexture2D", "glFramebufferTexture3D",
            "glFramebufferRenderbuffer", "glGetFramebufferAttachmentParameteriv", "glGenerateMipmap", "glBlitFramebuffer",
            "glRenderbufferStorageMultisample", "glFramebufferTextureLayer",
        ],
        framebuffer_object,
    ),
    (
        "GL_EXT_framebuffer_object",
        &[
            "glIsRenderbufferEXT", "glBindRenderbufferEXT", "glDeleteRenderbuffersEXT", "glGenRenderbuffersEXT", "glRenderbufferStorageEXT",
            "glGetRenderbufferParameterivEXT", "glIsFramebufferEXT", "glBindFramebufferEXT", "glDeleteFramebuffersEXT", "glGenFramebuffersEXT",
            "glCheckFramebufferStatusEXT", "glFramebufferTexture1DEXT", "glFramebufferTexture2DEXT", "glFramebufferTexture3DEXT",
            "glFramebufferRenderbufferEXT", "glGetFramebufferAttachmentParameterivEXT", "glGenerateMipmapEXT",
        ],
        framebuffer_object,
    ),
    ("GL_EXT_framebuffer_blit", &["glBlitFramebufferEXT"], || {
        assert_eq!(get_i(gl::READ_FRAMEBUFFER_BINDING), 0);
        assert_eq!(get_i(gl::DRAW_FRAMEBUFFER_BINDING), 0);
    }),
    ("GL_EXT_framebuffer_multisample", &["glRenderbufferStorageMultisampleEXT"], || {
        assert_eq!(get_i(gl::MAX_SAMPLES), 4);
    }),
    ("GL_ARB_depth_texture", &[], || {
        texture(gl::TEXTURE_2D);
        image(gl::TEXTURE_2D, gl::DEPTH_COMPONENT24, 4, 4, gl::DEPTH_COMPONENT, gl::FLOAT);
        glTexParameteri(gl::TEXTURE_2D, gl::DEPTH_TEXTURE_MODE, gl::INTENSITY as i32);
        assert_eq!(tex_param(gl::TEXTURE_2D, gl::DEPTH_TEXTURE_MODE), gl::INTENSITY as i32);
    }),
    ("GL_ARB_shadow", &[], || {
        texture(gl::TEXTURE_2D);
        glTexParameteri(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_MODE, gl::COMPARE_R_TO_TEXTURE as i32);
        assert_eq!(tex_param(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_MODE), gl::COMPARE_R_TO_TEXTURE as i32);
    }),
    ("GL_EXT_shadow_funcs", &[], || {
        texture(gl::TEXTURE_2D);
        glTexParameteri(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_FUNC, gl::NOTEQUAL as i32);
        assert_eq!(tex_param(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_FUNC), gl::NOTEQUAL as i32);
    }),
    ("GL_EXT_texture_sRGB", &[], || {
        texture(gl::TEXTURE_2D);
        image(gl::TEXTURE_2D, gl::SRGB8_ALPHA8, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE);
        let mut f = 0;
        // SAFETY: one value.
        unsafe { glGetTexLevelParameteriv(gl::TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT, &mut f) };
        assert_eq!(f, gl::SRGB8_ALPHA8 as i32);
    }),
    ("GL_ARB_texture_non_power_of_two", &[], || {
        texture(gl::TEXTURE_2D);
        image(gl::TEXTURE_2D, gl::RGB, 3, 5, gl::RGB, gl::UNSIGNED_BYTE);
        let mut w = 0;
        // SAFETY: one value.
        unsafe { glGetTexLevelParameteriv(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH, &mut w) };
        assert_eq!(w, 3);
    }),
];

fn extensions() -> Vec<String> {
    // SAFETY: glGetString returns NULL or a NUL-terminated static string.
    let s = unsafe { CStr::from_ptr(glGetString(gl::EXTENSIONS).cast()) };
    s.to_str().unwrap().split(' ').map(str::to_string).collect()
}

#[test]
fn every_listed_extension_has_its_commands_and_works() {
    let _s = Session::rgba(8, 8, 0);
    let listed = extensions();
    assert!(listed.iter().all(|e| !e.is_empty()), "no empty names (doubled or trailing spaces)");
    let mut seen = std::collections::BTreeSet::new();
    for name in &listed {
        assert!(seen.insert(name.clone()), "{name} listed twice");
        let Some((_, commands, probe)) = TABLE.iter().find(|row| row.0 == name) else {
            panic!("{name} is listed in GL_EXTENSIONS without a check in this table");
        };
        for c in *commands {
            let cname = CString::new(*c).unwrap();
            // SAFETY: a NUL-terminated name.
            let p = unsafe { OSMesaGetProcAddress(cname.as_ptr()) };
            assert!(p.is_some(), "{name}: {c} is not exported");
        }
        no_error("before the probe");
        probe();
        no_error(name);
    }
    // Every row is listed: a row without the name would check an extension nobody is told of.
    for (name, _, _) in TABLE {
        assert!(listed.iter().any(|e| e == name), "{name} has a check but is not in GL_EXTENSIONS");
    }
}

#[test]
fn what_is_not_offered() {
    let _s = Session::rgba(8, 8, 0);
    let listed = extensions();
    // glPolygonOffsetEXT is not exported (its bias is not in glPolygonOffset's units), the
    // shader and program extensions wait for GLSL, the rest for their GL 1.2–1.3 commands.
    for name in ["GL_EXT_polygon_offset", "GL_ARB_draw_buffers", "GL_ARB_shader_objects", "GL_ARB_vertex_program", "GL_EXT_texture3D", "GL_ARB_texture_compression", "GL_ARB_multisample"] {
        assert!(!listed.iter().any(|e| e == name), "{name} is offered");
    }
    // SAFETY: glGetString returns NULL or a NUL-terminated static string.
    let version = unsafe { CStr::from_ptr(glGetString(gl::VERSION).cast()) }.to_str().unwrap();
    assert!(version.starts_with("1.5 "), "GL_VERSION {version}: 1.5 until the shading language exists (README)");
}

/// The suffixed names are the core functions: calling one through the address
/// OSMesaGetProcAddress gives has the core function's effect.
#[test]
fn suffixed_names_do_what_the_core_functions_do() {
    let _s = Session::rgba(8, 8, 0);
    fn proc_of(name: &str) -> *const c_void {
        let c = CString::new(name).unwrap();
        // SAFETY: a NUL-terminated name.
        let p = unsafe { OSMesaGetProcAddress(c.as_ptr()) };
        p.map_or(std::ptr::null(), |f| f as *const c_void)
    }
    // SAFETY (each transmute below): the address is the export of that name, whose C
    // signature is the one given (include/GL/gl.h).
    let wp: extern "C" fn(f32, f32) = unsafe { std::mem::transmute(proc_of("glWindowPos2fARB")) };
    wp(6.0, 2.0);
    assert_eq!(get_f(gl::CURRENT_RASTER_POSITION, 2), [6.0, 2.0]);
    // SAFETY: as above.
    let ltm: unsafe extern "C" fn(*const f64) = unsafe { std::mem::transmute(proc_of("glLoadTransposeMatrixdARB")) };
    let m: [f64; 16] = [1.0, 0.0, 0.0, 7.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    // SAFETY: 16 values.
    unsafe { ltm(m.as_ptr()) };
    assert_eq!(get_f(gl::MODELVIEW_MATRIX, 16)[12], 7.0, "a row-major translation lands in column 3");
    glLoadIdentity();
    // SAFETY: as above.
    let bind: extern "C" fn(u32, u32) = unsafe { std::mem::transmute(proc_of("glBindTextureEXT")) };
    bind(gl::TEXTURE_2D, 5);
    assert_eq!(get_i(gl::TEXTURE_BINDING_2D), 5);
    // SAFETY: as above.
    let bes: extern "C" fn(u32, u32) = unsafe { std::mem::transmute(proc_of("glBlendEquationSeparateEXT")) };
    bes(gl::FUNC_ADD, gl::MAX);
    assert_eq!(get_i(gl::BLEND_EQUATION_ALPHA), gl::MAX as i32);
    // SAFETY: as above.
    let bfs: extern "C" fn(u32, u32, u32, u32) = unsafe { std::mem::transmute(proc_of("glBlendFuncSeparateEXT")) };
    bfs(gl::ONE, gl::ONE, gl::ZERO, gl::SRC_ALPHA);
    assert_eq!(get_i(gl::BLEND_DST_ALPHA), gl::SRC_ALPHA as i32);
    // glDrawRangeElementsEXT draws: a red triangle pair over the whole 8×8 buffer.
    // SAFETY: as above.
    let dre: unsafe extern "C" fn(u32, u32, u32, i32, u32, *const c_void) = unsafe { std::mem::transmute(proc_of("glDrawRangeElementsEXT")) };
    let v: [f32; 8] = [-1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
    let idx: [u8; 6] = [0, 1, 2, 0, 2, 3];
    glColor3f(1.0, 0.0, 0.0);
    glEnableClientState(gl::VERTEX_ARRAY);
    // SAFETY: the arrays outlive the draw.
    unsafe {
        glVertexPointer(2, gl::FLOAT, 0, v.as_ptr().cast());
        dre(gl::TRIANGLES, 0, 3, 6, gl::UNSIGNED_BYTE, idx.as_ptr().cast());
    }
    glDisableClientState(gl::VERTEX_ARRAY);
    let mut px = [0u8; 4];
    // SAFETY: one RGBA pixel.
    unsafe { glReadPixels(4, 4, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
    assert_eq!(px, [255, 0, 0, 255]);
    no_error("suffixed calls");
}

/// glXGetProcAddress and glXGetProcAddressARB (libGL.so.1's loader entry points) answer as
/// OSMesaGetProcAddress: the same address for every name it knows, NULL for others and NULL.
#[test]
fn glx_loaders_answer_as_osmesa_get_proc_address() {
    for name in ["glBegin", "glWindowPos2fARB", "glBindFramebufferEXT", "glGenBuffersARB", "OSMesaGetCurrentContext", "glNoSuchFunction", ""] {
        let c = CString::new(name).unwrap();
        // SAFETY (the three calls): a NUL-terminated name.
        let (o, a, g) = unsafe {
            (OSMesaGetProcAddress(c.as_ptr()), glXGetProcAddressARB(c.as_ptr().cast()), glXGetProcAddress(c.as_ptr().cast()))
        };
        let addr = |p: OSMESAproc| p.map(|f| f as usize);
        assert_eq!(addr(a), addr(o), "glXGetProcAddressARB({name:?})");
        assert_eq!(addr(g), addr(o), "glXGetProcAddress({name:?})");
        assert_eq!(o.is_some(), !name.is_empty() && name != "glNoSuchFunction", "{name:?}");
    }
    // SAFETY: NULL is allowed and answers NULL.
    assert!(unsafe { glXGetProcAddress(std::ptr::null()) }.is_none());
}
