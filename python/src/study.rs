//! `ecodrive.baseline` and the Rust half of `ecodrive.sweep`.

use crate::columns::{Col, Columns};
use crate::convert::{f64_vec, from_value, to_py, to_value, Loc};
use crate::errors::{detached, guard, IntoPy};
use crate::vehicle::PyVehicle;
use ecodrive::baseline::baseline_report;
use ecodrive::cycles::SpeedTrace;
use ecodrive::study::sweep::{run_specs, Cell, Grid, Shard, SweepOptions, Table};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// A speed trace from `(time_s, speed_mps)` arrays, checked by the rules
/// of a drive-cycle file (finite, speeds ≥ 0, strictly increasing times at
/// a constant step, at least 2 samples).
fn trace_from_arrays(name: &str, t: Vec<f64>, v: Vec<f64>) -> PyResult<SpeedTrace> {
    let bad = |i: usize, field: &str, msg: String| {
        PyValueError::new_err(format!(
            "invalid speed trace {name}: sample {i}, field `{field}`: {msg}"
        ))
    };
    if t.len() != v.len() {
        return Err(PyValueError::new_err(format!(
            "invalid speed trace {name}: {} times but {} speeds",
            t.len(),
            v.len()
        )));
    }
    if t.len() < 2 {
        return Err(PyValueError::new_err(format!(
            "invalid speed trace {name}: fewer than 2 samples"
        )));
    }
    for i in 0..t.len() {
        if !t[i].is_finite() {
            return Err(bad(
                i,
                "time_s",
                format!("{}, expected a finite number", t[i]),
            ));
        }
        if !v[i].is_finite() {
            return Err(bad(
                i,
                "speed_mps",
                format!("{}, expected a finite number", v[i]),
            ));
        }
        if v[i] < 0.0 {
            return Err(bad(
                i,
                "speed_mps",
                format!("{}, expected a speed ≥ 0", v[i]),
            ));
        }
        if i > 0 && t[i] <= t[i - 1] {
            return Err(bad(
                i,
                "time_s",
                format!(
                    "{} after {}, expected strictly increasing times",
                    t[i],
                    t[i - 1]
                ),
            ));
        }
    }
    let dt = t[1] - t[0];
    for i in 1..t.len() {
        if ((t[i] - t[i - 1]) - dt).abs() > 1e-6 * dt.max(1.0) {
            return Err(bad(i, "time_s", format!("breaks the constant step {dt} s")));
        }
    }
    let t0 = t[0];
    Ok(SpeedTrace {
        name: name.to_string(),
        time_s: t.iter().map(|x| x - t0).collect(),
        speed_mps: v,
    })
}

/// Energy of a speed trace driven by the car itself, with the 1:1 split
/// rule and with the instantaneous optimal split (``ecodrive baseline``).
///
/// Args:
///     cycle_or_arrays: ``"udds"``, ``"hwfet"``, ``"us06"``, a CSV file
///         with columns ``time_s,speed_mps``, a ``(time_s, speed_mps)``
///         pair of arrays (s, m/s; constant step), or a dict with those
///         keys.
///     vehicle: a :class:`Vehicle` (``None``: the defaults).
///     name: the trace's name for arrays.
///
/// Returns the dict that ``ecodrive baseline --json`` prints: ``cycle``,
/// ``distance_km``, ``duration_s``, ``rule`` and ``optimal_split`` (each
/// with ``kwh``, ``wh_per_km``, ``final_soc``, ``regen_share``, …) and
/// ``optimal_split_saving_pct``. The trace is resampled to the preset's
/// plant step first, as the CLI does.
#[pyfunction]
#[pyo3(signature = (cycle_or_arrays, vehicle=None, *, name="arrays"))]
pub fn baseline<'py>(
    py: Python<'py>,
    cycle_or_arrays: &Bound<'py, PyAny>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
    name: &str,
) -> PyResult<Bound<'py, PyAny>> {
    guard(|| {
        let v = PyVehicle::or_default(vehicle.map(|v| v.get()))?;
        let trace = if let Ok(d) = cycle_or_arrays.cast::<PyDict>() {
            let get = |k: &str| -> PyResult<Vec<f64>> {
                match d.get_item(k)? {
                    Some(x) => f64_vec(&x, k),
                    None => Err(PyValueError::new_err(format!(
                        "cycle_or_arrays: a dict needs the keys \"time_s\" and \"speed_mps\" (missing `{k}`)"
                    ))),
                }
            };
            trace_from_arrays(name, get("time_s")?, get("speed_mps")?)?
        } else if let Ok(t) = cycle_or_arrays.cast::<PyTuple>() {
            if t.len() != 2 {
                return Err(PyValueError::new_err(format!(
                    "cycle_or_arrays: expected a (time_s, speed_mps) pair, found a tuple of {}",
                    t.len()
                )));
            }
            trace_from_arrays(
                name,
                f64_vec(&t.get_item(0)?, "time_s")?,
                f64_vec(&t.get_item(1)?, "speed_mps")?,
            )?
        } else if let Ok(p) = cycle_or_arrays.extract::<PathBuf>() {
            SpeedTrace::load(&p.to_string_lossy()).py_err()?
        } else {
            return Err(PyTypeError::new_err(
                "cycle_or_arrays: expected a cycle name, a CSV path, a (time_s, speed_mps) pair or a dict",
            ));
        };
        let car = &v.car;
        let trace = trace
            .resample(car.config().simulation.plant_dt_s)
            .py_err()?;
        let r = detached(py, || {
            baseline_report(
                car.plant(),
                &trace.name,
                &trace.speed_mps,
                trace.dt_s(),
                car.config().simulation.soc0,
            )
        })?;
        to_py(py, &r)
    })
}

fn table_columns(t: &Table) -> Columns {
    let mut cols: Columns = t
        .columns
        .iter()
        .zip(&t.types)
        .map(|(name, ty)| {
            use ecodrive::study::sweep::ColumnType as T;
            let c = match ty {
                T::U64 => Col::U64(Vec::new()),
                T::I64 => Col::I64(Vec::new()),
                T::F64 => Col::F64(Vec::new()),
                T::Bool => Col::Bool(Vec::new()),
                T::Str => Col::Str(Vec::new()),
            };
            (name.clone(), c)
        })
        .collect();
    for row in &t.rows {
        for ((_, col), cell) in cols.iter_mut().zip(row) {
            match (col, cell) {
                (Col::U64(v), Cell::U(x)) => v.push(*x),
                (Col::I64(v), Cell::I(x)) => v.push(*x),
                (Col::F64(v), c) => v.push(c.as_f64()),
                (Col::Bool(v), Cell::B(x)) => v.push(*x),
                (Col::Str(v), c) => v.push(c.to_text()),
                (Col::U64(v), c) => v.push(c.as_f64() as u64),
                (Col::I64(v), c) => v.push(c.as_f64() as i64),
                (Col::Bool(v), c) => v.push(c.as_f64() != 0.0),
            }
        }
    }
    cols
}

/// The grid argument: a dict of the grid's fields or a TOML file path.
fn grid_arg(grid: &Bound<'_, PyAny>) -> PyResult<Grid> {
    if let Ok(d) = grid.cast::<PyDict>() {
        let g: Grid = from_value(to_value(d, &Loc::Root)?, "grid")?;
        g.validate().py_err()?;
        return Ok(g);
    }
    let p: PathBuf = grid.extract().map_err(|_| {
        PyTypeError::new_err("grid: expected a dict or the path of a grid TOML file")
    })?;
    Grid::from_file(&p).py_err_ctx(&format!("reading grid {}", p.display()))
}

fn shard_arg(shard: Option<&Bound<'_, PyAny>>) -> PyResult<Shard> {
    let Some(s) = shard.filter(|s| !s.is_none()) else {
        return Ok(Shard::ALL);
    };
    if let Ok(text) = s.extract::<String>() {
        return Shard::parse(&text).py_err();
    }
    if let Ok((i, n)) = s.extract::<(usize, usize)>() {
        return Shard::parse(&format!("{i}/{n}")).py_err();
    }
    Err(PyTypeError::new_err(
        "shard: expected \"I/N\" or an (I, N) pair (1-based)",
    ))
}

/// The Rust half of `ecodrive.sweep`: runs the grid and returns the table
/// as a dict of numpy arrays (column order of `sweep.csv`).
#[pyfunction]
#[pyo3(signature = (grid, vehicle=None, *, shard=None, threads=None, deterministic=true, planned_split=false, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn _sweep<'py>(
    py: Python<'py>,
    grid: &Bound<'py, PyAny>,
    vehicle: Option<&Bound<'py, PyVehicle>>,
    shard: Option<&Bound<'py, PyAny>>,
    threads: Option<usize>,
    deterministic: bool,
    planned_split: bool,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    guard(|| {
        let v = PyVehicle::or_default(vehicle.map(|v| v.get()))?;
        let grid = grid_arg(grid)?;
        let shard = shard_arg(shard)?;
        let mut scenarios = BTreeMap::new();
        for name in &grid.scenarios {
            let sc =
                ecodrive::scenario::load(name).py_err_ctx(&format!("loading scenario `{name}`"))?;
            scenarios.insert(name.clone(), Arc::new(sc));
        }
        let specs = grid.shard(shard);
        let total = specs.len();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.unwrap_or(0))
            .build()
            .map_err(|e| PyValueError::new_err(format!("threads: {e}")))?;
        let opts = SweepOptions {
            sim: ecodrive::sim::SimOptions {
                split: if planned_split {
                    ecodrive::sim::SplitMode::Planned
                } else {
                    ecodrive::sim::SplitMode::Resplit
                },
                ..ecodrive::sim::SimOptions::default()
            },
            deterministic,
        };
        let done = AtomicUsize::new(0);
        let cb_error: Mutex<Option<PyErr>> = Mutex::new(None);
        let car = &v.car;
        let runs = detached(py, || {
            pool.install(|| {
                run_specs(car, &scenarios, &specs, &opts, &|_r| {
                    let k = done.fetch_add(1, Ordering::SeqCst) + 1;
                    if let Some(cb) = &progress {
                        Python::attach(|py| {
                            if let Err(e) = cb.call1(py, (k, total)) {
                                if let Ok(mut slot) = cb_error.lock() {
                                    slot.get_or_insert(e);
                                }
                            }
                        });
                    }
                })
            })
        })?;
        if let Some(e) = cb_error.into_inner().ok().flatten() {
            return Err(e);
        }
        let table = Table::from_runs(&runs);
        crate::columns::to_dict(py, &table_columns(&table))
    })
}
