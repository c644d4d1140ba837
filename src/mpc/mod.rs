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

use crate::config::VehicleConfig;
use crate::models::drivetrain::Surrogates;
use crate::models::{Plant, PlantInput};
use crate::ocp::solve::{
    initial_guess, shift_for, solve_instance_with, to_trajectory, OcpWorkspace, PrimalDual,
    SolveOptions,
};
use crate::ocp::OcpInstance;
use crate::scenario::Scenario;
use build::{build_instance, Measured};
use prediction::Prediction;
use serde::Serialize;
use std::time::Instant;
use windows::{candidates, Choice, Kinematics};

/// A candidate's choice per intersection: (signal index, opening time s
/// of the window crossed, or `None` for "later").
type Choices = Vec<(usize, Option<f64>)>;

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
    /// Planned inputs per step (empty for the car-following law).
    pub inputs: Vec<PlantInput>,
    /// Origin of the plan.
    pub source: PlanSource,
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
    /// Test hook: updates (by index) whose solve is treated as failed.
    pub inject_failures: Vec<usize>,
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
                // Measured on analog-11084: 18 of 158 warm refinement trials
                // improved J, by at most 4.4e-7·|J|, and R_SOC did not move
                // in the fourth decimal without them (docs/CONTROLLER.md).
                warm_refine_rounds: 0,
                ..SolveOptions::default()
            },
            first_max_iter: 60,
            secondary_max_iter: 25,
            inject_failures: Vec::new(),
        }
    }
}

/// The MPC controller.
pub struct Mpc<'a> {
    cfg: &'a VehicleConfig,
    plant: &'a Plant,
    surrogates: &'a Surrogates,
    opts: MpcOptions,
    warm: Option<PrimalDual>,
    /// The previous update's solutions of every candidate that produced a
    /// usable plan, by candidate label: a candidate that was solved last
    /// time starts from its own shifted solution, not the chosen one's.
    warm_by_label: Vec<(String, PrimalDual)>,
    ws: OcpWorkspace,
    plan: Option<Plan>,
    /// Positions of the last successful plan: (its time s, d_k m).
    plan_positions: Option<(f64, Vec<f64>)>,
    last_choice: Option<String>,
    /// The choices of `last_choice`; empty after an update that fell back
    /// (its new candidates start from the least violating attempt, with no
    /// choices to compare), while `last_choice` keeps the old label.
    last_choices: Choices,
    updates: usize,
    /// The last update's OCP instance of the chosen candidate (for export).
    pub last_instance: Option<OcpInstance>,
}

impl<'a> Mpc<'a> {
    /// A controller for `cfg` driving `plant`, planning with `surrogates`.
    pub fn new(
        cfg: &'a VehicleConfig,
        plant: &'a Plant,
        surrogates: &'a Surrogates,
        opts: MpcOptions,
    ) -> Self {
        Self {
            cfg,
            plant,
            surrogates,
            opts,
            warm: None,
            warm_by_label: Vec::new(),
            ws: OcpWorkspace::default(),
            plan: None,
            plan_positions: None,
            last_choice: None,
            last_choices: Vec::new(),
            updates: 0,
            last_instance: None,
        }
    }

    /// Count an update that the closed loop skipped (the safety layer was
    /// braking): keeps the update indices of `MpcOptions::inject_failures`
    /// aligned with the schedule.
    pub fn skip_update(&mut self) {
        self.updates += 1;
    }

    /// Run update number `index` now (an update the closed loop skipped
    /// and needs after all, [`crate::sim`]): the same as [`Mpc::update`]
    /// with the update counter at `index` (for `inject_failures`).
    pub fn replay_update(
        &mut self,
        index: usize,
        sc: &Scenario,
        t_s: f64,
        x: &Measured,
        pred: &Prediction,
    ) -> (Plan, UpdateRecord) {
        let now = self.updates;
        self.updates = index;
        let out = self.update(sc, t_s, x, pred);
        self.updates = now;
        out
    }

    /// Forget the warm start and the plan (after a safety intervention).
    pub fn reset(&mut self) {
        self.warm = None;
        self.warm_by_label.clear();
        self.plan = None;
        self.plan_positions = None;
        self.last_choice = None;
        self.last_choices.clear();
    }

    /// The OCP instances of all candidates at an update (for export/tests).
    pub fn instances(
        &self,
        sc: &Scenario,
        t_s: f64,
        x: &Measured,
        pred: &Prediction,
    ) -> Vec<(String, OcpInstance)> {
        self.candidate_instances(sc, t_s, x, pred)
            .into_iter()
            .map(|(label, _, inst)| (label, inst))
            .collect()
    }

    /// [`Mpc::instances`] with each candidate's choices: (signal index,
    /// opening time s of the window crossed, or `None` for "later").
    fn candidate_instances(
        &self,
        sc: &Scenario,
        t_s: f64,
        x: &Measured,
        pred: &Prediction,
    ) -> Vec<(String, Choices, OcpInstance)> {
        let c = &self.cfg.controller;
        let n = self.cfg.horizon_steps();
        let kin = Kinematics {
            d0: x.d_m,
            v0: x.v_mps,
            decel: -c.a_min_mps2,
            accel: c.a_max_mps2,
            v_max: c.v_max_mps,
        };
        let mut cands = candidates(
            sc,
            t_s,
            n,
            c.dt_s,
            &kin,
            &pred.rear_m,
            c.gap_hard_min_m,
            c.yellow_is_red,
        );
        if cands.is_empty() {
            // Dilemma zone: no window is reachable with yellow as red; allow
            // crossing on yellow (never on red).
            cands = candidates(
                sc,
                t_s,
                n,
                c.dt_s,
                &kin,
                &pred.rear_m,
                c.gap_hard_min_m,
                false,
            );
        }
        let positions = self.guess_positions(t_s, x, n, c.dt_s);
        cands
            .iter()
            .map(|cand| {
                (
                    cand.label(sc),
                    cand.choices
                        .iter()
                        .map(|(i, _, c)| {
                            (
                                *i,
                                match c {
                                    Choice::Cross(w) => Some(w.start_s),
                                    Choice::Later => None,
                                },
                            )
                        })
                        .collect(),
                    build_instance(
                        self.cfg,
                        self.plant,
                        self.surrogates,
                        sc,
                        x,
                        pred,
                        &positions,
                        (&cand.upper, &cand.lower),
                    ),
                )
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

    /// One MPC update at time `t_s` from the measured state `x`.
    pub fn update(
        &mut self,
        sc: &Scenario,
        t_s: f64,
        x: &Measured,
        pred: &Prediction,
    ) -> (Plan, UpdateRecord) {
        let t0 = Instant::now();
        let c = &self.cfg.controller;
        let shift_steps = (c.update_interval_s / c.dt_s).round() as usize;
        let prev = self.warm.take();
        let prev_by_label = std::mem::take(&mut self.warm_by_label);
        let inject = self.opts.inject_failures.contains(&self.updates);
        self.updates += 1;
        let mut best: Option<(
            f64,
            String,
            Choices,
            crate::ocp::solve::OcpResult,
            OcpInstance,
        )> = None;
        let mut least_bad: Option<(f64, String, crate::ocp::solve::OcpResult, OcpInstance)> = None;
        let (mut iterations, mut n_cand) = (0, 0);
        let mut last_status = String::from("no_candidate");
        let mut cands = self.candidate_instances(sc, t_s, x, pred);
        // Candidates come earliest crossing first, "later" last. The
        // previous choice goes first when it is a crossing (the likeliest
        // winner, and the warm start fits it best); a previous "wait" does
        // not, so that a window opening gets the full budget.
        if let Some(prev) = self.last_choice.as_deref().filter(|p| !p.contains("later")) {
            if let Some(i) = cands.iter().position(|(l, _, _)| l == prev) {
                let c = cands.remove(i);
                cands.insert(0, c);
            }
        }
        let mut first = self.opts.solve.clone();
        first.max_total_iter = first.max_total_iter.min(self.opts.first_max_iter);
        let mut secondary = self.opts.solve.clone();
        secondary.max_total_iter = secondary.max_total_iter.min(self.opts.secondary_max_iter);
        let mut pruned = 0;
        let last_choices = std::mem::take(&mut self.last_choices);
        for (i, (label, choices, inst)) in cands.into_iter().enumerate() {
            // SPEC §11.3: a candidate whose objective cannot get below the
            // best plan found so far is not solved (the bound is rigorous,
            // so this never changes the choice).
            if let Some(b) = &best {
                if inst.objective_lower_bound() >= b.0 {
                    pruned += 1;
                    continue;
                }
            }
            n_cand += 1;
            let opts = if i == 0 { &first } else { &secondary };
            // The previous solution shifted by the update interval, its tail
            // re-simulated with this instance's dynamics.
            let own = prev_by_label
                .iter()
                .find(|(l, _)| *l == label)
                .map(|(_, pd)| pd);
            let mut warm = own
                .or(prev.as_ref())
                .map(|pd| shift_for(&inst, pd, shift_steps));
            // A candidate that decides an intersection differently from
            // the previous plan (cross instead of wait, or another window)
            // starts cold when the shifted previous plan violates its
            // constraints more than the cold guess. When introduced (objective
            // scaling 100) it got corridor-lead24's car through a green it
            // had sat through; since the OCP's scaling of 10 it changes no
            // shipped result and stays as a guard (docs/CONTROLLER.md,
            // "Warm starts per candidate").
            let conflicts = choices
                .iter()
                .any(|(j, c)| last_choices.iter().any(|(i, pc)| i == j && pc != c));
            if own.is_none() && conflicts {
                if let Some(w) = &warm {
                    let viol =
                        |w: &[Vec<f64>]| inst.evaluate(&to_trajectory(&inst, w)).max_violation;
                    // both below the feasibility tolerance is a tie (kept
                    // warm): the rest is round-off
                    if viol(&initial_guess(&inst)).max(FEASIBILITY_TOL) < viol(&w.w) {
                        warm = None;
                    }
                }
            }
            let mut res = solve_instance_with(&mut self.ws, &inst, opts, warm.as_ref());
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
                res = solve_instance_with(&mut self.ws, &inst, &retry, None);
            }
            iterations += res.iterations;
            if std::env::var_os("ECODRIVE_MPC_TRACE").is_some() {
                eprintln!(
                    "MPC t {t_s:.1} cand {label} own_warm {} it {} phases {} status {} J {:.4} viol {:.1e}",
                    own.is_some(),
                    res.iterations,
                    res.phases,
                    res.status.as_str(),
                    res.objective,
                    res.max_violation
                );
            }
            last_status = res.status.as_str().to_string();
            // A feasible point is a usable plan even when the solver stopped
            // on its iteration budget (the budget of the secondary
            // candidates, or of a hard instance): rank it by its objective.
            let usable = res.status.is_success() || res.max_violation <= FEASIBILITY_TOL;
            if usable && !inject {
                self.warm_by_label
                    .push((label.clone(), res.primal_dual.clone()));
                if best.as_ref().is_none_or(|b| res.objective < b.0) {
                    best = Some((res.objective, label, choices, res, inst));
                }
            } else if least_bad.as_ref().is_none_or(|b| res.max_violation < b.0) {
                least_bad = Some((res.max_violation, label, res, inst));
            }
        }
        let solve_time_s = t0.elapsed().as_secs_f64();
        let (plan, status, chosen, objective, hard_gap_infeasible) = match best {
            Some((obj, label, choices, res, inst)) => {
                let plan = Plan {
                    t0_s: t_s,
                    inputs: res
                        .traj
                        .u
                        .iter()
                        .map(|u| PlantInput {
                            t_front_nm: u[0],
                            t_rear_nm: u[1],
                            brake_n: u[2],
                        })
                        .collect(),
                    source: PlanSource::Mpc,
                };
                self.warm = Some(res.primal_dual.clone());
                self.plan_positions = Some((t_s, res.traj.x.iter().map(|s| s[0]).collect()));
                let violated = hard_gap_violated(&inst, &res.traj, c.gap_hard_min_m);
                self.last_instance = Some(inst);
                self.last_choice = Some(label.clone());
                self.last_choices = choices;
                (plan, res.status.as_str().to_string(), label, obj, violated)
            }
            None => {
                // The next update's new candidates start from the least
                // violating attempt with no choices to compare (`last_choices`
                // stays empty). Comparing against the attempt's choices or the
                // applied plan's instead was measured worse on corridor-lead24
                // (`4191f5e`: 6 and 38 fallbacks instead of 2).
                self.warm = least_bad.as_ref().map(|b| b.2.primal_dual.clone());
                let hard_gap = least_bad
                    .as_ref()
                    .is_some_and(|b| hard_gap_violated(&b.3, &b.2.traj, c.gap_hard_min_m));
                let status = if inject {
                    "injected_failure".to_string()
                } else {
                    last_status
                };
                // Fallback 1: the previous plan shifted, if it still covers an interval.
                let dt = c.dt_s;
                let fallback = self.plan.as_ref().and_then(|p| {
                    let k0 = ((t_s - p.t0_s) / dt).round() as usize;
                    (p.source != PlanSource::CarFollowing && p.inputs.len() >= k0 + shift_steps)
                        .then(|| Plan {
                            t0_s: t_s,
                            inputs: p.inputs[k0..].to_vec(),
                            source: PlanSource::ShiftedPlan,
                        })
                });
                let plan = fallback.unwrap_or(Plan {
                    t0_s: t_s,
                    inputs: Vec::new(),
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
        (plan, rec)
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
