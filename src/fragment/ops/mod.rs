//! The per-fragment operations, one file each, in the spec's order: fog (§3.10), the alpha
//! test (§4.1.4), the stencil test (§4.1.5), the depth test (§4.1.6), blending and the
//! colour write (§4.1.8, §4.2.2). Each holds its rule and its specialised stage instances;
//! texturing (§3.8.13) is fragment/texturing.rs, and which instances run for a state is
//! fragment/stages/select.rs.

pub mod alpha;
pub mod blend;
pub mod depth;
pub mod fog;
pub mod stencil;
pub mod write;
