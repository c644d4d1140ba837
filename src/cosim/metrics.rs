//! Metrics of a co-simulation against its baseline run (the same inputs
//! and seed with every vehicle on SUMO's own model).
//!
//! Energy: a controlled car's is its plant's battery energy; every other
//! vehicle's is its SUMO speed trace (and SUMO's slope at its position)
//! driven by ecodrive's plant of the same preset with the 1:1 rule-based
//! split ([`crate::baseline::evaluate_trace`]) — "the default car with the
//! 1:1 rule". R_SOC of a controlled car compares its SOC with the SOC of
//! the same vehicle id in the baseline run over the same distance (the
//! shorter of the two trips when a run ends before a vehicle arrives).

use super::predict::rmse;
use super::run::{CosimResult, VehicleTrace};
use crate::baseline::{evaluate_trace, SplitRule};
use crate::config::VehicleConfig;
use crate::models::Plant;
use crate::mpc::PlanSource;
use serde::Serialize;
use std::collections::{BTreeMap, BTreeSet};

/// One vehicle of a run.
#[derive(Debug, Clone, Serialize)]
pub struct VehicleMetrics {
    /// Vehicle id.
    pub id: String,
    /// Vehicle type.
    pub vtype: String,
    /// Driven by ecodrive in this run.
    pub controlled: bool,
    /// Departure, s.
    pub depart_s: f64,
    /// Arrival, s (NaN: not arrived).
    pub arrive_s: f64,
    /// Travel time, s (NaN: not arrived).
    pub travel_time_s: f64,
    /// Distance driven, m.
    pub distance_m: f64,
    /// Battery energy, Wh.
    pub wh: f64,
    /// Battery energy per distance, Wh/km.
    pub wh_per_km: f64,
    /// Final SOC.
    pub soc_end: f64,
    /// Stops (came to rest below 0.1 m/s after driving faster than 1 m/s).
    pub stops: usize,
    /// Had a controlled car as its leader at some time.
    pub followed_controlled: bool,
    /// Collision episodes (SUMO).
    pub collisions: usize,
    /// Teleports (SUMO).
    pub teleports: usize,
    /// Emergency-braking episodes (SUMO).
    pub emergency_brakes: usize,
}

fn stops(v: impl Iterator<Item = f64>) -> usize {
    let (mut moving, mut n) = (false, 0);
    for x in v {
        if x > 1.0 {
            moving = true;
        } else if x < 0.1 && moving {
            moving = false;
            n += 1;
        }
    }
    n
}

/// Energy (Wh) and final SOC of an uncontrolled vehicle's trace up to
/// `max_distance_m` of its odometer.
fn trace_energy(
    cfg: &VehicleConfig,
    plant: &Plant,
    tr: &VehicleTrace,
    dt: f64,
    max_distance_m: f64,
) -> (f64, f64, f64) {
    let odo0 = tr.samples.first().map_or(0.0, |s| s.odo_m);
    let end = tr
        .samples
        .iter()
        .position(|s| s.odo_m - odo0 >= max_distance_m)
        .map_or(tr.samples.len(), |i| i + 1);
    let s = &tr.samples[..end];
    if s.len() < 2 {
        return (0.0, cfg.simulation.soc0, 0.0);
    }
    let v: Vec<f64> = s.iter().map(|x| x.v_mps).collect();
    let g: Vec<f64> = s.iter().map(|x| x.slope_rad as f64).collect();
    let (e, _) = evaluate_trace(
        plant,
        &v,
        dt,
        Some(&g),
        cfg.simulation.soc0,
        SplitRule::Rule,
    );
    (e.kwh * 1000.0, e.final_soc, s[s.len() - 1].odo_m - odo0)
}

/// A controlled car's energy (Wh) and SOC over its first `max_distance_m`
/// (m) of driving.
fn controlled_energy(
    ct: &crate::cosim::run::ControlledTrace,
    dt: f64,
    soc0: f64,
    max_distance_m: f64,
) -> (f64, f64) {
    let d0 = ct.steps.first().map_or(0.0, |s| s.d_m);
    let mut soc = soc0;
    let mut wh = 0.0;
    for s in &ct.steps {
        if s.d_m - d0 >= max_distance_m {
            break;
        }
        wh += s.p_bat_w * dt / 3600.0;
        soc = s.soc;
    }
    (wh, soc)
}

/// Energy of one vehicle over the stretch of road it drove in both runs.
#[derive(Debug, Clone, Copy)]
struct CommonEnergy {
    /// In the run, Wh.
    wh: f64,
    /// In the baseline, Wh.
    baseline_wh: f64,
    /// The stretch (its common distance), m.
    distance_m: f64,
}

/// Each vehicle that drove in both runs, over the distance it drove in
/// both: the whole trip for a vehicle that arrived in both, otherwise the
/// shorter of the two runs' distances. A fixed simulated span ends a faster
/// run's trips further down the road; this compares like with like.
fn common_energy(
    cfg: &VehicleConfig,
    plant: &Plant,
    run: &CosimResult,
    base: &CosimResult,
    vm: &[VehicleMetrics],
    bmap: &BTreeMap<&str, &VehicleMetrics>,
) -> BTreeMap<String, CommonEnergy> {
    let dt = run.dt_s;
    vm.iter()
        .filter_map(|m| {
            let b = bmap.get(m.id.as_str())?;
            let common = m.distance_m.min(b.distance_m);
            if common <= 1.0 {
                return None;
            }
            let wh = match run.controlled.get(&m.id) {
                Some(ct) => controlled_energy(ct, dt, cfg.simulation.soc0, common).0,
                None => trace_energy(cfg, plant, run.vehicles.get(&m.id)?, dt, common).0,
            };
            let baseline_wh = trace_energy(cfg, plant, base.vehicles.get(&m.id)?, dt, common).0;
            Some((
                m.id.clone(),
                CommonEnergy {
                    wh,
                    baseline_wh,
                    distance_m: common,
                },
            ))
        })
        .collect()
}

/// Σ Wh / Σ km of a set of vehicles over their common distances, in the run
/// and in the baseline.
fn common_per_km<'a>(v: impl Iterator<Item = &'a CommonEnergy>) -> (f64, f64) {
    let (mut wh, mut wh_b, mut km) = (0.0, 0.0, 0.0);
    for e in v {
        wh += e.wh;
        wh_b += e.baseline_wh;
        km += e.distance_m / 1000.0;
    }
    if km > 0.0 {
        (wh / km, wh_b / km)
    } else {
        (f64::NAN, f64::NAN)
    }
}

/// Per-vehicle metrics of a run.
pub fn vehicle_metrics(
    cfg: &VehicleConfig,
    plant: &Plant,
    res: &CosimResult,
) -> Vec<VehicleMetrics> {
    let dt = res.dt_s;
    let controlled: BTreeSet<&String> = res.controlled.keys().collect();
    res.vehicles
        .values()
        .map(|tr| {
            let (wh, soc_end, dist) = match res.controlled.get(&tr.id) {
                Some(ct) => {
                    let wh = ct.steps.iter().map(|s| s.p_bat_w * dt).sum::<f64>() / 3600.0;
                    let d = match (ct.steps.first(), ct.steps.last()) {
                        (Some(a), Some(b)) => b.d_m + b.v_mps * dt - a.d_m,
                        _ => 0.0,
                    };
                    (
                        wh,
                        ct.steps.last().map_or(cfg.simulation.soc0, |s| s.soc),
                        d,
                    )
                }
                None => trace_energy(cfg, plant, tr, dt, f64::INFINITY),
            };
            let tt = tr.arrive_s.map_or(f64::NAN, |a| a - tr.depart_s);
            VehicleMetrics {
                id: tr.id.clone(),
                vtype: tr.vtype.clone(),
                controlled: controlled.contains(&tr.id),
                depart_s: tr.depart_s,
                arrive_s: tr.arrive_s.unwrap_or(f64::NAN),
                travel_time_s: tt,
                distance_m: dist,
                wh,
                wh_per_km: if dist > 1.0 {
                    wh / (dist / 1000.0)
                } else {
                    f64::NAN
                },
                soc_end,
                stops: stops(tr.samples.iter().map(|s| s.v_mps)),
                followed_controlled: !controlled.is_empty()
                    && tr.leaders.iter().any(|l| controlled.contains(l))
                    && !controlled.contains(&tr.id),
                collisions: tr.collisions,
                teleports: tr.teleports,
                emergency_brakes: tr.emergency_brakes,
            }
        })
        .collect()
}

/// A controlled car against its baseline self.
#[derive(Debug, Clone, Serialize)]
pub struct ControlledSummary {
    /// Vehicle id.
    pub id: String,
    /// R_SOC = (SOC_ctrl − SOC_base)/(SOC_0 − SOC_base) over the common distance, %.
    pub r_soc_pct: f64,
    /// Wh/km (plant energy).
    pub wh_per_km: f64,
    /// Wh/km of the same vehicle driven by SUMO in the baseline run (1:1 rule).
    pub baseline_wh_per_km: f64,
    /// Collision episodes SUMO reported for the car.
    pub collisions: usize,
    /// Stop-line crossings on red.
    pub red_crossings: usize,
    /// Stop-line crossings on yellow.
    pub yellow_crossings: usize,
    /// Distance of the comparison, m.
    pub common_distance_m: f64,
    /// Both runs completed the trip (arrived).
    pub complete: bool,
    /// Travel time, s (NaN: not arrived).
    pub travel_time_s: f64,
    /// Baseline travel time, s.
    pub baseline_travel_time_s: f64,
    /// Stops.
    pub stops: usize,
    /// Baseline stops.
    pub baseline_stops: usize,
    /// MPC updates.
    pub updates: usize,
    /// Updates that fell back (shifted plan or car-following law).
    pub fallbacks: usize,
    /// Safety-layer interventions (episodes).
    pub safety_interventions: usize,
    /// Shifted fallback plans refused because they would cross a stop line
    /// that is not green (the car-following law drove instead).
    pub shifted_plans_refused: usize,
    /// Steps in which the car-following law braked beyond the controller's
    /// bound for a red light it would otherwise have run.
    pub red_light_brake_steps: usize,
    /// Leader changes seen at updates.
    pub leader_changes: usize,
    /// Distinct leaders.
    pub leaders: Vec<String>,
    /// Emergency-braking episodes of the car (steps braking at its
    /// emergency deceleration or harder, SUMO's warning threshold).
    pub emergency_brakes: usize,
    /// Teleports of the car.
    pub teleports: usize,
    /// Mean over updates of the RMSE of the predicted lead position over
    /// the horizon, m (updates with a real lead).
    pub prediction_rmse_m: f64,
    /// Mean wall time of producing a prediction, ms.
    pub prediction_cost_ms: f64,
    /// Mean wall time of an MPC update, ms.
    pub update_mean_ms: f64,
    /// Largest |SUMO odometer − plant position|, m.
    pub max_sync_error_m: f64,
    /// Steps in which SUMO held the car for the right of way (drove it
    /// slower than set) and the plant followed SUMO.
    pub sumo_yield_steps: usize,
    /// Steps driven in a yield zone (SUMO's right-of-way checks on).
    pub yield_zone_steps: usize,
    /// Steps inside a junction the car yielded in, driven by the clearing
    /// acceleration instead of the plan.
    pub junction_clear_steps: usize,
    /// Times the car waited before its stop line for a vehicle a phase now
    /// over had left in the junction (episodes).
    pub junction_holds: usize,
    /// Steps of those waits.
    pub junction_hold_steps: usize,
    /// Steps in which the car dropped back for a blocked strategic lane
    /// change (its own, or one it blocked).
    pub lane_change_room_steps: usize,
    /// The replay of the car's baseline trip, the reference's protocol
    /// ([`super::replay`]; None: not recorded or not importable).
    pub replay: Option<super::replay::ReplaySummary>,
}

/// The fleet against the baseline.
#[derive(Debug, Clone, Serialize)]
pub struct FleetSummary {
    /// Wh/km over all vehicles that drove in both runs, each over the
    /// stretch it drove in both (its common distance: the whole trip when
    /// it arrived in both runs): Σ Wh / Σ km.
    pub wh_per_km: f64,
    /// The same vehicles over the same stretches in the baseline run.
    pub baseline_wh_per_km: f64,
    /// Σ of those common distances, km.
    pub common_km: f64,
    /// Wh/km over everything each run drove (Σ Wh / Σ km of the run; within
    /// a fixed simulated span a faster run's trips end further down the
    /// road, so the two runs cover different stretches).
    pub run_wh_per_km: f64,
    /// The same in the baseline run.
    pub baseline_run_wh_per_km: f64,
    /// Mean travel time of the vehicles that arrived in both runs, s.
    pub travel_time_mean_s: f64,
    /// The same vehicles in the baseline, s.
    pub baseline_travel_time_mean_s: f64,
    /// Collision events SUMO reported.
    pub collisions: usize,
    /// Teleports.
    pub teleports: usize,
    /// Emergency-braking episodes.
    pub emergency_brakes: usize,
    /// Baseline collision events.
    pub baseline_collisions: usize,
    /// Baseline teleports.
    pub baseline_teleports: usize,
    /// Baseline emergency-braking episodes.
    pub baseline_emergency_brakes: usize,
    /// Vehicles arrived within the run (throughput).
    pub arrived: usize,
    /// Vehicles arrived in the baseline.
    pub baseline_arrived: usize,
    /// Vehicles departed.
    pub vehicles: usize,
    /// Controlled cars.
    pub controlled: usize,
    /// Wh/km of the controlled cars over their common distances.
    pub controlled_wh_per_km: f64,
    /// Baseline of the same.
    pub controlled_baseline_wh_per_km: f64,
    /// Wh/km of the uncontrolled vehicles over their common distances.
    pub uncontrolled_wh_per_km: f64,
    /// Baseline of the same vehicles.
    pub uncontrolled_baseline_wh_per_km: f64,
    /// Mean stops per vehicle.
    pub stops_mean: f64,
    /// Baseline mean stops per vehicle.
    pub baseline_stops_mean: f64,
}

/// The vehicles that followed a controlled car against the baseline.
#[derive(Debug, Clone, Serialize)]
pub struct FollowerSummary {
    /// Number of such vehicles.
    pub vehicles: usize,
    /// Their Wh/km over their common distances.
    pub wh_per_km: f64,
    /// Theirs in the baseline, same stretches.
    pub baseline_wh_per_km: f64,
    /// Their mean travel time (arrived in both), s.
    pub travel_time_mean_s: f64,
    /// Baseline, s.
    pub baseline_travel_time_mean_s: f64,
    /// Mean stops.
    pub stops_mean: f64,
    /// Baseline mean stops.
    pub baseline_stops_mean: f64,
}

/// Error of the signal predictions (predicted − actual time of the first
/// signal's next change), s.
#[derive(Debug, Clone, Serialize)]
pub struct SignalPredictionSummary {
    /// Predictions checked for fixed-time signals.
    pub fixed_n: usize,
    /// Mean absolute error, fixed-time, s.
    pub fixed_mae_s: f64,
    /// Predictions checked for actuated signals.
    pub actuated_n: usize,
    /// Mean absolute error, actuated, s.
    pub actuated_mae_s: f64,
    /// Mean error (bias), actuated, s (negative: the switch came later).
    pub actuated_bias_s: f64,
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Predictor.
    pub predictor: String,
    /// Seed.
    pub seed: u64,
    /// Penetration asked for.
    pub penetration: f64,
    /// SUMO version.
    pub sumo_version: String,
    /// Simulated span, s.
    pub simulated_s: f64,
    /// Controlled cars.
    pub controlled: Vec<ControlledSummary>,
    /// Fleet.
    pub fleet: FleetSummary,
    /// Followers of controlled cars.
    pub followers: FollowerSummary,
    /// Signal prediction errors.
    pub signal_prediction: SignalPredictionSummary,
    /// Energy of uncontrolled vehicles: how it is computed.
    pub energy_note: String,
    /// Timing of the controlled run: wall, TraCI, MPC and oracle seconds, steps.
    pub timing: Timing,
}

/// Wall-time split of a run.
#[derive(Debug, Clone, Serialize)]
pub struct Timing {
    /// Whole run, s.
    pub wall_s: f64,
    /// TraCI round trips and SUMO steps, s.
    pub traci_s: f64,
    /// MPC updates, s.
    pub mpc_s: f64,
    /// Oracle look-aheads, s.
    pub oracle_s: f64,
    /// SUMO steps.
    pub steps: usize,
    /// TraCI round trips.
    pub round_trips: u64,
    /// TraCI time per step, ms.
    pub traci_per_step_ms: f64,
}

fn mean(x: impl Iterator<Item = f64>) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for v in x.filter(|v| v.is_finite()) {
        s += v;
        n += 1;
    }
    if n == 0 {
        f64::NAN
    } else {
        s / n as f64
    }
}

fn per_km<'a>(v: impl Iterator<Item = &'a VehicleMetrics>) -> f64 {
    let (mut wh, mut km) = (0.0, 0.0);
    for m in v {
        wh += m.wh;
        km += m.distance_m / 1000.0;
    }
    if km > 0.0 {
        wh / km
    } else {
        f64::NAN
    }
}

/// RMSE of each prediction of a controlled car against what the predicted
/// lead then did (its odometer in SUMO), m.
pub fn prediction_errors(res: &CosimResult, car: &str) -> Vec<f64> {
    let Some(ct) = res.controlled.get(car) else {
        return Vec::new();
    };
    let dt = res.dt_s;
    ct.predictions
        .iter()
        .filter_map(|p| {
            let l = res.vehicles.get(p.lead.as_ref()?)?;
            let k0 = ((p.t_s - l.depart_s) / dt).round();
            if k0 < 0.0 {
                return None;
            }
            let k0 = k0 as usize;
            let o0 = l.samples.get(k0)?.odo_m;
            let actual: Vec<f64> = (0..p.rear_m.len())
                .map_while(|k| l.samples.get(k0 + k).map(|s| p.rear_m[0] + s.odo_m - o0))
                .collect();
            Some(rmse(&p.rear_m, &actual))
        })
        .collect()
}

/// The summary of a controlled run against its baseline.
pub fn summarize(
    cfg: &VehicleConfig,
    plant: &Plant,
    run: &CosimResult,
    base: &CosimResult,
    predictor: &str,
    seed: u64,
    penetration: f64,
) -> (Summary, Vec<VehicleMetrics>, Vec<VehicleMetrics>) {
    let vm = vehicle_metrics(cfg, plant, run);
    let bm = vehicle_metrics(cfg, plant, base);
    let bmap: BTreeMap<&str, &VehicleMetrics> = bm.iter().map(|m| (m.id.as_str(), m)).collect();
    let soc0 = cfg.simulation.soc0;
    let dt = run.dt_s;
    let mut controlled = Vec::new();
    for (id, ct) in &run.controlled {
        let m = vm
            .iter()
            .find(|m| &m.id == id)
            .expect("controlled car has metrics");
        let b = bmap.get(id.as_str());
        let base_tr = base.vehicles.get(id);
        let common = b.map_or(m.distance_m, |b| b.distance_m.min(m.distance_m));
        let (wh_c, soc_c) = controlled_energy(ct, dt, soc0, common);
        let (wh_b, soc_b, dist_b) = base_tr.map_or((f64::NAN, f64::NAN, 0.0), |tr| {
            trace_energy(cfg, plant, tr, dt, common)
        });
        let r_soc = 100.0 * (soc_c - soc_b) / (soc0 - soc_b);
        let errs = prediction_errors(run, id);
        let tr = &run.vehicles[id];
        controlled.push(ControlledSummary {
            id: id.clone(),
            r_soc_pct: r_soc,
            wh_per_km: if common > 1.0 {
                wh_c / (common / 1000.0)
            } else {
                f64::NAN
            },
            baseline_wh_per_km: if dist_b > 1.0 {
                wh_b / (dist_b / 1000.0)
            } else {
                f64::NAN
            },
            collisions: tr.collisions,
            red_crossings: ct.red_crossings,
            yellow_crossings: ct.yellow_crossings,
            common_distance_m: common,
            complete: tr.arrive_s.is_some() && base_tr.is_some_and(|b| b.arrive_s.is_some()),
            travel_time_s: m.travel_time_s,
            baseline_travel_time_s: b.map_or(f64::NAN, |b| b.travel_time_s),
            stops: m.stops,
            baseline_stops: b.map_or(0, |b| b.stops),
            updates: ct.updates.len(),
            fallbacks: ct
                .updates
                .iter()
                .filter(|u| u.source != PlanSource::Mpc)
                .count(),
            safety_interventions: ct.safety_events,
            shifted_plans_refused: ct.shifted_plans_refused,
            red_light_brake_steps: ct.red_light_brake_steps,
            leader_changes: ct.leader_changes,
            leaders: ct.leaders.clone(),
            emergency_brakes: tr.emergency_brakes,
            teleports: tr.teleports,
            prediction_rmse_m: mean(errs.iter().copied()),
            prediction_cost_ms: 1e3 * mean(ct.predictions.iter().map(|p| p.cost_s)),
            update_mean_ms: 1e3 * mean(ct.updates.iter().map(|u| u.solve_time_s)),
            max_sync_error_m: ct.max_sync_error_m,
            sumo_yield_steps: ct.sumo_yield_steps,
            yield_zone_steps: ct.yield_zone_steps,
            junction_clear_steps: ct.junction_clear_steps,
            junction_holds: ct.junction_holds,
            junction_hold_steps: ct.junction_hold_steps,
            lane_change_room_steps: ct.lane_change_room_steps,
            replay: None,
        });
    }
    let both: Vec<(&VehicleMetrics, &VehicleMetrics)> = vm
        .iter()
        .filter_map(|m| bmap.get(m.id.as_str()).map(|b| (m, *b)))
        .filter(|(m, b)| m.travel_time_s.is_finite() && b.travel_time_s.is_finite())
        .collect();
    let ctl_ids: BTreeSet<&str> = run.controlled.keys().map(|s| s.as_str()).collect();
    let ce = common_energy(cfg, plant, run, base, &vm, &bmap);
    let (wh_all, wh_all_b) = common_per_km(ce.values());
    let (wh_ctl, wh_ctl_b) = common_per_km(
        ce.iter()
            .filter(|(id, _)| ctl_ids.contains(id.as_str()))
            .map(|(_, e)| e),
    );
    let (wh_unc, wh_unc_b) = common_per_km(
        ce.iter()
            .filter(|(id, _)| !ctl_ids.contains(id.as_str()))
            .map(|(_, e)| e),
    );
    let fleet = FleetSummary {
        wh_per_km: wh_all,
        baseline_wh_per_km: wh_all_b,
        common_km: ce.values().map(|e| e.distance_m / 1000.0).sum(),
        run_wh_per_km: per_km(vm.iter()),
        baseline_run_wh_per_km: per_km(bm.iter()),
        travel_time_mean_s: mean(both.iter().map(|(m, _)| m.travel_time_s)),
        baseline_travel_time_mean_s: mean(both.iter().map(|(_, b)| b.travel_time_s)),
        collisions: run.collisions,
        teleports: run.teleports,
        emergency_brakes: run.emergency_brakes,
        baseline_collisions: base.collisions,
        baseline_teleports: base.teleports,
        baseline_emergency_brakes: base.emergency_brakes,
        arrived: vm.iter().filter(|m| m.travel_time_s.is_finite()).count(),
        baseline_arrived: bm.iter().filter(|m| m.travel_time_s.is_finite()).count(),
        vehicles: vm.len(),
        controlled: run.controlled.len(),
        controlled_wh_per_km: wh_ctl,
        controlled_baseline_wh_per_km: wh_ctl_b,
        uncontrolled_wh_per_km: wh_unc,
        uncontrolled_baseline_wh_per_km: wh_unc_b,
        stops_mean: mean(vm.iter().map(|m| m.stops as f64)),
        baseline_stops_mean: mean(bm.iter().map(|m| m.stops as f64)),
    };
    let fol: Vec<&VehicleMetrics> = vm.iter().filter(|m| m.followed_controlled).collect();
    let fol_b: Vec<&VehicleMetrics> = fol
        .iter()
        .filter_map(|m| bmap.get(m.id.as_str()).copied())
        .collect();
    let fol_both: Vec<(&VehicleMetrics, &VehicleMetrics)> = both
        .iter()
        .filter(|(m, _)| m.followed_controlled)
        .copied()
        .collect();
    let (wh_fol, wh_fol_b) = common_per_km(fol.iter().filter_map(|m| ce.get(&m.id)));
    let followers = FollowerSummary {
        vehicles: fol.len(),
        wh_per_km: wh_fol,
        baseline_wh_per_km: wh_fol_b,
        travel_time_mean_s: mean(fol_both.iter().map(|(m, _)| m.travel_time_s)),
        baseline_travel_time_mean_s: mean(fol_both.iter().map(|(_, b)| b.travel_time_s)),
        stops_mean: mean(fol.iter().map(|m| m.stops as f64)),
        baseline_stops_mean: mean(fol_b.iter().map(|m| m.stops as f64)),
    };
    let sp: Vec<_> = run
        .controlled
        .values()
        .flat_map(|c| c.signal_predictions.iter())
        .filter_map(|p| p.actual_s.map(|a| (p.fixed_time, p.predicted_s - a)))
        .collect();
    let fixed: Vec<f64> = sp.iter().filter(|p| p.0).map(|p| p.1).collect();
    let act: Vec<f64> = sp.iter().filter(|p| !p.0).map(|p| p.1).collect();
    let signal_prediction = SignalPredictionSummary {
        fixed_n: fixed.len(),
        fixed_mae_s: mean(fixed.iter().map(|e| e.abs())),
        actuated_n: act.len(),
        actuated_mae_s: mean(act.iter().map(|e| e.abs())),
        actuated_bias_s: mean(act.iter().copied()),
    };
    let timing = Timing {
        wall_s: run.wall_s,
        traci_s: run.traci_s,
        mpc_s: run.mpc_s,
        oracle_s: run.oracle_s,
        steps: run.steps,
        round_trips: run.round_trips,
        traci_per_step_ms: 1e3 * run.traci_s / run.steps.max(1) as f64,
    };
    let summary = Summary {
        predictor: predictor.to_string(),
        seed,
        penetration,
        sumo_version: run.sumo_version.clone(),
        simulated_s: run.end_s - run.begin_s,
        controlled,
        fleet,
        followers,
        signal_prediction,
        energy_note: "uncontrolled vehicles: their SUMO speed trace and slope driven by ecodrive's plant of the same preset with the 1:1 rule-based split; controlled cars: ecodrive's plant".into(),
        timing,
    };
    (summary, vm, bm)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::run::{Sample, VehicleTrace, NO_EDGE};

    fn trace(id: &str, v_mps: f64, steps: usize, dt: f64) -> VehicleTrace {
        VehicleTrace {
            id: id.into(),
            vtype: "car".into(),
            vclass: "passenger".into(),
            length_m: 5.0,
            depart_s: 0.0,
            arrive_s: None,
            selected: false,
            samples: (0..steps)
                .map(|k| Sample {
                    v_mps,
                    odo_m: v_mps * dt * k as f64,
                    slope_rad: 0.0,
                    lane_pos_m: f32::NAN,
                    edge: NO_EDGE,
                })
                .collect(),
            leaders: BTreeSet::new(),
            collisions: 0,
            teleports: 0,
            emergency_brakes: 0,
            emergency_decel_mps2: 9.0,
        }
    }

    fn result(vehicles: Vec<VehicleTrace>, dt: f64) -> CosimResult {
        let mut r = CosimResult::empty(dt, 0.0);
        r.end_s = 100.0;
        r.vehicles = vehicles.into_iter().map(|v| (v.id.clone(), v)).collect();
        r
    }

    /// The fleet's energy compares each vehicle over the stretch it drove in
    /// both runs: a vehicle that drove twice as far in one run counts there
    /// for the first half only, and a vehicle of one run only not at all;
    /// the runs' own totals are reported beside.
    #[test]
    fn fleet_energy_is_over_the_stretch_driven_in_both_runs() {
        let cfg = VehicleConfig::default();
        let plant = Plant::from_config(&cfg).unwrap();
        let dt = 0.1;
        // `b` cruises at 20 m/s in the run (2 000 m) and at 10 m/s in the
        // baseline (1 000 m); `a` exists in the run only
        let run = result(
            vec![trace("a", 15.0, 1001, dt), trace("b", 20.0, 1001, dt)],
            dt,
        );
        let base = result(vec![trace("b", 10.0, 1001, dt)], dt);
        let (s, vm, bm) = summarize(&cfg, &plant, &run, &base, "constant-accel", 1, 0.0);
        let f = &s.fleet;
        assert!(
            (f.common_km - 1.0).abs() < 1e-9,
            "common {} km",
            f.common_km
        );
        let b_run = trace_energy(&cfg, &plant, &run.vehicles["b"], dt, 1000.0);
        let b_base = trace_energy(&cfg, &plant, &base.vehicles["b"], dt, 1000.0);
        assert!((f.wh_per_km - b_run.0 / 1.0).abs() < 1e-9);
        assert!((f.baseline_wh_per_km - b_base.0 / 1.0).abs() < 1e-9);
        // faster cruising costs more per km on the same stretch
        assert!(f.wh_per_km > f.baseline_wh_per_km);
        // the runs' totals: everything each run drove
        let total = |m: &[VehicleMetrics]| {
            m.iter().map(|x| x.wh).sum::<f64>()
                / m.iter().map(|x| x.distance_m / 1000.0).sum::<f64>()
        };
        assert!((f.run_wh_per_km - total(&vm)).abs() < 1e-9);
        assert!((f.baseline_run_wh_per_km - total(&bm)).abs() < 1e-9);
        assert!(
            (f.run_wh_per_km - f.wh_per_km).abs() > 1.0,
            "`a` counts in the total only"
        );
    }
}
