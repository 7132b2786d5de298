//! The matrix stacks (§2.11.2): MODELVIEW, PROJECTION and one TEXTURE stack per unit.
//! Matrices are column-major f32, as GL stores them and as Mesa computes them.

use crate::state::MAX_TEXTURE_UNITS;
use glam::Mat4;

pub const MAX_MODELVIEW_DEPTH: usize = 32;
pub const MAX_PROJECTION_DEPTH: usize = 32;
pub const MAX_TEXTURE_DEPTH: usize = 10;

#[derive(Clone, Debug)]
pub struct Stack {
    pub items: Vec<Mat4>,
    pub max: usize,
}

impl Stack {
    fn new(max: usize) -> Stack {
        Stack { items: vec![Mat4::IDENTITY], max }
    }
    pub fn top(&self) -> &Mat4 {
        self.items.last().expect("a matrix stack is never empty")
    }
    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.items.last_mut().expect("a matrix stack is never empty")
    }
    pub fn depth(&self) -> usize {
        self.items.len()
    }
}

#[derive(Clone, Debug)]
pub struct MatrixStacks {
    pub modelview: Stack,
    pub projection: Stack,
    pub texture: [Stack; MAX_TEXTURE_UNITS],
}

impl Default for MatrixStacks {
    fn default() -> Self {
        MatrixStacks {
            modelview: Stack::new(MAX_MODELVIEW_DEPTH),
            projection: Stack::new(MAX_PROJECTION_DEPTH),
            texture: std::array::from_fn(|_| Stack::new(MAX_TEXTURE_DEPTH)),
        }
    }
}

/// glFrustum's matrix (§2.11.2), or `None` for the INVALID_VALUE cases.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Option<Mat4> {
    if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
        return None;
    }
    let m = [
        [2.0 * n / (r - l), 0.0, 0.0, 0.0],
        [0.0, 2.0 * n / (t - b), 0.0, 0.0],
        [(r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0],
        [0.0, 0.0, -2.0 * f * n / (f - n), 0.0],
    ];
    Some(from_cols_f64(m))
}

/// glOrtho's matrix, or `None` for the INVALID_VALUE cases.
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Option<Mat4> {
    if l == r || b == t || n == f {
        return None;
    }
    let m = [
        [2.0 / (r - l), 0.0, 0.0, 0.0],
        [0.0, 2.0 / (t - b), 0.0, 0.0],
        [0.0, 0.0, -2.0 / (f - n), 0.0],
        [-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0],
    ];
    Some(from_cols_f64(m))
}

/// glRotate's matrix: `angle` degrees about (x, y, z), normalized; identity for a zero axis.
pub fn rotate(angle: f32, x: f32, y: f32, z: f32) -> Mat4 {
    let len = (x as f64 * x as f64 + y as f64 * y as f64 + z as f64 * z as f64).sqrt();
    if !(len > 0.0) || !len.is_finite() {
        return Mat4::IDENTITY;
    }
    let (x, y, z) = (x as f64 / len, y as f64 / len, z as f64 / len);
    let a = (angle as f64).to_radians();
    let (s, c) = a.sin_cos();
    let k = 1.0 - c;
    let m = [
        [x * x * k + c, y * x * k + z * s, x * z * k - y * s, 0.0],
        [x * y * k - z * s, y * y * k + c, y * z * k + x * s, 0.0],
        [x * z * k + y * s, y * z * k - x * s, z * z * k + c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    from_cols_f64(m)
}

fn from_cols_f64(m: [[f64; 4]; 4]) -> Mat4 {
    Mat4::from_cols_array_2d(&m.map(|c| c.map(|v| v as f32)))
}

/// The inverse of `m`, or `None` when it is singular or not finite.
pub fn inverse(m: &Mat4) -> Option<Mat4> {
    let d = m.determinant();
    if d == 0.0 || !d.is_finite() {
        return None;
    }
    let inv = m.inverse();
    inv.is_finite().then_some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotate_90_about_z_maps_x_to_y() {
        let v = rotate(90.0, 0.0, 0.0, 2.0) * glam::Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((v.x).abs() < 1e-6 && (v.y - 1.0).abs() < 1e-6);
    }

    #[test]
    fn frustum_rejects_nonpositive_near() {
        assert!(frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0).is_none());
        assert!(frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).is_some());
    }
}
