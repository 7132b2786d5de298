//! Derived state: values computed from GL state when it changes, never stored in it.
//! Rebuilt by [`Context::validate`] before a draw, each piece only when an attribute group
//! it reads changed (`state/dirty.rs`): the prepared per-vertex stages, the fragment path,
//! the varyings to interpolate, the viewport transform and the rectangle fragments may
//! land in.

use crate::context::Context;
use crate::draw::DrawScratch;
use crate::fragment::deferred::Queue;
use crate::fragment::{FragmentInputs, FragmentPath};
use crate::raster::{var, ClipRect};
use crate::state::dirty::Dirty;
use crate::state::lighting::{ColorControl, ShadeModel};
use crate::tnl::transform::TnlSetup;

#[derive(Default)]
pub struct Derived {
    pub tnl: Option<TnlSetup>,
    pub fragment: Option<FragmentPath>,
    /// Varyings the rasterizer interpolates (a prefix of the `raster::var` layout).
    pub n_var: usize,
    pub n_tex_units: usize,
    /// Bit u: texture unit u textures (its coordinates are computed and interpolated).
    pub tex_mask: u8,
    pub clip_rect: ClipRect,
    /// Bit i set when user clip plane i is enabled.
    pub user_clip_mask: u8,
    /// Window = ndc · scale + offset (x, y, z).
    pub vp_scale: [f32; 3],
    pub vp_offset: [f32; 3],
    pub flat: bool,
    pub two_side: bool,
    /// While one sample of a multisample framebuffer is drawn (`draw::for_each_sample`):
    /// how far vertices are moved (already in `vp_offset`), and whether lines and points
    /// are the multisample rectangles and squares (GL_MULTISAMPLE enabled). Zero and false
    /// otherwise.
    pub sample_shift: [f32; 2],
    pub sample_shapes: bool,
    /// Draw-time scratch buffers (not derived state; kept here to be reused).
    pub scratch: DrawScratch,
    /// Spans waiting to be rendered (`fragment::deferred`); not derived state either.
    pub queue: Queue,
    /// How often each piece was rebuilt (the tests check what a change rebuilds).
    pub rebuilds: Rebuilds,
}

/// Counts of [`Context::validate`]'s rebuilds, per derived piece.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Rebuilds {
    pub tnl: u64,
    pub fragment: u64,
}

impl Default for ClipRect {
    fn default() -> Self {
        ClipRect { x0: 0, y0: 0, x1: 0, y1: 0 }
    }
}

/// The groups [`TnlSetup`] is built from (besides the matrices: clip planes, normal
/// handling, lighting, texgen and the texture units it computes, the fog coordinate source).
pub const TNL_READS: Dirty = Dirty::MATRICES
    .union(Dirty::TRANSFORM)
    .union(Dirty::LIGHTING)
    .union(Dirty::TEXTURE)
    .union(Dirty::FOG);

/// The groups [`FragmentPath`] is built from: the per-fragment operations after the
/// scissor test (which is the clip rectangle's), the texture units it samples, the colour
/// sum (lighting's colour control), the framebuffer it writes and the occlusion query it
/// counts for. Not the matrices, viewport, clip planes or the rasterizer's point, line and
/// polygon state (its constructor is not given them).
pub const FRAGMENT_READS: Dirty = Dirty::LIGHTING
    .union(Dirty::TEXTURE)
    .union(Dirty::FOG)
    .union(Dirty::COLOR_BUFFER)
    .union(Dirty::DEPTH_BUFFER)
    .union(Dirty::STENCIL_BUFFER)
    .union(Dirty::FRAMEBUFFER)
    .union(Dirty::QUERY);

impl Context {
    /// Rebuild the derived state that reads a group changed since the last draw: the
    /// per-vertex setup for [`TNL_READS`], the fragment path for [`FRAGMENT_READS`], the
    /// cheap rest (viewport transform, clip rectangle, varyings) for any change.
    pub(crate) fn validate(&mut self) {
        let dirty = if self.full_rebuild { Dirty::ALL } else { self.dirty };
        if dirty.is_empty() {
            return;
        }
        self.dirty = Dirty::NONE;
        let st = &self.st;
        let d = &mut self.derived;
        let rebuild_tnl = dirty.any(TNL_READS) || d.tnl.is_none();
        let rebuild_fragment = dirty.any(FRAGMENT_READS) || d.fragment.is_none();
        let separate = st.enables.lighting && st.lighting.model.color_control == ColorControl::SeparateSpecular;
        // §3.9: with lighting the sum always applies (its secondary colour is zero unless
        // SEPARATE_SPECULAR_COLOR); without, when COLOR_SUM is enabled.
        let color_sum = separate || (!st.enables.lighting && st.enables.color_sum);
        if rebuild_tnl || rebuild_fragment {
            // Texture coordinates are computed only for the units that texture.
            let (tex, tex_mask) = crate::texture::units::resolve(st, &self.textures);
            d.tex_mask = tex_mask;
            if rebuild_fragment {
                let count = self.queries.active().map(|(_, c)| c.clone());
                let inputs = FragmentInputs { color_sum, tex, count };
                d.fragment = Some(FragmentPath::new(st, &self.fb, &inputs));
                d.rebuilds.fragment += 1;
            }
        }
        if rebuild_tnl {
            let tex_matrices = std::array::from_fn(|u| *self.mats.texture[u].top());
            d.tnl = Some(TnlSetup::new(st, self.mats.modelview.top(), self.mats.projection.top(), &tex_matrices, d.tex_mask));
            d.rebuilds.tnl += 1;
        }
        d.user_clip_mask = st
            .enables
            .clip_plane
            .iter()
            .enumerate()
            .fold(0u8, |m, (i, &on)| if on { m | 1 << i } else { m });
        let v = &st.viewport;
        let (n, f) = (v.near as f32, v.far as f32);
        d.vp_scale = [v.w as f32 / 2.0, v.h as f32 / 2.0, (f - n) / 2.0];
        d.vp_offset = [v.x as f32 + v.w as f32 / 2.0, v.y as f32 + v.h as f32 / 2.0, (n + f) / 2.0];
        d.flat = st.lighting.shade_model == ShadeModel::Flat;
        d.two_side = st.enables.lighting && st.lighting.model.two_side;
        // Varyings up to the highest unit that textures.
        d.n_tex_units = (u8::BITS - d.tex_mask.leading_zeros()) as usize;
        d.n_var = if d.n_tex_units > 0 {
            var::TEX + 4 * d.n_tex_units
        } else if st.enables.fog {
            var::FOG + 1
        } else if color_sum {
            var::SPEC + 4
        } else {
            var::COLOR + 4
        };
        let fb = ClipRect { x0: 0, y0: 0, x1: self.fb.width() as i32, y1: self.fb.height() as i32 };
        d.clip_rect = if st.enables.scissor_test { fb.intersect(&st.scissor.rect()) } else { fb };
    }
}

#[cfg(test)]
mod tests;
