//! The problem interface: stage dimensions, values, derivatives and the
//! [`OcpProblem`] trait a user implements.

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
