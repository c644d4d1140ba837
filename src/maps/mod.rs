//! maps (under construction).
