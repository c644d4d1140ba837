//! baseline (under construction).
