//! Texture internal formats (§3.8.1, Table 3.15–3.17) and client pixel formats / types
//! (§3.6.4, Tables 3.5–3.8) as glTexImage, glTexSubImage and glGetTexImage accept them.
//!
//! ## Choices (documented, not spec-mandated)
//! - Every image is stored with 8 bits per component (`texture::mod` storage note), and
//!   glGetTexLevelParameter reports what is kept: 8 for each component the base format
//!   has, 0 otherwise, whatever size the internal format asked for (§3.8.1 lets the GL
//!   choose the resolution). Mesa llvmpipe reports its storage sizes instead (probed:
//!   RGB5 → 5/5/5, R3_G3_B2 → 3/3/2, RGB16 → 16, LUMINANCE4 → 8, ALPHA12 → 16).
//! - Depth textures (DEPTH_COMPONENT{,16,24,32}) keep 24, 16, 24 and 32 bits (as llvmpipe
//!   chooses and reports them); their client format is DEPTH_COMPONENT alone, and a depth
//!   internal format with another client format, or the reverse, is INVALID_OPERATION
//!   (§3.8.1). COLOR_INDEX client data is refused with
//!   INVALID_ENUM as well (no pixel maps; Mesa accepts it), and so is BITMAP (§3.8.1
//!   forbids it; Mesa agrees). Packed types take the formats Table 3.8 lists (3-component
//!   types RGB only, as Mesa: BGR + 5_6_5 is INVALID_OPERATION).
//! - The generic compressed formats (COMPRESSED_RGB, …, COMPRESSED_SRGB, …) are accepted
//!   and stored uncompressed, which §3.8.1 allows; TEXTURE_COMPRESSED then reads FALSE.
//! - The SRGB / SLUMINANCE formats (Table 3.17) have the base format of their linear
//!   counterparts; srgb.rs decodes them for sampling.
//! - Any other unknown internalformat is GL_INVALID_VALUE (GL 2.1 §3.8.1, as Mesa).
//! - DEPTH_STENCIL / DEPTH24_STENCIL8 (ARB_framebuffer_object) keep 24 bits of depth and 8
//!   of stencil in each texel; their client data is DEPTH_STENCIL / UNSIGNED_INT_24_8 or
//!   DEPTH_COMPONENT (`check_depth_match`).

use super::BaseFormat;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;

/// The base format of a glTexImage `internalformat`.
pub fn base_format(internal_format: i32) -> GlResult<BaseFormat> {
    use BaseFormat::*;
    let f = internal_format as u32;
    Ok(match f {
        // sRGB (Table 3.17): stored as given, decoded for sampling (srgb.rs).
        gl::SRGB | gl::SRGB8 | gl::COMPRESSED_SRGB => Rgb,
        gl::SRGB_ALPHA | gl::SRGB8_ALPHA8 | gl::COMPRESSED_SRGB_ALPHA => Rgba,
        gl::SLUMINANCE | gl::SLUMINANCE8 | gl::COMPRESSED_SLUMINANCE => Luminance,
        gl::SLUMINANCE_ALPHA | gl::SLUMINANCE8_ALPHA8 | gl::COMPRESSED_SLUMINANCE_ALPHA => LuminanceAlpha,
        1 | gl::LUMINANCE | gl::LUMINANCE4 | gl::LUMINANCE8 | gl::LUMINANCE12 | gl::LUMINANCE16 | gl::COMPRESSED_LUMINANCE => Luminance,
        2 | gl::LUMINANCE_ALPHA
        | gl::LUMINANCE4_ALPHA4
        | gl::LUMINANCE6_ALPHA2
        | gl::LUMINANCE8_ALPHA8
        | gl::LUMINANCE12_ALPHA4
        | gl::LUMINANCE12_ALPHA12
        | gl::LUMINANCE16_ALPHA16
        | gl::COMPRESSED_LUMINANCE_ALPHA => LuminanceAlpha,
        3 | gl::RGB
        | gl::R3_G3_B2
        | gl::RGB4
        | gl::RGB5
        | gl::RGB8
        | gl::RGB10
        | gl::RGB12
        | gl::RGB16
        | gl::COMPRESSED_RGB => Rgb,
        4 | gl::RGBA
        | gl::RGBA2
        | gl::RGBA4
        | gl::RGB5_A1
        | gl::RGBA8
        | gl::RGB10_A2
        | gl::RGBA12
        | gl::RGBA16
        | gl::COMPRESSED_RGBA => Rgba,
        gl::ALPHA | gl::ALPHA4 | gl::ALPHA8 | gl::ALPHA12 | gl::ALPHA16 | gl::COMPRESSED_ALPHA => Alpha,
        gl::INTENSITY | gl::INTENSITY4 | gl::INTENSITY8 | gl::INTENSITY12 | gl::INTENSITY16 | gl::COMPRESSED_INTENSITY => Intensity,
        gl::DEPTH_COMPONENT | gl::DEPTH_COMPONENT16 | gl::DEPTH_COMPONENT24 | gl::DEPTH_COMPONENT32 => Depth,
        // DEPTH_STENCIL (ARB_framebuffer_object, from EXT_packed_depth_stencil): sampled
        // as its depth, so a depth base format whose texels also carry stencil
        // (`texture::has_stencil_of`).
        gl::DEPTH_STENCIL | gl::DEPTH24_STENCIL8 => Depth,
        _ => return Err(ErrorCode::InvalidValue),
    })
}

/// Component resolutions glGetTexLevelParameter reports (what is stored).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Sizes {
    pub red: u32,
    pub green: u32,
    pub blue: u32,
    pub alpha: u32,
    pub luminance: u32,
    pub intensity: u32,
    pub depth: u32,
}

/// The stored component sizes of a level (8 bits each; depth levels their depth bits).
pub fn level_sizes(l: &super::Level) -> Sizes {
    Sizes { depth: l.depth_bits(), ..sizes(l.base) }
}

/// The stored component sizes of a colour base format (8 bits each; see the module note).
pub fn sizes(base: BaseFormat) -> Sizes {
    use BaseFormat::*;
    let z = Sizes::default();
    match base {
        Alpha => Sizes { alpha: 8, ..z },
        Luminance => Sizes { luminance: 8, ..z },
        LuminanceAlpha => Sizes { luminance: 8, alpha: 8, ..z },
        Intensity => Sizes { intensity: 8, ..z },
        Rgb => Sizes { red: 8, green: 8, blue: 8, ..z },
        Rgba => Sizes { red: 8, green: 8, blue: 8, alpha: 8, ..z },
        Depth => z,
    }
}

/// One component of a client pixel group, in the group's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Comp {
    R,
    G,
    B,
    A,
    /// Luminance: copied to R, G and B on unpack; R on pack (§6.1.4).
    L,
    /// A depth component (DEPTH_COMPONENT, depth textures only).
    D,
    /// A stencil index: DEPTH_STENCIL's second component (packed with D in one
    /// UNSIGNED_INT_24_8 element).
    S,
}

/// The components of a client pixel `format` (Table 3.6), or INVALID_ENUM.
pub fn components(format: u32) -> GlResult<&'static [Comp]> {
    use Comp::*;
    Ok(match format {
        gl::RGBA => &[R, G, B, A],
        gl::RGB => &[R, G, B],
        gl::BGRA => &[B, G, R, A],
        gl::BGR => &[B, G, R],
        gl::RED => &[R],
        gl::GREEN => &[G],
        gl::BLUE => &[B],
        gl::ALPHA => &[A],
        gl::LUMINANCE => &[L],
        gl::LUMINANCE_ALPHA => &[L, A],
        gl::DEPTH_COMPONENT => &[D],
        gl::DEPTH_STENCIL => &[D, S],
        _ => return Err(ErrorCode::InvalidEnum),
    })
}

/// A packed pixel type (Table 3.8): component bit sizes in the format's component order;
/// `rev` puts the first component in the least significant bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packed {
    /// Bytes in one packed group (1, 2 or 4).
    pub bytes: usize,
    pub bits: &'static [u32],
    pub rev: bool,
}

impl Packed {
    /// (shift, bit count) of component `i`.
    pub fn field(&self, i: usize) -> (u32, u32) {
        let total = 8 * self.bytes as u32;
        let before: u32 = self.bits[..i].iter().sum();
        let b = self.bits[i];
        if self.rev {
            (before, b)
        } else {
            (total - before - b, b)
        }
    }
}

/// A client component type (Table 3.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixType {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    Packed(Packed),
}

impl PixType {
    /// Bytes of one element (one component, or one whole packed group).
    pub fn size(self) -> usize {
        match self {
            PixType::U8 | PixType::I8 => 1,
            PixType::U16 | PixType::I16 => 2,
            PixType::U32 | PixType::I32 | PixType::F32 => 4,
            PixType::Packed(p) => p.bytes,
        }
    }
}

/// The client type `ty`, or INVALID_ENUM (BITMAP included: not allowed for textures).
pub fn pix_type(ty: u32) -> GlResult<PixType> {
    let p = |bytes, bits, rev| PixType::Packed(Packed { bytes, bits, rev });
    Ok(match ty {
        gl::UNSIGNED_BYTE => PixType::U8,
        gl::BYTE => PixType::I8,
        gl::UNSIGNED_SHORT => PixType::U16,
        gl::SHORT => PixType::I16,
        gl::UNSIGNED_INT => PixType::U32,
        gl::INT => PixType::I32,
        gl::FLOAT => PixType::F32,
        gl::UNSIGNED_BYTE_3_3_2 => p(1, &[3, 3, 2], false),
        gl::UNSIGNED_BYTE_2_3_3_REV => p(1, &[3, 3, 2], true),
        gl::UNSIGNED_SHORT_5_6_5 => p(2, &[5, 6, 5], false),
        gl::UNSIGNED_SHORT_5_6_5_REV => p(2, &[5, 6, 5], true),
        gl::UNSIGNED_SHORT_4_4_4_4 => p(2, &[4, 4, 4, 4], false),
        gl::UNSIGNED_SHORT_4_4_4_4_REV => p(2, &[4, 4, 4, 4], true),
        gl::UNSIGNED_SHORT_5_5_5_1 => p(2, &[5, 5, 5, 1], false),
        gl::UNSIGNED_SHORT_1_5_5_5_REV => p(2, &[5, 5, 5, 1], true),
        gl::UNSIGNED_INT_8_8_8_8 => p(4, &[8, 8, 8, 8], false),
        gl::UNSIGNED_INT_8_8_8_8_REV => p(4, &[8, 8, 8, 8], true),
        gl::UNSIGNED_INT_10_10_10_2 => p(4, &[10, 10, 10, 2], false),
        gl::UNSIGNED_INT_2_10_10_10_REV => p(4, &[10, 10, 10, 2], true),
        gl::UNSIGNED_INT_24_8 => p(4, &[24, 8], false),
        _ => return Err(ErrorCode::InvalidEnum),
    })
}

/// A validated client format/type pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientFormat {
    pub comps: &'static [Comp],
    pub ty: PixType,
}

impl ClientFormat {
    /// DEPTH_COMPONENT or DEPTH_STENCIL data.
    pub fn is_depth(&self) -> bool {
        self.comps.first() == Some(&Comp::D)
    }
    /// DEPTH_STENCIL data (one UNSIGNED_INT_24_8 element per pixel: depth in the top 24
    /// bits, stencil in the low 8).
    pub fn is_depth_stencil(&self) -> bool {
        self.comps == [Comp::D, Comp::S]
    }
    /// Elements per group: the component count, or 1 for a packed type.
    pub fn elements(&self) -> usize {
        match self.ty {
            PixType::Packed(_) => 1,
            _ => self.comps.len(),
        }
    }
}

/// Validate `format` / `ty` for texture images (§3.6.4, §3.8.1): unknown enums (and
/// COLOR_INDEX, STENCIL_INDEX, BITMAP) are INVALID_ENUM; a packed type
/// whose format is not one Table 3.8 lists for it is INVALID_OPERATION. DEPTH_STENCIL
/// takes UNSIGNED_INT_24_8 alone (another type is INVALID_ENUM, and UNSIGNED_INT_24_8
/// with another format INVALID_OPERATION: EXT_packed_depth_stencil, as Mesa).
pub fn client_format(format: u32, ty: u32) -> GlResult<ClientFormat> {
    let comps = components(format)?;
    let t = pix_type(ty)?;
    if format == gl::DEPTH_STENCIL && ty != gl::UNSIGNED_INT_24_8 {
        return Err(ErrorCode::InvalidEnum);
    }
    if let PixType::Packed(p) = t {
        let ok = match p.bits.len() {
            2 => format == gl::DEPTH_STENCIL,
            3 => format == gl::RGB,
            _ => format == gl::RGBA || format == gl::BGRA,
        };
        if !ok {
            return Err(ErrorCode::InvalidOperation);
        }
    }
    Ok(ClientFormat { comps, ty: t })
}

/// §3.8.1: a depth base format takes DEPTH_COMPONENT client data and nothing else takes it
/// (INVALID_OPERATION otherwise; glTexImage, glTexSubImage and glGetTexImage). With
/// EXT_packed_depth_stencil's wording, depth and depth/stencil formats mix freely: a
/// DEPTH_STENCIL level takes DEPTH_COMPONENT data and a DEPTH_COMPONENT level
/// DEPTH_STENCIL data (as Mesa).
pub fn check_depth_match(base: BaseFormat, cf: &ClientFormat) -> GlResult {
    if base.is_depth() == cf.is_depth() {
        Ok(())
    } else {
        Err(ErrorCode::InvalidOperation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn internal_formats() {
        assert_eq!(base_format(3), Ok(BaseFormat::Rgb));
        assert_eq!(base_format(gl::LUMINANCE12_ALPHA4 as i32), Ok(BaseFormat::LuminanceAlpha));
        assert_eq!(base_format(gl::INTENSITY16 as i32), Ok(BaseFormat::Intensity));
        assert_eq!(base_format(gl::R3_G3_B2 as i32), Ok(BaseFormat::Rgb));
        assert_eq!(base_format(gl::RGB10_A2 as i32), Ok(BaseFormat::Rgba));
        assert_eq!(base_format(0), Err(ErrorCode::InvalidValue));
        assert_eq!(base_format(5), Err(ErrorCode::InvalidValue));
        assert_eq!(base_format(gl::BGRA as i32), Err(ErrorCode::InvalidValue));
        assert_eq!(base_format(gl::DEPTH_COMPONENT24 as i32), Ok(BaseFormat::Depth));
        assert_eq!(base_format(gl::DEPTH_COMPONENT as i32), Ok(BaseFormat::Depth));
        assert_eq!(base_format(gl::SRGB8_ALPHA8 as i32), Ok(BaseFormat::Rgba));
        assert_eq!(base_format(gl::COMPRESSED_SRGB as i32), Ok(BaseFormat::Rgb));
        assert_eq!(base_format(gl::SLUMINANCE8 as i32), Ok(BaseFormat::Luminance));
        assert_eq!(base_format(gl::COMPRESSED_SLUMINANCE_ALPHA as i32), Ok(BaseFormat::LuminanceAlpha));
    }

    #[test]
    fn packed_fields() {
        let PixType::Packed(p) = pix_type(gl::UNSIGNED_SHORT_5_6_5).unwrap() else { panic!() };
        assert_eq!((p.field(0), p.field(1), p.field(2)), ((11, 5), (5, 6), (0, 5)));
        let PixType::Packed(p) = pix_type(gl::UNSIGNED_SHORT_1_5_5_5_REV).unwrap() else { panic!() };
        assert_eq!((p.field(0), p.field(3)), ((0, 5), (15, 1)));
        let PixType::Packed(p) = pix_type(gl::UNSIGNED_BYTE_2_3_3_REV).unwrap() else { panic!() };
        assert_eq!((p.field(0), p.field(2)), ((0, 3), (6, 2)));
    }

    #[test]
    fn format_type_pairs() {
        assert!(client_format(gl::RGB, gl::UNSIGNED_SHORT_5_6_5).is_ok());
        assert_eq!(client_format(gl::BGR, gl::UNSIGNED_SHORT_5_6_5), Err(ErrorCode::InvalidOperation));
        assert_eq!(client_format(gl::RGBA, gl::UNSIGNED_BYTE_3_3_2), Err(ErrorCode::InvalidOperation));
        assert_eq!(client_format(gl::RGB, gl::UNSIGNED_INT_8_8_8_8), Err(ErrorCode::InvalidOperation));
        assert!(client_format(gl::BGRA, gl::UNSIGNED_INT_2_10_10_10_REV).is_ok());
        assert_eq!(client_format(gl::RGBA, gl::BITMAP), Err(ErrorCode::InvalidEnum));
        assert_eq!(client_format(gl::COLOR_INDEX, gl::UNSIGNED_BYTE), Err(ErrorCode::InvalidEnum));
        assert!(client_format(gl::DEPTH_COMPONENT, gl::FLOAT).is_ok_and(|c| c.is_depth()));
        assert_eq!(client_format(gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT_5_6_5), Err(ErrorCode::InvalidOperation), "as Mesa");
        assert_eq!(client_format(gl::DEPTH_COMPONENT, gl::BITMAP), Err(ErrorCode::InvalidEnum), "as Mesa");
        let rgba = client_format(gl::RGBA, gl::FLOAT).unwrap();
        let depth = client_format(gl::DEPTH_COMPONENT, gl::FLOAT).unwrap();
        assert_eq!(check_depth_match(BaseFormat::Rgba, &depth), Err(ErrorCode::InvalidOperation));
        assert_eq!(check_depth_match(BaseFormat::Depth, &rgba), Err(ErrorCode::InvalidOperation));
        assert_eq!(check_depth_match(BaseFormat::Depth, &depth), Ok(()));
        // DEPTH_STENCIL (probed on llvmpipe: the same errors).
        let ds = client_format(gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8).unwrap();
        assert!(ds.is_depth() && ds.is_depth_stencil() && !depth.is_depth_stencil());
        assert_eq!(ds.elements(), 1);
        assert_eq!(check_depth_match(BaseFormat::Depth, &ds), Ok(()));
        assert_eq!(check_depth_match(BaseFormat::Rgba, &ds), Err(ErrorCode::InvalidOperation));
        assert_eq!(client_format(gl::DEPTH_STENCIL, gl::UNSIGNED_INT), Err(ErrorCode::InvalidEnum));
        assert_eq!(client_format(gl::DEPTH_STENCIL, gl::FLOAT), Err(ErrorCode::InvalidEnum));
        assert_eq!(client_format(gl::RGBA, gl::UNSIGNED_INT_24_8), Err(ErrorCode::InvalidOperation));
        assert_eq!(client_format(gl::DEPTH_COMPONENT, gl::UNSIGNED_INT_24_8), Err(ErrorCode::InvalidOperation));
        assert_eq!(base_format(gl::DEPTH24_STENCIL8 as i32), Ok(BaseFormat::Depth));
        assert_eq!(base_format(gl::DEPTH_STENCIL as i32), Ok(BaseFormat::Depth));
    }
}
