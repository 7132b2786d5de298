//! Selection (§5.2): glRenderMode(SELECT), glSelectBuffer and the name stack.
//!
//! In selection mode primitives are transformed, clipped and culled as in rendering, and
//! instead of being rasterized each one that survives marks a hit with the window z of its
//! vertices (after clipping: a clipped line or polygon contributes its new vertices);
//! glRasterPos, glBitmap and the pixel rectangles do so with the raster position's z when it
//! is valid. No fragment is produced, so the framebuffer is untouched; glClear and glAccum
//! do nothing in selection mode either (Mesa 22.3 skips both outside RENDER mode; the spec
//! says no fragments are rendered and does not name them).
//!
//! A hit record — the name stack's depth, the least and greatest z, the names from the
//! bottom — is written when a name-stack command runs after a hit and when selection ends.
//! The records are kept here and copied into the client's buffer when glRenderMode leaves
//! selection mode (the buffer is undefined until then, §5.2): the C layer writes them.
//!
//! Depth: z in [0, 1] scaled as Mesa 22.3 scales it, `(u32)(z · 2³²)` in f32 (0.5 →
//! 2147483648, 0.625 → 2684354560), except that z = 1 gives 2³² − 1 — the spec's "the
//! greatest unsigned integer corresponds to depth 1" — where Mesa's conversion wraps to 0
//! (tests/README.md, §5.2).
//!
//! Overflow as Mesa and the spec: records are written while they fit, word by word; the
//! record that does not fit is cut, and glRenderMode then returns −1.

/// The GL's render mode (§5.2, §5.3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RenderMode {
    #[default]
    Render,
    Select,
    Feedback,
}

/// MAX_NAME_STACK_DEPTH (Mesa's value; the spec's minimum is 64).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// The selection state: mode, buffer, name stack and the hit being gathered.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    pub mode: RenderMode,
    /// glSelectBuffer's address (for the C layer and SELECTION_BUFFER_POINTER) and size;
    /// None before the first call.
    pub buffer: Option<(usize, u32)>,
    pub names: Vec<u32>,
    /// The words of the records so far (at most the buffer's size).
    words: Vec<u32>,
    overflow: bool,
    hits: i32,
    /// The least and greatest z of the hits since the last record.
    hit: Option<(f32, f32)>,
}

/// z in [0, 1] as a hit record holds it (see the module note).
pub fn depth_word(z: f32) -> u32 {
    let v = z.clamp(0.0, 1.0) * 4_294_967_296.0;
    if v >= 4_294_967_295.0 {
        u32::MAX
    } else {
        v as u32
    }
}

/// The least and greatest depth of `range` and `z`.
pub fn widen(range: Option<(f32, f32)>, z: f32) -> Option<(f32, f32)> {
    Some(match range {
        Some((lo, hi)) => (lo.min(z), hi.max(z)),
        None => (z, z),
    })
}

impl Selection {
    /// A hit at window depth `z`.
    pub fn hit(&mut self, z: f32) {
        let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
        self.hit = widen(self.hit, z);
    }

    fn word(&mut self, w: u32) {
        let size = self.buffer.map_or(0, |(_, n)| n as usize);
        if self.words.len() < size {
            self.words.push(w);
        } else {
            self.overflow = true;
        }
    }

    /// Write the pending hit record, if there was a hit.
    pub fn write_record(&mut self) {
        let Some((lo, hi)) = self.hit.take() else { return };
        self.word(self.names.len() as u32);
        self.word(depth_word(lo));
        self.word(depth_word(hi));
        for i in 0..self.names.len() {
            self.word(self.names[i]);
        }
        self.hits += 1;
    }

    /// Enter selection mode: an empty buffer, no hits, an empty name stack.
    pub fn begin(&mut self) {
        self.words.clear();
        self.overflow = false;
        self.hits = 0;
        self.hit = None;
        self.names.clear();
        self.mode = RenderMode::Select;
    }

    /// Leave selection mode: the number of hit records (−1 after an overflow) and the words
    /// for the client's buffer with its address.
    pub fn end(&mut self) -> (i32, Option<(usize, Vec<u32>)>) {
        self.write_record();
        let n = if self.overflow { -1 } else { self.hits };
        let words = std::mem::take(&mut self.words);
        self.names.clear();
        self.hits = 0;
        self.overflow = false;
        (n, self.buffer.map(|(addr, _)| (addr, words)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_words_as_mesa_and_the_spec_at_one() {
        // Probed on Mesa 22.3.6 (llvmpipe and softpipe alike).
        assert_eq!(depth_word(0.5), 2_147_483_648);
        assert_eq!(depth_word(0.625), 2_684_354_560);
        assert_eq!(depth_word(0.25), 1_073_741_824);
        assert_eq!(depth_word(0.6), 2_576_980_480);
        assert_eq!(depth_word(0.0), 0);
        assert_eq!(depth_word(1.0), u32::MAX, "the spec's 1.0 (Mesa wraps to 0)");
        assert_eq!(depth_word(f32::NAN), 0);
    }

    #[test]
    fn records_overflow_word_by_word() {
        let mut s = Selection { buffer: Some((0, 5)), ..Default::default() };
        s.begin();
        s.names.push(1);
        s.hit(0.5);
        s.write_record();
        s.names[0] = 2;
        s.hit(0.5);
        s.write_record();
        let (n, words) = s.end();
        assert_eq!(n, -1);
        assert_eq!(words.unwrap().1, [1, 2_147_483_648, 2_147_483_648, 1, 1]);
    }
}
