//! The `ecodrive` command-line tool. See `ecodrive --help`.

mod cli;

use clap::Parser;

fn main() -> std::process::ExitCode {
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {}", error_text(&err));
            std::process::ExitCode::from(2)
        }
    }
}

/// The error and its causes, joined by `: `, skipping a cause whose text the
/// message before it already contains (library errors that print their
/// source, e.g. an I/O error, would otherwise repeat it).
fn error_text(err: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in err.chain() {
        let s = cause.to_string();
        if parts.last().is_some_and(|last| last.contains(&s)) {
            continue;
        }
        parts.push(s);
    }
    parts.join(": ")
}
