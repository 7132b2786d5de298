//! The glTexEnv / glTexGen exports: each form reaches the core with the right conversion
//! (scalar vs vector, integer vs float vs double), queries write exactly the pname's values,
//! and NULL pointers are ignored.

mod common;
use common::*;
use std::ptr::{null, null_mut};

#[test]
fn tex_env_forms_round_trip() {
    let _s = Session::rgba(4, 4, 0);
    glTexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32);
    glTexEnvf(gl::TEXTURE_ENV, gl::RGB_SCALE, 4.0);
    let c = [0.25f32, 0.5, 2.0, -1.0];
    let ic = [i32::MAX, 0, 0, i32::MAX];
    let mut f = [9.0f32; 5];
    let mut i = [9i32; 2];
    // SAFETY: the arrays hold what each pname takes (TEXTURE_ENV_COLOR: 4; others: 1).
    unsafe {
        glTexEnvfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, c.as_ptr());
        glGetTexEnvfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, f.as_mut_ptr());
        assert_eq!(f, [0.25, 0.5, 1.0, 0.0, 9.0], "clamped; the fifth value untouched");
        glTexEnviv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, ic.as_ptr());
        glGetTexEnvfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, f.as_mut_ptr());
        assert_eq!(&f[..4], &[1.0, 2.3283064e-10, 2.3283064e-10, 1.0]);
        glGetTexEnviv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, i.as_mut_ptr());
        assert_eq!(i, [gl::COMBINE as i32, 9]);
        glGetTexEnviv(gl::TEXTURE_ENV, gl::RGB_SCALE, i.as_mut_ptr());
        assert_eq!(i[0], 4);
    }
    assert_eq!(glGetError(), 0);
    // The scalar form does not take the colour.
    glTexEnvf(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, 1.0);
    assert_eq!(glGetError(), gl::INVALID_ENUM);
}

#[test]
fn tex_gen_forms_round_trip() {
    let _s = Session::rgba(4, 4, 0);
    glTexGeni(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
    glTexGenf(gl::T, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as f32);
    glTexGend(gl::R, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as f64);
    let pd = [0.1f64, 2.0, -3.0, 4.5];
    let pi = [1i32, 2, 3, 4];
    let mut d = [0.0f64; 4];
    let mut i = [0i32; 4];
    let mut f = [0.0f32; 4];
    // SAFETY: four values each, as OBJECT_PLANE / EYE_PLANE take; one for the mode.
    unsafe {
        glTexGendv(gl::Q, gl::OBJECT_PLANE, pd.as_ptr());
        glGetTexGendv(gl::Q, gl::OBJECT_PLANE, d.as_mut_ptr());
        assert_eq!(d, pd.map(|x| x as f32 as f64), "stored as float");
        glTexGeniv(gl::S, gl::EYE_PLANE, pi.as_ptr());
        glGetTexGenfv(gl::S, gl::EYE_PLANE, f.as_mut_ptr());
        assert_eq!(f, [1.0, 2.0, 3.0, 4.0]);
        glTranslatef(1.0, 0.0, 0.0);
        glTexGenfv(gl::T, gl::EYE_PLANE, f.as_ptr());
        glGetTexGeniv(gl::T, gl::EYE_PLANE, i.as_mut_ptr());
        assert_eq!(i, [1, 2, 3, 3], "p · M⁻¹ with M a translation by x = 1");
        glGetTexGeniv(gl::T, gl::TEXTURE_GEN_MODE, i.as_mut_ptr());
        assert_eq!(i[0], gl::SPHERE_MAP as i32);
        glGetTexGeniv(gl::R, gl::TEXTURE_GEN_MODE, i.as_mut_ptr());
        assert_eq!(i[0], gl::NORMAL_MAP as i32);
    }
    assert_eq!(glGetError(), 0);
    glTexGend(gl::S, gl::EYE_PLANE, 1.0);
    assert_eq!(glGetError(), gl::INVALID_ENUM);
}

#[test]
fn null_pointers_are_ignored() {
    let _s = Session::rgba(4, 4, 0);
    // SAFETY: NULL is what is being tested; each call documents it as ignored.
    unsafe {
        glTexEnvfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, null());
        glTexEnviv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, null());
        glTexGenfv(gl::S, gl::EYE_PLANE, null());
        glTexGendv(gl::S, gl::OBJECT_PLANE, null());
        glTexGeniv(gl::S, gl::TEXTURE_GEN_MODE, null());
        glGetTexEnvfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, null_mut());
        glGetTexEnviv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, null_mut());
        glGetTexGenfv(gl::S, gl::EYE_PLANE, null_mut());
        glGetTexGeniv(gl::S, gl::EYE_PLANE, null_mut());
        glGetTexGendv(gl::S, gl::EYE_PLANE, null_mut());
    }
    assert_eq!(glGetError(), 0);
    // A pname the vector form does not take reads nothing and is an error.
    let one = [1.0f32];
    // SAFETY: one readable value; nothing is read for a bad pname.
    unsafe { glTexEnvfv(gl::TEXTURE_ENV, 0xdead, one.as_ptr()) };
    assert_eq!(glGetError(), gl::INVALID_ENUM);
}
