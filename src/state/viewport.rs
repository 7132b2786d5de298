//! GL_VIEWPORT_BIT (§2.11.1).

#[derive(Clone, Debug, PartialEq)]
pub struct ViewportState {
    pub x: i32,
    pub y: i32,
    pub w: i32,
    pub h: i32,
    pub near: f64,
    pub far: f64,
}

impl Default for ViewportState {
    fn default() -> Self {
        // The viewport is set to the window size at the first MakeCurrent.
        ViewportState { x: 0, y: 0, w: 0, h: 0, near: 0.0, far: 1.0 }
    }
}
