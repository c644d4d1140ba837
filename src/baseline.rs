//! Energy of a speed trace driven by the car itself (SPEC §7): the
//! lead-vehicle baseline with the fixed 1:1 split, and the instantaneous
//! optimal split on the same trace.
//!
//! Per step k (explicit Euler, as the plant): `a_k = (v_{k+1} − v_k)/dt`,
//! required net wheel force `F = m·a_k + F_g + F_r + F_a` at `v_k`, total
//! motor torque `F/n` split by the chosen rule, electric power on the plant
//! maps, the battery power bounded by the pack's charge and discharge
//! limits at the current SOC and pack temperature (regeneration beyond the
//! charge limit goes to the friction brake; a demand beyond the discharge
//! limit is unmet), battery current by the Rint model and the pack
//! temperature by the lumped thermal model, as the plant.

use crate::models::{Plant, Split};
use serde::Serialize;

/// Which torque split drives the trace.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SplitRule {
    /// Fixed 1:1 with overflow to the other motor.
    Rule,
    /// Per-step optimal split on the plant maps (same-sign torques).
    OptimalSplit,
}

/// Energy totals of one trace.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnergyResult {
    /// Net battery terminal energy ∫P_bat dt, kWh (positive = drawn).
    pub kwh: f64,
    /// Net battery energy per distance, Wh/km.
    pub wh_per_km: f64,
    /// SOC at the end, fraction.
    pub final_soc: f64,
    /// Share of the wheel braking energy returned to the battery, -.
    pub regen_share: f64,
    /// Energy drawn while motoring ∫max(P_bat,0) dt, kWh.
    pub kwh_drawn: f64,
    /// Energy returned by regeneration ∫max(−P_bat,0) dt, kWh.
    pub kwh_regen: f64,
    /// Wheel braking energy ∫max(−F·v, 0) dt, kWh.
    pub kwh_braking: f64,
    /// Steps whose demand exceeded the motors, the brake or the battery's
    /// discharge limit (unmet force).
    pub unmet_steps: usize,
    /// Steps whose regeneration the charge limit cut (the friction brake
    /// took the rest).
    pub charge_limited_steps: usize,
    /// Joule heat in the pack ∫I²·R_b dt, kWh.
    pub kwh_heat: f64,
    /// Energy taken from the cells' store per distance (terminal energy +
    /// Joule heat, ∫U_oc·I dt), Wh/km.
    pub chemical_wh_per_km: f64,
    /// Pack temperature at the start, °C.
    pub temp_start_c: f64,
    /// Pack temperature at the end, °C.
    pub temp_end_c: f64,
    /// Highest pack temperature, °C.
    pub temp_max_c: f64,
}

/// One step of a trace evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TraceStep {
    /// Time at the start of the step, s.
    pub t_s: f64,
    /// Speed at the start of the step, m/s.
    pub v_mps: f64,
    /// Acceleration over the step, m/s².
    pub a_mps2: f64,
    /// Required net wheel force, N.
    pub force_n: f64,
    /// The split applied.
    pub split: Split,
    /// Battery terminal power, W.
    pub p_bat_w: f64,
    /// SOC at the start of the step.
    pub soc: f64,
    /// Pack temperature at the start of the step, °C.
    pub temp_c: f64,
}

/// Evaluate a speed trace (evenly spaced at `dt_s`; grade 0 unless
/// `grade_rad` gives one value per step) from `soc0`.
pub fn evaluate_trace(
    plant: &Plant,
    speed_mps: &[f64],
    dt_s: f64,
    grade_rad: Option<&[f64]>,
    soc0: f64,
    rule: SplitRule,
) -> (EnergyResult, Vec<TraceStep>) {
    let mut soc = soc0;
    let temp0 = plant.initial_temperature_c();
    let (mut temp, mut temp_max, mut e_heat, mut charge_limited) = (temp0, temp0, 0.0, 0usize);
    let (mut e_net, mut e_drawn, mut e_regen, mut e_brake, mut dist) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut unmet = 0usize;
    let mut steps = Vec::with_capacity(speed_mps.len());
    let dtr = &plant.drivetrain;
    for k in 0..speed_mps.len().saturating_sub(1) {
        let v = speed_mps[k];
        let a = (speed_mps[k + 1] - v) / dt_s;
        let g = grade_rad.and_then(|g| g.get(k).copied()).unwrap_or(0.0);
        let force = plant.vehicle.required_force_n(v, a, g);
        let split = match rule {
            SplitRule::Rule => dtr.rule_split(v, force),
            SplitRule::OptimalSplit => dtr.optimal_split(v, force),
        };
        let w = dtr.omega(v);
        let mut p =
            dtr.traction_power_w(w, split.t_front_nm, split.t_rear_nm) + plant.aux_power_w(temp);
        let lo = plant.battery.charge_limit_w(soc, temp);
        let hi = plant.battery.discharge_limit_w(soc, temp);
        if p < lo {
            p = lo;
            charge_limited += 1;
        }
        if split.unmet_n.abs() > 1e-6 || p > hi {
            unmet += 1;
        }
        p = p.min(hi);
        steps.push(TraceStep {
            t_s: k as f64 * dt_s,
            v_mps: v,
            a_mps2: a,
            force_n: force,
            split,
            p_bat_w: p,
            soc,
            temp_c: temp,
        });
        let bs = plant.battery_step(soc, temp, p, dt_s);
        soc = bs.soc;
        temp = bs.temp_c;
        temp_max = temp_max.max(temp);
        e_heat += bs.heat_w * dt_s;
        e_net += p * dt_s;
        e_drawn += p.max(0.0) * dt_s;
        e_regen += (-p).max(0.0) * dt_s;
        e_brake += (-force * v).max(0.0) * dt_s;
        dist += v * dt_s;
    }
    let j_per_kwh = 3.6e6;
    (
        EnergyResult {
            kwh: e_net / j_per_kwh,
            wh_per_km: if dist > 0.0 {
                (e_net / 3600.0) / (dist / 1000.0)
            } else {
                0.0
            },
            final_soc: soc,
            regen_share: if e_brake > 0.0 {
                e_regen / e_brake
            } else {
                0.0
            },
            kwh_drawn: e_drawn / j_per_kwh,
            kwh_regen: e_regen / j_per_kwh,
            kwh_braking: e_brake / j_per_kwh,
            unmet_steps: unmet,
            charge_limited_steps: charge_limited,
            kwh_heat: e_heat / j_per_kwh,
            chemical_wh_per_km: if dist > 0.0 {
                ((e_net + e_heat) / 3600.0) / (dist / 1000.0)
            } else {
                0.0
            },
            temp_start_c: temp0,
            temp_end_c: temp,
            temp_max_c: temp_max,
        },
        steps,
    )
}

/// Both baselines of one trace, as `ecodrive baseline --json` prints them.
#[derive(Debug, Clone, Serialize)]
pub struct BaselineReport {
    /// Cycle or trace name.
    pub cycle: String,
    /// Distance, km.
    pub distance_km: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// The 1:1 rule.
    pub rule: EnergyResult,
    /// The instantaneous optimal split.
    pub optimal_split: EnergyResult,
    /// Saving of the optimal split over the rule, % of the rule's net energy.
    pub optimal_split_saving_pct: f64,
}

/// Evaluate a trace with both rules.
pub fn baseline_report(
    plant: &Plant,
    name: &str,
    speed_mps: &[f64],
    dt_s: f64,
    soc0: f64,
) -> BaselineReport {
    let (rule, _) = evaluate_trace(plant, speed_mps, dt_s, None, soc0, SplitRule::Rule);
    let (opt, _) = evaluate_trace(plant, speed_mps, dt_s, None, soc0, SplitRule::OptimalSplit);
    let dist: f64 = speed_mps[..speed_mps.len().saturating_sub(1)]
        .iter()
        .sum::<f64>()
        * dt_s;
    BaselineReport {
        cycle: name.into(),
        distance_km: dist / 1000.0,
        duration_s: dt_s * (speed_mps.len().saturating_sub(1)) as f64,
        optimal_split_saving_pct: 100.0 * (rule.kwh - opt.kwh) / rule.kwh.abs().max(1e-12),
        rule,
        optimal_split: opt,
    }
}
