//! The barrier parameter: monotone Fiacco–McCormick update.

use crate::residuals::Errors;
use crate::Options;

/// Decrease μ while the barrier problem's error is at most
/// `barrier_tol_factor · μ`: `μ ← max(tol / mu_target_tol_divisor, mu_min,
/// min(κ_μ·μ, μ^θ_μ))`, at most `max_mu_decreases` times in one iteration.
/// Returns whether μ changed (the filter is then reset).
pub(crate) fn update_barrier(opts: &Options, e: &Errors, mu: &mut f64) -> bool {
    let b = &opts.barrier;
    let mut changed = false;
    for _ in 0..b.max_mu_decreases {
        let emu = e.barrier(*mu);
        if emu > b.barrier_tol_factor * *mu || *mu <= opts.mu_min {
            break;
        }
        let new_mu = (opts.tol / b.mu_target_tol_divisor)
            .max(opts.mu_min)
            .max((b.mu_linear_decrease_factor * *mu).min(mu.powf(b.mu_superlinear_decrease_power)));
        if new_mu >= *mu {
            break;
        }
        *mu = new_mu;
        changed = true;
    }
    changed
}

/// Fraction to the boundary `τ = max(tau_min, 1 − μ)`.
pub(crate) fn fraction_to_boundary(opts: &Options, mu: f64) -> f64 {
    (1.0 - mu).max(opts.barrier.tau_min)
}
