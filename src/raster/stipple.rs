//! Line stipple (§3.4.2): a 16-bit pattern, each bit repeated `factor` times, masks the
//! fragments of a line along its major axis; the counter s starts at 0 at glBegin and before
//! every segment of independent lines (GL_LINES), and runs on across the segments of a strip
//! or loop.
//!
//! As llvmpipe applies it (Mesa's draw module stipple stage, after clipping, in window
//! coordinates): a segment of window length L = max(|Δx|, |Δy|) is stepped ⌈L⌉ times; step
//! i tests bit (s / factor) mod 16 of the pattern and advances s; each run of set bits from
//! step i₀ to step i₁ becomes its own segment from t = i₀ / L to t = i₁ / L (the last run to
//! t = 1), every attribute interpolated linearly in window space, and those segments are
//! rasterized as lines are. The run segments' ends then fall where the line rasterizer puts
//! them, which is the spec's "fragment k is drawn if bit ⌊s / r⌋ mod 16 is set" up to where a
//! fragment's centre falls relative to the split.

use super::WinVertex;

/// The stipple counter of one primitive and the pattern it walks.
#[derive(Clone, Copy, Debug)]
pub struct Stipple {
    pattern: u16,
    factor: u32,
    counter: u32,
}

impl Stipple {
    /// LINE_STIPPLE_PATTERN and LINE_STIPPLE_REPEAT (clamped to [1, 256]), counter 0.
    pub fn new(pattern: u16, factor: i32) -> Stipple {
        Stipple { pattern, factor: factor.clamp(1, 256) as u32, counter: 0 }
    }

    /// Reset s to 0 (glBegin, each independent segment).
    pub fn reset(&mut self) {
        self.counter = 0;
    }

    fn on(&self) -> bool {
        self.pattern >> ((self.counter / self.factor) & 15) & 1 != 0
    }

    /// The drawn pieces of segment a–b, each given to `emit`; the counter advances by the
    /// segment's steps.
    pub fn segment(&mut self, a: &WinVertex, b: &WinVertex, mut emit: impl FnMut(&WinVertex, &WinVertex)) {
        let length = (a.x - b.x).abs().max((a.y - b.y).abs());
        let steps = if length.is_finite() { length.ceil() as u64 } else { 0 };
        let mut start = 0.0f32;
        let mut state = false;
        for i in 0..steps {
            let on = self.on();
            if on != state {
                if state {
                    if start != i as f32 {
                        emit(&lerp(a, b, start / length), &lerp(a, b, i as f32 / length));
                    }
                } else {
                    start = i as f32;
                }
                state = on;
            }
            self.counter = self.counter.wrapping_add(1);
        }
        if state && start < length {
            emit(&lerp(a, b, start / length), b);
        }
    }
}

/// a + t·(b − a), every field.
fn lerp(a: &WinVertex, b: &WinVertex, t: f32) -> WinVertex {
    let l = |p: f32, q: f32| p + t * (q - p);
    let mut v = WinVertex { x: l(a.x, b.x), y: l(a.y, b.y), z: l(a.z, b.z), inv_w: l(a.inv_w, b.inv_w), ..*a };
    for (o, (p, q)) in v.var.iter_mut().zip(a.var.iter().zip(&b.var)) {
        *o = l(*p, *q);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f32, y: f32) -> WinVertex {
        WinVertex { x, y, ..WinVertex::default() }
    }

    /// The runs of pattern 0x0F0F (four on, four off) over a 20-pixel segment, and the
    /// counter running on into the next segment.
    #[test]
    fn runs_follow_the_pattern_and_the_counter_runs_on() {
        let mut s = Stipple::new(0x0F0F, 1);
        let mut runs = vec![];
        s.segment(&at(0.0, 0.0), &at(20.0, 0.0), |p, q| runs.push((p.x, q.x)));
        assert_eq!(runs, [(0.0, 4.0), (8.0, 12.0), (16.0, 20.0)]);
        runs.clear();
        s.segment(&at(0.0, 0.0), &at(0.0, 6.0), |p, q| runs.push((p.y, q.y)));
        assert_eq!(runs, [(4.0, 6.0)], "s = 20 at the start: bits 4–7 off for four steps, then bit 8 on");
        let mut f = Stipple::new(0x0001, 3);
        runs.clear();
        f.segment(&at(0.0, 0.0), &at(10.0, 0.0), |p, q| runs.push((p.x, q.x)));
        assert_eq!(runs, [(0.0, 3.0)], "factor 3: bit 0 for three steps");
        let mut n = Stipple::new(0xFFFF, 1);
        runs.clear();
        n.segment(&at(0.0, 0.0), &at(f32::NAN, 0.0), |p, q| runs.push((p.x, q.x)));
        assert!(runs.is_empty());
    }
}
