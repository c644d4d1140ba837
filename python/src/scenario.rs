//! `ecodrive.Scenario`: a lead vehicle's trajectory along a route with its
//! signals, speed limit and grade.

use crate::convert::{arr1, f64_vec, from_value, to_py, to_value, Loc};
use crate::errors::{guard, IntoPy};
use ecodrive::scenario::{
    self, sumo, LeadSample, Metadata, RoutePiece, RouteProfile, Scenario, ScenarioError, Signal,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::Arc;

/// A traffic scenario: the connected lead vehicle's trajectory (evenly
/// spaced in time from t = 0), the signals on its route with their
/// timelines, the speed limit and the grade along the route (SI units:
/// s, m, m/s, m/s², rad).
///
/// Create one with :meth:`Scenario.builtin`, :meth:`Scenario.load`,
/// :meth:`Scenario.from_arrays` or :meth:`Scenario.import_sumo`. Every
/// constructor validates (``ValueError`` naming the element and field).
/// Scenarios are immutable and may be shared between threads.
#[pyclass(module = "ecodrive", name = "Scenario", frozen)]
#[derive(Clone)]
pub struct PyScenario {
    pub sc: Arc<Scenario>,
}

impl PyScenario {
    pub fn new(sc: Scenario) -> Self {
        Self { sc: Arc::new(sc) }
    }
}

fn unknown(name: &str) -> ScenarioError {
    ScenarioError::Unknown {
        name: name.to_string(),
        available: scenario::builtin_names().join(", "),
    }
}

/// A route profile argument: a number (constant), a dict
/// `{"from_m": [...], "value": [...]}`, or a sequence of `(from_m, value)`
/// pairs.
pub fn profile(obj: Option<&Bound<'_, PyAny>>, what: &str, default: f64) -> PyResult<RouteProfile> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(RouteProfile::constant(default));
    };
    if let Ok(x) = obj.extract::<f64>() {
        return Ok(RouteProfile::constant(x));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let get = |k: &str| -> PyResult<Vec<f64>> {
            match d.get_item(k)? {
                Some(v) => f64_vec(&v, &format!("{what}[{k:?}]")),
                None => Err(PyValueError::new_err(format!(
                    "{what}: a dict needs the keys \"from_m\" and \"value\""
                ))),
            }
        };
        let (from, value) = (get("from_m")?, get("value")?);
        if from.len() != value.len() {
            return Err(PyValueError::new_err(format!(
                "{what}: \"from_m\" has {} values, \"value\" {}",
                from.len(),
                value.len()
            )));
        }
        return Ok(RouteProfile {
            pieces: from
                .into_iter()
                .zip(value)
                .map(|(from_m, value)| RoutePiece { from_m, value })
                .collect(),
        });
    }
    let pieces: Vec<RoutePiece> = from_value(to_value(obj, &Loc::Root)?, what)?;
    Ok(RouteProfile { pieces })
}

/// Check route profiles by the scenario format's rules (`from_m` finite
/// and strictly increasing, speed limits > 0, |grade| ≤ 0.3 rad).
pub fn check_profiles(speed_limit: &RouteProfile, grade: &RouteProfile) -> PyResult<()> {
    let at = |t| LeadSample {
        t,
        d: 0.0,
        v: 0.0,
        a: 0.0,
    };
    let sc = Scenario {
        name: String::new(),
        description: String::new(),
        reference_analog: None,
        metadata: Metadata::default(),
        lead: vec![at(0.0), at(0.1)],
        lead_length_m: 4.8,
        signals: Vec::new(),
        speed_limit: speed_limit.clone(),
        grade: grade.clone(),
    };
    sc.validate("road").py_err()
}

fn profile_dict<'py>(py: Python<'py>, p: &RouteProfile) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(
        "from_m",
        arr1(py, p.pieces.iter().map(|p| p.from_m).collect()),
    )?;
    d.set_item(
        "value",
        arr1(py, p.pieces.iter().map(|p| p.value).collect()),
    )?;
    Ok(d)
}

#[pymethods]
impl PyScenario {
    /// A built-in scenario by name (see :meth:`list_builtin`): the shipped
    /// SUMO corridor set (``analog-101``, ``corridor-lead00``, …) and the
    /// EPA cycles ``udds``, ``hwfet``, ``us06`` as signal-free leads.
    ///
    /// Raises ``ValueError`` for an unknown name.
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Self> {
        guard(|| match scenario::builtin(name) {
            Some(r) => Ok(Self::new(r.py_err()?)),
            None => Err(unknown(name)).py_err(),
        })
    }

    /// Names of the built-in scenarios (reference analogs first, then the
    /// corridor leads, then the drive cycles).
    #[staticmethod]
    fn list_builtin() -> Vec<&'static str> {
        scenario::builtin_names()
    }

    /// A scenario file (``ecodrive-scenario/1`` JSON, optionally gzip'd) or
    /// a built-in name, as ``ecodrive run --scenario`` takes it.
    ///
    /// Raises ``OSError`` when the file cannot be read and ``ValueError``
    /// when it is invalid (the message names the file, element and field).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        guard(|| {
            let s = path.to_string_lossy().into_owned();
            Ok(Self::new(scenario::load(&s).py_err()?))
        })
    }

    /// A scenario from ``ecodrive-scenario/1`` JSON text; ``name`` names
    /// the source in error messages.
    #[staticmethod]
    #[pyo3(signature = (text, name = "<JSON text>"))]
    fn from_json(text: &str, name: &str) -> PyResult<Self> {
        guard(|| Ok(Self::new(Scenario::from_json_str(text, name).py_err()?)))
    }

    /// A scenario from arrays of the lead vehicle's trajectory.
    ///
    /// Args:
    ///     t: sample times, s: from 0, evenly spaced (step in (0, 1] s).
    ///     d: the lead's front-bumper position along the route, m
    ///         (non-decreasing).
    ///     v: the lead's speed, m/s (≥ 0).
    ///     a: the lead's acceleration, m/s²; default: the forward difference
    ///         of ``v`` (0 at the last sample).
    ///     signals: signalized stop lines in route order, each a dict
    ///         ``{"id": str, "stop_line_m": float, "intervals": [...]}``
    ///         whose intervals are ``(start_s, end_s, state)`` tuples or
    ///         dicts with those keys; state ``"green"``, ``"yellow"`` or
    ///         ``"red"``; contiguous, covering ``[0, t[-1]]``.
    ///     grade: road grade, rad: a number, ``(from_m, value)`` pairs, or
    ///         ``{"from_m": [...], "value": [...]}`` (piecewise constant in
    ///         route position; default 0).
    ///     speed_limit: speed limit, m/s, in the same forms (default 20).
    ///     lead_length_m: the lead's length, m (its rear bumper is
    ///         ``d - lead_length_m``).
    ///     name: the scenario's name (also names it in error messages).
    ///
    /// Raises ``ValueError`` naming the sample or element and field that
    /// breaks the scenario format's rules.
    #[staticmethod]
    #[pyo3(signature = (t, d, v, *, a=None, signals=None, grade=None, speed_limit=None, lead_length_m=4.8, name="arrays", description=""))]
    #[allow(clippy::too_many_arguments)]
    fn from_arrays(
        t: &Bound<'_, PyAny>,
        d: &Bound<'_, PyAny>,
        v: &Bound<'_, PyAny>,
        a: Option<&Bound<'_, PyAny>>,
        signals: Option<&Bound<'_, PyAny>>,
        grade: Option<&Bound<'_, PyAny>>,
        speed_limit: Option<&Bound<'_, PyAny>>,
        lead_length_m: f64,
        name: &str,
        description: &str,
    ) -> PyResult<Self> {
        guard(|| {
            let t = f64_vec(t, "t")?;
            let d = f64_vec(d, "d")?;
            let v = f64_vec(v, "v")?;
            for (what, len) in [("d", d.len()), ("v", v.len())] {
                if len != t.len() {
                    return Err(PyValueError::new_err(format!(
                        "{what}: expected {} values (one per time in t), found {len}",
                        t.len()
                    )));
                }
            }
            let a = match a.filter(|a| !a.is_none()) {
                Some(a) => {
                    let a = f64_vec(a, "a")?;
                    if a.len() != t.len() {
                        return Err(PyValueError::new_err(format!(
                            "a: expected {} values (one per time in t), found {}",
                            t.len(),
                            a.len()
                        )));
                    }
                    a
                }
                None => (0..v.len())
                    .map(|k| {
                        if k + 1 < v.len() {
                            (v[k + 1] - v[k]) / (t[k + 1] - t[k])
                        } else {
                            0.0
                        }
                    })
                    .collect(),
            };
            let signals: Vec<Signal> = match signals.filter(|s| !s.is_none()) {
                Some(s) => from_value(to_value(s, &Loc::Root)?, "signals")?,
                None => Vec::new(),
            };
            let sc = Scenario {
                name: name.to_string(),
                description: description.to_string(),
                reference_analog: None,
                metadata: Metadata {
                    source: "python".into(),
                    generator: Some("ecodrive.Scenario.from_arrays".into()),
                    ..Metadata::default()
                },
                lead: (0..t.len())
                    .map(|k| LeadSample {
                        t: t[k],
                        d: d[k],
                        v: v[k],
                        a: a[k],
                    })
                    .collect(),
                lead_length_m,
                signals,
                speed_limit: profile(
                    speed_limit,
                    "speed_limit",
                    scenario::DEFAULT_SPEED_LIMIT_MPS,
                )?,
                grade: profile(grade, "grade", 0.0)?,
            };
            sc.validate(name).py_err()?;
            Ok(Self::new(sc))
        })
    }

    /// Import one vehicle of a SUMO run as a scenario (as ``ecodrive
    /// scenario import-sumo``): the network (``.net.xml[.gz]``), the FCD
    /// output with ``id, lane, pos, speed`` and the traffic-light log
    /// (``SaveTLSSwitchStates`` / ``SaveTLSStates``), any SUMO network.
    ///
    /// Raises ``OSError`` for unreadable files and ``ValueError`` for
    /// inconsistent ones or a vehicle that is not in the FCD output (the
    /// message lists ids that are). The GIL is released while importing.
    #[staticmethod]
    #[pyo3(signature = (net, fcd, tls, vehicle_id, *, name=None, lead_length_m=5.0, lookahead_s=60.0))]
    #[allow(clippy::too_many_arguments)]
    fn import_sumo(
        py: Python<'_>,
        net: PathBuf,
        fcd: PathBuf,
        tls: PathBuf,
        vehicle_id: &str,
        name: Option<String>,
        lead_length_m: f64,
        lookahead_s: f64,
    ) -> PyResult<Self> {
        guard(|| {
            let opts = sumo::ImportOptions {
                name,
                lead_length_m,
                lookahead_s,
                ..sumo::ImportOptions::default()
            };
            let r =
                crate::errors::detached(py, || sumo::import(&net, &fcd, &tls, vehicle_id, &opts))?;
            Ok(Self::new(r.py_err_ctx(&format!(
                "cannot import vehicle `{vehicle_id}` from SUMO"
            ))?))
        })
    }

    /// The scenario as ``ecodrive-scenario/1`` JSON text.
    fn to_json(&self) -> String {
        self.sc.to_json_string()
    }

    /// Write the scenario file (gzip'd when the name ends in ``.gz``).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        guard(|| self.sc.write(&path).py_err())
    }

    /// Short name (built-in name or file stem).
    #[getter]
    fn name(&self) -> String {
        self.sc.name.clone()
    }

    /// One-line description.
    #[getter]
    fn description(&self) -> String {
        self.sc.description.clone()
    }

    /// Id of the reference vehicle this scenario stands in for, if any.
    #[getter]
    fn reference_analog(&self) -> Option<String> {
        self.sc.reference_analog.clone()
    }

    /// Trip duration, s.
    #[getter]
    fn duration_s(&self) -> f64 {
        self.sc.duration_s()
    }

    /// Distance the lead drives, m.
    #[getter]
    fn distance_m(&self) -> f64 {
        self.sc.distance_m()
    }

    /// Sample step, s.
    #[getter]
    fn dt_s(&self) -> f64 {
        self.sc.dt_s()
    }

    /// The lead's length, m.
    #[getter]
    fn lead_length_m(&self) -> f64 {
        self.sc.lead_length_m
    }

    /// The lead's trajectory: dict of float64 arrays ``t_s``, ``d_m``
    /// (front bumper), ``v_mps``, ``a_mps2`` (the file's columns).
    #[getter]
    fn lead<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let l = &self.sc.lead;
        d.set_item("t_s", arr1(py, l.iter().map(|s| s.t).collect()))?;
        d.set_item("d_m", arr1(py, l.iter().map(|s| s.d).collect()))?;
        d.set_item("v_mps", arr1(py, l.iter().map(|s| s.v).collect()))?;
        d.set_item("a_mps2", arr1(py, l.iter().map(|s| s.a).collect()))?;
        Ok(d)
    }

    /// The signals in route order: list of dicts ``id``, ``stop_line_m``,
    /// ``intervals`` (list of dicts ``start_s``, ``end_s``, ``state``).
    #[getter]
    fn signals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.sc.signals)
    }

    /// The speed limit along the route, m/s: dict of arrays ``from_m``,
    /// ``value`` (each value holds from its ``from_m`` to the next one's).
    #[getter]
    fn speed_limit<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        profile_dict(py, &self.sc.speed_limit)
    }

    /// The grade along the route, rad (positive uphill), as
    /// :attr:`speed_limit`.
    #[getter]
    fn grade<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        profile_dict(py, &self.sc.grade)
    }

    /// Provenance (source, generator, SUMO version, seed, …).
    #[getter]
    fn metadata<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.sc.metadata)
    }

    /// The lead's state at time ``t`` (s), interpolated (extrapolated at its
    /// last speed past the end): dict ``t``, ``d``, ``v``, ``a``.
    fn lead_at<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &ecodrive::mpc::prediction::lead_state(&self.sc, t))
    }

    /// Speed limit at route position ``d_m``, m/s.
    fn speed_limit_at(&self, d_m: f64) -> f64 {
        self.sc.speed_limit_at(d_m)
    }

    /// Grade at route position ``d_m``, rad.
    fn grade_at(&self, d_m: f64) -> f64 {
        self.sc.grade_at(d_m)
    }

    /// The state (``"green"``, ``"yellow"``, ``"red"``) of every signal at
    /// time ``t`` (s), in route order.
    fn signal_states(&self, t: f64) -> Vec<&'static str> {
        self.sc
            .signals
            .iter()
            .map(|s| s.state_at(t).as_str())
            .collect()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyScenario>()
            .is_ok_and(|o| *o.get().sc == *self.sc)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(name={:?}, duration_s={:.1}, distance_m={:.0}, signals={})",
            self.sc.name,
            self.sc.duration_s(),
            self.sc.distance_m(),
            self.sc.signals.len()
        )
    }
}

/// A scenario argument: a `Scenario`, or a built-in name / file path.
pub fn scenario_arg(obj: &Bound<'_, PyAny>) -> PyResult<PyScenario> {
    if let Ok(s) = obj.cast::<PyScenario>() {
        return Ok(s.get().clone());
    }
    if let Ok(p) = obj.extract::<PathBuf>() {
        let s = p.to_string_lossy().into_owned();
        return Ok(PyScenario::new(scenario::load(&s).py_err()?));
    }
    Err(PyTypeError::new_err(
        "scenario: expected an ecodrive.Scenario, a built-in name or a file path",
    ))
}
