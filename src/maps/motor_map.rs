//! Loading, validating, converting and interpolating `motor-map/1` files.

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Built-in maps embedded in the binary: (name, JSON text). See
/// `data/motors/PROVENANCE.md` for their origin and licence.
pub const BUILTIN_MAPS: &[(&str, &str)] = &[
    ("MC_AC75", include_str!("../../data/motors/MC_AC75.json")),
    ("MC_PM49", include_str!("../../data/motors/MC_PM49.json")),
];

/// Lowest efficiency a map may publish: below it the losses are more than
/// 99 times the shaft power, which no traction motor has.
pub const MIN_EFFICIENCY: f64 = 0.01;

/// Largest torque (N·m, before scaling) a map's axis or envelope may have.
pub const MAX_MAP_TORQUE_NM: f64 = 20_000.0;

/// Largest speed (rad/s, before scaling) a map's axis may have.
pub const MAX_MAP_SPEED_RADPS: f64 = 50_000.0;

/// Error while loading or validating a motor map.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MapError {
    /// The file could not be read.
    #[error("cannot read motor map {path}: {source}")]
    Io {
        /// File path.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
    /// The file is not valid JSON of the `motor-map/1` form.
    #[error("invalid motor map {path}: field `{field}`: {message}")]
    Parse {
        /// File path (or built-in name).
        path: PathBuf,
        /// Path of the offending field inside the document (`.` if unknown).
        field: String,
        /// Parser message (line, column, what was expected).
        message: String,
    },
    /// A field has an invalid value.
    #[error("invalid motor map {path}: field `{field}`: {message}")]
    Invalid {
        /// File path (or built-in name).
        path: PathBuf,
        /// The field, with index, e.g. `efficiency[3][7]`.
        field: String,
        /// What is wrong and what was expected.
        message: String,
    },
    /// A name that is neither a built-in map nor an existing file.
    #[error("unknown motor map `{name}`: not a built-in map ({known}) and no such file")]
    Unknown {
        /// The requested name.
        name: String,
        /// The built-in names.
        known: String,
    },
}

/// How the regenerating quadrant's losses follow from the published
/// efficiencies (the `notes` of each map state it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum RegenLossConvention {
    /// Losses at −T are those computed at +T (losses symmetric about zero
    /// torque), as ADVISOR's MC_AC75 does. Needs the +T column in the grid.
    MirrorMotoring,
    /// Losses at T < 0 from the regenerating efficiency
    /// `η = P_map/(ω·T)`: `P_loss = (1 − η)·ω·|T|` (SPEC §2; the default).
    #[default]
    FromEfficiency,
}

/// The `motor-map/1` document as stored (see `data/motors/`).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorMapFile {
    /// Always `motor-map/1`.
    pub format: String,
    /// Short name, e.g. `MC_AC75`.
    pub name: String,
    /// Machine type (`induction`, `pmsm`, …), informative.
    pub kind: String,
    /// Human-readable description.
    #[serde(default)]
    pub description: String,
    /// Where the data comes from.
    #[serde(default)]
    pub source: String,
    /// Grid speeds (rows), rad/s, strictly increasing, ≥ 0.
    pub speed_rad_s: Vec<f64>,
    /// Grid torques (columns), N·m, strictly increasing.
    pub torque_nm: Vec<f64>,
    /// Efficiency, fraction in (0, 1], rows = speeds, columns = torques, as
    /// published (placeholders at zero speed / zero torque included).
    pub efficiency: Vec<Vec<f64>>,
    /// Motoring envelope magnitude at each grid speed, N·m, ≥ 0.
    pub max_torque_nm: Vec<f64>,
    /// Regenerating envelope magnitude at each grid speed, N·m, ≥ 0.
    pub max_regen_torque_nm: Vec<f64>,
    /// The published conversion conventions, as text.
    #[serde(default)]
    pub notes: String,
    /// Licence of the data.
    #[serde(default)]
    pub license: String,
    /// Regenerating-loss convention (ecodrive extension; default
    /// `from_efficiency`).
    #[serde(default)]
    pub regen_loss_convention: RegenLossConvention,
}

/// A speed-dependent torque envelope: `t_min(ω) ≤ T ≤ t_max(ω)`, linear in
/// ω between grid speeds, constant beyond the ends.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    /// Speeds, rad/s, strictly increasing.
    pub omega: Vec<f64>,
    /// Motoring limit at each speed, N·m, ≥ 0.
    pub t_max: Vec<f64>,
    /// Regenerating limit at each speed, N·m, ≤ 0.
    pub t_min: Vec<f64>,
}

impl Envelope {
    /// Motoring torque limit at `omega`, N·m (≥ 0).
    pub fn max_at(&self, omega: f64) -> f64 {
        interp1(&self.omega, &self.t_max, omega)
    }
    /// Regenerating torque limit at `omega`, N·m (≤ 0).
    pub fn min_at(&self, omega: f64) -> f64 {
        interp1(&self.omega, &self.t_min, omega)
    }
    /// Slopes (d t_max/dω, d t_min/dω) at `omega`, N·m·s/rad (0 beyond ends).
    pub fn slopes_at(&self, omega: f64) -> (f64, f64) {
        let (i, _) = match locate(&self.omega, omega) {
            Some(v) => v,
            None => return (0.0, 0.0),
        };
        let dw = self.omega[i + 1] - self.omega[i];
        (
            (self.t_max[i + 1] - self.t_max[i]) / dw,
            (self.t_min[i + 1] - self.t_min[i]) / dw,
        )
    }
}

/// Index `i` with `x[i] ≤ v < x[i+1]` and the fraction, or `None` outside.
fn locate(x: &[f64], v: f64) -> Option<(usize, f64)> {
    let n = x.len();
    if n < 2 || !(v >= x[0] && v <= x[n - 1]) {
        return None;
    }
    let i = match x.partition_point(|&xi| xi <= v) {
        0 => 0,
        p => (p - 1).min(n - 2),
    };
    Some((i, (v - x[i]) / (x[i + 1] - x[i])))
}

/// Linear interpolation, constant beyond the ends.
pub(crate) fn interp1(x: &[f64], y: &[f64], v: f64) -> f64 {
    let n = x.len();
    if v <= x[0] {
        return y[0];
    }
    if v >= x[n - 1] {
        return y[n - 1];
    }
    let (i, f) = locate(x, v).unwrap_or((0, 0.0));
    y[i] + f * (y[i + 1] - y[i])
}

/// A motor's loss map on its grid, scaled to the vehicle, with its envelope.
#[derive(Debug, Clone)]
pub struct MotorMap {
    /// Name of the map (from the file).
    pub name: String,
    /// Machine type (`induction`, `pmsm`, …).
    pub kind: String,
    /// Description from the file.
    pub description: String,
    /// Grid speeds, rad/s (scaled).
    pub speed: Vec<f64>,
    /// Grid torques, N·m (scaled).
    pub torque: Vec<f64>,
    /// Loss at each grid node, W, `loss[i][j]` at (speed[i], torque[j]), ≥ 0.
    pub loss: Vec<Vec<f64>>,
    /// The published efficiency grid (unscaled, placeholders included).
    pub efficiency: Vec<Vec<f64>>,
    /// Torque envelope (scaled).
    pub envelope: Envelope,
    /// Torque scale factor applied.
    pub torque_scale: f64,
    /// Speed scale factor applied.
    pub speed_scale: f64,
}

impl MotorMap {
    /// Load a built-in map by name, or a `motor-map/1` file by path.
    pub fn load(name_or_path: &str, torque_scale: f64, speed_scale: f64) -> Result<Self, MapError> {
        if let Some((_, text)) = BUILTIN_MAPS.iter().find(|(n, _)| *n == name_or_path) {
            return Self::from_json(text, Path::new(name_or_path), torque_scale, speed_scale);
        }
        let path = Path::new(name_or_path);
        if !path.exists() {
            return Err(MapError::Unknown {
                name: name_or_path.into(),
                known: BUILTIN_MAPS
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
        let text = crate::io::read_text(path).map_err(|source| MapError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json(&text, path, torque_scale, speed_scale)
    }

    /// Parse, validate and convert a `motor-map/1` document; `path` names
    /// it in errors.
    pub fn from_json(
        text: &str,
        path: &Path,
        torque_scale: f64,
        speed_scale: f64,
    ) -> Result<Self, MapError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let file: MotorMapFile = serde_path_to_error::deserialize(de).map_err(|e| {
            let field = e.path().to_string();
            MapError::Parse {
                path: path.to_path_buf(),
                field,
                message: e.into_inner().to_string(),
            }
        })?;
        Self::from_file_data(&file, path, torque_scale, speed_scale)
    }

    /// Validate and convert an already parsed document.
    #[allow(clippy::needless_range_loop)]
    pub fn from_file_data(
        f: &MotorMapFile,
        path: &Path,
        torque_scale: f64,
        speed_scale: f64,
    ) -> Result<Self, MapError> {
        let bad = |field: String, message: String| MapError::Invalid {
            path: path.to_path_buf(),
            field,
            message,
        };
        if f.format != "motor-map/1" {
            return Err(bad(
                "format".into(),
                format!("`{}`, expected `motor-map/1`", f.format),
            ));
        }
        for (name, s) in [("torque_scale", torque_scale), ("speed_scale", speed_scale)] {
            if !(s.is_finite() && s > 0.0) {
                return Err(bad(
                    name.into(),
                    format!("{s}, expected a finite factor > 0"),
                ));
            }
        }
        let (ns, nt) = (f.speed_rad_s.len(), f.torque_nm.len());
        check_axis(&f.speed_rad_s, "speed_rad_s", &bad)?;
        check_axis(&f.torque_nm, "torque_nm", &bad)?;
        for (name, axis, bound) in [
            ("speed_rad_s", &f.speed_rad_s, MAX_MAP_SPEED_RADPS),
            ("torque_nm", &f.torque_nm, MAX_MAP_TORQUE_NM),
        ] {
            if let Some(i) = axis.iter().position(|x| x.abs() > bound) {
                return Err(bad(
                    format!("{name}[{i}]"),
                    format!(
                        "{}, expected |value| ≤ {bound}",
                        crate::error::show_f64(axis[i])
                    ),
                ));
            }
        }
        if f.speed_rad_s[0] < 0.0 {
            return Err(bad(
                "speed_rad_s[0]".into(),
                format!("{}, expected ≥ 0", f.speed_rad_s[0]),
            ));
        }
        if f.efficiency.len() != ns {
            return Err(bad(
                "efficiency".into(),
                format!("{} rows, expected one per speed ({ns})", f.efficiency.len()),
            ));
        }
        for (i, row) in f.efficiency.iter().enumerate() {
            if row.len() != nt {
                return Err(bad(
                    format!("efficiency[{i}]"),
                    format!("{} columns, expected one per torque ({nt})", row.len()),
                ));
            }
            for (j, &e) in row.iter().enumerate() {
                if !(e.is_finite() && (MIN_EFFICIENCY..=1.0).contains(&e)) {
                    return Err(bad(
                        format!("efficiency[{i}][{j}]"),
                        format!(
                            "{}, expected an efficiency in [{MIN_EFFICIENCY}, 1] (a fraction, not a percentage)",
                            crate::error::show_f64(e)
                        ),
                    ));
                }
            }
        }
        for (name, env) in [
            ("max_torque_nm", &f.max_torque_nm),
            ("max_regen_torque_nm", &f.max_regen_torque_nm),
        ] {
            if env.len() != ns {
                return Err(bad(
                    name.into(),
                    format!("{} values, expected one per speed ({ns})", env.len()),
                ));
            }
            for (i, &t) in env.iter().enumerate() {
                if !(t.is_finite() && (0.0..=MAX_MAP_TORQUE_NM).contains(&t)) {
                    return Err(bad(
                        format!("{name}[{i}]"),
                        format!(
                            "{}, expected a torque magnitude in [0, {MAX_MAP_TORQUE_NM}] N·m",
                            crate::error::show_f64(t)
                        ),
                    ));
                }
            }
            if !env.iter().any(|&t| t > 0.0) {
                return Err(bad(
                    name.into(),
                    "all zero, expected a positive envelope at some speed".into(),
                ));
            }
        }
        // Index of the lowest positive torque column and speed row.
        let j_pos = f.torque_nm.iter().position(|&t| t > 0.0).ok_or_else(|| {
            bad(
                "torque_nm".into(),
                "no positive torque, expected motoring data".into(),
            )
        })?;
        let i_pos = f
            .speed_rad_s
            .iter()
            .position(|&w| w > 0.0)
            .ok_or_else(|| bad("speed_rad_s".into(), "no positive speed".into()))?;

        // Losses on the published grid (unscaled), following the published
        // conventions: computed where ω > 0 and T ≠ 0, then the zero-torque
        // column from the lowest positive torque, the zero-speed rows from the
        // lowest positive speed.
        let mut loss = vec![vec![f64::NAN; nt]; ns];
        for i in i_pos..ns {
            let w = f.speed_rad_s[i];
            for j in 0..nt {
                let t = f.torque_nm[j];
                let e = f.efficiency[i][j];
                if t > 0.0 {
                    loss[i][j] = (1.0 / e - 1.0) * w * t;
                } else if t < 0.0 {
                    loss[i][j] = match f.regen_loss_convention {
                        RegenLossConvention::FromEfficiency => (1.0 - e) * w * (-t),
                        RegenLossConvention::MirrorMotoring => {
                            let jm = f
                                .torque_nm
                                .iter()
                                .position(|&tm| (tm + t).abs() <= 1e-9 * t.abs().max(1.0))
                                .ok_or_else(|| {
                                    bad(
                                        format!("torque_nm[{j}]"),
                                        format!(
                                            "{t} has no mirrored column +{} (needed by regen_loss_convention = mirror_motoring)",
                                            -t
                                        ),
                                    )
                                })?;
                            (1.0 / f.efficiency[i][jm] - 1.0) * w * (-t)
                        }
                    };
                }
            }
            for j in 0..nt {
                if f.torque_nm[j] == 0.0 {
                    loss[i][j] = loss[i][j_pos];
                }
            }
        }
        for i in 0..i_pos {
            loss[i] = loss[i_pos].clone();
        }
        // Scale: torque axis multiplies torques, envelopes and losses; speed
        // axis multiplies speeds and losses (efficiency preserved).
        let k_loss = torque_scale * speed_scale;
        let speed: Vec<f64> = f.speed_rad_s.iter().map(|w| w * speed_scale).collect();
        let torque: Vec<f64> = f.torque_nm.iter().map(|t| t * torque_scale).collect();
        for row in &mut loss {
            for l in row.iter_mut() {
                *l *= k_loss;
            }
        }
        let envelope = Envelope {
            omega: speed.clone(),
            t_max: f.max_torque_nm.iter().map(|t| t * torque_scale).collect(),
            t_min: f
                .max_regen_torque_nm
                .iter()
                .map(|t| -t * torque_scale)
                .collect(),
        };
        Ok(Self {
            name: f.name.clone(),
            kind: f.kind.clone(),
            description: f.description.clone(),
            speed,
            torque,
            loss,
            efficiency: f.efficiency.clone(),
            envelope,
            torque_scale,
            speed_scale,
        })
    }

    /// Loss `P_loss(ω, T)`, W, by bilinear interpolation on the grid.
    /// Outside the grid the nearest edge value is used; check
    /// [`MotorMap::in_grid`] where that matters.
    pub fn loss_w(&self, omega: f64, torque: f64) -> f64 {
        let (i, fi) = clamp_locate(&self.speed, omega);
        let (j, fj) = clamp_locate(&self.torque, torque);
        let l00 = self.loss[i][j];
        let l01 = self.loss[i][j + 1];
        let l10 = self.loss[i + 1][j];
        let l11 = self.loss[i + 1][j + 1];
        (1.0 - fi) * ((1.0 - fj) * l00 + fj * l01) + fi * ((1.0 - fj) * l10 + fj * l11)
    }

    /// Electric power `P_map(ω, T) = ω·T + P_loss`, W (positive = motoring
    /// draws from the battery).
    pub fn power_w(&self, omega: f64, torque: f64) -> f64 {
        omega * torque + self.loss_w(omega, torque)
    }

    /// Efficiency at (ω, T) by the usual convention (motoring ω·T/P,
    /// regenerating P/(ω·T)); `None` where the mechanical power is zero.
    pub fn efficiency_at(&self, omega: f64, torque: f64) -> Option<f64> {
        let mech = omega * torque;
        if mech.abs() < 1e-9 {
            return None;
        }
        let p = self.power_w(omega, torque);
        Some(if mech > 0.0 { mech / p } else { p / mech })
    }

    /// Whether (ω, T) lies on the map's grid (no extrapolation needed).
    pub fn in_grid(&self, omega: f64, torque: f64) -> bool {
        let (ws, ts) = (&self.speed, &self.torque);
        omega >= ws[0] && omega <= ws[ws.len() - 1] && torque >= ts[0] && torque <= ts[ts.len() - 1]
    }

    /// Whether `T` is inside the envelope at `ω` (with a tolerance of 1e-9 N·m).
    pub fn in_envelope(&self, omega: f64, torque: f64) -> bool {
        torque <= self.envelope.max_at(omega) + 1e-9 && torque >= self.envelope.min_at(omega) - 1e-9
    }

    /// Largest speed of the grid, rad/s.
    pub fn speed_max(&self) -> f64 {
        self.speed[self.speed.len() - 1]
    }

    /// Peak mechanical power along the motoring envelope, W (the continuous
    /// rating for the ADVISOR maps).
    pub fn peak_power_w(&self) -> f64 {
        let e = &self.envelope;
        e.omega
            .iter()
            .zip(&e.t_max)
            .map(|(w, t)| w * t)
            .fold(0.0, f64::max)
    }

    /// Peak regenerating mechanical power along the regen envelope, W (≥ 0).
    pub fn peak_regen_power_w(&self) -> f64 {
        let e = &self.envelope;
        e.omega
            .iter()
            .zip(&e.t_min)
            .map(|(w, t)| -w * t)
            .fold(0.0, f64::max)
    }
}

fn clamp_locate(x: &[f64], v: f64) -> (usize, f64) {
    let n = x.len();
    if v.is_nan() || v <= x[0] {
        return (0, 0.0);
    }
    if v >= x[n - 1] {
        return (n - 2, 1.0);
    }
    locate(x, v).unwrap_or((0, 0.0))
}

fn check_axis(
    x: &[f64],
    name: &str,
    bad: &dyn Fn(String, String) -> MapError,
) -> Result<(), MapError> {
    if x.len() < 2 {
        return Err(bad(
            name.into(),
            format!("{} values, expected at least 2", x.len()),
        ));
    }
    for (i, &v) in x.iter().enumerate() {
        if !v.is_finite() {
            return Err(bad(
                format!("{name}[{i}]"),
                format!("{v}, expected a finite number"),
            ));
        }
        if i > 0 && v <= x[i - 1] {
            return Err(bad(
                format!("{name}[{i}]"),
                format!(
                    "{v} after {}, expected strictly increasing values",
                    x[i - 1]
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ac75() -> MotorMap {
        MotorMap::load("MC_AC75", 1.0, 1.0).unwrap()
    }

    #[test]
    fn interpolation_reproduces_grid_nodes() {
        for name in ["MC_AC75", "MC_PM49"] {
            let m = MotorMap::load(name, 0.75, 1.0).unwrap();
            for (i, &w) in m.speed.iter().enumerate() {
                for (j, &t) in m.torque.iter().enumerate() {
                    let l = m.loss_w(w, t);
                    assert!(
                        (l - m.loss[i][j]).abs() <= 1e-9 * m.loss[i][j].abs().max(1.0),
                        "{name} {i} {j}"
                    );
                }
            }
        }
    }

    #[test]
    fn published_efficiency_recovered_at_measured_nodes() {
        let m = ac75();
        // speed row 3, torque column +5 (index 15): eff 0.90 in the file.
        let (w, t) = (m.speed[3], m.torque[15]);
        let e = m.efficiency_at(w, t).unwrap();
        assert!((e - m.efficiency[3][15]).abs() < 1e-12, "{e}");
    }

    #[test]
    fn ac75_regen_losses_mirror_motoring() {
        let m = ac75();
        for i in 0..m.speed.len() {
            for j in 0..10 {
                assert_eq!(m.loss[i][j], m.loss[i][20 - j]);
            }
        }
    }

    #[test]
    fn pm49_regen_losses_follow_regen_efficiency() {
        let m = MotorMap::load("MC_PM49", 1.0, 1.0).unwrap();
        let (w, t) = (m.speed[5], m.torque[3]);
        assert!(t < 0.0);
        let p = m.power_w(w, t);
        assert!((p / (w * t) - m.efficiency[5][3]).abs() < 1e-12);
    }

    #[test]
    fn torque_scaling_scales_losses_and_envelope() {
        let a = MotorMap::load("MC_PM49", 1.0, 1.0).unwrap();
        let b = MotorMap::load("MC_PM49", 0.6, 1.0).unwrap();
        assert!((b.loss_w(300.0, 60.0) - 0.6 * a.loss_w(300.0, 100.0)).abs() < 1e-9);
        assert!((b.envelope.max_at(10.0) - 0.6 * 274.4).abs() < 1e-9);
        assert!((b.peak_power_w() - 0.6 * a.peak_power_w()).abs() < 1e-6);
    }

    #[test]
    fn zero_torque_draws_no_load_loss() {
        let m = ac75();
        for w in [50.0, 200.0, 450.0] {
            let p = m.power_w(w, 0.0);
            assert!(p > 0.0, "no-load loss at {w}: {p}");
            assert!((p - m.loss_w(w, m.torque[11])).abs() < 1e-9);
        }
    }

    fn doc_with(edit: impl Fn(&mut serde_json::Value)) -> String {
        let mut v: serde_json::Value = serde_json::from_str(BUILTIN_MAPS[1].1).unwrap();
        edit(&mut v);
        v.to_string()
    }

    fn err_of(text: &str) -> String {
        MotorMap::from_json(text, Path::new("user/map.json"), 1.0, 1.0)
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn malformed_json_names_file_and_position() {
        let e = err_of("{\"format\": \"motor-map/1\", \"name\": ");
        assert!(e.contains("user/map.json") && e.contains("line 1"), "{e}");
    }

    #[test]
    fn nan_token_is_rejected_with_field() {
        let text = doc_with(|_| {}).replacen("\"speed_rad_s\":[0.0", "\"speed_rad_s\":[NaN", 1);
        let e = err_of(&text);
        assert!(
            e.contains("user/map.json") && e.contains("speed_rad_s"),
            "{e}"
        );
    }

    #[test]
    fn non_monotone_grid_is_rejected() {
        let e = err_of(&doc_with(|v| v["torque_nm"][4] = serde_json::json!(-200.0)));
        assert!(
            e.contains("torque_nm[4]") && e.contains("strictly increasing"),
            "{e}"
        );
    }

    #[test]
    fn efficiency_out_of_range_is_rejected() {
        let e = err_of(&doc_with(|v| {
            v["efficiency"][2][3] = serde_json::json!(0.0)
        }));
        assert!(
            e.contains("efficiency[2][3]") && e.contains("[0.01, 1]"),
            "{e}"
        );
        let e = err_of(&doc_with(|v| {
            v["efficiency"][1][1] = serde_json::json!(1.2)
        }));
        assert!(e.contains("efficiency[1][1]"), "{e}");
    }

    #[test]
    fn missing_field_is_named() {
        let e = err_of(&doc_with(|v| {
            v.as_object_mut().unwrap().remove("max_regen_torque_nm");
        }));
        assert!(
            e.contains("max_regen_torque_nm") && e.contains("missing"),
            "{e}"
        );
    }

    #[test]
    fn wrong_type_names_the_field_path() {
        let e = err_of(&doc_with(|v| {
            v["efficiency"][4][2] = serde_json::json!("x")
        }));
        assert!(e.contains("efficiency[4][2]"), "{e}");
    }

    #[test]
    fn negative_envelope_is_rejected() {
        let e = err_of(&doc_with(|v| {
            v["max_torque_nm"][3] = serde_json::json!(-5.0)
        }));
        assert!(e.contains("max_torque_nm[3]"), "{e}");
    }

    #[test]
    fn unknown_name_lists_builtins() {
        let e = MotorMap::load("no_such_map.json", 1.0, 1.0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("MC_AC75") && e.contains("no_such_map.json"),
            "{e}"
        );
    }
}
