//! glEnable / glDisable / glIsEnabled (§2.13, Table 6.*), and client-state enables.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::state::dirty::Dirty;

impl Context {
    pub(crate) fn set_enabled(&mut self, cap: u32, on: bool) -> GlResult {
        let unit = self.st.active_texture;
        let flag = self.st.enables.flag_mut(cap, unit).ok_or(ErrorCode::InvalidEnum)?;
        if *flag != on {
            *flag = on;
            self.touch(Dirty::of_cap(cap));
            if cap == crate::gl_enums::COLOR_MATERIAL {
                self.update_color_material();
            }
        }
        Ok(())
    }

    /// glIsEnabled: server capabilities and client arrays.
    pub fn is_enabled(&mut self, cap: u32) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        if let Some(b) = self.st.enables.get(cap, self.st.active_texture) {
            return b;
        }
        if let Some(b) = self.client.arrays.is_enabled(cap) {
            return b;
        }
        self.record(ErrorCode::InvalidEnum);
        false
    }

    /// glEnableClientState / glDisableClientState.
    pub fn set_client_state(&mut self, cap: u32, on: bool) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        match self.client.arrays.flag_mut(cap) {
            Some(f) => *f = on,
            None => self.record(ErrorCode::InvalidEnum),
        }
    }
}
