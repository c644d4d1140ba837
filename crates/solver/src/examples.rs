//! A small example problem, used by the documentation's examples and as a
//! template for an [`OcpProblem`] implementation.

use crate::{EvalError, OcpProblem, StageDerivs, StageDims, StageValues};

/// A double integrator driven from rest at 0 to rest at 1:
///
/// ```text
/// x_k = (p_k, v_k), u_k = a_k,  p_{k+1} = p_k + h·v_k,  v_{k+1} = v_k + h·a_k
/// min  Σ_{k<N} h·a_k² + W·((p_N − 1)² + v_N²)
/// s.t. −a_max ≤ a_k ≤ a_max (k < N),   v_k ≤ v_max (k ≥ 1)
/// ```
///
/// with `h = 1/N` (a horizon of 1 s), `W = 100`, `a_max = 6` and
/// `v_max = 1.2`: the speed bound is active at the optimum. The last stage
/// has no input.
///
/// ```
/// use ecodrive_solver::examples::Integrator;
/// use ecodrive_solver::{solve, Options, WarmStart};
///
/// let prob = Integrator::new(40);
/// let r = solve(&prob, &Options::default(), &WarmStart::default());
/// assert!(r.status.is_success());
/// // the speed bound holds; the soft terminal cost leaves the car short of 1
/// assert!(r.w.iter().all(|w| w[1] <= 1.2 + 1e-8));
/// let p_end = r.w[40][0];
/// assert!(p_end > 0.8 && p_end < 1.0, "{p_end}");
/// // the speed bound is active
/// assert!(r.w.iter().any(|w| w[1] > 1.2 - 1e-6));
/// ```
#[derive(Debug, Clone)]
pub struct Integrator {
    /// Horizon N.
    pub n: usize,
    /// Step h (= 1/N).
    pub h: f64,
    /// Terminal weight W.
    pub w_terminal: f64,
    /// Input bound a_max.
    pub a_max: f64,
    /// Speed bound v_max.
    pub v_max: f64,
}

impl Integrator {
    /// The problem with `n` steps.
    pub fn new(n: usize) -> Self {
        Self {
            n,
            h: 1.0 / n as f64,
            w_terminal: 100.0,
            a_max: 6.0,
            v_max: 1.2,
        }
    }

    /// Row layout of stage k: `(index of the a row, index of the v row)`.
    fn rows(&self, k: usize) -> (Option<usize>, Option<usize>) {
        let a = (k < self.n).then_some(0);
        let v = (k >= 1).then_some(usize::from(k < self.n));
        (a, v)
    }
}

impl OcpProblem for Integrator {
    fn horizon(&self) -> usize {
        self.n
    }

    fn dims(&self, k: usize) -> StageDims {
        let (a, v) = self.rows(k);
        StageDims {
            nx: 2,
            nu: usize::from(k < self.n),
            ng: usize::from(a.is_some()) + usize::from(v.is_some()),
        }
    }

    fn initial_state(&self, x0: &mut [f64]) {
        x0.copy_from_slice(&[0.0, 0.0]);
    }

    fn bounds(&self, k: usize, lo: &mut [f64], hi: &mut [f64]) {
        let (a, v) = self.rows(k);
        if let Some(i) = a {
            lo[i] = -self.a_max;
            hi[i] = self.a_max;
        }
        if let Some(i) = v {
            lo[i] = f64::NEG_INFINITY;
            hi[i] = self.v_max;
        }
    }

    fn eval_values(&self, k: usize, w: &[f64], out: &mut StageValues) -> Result<(), EvalError> {
        let (a, v) = self.rows(k);
        if k < self.n {
            out.f[0] = w[0] + self.h * w[1];
            out.f[1] = w[1] + self.h * w[2];
            out.cost = self.h * w[2] * w[2];
        } else {
            out.cost = self.w_terminal * ((w[0] - 1.0).powi(2) + w[1] * w[1]);
        }
        if let Some(i) = a {
            out.g[i] = w[2];
        }
        if let Some(i) = v {
            out.g[i] = w[1];
        }
        Ok(())
    }

    fn eval_derivs(
        &self,
        k: usize,
        w: &[f64],
        _lam_next: &[f64],
        _nu: &[f64],
        out: &mut StageDerivs,
    ) -> Result<(), EvalError> {
        self.eval_values(k, w, &mut out.val)?;
        let n = w.len();
        out.grad.iter_mut().for_each(|g| *g = 0.0);
        out.fjac.iter_mut().for_each(|g| *g = 0.0);
        out.gjac.iter_mut().for_each(|g| *g = 0.0);
        out.hess.iter_mut().for_each(|g| *g = 0.0);
        let (a, v) = self.rows(k);
        if k < self.n {
            out.grad[2] = 2.0 * self.h * w[2];
            out.hess[2 * n + 2] = 2.0 * self.h;
            // f = (p + h v, v + h a): rows of the Jacobian over (p, v, a)
            out.fjac[0] = 1.0;
            out.fjac[1] = self.h;
            out.fjac[n + 1] = 1.0;
            out.fjac[n + 2] = self.h;
        } else {
            out.grad[0] = 2.0 * self.w_terminal * (w[0] - 1.0);
            out.grad[1] = 2.0 * self.w_terminal * w[1];
            out.hess[0] = 2.0 * self.w_terminal;
            out.hess[n + 1] = 2.0 * self.w_terminal;
        }
        if let Some(i) = a {
            out.gjac[i * n + 2] = 1.0;
        }
        if let Some(i) = v {
            out.gjac[i * n + 1] = 1.0;
        }
        Ok(())
    }
}
