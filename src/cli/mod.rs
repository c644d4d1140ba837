//! Command-line front ends.
pub mod ocp;
