//! The fixed-size stage kernels (`crates/solver/src/fixed.rs`, used for common
//! `(nx, nu)`) and the generic runtime-size kernels must give the same
//! iterates: the same toy OCP is solved with nx = 2 (a fixed-size shape)
//! and padded with inert states to nx = 9 (no fixed-size instance, generic
//! path), and the padded solve must take the same iterations to the same
//! point.
#![allow(clippy::needless_range_loop)]

use ecodrive_solver::{
    self as solver, EvalError, OcpProblem, Options, StageDerivs, StageDims, StageValues, WarmStart,
};

/// Double integrator `p' = p + h v`, `v' = v + h a` with `pad` inert states
/// (`x_i' = x_i`, fixed at 0 by x_0, cost `Σ x_i²`). Cost
/// `a² + 0.5 a⁴ − q v²`, terminal `100((p − 1)² + v²)`; rows `|a| ≤ amax`,
/// `v ≤ vmax`, nonlinear `p² + v² ≤ r²`.
struct Padded {
    n: usize,
    pad: usize,
}

const H: f64 = 0.1;
const Q: f64 = 0.3;

impl Padded {
    fn nx(&self) -> usize {
        2 + self.pad
    }
}

impl OcpProblem for Padded {
    fn horizon(&self) -> usize {
        self.n
    }
    fn dims(&self, k: usize) -> StageDims {
        StageDims {
            nx: self.nx(),
            nu: usize::from(k < self.n),
            ng: if k < self.n { 3 } else { 2 },
        }
    }
    fn initial_state(&self, x0: &mut [f64]) {
        x0.iter_mut().for_each(|v| *v = 0.0);
    }
    fn bounds(&self, k: usize, lo: &mut [f64], hi: &mut [f64]) {
        lo[0] = f64::NEG_INFINITY;
        hi[0] = 0.6;
        lo[1] = f64::NEG_INFINITY;
        hi[1] = 1.2;
        if k < self.n {
            lo[2] = -0.8;
            hi[2] = 0.8;
        }
    }
    fn jacobian_pattern(&self, k: usize) -> Option<Vec<Vec<usize>>> {
        let mut rows = vec![vec![1], vec![0, 1]];
        if k < self.n {
            rows.push(vec![self.nx()]);
        }
        Some(rows)
    }
    fn eval_values(&self, k: usize, w: &[f64], out: &mut StageValues) -> Result<(), EvalError> {
        let nx = self.nx();
        let (p, v) = (w[0], w[1]);
        let pads: f64 = w[2..nx].iter().map(|x| x * x).sum();
        out.g[0] = v;
        out.g[1] = p * p + v * v;
        if k < self.n {
            let a = w[nx];
            out.f[0] = p + H * v;
            out.f[1] = v + H * a;
            out.f[2..nx].copy_from_slice(&w[2..nx]);
            out.g[2] = a;
            out.cost = a * a + 0.5 * a.powi(4) - Q * v * v + pads;
        } else {
            out.cost = 100.0 * ((p - 1.0).powi(2) + v * v) - Q * v * v + pads;
        }
        Ok(())
    }
    fn eval_derivs(
        &self,
        k: usize,
        w: &[f64],
        _lam: &[f64],
        nu: &[f64],
        out: &mut StageDerivs,
    ) -> Result<(), EvalError> {
        self.eval_values(k, w, &mut out.val)?;
        let nx = self.nx();
        let n = w.len();
        let (p, v) = (w[0], w[1]);
        out.grad.iter_mut().for_each(|x| *x = 0.0);
        out.fjac.iter_mut().for_each(|x| *x = 0.0);
        out.gjac.iter_mut().for_each(|x| *x = 0.0);
        out.hess.iter_mut().for_each(|x| *x = 0.0);
        out.gjac[1] = 1.0;
        out.gjac[n] = 2.0 * p;
        out.gjac[n + 1] = 2.0 * v;
        out.hess[0] += 2.0 * nu[1];
        out.hess[n + 1] += 2.0 * nu[1] - 2.0 * Q;
        out.grad[1] = -2.0 * Q * v;
        for i in 2..nx {
            out.grad[i] = 2.0 * w[i];
            out.hess[i * n + i] = 2.0;
        }
        if k < self.n {
            let a = w[nx];
            out.grad[nx] = 2.0 * a + 2.0 * a.powi(3);
            out.hess[nx * n + nx] = 2.0 + 6.0 * a * a;
            out.fjac[0] = 1.0;
            out.fjac[1] = H;
            out.fjac[n + 1] = 1.0;
            out.fjac[n + nx] = H;
            for i in 2..nx {
                out.fjac[i * n + i] = 1.0;
            }
            out.gjac[2 * n + nx] = 1.0;
        } else {
            out.grad[0] += 200.0 * (p - 1.0);
            out.grad[1] += 200.0 * v;
            out.hess[0] += 200.0;
            out.hess[n + 1] += 200.0;
        }
        Ok(())
    }
}

#[test]
fn fixed_and_generic_kernels_agree() {
    let opts = Options::default();
    let base = Padded { n: 40, pad: 0 };
    let padded = Padded { n: 40, pad: 7 };
    let r0 = solver::solve(&base, &opts, &WarmStart::default());
    let r1 = solver::solve(&padded, &opts, &WarmStart::default());
    assert!(r0.status.is_success(), "{:?}", r0.status);
    assert_eq!(r0.status, r1.status);
    assert_eq!(r0.iterations, r1.iterations);
    assert!(r0.iterations >= 5, "{} iterations", r0.iterations);
    assert!((r0.objective - r1.objective).abs() <= 1e-9 * r0.objective.abs().max(1.0));
    for (k, (a, b)) in r0.w.iter().zip(&r1.w).enumerate() {
        assert!(
            (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9,
            "stage {k}"
        );
        if k < base.n {
            assert!((a[2] - b[9]).abs() < 1e-9, "stage {k}");
        }
        assert!(b[2..9].iter().all(|x| x.abs() < 1e-12), "stage {k}");
    }
}
