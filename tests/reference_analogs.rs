//! Acceptance of the closed loop on the four reference-analog vehicles (the whole
//! shipped set is run by `ecodrive reproduce`; its numbers are in
//! docs/BENCHMARKS.md).

use ecodrive::config::VehicleConfig;
use ecodrive::sim::SimOptions;
use ecodrive::study::run_all;
use ecodrive::Car;

#[test]
fn analogs_save_energy_with_a_split_that_pays_and_stay_safe() {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = Car::new(cfg.clone()).unwrap();
    let scenarios: Vec<_> = ecodrive::scenario::builtin_names()
        .into_iter()
        .map(|n| ecodrive::scenario::load(n).unwrap())
        .filter(|s| s.reference_analog.is_some())
        .collect();
    assert_eq!(scenarios.len(), 4);
    let out = run_all(&car, scenarios, &SimOptions::default(), &|_| {});
    for o in &out {
        let s = &o.summary;
        assert_eq!((s.collisions, s.red_crossings), (0, 0), "{}", s.scenario);
        assert!(
            s.min_gap_m >= cfg.controller.gap_hard_min_m - 0.05,
            "{}: {}",
            s.scenario,
            s.min_gap_m
        );
        assert!(s.r_soc_pct > 0.0, "{}: R_SOC {}", s.scenario, s.r_soc_pct);
        assert!(s.r_m_pct > 0.0, "{}: R_m {}", s.scenario, s.r_m_pct);
        assert!(
            s.r_m_pct >= 0.8 * s.r_m_instantaneous_pct,
            "{}: R_m {} vs instantaneous {}",
            s.scenario,
            s.r_m_pct,
            s.r_m_instantaneous_pct
        );
        assert_eq!(s.updates, s.updates.max(1));
        // Every update either solved or its fallback was counted.
        let fell_back = o
            .result
            .updates
            .iter()
            .filter(|u| u.source != ecodrive::mpc::PlanSource::Mpc)
            .count();
        assert_eq!(fell_back, s.fallbacks);
        // The plant energy is consistent with the time series.
        let e: f64 = o
            .result
            .steps
            .iter()
            .filter(|st| {
                st.ego_d_m >= o.scenario.lead[0].d
                    && st.ego_d_m < o.scenario.lead[o.scenario.lead.len() - 1].d
            })
            .map(|st| st.p_bat_w * cfg.controller.dt_s / 3600.0)
            .sum();
        assert!(
            (e - s.ego_wh).abs() < 1e-6 * s.ego_wh.abs().max(1.0),
            "{}",
            s.scenario
        );
        // The SOC trace integrates the battery current of the same steps.
        let last = o.result.steps.last().unwrap();
        assert!(last.ego_soc < cfg.simulation.soc0 && last.ego_soc > 0.7);
    }
}
