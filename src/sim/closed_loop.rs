//! [`ClosedLoop`]: the MPC driving the plant behind a scenario's lead, one
//! plant step at a time, recording every step.

use super::allocation::allocate;
use super::{safety_triggered, Crossing, GapGuard, SimOptions, SimResult, SplitMode, StepRecord};
use crate::car::Car;
use crate::controller::Controller;
use crate::models::{Plant, PlantInput, PlantState, PlantStep};
use crate::mpc::fallback::car_following_input;
use crate::mpc::prediction::{lead_state, Prediction};
use crate::mpc::{Measured, Mpc, Plan, PlanSource};
use crate::scenario::{Road, Scenario};

/// A closed-loop run in progress (the module docs of [`crate::sim`] give
/// the protocol). Build it, then call [`ClosedLoop::step`] until it returns
/// `None`, or [`ClosedLoop::run`] to the end.
///
/// ```
/// use ecodrive::sim::{ClosedLoop, SimOptions};
/// use ecodrive::Car;
///
/// let car = Car::defaults()?;
/// let scenario = ecodrive::scenario::load("udds")?;
/// let mut run = ClosedLoop::new(&car, &scenario, SimOptions::default());
/// for _ in 0..50 {
///     run.step(); // 5 s of the trip, 0.1 s per step
/// }
/// assert_eq!(run.history().len(), 50);
/// assert!(run.history().iter().all(|s| s.gap_m > 0.0));
/// # Ok::<(), ecodrive::Error>(())
/// ```
pub struct ClosedLoop {
    car: Car,
    /// The scenario with every signal's timeline extended to the last
    /// look-ahead.
    scenario: Scenario,
    road: Road,
    opts: SimOptions,
    mpc: Mpc,
    /// Signals whose timeline was extended: (id, recorded end s, cycle s).
    recorded_end: Vec<(String, f64, f64)>,
    schedule: Schedule,
    /// Plant state now.
    x: PlantState,
    /// Step index now.
    k: usize,
    /// The torques the controller is told are applied now, N·m.
    torques_fed_back: (f64, f64),
    /// The motor torques the plant applied at the previous step (front,
    /// rear), N·m: the centre of this step's rate boxes.
    torques_applied: (f64, f64),
    plan: Option<Plan>,
    safety: SafetyState,
    result: SimResult,
}

/// When the run updates the controller and when it ends.
struct Schedule {
    dt: f64,
    n: usize,
    update_every: usize,
    trip_s: f64,
    /// Where the lead's recorded trip ends, m.
    lead_end_m: f64,
    /// Latest end of the run, s.
    t_limit_s: f64,
    /// Index of the next scheduled update (skipped ones included).
    update_index: usize,
    /// Update at the next step whatever the schedule (first step, release
    /// of a safety episode).
    force_update: bool,
}

/// The safety layer's episode and the update it made the loop skip.
#[derive(Default)]
struct SafetyState {
    /// An episode is under way.
    active: bool,
    /// The last update skipped during the episode: (time s, measured
    /// state, update index); replayed at a release between updates.
    skipped: Option<(f64, Measured, usize)>,
}

/// What the gap guard made of a step's input; the plant step of the input
/// the guard let through, which the loop then takes.
enum Guarded {
    /// The input keeps the guard's invariant.
    Pass(PlantStep),
    /// The input with the speed capped (motor torque cut, friction brake).
    Capped(PlantInput, PlantStep),
    /// Even braking at the emergency deceleration is refused: a safety
    /// intervention.
    Emergency,
}

fn cruise_input(plant: &Plant, v: f64, grade: f64) -> PlantInput {
    let f = plant.vehicle.required_force_n(v, 0.0, grade);
    plant.drivetrain.rule_split(v, f).into()
}

impl ClosedLoop {
    /// Start a run of `car` behind the lead of `scenario`.
    pub fn new(car: &Car, scenario: &Scenario, opts: SimOptions) -> Self {
        let cfg = car.config();
        let c = &cfg.controller;
        let dt = c.dt_s;
        let n = cfg.horizon_steps();
        let trip_s = scenario.duration_s();
        // The recorded signal timelines cover the lead's trip plus a margin;
        // the ego may need longer (it can miss a green the lead made) and
        // looks a horizon ahead. Beyond the record each signal repeats its
        // last cycle (holding the last state would leave a red forever).
        let look_ahead_end = trip_s + opts.max_extension_s + n as f64 * dt + c.update_interval_s;
        let mut sc = scenario.clone();
        let mut recorded_end = Vec::new();
        for sig in sc.signals.iter_mut() {
            let end = sig.intervals.last().map_or(0.0, |iv| iv.end_s);
            if let Some(p) = sig.extend_periodically(look_ahead_end) {
                recorded_end.push((sig.id.clone(), end, p));
            }
        }
        let lead0 = lead_state(&sc, 0.0);
        let x = PlantState {
            t_s: 0.0,
            d_m: lead0.d - sc.lead_length_m - cfg.simulation.initial_gap_m,
            v_mps: lead0.v,
            soc: cfg.simulation.soc0,
            temp_c: car.plant().initial_temperature_c(),
        };
        let init = cruise_input(car.plant(), x.v_mps, sc.grade_at(x.d_m));
        let schedule = Schedule {
            dt,
            n,
            update_every: ((c.update_interval_s / dt).round() as usize).max(1),
            trip_s,
            lead_end_m: lead_state(&sc, trip_s).d,
            t_limit_s: trip_s + opts.max_extension_s,
            update_index: 0,
            force_update: true,
        };
        let result = SimResult {
            scenario: sc.name.clone(),
            trip_s,
            steps: Vec::new(),
            updates: Vec::new(),
            crossings: Vec::new(),
            safety_steps: 0,
            safety_events: 0,
            guard_steps: 0,
            guard_emergency_steps: 0,
            rate_limited_steps: 0,
            traction_shortfall_max_nm: 0.0,
            updates_skipped_safety: 0,
            clamped_steps: 0,
            exported: Vec::new(),
            extrapolated_signals: Vec::new(),
        };
        Self {
            car: car.clone(),
            road: sc.road(),
            scenario: sc,
            mpc: Mpc::new(car, opts.mpc.clone()),
            opts,
            recorded_end,
            schedule,
            x,
            k: 0,
            torques_fed_back: (init.t_front_nm, init.t_rear_nm),
            torques_applied: (init.t_front_nm, init.t_rear_nm),
            plan: None,
            safety: SafetyState::default(),
            result,
        }
    }

    /// The plant state now.
    pub fn state(&self) -> &PlantState {
        &self.x
    }

    /// Every step so far.
    pub fn history(&self) -> &[StepRecord] {
        &self.result.steps
    }

    /// The controller.
    pub fn controller(&self) -> &Mpc {
        &self.mpc
    }

    /// Whether the run is over: past the lead's trip, with the ego at the
    /// lead's final position or the extension used up.
    pub fn is_done(&self) -> bool {
        let s = &self.schedule;
        let t = self.k as f64 * s.dt;
        t > s.trip_s + 1e-9 && (self.x.d_m >= s.lead_end_m || t >= s.t_limit_s)
    }

    /// Run to the end and return the result.
    pub fn run(mut self) -> SimResult {
        while self.step().is_some() {}
        self.finish()
    }

    /// The result so far (the whole run's once [`ClosedLoop::is_done`]).
    pub fn finish(mut self) -> SimResult {
        let t_last = self.result.steps.last().map_or(0.0, |st| st.t_s)
            + self.schedule.n as f64 * self.schedule.dt;
        self.result.extrapolated_signals = std::mem::take(&mut self.recorded_end)
            .into_iter()
            .filter(|(_, end, _)| *end < t_last)
            .collect();
        self.result
    }

    fn predict(&self, t: f64, index: usize) -> Prediction {
        match &self.opts.predictor {
            Some(p) => p(&self.scenario, t, index),
            None => Prediction::ideal(&self.scenario, t, self.schedule.n, self.schedule.dt),
        }
    }

    fn export(&mut self, t: f64, meas: &Measured, pred: &Prediction) {
        let index = self.schedule.update_index;
        if self.opts.export_updates.contains(&index) {
            for cand in self.mpc.candidates(t, meas, pred, &self.road) {
                self.result
                    .exported
                    .push((index, cand.label, cand.instance));
            }
        }
    }

    /// Update the controller at `t` as update number `index`.
    fn update(&mut self, t: f64, meas: &Measured, pred: &Prediction, index: usize) {
        if let Some((_, fault)) = self.opts.faults.iter().find(|(i, _)| *i == index) {
            self.mpc.inject_fault(*fault);
        }
        let plan = self.mpc.update(t, meas, pred, &self.road);
        self.plan = Some(plan);
        if let Some(rec) = self.mpc.last_record() {
            self.result.updates.push(rec.clone());
        }
    }

    /// The controller's part of a step: update when due, skip an update
    /// while a safety episode holds the brake, replay the skipped one at a
    /// release between updates.
    fn control(&mut self, t: f64, meas: &Measured, safety: bool) {
        let due = self.schedule.force_update || self.k % self.schedule.update_every == 0;
        let in_episode = self.safety.active;
        if due && safety && in_episode && !self.opts.solve_during_safety {
            // An episode under way: the MPC was reset at the previous step,
            // and a plan made now would not be applied and be forgotten at
            // the next step. The update is skipped (counted; it keeps its
            // index, so the later noise draws do not move) and remembered:
            // if the brake releases before the next update, the plan this
            // update would have made drives the release step, exactly as if
            // it had been solved now.
            let pred = self.predict(t, self.schedule.update_index);
            self.export(t, meas, &pred);
            self.result.updates_skipped_safety += 1;
            self.safety.skipped = Some((t, *meas, self.schedule.update_index));
            self.schedule.update_index += 1;
            self.schedule.force_update = false;
        } else if !due && in_episode && !safety {
            if let Some((tu, meas_u, index)) = self.safety.skipped.take() {
                let pred = self.predict(tu, index);
                self.update(tu, &meas_u, &pred, index);
                self.result.updates_skipped_safety -= 1;
                // as after that update: the safety layer reset the MPC
                self.mpc.reset();
            }
        } else if due {
            self.safety.skipped = None;
            let index = self.schedule.update_index;
            let pred = self.predict(t, index);
            self.export(t, meas, &pred);
            self.update(t, meas, &pred, index);
            self.schedule.update_index += 1;
            self.schedule.force_update = false;
        }
    }

    /// The gap guard of this run ([`GapGuard`]): the hard minimum gap, the
    /// emergency deceleration (at most 90 % of what the friction brake
    /// alone gives), the lead's assumed worst case, the plant step.
    pub fn gap_guard(&self) -> GapGuard {
        let cfg = self.car.config();
        let p = &self.car.plant().vehicle.params;
        let brake = 0.9 * self.car.plant().drivetrain.brake_max_n / p.mass_kg;
        GapGuard {
            gap_hard_m: cfg.controller.gap_hard_min_m,
            ego_decel_mps2: self.opts.emergency_decel_mps2.min(brake),
            lead_decel_mps2: self.opts.lead_decel_max_mps2,
            dt_s: self.schedule.dt,
        }
    }

    /// Check the step's input `u` with the gap guard: pass it, cap the
    /// speed it leads to (cutting positive motor torque down to no less
    /// than `torque_floor` per motor first, then adding friction brake),
    /// or ask for an emergency stop.
    fn guard(
        &self,
        u: &PlantInput,
        gap: f64,
        v_lead: f64,
        a_lead: f64,
        grade: f64,
        torque_floor: (f64, f64),
    ) -> Guarded {
        let g = self.gap_guard();
        let plant = self.car.plant();
        let (x, dt) = (&self.x, self.schedule.dt);
        let step = plant.step(x, u, grade, dt);
        let v_next = step.next.v_mps;
        if g.allows(gap, x.v_mps, v_next, v_lead, a_lead) {
            return Guarded::Pass(step);
        }
        let v_floor = (x.v_mps - g.ego_decel_mps2 * dt).max(0.0);
        let Some(v_ok) = g.max_next_speed(gap, x.v_mps, v_lead, a_lead, v_floor, v_next) else {
            return Guarded::Emergency;
        };
        // Remove the force that separates the two speeds (a margin of
        // 1e-9 m/s against rounding): the plant's acceleration is linear in
        // the motor torques and the brake force.
        let p = &plant.vehicle.params;
        let mut force = p.mass_kg * (v_next - (v_ok - 1e-9).max(0.0)) / dt;
        let mut w = *u;
        if w.t_front_nm + w.t_rear_nm > 0.0 {
            let lo_f = torque_floor.0.max(0.0).min(w.t_front_nm.max(0.0));
            let lo_r = torque_floor.1.max(0.0).min(w.t_rear_nm.max(0.0));
            let room = (w.t_front_nm.max(0.0) - lo_f) + (w.t_rear_nm.max(0.0) - lo_r);
            let cut = (force / p.ratio_per_m).min(room);
            if room > 0.0 && cut > 0.0 {
                let k = cut / room;
                if w.t_front_nm > 0.0 {
                    w.t_front_nm -= k * (w.t_front_nm - lo_f);
                }
                if w.t_rear_nm > 0.0 {
                    w.t_rear_nm -= k * (w.t_rear_nm - lo_r);
                }
                force -= cut * p.ratio_per_m;
            }
        }
        w.brake_n += force.max(0.0);
        let capped = plant.step(x, &w, grade, dt);
        if g.allows(gap, x.v_mps, capped.next.v_mps, v_lead, a_lead) {
            Guarded::Capped(w, capped)
        } else {
            Guarded::Emergency
        }
    }

    /// Advance one plant step; `None` once the run is over.
    pub fn step(&mut self) -> Option<&StepRecord> {
        if self.is_done() {
            return None;
        }
        let cfg = self.car.config().clone();
        let c = &cfg.controller;
        let dt = self.schedule.dt;
        let t = self.k as f64 * dt;
        let x = self.x;
        // Safety layer, decided from the measured state before the update
        // (it does not depend on the plan). An episode that has begun holds
        // the brake until the gap is back at `g_hard` (hysteresis):
        // otherwise an ego stopped just inside the floor behind a queued
        // lead would be released, re-planned towards the lead and caught
        // again at every step.
        let lead = lead_state(&self.scenario, t);
        let lead_rear = lead.d - self.scenario.lead_length_m;
        let gap = lead_rear - x.d_m;
        let triggered = self.opts.safety
            && safety_triggered(
                gap,
                x.v_mps,
                lead.v,
                lead.a,
                -c.a_min_mps2,
                c.gap_hard_min_m,
            );
        let hold = self.opts.safety && self.safety.active && gap < c.gap_hard_min_m;
        let mut safety = triggered || hold;
        let meas = Measured {
            d_m: x.d_m,
            v_mps: x.v_mps,
            soc: x.soc,
            temp_c: x.temp_c,
            t_front_nm: self.torques_fed_back.0,
            t_rear_nm: self.torques_fed_back.1,
        };
        self.control(t, &meas, safety);
        let plant = self.car.plant();
        let planned = self.plan.as_ref().and_then(|p| {
            (p.source != PlanSource::CarFollowing)
                .then(|| p.input_at(t, dt))
                .flatten()
        });
        let (source, u_plan) = match planned {
            Some(u) => (self.plan.as_ref().map_or(PlanSource::Mpc, |p| p.source), u),
            None => (
                PlanSource::CarFollowing,
                car_following_input(
                    &cfg, plant, &self.road, t, x.d_m, x.v_mps, lead_rear, lead.v,
                ),
            ),
        };
        // The applied torques within the rate limit the plan assumed
        // (re-split on the plant's maps unless the split is as planned or
        // the car-following law drives).
        let resplit = self.opts.split == SplitMode::Resplit && source != PlanSource::CarFollowing;
        let alloc = allocate(
            &plant.drivetrain,
            plant.drivetrain.omega(x.v_mps),
            &u_plan,
            self.torques_applied,
            c.torque_rate_max_nmps * dt,
            resplit,
        );
        let mut u = alloc.input;
        let grade = self.scenario.grade_at(x.d_m);
        let mut guarded = false;
        // The plant step of `u` when the guard already took it.
        let mut stepped = None;
        if self.opts.safety && self.opts.gap_guard && !safety {
            match self.guard(&u, gap, lead.v, lead.a, grade, alloc.floor_nm) {
                Guarded::Pass(r) => stepped = Some(r),
                Guarded::Capped(w, r) => {
                    u = w;
                    stepped = Some(r);
                    guarded = true;
                    self.result.guard_steps += 1;
                }
                Guarded::Emergency => {
                    safety = true;
                    self.result.guard_emergency_steps += 1;
                }
            }
        }
        if safety {
            let f = plant.vehicle.params.mass_kg * self.opts.emergency_decel_mps2
                - plant.vehicle.road_load_n(x.v_mps, grade);
            u = PlantInput {
                t_front_nm: 0.0,
                t_rear_nm: 0.0,
                brake_n: f.max(0.0),
            };
            self.result.safety_steps += 1;
            if !self.safety.active {
                self.result.safety_events += 1;
            }
            self.mpc.reset();
        }
        if self.safety.active && !safety {
            // re-plan from the released state at once (docs/CONTROLLER.md)
            self.schedule.force_update = true;
        }
        self.safety.active = safety;
        if !safety && alloc.shortfall_nm.abs() > 1e-9 {
            self.result.rate_limited_steps += 1;
            self.result.traction_shortfall_max_nm = self
                .result
                .traction_shortfall_max_nm
                .max(alloc.shortfall_nm);
        }
        let r = match stepped {
            Some(r) if !safety => r,
            _ => plant.step(&x, &u, grade, dt),
        };
        if r.clamped {
            self.result.clamped_steps += 1;
        }
        // Stop-line crossings.
        for s in &self.scenario.signals {
            let sl = s.stop_line_m;
            if x.d_m <= sl && r.next.d_m > sl {
                let tc = t + dt * (sl - x.d_m) / (r.next.d_m - x.d_m);
                self.result.crossings.push(Crossing {
                    signal: s.id.clone(),
                    t_s: tc,
                    state: s.state_at(tc).as_str().to_string(),
                });
            }
        }
        self.result.steps.push(StepRecord {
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
            guard: guarded,
            source,
        });
        self.torques_fed_back = if safety {
            (r.applied.t_front_nm, r.applied.t_rear_nm)
        } else {
            (u_plan.t_front_nm, u_plan.t_rear_nm)
        };
        self.torques_applied = (r.applied.t_front_nm, r.applied.t_rear_nm);
        self.x = r.next;
        self.k += 1;
        self.result.steps.last()
    }
}
