//! `ecodrive ocp ...`: solve `ecodrive-ocp/1` instances, benchmark the
//! solver.

use anyhow::Context;
use clap::{Args, Subcommand};
use ecodrive::ocp::{solve_instance, OcpInstance, SolveOptions};
use std::path::PathBuf;

/// Arguments of `ecodrive ocp`.
#[derive(Args, Debug)]
pub struct OcpArgs {
    /// Subcommand.
    #[command(subcommand)]
    pub command: OcpCommand,
}

/// `ecodrive ocp` subcommands.
#[derive(Subcommand, Debug)]
pub enum OcpCommand {
    /// Solve an instance and write an `ecodrive-ocp-solution/1` document.
    Solve {
        /// Instance file (`ecodrive-ocp/1`).
        instance: PathBuf,
        /// Output solution file (default: stdout).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Wall-time budget, s.
        #[arg(long, default_value_t = 10.0)]
        max_time: f64,
    },
}

/// Run `ecodrive ocp`.
pub fn run(args: OcpArgs) -> anyhow::Result<()> {
    match args.command {
        OcpCommand::Solve {
            instance,
            out,
            max_time,
        } => {
            let text = std::fs::read_to_string(&instance)
                .with_context(|| format!("reading {}", instance.display()))?;
            let inst = OcpInstance::from_json(&text)
                .with_context(|| format!("in {}", instance.display()))?;
            let opts = SolveOptions {
                max_time_s: max_time,
                ..Default::default()
            };
            let res = solve_instance(&inst, &opts, None);
            let doc = serde_json::to_string(&res.to_solution())?;
            match out {
                Some(p) => {
                    std::fs::write(&p, doc).with_context(|| format!("writing {}", p.display()))?
                }
                None => println!("{doc}"),
            }
            eprintln!(
                "{}: status {} objective {:.6} iterations {} ({} phases) time {:.2} ms max violation {:.2e}",
                instance.display(),
                res.status.as_str(),
                res.objective,
                res.iterations,
                res.phases,
                res.solve_time_s * 1e3,
                res.max_violation
            );
            Ok(())
        }
    }
}
