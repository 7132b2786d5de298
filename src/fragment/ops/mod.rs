//! The per-fragment operations, one file each, in the spec's order: fog (§3.10), the alpha
//! test (§4.1.4), the stencil test (§4.1.5), the depth test (§4.1.6), blending (§4.1.8),
//! the logical operation (§4.1.10) and the colour write (§4.2.2), with the texture environment (§3.8.13) that comes before
//! them. Each holds its rule and its specialised stage instances; texture coordinates and
//! sampling are fragment/texturing.rs, and which instances run for a state is
//! fragment/stages/select.rs.

pub mod alpha;
pub mod blend;
pub mod depth;
pub mod fog;
pub mod logic;
pub mod stencil;
pub mod texenv;
pub mod write;
