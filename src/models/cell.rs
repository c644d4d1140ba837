//! One lithium-ion cell's tables over temperature and SOC (`ecodrive-cell/1`,
//! `data/cells/`): open-circuit voltage, pulse resistance and the 10 s
//! charge and discharge current limits, as derived by
//! `tools/cells/derive_cell_tables.py` from a published parameter set.
//!
//! Interpolation is bilinear in (T, SOC). Outside the tables' temperature
//! range the values at the nearest end are used (the pack's temperature is
//! reported, so a run that leaves the range can be seen); SOC is clamped to
//! [0, 1] as the pack's SOC is.

use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The file format tag of a cell table.
pub const CELL_FORMAT: &str = "ecodrive-cell/1";

/// Built-in cell tables: (name, TOML text).
pub const BUILTIN_CELLS: &[(&str, &str)] = &[(
    "LG_M50_ORegan2022",
    include_str!("../../data/cells/LG_M50_ORegan2022.toml"),
)];

/// The default cell of the default pack.
pub const DEFAULT_CELL: &str = "LG_M50_ORegan2022";

/// A cell table could not be read or is malformed.
#[derive(Debug, thiserror::Error)]
#[error("cell table {path}: {message}")]
pub struct CellError {
    /// File path or built-in name.
    pub path: PathBuf,
    /// What is wrong (names the field).
    pub message: String,
}

/// A cell: capacity, voltage window, heat capacity and tables indexed
/// `[temperature][soc]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CellTable {
    /// Format tag, `ecodrive-cell/1`.
    pub format: String,
    /// Human-readable name.
    pub name: String,
    /// Where the numbers come from.
    pub source: String,
    /// Capacity between SOC 0 and 1, A·h.
    pub capacity_ah: f64,
    /// Lower voltage cut-off, V.
    pub voltage_min_v: f64,
    /// Upper voltage cut-off, V.
    pub voltage_max_v: f64,
    /// Pulse length of the resistance and limit tables, s.
    pub pulse_s: f64,
    /// Pulse current of the resistance tables, A.
    pub pulse_current_a: f64,
    /// Cap of the current-limit search, A.
    pub current_cap_a: f64,
    /// Heat capacity of one cell, J/K.
    pub heat_capacity_j_per_k: f64,
    /// Mass the heat capacity is computed from, kg.
    pub stack_mass_kg: f64,
    /// Temperature axis, °C, strictly increasing.
    pub temperature_c: Vec<f64>,
    /// SOC axis, fraction, strictly increasing from 0 to 1.
    pub soc: Vec<f64>,
    /// Open-circuit voltage, V, `[T][SOC]`.
    pub ocv_v: Vec<Vec<f64>>,
    /// Resistance of the Rint model (mean of the charge and discharge
    /// pulse resistances), Ω, `[T][SOC]`.
    pub resistance_ohm: Vec<Vec<f64>>,
    /// Discharge pulse resistance, Ω, `[T][SOC]`.
    pub resistance_discharge_ohm: Vec<Vec<f64>>,
    /// Charge pulse resistance, Ω, `[T][SOC]`.
    pub resistance_charge_ohm: Vec<Vec<f64>>,
    /// Largest pulse discharge current, A (≥ 0), `[T][SOC]`.
    pub discharge_current_max_a: Vec<Vec<f64>>,
    /// Largest pulse charge current, A (≥ 0), `[T][SOC]`.
    pub charge_current_max_a: Vec<Vec<f64>>,
    /// Table entries copied from a neighbour (documentation only).
    #[serde(default)]
    pub filled: Vec<String>,
}

fn locate(axis: &[f64], x: f64) -> (usize, f64) {
    let n = axis.len();
    if n < 2 || x <= axis[0] {
        return (0, 0.0);
    }
    if x >= axis[n - 1] {
        return (n - 2, 1.0);
    }
    let i = axis.partition_point(|&a| a <= x).clamp(1, n - 1) - 1;
    (i, (x - axis[i]) / (axis[i + 1] - axis[i]))
}

impl CellTable {
    /// A built-in cell by name, or a file (a relative path is taken
    /// relative to `base_dir`).
    pub fn load(name_or_path: &str, base_dir: Option<&Path>) -> Result<Self, CellError> {
        if let Some((_, text)) = BUILTIN_CELLS.iter().find(|(n, _)| *n == name_or_path) {
            return Self::from_toml_str(text, Path::new(name_or_path));
        }
        let p = Path::new(name_or_path);
        let path = match (base_dir, p.is_relative()) {
            (Some(d), true) => d.join(p),
            _ => p.to_path_buf(),
        };
        let text = std::fs::read_to_string(&path).map_err(|e| CellError {
            path: path.clone(),
            message: format!(
                "cannot read it ({e}); built-in cells: {}",
                BUILTIN_CELLS
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        })?;
        Self::from_toml_str(&text, &path)
    }

    /// Parse and validate a cell table; `path` names it in errors.
    pub fn from_toml_str(text: &str, path: &Path) -> Result<Self, CellError> {
        let err = |message: String| CellError {
            path: path.to_path_buf(),
            message,
        };
        let t: Self = toml::from_str(text).map_err(|e| err(e.to_string()))?;
        if t.format != CELL_FORMAT {
            return Err(err(format!(
                "field `format` = \"{}\": expected \"{CELL_FORMAT}\"",
                t.format
            )));
        }
        for (field, v) in [
            ("capacity_ah", t.capacity_ah),
            ("voltage_min_v", t.voltage_min_v),
            ("voltage_max_v", t.voltage_max_v),
            ("heat_capacity_j_per_k", t.heat_capacity_j_per_k),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(err(format!("field `{field}` = {v}: expected a number > 0")));
            }
        }
        if t.voltage_min_v >= t.voltage_max_v {
            return Err(err(format!(
                "field `voltage_min_v` = {}: expected less than voltage_max_v",
                t.voltage_min_v
            )));
        }
        for (field, axis) in [("temperature_c", &t.temperature_c), ("soc", &t.soc)] {
            if axis.len() < 2 {
                return Err(err(format!(
                    "field `{field}`: expected at least 2 breakpoints"
                )));
            }
            for (i, w) in axis.windows(2).enumerate() {
                if !(w[0].is_finite() && w[1].is_finite() && w[1] > w[0]) {
                    return Err(err(format!(
                        "field `{field}[{}]` = {}: expected strictly increasing finite breakpoints",
                        i + 1,
                        w[1]
                    )));
                }
            }
        }
        if t.soc[0] > 0.0 || t.soc[t.soc.len() - 1] < 1.0 {
            return Err(err(
                "field `soc`: expected breakpoints covering 0 to 1".into()
            ));
        }
        let (nt, ns) = (t.temperature_c.len(), t.soc.len());
        for (field, grid, min) in [
            ("ocv_v", &t.ocv_v, f64::MIN_POSITIVE),
            ("resistance_ohm", &t.resistance_ohm, f64::MIN_POSITIVE),
            (
                "resistance_discharge_ohm",
                &t.resistance_discharge_ohm,
                f64::MIN_POSITIVE,
            ),
            (
                "resistance_charge_ohm",
                &t.resistance_charge_ohm,
                f64::MIN_POSITIVE,
            ),
            ("discharge_current_max_a", &t.discharge_current_max_a, 0.0),
            ("charge_current_max_a", &t.charge_current_max_a, 0.0),
        ] {
            if grid.len() != nt {
                return Err(err(format!(
                    "field `{field}`: {} rows, expected one per temperature ({nt})",
                    grid.len()
                )));
            }
            for (i, row) in grid.iter().enumerate() {
                if row.len() != ns {
                    return Err(err(format!(
                        "field `{field}[{i}]`: {} values, expected one per SOC breakpoint ({ns})",
                        row.len()
                    )));
                }
                for (j, &v) in row.iter().enumerate() {
                    if !(v.is_finite() && v >= min) {
                        return Err(err(format!(
                            "field `{field}[{i}][{j}]` = {v}: expected a finite number {}",
                            if min > 0.0 { "> 0" } else { "≥ 0" }
                        )));
                    }
                }
            }
        }
        Ok(t)
    }

    fn interp(&self, grid: &[Vec<f64>], soc: f64, temp_c: f64) -> f64 {
        let (i, u) = locate(&self.temperature_c, temp_c);
        let (j, w) = locate(&self.soc, soc.clamp(0.0, 1.0));
        let g = |a: usize, b: usize| grid[a][b];
        (1.0 - u) * ((1.0 - w) * g(i, j) + w * g(i, j + 1))
            + u * ((1.0 - w) * g(i + 1, j) + w * g(i + 1, j + 1))
    }

    /// Open-circuit voltage at `soc`, `temp_c`, V.
    pub fn ocv_v(&self, soc: f64, temp_c: f64) -> f64 {
        self.interp(&self.ocv_v, soc, temp_c)
    }

    /// Rint resistance at `soc`, `temp_c`, Ω.
    pub fn resistance_ohm(&self, soc: f64, temp_c: f64) -> f64 {
        self.interp(&self.resistance_ohm, soc, temp_c)
    }

    /// Largest pulse discharge current at `soc`, `temp_c`, A.
    pub fn discharge_current_max_a(&self, soc: f64, temp_c: f64) -> f64 {
        self.interp(&self.discharge_current_max_a, soc, temp_c)
    }

    /// Largest pulse charge current at `soc`, `temp_c`, A (magnitude).
    pub fn charge_current_max_a(&self, soc: f64, temp_c: f64) -> f64 {
        self.interp(&self.charge_current_max_a, soc, temp_c)
    }

    /// The tables' temperature range, °C.
    pub fn temperature_range_c(&self) -> (f64, f64) {
        (
            self.temperature_c[0],
            self.temperature_c[self.temperature_c.len() - 1],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_cell_loads_and_interpolates_on_its_grid() {
        let c = CellTable::load(DEFAULT_CELL, None).unwrap();
        for (i, &t) in c.temperature_c.iter().enumerate() {
            for (j, &s) in c.soc.iter().enumerate() {
                assert!((c.ocv_v(s, t) - c.ocv_v[i][j]).abs() < 1e-12);
                assert!((c.resistance_ohm(s, t) - c.resistance_ohm[i][j]).abs() < 1e-12);
            }
        }
        // Cold raises the resistance (Arrhenius kinetics and transport).
        assert!(c.resistance_ohm(0.5, -10.0) > 2.0 * c.resistance_ohm(0.5, 25.0));
    }

    #[test]
    fn malformed_tables_name_the_field() {
        let text = BUILTIN_CELLS[0]
            .1
            .replacen("capacity_ah = ", "capacity_ah = -", 1);
        let e = CellTable::from_toml_str(&text, Path::new("c.toml")).unwrap_err();
        assert!(e.to_string().contains("capacity_ah"), "{e}");
        let e = CellTable::load("no_such_cell.toml", None).unwrap_err();
        assert!(e.to_string().contains("LG_M50_ORegan2022"), "{e}");
    }
}
