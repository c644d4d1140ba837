//! What a solve starts from ([`WarmStart`]) and returns ([`SolveResult`],
//! [`Status`]).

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

impl SolveResult {
    /// A warm start from this result (primal–dual point and final barrier
    /// parameter), for a later solve of the same or a perturbed problem.
    ///
    /// ```
    /// use ecodrive_solver::examples::Integrator;
    /// use ecodrive_solver::{solve, Options, WarmStart};
    ///
    /// let prob = Integrator::new(20);
    /// let first = solve(&prob, &Options::default(), &WarmStart::default());
    /// let start = first.warm_start();
    /// assert_eq!(start.mu, Some(first.mu));
    /// assert!(solve(&prob, &Options::default(), &start).status.is_success());
    /// ```
    pub fn warm_start(&self) -> WarmStart {
        WarmStart {
            w: self.w.clone(),
            lam: Some(self.lam.clone()),
            z_lo: Some(self.z_lo.clone()),
            z_hi: Some(self.z_hi.clone()),
            mu: Some(self.mu),
        }
    }
}
