//! `ecodrive.Vehicle`: a vehicle/controller preset with its plant models
//! and the controller's motor surrogates, built once.

use crate::convert::{from_value, to_py, to_value, Loc};
use crate::errors::{guard, IntoPy};
use ecodrive::config::VehicleConfig;
use ecodrive::Car;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A vehicle and controller preset (the TOML of `ecodrive --vehicle FILE`),
/// with its plant models and motor surrogates built once.
///
/// Create one with :meth:`Vehicle.defaults`, :meth:`Vehicle.from_toml` or
/// :meth:`Vehicle.from_dict`; derive changed copies with
/// :meth:`Vehicle.replace`. Vehicles are immutable and may be shared
/// between threads.
#[pyclass(module = "ecodrive", name = "Vehicle", frozen)]
#[derive(Clone)]
pub struct PyVehicle {
    /// The car (a shared handle).
    pub car: Car,
}

/// The label naming a preset that came from Python (in error messages).
const FROM_PYTHON: &str = "<Python>";

fn label_path(label: &str) -> PathBuf {
    PathBuf::from(label)
}

impl PyVehicle {
    fn from_cfg(cfg: VehicleConfig, origin: &Path) -> PyResult<Self> {
        Ok(Self {
            car: Car::from_config(cfg, origin).py_err()?,
        })
    }

    /// The preset.
    pub fn cfg(&self) -> &VehicleConfig {
        self.car.config()
    }

    /// The default preset (for `None` arguments).
    pub fn default_vehicle() -> PyResult<Self> {
        Ok(Self {
            car: Car::defaults().py_err()?,
        })
    }

    /// `vehicle` or the default preset.
    pub fn or_default(vehicle: Option<&PyVehicle>) -> PyResult<Self> {
        match vehicle {
            Some(v) => Ok(v.clone()),
            None => Self::default_vehicle(),
        }
    }

    fn value(&self) -> Value {
        // A struct of numbers, strings and vectors always serializes.
        serde_json::to_value(self.cfg()).unwrap_or(Value::Null)
    }

    /// A preset from a JSON value of the preset's shape (partial: missing
    /// fields take their defaults), validated; `label` names it in errors.
    fn from_json_value(value: Value, label: &str, base_dir: Option<PathBuf>) -> PyResult<Self> {
        let mut cfg: VehicleConfig = from_value(value, &format!("invalid vehicle preset {label}"))?;
        cfg.base_dir = base_dir;
        Self::from_cfg(cfg, &label_path(label))
    }
}

/// Every field path of a preset value (sections and leaves).
fn all_paths(v: &Value, prefix: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    if let Value::Object(m) = v {
        for (k, child) in m {
            prefix.push(k.clone());
            out.push(prefix.clone());
            all_paths(child, prefix, out);
            prefix.pop();
        }
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// Resolve a field name given to `replace`/`get`: a dotted path from the
/// top (`motors.rear.torque_scale`), or any unique trailing part of one
/// (`mass_kg`, `rear.torque_scale`, `weights`). `__` stands for `.`.
fn resolve(tree: &Value, name: &str) -> PyResult<Vec<String>> {
    let dotted = name.replace("__", ".");
    let want: Vec<&str> = dotted.split('.').collect();
    if want.iter().any(|s| s.is_empty()) {
        return Err(PyValueError::new_err(format!(
            "preset field `{name}`: expected a field name such as `mass_kg` or `motors.rear.torque_scale`"
        )));
    }
    let mut paths = Vec::new();
    all_paths(tree, &mut Vec::new(), &mut paths);
    if let Some(p) = paths.iter().find(|p| *p == &want) {
        return Ok(p.clone());
    }
    let matches: Vec<&Vec<String>> = paths
        .iter()
        .filter(|p| p.len() >= want.len() && p[p.len() - want.len()..] == want[..])
        .collect();
    match matches.as_slice() {
        [one] => Ok((*one).clone()),
        [] => {
            let leaf = want[want.len() - 1];
            let mut close: Vec<String> = paths
                .iter()
                .filter(|p| edit_distance(&p[p.len() - 1], leaf) <= 2)
                .map(|p| p.join("."))
                .collect();
            close.truncate(5);
            let hint = if close.is_empty() {
                String::new()
            } else {
                format!("; did you mean {}?", close.join(", "))
            };
            Err(PyValueError::new_err(format!(
                "unknown preset field `{dotted}`{hint} (see Vehicle.to_dict() for all fields)"
            )))
        }
        many => Err(PyValueError::new_err(format!(
            "preset field `{dotted}` is ambiguous: {}; give the dotted name (in a dict, or with `__` for `.`)",
            many.iter().map(|p| p.join(".")).collect::<Vec<_>>().join(", ")
        ))),
    }
}

/// Merge `new` into `old`: mappings field by field (a partial section
/// changes only the fields it names), anything else replaces.
fn merge(old: &mut Value, new: Value) {
    match (old, new) {
        (Value::Object(o), Value::Object(n)) => {
            for (k, v) in n {
                match o.get_mut(&k) {
                    Some(slot) => merge(slot, v),
                    None => {
                        o.insert(k, v);
                    }
                }
            }
        }
        (slot, v) => *slot = v,
    }
}

fn get_path<'a>(tree: &'a Value, path: &[String]) -> Option<&'a Value> {
    path.iter().try_fold(tree, |v, k| v.get(k))
}

fn get_path_mut<'a>(tree: &'a mut Value, path: &[String]) -> Option<&'a mut Value> {
    path.iter().try_fold(tree, |v, k| v.get_mut(k))
}

fn same_car(a: &VehicleConfig, b: &VehicleConfig) -> bool {
    let strip = |c: &VehicleConfig| VehicleConfig {
        base_dir: None,
        source_path: None,
        ..c.clone()
    };
    let maps = |c: &VehicleConfig| {
        [&c.motors.front.map, &c.motors.rear.map].map(|m| {
            if ecodrive::maps::BUILTIN_MAPS.iter().any(|(n, _)| n == m) {
                PathBuf::from(m)
            } else {
                c.resolve_map_path(m)
            }
        })
    };
    strip(a) == strip(b) && maps(a) == maps(b)
}

#[pymethods]
impl PyVehicle {
    /// The built-in default preset (SPEC §9): 1780 kg, MC_AC75 × 0.75 in
    /// front, MC_PM49 × 0.6 at the rear, 150 A·h / 384 V pack.
    #[staticmethod]
    fn defaults() -> PyResult<Self> {
        guard(Self::default_vehicle)
    }

    /// A preset from a TOML file or TOML text.
    ///
    /// ``path_or_text`` is a path (``str`` or ``os.PathLike``) of a preset
    /// file, or the TOML text itself: a ``str`` is taken as text when it
    /// contains a newline or ``=``, or is empty. Fields left out take the
    /// defaults; unknown fields are errors. Relative motor-map paths are
    /// resolved against the file's directory (for text: the current
    /// directory).
    ///
    /// Raises ``OSError`` when the file cannot be read, ``ValueError`` when
    /// its content is invalid (the message names the file and the field, as
    /// the CLI's).
    #[staticmethod]
    fn from_toml(path_or_text: &Bound<'_, PyAny>) -> PyResult<Self> {
        guard(|| {
            let as_text = if path_or_text.is_instance_of::<PyString>() {
                let s: String = path_or_text.extract()?;
                (s.is_empty() || s.contains('\n') || s.contains('=')).then_some(s)
            } else {
                None
            };
            let car = match as_text {
                Some(text) => Car::from_toml_str(&text, Path::new("<TOML text>")).py_err()?,
                None => {
                    let p: PathBuf = path_or_text.extract().map_err(|_| {
                        PyTypeError::new_err("path_or_text: expected a str or os.PathLike")
                    })?;
                    Car::from_file(&p).py_err()?
                }
            };
            Ok(Self { car })
        })
    }

    /// A preset from a (possibly partial) dict of the shape of
    /// :meth:`to_dict`; missing fields take the defaults, unknown fields
    /// are errors (``ValueError`` naming the field).
    #[staticmethod]
    fn from_dict(d: &Bound<'_, PyDict>) -> PyResult<Self> {
        guard(|| Self::from_json_value(to_value(d, &Loc::Root)?, FROM_PYTHON, None))
    }

    /// The whole preset as nested dicts (sections ``vehicle``, ``motors``,
    /// ``battery``, ``surrogate``, ``controller``, ``simulation``), SI units
    /// as the field names say.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        guard(|| to_py(py, self.cfg()))
    }

    /// The preset as TOML text (the format of ``--vehicle FILE``).
    fn to_toml(&self) -> String {
        self.cfg().to_toml()
    }

    /// A changed copy; ``self`` is not modified.
    ///
    /// Fields are named by their dotted path (``"motors.rear.torque_scale"``),
    /// or by any unique trailing part of it (``mass_kg``,
    /// ``rear__torque_scale`` with ``__`` for ``.``). A section given a dict
    /// changes only the fields the dict names (``battery={"capacity_ah":
    /// 100}``). Dotted names go in the optional positional dict::
    ///
    ///     heavy = v.replace(mass_kg=2100)
    ///     big_rear = v.replace({"motors.rear.torque_scale": 0.8}, w1=10.0)
    ///
    /// Raises ``ValueError`` for an unknown or ambiguous name and for a value
    /// outside its domain (the message names the field, as the CLI's).
    #[pyo3(signature = (changes=None, **kwargs))]
    fn replace(
        &self,
        changes: Option<&Bound<'_, PyDict>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        guard(|| {
            let mut tree = self.value();
            for d in [changes, kwargs].into_iter().flatten() {
                for (k, v) in d.iter() {
                    let name: String = k.extract().map_err(|_| {
                        PyTypeError::new_err("replace: field names must be strings")
                    })?;
                    let path = resolve(&tree, &name)?;
                    let joined = path.join(".");
                    let new = to_value(&v, &Loc::Key(&Loc::Root, &joined))?;
                    if let Some(slot) = get_path_mut(&mut tree, &path) {
                        merge(slot, new);
                    }
                }
            }
            Self::from_json_value(tree, "(Vehicle.replace)", self.cfg().base_dir.clone())
        })
    }

    /// The value of one field, named as in :meth:`replace` (a section is
    /// returned as a dict).
    fn get<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        guard(|| {
            let tree = self.value();
            let path = resolve(&tree, name)?;
            to_py(py, &get_path(&tree, &path).cloned().unwrap_or(Value::Null))
        })
    }

    /// The inputs ``(t_front_nm, t_rear_nm, brake_n)`` that hold speed
    /// ``v_mps`` on grade ``grade_rad`` with the 1:1 split rule (how the
    /// closed loop starts the car: its torques at the first update).
    #[pyo3(signature = (v_mps, grade_rad=0.0))]
    fn cruise_inputs(&self, v_mps: f64, grade_rad: f64) -> PyResult<(f64, f64, f64)> {
        if !(v_mps.is_finite() && v_mps >= 0.0 && grade_rad.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "cruise_inputs: expected a speed ≥ 0 and a finite grade, found v_mps = {v_mps}, grade_rad = {grade_rad}"
            )));
        }
        let p = self.car.plant();
        let f = p.vehicle.required_force_n(v_mps, 0.0, grade_rad);
        let s = p.drivetrain.rule_split(v_mps, f);
        Ok((s.t_front_nm, s.t_rear_nm, s.brake_n))
    }

    /// The preset's name.
    #[getter]
    fn name(&self) -> String {
        self.cfg().name.clone()
    }

    /// Vehicle mass, kg.
    #[getter]
    fn mass_kg(&self) -> f64 {
        self.cfg().vehicle.mass_kg
    }

    /// Steps N of the MPC horizon (``controller.horizon_s / controller.dt_s``).
    #[getter]
    fn horizon_steps(&self) -> usize {
        self.cfg().horizon_steps()
    }

    /// Step of the MPC horizon, s (``controller.dt_s``).
    #[getter]
    fn dt_s(&self) -> f64 {
        self.cfg().controller.dt_s
    }

    /// Equal presets describe the same car: every field equal and the motor
    /// maps the same (the directory of a preset file matters only for maps
    /// given by relative path).
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyVehicle>()
            .is_ok_and(|o| same_car(o.get().cfg(), self.cfg()))
    }

    fn __repr__(&self) -> String {
        let c = self.cfg();
        format!(
            "Vehicle(name={:?}, mass_kg={}, front={}×{}, rear={}×{}, battery={} A·h)",
            c.name,
            c.vehicle.mass_kg,
            c.motors.front.map,
            c.motors.front.torque_scale,
            c.motors.rear.map,
            c.motors.rear.torque_scale,
            c.battery.capacity_ah
        )
    }
}
