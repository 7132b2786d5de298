//! GL_LIGHTING_BIT (§2.14). STUB: the lighting helper replaces this file.

#[derive(Clone, Debug, Default)]
pub struct LightingState {
    pub flat: bool,
}

impl LightingState {
    pub fn get(&self, _pname: u32) -> Option<super::Got> {
        None
    }
}
