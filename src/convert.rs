//! Integer ↔ float conversions of Table 2.9 (§2.1.2): how glColor3ub, glNormal3s, glLightiv
//! colours and friends map integers to [0, 1] or [-1, 1].

/// GLubyte c → c / 255.
pub fn ubyte_to_float(c: u8) -> f32 {
    c as f32 / 255.0
}
/// GLbyte c → (2c + 1) / 255.
pub fn byte_to_float(c: i8) -> f32 {
    (2.0 * c as f32 + 1.0) / 255.0
}
/// GLushort c → c / 65535.
pub fn ushort_to_float(c: u16) -> f32 {
    c as f32 / 65535.0
}
/// GLshort c → (2c + 1) / 65535.
pub fn short_to_float(c: i16) -> f32 {
    (2.0 * c as f32 + 1.0) / 65535.0
}
/// GLuint c → c / (2³² − 1).
pub fn uint_to_float(c: u32) -> f32 {
    (c as f64 / 4294967295.0) as f32
}
/// GLint c → (2c + 1) / (2³² − 1).
pub fn int_to_float(c: i32) -> f32 {
    ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn table_2_9_endpoints() {
        assert_eq!(ubyte_to_float(255), 1.0);
        assert_eq!(byte_to_float(127), 1.0);
        assert_eq!(byte_to_float(-128), -1.0);
        assert_eq!(int_to_float(i32::MAX), 1.0);
        assert_eq!(int_to_float(i32::MIN), -1.0);
        assert_eq!(short_to_float(i16::MIN), -1.0);
    }
}
