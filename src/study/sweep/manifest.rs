//! The manifest of a sweep output directory, writing and reading the
//! directory, and merging shards.

use super::grid::{Grid, Shard};
use super::table::{Cell, ColumnType, Table};
use super::{io_err, SweepError};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The manifest `sweep.json` written beside a (shard) table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Format tag, `ecodrive-sweep/1`.
    pub format: String,
    /// The full grid.
    pub grid: Grid,
    /// The shard this table holds (1/1 for a whole or merged table).
    pub shard: Shard,
    /// Whether wall-time budgets were off.
    pub deterministic: bool,
    /// Column names.
    pub columns: Vec<String>,
    /// Column types.
    pub types: Vec<ColumnType>,
    /// Run indices in the table.
    pub run_indices: Vec<usize>,
    /// Wall time of the sweep, s.
    pub wall_s: f64,
    /// Worker threads.
    pub threads: usize,
}

/// Format tag of [`Manifest`].
pub const MANIFEST_FORMAT: &str = "ecodrive-sweep/1";

/// File names inside a sweep output directory.
pub const CSV_NAME: &str = "sweep.csv";
/// Parquet table file name.
pub const PARQUET_NAME: &str = "sweep.parquet";
/// Manifest file name.
pub const MANIFEST_NAME: &str = "sweep.json";

/// Write `table` as `sweep.csv`, `sweep.parquet` (with the `parquet`
/// feature) and `sweep.json` in `dir`.
pub fn write_dir(dir: &Path, table: &Table, manifest: &Manifest) -> Result<(), SweepError> {
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    table.write_csv(&dir.join(CSV_NAME))?;
    #[cfg(feature = "parquet")]
    table.write_parquet(&dir.join(PARQUET_NAME))?;
    let p = dir.join(MANIFEST_NAME);
    let text = serde_json::to_string_pretty(manifest).map_err(|e| SweepError::Table {
        path: p.clone(),
        message: e.to_string(),
    })?;
    crate::io::write_atomic(&p, text).map_err(io_err(&p))
}

/// Read the manifest and table of a sweep output directory.
pub fn read_dir(dir: &Path) -> Result<(Manifest, Table), SweepError> {
    let p = dir.join(MANIFEST_NAME);
    let text = crate::io::read_text(&p).map_err(io_err(&p))?;
    let m: Manifest = serde_json::from_str(&text).map_err(|e| SweepError::Table {
        path: p.clone(),
        message: e.to_string(),
    })?;
    if m.format != MANIFEST_FORMAT {
        return Err(SweepError::Table {
            path: p,
            message: format!("format `{}`, expected `{MANIFEST_FORMAT}`", m.format),
        });
    }
    let t = Table::read_csv(&dir.join(CSV_NAME), &m.columns, &m.types)?;
    Ok((m, t))
}

/// [`merge`] of shard directories: the same checks, but an error names the
/// shard directory and, for differing columns, the column.
pub fn merge_dirs(parts: &[(PathBuf, Manifest, Table)]) -> Result<(Manifest, Table), SweepError> {
    if let Some((d0, m0, _)) = parts.first() {
        for (d, m, _) in &parts[1..] {
            let name = |d: &Path, m: &Manifest| {
                format!(
                    "{} (shard {}/{})",
                    d.display(),
                    m.shard.index,
                    m.shard.count
                )
            };
            if m.grid != m0.grid {
                return Err(SweepError::Merge(format!(
                    "{} is of a different grid than {}",
                    name(d, m),
                    name(d0, m0)
                )));
            }
            if m.columns != m0.columns || m.types != m0.types {
                let i = (0..m.columns.len().max(m0.columns.len()))
                    .find(|&i| {
                        m.columns.get(i) != m0.columns.get(i) || m.types.get(i) != m0.types.get(i)
                    })
                    .unwrap_or(0);
                return Err(SweepError::Merge(format!(
                    "{} has column {} `{}` ({:?}) where {} has `{}` ({:?})",
                    name(d, m),
                    i + 1,
                    m.columns.get(i).map_or("(none)", String::as_str),
                    m.types.get(i),
                    name(d0, m0),
                    m0.columns.get(i).map_or("(none)", String::as_str),
                    m0.types.get(i),
                )));
            }
            if m.deterministic != m0.deterministic {
                return Err(SweepError::Merge(format!(
                    "{} differs from {} in `deterministic` (one was run with --timed)",
                    name(d, m),
                    name(d0, m0)
                )));
            }
        }
    }
    let plain: Vec<(Manifest, Table)> = parts
        .iter()
        .map(|(_, m, t)| (m.clone(), t.clone()))
        .collect();
    merge(&plain).map_err(|e| match e {
        SweepError::Merge(msg) => {
            let dirs: Vec<String> = parts
                .iter()
                .map(|(d, _, _)| d.display().to_string())
                .collect();
            SweepError::Merge(format!("{msg} (shards {})", dirs.join(", ")))
        }
        other => other,
    })
}

/// Merge shard tables of one grid into the table of the whole grid,
/// ordered by run index. Fails when the parts are of different grids or
/// columns, a run appears twice, or a run is missing.
pub fn merge(parts: &[(Manifest, Table)]) -> Result<(Manifest, Table), SweepError> {
    let Some((first, _)) = parts.first() else {
        return Err(SweepError::Merge("no shard given".into()));
    };
    let mut rows: Vec<(u64, Vec<Cell>)> = Vec::new();
    let mut wall = 0.0f64;
    for (m, t) in parts {
        if m.grid != first.grid {
            return Err(SweepError::Merge(format!(
                "shard {}/{} is of a different grid",
                m.shard.index, m.shard.count
            )));
        }
        if m.columns != first.columns || m.types != first.types {
            return Err(SweepError::Merge(format!(
                "shard {}/{} has different columns",
                m.shard.index, m.shard.count
            )));
        }
        if m.deterministic != first.deterministic {
            return Err(SweepError::Merge("shards differ in `deterministic`".into()));
        }
        let ri = t
            .col("run_index")
            .ok_or_else(|| SweepError::Merge("no run_index column".into()))?;
        wall = wall.max(m.wall_s);
        for r in &t.rows {
            let Cell::U(i) = r[ri] else {
                return Err(SweepError::Merge("run_index is not an integer".into()));
            };
            rows.push((i, r.clone()));
        }
    }
    rows.sort_by_key(|(i, _)| *i);
    for w in rows.windows(2) {
        if w[0].0 == w[1].0 {
            return Err(SweepError::Merge(format!("run {} appears twice", w[0].0)));
        }
    }
    let total = first.grid.len();
    if rows.len() != total {
        let have: std::collections::BTreeSet<u64> = rows.iter().map(|(i, _)| *i).collect();
        let missing: Vec<u64> = (0..total as u64)
            .filter(|i| !have.contains(i))
            .take(10)
            .collect();
        return Err(SweepError::Merge(format!(
            "{} of {total} runs present; missing e.g. {missing:?}",
            rows.len()
        )));
    }
    let table = Table {
        columns: first.columns.clone(),
        types: first.types.clone(),
        rows: rows.into_iter().map(|(_, r)| r).collect(),
    };
    let manifest = Manifest {
        shard: Shard::ALL,
        run_indices: (0..total).collect(),
        wall_s: wall,
        ..first.clone()
    };
    Ok((manifest, table))
}
