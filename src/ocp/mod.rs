//! The eco-driving optimal control problem: the `ecodrive-ocp/1` instance
//! (the public OCP type), its mapping onto the generic stage-wise solver
//! ([`crate::solver`]), the same-sign torque strategy, warm starts and the
//! `ecodrive-ocp-solution/1` document. The mathematics is defined in
//! `docs/OCP_FORMAT.md`; the strategy is described in `docs/SOLVER.md`.

pub mod instance;
pub mod observer;
pub mod problem;
pub mod sequence;
pub mod solve;

pub use instance::{OcpInstance, Trajectory};
pub use solve::{
    shift, shift_for, solve_instance, solve_instance_observed, solve_instance_with, OcpResult,
    OcpSolution, OcpWorkspace, PrimalDual, SolveOptions,
};
