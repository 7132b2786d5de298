//! (being written) glTexEnv state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TexEnvState {}
