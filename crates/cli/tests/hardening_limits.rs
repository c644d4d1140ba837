//! Sizes that would panic or abort on allocation are refused with a named
//! limit before anything is allocated (issue #15, "panics and aborts").

mod common;
use common::{fails_with, repo, tmp};

#[test]
fn ocp_bench_horizon_below_shift_is_a_usage_error() {
    let d = tmp();
    let inst = repo("data/ocp_instances/cruise_12.json");
    fails_with(
        d.path(),
        &["ocp", "bench", &inst, "--n", "5", "--updates", "2"],
        2,
        &["`shift` = 10 > `n` = 5"],
    );
    fails_with(
        d.path(),
        &["ocp", "bench", &inst, "--n", "0", "--updates", "2"],
        2,
        &["`n` = 0"],
    );
    fails_with(
        d.path(),
        &["ocp", "bench", &inst, "--shift", "0", "--updates", "2"],
        2,
        &["`shift` = 0"],
    );
    fails_with(
        d.path(),
        &["ocp", "bench", &inst, "--updates", "100000000000000"],
        2,
        &["MAX_BENCH_STEPS"],
    );
    fails_with(
        d.path(),
        &["ocp", "bench", &inst, "--n", "1000000", "--shift", "1"],
        2,
        &["MAX_HORIZON_STEPS"],
    );
}

#[test]
fn speed_trace_spanning_a_billion_seconds_is_refused() {
    let d = tmp();
    std::fs::write(d.path().join("big.csv"), "time_s,speed_mps\n0,1\n1e9,2\n").unwrap();
    fails_with(
        d.path(),
        &["baseline", "--cycle", "big.csv"],
        2,
        &["MAX_TRACE_SAMPLES", "time_s"],
    );
}

#[test]
fn one_run_shard_of_a_huge_grid_runs_and_a_huge_shard_is_refused() {
    let d = tmp();
    std::fs::write(
        d.path().join("g.toml"),
        "scenarios = [\"udds\"]\nseeds = 1000000000000\n[[noise]]\nsigma_mps2 = 0.0\nmu_mps2 = 0.0\nphase_s = 0.0\n",
    )
    .unwrap();
    // The ideal configuration runs once: one run for the whole grid, and the
    // grid's size never depends on listing 10^12 seeds.
    let o = common::ecodrive_in(
        d.path(),
        &["sweep", "--grid", "g.toml", "--out", "a", "--quiet"],
    );
    assert!(o.status.success(), "{}", common::stderr(&o));
    std::fs::write(
        d.path().join("g.toml"),
        "scenarios = [\"udds\"]\nseeds = 1000000000000\n[[noise]]\nsigma_mps2 = 0.5\nmu_mps2 = 0.0\nphase_s = 0.0\n",
    )
    .unwrap();
    fails_with(
        d.path(),
        &["sweep", "--grid", "g.toml", "--out", "b", "--quiet"],
        2,
        &["MAX_SHARD_RUNS", "seeds"],
    );
    // A one-run shard of the 10^12-run grid: listed without listing the grid.
    let g = ecodrive::study::sweep::Grid {
        scenarios: vec!["udds".into()],
        noise: vec![ecodrive::mpc::noise::NoiseConfig {
            sigma_mps2: 0.5,
            mu_mps2: 0.0,
            phase_s: 0.0,
        }],
        seeds: 1_000_000_000_000,
        master_seed: 0,
        ambient_temperature_c: Vec::new(),
    };
    g.validate().unwrap();
    let shard = ecodrive::study::sweep::Shard {
        index: 7,
        count: 1_000_000_000_000,
    };
    let runs = g.shard_checked(shard).unwrap();
    assert_eq!(runs.len(), 1);
    assert_eq!(runs[0].index, 6);
    assert_eq!(runs[0].seed_index, 6);
}

#[test]
fn grid_size_overflow_is_refused() {
    let g = ecodrive::study::sweep::Grid {
        scenarios: vec!["a".into(), "b".into(), "c".into()],
        noise: vec![ecodrive::mpc::noise::NoiseConfig {
            sigma_mps2: 0.5,
            mu_mps2: 0.0,
            phase_s: 0.0,
        }],
        seeds: usize::MAX / 2,
        master_seed: 0,
        ambient_temperature_c: Vec::new(),
    };
    let e = g.validate().unwrap_err().to_string();
    assert!(e.contains("seeds"), "{e}");
}

#[test]
fn lazy_run_listing_matches_the_full_listing() {
    use ecodrive::mpc::noise::NoiseConfig;
    let c = |s: f64, p: f64| NoiseConfig {
        sigma_mps2: s,
        mu_mps2: 0.0,
        phase_s: p,
    };
    let g = ecodrive::study::sweep::Grid {
        scenarios: vec!["a".into(), "b".into()],
        noise: vec![c(0.5, 0.0), NoiseConfig::IDEAL, c(0.0, 3.0)],
        seeds: 3,
        master_seed: 9,
        ambient_temperature_c: Vec::new(),
    };
    let all = g.runs();
    assert_eq!(all.len(), 14);
    for (i, r) in all.iter().enumerate() {
        assert_eq!(r.index, i);
        assert_eq!(g.spec(i).as_ref(), Some(r));
    }
    assert_eq!(all[3].noise, NoiseConfig::IDEAL);
    assert_eq!(all[4].seed_index, 0);
    assert_eq!(all[7].scenario, "b");
    assert!(g.spec(14).is_none());
    for count in 1..6 {
        for index in 1..=count {
            let s = ecodrive::study::sweep::Shard { index, count };
            assert_eq!(g.shard(s).len(), g.shard_len(s));
        }
    }
}

#[test]
fn huge_horizons_are_refused() {
    let d = tmp();
    std::fs::write(d.path().join("h.toml"), "[controller]\nhorizon_s = 1e6\n").unwrap();
    fails_with(
        d.path(),
        &["run", "--vehicle", "h.toml", "--out", "o"],
        2,
        &["controller.horizon_s", "MAX_HORIZON_STEPS", "h.toml"],
    );
    let text = std::fs::read_to_string(repo("data/ocp_instances/cruise_12.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["horizon"]["n"] = serde_json::json!(1_000_000);
    std::fs::write(d.path().join("big.json"), v.to_string()).unwrap();
    fails_with(
        d.path(),
        &["ocp", "solve", "big.json"],
        2,
        &["horizon.n", "MAX_HORIZON_STEPS"],
    );
}

#[test]
fn huge_surrogate_sample_counts_are_refused() {
    let d = tmp();
    std::fs::write(
        d.path().join("s.toml"),
        "[surrogate]\nsamples_speed = 1000000000000\n",
    )
    .unwrap();
    fails_with(
        d.path(),
        &["config", "--vehicle", "s.toml"],
        2,
        &["surrogate.samples_speed"],
    );
}
