//! The battery-temperature study (issue #16): closed-loop runs of chosen
//! scenarios at several ambient temperatures, the pack soaked at the
//! ambient at the start, ideal V2X. One row per (scenario, temperature).

use super::sweep::{run_specs, Grid, SweepError, SweepOptions};
use crate::car::Car;
use crate::mpc::noise::NoiseConfig;
use crate::scenario::Scenario;
use serde::Serialize;
use std::collections::BTreeMap;
use std::sync::Arc;

/// The study's ambient temperatures, °C.
pub const STUDY_TEMPERATURES_C: [f64; 4] = [-10.0, 0.0, 25.0, 40.0];

/// One (scenario, ambient) result.
#[derive(Debug, Clone, Serialize)]
pub struct ThermalRow {
    /// Scenario name.
    pub scenario: String,
    /// Ambient (and initial pack) temperature, °C.
    pub ambient_c: f64,
    /// Pack resistance R_b at SOC_0 and the ambient, Ω.
    pub r_b_ohm: f64,
    /// Charge power limit at SOC_0 and the ambient, kW (magnitude).
    pub charge_limit_kw: f64,
    /// Lead (1:1 rule on its recorded trace) energy, Wh/km.
    pub lead_wh_per_km: f64,
    /// Ego (MPC) energy on the same segment, Wh/km.
    pub ego_wh_per_km: f64,
    /// Lead energy from the cells' store (terminal + Joule heat), Wh/km.
    pub lead_chemical_wh_per_km: f64,
    /// Ego energy from the cells' store, Wh/km.
    pub ego_chemical_wh_per_km: f64,
    /// Same-segment saving of the ego over the lead, %.
    pub segment_saving_pct: f64,
    /// R_SOC, %.
    pub r_soc_pct: f64,
    /// Lead's regenerated share of its wheel braking energy, %.
    pub lead_regen_pct: f64,
    /// Ego's regenerated share, %.
    pub ego_regen_pct: f64,
    /// Ego pack temperature rise over the trip, K.
    pub ego_temp_rise_k: f64,
    /// Lead pack temperature rise over the trip, K.
    pub lead_temp_rise_k: f64,
    /// Ego's Joule heat in the pack, Wh.
    pub ego_heat_wh: f64,
    /// Ego's mean deceleration when braking (a < −0.1 m/s²), m/s².
    pub ego_mean_braking_mps2: f64,
    /// Ego steps at the charge limit.
    pub ego_charge_limited_steps: usize,
    /// Lead steps at the charge limit.
    pub lead_charge_limited_steps: usize,
    /// Collisions + red-light crossings.
    pub violations: usize,
    /// MPC fallbacks.
    pub fallbacks: usize,
}

/// Run `names` × `temps` (ideal V2X, deterministic budgets) in parallel;
/// `progress` is called once per finished run.
pub fn run_thermal(
    car: &Car,
    scenarios: &BTreeMap<String, Arc<Scenario>>,
    names: &[String],
    temps: &[f64],
    opts: &SweepOptions,
    progress: &(dyn Fn(&str, f64) + Sync),
) -> Result<Vec<ThermalRow>, SweepError> {
    let grid = Grid {
        scenarios: names.to_vec(),
        noise: vec![NoiseConfig::IDEAL],
        seeds: 1,
        master_seed: 0,
        ambient_temperature_c: temps.to_vec(),
    };
    grid.validate_for(car.config())?;
    let specs = grid.runs();
    let runs = run_specs(car, scenarios, &specs, opts, &|r| {
        progress(
            &r.spec.scenario,
            r.spec.ambient_temperature_c.unwrap_or(f64::NAN),
        );
    });
    let soc0 = car.config().simulation.soc0;
    runs.iter()
        .map(|r| {
            let c = r.spec.car(car).map_err(|e| SweepError::Grid {
                field: "ambient_temperature_c".into(),
                message: e.to_string(),
            })?;
            let p = c.plant();
            let s = &r.summary;
            let t = p.initial_temperature_c();
            Ok(ThermalRow {
                scenario: r.spec.scenario.clone(),
                ambient_c: s.ambient_temperature_c,
                r_b_ohm: p.battery.resistance_ohm(soc0, t),
                charge_limit_kw: -p.battery.charge_limit_w(soc0, t) / 1e3,
                lead_wh_per_km: s.lead_wh_per_km,
                ego_wh_per_km: s.ego_wh_per_km,
                lead_chemical_wh_per_km: s.lead_chemical_wh_per_km,
                ego_chemical_wh_per_km: s.ego_chemical_wh_per_km,
                segment_saving_pct: s.segment_saving_pct,
                r_soc_pct: s.r_soc_pct,
                lead_regen_pct: s.lead_regen_pct,
                ego_regen_pct: s.ego_regen_pct,
                ego_temp_rise_k: s.pack_temp_rise_k,
                lead_temp_rise_k: s.lead_pack_temp_rise_k,
                ego_heat_wh: s.ego_heat_wh,
                ego_mean_braking_mps2: s.ego_mean_braking_mps2,
                ego_charge_limited_steps: s.ego_charge_limited_steps,
                lead_charge_limited_steps: s.lead_charge_limited_steps,
                violations: s.collisions + s.red_crossings,
                fallbacks: s.fallbacks,
            })
        })
        .collect()
}
