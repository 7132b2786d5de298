//! Fragment-operation state groups. STUB: the fragment helper replaces this file.

#[derive(Clone, Debug, Default)]
pub struct DepthState {}
#[derive(Clone, Debug, Default)]
pub struct StencilState {}
#[derive(Clone, Debug, Default)]
pub struct ColorBufferState {}
#[derive(Clone, Debug, Default)]
pub struct FogState {}
#[derive(Clone, Debug, Default)]
pub struct ScissorState {}
impl ScissorState {
    pub fn set_box(&mut self, _x: i32, _y: i32, _w: i32, _h: i32) {}
}
#[derive(Clone, Debug, Default)]
pub struct PixelStoreState {}
impl ColorBufferState {
    pub fn set_draw_buffer(&mut self, _b: u32) {}
    pub fn set_read_buffer(&mut self, _b: u32) {}
}
