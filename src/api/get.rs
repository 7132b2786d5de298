//! glGet* (§6.1): each state group answers its own pnames.

use crate::context::Context;
