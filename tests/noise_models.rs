//! The prediction-noise models (SPEC §8) and their seeding.

use ecodrive::config::VehicleConfig;
use ecodrive::mpc::noise::{
    accel_noise, phase_shift, predictor, run_seed, update_rng, NoiseConfig, NoiseKind,
};
use ecodrive::mpc::prediction::Prediction;
use ecodrive::scenario::Scenario;
use ecodrive::sim::metrics::summarize;
use ecodrive::sim::{run, SimOptions};
use ecodrive::Car;

const DT: f64 = 0.1;
const N: usize = 150;

/// A lead that accelerates, cruises, brakes to a stop and pulls away.
fn scenario() -> Scenario {
    let t: Vec<f64> = (0..=60).map(f64::from).collect();
    let v: Vec<f64> = t
        .iter()
        .map(|&t| match t as i64 {
            0..=9 => 8.0 + 0.5 * t,
            10..=24 => 13.0,
            25..=30 => 13.0 - 13.0 * (t - 24.0) / 6.0,
            31..=38 => 0.0,
            _ => (1.2 * (t - 38.0)).min(14.0),
        })
        .collect();
    Scenario::from_speed_trace("noise-test", &t, &v).unwrap()
}

fn ideal(t0: f64) -> Prediction {
    Prediction::ideal(&scenario(), t0, N, DT)
}

#[test]
fn zero_noise_is_the_ideal_prediction() {
    let p = ideal(5.0);
    let mut rng = update_rng(7, 3);
    assert_eq!(NoiseConfig::IDEAL.apply(&p, DT, &mut rng), p);
    let q = accel_noise(&p, &vec![0.0; N], DT);
    for k in 0..=N {
        assert!((q.v_mps[k] - p.v_mps[k]).abs() < 1e-9, "v at {k}");
        assert!((q.rear_m[k] - p.rear_m[k]).abs() < 1e-9, "rear at {k}");
    }
    assert_eq!(phase_shift(&p, 0, DT), p);
}

#[test]
fn phase_shift_reads_ahead_and_pads_with_the_nearest_value() {
    let p = ideal(20.0);
    let s = 20;
    let q = phase_shift(&p, s, DT);
    assert_eq!(
        q.rear_m[0], p.rear_m[0],
        "starts at the measured lead position"
    );
    for k in 0..=N {
        let j = (k as i64 + s).clamp(0, N as i64) as usize;
        assert_eq!(q.v_mps[k], p.v_mps[j]);
    }
    // In range, the position advances by the ideal increments.
    for k in 0..(N - s as usize) {
        let dq = q.rear_m[k + 1] - q.rear_m[k];
        let dp = p.rear_m[k + 1 + s as usize] - p.rear_m[k + s as usize];
        assert!((dq - dp).abs() < 1e-9);
    }
    // Padded: constant last speed, position advancing at it.
    assert_eq!(q.v_mps[N], p.v_mps[N]);
    let k = N - 1;
    assert!((q.rear_m[k + 1] - q.rear_m[k] - p.v_mps[N] * DT).abs() < 1e-9);
    // A delay (negative shift) pads with the first sample.
    let d = phase_shift(&p, -15, DT);
    for k in 0..=15 {
        assert_eq!(d.v_mps[k], p.v_mps[0]);
    }
    assert_eq!(d.v_mps[N], p.v_mps[N - 15]);
}

#[test]
fn acceleration_noise_is_integrated_and_clamped_at_zero() {
    let p = ideal(26.0); // braking to a stop
    let q = accel_noise(&p, &vec![-3.0; N], DT);
    assert_eq!(q.v_mps[0], p.v_mps[0], "starts at the measured speed");
    assert!(q.v_mps.iter().all(|&v| v >= 0.0));
    assert!(q.v_mps[N] == 0.0);
    for k in 0..N {
        // trapezoidal position update of the perturbation
        let dq = q.rear_m[k + 1] - q.rear_m[k];
        let dp = p.rear_m[k + 1] - p.rear_m[k];
        let pert = 0.5 * ((q.v_mps[k] - p.v_mps[k]) + (q.v_mps[k + 1] - p.v_mps[k + 1])) * DT;
        assert!((dq - dp - pert).abs() < 1e-9);
        assert!(dq >= -1e-9, "the noisy lead never reverses");
    }
    // Positive bias: faster than the truth, speed error grows as μ·t.
    let b = accel_noise(&ideal(12.0), &vec![0.5; N], DT);
    let truth = ideal(12.0);
    assert!((b.v_mps[N] - truth.v_mps[N] - 0.5 * N as f64 * DT).abs() < 1e-9);
}

#[test]
fn gaussian_noise_has_the_configured_moments() {
    // Terminal speed error of the Wiener process: mean μ·T, std σ·√(n)·dt.
    let p = ideal(12.0); // cruising at 13 m/s: no clamping
    let cfg = NoiseConfig {
        sigma_mps2: 0.75,
        mu_mps2: 0.2,
        phase_s: 0.0,
    };
    let m = 2000;
    let errs: Vec<f64> = (0..m)
        .map(|u| {
            let q = cfg.apply(&p, DT, &mut update_rng(11, u));
            q.v_mps[N] - p.v_mps[N]
        })
        .collect();
    let mean = errs.iter().sum::<f64>() / m as f64;
    let std = (errs.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (m - 1) as f64).sqrt();
    let (mean_th, std_th) = (0.2 * N as f64 * DT, 0.75 * (N as f64).sqrt() * DT);
    assert!(
        (mean - mean_th).abs() < 4.0 * std_th / (m as f64).sqrt(),
        "mean {mean} vs {mean_th}"
    );
    assert!((std / std_th - 1.0).abs() < 0.06, "std {std} vs {std_th}");
}

#[test]
fn phase_shifts_are_uniform_integers_within_the_window() {
    let p = ideal(0.0); // accelerating: the shift is visible in v(0)
    let cfg = NoiseConfig {
        sigma_mps2: 0.0,
        mu_mps2: 0.0,
        phase_s: 3.0,
    };
    assert_eq!(cfg.max_shift_steps(DT), 15);
    let mut counts = vec![0usize; 31];
    for u in 0..3100 {
        let q = cfg.apply(&p, DT, &mut update_rng(5, u));
        // v(0) = v̂(N_s) (or v̂(0) for a delay): recover N_s ≥ 0 from it.
        let s = (0..=15).find(|&j| (p.v_mps[j] - q.v_mps[0]).abs() < 1e-12);
        let Some(s) = s else {
            panic!("shift out of the window")
        };
        if s > 0 {
            counts[15 + s] += 1;
        } else {
            // delay or zero: the rear position then advances slower than ideal
            counts[0] += 1;
        }
    }
    // Every positive shift 1..=15 appears about 100 times in 3100 draws.
    for (j, &c) in counts.iter().enumerate().skip(16) {
        assert!((50..=160).contains(&c), "shift {} drawn {c} times", j - 15);
    }
    // ~16/31 of the draws are ≤ 0.
    assert!((1350..=1850).contains(&counts[0]), "{}", counts[0]);
}

#[test]
fn draws_depend_only_on_the_run_seed_and_the_update_index() {
    let p = ideal(12.0);
    let cfg = NoiseConfig {
        sigma_mps2: 0.5,
        mu_mps2: 0.0,
        phase_s: 3.0,
    };
    assert_eq!(cfg.kind(), NoiseKind::Combined);
    let a = cfg.apply(&p, DT, &mut update_rng(42, 9));
    // Drawing other updates first changes nothing.
    let _ = cfg.apply(&p, DT, &mut update_rng(42, 8));
    let b = cfg.apply(&p, DT, &mut update_rng(42, 9));
    assert_eq!(a, b);
    assert_ne!(a, cfg.apply(&p, DT, &mut update_rng(42, 10)));
    assert_ne!(a, cfg.apply(&p, DT, &mut update_rng(43, 9)));
    // Run seeds: a documented function of (master, scenario, noise, index).
    let s0 = run_seed(1, "analog-11084", &cfg, 0);
    assert_eq!(s0, run_seed(1, "analog-11084", &cfg, 0));
    assert_ne!(s0, run_seed(1, "analog-11084", &cfg, 1));
    assert_ne!(s0, run_seed(2, "analog-11084", &cfg, 0));
    assert_ne!(s0, run_seed(1, "analog-101", &cfg, 0));
    assert_ne!(s0, run_seed(1, "analog-11084", &NoiseConfig::IDEAL, 0));
    assert!(NoiseConfig {
        sigma_mps2: -1.0,
        ..NoiseConfig::IDEAL
    }
    .validate()
    .is_err());
    assert!(NoiseConfig {
        phase_s: f64::NAN,
        ..NoiseConfig::IDEAL
    }
    .validate()
    .is_err());
}

#[test]
fn noisy_closed_loop_replays_the_true_lead_and_stays_safe() {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = Car::new(cfg.clone()).unwrap();
    let plant = car.plant();
    let sc = scenario();
    let ideal_run = run(&car, &sc, &SimOptions::default());
    let noise = NoiseConfig {
        sigma_mps2: 0.75,
        mu_mps2: 0.0,
        phase_s: 3.0,
    };
    let opts = SimOptions {
        predictor: Some(predictor(
            noise,
            1234,
            cfg.horizon_steps(),
            cfg.controller.dt_s,
        )),
        ..SimOptions::default()
    };
    let noisy = run(&car, &sc, &opts);
    // The plant replays the true lead.
    let k = ideal_run.steps.len().min(noisy.steps.len());
    for i in 0..k {
        assert_eq!(ideal_run.steps[i].lead_d_m, noisy.steps[i].lead_d_m);
    }
    // The controller saw something else, and drove differently.
    assert!(ideal_run
        .steps
        .iter()
        .zip(&noisy.steps)
        .any(|(a, b)| (a.ego_v_mps - b.ego_v_mps).abs() > 1e-3));
    let s = summarize(&cfg, plant, &sc, &noisy);
    assert_eq!(s.collisions, 0);
    assert_eq!(s.red_crossings, 0);
    assert!(s.r_soc_pct.is_finite());
}
