//! Client pointers: the reads and writes are glemu_ffi's ([`glemu_ffi::ptr`], re-exported
//! here); this file adds the vertex-component conversions the gl*{b,s,i,f,d,…} entry points
//! apply to the values read.

pub use glemu_ffi::ptr::*;

/// A vertex-attribute component type of the gl*{b,s,i,f,d,ub,us,ui} entry points and its
/// two conversions to float (Table 2.9): as is (positions, texture coordinates) and
/// normalised (colours and normals given as integers).
pub trait Comp: Copy {
    fn raw(self) -> f32;
    fn norm(self) -> f32;
}

macro_rules! comp {
    ($t:ty, $norm:expr) => {
        impl Comp for $t {
            fn raw(self) -> f32 {
                self as f32
            }
            fn norm(self) -> f32 {
                $norm(self)
            }
        }
    };
}
use glemu::raw::convert as cv;
comp!(i8, cv::byte_to_float);
comp!(u8, cv::ubyte_to_float);
comp!(i16, cv::short_to_float);
comp!(u16, cv::ushort_to_float);
comp!(i32, cv::int_to_float);
comp!(u32, cv::uint_to_float);
comp!(f32, |x: f32| x);
comp!(f64, |x: f64| x as f32);

/// `v` in the first components of `init`, converted as-is.
pub fn raw<T: Comp, const N: usize>(v: &[T; N], mut init: [f32; 4]) -> [f32; 4] {
    for (o, x) in init.iter_mut().zip(v) {
        *o = x.raw();
    }
    init
}

/// `v` in the first components of `init`, normalised (floats as-is).
pub fn norm<T: Comp, const N: usize>(v: &[T; N], mut init: [f32; 4]) -> [f32; 4] {
    for (o, x) in init.iter_mut().zip(v) {
        *o = x.norm();
    }
    init
}
