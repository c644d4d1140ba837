//! Solver settings: tolerances, budgets and every constant of the
//! algorithm, kept apart from the workspace ([`crate::Solver`]).
//!
//! The top-level fields are the ones a user typically sets (tolerances,
//! budgets, the starting barrier and the warm-start rules). The algorithm's
//! internal constants are grouped by phase in [`StartOptions`],
//! [`BarrierOptions`], [`InertiaOptions`], [`LineSearchOptions`] and
//! [`TerminationOptions`]. Where a constant is one of IPOPT's options it
//! carries IPOPT's name (Wächter & Biegler 2006; the IPOPT options
//! reference), and the doc comment says where the default differs from
//! IPOPT's.
//!
//! ```
//! use ecodrive_solver::Options;
//!
//! // the default is the precise preset
//! let precise = Options::precise();
//! assert_eq!(precise.tol, Options::default().tol);
//! // one constant of the filter line search, by IPOPT's name
//! let mut o = Options::real_time();
//! o.line_search.gamma_theta = 1e-5;
//! assert!(o.tol > precise.tol);
//! ```

/// Solver options.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Convergence tolerance on the scaled optimality error (IPOPT's `tol`).
    pub tol: f64,
    /// Acceptable tolerance (IPOPT's `acceptable_tol`).
    pub acceptable_tol: f64,
    /// Consecutive acceptable iterations to stop with `Acceptable`
    /// (IPOPT's `acceptable_iter`).
    pub acceptable_iter: usize,
    /// Constraint violation tolerance (absolute, unscaled; IPOPT's
    /// `constr_viol_tol`).
    pub constr_viol_tol: f64,
    /// Iteration budget (IPOPT's `max_iter`).
    pub max_iter: usize,
    /// Wall-time budget, s (IPOPT's `max_wall_time`).
    pub max_time_s: f64,
    /// Initial barrier parameter of a cold start (IPOPT's `mu_init`).
    pub mu_init: f64,
    /// Smallest barrier parameter (IPOPT's `mu_min`).
    pub mu_min: f64,
    /// Minimal slack push away from the bounds at a cold start (IPOPT's
    /// `bound_push`; here in absolute internal units).
    pub bound_push: f64,
    /// A warm start (given multipliers) whose largest row violation exceeds
    /// this (internal units) starts with the barrier parameter raised to at
    /// least `warm_infeasible_mu`, slacks pushed by `warm_infeasible_push`
    /// and the given row multipliers clamped to within a factor
    /// [`StartOptions::warm_infeasible_z_band`] of `μ/s`: with the small
    /// warm μ, the Newton steps of a badly infeasible start run into the
    /// other bounds and the iteration crawls with step lengths of 1e-2
    /// (docs/SOLVER.md §5).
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
    /// default 100).
    pub max_scaled_gradient: f64,
    /// A warm start pushes a slack whose multiplier it gives no further
    /// than the scaled barrier's centre `μ₀/(sc·z)` (z the given, unscaled
    /// multiplier, sc the objective scale; at least
    /// [`StartOptions::min_push`]) instead of
    /// `min(bound_push, warm_bound_push)`. Not applied when the start is
    /// reset as badly infeasible (`warm_infeasible_tol`).
    pub warm_push_to_centre: bool,
    /// Constants of the starting point.
    pub start: StartOptions,
    /// Constants of the barrier update and the fraction to the boundary.
    pub barrier: BarrierOptions,
    /// The schedule of the inertia correction.
    pub inertia: InertiaOptions,
    /// Constants of the filter line search.
    pub line_search: LineSearchOptions,
    /// Constants of the infeasibility and stagnation tests.
    pub termination: TerminationOptions,
}

impl Default for Options {
    /// The precise preset ([`Options::precise`]).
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
            start: StartOptions::default(),
            barrier: BarrierOptions::default(),
            inertia: InertiaOptions::default(),
            line_search: LineSearchOptions::default(),
            termination: TerminationOptions::default(),
        }
    }
}

impl Options {
    /// The precise preset (the default): scaled KKT error ≤ 1e-8,
    /// 300 iterations, 10 s.
    pub fn precise() -> Self {
        Self::default()
    }

    /// The real-time preset: a loose tolerance of 1e-6 (the closed loop's,
    /// docs/CONTROLLER.md) for problems re-solved every sampling period;
    /// everything else as [`Options::precise`].
    pub fn real_time() -> Self {
        Self {
            tol: 1e-6,
            ..Self::default()
        }
    }
}

/// Constants of the starting point (slacks and multipliers).
#[derive(Debug, Clone, PartialEq)]
pub struct StartOptions {
    /// Barrier parameter of a warm start (given multipliers) that does not
    /// give its own `WarmStart::mu`.
    pub warm_mu_init: f64,
    /// Slack push of a warm start: `min(bound_push, warm_bound_push)`.
    pub warm_bound_push: f64,
    /// The push of a row with two finite sides is at most this fraction of
    /// the row's range (IPOPT's `bound_frac` plays the same role,
    /// relative to the range; default there 0.01).
    pub bound_frac: f64,
    /// Smallest slack push (also the floor of the barrier-centre push of
    /// `Options::warm_push_to_centre`).
    pub min_push: f64,
    /// A given (scaled) multiplier starts at least at this fraction of the
    /// barrier centre `μ/s`.
    pub warm_z_centre_frac: f64,
    /// Absolute floor of a given (scaled) multiplier.
    pub warm_z_min: f64,
    /// A badly infeasible warm start (`Options::warm_infeasible_tol`)
    /// clamps the given multipliers to `[μ/s / band, band · μ/s]`.
    pub warm_infeasible_z_band: f64,
}

impl Default for StartOptions {
    fn default() -> Self {
        Self {
            warm_mu_init: 1e-3,
            warm_bound_push: 1e-3,
            bound_frac: 0.5,
            min_push: 1e-10,
            warm_z_centre_frac: 1e-2,
            warm_z_min: 1e-14,
            warm_infeasible_z_band: 10.0,
        }
    }
}

/// Constants of the monotone (Fiacco–McCormick) barrier update, the
/// fraction to the boundary and the multiplier safeguard.
#[derive(Debug, Clone, PartialEq)]
pub struct BarrierOptions {
    /// μ decreases once the barrier problem's error is at most
    /// `barrier_tol_factor · μ` (IPOPT's `barrier_tol_factor`, κ_ε).
    pub barrier_tol_factor: f64,
    /// Linear decrease `κ_μ·μ` (IPOPT's `mu_linear_decrease_factor`).
    pub mu_linear_decrease_factor: f64,
    /// Superlinear decrease `μ^θ_μ` (IPOPT's
    /// `mu_superlinear_decrease_power`).
    pub mu_superlinear_decrease_power: f64,
    /// μ never drops below `tol / mu_target_tol_divisor` (IPOPT uses
    /// `tol / (barrier_tol_factor + 1)`).
    pub mu_target_tol_divisor: f64,
    /// Most μ decreases in one iteration.
    pub max_mu_decreases: usize,
    /// Fraction to the boundary `τ = max(tau_min, 1 − μ)` (IPOPT's
    /// `tau_min`).
    pub tau_min: f64,
    /// Multiplier safeguard after each step:
    /// `z ∈ [μ/(κ_σ s), κ_σ μ/s]` (IPOPT's `kappa_sigma`).
    pub kappa_sigma: f64,
    /// Scaling threshold of the dual and complementarity errors (IPOPT's
    /// `s_max`): errors are divided by `max(s_max, mean |multiplier|) /
    /// s_max`.
    pub s_max: f64,
}

impl Default for BarrierOptions {
    fn default() -> Self {
        Self {
            barrier_tol_factor: 10.0,
            mu_linear_decrease_factor: 0.2,
            mu_superlinear_decrease_power: 1.5,
            mu_target_tol_divisor: 10.0,
            max_mu_decreases: 8,
            tau_min: 0.99,
            kappa_sigma: 1e10,
            s_max: 100.0,
        }
    }
}

/// The inertia correction: when a reduced input Hessian is not positive
/// definite, a primal regularization `δ_w·I` is added to every stage
/// Hessian and the Riccati factorization repeated (IPOPT's schedule; its
/// `IpPDPerturbationHandler` calls these `delta_xs_init`, `delta_xs_min`,
/// `delta_xs_max`, `delta_xs_first_inc_fact`, `delta_xs_inc_fact`,
/// `delta_xs_dec_fact`). There is no dual regularization δ_c: with `x_0`
/// fixed and the dynamics eliminated by the recursion, only the primal
/// block can have the wrong inertia.
#[derive(Debug, Clone, PartialEq)]
pub struct InertiaOptions {
    /// First δ_w when no earlier solve needed one (IPOPT's
    /// `first_hessian_perturbation`).
    pub first_hessian_perturbation: f64,
    /// Smallest δ_w (IPOPT's `min_hessian_perturbation`).
    pub min_hessian_perturbation: f64,
    /// The correction gives up above this δ_w (IPOPT's
    /// `max_hessian_perturbation`, default there 1e20).
    pub max_hessian_perturbation: f64,
    /// Growth of δ_w while no earlier iteration needed one (IPOPT's
    /// `perturb_inc_fact_first`).
    pub perturb_inc_fact_first: f64,
    /// Growth of δ_w otherwise (IPOPT's `perturb_inc_fact`).
    pub perturb_inc_fact: f64,
    /// A correction starts from the last δ_w divided by this (IPOPT's
    /// `perturb_dec_fact` is its inverse, 1/3).
    pub perturb_dec_divisor: f64,
}

impl Default for InertiaOptions {
    fn default() -> Self {
        Self {
            first_hessian_perturbation: 1e-4,
            min_hessian_perturbation: 1e-20,
            max_hessian_perturbation: 1e40,
            perturb_inc_fact_first: 100.0,
            perturb_inc_fact: 8.0,
            perturb_dec_divisor: 3.0,
        }
    }
}

/// Constants of the filter line search (Wächter & Biegler 2006, §2.3).
#[derive(Debug, Clone, PartialEq)]
pub struct LineSearchOptions {
    /// Most trial step lengths per line search.
    pub max_backtracks: usize,
    /// Backtracking factor (IPOPT's `alpha_red_factor`).
    pub alpha_red_factor: f64,
    /// The line search gives up below this step length.
    pub alpha_min: f64,
    /// Filter's upper bound on θ: `theta_max_fact · max(1, θ₀)` (IPOPT's
    /// `theta_max_fact`).
    pub theta_max_fact: f64,
    /// Switching condition only for `θ ≤ theta_min_fact · max(1, θ₀)`
    /// (IPOPT's `theta_min_fact`).
    pub theta_min_fact: f64,
    /// Sufficient decrease of θ (IPOPT's `gamma_theta`).
    pub gamma_theta: f64,
    /// Sufficient decrease of φ (IPOPT's `gamma_phi`).
    pub gamma_phi: f64,
    /// Exponent of θ in the switching condition (IPOPT's `s_theta`).
    pub s_theta: f64,
    /// Exponent of the descent `−∇φᵀd` in the switching condition
    /// (IPOPT's `s_phi`).
    pub s_phi: f64,
    /// Armijo constant (IPOPT's `eta_phi`).
    pub eta_phi: f64,
    /// The Armijo test allows φ to exceed the bound by
    /// `phi_relax_eps_fact · ε_mach · |φ|` (rounding).
    pub phi_relax_eps_fact: f64,
    /// A trial point is accepted without a decrease when the current θ is
    /// below this and φ changes by at most
    /// `tiny_phi_rel · max(1, |φ|)` (a step that only rounds).
    pub tiny_theta: f64,
    /// See `tiny_theta`.
    pub tiny_phi_rel: f64,
    /// Consecutive failed line searches (the trial of least θ is taken and
    /// the filter reset) after which the solve stops.
    pub max_ls_failures: usize,
}

impl Default for LineSearchOptions {
    fn default() -> Self {
        Self {
            max_backtracks: 30,
            alpha_red_factor: 0.5,
            alpha_min: 1e-12,
            theta_max_fact: 1e4,
            theta_min_fact: 1e-4,
            gamma_theta: 1e-5,
            gamma_phi: 1e-8,
            s_theta: 1.1,
            s_phi: 2.3,
            eta_phi: 1e-4,
            phi_relax_eps_fact: 10.0,
            tiny_theta: 1e-12,
            tiny_phi_rel: 1e-13,
            max_ls_failures: 5,
        }
    }
}

/// Constants of the infeasibility and stagnation tests.
#[derive(Debug, Clone, PartialEq)]
pub struct TerminationOptions {
    /// A solve that ends (budget, line-search breakdown) with the least
    /// true constraint violation seen above this reports `Infeasible`.
    pub infeasible_viol_tol: f64,
    /// The violation makes progress when it falls below
    /// `stall_progress_fact ×` the least seen.
    pub stall_progress_fact: f64,
    /// Iterations without progress in the violation after which ...
    pub stall_iter: usize,
    /// ... a violation above this ...
    pub stall_viol: f64,
    /// ... past this iteration stops the solve as `Infeasible`.
    pub stall_min_iter: usize,
}

impl Default for TerminationOptions {
    fn default() -> Self {
        Self {
            infeasible_viol_tol: 1e-6,
            stall_progress_fact: 0.99,
            stall_iter: 50,
            stall_viol: 1e-4,
            stall_min_iter: 100,
        }
    }
}
