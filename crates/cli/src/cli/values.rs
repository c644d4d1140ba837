//! Value parsers of command-line flags: every float flag is checked to be
//! finite and inside its range when the command line is parsed, so a bad
//! value is a usage error (exit code 2) naming the flag.

/// Parse a float and require it finite.
fn finite(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{v}: expected a finite number"))
    }
}

/// A finite number > 0.
pub fn positive(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{v}: expected a finite number > 0"))
    }
}

/// A finite number ≥ 0.
pub fn non_negative(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("{v}: expected a finite number ≥ 0"))
    }
}

/// Any finite number.
pub fn any_finite(s: &str) -> Result<f64, String> {
    finite(s)
}

/// A vehicle length in (0, 30] m (the scenario format's range).
pub fn vehicle_length(s: &str) -> Result<f64, String> {
    let v = positive(s)?;
    if v <= 30.0 {
        Ok(v)
    } else {
        Err(format!("{v} m: expected a vehicle length in (0, 30] m"))
    }
}

/// Most worker threads a command accepts.
pub const MAX_THREADS: usize = 1024;

/// A worker thread count in 1..=[`MAX_THREADS`].
pub fn threads(s: &str) -> Result<usize, String> {
    let n: usize = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a whole number"))?;
    if (1..=MAX_THREADS).contains(&n) {
        Ok(n)
    } else {
        Err(format!("{n}: expected 1..={MAX_THREADS} threads"))
    }
}
