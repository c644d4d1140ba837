//! The interior-point iteration with Riccati-based Newton steps.

use super::dense::{chol_solve, cholesky};
use super::{
    OcpProblem, Options, SolveResult, StageDerivs, StageDims, StageValues, Status, WarmStart,
};
use std::time::Instant;

/// Reusable workspace of the solver (all buffers allocated once per
/// problem shape).
#[derive(Debug, Clone)]
pub struct Solver {
    dims: Vec<StageDims>,
    nn: usize,
    w: Vec<Vec<f64>>,
    wt: Vec<Vec<f64>>,
    lam: Vec<Vec<f64>>,
    lam_plus: Vec<Vec<f64>>,
    lo: Vec<Vec<f64>>,
    hi: Vec<Vec<f64>>,
    sl: Vec<Vec<f64>>,
    su: Vec<Vec<f64>>,
    zl: Vec<Vec<f64>>,
    zu: Vec<Vec<f64>>,
    slt: Vec<Vec<f64>>,
    sut: Vec<Vec<f64>>,
    dsl: Vec<Vec<f64>>,
    dsu: Vec<Vec<f64>>,
    dzl: Vec<Vec<f64>>,
    dzu: Vec<Vec<f64>>,
    der: Vec<StageDerivs>,
    valt: Vec<StageValues>,
    hq: Vec<Vec<f64>>,
    q: Vec<Vec<f64>>,
    pm: Vec<Vec<f64>>,
    pv: Vec<Vec<f64>>,
    rl: Vec<Vec<f64>>,
    sbar: Vec<Vec<f64>>,
    kmat: Vec<Vec<f64>>,
    kv: Vec<Vec<f64>>,
    dw: Vec<Vec<f64>>,
    nu_g: Vec<Vec<f64>>,
    scratch_a: Vec<f64>,
    scratch_b: Vec<f64>,
    scratch_c: Vec<f64>,
    scratch_v: Vec<f64>,
    scratch_v2: Vec<f64>,
    best_w: Vec<Vec<f64>>,
    lam_tmp: Vec<f64>,
    obj_scale: f64,
}

fn alloc(sizes: impl Iterator<Item = usize>) -> Vec<Vec<f64>> {
    sizes.map(|s| vec![0.0; s]).collect()
}

/// Solve a problem from a starting point (convenience wrapper that builds a
/// fresh [`Solver`]).
pub fn solve<P: OcpProblem>(prob: &P, opts: &Options, start: &WarmStart) -> SolveResult {
    Solver::new(prob).solve(prob, opts, start)
}

struct Filter {
    entries: Vec<(f64, f64)>,
}

impl Filter {
    fn acceptable(&self, theta: f64, phi: f64) -> bool {
        self.entries.iter().all(|&(t, p)| theta < t || phi < p)
    }
    fn add(&mut self, theta: f64, phi: f64) {
        self.entries.retain(|&(t, p)| !(t >= theta && p >= phi));
        self.entries.push((theta, phi));
    }
}

impl Solver {
    /// Workspace for the shape of `prob`.
    pub fn new<P: OcpProblem>(prob: &P) -> Self {
        let nn = prob.horizon();
        let dims: Vec<StageDims> = (0..=nn).map(|k| prob.dims(k)).collect();
        let n = |k: usize| dims[k].nx + dims[k].nu;
        let nxn = |k: usize| if k < nn { dims[k + 1].nx } else { 0 };
        let der = (0..=nn)
            .map(|k| StageDerivs {
                val: StageValues {
                    cost: 0.0,
                    f: vec![0.0; nxn(k)],
                    g: vec![0.0; dims[k].ng],
                },
                grad: vec![0.0; n(k)],
                fjac: vec![0.0; nxn(k) * n(k)],
                gjac: vec![0.0; dims[k].ng * n(k)],
                hess: vec![0.0; n(k) * n(k)],
            })
            .collect();
        let valt = (0..=nn)
            .map(|k| StageValues {
                cost: 0.0,
                f: vec![0.0; nxn(k)],
                g: vec![0.0; dims[k].ng],
            })
            .collect();
        let maxn = (0..=nn).map(n).max().unwrap_or(0);
        let ng = || alloc((0..=nn).map(|k| dims[k].ng));
        let nw = || alloc((0..=nn).map(n));
        let nx = || alloc((0..=nn).map(|k| dims[k].nx));
        Solver {
            nn,
            w: nw(),
            wt: nw(),
            lam: nx(),
            lam_plus: nx(),
            lo: ng(),
            hi: ng(),
            sl: ng(),
            su: ng(),
            zl: ng(),
            zu: ng(),
            slt: ng(),
            sut: ng(),
            dsl: ng(),
            dsu: ng(),
            dzl: ng(),
            dzu: ng(),
            der,
            valt,
            hq: alloc((0..=nn).map(|k| n(k) * n(k))),
            q: nw(),
            pm: alloc((0..=nn).map(|k| dims[k].nx * dims[k].nx)),
            pv: nx(),
            rl: alloc((0..=nn).map(|k| dims[k].nu * dims[k].nu)),
            sbar: alloc((0..=nn).map(|k| dims[k].nu * dims[k].nx)),
            kmat: alloc((0..=nn).map(|k| dims[k].nu * dims[k].nx)),
            kv: alloc((0..=nn).map(|k| dims[k].nu)),
            dw: nw(),
            nu_g: ng(),
            scratch_a: vec![0.0; maxn * maxn],
            scratch_b: vec![0.0; maxn * maxn],
            scratch_c: vec![0.0; maxn * maxn],
            scratch_v: vec![0.0; maxn],
            scratch_v2: vec![0.0; maxn],
            best_w: nw(),
            lam_tmp: vec![0.0; maxn],
            obj_scale: 1.0,
            dims,
        }
    }

    fn eval_all_derivs<P: OcpProblem>(&mut self, prob: &P) -> bool {
        let inv = 1.0 / self.obj_scale;
        let sc = self.obj_scale;
        for k in 0..=self.nn {
            for i in 0..self.dims[k].ng {
                self.nu_g[k][i] = (self.zu[k][i] - self.zl[k][i]) * inv;
            }
            let nx1 = if k < self.nn { self.dims[k + 1].nx } else { 0 };
            for i in 0..nx1 {
                self.lam_tmp[i] = self.lam[k + 1][i] * inv;
            }
            if prob
                .eval_derivs(
                    k,
                    &self.w[k],
                    &self.lam_tmp[..nx1],
                    &self.nu_g[k],
                    &mut self.der[k],
                )
                .is_err()
            {
                return false;
            }
            let d = &mut self.der[k];
            d.val.cost *= sc;
            d.grad.iter_mut().for_each(|v| *v *= sc);
            d.hess.iter_mut().for_each(|v| *v *= sc);
            if !all_finite(&self.der[k].grad)
                || !all_finite(&self.der[k].hess)
                || !self.der[k].val.cost.is_finite()
            {
                return false;
            }
        }
        true
    }

    /// Residuals and merit of the current (`trial == false`) or trial point.
    fn theta_phi(&self, trial: bool) -> (f64, f64, f64, f64) {
        let (w, sl, su) = if trial {
            (&self.wt, &self.slt, &self.sut)
        } else {
            (&self.w, &self.sl, &self.su)
        };
        let mut theta = 0.0;
        let mut phi = 0.0;
        let mut lnsum = 0.0;
        let mut viol = 0.0f64;
        for k in 0..=self.nn {
            let v = if trial {
                &self.valt[k]
            } else {
                &self.der[k].val
            };
            phi += v.cost;
            if k < self.nn {
                let nx1 = self.dims[k + 1].nx;
                for i in 0..nx1 {
                    let c = (v.f[i] - w[k + 1][i]).abs();
                    theta += c;
                    viol = viol.max(c);
                }
            }
            for i in 0..self.dims[k].ng {
                let g = v.g[i];
                if self.lo[k][i].is_finite() {
                    theta += (g - self.lo[k][i] - sl[k][i]).abs();
                    lnsum += sl[k][i].ln();
                    viol = viol.max(self.lo[k][i] - g);
                }
                if self.hi[k][i].is_finite() {
                    theta += (self.hi[k][i] - g - su[k][i]).abs();
                    lnsum += su[k][i].ln();
                    viol = viol.max(g - self.hi[k][i]);
                }
            }
        }
        (theta, phi, lnsum, viol)
    }

    /// Optimality errors: (dual, primal, compl(μ), compl(0), s_d, s_c).
    fn errors(&self, mu: f64) -> (f64, f64, f64, f64, f64, f64, f64) {
        let mut dual = 0.0f64;
        let mut primal = 0.0f64;
        let mut cmu = 0.0f64;
        let mut c0 = 0.0f64;
        let mut cmin = f64::INFINITY;
        let mut sum_mult = 0.0;
        let mut cnt_mult = 0usize;
        let mut sum_z = 0.0;
        let mut cnt_z = 0usize;
        for k in 0..=self.nn {
            let StageDims { nx, nu, ng } = self.dims[k];
            let n = nx + nu;
            let d = &self.der[k];
            let j0 = if k == 0 { nx } else { 0 };
            for j in j0..n {
                let mut r = d.grad[j];
                if k < self.nn {
                    let nx1 = self.dims[k + 1].nx;
                    for i in 0..nx1 {
                        r += d.fjac[i * n + j] * self.lam[k + 1][i];
                    }
                }
                if k >= 1 && j < nx {
                    r -= self.lam[k][j];
                }
                for i in 0..ng {
                    r += d.gjac[i * n + j] * (self.zu[k][i] - self.zl[k][i]);
                }
                dual = dual.max(r.abs());
            }
            if k < self.nn {
                for i in 0..self.dims[k + 1].nx {
                    primal = primal.max((d.val.f[i] - self.w[k + 1][i]).abs());
                    sum_mult += self.lam[k + 1][i].abs();
                    cnt_mult += 1;
                }
            }
            for i in 0..ng {
                let g = d.val.g[i];
                if self.lo[k][i].is_finite() {
                    primal = primal.max((g - self.lo[k][i] - self.sl[k][i]).abs());
                    let c = self.sl[k][i] * self.zl[k][i];
                    cmu = cmu.max((c - mu).abs());
                    c0 = c0.max(c);
                    cmin = cmin.min(c);
                    sum_z += self.zl[k][i];
                    cnt_z += 1;
                }
                if self.hi[k][i].is_finite() {
                    primal = primal.max((self.hi[k][i] - g - self.su[k][i]).abs());
                    let c = self.su[k][i] * self.zu[k][i];
                    cmu = cmu.max((c - mu).abs());
                    c0 = c0.max(c);
                    cmin = cmin.min(c);
                    sum_z += self.zu[k][i];
                    cnt_z += 1;
                }
            }
        }
        let smax = 100.0;
        let sd = ((sum_mult + sum_z) / ((cnt_mult + cnt_z).max(1) as f64)).max(smax) / smax;
        let sc = (sum_z / (cnt_z.max(1) as f64)).max(smax) / smax;
        (dual, primal, cmu, c0, sd, sc, cmin)
    }

    /// Build the barrier-condensed stage QPs.
    fn condense(&mut self, mu: f64) {
        for k in 0..=self.nn {
            let StageDims { nx, nu, ng } = self.dims[k];
            let n = nx + nu;
            let d = &self.der[k];
            let hq = &mut self.hq[k];
            hq.copy_from_slice(&d.hess);
            let q = &mut self.q[k];
            q.copy_from_slice(&d.grad);
            for i in 0..ng {
                let g = d.val.g[i];
                let mut sig = 0.0;
                let mut eta = 0.0;
                if self.lo[k][i].is_finite() {
                    let s = self.sl[k][i];
                    let z = self.zl[k][i];
                    let r = g - self.lo[k][i] - s;
                    sig += z / s;
                    eta += -mu / s + (z / s) * r;
                }
                if self.hi[k][i].is_finite() {
                    let s = self.su[k][i];
                    let z = self.zu[k][i];
                    let r = self.hi[k][i] - g - s;
                    sig += z / s;
                    eta += mu / s - (z / s) * r;
                }
                if sig == 0.0 && eta == 0.0 {
                    continue;
                }
                let row = &d.gjac[i * n..(i + 1) * n];
                for a in 0..n {
                    let ja = row[a];
                    if ja == 0.0 {
                        continue;
                    }
                    q[a] += ja * eta;
                    let sja = sig * ja;
                    for b in 0..n {
                        hq[a * n + b] += sja * row[b];
                    }
                }
            }
        }
    }

    /// Backward Riccati factorization with primal regularization `delta`.
    /// Returns false if a reduced input Hessian is not positive definite.
    fn factor(&mut self, delta: f64) -> bool {
        let nn = self.nn;
        for k in (0..=nn).rev() {
            let StageDims { nx, nu, .. } = self.dims[k];
            let n = nx + nu;
            let hq = &self.hq[k];
            // Qbar (nx×nx) into scratch_a, Sbar (nu×nx) into sbar, Rbar into rl.
            let qbar = &mut self.scratch_a[..nx * nx];
            for i in 0..nx {
                for j in 0..nx {
                    qbar[i * nx + j] = hq[i * n + j];
                }
                qbar[i * nx + i] += delta;
            }
            let sbar = &mut self.sbar[k];
            let rbar = &mut self.rl[k];
            for i in 0..nu {
                for j in 0..nx {
                    sbar[i * nx + j] = hq[(nx + i) * n + j];
                }
                for j in 0..nu {
                    rbar[i * nu + j] = hq[(nx + i) * n + nx + j];
                }
                rbar[i * nu + i] += delta;
            }
            if k < nn {
                let nx1 = self.dims[k + 1].nx;
                let p1 = &self.pm[k + 1];
                let fj = &self.der[k].fjac;
                // PF = P' · [A B]  (nx1 × n) in scratch_b, skipping zeros of F
                let pf = &mut self.scratch_b[..nx1 * n];
                pf.iter_mut().for_each(|v| *v = 0.0);
                for l in 0..nx1 {
                    let frow = &fj[l * n..(l + 1) * n];
                    for (j, &f) in frow.iter().enumerate() {
                        if f == 0.0 {
                            continue;
                        }
                        for i in 0..nx1 {
                            pf[i * n + j] += p1[i * nx1 + l] * f;
                        }
                    }
                }
                // H += Fᵀ·PF (lower triangle by rows), then scatter into Qbar/Sbar/Rbar
                let fpf = &mut self.scratch_c[..n * n];
                fpf.iter_mut().for_each(|v| *v = 0.0);
                for l in 0..nx1 {
                    let frow = &fj[l * n..(l + 1) * n];
                    let prow = &pf[l * n..(l + 1) * n];
                    for (i, &f) in frow.iter().enumerate() {
                        if f == 0.0 {
                            continue;
                        }
                        let dst = &mut fpf[i * n..i * n + i + 1];
                        for (d, &pv) in dst.iter_mut().zip(prow.iter()) {
                            *d += f * pv;
                        }
                    }
                }
                for i in 0..n {
                    for j in 0..=i {
                        let s = fpf[i * n + j];
                        if i < nx {
                            qbar[i * nx + j] += s;
                            if j != i {
                                qbar[j * nx + i] += s;
                            }
                        } else if j < nx {
                            sbar[(i - nx) * nx + j] += s;
                        } else {
                            rbar[(i - nx) * nu + (j - nx)] += s;
                            if j != i {
                                rbar[(j - nx) * nu + (i - nx)] += s;
                            }
                        }
                    }
                }
                // Sbar also needs entries with i < nx, j >= nx: these are the
                // transposes, already covered since Sbar(i-nx, j) for i>=nx, j<nx.
            }
            if nu > 0 && !cholesky(rbar, nu) {
                return false;
            }
            // K = -Rbar^{-1} Sbar (column by column)
            let kmat = &mut self.kmat[k];
            let col = &mut self.scratch_v[..nu];
            for j in 0..nx {
                for i in 0..nu {
                    col[i] = sbar[i * nx + j];
                }
                chol_solve(rbar, nu, col);
                for i in 0..nu {
                    kmat[i * nx + j] = -col[i];
                }
            }
            if k > 0 {
                let pm = &mut self.pm[k];
                for i in 0..nx {
                    for j in 0..=i {
                        let mut s = qbar[i * nx + j];
                        for l in 0..nu {
                            s += sbar[l * nx + i] * kmat[l * nx + j];
                        }
                        pm[i * nx + j] = s;
                        pm[j * nx + i] = s;
                    }
                }
                if !all_finite(pm) {
                    return false;
                }
            }
        }
        true
    }

    /// Backward pass for the right-hand side (after [`Self::factor`]) and
    /// forward pass: fills `dw` and `lam_plus`.
    fn solve_rhs(&mut self) {
        let nn = self.nn;
        for k in (0..=nn).rev() {
            let StageDims { nx, nu, .. } = self.dims[k];
            let n = nx + nu;
            let q = &self.q[k];
            let qbar = &mut self.scratch_v[..n];
            qbar.copy_from_slice(q);
            if k < nn {
                let nx1 = self.dims[k + 1].nx;
                let p1 = &self.pm[k + 1];
                let pv1 = &self.pv[k + 1];
                let f = &self.der[k].val.f;
                let tmp = &mut self.scratch_v2[..nx1];
                for i in 0..nx1 {
                    let mut s = pv1[i];
                    for l in 0..nx1 {
                        s += p1[i * nx1 + l] * (f[l] - self.w[k + 1][l]);
                    }
                    tmp[i] = s;
                }
                let fj = &self.der[k].fjac;
                for j in 0..n {
                    let mut s = 0.0;
                    for l in 0..nx1 {
                        s += fj[l * n + j] * tmp[l];
                    }
                    qbar[j] += s;
                }
            }
            let kv = &mut self.kv[k];
            for i in 0..nu {
                kv[i] = -qbar[nx + i];
            }
            if nu > 0 {
                chol_solve(&self.rl[k], nu, kv);
            }
            if k > 0 {
                let sbar = &self.sbar[k];
                let pv = &mut self.pv[k];
                for i in 0..nx {
                    let mut s = qbar[i];
                    for l in 0..nu {
                        s += sbar[l * nx + i] * kv[l];
                    }
                    pv[i] = s;
                }
            }
        }
        // forward
        let nx0 = self.dims[0].nx;
        for i in 0..nx0 {
            self.dw[0][i] = 0.0;
        }
        for k in 0..=nn {
            let StageDims { nx, nu, .. } = self.dims[k];
            let n = nx + nu;
            let (head, tail) = self.dw.split_at_mut(k + 1);
            let dwk = &mut head[k];
            for i in 0..nu {
                let mut s = self.kv[k][i];
                for j in 0..nx {
                    s += self.kmat[k][i * nx + j] * dwk[j];
                }
                dwk[nx + i] = s;
            }
            if k < nn {
                let nx1 = self.dims[k + 1].nx;
                let fj = &self.der[k].fjac;
                let f = &self.der[k].val.f;
                let dwn = &mut tail[0];
                for i in 0..nx1 {
                    let mut s = f[i] - self.w[k + 1][i];
                    for j in 0..n {
                        s += fj[i * n + j] * dwk[j];
                    }
                    dwn[i] = s;
                }
                let p1 = &self.pm[k + 1];
                let lp = &mut self.lam_plus[k + 1];
                for i in 0..nx1 {
                    let mut s = self.pv[k + 1][i];
                    for l in 0..nx1 {
                        s += p1[i * nx1 + l] * dwn[l];
                    }
                    lp[i] = s;
                }
            }
        }
    }

    /// Slack and bound-multiplier steps from the primal step.
    fn slack_steps(&mut self, mu: f64) {
        for k in 0..=self.nn {
            let StageDims { nx, nu, ng } = self.dims[k];
            let n = nx + nu;
            let d = &self.der[k];
            for i in 0..ng {
                let row = &d.gjac[i * n..(i + 1) * n];
                let mut jd = 0.0;
                for a in 0..n {
                    jd += row[a] * self.dw[k][a];
                }
                let g = d.val.g[i];
                if self.lo[k][i].is_finite() {
                    let s = self.sl[k][i];
                    let z = self.zl[k][i];
                    let ds = jd + (g - self.lo[k][i] - s);
                    self.dsl[k][i] = ds;
                    self.dzl[k][i] = mu / s - z - (z / s) * ds;
                }
                if self.hi[k][i].is_finite() {
                    let s = self.su[k][i];
                    let z = self.zu[k][i];
                    let ds = -jd + (self.hi[k][i] - g - s);
                    self.dsu[k][i] = ds;
                    self.dzu[k][i] = mu / s - z - (z / s) * ds;
                }
            }
        }
    }

    fn max_steps(&self, tau: f64) -> (f64, f64) {
        let mut ap = 1.0f64;
        let mut az = 1.0f64;
        for k in 0..=self.nn {
            for i in 0..self.dims[k].ng {
                if self.lo[k][i].is_finite() {
                    if self.dsl[k][i] < 0.0 {
                        ap = ap.min(-tau * self.sl[k][i] / self.dsl[k][i]);
                    }
                    if self.dzl[k][i] < 0.0 {
                        az = az.min(-tau * self.zl[k][i] / self.dzl[k][i]);
                    }
                }
                if self.hi[k][i].is_finite() {
                    if self.dsu[k][i] < 0.0 {
                        ap = ap.min(-tau * self.su[k][i] / self.dsu[k][i]);
                    }
                    if self.dzu[k][i] < 0.0 {
                        az = az.min(-tau * self.zu[k][i] / self.dzu[k][i]);
                    }
                }
            }
        }
        (ap, az)
    }

    fn set_trial<P: OcpProblem>(&mut self, prob: &P, alpha: f64) -> bool {
        for k in 0..=self.nn {
            let n = self.w[k].len();
            for j in 0..n {
                self.wt[k][j] = self.w[k][j] + alpha * self.dw[k][j];
            }
            for i in 0..self.dims[k].ng {
                self.slt[k][i] = self.sl[k][i] + alpha * self.dsl[k][i];
                self.sut[k][i] = self.su[k][i] + alpha * self.dsu[k][i];
            }
            if prob.eval_values(k, &self.wt[k], &mut self.valt[k]).is_err() {
                return false;
            }
            self.valt[k].cost *= self.obj_scale;
            let v = &self.valt[k];
            if !v.cost.is_finite() || !all_finite(&v.f) || !all_finite(&v.g) {
                return false;
            }
        }
        true
    }

    fn accept_trial(&mut self, alpha: f64, alpha_z: f64, mu: f64) {
        let kappa_sigma = 1e10;
        for k in 0..=self.nn {
            std::mem::swap(&mut self.w[k], &mut self.wt[k]);
            std::mem::swap(&mut self.sl[k], &mut self.slt[k]);
            std::mem::swap(&mut self.su[k], &mut self.sut[k]);
            for i in 0..self.lam[k].len() {
                if k >= 1 {
                    self.lam[k][i] += alpha * (self.lam_plus[k][i] - self.lam[k][i]);
                }
            }
            for i in 0..self.dims[k].ng {
                if self.lo[k][i].is_finite() {
                    let z = self.zl[k][i] + alpha_z * self.dzl[k][i];
                    let s = self.sl[k][i];
                    self.zl[k][i] = z.clamp(mu / (kappa_sigma * s), kappa_sigma * mu / s);
                }
                if self.hi[k][i].is_finite() {
                    let z = self.zu[k][i] + alpha_z * self.dzu[k][i];
                    let s = self.su[k][i];
                    self.zu[k][i] = z.clamp(mu / (kappa_sigma * s), kappa_sigma * mu / s);
                }
            }
        }
    }

    /// Solve from `start` (`start.w` must hold every stage's variables; the
    /// state part of stage 0 is replaced by the problem's initial state).
    pub fn solve<P: OcpProblem>(
        &mut self,
        prob: &P,
        opts: &Options,
        start: &WarmStart,
    ) -> SolveResult {
        let t0 = Instant::now();
        let nn = self.nn;
        let warm = start.z_lo.is_some() && start.z_hi.is_some();
        let mut mu = if warm {
            start.mu.unwrap_or(1e-3)
        } else {
            start.mu.unwrap_or(opts.mu_init)
        };
        for k in 0..=nn {
            let n = self.w[k].len();
            if start.w.len() > k && start.w[k].len() == n {
                self.w[k].copy_from_slice(&start.w[k]);
            } else {
                self.w[k].iter_mut().for_each(|v| *v = 0.0);
            }
            let (lo, hi) = (&mut self.lo[k], &mut self.hi[k]);
            prob.bounds(k, lo, hi);
            match &start.lam {
                Some(l) if l.len() > k && l[k].len() == self.lam[k].len() => {
                    self.lam[k].copy_from_slice(&l[k])
                }
                _ => self.lam[k].iter_mut().for_each(|v| *v = 0.0),
            }
        }
        let nx0 = self.dims[0].nx;
        prob.initial_state(&mut self.w[0][..nx0]);
        // initial values
        let mut ok = true;
        for k in 0..=nn {
            if prob
                .eval_values(k, &self.w[k], &mut self.der[k].val)
                .is_err()
            {
                ok = false;
            }
        }
        if !ok {
            return self.finish(prob, Status::NumericalFailure, 0, mu, t0, false);
        }
        // gradient-based objective scaling (as IPOPT): max |∇f| ≤ 100
        self.obj_scale = 1.0;
        let mut gmax = 0.0f64;
        for k in 0..=nn {
            let nx1 = if k < nn { self.dims[k + 1].nx } else { 0 };
            let zeros_l = vec![0.0; nx1];
            let zeros_g = vec![0.0; self.dims[k].ng];
            if prob
                .eval_derivs(k, &self.w[k], &zeros_l, &zeros_g, &mut self.der[k])
                .is_err()
            {
                return self.finish(prob, Status::NumericalFailure, 0, mu, t0, false);
            }
            let j0 = if k == 0 { self.dims[0].nx } else { 0 };
            for &g in &self.der[k].grad[j0..] {
                gmax = gmax.max(g.abs());
            }
        }
        if gmax.is_finite() && gmax > 100.0 {
            self.obj_scale = 100.0 / gmax;
        }
        let sc = self.obj_scale;
        for k in 0..=nn {
            self.lam[k].iter_mut().for_each(|v| *v *= sc);
        }
        let push = if warm {
            opts.bound_push.min(1e-3)
        } else {
            opts.bound_push
        };
        for k in 0..=nn {
            for i in 0..self.dims[k].ng {
                let g = self.der[k].val.g[i];
                let (lo, hi) = (self.lo[k][i], self.hi[k][i]);
                let range = hi - lo;
                let push = if range.is_finite() {
                    push.min(0.5 * range).max(1e-8)
                } else {
                    push
                };
                self.sl[k][i] = if lo.is_finite() {
                    (g - lo).max(push)
                } else {
                    1.0
                };
                self.su[k][i] = if hi.is_finite() {
                    (hi - g).max(push)
                } else {
                    1.0
                };
                let zl0 = start
                    .z_lo
                    .as_ref()
                    .and_then(|z| z.get(k))
                    .and_then(|z| z.get(i))
                    .copied();
                let zu0 = start
                    .z_hi
                    .as_ref()
                    .and_then(|z| z.get(k))
                    .and_then(|z| z.get(i))
                    .copied();
                self.zl[k][i] = if lo.is_finite() {
                    match zl0 {
                        Some(z) if warm => (z * sc).max(mu / self.sl[k][i] * 1e-2).max(1e-12),
                        _ => mu / self.sl[k][i],
                    }
                } else {
                    0.0
                };
                self.zu[k][i] = if hi.is_finite() {
                    match zu0 {
                        Some(z) if warm => (z * sc).max(mu / self.su[k][i] * 1e-2).max(1e-12),
                        _ => mu / self.su[k][i],
                    }
                } else {
                    0.0
                };
                self.dsl[k][i] = 0.0;
                self.dsu[k][i] = 0.0;
                self.dzl[k][i] = 0.0;
                self.dzu[k][i] = 0.0;
            }
        }
        let mut filter = Filter {
            entries: Vec::new(),
        };
        let mut delta_last = 0.0f64;
        let mut acceptable_count = 0usize;
        let mut best_viol = f64::INFINITY;
        let mut stall = 0usize;
        let mut ls_fail = 0usize;
        let mut iter = 0usize;
        let mut theta_max = f64::INFINITY;
        let mut theta_min = 0.0;
        let status;
        loop {
            if !self.eval_all_derivs(prob) {
                status = Status::NumericalFailure;
                break;
            }
            let (dual, primal, cmu, c0, sd, sc, cmin) = self.errors(mu);
            let (theta, cost_now, lnsum_now, viol) = self.theta_phi(false);
            if iter == 0 {
                theta_max = 1e4 * theta.max(1.0);
                theta_min = 1e-4 * theta.max(1.0);
            }
            if viol < best_viol * 0.99 {
                best_viol = viol;
                stall = 0;
            } else {
                stall += 1;
            }
            if viol <= best_viol {
                for k in 0..=nn {
                    self.best_w[k].copy_from_slice(&self.w[k]);
                }
            }
            let e0 = (dual / sd).max(primal).max(c0 / sc);
            if std::env::var_os("ECODRIVE_TRACE").is_some() {
                eprintln!("TRACE it {iter} mu {mu:.1e} sc {:.1e} obj {cost_now:.6e} theta {theta:.2e} dual {dual:.2e} primal {primal:.2e} c0 {c0:.2e} viol {viol:.2e} sd {sd:.1e} dl {delta_last:.1e}", self.obj_scale);
            }
            if e0 <= opts.tol && primal <= opts.constr_viol_tol.max(opts.tol) {
                status = Status::Optimal;
                break;
            }
            if e0 <= opts.acceptable_tol {
                acceptable_count += 1;
                if acceptable_count >= opts.acceptable_iter {
                    status = Status::Acceptable;
                    break;
                }
            } else {
                acceptable_count = 0;
            }
            if iter >= opts.max_iter {
                status = if e0 <= opts.acceptable_tol {
                    Status::Acceptable
                } else {
                    Status::MaxIterations
                };
                break;
            }
            if t0.elapsed().as_secs_f64() > opts.max_time_s {
                status = if e0 <= opts.acceptable_tol {
                    Status::Acceptable
                } else {
                    Status::MaxTime
                };
                break;
            }
            if stall > 50 && viol > 1e-4 && iter > 100 {
                status = Status::Infeasible;
                break;
            }
            // barrier update (monotone)
            let mut emu = (dual / sd).max(primal).max(cmu / sc);
            let mut changed = false;
            for _ in 0..8 {
                if emu > 10.0 * mu || mu <= opts.mu_min {
                    break;
                }
                let new_mu = (opts.tol / 10.0)
                    .max(opts.mu_min)
                    .max((0.2 * mu).min(mu.powf(1.5)));
                if new_mu >= mu {
                    break;
                }
                mu = new_mu;
                changed = true;
                let cmu2 = if cmin.is_finite() {
                    (c0 - mu).max(mu - cmin)
                } else {
                    0.0
                };
                emu = (dual / sd).max(primal).max(cmu2 / sc);
            }
            if changed {
                filter.entries.clear();
            }
            // Newton step with inertia correction
            self.condense(mu);
            let mut delta = 0.0;
            let mut factored = self.factor(0.0);
            if !factored {
                delta = if delta_last == 0.0 {
                    1e-4
                } else {
                    (delta_last / 3.0).max(1e-20)
                };
                loop {
                    factored = self.factor(delta);
                    if factored || delta > 1e40 {
                        break;
                    }
                    delta *= if delta_last == 0.0 { 100.0 } else { 8.0 };
                }
                delta_last = delta;
            }
            if !factored {
                status = Status::NumericalFailure;
                break;
            }
            self.solve_rhs();
            self.slack_steps(mu);
            let tau = (1.0 - mu).max(0.99);
            let (amax, az) = self.max_steps(tau);
            // directional derivative of phi
            let mut gphi = 0.0;
            for k in 0..=nn {
                let n = self.w[k].len();
                for j in 0..n {
                    gphi += self.der[k].grad[j] * self.dw[k][j];
                }
                for i in 0..self.dims[k].ng {
                    if self.lo[k][i].is_finite() {
                        gphi -= mu * self.dsl[k][i] / self.sl[k][i];
                    }
                    if self.hi[k][i].is_finite() {
                        gphi -= mu * self.dsu[k][i] / self.su[k][i];
                    }
                }
            }
            let phi_now = cost_now - mu * lnsum_now;
            let mut alpha = amax;
            let mut accepted = false;
            let mut best_alpha = None;
            let mut best_theta = f64::INFINITY;
            for _ in 0..30 {
                if self.set_trial(prob, alpha) {
                    let (tt, ct, lt, _) = self.theta_phi(true);
                    let pt = ct - mu * lt;
                    if tt < best_theta {
                        best_theta = tt;
                        best_alpha = Some(alpha);
                    }
                    if tt <= theta_max {
                        let switching = gphi < 0.0
                            && alpha * (-gphi).powf(2.3) > theta.powf(1.1)
                            && theta <= theta_min;
                        if switching {
                            if pt - 10.0 * f64::EPSILON * phi_now.abs()
                                <= phi_now + 1e-4 * alpha * gphi
                            {
                                accepted = true;
                            }
                        } else if (tt <= (1.0 - 1e-5) * theta || pt <= phi_now - 1e-8 * theta)
                            && filter.acceptable(tt, pt)
                        {
                            accepted = true;
                            filter.add((1.0 - 1e-5) * theta, phi_now - 1e-8 * theta);
                        }
                        // Numerically tiny changes: accept.
                        if !accepted
                            && theta < 1e-12
                            && (pt - phi_now).abs() <= 1e-14 * phi_now.abs().max(1.0)
                        {
                            accepted = true;
                        }
                    }
                }
                if accepted {
                    break;
                }
                alpha *= 0.5;
                if alpha < 1e-12 {
                    break;
                }
            }
            if !accepted {
                ls_fail += 1;
                if ls_fail > 5 {
                    status = if best_viol > 1e-6 {
                        Status::Infeasible
                    } else {
                        Status::NumericalFailure
                    };
                    break;
                }
                match best_alpha {
                    Some(a) => {
                        self.set_trial(prob, a);
                        alpha = a;
                        filter.entries.clear();
                    }
                    None => {
                        status = Status::NumericalFailure;
                        break;
                    }
                }
            } else {
                ls_fail = 0;
            }
            if std::env::var_os("ECODRIVE_TRACE").is_some() {
                eprintln!(
                    "TRACE   alpha {alpha:.2e} amax {amax:.2e} az {az:.2e} delta {delta:.1e}"
                );
            }
            self.accept_trial(alpha, az, mu);
            iter += 1;
        }
        let use_best = status == Status::Infeasible;
        self.finish(prob, status, iter, mu, t0, use_best)
    }

    fn finish<P: OcpProblem>(
        &mut self,
        prob: &P,
        status: Status,
        iter: usize,
        mu: f64,
        t0: Instant,
        use_best: bool,
    ) -> SolveResult {
        let w = if use_best {
            self.best_w.clone()
        } else {
            self.w.clone()
        };
        let (dual, primal, _, c0, _, _, _) = self.errors(mu);
        let mut objective = 0.0;
        for (k, wk) in w.iter().enumerate() {
            objective += match prob.eval_values(k, wk, &mut self.valt[k]) {
                Ok(()) => self.valt[k].cost,
                Err(_) => f64::NAN,
            };
        }
        SolveResult {
            status,
            iterations: iter,
            objective,
            primal_inf: primal,
            dual_inf: dual,
            compl: c0,
            mu,
            w,
            lam: scale_all(&self.lam, 1.0 / self.obj_scale),
            z_lo: scale_all(&self.zl, 1.0 / self.obj_scale),
            z_hi: scale_all(&self.zu, 1.0 / self.obj_scale),
            solve_time_s: t0.elapsed().as_secs_f64(),
        }
    }
}

fn scale_all(v: &[Vec<f64>], s: f64) -> Vec<Vec<f64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x * s).collect())
        .collect()
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}
