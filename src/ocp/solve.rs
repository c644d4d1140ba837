//! Solving an instance: initial guess, the same-sign strategy, warm starts
//! and the `ecodrive-ocp-solution/1` document.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use super::instance::{OcpInstance, Trajectory};
use super::observer::{
    FlipCandidate, NoOcpObserver, OcpObserver, PhaseInfo, PhaseKind, PhaseObserver, PhaseRecord,
};
use super::problem::{row, soft_residuals, var, EcoOcp, SignPattern, BRAKE_UNIT, TORQUE_UNIT};
use crate::solver::{Options, SolveResult, Solver, Status, WarmStart};
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Format tag of a solution document.
pub const SOLUTION_FORMAT: &str = "ecodrive-ocp-solution/1";

/// A solution document, `ecodrive-ocp-solution/1`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct OcpSolution {
    /// Always `ecodrive-ocp-solution/1`.
    pub format: String,
    /// `optimal`, `acceptable`, `max_iterations`, `max_time`, `infeasible`
    /// or `numerical_failure`.
    pub status: String,
    /// Objective `J` evaluated on the returned trajectories.
    pub objective: f64,
    /// Total interior-point iterations (all phases).
    pub iterations: usize,
    /// Solver wall time, s.
    pub solve_time_s: f64,
    /// Largest constraint violation (own units) on the returned point.
    pub max_violation: f64,
    /// States `[d, v, soc]`, k = 0..n.
    pub x: Vec<[f64; 3]>,
    /// Inputs `[t_front, t_rear, f_brake]`, k = 0..n−1.
    pub u: Vec<[f64; 3]>,
    /// Slacks `[s1, s2]`, k = 1..n.
    pub s: Vec<[f64; 2]>,
}

/// Options of the OCP solve.
#[derive(Debug, Clone)]
pub struct SolveOptions {
    /// Options of the interior-point solver (per phase).
    pub ipm: Options,
    /// Maximum refinement rounds of the same-sign pattern.
    pub refine_rounds: usize,
    /// Warm starts also solve the relaxed problem first (from the shifted
    /// plan) and take the sign pattern from it; otherwise the pattern comes
    /// from the shifted plan directly (fewer iterations when it is right,
    /// many more when a new traction/regeneration switch enters the horizon).
    pub warm_relaxed_first: bool,
    /// Refinement rounds when warm-started (MPC): the next update continues
    /// the search from the carried-over pattern.
    pub warm_refine_rounds: usize,
    /// Single-stage flips tried per round when the joint flip fails.
    pub max_single_flips: usize,
    /// Overall wall-time budget, s.
    pub max_time_s: f64,
    /// Overall iteration budget over all phases (deterministic, unlike
    /// `max_time_s`); each phase gets at most what is left.
    pub max_total_iter: usize,
    /// Tolerance of the relaxed solve of a warm start (it only chooses the
    /// sign pattern); `None`: the phase tolerance.
    pub relaxed_tol: Option<f64>,
    /// A phase started from an earlier phase of the same solve (the
    /// fixed-pattern solve from the relaxed point, refinements) pushes each
    /// slack no further than its barrier centre `μ₀/(sc·z)`
    /// ([`Options::warm_push_to_centre`]) instead of 1e-3. For the MPC's
    /// loose relaxed phase: a car standing at its hold line has position
    /// rows with little room and large multipliers, and the push puts them
    /// far out of complementarity. It costs iterations on cold strict
    /// solves, so it is off by default (docs/SOLVER.md, tuning log).
    pub phase_push_to_centre: bool,
}

/// Largest scaled objective gradient of the eco-driving OCP's solves
/// ([`Options::max_scaled_gradient`]; IPOPT's default is 100). With a lead
/// kilometres ahead the far-band pull dominates the gradient (J ≈ 10⁸),
/// and at 100 the filter keeps accepting steps that trade feasibility for
/// objective; at 10 those solves take far fewer iterations
/// (docs/SOLVER.md §2 and the tuning log).
pub const OCP_MAX_SCALED_GRADIENT: f64 = 10.0;

impl Default for SolveOptions {
    fn default() -> Self {
        Self {
            ipm: Options {
                max_scaled_gradient: OCP_MAX_SCALED_GRADIENT,
                ..Options::default()
            },
            refine_rounds: 4,
            warm_relaxed_first: true,
            warm_refine_rounds: 1,
            max_single_flips: 2,
            max_time_s: 10.0,
            max_total_iter: usize::MAX,
            relaxed_tol: None,
            phase_push_to_centre: false,
        }
    }
}

/// A primal–dual point of the internal formulation (for warm starts).
#[derive(Debug, Clone)]
pub struct PrimalDual {
    /// Stage variables in internal units.
    pub w: Vec<Vec<f64>>,
    /// Dynamics multipliers.
    pub lam: Vec<Vec<f64>>,
    /// Lower-side row multipliers.
    pub z_lo: Vec<Vec<f64>>,
    /// Upper-side row multipliers.
    pub z_hi: Vec<Vec<f64>>,
}

/// Result of an OCP solve.
#[derive(Debug, Clone)]
pub struct OcpResult {
    /// Final status.
    pub status: Status,
    /// Returned trajectory in the format's units.
    pub traj: Trajectory,
    /// Objective evaluated on `traj` by the instance evaluator.
    pub objective: f64,
    /// Max violation evaluated on `traj` by the instance evaluator.
    pub max_violation: f64,
    /// Total iterations over all phases.
    pub iterations: usize,
    /// Number of interior-point solves (phases).
    pub phases: usize,
    /// Wall time, s.
    pub solve_time_s: f64,
    /// Primal–dual point for warm-starting the next solve.
    pub primal_dual: PrimalDual,
    /// The sign pattern used (k = 0..n−1).
    pub pattern: Vec<SignPattern>,
}

impl OcpResult {
    /// The solution document.
    pub fn to_solution(&self) -> OcpSolution {
        OcpSolution {
            format: SOLUTION_FORMAT.to_string(),
            status: self.status.as_str().to_string(),
            objective: self.objective,
            iterations: self.iterations,
            solve_time_s: self.solve_time_s,
            max_violation: self.max_violation,
            x: self.traj.x.clone(),
            u: self.traj.u.clone(),
            s: self.traj.s.clone(),
        }
    }
}

/// Simple car-following rollout used as the cold-start primal guess
/// (dynamically consistent; torque rates and envelopes respected).
pub fn initial_guess(inst: &OcpInstance) -> Vec<Vec<f64>> {
    let n = inst.n();
    let dt = inst.horizon.dt;
    let veh = &inst.vehicle;
    let cf = &inst.car_following;
    let rate = inst.limits.torque_rate_max * dt;
    let mut w = Vec::with_capacity(n + 1);
    let (mut d, mut v, mut soc) = (inst.initial.d, inst.initial.v, inst.initial.soc);
    let (mut tfp, mut trp) = (inst.initial.t_front, inst.initial.t_rear);
    for k in 0..=n {
        // the states in the order of `var` (D, V, SOC, TF_PREV, TR_PREV)
        let mut wk = vec![d / 1.0, v, soc, tfp / TORQUE_UNIT, trp / TORQUE_UNIT];
        if k == n {
            w.push(wk);
            break;
        }
        // desired acceleration: track the terminal-gap set point
        let gap = inst.lead.d[k] - d;
        let want = cf.d_min + cf.h_head * inst.lead.v[k];
        let mut a_des = 0.1 * (gap - want) + 0.5 * (inst.lead.v[k] - v);
        a_des = a_des.clamp(inst.limits.a_min.max(-2.0), inst.limits.a_max.min(1.5));
        if let Some(pu) = &inst.position_upper {
            // brake for the nearest upcoming upper bound within the horizon
            for (j, p) in pu.iter().enumerate().skip(k + 1) {
                if let Some(p) = p {
                    let dist = p - d - 1.0;
                    let need = if dist > 0.1 {
                        -v * v / (2.0 * dist)
                    } else {
                        -3.0
                    };
                    if need < a_des && (j - k) as f64 * dt * v > dist - 5.0 {
                        a_des = need.max(inst.limits.a_min);
                    }
                    break;
                }
            }
        }
        let resist = inst.accel(k, v, 0.0, 0.0, 0.0);
        let f_need = veh.mass * (a_des - resist);
        let t_need = f_need / veh.ratio;
        let om = veh.ratio * v;
        let ef = &inst.motors.front.envelope;
        let er = &inst.motors.rear.envelope;
        let mut tf = (0.5 * t_need).clamp(ef.t_min_at(om).0, ef.t_max_at(om).0);
        let mut tr = (t_need - tf).clamp(er.t_min_at(om).0, er.t_max_at(om).0);
        tf = tf.clamp(tfp - rate, tfp + rate);
        tr = tr.clamp(trp - rate, trp + rate);
        let mut fb = 0.0;
        let t_have = tf + tr;
        if t_need < t_have && t_need < 0.0 {
            fb = ((t_have - t_need) * veh.ratio).min(inst.limits.f_brake_max);
        }
        // keep the power within the battery limits
        let mut p = inst.battery_power(v, tf, tr);
        let mut shrink = 0;
        while (p > inst.battery.p_max || p < inst.battery.p_min) && shrink < 30 {
            tf *= 0.8;
            tr *= 0.8;
            p = inst.battery_power(v, tf, tr);
            shrink += 1;
        }
        // the inputs (TF, TR, FB)
        wk.extend_from_slice(&[tf / TORQUE_UNIT, tr / TORQUE_UNIT, fb / BRAKE_UNIT]);
        w.push(wk);
        let a = inst.accel(k, v, tf, tr, fb);
        let cur = inst.battery_current(p);
        d += dt * v;
        v = (v + dt * a).max(0.0);
        soc -= dt * cur / inst.battery.capacity_as;
        if !soc.is_finite() {
            soc = inst.initial.soc;
        }
        tfp = tf;
        trp = tr;
    }
    w
}

/// Convert internal stage variables to a trajectory in format units.
pub fn to_trajectory(inst: &OcpInstance, w: &[Vec<f64>]) -> Trajectory {
    let n = inst.n();
    let mut t = Trajectory {
        x: Vec::with_capacity(n + 1),
        u: Vec::with_capacity(n),
        s: Vec::with_capacity(n),
    };
    for (k, wk) in w.iter().enumerate() {
        t.x.push([wk[var::D], wk[var::V], wk[var::SOC]]);
        if k < n {
            t.u.push([
                wk[var::TF] * TORQUE_UNIT,
                wk[var::TR] * TORQUE_UNIT,
                wk[var::FB] * BRAKE_UNIT,
            ]);
        }
        if k >= 1 {
            let (r1, r2) = soft_residuals(inst, k, wk[var::D], wk[var::V]);
            t.s.push([r1.max(0.0), r2.max(0.0)]);
        }
    }
    t
}

/// Lower- and upper-side row multipliers of every stage.
type RowMultipliers<'a> = (&'a [Vec<f64>], &'a [Vec<f64>]);

/// Sign pattern from a primal(–dual) point: the quadrant of the total
/// torque; for stages whose torques both sit at zero, the side the sign-row
/// multipliers push towards (if known).
fn pattern_from(
    inst: &OcpInstance,
    w: &[Vec<f64>],
    z: Option<RowMultipliers>,
    n: usize,
) -> Vec<SignPattern> {
    (0..n)
        .map(|k| {
            if let Some(p) = forced_sign(inst, k) {
                return p;
            }
            let (tf, tr) = (w[k][var::TF], w[k][var::TR]);
            if tf.abs() + tr.abs() < TORQUE_AT_ZERO {
                if let Some((zl, zh)) = z {
                    let push_neg = zl[k][row::SIGN_F] + zl[k][row::SIGN_R];
                    let push_pos = zh[k][row::SIGN_F] + zh[k][row::SIGN_R];
                    if push_neg > push_pos + PUSH_EPS {
                        return SignPattern::Negative;
                    }
                    if push_pos > push_neg + PUSH_EPS {
                        return SignPattern::Positive;
                    }
                }
            }
            if tf + tr >= 0.0 {
                SignPattern::Positive
            } else {
                SignPattern::Negative
            }
        })
        .collect()
}

/// The quadrant the torque-rate rows force on stage `k` from the initial
/// torques: a torque that cannot reach zero by stage k (|T_init| >
/// (k+1)·rate·dt) keeps its sign. With same-sign initial torques both force
/// the same quadrant; mixed-sign initial torques that cannot both reach
/// zero make the instance infeasible whatever the pattern (the rate rows
/// then report it), and the front torque's sign is taken.
pub fn forced_sign(inst: &OcpInstance, k: usize) -> Option<SignPattern> {
    let reach = (k as f64 + 1.0) * inst.limits.torque_rate_max * inst.horizon.dt;
    let sign_of = |t: f64| {
        if t > reach {
            Some(SignPattern::Positive)
        } else if t < -reach {
            Some(SignPattern::Negative)
        } else {
            None
        }
    };
    sign_of(inst.initial.t_front).or_else(|| sign_of(inst.initial.t_rear))
}

/// Project the torques of stage variables onto a sign pattern. The
/// previous-torque states of the next stage (`x_{k+1}.T_prev = u_k.T`, an
/// exact dynamics row) follow the projected torques, so the projection
/// leaves no residual in those rows.
fn project(w: &mut [Vec<f64>], pattern: &[SignPattern]) {
    for (k, p) in pattern.iter().enumerate() {
        for (j, jp) in [(var::TF, var::TF_PREV), (var::TR, var::TR_PREV)] {
            let t = match p {
                SignPattern::Positive => w[k][j].max(0.0),
                SignPattern::Negative => w[k][j].min(0.0),
                SignPattern::Free => continue,
            };
            w[k][j] = t;
            if let Some(next) = w.get_mut(k + 1) {
                if next.len() > jp {
                    next[jp] = t;
                }
            }
        }
    }
}

/// μ₀ of the relaxed (or only) solve of an MPC update, started from the
/// shifted previous solution.
pub const WARM_MU_SHIFT: f64 = 1e-5;
/// μ₀ of the fixed-pattern solve started from the relaxed solution.
pub const WARM_MU_FIXED: f64 = 1e-6;
/// μ₀ of a refinement solve started from the fixed-pattern solution.
pub const WARM_MU_REFINE: f64 = 1e-7;
/// A failed fixed-pattern solve whose primal residual is above this is
/// repeated with a cold dual start (`Runner::run_fixed`).
const FIXED_RETRY_PRIMAL_INF: f64 = 1e-6;
/// A torque (internal units) this close to zero sits at zero for the sign
/// pattern and the flip candidates.
const TORQUE_AT_ZERO: f64 = 1e-5;
/// Sign-row multiplier pushes (internal units) that differ by less than
/// this are a tie; a candidate's push must exceed it.
const PUSH_EPS: f64 = 1e-9;
/// Flip candidates must promise a first-order gain of this times
/// `max(1, |J|)`.
const FLIP_MIN_GAIN_REL: f64 = 1e-5;
/// A refinement trial replaces the solution if it lowers J by more than
/// this times `max(1, |J|)` (or the solution had failed).
const FLIP_SIGNIFICANT_REL: f64 = 1e-8;

/// Reusable solver workspace (keeps the interior-point buffers between
/// solves of the same horizon, e.g. across MPC updates).
#[derive(Debug, Clone, Default)]
pub struct OcpWorkspace {
    solver: Option<Solver>,
}

struct Runner<'a> {
    inst: &'a OcpInstance,
    /// The problem of every phase (only its sign pattern changes).
    prob: EcoOcp<'a>,
    opts: &'a SolveOptions,
    ws: &'a mut OcpWorkspace,
    t0: Instant,
    iterations: usize,
    phases: usize,
    obs: &'a mut dyn OcpObserver,
}

impl Runner<'_> {
    fn run(&mut self, kind: PhaseKind, pattern: &[SignPattern], start: &WarmStart) -> SolveResult {
        self.run_tol(kind, pattern, start, None, false)
    }

    /// The fixed-pattern solve from the projected relaxed point. Projecting
    /// the torques onto the pattern can leave a row violated where the
    /// relaxed solution's small multipliers give no barrier to push the
    /// slacks back: the step lengths then collapse (jamming at the
    /// boundary). If that solve fails, it is repeated from the same primal
    /// point with a cold dual start (fresh slacks and μ₀).
    fn run_fixed(&mut self, pattern: &[SignPattern], ws: WarmStart) -> SolveResult {
        let r = self.run(PhaseKind::Fixed, pattern, &ws);
        if r.status.is_success() || r.primal_inf <= FIXED_RETRY_PRIMAL_INF {
            return r;
        }
        let cold = WarmStart {
            w: ws.w,
            ..Default::default()
        };
        let r2 = self.run(PhaseKind::FixedColdRetry, pattern, &cold);
        if better(&r2, &r) {
            r2
        } else {
            r
        }
    }

    /// One interior-point solve. `tol` loosens the phase tolerance;
    /// `from_shift` marks a start from the previous MPC solution (the only
    /// one whose violations and complementarities can be far off, see
    /// `Options::warm_infeasible_tol` and
    /// `Options::warm_mu_from_complementarity`); starts from an earlier
    /// phase of this solve are only locally perturbed and keep their small
    /// barrier.
    fn run_tol(
        &mut self,
        kind: PhaseKind,
        pattern: &[SignPattern],
        start: &WarmStart,
        tol: Option<f64>,
        from_shift: bool,
    ) -> SolveResult {
        self.prob.pattern.clear();
        self.prob.pattern.extend_from_slice(pattern);
        let prob = &self.prob;
        let mut o = self.opts.ipm.clone();
        if let Some(t) = tol {
            o.tol = o.tol.max(t);
            o.acceptable_tol = o.acceptable_tol.max(t);
        }
        if from_shift {
            o.warm_mu_from_complementarity = true;
        } else {
            o.warm_infeasible_tol = f64::INFINITY;
            o.warm_push_to_centre = self.opts.phase_push_to_centre;
        }
        o.max_time_s = (self.opts.max_time_s - self.t0.elapsed().as_secs_f64()).max(1e-3);
        o.max_iter = o
            .max_iter
            .min(self.opts.max_total_iter.saturating_sub(self.iterations));
        let fits = self.ws.solver.as_ref().is_some_and(|s| s.fits(prob));
        if !fits {
            self.ws.solver = Some(Solver::new(prob));
        }
        let solver = self.ws.solver.as_mut().expect("workspace");
        let phase = PhaseInfo {
            index: self.phases,
            kind,
        };
        self.obs.phase_start(&phase);
        let mut po = PhaseObserver {
            phase,
            inner: &mut *self.obs,
        };
        let r = solver.solve_observed(prob, &o, start, &mut po);
        self.obs.phase_end(&PhaseRecord {
            phase,
            status: r.status,
            iterations: r.iterations,
            objective: r.objective,
            primal_inf: r.primal_inf,
        });
        self.iterations += r.iterations;
        self.phases += 1;
        r
    }
}

impl Runner<'_> {
    /// The result document of the returned point `res` with `pattern`.
    fn finish(&self, res: SolveResult, pattern: Vec<SignPattern>) -> OcpResult {
        let traj = to_trajectory(self.inst, &res.w);
        let ev = self.inst.evaluate(&traj);
        OcpResult {
            status: res.status,
            traj,
            objective: ev.objective,
            max_violation: ev.max_violation,
            iterations: self.iterations,
            phases: self.phases,
            solve_time_s: self.t0.elapsed().as_secs_f64(),
            primal_dual: PrimalDual {
                w: res.w,
                lam: res.lam,
                z_lo: res.z_lo,
                z_hi: res.z_hi,
            },
            pattern,
        }
    }
}

/// [`warm_from`] of a result that is not needed any more (moves it).
fn warm_into(r: SolveResult, mu: f64) -> WarmStart {
    WarmStart {
        w: r.w,
        lam: Some(r.lam),
        z_lo: Some(r.z_lo),
        z_hi: Some(r.z_hi),
        mu: Some(mu),
    }
}

fn warm_from(r: &SolveResult, mu: f64) -> WarmStart {
    WarmStart {
        w: r.w.clone(),
        lam: Some(r.lam.clone()),
        z_lo: Some(r.z_lo.clone()),
        z_hi: Some(r.z_hi.clone()),
        mu: Some(mu),
    }
}

/// Candidate stages for a quadrant flip, from first-order information at
/// the solution of a fixed-pattern solve:
///
/// - both torques sit at zero and a sign-row multiplier pushes across (a
///   descent direction into the other quadrant exists there);
/// - the stage lies at a switch between quadrants (a neighbour has the
///   other sign) and one of its torques sits at zero with its multiplier
///   pushing across: moving the switch by one stage may pay off through the
///   torque-rate coupling.
///
/// A candidate must promise a first-order gain `push·Δ` (Δ = the largest
/// torque move one stage allows, `torque_rate_max·dt`) of at least
/// `min_gain` (the objective tolerance); returned strongest first.
fn flip_candidates(
    inst: &OcpInstance,
    r: &SolveResult,
    pattern: &[SignPattern],
    delta: f64,
    min_gain: f64,
) -> Vec<FlipCandidate> {
    let mut out = Vec::new();
    let thr = (min_gain / delta.max(1e-12)).max(PUSH_EPS);
    let zero = TORQUE_AT_ZERO;
    let n = pattern.len();
    for (k, p) in pattern.iter().enumerate() {
        if forced_sign(inst, k).is_some() {
            continue;
        }
        let (tf, tr) = (r.w[k][var::TF], r.w[k][var::TR]);
        let (pf, pr) = match p {
            SignPattern::Positive => (r.z_lo[k][row::SIGN_F], r.z_lo[k][row::SIGN_R]),
            SignPattern::Negative => (r.z_hi[k][row::SIGN_F], r.z_hi[k][row::SIGN_R]),
            SignPattern::Free => continue,
        };
        let both_zero = tf.abs() <= zero && tr.abs() <= zero;
        if both_zero && pf.max(pr) > thr {
            out.push(FlipCandidate {
                stage: k,
                push: pf.max(pr),
                both_zero: true,
            });
            continue;
        }
        let boundary = (k > 0 && pattern[k - 1] != *p) || (k + 1 < n && pattern[k + 1] != *p);
        let pinned_push = (tf.abs() <= zero && pf > thr) || (tr.abs() <= zero && pr > thr);
        if boundary && pinned_push {
            out.push(FlipCandidate {
                stage: k,
                push: pf.max(pr),
                both_zero: false,
            });
        }
    }
    out.sort_by(|a, b| b.push.total_cmp(&a.push));
    out
}

fn better(a: &SolveResult, b: &SolveResult) -> bool {
    // is `a` better than `b`?
    let ok_a = a.status.is_success();
    let ok_b = b.status.is_success();
    if ok_a != ok_b {
        return ok_a;
    }
    if ok_a {
        a.objective < b.objective
    } else {
        a.primal_inf < b.primal_inf
    }
}

/// Solve an instance. With `warm = Some(..)` (a previous solution shifted
/// to this instance), the same-sign pattern is taken from the warm start;
/// otherwise a relaxed solve (without `T_f·T_r ≥ 0`) chooses it. See
/// `docs/SOLVER.md` for the strategy.
pub fn solve_instance(
    inst: &OcpInstance,
    opts: &SolveOptions,
    warm: Option<&PrimalDual>,
) -> OcpResult {
    solve_instance_with(&mut OcpWorkspace::default(), inst, opts, warm)
}

/// [`solve_instance`] with a reusable workspace.
pub fn solve_instance_with(
    ws: &mut OcpWorkspace,
    inst: &OcpInstance,
    opts: &SolveOptions,
    warm: Option<&PrimalDual>,
) -> OcpResult {
    solve_instance_observed(ws, inst, opts, warm, &mut NoOcpObserver)
}

/// [`solve_instance_with`], reporting its phases, iterates and flip
/// candidates to `obs` (see [`super::observer`]). The result does not
/// depend on the observer.
pub fn solve_instance_observed(
    ws: &mut OcpWorkspace,
    inst: &OcpInstance,
    opts: &SolveOptions,
    warm: Option<&PrimalDual>,
    obs: &mut dyn OcpObserver,
) -> OcpResult {
    let t0 = Instant::now();
    let n = inst.n();
    let mut runner = Runner {
        inst,
        prob: EcoOcp::new(inst),
        opts,
        ws,
        t0,
        iterations: 0,
        phases: 0,
        obs,
    };
    let free = vec![SignPattern::Free; n];
    let (mut res, mut pattern) = match warm {
        Some(pd) => {
            let start = WarmStart {
                w: pd.w.clone(),
                lam: Some(pd.lam.clone()),
                z_lo: Some(pd.z_lo.clone()),
                z_hi: Some(pd.z_hi.clone()),
                mu: Some(WARM_MU_SHIFT),
            };
            if inst.options.same_sign_torques && opts.warm_relaxed_first {
                let relaxed =
                    runner.run_tol(PhaseKind::Relaxed, &free, &start, opts.relaxed_tol, true);
                if relaxed.status == Status::Infeasible {
                    // The fixed-pattern problem is a restriction of the
                    // relaxed one: infeasible too.
                    return runner.finish(relaxed, free);
                }
                let pattern = pattern_from(inst, &relaxed.w, None, n);
                let mut ws = warm_into(relaxed, WARM_MU_FIXED);
                project(&mut ws.w, &pattern);
                (runner.run_fixed(&pattern, ws), pattern)
            } else if inst.options.same_sign_torques {
                let pattern = pattern_from(inst, &pd.w, Some((&pd.z_lo, &pd.z_hi)), n);
                let mut start = start;
                project(&mut start.w, &pattern);
                (
                    runner.run_tol(PhaseKind::Fixed, &pattern, &start, None, true),
                    pattern,
                )
            } else {
                (
                    runner.run_tol(PhaseKind::Relaxed, &free, &start, None, true),
                    free.clone(),
                )
            }
        }
        None => {
            let start = WarmStart {
                w: initial_guess(inst),
                ..Default::default()
            };
            let relaxed = runner.run(PhaseKind::Relaxed, &free, &start);
            if relaxed.status == Status::Infeasible {
                return runner.finish(relaxed, free);
            }
            if inst.options.same_sign_torques {
                let pattern = pattern_from(inst, &relaxed.w, None, n);
                let mut ws = warm_into(relaxed, WARM_MU_FIXED);
                project(&mut ws.w, &pattern);
                (runner.run_fixed(&pattern, ws), pattern)
            } else {
                (relaxed, free.clone())
            }
        }
    };
    if inst.options.same_sign_torques {
        let rounds = if warm.is_some() {
            opts.warm_refine_rounds
        } else {
            opts.refine_rounds
        };
        for round in 0..rounds {
            if t0.elapsed().as_secs_f64() > opts.max_time_s {
                break;
            }
            let delta = inst.limits.torque_rate_max * inst.horizon.dt / TORQUE_UNIT;
            let min_gain = FLIP_MIN_GAIN_REL * res.objective.abs().max(1.0);
            let flips = flip_candidates(inst, &res, &pattern, delta, min_gain);
            runner.obs.flip_candidates(round, &flips);
            if flips.is_empty() {
                break;
            }
            // trial sets: all non-adjacent candidates (strongest first), then
            // single candidates
            let mut trials: Vec<Vec<usize>> = Vec::new();
            // both-zero stages flip together (a run of them is one event);
            // switch-point moves only where no neighbour moves too
            let mut set: Vec<usize> = flips
                .iter()
                .filter(|c| c.both_zero)
                .map(|c| c.stage)
                .collect();
            for c in &flips {
                let k = c.stage;
                if !c.both_zero && !set.iter().any(|&j| j + 1 == k || k + 1 == j) {
                    set.push(k);
                }
            }
            trials.push(set);
            let singles = if warm.is_some() {
                0
            } else {
                opts.max_single_flips
            };
            for k in flips.iter().take(singles).map(|c| c.stage) {
                if trials.iter().all(|t| t != &vec![k]) {
                    trials.push(vec![k]);
                }
            }
            let mut improved = false;
            for t in trials {
                if t0.elapsed().as_secs_f64() > opts.max_time_s {
                    break;
                }
                let mut p2 = pattern.clone();
                for &k in &t {
                    p2[k] = match p2[k] {
                        SignPattern::Positive => SignPattern::Negative,
                        SignPattern::Negative => SignPattern::Positive,
                        SignPattern::Free => SignPattern::Free,
                    };
                }
                let ws = warm_from(&res, WARM_MU_REFINE);
                let r2 = runner.run(PhaseKind::Refinement, &p2, &ws);
                let significant = r2.objective
                    < res.objective - FLIP_SIGNIFICANT_REL * res.objective.abs().max(1.0);
                if better(&r2, &res) && (significant || !res.status.is_success()) {
                    res = r2;
                    pattern = p2;
                    improved = true;
                    break;
                }
            }
            if !improved {
                break;
            }
        }
    }
    runner.finish(res, pattern)
}

/// Shift a primal–dual point by `steps` stages for the next MPC update:
/// stage k takes stage k+steps; beyond the end the last input and the last
/// stage's state and slacks are repeated.
pub fn shift(pd: &PrimalDual, steps: usize) -> PrimalDual {
    let n = pd.w.len() - 1;
    let mut out = pd.clone();
    for k in 0..=n {
        let src = (k + steps).min(n);
        // states from `src`, inputs from the last stage that has them
        out.w[k][var::STATES].copy_from_slice(&pd.w[src][var::STATES]);
        if k < n {
            let usrc = src.min(n - 1);
            out.w[k][var::INPUTS].copy_from_slice(&pd.w[usrc][var::INPUTS]);
        }
        out.lam[k].copy_from_slice(&pd.lam[src]);
        // row multipliers: control rows from the last stage that has
        // them, state rows (the last rows of every stage k ≥ 1) from `src`
        for (dst, srcv) in [(&mut out.z_lo, &pd.z_lo), (&mut out.z_hi, &pd.z_hi)] {
            if k < n {
                let csrc = src.min(n - 1);
                dst[k][row::CTRL].copy_from_slice(&srcv[csrc][row::CTRL]);
            }
            if k >= 1 {
                let st = &srcv[src];
                let from = row::state_rows(st.len());
                let to = row::state_rows(dst[k].len());
                let mut rows = [0.0; row::N_STATE];
                rows.copy_from_slice(&st[from]);
                dst[k][to].copy_from_slice(&rows);
            }
        }
    }
    out
}

/// [`shift`] followed by a re-simulation of the tail: the last `steps`
/// stages' states are rolled out with the instance's dynamics from the
/// repeated last input, so the warm start is dynamically consistent.
pub fn shift_for(inst: &OcpInstance, pd: &PrimalDual, steps: usize) -> PrimalDual {
    use crate::solver::{OcpProblem, StageValues};
    let mut out = shift(pd, steps);
    let n = inst.n();
    let prob = EcoOcp::new(inst);
    let mut v = StageValues {
        cost: 0.0,
        f: vec![0.0; var::NX],
        g: vec![0.0; prob.dims(1).ng],
    };
    let start = n.saturating_sub(steps + 1);
    for k in start..n {
        if prob.eval_values(k, &out.w[k], &mut v).is_err() {
            break;
        }
        out.w[k + 1][var::STATES].copy_from_slice(&v.f);
    }
    out
}
