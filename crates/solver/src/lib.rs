//! # ecodrive-solver
//!
//! A structure-exploiting primal–dual interior-point solver for stage-wise
//! optimal control problems. It is generic: it knows nothing about cars (the
//! `ecodrive` crate maps its eco-driving OCP onto it), and it has no
//! dependency but `thiserror`.
//!
//! Problem (stages `k = 0..=N`, stage variables `w_k = (x_k, u_k)` of sizes
//! `nx_k + nu_k`, `x_0` fixed):
//!
//! ```text
//! min  Σ_k l_k(x_k, u_k)
//! s.t. x_{k+1} = f_k(x_k, u_k)          k = 0..N−1
//!      lo_k ≤ g_k(x_k, u_k) ≤ hi_k       k = 0..N   (±∞ allowed per side)
//! ```
//!
//! Each Newton system is solved by a Riccati recursion over the stages
//! (O(N) per iteration); inertia is corrected by a primal regularization
//! `δ_w` chosen so that every reduced input Hessian `R_k + B_kᵀP_{k+1}B_k`
//! is positive definite; globalization by a filter line search (after
//! Wächter & Biegler). The algorithm is described in the repository's
//! `docs/SOLVER.md`.
//!
//! ## Solving an OCP
//!
//! Implement [`OcpProblem`] (dimensions, bounds, values and derivatives per
//! stage) and call [`solve`], or keep a [`Solver`] workspace to solve
//! repeatedly without allocating. A scalar example, `x_{k+1} = x_k + u_k`
//! from `x_0 = 1`, cost `Σ u_k² + 10·x_N²`, `u_k ≥ −0.2`:
//!
//! ```
//! use ecodrive_solver::{
//!     solve, EvalError, OcpProblem, Options, StageDerivs, StageDims, StageValues, WarmStart,
//! };
//!
//! struct Scalar;
//!
//! impl OcpProblem for Scalar {
//!     fn horizon(&self) -> usize { 10 }
//!     fn dims(&self, k: usize) -> StageDims {
//!         let nu = usize::from(k < 10);
//!         StageDims { nx: 1, nu, ng: nu }
//!     }
//!     fn initial_state(&self, x0: &mut [f64]) { x0[0] = 1.0; }
//!     fn bounds(&self, _k: usize, lo: &mut [f64], hi: &mut [f64]) {
//!         if let (Some(l), Some(h)) = (lo.first_mut(), hi.first_mut()) {
//!             (*l, *h) = (-0.2, f64::INFINITY);
//!         }
//!     }
//!     fn eval_values(&self, k: usize, w: &[f64], out: &mut StageValues) -> Result<(), EvalError> {
//!         if k < 10 {
//!             out.f[0] = w[0] + w[1];
//!             out.g[0] = w[1];
//!             out.cost = w[1] * w[1];
//!         } else {
//!             out.cost = 10.0 * w[0] * w[0];
//!         }
//!         Ok(())
//!     }
//!     fn eval_derivs(&self, k: usize, w: &[f64], _lam: &[f64], _nu: &[f64], out: &mut StageDerivs)
//!         -> Result<(), EvalError> {
//!         self.eval_values(k, w, &mut out.val)?;
//!         if k < 10 {
//!             out.grad.copy_from_slice(&[0.0, 2.0 * w[1]]);
//!             out.fjac.copy_from_slice(&[1.0, 1.0]);
//!             out.gjac.copy_from_slice(&[0.0, 1.0]);
//!             out.hess.copy_from_slice(&[0.0, 0.0, 0.0, 2.0]);
//!         } else {
//!             out.grad[0] = 20.0 * w[0];
//!             out.hess[0] = 20.0;
//!         }
//!         Ok(())
//!     }
//! }
//!
//! let r = solve(&Scalar, &Options::default(), &WarmStart::default());
//! assert!(r.status.is_success());
//! // the optimum spreads the move evenly: u_k = −10/101 for every k, above
//! // the bound −0.2
//! let u: Vec<f64> = r.w[..10].iter().map(|w| w[1]).collect();
//! assert!(u.iter().all(|&uk| (uk - u[0]).abs() < 1e-6 && uk > -0.2));
//! ```
//!
//! [`examples::Integrator`] is a complete two-state example with active
//! bounds. [`Options`] holds every tolerance, budget and constant of the
//! algorithm (IPOPT's names where they are IPOPT's, with named presets);
//! [`observer`] reports every iterate to a caller (the solver never
//! prints).
//!
//! ## Layout
//!
//! One file per phase of the iteration: `problem` (the interface),
//! `settings`, `result`, `observer`, `workspace` (the buffers, grouped per
//! stage), `sides` (finite bounds → slacks), `init` (starting point and
//! objective scaling), `residuals` (evaluation, errors, filter measures),
//! `barrier`, `kkt` (condensation, Riccati factorization, inertia
//! correction, steps), `line_search` (filter), `ipm` (the loop), and the
//! dense and fixed-size kernels.

#![warn(missing_docs)]

mod barrier;
mod dense;
pub mod examples;
mod fixed;
mod init;
mod ipm;
mod kkt;
mod line_search;
pub mod observer;
mod problem;
mod residuals;
mod result;
mod settings;
mod sides;
mod workspace;

pub use ipm::solve;
pub use observer::{IterationRecord, NoObserver, Recorder, SolverObserver};
pub use problem::{EvalError, OcpProblem, StageDerivs, StageDims, StageValues};
pub use result::{SolveResult, Status, WarmStart};
pub use settings::{
    BarrierOptions, InertiaOptions, LineSearchOptions, Options, StartOptions, TerminationOptions,
};
pub use workspace::Solver;
