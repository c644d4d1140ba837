//! Synthetic MPC update sequences for benchmarks and tests: a lead vehicle
//! driving a deterministic stop-and-go profile, shifted through time, and
//! the ego following its own previous plan (perfect plant).
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use super::instance::OcpInstance;
use super::solve::{shift_for, solve_instance_with, OcpResult, OcpWorkspace, SolveOptions};

/// Deterministic stop-and-go lead speed profile (m/s) at `steps` points of
/// `dt` seconds, starting at speed `v0`: cruise, brake to a stop (a red
/// light), wait, accelerate, cruise faster, slow down, … (period 60 s).
pub fn lead_profile(steps: usize, dt: f64, v0: f64) -> (Vec<f64>, Vec<f64>) {
    let mut v = Vec::with_capacity(steps);
    let mut d = Vec::with_capacity(steps);
    let (mut vc, mut dc) = (v0, 0.0);
    for k in 0..steps {
        v.push(vc);
        d.push(dc);
        let t = (k as f64 * dt) % 60.0;
        let target = if t < 22.0 {
            13.0
        } else if t < 34.0 {
            0.0
        } else if t < 50.0 {
            17.0
        } else {
            9.0
        };
        let a = (0.6 * (target - vc)).clamp(-2.5, 1.6);
        let vn = (vc + dt * a).max(0.0);
        dc += dt * 0.5 * (vc + vn);
        vc = vn;
    }
    (d, v)
}

/// Statistics of one sequence run.
#[derive(Debug, Clone, Default)]
pub struct SequenceStats {
    /// Solve wall times, s.
    pub times: Vec<f64>,
    /// Iterations per solve (all phases).
    pub iterations: Vec<usize>,
    /// Interior-point solves (phases) per update.
    pub phases: Vec<usize>,
    /// Objective per update.
    pub objectives: Vec<f64>,
    /// Solves that did not reach optimal/acceptable or violate > 1e-6.
    pub failures: usize,
    /// Largest max-violation seen.
    pub worst_violation: f64,
    /// Updates whose plan has T_f·T_r < −1e-6 somewhere.
    pub same_sign_violations: usize,
}

/// Arguments of [`run_sequence`] that cannot describe a sequence.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SequenceError {
    /// An argument is out of its range; the message names it.
    #[error("{0}")]
    Invalid(String),
}

/// Check the arguments of [`run_sequence`]: `1 ≤ shift_steps ≤ n ≤`
/// [`MAX_HORIZON_STEPS`](crate::limits::MAX_HORIZON_STEPS), `updates ≥ 1`
/// and the synthetic lead profile `updates · shift_steps + n` within
/// [`MAX_BENCH_STEPS`](crate::limits::MAX_BENCH_STEPS).
pub fn check_sequence_args(
    n: usize,
    updates: usize,
    shift_steps: usize,
) -> Result<(), SequenceError> {
    use crate::limits::{exceeded, MAX_BENCH_STEPS, MAX_HORIZON_STEPS};
    let bad = |m: String| Err(SequenceError::Invalid(m));
    if n == 0 {
        return bad("`n` = 0: expected a horizon of at least 1 step".into());
    }
    if n > MAX_HORIZON_STEPS {
        return bad(exceeded("n", n, MAX_HORIZON_STEPS, "MAX_HORIZON_STEPS"));
    }
    if shift_steps == 0 {
        return bad("`shift` = 0: expected at least 1 step between updates".into());
    }
    if shift_steps > n {
        return bad(format!(
            "`shift` = {shift_steps} > `n` = {n}: the next update's warm start is taken from step `shift` of the previous plan, so expected shift ≤ n"
        ));
    }
    if updates == 0 {
        return bad("`updates` = 0: expected at least 1 update".into());
    }
    let total = updates
        .checked_mul(shift_steps)
        .and_then(|s| s.checked_add(n));
    match total {
        Some(t) if t <= MAX_BENCH_STEPS => Ok(()),
        _ => bad(exceeded(
            "updates · shift + n",
            format!("{updates} · {shift_steps} + {n}"),
            MAX_BENCH_STEPS,
            "MAX_BENCH_STEPS",
        )),
    }
}

/// Run `updates` MPC updates of horizon `n` on a shifting lead prediction
/// (update interval `shift_steps` steps), warm-starting each solve from the
/// previous solution shifted (`warm = true`) or solving cold. `template`
/// provides vehicle, motors, limits and weights; its lead, grade and
/// bounds are replaced. Fails when the arguments do not describe a
/// sequence ([`check_sequence_args`]).
pub fn run_sequence(
    template: &OcpInstance,
    n: usize,
    updates: usize,
    shift_steps: usize,
    warm: bool,
    opts: &SolveOptions,
) -> Result<SequenceStats, SequenceError> {
    check_sequence_args(n, updates, shift_steps)?;
    let dt = template.horizon.dt;
    let total = updates * shift_steps + n + 2;
    let (ld, lv) = lead_profile(total, dt, 13.0);
    let mut inst = template.clone();
    inst.horizon.n = n;
    inst.grade = vec![0.0; n];
    inst.position_upper = None;
    inst.position_lower = None;
    inst.limits.v_max = vec![template.limits.v_max[0]; n + 1];
    inst.initial.d = -25.0;
    inst.initial.v = 13.0;
    let mut prev: Option<OcpResult> = None;
    let mut ws = OcpWorkspace::default();
    let mut stats = SequenceStats::default();
    for up in 0..updates {
        let s0 = up * shift_steps;
        inst.lead.d = ld[s0..s0 + n + 1].to_vec();
        inst.lead.v = lv[s0..s0 + n + 1].to_vec();
        if let Some(p) = &prev {
            let [d, v, soc] = p.traj.x[shift_steps];
            let [t_front, t_rear, _] = p.traj.u[shift_steps - 1];
            inst.initial.d = d;
            inst.initial.v = v.max(0.0);
            inst.initial.soc = soc;
            inst.initial.t_front = t_front;
            inst.initial.t_rear = t_rear;
        }
        let warm_pd = if warm {
            prev.as_ref()
                .map(|p| shift_for(&inst, &p.primal_dual, shift_steps))
        } else {
            None
        };
        let r = solve_instance_with(&mut ws, &inst, opts, warm_pd.as_ref());
        stats.times.push(r.solve_time_s);
        stats.objectives.push(r.objective);
        stats.iterations.push(r.iterations);
        stats.phases.push(r.phases);
        if !r.status.is_success() || r.max_violation > 1e-6 {
            stats.failures += 1;
        }
        stats.worst_violation = stats.worst_violation.max(r.max_violation);
        if r.traj.u.iter().any(|&[tf, tr, _]| tf * tr < -1e-6) {
            stats.same_sign_violations += 1;
        }
        prev = Some(r);
    }
    Ok(stats)
}

/// Median, 95th percentile and maximum of a sample.
pub fn summary(xs: &[f64]) -> (f64, f64, f64) {
    if xs.is_empty() {
        return (f64::NAN, f64::NAN, f64::NAN);
    }
    let mut v = xs.to_vec();
    v.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    (q(0.5), q(0.95), v[v.len() - 1])
}
