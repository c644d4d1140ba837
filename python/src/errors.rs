//! The library's errors as Python exceptions, and the panic guard of every
//! entry point.
//!
//! Messages are the CLI's: the CLI prints `error: {err:#}` (anyhow), that
//! is the error and each of its sources joined by `: `; [`message`] builds
//! the same text. An error caused by a file that cannot be read is an
//! `OSError` (`FileNotFoundError`, `PermissionError` where they fit);
//! invalid content is a `ValueError`.

use pyo3::exceptions::{
    PyFileNotFoundError, PyIsADirectoryError, PyOSError, PyPermissionError, PyRuntimeError,
    PyValueError,
};
use pyo3::prelude::*;
use std::error::Error as StdError;
use std::io;
use std::panic::{catch_unwind, AssertUnwindSafe};

pyo3::create_exception!(
    ecodrive,
    SolverError,
    PyRuntimeError,
    "The OCP solver did not return a usable solution (status other than `optimal` or `acceptable`), raised where a solution is required, e.g. `solve_ocp(..., check=True)` or `OcpSolution.raise_for_status()`."
);

pyo3::create_exception!(
    ecodrive,
    InternalError,
    PyRuntimeError,
    "An internal error of ecodrive (a bug): a Rust panic caught at the Python boundary. Please report it with the input that caused it."
);

/// The error and its sources joined by `: ` (anyhow's `{:#}`, as the CLI
/// prints it).
pub fn message(e: &(dyn StdError + 'static)) -> String {
    // As the CLI prints it: a cause whose text the message before it
    // already contains is skipped.
    let mut parts = vec![e.to_string()];
    let mut src = e.source();
    while let Some(c) = src {
        let text = c.to_string();
        if !parts.last().is_some_and(|last| last.contains(&text)) {
            parts.push(text);
        }
        src = c.source();
    }
    parts.join(": ")
}

/// The I/O error kind somewhere in the chain of `e`, if any.
fn io_kind(e: &(dyn StdError + 'static)) -> Option<io::ErrorKind> {
    let mut cur: Option<&(dyn StdError + 'static)> = Some(e);
    while let Some(c) = cur {
        if let Some(ioe) = c.downcast_ref::<io::Error>() {
            return Some(ioe.kind());
        }
        // A sweep's I/O error carries its cause in the message, not as a source.
        if let Some(ecodrive::study::sweep::SweepError::Io { error, .. }) = c.downcast_ref() {
            return Some(error.kind());
        }
        cur = c.source();
    }
    None
}

/// An `OSError` subclass for `kind` with message `msg`.
pub fn os_error(kind: io::ErrorKind, msg: String) -> PyErr {
    match kind {
        io::ErrorKind::NotFound => PyFileNotFoundError::new_err(msg),
        io::ErrorKind::PermissionDenied => PyPermissionError::new_err(msg),
        io::ErrorKind::IsADirectory => PyIsADirectoryError::new_err(msg),
        _ => PyOSError::new_err(msg),
    }
}

/// A library error as a Python exception: `OSError` when an I/O error
/// caused it, `ValueError` otherwise; `context` (if any) prefixes the
/// message as the CLI's context does.
pub fn to_py_err(e: &(dyn StdError + 'static), context: Option<&str>) -> PyErr {
    let mut msg = message(e);
    if let Some(c) = context {
        msg = format!("{c}: {msg}");
    }
    match io_kind(e) {
        Some(kind) => os_error(kind, msg),
        None => PyValueError::new_err(msg),
    }
}

/// Convert any library result.
pub trait IntoPy<T> {
    /// The error as a Python exception ([`to_py_err`]).
    fn py_err(self) -> PyResult<T>;
    /// The same with a context prefix.
    fn py_err_ctx(self, context: &str) -> PyResult<T>;
}

impl<T, E: StdError + 'static> IntoPy<T> for Result<T, E> {
    fn py_err(self) -> PyResult<T> {
        self.map_err(|e| to_py_err(&e, None))
    }
    fn py_err_ctx(self, context: &str) -> PyResult<T> {
        self.map_err(|e| to_py_err(&e, Some(context)))
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Run `f`, turning a Rust panic into [`InternalError`] (a last resort:
/// the library has no panicking paths on valid or invalid input).
pub fn guard<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| {
        Err(InternalError::new_err(format!(
            "internal error in ecodrive (a bug, please report it): {}",
            panic_text(p.as_ref())
        )))
    })
}

/// Run `f` without the GIL, with the same panic guard: `f` must not touch
/// Python objects.
pub fn detached<T: Send>(py: Python<'_>, f: impl FnOnce() -> T + Send) -> PyResult<T> {
    py.detach(|| catch_unwind(AssertUnwindSafe(f)))
        .map_err(|p| {
            InternalError::new_err(format!(
                "internal error in ecodrive (a bug, please report it): {}",
                panic_text(p.as_ref())
            ))
        })
}
