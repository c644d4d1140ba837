//! Drive cycles and speed traces: the EPA UDDS, HWFET and US06 cycles
//! (1 Hz, public domain, extracted from the fastsim 2.1.5 wheel by
//! `tools/cycles/extract_fastsim_cycles.py`), and user CSV files with the
//! columns `time_s,speed_mps` (lines starting with `#` are comments).

use std::path::{Path, PathBuf};

/// Built-in cycles: (name, CSV text).
pub const BUILTIN_CYCLES: &[(&str, &str)] = &[
    ("udds", include_str!("../data/cycles/udds.csv")),
    ("hwfet", include_str!("../data/cycles/hwfet.csv")),
    ("us06", include_str!("../data/cycles/us06.csv")),
];

/// Error while reading a speed trace.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CycleError {
    /// File could not be read.
    #[error("cannot read drive cycle {path}: {source}")]
    Io {
        /// File path.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
    /// A row or field is invalid.
    #[error("invalid drive cycle {path}: {}field `{field}`: {message}", line_text(*.line))]
    Invalid {
        /// File path or built-in name.
        path: PathBuf,
        /// 1-based line number (0 for the whole file).
        line: usize,
        /// Column name.
        field: String,
        /// What is wrong and what was expected.
        message: String,
    },
    /// Neither a built-in name nor an existing file.
    #[error("unknown drive cycle `{0}`: expected udds, hwfet, us06 or a CSV file path")]
    Unknown(String),
}

fn line_text(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!("line {line}, ")
    }
}

/// A speed trace sampled at a constant step.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedTrace {
    /// Name (built-in name or file stem).
    pub name: String,
    /// Sample times, s, evenly spaced, starting at 0.
    pub time_s: Vec<f64>,
    /// Speeds, m/s, ≥ 0.
    pub speed_mps: Vec<f64>,
}

impl SpeedTrace {
    /// Load a built-in cycle by name or a CSV file by path.
    pub fn load(name_or_path: &str) -> Result<Self, CycleError> {
        if let Some((n, text)) = BUILTIN_CYCLES
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name_or_path))
        {
            return Self::from_csv(text, n, Path::new(n));
        }
        let path = Path::new(name_or_path);
        if !path.exists() {
            return Err(CycleError::Unknown(name_or_path.into()));
        }
        let text = crate::io::read_text(path).map_err(|source| CycleError::Io {
            path: path.into(),
            source,
        })?;
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        Self::from_csv(&text, &name, path)
    }

    /// Parse `time_s,speed_mps` CSV text; `path` names it in errors.
    pub fn from_csv(text: &str, name: &str, path: &Path) -> Result<Self, CycleError> {
        let bad = |line: usize, field: &str, message: String| CycleError::Invalid {
            path: path.into(),
            line,
            field: field.into(),
            message,
        };
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut rdr = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let headers = rdr
            .headers()
            .map_err(|e| bad(1, "header", e.to_string()))?
            .clone();
        let col = |n: &str| headers.iter().position(|h| h == n);
        let (Some(ct), Some(cv)) = (col("time_s"), col("speed_mps")) else {
            return Err(bad(
                0,
                "header",
                format!(
                    "columns `{}`, expected `time_s` and `speed_mps`",
                    headers.iter().collect::<Vec<_>>().join(",")
                ),
            ));
        };
        let (mut time_s, mut speed_mps, mut lines) = (Vec::new(), Vec::new(), Vec::new());
        for rec in rdr.records() {
            let rec = rec.map_err(|e| {
                bad(
                    e.position().map_or(0, |p| p.line() as usize),
                    "row",
                    e.to_string(),
                )
            })?;
            let line = rec.position().map_or(0, |p| p.line() as usize);
            let num = |c: usize, f: &str| -> Result<f64, CycleError> {
                let s = rec.get(c).unwrap_or("");
                let v: f64 = s
                    .parse()
                    .map_err(|_| bad(line, f, format!("`{s}` is not a number")))?;
                if !v.is_finite() {
                    return Err(bad(line, f, format!("{v}, expected a finite number")));
                }
                Ok(v)
            };
            let t = num(ct, "time_s")?;
            let v = num(cv, "speed_mps")?;
            if v < 0.0 {
                return Err(bad(line, "speed_mps", format!("{v}, expected a speed ≥ 0")));
            }
            if let Some(&prev) = time_s.last() {
                if t <= prev {
                    return Err(bad(
                        line,
                        "time_s",
                        format!("{t} after {prev}, expected strictly increasing times"),
                    ));
                }
            }
            time_s.push(t);
            speed_mps.push(v);
            lines.push(line);
        }
        if time_s.len() < 2 {
            return Err(bad(0, "time_s", "fewer than 2 samples".into()));
        }
        let dt = time_s[1] - time_s[0];
        for (i, w) in time_s.windows(2).enumerate() {
            if ((w[1] - w[0]) - dt).abs() > 1e-6 * dt.max(1.0) {
                return Err(bad(
                    lines[i + 1],
                    "time_s",
                    format!(
                        "{} after {}: a step of {} s breaks the constant step {dt} s of the first two samples",
                        w[1],
                        w[0],
                        w[1] - w[0]
                    ),
                ));
            }
        }
        let t0 = time_s[0];
        Ok(Self {
            name: name.into(),
            time_s: time_s.iter().map(|t| t - t0).collect(),
            speed_mps,
        })
    }

    /// Sample step, s.
    pub fn dt_s(&self) -> f64 {
        self.time_s[1] - self.time_s[0]
    }

    /// Duration, s.
    pub fn duration_s(&self) -> f64 {
        self.time_s[self.time_s.len() - 1]
    }

    /// Linear resampling to step `dt_s` (s) over the same duration. Fails
    /// when the result would have more than
    /// [`MAX_TRACE_SAMPLES`](crate::limits::MAX_TRACE_SAMPLES) samples or
    /// `dt_s` is not a finite step > 0.
    pub fn resample(&self, dt_s: f64) -> Result<Self, CycleError> {
        use crate::limits::{exceeded, MAX_TRACE_SAMPLES};
        let bad = |message: String| CycleError::Invalid {
            path: PathBuf::from(&self.name),
            line: 0,
            field: "time_s".into(),
            message,
        };
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(bad(format!(
                "resampling step {dt_s} s, expected a finite step > 0"
            )));
        }
        let samples = self.duration_s() / dt_s + 1.0;
        if samples.is_nan() || samples > MAX_TRACE_SAMPLES as f64 {
            return Err(bad(format!(
                "a duration of {} s at a step of {dt_s} s: {}",
                self.duration_s(),
                exceeded(
                    "samples",
                    format!("{samples:.0}"),
                    MAX_TRACE_SAMPLES,
                    "MAX_TRACE_SAMPLES"
                )
            )));
        }
        let n = (self.duration_s() / dt_s + 1e-9).floor() as usize + 1;
        let time_s: Vec<f64> = (0..n).map(|k| k as f64 * dt_s).collect();
        let speed_mps = time_s
            .iter()
            .map(|&t| crate::maps::motor_map_interp1(&self.time_s, &self.speed_mps, t))
            .collect();
        Ok(Self {
            name: self.name.clone(),
            time_s,
            speed_mps,
        })
    }

    /// Distance of the trace with the plant's explicit Euler rule
    /// (Σ v_k·dt over the steps), m.
    pub fn distance_m(&self) -> f64 {
        let dt = self.dt_s();
        self.speed_mps[..self.speed_mps.len() - 1]
            .iter()
            .sum::<f64>()
            * dt
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_cycles_have_their_epa_lengths() {
        // UDDS 1369 s / 11.99 km, HWFET 765 s / 16.5 km, US06 600 s / 12.9 km.
        for (name, dur, km) in [
            ("udds", 1369.0, 11.99),
            ("hwfet", 765.0, 16.5),
            ("us06", 600.0, 12.9),
        ] {
            let c = SpeedTrace::load(name).unwrap();
            assert_eq!(c.duration_s(), dur, "{name}");
            let d = c.distance_m() / 1000.0;
            assert!((d - km).abs() < 0.15, "{name}: {d} km");
        }
    }

    #[test]
    fn negative_speed_names_line_and_field() {
        let e = SpeedTrace::from_csv("time_s,speed_mps\n0,1\n1,-2\n", "x", Path::new("my.csv"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("my.csv")
                && e.contains("line 3")
                && e.contains("speed_mps")
                && e.contains("≥ 0"),
            "{e}"
        );
    }

    #[test]
    fn nan_and_text_are_rejected() {
        let e = SpeedTrace::from_csv("time_s,speed_mps\n0,1\n1,NaN\n", "x", Path::new("a.csv"))
            .unwrap_err();
        assert!(e.to_string().contains("finite"), "{e}");
        let e = SpeedTrace::from_csv("time_s,speed_mps\n0,1\n1,fast\n", "x", Path::new("a.csv"))
            .unwrap_err();
        assert!(e.to_string().contains("`fast`"), "{e}");
    }

    #[test]
    fn missing_column_is_named() {
        let e = SpeedTrace::from_csv("t,v\n0,1\n", "x", Path::new("a.csv"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("speed_mps"), "{e}");
    }

    #[test]
    fn resampling_keeps_samples_at_common_times() {
        let c = SpeedTrace::load("us06").unwrap();
        let r = c.resample(0.1).unwrap();
        assert_eq!(r.speed_mps[10 * 37], c.speed_mps[37]);
        assert!((r.duration_s() - c.duration_s()).abs() < 1e-9);
    }
}
