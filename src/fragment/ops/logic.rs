//! The logical operation (§4.1.10, Table 4.3): with COLOR_LOGIC_OP enabled, the fragment's
//! colour and the buffer's are combined bit by bit by one of sixteen operations instead of
//! being blended (blending is off while it is enabled, §4.1.8).
//!
//! Each operation is its truth table ([`LogicOp::masks`]): four masks, all ones or zero, so
//! one branch-free expression computes every operation and the write loop vectorises.
//! RGBA8 buffers: the operands are the colour as the buffer stores it — the fragment colour
//! in unorm8, quantised to the buffer's format first (an RGB565 buffer holds its 5- and 6-bit
//! values bit-replicated in 8, which bitwise operations keep), and the stored pixel. 16-bit
//! buffers: the unorm16 values. Float buffers: no effect (a GL 3.0 rule, §4.1.10 there; GL
//! 2.1 has no float buffers), and blending stays off.
//!
//! COPY is the plain write, so `Consts` keeps no logic op for it and the fast paths apply.

pub use crate::state::fragment::LogicOp;

/// `s OP d`, bit for bit, for the operation whose masks are `m`.
#[inline(always)]
pub fn apply(m: &[u32; 4], s: u32, d: u32) -> u32 {
    (m[0] & s & d) | (m[1] & s & !d) | (m[2] & !s & d) | (m[3] & !s & !d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl_enums as gl;

    /// Table 4.3, operation by operation, over every pair of bits.
    #[test]
    fn every_operation_is_table_4_3() {
        type Rule = fn(bool, bool) -> bool;
        let table: [(u32, Rule); 16] = [
            (gl::CLEAR, |_, _| false),
            (gl::AND, |s, d| s & d),
            (gl::AND_REVERSE, |s, d| s & !d),
            (gl::COPY, |s, _| s),
            (gl::AND_INVERTED, |s, d| !s & d),
            (gl::NOOP, |_, d| d),
            (gl::XOR, |s, d| s ^ d),
            (gl::OR, |s, d| s | d),
            (gl::NOR, |s, d| !(s | d)),
            (gl::EQUIV, |s, d| !(s ^ d)),
            (gl::INVERT, |_, d| !d),
            (gl::OR_REVERSE, |s, d| s | !d),
            (gl::COPY_INVERTED, |s, _| !s),
            (gl::OR_INVERTED, |s, d| !s | d),
            (gl::NAND, |s, d| !(s & d)),
            (gl::SET, |_, _| true),
        ];
        for (e, f) in table {
            let op = LogicOp::from_gl(e).unwrap();
            assert_eq!(op.to_gl(), e);
            let m = op.masks();
            // s = 0b1100, d = 0b1010: the four low bits are the four (s, d) pairs.
            let got = apply(&m, 0b1100, 0b1010) & 0b1111;
            let want = (0..4).fold(0, |acc, b| acc | (f(0b1100 >> b & 1 != 0, 0b1010 >> b & 1 != 0) as u32) << b);
            assert_eq!(got, want, "{e:#x}");
            let (s, d) = (0x1234_5678u32, 0x9abc_def0u32);
            for nib in 0..8 {
                let (sn, dn) = (s >> (4 * nib) & 0xF, d >> (4 * nib) & 0xF);
                assert_eq!(apply(&m, s, d) >> (4 * nib) & 0xF, apply(&m, sn, dn) & 0xF, "{e:#x}: bit for bit");
            }
        }
        assert_eq!(LogicOp::from_gl(gl::CLEAR - 1), None);
        assert_eq!(LogicOp::from_gl(gl::SET + 1), None);
    }
}
