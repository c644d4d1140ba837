//! Metrics of a closed-loop run (SPEC §7), as written to `summary.json`.

use super::{is_red, SimResult};
use crate::baseline::{evaluate_trace, SplitRule};
use crate::config::VehicleConfig;
use crate::models::Plant;
use crate::mpc::PlanSource;
use crate::scenario::Scenario;
use serde::Serialize;

/// Summary metrics of one run. Energies are battery terminal energies on
/// the plant maps.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Lead trip duration (the evaluation period), s.
    pub duration_s: f64,
    /// R_SOC = (SOC_e − SOC_p)/(SOC_0 − SOC_p) at the end of the lead's trip, %.
    pub r_soc_pct: f64,
    /// Ego SOC at the end of the lead's trip.
    pub ego_soc_end: f64,
    /// Lead SOC at the end of its trip (1:1 rule, same car).
    pub lead_soc_end: f64,
    /// Same-segment battery energy of the ego, Wh.
    pub ego_wh: f64,
    /// Same-segment battery energy of the lead, Wh.
    pub lead_wh: f64,
    /// Ego energy per km over the lead's stretch of road, Wh/km.
    pub ego_wh_per_km: f64,
    /// Lead energy per km over its trip, Wh/km.
    pub lead_wh_per_km: f64,
    /// Saving of the ego over the lead on the same segment, % of the lead's Wh/km.
    pub segment_saving_pct: f64,
    /// The ego reached the lead's final position (the segment energy is complete).
    pub segment_complete: bool,
    /// Length of the segment, m.
    pub segment_m: f64,
    /// Torque-split ablation R_m = (E_rule − E_applied)/E_rule on the ego's own
    /// total-torque profile (traction energy, plant maps), %.
    pub r_m_pct: f64,
    /// The same with the OCP's planned split instead of the applied one, %.
    pub r_m_planned_pct: f64,
    /// The instantaneous optimal split's gain over 1:1 on the same profile, %.
    pub r_m_instantaneous_pct: f64,
    /// Time the ego took to cover the lead's stretch of road, s.
    pub travel_time_s: f64,
    /// Smallest bumper gap, m.
    pub min_gap_m: f64,
    /// Smallest time headway gap/v over steps with v > 1 m/s, s.
    pub min_time_headway_s: f64,
    /// Share of the moving time (steps with v > 1 m/s) spent below a 1 s
    /// time headway gap/v, % (0 when the ego never moved).
    pub time_headway_below_1s_pct: f64,
    /// Share of the moving time below the preset's minimum time gap
    /// `controller.h_min_s` (ISO 15622 asks ACC systems for ≥ 0.8 s), %.
    pub time_headway_below_min_pct: f64,
    /// Smallest time to collision gap/(v_e − v_l) when closing, s.
    pub min_ttc_s: f64,
    /// Collisions (episodes of gap ≤ 0).
    pub collisions: usize,
    /// Crossings on red.
    pub red_crossings: usize,
    /// Crossings on yellow.
    pub yellow_crossings: usize,
    /// RMS jerk, m/s³.
    pub jerk_rms_mps3: f64,
    /// Largest |jerk|, m/s³.
    pub jerk_max_mps3: f64,
    /// Largest |a|, m/s².
    pub accel_max_abs_mps2: f64,
    /// MPC updates.
    pub updates: usize,
    /// Mean solve time per update (all candidates), s.
    pub solve_time_mean_s: f64,
    /// Median solve time per update, s.
    pub solve_time_median_s: f64,
    /// 95th percentile solve time per update, s.
    pub solve_time_p95_s: f64,
    /// Largest solve time per update, s.
    pub solve_time_max_s: f64,
    /// Mean interior-point iterations per update.
    pub iterations_mean: f64,
    /// Largest iterations of an update.
    pub iterations_max: usize,
    /// Mean candidates solved per update.
    pub candidates_mean: f64,
    /// Candidates skipped by the objective bound (all updates).
    pub candidates_pruned: usize,
    /// Updates whose solves all failed.
    pub solver_failures: usize,
    /// Failed updates (`solver_failures`) by the status of their last
    /// solve: a non-finite result (NaN objective or trajectory).
    pub failed_non_finite: usize,
    /// … stopped on the iteration limit.
    pub failed_max_iterations: usize,
    /// … stopped on the time budget.
    pub failed_max_time: usize,
    /// … infeasible.
    pub failed_infeasible: usize,
    /// … numerical failure.
    pub failed_numerical: usize,
    /// … an injected failure (`SimOptions::faults`).
    pub failed_injected: usize,
    /// … any other status.
    pub failed_other: usize,
    /// Updates that fell back (shifted plan or car-following law).
    pub fallbacks: usize,
    /// Updates that fell back to the shifted previous plan.
    pub fallbacks_shifted: usize,
    /// Updates that fell back to the car-following law.
    pub fallbacks_car_following: usize,
    /// Safety-layer interventions (episodes).
    pub safety_interventions: usize,
    /// Safety-layer steps.
    pub safety_steps: usize,
    /// Steps whose speed the gap guard capped (`sim::GapGuard`).
    pub guard_steps: usize,
    /// Safety steps forced by the gap guard (included in `safety_steps`).
    pub guard_emergency_steps: usize,
    /// Steps whose planned motor torque the torque-rate limit could not
    /// deliver in full (`sim::allocation`).
    pub rate_limited_steps: usize,
    /// Largest traction torque the rate limit left undelivered at a step,
    /// N·m (missing braking torque is made up by the friction brake).
    pub traction_shortfall_max_nm: f64,
    /// Largest change of a motor's applied torque from one step to the
    /// next outside safety interventions, N·m (the limit is
    /// `torque_rate_max_nmps · dt`).
    pub torque_step_max_nm: f64,
    /// MPC updates skipped while the safety layer braked (not in `updates`).
    pub updates_skipped_safety: usize,
    /// Steps whose inputs the plant clamped.
    pub clamped_steps: usize,
    /// Signals whose recorded timeline the run outlived (extended by
    /// repeating the last cycle; see `Signal::extend_periodically`).
    pub signals_extrapolated: usize,
    /// Ambient temperature, °C.
    pub ambient_temperature_c: f64,
    /// Ego pack temperature at the start, °C.
    pub pack_temp_start_c: f64,
    /// Ego pack temperature at the end of the lead's trip, °C.
    pub pack_temp_end_c: f64,
    /// Highest ego pack temperature of the run, °C.
    pub pack_temp_max_c: f64,
    /// Ego pack temperature rise over the lead's trip, K.
    pub pack_temp_rise_k: f64,
    /// Lead pack temperature rise over its trip, K.
    pub lead_pack_temp_rise_k: f64,
    /// Joule heat in the ego pack over the lead's trip, Wh.
    pub ego_heat_wh: f64,
    /// Share of the ego's wheel braking energy returned to the battery
    /// over the lead's trip, % (NaN when the ego never braked: it slowed by
    /// coasting only).
    pub ego_regen_pct: f64,
    /// Ego steps over the lead's trip whose battery power sat at the charge
    /// limit of its SOC and temperature (regeneration cut, friction brake
    /// took the rest).
    pub ego_charge_limited_steps: usize,
    /// Lead steps whose regeneration the charge limit cut.
    pub lead_charge_limited_steps: usize,
    /// The same for the lead (1:1 rule), %.
    pub lead_regen_pct: f64,
    /// Ego energy taken from the cells' store (terminal energy + Joule
    /// heat) on the same segment, Wh/km.
    pub ego_chemical_wh_per_km: f64,
    /// The same for the lead over its trip, Wh/km.
    pub lead_chemical_wh_per_km: f64,
    /// Ego's mean deceleration while braking (a < −0.1 m/s²) over the
    /// lead's trip, m/s² (positive).
    pub ego_mean_braking_mps2: f64,
}

fn percentile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i]
}

/// Compute the summary of `res`.
pub fn summarize(cfg: &VehicleConfig, plant: &Plant, sc: &Scenario, res: &SimResult) -> Summary {
    let dt = cfg.controller.dt_s;
    let soc0 = cfg.simulation.soc0;
    // Lead baseline: its recorded speed at the plant step, 1:1 rule.
    let n_lead = (res.trip_s / dt).round() as usize;
    let lead_v: Vec<f64> = (0..=n_lead)
        .map(|k| crate::mpc::prediction::lead_state(sc, k as f64 * dt).v)
        .collect();
    let lead_grade: Vec<f64> = (0..n_lead)
        .map(|k| sc.grade_at(crate::mpc::prediction::lead_state(sc, k as f64 * dt).d))
        .collect();
    let (lead_e, _) = evaluate_trace(plant, &lead_v, dt, Some(&lead_grade), soc0, SplitRule::Rule);
    let lead_soc_end = lead_e.final_soc;
    let steps = &res.steps;
    let k_end = n_lead.min(steps.len().saturating_sub(1));
    let ego_soc_end = if k_end + 1 < steps.len() {
        steps[k_end].ego_soc
    } else {
        steps.last().map_or(soc0, |s| s.ego_soc)
    };
    let r_soc_pct = 100.0 * (ego_soc_end - lead_soc_end) / (soc0 - lead_soc_end);
    // Same segment: ego front from the lead's start to its end position.
    let d_start = crate::mpc::prediction::lead_state(sc, 0.0).d;
    let d_end = crate::mpc::prediction::lead_state(sc, res.trip_s).d;
    let seg = d_end - d_start;
    let (mut ego_j, mut ego_heat_seg) = (0.0, 0.0);
    let mut t_in = None;
    let mut t_out = None;
    for s in steps {
        if s.ego_d_m >= d_start && s.ego_d_m < d_end {
            ego_j += s.p_bat_w * dt;
            ego_heat_seg += s.heat_w * dt;
            t_in.get_or_insert(s.t_s);
        }
        if s.ego_d_m >= d_end && t_out.is_none() {
            t_out = Some(s.t_s);
        }
    }
    let last = steps.last();
    let segment_complete =
        t_out.is_some() || last.is_some_and(|s| s.ego_d_m + s.ego_v_mps * dt >= d_end);
    let t_out = t_out.unwrap_or_else(|| last.map_or(0.0, |s| s.t_s + dt));
    let ego_wh = ego_j / 3600.0;
    let lead_wh = lead_e.kwh * 1000.0;
    let per_km = |wh: f64| if seg > 0.0 { wh / (seg / 1000.0) } else { 0.0 };
    // Split ablation over the lead's trip period.
    let d = &plant.drivetrain;
    let maps = |front: bool, w: f64, t: f64| {
        if front {
            d.front.power_w(w, t)
        } else {
            d.rear.power_w(w, t)
        }
    };
    let (mut e_rule, mut e_applied, mut e_planned, mut e_inst) = (0.0, 0.0, 0.0, 0.0);
    for s in &steps[..=k_end.min(steps.len().saturating_sub(1))] {
        let w = d.omega(s.ego_v_mps);
        let total = s.t_front_nm + s.t_rear_nm;
        let rule = d.rule_split(s.ego_v_mps, total * d.ratio_per_m);
        let p_rule = d.traction_power_w(w, rule.t_front_nm, rule.t_rear_nm);
        let p_app = d.traction_power_w(w, s.t_front_nm, s.t_rear_nm);
        let p_plan = if (s.t_front_plan_nm + s.t_rear_plan_nm - total).abs() < 1e-6 {
            d.traction_power_w(w, s.t_front_plan_nm, s.t_rear_plan_nm)
        } else {
            p_app
        };
        let p_inst = d
            .best_split_for_total(w, total, &maps)
            .map_or(p_rule, |b| b.2.min(p_rule));
        e_rule += p_rule * dt;
        e_applied += p_app * dt;
        e_planned += p_plan * dt;
        e_inst += p_inst * dt;
    }
    let pct = |e: f64| {
        if e_rule.abs() > 0.0 {
            100.0 * (e_rule - e) / e_rule.abs()
        } else {
            0.0
        }
    };
    // Safety and comfort.
    let mut min_gap = f64::INFINITY;
    let mut min_th = f64::INFINITY;
    let (mut moving, mut below_1s, mut below_min) = (0usize, 0usize, 0usize);
    let mut min_ttc = f64::INFINITY;
    let mut collisions = 0;
    let mut overlapping = false;
    let (mut jerk_sq, mut jerk_max, mut n_jerk, mut a_max) = (0.0, 0.0f64, 0usize, 0.0f64);
    let torque_step_max = steps
        .windows(2)
        .filter(|w| !w[0].safety && !w[1].safety)
        .map(|w| {
            (w[1].t_front_nm - w[0].t_front_nm)
                .abs()
                .max((w[1].t_rear_nm - w[0].t_rear_nm).abs())
        })
        .fold(0.0, f64::max);
    for (i, s) in steps.iter().enumerate() {
        min_gap = min_gap.min(s.gap_m);
        if s.ego_v_mps > 1.0 {
            let th = s.gap_m / s.ego_v_mps;
            min_th = min_th.min(th);
            moving += 1;
            below_1s += usize::from(th < 1.0);
            below_min += usize::from(th < cfg.controller.h_min_s);
        }
        let closing = s.ego_v_mps - s.lead_v_mps;
        if closing > 1e-3 {
            min_ttc = min_ttc.min(s.gap_m.max(0.0) / closing);
        }
        if s.gap_m <= 0.0 && !overlapping {
            collisions += 1;
        }
        overlapping = s.gap_m <= 0.0;
        a_max = a_max.max(s.ego_a_mps2.abs());
        if i > 0 {
            let j = (s.ego_a_mps2 - steps[i - 1].ego_a_mps2) / dt;
            jerk_sq += j * j;
            jerk_max = jerk_max.max(j.abs());
            n_jerk += 1;
        }
    }
    // Pack temperature, heat and regeneration over the lead's trip.
    let trip_steps = &steps[..=k_end.min(steps.len().saturating_sub(1))];
    let temp0 = steps
        .first()
        .map_or(plant.initial_temperature_c(), |s| s.ego_temp_c);
    let temp_end = steps.get(k_end + 1).map_or_else(
        || steps.last().map_or(temp0, |s| s.ego_temp_c),
        |s| s.ego_temp_c,
    );
    let temp_max = steps.iter().map(|s| s.ego_temp_c).fold(temp0, f64::max);
    let (mut ego_heat, mut ego_regen, mut ego_brake) = (0.0, 0.0, 0.0);
    let (mut decel_sum, mut decel_n) = (0.0, 0usize);
    let mut charge_limited = 0usize;
    for s in trip_steps {
        let lo = plant.battery.charge_limit_w(s.ego_soc, s.ego_temp_c);
        if lo < 0.0 && s.p_bat_w <= lo + 1e-6 * lo.abs() + 1.0 {
            charge_limited += 1;
        }
        if s.ego_a_mps2 < -0.1 {
            decel_sum -= s.ego_a_mps2;
            decel_n += 1;
        }
        ego_heat += s.heat_w * dt;
        ego_regen += (-s.p_bat_w).max(0.0) * dt;
        let f = plant.vehicle.params.mass_kg * s.ego_a_mps2
            + plant
                .vehicle
                .road_load_n(s.ego_v_mps, sc.grade_at(s.ego_d_m));
        ego_brake += (-f * s.ego_v_mps).max(0.0) * dt;
    }
    let red = res.crossings.iter().filter(|c| is_red(&c.state)).count();
    let yellow = res.crossings.iter().filter(|c| c.state == "yellow").count();
    let mut times: Vec<f64> = res.updates.iter().map(|u| u.solve_time_s).collect();
    times.sort_by(f64::total_cmp);
    let nu = res.updates.len().max(1) as f64;
    let shifted = res
        .updates
        .iter()
        .filter(|u| u.source == PlanSource::ShiftedPlan)
        .count();
    let failed = |status: &str| {
        res.updates
            .iter()
            .filter(|u| u.source != PlanSource::Mpc && u.status == status)
            .count()
    };
    let solver_failures = res
        .updates
        .iter()
        .filter(|u| u.source != PlanSource::Mpc)
        .count();
    let failed_non_finite = failed("non_finite");
    let failed_max_iterations = failed("max_iterations");
    let failed_max_time = failed("max_time");
    let failed_infeasible = failed("infeasible");
    let failed_numerical = failed("numerical_failure");
    let failed_injected = failed("injected_failure");
    let law = res
        .updates
        .iter()
        .filter(|u| u.source == PlanSource::CarFollowing)
        .count();
    Summary {
        scenario: res.scenario.clone(),
        duration_s: res.trip_s,
        r_soc_pct,
        ego_soc_end,
        lead_soc_end,
        ego_wh,
        lead_wh,
        ego_wh_per_km: per_km(ego_wh),
        lead_wh_per_km: per_km(lead_wh),
        segment_saving_pct: if lead_wh != 0.0 {
            100.0 * (lead_wh - ego_wh) / lead_wh
        } else {
            0.0
        },
        segment_complete,
        segment_m: seg,
        r_m_pct: pct(e_applied),
        r_m_planned_pct: pct(e_planned),
        r_m_instantaneous_pct: pct(e_inst),
        travel_time_s: t_out - t_in.unwrap_or(0.0),
        min_gap_m: min_gap,
        min_time_headway_s: min_th,
        time_headway_below_1s_pct: if moving > 0 {
            100.0 * below_1s as f64 / moving as f64
        } else {
            0.0
        },
        time_headway_below_min_pct: if moving > 0 {
            100.0 * below_min as f64 / moving as f64
        } else {
            0.0
        },
        min_ttc_s: min_ttc,
        collisions,
        red_crossings: red,
        yellow_crossings: yellow,
        jerk_rms_mps3: if n_jerk > 0 {
            (jerk_sq / n_jerk as f64).sqrt()
        } else {
            0.0
        },
        jerk_max_mps3: jerk_max,
        accel_max_abs_mps2: a_max,
        updates: res.updates.len(),
        solve_time_mean_s: times.iter().sum::<f64>() / nu,
        solve_time_median_s: percentile(&times, 0.5),
        solve_time_p95_s: percentile(&times, 0.95),
        solve_time_max_s: times.last().copied().unwrap_or(0.0),
        iterations_mean: res.updates.iter().map(|u| u.iterations as f64).sum::<f64>() / nu,
        iterations_max: res.updates.iter().map(|u| u.iterations).max().unwrap_or(0),
        candidates_mean: res.updates.iter().map(|u| u.candidates as f64).sum::<f64>() / nu,
        candidates_pruned: res.updates.iter().map(|u| u.pruned).sum(),
        solver_failures,
        failed_non_finite,
        failed_max_iterations,
        failed_max_time,
        failed_infeasible,
        failed_numerical,
        failed_injected,
        // Every failed update has one status: what the named counts leave.
        failed_other: solver_failures
            - (failed_non_finite
                + failed_max_iterations
                + failed_max_time
                + failed_infeasible
                + failed_numerical
                + failed_injected),
        fallbacks: shifted + law,
        fallbacks_shifted: shifted,
        fallbacks_car_following: law,
        safety_interventions: res.safety_events,
        safety_steps: res.safety_steps,
        guard_steps: res.guard_steps,
        guard_emergency_steps: res.guard_emergency_steps,
        rate_limited_steps: res.rate_limited_steps,
        traction_shortfall_max_nm: res.traction_shortfall_max_nm,
        torque_step_max_nm: torque_step_max,
        updates_skipped_safety: res.updates_skipped_safety,
        clamped_steps: res.clamped_steps,
        signals_extrapolated: res.extrapolated_signals.len(),
        ambient_temperature_c: plant.ambient_c(),
        pack_temp_start_c: temp0,
        pack_temp_end_c: temp_end,
        pack_temp_max_c: temp_max,
        pack_temp_rise_k: temp_end - temp0,
        lead_pack_temp_rise_k: lead_e.temp_end_c - lead_e.temp_start_c,
        ego_heat_wh: ego_heat / 3600.0,
        ego_regen_pct: if ego_brake > 1.0 {
            100.0 * ego_regen / ego_brake
        } else {
            f64::NAN
        },
        ego_charge_limited_steps: charge_limited,
        lead_charge_limited_steps: lead_e.charge_limited_steps,
        lead_regen_pct: 100.0 * lead_e.regen_share,
        ego_chemical_wh_per_km: per_km((ego_j + ego_heat_seg) / 3600.0),
        lead_chemical_wh_per_km: per_km((lead_e.kwh + lead_e.kwh_heat) * 1000.0),
        ego_mean_braking_mps2: if decel_n > 0 {
            decel_sum / decel_n as f64
        } else {
            0.0
        },
    }
}
