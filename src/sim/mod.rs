//! The closed-loop simulation (SPEC §6–7): the MPC drives the plant behind
//! the recorded lead vehicle of a scenario.
//!
//! Protocol: the ego starts `initial_gap_m` behind the lead's rear bumper
//! at the lead's initial speed with `soc0`; the MPC updates every
//! `update_interval_s`; between updates the plant applies the planned inputs
//! step by step. The run lasts the lead's trip and then continues (lead
//! extrapolated at its last speed) until the ego's front reaches the lead's
//! final position, so that the same-segment energy compares the identical
//! stretch of road.
//!
//! **Split layer.** The OCP plans total torque and a split with the
//! polynomial surrogates. By default ([`SplitMode::Resplit`]) the plant
//! applies the planned total torque re-split per step on its own maps
//! (SPEC §11 allows this; the surrogates cannot rank splits to the ~10 W
//! needed); [`SplitMode::Planned`] applies the OCP's split as planned. Both
//! are reported. The controller's torque state fed back at each update is
//! the planned split (the re-split is an allocation layer beneath it).
//! Either way each motor's applied torque changes by at most
//! `torque_rate_max_nmps · dt` per step, the rate limit the plan assumed
//! ([`allocation`]; a safety intervention drops the torques at once).
//!
//! **Safety layer.** Between updates the plant brakes at
//! `emergency_decel_mps2` when [`safety_triggered`]: braking at the
//! controller's bound `|a_min|` from now would still bring the gap below
//! `g_hard` (less a 5 cm tolerance) with the lead at its current speed or
//! current deceleration — a situation a plan made with a correct prediction
//! never produces. An episode holds the brake until the gap is back at
//! `g_hard`; the MPC is reset meanwhile and re-plans at the release.
//! Every intervention is counted.
//!
//! **Gap guard.** Beneath both, at every plant step, the [`GapGuard`]
//! checks the input about to be applied on the measured state: from the
//! state it leads to, braking at `emergency_decel_mps2` must keep the gap
//! ≥ `g_hard` even if the lead brakes at `lead_decel_max_mps2` from now.
//! If not, the step's speed is capped at the highest one that keeps it
//! (motor torque cut within the rate limit, then the friction brake); if
//! even braking at `emergency_decel_mps2` is refused (the lead braked
//! harder than assumed), the step is a safety intervention as above. So
//! the measured gap stays ≥ `g_hard` whatever the prediction said.

pub mod allocation;
mod closed_loop;
mod guard;
pub mod metrics;

pub use closed_loop::ClosedLoop;
pub use guard::GapGuard;

use crate::car::Car;
use crate::mpc::prediction::Prediction;
use crate::mpc::{Fault, MpcOptions, PlanSource, UpdateRecord};
use crate::scenario::{Scenario, SignalState};
use serde::Serialize;

/// How the applied torque split is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SplitMode {
    /// The planned total torque, re-split per step on the plant's maps.
    #[default]
    Resplit,
    /// The OCP's split as planned.
    Planned,
}

/// A prediction provider: given the scenario, the update time (s) and the
/// update index, the lead prediction the controller sees.
pub type Predictor = std::sync::Arc<dyn Fn(&Scenario, f64, usize) -> Prediction + Send + Sync>;

/// Options of a closed-loop run.
#[derive(Clone)]
pub struct SimOptions {
    /// Split layer.
    pub split: SplitMode,
    /// Safety layer on.
    pub safety: bool,
    /// Deceleration of a safety intervention, m/s² (positive). Default 6.
    pub emergency_decel_mps2: f64,
    /// The gap guard ([`GapGuard`]) on (only with `safety`). Default on.
    pub gap_guard: bool,
    /// Hardest braking the gap guard assumes of the lead, m/s²
    /// (positive). Default 6 (as hard as the ego's emergency brake).
    pub lead_decel_max_mps2: f64,
    /// Controller options.
    pub mpc: MpcOptions,
    /// Longest extension past the lead's trip to reach its end position, s.
    pub max_extension_s: f64,
    /// Prediction provider hook: `None` = ideal V2X. Given the update time
    /// and index, returns the prediction the controller sees.
    pub predictor: Option<Predictor>,
    /// Update indices whose OCP instances (all window candidates) are kept
    /// in [`SimResult::exported`].
    pub export_updates: Vec<usize>,
    /// Solve the scheduled updates while the safety layer holds the brake
    /// too (their plans are never applied; by default they are skipped,
    /// which gives the same run — this switch exists to check that).
    pub solve_during_safety: bool,
    /// Fault injection for robustness studies: (update index, fault). The
    /// update of that index (counted on the schedule, skipped updates
    /// included) gets the fault; the run goes on through the fallback
    /// chain, and every fallback is counted.
    pub faults: Vec<(usize, Fault)>,
}

impl Default for SimOptions {
    fn default() -> Self {
        Self {
            split: SplitMode::Resplit,
            safety: true,
            emergency_decel_mps2: 6.0,
            gap_guard: true,
            lead_decel_max_mps2: 6.0,
            mpc: MpcOptions::default(),
            max_extension_s: 240.0,
            predictor: None,
            export_updates: Vec::new(),
            solve_during_safety: false,
            faults: Vec::new(),
        }
    }
}

/// One plant step of the run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepRecord {
    /// Time at the start of the step, s.
    pub t_s: f64,
    /// Ego front-bumper position, m.
    pub ego_d_m: f64,
    /// Ego speed, m/s.
    pub ego_v_mps: f64,
    /// Ego acceleration over the step, m/s².
    pub ego_a_mps2: f64,
    /// Ego SOC at the start of the step.
    pub ego_soc: f64,
    /// Ego pack temperature at the start of the step, °C.
    pub ego_temp_c: f64,
    /// Applied front torque, N·m.
    pub t_front_nm: f64,
    /// Applied rear torque, N·m.
    pub t_rear_nm: f64,
    /// Planned front torque, N·m.
    pub t_front_plan_nm: f64,
    /// Planned rear torque, N·m.
    pub t_rear_plan_nm: f64,
    /// Applied friction brake force, N.
    pub brake_n: f64,
    /// Front motor electric power, W.
    pub p_front_w: f64,
    /// Rear motor electric power, W.
    pub p_rear_w: f64,
    /// Battery power, W.
    pub p_bat_w: f64,
    /// Battery current, A.
    pub i_bat_a: f64,
    /// Open-circuit voltage, V.
    pub u_oc_v: f64,
    /// Joule heat in the pack, W.
    pub heat_w: f64,
    /// Lead front-bumper position, m.
    pub lead_d_m: f64,
    /// Lead rear-bumper position, m.
    pub lead_rear_m: f64,
    /// Lead speed, m/s.
    pub lead_v_mps: f64,
    /// Lead acceleration, m/s².
    pub lead_a_mps2: f64,
    /// Bumper gap lead rear − ego front, m.
    pub gap_m: f64,
    /// The safety layer acted at this step.
    pub safety: bool,
    /// The gap guard capped this step's speed (a safety intervention the
    /// guard forced is counted in `safety` instead).
    pub guard: bool,
    /// Source of the inputs.
    pub source: PlanSource,
}

/// A crossing of a stop line.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossing {
    /// Signal id.
    pub signal: String,
    /// Crossing time, s.
    pub t_s: f64,
    /// Signal state then.
    pub state: String,
}

/// The result of a run.
#[derive(Debug, Clone)]
pub struct SimResult {
    /// Scenario name.
    pub scenario: String,
    /// Lead trip duration, s.
    pub trip_s: f64,
    /// Plant steps.
    pub steps: Vec<StepRecord>,
    /// MPC updates.
    pub updates: Vec<UpdateRecord>,
    /// Stop-line crossings of the ego.
    pub crossings: Vec<Crossing>,
    /// Safety interventions (steps).
    pub safety_steps: usize,
    /// Safety interventions (episodes).
    pub safety_events: usize,
    /// Steps whose speed the gap guard capped.
    pub guard_steps: usize,
    /// Safety steps the gap guard forced (full braking refused by the
    /// guard's invariant; included in `safety_steps`).
    pub guard_emergency_steps: usize,
    /// Steps whose planned motor total torque the rate boxes could not
    /// deliver in full ([`allocation`]).
    pub rate_limited_steps: usize,
    /// Largest traction torque the rate boxes left undelivered at a step,
    /// N·m (missing braking torque is made up by the friction brake).
    pub traction_shortfall_max_nm: f64,
    /// MPC updates skipped because the safety layer was braking (their
    /// plans would not have been applied).
    pub updates_skipped_safety: usize,
    /// Steps with inputs clamped by the plant.
    pub clamped_steps: usize,
    /// Exported OCP instances: (update index, candidate label, instance).
    pub exported: Vec<(usize, String, crate::ocp::OcpInstance)>,
    /// Signals whose recorded timeline ended before the run's last look-ahead
    /// and was extended by repeating its last cycle
    /// ([`crate::scenario::Signal::extend_periodically`]): (id, recorded end
    /// s, cycle s).
    pub extrapolated_signals: Vec<(String, f64, f64)>,
}

/// Run the closed loop of `car` on `sc` to its end ([`ClosedLoop::run`]).
pub fn run(car: &Car, sc: &Scenario, opts: &SimOptions) -> SimResult {
    ClosedLoop::new(car, sc, opts.clone()).run()
}

/// Tolerance of the safety layer below `g_hard`, m: what the plan's
/// sampling and the plant's integration may legitimately lose.
pub const SAFETY_TOLERANCE_M: f64 = 0.05;

/// The safety layer's trigger: if the ego brakes from now at the
/// controller's bound `decel` (m/s², positive) while the lead keeps its
/// current speed, or keeps braking at its current deceleration until it
/// stops (lead acceleration is ignored), does the bumper gap fall below
/// `g_hard − SAFETY_TOLERANCE_M`? A plan made with a correct prediction
/// never gets there, so the layer acts only when something went wrong.
pub fn safety_triggered(
    gap_m: f64,
    v_ego: f64,
    v_lead: f64,
    a_lead: f64,
    decel: f64,
    g_hard: f64,
) -> bool {
    let floor = g_hard - SAFETY_TOLERANCE_M;
    if v_ego <= 0.0 {
        return false;
    }
    if gap_m < floor {
        return true;
    }
    let a_l = a_lead.min(0.0);
    let (mut d_e, mut d_l) = (0.0, 0.0);
    let (mut ve, mut vl) = (v_ego, v_lead.max(0.0));
    let h = 0.02;
    // Until the ego stops (at most v/decel); exact per-step integration.
    while ve > 0.0 {
        let ve1 = (ve - decel * h).max(0.0);
        let vl1 = (vl + a_l * h).max(0.0);
        d_e += 0.5 * (ve + ve1) * h;
        d_l += 0.5 * (vl + vl1) * h;
        (ve, vl) = (ve1, vl1);
        if gap_m + d_l - d_e < floor {
            return true;
        }
    }
    false
}

/// Whether a crossing state counts as a red-light violation.
pub fn is_red(state: &str) -> bool {
    state == SignalState::Red.as_str()
}

#[cfg(test)]
mod tests {
    use super::safety_triggered;

    #[test]
    fn safety_rule_cases() {
        // Queued close behind a lead that pulls away: no intervention.
        assert!(!safety_triggered(0.503, 1.094, 0.863, 1.9, 3.0, 0.5));
        // At rest: nothing to do.
        assert!(!safety_triggered(0.2, 0.0, 0.0, 0.0, 3.0, 0.5));
        // Below the floor while moving.
        assert!(safety_triggered(0.3, 0.5, 0.5, 0.0, 3.0, 0.5));
        // Closing at 10 m/s on a stopped car 10 m ahead: needs 5 m/s² > 3.
        assert!(safety_triggered(10.0, 10.0, 0.0, 0.0, 3.0, 0.5));
        // The same at 30 m: stoppable at 3 m/s² (16.7 m).
        assert!(!safety_triggered(30.0, 10.0, 0.0, 0.0, 3.0, 0.5));
        // Equal speeds, lead braking harder than the ego can: 5 m gap is not enough.
        assert!(safety_triggered(5.0, 15.0, 15.0, -6.0, 3.0, 0.5));
        assert!(!safety_triggered(60.0, 15.0, 15.0, -6.0, 3.0, 0.5));
    }
}
