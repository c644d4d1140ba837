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
//!
//! **Safety layer.** Between updates the plant brakes at
//! `emergency_decel_mps2` when [`safety_triggered`]: braking at the
//! controller's bound `|a_min|` from now would still bring the gap below
//! `g_hard` (less a 5 cm tolerance) with the lead at its current speed or
//! current deceleration — a situation a plan made with a correct prediction
//! never produces. An episode holds the brake until the gap is back at
//! `g_hard`; the MPC is reset meanwhile and re-plans at the release.
//! Every intervention is counted.

pub mod metrics;

use crate::config::VehicleConfig;
use crate::models::drivetrain::Surrogates;
use crate::models::{Plant, PlantInput, PlantState};
use crate::mpc::build::Measured;
use crate::mpc::fallback::car_following_input;
use crate::mpc::prediction::{lead_state, Prediction};
use crate::mpc::{Mpc, MpcOptions, PlanSource, UpdateRecord};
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
}

impl Default for SimOptions {
    fn default() -> Self {
        Self {
            split: SplitMode::Resplit,
            safety: true,
            emergency_decel_mps2: 6.0,
            mpc: MpcOptions::default(),
            max_extension_s: 240.0,
            predictor: None,
            export_updates: Vec::new(),
            solve_during_safety: false,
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

fn cruise_input(plant: &Plant, v: f64, grade: f64) -> PlantInput {
    let f = plant.vehicle.required_force_n(v, 0.0, grade);
    let s = plant.drivetrain.rule_split(v, f);
    PlantInput {
        t_front_nm: s.t_front_nm,
        t_rear_nm: s.t_rear_nm,
        brake_n: s.brake_n,
    }
}

/// Run the closed loop on `sc`.
pub fn run(
    cfg: &VehicleConfig,
    plant: &Plant,
    sur: &Surrogates,
    sc: &Scenario,
    opts: &SimOptions,
) -> SimResult {
    let c = &cfg.controller;
    let dt = c.dt_s;
    let n = cfg.horizon_steps();
    let update_every = ((c.update_interval_s / dt).round() as usize).max(1);
    let trip = sc.duration_s();
    // The recorded signal timelines cover the lead's trip plus a margin; the
    // ego may need longer (it can miss a green the lead made) and looks a
    // horizon ahead. Beyond the record each signal repeats its last cycle
    // (holding the last state would leave a red forever).
    let look_ahead_end = trip + opts.max_extension_s + n as f64 * dt + c.update_interval_s;
    let mut extended = sc.clone();
    let mut recorded_end = Vec::new();
    for sig in extended.signals.iter_mut() {
        let end = sig.intervals.last().map_or(0.0, |iv| iv.end_s);
        if let Some(p) = sig.extend_periodically(look_ahead_end) {
            recorded_end.push((sig.id.clone(), end, p));
        }
    }
    let sc = &extended;
    let lead0 = lead_state(sc, 0.0);
    let lead_end = lead_state(sc, trip).d;
    let mut x = PlantState {
        t_s: 0.0,
        d_m: lead0.d - sc.lead_length_m - cfg.simulation.initial_gap_m,
        v_mps: lead0.v,
        soc: cfg.simulation.soc0,
        temp_c: plant.initial_temperature_c(),
    };
    let mut mpc = Mpc::new(cfg, plant, sur, opts.mpc.clone());
    let init = cruise_input(plant, x.v_mps, sc.grade_at(x.d_m));
    let (mut tf_fb, mut tr_fb) = (init.t_front_nm, init.t_rear_nm);
    let mut plan = None;
    let mut force_update = true;
    let (mut steps, mut updates, mut crossings) = (Vec::new(), Vec::new(), Vec::new());
    let (mut safety_steps, mut safety_events, mut clamped_steps) = (0, 0, 0);
    let mut in_safety = false;
    let (mut update_index, mut skipped_safety) = (0usize, 0usize);
    let mut last_skipped: Option<(f64, Measured, usize)> = None;
    let predict = |sc: &Scenario, t: f64, index: usize| match &opts.predictor {
        Some(p) => p(sc, t, index),
        None => Prediction::ideal(sc, t, n, dt),
    };
    let mut exported = Vec::new();
    let mut k = 0usize;
    let t_limit = trip + opts.max_extension_s;
    loop {
        let t = k as f64 * dt;
        if t > trip + 1e-9 && (x.d_m >= lead_end || t >= t_limit) {
            break;
        }
        // Safety layer, decided from the measured state before the update
        // (it does not depend on the plan). An episode that has begun holds
        // the brake until the gap is back at `g_hard` (hysteresis):
        // otherwise an ego stopped just inside the floor behind a queued
        // lead would be released, re-planned towards the lead and caught
        // again at every step.
        let lead = lead_state(sc, t);
        let lead_rear = lead.d - sc.lead_length_m;
        let gap = lead_rear - x.d_m;
        let triggered = opts.safety
            && safety_triggered(
                gap,
                x.v_mps,
                lead.v,
                lead.a,
                -c.a_min_mps2,
                c.gap_hard_min_m,
            );
        let hold = opts.safety && in_safety && gap < c.gap_hard_min_m;
        let safety = triggered || hold;
        let meas = Measured {
            d_m: x.d_m,
            v_mps: x.v_mps,
            soc: x.soc,
            temp_c: x.temp_c,
            t_front_nm: tf_fb,
            t_rear_nm: tr_fb,
        };
        let due = force_update || k % update_every == 0;
        if due && safety && in_safety && !opts.solve_during_safety {
            // An episode under way: the MPC was reset at the previous step,
            // and a plan made now would not be applied and be forgotten at
            // the next step. The update is skipped (counted; it keeps its
            // index, so the later noise draws do not move) and remembered:
            // if the brake releases before the next update, the plan this
            // update would have made drives the release step, exactly as
            // if it had been solved now (see below).
            if opts.export_updates.contains(&update_index) {
                let pred = predict(sc, t, update_index);
                for (label, inst) in mpc.instances(sc, t, &meas, &pred) {
                    exported.push((update_index, label, inst));
                }
            }
            skipped_safety += 1;
            last_skipped = Some((t, meas, update_index));
            update_index += 1;
            mpc.skip_update();
            force_update = false;
        } else if !due && in_safety && !safety {
            if let Some((tu, meas_u, index)) = last_skipped.take() {
                let pred = predict(sc, tu, index);
                let (p, rec) = mpc.replay_update(index, sc, tu, &meas_u, &pred);
                plan = Some(p);
                updates.push(rec);
                skipped_safety -= 1;
                // as after that update: the safety layer reset the MPC
                mpc.reset();
            }
        } else if due {
            last_skipped = None;
            let pred = predict(sc, t, update_index);
            if opts.export_updates.contains(&update_index) {
                for (label, inst) in mpc.instances(sc, t, &meas, &pred) {
                    exported.push((update_index, label, inst));
                }
            }
            let (p, rec) = mpc.update(sc, t, &meas, &pred);
            plan = Some(p);
            updates.push(rec);
            update_index += 1;
            force_update = false;
        }
        let planned = plan.as_ref().and_then(|p| {
            (p.source != PlanSource::CarFollowing)
                .then(|| p.input_at(t, dt))
                .flatten()
        });
        let (source, u_plan) = match planned {
            Some(u) => (plan.as_ref().map_or(PlanSource::Mpc, |p| p.source), u),
            None => (
                PlanSource::CarFollowing,
                car_following_input(cfg, plant, sc, t, x.d_m, x.v_mps, lead_rear, lead.v),
            ),
        };
        let mut u = u_plan;
        if opts.split == SplitMode::Resplit && source != PlanSource::CarFollowing {
            let w = plant.drivetrain.omega(x.v_mps);
            let total = u.t_front_nm + u.t_rear_nm;
            let maps = |front: bool, w: f64, t: f64| {
                if front {
                    plant.drivetrain.front.power_w(w, t)
                } else {
                    plant.drivetrain.rear.power_w(w, t)
                }
            };
            if let Some((tf, tr, p)) = plant.drivetrain.best_split_for_total(w, total, &maps) {
                if p <= plant
                    .drivetrain
                    .traction_power_w(w, u.t_front_nm, u.t_rear_nm)
                {
                    u.t_front_nm = tf;
                    u.t_rear_nm = tr;
                }
            }
        }
        if safety {
            let f = plant.vehicle.params.mass_kg * opts.emergency_decel_mps2
                - plant.vehicle.road_load_n(x.v_mps, sc.grade_at(x.d_m));
            u = PlantInput {
                t_front_nm: 0.0,
                t_rear_nm: 0.0,
                brake_n: f.max(0.0),
            };
        }
        if safety {
            safety_steps += 1;
            if !in_safety {
                safety_events += 1;
            }
            mpc.reset();
        }
        if in_safety && !safety {
            // re-plan from the released state at once (releasing with the
            // motors at zero torque for a step instead was tried: under an
            // optimistic biased prediction it re-approached the lead sooner,
            // 246 instead of 205 interventions over 20 runs)
            force_update = true;
        }
        in_safety = safety;
        let r = plant.step(&x, &u, sc.grade_at(x.d_m), dt);
        if r.clamped {
            clamped_steps += 1;
        }
        // Stop-line crossings.
        for s in &sc.signals {
            let sl = s.stop_line_m;
            if x.d_m <= sl && r.next.d_m > sl {
                let tc = t + dt * (sl - x.d_m) / (r.next.d_m - x.d_m);
                crossings.push(Crossing {
                    signal: s.id.clone(),
                    t_s: tc,
                    state: s.state_at(tc).as_str().to_string(),
                });
            }
        }
        steps.push(StepRecord {
            t_s: t,
            ego_d_m: x.d_m,
            ego_v_mps: x.v_mps,
            ego_a_mps2: (r.next.v_mps - x.v_mps) / dt,
            ego_soc: x.soc,
            ego_temp_c: x.temp_c,
            t_front_nm: r.applied.t_front_nm,
            t_rear_nm: r.applied.t_rear_nm,
            t_front_plan_nm: u_plan.t_front_nm,
            t_rear_plan_nm: u_plan.t_rear_nm,
            brake_n: r.applied.brake_n,
            p_front_w: r.p_front_w,
            p_rear_w: r.p_rear_w,
            p_bat_w: r.p_bat_w,
            i_bat_a: r.i_bat_a,
            u_oc_v: r.u_oc_v,
            heat_w: r.heat_w,
            lead_d_m: lead.d,
            lead_rear_m: lead_rear,
            lead_v_mps: lead.v,
            lead_a_mps2: lead.a,
            gap_m: gap,
            safety,
            source,
        });
        if safety {
            (tf_fb, tr_fb) = (r.applied.t_front_nm, r.applied.t_rear_nm);
        } else {
            (tf_fb, tr_fb) = (u_plan.t_front_nm, u_plan.t_rear_nm);
        }
        x = r.next;
        k += 1;
    }
    let t_last = steps.last().map_or(0.0, |st: &StepRecord| st.t_s) + n as f64 * dt;
    let extrapolated_signals = recorded_end
        .into_iter()
        .filter(|(_, end, _)| *end < t_last)
        .collect();
    SimResult {
        scenario: sc.name.clone(),
        trip_s: trip,
        extrapolated_signals,
        steps,
        updates,
        crossings,
        safety_steps,
        safety_events,
        updates_skipped_safety: skipped_safety,
        clamped_steps,
        exported,
    }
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
