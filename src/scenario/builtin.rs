//! Built-in scenarios: the SUMO corridor set embedded in the binary
//! (`data/scenarios/*.json.gz`, listed in `data/scenarios/manifest.toml`)
//! and the EPA drive cycles as signal-free lead vehicles.

use super::{format, Scenario, ScenarioError};
use std::path::PathBuf;

include!("builtin_list.rs");

/// Drive cycles available as lead-vehicle scenarios (no signals).
const CYCLES: [&str; 3] = ["udds", "hwfet", "us06"];

/// Names of the drive-cycle scenarios.
pub fn cycle_names() -> Vec<&'static str> {
    CYCLES.to_vec()
}

/// Names of all built-in scenarios: the SUMO corridor set (reference
/// analogs first) followed by the drive cycles.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN_SUMO
        .iter()
        .map(|(n, _)| *n)
        .chain(CYCLES.iter().copied())
        .collect()
}

/// Load a built-in scenario by name; `None` when there is none of that name.
pub fn builtin(name: &str) -> Option<Result<Scenario, ScenarioError>> {
    if let Some((n, bytes)) = BUILTIN_SUMO.iter().find(|(n, _)| *n == name) {
        return Some(format::from_bytes(bytes, &format!("built-in scenario {n}")));
    }
    if CYCLES.contains(&name) {
        return Some(cycle(name));
    }
    None
}

/// Where drive-cycle CSVs (`NAME.csv`, columns `time_s,speed_mps`) are
/// looked for: `$ECODRIVE_DATA/cycles`, `./data/cycles`, and the source
/// tree's `data/cycles`.
fn cycle_dirs() -> Vec<PathBuf> {
    let mut dirs = Vec::new();
    if let Some(d) = std::env::var_os("ECODRIVE_DATA") {
        dirs.push(PathBuf::from(d).join("cycles"));
    }
    dirs.push(PathBuf::from("data/cycles"));
    dirs.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/cycles"));
    dirs
}

fn cycle(name: &str) -> Result<Scenario, ScenarioError> {
    let dirs = cycle_dirs();
    let Some(path) = dirs
        .iter()
        .map(|d| d.join(format!("{name}.csv")))
        .find(|p| p.exists())
    else {
        return Err(ScenarioError::Io {
            file: format!("{name}.csv"),
            source: std::io::Error::new(
                std::io::ErrorKind::NotFound,
                format!(
                    "drive cycle not found in {}",
                    dirs.iter()
                        .map(|d| d.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ),
        });
    };
    let (t, v) = read_speed_csv(&path)?;
    let mut sc = Scenario::from_speed_trace(name, &t, &v)?;
    sc.description = format!(
        "EPA {} drive cycle as a lead vehicle (no signals)",
        name.to_uppercase()
    );
    sc.metadata.source = "drive-cycle".into();
    sc.metadata.inputs = vec![path.display().to_string()];
    Ok(sc)
}

/// Read a `time_s,speed_mps` CSV (header required).
pub(crate) fn read_speed_csv(
    path: &std::path::Path,
) -> Result<(Vec<f64>, Vec<f64>), ScenarioError> {
    let file = path.display().to_string();
    let mut rdr = csv::Reader::from_path(path).map_err(|e| ScenarioError::Syntax {
        file: file.clone(),
        location: "header".into(),
        message: e.to_string(),
    })?;
    let headers = rdr
        .headers()
        .map_err(|e| ScenarioError::Syntax {
            file: file.clone(),
            location: "header".into(),
            message: e.to_string(),
        })?
        .clone();
    let col = |name: &str| -> Result<usize, ScenarioError> {
        headers
            .iter()
            .position(|h| h.trim() == name)
            .ok_or_else(|| {
                ScenarioError::invalid(
                    &file,
                    "header",
                    name,
                    format!("a column `{name}`"),
                    format!("columns {:?}", headers.iter().collect::<Vec<_>>()),
                )
            })
    };
    let (it, iv) = (col("time_s")?, col("speed_mps")?);
    let (mut t, mut v) = (Vec::new(), Vec::new());
    for (row, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| ScenarioError::Syntax {
            file: file.clone(),
            location: format!("row {}", row + 1),
            message: e.to_string(),
        })?;
        let get = |i: usize, name: &str| -> Result<f64, ScenarioError> {
            let s = rec.get(i).unwrap_or("").trim();
            s.parse::<f64>().map_err(|_| {
                ScenarioError::invalid(
                    &file,
                    format!("row {}", row + 1),
                    name,
                    "a number",
                    format!("{s:?}"),
                )
            })
        };
        t.push(get(it, "time_s")?);
        v.push(get(iv, "speed_mps")?);
    }
    Ok((t, v))
}
