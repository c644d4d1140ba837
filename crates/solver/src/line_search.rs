//! Globalization: the filter line search after Wächter & Biegler (2006):
//! θ = ℓ1 norm of the dynamics and side residuals, φ = scaled objective −
//! μ·Σ ln s; switching condition with Armijo, filter reset on a change of
//! μ; the accepted step and the multiplier safeguard.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use crate::residuals::{all_finite, Measures};
use crate::settings::{BarrierOptions, LineSearchOptions};
use crate::workspace::Solver;
use crate::OcpProblem;

/// The filter: pairs (θ, φ) no later trial point may dominate, and the
/// bounds on θ set at the start of a solve.
#[derive(Debug, Clone)]
pub(crate) struct Filter {
    entries: Vec<(f64, f64)>,
    /// Trial points with θ above this are rejected.
    theta_max: f64,
    /// The switching condition applies only below this θ.
    theta_min: f64,
}

impl Filter {
    /// An empty filter (bounds set by [`Filter::set_bounds`]).
    pub fn new() -> Self {
        Self {
            entries: Vec::new(),
            theta_max: f64::INFINITY,
            theta_min: 0.0,
        }
    }

    /// The bounds on θ from the starting point's θ₀.
    pub fn set_bounds(&mut self, theta0: f64, ls: &LineSearchOptions) {
        self.theta_max = ls.theta_max_fact * theta0.max(1.0);
        self.theta_min = ls.theta_min_fact * theta0.max(1.0);
    }

    /// Forget every entry (the bounds stay).
    pub fn clear(&mut self) {
        self.entries.clear();
    }

    fn acceptable(&self, theta: f64, phi: f64) -> bool {
        self.entries.iter().all(|&(t, p)| theta < t || phi < p)
    }

    fn add(&mut self, theta: f64, phi: f64) {
        self.entries.retain(|&(t, p)| !(t >= theta && p >= phi));
        self.entries.push((theta, phi));
    }
}

/// Outcome of one line search.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LineSearch {
    /// The last step length tried (the accepted one if `accepted`).
    pub alpha: f64,
    /// Trial points evaluated.
    pub trials: usize,
    /// The measures of the accepted trial point (`None`: none accepted).
    pub accepted: Option<Measures>,
    /// The step length of the trial point of least θ (for the fallback).
    pub least_theta_alpha: Option<f64>,
}

impl Solver {
    /// Backtracking filter line search along the Newton step from
    /// `alpha_max`: `cur` are the current point's measures, `dphi` the
    /// directional derivative of φ. The accepted trial point is left in
    /// the trial buffers.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn filter_line_search<P: OcpProblem + ?Sized>(
        &mut self,
        prob: &P,
        ls: &LineSearchOptions,
        filter: &mut Filter,
        cur: &Measures,
        mu: f64,
        alpha_max: f64,
        dphi: f64,
    ) -> LineSearch {
        let theta = cur.theta;
        let phi_now = cur.phi(mu);
        let mut alpha = alpha_max;
        let mut accepted = None;
        let mut best_alpha = None;
        let mut best_theta = f64::INFINITY;
        let mut trials = 0;
        for _ in 0..ls.max_backtracks {
            trials += 1;
            if self.set_trial(prob, alpha) {
                let m = self.measures(true);
                let (tt, pt) = (m.theta, m.phi(mu));
                if tt < best_theta {
                    best_theta = tt;
                    best_alpha = Some(alpha);
                }
                if tt <= filter.theta_max
                    && trial_acceptable(ls, filter, theta, phi_now, tt, pt, alpha, dphi)
                {
                    accepted = Some(m);
                    break;
                }
            }
            alpha *= ls.alpha_red_factor;
            if alpha < ls.alpha_min {
                break;
            }
        }
        LineSearch {
            alpha,
            trials,
            accepted,
            least_theta_alpha: best_alpha,
        }
    }

    /// Set the trial point `w + α·dw`, `s + α·ds` and evaluate its values.
    /// Returns false if an evaluation failed or gave a non-finite number.
    pub(crate) fn set_trial<P: OcpProblem + ?Sized>(&mut self, prob: &P, alpha: f64) -> bool {
        let sc = self.obj_scale;
        for (k, s) in self.st.iter_mut().enumerate() {
            for ((t, &w), &d) in s.trial.w.iter_mut().zip(&s.it.w).zip(&s.step.dw) {
                *t = w + alpha * d;
            }
            for ((t, &x), &d) in s.trial.s.iter_mut().zip(&s.it.s).zip(&s.step.ds) {
                *t = x + alpha * d;
            }
            if prob.eval_values(k, &s.trial.w, &mut s.trial.val).is_err() {
                return false;
            }
            s.trial.val.cost *= sc;
            if !s.trial.val.cost.is_finite()
                || !all_finite(&s.trial.val.f)
                || !all_finite(&s.trial.val.g)
            {
                return false;
            }
        }
        true
    }

    /// Make the trial point the iterate: primal step `alpha` (also for the
    /// dynamics multipliers), multiplier step `alpha_z`, then the
    /// safeguard `z ∈ [μ/(κ_σ s), κ_σ μ/s]`.
    pub(crate) fn accept_trial(&mut self, alpha: f64, alpha_z: f64, mu: f64, b: &BarrierOptions) {
        let kappa_sigma = b.kappa_sigma;
        for (k, s) in self.st.iter_mut().enumerate() {
            std::mem::swap(&mut s.it.w, &mut s.trial.w);
            std::mem::swap(&mut s.it.s, &mut s.trial.s);
            if k >= 1 {
                for i in 0..s.nx {
                    s.it.lam[i] += alpha * (s.step.lam_plus[i] - s.it.lam[i]);
                }
            }
            for ((z, &d), &sj) in s.it.z.iter_mut().zip(&s.step.dz).zip(&s.it.s) {
                let zn = *z + alpha_z * d;
                // max/min instead of clamp: no panic if a bound is NaN
                *z = zn.max(mu / (kappa_sigma * sj)).min(kappa_sigma * mu / sj);
            }
        }
    }
}

/// The acceptance test of a trial point (θ ≤ θ_max checked by the caller):
/// the switching condition with Armijo's rule, otherwise sufficient
/// decrease of θ or φ against the current point and the filter (which
/// then gains the current point's margin), or a step that only rounds.
#[allow(clippy::too_many_arguments)]
fn trial_acceptable(
    ls: &LineSearchOptions,
    filter: &mut Filter,
    theta: f64,
    phi_now: f64,
    tt: f64,
    pt: f64,
    alpha: f64,
    dphi: f64,
) -> bool {
    let switching = dphi < 0.0
        && alpha * (-dphi).powf(ls.s_phi) > theta.powf(ls.s_theta)
        && theta <= filter.theta_min;
    if switching {
        if pt - ls.phi_relax_eps_fact * f64::EPSILON * phi_now.abs()
            <= phi_now + ls.eta_phi * alpha * dphi
        {
            return true;
        }
    } else if (tt <= (1.0 - ls.gamma_theta) * theta || pt <= phi_now - ls.gamma_phi * theta)
        && filter.acceptable(tt, pt)
    {
        filter.add(
            (1.0 - ls.gamma_theta) * theta,
            phi_now - ls.gamma_phi * theta,
        );
        return true;
    }
    theta < ls.tiny_theta && (pt - phi_now).abs() <= ls.tiny_phi_rel * phi_now.abs().max(1.0)
}
