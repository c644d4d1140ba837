//! Observers: what a caller sees of a solve while it runs.
//!
//! The solver never prints. It hands one [`IterationRecord`] per iterate
//! to a [`SolverObserver`] the caller passes to
//! [`Solver::solve_observed`](crate::Solver::solve_observed); a caller logs,
//! counts or plots them. [`Solver::solve`](crate::Solver::solve) passes
//! [`NoObserver`], whose empty method the compiler removes. [`Recorder`]
//! keeps every record.
//!
//! Observing does not change the iterates: the records are copies of
//! numbers the iteration computes anyway.
//!
//! ```
//! use ecodrive_solver::examples::Integrator;
//! use ecodrive_solver::{Options, Recorder, Solver, WarmStart};
//!
//! let prob = Integrator::new(10);
//! let mut rec = Recorder::default();
//! let r = Solver::new(&prob).solve_observed(&prob, &Options::default(), &WarmStart::default(), &mut rec);
//! assert!(r.status.is_success());
//! // one record per iterate: the starting point and every accepted step
//! assert_eq!(rec.records.len(), r.iterations + 1);
//! assert!(rec.records.windows(2).all(|p| p[1].mu <= p[0].mu));
//! ```

/// One iterate of a solve, in IPOPT's iteration-table terms. Errors are
/// those of the iterate; the step quantities (`alpha_pr`, `alpha_du`,
/// `regularization`, `ls_trials`) are those of the step that led to it (0
/// at iteration 0), as IPOPT prints them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IterationRecord {
    /// Iteration number (0: the starting point).
    pub iter: usize,
    /// Barrier parameter μ the iterate was computed with (before this
    /// iteration's barrier update).
    pub mu: f64,
    /// Objective (unscaled) at the iterate.
    pub objective: f64,
    /// Largest absolute residual of dynamics and rows (`h − s`, slacks
    /// included).
    pub inf_pr: f64,
    /// Largest unscaled dual residual.
    pub inf_du: f64,
    /// Largest unscaled complementarity product `s·z`.
    pub compl: f64,
    /// Largest true row violation (slacks not included).
    pub violation: f64,
    /// The scaled overall optimality error the tolerance is compared with.
    pub error: f64,
    /// Primal step length of the step to this iterate.
    pub alpha_pr: f64,
    /// Dual (row multiplier) step length of the step to this iterate.
    pub alpha_du: f64,
    /// Primal regularization δ_w of that step's inertia correction (0: none).
    pub regularization: f64,
    /// Trial points that step's line search evaluated.
    pub ls_trials: usize,
    /// That step's line search failed and the trial of least θ was taken.
    pub ls_failed: bool,
}

/// Receives the records of a solve.
pub trait SolverObserver {
    /// Called once per iterate, before the termination tests.
    fn iteration(&mut self, record: &IterationRecord);
}

/// The observer that ignores everything (what [`crate::Solver::solve`]
/// uses).
#[derive(Debug, Clone, Copy, Default)]
pub struct NoObserver;

impl SolverObserver for NoObserver {
    #[inline(always)]
    fn iteration(&mut self, _record: &IterationRecord) {}
}

/// An observer that keeps every record.
#[derive(Debug, Clone, Default)]
pub struct Recorder {
    /// Records in iteration order.
    pub records: Vec<IterationRecord>,
}

impl SolverObserver for Recorder {
    fn iteration(&mut self, record: &IterationRecord) {
        self.records.push(*record);
    }
}

impl<F: FnMut(&IterationRecord)> SolverObserver for F {
    fn iteration(&mut self, record: &IterationRecord) {
        self(record)
    }
}
