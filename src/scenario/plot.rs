//! Figures of a scenario (under construction).
