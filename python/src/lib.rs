//! The `ecodrive._ecodrive` extension module: Python bindings of the
//! ecodrive library (PyO3, abi3). The pure-Python package `ecodrive`
//! (`python/ecodrive/`) re-exports everything and adds the optional
//! pandas/pyarrow conversions.
//!
//! Every entry point runs inside [`errors::guard`] (a Rust panic becomes
//! `ecodrive.InternalError`, never an abort or a `PanicException`) and
//! releases the GIL around solves and runs ([`errors::detached`]).

mod columns;
mod controller;
mod convert;
mod errors;
mod ocp;
mod scenario;
mod sim;
mod study;
mod vehicle;

use pyo3::prelude::*;

/// Test hook: a Rust panic inside the entry-point guard, which the test
/// suite checks arrives as `ecodrive.InternalError`.
#[pyfunction]
fn _panic_for_tests() -> PyResult<()> {
    errors::guard(|| -> PyResult<()> { panic!("panic requested by the test hook") })
}

#[pymodule]
fn _ecodrive(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("SolverError", py.get_type::<errors::SolverError>())?;
    m.add("InternalError", py.get_type::<errors::InternalError>())?;
    m.add_class::<vehicle::PyVehicle>()?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<ocp::PyOcpSolution>()?;
    m.add_class::<controller::PyController>()?;
    m.add_class::<controller::PyPlan>()?;
    m.add_class::<sim::PySimResult>()?;
    m.add_function(wrap_pyfunction!(ocp::solve_ocp, m)?)?;
    m.add_function(wrap_pyfunction!(sim::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(study::baseline, m)?)?;
    m.add_function(wrap_pyfunction!(study::_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_tests, m)?)?;
    Ok(())
}
