//! `ecodrive ocp ...`: solve `ecodrive-ocp/1` instances, benchmark the
//! solver.

use anyhow::Context;
use clap::{Args, Subcommand};
use ecodrive::ocp::observer::OcpRecorder;
use ecodrive::ocp::sequence::{run_sequence, summary};
use ecodrive::ocp::{solve_instance_observed, OcpInstance, OcpWorkspace, SolveOptions};
use ecodrive::solver::IterationRecord;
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
        #[arg(long, default_value_t = 10.0, value_parser = super::values::positive, allow_hyphen_values = true)]
        max_time: f64,
        /// Solve without `T_f·T_r ≥ 0` (relaxed) and report how much the
        /// relaxed plan violates it.
        #[arg(long)]
        relaxed: bool,
        /// Print every interior-point iteration of every phase to stderr
        /// (a table like IPOPT's).
        #[arg(long)]
        trace: bool,
    },
    /// Benchmark: an MPC sequence of updates on a shifting stop-and-go lead
    /// prediction (warm-started from the shifted previous solution), plus
    /// cold solves of the same instances.
    Bench {
        /// Template instance (vehicle, motors, limits, weights).
        template: PathBuf,
        /// Horizon steps.
        #[arg(long, default_value_t = 150)]
        n: usize,
        /// Number of MPC updates.
        #[arg(long, default_value_t = 300)]
        updates: usize,
        /// Steps between updates.
        #[arg(long, default_value_t = 10)]
        shift: usize,
        /// Also run the sequence cold (every update solved from scratch).
        #[arg(long)]
        cold: bool,
        /// Use the closed loop's solve options (`MpcOptions::default()`:
        /// tolerance 1e-6, relaxed phase to 1e-2, no warm refinement,
        /// 100-iteration budget) instead of the strict defaults of
        /// `ecodrive ocp solve` (1e-8, refinement).
        #[arg(long)]
        mpc: bool,
    },
}

/// Exit code of `ecodrive ocp solve` for a solver status: 0 optimal or
/// acceptable, 3 infeasible, 4 iteration limit, 5 time limit, 6 numerical
/// failure (1 and 2 keep their meaning for every command: checks failed,
/// usage or input error). The solution document is written in every case.
pub fn solve_exit_code(status: ecodrive::solver::Status) -> u8 {
    use ecodrive::solver::Status;
    match status {
        Status::Optimal | Status::Acceptable => 0,
        Status::Infeasible => 3,
        Status::MaxIterations => 4,
        Status::MaxTime => 5,
        Status::NumericalFailure => 6,
    }
}

/// Run `ecodrive ocp`.
pub fn run(args: OcpArgs) -> anyhow::Result<std::process::ExitCode> {
    match args.command {
        OcpCommand::Solve {
            instance,
            out,
            max_time,
            relaxed,
            trace,
        } => {
            if let Some(p) = &out {
                ecodrive::io::check_output_file(p)?;
            }
            let text = ecodrive::io::read_text(&instance)
                .with_context(|| format!("reading {}", instance.display()))?;
            let mut inst = OcpInstance::from_json(&text)
                .with_context(|| format!("in {}", instance.display()))?;
            if relaxed {
                inst.options.same_sign_torques = false;
            }
            let opts = SolveOptions {
                max_time_s: max_time,
                ..Default::default()
            };
            let mut rec = OcpRecorder::default();
            let res =
                solve_instance_observed(&mut OcpWorkspace::default(), &inst, &opts, None, &mut rec);
            if trace {
                eprint!("{}", trace_table(&rec));
            }
            let doc = serde_json::to_string(&res.to_solution())?;
            match out {
                Some(p) => super::run::write_file(&p, doc)?,
                None => println!("{doc}"),
            }
            if relaxed {
                let worst = res
                    .traj
                    .u
                    .iter()
                    .map(|&[tf, tr, _]| -(tf * tr))
                    .fold(0.0f64, f64::max);
                let stages = res
                    .traj
                    .u
                    .iter()
                    .filter(|&&[tf, tr, _]| tf * tr < -1e-6)
                    .count();
                eprintln!("relaxed plan: same-sign violated on {stages} stages, worst T_f·T_r = {:.3e} N²m²", -worst);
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
            Ok(std::process::ExitCode::from(solve_exit_code(res.status)))
        }
        OcpCommand::Bench {
            template,
            n,
            updates,
            shift,
            cold,
            mpc,
        } => {
            let text = ecodrive::io::read_text(&template)
                .with_context(|| format!("reading {}", template.display()))?;
            let inst = OcpInstance::from_json(&text)
                .with_context(|| format!("in {}", template.display()))?;
            let opts = if mpc {
                let m = ecodrive::mpc::MpcOptions::default();
                let mut o = m.solve;
                o.max_total_iter = o.max_total_iter.min(m.first_max_iter);
                o
            } else {
                SolveOptions::default()
            };
            let modes: &[bool] = if cold { &[true, false] } else { &[true] };
            for &warm in modes {
                let st = run_sequence(&inst, n, updates, shift, warm, &opts)
                    .with_context(|| format!("ocp bench {}", template.display()))?;
                let (med, p95, max) = summary(&st.times);
                let its: Vec<f64> = st.iterations.iter().map(|&i| i as f64).collect();
                let (imed, _, imax) = summary(&its);
                let imean = its.iter().sum::<f64>() / its.len().max(1) as f64;
                let pmean = st.phases.iter().sum::<usize>() as f64 / st.phases.len().max(1) as f64;
                let tmean = st.times.iter().sum::<f64>() / st.times.len().max(1) as f64;
                println!(
                    "{} N={n} updates={updates}: median {:.3} ms  mean {:.3} ms  p95 {:.3} ms  max {:.3} ms  iterations median {imed} mean {imean:.1} max {imax}  phases mean {pmean:.2}  failures {}  same-sign violations {}  worst violation {:.1e}",
                    if warm { "warm" } else { "cold" },
                    med * 1e3,
                    tmean * 1e3,
                    p95 * 1e3,
                    max * 1e3,
                    st.failures,
                    st.same_sign_violations,
                    st.worst_violation
                );
            }
            Ok(std::process::ExitCode::SUCCESS)
        }
    }
}

/// The per-iteration table of `ocp solve --trace`: one block per phase,
/// columns as IPOPT's (`lg(mu)`, `lg(rg)` as log10; `-` for no
/// regularization; `ls` the line-search trials of the step to the row's
/// iterate, `*` if that line search failed).
fn trace_table(rec: &OcpRecorder) -> String {
    const TRACE_HEADER: &str =
        "iter        objective    inf_pr   inf_du    compl   lg(mu)  lg(rg)  alpha_du alpha_pr ls";
    use std::fmt::Write;
    let mut out = String::new();
    for p in &rec.phases {
        let _ = writeln!(
            out,
            "phase {} ({})\n{TRACE_HEADER}",
            p.phase.index + 1,
            p.phase.kind.as_str(),
        );
        for (_, r) in rec.iterations.iter().filter(|(ph, _)| *ph == p.phase) {
            let _ = writeln!(out, "{}", trace_row(r));
        }
        let _ = writeln!(
            out,
            "phase {} ({}): {} after {} iterations, objective {:.9e}, primal residual {:.2e}",
            p.phase.index + 1,
            p.phase.kind.as_str(),
            p.status.as_str(),
            p.iterations,
            p.objective,
            p.primal_inf
        );
    }
    out
}

/// One row of [`trace_table`].
fn trace_row(r: &IterationRecord) -> String {
    let rg = if r.regularization > 0.0 {
        format!("{:6.1}", r.regularization.log10())
    } else {
        format!("{:>6}", "-")
    };
    format!(
        "{:4}  {:>15}  {} {} {} {:6.1}  {rg}  {} {} {:2}{}",
        r.iter,
        sci(r.objective, 8),
        sci(r.inf_pr, 2),
        sci(r.inf_du, 2),
        sci(r.compl, 2),
        r.mu.log10(),
        sci(r.alpha_du, 2),
        sci(r.alpha_pr, 2),
        r.ls_trials,
        if r.ls_failed { "*" } else { "" }
    )
}

/// `x` in C's `%.{prec}e` form (`1.00e-03`), as IPOPT prints.
fn sci(x: f64, prec: usize) -> String {
    let s = format!("{x:.prec$e}");
    match s.split_once('e') {
        Some((m, e)) => {
            let (sign, digits) = match e.strip_prefix('-') {
                Some(d) => ('-', d),
                None => ('+', e),
            };
            format!("{m}e{sign}{digits:0>2}")
        }
        None => s,
    }
}
