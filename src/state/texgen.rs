//! (being written) glTexGen state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TexGenState {}
