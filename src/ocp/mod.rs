//! ocp (under construction).
