//! STUB: the fragment helper replaces this file.

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FbConfig {
    pub depth_bits: u32,
    pub stencil_bits: u32,
    pub accum_bits: u32,
}

pub struct Framebuffer {
    w: u32,
    h: u32,
}

impl Framebuffer {
    pub fn new(w: u32, h: u32, _c: FbConfig) -> Framebuffer {
        Framebuffer { w, h }
    }
    pub fn width(&self) -> u32 {
        self.w
    }
    pub fn height(&self) -> u32 {
        self.h
    }
    pub fn resize(&mut self, w: u32, h: u32) {
        self.w = w;
        self.h = h;
    }
}
