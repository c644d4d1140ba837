//! The eco-driving model predictive controller (SPEC §5–6).
//!
//! At each update (every `update_interval_s`) the controller measures
//! d, v, SOC and the torques applied now, reads `U_oc` and `R_b` from the
//! battery state, predicts the lead over the horizon, enumerates the
//! signal-window candidates ([`windows`]), solves each candidate's OCP
//! ([`crate::ocp`]) warm-started from the previous solution shifted by the
//! update interval, and keeps the cheapest successful plan. A failed or
//! late update falls back to the shifted previous plan, then to a safe
//! car-following law with the rule-based split ([`fallback`]); every
//! fallback is counted.

pub mod build;
pub mod fallback;
pub mod noise;
pub mod prediction;
pub mod windows;

use crate::car::Car;
use crate::models::PlantInput;
use crate::ocp::solve::{
    initial_guess, shift_for, solve_instance_with, to_trajectory, OcpResult, OcpWorkspace,
    PrimalDual, SolveOptions,
};
use crate::ocp::OcpInstance;
use crate::scenario::Road;
use build::build_instance;
pub use build::Measured;
pub use prediction::Prediction;
use serde::Serialize;
use std::time::Instant;
use windows::{candidates, Choice, Kinematics};

/// Largest constraint violation (own units) of a plan the controller
/// accepts from a solve that did not converge.
pub const FEASIBILITY_TOL: f64 = 1e-6;

/// Where the inputs of the current plan come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PlanSource {
    /// This update's OCP solution.
    Mpc,
    /// The previous plan, shifted (this update failed).
    ShiftedPlan,
    /// The car-following law (no usable plan).
    CarFollowing,
}

/// The plan the plant executes until the next update.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Time of the plan's first step, s.
    pub t0_s: f64,
    /// Planned inputs per step of `dt_s` (empty when the car-following law
    /// drives, which is evaluated step by step on the measured state).
    pub inputs: Vec<PlantInput>,
    /// Planned front-bumper positions at the steps' starts, k = 0..=n, m
    /// (empty when no trajectory was planned: car-following law, or a
    /// shifted plan).
    pub positions_m: Vec<f64>,
    /// Planned speeds at the steps' starts, k = 0..=n, m/s (as
    /// `positions_m`).
    pub speeds_mps: Vec<f64>,
    /// Origin of the plan.
    pub source: PlanSource,
}

/// A fault to inject at one MPC update, for robustness studies: the
/// controller must still complete the run through its fallback chain and
/// count the fallback ([`Mpc::inject_fault`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum Fault {
    /// Every candidate's solve is treated as failed (status
    /// `injected_failure`).
    SolverFailure,
    /// Every candidate's solve returns NaN (objective and trajectory):
    /// rejected by the controller's check of the result (status
    /// `non_finite`), as a real non-finite result would be.
    NonFinite,
    /// Every candidate's solve stops on its iteration limit short of a
    /// usable point (status `max_iterations`).
    IterationLimit,
    /// Every candidate's solve stops on its time budget short of a usable
    /// point (status `max_time`).
    TimeLimit,
}

/// A candidate's window choice per intersection, in route order: the
/// signal's id and the opening time (s) of the window crossed, or `None`
/// for "later". Candidates are told apart across updates by these choices.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WindowChoices(pub Vec<(String, Option<f64>)>);

impl WindowChoices {
    /// Whether every intersection is crossed (no "later").
    pub fn crosses_all(&self) -> bool {
        self.0.iter().all(|(_, c)| c.is_some())
    }

    /// Whether some intersection is decided differently from `other`
    /// (crossed in another window, or crossed in one and waited in the
    /// other).
    pub fn conflicts_with(&self, other: &WindowChoices) -> bool {
        self.0
            .iter()
            .any(|(j, c)| other.0.iter().any(|(i, pc)| i == j && pc != c))
    }
}

/// One signal-window candidate of an update: its choices, a readable
/// label (e.g. `S3@42s|S4:later`) and its OCP.
#[derive(Debug, Clone)]
pub struct CandidateOcp {
    /// Label for reports.
    pub label: String,
    /// The window choices (the candidate's identity).
    pub choices: WindowChoices,
    /// The OCP of this candidate.
    pub instance: OcpInstance,
}

/// What one candidate's solve gave, for observers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CandidateRecord {
    /// Update time, s.
    pub t_s: f64,
    /// Candidate label.
    pub label: String,
    /// Warm-started from its own previous solution.
    pub own_warm_start: bool,
    /// Interior-point iterations (all phases, retries included).
    pub iterations: usize,
    /// Interior-point solves (phases).
    pub phases: usize,
    /// Solver status.
    pub status: String,
    /// Objective of the returned point.
    pub objective: f64,
    /// Largest constraint violation of the returned point.
    pub max_violation: f64,
    /// The point is a usable plan (converged, or feasible).
    pub usable: bool,
}

/// Receives the controller's records as they happen: every candidate solve
/// and every finished update. Implement it to log, count or plot; the
/// library itself never prints.
pub trait MpcObserver: Send {
    /// A candidate was solved.
    fn candidate(&mut self, _record: &CandidateRecord) {}
    /// An update finished.
    fn update(&mut self, _record: &UpdateRecord) {}
}

/// An observer that keeps every record.
#[derive(Debug, Clone, Default)]
pub struct RecordingObserver {
    /// Candidate solves in order.
    pub candidates: Vec<CandidateRecord>,
    /// Updates in order.
    pub updates: Vec<UpdateRecord>,
}

impl MpcObserver for RecordingObserver {
    fn candidate(&mut self, record: &CandidateRecord) {
        self.candidates.push(record.clone());
    }
    fn update(&mut self, record: &UpdateRecord) {
        self.updates.push(record.clone());
    }
}

impl Plan {
    /// Planned input at time `t_s`, if the plan covers it.
    pub fn input_at(&self, t_s: f64, dt_s: f64) -> Option<PlantInput> {
        let k = ((t_s - self.t0_s) / dt_s + 1e-6).floor();
        if k < 0.0 {
            return None;
        }
        self.inputs.get(k as usize).copied()
    }
}

/// What happened at one update.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UpdateRecord {
    /// Update time, s.
    pub t_s: f64,
    /// Status of the chosen candidate's solve (or of the last tried).
    pub status: String,
    /// Wall time of all candidate solves of this update, s.
    pub solve_time_s: f64,
    /// Interior-point iterations over all candidates.
    pub iterations: usize,
    /// Candidates solved.
    pub candidates: usize,
    /// Candidates skipped because their objective's lower bound
    /// ([`OcpInstance::objective_lower_bound`]) was not below the best plan
    /// already found.
    pub pruned: usize,
    /// Label of the chosen window combination.
    pub chosen: String,
    /// Objective of the chosen plan.
    pub objective: f64,
    /// Plan source after this update.
    pub source: PlanSource,
    /// The hard no-overlap row (`gap_hard_min`) is infeasible for this
    /// update's prediction: some predicted lead rear is closer than the ego
    /// can stay behind even braking at `a_min` from now, or the chosen (or,
    /// when every candidate failed, the least-violating) solve's trajectory
    /// violates that row by more than 1 mm.
    pub hard_gap_infeasible: bool,
}

/// Controller settings not in the preset.
#[derive(Debug, Clone)]
pub struct MpcOptions {
    /// OCP solve options (per candidate).
    pub solve: SolveOptions,
    /// Interior-point iterations (all phases, cold retry included) of the
    /// first candidate — the window chosen at the previous update when it
    /// is still a candidate. Deterministic bound of an update's effort; a
    /// candidate that runs out is used if its point is feasible, otherwise
    /// it counts as failed.
    pub first_max_iter: usize,
    /// The same for each candidate solved after the first one (SPEC §11.3:
    /// a losing candidate must not cost seconds).
    pub secondary_max_iter: usize,
}

impl Default for MpcOptions {
    fn default() -> Self {
        Self {
            solve: SolveOptions {
                max_time_s: 0.5,
                // The plan is re-solved every second: a scaled KKT error of
                // 1e-6 suffices, and the relaxed solve only picks the sign
                // pattern (docs/CONTROLLER.md).
                ipm: crate::solver::Options {
                    tol: 1e-6,
                    ..SolveOptions::default().ipm
                },
                relaxed_tol: Some(1e-2),
                phase_push_to_centre: true,
                // Refinement rounds after a warm solve buy nothing a
                // 1 s re-plan would keep (docs/CONTROLLER.md, tuning log).
                warm_refine_rounds: 0,
                ..SolveOptions::default()
            },
            first_max_iter: 60,
            secondary_max_iter: 25,
        }
    }
}

/// The eco-driving MPC (see the module docs). It implements
/// [`crate::Controller`]; [`Mpc::last_record`] tells what the last update
/// did.
///
/// ```
/// use ecodrive::mpc::{Measured, Mpc, MpcOptions, Prediction};
/// use ecodrive::{Car, Controller, Road};
///
/// let car = Car::defaults()?;
/// let mut mpc = Mpc::new(&car, MpcOptions::default());
/// let n = car.config().horizon_steps();
/// let dt = car.config().controller.dt_s;
/// // A lead 30 m ahead cruising at 12 m/s; no signals, flat road.
/// let lead = Prediction::constant_speed(30.0, 12.0, n, dt);
/// let now = Measured {
///     d_m: 0.0, v_mps: 12.0, soc: 0.8, temp_c: 25.0, t_front_nm: 20.0, t_rear_nm: 20.0,
/// };
/// let plan = mpc.update(0.0, &now, &lead, &Road::default());
/// assert_eq!(plan.inputs.len(), n);
/// assert_eq!(mpc.last_record().unwrap().status, "optimal");
/// # Ok::<(), ecodrive::Error>(())
/// ```
pub struct Mpc {
    car: Car,
    opts: MpcOptions,
    /// The chosen plan's primal–dual point (warm start of new candidates).
    warm: Option<PrimalDual>,
    /// The previous update's solutions of every candidate that produced a
    /// usable plan: a candidate that was solved last time starts from its
    /// own shifted solution, not the chosen one's.
    warm_by_choices: Vec<(WindowChoices, PrimalDual)>,
    ws: OcpWorkspace,
    plan: Option<Plan>,
    /// Positions of the last successful plan: (its time s, d_k m).
    plan_positions: Option<(f64, Vec<f64>)>,
    /// The window choices of the last chosen plan (`None` before the first
    /// plan and after a reset).
    last_choice: Option<WindowChoices>,
    /// The choices new candidates are compared with; empty after an update
    /// that fell back (its new candidates start from the least violating
    /// attempt, with no choices to compare), while `last_choice` keeps the
    /// old ones.
    compare_choices: WindowChoices,
    fault: Option<Fault>,
    observer: Option<Box<dyn MpcObserver>>,
    last_record: Option<UpdateRecord>,
    last_instance: Option<OcpInstance>,
}

/// A solved candidate kept while an update compares them.
struct Attempt {
    candidate: CandidateOcp,
    result: OcpResult,
}

impl Mpc {
    /// A controller for `car` (the car's plant is what it measures; its
    /// surrogates are what it plans with).
    pub fn new(car: &Car, opts: MpcOptions) -> Self {
        Self {
            car: car.clone(),
            opts,
            warm: None,
            warm_by_choices: Vec::new(),
            ws: OcpWorkspace::default(),
            plan: None,
            plan_positions: None,
            last_choice: None,
            compare_choices: WindowChoices::default(),
            fault: None,
            observer: None,
            last_record: None,
            last_instance: None,
        }
    }

    /// Send every candidate and update record to `observer` from now on.
    pub fn set_observer(&mut self, observer: Box<dyn MpcObserver>) {
        self.observer = Some(observer);
    }

    /// Take the observer back.
    pub fn take_observer(&mut self) -> Option<Box<dyn MpcObserver>> {
        self.observer.take()
    }

    /// Inject `fault` into the next update only (robustness studies).
    pub fn inject_fault(&mut self, fault: Fault) {
        self.fault = Some(fault);
    }

    /// The car.
    pub fn car(&self) -> &Car {
        &self.car
    }

    /// The record of the last update.
    pub fn last_record(&self) -> Option<&UpdateRecord> {
        self.last_record.as_ref()
    }

    /// The OCP of the candidate chosen at the last update that found a plan.
    pub fn last_instance(&self) -> Option<&OcpInstance> {
        self.last_instance.as_ref()
    }

    /// Forget the warm start and the plan (after a safety intervention).
    pub fn reset(&mut self) {
        self.warm = None;
        self.warm_by_choices.clear();
        self.plan = None;
        self.plan_positions = None;
        self.last_choice = None;
        self.compare_choices = WindowChoices::default();
    }

    /// The signal-window candidates of an update at `t_s` with their OCPs,
    /// earliest crossing first, "later" last.
    pub fn candidates(
        &self,
        t_s: f64,
        x: &Measured,
        pred: &Prediction,
        road: &Road,
    ) -> Vec<CandidateOcp> {
        let cfg = self.car.config();
        let c = &cfg.controller;
        let n = cfg.horizon_steps();
        let kin = Kinematics {
            d0: x.d_m,
            v0: x.v_mps,
            decel: -c.a_min_mps2,
            accel: c.a_max_mps2,
            v_max: c.v_max_mps,
        };
        let screen = |yellow_is_red: bool| {
            candidates(
                road,
                t_s,
                n,
                c.dt_s,
                &kin,
                &pred.rear_m,
                c.gap_hard_min_m,
                yellow_is_red,
            )
        };
        let mut cands = screen(c.yellow_is_red);
        if cands.is_empty() {
            // Dilemma zone: no window is reachable with yellow as red; allow
            // crossing on yellow (never on red).
            cands = screen(false);
        }
        let positions = self.guess_positions(t_s, x, n, c.dt_s);
        cands
            .iter()
            .map(|cand| CandidateOcp {
                label: cand.label(road),
                choices: WindowChoices(
                    cand.choices
                        .iter()
                        .map(|(i, _, ch)| {
                            let open = match ch {
                                Choice::Cross(w) => Some(w.start_s),
                                Choice::Later => None,
                            };
                            (road.signals[*i].id.clone(), open)
                        })
                        .collect(),
                ),
                instance: build_instance(
                    cfg,
                    self.car.plant(),
                    self.car.surrogates(),
                    road,
                    x,
                    pred,
                    &positions,
                    (&cand.upper, &cand.lower),
                ),
            })
            .collect()
    }

    /// The controller's guess of its positions over the horizon (k = 0..n):
    /// the last plan's, shifted to now and offset to the measured position,
    /// extended at its final speed; without a plan, cruising at the
    /// measured speed.
    fn guess_positions(&self, t_s: f64, x: &Measured, n: usize, dt: f64) -> Vec<f64> {
        if let Some((t0, d)) = &self.plan_positions {
            let k0 = ((t_s - t0) / dt).round();
            if k0 >= 0.0 && (k0 as usize) < d.len() {
                let k0 = k0 as usize;
                let offset = x.d_m - d[k0];
                let last = d.len() - 1;
                let v_end = if last > 0 {
                    (d[last] - d[last - 1]) / dt
                } else {
                    0.0
                };
                return (0..=n)
                    .map(|k| {
                        let j = k0 + k;
                        if j <= last {
                            d[j] + offset
                        } else {
                            d[last] + offset + v_end * (j - last) as f64 * dt
                        }
                    })
                    .collect();
            }
        }
        (0..=n).map(|k| x.d_m + x.v_mps * k as f64 * dt).collect()
    }

    /// The candidates in solve order: the previous choice goes first when
    /// it crosses every intersection (the likeliest winner, and the warm
    /// start fits it best); a previous "wait" does not, so that a window
    /// opening gets the full budget.
    fn solve_order(&self, mut cands: Vec<CandidateOcp>) -> Vec<CandidateOcp> {
        if let Some(prev) = self.last_choice.as_ref().filter(|p| p.crosses_all()) {
            if let Some(i) = cands.iter().position(|c| c.choices == *prev) {
                let c = cands.remove(i);
                cands.insert(0, c);
            }
        }
        cands
    }

    /// The warm start of `cand`: its own previous solution if it was solved
    /// at the last update, else the chosen plan's; shifted by the update
    /// interval, its tail re-simulated with this instance's dynamics.
    ///
    /// A candidate that decides an intersection differently from the
    /// previous plan (cross instead of wait, or another window) starts cold
    /// when the shifted previous plan violates its constraints more than
    /// the cold guess does.
    fn warm_start(
        &self,
        cand: &CandidateOcp,
        prev: Option<&PrimalDual>,
        prev_by_choices: &[(WindowChoices, PrimalDual)],
        compare: &WindowChoices,
        shift_steps: usize,
    ) -> (Option<PrimalDual>, bool) {
        let inst = &cand.instance;
        let own = prev_by_choices
            .iter()
            .find(|(c, _)| *c == cand.choices)
            .map(|(_, pd)| pd);
        let mut warm = own.or(prev).map(|pd| shift_for(inst, pd, shift_steps));
        if own.is_none() && cand.choices.conflicts_with(compare) {
            if let Some(w) = &warm {
                let viol = |w: &[Vec<f64>]| inst.evaluate(&to_trajectory(inst, w)).max_violation;
                // both below the feasibility tolerance is a tie (kept warm):
                // the rest is round-off
                if viol(&initial_guess(inst)).max(FEASIBILITY_TOL) < viol(&w.w) {
                    warm = None;
                }
            }
        }
        (warm, own.is_some())
    }

    /// One MPC update at time `t_s` from the measured state `x`: the plan
    /// and what happened.
    fn plan_update(
        &mut self,
        t_s: f64,
        x: &Measured,
        pred: &Prediction,
        road: &Road,
    ) -> (Plan, UpdateRecord) {
        let t0 = Instant::now();
        let cfg = self.car.config().clone();
        let c = &cfg.controller;
        let shift_steps = (c.update_interval_s / c.dt_s).round() as usize;
        let prev = self.warm.take();
        let prev_by_choices = std::mem::take(&mut self.warm_by_choices);
        let fault = self.fault.take();
        let mut best: Option<Attempt> = None;
        let mut least_bad: Option<Attempt> = None;
        let (mut iterations, mut n_cand, mut pruned) = (0, 0, 0);
        let mut last_status = String::from("no_candidate");
        let cands = self.solve_order(self.candidates(t_s, x, pred, road));
        let mut first = self.opts.solve.clone();
        first.max_total_iter = first.max_total_iter.min(self.opts.first_max_iter);
        let mut secondary = self.opts.solve.clone();
        secondary.max_total_iter = secondary.max_total_iter.min(self.opts.secondary_max_iter);
        let compare = std::mem::take(&mut self.compare_choices);
        for (i, cand) in cands.into_iter().enumerate() {
            // SPEC §11.3: a candidate whose objective cannot get below the
            // best plan found so far is not solved (the bound is rigorous,
            // so this never changes the choice).
            if let Some(b) = &best {
                if cand.instance.objective_lower_bound() >= b.result.objective {
                    pruned += 1;
                    continue;
                }
            }
            n_cand += 1;
            let opts = if i == 0 { &first } else { &secondary };
            let (warm, own_warm) = self.warm_start(
                &cand,
                prev.as_ref(),
                &prev_by_choices,
                &compare,
                shift_steps,
            );
            let inst = &cand.instance;
            let mut res = solve_instance_with(&mut self.ws, inst, opts, warm.as_ref());
            // The warm start carries the previous plan's torque sign pattern;
            // for a different window (stop instead of go) it can be the wrong
            // quadrant. A warm solve that fails is retried cold.
            if i == 0
                && warm.is_some()
                && !res.status.is_success()
                && res.max_violation > FEASIBILITY_TOL
                && res.iterations < first.max_total_iter
            {
                iterations += res.iterations;
                let mut retry = first.clone();
                retry.max_total_iter -= res.iterations;
                res = solve_instance_with(&mut self.ws, inst, &retry, None);
            }
            iterations += res.iterations;
            match fault {
                Some(Fault::NonFinite) => {
                    res.objective = f64::NAN;
                    for u in res.traj.u.iter_mut() {
                        *u = [f64::NAN; 3];
                    }
                }
                Some(Fault::IterationLimit) => res.status = crate::solver::Status::MaxIterations,
                Some(Fault::TimeLimit) => res.status = crate::solver::Status::MaxTime,
                Some(Fault::SolverFailure) | None => {}
            }
            // A solve whose objective or trajectory is not finite is never
            // used, whatever its status says.
            let finite = res.objective.is_finite()
                && res.traj.u.iter().flatten().all(|v| v.is_finite())
                && res.traj.x.iter().flatten().all(|v| v.is_finite());
            last_status = if finite {
                res.status.as_str().to_string()
            } else {
                "non_finite".to_string()
            };
            // A feasible point is a usable plan even when the solver stopped
            // on its iteration budget (the budget of the secondary
            // candidates, or of a hard instance): rank it by its objective.
            // An injected fault never gives one.
            let usable = finite
                && (res.status.is_success() || res.max_violation <= FEASIBILITY_TOL)
                && fault.is_none();
            if let Some(obs) = self.observer.as_mut() {
                obs.candidate(&CandidateRecord {
                    t_s,
                    label: cand.label.clone(),
                    own_warm_start: own_warm,
                    iterations: res.iterations,
                    phases: res.phases,
                    status: last_status.clone(),
                    objective: res.objective,
                    max_violation: res.max_violation,
                    usable,
                });
            }
            if usable {
                self.warm_by_choices
                    .push((cand.choices.clone(), res.primal_dual.clone()));
                if best
                    .as_ref()
                    .is_none_or(|b| res.objective < b.result.objective)
                {
                    best = Some(Attempt {
                        candidate: cand,
                        result: res,
                    });
                }
            } else if finite
                && least_bad
                    .as_ref()
                    .is_none_or(|b| res.max_violation < b.result.max_violation)
            {
                least_bad = Some(Attempt {
                    candidate: cand,
                    result: res,
                });
            }
        }
        let solve_time_s = t0.elapsed().as_secs_f64();
        let (plan, status, chosen, objective, hard_gap_infeasible) = match best {
            Some(Attempt { candidate, result }) => {
                let plan = Plan {
                    t0_s: t_s,
                    inputs: result
                        .traj
                        .u
                        .iter()
                        .map(|&[t_front_nm, t_rear_nm, brake_n]| PlantInput {
                            t_front_nm,
                            t_rear_nm,
                            brake_n,
                        })
                        .collect(),
                    positions_m: result.traj.x.iter().map(|&[d, _, _]| d).collect(),
                    speeds_mps: result.traj.x.iter().map(|&[_, v, _]| v).collect(),
                    source: PlanSource::Mpc,
                };
                self.warm = Some(result.primal_dual.clone());
                self.plan_positions = Some((t_s, plan.positions_m.clone()));
                let violated =
                    hard_gap_violated(&candidate.instance, &result.traj, c.gap_hard_min_m);
                self.last_instance = Some(candidate.instance);
                self.last_choice = Some(candidate.choices.clone());
                self.compare_choices = candidate.choices;
                let status = result.status.as_str().to_string();
                (plan, status, candidate.label, result.objective, violated)
            }
            None => {
                // The next update's new candidates start from the least
                // violating attempt with no choices to compare
                // (`compare_choices` stays empty; docs/CONTROLLER.md).
                self.warm = least_bad.as_ref().map(|b| b.result.primal_dual.clone());
                let hard_gap = least_bad.as_ref().is_some_and(|b| {
                    hard_gap_violated(&b.candidate.instance, &b.result.traj, c.gap_hard_min_m)
                });
                let status = match fault {
                    Some(Fault::SolverFailure) => "injected_failure".to_string(),
                    _ => last_status,
                };
                // Fallback 1: the previous plan shifted, if it still covers an interval.
                let dt = c.dt_s;
                let fallback = self.plan.as_ref().and_then(|p| {
                    let k0 = ((t_s - p.t0_s) / dt).round() as usize;
                    (p.source != PlanSource::CarFollowing && p.inputs.len() >= k0 + shift_steps)
                        .then(|| Plan {
                            t0_s: t_s,
                            inputs: p.inputs[k0..].to_vec(),
                            positions_m: Vec::new(),
                            speeds_mps: Vec::new(),
                            source: PlanSource::ShiftedPlan,
                        })
                });
                let plan = fallback.unwrap_or(Plan {
                    t0_s: t_s,
                    inputs: Vec::new(),
                    positions_m: Vec::new(),
                    speeds_mps: Vec::new(),
                    source: PlanSource::CarFollowing,
                });
                (plan, status, "fallback".to_string(), f64::NAN, hard_gap)
            }
        };
        let hard_gap_infeasible = hard_gap_infeasible
            || hard_gap_unreachable(
                x.d_m,
                x.v_mps,
                -build::HARD_GAP_BRAKING_SHARE * c.a_min_mps2,
                c.dt_s,
                &pred.rear_m,
                c.gap_hard_min_m,
            );
        self.plan = Some(plan.clone());
        let rec = UpdateRecord {
            t_s,
            status,
            solve_time_s,
            iterations,
            candidates: n_cand,
            pruned,
            chosen,
            objective,
            source: plan.source,
            hard_gap_infeasible,
        };
        if let Some(obs) = self.observer.as_mut() {
            obs.update(&rec);
        }
        (plan, rec)
    }
}

impl crate::Controller for Mpc {
    fn update(
        &mut self,
        t_s: f64,
        measured: &Measured,
        prediction: &Prediction,
        road: &Road,
    ) -> Plan {
        let (plan, rec) = self.plan_update(t_s, measured, prediction, road);
        self.last_record = Some(rec);
        plan
    }

    fn reset(&mut self) {
        Mpc::reset(self);
    }

    fn last_record(&self) -> Option<&UpdateRecord> {
        self.last_record.as_ref()
    }
}

/// Whether `traj` violates the hard no-overlap row
/// `d_k ≤ lead_k − gap_m` of the prediction in `inst` by more than 1 mm at
/// some k = 1..n (`gap_m` from the preset: a repaired instance no longer
/// carries the row itself, see [`build::repair_hard_gap`]).
pub fn hard_gap_violated(inst: &OcpInstance, traj: &crate::ocp::Trajectory, gap_m: f64) -> bool {
    traj.x
        .iter()
        .zip(&inst.lead.d)
        .skip(1)
        .any(|(x, ld)| x[0] > ld - gap_m + build::HARD_GAP_TOL_M)
}

/// Whether the predicted lead rear `rear_m[k]` (m, k = 0..n at step `dt_s`)
/// comes closer than `gap_m` to the ego at some k even if the ego, at
/// `d0_m` with `v0_mps`, brakes at `decel_mps2` (> 0) from now in the OCP's
/// discrete dynamics (`d_{k+1} = d_k + dt·v_k`, speed clamped at 0).
pub fn hard_gap_unreachable(
    d0_m: f64,
    v0_mps: f64,
    decel_mps2: f64,
    dt_s: f64,
    rear_m: &[f64],
    gap_m: f64,
) -> bool {
    let n = rear_m.len().saturating_sub(1);
    let env = build::braking_envelope(d0_m, v0_mps, decel_mps2, dt_s, n);
    rear_m
        .iter()
        .zip(&env)
        .skip(1)
        .any(|(r, e)| *e > r - gap_m + build::HARD_GAP_TOL_M)
}
