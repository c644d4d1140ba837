//! A structure-exploiting primal–dual interior-point solver for stage-wise
//! optimal control problems (generic: it knows nothing about cars).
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
//! Wächter & Biegler). See `docs/SOLVER.md`.

mod dense;
mod fixed;
mod ipm;

pub use ipm::{solve, Solver};

use thiserror::Error;

/// Sizes of one stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StageDims {
    /// State dimension.
    pub nx: usize,
    /// Input dimension.
    pub nu: usize,
    /// Number of general constraint rows.
    pub ng: usize,
}

/// A stage function could not be evaluated (for instance outside the
/// domain of a square root). The solver treats it as a rejected trial.
#[derive(Debug, Error, Clone, PartialEq)]
#[error("stage {stage}: {message}")]
pub struct EvalError {
    /// Stage index.
    pub stage: usize,
    /// Description.
    pub message: String,
}

/// Values of one stage: cost, dynamics and constraint rows.
#[derive(Debug, Clone)]
pub struct StageValues {
    /// Stage cost `l_k`.
    pub cost: f64,
    /// `f_k(x_k,u_k)`, length `nx_{k+1}` (empty at the last stage).
    pub f: Vec<f64>,
    /// `g_k(x_k,u_k)`, length `ng_k`.
    pub g: Vec<f64>,
}

/// Values and derivatives of one stage (all matrices row-major; columns are
/// `w_k = (x_k, u_k)`, `n = nx + nu`).
#[derive(Debug, Clone)]
pub struct StageDerivs {
    /// Values.
    pub val: StageValues,
    /// Gradient of `l_k`, length n.
    pub grad: Vec<f64>,
    /// Jacobian of `f_k`, `nx_{k+1} × n`.
    pub fjac: Vec<f64>,
    /// Jacobian of `g_k`, `ng × n`.
    pub gjac: Vec<f64>,
    /// Hessian of `l_k + λ_{k+1}ᵀ f_k + νᵀ g_k`, `n × n`, full symmetric.
    pub hess: Vec<f64>,
}

/// A stage-wise OCP.
pub trait OcpProblem {
    /// Number of steps `N` (stages are `0..=N`).
    fn horizon(&self) -> usize;
    /// Dimensions of stage `k`.
    fn dims(&self, k: usize) -> StageDims;
    /// The fixed initial state `x_0` (length `nx_0`).
    fn initial_state(&self, x0: &mut [f64]);
    /// Bounds of stage `k`'s rows (use ±∞ for a missing side).
    fn bounds(&self, k: usize, lo: &mut [f64], hi: &mut [f64]);
    /// Structural sparsity of stage `k`'s constraint Jacobian: for each row,
    /// the columns of `w_k` that may be nonzero. `None` means dense.
    fn jacobian_pattern(&self, k: usize) -> Option<Vec<Vec<usize>>> {
        let _ = k;
        None
    }
    /// Evaluate values of stage `k` at `w = (x_k, u_k)`.
    fn eval_values(&self, k: usize, w: &[f64], out: &mut StageValues) -> Result<(), EvalError>;
    /// Evaluate values, first derivatives and the Hessian of the stage
    /// Lagrangian with dynamics multipliers `lam_next` (length `nx_{k+1}`)
    /// and row multipliers `nu` (length `ng`).
    fn eval_derivs(
        &self,
        k: usize,
        w: &[f64],
        lam_next: &[f64],
        nu: &[f64],
        out: &mut StageDerivs,
    ) -> Result<(), EvalError>;
    /// Evaluate the values and the cost gradient of stage `k` at `w` (into
    /// `out.val` and `out.grad`; the other fields of `out` are left
    /// unspecified). Must give the same values and gradient as
    /// [`OcpProblem::eval_derivs`] (which it may call, as the default
    /// does, with zero multipliers); the solver uses it where it needs no
    /// Jacobian or Hessian (the objective scaling).
    fn eval_grad(&self, k: usize, w: &[f64], out: &mut StageDerivs) -> Result<(), EvalError> {
        let lam = vec![0.0; out.val.f.len()];
        let nu = vec![0.0; out.val.g.len()];
        self.eval_derivs(k, w, &lam, &nu, out)
    }
}

/// Outcome of a solve. Non-convergence is a status, not an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Converged to the requested tolerance.
    Optimal,
    /// Converged to the acceptable tolerance.
    Acceptable,
    /// Iteration budget exhausted.
    MaxIterations,
    /// Wall-time budget exhausted.
    MaxTime,
    /// Converged to a point of (local) infeasibility; the least-violating
    /// iterate is returned.
    Infeasible,
    /// Numerical failure (line search or factorization broke down).
    NumericalFailure,
}

impl Status {
    /// Lower-case name as used in solution documents.
    pub fn as_str(&self) -> &'static str {
        match self {
            Status::Optimal => "optimal",
            Status::Acceptable => "acceptable",
            Status::MaxIterations => "max_iterations",
            Status::MaxTime => "max_time",
            Status::Infeasible => "infeasible",
            Status::NumericalFailure => "numerical_failure",
        }
    }
    /// Optimal or acceptable.
    pub fn is_success(&self) -> bool {
        matches!(self, Status::Optimal | Status::Acceptable)
    }
}

/// Solver options.
#[derive(Debug, Clone)]
pub struct Options {
    /// Convergence tolerance on the scaled optimality error.
    pub tol: f64,
    /// Acceptable tolerance.
    pub acceptable_tol: f64,
    /// Consecutive acceptable iterations to stop with `Acceptable`.
    pub acceptable_iter: usize,
    /// Constraint violation tolerance (absolute, unscaled).
    pub constr_viol_tol: f64,
    /// Iteration budget.
    pub max_iter: usize,
    /// Wall-time budget, s.
    pub max_time_s: f64,
    /// Initial barrier parameter (cold start).
    pub mu_init: f64,
    /// Smallest barrier parameter.
    pub mu_min: f64,
    /// Minimal slack push away from the bounds at the start.
    pub bound_push: f64,
    /// A warm start (given multipliers) whose largest row violation exceeds
    /// this (internal units) starts with the barrier parameter raised to at
    /// least `warm_infeasible_mu`, slacks pushed by `warm_infeasible_push`
    /// and the given row multipliers clamped to within a factor 10 of
    /// `μ/s`: with the small warm μ, the Newton steps of a
    /// badly infeasible start run into the other bounds and the iteration
    /// crawls with step lengths of 1e-2 (docs/SOLVER.md §5).
    pub warm_infeasible_tol: f64,
    /// See `warm_infeasible_tol`.
    pub warm_infeasible_mu: f64,
    /// See `warm_infeasible_tol`.
    pub warm_infeasible_push: f64,
    /// A warm start raises μ₀ to the average complementarity `sᵀz/m` of
    /// its initialized point (capped at `mu_init`) when that is larger.
    pub warm_mu_from_complementarity: bool,
    /// The objective is scaled so that its largest gradient entry at the
    /// starting point is at most this (IPOPT's `nlp_scaling_max_gradient`,
    /// default 100; the eco-driving OCP uses 10, see
    /// `ocp::solve::SolveOptions`).
    pub max_scaled_gradient: f64,
    /// A warm start pushes a slack whose multiplier it gives no further
    /// than the scaled barrier's centre `μ₀/(sc·z)` (z the given, unscaled
    /// multiplier, sc the objective scale; at least 1e-10) instead of
    /// `min(bound_push, 1e-3)`. Not applied when the start is reset as
    /// badly infeasible (`warm_infeasible_tol`).
    pub warm_push_to_centre: bool,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            tol: 1e-8,
            acceptable_tol: 1e-6,
            acceptable_iter: 10,
            constr_viol_tol: 1e-8,
            max_iter: 300,
            max_time_s: 10.0,
            mu_init: 0.1,
            mu_min: 1e-11,
            bound_push: 1.0,
            warm_infeasible_tol: 1e-2,
            warm_infeasible_mu: 1e-2,
            warm_infeasible_push: 1e-1,
            warm_mu_from_complementarity: false,
            max_scaled_gradient: 100.0,
            warm_push_to_centre: false,
        }
    }
}

/// A primal–dual starting point.
#[derive(Debug, Clone, Default)]
pub struct WarmStart {
    /// Stage variables `w_k = (x_k, u_k)`, k = 0..=N.
    pub w: Vec<Vec<f64>>,
    /// Dynamics multipliers `λ_k` (k = 0..=N, entry 0 unused), if known.
    pub lam: Option<Vec<Vec<f64>>>,
    /// Lower-side row multipliers (≥ 0), if known.
    pub z_lo: Option<Vec<Vec<f64>>>,
    /// Upper-side row multipliers (≥ 0), if known.
    pub z_hi: Option<Vec<Vec<f64>>>,
    /// Initial barrier parameter to use with these multipliers.
    pub mu: Option<f64>,
}

/// Result of a solve: the returned point, its multipliers and statistics.
#[derive(Debug, Clone)]
pub struct SolveResult {
    /// Status.
    pub status: Status,
    /// Iterations performed.
    pub iterations: usize,
    /// Objective at the returned point.
    pub objective: f64,
    /// Largest absolute residual of dynamics and rows at the returned point.
    pub primal_inf: f64,
    /// Largest unscaled dual residual.
    pub dual_inf: f64,
    /// Largest complementarity product.
    pub compl: f64,
    /// Final barrier parameter.
    pub mu: f64,
    /// Stage variables.
    pub w: Vec<Vec<f64>>,
    /// Dynamics multipliers.
    pub lam: Vec<Vec<f64>>,
    /// Lower-side row multipliers.
    pub z_lo: Vec<Vec<f64>>,
    /// Upper-side row multipliers.
    pub z_hi: Vec<Vec<f64>>,
    /// Wall time of the solve, s.
    pub solve_time_s: f64,
}
