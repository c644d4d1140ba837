//! models (under construction).
