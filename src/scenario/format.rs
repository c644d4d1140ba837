//! The `ecodrive-scenario/1` file format: JSON, one lead sample per line,
//! optionally gzip'd. See `docs/SCENARIO_FORMAT.md` for the full
//! description.

use super::{
    LeadSample, Metadata, RoutePiece, RouteProfile, Scenario, ScenarioError, Signal, FORMAT_VERSION,
};
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::Path;

/// Column names of `lead.samples`, in order.
pub const LEAD_COLUMNS: [&str; 4] = ["t_s", "d_m", "v_mps", "a_mps2"];

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileV1 {
    format: String,
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    reference_analog: Option<String>,
    metadata: Metadata,
    lead: LeadFile,
    #[serde(default)]
    signals: Vec<Signal>,
    #[serde(default)]
    speed_limit_mps: Vec<PieceFile>,
    #[serde(default)]
    grade_rad: Vec<PieceFile>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct LeadFile {
    length_m: f64,
    columns: Vec<String>,
    samples: Vec<[f64; 4]>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PieceFile {
    from_m: f64,
    value: f64,
}

/// Parse and validate JSON text; `file` names the source in errors.
pub fn from_json_str(text: &str, file: &str) -> Result<Scenario, ScenarioError> {
    let f: FileV1 = serde_json::from_str(text).map_err(|e| ScenarioError::Syntax {
        file: file.to_string(),
        location: format!("line {} column {}", e.line(), e.column()),
        message: e.to_string(),
    })?;
    if f.format != FORMAT_VERSION {
        return Err(ScenarioError::invalid(
            file,
            "top level",
            "format",
            format!("\"{FORMAT_VERSION}\""),
            format!("\"{}\"", f.format),
        ));
    }
    if f.lead.columns != LEAD_COLUMNS {
        return Err(ScenarioError::invalid(
            file,
            "lead",
            "columns",
            format!("{LEAD_COLUMNS:?}"),
            format!("{:?}", f.lead.columns),
        ));
    }
    let sc = Scenario {
        name: f.name,
        description: f.description,
        reference_analog: f.reference_analog,
        metadata: f.metadata,
        lead: f
            .lead
            .samples
            .iter()
            .map(|r| LeadSample {
                t: r[0],
                d: r[1],
                v: r[2],
                a: r[3],
            })
            .collect(),
        lead_length_m: f.lead.length_m,
        signals: f.signals,
        speed_limit: profile(&f.speed_limit_mps),
        grade: profile(&f.grade_rad),
    };
    sc.validate(file)?;
    Ok(sc)
}

fn profile(p: &[PieceFile]) -> RouteProfile {
    RouteProfile {
        pieces: p
            .iter()
            .map(|p| RoutePiece {
                from_m: p.from_m,
                value: p.value,
            })
            .collect(),
    }
}

/// Decode bytes that are either plain UTF-8 JSON or gzip'd JSON (detected
/// by the gzip magic number).
pub fn from_bytes(bytes: &[u8], file: &str) -> Result<Scenario, ScenarioError> {
    let text = crate::io::decode_text(bytes.to_vec()).map_err(|e| ScenarioError::Syntax {
        file: file.to_string(),
        location: "file".into(),
        message: e.to_string(),
    })?;
    from_json_str(&text, file)
}

/// Read and validate a scenario file.
pub fn read_path(path: &Path) -> Result<Scenario, ScenarioError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|source| ScenarioError::Io {
        file: file.clone(),
        source,
    })?;
    from_bytes(&bytes, &file)
}

/// Write a scenario (gzip'd when the file name ends in `.gz`).
pub fn write_path(sc: &Scenario, path: &Path) -> Result<(), ScenarioError> {
    let file = path.display().to_string();
    let text = to_json_string(sc);
    let io = |source| ScenarioError::Io {
        file: file.clone(),
        source,
    };
    if path.extension().is_some_and(|e| e == "gz") {
        crate::io::write_atomic_with(
            path,
            |tmp| {
                let f = std::fs::File::create(tmp)?;
                let mut enc = flate2::write::GzEncoder::new(f, flate2::Compression::best());
                enc.write_all(text.as_bytes())?;
                enc.finish()?;
                Ok(())
            },
            |e| e,
        )
        .map_err(io)?;
    } else {
        crate::io::write_atomic(path, text).map_err(io)?;
    }
    Ok(())
}

/// Shortest decimal text for `x` rounded to `decimals` places (no `-0`).
fn num(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

fn json<T: Serialize + ?Sized>(v: &T) -> String {
    // Serialising plain data structures to a String cannot fail.
    serde_json::to_string(v).unwrap_or_else(|_| "null".into())
}

/// Render the scenario as `ecodrive-scenario/1` JSON. Lead samples are
/// written one per line, rounded to 4 decimals (t, v, a) and 3 decimals
/// (d, i.e. mm); signal intervals one per line.
pub fn to_json_string(sc: &Scenario) -> String {
    let mut o = String::with_capacity(64 * sc.lead.len() + 4096);
    o.push_str("{\n");
    o.push_str(&format!("  \"format\": {},\n", json(FORMAT_VERSION)));
    o.push_str(&format!("  \"name\": {},\n", json(&sc.name)));
    o.push_str(&format!("  \"description\": {},\n", json(&sc.description)));
    o.push_str(&format!(
        "  \"reference_analog\": {},\n",
        json(&sc.reference_analog)
    ));
    let meta = serde_json::to_string_pretty(&sc.metadata).unwrap_or_else(|_| "{}".into());
    o.push_str(&format!(
        "  \"metadata\": {},\n",
        meta.replace('\n', "\n  ")
    ));
    o.push_str("  \"speed_limit_mps\": [");
    pieces(&mut o, &sc.speed_limit, 4);
    o.push_str("],\n  \"grade_rad\": [");
    pieces(&mut o, &sc.grade, 6);
    o.push_str("],\n  \"signals\": [");
    for (i, s) in sc.signals.iter().enumerate() {
        o.push_str(if i == 0 { "\n" } else { ",\n" });
        o.push_str(&format!(
            "    {{\n      \"id\": {},\n      \"stop_line_m\": {},\n      \"intervals\": [",
            json(&s.id),
            num(s.stop_line_m, 3)
        ));
        for (j, iv) in s.intervals.iter().enumerate() {
            o.push_str(if j == 0 { "\n" } else { ",\n" });
            o.push_str(&format!(
                "        {{\"start_s\": {}, \"end_s\": {}, \"state\": \"{}\"}}",
                num(iv.start_s, 4),
                num(iv.end_s, 4),
                iv.state.as_str()
            ));
        }
        o.push_str("\n      ]\n    }");
    }
    if !sc.signals.is_empty() {
        o.push_str("\n  ");
    }
    o.push_str("],\n  \"lead\": {\n");
    o.push_str(&format!(
        "    \"length_m\": {},\n",
        num(sc.lead_length_m, 3)
    ));
    o.push_str(&format!("    \"columns\": {},\n", json(&LEAD_COLUMNS)));
    o.push_str("    \"samples\": [");
    for (i, s) in sc.lead.iter().enumerate() {
        o.push_str(if i == 0 { "\n" } else { ",\n" });
        o.push_str(&format!(
            "      [{}, {}, {}, {}]",
            num(s.t, 4),
            num(s.d, 3),
            num(s.v, 4),
            num(s.a, 4)
        ));
    }
    o.push_str("\n    ]\n  }\n}\n");
    o
}

fn pieces(o: &mut String, p: &RouteProfile, decimals: usize) {
    for (i, p) in p.pieces.iter().enumerate() {
        o.push_str(if i == 0 { "\n" } else { ",\n" });
        o.push_str(&format!(
            "    {{\"from_m\": {}, \"value\": {}}}",
            num(p.from_m, 3),
            num(p.value, decimals)
        ));
    }
    if !p.pieces.is_empty() {
        o.push_str("\n  ");
    }
}
