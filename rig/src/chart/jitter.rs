//! Jitter patterns of the antialiasing family, the same sets as examples/glut/jitter.h
//! (offsets in pixels around the pixel centre, mean (0, 0)), plus white noise as the
//! baseline every low-discrepancy set is meant to beat.
//!
//! - `grid` (n = k² only): the k × k grid rotated by atan(1/k) ("n-rooks": every row and column
//!   of the n × n subgrid holds one sample);
//! - `r2`: the R2 sequence, x_i = frac(½ + i/g), y_i = frac(½ + i/g²), g the plastic number;
//! - `halton`: radical inverses in bases 2 and 3 of i = 1..n;
//! - `random`: uniform points from a fixed-seed generator (xorshift64*), so runs repeat.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pattern {
    Grid,
    R2,
    Halton,
    Random,
}

impl Pattern {
    pub const ALL: [Pattern; 4] = [Pattern::Grid, Pattern::R2, Pattern::Halton, Pattern::Random];

    pub fn name(self) -> &'static str {
        match self {
            Pattern::Grid => "grid",
            Pattern::R2 => "r2",
            Pattern::Halton => "halton",
            Pattern::Random => "random",
        }
    }

    pub fn parse(s: &str) -> Option<Pattern> {
        Pattern::ALL.into_iter().find(|p| p.name() == s)
    }

    /// Whether the pattern has a set of `n` points.
    pub fn supports(self, n: usize) -> bool {
        match self {
            Pattern::Grid => (1..=66).contains(&n) && isqrt(n) * isqrt(n) == n,
            _ => (1..=66).contains(&n),
        }
    }

    /// The `n` offsets, or `None` when the pattern has no set of that size.
    pub fn points(self, n: usize) -> Option<Vec<(f64, f64)>> {
        if !self.supports(n) {
            return None;
        }
        let raw: Vec<(f64, f64)> = match self {
            Pattern::Grid => {
                let k = isqrt(n);
                let nf = n as f64;
                (0..k)
                    .flat_map(|i| (0..k).map(move |j| (i, j)))
                    .map(|(i, j)| ((i + k * j) as f64 + 0.5, (k * (k - 1 - i) + j) as f64 + 0.5))
                    .map(|(x, y)| (x / nf, y / nf))
                    .collect()
            }
            Pattern::R2 => {
                let g = 1.324_717_957_244_746_f64;
                (1..=n)
                    .map(|i| ((0.5 + i as f64 / g).fract(), (0.5 + i as f64 / (g * g)).fract()))
                    .collect()
            }
            Pattern::Halton => (1..=n).map(|i| (radical_inverse(i, 2), radical_inverse(i, 3))).collect(),
            Pattern::Random => {
                let mut s: u64 = 0x9E37_79B9_7F4A_7C15 ^ n as u64;
                let mut next = || {
                    s ^= s >> 12;
                    s ^= s << 25;
                    s ^= s >> 27;
                    (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
                };
                (0..n).map(|_| (next(), next())).collect()
            }
        };
        let (mx, my) = raw.iter().fold((0.0, 0.0), |(x, y), p| (x + p.0, y + p.1));
        let (mx, my) = (mx / n as f64, my / n as f64);
        Some(raw.iter().map(|p| (p.0 - mx, p.1 - my)).collect())
    }
}

fn isqrt(n: usize) -> usize {
    (n as f64).sqrt().round() as usize
}

fn radical_inverse(mut i: usize, base: usize) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= base as f64;
        r += f * (i % base) as f64;
        i /= base;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::Pattern;

    #[test]
    fn sets_are_centred_inside_the_pixel_and_sized() {
        for p in Pattern::ALL {
            for n in 1..=66 {
                let Some(pts) = p.points(n) else {
                    assert_eq!(p, Pattern::Grid);
                    continue;
                };
                assert_eq!(pts.len(), n);
                let (sx, sy) = pts.iter().fold((0.0, 0.0), |(x, y), q| (x + q.0, y + q.1));
                assert!(sx.abs() < 1e-9 && sy.abs() < 1e-9, "{p:?} {n}");
                // Mean-shifting a set of [0, 1) points keeps them within one pixel of (0, 0).
                assert!(pts.iter().all(|q| q.0.abs() < 1.0 && q.1.abs() < 1.0), "{p:?} {n}");
            }
        }
        assert!(Pattern::Grid.points(16).is_some() && Pattern::Grid.points(8).is_none());
    }

    #[test]
    fn rotated_grid_is_n_rooks() {
        // Every column and every row of the n × n subgrid holds exactly one sample.
        let n = 16;
        let pts = Pattern::Grid.points(n).unwrap();
        for axis in 0..2 {
            let mut cells: Vec<i64> = pts
                .iter()
                .map(|q| (((if axis == 0 { q.0 } else { q.1 }) + 0.5) * n as f64).floor() as i64)
                .collect();
            cells.sort();
            assert_eq!(cells, (0..n as i64).collect::<Vec<_>>());
        }
    }
}
