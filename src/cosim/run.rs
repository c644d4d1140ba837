//! The co-simulation loop.
//!
//! Every 0.1 s SUMO step:
//!
//! 1. SUMO advances; ecodrive reads the step's departures, arrivals,
//!    collisions, teleports and emergency brakings, and every vehicle's
//!    speed, slope, odometer, edge and lane position (one batched query).
//! 2. A departing vehicle is *controlled* if it is named by `ego`, or if it
//!    matches `controlled_type` and its seeded draw falls below
//!    `penetration` (the draw hashes the seed and the vehicle id, so the
//!    same vehicles are chosen whatever the order of departures, and a
//!    larger share controls a superset). A controlled car gets speed mode 0
//!    (SUMO's car-following, right-of-way and signal checks off; its lane
//!    changes stay SUMO's) and from then on moves on ecodrive's plant; in a
//!    yield zone around each signalised junction SUMO's right of way is on
//!    ([`super::yielding`]): when SUMO holds the car, the plant follows
//!    SUMO, and inside a junction whose link must yield (a permissive green
//!    `g`) the car clears it at the controller's acceleration bound.
//! 3. For each controlled car, at every MPC update (on the 1 s grid of
//!    simulation time, at its departure and after a safety release) the
//!    controller gets everything from SUMO: its leader (`getLeader`, which
//!    may change or vanish), the signals ahead on its route (`getNextTLS`,
//!    each link's state timeline from the program: [`super::signals`]), the
//!    speed limits and grades of the lanes ahead on its route, read from
//!    the network file (junctions' internal lanes included). The predictor predicts the
//!    leader. Updates of different cars run in parallel (rayon); each car
//!    only reads its own data, so the result does not depend on the
//!    thread count.
//! 4. Each controlled car's plant steps with the planned inputs (or the
//!    fallback car-following law, or the safety layer's braking:
//!    [`crate::sim::safety_triggered`]), and SUMO gets the plant's speed at
//!    the start of the step (`setSpeed`): with SUMO's Euler update
//!    (`x += v·dt` with the new speed) and the plant's
//!    (`d += v·dt` with the old speed) both positions stay equal.
//!
//! With `control = false` the same vehicles are selected but stay on
//! SUMO's model: the baseline run.

use super::lanes::{blocked_strategic, room_accel, BlockedChange};
use super::predict::{self, LeadNow, PredictorKind};
use super::replay::ReplayRecording;
use super::signals::{
    is_fixed_time, link_state, link_timeline, own_actuation_s, own_approach_switch, red_until,
    DEFAULT_DETECTOR_GAP_S, DEFAULT_MAX_GAP_S,
};
use super::sumo::{traci_err, LaunchOptions, Sumo, SumoInputs};
use super::traci::{
    decode_controlled_links, decode_junction_foes, decode_lane_change_state, decode_lane_links,
    decode_neighbors, id, wire::Writer, Answers, Batch, Connection, Logic, NextTls,
};
use super::yielding::{
    clearing_accel, controlled_vtype_xml, leftover_lanes, occupied, review_hold,
    speed_mode as yield_speed_mode, sumo_held, update_zone, ControlledType, Hold, HoldReview,
    JunctionSeen, Occupant, TlsLinks, Zone, CONTROLLED_VTYPE, SPEED_MODE_FREE, SPEED_MODE_YIELD,
    ZONE_AFTER_M, ZONE_BEFORE_M,
};
use super::CosimError;
use crate::config::VehicleConfig;
use crate::controller::Controller;
use crate::models::{Plant, PlantInput, PlantState};
use crate::mpc::build::Measured;
use crate::mpc::fallback::car_following_input;
use crate::mpc::prediction::Prediction;
use crate::mpc::{Mpc, MpcOptions, Plan, PlanSource, UpdateRecord};
use crate::scenario::sumo::Network;
use crate::scenario::{
    LeadSample, Metadata, RouteProfile, Scenario, Signal, SignalInterval, SignalState,
};
use crate::sim::safety_triggered;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};
use std::path::PathBuf;
use std::time::Instant;

/// Options of a co-simulation run.
#[derive(Clone)]
pub struct CosimOptions {
    /// The `sumo` binary ([`super::find_sumo`]).
    pub sumo_binary: PathBuf,
    /// SUMO inputs.
    pub inputs: SumoInputs,
    /// SUMO's seed and the seed of the controlled-vehicle draw.
    pub seed: u64,
    /// Simulation end, s (SUMO time); the run also ends when no vehicle
    /// is left or expected.
    pub until_s: f64,
    /// Vehicles controlled by id.
    pub ego: Vec<String>,
    /// Share of the matching vehicles controlled, in [0, 1].
    pub penetration: f64,
    /// Vehicle type id or vehicle class that `penetration` draws from
    /// (default: vClass `passenger`).
    pub controlled_type: Option<String>,
    /// Lead predictor.
    pub predictor: PredictorKind,
    /// Drive the selected cars with ecodrive (false: baseline run).
    pub control: bool,
    /// Safety layer on.
    pub safety: bool,
    /// Deceleration of a safety intervention, m/s² (positive).
    pub emergency_decel_mps2: f64,
    /// Controller options.
    pub mpc: MpcOptions,
    /// Directory for SUMO's log and the oracle's state file.
    pub work_dir: PathBuf,
    /// Look-ahead of `getLeader`, m.
    pub leader_look_ahead_m: f64,
    /// Robustness tests: from this time on (s) every MPC update of every
    /// controlled car is made to fail ([`crate::mpc::Fault::SolverFailure`]),
    /// so that the fallback chain drives. `None`: no fault.
    pub fail_updates_from_s: Option<f64>,
    /// SUMO's right-of-way checks for controlled cars in yield zones
    /// ([`super::yielding`]); false: speed mode 0 throughout (no car is
    /// held for a foe; for comparison only).
    pub right_of_way: bool,
    /// Controlled cars make room for strategic lane changes that SUMO's
    /// lane-change model cannot make ([`super::lanes`]); false: they do
    /// not (for comparison only).
    pub lane_change_room: bool,
    /// A controlled car whose vehicle ahead is also controlled predicts it
    /// by that car's current plan (V2V: connected automated cars share
    /// their planned trajectories), instead of by [`Self::predictor`];
    /// false: every lead is predicted by [`Self::predictor`].
    pub shared_plans: bool,
    /// In the baseline run (`control: false`): record these cars' trips
    /// and the signals for their replays ([`super::replay`]); ignored when
    /// the run controls.
    pub replay: Option<ReplayRecording>,
}

/// The controller's options without the wall-clock cap per solve: the
/// iteration budgets bound each update's effort, and a run then gives the
/// same result whatever the machine's load and the thread count.
pub fn deterministic_mpc_options() -> MpcOptions {
    let mut o = MpcOptions::default();
    o.solve.max_time_s = f64::INFINITY;
    o
}

impl CosimOptions {
    /// Defaults for `inputs` with SUMO at `sumo_binary`.
    pub fn new(sumo_binary: PathBuf, inputs: SumoInputs, work_dir: PathBuf) -> Self {
        Self {
            sumo_binary,
            inputs,
            seed: 1,
            until_s: 3600.0,
            ego: Vec::new(),
            penetration: 0.0,
            controlled_type: None,
            predictor: PredictorKind::ConstantAccel,
            control: true,
            safety: true,
            emergency_decel_mps2: 6.0,
            mpc: deterministic_mpc_options(),
            work_dir,
            leader_look_ahead_m: 250.0,
            fail_updates_from_s: None,
            right_of_way: true,
            lane_change_room: true,
            shared_plans: true,
            replay: None,
        }
    }
}

/// [`Sample::edge`] of a step whose edge and lane position were not read
/// (they are read once per second).
pub const NO_EDGE: u32 = u32::MAX;

/// One SUMO step of a vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Speed, m/s.
    pub v_mps: f64,
    /// Odometer, m (SUMO's, read once per second; in between advanced by
    /// the speed as SUMO's Euler update does).
    pub odo_m: f64,
    /// Slope at the vehicle, rad.
    pub slope_rad: f32,
    /// Position on the lane, m (NaN when not read).
    pub lane_pos_m: f32,
    /// Index of the edge in [`CosimResult::edges`] ([`NO_EDGE`] when not read).
    pub edge: u32,
}

/// A vehicle's trip as SUMO ran it.
#[derive(Debug, Clone)]
pub struct VehicleTrace {
    /// Vehicle id.
    pub id: String,
    /// Vehicle type id.
    pub vtype: String,
    /// Vehicle class.
    pub vclass: String,
    /// Length, m.
    pub length_m: f64,
    /// Departure, s.
    pub depart_s: f64,
    /// Arrival, s (None: still driving at the end of the run).
    pub arrive_s: Option<f64>,
    /// Selected for control (driven by ecodrive when the run controls).
    pub selected: bool,
    /// Samples at depart_s, depart_s + dt, …
    pub samples: Vec<Sample>,
    /// Vehicles seen as this vehicle's leader (sampled every second).
    pub leaders: BTreeSet<String>,
    /// Collision episodes SUMO reported for this vehicle.
    pub collisions: usize,
    /// Teleports SUMO started for this vehicle.
    pub teleports: usize,
    /// Emergency-braking episodes: runs of steps in which the vehicle
    /// braked at its emergency deceleration or harder (SUMO's
    /// emergency-braking warning).
    pub emergency_brakes: usize,
    /// The vehicle's emergency deceleration in SUMO, m/s² (positive; a
    /// controlled car's is its controlled type's).
    pub emergency_decel_mps2: f64,
}

/// One plant step of a controlled car.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CarStep {
    /// Time at the start of the step, s.
    pub t_s: f64,
    /// Odometer (plant), m.
    pub d_m: f64,
    /// Speed (plant), m/s.
    pub v_mps: f64,
    /// State of charge.
    pub soc: f64,
    /// Battery power, W.
    pub p_bat_w: f64,
    /// Bumper gap to the leader, m (NaN: none within the look-ahead).
    pub gap_m: f64,
    /// Leader speed, m/s (NaN: none).
    pub lead_v_mps: f64,
    /// The safety layer braked.
    pub safety: bool,
    /// Source of the inputs.
    pub source: PlanSource,
    /// SUMO drove the car slower than set in the step that ended at `t_s`
    /// (its right of way held it); the plant was brought to SUMO's speed
    /// and position.
    pub sumo_yield: bool,
}

/// A prediction made at an update, kept to measure its error.
#[derive(Debug, Clone)]
pub struct PredictionRecord {
    /// Update time, s.
    pub t_s: f64,
    /// The lead predicted (None: no vehicle ahead, virtual lead).
    pub lead: Option<String>,
    /// Predicted rear bumper, k = 0..n, m (controlled car's axis).
    pub rear_m: Vec<f64>,
    /// Wall time of producing the prediction, s.
    pub cost_s: f64,
}

/// A predicted next change of the controlled car's first signal.
#[derive(Debug, Clone, Serialize)]
pub struct SignalPrediction {
    /// Update time, s.
    pub t_s: f64,
    /// Traffic light.
    pub tls: String,
    /// Link index.
    pub link: usize,
    /// Fixed-time program (else actuated or other).
    pub fixed_time: bool,
    /// Predicted time of the link's next state change, s.
    pub predicted_s: f64,
    /// Time it happened (None: not within the run).
    pub actual_s: Option<f64>,
}

/// A controlled car's run.
#[derive(Debug, Clone)]
pub struct ControlledTrace {
    /// Vehicle id.
    pub id: String,
    /// Plant steps.
    pub steps: Vec<CarStep>,
    /// MPC updates.
    pub updates: Vec<UpdateRecord>,
    /// Predictions of the lead.
    pub predictions: Vec<PredictionRecord>,
    /// Signal predictions.
    pub signal_predictions: Vec<SignalPrediction>,
    /// Stop-line crossings on red.
    pub red_crossings: usize,
    /// Stop-line crossings on yellow.
    pub yellow_crossings: usize,
    /// Safety interventions (episodes).
    pub safety_events: usize,
    /// Fallback plans (the previous plan, shifted) refused because they
    /// would cross a stop line that the signals now known show not green;
    /// the car-following law drove instead.
    pub shifted_plans_refused: usize,
    /// Steps in which the car-following law braked beyond the controller's
    /// bound for a red light it would otherwise have run.
    pub red_light_brake_steps: usize,
    /// Safety steps.
    pub safety_steps: usize,
    /// Leader changes seen at updates (a different vehicle, or none).
    pub leader_changes: usize,
    /// Distinct leaders seen at updates.
    pub leaders: Vec<String>,
    /// Largest |SUMO odometer − plant position| seen, m (in a step in
    /// which SUMO held the car: against the plant's previous position
    /// advanced at SUMO's speed).
    pub max_sync_error_m: f64,
    /// Steps in which SUMO drove the car slower than set (it held it for
    /// the right of way); the plant followed SUMO.
    pub sumo_yield_steps: usize,
    /// Steps driven in a yield zone (SUMO's right-of-way checks on).
    pub yield_zone_steps: usize,
    /// Steps inside a junction the car yields in, driven by the clearing
    /// acceleration instead of the plan.
    pub junction_clear_steps: usize,
    /// Times the car waited before its stop line for a foe still in the
    /// junction ([`occupied`]; episodes).
    pub junction_holds: usize,
    /// Steps the car's link counted as red for a foe still in the
    /// junction.
    pub junction_hold_steps: usize,
    /// Steps in which SUMO did not have the car on the network (teleport).
    pub missing_steps: usize,
    /// Steps in which the car dropped back for a strategic lane change
    /// that was blocked (its own, or one it blocked: [`lanes`]).
    pub lane_change_room_steps: usize,
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct CosimResult {
    /// SUMO's version string.
    pub sumo_version: String,
    /// Simulation step, s.
    pub dt_s: f64,
    /// First simulation time, s.
    pub begin_s: f64,
    /// Last simulation time, s.
    pub end_s: f64,
    /// Every vehicle that departed, by id.
    pub vehicles: BTreeMap<String, VehicleTrace>,
    /// Controlled cars (empty in a baseline run), by id.
    pub controlled: BTreeMap<String, ControlledTrace>,
    /// Edge ids (indexed by [`Sample::edge`]).
    pub edges: Vec<String>,
    /// Collision events (new colliding vehicles per step, in pairs).
    pub collisions: usize,
    /// Teleports.
    pub teleports: usize,
    /// Emergency-braking episodes.
    pub emergency_brakes: usize,
    /// Wall time of the run, s.
    pub wall_s: f64,
    /// Wall time spent in TraCI round trips and SUMO steps, s.
    pub traci_s: f64,
    /// Wall time of the MPC updates, s.
    pub mpc_s: f64,
    /// Wall time of the oracle's look-aheads, s.
    pub oracle_s: f64,
    /// SUMO steps (look-ahead steps not included).
    pub steps: usize,
    /// TraCI round trips.
    pub round_trips: u64,
}

impl CosimResult {
    /// A run of step `dt_s` (s) that begins and, so far, ends at `begin_s`
    /// (s), with no vehicle yet.
    pub fn empty(dt_s: f64, begin_s: f64) -> Self {
        Self {
            sumo_version: String::new(),
            dt_s,
            begin_s,
            end_s: begin_s,
            vehicles: BTreeMap::new(),
            controlled: BTreeMap::new(),
            edges: Vec::new(),
            collisions: 0,
            teleports: 0,
            emergency_brakes: 0,
            wall_s: 0.0,
            traci_s: 0.0,
            mpc_s: 0.0,
            oracle_s: 0.0,
            steps: 0,
            round_trips: 0,
        }
    }
}

/// The seeded draw of `id`: uniform in [0, 1), a function of (seed, id)
/// only (FNV-1a then a SplitMix64 finaliser).
pub fn selection_draw(seed: u64, vehicle: &str) -> f64 {
    let mut h: u64 = 0xcbf29ce484222325 ^ seed.wrapping_mul(0x9E3779B97F4A7C15);
    for b in vehicle.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h = (h ^ (h >> 30)).wrapping_mul(0xbf58476d1ce4e5b9);
    h = (h ^ (h >> 27)).wrapping_mul(0x94d049bb133111eb);
    h ^= h >> 31;
    (h >> 11) as f64 / (1u64 << 53) as f64
}

/// A controlled car's controller state.
struct Controlled {
    id: String,
    mpc: Mpc,
    x: PlantState,
    plan: Option<Plan>,
    tf_fb: f64,
    tr_fb: f64,
    in_safety: bool,
    force_update: bool,
    sc: Scenario,
    min_gap_m: f64,
    last_leader: Option<String>,
    trace: ControlledTrace,
    /// This step's observation.
    obs: Option<CarObs>,
    /// Prediction for this step's update.
    pred: Option<(Prediction, Option<String>, f64)>,
    /// Speed set in SUMO for the step that just ended, m/s, the plant's
    /// state at that step's start and the grade it drove, rad.
    set_speed: Option<(f64, PlantState, f64)>,
    /// The yield zone the car is in.
    zone: Option<Zone>,
    /// Speed mode SUMO has for the car.
    speed_mode: i32,
    /// SUMO held the car in the step that just ended.
    held: bool,
    /// When SUMO last held the car, s (simulation time; −∞: never).
    held_at_s: f64,
    /// The junction ahead is occupied ([`occupied`]).
    block: Option<Hold>,
    /// This step's cap on the acceleration for a lane change that needs
    /// room ([`lanes::room_accel`]), m/s².
    room_mps2: Option<f64>,
    /// When the car last made room for a lane change, s (−∞: never).
    room_at_s: f64,
    /// The stop line the plant's last step crossed (odometer, m) and the
    /// link's state then: counted once SUMO shows the car past it (SUMO
    /// may have held it before the line).
    crossing: Option<(f64, SignalState)>,
}

impl Controlled {
    /// Count the crossing of the last step's plant move, if SUMO's position
    /// (`odo_m`, m; `None`: the car left the network, having crossed) is
    /// past the stop line.
    fn confirm_crossing(&mut self, odo_m: Option<f64>) {
        let Some((line_m, state)) = self.crossing.take() else {
            return;
        };
        // SUMO stops a car that may not pass exactly at the line
        if odo_m.is_some_and(|d| d <= line_m + 1e-6) {
            return;
        }
        match state {
            SignalState::Red => self.trace.red_crossings += 1,
            SignalState::Yellow => self.trace.yellow_crossings += 1,
            SignalState::Green => {}
        }
    }

    /// Take a step's review of the car's hold ([`review_hold`]): the hold,
    /// its counts, and a re-plan when one is due.
    fn apply_hold(&mut self, r: HoldReview) {
        if r.started {
            self.trace.junction_holds += 1;
        }
        if r.hold.is_some() {
            self.trace.junction_hold_steps += 1;
        }
        self.force_update |= r.replan;
        self.block = r.hold;
    }
}

/// The leftover lanes of a car's junction ahead as queried in a step's
/// batch ([`yielding::leftover_lanes`](super::yielding::leftover_lanes)).
struct LeftoverQuery {
    /// Each lane and the index of its vehicle list in the batch.
    lanes: Vec<(String, usize)>,
    /// Distance to the stop line, m.
    stop_m: f64,
    /// The junction's traffic light.
    tls: String,
}

/// What SUMO says about a controlled car at a step.
#[derive(Debug, Clone)]
struct CarObs {
    slope_rad: f64,
    leader: Option<(String, f64)>,
    tls: Vec<NextTls>,
}

/// Leader data at a step.
#[derive(Debug, Clone, Default)]
struct LeadObs {
    v_mps: f64,
    a_mps2: f64,
    length_m: f64,
    allowed_mps: f64,
    own_leader: Option<(String, f64)>,
    min_gap_m: f64,
    tls: Vec<NextTls>,
}

/// Whether the switches of light `tls_id` are exact (a fixed-time
/// program's); an actuated one's are only predicted, and an unknown light
/// counts as inexact.
fn switch_is_exact(tls_now: &HashMap<String, TlsNow>, tls_id: &str) -> bool {
    tls_now
        .get(tls_id)
        .is_some_and(|tn| is_fixed_time(&tn.logic))
}

/// A traffic light's program and its state now.
#[derive(Debug, Clone)]
struct TlsNow {
    logic: Logic,
    phase: usize,
    next_switch_s: f64,
    /// Start of the current phase, s.
    phase_start_s: f64,
    /// How long a car's own detection keeps a green of this light going
    /// past its scheduled switch, s ([`own_actuation_s`]; 0 for fixed-time).
    own_actuation_s: f64,
    state: String,
}

fn dummy_lead() -> Vec<LeadSample> {
    vec![
        LeadSample {
            t: 0.0,
            d: 0.0,
            v: 0.0,
            a: 0.0,
        },
        LeadSample {
            t: 0.1,
            d: 0.0,
            v: 0.0,
            a: 0.0,
        },
    ]
}

struct Ctx<'c> {
    sumo: Sumo,
    /// The oracle's second SUMO: it loads the main run's saved state and
    /// runs the look-ahead, so that the main run is never reloaded.
    shadow: Option<Sumo>,
    traci_s: f64,
    t: f64,
    /// Programs by light, with their own-actuation time
    /// ([`TlsNow::own_actuation_s`]).
    tls_cache: HashMap<String, (Logic, f64)>,
    lane_cache: HashMap<String, (f64, f64)>,
    /// The links of each light, for the occupancy rule.
    links_cache: HashMap<String, TlsLinks>,
    /// SUMO's internal foes of each internal lane.
    foes_cache: HashMap<String, Vec<String>>,
    /// The network as read from its file, for the road ahead of a
    /// controlled car (speed limits with the junctions' lanes, grades).
    net: Option<Network>,
    _cfg: &'c VehicleConfig,
}

impl Ctx<'_> {
    fn run(&mut self, b: &Batch) -> Result<Answers, CosimError> {
        let t0 = Instant::now();
        let r = self.sumo.conn.run(b).map_err(|e| traci_err(self.t, e));
        self.traci_s += t0.elapsed().as_secs_f64();
        r
    }
    fn conn(&mut self) -> &mut Connection {
        &mut self.sumo.conn
    }
    fn err(&self, e: super::traci::TraciError) -> CosimError {
        traci_err(self.t, e)
    }

    /// Lane (max speed, length), cached.
    fn lane(&mut self, lane: &str) -> Result<(f64, f64), CosimError> {
        if let Some(v) = self.lane_cache.get(lane) {
            return Ok(*v);
        }
        let mut b = Batch::new();
        b.get(id::GET_LANE, id::VAR_MAXSPEED, lane, None);
        b.get(id::GET_LANE, id::VAR_LENGTH, lane, None);
        let a = self.run(&b)?;
        let v = (
            a.f64(0).map_err(|e| self.err(e))?,
            a.f64(1).map_err(|e| self.err(e))?,
        );
        self.lane_cache.insert(lane.to_string(), v);
        Ok(v)
    }

    /// The leftover lanes of link `k` of light `tls` whose state string is
    /// `state` ([`leftover_lanes`]); the light's links and its lanes'
    /// internal foes are read from SUMO once.
    fn leftover(&mut self, tls: &str, k: usize, state: &str) -> Result<Vec<String>, CosimError> {
        if !self.links_cache.contains_key(tls) {
            let mut b = Batch::new();
            b.get(id::GET_TL, id::TL_CONTROLLED_LINKS, tls, None);
            let a = self.run(&b)?;
            let links = decode_controlled_links(&mut a.value(0)).map_err(|e| self.err(e))?;
            // the internal lane past each internal junction
            let mut after: HashMap<String, String> = HashMap::new();
            let mut todo: Vec<String> = links
                .iter()
                .flatten()
                .map(|l| l.via_lane.clone())
                .filter(|v| !v.is_empty())
                .collect();
            todo.sort();
            todo.dedup();
            while !todo.is_empty() {
                let mut b = Batch::new();
                for lane in &todo {
                    b.get(id::GET_LANE, id::LANE_LINKS, lane, None);
                }
                let a = self.run(&b)?;
                let mut next = Vec::new();
                for (i, lane) in todo.iter().enumerate() {
                    let out = decode_lane_links(&mut a.value(i)).map_err(|e| self.err(e))?;
                    if let Some(l) = out.iter().find(|l| !l.via_lane.is_empty()) {
                        if !after.contains_key(lane) && !after.values().any(|v| *v == l.via_lane) {
                            after.insert(lane.clone(), l.via_lane.clone());
                            next.push(l.via_lane.clone());
                        }
                    }
                }
                todo = next;
            }
            self.links_cache
                .insert(tls.to_string(), TlsLinks::new(&links, &after));
        }
        let own: Vec<String> = self.links_cache[tls]
            .lanes
            .get(k)
            .into_iter()
            .flatten()
            .filter(|l| !self.foes_cache.contains_key(*l))
            .cloned()
            .collect();
        if !own.is_empty() {
            let mut b = Batch::new();
            for lane in &own {
                let mut w = Writer::default();
                w.typed_string("");
                b.get(id::GET_LANE, id::VAR_FOES, lane, Some(&w));
            }
            let a = self.run(&b)?;
            for (i, lane) in own.into_iter().enumerate() {
                let foes = a.string_list(i).map_err(|e| self.err(e))?;
                self.foes_cache.insert(lane, foes);
            }
        }
        Ok(
            leftover_lanes(k, &self.links_cache[tls], &self.foes_cache, state)
                .into_iter()
                .map(str::to_string)
                .collect(),
        )
    }

    /// How far a vehicle at `pos_m` (m) on internal lane `lane` of light
    /// `tls` drives until its front leaves the junction: the rest of that
    /// lane and the link's internal lanes after it, m.
    fn leave_junction_m(&mut self, tls: &str, lane: &str, pos_m: f64) -> Result<f64, CosimError> {
        let rest: Vec<String> = match self.links_cache.get(tls) {
            Some(links) => match links.link_of.get(lane) {
                Some(&k) => links.lanes[k]
                    .iter()
                    .skip_while(|l| *l != lane)
                    .cloned()
                    .collect(),
                None => vec![lane.to_string()],
            },
            None => vec![lane.to_string()],
        };
        let mut m = -pos_m;
        for l in &rest {
            m += self.lane(l)?.1;
        }
        Ok(m.max(0.0))
    }

    /// [`own_actuation_s`] of the actuated light `tls` from its program's
    /// `detector-gap` and `max-gap` parameters (SUMO's defaults where a
    /// program does not set them).
    fn own_actuation(&mut self, tls: &str) -> Result<f64, CosimError> {
        const KEYS: [&str; 2] = ["detector-gap", "max-gap"];
        let mut b = Batch::new();
        for key in KEYS {
            let mut w = Writer::default();
            w.typed_string(key);
            b.get(id::GET_TL, id::VAR_PARAMETER, tls, Some(&w));
        }
        let a = self.run(&b)?;
        let param = |i: usize, default: f64| -> Result<f64, CosimError> {
            let text = a.string(i).map_err(|e| traci_err(self.t, e))?;
            let text = text.trim();
            if text.is_empty() {
                return Ok(default);
            }
            text.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v >= 0.0)
                .ok_or_else(|| CosimError::Input {
                    file: format!("traffic light {tls}"),
                    message: format!(
                        "parameter `{}`: expected a duration in seconds, found `{text}`",
                        KEYS[i]
                    ),
                })
        };
        Ok(own_actuation_s(
            param(0, DEFAULT_DETECTOR_GAP_S)?,
            param(1, DEFAULT_MAX_GAP_S)?,
        ))
    }

    /// States of the traffic lights `ids` now (programs cached by id and
    /// program id).
    fn tls_now(&mut self, ids: &BTreeSet<String>) -> Result<HashMap<String, TlsNow>, CosimError> {
        let mut b = Batch::new();
        for t in ids {
            b.get(id::GET_TL, id::TL_RED_YELLOW_GREEN_STATE, t, None);
            b.get(id::GET_TL, id::TL_CURRENT_PHASE, t, None);
            b.get(id::GET_TL, id::TL_NEXT_SWITCH, t, None);
            b.get(id::GET_TL, id::TL_CURRENT_PROGRAM, t, None);
            b.get(id::GET_TL, id::TL_SPENT_DURATION, t, None);
        }
        let a = self.run(&b)?;
        let mut out = HashMap::new();
        for (i, t) in ids.iter().enumerate() {
            let e = |x| traci_err(self.t, x);
            let state = a.string(5 * i).map_err(e)?;
            let phase = a.i32(5 * i + 1).map_err(e)?.max(0) as usize;
            let next_switch_s = a.f64(5 * i + 2).map_err(e)?;
            let program = a.string(5 * i + 3).map_err(e)?;
            let spent_s = a.f64(5 * i + 4).map_err(e)?;
            let cached = self
                .tls_cache
                .get(t)
                .filter(|(l, _)| l.program_id == program)
                .cloned();
            let (logic, own_actuation) = match cached {
                Some(c) => c,
                None => {
                    let t0 = Instant::now();
                    let logics = self.conn().tls_programs(t).map_err(|x| traci_err(0.0, x))?;
                    self.traci_s += t0.elapsed().as_secs_f64();
                    let l = logics
                        .into_iter()
                        .find(|l| l.program_id == program)
                        .ok_or_else(|| CosimError::Input {
                            file: format!("traffic light {t}"),
                            message: format!("current program `{program}` not among its programs"),
                        })?;
                    let own = if is_fixed_time(&l) {
                        0.0
                    } else {
                        self.own_actuation(t)?
                    };
                    self.tls_cache.insert(t.clone(), (l.clone(), own));
                    (l, own)
                }
            };
            out.insert(
                t.clone(),
                TlsNow {
                    logic,
                    phase,
                    next_switch_s,
                    phase_start_s: self.t - spent_s,
                    own_actuation_s: own_actuation,
                    state,
                },
            );
        }
        Ok(out)
    }
}

/// The state character of `link` during the step that starts at `t_s`:
/// the next phase's when SUMO's switch is due at `t_s`.
fn state_during_next_step(tn: &TlsNow, link: usize, t_s: f64) -> Option<char> {
    if tn.next_switch_s <= t_s + 1e-6 {
        let n = tn.logic.phases.len();
        let cur = tn.logic.phases.get(tn.phase)?;
        let next = cur
            .next
            .first()
            .copied()
            .filter(|&q| q < n)
            .unwrap_or((tn.phase + 1) % n);
        tn.logic.phases.get(next)?.state.chars().nth(link)
    } else {
        tn.state.chars().nth(link)
    }
}

/// Signals of a next-TLS list: stop lines at `front_m + distance` on the
/// controlled car's axis, timelines from `t_s` to `until_s`.
fn signals_of(
    tls: &[NextTls],
    now: &HashMap<String, TlsNow>,
    front_m: f64,
    t_s: f64,
    until_s: f64,
    max_dist_m: f64,
) -> Vec<Signal> {
    let mut out = Vec::new();
    for n in tls.iter().filter(|n| n.distance_m <= max_dist_m) {
        let Some(s) = now.get(&n.tls_id) else {
            continue;
        };
        let switch_s = own_approach_switch(
            &s.logic,
            s.phase,
            s.next_switch_s,
            s.phase_start_s,
            n.link_index,
            s.own_actuation_s,
        );
        let Some(intervals) =
            link_timeline(&s.logic, s.phase, switch_s, n.link_index, t_s, until_s)
        else {
            continue;
        };
        out.push(Signal {
            id: format!("{}:{}", n.tls_id, n.link_index),
            stop_line_m: front_m + n.distance_m.max(0.0),
            intervals,
        });
    }
    out
}

fn decode_tls(a: &Answers, i: usize) -> Result<Vec<NextTls>, super::traci::TraciError> {
    super::traci::decode_next_tls(&mut a.value(i))
}

fn decode_leader(a: &Answers, i: usize) -> Result<Option<(String, f64)>, super::traci::TraciError> {
    super::traci::decode_leader(&mut a.value(i))
}

fn leader_param(look: f64) -> Writer {
    let mut w = Writer::default();
    w.typed_f64(look);
    w
}

/// The plant states of a plan's trajectory from `x` at steps 0..=n of `dt`
/// (the plant stepped with the plan's inputs on a constant `grade` rad;
/// past the plan's end, or without one, the speed is held).
fn plan_trajectory(
    plant: &Plant,
    x: &PlantState,
    plan: Option<&Plan>,
    grade: f64,
    n: usize,
    dt: f64,
) -> Vec<PlantState> {
    let mut s = *x;
    let mut out = Vec::with_capacity(n + 1);
    for k in 0..=n {
        out.push(s);
        if k == n {
            break;
        }
        s = match plan.and_then(|p| p.input_at(x.t_s + k as f64 * dt, dt)) {
            Some(u) => plant.step(&s, &u, grade, dt).next,
            None => PlantState {
                d_m: s.d_m + dt * s.v_mps,
                ..s
            },
        };
    }
    out
}

/// A controlled lead's planned trajectory over `n` steps of `dt` from its
/// plant state `x` ([`plan_trajectory`]), as a prediction on the follower's
/// axis: its rear bumper starts at `rear_m` (m) and moves as the lead's
/// plan moves it.
fn shared_plan_prediction(
    plant: &Plant,
    x: &PlantState,
    plan: &Plan,
    grade: f64,
    rear_m: f64,
    n: usize,
    dt: f64,
) -> Prediction {
    // one step beyond the horizon for the last sample's acceleration
    let states = plan_trajectory(plant, x, Some(plan), grade, n + 1, dt);
    Prediction {
        rear_m: states[..=n]
            .iter()
            .map(|s| rear_m + (s.d_m - x.d_m))
            .collect(),
        v_mps: states[..=n].iter().map(|s| s.v_mps).collect(),
        a_mps2: states
            .windows(2)
            .map(|w| (w[1].v_mps - w[0].v_mps) / dt)
            .collect(),
    }
}

/// The speed of a plan's trajectory from `x` at steps 0..n
/// ([`plan_trajectory`]).
fn plan_speeds(
    plant: &Plant,
    x: &PlantState,
    plan: Option<&Plan>,
    grade: f64,
    n: usize,
    dt: f64,
) -> Vec<f64> {
    plan_trajectory(plant, x, plan, grade, n, dt)[..n]
        .iter()
        .map(|s| s.v_mps)
        .collect()
}

/// Run a co-simulation.
pub fn run(
    vehicle: &crate::Car,
    opts: &CosimOptions,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<CosimResult, CosimError> {
    let wall0 = Instant::now();
    let cfg = vehicle.config();
    let c = &cfg.controller;
    let dt = c.dt_s;
    if (cfg.simulation.plant_dt_s - dt).abs() > 1e-12 {
        return Err(CosimError::Input {
            file: "vehicle preset".into(),
            message: format!(
                "simulation.plant_dt_s ({}) must equal controller.dt_s ({}): SUMO steps at the controller's step",
                cfg.simulation.plant_dt_s, dt
            ),
        });
    }
    if !(0.0..=1.0).contains(&opts.penetration) {
        return Err(CosimError::Input {
            file: "--penetration".into(),
            message: format!("expected a share in [0, 1], found {}", opts.penetration),
        });
    }
    let n = cfg.horizon_steps();
    std::fs::create_dir_all(&opts.work_dir).map_err(|e| CosimError::Input {
        file: opts.work_dir.display().to_string(),
        message: format!("cannot create the work directory: {e}"),
    })?;
    let oracle = opts.control && opts.predictor == PredictorKind::Oracle;
    // In yield zones SUMO's safe speed is a bound of the controlled cars'
    // own vehicle type (super::yielding): it is defined in an additional
    // file written beside the run's other outputs.
    let own_type = opts.control && opts.right_of_way;
    let mut extra_additional = Vec::new();
    if own_type {
        let file = opts.work_dir.join("ecodrive-controlled.add.xml");
        let tau_s = c.h_min_s.max(dt);
        std::fs::write(&file, controlled_vtype_xml(c.gap_hard_min_m, tau_s)).map_err(|e| {
            CosimError::Input {
                file: file.display().to_string(),
                message: format!("cannot write the controlled cars' vehicle type: {e}"),
            }
        })?;
        extra_additional.push(file);
    }
    // the network named before SUMO starts (its own message on a missing
    // network is a failed handshake)
    let net_file = opts.inputs.net_file()?;
    let mut extra_args = Vec::new();
    if let Some(rec) = opts.replay.as_ref().filter(|_| !opts.control) {
        rec.write_additional(&net_file)?;
        extra_additional.push(rec.additional.clone());
        extra_args = rec.sumo_args();
    }
    let launch = LaunchOptions {
        binary: opts.sumo_binary.clone(),
        inputs: opts.inputs.clone(),
        seed: opts.seed,
        step_s: dt,
        save_rng: oracle,
        log_file: opts.work_dir.join(if opts.control {
            "sumo.log"
        } else {
            "sumo-baseline.log"
        }),
        extra_additional,
        extra_args,
    };
    // only the controlled cars read the network, for the road ahead
    let net = if opts.control {
        let file = net_file;
        Some(Network::read(&file).map_err(|e| CosimError::Input {
            file: file.display().to_string(),
            message: format!("the SUMO network: {e}"),
        })?)
    } else {
        None
    };
    let sumo = Sumo::start(&launch)?;
    let shadow = if oracle {
        let mut l = launch.clone();
        l.log_file = opts.work_dir.join("sumo-oracle.log");
        Some(Sumo::start(&l)?)
    } else {
        None
    };
    let mut ctx = Ctx {
        sumo,
        shadow,
        traci_s: 0.0,
        t: 0.0,
        tls_cache: HashMap::new(),
        lane_cache: HashMap::new(),
        links_cache: HashMap::new(),
        foes_cache: HashMap::new(),
        net,
        _cfg: cfg,
    };
    let res = run_loop(vehicle, opts, &mut ctx, n, oracle, progress);
    let shut = ctx.sumo.shutdown();
    if let Some(sh) = ctx.shadow.as_mut() {
        let _ = sh.shutdown();
    }
    let mut res = match res {
        Ok(r) => r,
        Err(e) => {
            let tail = ctx.sumo.log_tail();
            return Err(match e {
                CosimError::Traci { t_s, source } => CosimError::SumoRun {
                    t_s,
                    message: format!(
                        "{source}\nSUMO's log ({}):\n{tail}",
                        launch.log_file.display()
                    ),
                },
                other => other,
            });
        }
    };
    shut?;
    res.sumo_version = ctx.sumo.version.clone();
    res.traci_s = ctx.traci_s;
    res.round_trips = ctx.sumo.conn.round_trips;
    res.wall_s = wall0.elapsed().as_secs_f64();
    Ok(res)
}

#[allow(clippy::too_many_arguments)]
fn run_loop(
    vehicle: &crate::Car,
    opts: &CosimOptions,
    ctx: &mut Ctx<'_>,
    n: usize,
    oracle: bool,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<CosimResult, CosimError> {
    let (cfg, plant) = (vehicle.config(), vehicle.plant());
    let c = &cfg.controller;
    let dt = c.dt_s;
    let begin = ctx.sumo.conn.time().map_err(|e| traci_err(0.0, e))?;
    ctx.t = begin;
    let mut res = CosimResult::empty(dt, begin);
    let mut edge_ix: HashMap<String, u32> = HashMap::new();
    let mut live: Vec<String>;
    let mut cars: Vec<Controlled> = Vec::new();
    let mut prev_colliding: HashSet<String> = HashSet::new();
    // vehicles braking at their emergency deceleration in the last step
    let mut braking_hard: HashSet<String> = HashSet::new();
    let mut tls_log: HashMap<String, Vec<(f64, String)>> = HashMap::new();
    let mut tls_state_prev: HashMap<String, String> = HashMap::new();
    let mut seen_tls: BTreeSet<String> = BTreeSet::new();
    // vehicles whose strategic lane change is blocked (lanes), by id
    let mut lc_blocked: BTreeMap<String, BlockedChange> = BTreeMap::new();
    let ego_set: HashSet<&str> = opts.ego.iter().map(|s| s.as_str()).collect();
    let mut egos_seen: HashSet<String> = HashSet::new();
    let ui = c.update_interval_s;
    let state_file = opts.work_dir.join("oracle-state.xml");
    let state_path = state_file.display().to_string();
    let mut k_step = 0usize;
    loop {
        // 1. advance SUMO
        let t0 = Instant::now();
        ctx.sumo.conn.step(0.0).map_err(|e| traci_err(ctx.t, e))?;
        ctx.traci_s += t0.elapsed().as_secs_f64();
        k_step += 1;
        res.steps += 1;
        let mut b = Batch::new();
        b.get(id::GET_SIM, id::VAR_TIME, "", None);
        b.get(id::GET_SIM, id::VAR_DEPARTED_VEHICLES_IDS, "", None);
        b.get(id::GET_SIM, id::VAR_ARRIVED_VEHICLES_IDS, "", None);
        b.get(id::GET_SIM, id::VAR_COLLIDING_VEHICLES_IDS, "", None);
        b.get(
            id::GET_SIM,
            id::VAR_TELEPORT_STARTING_VEHICLES_IDS,
            "",
            None,
        );
        b.get(id::GET_SIM, id::VAR_MIN_EXPECTED_VEHICLES, "", None);
        b.get(id::GET_VEHICLE, id::ID_LIST, "", None);
        let a = ctx.run(&b)?;
        let t_prev = ctx.t;
        let e = |x| traci_err(t_prev, x);
        let t = a.f64(0).map_err(e)?;
        ctx.t = t;
        res.end_s = t;
        let departed = a.string_list(1).map_err(e)?;
        let arrived = a.string_list(2).map_err(e)?;
        let colliding: HashSet<String> = a.string_list(3).map_err(e)?.into_iter().collect();
        let teleporting = a.string_list(4).map_err(e)?;
        let expected = a.i32(5).map_err(e)?;
        live = a.string_list(6).map_err(e)?;
        for v in &arrived {
            if let Some(tr) = res.vehicles.get_mut(v) {
                tr.arrive_s = Some(t);
            }
        }
        // finished controlled cars leave the loop
        let arrived_set: HashSet<&String> = arrived.iter().collect();
        let mut i = 0;
        while i < cars.len() {
            if arrived_set.contains(&cars[i].id) {
                let car = cars.remove(i);
                res.controlled.insert(car.id.clone(), car.trace);
            } else {
                i += 1;
            }
        }
        let new_coll: Vec<&String> = colliding.difference(&prev_colliding).collect();
        res.collisions += new_coll.len().div_ceil(2);
        for v in &new_coll {
            if let Some(tr) = res.vehicles.get_mut(*v) {
                tr.collisions += 1;
            }
        }
        prev_colliding = colliding;
        for v in &teleporting {
            res.teleports += 1;
            if let Some(tr) = res.vehicles.get_mut(v) {
                tr.teleports += 1;
            }
        }
        // 2. departures
        if !departed.is_empty() {
            let mut b = Batch::new();
            for v in &departed {
                b.get(id::GET_VEHICLE, id::VAR_TYPE, v, None);
                b.get(id::GET_VEHICLE, id::VAR_VEHICLECLASS, v, None);
                b.get(id::GET_VEHICLE, id::VAR_LENGTH, v, None);
                b.get(id::GET_VEHICLE, id::VAR_MINGAP, v, None);
                b.get(id::GET_VEHICLE, id::VAR_EMERGENCY_DECEL, v, None);
            }
            let a = ctx.run(&b)?;
            let e = |x| traci_err(t, x);
            let mut take = Batch::new();
            for (i, v) in departed.iter().enumerate() {
                const PER: usize = 5;
                let vtype = a.string(PER * i).map_err(e)?;
                let vclass = a.string(PER * i + 1).map_err(e)?;
                let length_m = a.f64(PER * i + 2).map_err(e)?;
                let mut min_gap = a.f64(PER * i + 3).map_err(e)?;
                let emergency_decel = a.f64(PER * i + 4).map_err(e)?;
                let matches = match &opts.controlled_type {
                    Some(ty) => *ty == vtype || *ty == vclass,
                    None => vclass == "passenger",
                };
                let selected = ego_set.contains(v.as_str())
                    || (matches
                        && opts.penetration > 0.0
                        && selection_draw(opts.seed, v) < opts.penetration);
                if ego_set.contains(v.as_str()) {
                    egos_seen.insert(v.clone());
                }
                res.vehicles.insert(
                    v.clone(),
                    VehicleTrace {
                        id: v.clone(),
                        vtype,
                        vclass: vclass.clone(),
                        length_m,
                        depart_s: t,
                        arrive_s: None,
                        selected,
                        samples: Vec::new(),
                        leaders: BTreeSet::new(),
                        collisions: 0,
                        teleports: 0,
                        emergency_brakes: 0,
                        emergency_decel_mps2: emergency_decel,
                    },
                );
                if selected && opts.control {
                    let mut w = Writer::default();
                    w.typed_i32(SPEED_MODE_FREE);
                    take.set(id::SET_VEHICLE, id::VAR_SPEEDSETMODE, v, &w);
                    if opts.right_of_way {
                        let mut w = Writer::default();
                        w.typed_string(CONTROLLED_VTYPE);
                        take.set(id::SET_VEHICLE, id::VAR_TYPE, v, &w);
                        let ty = ControlledType::new(
                            length_m,
                            &vclass,
                            emergency_decel,
                            c.a_min_mps2,
                            c.a_max_mps2,
                        );
                        for (var, value) in ty.settings() {
                            take.set(id::SET_VEHICLE, var, v, &value.writer());
                        }
                        if let Some(tr) = res.vehicles.get_mut(v) {
                            tr.emergency_decel_mps2 = ty.emergency_decel_mps2;
                        }
                        min_gap = c.gap_hard_min_m;
                    }
                    cars.push(Controlled {
                        id: v.clone(),
                        mpc: Mpc::new(vehicle, opts.mpc.clone()),
                        x: PlantState {
                            t_s: t,
                            d_m: 0.0,
                            v_mps: 0.0,
                            soc: cfg.simulation.soc0,
                            temp_c: plant.initial_temperature_c(),
                        },
                        plan: None,
                        tf_fb: 0.0,
                        tr_fb: 0.0,
                        in_safety: false,
                        force_update: true,
                        sc: Scenario {
                            name: v.clone(),
                            description: String::new(),
                            reference_analog: None,
                            metadata: Metadata::default(),
                            lead: dummy_lead(),
                            lead_length_m: 5.0,
                            signals: Vec::new(),
                            speed_limit: RouteProfile::constant(c.v_max_mps),
                            grade: RouteProfile::constant(0.0),
                        },
                        min_gap_m: min_gap,
                        last_leader: None,
                        trace: ControlledTrace {
                            id: v.clone(),
                            steps: Vec::new(),
                            updates: Vec::new(),
                            predictions: Vec::new(),
                            signal_predictions: Vec::new(),
                            red_crossings: 0,
                            yellow_crossings: 0,
                            safety_events: 0,
                            shifted_plans_refused: 0,
                            red_light_brake_steps: 0,
                            safety_steps: 0,
                            leader_changes: 0,
                            leaders: Vec::new(),
                            max_sync_error_m: 0.0,
                            sumo_yield_steps: 0,
                            yield_zone_steps: 0,
                            junction_clear_steps: 0,
                            junction_holds: 0,
                            junction_hold_steps: 0,
                            missing_steps: 0,
                            lane_change_room_steps: 0,
                        },
                        obs: None,
                        pred: None,
                        set_speed: None,
                        zone: None,
                        speed_mode: SPEED_MODE_FREE,
                        held: false,
                        held_at_s: f64::NEG_INFINITY,
                        block: None,
                        room_mps2: None,
                        room_at_s: f64::NEG_INFINITY,
                        crossing: None,
                    });
                }
            }
            if !take.is_empty() {
                ctx.run(&take)?;
            }
        }
        // 3. every vehicle's state (+ leaders every second, + the
        // controlled cars' leader and signals every step)
        let sample_leaders = k_step % 10 == 0;
        let live_set: HashSet<&String> = live.iter().collect();
        let ctl_ix: HashMap<String, usize> = cars
            .iter()
            .enumerate()
            .filter(|(_, car)| live_set.contains(&car.id))
            .map(|(i, car)| (car.id.clone(), i))
            .collect();
        let mut b = Batch::new();
        let lp = leader_param(opts.leader_look_ahead_m);
        let lp100 = leader_param(100.0);
        // every step: speed and slope (the energy); every second, and at a
        // vehicle's first step: odometer, edge, lane position, leader
        let mut offs: Vec<(usize, bool)> = Vec::with_capacity(live.len());
        for v in &live {
            let full = sample_leaders || res.vehicles.get(v).is_none_or(|tr| tr.samples.is_empty());
            offs.push((b.len(), full));
            b.get(id::GET_VEHICLE, id::VAR_SPEED, v, None);
            b.get(id::GET_VEHICLE, id::VAR_SLOPE, v, None);
            if full {
                b.get(id::GET_VEHICLE, id::VAR_DISTANCE, v, None);
                b.get(id::GET_VEHICLE, id::VAR_ROAD_ID, v, None);
                b.get(id::GET_VEHICLE, id::VAR_LANEPOSITION, v, None);
                b.get(id::GET_VEHICLE, id::VAR_LEADER, v, Some(&lp100));
            }
        }
        let ctl_live: Vec<usize> = {
            let mut v: Vec<usize> = ctl_ix.values().copied().collect();
            v.sort();
            v
        };
        // a car before the stop line of its yield zone: the vehicles on the
        // junction's lanes that a phase now over left there
        // (yielding::leftover_lanes; the lights' states of the step before;
        // whatever the car's own light shows, since a car timed to arrive
        // as its green begins is the one that meets them)
        let mut left_q: Vec<Option<LeftoverQuery>> = Vec::with_capacity(ctl_live.len());
        let mut lane_q: HashMap<String, usize> = HashMap::new();
        let mut ctl_j: Vec<usize> = Vec::with_capacity(ctl_live.len());
        for &ci in &ctl_live {
            let car = &cars[ci];
            let v = &car.id;
            ctl_j.push(b.len());
            b.get(id::GET_VEHICLE, id::VAR_LEADER, v, Some(&lp));
            b.get(id::GET_VEHICLE, id::VAR_NEXT_TLS, v, None);
            b.get(id::GET_VEHICLE, id::VAR_DISTANCE, v, None);
            let nt = car.obs.as_ref().and_then(|o| o.tls.first());
            let check = match (car.zone, nt) {
                (Some(z), Some(nt))
                    if car.x.d_m < z.stop_m && nt.distance_m <= ZONE_BEFORE_M + 10.0 =>
                {
                    tls_state_prev.get(&nt.tls_id).map(|st| {
                        (
                            nt.tls_id.clone(),
                            nt.link_index,
                            st.clone(),
                            z.stop_m - car.x.d_m,
                        )
                    })
                }
                _ => None,
            };
            let Some((tls, k, state, stop_m)) = check else {
                left_q.push(None);
                continue;
            };
            let lanes = ctx.leftover(&tls, k, &state)?;
            let ix = lanes
                .into_iter()
                .map(|lane| {
                    let i = *lane_q.entry(lane.clone()).or_insert_with(|| {
                        b.get(id::GET_LANE, id::LAST_STEP_VEHICLE_ID_LIST, &lane, None)
                    });
                    (lane, i)
                })
                .collect();
            left_q.push(Some(LeftoverQuery {
                lanes: ix,
                stop_m,
                tls,
            }));
        }
        // lane-change states towards the left and the right: the
        // controlled cars' every step, the other vehicles' every second
        // (a blocked change lasts seconds)
        let mut lc_q: Vec<(usize, usize)> = Vec::new();
        for (i, v) in live.iter().enumerate() {
            if !opts.lane_change_room || (!sample_leaders && !ctl_ix.contains_key(v)) {
                continue;
            }
            lc_q.push((i, b.len()));
            for dir in [1, -1] {
                let mut w = Writer::default();
                w.typed_i32(dir);
                b.get(id::GET_VEHICLE, id::CMD_CHANGELANE, v, Some(&w));
            }
        }
        let a = ctx.run(&b)?;
        let e = |x| traci_err(t, x);
        let mut obs_speed: HashMap<&str, f64> = HashMap::new();
        for (i, v) in live.iter().enumerate() {
            let (j, full) = offs[i];
            let speed = a.f64(j).map_err(e)?;
            let slope_deg = a.f64(j + 1).map_err(e)?;
            obs_speed.insert(v.as_str(), speed);
            let Some(tr) = res.vehicles.get_mut(v) else {
                continue;
            };
            let sample = if full {
                let road = a.string(j + 3).map_err(e)?;
                let nxt = edge_ix.len() as u32;
                let ei = *edge_ix.entry(road.clone()).or_insert_with(|| {
                    res.edges.push(road.clone());
                    nxt
                });
                if let Some((l, _)) = decode_leader(&a, j + 5).map_err(e)? {
                    tr.leaders.insert(l);
                }
                Sample {
                    v_mps: speed,
                    odo_m: a.f64(j + 2).map_err(e)?,
                    slope_rad: slope_deg.to_radians() as f32,
                    lane_pos_m: a.f64(j + 4).map_err(e)? as f32,
                    edge: ei,
                }
            } else {
                // SUMO's Euler update: the odometer grows by the new speed
                let odo = tr.samples.last().map_or(0.0, |p| p.odo_m) + speed * dt;
                Sample {
                    v_mps: speed,
                    odo_m: odo,
                    slope_rad: slope_deg.to_radians() as f32,
                    lane_pos_m: f32::NAN,
                    edge: NO_EDGE,
                }
            };
            // emergency braking: SUMO's warning threshold (a step's
            // deceleration at or beyond the type's emergency deceleration)
            let hard = tr.samples.last().is_some_and(|p| {
                (p.v_mps - speed) / dt >= tr.emergency_decel_mps2 - EMERGENCY_TOL_MPS2
            });
            if hard {
                if braking_hard.insert(v.clone()) {
                    tr.emergency_brakes += 1;
                    res.emergency_brakes += 1;
                }
            } else {
                braking_hard.remove(v);
            }
            tr.samples.push(sample);
        }
        // (car, stop line m ahead, its light, the vehicles on its leftover
        // lanes and their lanes)
        let mut occupants: Vec<(usize, f64, String, BTreeMap<String, String>)> = Vec::new();
        for (q, &ci) in ctl_live.iter().enumerate() {
            if let Some(LeftoverQuery { lanes, stop_m, tls }) = &left_q[q] {
                let mut on: BTreeMap<String, String> = BTreeMap::new();
                for (lane, k) in lanes {
                    for v in a.string_list(*k).map_err(e)? {
                        on.insert(v, lane.clone());
                    }
                }
                on.remove(&cars[ci].id);
                if !on.is_empty() {
                    occupants.push((ci, *stop_m, tls.clone(), on));
                }
            }
        }
        for (q, &ci) in ctl_live.iter().enumerate() {
            let j = ctl_j[q];
            let car = &mut cars[ci];
            let tr = &res.vehicles[&car.id];
            let s = tr.samples.last().copied();
            let Some(s) = s else { continue };
            if tr.samples.len() == 1 {
                // just departed: the plant starts from SUMO's insertion
                car.x = PlantState {
                    t_s: t,
                    d_m: s.odo_m,
                    v_mps: s.v_mps,
                    soc: cfg.simulation.soc0,
                    temp_c: plant.initial_temperature_c(),
                };
            }
            let odo = a.f64(j + 2).map_err(e)?;
            // SUMO held the car (its right of way in a yield zone): the
            // plant follows SUMO, i.e. it braked to SUMO's speed (friction
            // brake, nothing recuperated) and is where SUMO put it
            car.held = false;
            let sync = match car.set_speed {
                Some((set, x_prev, grade)) if sumo_held(set, s.v_mps) => {
                    car.held = true;
                    car.held_at_s = t;
                    car.trace.sumo_yield_steps += 1;
                    let err = (odo - (x_prev.d_m + s.v_mps * dt)).abs();
                    if s.v_mps < car.x.v_mps {
                        // SUMO's speed is below the plant's at the step's
                        // end: the step is driven again to end at SUMO's
                        let r = hold_step(plant, &x_prev, s.v_mps, grade, dt);
                        if let Some(last) = car.trace.steps.last_mut() {
                            last.p_bat_w = r.p_bat_w;
                        }
                        car.x = PlantState {
                            d_m: odo,
                            v_mps: r.next.v_mps.min(s.v_mps),
                            ..r.next
                        };
                    } else {
                        // the plant braked harder than SUMO's cap within
                        // the step: its step stands, at SUMO's position
                        car.x.d_m = odo;
                    }
                    err
                }
                _ => (odo - car.x.d_m).abs(),
            };
            car.trace.max_sync_error_m = car.trace.max_sync_error_m.max(sync);
            car.confirm_crossing(Some(odo));
            let tls = decode_tls(&a, j + 1).map_err(e)?;
            let links: Vec<(f64, char)> = tls.iter().map(|nt| (nt.distance_m, nt.state)).collect();
            if opts.right_of_way {
                let zone = update_zone(car.x.d_m, &links, car.zone);
                if car.zone.is_some() && zone.is_none() {
                    // through the junction: the controller drives again,
                    // from a fresh plan
                    car.force_update = true;
                }
                car.zone = zone;
            }
            car.obs = Some(CarObs {
                slope_rad: s.slope_rad as f64,
                leader: decode_leader(&a, j).map_err(e)?,
                tls,
            });
        }
        for car in cars.iter_mut() {
            if !ctl_ix.contains_key(car.id.as_str()) {
                car.confirm_crossing(None);
                car.obs = None;
                car.set_speed = None;
                car.trace.missing_steps += 1;
            }
        }
        // strategic lane changes SUMO's lane-change model wants and cannot
        // make: the controlled cars involved make room (lanes)
        for &(i, j) in &lc_q {
            let v = &live[i];
            let (left, _) = decode_lane_change_state(&mut a.value(j)).map_err(e)?;
            let (right, _) = decode_lane_change_state(&mut a.value(j + 1)).map_err(e)?;
            match blocked_strategic(true, left).or_else(|| blocked_strategic(false, right)) {
                Some(bc) => {
                    lc_blocked.insert(v.clone(), bc);
                }
                None => {
                    lc_blocked.remove(v);
                }
            }
        }
        lc_blocked.retain(|v, _| live_set.contains(v));
        for car in cars.iter_mut() {
            car.room_mps2 = None;
        }
        if opts.lane_change_room && !lc_blocked.is_empty() {
            let mut nb = Batch::new();
            let mut asks: Vec<(&String, bool)> = Vec::new();
            for (v, bc) in &lc_blocked {
                let own = ctl_ix.contains_key(v);
                for leaders in [true, false] {
                    // a blocking leader matters to a controlled car only;
                    // a blocking follower, when it is a controlled car
                    let wanted = if leaders {
                        bc.by_leader && own
                    } else {
                        bc.by_follower
                    };
                    if !wanted {
                        continue;
                    }
                    let mut w = Writer::default();
                    w.typed_u8(bc.neighbor_mode(leaders));
                    nb.get(id::GET_VEHICLE, id::VAR_NEIGHBORS, v, Some(&w));
                    asks.push((v, leaders));
                }
            }
            let na = ctx.run(&nb)?;
            for (q, (v, leaders)) in asks.iter().enumerate() {
                for (nid, dist) in decode_neighbors(&mut na.value(q)).map_err(e)? {
                    // the car behind on the target lane drops back: the
                    // one that wants to change behind its blocking leader,
                    // a controlled blocking follower behind the one that
                    // wants to change
                    let (behind, ahead) = if *leaders {
                        (v.as_str(), nid.as_str())
                    } else {
                        (nid.as_str(), v.as_str())
                    };
                    let Some(&ci) = ctl_ix.get(behind) else {
                        continue;
                    };
                    let car = &mut cars[ci];
                    let v_ahead = obs_speed.get(ahead).copied().unwrap_or(0.0);
                    let a_room =
                        room_accel(dist + car.min_gap_m, car.x.v_mps, v_ahead, car.min_gap_m);
                    car.room_mps2 = Some(car.room_mps2.map_or(a_room, |x| x.min(a_room)));
                }
            }
        }
        // an occupied junction ahead holds the car at its stop line: the
        // conflicts SUMO reports for the cars with occupants (a vehicle it
        // does not list, waiting at an internal stop point, still counts)
        let (foes, lane_pos) = if occupants.is_empty() {
            (Vec::new(), HashMap::new())
        } else {
            let mut fb = Batch::new();
            for (ci, stop_m, _, _) in &occupants {
                let mut w = Writer::default();
                w.typed_f64(stop_m + ZONE_AFTER_M);
                fb.get(id::GET_VEHICLE, id::VAR_FOES, &cars[*ci].id, Some(&w));
            }
            let who: BTreeSet<&String> = occupants.iter().flat_map(|o| o.3.keys()).collect();
            for v in &who {
                fb.get(id::GET_VEHICLE, id::VAR_LANEPOSITION, v, None);
            }
            let fa = ctx.run(&fb)?;
            let ex = |x| traci_err(t, x);
            let foes = (0..occupants.len())
                .map(|i| decode_junction_foes(&mut fa.value(i)).map_err(ex))
                .collect::<Result<Vec<_>, _>>()?;
            let mut pos: HashMap<String, f64> = HashMap::new();
            for (i, v) in who.into_iter().enumerate() {
                pos.insert(v.clone(), fa.f64(occupants.len() + i).map_err(ex)?);
            }
            (foes, pos)
        };
        let mut queried: Vec<bool> = vec![false; cars.len()];
        let mut checked: Vec<bool> = vec![false; cars.len()];
        for (q, &ci) in ctl_live.iter().enumerate() {
            checked[ci] = left_q[q].is_some();
        }
        for (q, (ci, stop_m, tls, on)) in occupants.iter().enumerate() {
            queried[*ci] = true;
            // a leader on these lanes counts too: it is on another link's
            // lane that merges into the car's path or crosses it, and the
            // gap SUMO reports to it is along the merge, not where the
            // lanes' shapes first meet
            let mut occ: Vec<Occupant<'_>> = Vec::with_capacity(on.len());
            for (v, lane) in on {
                let length_m = res.vehicles.get(v).map_or(5.0, |tr| tr.length_m);
                let leave_m =
                    ctx.leave_junction_m(tls, lane, lane_pos.get(v).copied().unwrap_or(0.0))?
                        + length_m;
                occ.push(Occupant {
                    id: v,
                    v_mps: obs_speed.get(v.as_str()).copied().unwrap_or(0.0),
                    length_m,
                    conflict: foes[q]
                        .iter()
                        .filter(|f| f.foe_id == *v)
                        .max_by(|x, y| x.foe_exit_dist_m.total_cmp(&y.foe_exit_dist_m)),
                    leave_m,
                });
            }
            let car = &mut cars[*ci];
            let seen = JunctionSeen::Listed {
                listed: &|v: &str| on.contains_key(v),
                occupied: occupied(*stop_m, car.x.v_mps, c.a_max_mps2, &occ),
            };
            let r = review_hold(car.block.as_ref(), t, seen);
            car.apply_hold(r);
        }
        for (ci, car) in cars.iter_mut().enumerate() {
            if queried[ci] {
                continue;
            }
            let seen = if checked[ci] {
                JunctionSeen::Nobody
            } else {
                JunctionSeen::NotApproaching
            };
            let r = review_hold(car.block.as_ref(), t, seen);
            car.apply_hold(r);
        }
        progress(t);
        if t >= opts.until_s - 1e-9 || (expected <= 0 && live.is_empty() && k_step > 1) {
            break;
        }
        if cars.is_empty() {
            continue;
        }
        // 4. leaders of the controlled cars and the signals ahead
        let on_grid = ((t / ui) - (t / ui).round()).abs() < 1e-6;
        let mut leader_ids: BTreeSet<String> = BTreeSet::new();
        let mut tls_ids: BTreeSet<String> = BTreeSet::new();
        let mut due: Vec<usize> = Vec::new();
        for (i, car) in cars.iter().enumerate() {
            let Some(o) = &car.obs else { continue };
            if let Some((l, _)) = &o.leader {
                leader_ids.insert(l.clone());
            }
            for nt in &o.tls {
                tls_ids.insert(nt.tls_id.clone());
            }
            if car.force_update || on_grid {
                due.push(i);
            }
        }
        let model = opts.predictor == PredictorKind::Model;
        let mut leads: HashMap<String, LeadObs> = HashMap::new();
        if !leader_ids.is_empty() {
            let mut b = Batch::new();
            let per = if model { 7 } else { 4 };
            for l in &leader_ids {
                b.get(id::GET_VEHICLE, id::VAR_SPEED, l, None);
                b.get(id::GET_VEHICLE, id::VAR_ACCELERATION, l, None);
                b.get(id::GET_VEHICLE, id::VAR_LENGTH, l, None);
                b.get(id::GET_VEHICLE, id::VAR_ALLOWED_SPEED, l, None);
                if model {
                    b.get(id::GET_VEHICLE, id::VAR_LEADER, l, Some(&lp));
                    b.get(id::GET_VEHICLE, id::VAR_NEXT_TLS, l, None);
                    b.get(id::GET_VEHICLE, id::VAR_MINGAP, l, None);
                }
            }
            let a = ctx.run(&b)?;
            let e = |x| traci_err(t, x);
            for (i, l) in leader_ids.iter().enumerate() {
                let j = per * i;
                let mut o = LeadObs {
                    v_mps: a.f64(j).map_err(e)?,
                    a_mps2: a.f64(j + 1).map_err(e)?,
                    length_m: a.f64(j + 2).map_err(e)?,
                    allowed_mps: a.f64(j + 3).map_err(e)?,
                    ..LeadObs::default()
                };
                if model {
                    o.own_leader = decode_leader(&a, j + 4).map_err(e)?;
                    o.tls = decode_tls(&a, j + 5).map_err(e)?;
                    o.min_gap_m = a.f64(j + 6).map_err(e)?;
                    for nt in &o.tls {
                        tls_ids.insert(nt.tls_id.clone());
                    }
                }
                leads.insert(l.clone(), o);
            }
        }
        // every light seen so far is read each step, so that the switches
        // the predictions are checked against are all logged
        seen_tls.extend(tls_ids.iter().cloned());
        let tls_ids = seen_tls.clone();
        let tls_now = if tls_ids.is_empty() {
            HashMap::new()
        } else {
            ctx.tls_now(&tls_ids)?
        };
        for (tid, s) in &tls_now {
            tls_state_prev.insert(tid.clone(), s.state.clone());
            let log = tls_log.entry(tid.clone()).or_default();
            if log.last().is_none_or(|(_, st)| *st != s.state) {
                log.push((t, s.state.clone()));
            }
        }
        let horizon_end = t + n as f64 * dt + 120.0;
        // 5. scenarios and predictions of the cars due; controlled leads
        // of cars due share their plans (as made before this step's
        // updates, so the order of the updates does not matter)
        let shared: HashMap<String, Prediction> = if opts.shared_plans && !oracle {
            let ix: HashMap<&str, usize> = cars
                .iter()
                .enumerate()
                .map(|(i, c)| (c.id.as_str(), i))
                .collect();
            let mut m = HashMap::new();
            for &i in &due {
                let car = &cars[i];
                let Some((l, dist)) = car.obs.as_ref().and_then(|o| o.leader.as_ref()) else {
                    continue;
                };
                let Some(&j) = ix.get(l.as_str()) else {
                    continue;
                };
                let lead = &cars[j];
                let (Some(plan), Some(lo)) = (lead.plan.as_ref(), lead.obs.as_ref()) else {
                    continue;
                };
                // a lead SUMO held since its plan was made (this step
                // included) does not drive that plan (a car held in a
                // junction re-plans to go every update, and stands)
                // (nor does one that made room for a lane change since)
                let held_since_plan = lead.held_at_s >= t - ui - 1e-9;
                let room_since_plan = lead.room_at_s >= t - ui - 1e-9;
                if lead.in_safety || held_since_plan || room_since_plan {
                    continue;
                }
                let rear = car.x.d_m + dist + car.min_gap_m;
                let mut p = shared_plan_prediction(plant, &lead.x, plan, lo.slope_rad, rear, n, dt);
                // a stop line ahead of the lead that is not green now and
                // whose green is only predicted: SUMO stops the lead there
                // if the prediction was early, so the car behind plans as
                // if it stops (predict::stopped_at)
                if let Some(nt) = lo.tls.first() {
                    if nt.distance_m >= 0.0
                        && link_state(nt.state) != SignalState::Green
                        && !switch_is_exact(&tls_now, &nt.tls_id)
                    {
                        predict::stopped_at(&mut p, rear + nt.distance_m);
                    }
                }
                m.insert(car.id.clone(), p);
            }
            m
        } else {
            HashMap::new()
        };
        for &i in &due {
            let car = &mut cars[i];
            let Some(o) = car.obs.clone() else { continue };
            let d = car.x.d_m;
            car.sc.signals = signals_of(&o.tls, &tls_now, d, t, horizon_end, 1000.0);
            if let (Some(Hold { until_s: until, .. }), Some(z)) = (&car.block, car.zone) {
                if let Some(sig) = car
                    .sc
                    .signals
                    .iter_mut()
                    .find(|sg| (sg.stop_line_m - z.stop_m).abs() < 1.0)
                {
                    sig.intervals = red_until(&sig.intervals, t, *until);
                } else {
                    // the zone's light has no timeline here (e.g. beyond
                    // the signals read): the hold is a red of its own
                    let green = [SignalInterval {
                        start_s: t,
                        end_s: horizon_end.max(*until),
                        state: SignalState::Green,
                    }];
                    car.sc.signals.push(Signal {
                        id: "junction-hold".to_string(),
                        stop_line_m: z.stop_m,
                        intervals: red_until(&green, t, *until),
                    });
                    car.sc
                        .signals
                        .sort_by(|a, b| a.stop_line_m.total_cmp(&b.stop_line_m));
                }
            }
            let (speed_limit, grade) = road_ahead(ctx, &car.id, d, o.slope_rad)?;
            car.sc.speed_limit = speed_limit;
            car.sc.grade = grade;
            if let Some((l, _)) = &o.leader {
                car.sc.lead_length_m = leads.get(l).map_or(5.0, |x| x.length_m);
            }
            let leader_id = o.leader.as_ref().map(|(l, _)| l.clone());
            if leader_id != car.last_leader {
                if !car.trace.updates.is_empty() {
                    car.trace.leader_changes += 1;
                }
                if let Some(l) = &leader_id {
                    if !car.trace.leaders.contains(l) {
                        car.trace.leaders.push(l.clone());
                    }
                }
                car.last_leader = leader_id.clone();
            }
            // the first signal's predicted next change
            if let (Some(nt), Some(sig)) = (o.tls.first(), car.sc.signals.first()) {
                if let (Some(tn), Some(iv)) = (tls_now.get(&nt.tls_id), sig.intervals.first()) {
                    car.trace.signal_predictions.push(SignalPrediction {
                        t_s: t,
                        tls: nt.tls_id.clone(),
                        link: nt.link_index,
                        fixed_time: is_fixed_time(&tn.logic),
                        predicted_s: iv.end_s,
                        actual_s: None,
                    });
                }
            }
            if oracle {
                continue;
            }
            let tp = Instant::now();
            let pred = match (&o.leader, opts.predictor) {
                (Some(_), _) if shared.contains_key(&car.id) => shared[&car.id].clone(),
                (Some((l, dist)), kind) => {
                    let lo = leads.get(l).cloned().unwrap_or_default();
                    let rear = d + dist + car.min_gap_m;
                    let own = lo.own_leader.as_ref().map(|(_, g)| (g + lo.min_gap_m, 0.0));
                    let own = match (&lo.own_leader, own) {
                        (Some((ol, _)), Some((g, _))) => Some((
                            g,
                            leads
                                .get(ol)
                                .map_or(obs_speed.get(ol.as_str()).copied().unwrap_or(0.0), |x| {
                                    x.v_mps
                                }),
                        )),
                        _ => None,
                    };
                    let lead_front = rear + lo.length_m;
                    let ln = LeadNow {
                        rear_m: rear,
                        v_mps: lo.v_mps,
                        a_mps2: lo.a_mps2,
                        length_m: lo.length_m,
                        v_allowed_mps: lo.allowed_mps,
                        own_leader: own,
                        signals: if kind == PredictorKind::Model {
                            signals_of(&lo.tls, &tls_now, lead_front, t, horizon_end, 1000.0)
                        } else {
                            Vec::new()
                        },
                    };
                    match kind {
                        PredictorKind::ConstantSpeed => predict::constant_speed(&ln, n, dt),
                        PredictorKind::ConstantAccel => predict::constant_accel(&ln, n, dt),
                        PredictorKind::Model | PredictorKind::Oracle => {
                            predict::model(&ln, t, n, dt)
                        }
                    }
                }
                (None, _) => free_road_prediction(cfg, car, t, n),
            };
            car.pred = Some((pred, leader_id, tp.elapsed().as_secs_f64()));
        }
        if oracle && !due.is_empty() {
            let to = Instant::now();
            oracle_lookahead(ctx, plant, cfg, &mut cars, &due, n, &state_path, &leads)?;
            let spent = to.elapsed().as_secs_f64();
            res.oracle_s += spent;
            let per_car = spent / due.len() as f64;
            for &i in &due {
                if let Some(p) = cars[i].pred.as_mut() {
                    p.2 = per_car;
                }
            }
        }
        // 6. MPC updates in parallel, one car per task
        let tm = Instant::now();
        let due_set: HashSet<usize> = due.iter().copied().collect();
        let fail_from = opts.fail_updates_from_s;
        let updates: Vec<(usize, Plan, UpdateRecord)> = cars
            .par_iter_mut()
            .enumerate()
            .filter(|(i, car)| due_set.contains(i) && car.obs.is_some() && !car.in_safety)
            .filter_map(|(i, car)| {
                let (pred, leader, _) = car.pred.as_ref()?;
                // a vehicle ahead is followed only where it is nearer than
                // the virtual free-road lead (predict::nearer_of)
                let followed = leader
                    .is_some()
                    .then(|| predict::nearer_of(pred, &free_road_prediction(cfg, car, t, n)));
                let pred = followed.as_ref().unwrap_or(pred);
                let meas = Measured {
                    d_m: car.x.d_m,
                    v_mps: car.x.v_mps,
                    soc: car.x.soc,
                    t_front_nm: car.tf_fb,
                    t_rear_nm: car.tr_fb,
                    temp_c: car.x.temp_c,
                };
                if fail_from.is_some_and(|t0| t >= t0 - 1e-9) {
                    car.mpc.inject_fault(crate::mpc::Fault::SolverFailure);
                }
                let plan = car.mpc.update(t, &meas, pred, &car.sc.road());
                let rec = car.mpc.last_record()?.clone();
                Some((i, plan, rec))
            })
            .collect();
        res.mpc_s += tm.elapsed().as_secs_f64();
        for (i, mut plan, rec) in updates {
            let car = &mut cars[i];
            // the previous plan, shifted, was made for the signal timeline
            // of an earlier update: an actuated light may have moved its
            // switch since, so it must not carry the car over a stop line
            // that is no longer green then
            if plan.source == PlanSource::ShiftedPlan {
                let grade = car.obs.as_ref().map_or(0.0, |o| o.slope_rad);
                if plan_crosses_not_green(
                    &plan,
                    plant,
                    &car.x,
                    grade,
                    dt,
                    -c.a_min_mps2,
                    &car.sc.signals,
                ) {
                    car.trace.shifted_plans_refused += 1;
                    plan = Plan {
                        t0_s: t,
                        inputs: Vec::new(),
                        positions_m: Vec::new(),
                        speeds_mps: Vec::new(),
                        source: PlanSource::CarFollowing,
                    };
                }
            }
            car.plan = Some(plan);
            car.trace.updates.push(rec);
            car.force_update = false;
            if let Some((p, l, cost)) = car.pred.take() {
                car.trace.predictions.push(PredictionRecord {
                    t_s: t,
                    lead: l,
                    rear_m: p.rear_m,
                    cost_s: cost,
                });
            }
        }
        // 7. plant steps and speeds for SUMO
        let mut b = Batch::new();
        for car in cars.iter_mut() {
            let Some(o) = car.obs.clone() else { continue };
            let (gap, lead_v, lead_a) = match &o.leader {
                Some((l, dist)) => {
                    let lo = leads.get(l).cloned().unwrap_or_default();
                    (dist + car.min_gap_m, lo.v_mps, lo.a_mps2)
                }
                None => (f64::NAN, f64::NAN, 0.0),
            };
            let triggered = opts.safety
                && gap.is_finite()
                && safety_triggered(
                    gap,
                    car.x.v_mps,
                    lead_v,
                    lead_a,
                    -c.a_min_mps2,
                    c.gap_hard_min_m,
                );
            let hold = opts.safety && car.in_safety && gap.is_finite() && gap < c.gap_hard_min_m;
            let safety = triggered || hold;
            let planned = car.plan.as_ref().and_then(|p| {
                (p.source != PlanSource::CarFollowing)
                    .then(|| p.input_at(t, dt))
                    .flatten()
            });
            let (source, u) = match planned {
                Some(u) => (car.plan.as_ref().map_or(PlanSource::Mpc, |p| p.source), u),
                None => {
                    let (rear, vl) = if gap.is_finite() {
                        (car.x.d_m + gap, lead_v)
                    } else {
                        (car.x.d_m + 1e4, c.v_max_mps)
                    };
                    // the law aims at the lane's limit (at most the
                    // preset's top speed)
                    (
                        PlanSource::CarFollowing,
                        car_following_input(
                            cfg,
                            plant,
                            &car.sc.road(),
                            t,
                            car.x.d_m,
                            car.x.v_mps,
                            rear,
                            vl,
                        ),
                    )
                }
            };
            // inside a junction it yields in, the car clears it briskly
            // (SUMO's safe speed caps it for the leader and for foes)
            let clearing = car.zone.is_some_and(|z| z.clearing(car.x.d_m));
            let (source, mut u) = if clearing {
                let v_des = car.sc.speed_limit_at(car.x.d_m).min(c.v_max_mps);
                let a = clearing_accel(c.a_max_mps2, car.x.v_mps, v_des);
                let force = plant.vehicle.required_force_n(car.x.v_mps, a, o.slope_rad);
                car.trace.junction_clear_steps += 1;
                (
                    PlanSource::CarFollowing,
                    plant.drivetrain.rule_split(car.x.v_mps, force).into(),
                )
            } else {
                (source, u)
            };
            // a blocked strategic lane change: the car drops back, a cap on
            // what it planned (lanes::room_accel)
            let mut room = false;
            if let (Some(a_room), false) = (car.room_mps2, clearing) {
                let v0 = car.x.v_mps;
                let planned = plant.step(&car.x, &u, o.slope_rad, dt).next.v_mps;
                if a_room < (planned - v0) / dt - 1e-9 {
                    let force = plant.vehicle.required_force_n(v0, a_room, o.slope_rad);
                    u = plant.drivetrain.rule_split(v0, force).into();
                    room = true;
                    car.room_at_s = t;
                    car.trace.lane_change_room_steps += 1;
                }
            }
            if source == PlanSource::CarFollowing || room {
                // a fixed-time light's switch to green is exact; any other
                // (actuated, a junction hold) only predicted
                let exact = |sig: &Signal| {
                    sig.id
                        .rsplit_once(':')
                        .is_some_and(|(tls, _)| switch_is_exact(&tls_now, tls))
                };
                if let Some(a) = red_light_decel(
                    &car.sc.signals,
                    t,
                    car.x.d_m,
                    car.x.v_mps,
                    -c.a_min_mps2,
                    opts.emergency_decel_mps2,
                    &exact,
                ) {
                    let f = plant.vehicle.params.mass_kg * a
                        - plant.vehicle.road_load_n(car.x.v_mps, o.slope_rad);
                    u = PlantInput {
                        t_front_nm: 0.0,
                        t_rear_nm: 0.0,
                        brake_n: f.max(0.0),
                    };
                    car.trace.red_light_brake_steps += 1;
                }
            }
            let u_plan = u;
            if source != PlanSource::CarFollowing {
                let w = plant.drivetrain.omega(car.x.v_mps);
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
            let grade = o.slope_rad;
            if safety {
                let f = plant.vehicle.params.mass_kg * opts.emergency_decel_mps2
                    - plant.vehicle.road_load_n(car.x.v_mps, grade);
                u = PlantInput {
                    t_front_nm: 0.0,
                    t_rear_nm: 0.0,
                    brake_n: f.max(0.0),
                };
                car.trace.safety_steps += 1;
                if !car.in_safety {
                    car.trace.safety_events += 1;
                }
                car.mpc.reset();
                car.plan = None;
            }
            if car.in_safety && !safety {
                car.force_update = true;
            }
            car.in_safety = safety;
            let r = plant.step(&car.x, &u, grade, dt);
            // stop-line crossing within this step
            if let Some(nt) = o.tls.first() {
                let moved = r.next.d_m - car.x.d_m;
                if nt.distance_m >= 0.0 && nt.distance_m < moved {
                    // SUMO switches a light at the start of a step: when the
                    // switch is due now, the car moves under the next phase
                    let c = tls_now
                        .get(&nt.tls_id)
                        .and_then(|tn| state_during_next_step(tn, nt.link_index, t))
                        .unwrap_or(nt.state);
                    car.crossing = Some((car.x.d_m + nt.distance_m, link_state(c)));
                }
            }
            car.trace.steps.push(CarStep {
                t_s: t,
                d_m: car.x.d_m,
                v_mps: car.x.v_mps,
                soc: car.x.soc,
                p_bat_w: r.p_bat_w,
                gap_m: gap,
                lead_v_mps: lead_v,
                safety,
                source,
                sumo_yield: car.held,
            });
            if safety {
                (car.tf_fb, car.tr_fb) = (r.applied.t_front_nm, r.applied.t_rear_nm);
            } else {
                (car.tf_fb, car.tr_fb) = (u_plan.t_front_nm, u_plan.t_rear_nm);
            }
            // SUMO's right-of-way checks in a yield zone (set before the
            // speed, both apply to the coming step)
            let mode = yield_speed_mode(car.zone);
            if mode != car.speed_mode {
                let mut w = Writer::default();
                w.typed_i32(mode);
                b.set(id::SET_VEHICLE, id::VAR_SPEEDSETMODE, &car.id, &w);
                car.speed_mode = mode;
            }
            if mode == SPEED_MODE_YIELD {
                car.trace.yield_zone_steps += 1;
            }
            let mut w = Writer::default();
            w.typed_f64(car.x.v_mps);
            b.set(id::SET_VEHICLE, id::VAR_SPEED, &car.id, &w);
            car.set_speed = Some((car.x.v_mps, car.x, grade));
            car.x = r.next;
        }
        if !b.is_empty() {
            ctx.run(&b)?;
        }
    }
    for car in cars {
        res.controlled.insert(car.id.clone(), car.trace);
    }
    for ego in &opts.ego {
        if !egos_seen.contains(ego) {
            let some: Vec<&String> = res.vehicles.keys().take(8).collect();
            return Err(CosimError::Input {
                file: "--ego".into(),
                message: format!(
                    "vehicle `{ego}` did not depart before t = {} s (vehicles that did: {})",
                    res.end_s,
                    some.iter()
                        .map(|s| s.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            });
        }
    }
    // actual times of the predicted signal changes
    for tr in res.controlled.values_mut() {
        for sp in tr.signal_predictions.iter_mut() {
            let Some(log) = tls_log.get(&sp.tls) else {
                continue;
            };
            let state_at = |tq: f64| -> Option<SignalState> {
                let i = log.partition_point(|(ts, _)| *ts <= tq + 1e-9);
                (i > 0)
                    .then(|| log[i - 1].1.chars().nth(sp.link).map(link_state))
                    .flatten()
            };
            // compared with what the prediction describes: the state from
            // the coming step on (read one step later)
            let Some(now) = state_at(sp.t_s + dt) else {
                continue;
            };
            sp.actual_s = log
                .iter()
                .filter(|(ts, _)| *ts > sp.t_s + dt + 1e-9)
                .find(|(_, st)| st.chars().nth(sp.link).map(link_state) != Some(now))
                // a state read at t held during the step that ended at t:
                // the switch (SUMO's next-switch time) was one step earlier
                .map(|(ts, _)| *ts - dt);
        }
    }
    Ok(res)
}

/// The plant step from `x` driven again so that it ends at SUMO's speed
/// `v_target_mps` (SUMO held the car): the force that takes the car from
/// its speed to `v_target_mps` against the road load, as traction split by
/// the 1:1 rule when positive, as friction braking when negative (nothing
/// recuperated: conservative). A car that SUMO slows does not push against
/// the brake, and one that SUMO lets accelerate less than planned spends
/// what that acceleration costs.
fn hold_step(
    plant: &Plant,
    x: &PlantState,
    v_target_mps: f64,
    grade_rad: f64,
    dt: f64,
) -> crate::models::PlantStep {
    let a = (v_target_mps - x.v_mps) / dt;
    let force = plant.vehicle.required_force_n(x.v_mps, a, grade_rad);
    let u = if force >= 0.0 {
        plant.drivetrain.rule_split(x.v_mps, force).into()
    } else {
        PlantInput {
            t_front_nm: 0.0,
            t_rear_nm: 0.0,
            brake_n: -force,
        }
    };
    plant.step(x, &u, grade_rad, dt)
}

/// Whether `plan`, driven on the plant from `x` (at the plan's start) on a
/// constant `grade_rad`, carries the car's front bumper over a stop line of
/// `signals` during a step in which that signal is not green, or leaves
/// it, at some step, too close to a stop line to stop before it at
/// `decel_mps2` (positive) while that signal will not be green when the
/// car gets there at its speed then (the car-following law would not stop
/// for it any more).
fn plan_crosses_not_green(
    plan: &Plan,
    plant: &Plant,
    x: &PlantState,
    grade_rad: f64,
    dt: f64,
    decel_mps2: f64,
    signals: &[Signal],
) -> bool {
    let committed = |s: &PlantState, t: f64| {
        signals.iter().any(|sig| {
            let dist = sig.stop_line_m - s.d_m;
            dist > 0.0
                && s.v_mps > 0.1
                && s.v_mps * s.v_mps / (2.0 * decel_mps2) > dist
                && sig.state_at(t + dist / s.v_mps) != SignalState::Green
        })
    };
    let mut s = *x;
    for (k, u) in plan.inputs.iter().enumerate() {
        let t_k = plan.t0_s + k as f64 * dt;
        let next = plant.step(&s, u, grade_rad, dt).next;
        for sig in signals {
            if s.d_m <= sig.stop_line_m
                && sig.stop_line_m < next.d_m
                && sig.state_at(t_k) != SignalState::Green
            {
                return true;
            }
        }
        // committed at a step start is only a fault if the car could still
        // stop at the plan's start (else no fallback stops it either)
        if k > 0 && committed(&s, t_k) && !committed(x, plan.t0_s) {
            return true;
        }
        s = next;
    }
    let t_end = plan.t0_s + plan.inputs.len() as f64 * dt;
    committed(&s, t_end) && !committed(x, plan.t0_s)
}

/// Braking of the car-following law for a red light it would otherwise
/// run: when the nearest stop line ahead will be red when the car gets
/// there at its speed, or is red now and its switch to green is not
/// `exact` (an actuated light's is a prediction: the car waits for the
/// green itself), and the car can no longer stop before it at the
/// controller's deceleration bound (the law then ignores the light), but
/// can at `emergency_decel_mps2` (positive), the deceleration that stops
/// it 0.5 m before the line, m/s² (positive). `None`: no such light.
fn red_light_decel(
    signals: &[Signal],
    t_s: f64,
    d_m: f64,
    v_mps: f64,
    decel_mps2: f64,
    emergency_decel_mps2: f64,
    exact: &dyn Fn(&Signal) -> bool,
) -> Option<f64> {
    let sig = signals
        .iter()
        .filter(|s| s.stop_line_m > d_m)
        .min_by(|a, b| a.stop_line_m.total_cmp(&b.stop_line_m))?;
    let room = sig.stop_line_m - d_m - 0.5;
    if v_mps <= 0.1 || room <= 0.0 {
        return None;
    }
    let need = v_mps * v_mps / (2.0 * room);
    let arrival = t_s + (sig.stop_line_m - d_m) / v_mps;
    let red = sig.state_at(arrival) == SignalState::Red
        || (sig.state_at(t_s) == SignalState::Red && !exact(sig));
    (red && need > decel_mps2 && need <= emergency_decel_mps2).then_some(need)
}

/// Tolerance of the emergency-braking threshold, m/s² (SUMO rounds a
/// step's deceleration that equals the emergency deceleration to it).
const EMERGENCY_TOL_MPS2: f64 = 1e-6;

/// How far ahead the road is read, m (beyond a 15 s horizon at the
/// corridor speeds, with room for the speed-limit envelope).
const ROAD_AHEAD_M: f64 = 600.0;

/// The speed limit and the grade along the controlled car's route from its
/// position `d_m` (profiles in route metres): from the network
/// ([`Network::ahead`]: the legal limit of every lane driven, the
/// junctions' internal lanes included, and the grade of the lanes' 3-D
/// shapes). Where the network cannot place the car (a lane SUMO reports
/// that the file does not have), the lane's limit from SUMO to the lane's
/// end, lane 0 of the next edges, and `slope_rad` (SUMO's slope at the
/// car) held.
fn road_ahead(
    ctx: &mut Ctx<'_>,
    veh: &str,
    d_m: f64,
    slope_rad: f64,
) -> Result<(RouteProfile, RouteProfile), CosimError> {
    let mut b = Batch::new();
    b.get(id::GET_VEHICLE, id::VAR_EDGES, veh, None);
    b.get(id::GET_VEHICLE, id::VAR_ROUTE_INDEX, veh, None);
    b.get(id::GET_VEHICLE, id::VAR_LANE_ID, veh, None);
    b.get(id::GET_VEHICLE, id::VAR_LANEPOSITION, veh, None);
    let a = ctx.run(&b)?;
    let t = ctx.t;
    let e = |x| traci_err(t, x);
    let edges = a.string_list(0).map_err(e)?;
    let ri = a.i32(1).map_err(e)?.max(0) as usize;
    let lane = a.string(2).map_err(e)?;
    let pos = a.f64(3).map_err(e)?;
    let next = edges.get(ri + 1..).unwrap_or(&[]);
    if let Some(ahead) = ctx
        .net
        .as_ref()
        .and_then(|net| net.ahead(&lane, pos, next, ROAD_AHEAD_M))
    {
        let at = |pieces: &[(f64, f64)]| {
            RouteProfile::from_pairs(pieces.iter().map(|&(off, v)| (d_m + off, v)))
        };
        return Ok((at(&ahead.speed_mps), at(&ahead.grade_rad)));
    }
    let (v_lane, len) = ctx.lane(&lane)?;
    let mut pairs = vec![(d_m, v_lane)];
    let mut at = d_m + (len - pos).max(0.0);
    for edge in next {
        if at > d_m + ROAD_AHEAD_M {
            break;
        }
        let (v, l) = ctx.lane(&format!("{edge}_0"))?;
        pairs.push((at, v));
        at += l;
    }
    Ok((
        RouteProfile::from_pairs(pairs),
        RouteProfile::constant(slope_rad),
    ))
}

/// The virtual lead of a controlled car with no vehicle ahead.
fn free_road_prediction(cfg: &VehicleConfig, car: &Controlled, t: f64, n: usize) -> Prediction {
    let c = &cfg.controller;
    let v_des = car.sc.speed_limit_at(car.x.d_m).min(c.v_max_mps);
    predict::free_road(
        car.x.d_m,
        car.x.v_mps,
        v_des,
        0.8 * c.d_max_m,
        &car.sc.signals,
        t,
        n,
        c.dt_s,
    )
}

/// The oracle: save SUMO's state, run one horizon with every controlled
/// car following its current plan, record the leader of each car due (by
/// id) and restore the state.
#[allow(clippy::too_many_arguments)]
fn oracle_lookahead(
    ctx: &mut Ctx<'_>,
    plant: &Plant,
    cfg: &VehicleConfig,
    cars: &mut [Controlled],
    due: &[usize],
    n: usize,
    state_path: &str,
    leads: &HashMap<String, LeadObs>,
) -> Result<(), CosimError> {
    let dt = cfg.controller.dt_s;
    let t = ctx.t;
    let e = |x| traci_err(t, x);
    // the second SUMO's failures name it, not the main run's log
    let es = |x| CosimError::SumoRun {
        t_s: t,
        message: format!("the oracle's look-ahead SUMO (sumo-oracle.log): {x}"),
    };
    let t0 = Instant::now();
    ctx.sumo.conn.save_state(state_path).map_err(e)?;
    // SUMO's saved lane-change advices repeat (and grew geometrically when
    // the same SUMO reloaded its own state at every update)
    super::state::repair_state_file(std::path::Path::new(state_path)).map_err(|err| {
        CosimError::Input {
            file: state_path.to_string(),
            message: format!("cannot repair SUMO's saved state: {err}"),
        }
    })?;
    let Some(sh) = ctx.shadow.as_mut() else {
        return Err(CosimError::Input {
            file: "--predictor oracle".into(),
            message: "the oracle's second SUMO is not running".into(),
        });
    };
    // the look-ahead runs in the second SUMO from the main run's state
    // (a loaded state carries no speed mode: the controlled cars get theirs)
    sh.conn.load_state(state_path).map_err(es)?;
    let active: Vec<usize> = (0..cars.len()).filter(|&i| cars[i].obs.is_some()).collect();
    {
        let mut b = Batch::new();
        for &i in &active {
            let mut w = Writer::default();
            w.typed_i32(cars[i].speed_mode);
            b.set(id::SET_VEHICLE, id::VAR_SPEEDSETMODE, &cars[i].id, &w);
        }
        if !b.is_empty() {
            sh.conn.run(&b).map_err(es)?;
        }
    }
    let speeds: Vec<Vec<f64>> = active
        .iter()
        .map(|&i| {
            let car = &cars[i];
            let g = car.obs.as_ref().map_or(0.0, |o| o.slope_rad);
            plan_speeds(plant, &car.x, car.plan.as_ref(), g, n, dt)
        })
        .collect();
    // leader ids to track and their odometers now
    let tracked: BTreeSet<String> = due
        .iter()
        .filter_map(|&i| {
            cars[i]
                .obs
                .as_ref()
                .and_then(|o| o.leader.as_ref().map(|l| l.0.clone()))
        })
        .collect();
    let tracked: Vec<String> = tracked.into_iter().collect();
    let mut odo: HashMap<String, Vec<(f64, f64)>> = HashMap::new();
    {
        let mut b = Batch::new();
        for l in &tracked {
            b.get(id::GET_VEHICLE, id::VAR_DISTANCE, l, None);
            b.get(id::GET_VEHICLE, id::VAR_SPEED, l, None);
        }
        if !b.is_empty() {
            let a = sh.conn.run(&b).map_err(es)?;
            for (i, l) in tracked.iter().enumerate() {
                odo.insert(
                    l.clone(),
                    vec![(a.f64(2 * i).map_err(e)?, a.f64(2 * i + 1).map_err(e)?)],
                );
            }
        }
    }
    let mut gone: HashSet<String> = HashSet::new();
    #[allow(clippy::needless_range_loop)] // k indexes each car's speed series
    for k in 0..n {
        let mut b = Batch::new();
        // a controlled car that reached its destination within the
        // look-ahead has left the second SUMO
        for (q, &i) in active.iter().enumerate() {
            if gone.contains(&cars[i].id) {
                continue;
            }
            let mut w = Writer::default();
            w.typed_f64(speeds[q][k]);
            b.set(id::SET_VEHICLE, id::VAR_SPEED, &cars[i].id, &w);
        }
        if !b.is_empty() {
            sh.conn.run(&b).map_err(es)?;
        }
        sh.conn.step(0.0).map_err(es)?;
        let mut b = Batch::new();
        b.get(id::GET_SIM, id::VAR_ARRIVED_VEHICLES_IDS, "", None);
        let a = sh.conn.run(&b).map_err(es)?;
        for v in a.string_list(0).map_err(e)? {
            gone.insert(v);
        }
        let alive: Vec<&String> = tracked.iter().filter(|l| !gone.contains(*l)).collect();
        if alive.is_empty() {
            continue;
        }
        let mut b = Batch::new();
        for l in &alive {
            b.get(id::GET_VEHICLE, id::VAR_DISTANCE, l, None);
            b.get(id::GET_VEHICLE, id::VAR_SPEED, l, None);
        }
        let a = sh.conn.run(&b).map_err(es)?;
        for (i, l) in alive.iter().enumerate() {
            odo.get_mut(*l)
                .expect("tracked")
                .push((a.f64(2 * i).map_err(e)?, a.f64(2 * i + 1).map_err(e)?));
        }
    }
    ctx.traci_s += 0.0 * t0.elapsed().as_secs_f64();
    for &i in due {
        let car = &mut cars[i];
        let Some(o) = car.obs.clone() else { continue };
        let pred = match &o.leader {
            Some((l, dist)) => {
                let rear0 = car.x.d_m + dist + car.min_gap_m;
                let series = &odo[l];
                let (o0, _) = series[0];
                let mut p = Prediction {
                    rear_m: Vec::with_capacity(n + 1),
                    v_mps: Vec::with_capacity(n + 1),
                    a_mps2: Vec::with_capacity(n + 1),
                };
                for k in 0..=n {
                    let (ok, vk) = match series.get(k) {
                        Some(s) => *s,
                        None => {
                            // the lead left the network: extrapolated at its last speed
                            let (ol, vl) = *series.last().expect("non-empty");
                            (ol + vl * dt * (k + 1 - series.len()) as f64, vl)
                        }
                    };
                    p.rear_m.push(rear0 + ok - o0);
                    p.v_mps.push(vk);
                }
                for k in 0..=n {
                    let a = if k < n {
                        (p.v_mps[k + 1] - p.v_mps[k]) / dt
                    } else {
                        0.0
                    };
                    p.a_mps2.push(a);
                }
                let _ = leads;
                p
            }
            None => free_road_prediction(cfg, car, t, n),
        };
        car.pred = Some((pred, o.leader.as_ref().map(|l| l.0.clone()), 0.0));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn light(stop_line_m: f64, red_until_s: f64) -> Signal {
        Signal {
            id: "J:0".into(),
            stop_line_m,
            intervals: vec![
                SignalInterval {
                    start_s: 0.0,
                    end_s: red_until_s,
                    state: SignalState::Red,
                },
                SignalInterval {
                    start_s: red_until_s,
                    end_s: 1e6,
                    state: SignalState::Green,
                },
            ],
        }
    }

    /// A coasting plan (no torque) at 10 m/s from d = 0 reaches a stop line
    /// 30 m ahead after about 3 s: refused while the light is red then,
    /// accepted when it turns green before, or when the line is beyond
    /// the plan's reach.
    #[test]
    fn shifted_plan_is_refused_when_it_would_cross_on_red() {
        let car = crate::Car::defaults().unwrap();
        let plant = car.plant();
        let dt = 0.1;
        let x = PlantState {
            t_s: 100.0,
            d_m: 0.0,
            v_mps: 10.0,
            soc: 0.8,
            temp_c: plant.initial_temperature_c(),
        };
        let plan = Plan {
            t0_s: 100.0,
            inputs: vec![PlantInput::default(); 50],
            positions_m: Vec::new(),
            speeds_mps: Vec::new(),
            source: PlanSource::ShiftedPlan,
        };
        let crosses =
            |sigs: &[Signal]| plan_crosses_not_green(&plan, plant, &x, 0.0, dt, 3.0, sigs);
        assert!(crosses(&[light(30.0, 110.0)]), "red until 110 s");
        assert!(!crosses(&[light(30.0, 102.0)]), "green from 102 s");
        assert!(!crosses(&[light(80.0, 110.0)]), "line beyond 5 s of plan");
        assert!(!crosses(&[]));
        // a line already behind the car does not count
        assert!(!crosses(&[light(-1.0, 110.0)]));
        // the plan ends about 12 m before a line that is red until 110 s,
        // too close to stop at 3 m/s² (it arrives at ~106 s): refused
        assert!(crosses(&[light(60.0, 110.0)]), "committed into a red");
        assert!(!crosses(&[light(60.0, 104.0)]), "green at its arrival");
    }

    /// The car-following law's red-light braking: only when the light is
    /// red at the arrival and the bound of 3 m/s² no longer stops the car,
    /// but 6 m/s² does.
    #[test]
    fn red_light_braking_stops_before_the_line_when_the_law_would_not() {
        let fixed = |_: &Signal| true;
        let f = |line: f64, red_until: f64, v: f64| {
            red_light_decel(&[light(line, red_until)], 72.0, 0.0, v, 3.0, 6.0, &fixed)
        };
        let a = f(26.0, 74.0, 13.8).expect("brakes");
        assert!((a - 13.8 * 13.8 / (2.0 * 25.5)).abs() < 1e-9, "{a}");
        assert_eq!(f(26.0, 73.0, 13.8), None, "green when it gets there");
        assert_eq!(f(60.0, 80.0, 13.8), None, "the law itself stops for it");
        assert_eq!(f(12.0, 80.0, 13.8), None, "6 m/s² cannot stop it");
        // an actuated light's predicted green: the car waits for it (the
        // grid's case: red now, green predicted 0.03 s before the car's
        // arrival, and the green came later)
        let actuated = |_: &Signal| false;
        let a = red_light_decel(&[light(26.0, 73.0)], 72.0, 0.0, 13.8, 3.0, 6.0, &actuated)
            .expect("brakes for the red it sees");
        assert!((a - 13.8 * 13.8 / (2.0 * 25.5)).abs() < 1e-9, "{a}");
        // once it is green, it goes
        assert_eq!(
            red_light_decel(&[light(26.0, 73.0)], 73.0, 0.0, 13.8, 3.0, 6.0, &actuated),
            None
        );
    }
}
