//! The stencil test and stencil buffer updates (§4.1.5, EXT_stencil_wrap), for 1–8 bit
//! stencil buffers. The face (front/back state) is chosen per primitive from its facing.

use crate::state::fragment::{CompareFunc, StencilFace, StencilOp};

/// One face's stencil state, masked to the buffer's bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilK {
    pub func: CompareFunc,
    /// Reference, clamped to [0, max].
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    pub sfail: StencilOp,
    pub dpfail: StencilOp,
    pub dppass: StencilOp,
    /// 2^bits − 1.
    pub max: u8,
}

impl StencilK {
    pub fn new(f: &StencilFace, max: u8) -> StencilK {
        StencilK {
            func: f.func,
            reference: f.reference.clamp(0, max as i32) as u8,
            value_mask: f.value_mask as u8 & max,
            write_mask: f.write_mask as u8 & max,
            sfail: f.sfail,
            dpfail: f.dpfail,
            dppass: f.dppass,
            max,
        }
    }

    /// The stencil test: (ref & mask) FUNC (stored & mask).
    #[inline(always)]
    pub fn test(&self, stored: u8) -> bool {
        self.func.test(self.reference & self.value_mask, stored & self.value_mask)
    }

    /// The stored value after `op`, honouring the write mask.
    #[inline(always)]
    pub fn update(&self, op: StencilOp, s: u8) -> u8 {
        let max = self.max;
        let v = match op {
            StencilOp::Keep => return s,
            StencilOp::Zero => 0,
            StencilOp::Replace => self.reference,
            StencilOp::Incr => {
                if s < max {
                    s + 1
                } else {
                    max
                }
            }
            StencilOp::Decr => s.saturating_sub(1),
            StencilOp::Invert => !s & max,
            StencilOp::IncrWrap => s.wrapping_add(1) & max,
            StencilOp::DecrWrap => s.wrapping_sub(1) & max,
        };
        (s & !self.write_mask) | (v & self.write_mask)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn face(op: StencilOp, reference: i32, write_mask: u32) -> StencilK {
        StencilK::new(
            &StencilFace { reference, write_mask, sfail: op, dpfail: op, dppass: op, ..Default::default() },
            255,
        )
    }

    #[test]
    fn every_op_by_hand() {
        use StencilOp::*;
        let cases: [(StencilOp, u8, u8); 16] = [
            (Keep, 7, 7),
            (Zero, 7, 0),
            (Replace, 7, 42),
            (Incr, 7, 8),
            (Incr, 255, 255),
            (Decr, 7, 6),
            (Decr, 0, 0),
            (Invert, 0b1010_0101, 0b0101_1010),
            (IncrWrap, 255, 0),
            (IncrWrap, 3, 4),
            (DecrWrap, 0, 255),
            (DecrWrap, 3, 2),
            (Invert, 0, 255),
            (Replace, 0, 42),
            (Zero, 0, 0),
            (Keep, 255, 255),
        ];
        for (op, s, want) in cases {
            assert_eq!(face(op, 42, !0).update(op, s), want, "{op:?} on {s}");
        }
    }

    #[test]
    fn write_mask_and_narrow_buffers() {
        // Write mask 0x0F: only the low nibble changes.
        assert_eq!(face(StencilOp::Replace, 0xAB, 0x0F).update(StencilOp::Replace, 0x50), 0x5B);
        // A 3-bit buffer wraps at 7 and clamps the reference.
        let k = StencilK::new(&StencilFace { reference: 100, ..Default::default() }, 7);
        assert_eq!(k.reference, 7);
        assert_eq!(k.update(StencilOp::IncrWrap, 7), 0);
        assert_eq!(k.update(StencilOp::DecrWrap, 0), 7);
        assert_eq!(k.update(StencilOp::Invert, 5), 2);
        assert_eq!(k.update(StencilOp::Incr, 7), 7);
    }

    #[test]
    fn test_uses_value_mask() {
        let k = StencilK::new(
            &StencilFace { func: CompareFunc::Equal, reference: 0x13, value_mask: 0x0F, ..Default::default() },
            255,
        );
        assert!(k.test(0x23), "0x13 & 0xF == 0x23 & 0xF");
        assert!(!k.test(0x24));
        let less = StencilK::new(&StencilFace { func: CompareFunc::Less, reference: 5, ..Default::default() }, 255);
        assert!(less.test(6) && !less.test(5), "ref < stored");
    }
}

// ----- the stencil stage (the stencil test, the depth test, the stencil update)

use super::depth::frag_depth;
use crate::fragment::stages::{Chunk, Rows};
use crate::fragment::Consts;
use crate::raster::Planes;
use crate::simd::Isa;

/// Stencil test, then the depth test if enabled, then the stencil update (§4.1.5–4.1.6).
/// Runtime stencil state (the face is chosen per span): the stencil path is the general one.
#[allow(clippy::too_many_arguments)]
pub(crate) fn stencil_depth(_: Isa, k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], s: &mut [u8], face: usize) -> bool {
    stencil_depth_body(k, p, r, c, d, s, face);
    c.any_alive()
}

pub(crate) fn stencil_depth_body(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], s: &mut [u8], face: usize) {
    let Some(faces) = &k.stencil else { return };
    let sk = &faces[face];
    match k.depth {
        Some(dk) => {
            for i in 0..c.n {
                if c.alive[i] {
                    if !sk.test(s[i]) {
                        s[i] = sk.update(sk.sfail, s[i]);
                        c.alive[i] = false;
                        continue;
                    }
                    let z = frag_depth(p, r, c.xc(i), dk.max);
                    if super::depth::test_one(dk.func, dk.write, true, z, &mut d[i]) {
                        s[i] = sk.update(sk.dppass, s[i]);
                    } else {
                        s[i] = sk.update(sk.dpfail, s[i]);
                        c.alive[i] = false;
                    }
                }
            }
        }
        None => {
            for i in 0..c.n {
                if c.alive[i] {
                    if sk.test(s[i]) {
                        s[i] = sk.update(sk.dppass, s[i]);
                    } else {
                        s[i] = sk.update(sk.sfail, s[i]);
                        c.alive[i] = false;
                    }
                }
            }
        }
    }
}
