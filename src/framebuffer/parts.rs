//! A framebuffer assembled from separate images (a framebuffer object's attachments,
//! `api/framebuffers.rs`) and taken apart again: the pixels move, nothing is copied.

use super::{ColorFormat, Framebuffer};

/// The images of a framebuffer object's attachments, each `width × height` values or empty
/// when there is no such attachment (no colour attachment still gets a colour vector: it
/// is never written, the draw buffer being NONE, and is dropped when taken apart).
#[derive(Debug, Default)]
pub struct Parts {
    pub width: u32,
    pub height: u32,
    pub format: ColorFormat,
    pub color: Vec<u32>,
    /// 0 without a depth image.
    pub depth_bits: u32,
    pub depth: Vec<u32>,
    /// 0 without a stencil image.
    pub stencil_bits: u32,
    pub stencil: Vec<u8>,
}

impl Framebuffer {
    /// A framebuffer without accumulation buffer over `p`'s images (the colour is quantised
    /// to `p.format` already).
    pub fn from_parts(p: Parts) -> Framebuffer {
        let n = p.width as usize * p.height as usize;
        let color = if p.color.len() == n {
            p.color
        } else {
            vec![0; n]
        };
        Framebuffer {
            w: p.width,
            h: p.height,
            format: p.format,
            depth_bits: if p.depth.len() == n { p.depth_bits } else { 0 },
            stencil_bits: if p.stencil.len() == n {
                p.stencil_bits
            } else {
                0
            },
            accum_bits: 0,
            color: color.into(),
            wide: Vec::new(),
            color_clamp: false,
            depth: if p.depth.len() == n {
                p.depth
            } else {
                Vec::new()
            },
            stencil: if p.stencil.len() == n {
                p.stencil
            } else {
                Vec::new()
            },
            accum: None,
        }
    }

    /// Take the images back out (the inverse of [`Framebuffer::from_parts`]).
    pub fn into_parts(self) -> Parts {
        Parts {
            width: self.w,
            height: self.h,
            format: self.format,
            color: match self.color {
                super::ColorStore::Own(v) => v,
                c => c.to_vec(),
            },
            depth_bits: self.depth_bits,
            depth: self.depth,
            stencil_bits: self.stencil_bits,
            stencil: self.stencil,
        }
    }
}
