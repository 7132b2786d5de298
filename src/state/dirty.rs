//! Which state changed since the last draw, one bit per attribute group (the groups of
//! glPushAttrib, Table 6.*, with the matrix stacks and the framebuffer binding apart).
//!
//! The handler that writes a piece of state marks its group (`Context::touch`), when the
//! value changed; [`crate::derived`] rebuilds each derived piece only when a group it reads
//! is marked (`derived::TNL_READS`, `derived::FRAGMENT_READS`). A group a derived piece
//! reads but does not list would leave it stale: `derived/tests.rs` renders random state
//! sequences with and without the partial rebuild and compares every pixel.

use crate::gl_enums as gl;

/// A set of attribute groups.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dirty(u32);

impl Dirty {
    /// Nothing changed.
    pub const NONE: Dirty = Dirty(0);
    /// The modelview, projection and texture matrix stacks.
    pub const MATRICES: Dirty = Dirty(1 << 0);
    /// GL_TRANSFORM_BIT's clip planes, NORMALIZE and RESCALE_NORMAL.
    pub const TRANSFORM: Dirty = Dirty(1 << 1);
    /// GL_VIEWPORT_BIT: viewport and depth range.
    pub const VIEWPORT: Dirty = Dirty(1 << 2);
    /// GL_LIGHTING_BIT: lights, materials, light model, colour material, shade model.
    pub const LIGHTING: Dirty = Dirty(1 << 3);
    /// GL_TEXTURE_BIT and the texture objects: unit enables, bindings, environments,
    /// texgen, images and parameters.
    pub const TEXTURE: Dirty = Dirty(1 << 4);
    /// GL_FOG_BIT (COLOR_SUM included).
    pub const FOG: Dirty = Dirty(1 << 5);
    /// GL_COLOR_BUFFER_BIT: alpha test, blending, colour mask, draw buffers, dither.
    pub const COLOR_BUFFER: Dirty = Dirty(1 << 6);
    /// GL_DEPTH_BUFFER_BIT.
    pub const DEPTH_BUFFER: Dirty = Dirty(1 << 7);
    /// GL_STENCIL_BUFFER_BIT.
    pub const STENCIL_BUFFER: Dirty = Dirty(1 << 8);
    /// GL_SCISSOR_BIT.
    pub const SCISSOR: Dirty = Dirty(1 << 9);
    /// GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT and GL_MULTISAMPLE_BIT: read by the
    /// rasterizer at draw time, nothing derived from them.
    pub const RASTER: Dirty = Dirty(1 << 10);
    /// The bound framebuffer, its attachments, size and colour format.
    pub const FRAMEBUFFER: Dirty = Dirty(1 << 11);
    /// The active occlusion query (its counter lives in the fragment path).
    pub const QUERY: Dirty = Dirty(1 << 12);
    /// Every group (a new context, glPopAttrib).
    pub const ALL: Dirty = Dirty((1 << 13) - 1);

    /// Both sets' groups (usable in constants).
    pub const fn union(self, other: Dirty) -> Dirty {
        Dirty(self.0 | other.0)
    }

    /// Whether any group of `other` is in the set.
    pub fn any(self, other: Dirty) -> bool {
        self.0 & other.0 != 0
    }

    /// Whether the set is empty.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The group a glEnable capability belongs to (Table 6.*'s attribute column).
    pub fn of_cap(cap: u32) -> Dirty {
        match cap {
            gl::ALPHA_TEST | gl::BLEND | gl::DITHER | gl::COLOR_LOGIC_OP | gl::INDEX_LOGIC_OP => Dirty::COLOR_BUFFER,
            c if (gl::CLIP_PLANE0..gl::CLIP_PLANE0 + 6).contains(&c) => Dirty::TRANSFORM,
            gl::NORMALIZE | gl::RESCALE_NORMAL => Dirty::TRANSFORM,
            c if (gl::LIGHT0..gl::LIGHT0 + 8).contains(&c) => Dirty::LIGHTING,
            gl::LIGHTING | gl::COLOR_MATERIAL => Dirty::LIGHTING,
            gl::FOG | gl::COLOR_SUM => Dirty::FOG,
            gl::DEPTH_TEST => Dirty::DEPTH_BUFFER,
            gl::STENCIL_TEST => Dirty::STENCIL_BUFFER,
            gl::SCISSOR_TEST => Dirty::SCISSOR,
            gl::CULL_FACE
            | gl::LINE_STIPPLE
            | gl::POLYGON_OFFSET_FILL
            | gl::POLYGON_OFFSET_LINE
            | gl::POLYGON_OFFSET_POINT
            | gl::POINT_SPRITE
            | gl::VERTEX_PROGRAM_POINT_SIZE
            | gl::MULTISAMPLE
            | gl::SAMPLE_ALPHA_TO_COVERAGE
            | gl::SAMPLE_ALPHA_TO_ONE
            | gl::SAMPLE_COVERAGE => Dirty::RASTER,
            gl::TEXTURE_1D
            | gl::TEXTURE_2D
            | gl::TEXTURE_CUBE_MAP
            | gl::TEXTURE_CUBE_MAP_SEAMLESS
            | gl::TEXTURE_GEN_S
            | gl::TEXTURE_GEN_T
            | gl::TEXTURE_GEN_R
            | gl::TEXTURE_GEN_Q => Dirty::TEXTURE,
            // AUTO_NORMAL (evaluators) and anything added later: everything, to be safe.
            _ => Dirty::ALL,
        }
    }
}

impl std::ops::BitOr for Dirty {
    type Output = Dirty;
    fn bitor(self, o: Dirty) -> Dirty {
        Dirty(self.0 | o.0)
    }
}

impl std::ops::BitOrAssign for Dirty {
    fn bitor_assign(&mut self, o: Dirty) {
        self.0 |= o.0;
    }
}
