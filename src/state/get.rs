//! Values returned by state queries, and the conversions of §6.1.2 between the
//! types glGet{Boolean,Integer,Float,Double}v ask for.

/// How a queried value converts to the type asked for (§6.1.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Booleans: nonzero is TRUE.
    Bool,
    /// Integers and enums: floats asked of them are exact.
    Int,
    /// Floating-point state: GetIntegerv rounds to the nearest integer.
    Float,
    /// Colours and normals in [-1, 1]: GetIntegerv maps linearly to the full integer range.
    Color,
}

/// One queried state value of up to 16 components (a matrix is the largest).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Got {
    pub kind: Kind,
    pub n: usize,
    pub v: [f64; 16],
}

impl Got {
    fn new(kind: Kind, vals: &[f64]) -> Got {
        let mut v = [0.0; 16];
        let n = vals.len().min(16);
        v[..n].copy_from_slice(&vals[..n]);
        Got { kind, n, v }
    }
    pub fn bool(b: bool) -> Got {
        Got::new(Kind::Bool, &[b as u8 as f64])
    }
    pub fn bools(b: &[bool]) -> Got {
        let mut v = [0.0; 16];
        for (d, s) in v.iter_mut().zip(b) {
            *d = *s as u8 as f64;
        }
        Got { kind: Kind::Bool, n: b.len().min(16), v }
    }
    pub fn int(i: i64) -> Got {
        Got::new(Kind::Int, &[i as f64])
    }
    pub fn ints(i: &[i64]) -> Got {
        let mut v = [0.0; 16];
        for (d, s) in v.iter_mut().zip(i) {
            *d = *s as f64;
        }
        Got { kind: Kind::Int, n: i.len().min(16), v }
    }
    pub fn enum_(e: u32) -> Got {
        Got::new(Kind::Int, &[e as f64])
    }
    pub fn float(f: f32) -> Got {
        Got::new(Kind::Float, &[f as f64])
    }
    pub fn floats(f: &[f32]) -> Got {
        let mut v = [0.0; 16];
        for (d, s) in v.iter_mut().zip(f) {
            *d = *s as f64;
        }
        Got { kind: Kind::Float, n: f.len().min(16), v }
    }
    pub fn color(f: &[f32]) -> Got {
        let mut g = Got::floats(f);
        g.kind = Kind::Color;
        g
    }
    pub fn values(&self) -> &[f64] {
        &self.v[..self.n]
    }
    /// As glGetIntegerv returns it.
    pub fn to_ints(&self) -> impl Iterator<Item = i32> + '_ {
        self.values().iter().map(move |&x| match self.kind {
            Kind::Color => {
                // §6.1.2: [-1, 1] maps linearly to [-2^31+1, 2^31-1].
                let c = x.clamp(-1.0, 1.0);
                ((c * 2147483647.0).round()) as i32
            }
            Kind::Float => {
                if x.is_nan() {
                    0
                } else {
                    x.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32
                }
            }
            _ => x as i64 as i32,
        })
    }
    pub fn to_floats(&self) -> impl Iterator<Item = f32> + '_ {
        self.values().iter().map(|&x| x as f32)
    }
    pub fn to_doubles(&self) -> impl Iterator<Item = f64> + '_ {
        self.values().iter().copied()
    }
    pub fn to_bools(&self) -> impl Iterator<Item = bool> + '_ {
        self.values().iter().map(|&x| x != 0.0)
    }
}
