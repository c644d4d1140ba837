//! The typed table of a sweep (one row per run) and its CSV and Parquet I/O.

use super::runs::SweepRun;
use super::{io_err, SweepError, TIMING_COLUMNS};
use crate::sim::metrics::Summary;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A typed table cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Unsigned integer.
    U(u64),
    /// Signed integer.
    I(i64),
    /// Float.
    F(f64),
    /// Boolean.
    B(bool),
    /// Text.
    S(String),
}

/// Column types of a [`Table`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ColumnType {
    /// u64.
    U64,
    /// i64.
    I64,
    /// f64.
    F64,
    /// bool.
    Bool,
    /// UTF-8 text.
    Str,
}

impl Cell {
    pub(super) fn ty(&self) -> ColumnType {
        match self {
            Self::U(_) => ColumnType::U64,
            Self::I(_) => ColumnType::I64,
            Self::F(_) => ColumnType::F64,
            Self::B(_) => ColumnType::Bool,
            Self::S(_) => ColumnType::Str,
        }
    }

    /// The CSV text (floats in Rust's shortest round-trip form).
    pub fn to_text(&self) -> String {
        match self {
            Self::U(v) => v.to_string(),
            Self::I(v) => v.to_string(),
            Self::F(v) => v.to_string(),
            Self::B(v) => v.to_string(),
            Self::S(v) => v.clone(),
        }
    }

    pub(super) fn parse(ty: ColumnType, s: &str) -> Option<Self> {
        Some(match ty {
            ColumnType::U64 => Self::U(s.parse().ok()?),
            ColumnType::I64 => Self::I(s.parse().ok()?),
            ColumnType::F64 => Self::F(s.parse().ok()?),
            ColumnType::Bool => Self::B(s.parse().ok()?),
            ColumnType::Str => Self::S(s.to_string()),
        })
    }

    /// The value as f64 (integers converted, booleans 0/1, text NaN).
    pub fn as_f64(&self) -> f64 {
        match self {
            Self::U(v) => *v as f64,
            Self::I(v) => *v as f64,
            Self::F(v) => *v,
            Self::B(v) => f64::from(u8::from(*v)),
            Self::S(_) => f64::NAN,
        }
    }
}

/// A sweep table: one row per run, typed columns.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    /// Column names.
    pub columns: Vec<String>,
    /// Column types.
    pub types: Vec<ColumnType>,
    /// Rows (same length as `columns`).
    pub rows: Vec<Vec<Cell>>,
}

/// The summary's fields in declaration order with their types.
fn summary_cells(s: &Summary) -> Vec<(String, Cell)> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let json = serde_json::to_value(s).unwrap_or_default();
    if w.serialize(s).is_err() {
        return Vec::new();
    }
    let Ok(data) = w.into_inner() else {
        return Vec::new();
    };
    let mut r = csv::Reader::from_reader(&data[..]);
    let Ok(headers) = r.headers().cloned() else {
        return Vec::new();
    };
    let Some(Ok(rec)) = r.records().next() else {
        return Vec::new();
    };
    headers
        .iter()
        .zip(rec.iter())
        .map(|(h, v)| {
            let cell = match json.get(h) {
                Some(serde_json::Value::Bool(b)) => Cell::B(*b),
                Some(serde_json::Value::Number(n)) if n.is_u64() => {
                    Cell::U(n.as_u64().unwrap_or_default())
                }
                Some(serde_json::Value::Number(n)) if n.is_i64() => {
                    Cell::I(n.as_i64().unwrap_or_default())
                }
                Some(serde_json::Value::String(s)) => Cell::S(s.clone()),
                // f64 (serde_json writes NaN/inf as null): the CSV text.
                _ => Cell::F(v.parse().unwrap_or(f64::NAN)),
            };
            (h.to_string(), cell)
        })
        .collect()
}

impl SweepRun {
    /// The row's (column, cell) pairs.
    pub fn cells(&self) -> Vec<(String, Cell)> {
        let s = &self.spec;
        let mut out = vec![
            ("run_index".to_string(), Cell::U(s.index as u64)),
            ("scenario".into(), Cell::S(s.scenario.clone())),
            ("noise".into(), Cell::S(s.noise.label())),
            ("noise_kind".into(), Cell::S(s.noise.kind().as_str().into())),
            ("sigma_mps2".into(), Cell::F(s.noise.sigma_mps2)),
            ("mu_mps2".into(), Cell::F(s.noise.mu_mps2)),
            ("phase_s".into(), Cell::F(s.noise.phase_s)),
            ("seed_index".into(), Cell::U(s.seed_index as u64)),
            ("seed".into(), Cell::U(s.seed)),
        ];
        out.extend(
            summary_cells(&self.summary)
                .into_iter()
                .filter(|(h, _)| h != "scenario"),
        );
        out.push((
            "hard_gap_infeasible_updates".into(),
            Cell::U(self.hard_gap_infeasible_updates as u64),
        ));
        out.push(("wall_s".into(), Cell::F(self.wall_s)));
        out
    }
}

impl Table {
    /// The table of finished runs (in the given order).
    pub fn from_runs(runs: &[SweepRun]) -> Self {
        let mut t = Self::default();
        for r in runs {
            let cells = r.cells();
            if t.columns.is_empty() {
                t.columns = cells.iter().map(|(h, _)| h.clone()).collect();
                t.types = cells.iter().map(|(_, c)| c.ty()).collect();
            }
            t.rows.push(cells.into_iter().map(|(_, c)| c).collect());
        }
        t
    }

    /// Index of column `name`.
    pub fn col(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// Column `name` as f64 values (empty when missing).
    pub fn f64s(&self, name: &str) -> Vec<f64> {
        self.col(name)
            .map(|i| self.rows.iter().map(|r| r[i].as_f64()).collect())
            .unwrap_or_default()
    }

    /// The same table without the [`TIMING_COLUMNS`] (for identity checks).
    pub fn without_timing(&self) -> Self {
        let keep: Vec<usize> = (0..self.columns.len())
            .filter(|&i| !TIMING_COLUMNS.contains(&self.columns[i].as_str()))
            .collect();
        Self {
            columns: keep.iter().map(|&i| self.columns[i].clone()).collect(),
            types: keep.iter().map(|&i| self.types[i]).collect(),
            rows: self
                .rows
                .iter()
                .map(|r| keep.iter().map(|&i| r[i].clone()).collect())
                .collect(),
        }
    }

    /// Write as CSV (header row, floats in shortest round-trip form).
    pub fn write_csv(&self, path: &Path) -> Result<(), SweepError> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(&self.columns)
            .map_err(|e| csv_err(path, e))?;
        for r in &self.rows {
            w.write_record(r.iter().map(Cell::to_text))
                .map_err(|e| csv_err(path, e))?;
        }
        let bytes = w.into_inner().map_err(|e| SweepError::Table {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        crate::io::write_atomic(path, bytes).map_err(io_err(path))
    }

    /// Read a CSV written by [`Table::write_csv`] with the given column
    /// names and types (from the manifest).
    pub fn read_csv(
        path: &Path,
        columns: &[String],
        types: &[ColumnType],
    ) -> Result<Self, SweepError> {
        let bad = |message: String| SweepError::Table {
            path: path.to_path_buf(),
            message,
        };
        let text = crate::io::read_text(path).map_err(io_err(path))?;
        let mut r = csv::Reader::from_reader(text.as_bytes());
        let headers: Vec<String> = r
            .headers()
            .map_err(|e| csv_err(path, e))?
            .iter()
            .map(str::to_string)
            .collect();
        if headers != columns {
            let i = (0..headers.len().max(columns.len()))
                .find(|&i| headers.get(i) != columns.get(i))
                .unwrap_or(0);
            return Err(bad(format!(
                "line 1: column {} is `{}`, the manifest says `{}` ({} columns here, {} in the manifest)",
                i + 1,
                headers.get(i).map_or("(none)", String::as_str),
                columns.get(i).map_or("(none)", String::as_str),
                headers.len(),
                columns.len()
            )));
        }
        let mut t = Self {
            columns: columns.to_vec(),
            types: types.to_vec(),
            rows: Vec::new(),
        };
        for (i, rec) in r.records().enumerate() {
            let rec = rec.map_err(|e| csv_err(path, e))?;
            let mut row = Vec::with_capacity(columns.len());
            for (j, (v, ty)) in rec.iter().zip(types).enumerate() {
                row.push(Cell::parse(*ty, v).ok_or_else(|| {
                    bad(format!(
                        "line {}, column `{}`: `{v}` is not a {}",
                        i + 2,
                        columns[j],
                        match ty {
                            ColumnType::U64 => "non-negative integer",
                            ColumnType::I64 => "integer",
                            ColumnType::F64 => "number",
                            ColumnType::Bool => "boolean (true/false)",
                            ColumnType::Str => "text",
                        }
                    ))
                })?);
            }
            if row.len() != columns.len() {
                return Err(bad(format!(
                    "line {}: {} fields, expected {}",
                    i + 2,
                    row.len(),
                    columns.len()
                )));
            }
            t.rows.push(row);
        }
        Ok(t)
    }

    /// Write as Parquet (one row group, uncompressed, every column
    /// required): u64 columns as INT64 with the unsigned 64-bit logical
    /// type, i64 as INT64, f64 as DOUBLE, bool as BOOLEAN, text as UTF-8
    /// BYTE_ARRAY. Arrow, pandas and polars read it with these types.
    #[cfg(feature = "parquet")]
    pub fn write_parquet(&self, path: &Path) -> Result<(), SweepError> {
        use parquet::basic::{IntType, LogicalType, Repetition, Type as Physical};
        use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
        use parquet::file::properties::WriterProperties;
        use parquet::file::writer::SerializedFileWriter;
        use parquet::schema::types::Type;
        use std::sync::Arc;
        let perr = |e: parquet::errors::ParquetError| SweepError::Parquet {
            path: path.to_path_buf(),
            message: e.to_string(),
        };
        let fields = self
            .columns
            .iter()
            .zip(&self.types)
            .map(|(c, t)| {
                let (physical, logical) = match t {
                    ColumnType::U64 => (
                        Physical::INT64,
                        Some(LogicalType::Integer(IntType {
                            bit_width: 64,
                            is_signed: false,
                        })),
                    ),
                    ColumnType::I64 => (Physical::INT64, None),
                    ColumnType::F64 => (Physical::DOUBLE, None),
                    ColumnType::Bool => (Physical::BOOLEAN, None),
                    ColumnType::Str => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
                };
                Type::primitive_type_builder(c, physical)
                    .with_repetition(Repetition::REQUIRED)
                    .with_logical_type(logical)
                    .build()
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(perr)?;
        let schema = Type::group_type_builder("sweep")
            .with_fields(fields)
            .build()
            .map_err(perr)?;
        crate::io::write_atomic_with(
            path,
            |tmp| {
                let file = std::fs::File::create(tmp).map_err(io_err(path))?;
                let props = Arc::new(WriterProperties::builder().build());
                let mut writer =
                    SerializedFileWriter::new(file, Arc::new(schema), props).map_err(perr)?;
                let mut group = writer.next_row_group().map_err(perr)?;
                let mut j = 0;
                while let Some(mut col) = group.next_column().map_err(perr)? {
                    let cells = self.rows.iter().map(|r| &r[j]);
                    match self.types[j] {
                        ColumnType::U64 | ColumnType::I64 => {
                            let v: Vec<i64> = cells
                                .map(|c| match c {
                                    // the unsigned logical type reads the bits back as u64
                                    Cell::U(v) => *v as i64,
                                    Cell::I(v) => *v,
                                    _ => 0,
                                })
                                .collect();
                            col.typed::<Int64Type>().write_batch(&v, None, None)
                        }
                        ColumnType::F64 => {
                            let v: Vec<f64> = cells.map(Cell::as_f64).collect();
                            col.typed::<DoubleType>().write_batch(&v, None, None)
                        }
                        ColumnType::Bool => {
                            let v: Vec<bool> = cells.map(|c| matches!(c, Cell::B(true))).collect();
                            col.typed::<BoolType>().write_batch(&v, None, None)
                        }
                        ColumnType::Str => {
                            let v: Vec<ByteArray> = cells
                                .map(|c| match c {
                                    Cell::S(s) => ByteArray::from(s.as_str()),
                                    _ => ByteArray::from(""),
                                })
                                .collect();
                            col.typed::<ByteArrayType>().write_batch(&v, None, None)
                        }
                    }
                    .map_err(perr)?;
                    col.close().map_err(perr)?;
                    j += 1;
                }
                group.close().map_err(perr)?;
                writer.close().map_err(perr)?;
                Ok(())
            },
            io_err(path),
        )
    }
}

fn csv_err(path: &Path, e: csv::Error) -> SweepError {
    SweepError::Table {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}
