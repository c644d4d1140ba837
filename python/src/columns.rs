//! Records (structs of scalars, as written to the CLI's CSV files) turned
//! into typed columns, one numpy array each.
//!
//! A small serde serializer walks each record: its field names become the
//! column names (the same as the CSV headers, since the CLI serializes the
//! same structs with `csv`), and each scalar is appended to its column.
//! Floats stay floats (NaN and infinities included, unlike JSON).

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::ser::{self, Impossible, Serialize};
use std::fmt;

/// One typed column.
#[derive(Debug, Clone, PartialEq)]
pub enum Col {
    /// float64.
    F64(Vec<f64>),
    /// int64.
    I64(Vec<i64>),
    /// uint64.
    U64(Vec<u64>),
    /// bool.
    Bool(Vec<bool>),
    /// str.
    Str(Vec<String>),
}

impl Col {
    /// Length of the column.
    pub fn len(&self) -> usize {
        match self {
            Col::F64(v) => v.len(),
            Col::I64(v) => v.len(),
            Col::U64(v) => v.len(),
            Col::Bool(v) => v.len(),
            Col::Str(v) => v.len(),
        }
    }

    /// The column as a numpy array (float64, int64, uint64, bool, or a
    /// unicode array for text).
    pub fn to_numpy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(match self {
            Col::F64(v) => PyArray1::from_slice(py, v).into_any(),
            Col::I64(v) => PyArray1::from_slice(py, v).into_any(),
            Col::U64(v) => PyArray1::from_slice(py, v).into_any(),
            Col::Bool(v) => PyArray1::from_slice(py, v).into_any(),
            Col::Str(v) => {
                let np = py.import("numpy")?;
                // `str` dtype: numpy picks the width of the longest entry.
                np.call_method1("array", (v.clone(),))?
                    .call_method1("astype", ("str",))?
            }
        })
    }

    fn push(&mut self, s: Scalar) -> Result<(), Error> {
        match (self, s) {
            (Col::F64(v), Scalar::F(x)) => v.push(x),
            (Col::F64(v), Scalar::I(x)) => v.push(x as f64),
            (Col::F64(v), Scalar::U(x)) => v.push(x as f64),
            (Col::I64(v), Scalar::I(x)) => v.push(x),
            (Col::U64(v), Scalar::U(x)) => v.push(x),
            (Col::Bool(v), Scalar::B(x)) => v.push(x),
            (Col::Str(v), Scalar::S(x)) => v.push(x),
            (c, s) => {
                return Err(Error(format!(
                    "a column of {} received {s:?}",
                    match c {
                        Col::F64(_) => "floats",
                        Col::I64(_) => "signed integers",
                        Col::U64(_) => "unsigned integers",
                        Col::Bool(_) => "booleans",
                        Col::Str(_) => "text",
                    }
                )))
            }
        }
        Ok(())
    }
}

/// Columns in record field order.
pub type Columns = Vec<(String, Col)>;

/// The columns of `records` (empty when there are none: the column names
/// come from the first record).
pub fn from_records<T: Serialize>(records: &[T]) -> Result<Columns, String> {
    let mut cols: Columns = Vec::new();
    for (row, r) in records.iter().enumerate() {
        let mut s = RecordSer {
            cols: &mut cols,
            first: row == 0,
            field: 0,
        };
        r.serialize(&mut s)
            .map_err(|e| format!("row {row}: {}", e.0))?;
    }
    Ok(cols)
}

/// A dict of numpy arrays, in column order.
pub fn to_dict<'py>(py: Python<'py>, cols: &Columns) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, c) in cols {
        d.set_item(name, c.to_numpy(py)?)?;
    }
    Ok(d)
}

#[derive(Debug)]
enum Scalar {
    F(f64),
    I(i64),
    U(u64),
    B(bool),
    S(String),
}

impl Scalar {
    fn new_col(&self) -> Col {
        match self {
            Scalar::F(_) => Col::F64(Vec::new()),
            Scalar::I(_) => Col::I64(Vec::new()),
            Scalar::U(_) => Col::U64(Vec::new()),
            Scalar::B(_) => Col::Bool(Vec::new()),
            Scalar::S(_) => Col::Str(Vec::new()),
        }
    }
}

/// Serialization error (a record that is not a flat struct of scalars).
#[derive(Debug)]
pub struct Error(String);

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

impl ser::Error for Error {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Error(msg.to_string())
    }
}

fn unsupported<T>(what: &str) -> Result<T, Error> {
    Err(Error(format!("{what} is not a column value")))
}

/// Serializes one record: a struct whose fields are scalars.
struct RecordSer<'a> {
    cols: &'a mut Columns,
    first: bool,
    field: usize,
}

impl<'a, 'b> ser::Serializer for &'b mut RecordSer<'a> {
    type Ok = ();
    type Error = Error;
    type SerializeSeq = Impossible<(), Error>;
    type SerializeTuple = Impossible<(), Error>;
    type SerializeTupleStruct = Impossible<(), Error>;
    type SerializeTupleVariant = Impossible<(), Error>;
    type SerializeMap = Impossible<(), Error>;
    type SerializeStruct = Self;
    type SerializeStructVariant = Impossible<(), Error>;

    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, Error> {
        self.field = 0;
        Ok(self)
    }
    fn serialize_bool(self, _: bool) -> Result<(), Error> {
        unsupported("a bare bool")
    }
    fn serialize_i8(self, _: i8) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_i16(self, _: i16) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_i32(self, _: i32) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_i64(self, _: i64) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_u8(self, _: u8) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_u16(self, _: u16) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_u32(self, _: u32) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_u64(self, _: u64) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_f32(self, _: f32) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_f64(self, _: f64) -> Result<(), Error> {
        unsupported("a bare number")
    }
    fn serialize_char(self, _: char) -> Result<(), Error> {
        unsupported("a bare char")
    }
    fn serialize_str(self, _: &str) -> Result<(), Error> {
        unsupported("a bare string")
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), Error> {
        unsupported("bytes")
    }
    fn serialize_none(self) -> Result<(), Error> {
        unsupported("a bare option")
    }
    fn serialize_some<T: ?Sized + Serialize>(self, _: &T) -> Result<(), Error> {
        unsupported("a bare option")
    }
    fn serialize_unit(self) -> Result<(), Error> {
        unsupported("unit")
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Error> {
        unsupported("unit")
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Error> {
        unsupported("a bare enum")
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<(), Error> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<(), Error> {
        unsupported("an enum with data")
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, Error> {
        unsupported("a sequence")
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, Error> {
        unsupported("a tuple")
    }
    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, Error> {
        unsupported("a tuple")
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, Error> {
        unsupported("an enum with data")
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, Error> {
        unsupported("a map")
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, Error> {
        unsupported("an enum with data")
    }
}

impl<'a, 'b> ser::SerializeStruct for &'b mut RecordSer<'a> {
    type Ok = ();
    type Error = Error;

    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), Error> {
        let s = value
            .serialize(ScalarSer)
            .map_err(|e| Error(format!("field `{key}`: {}", e.0)))?;
        let i = self.field;
        self.field += 1;
        if self.first {
            let mut c = s.new_col();
            c.push(s)?;
            self.cols.push((key.to_string(), c));
            return Ok(());
        }
        match self.cols.get_mut(i) {
            Some((name, c)) if name == key => c
                .push(s)
                .map_err(|e| Error(format!("field `{key}`: {}", e.0))),
            _ => Err(Error(format!(
                "field `{key}` is not the record's column {i}"
            ))),
        }
    }

    fn end(self) -> Result<(), Error> {
        Ok(())
    }
}

/// Serializes one scalar.
struct ScalarSer;

impl ser::Serializer for ScalarSer {
    type Ok = Scalar;
    type Error = Error;
    type SerializeSeq = Impossible<Scalar, Error>;
    type SerializeTuple = Impossible<Scalar, Error>;
    type SerializeTupleStruct = Impossible<Scalar, Error>;
    type SerializeTupleVariant = Impossible<Scalar, Error>;
    type SerializeMap = Impossible<Scalar, Error>;
    type SerializeStruct = Impossible<Scalar, Error>;
    type SerializeStructVariant = Impossible<Scalar, Error>;

    fn serialize_bool(self, v: bool) -> Result<Scalar, Error> {
        Ok(Scalar::B(v))
    }
    fn serialize_i8(self, v: i8) -> Result<Scalar, Error> {
        Ok(Scalar::I(v.into()))
    }
    fn serialize_i16(self, v: i16) -> Result<Scalar, Error> {
        Ok(Scalar::I(v.into()))
    }
    fn serialize_i32(self, v: i32) -> Result<Scalar, Error> {
        Ok(Scalar::I(v.into()))
    }
    fn serialize_i64(self, v: i64) -> Result<Scalar, Error> {
        Ok(Scalar::I(v))
    }
    fn serialize_u8(self, v: u8) -> Result<Scalar, Error> {
        Ok(Scalar::U(v.into()))
    }
    fn serialize_u16(self, v: u16) -> Result<Scalar, Error> {
        Ok(Scalar::U(v.into()))
    }
    fn serialize_u32(self, v: u32) -> Result<Scalar, Error> {
        Ok(Scalar::U(v.into()))
    }
    fn serialize_u64(self, v: u64) -> Result<Scalar, Error> {
        Ok(Scalar::U(v))
    }
    fn serialize_f32(self, v: f32) -> Result<Scalar, Error> {
        Ok(Scalar::F(v.into()))
    }
    fn serialize_f64(self, v: f64) -> Result<Scalar, Error> {
        Ok(Scalar::F(v))
    }
    fn serialize_char(self, v: char) -> Result<Scalar, Error> {
        Ok(Scalar::S(v.to_string()))
    }
    fn serialize_str(self, v: &str) -> Result<Scalar, Error> {
        Ok(Scalar::S(v.to_string()))
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<Scalar, Error> {
        unsupported("bytes")
    }
    fn serialize_none(self) -> Result<Scalar, Error> {
        // Optional floats: a missing value is NaN.
        Ok(Scalar::F(f64::NAN))
    }
    fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> Result<Scalar, Error> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<Scalar, Error> {
        unsupported("unit")
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Scalar, Error> {
        unsupported("unit")
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
    ) -> Result<Scalar, Error> {
        Ok(Scalar::S(variant.to_string()))
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<Scalar, Error> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<Scalar, Error> {
        unsupported("an enum with data")
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, Error> {
        unsupported("a sequence")
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, Error> {
        unsupported("a tuple")
    }
    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, Error> {
        unsupported("a tuple")
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, Error> {
        unsupported("an enum with data")
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, Error> {
        unsupported("a map")
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeStruct, Error> {
        unsupported("a nested struct")
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, Error> {
        unsupported("an enum with data")
    }
}
