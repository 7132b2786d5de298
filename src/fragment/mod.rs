//! STUB: the fragment helper replaces this file.
