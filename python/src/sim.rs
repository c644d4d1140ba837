//! `ecodrive.simulate` and `ecodrive.SimResult`: one closed-loop run, as
//! `ecodrive run` does it.

use crate::columns::{self, Columns};
use crate::convert::{from_value, to_py, to_value, Loc};
use crate::errors::{detached, guard, IntoPy};
use crate::scenario::scenario_arg;
use crate::vehicle::PyVehicle;
use ecodrive::mpc::noise::{predictor, NoiseConfig};
use ecodrive::sim::metrics::{summarize, Summary};
use ecodrive::sim::{ClosedLoop, SimOptions, SimResult, SplitMode};
use pyo3::exceptions::{PyImportError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The result of :func:`simulate`.
///
/// ``summary`` has the keys of the ``summary.json`` of ``ecodrive run``;
/// ``timeseries``, ``updates`` and ``crossings`` are dicts of numpy arrays
/// whose keys are the columns of ``timeseries.csv``, ``updates.csv`` and
/// ``crossings.csv``.
#[pyclass(module = "ecodrive", name = "SimResult", frozen)]
pub struct PySimResult {
    summary: Summary,
    timeseries: Columns,
    updates: Columns,
    crossings: Columns,
    exported: Vec<(usize, String, ecodrive::ocp::OcpInstance)>,
    extrapolated: Vec<(String, f64, f64)>,
}

impl PySimResult {
    /// Collect the result of a run.
    pub fn new(summary: Summary, res: SimResult) -> PyResult<Self> {
        let cols = |r: Result<Columns, String>| r.map_err(PyValueError::new_err);
        Ok(Self {
            summary,
            timeseries: cols(columns::from_records(&res.steps))?,
            updates: cols(columns::from_records(&res.updates))?,
            crossings: cols(columns::from_records(&res.crossings))?,
            exported: res.exported,
            extrapolated: res.extrapolated_signals,
        })
    }
}

#[pymethods]
impl PySimResult {
    /// The run's metrics: a dict with the keys of ``summary.json`` (R_SOC,
    /// energies, split ablation, safety, comfort, solver statistics).
    /// Non-finite values are floats here (``summary.json`` writes them as
    /// ``null``).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.summary)
    }

    /// One entry per plant step: dict of numpy arrays, the columns of
    /// ``timeseries.csv`` (``t_s``, ``ego_d_m``, ``ego_v_mps``, …, ``safety``
    /// bool, ``source`` str).
    #[getter]
    fn timeseries<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        columns::to_dict(py, &self.timeseries)
    }

    /// One entry per MPC update: the columns of ``updates.csv``.
    #[getter]
    fn updates<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        columns::to_dict(py, &self.updates)
    }

    /// One entry per stop-line crossing of the ego: the columns of
    /// ``crossings.csv`` (``signal``, ``t_s``, ``state``).
    #[getter]
    fn crossings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        columns::to_dict(py, &self.crossings)
    }

    /// The OCP instances kept with ``export_ocp=[...]``: a list of
    /// ``(update index, candidate label, instance dict)``; each instance is
    /// an ``ecodrive-ocp/1`` document that :func:`solve_ocp` accepts.
    #[getter]
    fn exported_ocp<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let l = PyList::empty(py);
        for (k, label, inst) in &self.exported {
            l.append((k, label, to_py(py, inst)?))?;
        }
        Ok(l)
    }

    /// Signals whose recorded timeline the run outlived (extended by
    /// repeating their last cycle): list of ``(id, recorded end s, cycle s)``.
    #[getter]
    fn extrapolated_signals(&self) -> Vec<(String, f64, f64)> {
        self.extrapolated.clone()
    }

    /// The time series as a ``pandas.DataFrame`` (needs pandas).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pd = py.import("pandas").map_err(|_| {
            PyImportError::new_err("SimResult.to_pandas() needs pandas: pip install pandas")
        })?;
        pd.call_method1("DataFrame", (self.timeseries(py)?,))
    }

    fn __repr__(&self) -> String {
        let s = &self.summary;
        format!(
            "SimResult(scenario={:?}, r_soc_pct={:.2}, ego_wh_per_km={:.1}, collisions={}, red_crossings={}, steps={}, updates={})",
            s.scenario,
            s.r_soc_pct,
            s.ego_wh_per_km,
            s.collisions,
            s.red_crossings,
            self.timeseries.first().map_or(0, |(_, c)| c.len()),
            s.updates
        )
    }
}

/// A noise argument: `None`, or a dict with `sigma_mps2`, `mu_mps2`,
/// `phase_s` (aliases `sigma`, `mu`, `phase`; missing keys are 0).
pub fn noise_arg(noise: Option<&Bound<'_, PyAny>>) -> PyResult<NoiseConfig> {
    let Some(n) = noise.filter(|n| !n.is_none()) else {
        return Ok(NoiseConfig::IDEAL);
    };
    let cfg: NoiseConfig = from_value(to_value(n, &Loc::Root)?, "noise")?;
    cfg.validate().py_err_ctx("noise")?;
    Ok(cfg)
}

/// Run the closed loop: the MPC drives the car behind the scenario's lead
/// vehicle, as ``ecodrive run`` does (SPEC §6–7).
///
/// Args:
///     vehicle: a :class:`Vehicle` (``None``: the defaults).
///     scenario: a :class:`Scenario`, a built-in name or a file path.
///     noise: the V2X prediction noise (SPEC §8): ``None`` for ideal
///         predictions, or a dict ``{"sigma_mps2": σ, "mu_mps2": μ,
///         "phase_s": P_s}`` (missing keys 0).
///     seed: the run's seed for the noise draws (the ``seed`` column of a
///         :func:`sweep` table reproduces that row with
///         ``deterministic=True``).
///     planned_split: apply the OCP's planned torque split instead of
///         re-splitting the planned total torque on the plant maps
///         (``--planned-split``).
///     safety: the safety layer on (``--no-safety`` turns it off).
///     deterministic: remove the solver's wall-time budgets so the result
///         does not depend on machine load (as sweeps do; ``ecodrive run``
///         keeps them).
///     export_ocp: update indices whose OCP instances (all candidates) to
///         keep in :attr:`SimResult.exported_ocp` (``--export-ocp``).
///
/// The GIL is released during the run; runs in several threads proceed in
/// parallel.
#[pyfunction]
#[pyo3(signature = (vehicle=None, scenario=None, noise=None, seed=0, *, planned_split=false, safety=true, deterministic=false, export_ocp=None))]
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyVehicle>>,
    scenario: Option<&Bound<'_, PyAny>>,
    noise: Option<&Bound<'_, PyAny>>,
    seed: u64,
    planned_split: bool,
    safety: bool,
    deterministic: bool,
    export_ocp: Option<Vec<usize>>,
) -> PyResult<PySimResult> {
    guard(|| {
        let v = PyVehicle::or_default(vehicle.map(|v| v.get()))?;
        let sc = match scenario.filter(|s| !s.is_none()) {
            Some(s) => scenario_arg(s)?,
            None => {
                crate::scenario::PyScenario::new(ecodrive::scenario::load("analog-11084").py_err()?)
            }
        };
        let noise = noise_arg(noise)?;
        let car = &v.car;
        let cfg = car.config();
        let mut opts = SimOptions {
            split: if planned_split {
                SplitMode::Planned
            } else {
                SplitMode::Resplit
            },
            safety,
            export_updates: export_ocp.unwrap_or_default(),
            ..SimOptions::default()
        };
        if deterministic {
            opts.mpc.solve.max_time_s = f64::INFINITY;
            opts.mpc.solve.ipm.max_time_s = f64::INFINITY;
        }
        if noise != NoiseConfig::IDEAL {
            opts.predictor = Some(predictor(
                noise,
                seed,
                cfg.horizon_steps(),
                cfg.controller.dt_s,
            ));
        }
        let (summary, res) = detached(py, || {
            let res = ClosedLoop::new(car, &sc.sc, opts).run();
            (summarize(cfg, car.plant(), &sc.sc, &res), res)
        })?;
        PySimResult::new(summary, res)
    })
}
