//! The generic stage-wise IPM on small problems that know nothing about
//! cars: KKT conditions checked independently from the returned
//! primal–dual point.
#![allow(clippy::needless_range_loop)]

use ecodrive_solver::{
    self as solver, EvalError, OcpProblem, Options, Recorder, Solver, StageDerivs, StageDims,
    StageValues, Status, WarmStart,
};

/// Double integrator `p' = p + h·v, v' = v + h·a`, cost
/// `Σ (a² + c·a⁴ − q·v²) + W·((p_N − 1)² + v_N²)`, rows `|a| ≤ amax`,
/// `v ≤ vmax`, nonlinear `p² + v² ≤ r²`. Terminal stage has no input
/// (nu = 0); stage 0 has an extra input (a2, a second actuator with cost).
struct DoubleInt {
    n: usize,
    h: f64,
    q: f64,
    amax: f64,
    vmax: f64,
    r: f64,
}

impl DoubleInt {
    fn nu(&self, k: usize) -> usize {
        if k == self.n {
            0
        } else if k == 0 {
            2
        } else {
            1
        }
    }
    fn accel(&self, k: usize, w: &[f64]) -> (f64, Vec<f64>) {
        // total acceleration and its gradient
        let mut g = vec![0.0; w.len()];
        if k == 0 {
            g[2] = 1.0;
            g[3] = 0.5;
            (w[2] + 0.5 * w[3], g)
        } else {
            g[2] = 1.0;
            (w[2], g)
        }
    }
}

impl OcpProblem for DoubleInt {
    fn horizon(&self) -> usize {
        self.n
    }
    fn dims(&self, k: usize) -> StageDims {
        StageDims {
            nx: 2,
            nu: self.nu(k),
            ng: if k == self.n { 2 } else { 3 },
        }
    }
    fn initial_state(&self, x0: &mut [f64]) {
        x0[0] = 0.0;
        x0[1] = 0.0;
    }
    fn bounds(&self, k: usize, lo: &mut [f64], hi: &mut [f64]) {
        lo[0] = f64::NEG_INFINITY;
        hi[0] = self.vmax;
        lo[1] = f64::NEG_INFINITY;
        hi[1] = self.r * self.r;
        if k < self.n {
            lo[2] = -self.amax;
            hi[2] = self.amax;
        }
    }
    fn eval_values(&self, k: usize, w: &[f64], out: &mut StageValues) -> Result<(), EvalError> {
        let (p, v) = (w[0], w[1]);
        out.g[0] = v;
        out.g[1] = p * p + v * v;
        if k < self.n {
            let (a, _) = self.accel(k, w);
            out.f[0] = p + self.h * v;
            out.f[1] = v + self.h * a;
            out.g[2] = w[2];
            let extra = if k == 0 { w[3] * w[3] } else { 0.0 };
            out.cost = a * a + 0.5 * w[2].powi(4) - self.q * v * v + extra;
        } else {
            out.cost = 100.0 * ((p - 1.0).powi(2) + v * v) - self.q * v * v;
        }
        Ok(())
    }
    fn eval_derivs(
        &self,
        k: usize,
        w: &[f64],
        lam: &[f64],
        nu: &[f64],
        out: &mut StageDerivs,
    ) -> Result<(), EvalError> {
        self.eval_values(k, w, &mut out.val)?;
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
        out.hess[n + 1] += 2.0 * nu[1] - 2.0 * self.q;
        out.grad[1] = -2.0 * self.q * v;
        if k < self.n {
            let (a, ga) = self.accel(k, w);
            for j in 0..n {
                out.grad[j] += 2.0 * a * ga[j];
                out.fjac[n + j] = self.h * ga[j];
                for i in 0..n {
                    out.hess[i * n + j] += 2.0 * ga[i] * ga[j];
                }
            }
            out.grad[2] += 2.0 * w[2].powi(3);
            out.hess[2 * n + 2] += 6.0 * w[2] * w[2];
            if k == 0 {
                out.grad[3] += 2.0 * w[3];
                out.hess[3 * n + 3] += 2.0;
            }
            out.fjac[0] = 1.0;
            out.fjac[1] = self.h;
            out.fjac[n + 1] += 1.0;
            out.gjac[2 * n + 2] = 1.0;
            let _ = lam; // dynamics are linear
        } else {
            out.grad[0] += 200.0 * (p - 1.0);
            out.grad[1] += 200.0 * v;
            out.hess[0] += 200.0;
            out.hess[n + 1] += 200.0;
        }
        Ok(())
    }
}

/// Independent KKT check: stationarity, feasibility, complementarity.
fn kkt(prob: &DoubleInt, r: &solver::SolveResult) -> (f64, f64, f64) {
    let nn = prob.horizon();
    let mut dual = 0.0f64;
    let mut primal = 0.0f64;
    let mut compl = 0.0f64;
    for k in 0..=nn {
        let d = prob.dims(k);
        let n = d.nx + d.nu;
        let nx1 = if k < nn { 2 } else { 0 };
        let mut der = StageDerivs {
            val: StageValues {
                cost: 0.0,
                f: vec![0.0; nx1],
                g: vec![0.0; d.ng],
            },
            grad: vec![0.0; n],
            fjac: vec![0.0; nx1 * n],
            gjac: vec![0.0; d.ng * n],
            hess: vec![0.0; n * n],
        };
        let lam_next = if k < nn { r.lam[k + 1].clone() } else { vec![] };
        let nu: Vec<f64> = (0..d.ng).map(|i| r.z_hi[k][i] - r.z_lo[k][i]).collect();
        prob.eval_derivs(k, &r.w[k], &lam_next, &nu, &mut der)
            .unwrap();
        let mut lo = vec![0.0; d.ng];
        let mut hi = vec![0.0; d.ng];
        prob.bounds(k, &mut lo, &mut hi);
        let j0 = if k == 0 { 2 } else { 0 };
        for j in j0..n {
            let mut g = der.grad[j];
            for i in 0..nx1 {
                g += der.fjac[i * n + j] * lam_next[i];
            }
            if k >= 1 && j < 2 {
                g -= r.lam[k][j];
            }
            for i in 0..d.ng {
                g += der.gjac[i * n + j] * nu[i];
            }
            dual = dual.max(g.abs());
        }
        if k < nn {
            for i in 0..2 {
                primal = primal.max((der.val.f[i] - r.w[k + 1][i]).abs());
            }
        }
        for i in 0..d.ng {
            let g = der.val.g[i];
            primal = primal.max(lo[i] - g).max(g - hi[i]);
            if lo[i].is_finite() {
                compl = compl.max(r.z_lo[k][i] * (g - lo[i]));
            }
            if hi[i].is_finite() {
                compl = compl.max(r.z_hi[k][i] * (hi[i] - g));
            }
            assert!(r.z_lo[k][i] >= 0.0 && r.z_hi[k][i] >= 0.0);
        }
    }
    (dual, primal, compl)
}

fn problem(q: f64) -> DoubleInt {
    DoubleInt {
        n: 40,
        h: 0.1,
        q,
        amax: 0.6,
        vmax: 0.35,
        r: 1.5,
    }
}

#[test]
fn solver_double_integrator_kkt() {
    let prob = problem(0.0);
    let r = solver::solve(&prob, &Options::default(), &WarmStart::default());
    assert_eq!(r.status, Status::Optimal, "{r:?}");
    let (d, p, c) = kkt(&prob, &r);
    assert!(
        d < 1e-6 && p < 1e-8 && c < 1e-7,
        "dual {d} primal {p} compl {c}"
    );
    // the speed bound is active somewhere
    assert!(r.w.iter().any(|w| (w[1] - 0.35).abs() < 1e-6));
}

#[test]
fn solver_indefinite_hessian_needs_regularization() {
    // −q·v² makes the Lagrangian Hessian indefinite; the bounds keep the
    // problem bounded.
    let prob = problem(3.0);
    let r = solver::solve(&prob, &Options::default(), &WarmStart::default());
    assert!(r.status.is_success(), "{:?}", r.status);
    let (d, p, c) = kkt(&prob, &r);
    assert!(
        d < 1e-5 && p < 1e-8 && c < 1e-6,
        "dual {d} primal {p} compl {c}"
    );
}

#[test]
fn solver_warm_start_converges_faster() {
    let prob = problem(0.0);
    let cold = solver::solve(&prob, &Options::default(), &WarmStart::default());
    let warm = solver::solve(
        &prob,
        &Options::default(),
        &WarmStart {
            w: cold.w.clone(),
            lam: Some(cold.lam.clone()),
            z_lo: Some(cold.z_lo.clone()),
            z_hi: Some(cold.z_hi.clone()),
            mu: Some(1e-8),
        },
    );
    assert!(warm.status.is_success());
    assert!(
        warm.iterations < cold.iterations / 2,
        "warm {} cold {}",
        warm.iterations,
        cold.iterations
    );
    assert!((warm.objective - cold.objective).abs() < 1e-7 * cold.objective.abs().max(1.0));
}

#[test]
fn solver_iteration_budget_is_honest() {
    let prob = problem(0.0);
    let o = Options {
        max_iter: 2,
        ..Default::default()
    };
    let r = solver::solve(&prob, &o, &WarmStart::default());
    assert_eq!(r.iterations, 2);
    assert!(
        matches!(r.status, Status::MaxIterations | Status::Infeasible),
        "{:?}",
        r.status
    );
}

#[test]
fn solver_infeasible_problem_reports_infeasible() {
    // |a| ≤ 0.6 cannot keep p² + v² ≤ r² … use an impossible row instead:
    // v ≤ −1 while v_0 = 0 and |a| ≤ 0.01 (|Δv| ≤ 0.001 per step).
    struct Inf(DoubleInt);
    impl OcpProblem for Inf {
        fn horizon(&self) -> usize {
            self.0.horizon()
        }
        fn dims(&self, k: usize) -> StageDims {
            self.0.dims(k)
        }
        fn initial_state(&self, x0: &mut [f64]) {
            self.0.initial_state(x0)
        }
        fn bounds(&self, k: usize, lo: &mut [f64], hi: &mut [f64]) {
            self.0.bounds(k, lo, hi);
            if k >= 1 {
                hi[0] = -1.0;
            }
            if k < self.0.n {
                lo[2] = -0.01;
                hi[2] = 0.01;
            }
        }
        fn eval_values(&self, k: usize, w: &[f64], out: &mut StageValues) -> Result<(), EvalError> {
            self.0.eval_values(k, w, out)
        }
        fn eval_derivs(
            &self,
            k: usize,
            w: &[f64],
            l: &[f64],
            nu: &[f64],
            out: &mut StageDerivs,
        ) -> Result<(), EvalError> {
            self.0.eval_derivs(k, w, l, nu, out)
        }
    }
    let prob = Inf(problem(0.0));
    let r = solver::solve(&prob, &Options::default(), &WarmStart::default());
    assert_eq!(r.status, Status::Infeasible);
    assert!(r.w.iter().flatten().all(|v| v.is_finite()));
}

#[test]
fn solver_warm_start_with_rows_that_gain_a_bound() {
    // The relaxed → fixed-pattern situation: a warm start from the solution
    // of a problem without the acceleration bound (its multipliers are
    // given as 0) on the problem with the bound active.
    let free = DoubleInt {
        amax: f64::INFINITY,
        ..problem(0.0)
    };
    let relaxed = solver::solve(&free, &Options::default(), &WarmStart::default());
    assert_eq!(relaxed.status, Status::Optimal);
    let bounded = DoubleInt {
        amax: 0.3,
        ..problem(0.0)
    };
    // the bound cuts the relaxed solution
    assert!(relaxed.w.iter().take(40).any(|w| w[2].abs() > 0.3 + 1e-3));
    let cold = solver::solve(&bounded, &Options::default(), &WarmStart::default());
    let mut w = relaxed.w.clone();
    for wk in w.iter_mut().take(40) {
        wk[2] = wk[2].clamp(-0.3, 0.3);
    }
    let warm = solver::solve(
        &bounded,
        &Options::default(),
        &WarmStart {
            w,
            lam: Some(relaxed.lam.clone()),
            z_lo: Some(relaxed.z_lo.clone()),
            z_hi: Some(relaxed.z_hi.clone()),
            mu: Some(1e-6),
        },
    );
    assert_eq!(warm.status, Status::Optimal, "{warm:?}");
    let (d, p, c) = kkt(&bounded, &warm);
    assert!(
        d < 1e-6 && p < 1e-8 && c < 1e-7,
        "dual {d} primal {p} compl {c}"
    );
    assert!((warm.objective - cold.objective).abs() < 1e-7 * cold.objective.abs().max(1.0));
    // with the new sides' multipliers at the barrier centre μ/s instead of
    // the average complementarity this took 9 iterations against 12 cold
    assert!(
        warm.iterations <= cold.iterations / 2,
        "warm {} cold {}",
        warm.iterations,
        cold.iterations
    );
    // the new sides carry the multipliers of the active bound
    assert!(
        warm.z_hi.iter().take(40).any(|z| z[2] > 1e-3)
            || warm.z_lo.iter().take(40).any(|z| z[2] > 1e-3)
    );
}

/// An observer sees every iterate and changes nothing: the observed solve
/// returns bitwise the same point, and the records agree with the result.
#[test]
fn solver_observer_records_without_changing_iterates() {
    let prob = problem(3.0);
    let opts = Options::default();
    let plain = solver::solve(&prob, &opts, &WarmStart::default());
    let mut rec = Recorder::default();
    let observed = Solver::new(&prob).solve_observed(&prob, &opts, &WarmStart::default(), &mut rec);
    assert_eq!(plain.iterations, observed.iterations);
    assert_eq!(plain.status, observed.status);
    assert_eq!(plain.objective.to_bits(), observed.objective.to_bits());
    for (a, b) in plain.w.iter().zip(&observed.w) {
        assert!(a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()));
    }
    // one record per iterate, numbered in order, the first without a step
    assert_eq!(rec.records.len(), plain.iterations + 1);
    assert!(rec.records.iter().enumerate().all(|(i, r)| r.iter == i));
    let first = &rec.records[0];
    assert_eq!((first.alpha_pr, first.ls_trials), (0.0, 0));
    // every later record carries the step that led to it
    assert!(rec.records[1..]
        .iter()
        .all(|r| r.ls_trials >= 1 && r.alpha_pr > 0.0 && r.alpha_pr <= 1.0));
    // μ never increases; the last record is the returned point
    assert!(rec.records.windows(2).all(|p| p[1].mu <= p[0].mu));
    let last = rec.records.last().expect("records");
    assert_eq!(last.objective.to_bits(), plain.objective.to_bits());
    assert_eq!(last.inf_pr.to_bits(), plain.primal_inf.to_bits());
    assert!(rec.records.iter().all(|r| r.regularization >= 0.0));
}
