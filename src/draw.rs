//! Primitive assembly and the path from a vertex batch to fragments:
//! tnl → assemble primitives → clip → divide + viewport → facing/cull → rasterize.

use crate::context::Context;
use crate::vertex::{Primitive, VertexIn};

impl Context {
    /// Draw one batch of vertices of one primitive type.
    pub(crate) fn draw_batch(&mut self, _prim: Primitive, _verts: &[VertexIn]) {
        self.validate();
    }
}
