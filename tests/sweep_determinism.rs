//! Sweeps are deterministic — independent of the thread count,
//! and shards merge into exactly the unsharded table.

use ecodrive::config::VehicleConfig;
use ecodrive::mpc::noise::NoiseConfig;
use ecodrive::scenario::Scenario;
use ecodrive::study::sweep::{
    merge, read_dir, run_specs, write_dir, Cell, Grid, Manifest, Shard, SweepOptions, SweepRun,
    Table, MANIFEST_FORMAT,
};
use ecodrive::Car;
use std::collections::BTreeMap;
use std::sync::Arc;

fn scenario() -> Scenario {
    let t: Vec<f64> = (0..=45).map(f64::from).collect();
    let v: Vec<f64> = t
        .iter()
        .map(|&t| match t as i64 {
            0..=12 => 12.0,
            13..=18 => 12.0 - 2.0 * (t - 12.0),
            19..=26 => 0.0,
            _ => (1.5 * (t - 26.0)).min(13.0),
        })
        .collect();
    Scenario::from_speed_trace("sweep-test", &t, &v).unwrap()
}

fn grid() -> Grid {
    Grid {
        scenarios: vec!["sweep-test".into()],
        noise: vec![
            NoiseConfig {
                sigma_mps2: 0.75,
                mu_mps2: 0.0,
                phase_s: 0.0,
            },
            NoiseConfig {
                sigma_mps2: 0.5,
                mu_mps2: 0.25,
                phase_s: 3.0,
            },
        ],
        seeds: 2,
        master_seed: 3,
        ambient_temperature_c: Vec::new(),
    }
}

fn manifest(g: &Grid, shard: Shard, t: &Table) -> Manifest {
    Manifest {
        format: MANIFEST_FORMAT.into(),
        grid: g.clone(),
        shard,
        deterministic: true,
        columns: t.columns.clone(),
        types: t.types.clone(),
        run_indices: g.shard(shard).iter().map(|s| s.index).collect(),
        wall_s: 0.0,
        threads: 1,
    }
}

/// The Parquet file holds the table: same columns, rows and values.
fn check_parquet(path: &std::path::Path, t: &Table) {
    use arrow_array::{Array, Float64Array, StringArray, UInt64Array};
    use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
    let f = std::fs::File::open(path).unwrap();
    let reader = ParquetRecordBatchReaderBuilder::try_new(f)
        .unwrap()
        .build()
        .unwrap();
    let batches: Vec<_> = reader.map(Result::unwrap).collect();
    let rows: usize = batches.iter().map(|b| b.num_rows()).sum();
    assert_eq!(rows, t.rows.len());
    let b = &batches[0];
    let names: Vec<String> = b
        .schema()
        .fields()
        .iter()
        .map(|f| f.name().clone())
        .collect();
    assert_eq!(names, t.columns);
    let seed = b
        .column(b.schema().index_of("seed").unwrap())
        .as_any()
        .downcast_ref::<UInt64Array>()
        .unwrap()
        .clone();
    let r_soc = b
        .column(b.schema().index_of("r_soc_pct").unwrap())
        .as_any()
        .downcast_ref::<Float64Array>()
        .unwrap()
        .clone();
    let noise = b
        .column(b.schema().index_of("noise").unwrap())
        .as_any()
        .downcast_ref::<StringArray>()
        .unwrap()
        .clone();
    let (si, ri, ni) = (
        t.col("seed").unwrap(),
        t.col("r_soc_pct").unwrap(),
        t.col("noise").unwrap(),
    );
    for (k, row) in t.rows.iter().enumerate().take(b.num_rows()) {
        assert_eq!(row[si], Cell::U(seed.value(k)));
        assert_eq!(row[ri].as_f64(), r_soc.value(k));
        assert_eq!(row[ni].to_text(), noise.value(k));
        assert!(!seed.is_null(k));
    }
}

#[test]
fn grid_shards_partition_the_runs_and_keep_their_seeds() {
    let mut g = grid();
    g.seeds = 7;
    g.scenarios.push("analog-101".into());
    let all = g.runs();
    assert_eq!(all.len(), g.len());
    assert_eq!(all.len(), 28);
    for n in 1..=5 {
        let mut seen = Vec::new();
        for i in 1..=n {
            let part = g.shard(Shard { index: i, count: n });
            for r in part {
                assert_eq!(r, all[r.index], "a run keeps its spec and seed in a shard");
                seen.push(r.index);
            }
        }
        seen.sort_unstable();
        assert_eq!(seen, (0..all.len()).collect::<Vec<_>>(), "N = {n}");
    }
    let mut seeds: Vec<u64> = all.iter().map(|r| r.seed).collect();
    seeds.sort_unstable();
    seeds.dedup();
    assert_eq!(seeds.len(), all.len(), "distinct seeds");
    // The ideal configuration draws nothing: one run per scenario.
    g.noise.push(NoiseConfig::IDEAL);
    assert_eq!(g.len(), 30);
    assert_eq!(g.runs().len(), 30);
    assert_eq!(Shard::parse("2/4").unwrap(), Shard { index: 2, count: 4 });
    for bad in ["0/4", "5/4", "1/0", "x/2", "3"] {
        assert!(Shard::parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn grid_files_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("grid.toml");
    std::fs::write(
        &p,
        "scenarios = [\"analog-11084\"]\nseeds = 3\nmaster_seed = 9\n\
         [[noise]]\nsigma = 0.75\n[[noise]]\nphase_s = 3.0\n[[noise]]\nsigma = 0.5\nmu = 0.25\nphase = 1.0\n",
    )
    .unwrap();
    let g = Grid::from_file(&p).unwrap();
    assert_eq!(g.len(), 9);
    assert_eq!(g.noise[2].mu_mps2, 0.25);
    assert_eq!(g.noise[2].phase_s, 1.0);
    std::fs::write(
        &p,
        "scenarios = [\"a\"]\nseeds = 3\n[[noise]]\nsigmaa = 1\n",
    )
    .unwrap();
    let e = Grid::from_file(&p).unwrap_err().to_string();
    assert!(e.contains("sigmaa"), "{e}");
    std::fs::write(
        &p,
        "scenarios = [\"a\"]\nseeds = 3\n[[noise]]\nsigma = -1\n",
    )
    .unwrap();
    let e = Grid::from_file(&p).unwrap_err().to_string();
    assert!(e.contains("noise[0]") && e.contains("sigma_mps2"), "{e}");
    std::fs::write(&p, "scenarios = []\nseeds = 3\n[[noise]]\nsigma = 1\n").unwrap();
    assert!(Grid::from_file(&p)
        .unwrap_err()
        .to_string()
        .contains("scenarios"));
}

#[test]
fn results_do_not_depend_on_threads_or_shards() {
    let cfg = VehicleConfig::builtin().unwrap();
    let car = Car::new(cfg.clone()).unwrap();
    let mut scenarios = BTreeMap::new();
    scenarios.insert("sweep-test".to_string(), Arc::new(scenario()));
    let g = grid();
    let opts = SweepOptions::default();
    let go = |threads: usize, shard: Shard| -> Vec<SweepRun> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let specs = g.shard(shard);
        pool.install(|| run_specs(&car, &scenarios, &specs, &opts, &|_| {}))
    };
    let one = Table::from_runs(&go(1, Shard::ALL));
    let two = Table::from_runs(&go(2, Shard::ALL));
    assert_eq!(one.rows.len(), 4);
    assert_eq!(one.without_timing(), two.without_timing());
    // The runs really differ from each other (the noise acts).
    let r = one.f64s("r_soc_pct");
    assert!(r.windows(2).any(|w| w[0] != w[1]), "{r:?}");
    assert!(one.f64s("collisions").iter().all(|&c| c == 0.0));

    // Shards 1/2 and 2/2, written to disk and merged.
    let dir = tempfile::tempdir().unwrap();
    let mut parts = Vec::new();
    for i in [2, 1] {
        let shard = Shard { index: i, count: 2 };
        let t = Table::from_runs(&go(2, shard));
        let d = dir.path().join(format!("shard-{i}"));
        write_dir(&d, &t, &manifest(&g, shard, &t)).unwrap();
        if cfg!(feature = "parquet") {
            check_parquet(&d.join("sweep.parquet"), &t);
        } else {
            assert!(!d.join("sweep.parquet").exists());
        }
        parts.push(read_dir(&d).unwrap());
    }
    let (m, merged) = merge(&parts).unwrap();
    assert_eq!(m.shard, Shard::ALL);
    assert_eq!(merged.without_timing(), one.without_timing());
    // The merged CSV text equals the unsharded one outside the timing columns.
    let full = dir.path().join("full");
    write_dir(
        &full,
        &one.without_timing(),
        &manifest(&g, Shard::ALL, &one.without_timing()),
    )
    .unwrap();
    let mdir = dir.path().join("merged");
    let mt = merged.without_timing();
    write_dir(&mdir, &mt, &manifest(&g, Shard::ALL, &mt)).unwrap();
    assert_eq!(
        std::fs::read_to_string(full.join("sweep.csv")).unwrap(),
        std::fs::read_to_string(mdir.join("sweep.csv")).unwrap()
    );
    // A missing shard or a duplicate is an error.
    assert!(merge(&parts[..1])
        .unwrap_err()
        .to_string()
        .contains("missing"));
    let dup = vec![parts[0].clone(), parts[0].clone(), parts[1].clone()];
    assert!(merge(&dup).unwrap_err().to_string().contains("twice"));
}
