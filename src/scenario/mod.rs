//! Traffic scenarios: a connected lead vehicle's trajectory along a route
//! with signalized intersections, the speed limit and the grade.
//!
//! A [`Scenario`] is what the closed-loop simulator follows. It comes from
//!
//! - a scenario file (`ecodrive-scenario/1`, JSON, optionally gzip'd; see
//!   `docs/SCENARIO_FORMAT.md`), loaded with [`load`] or [`Scenario::from_path`];
//! - a built-in scenario embedded in the binary ([`builtin_names`]), generated
//!   from the SUMO corridor of `tools/sumo/`;
//! - a SUMO run of the user's own ([`sumo::import`]);
//! - a speed trace such as an EPA drive cycle ([`Scenario::from_speed_trace`]).
//!
//! # Conventions
//!
//! - Units are SI: s, m, m/s, m/s², rad.
//! - Time `t` starts at 0 at the lead's first sample and is evenly spaced
//!   (`dt_s`, 0.1 s for the built-ins).
//! - Position `d` is the lead's **front bumper** along the route, in m from
//!   the route start (for SUMO: the start of the first lane of the vehicle's
//!   route). The rear bumper is `d − lead_length_m`. Positions before the
//!   route start (negative, e.g. the ego 40 m behind) are valid: the speed
//!   limit and the grade extend their first value backwards.
//! - A signal's `stop_line_m` is on the same axis as `d`; the lead crosses
//!   the stop line when its front bumper passes it.
//!
//! Loading validates everything (see [`validate`]); a violation is a
//! [`ScenarioError`] naming the file, the row or element, and the field.
//!
//! # Example
//!
//! ```
//! use ecodrive::scenario::{self, SignalState};
//!
//! let sc = scenario::load("analog-10196").unwrap(); // or a file path
//! assert_eq!(sc.reference_analog.as_deref(), Some("10196"));
//! assert!((sc.dt_s() - 0.1).abs() < 1e-12);
//! let lead = sc.lead_at(12.3); // interpolated t, d, v, a
//! let _rear_bumper_m = lead.d - sc.lead_length_m;
//! let next = sc.signals.iter().find(|s| s.stop_line_m > lead.d).unwrap();
//! let _must_stop = next.state_at(12.3) != SignalState::Green;
//! let _v_max = sc.speed_limit_at(lead.d);
//! let _phi = sc.grade_at(lead.d);
//! ```

pub mod audit;
mod builtin;
pub mod format;
#[cfg(feature = "figures")]
pub mod plot;
mod road;
#[cfg(feature = "sumo")]
pub mod sumo;
pub mod validate;

use serde::{Deserialize, Serialize};
use std::path::Path;

pub use audit::{audit, AuditLimits, AuditReport};
pub use builtin::{builtin, builtin_names, cycle_names};
pub use road::Road;

/// The reference-analog set: (reference vehicle id, built-in scenario name,
/// reference trip duration in s) for the four vehicles of docs/SPEC.md §10.
/// Each built-in carries the same designation in
/// [`Scenario::reference_analog`].
pub const REFERENCE_ANALOGS: [(&str, &str, f64); 4] = [
    ("101", "analog-101", 163.4),
    ("9799", "analog-9799", 293.7),
    ("10196", "analog-10196", 363.9),
    ("11084", "analog-11084", 303.9),
];

/// Version tag of the scenario file format written by this crate.
pub const FORMAT_VERSION: &str = "ecodrive-scenario/1";

/// Error while reading, validating or importing a scenario. Every variant
/// names the file (or built-in name) it is about.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read or written.
    #[error("{file}: {source}")]
    Io {
        /// File concerned.
        file: String,
        /// Underlying I/O error.
        source: std::io::Error,
    },
    /// The file is not well-formed (JSON or XML syntax, truncated, wrong type).
    #[error("{file}: {location}: {message}")]
    Syntax {
        /// File concerned.
        file: String,
        /// Where: "line L column C" or "byte offset N".
        location: String,
        /// What went wrong.
        message: String,
    },
    /// A value violates the format's rules.
    #[error("{file}: {element}: field `{field}`: expected {expected}, found {found}")]
    Invalid {
        /// File concerned.
        file: String,
        /// Element or row, e.g. `lead.samples[57]` or `signals[2].intervals[4]`.
        element: String,
        /// Field name, e.g. `t_s`.
        field: String,
        /// What the format requires.
        expected: String,
        /// What the file holds.
        found: String,
    },
    /// No built-in scenario and no file of that name.
    #[error("unknown scenario `{name}`: not a built-in ({available}) and no such file")]
    Unknown {
        /// The name asked for.
        name: String,
        /// Comma-separated built-in names.
        available: String,
    },
    /// The vehicle does not occur in the FCD file.
    #[error("{file}: vehicle `{vehicle}` not found in the FCD records{hint}")]
    UnknownVehicle {
        /// FCD file.
        file: String,
        /// Vehicle id asked for.
        vehicle: String,
        /// Extra help, e.g. a few ids that do occur.
        hint: String,
    },
    /// The vehicle's route passes no traffic light.
    #[error("vehicle `{vehicle}` never meets a traffic light on its route (lanes {route})")]
    NoSignal {
        /// Vehicle id.
        vehicle: String,
        /// Abbreviated lane sequence of its route.
        route: String,
    },
    /// The input files do not fit together (e.g. FCD lanes missing in the net).
    #[error("{file}: {message}")]
    Inconsistent {
        /// File where the inconsistency shows.
        file: String,
        /// What does not fit.
        message: String,
    },
}

impl ScenarioError {
    pub(crate) fn invalid(
        file: &str,
        element: impl Into<String>,
        field: &str,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Self {
        Self::Invalid {
            file: file.to_string(),
            element: element.into(),
            field: field.to_string(),
            expected: expected.into(),
            found: found.into(),
        }
    }
}

/// One sample of the lead vehicle's trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LeadSample {
    /// Time since the scenario start, s.
    pub t: f64,
    /// Front-bumper position along the route, m.
    pub d: f64,
    /// Speed, m/s (≥ 0).
    pub v: f64,
    /// Acceleration, m/s².
    pub a: f64,
}

/// Colour of the signal for the lead's movement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SignalState {
    /// Go (SUMO `G`, `g`, and `o`/`O` = signal off).
    Green,
    /// Amber (SUMO `y`, `Y`).
    Yellow,
    /// Stop (SUMO `r`, `R`, `u` red-yellow, `s` stop-then-go).
    Red,
}

impl SignalState {
    /// Lower-case name as written in scenario files.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Green => "green",
            Self::Yellow => "yellow",
            Self::Red => "red",
        }
    }
}

/// A half-open interval `[start_s, end_s)` of constant signal state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SignalInterval {
    /// Start, s (scenario time).
    pub start_s: f64,
    /// End, s (exclusive).
    pub end_s: f64,
    /// State during the interval.
    pub state: SignalState,
}

/// A signalized stop line on the route and the timeline of the movement the
/// lead uses there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Signal {
    /// Identifier (SUMO: `tlsID:linkIndex`).
    pub id: String,
    /// Stop-line position along the route, m (same axis as the lead's `d`).
    pub stop_line_m: f64,
    /// Contiguous intervals ordered in time covering at least
    /// `[0, duration_s]` of the scenario.
    pub intervals: Vec<SignalInterval>,
}

impl Signal {
    /// State at time `t` (s). Intervals are half-open `[start, end)`; before
    /// the first interval the first state holds, from the end of the last
    /// one the last state holds (the file's intervals cover the trip, so
    /// this only matters for look-ahead past the end).
    pub fn state_at(&self, t: f64) -> SignalState {
        let i = self.intervals.partition_point(|iv| iv.end_s <= t);
        match self.intervals.get(i) {
            Some(iv) => iv.state,
            None => self
                .intervals
                .last()
                .map(|iv| iv.state)
                .unwrap_or(SignalState::Green),
        }
    }

    /// The interval containing `t`, if any.
    pub fn interval_at(&self, t: f64) -> Option<&SignalInterval> {
        let i = self.intervals.partition_point(|iv| iv.end_s <= t);
        self.intervals.get(i).filter(|iv| iv.start_s <= t)
    }

    /// The signal's last full cycle, s: the time between the starts of its
    /// last two green intervals (None with fewer than two).
    pub fn last_cycle_s(&self) -> Option<f64> {
        let greens: Vec<usize> = (0..self.intervals.len())
            .filter(|&i| self.intervals[i].state == SignalState::Green)
            .collect();
        match greens.as_slice() {
            [.., a, b] => {
                let p = self.intervals[*b].start_s - self.intervals[*a].start_s;
                (p > 0.0).then_some(p)
            }
            _ => None,
        }
    }

    /// Extend the timeline to at least `until_s` by repeating its last full
    /// cycle (from the start of the second-to-last green to the start of the
    /// last one, see [`Signal::last_cycle_s`]) after the recorded end.
    /// Returns the cycle used, or `None` when the timeline already covers
    /// `until_s` or has no full cycle (then the last state keeps holding, as
    /// [`Signal::state_at`] says).
    pub fn extend_periodically(&mut self, until_s: f64) -> Option<f64> {
        let end = self.intervals.last()?.end_s;
        if end >= until_s {
            return None;
        }
        let period = self.last_cycle_s()?;
        let last_green = (0..self.intervals.len())
            .rev()
            .find(|&i| self.intervals[i].state == SignalState::Green)?;
        let t_green = self.intervals[last_green].start_s;
        let template: Vec<SignalInterval> = self
            .intervals
            .iter()
            .filter(|iv| iv.end_s > t_green - period && iv.start_s < t_green)
            .map(|iv| SignalInterval {
                start_s: iv.start_s.max(t_green - period),
                end_s: iv.end_s.min(t_green),
                state: iv.state,
            })
            .collect();
        let mut m = 1.0;
        // A cycle so short that the extension would exceed the interval
        // limit is not extended (the last state holds, as documented above).
        if (until_s - end) / period > crate::limits::MAX_SIGNAL_INTERVALS as f64 {
            return None;
        }
        while self.intervals.last().map_or(until_s, |iv| iv.end_s) < until_s {
            for iv in &template {
                let (a, b) = (iv.start_s + m * period, iv.end_s + m * period);
                let last = self.intervals.last_mut()?;
                if b <= last.end_s {
                    continue;
                }
                let a = a.max(last.end_s);
                if last.state == iv.state {
                    last.end_s = b;
                } else {
                    self.intervals.push(SignalInterval {
                        start_s: a,
                        end_s: b,
                        state: iv.state,
                    });
                }
            }
            m += 1.0;
        }
        Some(period)
    }

    /// Time range covered by the intervals, s.
    pub fn coverage(&self) -> Option<(f64, f64)> {
        Some((
            self.intervals.first()?.start_s,
            self.intervals.last()?.end_s,
        ))
    }
}

/// One piece of a piecewise-constant profile along the route: `value` holds
/// from `from_m` up to the next piece's `from_m`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RoutePiece {
    /// Start position along the route, m.
    pub from_m: f64,
    /// Value (m/s for the speed limit, rad for the grade).
    pub value: f64,
}

/// Piecewise-constant function of route position. The first piece also
/// holds before its `from_m`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RouteProfile {
    /// Pieces with strictly increasing `from_m`.
    pub pieces: Vec<RoutePiece>,
}

impl RouteProfile {
    /// A profile with one value everywhere.
    pub fn constant(value: f64) -> Self {
        Self {
            pieces: vec![RoutePiece { from_m: 0.0, value }],
        }
    }

    /// Value at route position `d` (m); `default` when the profile is empty.
    pub fn at(&self, d: f64, default: f64) -> f64 {
        let i = self.pieces.partition_point(|p| p.from_m <= d);
        if i == 0 {
            self.pieces.first().map(|p| p.value).unwrap_or(default)
        } else {
            self.pieces[i - 1].value
        }
    }

    /// Build from (start position, value) pairs, merging consecutive equal
    /// values and dropping zero-length pieces.
    pub fn from_pairs(pairs: impl IntoIterator<Item = (f64, f64)>) -> Self {
        let mut pieces: Vec<RoutePiece> = Vec::new();
        for (from_m, value) in pairs {
            if let Some(last) = pieces.last_mut() {
                if (last.from_m - from_m).abs() < 1e-9 {
                    last.value = value;
                    continue;
                }
            }
            pieces.push(RoutePiece { from_m, value });
        }
        // merge equal neighbours (after the overwrite above)
        let mut merged: Vec<RoutePiece> = Vec::new();
        for p in pieces {
            match merged.last() {
                Some(last) if (last.value - p.value).abs() < 1e-12 => {}
                _ => merged.push(p),
            }
        }
        Self { pieces: merged }
    }
}

/// Where a scenario comes from.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Metadata {
    /// Kind of source: `sumo`, `drive-cycle`, `synthetic`, … (free text).
    pub source: String,
    /// Command that generated the data, for reproducibility.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub generator: Option<String>,
    /// SUMO version, when imported from SUMO.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sumo_version: Option<String>,
    /// Random seed of the simulation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Vehicle id in the source.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle_id: Option<String>,
    /// Source time of the scenario's t = 0 (e.g. SUMO simulation time), s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_offset_s: Option<f64>,
    /// Input files the scenario was made from.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inputs: Vec<String>,
    /// Free-form notes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
}

/// A validated traffic scenario. Build it with [`load`], [`Scenario::from_path`],
/// [`Scenario::from_json_str`], [`Scenario::from_speed_trace`] or
/// [`sumo::import`]; if you assemble one by hand, call [`Scenario::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Short name (built-in name or file stem).
    pub name: String,
    /// One-line description.
    pub description: String,
    /// Id of the reference-paper vehicle this scenario stands in for
    /// (`101`, `9799`, `10196`, `11084`), if designated.
    pub reference_analog: Option<String>,
    /// Provenance.
    pub metadata: Metadata,
    /// Lead trajectory, evenly spaced in time, starting at t = 0.
    pub lead: Vec<LeadSample>,
    /// Lead vehicle length, m (front to rear bumper).
    pub lead_length_m: f64,
    /// Signals on the route in order of stop-line position.
    pub signals: Vec<Signal>,
    /// Speed limit along the route, m/s.
    pub speed_limit: RouteProfile,
    /// Road grade along the route, rad (positive uphill).
    pub grade: RouteProfile,
}

/// Default speed limit when a scenario has none, m/s (SPEC §9).
pub const DEFAULT_SPEED_LIMIT_MPS: f64 = 20.0;

impl Scenario {
    /// Sample spacing, s.
    pub fn dt_s(&self) -> f64 {
        match self.lead.as_slice() {
            [a, b, ..] => b.t - a.t,
            _ => 0.0,
        }
    }

    /// Trip duration (last sample time minus first), s.
    pub fn duration_s(&self) -> f64 {
        match (self.lead.first(), self.lead.last()) {
            (Some(a), Some(b)) => b.t - a.t,
            _ => 0.0,
        }
    }

    /// Distance driven by the lead, m.
    pub fn distance_m(&self) -> f64 {
        match (self.lead.first(), self.lead.last()) {
            (Some(a), Some(b)) => b.d - a.d,
            _ => 0.0,
        }
    }

    /// Speed limit at route position `d` (m), m/s.
    pub fn speed_limit_at(&self, d: f64) -> f64 {
        self.speed_limit.at(d, DEFAULT_SPEED_LIMIT_MPS)
    }

    /// Grade at route position `d` (m), rad.
    pub fn grade_at(&self, d: f64) -> f64 {
        self.grade.at(d, 0.0)
    }

    /// Lead state at time `t` (s), linearly interpolated; clamped to the
    /// first sample before the start. After the end the lead is
    /// extrapolated at its last speed (SPEC §11: holding its last position
    /// would put a phantom stopped car in front of the ego).
    pub fn lead_at(&self, t: f64) -> LeadSample {
        let (Some(first), Some(last)) = (self.lead.first(), self.lead.last()) else {
            return LeadSample {
                t,
                d: 0.0,
                v: 0.0,
                a: 0.0,
            };
        };
        if t <= first.t {
            return LeadSample { t, ..*first };
        }
        if t >= last.t {
            return LeadSample {
                t,
                d: last.d + last.v * (t - last.t),
                v: last.v,
                a: 0.0,
            };
        }
        let dt = self.dt_s();
        let k = (((t - first.t) / dt).floor() as usize).min(self.lead.len() - 2);
        let (p, q) = (&self.lead[k], &self.lead[k + 1]);
        let w = ((t - p.t) / (q.t - p.t)).clamp(0.0, 1.0);
        LeadSample {
            t,
            d: p.d + w * (q.d - p.d),
            v: p.v + w * (q.v - p.v),
            a: p.a + w * (q.a - p.a),
        }
    }

    /// Number of stops: times the lead comes to rest (v < 0.1 m/s) after
    /// having driven faster than 1 m/s.
    pub fn stops(&self) -> usize {
        let mut moving = false;
        let mut n = 0;
        for s in &self.lead {
            if s.v > 1.0 {
                moving = true;
            } else if s.v < 0.1 && moving {
                moving = false;
                n += 1;
            }
        }
        n
    }

    /// Validate all fields (see [`validate::scenario`]); `file` names the
    /// source in error messages.
    pub fn validate(&self, file: &str) -> Result<(), ScenarioError> {
        validate::scenario(self, file)
    }

    /// Parse and validate a scenario from JSON text; `file` names the source
    /// in error messages.
    pub fn from_json_str(text: &str, file: &str) -> Result<Self, ScenarioError> {
        format::from_json_str(text, file)
    }

    /// Read a scenario file (`.json` or gzip'd `.json.gz`, detected by
    /// content) and validate it.
    pub fn from_path(path: &Path) -> Result<Self, ScenarioError> {
        format::read_path(path)
    }

    /// The scenario as `ecodrive-scenario/1` JSON text (one sample per line).
    pub fn to_json_string(&self) -> String {
        format::to_json_string(self)
    }

    /// Write the scenario to `path` (gzip'd when the name ends in `.gz`).
    pub fn write(&self, path: &Path) -> Result<(), ScenarioError> {
        format::write_path(self, path)
    }

    /// A lead-vehicle scenario from a speed trace (e.g. a drive cycle):
    /// no signals, zero grade, the default speed limit raised to the trace's
    /// top speed if it exceeds it.
    ///
    /// `time_s` must be strictly increasing and `speed_mps` finite and
    /// non-negative (m/s). The trace is resampled to 0.1 s by linear
    /// interpolation of speed; position integrates speed with the
    /// trapezoidal rule from d = 0; acceleration is the forward difference of
    /// the resampled speed (so d, v and a are mutually consistent).
    pub fn from_speed_trace(
        name: &str,
        time_s: &[f64],
        speed_mps: &[f64],
    ) -> Result<Self, ScenarioError> {
        let file = name;
        if time_s.len() != speed_mps.len() {
            return Err(ScenarioError::invalid(
                file,
                "speed trace",
                "speed_mps",
                format!("{} values (one per time)", time_s.len()),
                format!("{} values", speed_mps.len()),
            ));
        }
        if time_s.len() < 2 {
            return Err(ScenarioError::invalid(
                file,
                "speed trace",
                "time_s",
                "at least 2 samples",
                format!("{}", time_s.len()),
            ));
        }
        for (i, (&t, &v)) in time_s.iter().zip(speed_mps).enumerate() {
            if !t.is_finite() {
                return Err(ScenarioError::invalid(
                    file,
                    format!("speed trace row {i}"),
                    "time_s",
                    "a finite number",
                    format!("{t}"),
                ));
            }
            if !v.is_finite() || v < 0.0 {
                return Err(ScenarioError::invalid(
                    file,
                    format!("speed trace row {i}"),
                    "speed_mps",
                    "a finite number ≥ 0",
                    format!("{v}"),
                ));
            }
            if i > 0 && t <= time_s[i - 1] {
                return Err(ScenarioError::invalid(
                    file,
                    format!("speed trace row {i}"),
                    "time_s",
                    format!("strictly increasing (> {})", time_s[i - 1]),
                    format!("{t}"),
                ));
            }
        }
        let dt = 0.1;
        let t0 = time_s[0];
        let samples = (time_s[time_s.len() - 1] - t0) / dt + 1.0;
        if samples.is_nan() || samples > crate::limits::MAX_TRACE_SAMPLES as f64 {
            return Err(ScenarioError::invalid(
                file,
                "speed trace",
                "time_s",
                format!(
                    "a trace of at most {} samples of {dt} s (MAX_TRACE_SAMPLES in ecodrive::limits)",
                    crate::limits::MAX_TRACE_SAMPLES
                ),
                format!("{} s ({samples:.0} samples)", time_s[time_s.len() - 1] - t0),
            ));
        }
        let n = ((time_s[time_s.len() - 1] - t0) / dt + 1e-9).floor() as usize + 1;
        let mut v = Vec::with_capacity(n);
        let mut j = 0;
        for k in 0..n {
            let t = t0 + k as f64 * dt;
            while j + 2 < time_s.len() && time_s[j + 1] <= t {
                j += 1;
            }
            let w = ((t - time_s[j]) / (time_s[j + 1] - time_s[j])).clamp(0.0, 1.0);
            v.push(speed_mps[j] + w * (speed_mps[j + 1] - speed_mps[j]));
        }
        let mut lead = Vec::with_capacity(n);
        let mut d = 0.0;
        for k in 0..n {
            if k > 0 {
                d += 0.5 * (v[k - 1] + v[k]) * dt;
            }
            let a = if k + 1 < n {
                (v[k + 1] - v[k]) / dt
            } else {
                0.0
            };
            lead.push(LeadSample {
                t: round_to(k as f64 * dt, 1e-9),
                d,
                v: v[k],
                a,
            });
        }
        let vmax = v.iter().cloned().fold(0.0, f64::max);
        let limit = DEFAULT_SPEED_LIMIT_MPS.max((vmax * 10.0).ceil() / 10.0);
        let sc = Scenario {
            name: name.to_string(),
            description: format!("Speed trace {name} as a lead vehicle (no signals)"),
            reference_analog: None,
            metadata: Metadata {
                source: "speed-trace".into(),
                notes: Some(format!(
                    "resampled from {} samples to 0.1 s; t0 = {t0} s of the source",
                    time_s.len()
                )),
                time_offset_s: Some(t0),
                ..Metadata::default()
            },
            lead,
            lead_length_m: 4.8,
            signals: Vec::new(),
            speed_limit: RouteProfile::constant(limit),
            grade: RouteProfile::constant(0.0),
        };
        sc.validate(file)?;
        Ok(sc)
    }
}

fn round_to(x: f64, q: f64) -> f64 {
    (x / q).round() * q
}

/// Load a scenario by built-in name (see [`builtin_names`]) or file path.
/// A name that is both a built-in and an existing file resolves to the file
/// only when it contains a path separator or an extension.
pub fn load(name_or_path: &str) -> Result<Scenario, ScenarioError> {
    let path = Path::new(name_or_path);
    let looks_like_path = name_or_path.contains(std::path::MAIN_SEPARATOR)
        || name_or_path.contains('/')
        || path.extension().is_some();
    if !looks_like_path {
        if let Some(sc) = builtin(name_or_path) {
            return sc;
        }
    }
    if path.exists() {
        return Scenario::from_path(path);
    }
    if looks_like_path {
        return Err(ScenarioError::Io {
            file: name_or_path.to_string(),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
        });
    }
    Err(ScenarioError::Unknown {
        name: name_or_path.to_string(),
        available: builtin_names().join(", "),
    })
}
