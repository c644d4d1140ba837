//! Evaluation and residuals: the problem's derivatives at the iterate, the
//! optimality errors (dual, primal, complementarity) and the filter's
//! measures θ (infeasibility) and φ (barrier objective).
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use crate::workspace::{Solver, Stage};
use crate::OcpProblem;

/// The errors at the current iterate (internal, scaled units).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Errors {
    /// Largest dual residual.
    pub dual: f64,
    /// Largest primal residual (dynamics, `h − s`).
    pub primal: f64,
    /// Largest complementarity product `s·z`.
    pub c0: f64,
    /// Smallest complementarity product (∞ without sides).
    pub cmin: f64,
    /// Scaling of the dual error (IPOPT's `s_d`).
    pub sd: f64,
    /// Scaling of the complementarity error (IPOPT's `s_c`).
    pub sc: f64,
}

impl Errors {
    /// The scaled optimality error `E_0` the tolerance is compared with.
    pub fn optimality(&self) -> f64 {
        (self.dual / self.sd)
            .max(self.primal)
            .max(self.c0 / self.sc)
    }

    /// The barrier problem's error `E_μ`.
    pub fn barrier(&self, mu: f64) -> f64 {
        let cmu = if self.cmin.is_finite() {
            (self.c0 - mu).max(mu - self.cmin)
        } else {
            0.0
        };
        (self.dual / self.sd).max(self.primal).max(cmu / self.sc)
    }
}

/// The filter's measures at a point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Measures {
    /// θ: ℓ1 norm of the dynamics and side residuals.
    pub theta: f64,
    /// Scaled cost.
    pub cost: f64,
    /// Σ ln s.
    pub ln_slack: f64,
    /// Largest true violation (dynamics, rows without slacks).
    pub violation: f64,
}

impl Measures {
    /// The barrier objective φ = cost − μ·Σ ln s.
    pub fn phi(&self, mu: f64) -> f64 {
        self.cost - mu * self.ln_slack
    }
}

impl Solver {
    /// Values, derivatives and the Lagrangian Hessian of every stage at the
    /// iterate (cost and gradient scaled by `sc`). Returns false if an
    /// evaluation failed or gave a non-finite number.
    pub(crate) fn eval_all_derivs<P: OcpProblem + ?Sized>(&mut self, prob: &P) -> bool {
        let inv = 1.0 / self.obj_scale;
        let sc = self.obj_scale;
        for k in 0..=self.nn {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            s.rows.nu.iter_mut().for_each(|v| *v = 0.0);
            let nu_g = &mut s.rows.nu[..];
            for ((&i, &sg), &z) in s.sides.row.iter().zip(&s.sides.sign).zip(&s.it.z) {
                nu_g[i] -= sg * z * inv;
            }
            let nx1 = s.nx1;
            if nx1 > 0 {
                for i in 0..nx1 {
                    self.scratch.lam[i] = tail[0].it.lam[i] * inv;
                }
            }
            if prob
                .eval_derivs(
                    k,
                    &s.it.w,
                    &self.scratch.lam[..nx1],
                    &s.rows.nu,
                    &mut s.eval.der,
                )
                .is_err()
            {
                return false;
            }
            let d = &mut s.eval.der;
            s.eval.cost_raw = d.val.cost;
            d.val.cost *= sc;
            if !d.val.cost.is_finite() {
                return false;
            }
            for v in d.grad.iter_mut() {
                *v *= sc;
            }
            // the Hessian is scaled by `sc` when it is copied in `condense`
            // (sc ∈ (0, 1], so finiteness does not change)
            if !all_finite(&d.grad)
                || !all_finite(&d.hess)
                || !all_finite(&d.fjac)
                || !all_finite(&d.gjac)
            {
                return false;
            }
        }
        true
    }

    /// The filter's measures at the current (`trial = false`) or the trial
    /// point.
    pub(crate) fn measures(&self, trial: bool) -> Measures {
        let mut theta = 0.0;
        let mut cost = 0.0;
        let mut lnsum = 0.0;
        let mut viol = 0.0f64;
        for k in 0..=self.nn {
            let s = &self.st[k];
            let (v, slack) = if trial {
                (&s.trial.val, &s.trial.s)
            } else {
                (&s.eval.der.val, &s.it.s)
            };
            cost += v.cost;
            if k < self.nn {
                let wn = if trial {
                    &self.st[k + 1].trial.w
                } else {
                    &self.st[k + 1].it.w
                };
                for i in 0..s.nx1 {
                    let c = (v.f[i] - wn[i]).abs();
                    theta += c;
                    viol = viol.max(c);
                }
            }
            let m = slack.len();
            let sd = &s.sides;
            let (sg, rows, bd, hv) = (&sd.sign[..m], &sd.row[..m], &sd.bound[..m], &sd.h[..m]);
            // Σ ln s as the logarithm of products of 8 (one ln per 8
            // slacks), term by term where a product leaves the normal range
            let mut prod = 1.0f64;
            for j in 0..m {
                let h = if trial {
                    sg[j] * (v.g[rows[j]] - bd[j])
                } else {
                    hv[j]
                };
                theta += (h - slack[j]).abs();
                prod *= slack[j];
                if j % 8 == 7 {
                    lnsum += if prod.is_normal() {
                        prod.ln()
                    } else {
                        slack[j - 7..=j].iter().map(|x| x.ln()).sum()
                    };
                    prod = 1.0;
                }
                viol = viol.max(-h);
            }
            let rem = m % 8;
            lnsum += if prod.is_normal() {
                prod.ln()
            } else {
                slack[m - rem..].iter().map(|x| x.ln()).sum()
            };
        }
        Measures {
            theta,
            cost,
            ln_slack: lnsum,
            violation: viol,
        }
    }

    /// The errors at the current iterate; also sets every side's
    /// `h = σ(g − b)`.
    pub(crate) fn errors(&mut self, s_max: f64) -> Errors {
        let mut dual = 0.0f64;
        let mut primal = 0.0f64;
        let mut c0 = 0.0f64;
        let mut cmin = f64::INFINITY;
        let mut sum_mult = 0.0;
        let mut cnt_mult = 0usize;
        let mut sum_z = 0.0;
        let mut cnt_z = 0usize;
        let r = &mut self.scratch.v;
        for k in 0..=self.nn {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            let (nx, n) = (s.nx, s.n);
            let r = &mut r[..n];
            stage_dual_residual(s, tail.first(), k == 0, r);
            let d = &s.eval.der;
            if k < self.nn {
                let ln = &tail[0].it.lam;
                for i in 0..s.nx1 {
                    primal = primal.max((d.val.f[i] - tail[0].it.w[i]).abs());
                    sum_mult += ln[i].abs();
                    cnt_mult += 1;
                }
            }
            let m = s.it.z.len();
            let sd = &mut s.sides;
            let (rows, sg, bd, sl, zz, hv) = (
                &sd.row[..m],
                &sd.sign[..m],
                &sd.bound[..m],
                &s.it.s[..m],
                &s.it.z[..m],
                &mut sd.h[..m],
            );
            let g = &d.val.g;
            for j in 0..m {
                let h = sg[j] * (g[rows[j]] - bd[j]);
                hv[j] = h;
                primal = primal.max((h - sl[j]).abs());
                let c = sl[j] * zz[j];
                c0 = c0.max(c);
                cmin = cmin.min(c);
                sum_z += zz[j];
            }
            cnt_z += m;
            let j0 = if k == 0 { nx } else { 0 };
            for &v in &r[j0..] {
                dual = dual.max(v.abs());
            }
        }
        let smax = s_max;
        let sd = ((sum_mult + sum_z) / ((cnt_mult + cnt_z).max(1) as f64)).max(smax) / smax;
        let sc = (sum_z / (cnt_z.max(1) as f64)).max(smax) / smax;
        Errors {
            dual,
            primal,
            c0,
            cmin,
            sd,
            sc,
        }
    }
}

/// The dual residual of stage `s` (`next`: the following stage, if any;
/// `first`: stage 0, whose state is fixed and has no `λ_0`):
/// `r = ∇l + Fᵀλ_{k+1} − λ_k − Jᵀ(σ z)` in internal (scaled) units.
fn stage_dual_residual(s: &mut Stage, next: Option<&Stage>, first: bool, r: &mut [f64]) {
    let (nx, n) = (s.nx, s.n);
    let d = &s.eval.der;
    r.copy_from_slice(&d.grad);
    if let Some(t) = next {
        for i in 0..s.nx1 {
            let l = t.it.lam[i];
            if l == 0.0 {
                continue;
            }
            for (rj, fj) in r.iter_mut().zip(&d.fjac[i * n..(i + 1) * n]) {
                *rj += fj * l;
            }
        }
    }
    if !first {
        for j in 0..nx {
            r[j] -= s.it.lam[j];
        }
    }
    // r += Jᵀ·(−σ z), per column in side order (lower side before the
    // upper side of a row; a missing side contributes an exact zero, and r
    // is never −0, so adding it changes nothing)
    let (mlo, mhi) = (&mut s.rows.m_lo[..], &mut s.rows.m_hi[..]);
    mlo.iter_mut().for_each(|v| *v = 0.0);
    mhi.iter_mut().for_each(|v| *v = 0.0);
    for ((&i, &sg), &z) in s.sides.row.iter().zip(&s.sides.sign).zip(&s.it.z) {
        if sg > 0.0 {
            mlo[i] = -sg * z;
        } else {
            mhi[i] = -sg * z;
        }
    }
    let (mlo, mhi) = (&s.rows.m_lo[..], &s.rows.m_hi[..]);
    let gj = &d.gjac;
    let sp = &s.sides.sp;
    for (c, rc) in r.iter_mut().enumerate() {
        let (a, b) = (sp.c_ptr[c] as usize, sp.c_ptr[c + 1] as usize);
        let mut acc = *rc;
        for &(g, i) in &sp.c_ent[a..b] {
            let (jg, i) = (gj[g as usize], i as usize);
            acc += jg * mlo[i];
            acc += jg * mhi[i];
        }
        *rc = acc;
    }
}

/// All entries finite: `x·0` is NaN exactly for ±∞ and NaN, so a
/// branch-free (vectorizable) sum of `x·0` decides it.
pub(crate) fn all_finite(v: &[f64]) -> bool {
    let mut acc = [0.0f64; 8];
    let mut it = v.chunks_exact(8);
    for c in &mut it {
        for (a, x) in acc.iter_mut().zip(c) {
            *a += x * 0.0;
        }
    }
    let mut t = acc.iter().sum::<f64>();
    for x in it.remainder() {
        t += x * 0.0;
    }
    t == 0.0
}
