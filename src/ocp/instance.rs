//! The `ecodrive-ocp/1` instance document (see `docs/OCP_FORMAT.md`), its
//! validation, and an evaluator of the exact mathematics of the format that
//! is independent of any solver (objective and constraint violation of a
//! given trajectory).
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Format tag of an instance document.
pub const OCP_FORMAT: &str = "ecodrive-ocp/1";

/// An instance could not be accepted.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum InstanceError {
    /// The `format` field is not `ecodrive-ocp/1`.
    #[error("field `format`: expected \"{OCP_FORMAT}\", found {0:?}")]
    Format(String),
    /// An array has the wrong length.
    #[error("field `{field}`: expected {expected} values, found {found}")]
    Length {
        /// Field path.
        field: String,
        /// Expected length.
        expected: usize,
        /// Actual length.
        found: usize,
    },
    /// A value is not a finite number.
    #[error("field `{field}`{}: value {value} is not finite", index_text(.index))]
    NotFinite {
        /// Field path.
        field: String,
        /// Array index, if the field is an array.
        index: Option<usize>,
        /// The offending value.
        value: f64,
    },
    /// A value is outside its admissible range or contradicts another.
    #[error("field `{field}`{}: {message}", index_text(.index))]
    Invalid {
        /// Field path.
        field: String,
        /// Array index, if relevant.
        index: Option<usize>,
        /// What was expected.
        message: String,
    },
}

fn index_text(i: &Option<usize>) -> String {
    match i {
        Some(i) => format!(" [index {i}]"),
        None => String::new(),
    }
}

/// Horizon: `n` steps of `dt` seconds.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Horizon {
    /// Number of steps.
    pub n: usize,
    /// Step length, s.
    pub dt: f64,
}

/// Longitudinal vehicle parameters.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Vehicle {
    /// Mass, kg.
    pub mass: f64,
    /// Gravity, m/s².
    pub g: f64,
    /// Rolling-resistance coefficient, 1.
    pub mu_r: f64,
    /// Aerodynamic coefficient `C_D·ρ·A`, kg/m.
    pub k_w: f64,
    /// Lumped drivetrain ratio `ω = ratio·v`, 1/m.
    pub ratio: f64,
    /// Rolling-resistance smoothing speed, m/s.
    pub v_eps: f64,
}

/// Battery (Rint model) parameters.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Battery {
    /// Open-circuit voltage, V.
    pub u_oc: f64,
    /// Internal resistance, Ω.
    pub r_b: f64,
    /// Capacity, A·s.
    pub capacity_as: f64,
    /// Auxiliary power, W.
    #[serde(default)]
    pub p_aux: f64,
    /// Minimum (charging) battery power, W.
    pub p_min: f64,
    /// Maximum (discharging) battery power, W.
    pub p_max: f64,
}

/// Meaning of a motor polynomial.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum PolyKind {
    /// The polynomial is the loss; electric power = ω·T + polynomial.
    Loss,
    /// The polynomial is the whole electric power.
    Power,
}

/// Bivariate motor power polynomial in scaled speed and torque.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MotorPoly {
    /// `loss` or `power`.
    pub kind: PolyKind,
    /// Speed scale, rad/s.
    pub omega_scale: f64,
    /// Torque scale, N·m.
    pub torque_scale: f64,
    /// Terms `[a, b, c]`: `c·(ω/omega_scale)^a·(T/torque_scale)^b`, c in W.
    pub terms: Vec<[f64; 3]>,
}

/// Speed-dependent torque envelope, linear interpolation in ω, constant
/// beyond its ends.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Envelope {
    /// Ascending speeds, rad/s.
    pub omega: Vec<f64>,
    /// Maximum torque at each speed, N·m.
    pub t_max: Vec<f64>,
    /// Minimum (regeneration) torque at each speed, N·m (≤ 0).
    pub t_min: Vec<f64>,
}

/// One motor.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Motor {
    /// Electric power model.
    pub poly: MotorPoly,
    /// Torque envelope.
    pub envelope: Envelope,
}

/// Both motors.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Motors {
    /// Front motor.
    pub front: Motor,
    /// Rear motor.
    pub rear: Motor,
}

/// Bounds.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// Minimum acceleration, m/s².
    pub a_min: f64,
    /// Maximum acceleration, m/s².
    pub a_max: f64,
    /// Maximum friction brake force, N.
    pub f_brake_max: f64,
    /// Maximum torque rate per motor, N·m/s.
    pub torque_rate_max: f64,
    /// Maximum motor speed, rad/s.
    pub omega_max: f64,
    /// Speed limit at k = 0..n, m/s.
    pub v_max: Vec<f64>,
}

/// Car-following parameters.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CarFollowing {
    /// Minimum following distance, m.
    pub d_min: f64,
    /// Maximum following distance, m.
    pub d_max: f64,
    /// Safety time headway, s.
    pub h_min: f64,
    /// Terminal time headway, s.
    pub h_head: f64,
    /// Hard minimum gap, m (`None`: no hard row).
    #[serde(default)]
    pub gap_hard_min: Option<f64>,
}

/// Cost weights.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Weights {
    /// Acceleration weight, s⁴/m².
    pub w1: f64,
    /// Battery power weight, 1/W.
    pub w2: f64,
    /// Terminal gap weight, 1/m².
    pub w3: f64,
    /// Terminal speed weight, s²/m².
    pub w4: f64,
    /// Far-slack weight, 1/m².
    pub w5: f64,
    /// Near-slack weight, 1/m².
    pub w6: f64,
}

/// Initial state and the torques applied now.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Initial {
    /// Position, m.
    pub d: f64,
    /// Speed, m/s.
    pub v: f64,
    /// State of charge, 1.
    pub soc: f64,
    /// Front torque applied now, N·m.
    pub t_front: f64,
    /// Rear torque applied now, N·m.
    pub t_rear: f64,
}

/// Predicted lead vehicle.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Lead {
    /// Rear-bumper position at k = 0..n, m.
    pub d: Vec<f64>,
    /// Speed at k = 0..n, m/s.
    pub v: Vec<f64>,
}

/// Options.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OcpOptions {
    /// Impose `T_f·T_r ≥ 0`.
    #[serde(default = "yes")]
    pub same_sign_torques: bool,
}

fn yes() -> bool {
    true
}

impl Default for OcpOptions {
    fn default() -> Self {
        Self {
            same_sign_torques: true,
        }
    }
}

/// One MPC update's optimal control problem, `ecodrive-ocp/1`. This is the
/// public OCP type: builders fill it, solvers read it.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OcpInstance {
    /// Always `ecodrive-ocp/1`.
    pub format: String,
    /// Horizon.
    pub horizon: Horizon,
    /// Vehicle.
    pub vehicle: Vehicle,
    /// Battery.
    pub battery: Battery,
    /// Motors.
    pub motors: Motors,
    /// Limits.
    pub limits: Limits,
    /// Car following.
    pub car_following: CarFollowing,
    /// Weights.
    pub weights: Weights,
    /// Initial state.
    pub initial: Initial,
    /// Lead prediction.
    pub lead: Lead,
    /// Road grade at k = 0..n−1, rad.
    pub grade: Vec<f64>,
    /// Upper position bound at k = 0..n (null entries: none), m.
    #[serde(default)]
    pub position_upper: Option<Vec<Option<f64>>>,
    /// Lower position bound at k = 0..n (null entries: none), m.
    #[serde(default)]
    pub position_lower: Option<Vec<Option<f64>>>,
    /// Options.
    #[serde(default)]
    pub options: OcpOptions,
}

/// Value and first/second partial derivatives of a motor power in (ω, T).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PowerDerivs {
    /// Power, W.
    pub p: f64,
    /// ∂P/∂ω, W·s.
    pub p_w: f64,
    /// ∂P/∂T, W/(N·m).
    pub p_t: f64,
    /// ∂²P/∂ω².
    pub p_ww: f64,
    /// ∂²P/∂ω∂T.
    pub p_wt: f64,
    /// ∂²P/∂T².
    pub p_tt: f64,
}

const MAX_POW: usize = 24;

impl MotorPoly {
    /// Powers `yⁱ`, `zⁱ` (i < MAX_POW) of the scaled speed and torque.
    fn scaled_powers(&self, omega: f64, t: f64) -> ([f64; MAX_POW], [f64; MAX_POW]) {
        let y = omega / self.omega_scale;
        let z = t / self.torque_scale;
        let mut yp = [1.0f64; MAX_POW];
        let mut zp = [1.0f64; MAX_POW];
        for i in 1..MAX_POW {
            yp[i] = yp[i - 1] * y;
            zp[i] = zp[i - 1] * z;
        }
        (yp, zp)
    }

    /// Electric power, W, at speed `omega` (rad/s) and torque `t` (N·m).
    pub fn power(&self, omega: f64, t: f64) -> f64 {
        // the value part of `power_derivs`, same operations in the same order
        let (yp, zp) = self.scaled_powers(omega, t);
        let mut p = 0.0;
        for term in &self.terms {
            let a = (term[0] as usize).min(MAX_POW - 1);
            let b = (term[1] as usize).min(MAX_POW - 1);
            p += term[2] * yp[a] * zp[b];
        }
        if self.kind == PolyKind::Loss {
            p += omega * t;
        }
        p
    }

    /// Electric power and its first and second derivatives.
    pub fn power_derivs(&self, omega: f64, t: f64) -> PowerDerivs {
        let (yp, zp) = self.scaled_powers(omega, t);
        let (mut p, mut py, mut pz, mut pyy, mut pyz, mut pzz) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for term in &self.terms {
            let a = term[0] as usize;
            let b = term[1] as usize;
            let c = term[2];
            let af = a as f64;
            let bf = b as f64;
            p += c * yp[a] * zp[b];
            if a >= 1 {
                py += c * af * yp[a - 1] * zp[b];
                if a >= 2 {
                    pyy += c * af * (af - 1.0) * yp[a - 2] * zp[b];
                }
                if b >= 1 {
                    pyz += c * af * bf * yp[a - 1] * zp[b - 1];
                }
            }
            if b >= 1 {
                pz += c * bf * yp[a] * zp[b - 1];
                if b >= 2 {
                    pzz += c * bf * (bf - 1.0) * yp[a] * zp[b - 2];
                }
            }
        }
        let sw = 1.0 / self.omega_scale;
        let st = 1.0 / self.torque_scale;
        let mut d = PowerDerivs {
            p,
            p_w: py * sw,
            p_t: pz * st,
            p_ww: pyy * sw * sw,
            p_wt: pyz * sw * st,
            p_tt: pzz * st * st,
        };
        if self.kind == PolyKind::Loss {
            d.p += omega * t;
            d.p_w += t;
            d.p_t += omega;
            d.p_wt += 1.0;
        }
        d
    }
}

/// Where `x` falls in ascending `xs` (non-empty): before or at the first
/// breakpoint, at or after the last, or inside segment `[lo, lo + 1]`
/// (`xs[lo] <= x < xs[lo + 1]`, found by binary search).
enum Segment {
    First,
    Last,
    Inside(usize),
}

fn segment(xs: &[f64], x: f64) -> Segment {
    let n = xs.len();
    if n == 1 || x <= xs[0] {
        return Segment::First;
    }
    if x >= xs[n - 1] {
        return Segment::Last;
    }
    let mut lo = 0;
    let mut hi = n - 1;
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if xs[mid] <= x {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Segment::Inside(lo)
}

/// Linear interpolation in ascending `xs`, constant beyond the ends.
/// Returns value and slope (slope of the segment to the right at a
/// breakpoint, 0 beyond the ends).
pub fn interp(xs: &[f64], ys: &[f64], x: f64) -> (f64, f64) {
    match segment(xs, x) {
        Segment::First => (ys[0], 0.0),
        Segment::Last => (ys[xs.len() - 1], 0.0),
        Segment::Inside(lo) => {
            let hi = lo + 1;
            let slope = (ys[hi] - ys[lo]) / (xs[hi] - xs[lo]);
            (ys[lo] + slope * (x - xs[lo]), slope)
        }
    }
}

/// [`interp`] of two tables on the same abscissae with one search:
/// `(interp(xs, ya, x), interp(xs, yb, x))`, bitwise.
pub fn interp2(xs: &[f64], ya: &[f64], yb: &[f64], x: f64) -> ((f64, f64), (f64, f64)) {
    let n = xs.len();
    if n == 0 || ya.len() != n || yb.len() != n {
        return (interp(xs, ya, x), interp(xs, yb, x));
    }
    match segment(xs, x) {
        Segment::First => ((ya[0], 0.0), (yb[0], 0.0)),
        Segment::Last => ((ya[n - 1], 0.0), (yb[n - 1], 0.0)),
        Segment::Inside(lo) => {
            let hi = lo + 1;
            let dx = xs[hi] - xs[lo];
            let sa = (ya[hi] - ya[lo]) / dx;
            let sb = (yb[hi] - yb[lo]) / dx;
            (
                (ya[lo] + sa * (x - xs[lo]), sa),
                (yb[lo] + sb * (x - xs[lo]), sb),
            )
        }
    }
}

impl Envelope {
    /// `(t_max_at(omega), t_min_at(omega))` with one segment search.
    pub fn both_at(&self, omega: f64) -> ((f64, f64), (f64, f64)) {
        interp2(&self.omega, &self.t_max, &self.t_min, omega)
    }
    /// Maximum torque (N·m) and its slope in ω at speed `omega`.
    pub fn t_max_at(&self, omega: f64) -> (f64, f64) {
        interp(&self.omega, &self.t_max, omega)
    }
    /// Minimum torque (N·m) and its slope in ω at speed `omega`.
    pub fn t_min_at(&self, omega: f64) -> (f64, f64) {
        interp(&self.omega, &self.t_min, omega)
    }
}

/// A trajectory in the units of the format: `x = [d, v, soc]` (k = 0..n),
/// `u = [t_front, t_rear, f_brake]` (k = 0..n−1), `s = [s1, s2]` (k = 1..n,
/// stored at index k−1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// States.
    pub x: Vec<[f64; 3]>,
    /// Inputs.
    pub u: Vec<[f64; 3]>,
    /// Slacks.
    pub s: Vec<[f64; 2]>,
}

/// Result of evaluating a trajectory against an instance.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Objective `J`.
    pub objective: f64,
    /// Largest violation of any constraint (incl. dynamics residuals and
    /// same-sign when enabled), in that constraint's own units.
    pub max_violation: f64,
    /// Name and index of the worst constraint.
    pub worst: String,
}

fn check_finite(field: &str, index: Option<usize>, v: f64) -> Result<(), InstanceError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(InstanceError::NotFinite {
            field: field.to_string(),
            index,
            value: v,
        })
    }
}

fn check_len(field: &str, expected: usize, found: usize) -> Result<(), InstanceError> {
    if expected == found {
        Ok(())
    } else {
        Err(InstanceError::Length {
            field: field.to_string(),
            expected,
            found,
        })
    }
}

fn invalid(field: &str, index: Option<usize>, message: impl Into<String>) -> InstanceError {
    InstanceError::Invalid {
        field: field.to_string(),
        index,
        message: message.into(),
    }
}

fn check_array(field: &str, xs: &[f64]) -> Result<(), InstanceError> {
    for (i, &v) in xs.iter().enumerate() {
        check_finite(field, Some(i), v)?;
    }
    Ok(())
}

fn validate_motor(name: &str, m: &Motor) -> Result<(), InstanceError> {
    let p = &m.poly;
    let f = |s: &str| format!("motors.{name}.{s}");
    check_finite(&f("poly.omega_scale"), None, p.omega_scale)?;
    check_finite(&f("poly.torque_scale"), None, p.torque_scale)?;
    if p.omega_scale <= 0.0 {
        return Err(invalid(&f("poly.omega_scale"), None, "expected > 0"));
    }
    if p.torque_scale <= 0.0 {
        return Err(invalid(&f("poly.torque_scale"), None, "expected > 0"));
    }
    for (i, t) in p.terms.iter().enumerate() {
        for (j, &v) in t.iter().enumerate() {
            check_finite(&f("poly.terms"), Some(i), v)?;
            if j < 2 && (v < 0.0 || v.fract() != 0.0 || v >= MAX_POW as f64) {
                return Err(invalid(
                    &f("poly.terms"),
                    Some(i),
                    format!("exponent {v}: expected an integer in 0..{}", MAX_POW - 1),
                ));
            }
        }
    }
    let e = &m.envelope;
    let n = e.omega.len();
    if n == 0 {
        return Err(invalid(
            &f("envelope.omega"),
            None,
            "expected at least 1 value",
        ));
    }
    check_len(&f("envelope.t_max"), n, e.t_max.len())?;
    check_len(&f("envelope.t_min"), n, e.t_min.len())?;
    check_array(&f("envelope.omega"), &e.omega)?;
    check_array(&f("envelope.t_max"), &e.t_max)?;
    check_array(&f("envelope.t_min"), &e.t_min)?;
    for i in 1..n {
        if e.omega[i] <= e.omega[i - 1] {
            return Err(invalid(
                &f("envelope.omega"),
                Some(i),
                "expected strictly ascending speeds",
            ));
        }
    }
    for i in 0..n {
        if e.t_max[i] < 0.0 {
            return Err(invalid(
                &f("envelope.t_max"),
                Some(i),
                format!("{} < 0: expected t_max ≥ 0", e.t_max[i]),
            ));
        }
        if e.t_min[i] > 0.0 {
            return Err(invalid(
                &f("envelope.t_min"),
                Some(i),
                format!("{} > 0: expected t_min ≤ 0", e.t_min[i]),
            ));
        }
    }
    Ok(())
}

impl OcpInstance {
    /// Parse and validate a JSON document.
    pub fn from_json(text: &str) -> Result<Self, OcpReadError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let inst: OcpInstance = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            OcpReadError::Json {
                path,
                source: e.into_inner(),
            }
        })?;
        inst.validate().map_err(OcpReadError::Invalid)?;
        Ok(inst)
    }

    /// Number of steps.
    pub fn n(&self) -> usize {
        self.horizon.n
    }

    /// Check lengths, finiteness and consistency of all fields.
    pub fn validate(&self) -> Result<(), InstanceError> {
        if self.format != OCP_FORMAT {
            return Err(InstanceError::Format(self.format.clone()));
        }
        let n = self.horizon.n;
        if n == 0 {
            return Err(invalid("horizon.n", None, "expected ≥ 1"));
        }
        if n > crate::limits::MAX_HORIZON_STEPS {
            return Err(invalid(
                "horizon.n",
                None,
                format!(
                    "{n}: expected at most {} steps (MAX_HORIZON_STEPS in ecodrive::limits)",
                    crate::limits::MAX_HORIZON_STEPS
                ),
            ));
        }
        check_finite("horizon.dt", None, self.horizon.dt)?;
        if self.horizon.dt <= 0.0 {
            return Err(invalid("horizon.dt", None, "expected > 0"));
        }
        let v = &self.vehicle;
        for (name, val) in [
            ("vehicle.mass", v.mass),
            ("vehicle.g", v.g),
            ("vehicle.mu_r", v.mu_r),
            ("vehicle.k_w", v.k_w),
            ("vehicle.ratio", v.ratio),
            ("vehicle.v_eps", v.v_eps),
        ] {
            check_finite(name, None, val)?;
        }
        for (name, val) in [
            ("vehicle.mass", v.mass),
            ("vehicle.ratio", v.ratio),
            ("vehicle.v_eps", v.v_eps),
        ] {
            if val <= 0.0 {
                return Err(invalid(name, None, "expected > 0"));
            }
        }
        let b = &self.battery;
        for (name, val) in [
            ("battery.u_oc", b.u_oc),
            ("battery.r_b", b.r_b),
            ("battery.capacity_as", b.capacity_as),
            ("battery.p_aux", b.p_aux),
            ("battery.p_min", b.p_min),
            ("battery.p_max", b.p_max),
        ] {
            check_finite(name, None, val)?;
        }
        for (name, val) in [
            ("battery.u_oc", b.u_oc),
            ("battery.r_b", b.r_b),
            ("battery.capacity_as", b.capacity_as),
        ] {
            if val <= 0.0 {
                return Err(invalid(name, None, "expected > 0"));
            }
        }
        if b.p_min > b.p_max {
            return Err(invalid(
                "battery.p_min",
                None,
                format!("p_min {} > p_max {}", b.p_min, b.p_max),
            ));
        }
        let p_lim = b.u_oc * b.u_oc / (4.0 * b.r_b);
        if b.p_max >= p_lim {
            return Err(invalid(
                "battery.p_max",
                None,
                format!(
                    "{} W: expected < u_oc²/(4·r_b) = {p_lim} W (square-root domain)",
                    b.p_max
                ),
            ));
        }
        validate_motor("front", &self.motors.front)?;
        validate_motor("rear", &self.motors.rear)?;
        let l = &self.limits;
        for (name, val) in [
            ("limits.a_min", l.a_min),
            ("limits.a_max", l.a_max),
            ("limits.f_brake_max", l.f_brake_max),
            ("limits.torque_rate_max", l.torque_rate_max),
            ("limits.omega_max", l.omega_max),
        ] {
            check_finite(name, None, val)?;
        }
        if l.a_min > l.a_max {
            return Err(invalid(
                "limits.a_min",
                None,
                format!("a_min {} > a_max {}", l.a_min, l.a_max),
            ));
        }
        if l.f_brake_max < 0.0 {
            return Err(invalid("limits.f_brake_max", None, "expected ≥ 0"));
        }
        if l.torque_rate_max < 0.0 {
            return Err(invalid("limits.torque_rate_max", None, "expected ≥ 0"));
        }
        if l.omega_max < 0.0 {
            return Err(invalid("limits.omega_max", None, "expected ≥ 0"));
        }
        check_len("limits.v_max", n + 1, l.v_max.len())?;
        check_array("limits.v_max", &l.v_max)?;
        for (i, &vm) in l.v_max.iter().enumerate() {
            if vm < 0.0 {
                return Err(invalid(
                    "limits.v_max",
                    Some(i),
                    format!("{vm} < 0: expected ≥ 0"),
                ));
            }
        }
        let c = &self.car_following;
        for (name, val) in [
            ("car_following.d_min", c.d_min),
            ("car_following.d_max", c.d_max),
            ("car_following.h_min", c.h_min),
            ("car_following.h_head", c.h_head),
        ] {
            check_finite(name, None, val)?;
        }
        if let Some(g) = c.gap_hard_min {
            check_finite("car_following.gap_hard_min", None, g)?;
        }
        let w = &self.weights;
        for (name, val) in [
            ("weights.w1", w.w1),
            ("weights.w2", w.w2),
            ("weights.w3", w.w3),
            ("weights.w4", w.w4),
            ("weights.w5", w.w5),
            ("weights.w6", w.w6),
        ] {
            check_finite(name, None, val)?;
            if name != "weights.w2" && val < 0.0 {
                return Err(invalid(name, None, "expected ≥ 0"));
            }
        }
        let i0 = &self.initial;
        for (name, val) in [
            ("initial.d", i0.d),
            ("initial.v", i0.v),
            ("initial.soc", i0.soc),
            ("initial.t_front", i0.t_front),
            ("initial.t_rear", i0.t_rear),
        ] {
            check_finite(name, None, val)?;
        }
        check_len("lead.d", n + 1, self.lead.d.len())?;
        check_len("lead.v", n + 1, self.lead.v.len())?;
        check_array("lead.d", &self.lead.d)?;
        check_array("lead.v", &self.lead.v)?;
        check_len("grade", n, self.grade.len())?;
        check_array("grade", &self.grade)?;
        for (name, arr) in [
            ("position_upper", &self.position_upper),
            ("position_lower", &self.position_lower),
        ] {
            if let Some(a) = arr {
                check_len(name, n + 1, a.len())?;
                for (i, v) in a.iter().enumerate() {
                    if let Some(v) = v {
                        check_finite(name, Some(i), *v)?;
                    }
                }
            }
        }
        if let (Some(up), Some(lo)) = (&self.position_upper, &self.position_lower) {
            for k in 0..=n {
                if let (Some(u), Some(l)) = (up[k], lo[k]) {
                    if l > u {
                        return Err(invalid(
                            "position_lower",
                            Some(k),
                            format!("lower bound {l} > position_upper {u}"),
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// Acceleration `a_k` (m/s²) at speed `v`, torques (N·m), brake force (N),
    /// on stage `k`'s grade.
    pub fn accel(&self, k: usize, v: f64, tf: f64, tr: f64, fb: f64) -> f64 {
        let p = &self.vehicle;
        let phi = self.grade[k];
        (p.ratio * (tf + tr)
            - fb
            - p.mass * p.g * phi.sin()
            - p.mu_r * p.mass * p.g * phi.cos() * (v / p.v_eps).tanh()
            - 0.5 * p.k_w * v * v)
            / p.mass
    }

    /// Battery power `P_k` (W) at speed `v` and torques.
    pub fn battery_power(&self, v: f64, tf: f64, tr: f64) -> f64 {
        let w = self.vehicle.ratio * v;
        self.motors.front.poly.power(w, tf)
            + self.motors.rear.poly.power(w, tr)
            + self.battery.p_aux
    }

    /// Battery current (A) at battery power `p` (W); NaN outside the
    /// square-root domain.
    pub fn battery_current(&self, p: f64) -> f64 {
        let b = &self.battery;
        (b.u_oc - (b.u_oc * b.u_oc - 4.0 * p * b.r_b).sqrt()) / (2.0 * b.r_b)
    }

    /// Upper position bound from the hard gap and `position_upper` at `k`.
    pub fn d_upper(&self, k: usize) -> f64 {
        let mut ub = f64::INFINITY;
        if let Some(g) = self.car_following.gap_hard_min {
            ub = ub.min(self.lead.d[k] - g);
        }
        if let Some(pu) = &self.position_upper {
            if let Some(p) = pu[k] {
                ub = ub.min(p);
            }
        }
        ub
    }

    /// A lower bound of the objective `J` over the feasible set, from
    /// reachability alone (no solve): the position at step k is at most
    /// `D_k = min(d_upper(k), reach_k)`, where `reach` accelerates at
    /// `a_max` from the initial state within `v_max`; so the far-band slack
    /// is at least `lead.d[k] − d_max − D_k` and the terminal gap term at
    /// least its value at `(D_n, v_max[n])` when that is positive; the power
    /// term is at least `w2·n·p_min` (a row of the problem, valid for any
    /// surrogate); the other terms are ≥ 0. Used to skip a signal-window
    /// candidate that cannot beat one already solved (SPEC §11.3). Returns
    /// −∞ if the instance is malformed.
    pub fn objective_lower_bound(&self) -> f64 {
        let n = self.n();
        let dt = self.horizon.dt;
        let w = &self.weights;
        let cf = &self.car_following;
        if self.lead.d.len() != n + 1 || self.limits.v_max.len() != n + 1 {
            return f64::NEG_INFINITY;
        }
        let (mut reach, mut v) = (self.initial.d, self.initial.v.max(0.0));
        let mut lb = w.w2 * n as f64 * self.battery.p_min.min(0.0);
        let mut d_n = reach;
        for k in 1..=n {
            reach += dt * v;
            v = (v + dt * self.limits.a_max)
                .min(self.limits.v_max[k])
                .max(0.0);
            let dk = self.d_upper(k).min(reach);
            let s1 = self.lead.d[k] - cf.d_max - dk;
            if s1 > 0.0 {
                lb += w.w5 * s1 * s1;
            }
            d_n = dk;
        }
        let term = self.lead.d[n] - d_n - cf.h_head * self.limits.v_max[n] - cf.d_min;
        if term > 0.0 {
            lb += w.w3 * term * term;
        }
        if lb.is_nan() {
            f64::NEG_INFINITY
        } else {
            lb
        }
    }

    /// Lower position bound from `position_lower` at `k`.
    pub fn d_lower(&self, k: usize) -> f64 {
        if let Some(pl) = &self.position_lower {
            if let Some(p) = pl[k] {
                return p;
            }
        }
        f64::NEG_INFINITY
    }

    /// Simulate the dynamics from `initial` with the given inputs; returns
    /// the states `[d, v, soc]` at k = 0..n.
    pub fn rollout(&self, u: &[[f64; 3]]) -> Vec<[f64; 3]> {
        let dt = self.horizon.dt;
        let mut x = Vec::with_capacity(u.len() + 1);
        let mut s = [self.initial.d, self.initial.v, self.initial.soc];
        x.push(s);
        for (k, &[tf, tr, fb]) in u.iter().enumerate() {
            let [d, v, soc] = s;
            let a = self.accel(k, v, tf, tr, fb);
            let p = self.battery_power(v, tf, tr);
            let i = self.battery_current(p);
            s = [
                d + dt * v,
                v + dt * a,
                soc - dt * i / self.battery.capacity_as,
            ];
            x.push(s);
        }
        x
    }

    /// Evaluate objective and the largest constraint violation of a
    /// trajectory, directly from the format's definition. Lengths must be
    /// n+1, n, n; otherwise the violation is infinite.
    pub fn evaluate(&self, t: &Trajectory) -> Evaluation {
        let n = self.n();
        if t.x.len() != n + 1 || t.u.len() != n || t.s.len() != n {
            return Evaluation {
                objective: f64::NAN,
                max_violation: f64::INFINITY,
                worst: "array lengths".into(),
            };
        }
        let dt = self.horizon.dt;
        let l = &self.limits;
        let cf = &self.car_following;
        let w = &self.weights;
        let mut worst = String::new();
        let mut maxv = 0.0f64;
        let mut viol = |v: f64, name: &str, k: usize| {
            let v = if v.is_nan() { f64::INFINITY } else { v };
            if v > maxv {
                maxv = v;
                worst = format!("{name} at k={k}");
            }
        };
        let mut j = 0.0;
        let x0 = [self.initial.d, self.initial.v, self.initial.soc];
        for i in 0..3 {
            viol((t.x[0][i] - x0[i]).abs(), "initial state", 0);
        }
        let mut tprev = [self.initial.t_front, self.initial.t_rear];
        for k in 0..n {
            let [d, v, soc] = t.x[k];
            let [tf, tr, fb] = t.u[k];
            let a = self.accel(k, v, tf, tr, fb);
            let p = self.battery_power(v, tf, tr);
            let cur = self.battery_current(p);
            j += w.w1 * a * a + w.w2 * p;
            let [d_next, v_next, soc_next] = t.x[k + 1];
            viol((d_next - (d + dt * v)).abs(), "dynamics d", k);
            viol((v_next - (v + dt * a)).abs(), "dynamics v", k);
            viol(
                (soc_next - (soc - dt * cur / self.battery.capacity_as)).abs(),
                "dynamics soc",
                k,
            );
            viol(l.a_min - a, "a_min", k);
            viol(a - l.a_max, "a_max", k);
            viol(-fb, "f_brake ≥ 0", k);
            viol(fb - l.f_brake_max, "f_brake_max", k);
            let om = self.vehicle.ratio * v;
            for (i, (tq, m)) in [(tf, &self.motors.front), (tr, &self.motors.rear)]
                .into_iter()
                .enumerate()
            {
                viol(tq - m.envelope.t_max_at(om).0, "t_max", k);
                viol(m.envelope.t_min_at(om).0 - tq, "t_min", k);
                viol(
                    (tq - tprev[i]).abs() - l.torque_rate_max * dt,
                    "torque rate",
                    k,
                );
            }
            tprev = [tf, tr];
            viol(self.battery.p_min - p, "p_min", k);
            viol(p - self.battery.p_max, "p_max", k);
            if self.options.same_sign_torques {
                viol(-(tf * tr), "same-sign torques", k);
            }
        }
        for k in 1..=n {
            let [d, v, soc] = t.x[k];
            let [s1, s2] = t.s[k - 1];
            viol(-v, "v ≥ 0", k);
            viol(v - l.v_max[k], "v_max", k);
            viol(self.vehicle.ratio * v - l.omega_max, "omega_max", k);
            viol(-soc, "soc ≥ 0", k);
            viol(soc - 1.0, "soc ≤ 1", k);
            viol(-s1, "s1 ≥ 0", k);
            viol(-s2, "s2 ≥ 0", k);
            let ld = self.lead.d[k];
            viol(ld - cf.d_max - s1 - d, "car following far", k);
            viol(
                d - (ld - (cf.d_min + cf.h_min * v) + s2),
                "car following near",
                k,
            );
            viol(d - self.d_upper(k), "position upper / hard gap", k);
            viol(self.d_lower(k) - d, "position lower", k);
            j += w.w5 * s1 * s1 + w.w6 * s2 * s2;
        }
        let [dn, vn, _] = t.x[n];
        let gap = self.lead.d[n] - dn - cf.h_head * self.lead.v[n] - cf.d_min;
        j += w.w3 * gap * gap + w.w4 * (vn - self.lead.v[n]).powi(2);
        Evaluation {
            objective: j,
            max_violation: maxv,
            worst,
        }
    }
}

/// Reading an instance failed.
#[derive(Debug, Error)]
pub enum OcpReadError {
    /// Not valid JSON, a wrong field type or an unknown field.
    #[error("instance JSON: field `{path}`: {source}")]
    Json {
        /// Path of the offending field (`.` for the document itself).
        path: String,
        /// The parser's message (line, column, what was expected).
        #[source]
        source: serde_json::Error,
    },
    /// Parsed but invalid.
    #[error("invalid instance: {0}")]
    Invalid(InstanceError),
}
