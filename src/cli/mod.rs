//! Command-line subcommands.

pub mod scenario;
