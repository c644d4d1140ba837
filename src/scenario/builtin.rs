//! Built-in scenarios: the SUMO corridor set embedded in the binary
//! (`data/scenarios/*.json.gz`, listed in `data/scenarios/manifest.toml`)
//! and the EPA drive cycles as signal-free lead vehicles.

use super::{format, Scenario, ScenarioError};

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

fn cycle(name: &str) -> Result<Scenario, ScenarioError> {
    // The cycles are embedded in the binary (`ecodrive::cycles`).
    let trace = crate::cycles::SpeedTrace::load(name).map_err(|e| ScenarioError::Inconsistent {
        file: format!("built-in drive cycle {name}"),
        message: e.to_string(),
    })?;
    let mut sc = Scenario::from_speed_trace(name, &trace.time_s, &trace.speed_mps)?;
    sc.description = format!(
        "EPA {} drive cycle as a lead vehicle (no signals)",
        name.to_uppercase()
    );
    sc.metadata.source = "drive-cycle".into();
    sc.metadata.inputs = vec![format!("data/cycles/{name}.csv")];
    Ok(sc)
}
