//! The journal of finished runs that lets a killed sweep resume.

use super::runs::SweepRun;
use super::table::{Cell, ColumnType, Table};
use super::{io_err, SweepError};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// File name of the journal of finished runs in a sweep output directory.
pub const JOURNAL_NAME: &str = "sweep.journal.jsonl";

/// Format tag of the journal's first line.
pub const JOURNAL_FORMAT: &str = "ecodrive-sweep-journal/1";

/// The journal of a sweep in progress: one JSON line per finished run,
/// appended (and flushed) as soon as the run ends, after a header line that
/// identifies the sweep (grid, shard, options, preset). A sweep killed at
/// any moment and started again with the same command reads it back and
/// runs only what is missing; a line cut by the kill is dropped (that run
/// is redone). The journal is removed once the tables are written.
pub struct Journal {
    path: PathBuf,
    file: std::sync::Mutex<std::fs::File>,
}

#[derive(Serialize, Deserialize)]
struct JournalHeader {
    format: String,
    key: String,
}

#[derive(Serialize, Deserialize)]
struct JournalRow {
    run_index: usize,
    cells: Vec<(String, ColumnType, String)>,
}

/// Rows of finished runs read back from a journal: `(run index, columns,
/// types, cells)`.
pub type JournalRows = Vec<(usize, Vec<String>, Vec<ColumnType>, Vec<Cell>)>;

impl Journal {
    /// Open the journal in `dir` for the sweep identified by `key` (any
    /// text that changes when the results would: grid, shard, options,
    /// preset). Returns the journal, positioned to append, and the runs it
    /// already holds; a journal of another sweep is discarded.
    pub fn open(dir: &Path, key: &str) -> Result<(Self, JournalRows), SweepError> {
        use std::io::Write as _;
        let path = dir.join(JOURNAL_NAME);
        let mut rows: JournalRows = Vec::new();
        let mut valid_len = 0usize;
        if let Ok(text) = std::fs::read_to_string(&path) {
            let mut lines = text.split_inclusive('\n');
            let header_ok = lines.next().is_some_and(|l| {
                l.ends_with('\n')
                    && serde_json::from_str::<JournalHeader>(l)
                        .is_ok_and(|h| h.format == JOURNAL_FORMAT && h.key == key)
            });
            if header_ok {
                valid_len = text.split_inclusive('\n').next().map_or(0, str::len);
                for l in lines {
                    // A line without its newline was cut by a kill.
                    let Some(row) = l
                        .strip_suffix('\n')
                        .and_then(|l| serde_json::from_str::<JournalRow>(l).ok())
                    else {
                        break;
                    };
                    let mut cells = Vec::with_capacity(row.cells.len());
                    for (_, ty, text) in &row.cells {
                        match Cell::parse(*ty, text) {
                            Some(c) => cells.push(c),
                            None => break,
                        }
                    }
                    if cells.len() != row.cells.len() {
                        break;
                    }
                    let (cols, types): (Vec<String>, Vec<ColumnType>) =
                        row.cells.into_iter().map(|(c, t, _)| (c, t)).unzip();
                    rows.push((row.run_index, cols, types, cells));
                    valid_len += l.len();
                }
            }
        }
        let io = io_err(&path);
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(io)?;
        if valid_len == 0 {
            rows.clear();
            file.set_len(0).map_err(io_err(&path))?;
            let h = serde_json::to_string(&JournalHeader {
                format: JOURNAL_FORMAT.into(),
                key: key.into(),
            })
            .unwrap_or_default();
            writeln!(file, "{h}").map_err(io_err(&path))?;
        } else {
            file.set_len(valid_len as u64).map_err(io_err(&path))?;
        }
        use std::io::Seek as _;
        file.seek(std::io::SeekFrom::End(0))
            .map_err(io_err(&path))?;
        file.flush().map_err(io_err(&path))?;
        Ok((
            Self {
                path,
                file: std::sync::Mutex::new(file),
            },
            rows,
        ))
    }

    /// Append a finished run (one line, written with a single `write`).
    pub fn record(&self, run: &SweepRun) -> Result<(), SweepError> {
        use std::io::Write as _;
        let row = JournalRow {
            run_index: run.spec.index,
            cells: run
                .cells()
                .into_iter()
                .map(|(c, cell)| (c, cell.ty(), cell.to_text()))
                .collect(),
        };
        let mut line = serde_json::to_string(&row).unwrap_or_default();
        line.push('\n');
        let mut f = self.file.lock().unwrap_or_else(|e| e.into_inner());
        f.write_all(line.as_bytes())
            .and_then(|()| f.flush())
            .map_err(io_err(&self.path))
    }

    /// Remove the journal (after the tables are written).
    pub fn remove(self) -> Result<(), SweepError> {
        let path = self.path.clone();
        drop(self.file);
        std::fs::remove_file(&path).map_err(io_err(&path))
    }
}

impl Table {
    /// The table of journal rows and newly finished runs, ordered by run
    /// index. Fails when their columns differ.
    pub fn from_journal_and_runs(old: JournalRows, runs: &[SweepRun]) -> Result<Self, SweepError> {
        let new = Self::from_runs(runs);
        let mut t = new.clone();
        t.rows.clear();
        let mut rows: Vec<(usize, Vec<Cell>)> =
            runs.iter().map(|r| r.spec.index).zip(new.rows).collect();
        for (i, cols, types, cells) in old {
            if t.columns.is_empty() {
                t.columns = cols.clone();
                t.types = types.clone();
            }
            if cols != t.columns || types != t.types {
                return Err(SweepError::Merge(format!(
                    "the journal's run {i} has other columns than this ecodrive writes; remove {JOURNAL_NAME} and run again"
                )));
            }
            rows.push((i, cells));
        }
        rows.sort_by_key(|(i, _)| *i);
        rows.dedup_by_key(|(i, _)| *i);
        t.rows = rows.into_iter().map(|(_, r)| r).collect();
        Ok(t)
    }
}
