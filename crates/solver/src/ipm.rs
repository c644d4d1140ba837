//! The interior-point iteration: the loop of named phases and the result.
//!
//! One iteration: evaluate the derivatives at the iterate, compute its
//! errors and filter measures, report it to the observer, test for
//! termination, update the barrier parameter, condense and factor the
//! Newton system (with inertia correction), solve for the step, bound it
//! by the fraction to the boundary, run the filter line search and accept
//! the trial point.

use crate::barrier::{fraction_to_boundary, update_barrier};
use crate::line_search::Filter;
use crate::observer::{IterationRecord, NoObserver, SolverObserver};
use crate::residuals::{Errors, Measures};
use crate::workspace::Solver;
use crate::{OcpProblem, Options, SolveResult, Status, WarmStart};
use std::time::Instant;

/// Solve a problem from a starting point (convenience wrapper that builds a
/// fresh [`Solver`]).
///
/// ```
/// use ecodrive_solver::examples::Integrator;
/// use ecodrive_solver::{solve, Options, Status, WarmStart};
///
/// let prob = Integrator::new(30);
/// let r = solve(&prob, &Options::default(), &WarmStart::default());
/// assert_eq!(r.status, Status::Optimal);
/// assert!(r.primal_inf < 1e-8);
/// ```
pub fn solve<P: OcpProblem + ?Sized>(prob: &P, opts: &Options, start: &WarmStart) -> SolveResult {
    Solver::new(prob).solve(prob, opts, start)
}

/// The counters of the termination tests.
#[derive(Debug, Clone, Copy)]
struct Progress {
    iter: usize,
    acceptable_count: usize,
    /// The least true violation seen.
    best_viol: f64,
    /// Iterations since the violation last made progress.
    stall: usize,
    /// Consecutive failed line searches.
    ls_fail: usize,
}

/// What the step to the current iterate did (for the observer).
#[derive(Debug, Clone, Copy, Default)]
struct LastStep {
    alpha_pr: f64,
    alpha_du: f64,
    regularization: f64,
    ls_trials: usize,
    ls_failed: bool,
}

impl Progress {
    /// Track the violation of a new iterate; returns whether it is the
    /// least seen (the caller keeps it as the best point).
    fn track(&mut self, viol: f64, opts: &Options) -> bool {
        if viol < self.best_viol * opts.termination.stall_progress_fact {
            self.stall = 0;
        } else {
            self.stall += 1;
        }
        if viol <= self.best_viol {
            self.best_viol = viol;
            true
        } else {
            false
        }
    }

    /// The termination tests at an iterate with errors `e` (scaled
    /// optimality error `e0`) and true violation `viol`.
    fn termination(
        &mut self,
        opts: &Options,
        e: &Errors,
        e0: f64,
        viol: f64,
        t0: Instant,
    ) -> Option<Status> {
        let t = &opts.termination;
        if e0 <= opts.tol && e.primal <= opts.constr_viol_tol.max(opts.tol) {
            return Some(Status::Optimal);
        }
        if e0 <= opts.acceptable_tol {
            self.acceptable_count += 1;
            if self.acceptable_count >= opts.acceptable_iter {
                return Some(Status::Acceptable);
            }
        } else {
            self.acceptable_count = 0;
        }
        let out_of_time = t0.elapsed().as_secs_f64() > opts.max_time_s;
        if self.iter >= opts.max_iter || out_of_time {
            // A spent time budget says nothing about feasibility (a budget
            // of 1 ns ends before the first iteration): it is reported as
            // such, whatever the violation.
            return Some(if e0 <= opts.acceptable_tol {
                Status::Acceptable
            } else if out_of_time && self.iter < opts.max_iter {
                Status::MaxTime
            } else if self.best_viol > t.infeasible_viol_tol {
                Status::Infeasible
            } else {
                Status::MaxIterations
            });
        }
        if self.stall > t.stall_iter && viol > t.stall_viol && self.iter > t.stall_min_iter {
            return Some(Status::Infeasible);
        }
        None
    }

    /// The status after too many failed line searches.
    fn line_search_breakdown(&self, opts: &Options) -> Status {
        if self.best_viol > opts.termination.infeasible_viol_tol {
            Status::Infeasible
        } else {
            Status::NumericalFailure
        }
    }
}

impl Solver {
    /// Solve from `start` (`start.w` should hold every stage's variables;
    /// missing stages start at zero; the state part of stage 0 is replaced
    /// by the problem's initial state).
    pub fn solve<P: OcpProblem + ?Sized>(
        &mut self,
        prob: &P,
        opts: &Options,
        start: &WarmStart,
    ) -> SolveResult {
        self.solve_observed(prob, opts, start, &mut NoObserver)
    }

    /// [`Solver::solve`], reporting every iterate to `observer` (see
    /// [`crate::observer`]). The iterates do not depend on the observer.
    pub fn solve_observed<P: OcpProblem + ?Sized, O: SolverObserver + ?Sized>(
        &mut self,
        prob: &P,
        opts: &Options,
        start: &WarmStart,
        observer: &mut O,
    ) -> SolveResult {
        let t0 = Instant::now();
        let warm = start.z_lo.is_some() && start.z_hi.is_some();
        let mut mu = start.mu.unwrap_or(if warm {
            opts.start.warm_mu_init
        } else {
            opts.mu_init
        });
        self.load_primal(prob, start);
        self.set_sides(prob);
        if !self.scale_objective(prob, opts) {
            return self.finish(prob, opts, Status::NumericalFailure, 0, mu, t0, false, None);
        }
        self.init_slacks_and_multipliers(opts, start, warm, &mut mu);
        if warm {
            self.init_unknown_multipliers();
        }
        if warm && opts.warm_mu_from_complementarity {
            mu = self.mu_from_complementarity(opts, mu);
        }

        let mut filter = Filter::new();
        let mut delta_last = 0.0f64;
        let mut progress = Progress {
            iter: 0,
            acceptable_count: 0,
            best_viol: f64::INFINITY,
            stall: 0,
            ls_fail: 0,
        };
        let mut last = LastStep::default();
        // the measures of the accepted trial point: the next iterate is
        // that point and its values from `eval_derivs` equal those from
        // `eval_values` bitwise, so `measures(false)` would recompute the
        // same numbers
        let mut accepted: Option<Measures> = None;
        // the errors at the current point while its derivatives are
        // current (every exit of the loop after `errors` leaves the point
        // unchanged): `finish` reuses them and the stage costs
        let mut at_w: Option<Errors>;
        let status = loop {
            at_w = None;
            if !self.eval_all_derivs(prob) {
                break Status::NumericalFailure;
            }
            let e = self.errors(opts.barrier.s_max);
            at_w = Some(e);
            let cur = match accepted.take() {
                Some(m) => m,
                None => self.measures(false),
            };
            if progress.iter == 0 {
                filter.set_bounds(cur.theta, &opts.line_search);
            }
            if progress.track(cur.violation, opts) {
                self.save_best();
            }
            let e0 = e.optimality();
            observer.iteration(&self.record(&progress, mu, &e, e0, &cur, &last));
            if let Some(s) = progress.termination(opts, &e, e0, cur.violation, t0) {
                break s;
            }
            if update_barrier(opts, &e, &mut mu) {
                filter.clear();
            }
            self.condense(mu);
            let Some(delta) = self.factor_with_inertia_correction(&opts.inertia, &mut delta_last)
            else {
                break Status::NumericalFailure;
            };
            self.solve_rhs();
            let (alpha_max, alpha_z, dphi) = self.slack_steps(fraction_to_boundary(opts, mu), mu);
            let ls = self.filter_line_search(
                prob,
                &opts.line_search,
                &mut filter,
                &cur,
                mu,
                alpha_max,
                dphi,
            );
            let mut alpha = ls.alpha;
            match ls.accepted {
                Some(m) => {
                    progress.ls_fail = 0;
                    accepted = Some(m);
                }
                None => {
                    // no restoration phase: take the trial point of least
                    // θ and reset the filter
                    progress.ls_fail += 1;
                    if progress.ls_fail > opts.line_search.max_ls_failures {
                        break progress.line_search_breakdown(opts);
                    }
                    let Some(a) = ls.least_theta_alpha else {
                        break Status::NumericalFailure;
                    };
                    self.set_trial(prob, a);
                    alpha = a;
                    filter.clear();
                }
            }
            self.accept_trial(alpha, alpha_z, mu, &opts.barrier);
            last = LastStep {
                alpha_pr: alpha,
                alpha_du: alpha_z,
                regularization: delta,
                ls_trials: ls.trials,
                ls_failed: ls.accepted.is_none(),
            };
            progress.iter += 1;
        };
        let use_best = status == Status::Infeasible;
        self.finish(prob, opts, status, progress.iter, mu, t0, use_best, at_w)
    }

    /// Keep the current iterate as the least-violating one.
    fn save_best(&mut self) {
        for s in self.st.iter_mut() {
            s.best_w.copy_from_slice(&s.it.w);
        }
    }

    /// The observer's record of the current iterate (unscaled).
    fn record(
        &self,
        p: &Progress,
        mu: f64,
        e: &Errors,
        e0: f64,
        cur: &Measures,
        last: &LastStep,
    ) -> IterationRecord {
        let inv = 1.0 / self.obj_scale;
        IterationRecord {
            iter: p.iter,
            mu,
            objective: cur.cost * inv,
            inf_pr: e.primal,
            inf_du: e.dual * inv,
            compl: e.c0 * inv,
            violation: cur.violation,
            error: e0,
            alpha_pr: last.alpha_pr,
            alpha_du: last.alpha_du,
            regularization: last.regularization,
            ls_trials: last.ls_trials,
            ls_failed: last.ls_failed,
        }
    }

    /// The result at the current (or, with `use_best`, the
    /// least-violating) point, in the problem's (unscaled) units.
    #[allow(clippy::too_many_arguments)]
    fn finish<P: OcpProblem + ?Sized>(
        &mut self,
        prob: &P,
        opts: &Options,
        status: Status,
        iter: usize,
        mu: f64,
        t0: Instant,
        use_best: bool,
        at_w: Option<Errors>,
    ) -> SolveResult {
        let e = match at_w {
            Some(e) => e,
            None => self.errors(opts.barrier.s_max),
        };
        // the stage costs of the current point, unscaled, are those of its
        // last derivative evaluation
        let costs_known = at_w.is_some() && !use_best;
        let inv = 1.0 / self.obj_scale;
        let mut objective = 0.0;
        let mut w = Vec::with_capacity(self.nn + 1);
        let mut lam = Vec::with_capacity(self.nn + 1);
        let mut z_lo = Vec::with_capacity(self.nn + 1);
        let mut z_hi = Vec::with_capacity(self.nn + 1);
        for (k, s) in self.st.iter_mut().enumerate() {
            let wk = if use_best {
                s.best_w.clone()
            } else {
                s.it.w.clone()
            };
            objective += if costs_known {
                s.eval.cost_raw
            } else {
                match prob.eval_values(k, &wk, &mut s.trial.val) {
                    Ok(()) => s.trial.val.cost,
                    Err(_) => f64::NAN,
                }
            };
            w.push(wk);
            lam.push(s.it.lam.iter().map(|v| v * inv).collect());
            let mut zl = vec![0.0; s.ng];
            let mut zu = vec![0.0; s.ng];
            for j in 0..s.it.z.len() {
                if s.sides.sign[j] > 0.0 {
                    zl[s.sides.row[j]] = s.it.z[j] * inv;
                } else {
                    zu[s.sides.row[j]] = s.it.z[j] * inv;
                }
            }
            z_lo.push(zl);
            z_hi.push(zu);
        }
        SolveResult {
            status,
            iterations: iter,
            objective,
            primal_inf: e.primal,
            dual_inf: e.dual * inv,
            compl: e.c0 * inv,
            mu,
            w,
            lam,
            z_lo,
            z_hi,
            solve_time_s: t0.elapsed().as_secs_f64(),
        }
    }
}
