//! `ecodrive.solve_ocp` and `ecodrive.OcpSolution`: one `ecodrive-ocp/1`
//! problem solved by the library's interior-point solver.

use crate::convert::{arr1, arr2, from_value, to_py, to_value, Loc};
use crate::errors::{detached, guard, IntoPy, SolverError};
use ecodrive::ocp::{shift_for, solve_instance, OcpInstance, OcpResult, SolveOptions};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use std::path::PathBuf;

/// The solution of one OCP solve: status, iterations, objective and the
/// trajectories as numpy arrays. Pass it as ``warm_start`` to the next
/// :func:`solve_ocp` to warm-start from its primal–dual point.
#[pyclass(module = "ecodrive", name = "OcpSolution", frozen)]
pub struct PyOcpSolution {
    res: OcpResult,
}

impl PyOcpSolution {
    fn n(&self) -> usize {
        self.res.traj.u.len()
    }
}

#[pymethods]
impl PyOcpSolution {
    /// ``optimal``, ``acceptable``, ``max_iterations``, ``max_time``,
    /// ``infeasible`` or ``numerical_failure``.
    #[getter]
    fn status(&self) -> &'static str {
        self.res.status.as_str()
    }

    /// Whether the status is ``optimal`` or ``acceptable``.
    #[getter]
    fn success(&self) -> bool {
        self.res.status.is_success()
    }

    /// Interior-point iterations over all phases.
    #[getter]
    fn iterations(&self) -> usize {
        self.res.iterations
    }

    /// Interior-point solves (phases of the same-sign strategy).
    #[getter]
    fn phases(&self) -> usize {
        self.res.phases
    }

    /// Objective J evaluated on the returned trajectories.
    #[getter]
    fn objective(&self) -> f64 {
        self.res.objective
    }

    /// Solver wall time, s.
    #[getter]
    fn solve_time_s(&self) -> f64 {
        self.res.solve_time_s
    }

    /// Largest constraint violation (own units) on the returned point.
    #[getter]
    fn max_violation(&self) -> f64 {
        self.res.max_violation
    }

    /// Horizon steps n.
    #[getter(n)]
    fn n_steps(&self) -> usize {
        self.n()
    }

    /// States ``[d, v, soc]`` (m, m/s, fraction), k = 0..n: float64 (n+1, 3).
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr2(py, &self.res.traj.x).into_any()
    }

    /// Inputs ``[t_front, t_rear, f_brake]`` (N·m, N·m, N), k = 0..n−1:
    /// float64 (n, 3).
    #[getter]
    fn u<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr2(py, &self.res.traj.u).into_any()
    }

    /// Slacks ``[s1, s2]`` (m), k = 1..n: float64 (n, 2).
    #[getter]
    fn s<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr2(py, &self.res.traj.s).into_any()
    }

    /// Positions d_k, m, k = 0..n: float64 (n+1,).
    #[getter]
    fn d<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr1(py, self.res.traj.x.iter().map(|x| x[0]).collect()).into_any()
    }

    /// Speeds v_k, m/s, k = 0..n: float64 (n+1,).
    #[getter]
    fn v<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr1(py, self.res.traj.x.iter().map(|x| x[1]).collect()).into_any()
    }

    /// States of charge soc_k, k = 0..n: float64 (n+1,).
    #[getter]
    fn soc<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        arr1(py, self.res.traj.x.iter().map(|x| x[2]).collect()).into_any()
    }

    /// The ``ecodrive-ocp-solution/1`` document, exactly as ``ecodrive ocp
    /// solve --out`` writes it (same keys in the same order), with ``x``,
    /// ``u``, ``s`` as float64 arrays.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        guard(|| {
            let doc = to_py(py, &self.res.to_solution())?;
            let d = doc.cast_into::<PyDict>()?;
            d.set_item("x", arr2(py, &self.res.traj.x))?;
            d.set_item("u", arr2(py, &self.res.traj.u))?;
            d.set_item("s", arr2(py, &self.res.traj.s))?;
            Ok(d)
        })
    }

    /// The ``ecodrive-ocp-solution/1`` document as JSON text (the bytes
    /// ``ecodrive ocp solve --out`` writes).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.res.to_solution()).py_err()
    }

    /// Raise :class:`SolverError` unless the status is ``optimal`` or
    /// ``acceptable``; returns ``self`` otherwise.
    fn raise_for_status(slf: Bound<'_, Self>) -> PyResult<Bound<'_, Self>> {
        check(slf.get())?;
        Ok(slf)
    }

    fn __repr__(&self) -> String {
        format!(
            "OcpSolution(status={:?}, objective={}, iterations={}, max_violation={:.2e}, n={})",
            self.res.status.as_str(),
            self.res.objective,
            self.res.iterations,
            self.res.max_violation,
            self.n()
        )
    }
}

fn check(s: &PyOcpSolution) -> PyResult<()> {
    if s.res.status.is_success() {
        return Ok(());
    }
    Err(SolverError::new_err(format!(
        "solve ended with status {} after {} iterations (max violation {:.2e})",
        s.res.status.as_str(),
        s.res.iterations,
        s.res.max_violation
    )))
}

/// An instance from a dict, JSON text, or a path (with the CLI's messages
/// for files: `reading PATH: …`, `in PATH: …`).
pub fn instance_arg(obj: &Bound<'_, PyAny>) -> PyResult<OcpInstance> {
    if let Ok(d) = obj.cast::<PyDict>() {
        let inst: OcpInstance = from_value(to_value(d, &Loc::Root)?, "instance JSON")?;
        inst.validate()
            .map_err(ecodrive::ocp::instance::OcpReadError::Invalid)
            .py_err()?;
        return Ok(inst);
    }
    if obj.is_instance_of::<PyString>() {
        let s: String = obj.extract()?;
        if s.trim_start().starts_with('{') {
            return OcpInstance::from_json(&s).py_err();
        }
    }
    let path: PathBuf = obj.extract().map_err(|_| {
        PyTypeError::new_err(
            "instance: expected a dict, JSON text or a path of an ecodrive-ocp/1 document",
        )
    })?;
    let text = std::fs::read_to_string(&path).py_err_ctx(&format!("reading {}", path.display()))?;
    OcpInstance::from_json(&text).py_err_ctx(&format!("in {}", path.display()))
}

/// Solve one optimal control problem in the ``ecodrive-ocp/1`` format
/// (``docs/OCP_FORMAT.md``) with the same solver and defaults as ``ecodrive
/// ocp solve``.
///
/// Args:
///     instance: the problem: a dict of the document (lists or numpy
///         arrays), its JSON text, or a path of a JSON file.
///     warm_start: a previous :class:`OcpSolution` of a problem with the
///         same horizon; its primal–dual point starts the solve (the
///         same-sign pattern then comes from it, see ``docs/SOLVER.md``).
///     shift: shift the warm start by this many steps first (an MPC update
///         ``shift`` steps later), re-simulating its tail.
///     max_time_s: wall-time budget, s.
///     relaxed: drop ``T_f·T_r ≥ 0`` (``ecodrive ocp solve --relaxed``).
///     check: raise :class:`SolverError` unless the status is ``optimal``
///         or ``acceptable`` (otherwise the status is only reported).
///
/// Returns an :class:`OcpSolution`. The GIL is released while solving.
///
/// Raises ``ValueError`` for an invalid instance (the message names the
/// field, as the CLI's), ``OSError`` for an unreadable file.
#[pyfunction]
#[pyo3(signature = (instance, warm_start=None, *, shift=0, max_time_s=10.0, relaxed=false, check=false))]
pub fn solve_ocp(
    py: Python<'_>,
    instance: &Bound<'_, PyAny>,
    warm_start: Option<&Bound<'_, PyOcpSolution>>,
    shift: usize,
    max_time_s: f64,
    relaxed: bool,
    check: bool,
) -> PyResult<PyOcpSolution> {
    guard(|| {
        let mut inst = instance_arg(instance)?;
        if relaxed {
            inst.options.same_sign_torques = false;
        }
        if max_time_s.is_nan() || max_time_s <= 0.0 {
            return Err(PyValueError::new_err(format!(
                "max_time_s: expected a time > 0 s, found {max_time_s}"
            )));
        }
        let warm = match warm_start {
            Some(w) => {
                let w = w.get();
                if w.n() != inst.n() {
                    return Err(PyValueError::new_err(format!(
                        "warm_start: a solution of {} steps cannot start a problem of {} steps",
                        w.n(),
                        inst.n()
                    )));
                }
                if shift > inst.n() {
                    return Err(PyValueError::new_err(format!(
                        "shift: expected at most the horizon's {} steps, found {shift}",
                        inst.n()
                    )));
                }
                Some(if shift > 0 {
                    shift_for(&inst, &w.res.primal_dual, shift)
                } else {
                    w.res.primal_dual.clone()
                })
            }
            None => None,
        };
        let opts = SolveOptions {
            max_time_s,
            ..SolveOptions::default()
        };
        let res = detached(py, || solve_instance(&inst, &opts, warm.as_ref()))?;
        let sol = PyOcpSolution { res };
        if check {
            self::check(&sol)?;
        }
        Ok(sol)
    })
}
