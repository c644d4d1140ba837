//! The `ecodrive` command-line tool.

fn main() {}
