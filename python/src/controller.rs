//! `ecodrive.Controller` and `ecodrive.Plan`: the MPC for anyone's own
//! simulator loop (SUMO through traci, a co-simulation, a test bench).

use crate::convert::{arr1, from_value, to_py, to_value, Loc};
use crate::errors::{detached, guard};
use crate::scenario::PyScenario;
use crate::vehicle::PyVehicle;
use ecodrive::models::PlantInput;
use ecodrive::mpc::fallback::car_following_input;
use ecodrive::mpc::{Measured, Mpc, MpcOptions, PlanSource, Prediction, UpdateRecord};
use ecodrive::scenario::{Road, Signal};
use ecodrive::Controller as _;
use numpy::{AllowTypeChange, PyArrayLike1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::sync::Mutex;

/// The MPC and the last plan it returned (for the torques applied "now"
/// when the caller gives none).
struct State {
    mpc: Mpc,
    last: Option<ecodrive::mpc::Plan>,
}

/// The eco-driving MPC (SPEC §5–6) as a controller for your own simulator
/// loop: at each update it reads the measured state, the lead vehicle's
/// predicted trajectory over the horizon and the signals' timing, solves
/// the signal-window candidates' OCPs (warm-started from its previous
/// plan) and returns a :class:`Plan`.
///
/// Args:
///     vehicle: a :class:`Vehicle` (``None``: the defaults).
///     options: dict of the keyword options below (either form).
///     road: a :class:`Scenario` whose route gives the speed limit, the
///         grade and, when ``update`` is given no ``signals``, the signals.
///     speed_limit, grade: the route's speed limit (m/s) and grade (rad)
///         when there is no ``road``: a number, ``(from_m, value)`` pairs
///         or ``{"from_m": [...], "value": [...]}`` (default 20 m/s, 0).
///     max_time_s: wall-time budget of each candidate's solve, s (0.5).
///     first_max_iter: iteration budget of the first candidate (60).
///     secondary_max_iter: iteration budget of each further candidate (25).
///
/// A controller keeps its warm start between updates: call :meth:`update`
/// once per control interval (``controller.update_interval_s`` of the
/// preset, 1 s by default) with increasing ``t``, and :meth:`reset` after
/// an intervention that invalidates its plan. The GIL is released during
/// ``update``; one controller may be shared between threads (its updates
/// are serialized), several controllers run in parallel.
#[pyclass(module = "ecodrive", name = "Controller", frozen)]
pub struct PyController {
    vehicle: PyVehicle,
    road: Road,
    state: Mutex<State>,
    opts: MpcOptions,
}

/// One update's plan: the inputs over the horizon (from the update time
/// on, step ``dt_s``), the states they lead to, the inputs to apply now,
/// and what the solver did.
#[pyclass(module = "ecodrive", name = "Plan", frozen)]
pub struct PyPlan {
    t0_s: f64,
    dt_s: f64,
    source: PlanSource,
    inputs: Vec<PlantInput>,
    positions: Vec<f64>,
    speeds: Vec<f64>,
    /// The chosen candidate's OCP (source `mpc` only).
    instance: Option<ecodrive::ocp::OcpInstance>,
    now: PlantInput,
    record: UpdateRecord,
    update_time_s: f64,
}

fn source_str(s: PlanSource) -> &'static str {
    match s {
        PlanSource::Mpc => "mpc",
        PlanSource::ShiftedPlan => "shifted_plan",
        PlanSource::CarFollowing => "car_following",
    }
}

#[pymethods]
impl PyPlan {
    /// Time of the plan's first step, s.
    #[getter]
    fn t0_s(&self) -> f64 {
        self.t0_s
    }

    /// Step of the plan, s.
    #[getter]
    fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// ``"mpc"`` (this update's solution), ``"shifted_plan"`` (the update
    /// failed; the previous plan shifted) or ``"car_following"`` (no usable
    /// plan: the car-following law drives; the arrays are empty).
    #[getter]
    fn source(&self) -> &'static str {
        source_str(self.source)
    }

    /// Planned front-motor torque per step, N·m: float64 (n,).
    #[getter]
    fn t_front_nm<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr1(py, self.inputs.iter().map(|u| u.t_front_nm).collect()).into_any()
    }

    /// Planned rear-motor torque per step, N·m: float64 (n,).
    #[getter]
    fn t_rear_nm<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr1(py, self.inputs.iter().map(|u| u.t_rear_nm).collect()).into_any()
    }

    /// Planned friction brake force per step, N: float64 (n,).
    #[getter]
    fn brake_n<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr1(py, self.inputs.iter().map(|u| u.brake_n).collect()).into_any()
    }

    /// Planned front-bumper positions at the steps' starts, m, k = 0..n:
    /// float64 (n+1,); empty unless ``source == "mpc"``.
    #[getter]
    fn d_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr1(py, self.positions.clone()).into_any()
    }

    /// Planned speeds, m/s, k = 0..n (as :attr:`d_m`).
    #[getter]
    fn v_mps<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr1(py, self.speeds.clone()).into_any()
    }

    /// Planned state of charge, k = 0..n (the OCP model's rollout of the
    /// planned inputs; as :attr:`d_m`).
    #[getter]
    fn soc<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let soc = match &self.instance {
            Some(inst) => {
                let u: Vec<[f64; 3]> = self
                    .inputs
                    .iter()
                    .map(|u| [u.t_front_nm, u.t_rear_nm, u.brake_n])
                    .collect();
                inst.rollout(&u).iter().map(|x| x[2]).collect()
            }
            None => Vec::new(),
        };
        arr1(py, soc).into_any()
    }

    /// Front torque to apply now, N·m.
    #[getter]
    fn t_front_now(&self) -> f64 {
        self.now.t_front_nm
    }

    /// Rear torque to apply now, N·m.
    #[getter]
    fn t_rear_now(&self) -> f64 {
        self.now.t_rear_nm
    }

    /// Friction brake force to apply now, N.
    #[getter]
    fn brake_now(&self) -> f64 {
        self.now.brake_n
    }

    /// The planned inputs ``(t_front_nm, t_rear_nm, brake_n)`` at time
    /// ``t_s`` (the step containing it), or ``None`` beyond the plan.
    fn input_at(&self, t_s: f64) -> Option<(f64, f64, f64)> {
        let k = ((t_s - self.t0_s) / self.dt_s + 1e-6).floor();
        if k < 0.0 {
            return None;
        }
        self.inputs
            .get(k as usize)
            .map(|u| (u.t_front_nm, u.t_rear_nm, u.brake_n))
    }

    /// Status of the chosen candidate's solve.
    #[getter]
    fn status(&self) -> String {
        self.record.status.clone()
    }

    /// Interior-point iterations over all candidates.
    #[getter]
    fn iterations(&self) -> usize {
        self.record.iterations
    }

    /// Wall time of all candidate solves of this update, s (measured in
    /// Rust, without the Python call around it).
    #[getter]
    fn solve_time_s(&self) -> f64 {
        self.record.solve_time_s
    }

    /// Wall time of the library's ``Controller::update`` call itself, s
    /// (measured in Rust around it: the Python call's time minus this is
    /// what the binding adds).
    #[getter]
    fn update_time_s(&self) -> f64 {
        self.update_time_s
    }

    /// Objective of the chosen plan (NaN after a fallback).
    #[getter]
    fn objective(&self) -> f64 {
        self.record.objective
    }

    /// Label of the chosen signal-window combination.
    #[getter]
    fn chosen(&self) -> String {
        self.record.chosen.clone()
    }

    /// The update's record: a dict with the columns of ``updates.csv``.
    #[getter]
    fn record<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.record)
    }

    fn __repr__(&self) -> String {
        format!(
            "Plan(t0_s={}, source={:?}, status={:?}, iterations={}, now=({:.1}, {:.1}, {:.1}))",
            self.t0_s,
            source_str(self.source),
            self.record.status,
            self.record.iterations,
            self.now.t_front_nm,
            self.now.t_rear_nm,
            self.now.brake_n
        )
    }
}

/// The controller's road: the route of `road` (its signals, speed limit
/// and grade), or the given profiles and no signals.
fn road_arg(
    road: Option<&Bound<'_, PyScenario>>,
    speed_limit: Option<&Bound<'_, PyAny>>,
    grade: Option<&Bound<'_, PyAny>>,
) -> PyResult<Road> {
    if let Some(r) = road {
        if speed_limit.is_some_and(|s| !s.is_none()) || grade.is_some_and(|g| !g.is_none()) {
            return Err(PyValueError::new_err(
                "give either road or speed_limit/grade, not both",
            ));
        }
        return Ok(r.get().sc.road());
    }
    let road = Road {
        signals: Vec::new(),
        speed_limit: crate::scenario::profile(
            speed_limit,
            "speed_limit",
            ecodrive::scenario::DEFAULT_SPEED_LIMIT_MPS,
        )?,
        grade: crate::scenario::profile(grade, "grade", 0.0)?,
    };
    crate::scenario::check_profiles(&road.speed_limit, &road.grade)?;
    Ok(road)
}

fn options_arg(
    options: Option<&Bound<'_, PyDict>>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<MpcOptions> {
    let mut o = MpcOptions::default();
    for d in [options, kwargs].into_iter().flatten() {
        for (k, v) in d.iter() {
            let key: String = k.extract()?;
            match key.as_str() {
                "max_time_s" => {
                    let x: f64 = v.extract()?;
                    if x.is_nan() || x <= 0.0 {
                        return Err(PyValueError::new_err(format!(
                            "option max_time_s: expected a time > 0 s, found {x}"
                        )));
                    }
                    o.solve.max_time_s = x;
                    o.solve.ipm.max_time_s = o.solve.ipm.max_time_s.max(x);
                }
                "first_max_iter" => o.first_max_iter = positive(&v, &key)?,
                "secondary_max_iter" => o.secondary_max_iter = positive(&v, &key)?,
                _ => {
                    return Err(PyValueError::new_err(format!(
                        "unknown controller option `{key}` (expected max_time_s, first_max_iter, secondary_max_iter)"
                    )))
                }
            }
        }
    }
    Ok(o)
}

fn positive(v: &Bound<'_, PyAny>, key: &str) -> PyResult<usize> {
    let n: usize = v
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("option {key}: expected a positive integer")))?;
    if n == 0 {
        return Err(PyValueError::new_err(format!(
            "option {key}: expected a positive integer, found 0"
        )));
    }
    Ok(n)
}

/// The measured state: a dict (`d_m`, `v_mps`, `soc`, optional
/// `t_front_nm`, `t_rear_nm`) or a tuple `(d, v, soc[, t_front, t_rear])`.
fn ego_arg(obj: &Bound<'_, PyAny>) -> PyResult<Ego> {
    let (mut tf, mut tr) = (None, None);
    let (d, v, soc);
    let mut temp = None;
    if let Ok(dict) = obj.cast::<PyDict>() {
        let get = |k: &str| -> PyResult<Option<f64>> {
            match dict.get_item(k)? {
                Some(x) => Ok(Some(x.extract().map_err(|_| {
                    PyTypeError::new_err(format!("ego_state[{k:?}]: expected a number"))
                })?)),
                None => Ok(None),
            }
        };
        let need = |k: &str| -> PyResult<f64> {
            get(k)?.ok_or_else(|| {
                PyValueError::new_err(format!(
                    "ego_state: missing key {k:?} (expected d_m, v_mps, soc and optionally t_front_nm, t_rear_nm, temp_c)"
                ))
            })
        };
        d = need("d_m")?;
        v = need("v_mps")?;
        soc = need("soc")?;
        tf = get("t_front_nm")?;
        tr = get("t_rear_nm")?;
        temp = get("temp_c")?;
    } else if let Ok(t) = obj.cast::<PyTuple>() {
        let vals: Vec<f64> = t
            .extract()
            .map_err(|_| PyTypeError::new_err("ego_state: expected a tuple of numbers"))?;
        match vals.as_slice() {
            [a, b, c] => (d, v, soc) = (*a, *b, *c),
            [a, b, c, e, f] => {
                (d, v, soc) = (*a, *b, *c);
                (tf, tr) = (Some(*e), Some(*f));
            }
            _ => {
                return Err(PyValueError::new_err(format!(
                    "ego_state: expected (d_m, v_mps, soc) or (d_m, v_mps, soc, t_front_nm, t_rear_nm), found {} values",
                    vals.len()
                )))
            }
        }
    } else {
        return Err(PyTypeError::new_err(
            "ego_state: expected a dict with d_m, v_mps, soc (and optionally t_front_nm, t_rear_nm, temp_c) or a tuple",
        ));
    }
    for (k, x) in [
        ("d_m", d),
        ("v_mps", v),
        ("soc", soc),
        ("t_front_nm", tf.unwrap_or(0.0)),
        ("t_rear_nm", tr.unwrap_or(0.0)),
        ("temp_c", temp.unwrap_or(25.0)),
    ] {
        if !x.is_finite() {
            return Err(PyValueError::new_err(format!(
                "ego_state[{k:?}]: expected a finite number, found {x}"
            )));
        }
    }
    if v < 0.0 {
        return Err(PyValueError::new_err(format!(
            "ego_state[\"v_mps\"]: expected a speed ≥ 0, found {v}"
        )));
    }
    if !(0.0..=1.0).contains(&soc) {
        return Err(PyValueError::new_err(format!(
            "ego_state[\"soc\"]: expected a fraction in [0, 1], found {soc}"
        )));
    }
    Ok(Ego {
        d_m: d,
        v_mps: v,
        soc,
        t_front_nm: tf,
        t_rear_nm: tr,
        temp_c: temp,
    })
}

/// The measured state as given; missing torques are filled in from the
/// last plan.
#[derive(Clone, Copy)]
struct Ego {
    d_m: f64,
    v_mps: f64,
    soc: f64,
    t_front_nm: Option<f64>,
    t_rear_nm: Option<f64>,
    /// Pack temperature, °C (default: the car's initial pack temperature).
    temp_c: Option<f64>,
}

/// Run one update (no GIL).
fn run_update(
    st: &mut State,
    car: &ecodrive::Car,
    road: &Road,
    t: f64,
    ego: Ego,
    pred: &Prediction,
) -> PyPlan {
    let cfg = car.config();
    let dt = cfg.controller.dt_s;
    let last_now = st.last.as_ref().and_then(|p| p.input_at(t, dt));
    let meas = Measured {
        d_m: ego.d_m,
        v_mps: ego.v_mps,
        soc: ego.soc,
        t_front_nm: ego
            .t_front_nm
            .unwrap_or(last_now.map_or(0.0, |u| u.t_front_nm)),
        t_rear_nm: ego
            .t_rear_nm
            .unwrap_or(last_now.map_or(0.0, |u| u.t_rear_nm)),
        temp_c: ego
            .temp_c
            .unwrap_or_else(|| car.plant().initial_temperature_c()),
    };
    let started = std::time::Instant::now();
    let plan = st.mpc.update(t, &meas, pred, road);
    let update_time_s = started.elapsed().as_secs_f64();
    let record = st
        .mpc
        .last_record()
        .cloned()
        .unwrap_or_else(|| UpdateRecord {
            t_s: t,
            status: "no_record".into(),
            solve_time_s: 0.0,
            iterations: 0,
            candidates: 0,
            pruned: 0,
            chosen: String::new(),
            objective: f64::NAN,
            source: plan.source,
            hard_gap_infeasible: false,
        });
    // The chosen plan's OCP, for its planned SOC (rolled out on access).
    let instance = match plan.source {
        PlanSource::Mpc => st.mpc.last_instance().cloned(),
        _ => None,
    };
    let now = match plan.input_at(t, dt) {
        Some(u) if plan.source != PlanSource::CarFollowing => u,
        _ => car_following_input(
            cfg,
            car.plant(),
            road,
            t,
            meas.d_m,
            meas.v_mps,
            pred.rear_m[0],
            pred.v_mps[0],
        ),
    };
    let out = PyPlan {
        t0_s: plan.t0_s,
        dt_s: dt,
        source: plan.source,
        inputs: plan.inputs.clone(),
        positions: plan.positions_m.clone(),
        speeds: plan.speeds_mps.clone(),
        instance,
        now,
        record,
        update_time_s,
    };
    st.last = Some(plan);
    out
}

/// Check signal timelines given to an update: ids, finite stop lines in
/// route order, non-empty contiguous intervals (they need not start at 0).
fn check_signals(sigs: &[Signal]) -> PyResult<()> {
    let bad = |el: String, msg: String| PyValueError::new_err(format!("signals: {el}: {msg}"));
    let mut prev = f64::NEG_INFINITY;
    for (i, s) in sigs.iter().enumerate() {
        if s.id.trim().is_empty() {
            return Err(bad(
                format!("signals[{i}]"),
                "field `id`: expected a non-empty id".into(),
            ));
        }
        if !s.stop_line_m.is_finite() || s.stop_line_m < prev {
            return Err(bad(
                format!("signals[{i}]"),
                format!(
                    "field `stop_line_m`: expected a finite position in route order (≥ {prev}), found {}",
                    s.stop_line_m
                ),
            ));
        }
        prev = s.stop_line_m;
        if s.intervals.is_empty() {
            return Err(bad(
                format!("signals[{i}]"),
                "field `intervals`: expected at least one interval".into(),
            ));
        }
        for (j, iv) in s.intervals.iter().enumerate() {
            let el = format!("signals[{i}].intervals[{j}]");
            if !(iv.start_s.is_finite() && iv.end_s.is_finite() && iv.end_s > iv.start_s) {
                return Err(bad(
                    el,
                    format!(
                        "expected finite start_s < end_s, found [{}, {}]",
                        iv.start_s, iv.end_s
                    ),
                ));
            }
            if j > 0 && (iv.start_s - s.intervals[j - 1].end_s).abs() > 1e-6 {
                return Err(bad(
                    el,
                    format!(
                        "field `start_s`: expected contiguous intervals (= previous end_s {}), found {}",
                        s.intervals[j - 1].end_s, iv.start_s
                    ),
                ));
            }
        }
    }
    Ok(())
}

fn series(d: &Bound<'_, PyDict>, key: &str, n1: usize, required: bool) -> PyResult<Vec<f64>> {
    let Some(obj) = d.get_item(key)? else {
        if required {
            return Err(PyValueError::new_err(format!(
                "lead_prediction: missing key {key:?} (expected rear_m and v_mps, optionally a_mps2: {n1} values each, k = 0..n)"
            )));
        }
        return Ok(vec![0.0; n1]);
    };
    let a: PyArrayLike1<'_, f64, AllowTypeChange> = obj.extract().map_err(|e: PyErr| {
        PyTypeError::new_err(format!(
            "lead_prediction[{key:?}]: expected a one-dimensional sequence of numbers ({})",
            e.value(obj.py())
        ))
    })?;
    let a = a.as_array();
    if a.len() != n1 {
        return Err(PyValueError::new_err(format!(
            "lead_prediction[{key:?}]: expected {n1} values (k = 0..n of the horizon), found {}",
            a.len()
        )));
    }
    let v = a.to_vec();
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "lead_prediction[{key:?}][{i}]: expected a finite number, found {}",
            v[i]
        )));
    }
    Ok(v)
}

/// The prediction: a dict of arrays `rear_m` (the lead's rear bumper, m),
/// `v_mps`, optionally `a_mps2`, k = 0..n at the controller's step.
fn prediction_arg(obj: &Bound<'_, PyAny>, n: usize) -> PyResult<Prediction> {
    let d = obj.cast::<PyDict>().map_err(|_| {
        PyTypeError::new_err(format!(
            "lead_prediction: expected a dict of arrays rear_m and v_mps ({} values each)",
            n + 1
        ))
    })?;
    Ok(Prediction {
        rear_m: series(d, "rear_m", n + 1, true)?,
        v_mps: series(d, "v_mps", n + 1, true)?,
        a_mps2: series(d, "a_mps2", n + 1, false)?,
    })
}

#[pymethods]
impl PyController {
    #[new]
    #[pyo3(signature = (vehicle=None, options=None, *, road=None, speed_limit=None, grade=None, **kwargs))]
    fn new(
        vehicle: Option<&Bound<'_, PyVehicle>>,
        options: Option<&Bound<'_, PyDict>>,
        road: Option<&Bound<'_, PyScenario>>,
        speed_limit: Option<&Bound<'_, PyAny>>,
        grade: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        guard(|| {
            let vehicle = PyVehicle::or_default(vehicle.map(|v| v.get()))?;
            let opts = options_arg(options, kwargs)?;
            let road = road_arg(road, speed_limit, grade)?;
            let state = Mutex::new(State {
                mpc: Mpc::new(&vehicle.car, opts.clone()),
                last: None,
            });
            Ok(Self {
                vehicle,
                road,
                state,
                opts,
            })
        })
    }

    /// One MPC update at time ``t`` (s).
    ///
    /// Args:
    ///     t: the update time, s (the signals' time axis).
    ///     ego_state: the measured state: a dict ``d_m`` (front bumper on
    ///         the route axis of the signals and the lead, m), ``v_mps``,
    ///         ``soc`` and optionally ``t_front_nm``, ``t_rear_nm`` (the
    ///         torques applied now; default: the last plan's at ``t``), or a
    ///         tuple in that order.
    ///     lead_prediction: the lead's predicted trajectory at the
    ///         controller's step (``Vehicle.dt_s``), k = 0..n
    ///         (``Vehicle.horizon_steps + 1`` values): a dict of arrays
    ///         ``rear_m`` (its rear bumper, m), ``v_mps`` and optionally
    ///         ``a_mps2``.
    ///     signals: the signals ahead with their timelines (the format of
    ///         :attr:`Scenario.signals`: dicts ``id``, ``stop_line_m``,
    ///         ``intervals`` of ``(start_s, end_s, state)``), or ``None`` for
    ///         the ``road``'s signals.
    ///
    /// Returns a :class:`Plan`. Raises ``ValueError`` for malformed input.
    #[pyo3(signature = (t, ego_state, lead_prediction, signals=None))]
    fn update(
        &self,
        py: Python<'_>,
        t: f64,
        ego_state: &Bound<'_, PyAny>,
        lead_prediction: &Bound<'_, PyAny>,
        signals: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyPlan> {
        guard(|| {
            if !t.is_finite() {
                return Err(PyValueError::new_err(format!(
                    "t: expected a finite time, found {t}"
                )));
            }
            let car = &self.vehicle.car;
            let n = car.config().horizon_steps();
            let ego = ego_arg(ego_state)?;
            let pred = prediction_arg(lead_prediction, n)?;
            let road: Option<Road> = match signals.filter(|s| !s.is_none()) {
                Some(s) => {
                    let sigs: Vec<Signal> = if let Ok(sc) = s.cast::<PyScenario>() {
                        sc.get().sc.signals.clone()
                    } else {
                        from_value(to_value(s, &Loc::Root)?, "signals")?
                    };
                    check_signals(&sigs)?;
                    Some(Road {
                        signals: sigs,
                        ..self.road.clone()
                    })
                }
                None => None,
            };
            let road_ref: &Road = road.as_ref().unwrap_or(&self.road);
            let state = &self.state;
            let plan = detached(py, || {
                let mut st = state.lock().ok()?;
                Some(run_update(&mut st, car, road_ref, t, ego, &pred))
            })?;
            plan.ok_or_else(|| PyValueError::new_err("controller state poisoned by an earlier internal error; create a new Controller"))
        })
    }

    /// Forget the warm start and the plan (after an intervention of a
    /// safety layer, a teleport, a new trip).
    fn reset(&self) -> PyResult<()> {
        guard(|| {
            let mut st = self
                .state
                .lock()
                .map_err(|_| PyValueError::new_err("controller state poisoned"))?;
            st.mpc.reset();
            st.last = None;
            Ok(())
        })
    }

    /// The vehicle the controller plans for.
    #[getter]
    fn vehicle(&self) -> PyVehicle {
        self.vehicle.clone()
    }

    /// Steps n of the horizon.
    #[getter]
    fn horizon_steps(&self) -> usize {
        self.vehicle.car.config().horizon_steps()
    }

    /// Step of the horizon, s.
    #[getter]
    fn dt_s(&self) -> f64 {
        self.vehicle.car.config().controller.dt_s
    }

    fn __repr__(&self) -> String {
        format!(
            "Controller(vehicle={:?}, horizon_steps={}, first_max_iter={}, secondary_max_iter={})",
            self.vehicle.car.config().name,
            self.vehicle.car.config().horizon_steps(),
            self.opts.first_max_iter,
            self.opts.secondary_max_iter
        )
    }
}
