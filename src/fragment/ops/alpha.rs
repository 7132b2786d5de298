//! The alpha test (§4.1.4): a fragment survives when its alpha compares true against the
//! reference with the function of glAlphaFunc (`CompareFunc::test`); one instance per
//! function.

use crate::fragment::stages::Chunk;
use crate::fragment::Consts;
use crate::state::fragment::CompareFunc;

pub(crate) fn alpha<const F: u8>(k: &Consts, c: &mut Chunk) {
    let f = CompareFunc::from_u8(F);
    let reference = k.alpha.map_or(0.0, |a| a.1);
    let n = c.len();
    for i in 0..n {
        c.alive[i] &= f.test(c.rgba[3][i], reference);
    }
}
