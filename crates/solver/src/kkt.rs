//! The Newton step: barrier condensation of the slacks and multipliers
//! into stage QPs, the Riccati factorization with inertia correction, and
//! the right-hand-side passes.
//!
//! Slacks and multipliers are eliminated stage-locally (`Σ = z/s` enters
//! the stage Hessian as `JᵀΣJ`, the residuals enter the gradient), so each
//! Newton step is an equality-constrained stage-wise QP solved by a Riccati
//! recursion. With `x_0` fixed, the KKT matrix has the correct inertia iff
//! every reduced input Hessian `R_k + B_kᵀP_{k+1}B_k` is positive definite.
//! Stages of a common shape run the fixed-size kernels of `fixed.rs`, the
//! others the generic code here; both give bitwise the same numbers.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use crate::dense::{axpy, back_subst, cholesky, forward_subst};
use crate::fixed::{factor_stage, rhs_back_stage, rhs_fwd_stage, with_fixed};
use crate::residuals::all_finite;
use crate::settings::InertiaOptions;
use crate::workspace::Solver;

impl Solver {
    /// Build the barrier-condensed stage QPs at barrier parameter `mu`.
    pub(crate) fn condense(&mut self, mu: f64) {
        let sc = self.obj_scale;
        for s in self.st.iter_mut() {
            for (h, &v) in s.kkt.hq.iter_mut().zip(&s.eval.der.hess) {
                *h = v * sc;
            }
            s.kkt.q.copy_from_slice(&s.eval.der.grad);
            s.rows.sig.iter_mut().for_each(|v| *v = 0.0);
            s.rows.eta.iter_mut().for_each(|v| *v = 0.0);
            let m = s.it.z.len();
            let (rows, sg, sl, zz, hv, sgv, musv) = (
                &s.sides.row[..m],
                &s.sides.sign[..m],
                &s.it.s[..m],
                &s.it.z[..m],
                &s.sides.h[..m],
                &mut s.sides.sig[..m],
                &mut s.sides.mus[..m],
            );
            let (rsig, reta) = (&mut s.rows.sig[..], &mut s.rows.eta[..]);
            for j in 0..m {
                let i = rows[j];
                let (sj, zj) = (sl[j], zz[j]);
                let sig = zj / sj;
                let mus = mu / sj;
                sgv[j] = sig;
                musv[j] = mus;
                rsig[i] += sig;
                reta[i] += sg[j] * (-mus + sig * (hv[j] - sj));
            }
            // Jᵀη and JᵀΣJ per output entry, rows ascending. Terms with
            // J_a = 0 and rows without sides (Σ = η = 0) add exact zeros
            // (J, Σ, η finite), so they are not branched around.
            let gj = &s.eval.der.gjac;
            let (rsig, reta) = (&s.rows.sig, &s.rows.eta);
            for (a, qa) in s.kkt.q.iter_mut().enumerate() {
                let (lo, hi) = (
                    s.sides.sp.c_ptr[a] as usize,
                    s.sides.sp.c_ptr[a + 1] as usize,
                );
                let mut acc = *qa;
                for &(g, i) in &s.sides.sp.c_ent[lo..hi] {
                    acc += gj[g as usize] * reta[i as usize];
                }
                *qa = acc;
            }
            for &(flat, lo, hi) in &s.sides.sp.h_grp {
                let hv = &mut s.kkt.hq[flat as usize];
                let mut acc = *hv;
                for &(ga, gb, i) in &s.sides.sp.h_ent[lo as usize..hi as usize] {
                    acc += (rsig[i as usize] * gj[ga as usize]) * gj[gb as usize];
                }
                *hv = acc;
            }
        }
    }

    /// Factor the condensed KKT system, adding the smallest primal
    /// regularization `δ_w·I` of IPOPT's schedule that makes it positive
    /// definite: none if possible; else from `first_hessian_perturbation`
    /// (no earlier correction, `delta_last = 0`) or `delta_last /
    /// perturb_dec_divisor`, growing by `perturb_inc_fact_first` or
    /// `perturb_inc_fact` up to `max_hessian_perturbation`. Returns the
    /// δ_w used (updating `delta_last` when a correction ran), or `None` if
    /// no δ_w worked.
    pub(crate) fn factor_with_inertia_correction(
        &mut self,
        o: &InertiaOptions,
        delta_last: &mut f64,
    ) -> Option<f64> {
        if self.factor(0.0) {
            return Some(0.0);
        }
        let first = *delta_last == 0.0;
        let mut delta = if first {
            o.first_hessian_perturbation
        } else {
            (*delta_last / o.perturb_dec_divisor).max(o.min_hessian_perturbation)
        };
        let factored = loop {
            if self.factor(delta) {
                break true;
            }
            if delta > o.max_hessian_perturbation {
                break false;
            }
            delta *= if first {
                o.perturb_inc_fact_first
            } else {
                o.perturb_inc_fact
            };
        };
        *delta_last = delta;
        factored.then_some(delta)
    }

    /// Backward Riccati factorization with primal regularization `delta`.
    /// Returns false if a reduced input Hessian is not positive definite.
    ///
    /// Per stage: `Rbar = R + BᵀPB = L·Lᵀ`, `Y = L⁻¹·(S + BᵀPA)` (kept in
    /// `sbar`), `P_k = Q + AᵀPA − YᵀY`.
    fn factor(&mut self, delta: f64) -> bool {
        let nn = self.nn;
        for k in (0..=nn).rev() {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            let (nx, nu, n) = (s.nx, s.nu, s.n);
            if k == nn || s.nx1 == nx {
                let next = if k < nn {
                    Some((&tail[0].kkt.pm[..], &s.eval.der.fjac[..]))
                } else {
                    None
                };
                let pm = if k > 0 { Some(&mut s.kkt.pm[..]) } else { None };
                let fast = with_fixed!(
                    nx,
                    nu,
                    factor_stage(&s.kkt.hq, delta, next, &mut s.kkt.rl, &mut s.kkt.sbar, pm),
                    None
                );
                match fast {
                    Some(true) => continue,
                    Some(false) => return false,
                    None => {}
                }
            }
            // H = condensed stage Hessian + δI (+ FᵀPF) in scratch_c (n × n)
            let h = &mut self.scratch.c[..n * n];
            h.copy_from_slice(&s.kkt.hq);
            for i in 0..n {
                h[i * n + i] += delta;
            }
            if k < nn {
                let nx1 = s.nx1;
                let p1 = &tail[0].kkt.pm[..nx1 * nx1];
                let fj = &s.eval.der.fjac[..nx1 * n];
                let pf = &mut self.scratch.b[..nx1 * n];
                pf.iter_mut().for_each(|v| *v = 0.0);
                for i in 0..nx1 {
                    let dst = &mut pf[i * n..(i + 1) * n];
                    for l in 0..nx1 {
                        let pil = p1[i * nx1 + l];
                        if pil != 0.0 {
                            axpy(pil, &fj[l * n..(l + 1) * n], dst);
                        }
                    }
                }
                for l in 0..nx1 {
                    let prow = &pf[l * n..(l + 1) * n];
                    for i in 0..n {
                        let f = fj[l * n + i];
                        if f != 0.0 {
                            axpy(f, prow, &mut h[i * n..(i + 1) * n]);
                        }
                    }
                }
            }
            let rbar = &mut s.kkt.rl[..nu * nu];
            let y = &mut s.kkt.sbar[..nu * nx];
            for i in 0..nu {
                rbar[i * nu..(i + 1) * nu].copy_from_slice(&h[(nx + i) * n + nx..(nx + i + 1) * n]);
                y[i * nx..(i + 1) * nx].copy_from_slice(&h[(nx + i) * n..(nx + i) * n + nx]);
            }
            if nu > 0 && !cholesky(rbar, nu) {
                return false;
            }
            // Y = L⁻¹·Sbar, row-oriented forward substitution
            for i in 0..nu {
                let d = rbar[i * nu + i];
                for l in 0..i {
                    let c = rbar[i * nu + l];
                    if c != 0.0 {
                        let (a, b) = y.split_at_mut(i * nx);
                        axpy(-c, &a[l * nx..(l + 1) * nx], &mut b[..nx]);
                    }
                }
                for v in &mut y[i * nx..(i + 1) * nx] {
                    *v /= d;
                }
            }
            if k > 0 {
                let pm = &mut s.kkt.pm[..nx * nx];
                for i in 0..nx {
                    pm[i * nx..(i + 1) * nx].copy_from_slice(&h[i * n..i * n + nx]);
                }
                for l in 0..nu {
                    let yl = &y[l * nx..(l + 1) * nx];
                    for i in 0..nx {
                        let a = yl[i];
                        if a != 0.0 {
                            axpy(-a, yl, &mut pm[i * nx..(i + 1) * nx]);
                        }
                    }
                }
                if !all_finite(pm) {
                    return false;
                }
            }
        }
        true
    }

    /// Right-hand-side backward pass and forward pass: fills the steps `dw`
    /// and the new dynamics multipliers `lam_plus`.
    pub(crate) fn solve_rhs(&mut self) {
        let nn = self.nn;
        for k in (0..=nn).rev() {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            let (nx, nu, n) = (s.nx, s.nu, s.n);
            if k == nn || s.nx1 == nx {
                let next = if k < nn {
                    let t = &tail[0];
                    Some((
                        &t.kkt.pm[..],
                        &t.kkt.pv[..],
                        &s.eval.der.val.f[..],
                        &t.it.w[..],
                        &s.eval.der.fjac[..],
                    ))
                } else {
                    None
                };
                let pv = if k > 0 { Some(&mut s.kkt.pv[..]) } else { None };
                let done = with_fixed!(
                    nx,
                    nu,
                    rhs_back_stage(&s.kkt.q, next, &s.kkt.rl, &s.kkt.sbar, &mut s.kkt.kv, pv),
                    None
                );
                if done.is_some() {
                    continue;
                }
            }
            let qbar = &mut self.scratch.v[..n];
            qbar.copy_from_slice(&s.kkt.q);
            if k < nn {
                let nx1 = s.nx1;
                let nxt = &tail[0];
                let f = &s.eval.der.val.f;
                let tmp = &mut self.scratch.v2[..nx1];
                for i in 0..nx1 {
                    let mut v = nxt.kkt.pv[i];
                    for l in 0..nx1 {
                        v += nxt.kkt.pm[i * nx1 + l] * (f[l] - nxt.it.w[l]);
                    }
                    tmp[i] = v;
                }
                let fj = &s.eval.der.fjac;
                for l in 0..nx1 {
                    axpy(tmp[l], &fj[l * n..(l + 1) * n], qbar);
                }
            }
            // kv = L⁻¹·rbar (the forward pass finishes du = −L⁻ᵀ(Y·dx + kv))
            s.kkt.kv[..nu].copy_from_slice(&qbar[nx..n]);
            if nu > 0 {
                forward_subst(&s.kkt.rl, nu, &mut s.kkt.kv);
            }
            if k > 0 {
                s.kkt.pv[..nx].copy_from_slice(&qbar[..nx]);
                for l in 0..nu {
                    axpy(
                        -s.kkt.kv[l],
                        &s.kkt.sbar[l * nx..(l + 1) * nx],
                        &mut s.kkt.pv[..nx],
                    );
                }
            }
        }
        let nx0 = self.st[0].nx;
        self.st[0].step.dw[..nx0].iter_mut().for_each(|v| *v = 0.0);
        for k in 0..=nn {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            let (nx, nu, n) = (s.nx, s.nu, s.n);
            if k == nn || s.nx1 == nx {
                let nxt = &mut tail[..];
                let (next, dx1, lam1): (_, &mut [f64], &mut [f64]) = match nxt.first_mut() {
                    Some(t) => (
                        Some((
                            &s.eval.der.val.f[..],
                            &t.it.w[..],
                            &s.eval.der.fjac[..],
                            &t.kkt.pm[..],
                            &t.kkt.pv[..],
                        )),
                        &mut t.step.dw[..],
                        &mut t.step.lam_plus[..],
                    ),
                    None => (None, &mut [], &mut []),
                };
                let done = with_fixed!(
                    nx,
                    nu,
                    rhs_fwd_stage(
                        &mut s.step.dw,
                        &s.kkt.rl,
                        &s.kkt.sbar,
                        &s.kkt.kv,
                        next,
                        dx1,
                        lam1
                    ),
                    None
                );
                if done.is_some() {
                    continue;
                }
            }
            {
                let (dx, du) = s.step.dw.split_at_mut(nx);
                for i in 0..nu {
                    let mut v = s.kkt.kv[i];
                    for (yv, xv) in s.kkt.sbar[i * nx..(i + 1) * nx].iter().zip(dx.iter()) {
                        v += yv * xv;
                    }
                    du[i] = -v;
                }
                if nu > 0 {
                    back_subst(&s.kkt.rl, nu, du);
                }
            }
            if k < nn {
                let nxt = &mut tail[0];
                let nx1 = s.nx1;
                for i in 0..nx1 {
                    let mut v = s.eval.der.val.f[i] - nxt.it.w[i];
                    for (fv, dv) in s.eval.der.fjac[i * n..(i + 1) * n].iter().zip(&s.step.dw) {
                        v += fv * dv;
                    }
                    nxt.step.dw[i] = v;
                }
                for i in 0..nx1 {
                    let mut v = nxt.kkt.pv[i];
                    for (pv, dv) in nxt.kkt.pm[i * nx1..(i + 1) * nx1]
                        .iter()
                        .zip(&nxt.step.dw[..nx1])
                    {
                        v += pv * dv;
                    }
                    nxt.step.lam_plus[i] = v;
                }
            }
        }
    }

    /// Slack and multiplier steps from the primal step, and in the same
    /// pass the largest primal and dual step lengths (fraction to the
    /// boundary `tau`) and the directional derivative of the barrier
    /// objective `∇f·dw − μ·Σ ds/s` (returned as (α_max, α_z, gφ)).
    pub(crate) fn slack_steps(&mut self, tau: f64, mu: f64) -> (f64, f64, f64) {
        let mut ap = 1.0f64;
        let mut az = 1.0f64;
        let mut gphi = 0.0;
        for s in self.st.iter_mut() {
            let n = s.n;
            let (gj, dw) = (&s.eval.der.gjac, &s.step.dw[..n]);
            for (g, d) in s.eval.der.grad.iter().zip(dw) {
                gphi += g * d;
            }
            for &i in &s.sides.sp.rows {
                let i = i as usize;
                let mut jd = 0.0;
                for &c in &s.rows.cols[s.rows.ptr[i]..s.rows.ptr[i + 1]] {
                    jd += gj[i * n + c] * dw[c];
                }
                s.rows.jd[i] = jd;
            }
            let m = s.it.z.len();
            let (rows, sg, sl, zz, hv, sgv, musv, ds, dz) = (
                &s.sides.row[..m],
                &s.sides.sign[..m],
                &s.it.s[..m],
                &s.it.z[..m],
                &s.sides.h[..m],
                &s.sides.sig[..m],
                &s.sides.mus[..m],
                &mut s.step.ds[..m],
                &mut s.step.dz[..m],
            );
            let jd = &s.rows.jd;
            for j in 0..m {
                let d = sg[j] * jd[rows[j]] + (hv[j] - sl[j]);
                let e = musv[j] - zz[j] - sgv[j] * d;
                ds[j] = d;
                dz[j] = e;
                gphi -= mu * d / sl[j];
                if d < 0.0 {
                    ap = ap.min(-tau * sl[j] / d);
                }
                if e < 0.0 {
                    az = az.min(-tau * zz[j] / e);
                }
            }
        }
        (ap, az, gphi)
    }
}
