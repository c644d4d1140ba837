//! cycles (under construction).
