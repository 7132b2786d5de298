//! Core tests through the safe Rust API: GL errors, state queries, display lists, and
//! pictures that need no reference (exact coverage rules). Conformance against Mesa lives in
//! the rig crate (rig/tests).

mod buffers;
mod c_abi;
mod depth_stencil_textures;
mod depth_textures;
mod draw_buffers;
mod errors;
mod external;
mod gl14;
mod framebuffer_drawing;
mod framebuffers;
mod lists;
mod multisample;
mod occlusion;
mod points;
mod srgb;
mod queries;
mod texenv;
mod texgen;
mod textures;
mod typed;
mod texturing;

use glemu::{Cmd, Context, ContextConfig};

pub fn ctx(w: u32, h: u32) -> Context {
    Context::new(ContextConfig::default(), w, h)
}

/// Run commands, then return the error flag (and clear it).
pub fn run(c: &mut Context, cmds: &[Cmd]) -> u32 {
    for cmd in cmds {
        c.submit(cmd.clone());
    }
    c.get_error()
}
