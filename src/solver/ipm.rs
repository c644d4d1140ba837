//! The interior-point iteration with Riccati-based Newton steps.
//!
//! Every finite side of a row `lo ≤ g(w) ≤ hi` becomes a *side*
//! `h = σ·(g − b) ≥ 0` (σ = +1, b = lo for a lower side; σ = −1, b = hi for
//! an upper side) with a slack `s > 0` (`h − s = 0`, infeasible start
//! allowed) and a multiplier `z > 0`. Slacks and multipliers are eliminated
//! stage-locally (barrier condensation), so each Newton step is an
//! equality-constrained stage-wise QP solved by a Riccati recursion.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use super::dense::{axpy, back_subst, cholesky, forward_subst};
use super::fixed::{factor_stage, rhs_back_stage, rhs_fwd_stage, with_fixed};
use super::{OcpProblem, Options, SolveResult, StageDerivs, StageValues, Status, WarmStart};
use std::time::Instant;

#[derive(Debug, Clone)]
struct Stage {
    nx: usize,
    nu: usize,
    ng: usize,
    n: usize,
    nx1: usize,
    // rows
    lo: Vec<f64>,
    hi: Vec<f64>,
    row_ptr: Vec<usize>,
    row_cols: Vec<usize>,
    nu_g: Vec<f64>,
    row_sig: Vec<f64>,
    row_eta: Vec<f64>,
    // sides
    side_row: Vec<usize>,
    side_sign: Vec<f64>,
    side_bound: Vec<f64>,
    s: Vec<f64>,
    z: Vec<f64>,
    /// Sides whose multiplier the warm start did not give (a row that had
    /// no finite bound in the solve the warm start comes from).
    z_unknown: Vec<bool>,
    st: Vec<f64>,
    ds: Vec<f64>,
    dz: Vec<f64>,
    // per-side values at the current point: h = σ(g − b) (set by
    // `errors`), Σ = z/s and μ/s (set by `condense`, reused by
    // `slack_steps`)
    hv: Vec<f64>,
    sig: Vec<f64>,
    mus: Vec<f64>,
    // sparsity of the side rows, built by `build_structure` once the sides
    // are known (see there)
    sp: SideStructure,
    row_jd: Vec<f64>,
    row_mlo: Vec<f64>,
    row_mhi: Vec<f64>,
    // primal/dual
    w: Vec<f64>,
    wt: Vec<f64>,
    dw: Vec<f64>,
    lam: Vec<f64>,
    lam_plus: Vec<f64>,
    best_w: Vec<f64>,
    // evaluations
    der: StageDerivs,
    /// Unscaled cost of the last `eval_derivs` (at `w`).
    cost_raw: f64,
    valt: StageValues,
    // Riccati
    hq: Vec<f64>,
    q: Vec<f64>,
    pm: Vec<f64>,
    pv: Vec<f64>,
    rl: Vec<f64>,
    sbar: Vec<f64>,
    kv: Vec<f64>,
}

/// Column-oriented views of the constraint-Jacobian pattern (built once
/// per workspace). The sums of `errors` (`Jᵀz`) and `condense` (`JᵀΣJ`,
/// `Jᵀη`) are accumulated per output entry in a register, over the same
/// terms in the same order as the row-by-row scatter over the sides would
/// add them (rows ascending, the lower side before the upper, pattern
/// positions ascending): bitwise the same result without the chains of
/// dependent stores.
#[derive(Debug, Clone, Default)]
struct SideStructure {
    /// For column c, entries `c_ent[c_ptr[c]..c_ptr[c + 1]]` = (flat index
    /// into the Jacobian, row), rows ascending.
    c_ptr: Vec<u32>,
    c_ent: Vec<(u32, u32)>,
    /// `JᵀΣJ`: groups (flat Hessian index, start, end) into `h_ent` =
    /// (flat index of J_a, flat index of J_b, row).
    h_grp: Vec<(u32, u32, u32)>,
    h_ent: Vec<(u32, u32, u32)>,
    /// Rows with at least one side, ascending (set at the start of every
    /// solve).
    rows: Vec<u32>,
    /// `rows` fits the current side lists (unchanged since the last solve).
    rows_valid: bool,
}

/// Reusable workspace of the solver (all buffers allocated once per
/// problem shape; a solve does not allocate inside its iteration loop).
#[derive(Debug, Clone)]
pub struct Solver {
    nn: usize,
    st: Vec<Stage>,
    scratch_b: Vec<f64>,
    scratch_c: Vec<f64>,
    scratch_v: Vec<f64>,
    scratch_v2: Vec<f64>,
    lam_tmp: Vec<f64>,
    obj_scale: f64,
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

#[derive(Clone, Copy)]
struct Errors {
    dual: f64,
    primal: f64,
    c0: f64,
    cmin: f64,
    sd: f64,
    sc: f64,
}

impl Solver {
    /// Workspace for the shape of `prob`.
    pub fn new<P: OcpProblem>(prob: &P) -> Self {
        let nn = prob.horizon();
        let mut maxn = 0;
        let st: Vec<Stage> = (0..=nn)
            .map(|k| {
                let d = prob.dims(k);
                let nx1 = if k < nn { prob.dims(k + 1).nx } else { 0 };
                let n = d.nx + d.nu;
                maxn = maxn.max(n);
                let pattern = prob.jacobian_pattern(k);
                let mut row_ptr = vec![0];
                let mut row_cols = Vec::new();
                for i in 0..d.ng {
                    match &pattern {
                        Some(p) if p.len() == d.ng => {
                            row_cols.extend(p[i].iter().copied().filter(|&c| c < n))
                        }
                        _ => row_cols.extend(0..n),
                    }
                    row_ptr.push(row_cols.len());
                }
                let z = |m: usize| vec![0.0; m];
                Stage {
                    nx: d.nx,
                    nu: d.nu,
                    ng: d.ng,
                    n,
                    nx1,
                    lo: z(d.ng),
                    hi: z(d.ng),
                    row_ptr,
                    row_cols,
                    nu_g: z(d.ng),
                    row_sig: z(d.ng),
                    row_eta: z(d.ng),
                    side_row: Vec::with_capacity(2 * d.ng),
                    side_sign: Vec::with_capacity(2 * d.ng),
                    side_bound: Vec::with_capacity(2 * d.ng),
                    s: Vec::with_capacity(2 * d.ng),
                    z: Vec::with_capacity(2 * d.ng),
                    z_unknown: Vec::with_capacity(2 * d.ng),
                    st: Vec::with_capacity(2 * d.ng),
                    ds: Vec::with_capacity(2 * d.ng),
                    dz: Vec::with_capacity(2 * d.ng),
                    hv: Vec::with_capacity(2 * d.ng),
                    sig: Vec::with_capacity(2 * d.ng),
                    mus: Vec::with_capacity(2 * d.ng),
                    sp: SideStructure::default(),
                    row_jd: z(d.ng),
                    row_mlo: z(d.ng),
                    row_mhi: z(d.ng),
                    w: z(n),
                    wt: z(n),
                    dw: z(n),
                    lam: z(d.nx),
                    lam_plus: z(d.nx),
                    best_w: z(n),
                    der: StageDerivs {
                        val: StageValues {
                            cost: 0.0,
                            f: z(nx1),
                            g: z(d.ng),
                        },
                        grad: z(n),
                        fjac: z(nx1 * n),
                        gjac: z(d.ng * n),
                        hess: z(n * n),
                    },
                    cost_raw: 0.0,
                    valt: StageValues {
                        cost: 0.0,
                        f: z(nx1),
                        g: z(d.ng),
                    },
                    hq: z(n * n),
                    q: z(n),
                    pm: z(d.nx * d.nx),
                    pv: z(d.nx),
                    rl: z(d.nu * d.nu),
                    sbar: z(d.nu * d.nx),
                    kv: z(d.nu),
                }
            })
            .collect();
        let mut solver = Solver {
            nn,
            st,
            scratch_b: vec![0.0; maxn * maxn],
            scratch_c: vec![0.0; maxn * maxn],
            scratch_v: vec![0.0; maxn],
            scratch_v2: vec![0.0; maxn],
            lam_tmp: vec![0.0; maxn],
            obj_scale: 1.0,
        };
        solver.build_structure();
        solver
    }

    /// Whether this workspace fits the shape of `prob`.
    pub fn fits<P: OcpProblem>(&self, prob: &P) -> bool {
        prob.horizon() == self.nn
            && self.st.iter().enumerate().all(|(k, s)| {
                let d = prob.dims(k);
                d.nx == s.nx && d.nu == s.nu && d.ng == s.ng
            })
    }

    /// Build every stage's [`SideStructure`] from its Jacobian pattern.
    fn build_structure(&mut self) {
        for s in self.st.iter_mut() {
            let n = s.n;
            let sp = &mut s.sp;
            let cols = |i: usize| &s.row_cols[s.row_ptr[i]..s.row_ptr[i + 1]];
            // (column, flat J index, row) in row order, then stably by column
            let mut r: Vec<(usize, u32, u32)> = Vec::new();
            let mut h: Vec<(usize, u32, u32, u32)> = Vec::new();
            for i in 0..s.ng {
                for &a in cols(i) {
                    r.push((a, (i * n + a) as u32, i as u32));
                    for &b in cols(i) {
                        h.push((a * n + b, (i * n + a) as u32, (i * n + b) as u32, i as u32));
                    }
                }
            }
            r.sort_by_key(|e| e.0);
            sp.c_ptr.clear();
            sp.c_ent.clear();
            sp.c_ptr.push(0);
            let mut t = 0;
            for c in 0..n {
                while t < r.len() && r[t].0 == c {
                    sp.c_ent.push((r[t].1, r[t].2));
                    t += 1;
                }
                sp.c_ptr.push(sp.c_ent.len() as u32);
            }
            h.sort_by_key(|e| e.0);
            sp.h_grp.clear();
            sp.h_ent.clear();
            for (t, e) in h.iter().enumerate() {
                if t == 0 || h[t - 1].0 != e.0 {
                    sp.h_grp.push((e.0 as u32, t as u32, t as u32));
                }
                if let Some(g) = sp.h_grp.last_mut() {
                    g.2 = t as u32 + 1;
                }
                sp.h_ent.push((e.1, e.2, e.3));
            }
        }
    }

    fn eval_all_derivs<P: OcpProblem>(&mut self, prob: &P) -> bool {
        let inv = 1.0 / self.obj_scale;
        let sc = self.obj_scale;
        for k in 0..=self.nn {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            s.nu_g.iter_mut().for_each(|v| *v = 0.0);
            let nu_g = &mut s.nu_g[..];
            for ((&i, &sg), &z) in s.side_row.iter().zip(&s.side_sign).zip(&s.z) {
                nu_g[i] -= sg * z * inv;
            }
            let nx1 = s.nx1;
            if nx1 > 0 {
                for i in 0..nx1 {
                    self.lam_tmp[i] = tail[0].lam[i] * inv;
                }
            }
            if prob
                .eval_derivs(k, &s.w, &self.lam_tmp[..nx1], &s.nu_g, &mut s.der)
                .is_err()
            {
                return false;
            }
            let d = &mut s.der;
            s.cost_raw = d.val.cost;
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

    /// (θ = ℓ1 residual, cost, Σ ln s, max true violation) at the current
    /// or the trial point.
    fn theta_phi(&self, trial: bool) -> (f64, f64, f64, f64) {
        let mut theta = 0.0;
        let mut cost = 0.0;
        let mut lnsum = 0.0;
        let mut viol = 0.0f64;
        for k in 0..=self.nn {
            let s = &self.st[k];
            let (v, slack) = if trial {
                (&s.valt, &s.st)
            } else {
                (&s.der.val, &s.s)
            };
            cost += v.cost;
            if k < self.nn {
                let wn = if trial {
                    &self.st[k + 1].wt
                } else {
                    &self.st[k + 1].w
                };
                for i in 0..s.nx1 {
                    let c = (v.f[i] - wn[i]).abs();
                    theta += c;
                    viol = viol.max(c);
                }
            }
            let m = slack.len();
            let (sg, rows, bd, hv) = (
                &s.side_sign[..m],
                &s.side_row[..m],
                &s.side_bound[..m],
                &s.hv[..m],
            );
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
        (theta, cost, lnsum, viol)
    }

    fn errors(&mut self) -> Errors {
        let mut dual = 0.0f64;
        let mut primal = 0.0f64;
        let mut c0 = 0.0f64;
        let mut cmin = f64::INFINITY;
        let mut sum_mult = 0.0;
        let mut cnt_mult = 0usize;
        let mut sum_z = 0.0;
        let mut cnt_z = 0usize;
        let r = &mut self.scratch_v;
        for k in 0..=self.nn {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            let (nx, n) = (s.nx, s.n);
            let r = &mut r[..n];
            stage_dual_residual(s, tail.first(), k == 0, r);
            let d = &s.der;
            if k < self.nn {
                let ln = &tail[0].lam;
                for i in 0..s.nx1 {
                    primal = primal.max((d.val.f[i] - tail[0].w[i]).abs());
                    sum_mult += ln[i].abs();
                    cnt_mult += 1;
                }
            }
            let m = s.z.len();
            let (rows, sg, bd, sl, zz, hv) = (
                &s.side_row[..m],
                &s.side_sign[..m],
                &s.side_bound[..m],
                &s.s[..m],
                &s.z[..m],
                &mut s.hv[..m],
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
        let smax = 100.0;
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

    /// Multipliers of the sides a warm start did not know (`z_unknown`, a
    /// row that gained a finite bound since the solve the warm start comes
    /// from, such as a sign row of the fixed-pattern phase): `z = c̄/s`, with
    /// c̄ the average complementarity `s·z` of the known sides, so that the
    /// new side starts on the same level of the central path as the rest.
    /// The barrier centre μ/s of the new (smaller) μ is far below the force
    /// that holds a projected variable at its new bound: the first Newton
    /// steps then run back across it with step lengths of 0.1
    /// (docs/SOLVER.md §5).
    fn init_unknown_multipliers(&mut self) {
        let (mut sum, mut cnt) = (0.0, 0usize);
        for st in &self.st {
            for j in 0..st.z.len() {
                if !st.z_unknown[j] {
                    sum += st.s[j] * st.z[j];
                    cnt += 1;
                }
            }
        }
        if cnt == 0 {
            return;
        }
        let avg = sum / cnt as f64;
        if !avg.is_finite() {
            return;
        }
        for st in self.st.iter_mut() {
            for j in 0..st.z.len() {
                if st.z_unknown[j] {
                    st.z[j] = (avg / st.s[j]).max(st.z[j]);
                }
            }
        }
    }

    /// Build the barrier-condensed stage QPs.
    fn condense(&mut self, mu: f64) {
        let sc = self.obj_scale;
        for s in self.st.iter_mut() {
            for (h, &v) in s.hq.iter_mut().zip(&s.der.hess) {
                *h = v * sc;
            }
            s.q.copy_from_slice(&s.der.grad);
            s.row_sig.iter_mut().for_each(|v| *v = 0.0);
            s.row_eta.iter_mut().for_each(|v| *v = 0.0);
            let m = s.z.len();
            let (rows, sg, sl, zz, hv, sgv, musv) = (
                &s.side_row[..m],
                &s.side_sign[..m],
                &s.s[..m],
                &s.z[..m],
                &s.hv[..m],
                &mut s.sig[..m],
                &mut s.mus[..m],
            );
            let (rsig, reta) = (&mut s.row_sig[..], &mut s.row_eta[..]);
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
            let gj = &s.der.gjac;
            let (rsig, reta) = (&s.row_sig, &s.row_eta);
            for (a, qa) in s.q.iter_mut().enumerate() {
                let (lo, hi) = (s.sp.c_ptr[a] as usize, s.sp.c_ptr[a + 1] as usize);
                let mut acc = *qa;
                for &(g, i) in &s.sp.c_ent[lo..hi] {
                    acc += gj[g as usize] * reta[i as usize];
                }
                *qa = acc;
            }
            for &(flat, lo, hi) in &s.sp.h_grp {
                let hv = &mut s.hq[flat as usize];
                let mut acc = *hv;
                for &(ga, gb, i) in &s.sp.h_ent[lo as usize..hi as usize] {
                    acc += (rsig[i as usize] * gj[ga as usize]) * gj[gb as usize];
                }
                *hv = acc;
            }
        }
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
                    Some((&tail[0].pm[..], &s.der.fjac[..]))
                } else {
                    None
                };
                let pm = if k > 0 { Some(&mut s.pm[..]) } else { None };
                let fast = with_fixed!(
                    nx,
                    nu,
                    factor_stage(&s.hq, delta, next, &mut s.rl, &mut s.sbar, pm),
                    None
                );
                match fast {
                    Some(true) => continue,
                    Some(false) => return false,
                    None => {}
                }
            }
            // H = condensed stage Hessian + δI (+ FᵀPF) in scratch_c (n × n)
            let h = &mut self.scratch_c[..n * n];
            h.copy_from_slice(&s.hq);
            for i in 0..n {
                h[i * n + i] += delta;
            }
            if k < nn {
                let nx1 = s.nx1;
                let p1 = &tail[0].pm[..nx1 * nx1];
                let fj = &s.der.fjac[..nx1 * n];
                let pf = &mut self.scratch_b[..nx1 * n];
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
            let rbar = &mut s.rl[..nu * nu];
            let y = &mut s.sbar[..nu * nx];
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
                let pm = &mut s.pm[..nx * nx];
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

    /// Right-hand-side backward pass and forward pass: fills `dw`, `lam_plus`.
    fn solve_rhs(&mut self) {
        let nn = self.nn;
        for k in (0..=nn).rev() {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            let (nx, nu, n) = (s.nx, s.nu, s.n);
            if k == nn || s.nx1 == nx {
                let next = if k < nn {
                    let t = &tail[0];
                    Some((
                        &t.pm[..],
                        &t.pv[..],
                        &s.der.val.f[..],
                        &t.w[..],
                        &s.der.fjac[..],
                    ))
                } else {
                    None
                };
                let pv = if k > 0 { Some(&mut s.pv[..]) } else { None };
                let done = with_fixed!(
                    nx,
                    nu,
                    rhs_back_stage(&s.q, next, &s.rl, &s.sbar, &mut s.kv, pv),
                    None
                );
                if done.is_some() {
                    continue;
                }
            }
            let qbar = &mut self.scratch_v[..n];
            qbar.copy_from_slice(&s.q);
            if k < nn {
                let nx1 = s.nx1;
                let nxt = &tail[0];
                let f = &s.der.val.f;
                let tmp = &mut self.scratch_v2[..nx1];
                for i in 0..nx1 {
                    let mut v = nxt.pv[i];
                    for l in 0..nx1 {
                        v += nxt.pm[i * nx1 + l] * (f[l] - nxt.w[l]);
                    }
                    tmp[i] = v;
                }
                let fj = &s.der.fjac;
                for l in 0..nx1 {
                    axpy(tmp[l], &fj[l * n..(l + 1) * n], qbar);
                }
            }
            // kv = L⁻¹·rbar (the forward pass finishes du = −L⁻ᵀ(Y·dx + kv))
            s.kv[..nu].copy_from_slice(&qbar[nx..n]);
            if nu > 0 {
                forward_subst(&s.rl, nu, &mut s.kv);
            }
            if k > 0 {
                s.pv[..nx].copy_from_slice(&qbar[..nx]);
                for l in 0..nu {
                    axpy(-s.kv[l], &s.sbar[l * nx..(l + 1) * nx], &mut s.pv[..nx]);
                }
            }
        }
        let nx0 = self.st[0].nx;
        self.st[0].dw[..nx0].iter_mut().for_each(|v| *v = 0.0);
        for k in 0..=nn {
            let (head, tail) = self.st.split_at_mut(k + 1);
            let s = &mut head[k];
            let (nx, nu, n) = (s.nx, s.nu, s.n);
            if k == nn || s.nx1 == nx {
                let nxt = &mut tail[..];
                let (next, dx1, lam1): (_, &mut [f64], &mut [f64]) = match nxt.first_mut() {
                    Some(t) => (
                        Some((
                            &s.der.val.f[..],
                            &t.w[..],
                            &s.der.fjac[..],
                            &t.pm[..],
                            &t.pv[..],
                        )),
                        &mut t.dw[..],
                        &mut t.lam_plus[..],
                    ),
                    None => (None, &mut [], &mut []),
                };
                let done = with_fixed!(
                    nx,
                    nu,
                    rhs_fwd_stage(&mut s.dw, &s.rl, &s.sbar, &s.kv, next, dx1, lam1),
                    None
                );
                if done.is_some() {
                    continue;
                }
            }
            {
                let (dx, du) = s.dw.split_at_mut(nx);
                for i in 0..nu {
                    let mut v = s.kv[i];
                    for (yv, xv) in s.sbar[i * nx..(i + 1) * nx].iter().zip(dx.iter()) {
                        v += yv * xv;
                    }
                    du[i] = -v;
                }
                if nu > 0 {
                    back_subst(&s.rl, nu, du);
                }
            }
            if k < nn {
                let nxt = &mut tail[0];
                let nx1 = s.nx1;
                for i in 0..nx1 {
                    let mut v = s.der.val.f[i] - nxt.w[i];
                    for (fv, dv) in s.der.fjac[i * n..(i + 1) * n].iter().zip(&s.dw) {
                        v += fv * dv;
                    }
                    nxt.dw[i] = v;
                }
                for i in 0..nx1 {
                    let mut v = nxt.pv[i];
                    for (pv, dv) in nxt.pm[i * nx1..(i + 1) * nx1].iter().zip(&nxt.dw[..nx1]) {
                        v += pv * dv;
                    }
                    nxt.lam_plus[i] = v;
                }
            }
        }
    }

    /// Slack and multiplier steps from the primal step, and in the same
    /// pass the largest primal and dual step lengths (fraction to the
    /// boundary `tau`) and the directional derivative of the barrier
    /// objective `∇f·dw − μ·Σ ds/s` (returned as (α_max, α_z, gφ)).
    fn slack_steps(&mut self, tau: f64, mu: f64) -> (f64, f64, f64) {
        let mut ap = 1.0f64;
        let mut az = 1.0f64;
        let mut gphi = 0.0;
        for s in self.st.iter_mut() {
            let n = s.n;
            let (gj, dw) = (&s.der.gjac, &s.dw[..n]);
            for (g, d) in s.der.grad.iter().zip(dw) {
                gphi += g * d;
            }
            for &i in &s.sp.rows {
                let i = i as usize;
                let mut jd = 0.0;
                for &c in &s.row_cols[s.row_ptr[i]..s.row_ptr[i + 1]] {
                    jd += gj[i * n + c] * dw[c];
                }
                s.row_jd[i] = jd;
            }
            let m = s.z.len();
            let (rows, sg, sl, zz, hv, sgv, musv, ds, dz) = (
                &s.side_row[..m],
                &s.side_sign[..m],
                &s.s[..m],
                &s.z[..m],
                &s.hv[..m],
                &s.sig[..m],
                &s.mus[..m],
                &mut s.ds[..m],
                &mut s.dz[..m],
            );
            let jd = &s.row_jd;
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

    fn set_trial<P: OcpProblem>(&mut self, prob: &P, alpha: f64) -> bool {
        let sc = self.obj_scale;
        for (k, s) in self.st.iter_mut().enumerate() {
            for ((t, &w), &d) in s.wt.iter_mut().zip(&s.w).zip(&s.dw) {
                *t = w + alpha * d;
            }
            for ((t, &x), &d) in s.st.iter_mut().zip(&s.s).zip(&s.ds) {
                *t = x + alpha * d;
            }
            if prob.eval_values(k, &s.wt, &mut s.valt).is_err() {
                return false;
            }
            s.valt.cost *= sc;
            if !s.valt.cost.is_finite() || !all_finite(&s.valt.f) || !all_finite(&s.valt.g) {
                return false;
            }
        }
        true
    }

    fn accept_trial(&mut self, alpha: f64, alpha_z: f64, mu: f64) {
        let kappa_sigma = 1e10;
        for (k, s) in self.st.iter_mut().enumerate() {
            std::mem::swap(&mut s.w, &mut s.wt);
            std::mem::swap(&mut s.s, &mut s.st);
            if k >= 1 {
                for i in 0..s.nx {
                    s.lam[i] += alpha * (s.lam_plus[i] - s.lam[i]);
                }
            }
            for ((z, &d), &sj) in s.z.iter_mut().zip(&s.dz).zip(&s.s) {
                let zn = *z + alpha_z * d;
                // max/min instead of clamp: no panic if a bound is NaN
                *z = zn.max(mu / (kappa_sigma * sj)).min(kappa_sigma * mu / sj);
            }
        }
    }

    /// Solve from `start` (`start.w` should hold every stage's variables;
    /// missing stages start at zero; the state part of stage 0 is replaced
    /// by the problem's initial state).
    pub fn solve<P: OcpProblem>(
        &mut self,
        prob: &P,
        opts: &Options,
        start: &WarmStart,
    ) -> SolveResult {
        let t0 = Instant::now();
        let nn = self.nn;
        let trace = std::env::var_os("ECODRIVE_TRACE").is_some();
        let warm = start.z_lo.is_some() && start.z_hi.is_some();
        let mut mu = start.mu.unwrap_or(if warm { 1e-3 } else { opts.mu_init });
        for k in 0..=nn {
            let s = &mut self.st[k];
            match start.w.get(k) {
                Some(w) if w.len() == s.n => s.w.copy_from_slice(w),
                _ => s.w.iter_mut().for_each(|v| *v = 0.0),
            }
            match start.lam.as_ref().and_then(|l| l.get(k)) {
                Some(l) if l.len() == s.nx && k >= 1 => s.lam.copy_from_slice(l),
                _ => s.lam.iter_mut().for_each(|v| *v = 0.0),
            }
            prob.bounds(k, &mut s.lo, &mut s.hi);
            // the same finite sides as in the last solve (as across the
            // phases of an MPC update): only the bounds are new
            let mut same = true;
            let mut j = 0;
            for i in 0..s.ng {
                for (b, sign) in [(s.lo[i], 1.0), (s.hi[i], -1.0)] {
                    if b.is_finite() {
                        if j < s.side_row.len() && s.side_row[j] == i && s.side_sign[j] == sign {
                            s.side_bound[j] = b;
                        } else {
                            same = false;
                        }
                        j += 1;
                    }
                }
            }
            if same && j == s.side_row.len() && s.s.len() == j {
                s.sp.rows_valid = true;
                continue;
            }
            s.sp.rows_valid = false;
            s.side_row.clear();
            s.side_sign.clear();
            s.side_bound.clear();
            for i in 0..s.ng {
                if s.lo[i].is_finite() {
                    s.side_row.push(i);
                    s.side_sign.push(1.0);
                    s.side_bound.push(s.lo[i]);
                }
                if s.hi[i].is_finite() {
                    s.side_row.push(i);
                    s.side_sign.push(-1.0);
                    s.side_bound.push(s.hi[i]);
                }
            }
            let m = s.side_row.len();
            s.z_unknown.clear();
            s.z_unknown.resize(m, false);
            for v in [
                &mut s.s, &mut s.z, &mut s.st, &mut s.ds, &mut s.dz, &mut s.hv, &mut s.sig,
                &mut s.mus,
            ] {
                v.clear();
                v.resize(m, 0.0);
            }
        }
        for s in self.st.iter_mut() {
            let sp = &mut s.sp;
            if sp.rows_valid {
                continue;
            }
            sp.rows.clear();
            for &i in &s.side_row {
                if sp.rows.last() != Some(&(i as u32)) {
                    sp.rows.push(i as u32);
                }
            }
        }
        let nx0 = self.st[0].nx;
        {
            let s0 = &mut self.st[0];
            prob.initial_state(&mut s0.w[..nx0]);
        }
        // gradient-based objective scaling (as IPOPT): max |∇f| ≤
        // `opts.max_scaled_gradient`
        self.obj_scale = 1.0;
        let mut gmax = 0.0f64;
        for k in 0..=nn {
            let s = &mut self.st[k];
            if prob.eval_grad(k, &s.w, &mut s.der).is_err() {
                return self.finish(prob, Status::NumericalFailure, 0, mu, t0, false, None);
            }
            let j0 = if k == 0 { nx0 } else { 0 };
            for &g in &s.der.grad[j0..] {
                gmax = gmax.max(g.abs());
            }
        }
        let gtarget = opts.max_scaled_gradient;
        if gmax.is_finite() && gmax > gtarget {
            self.obj_scale = gtarget / gmax;
        }
        let sc = self.obj_scale;
        let mut push0 = if warm {
            opts.bound_push.min(1e-3)
        } else {
            opts.bound_push
        };
        let mut reset = false;
        if warm {
            let mut v0 = 0.0f64;
            for s in &self.st {
                for j in 0..s.side_row.len() {
                    let h = s.side_sign[j] * (s.der.val.g[s.side_row[j]] - s.side_bound[j]);
                    v0 = v0.max(-h);
                }
            }
            if v0 > opts.warm_infeasible_tol {
                mu = mu.max(opts.warm_infeasible_mu);
                push0 = push0.max(opts.warm_infeasible_push);
                reset = true;
            }
        }
        for k in 0..=nn {
            let s = &mut self.st[k];
            s.lam.iter_mut().for_each(|v| *v *= sc);
            for j in 0..s.side_row.len() {
                let i = s.side_row[j];
                let range = s.hi[i] - s.lo[i];
                let push = if range.is_finite() {
                    push0.min(0.5 * range).max(1e-10)
                } else {
                    push0
                };
                let h = s.side_sign[j] * (s.der.val.g[i] - s.side_bound[j]);
                let given = if s.side_sign[j] > 0.0 {
                    start
                        .z_lo
                        .as_ref()
                        .and_then(|z| z.get(k))
                        .and_then(|z| z.get(i))
                        .copied()
                } else {
                    start
                        .z_hi
                        .as_ref()
                        .and_then(|z| z.get(k))
                        .and_then(|z| z.get(i))
                        .copied()
                };
                // a given multiplier of exactly 0 marks a side the warm
                // start does not know (see `init_unknown_multipliers`)
                let known = given.filter(|&z| warm && z.is_finite() && z > 0.0);
                let push = match known {
                    Some(z) if opts.warm_push_to_centre && !reset => {
                        push.min((mu / (z * sc)).max(1e-10))
                    }
                    _ => push,
                };
                s.s[j] = h.max(push);
                s.z_unknown[j] = warm && known.is_none();
                s.z[j] = match known {
                    Some(z) => {
                        let z = (z * sc).max(1e-2 * mu / s.s[j]).max(1e-14);
                        if reset {
                            // keep the warm multipliers' pattern, but
                            // within a factor 10 of the raised barrier's
                            // centre μ/s
                            z.clamp(0.1 * mu / s.s[j], 10.0 * mu / s.s[j])
                        } else {
                            z
                        }
                    }
                    _ => mu / s.s[j],
                };
            }
        }
        if warm {
            self.init_unknown_multipliers();
        }
        if warm && opts.warm_mu_from_complementarity {
            // μ₀ no smaller than the warm point's average complementarity
            // sᵀz/m: a shifted point whose pairs sit far from μ·e otherwise
            // takes short steps for tens of iterations
            let (mut sum, mut cnt) = (0.0, 0usize);
            for st in &self.st {
                for j in 0..st.s.len() {
                    sum += st.s[j] * st.z[j];
                    cnt += 1;
                }
            }
            let avg = sum / cnt.max(1) as f64;
            if avg.is_finite() && avg > mu {
                mu = avg.min(opts.mu_init);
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
        // (θ, cost, Σ ln s, violation) of the accepted trial point: the
        // next iterate is that point and its values from `eval_derivs`
        // equal those from `eval_values` bitwise, so `theta_phi(false)`
        // would recompute the same numbers
        let mut accepted_tp: Option<(f64, f64, f64, f64)> = None;
        let status;
        // the errors at the current point while its derivatives in `der`
        // are current (every exit of the loop after `errors` leaves the
        // point unchanged): `finish` reuses them and the stage costs
        let mut at_w: Option<Errors>;
        loop {
            at_w = None;
            if !self.eval_all_derivs(prob) {
                status = Status::NumericalFailure;
                break;
            }
            let e = self.errors();
            at_w = Some(e);
            let (theta, cost_now, lnsum_now, viol) = match accepted_tp.take() {
                Some(t) => t,
                None => self.theta_phi(false),
            };
            if iter == 0 {
                theta_max = 1e4 * theta.max(1.0);
                theta_min = 1e-4 * theta.max(1.0);
            }
            if viol < best_viol * 0.99 {
                stall = 0;
            } else {
                stall += 1;
            }
            if viol <= best_viol {
                best_viol = viol;
                for s in self.st.iter_mut() {
                    s.best_w.copy_from_slice(&s.w);
                }
            }
            let e0 = (e.dual / e.sd).max(e.primal).max(e.c0 / e.sc);
            if trace {
                eprintln!(
                    "TRACE it {iter} mu {mu:.1e} sc {sc:.1e} obj {:.6e} theta {theta:.2e} dual {:.2e} primal {:.2e} c0 {:.2e} viol {viol:.2e}",
                    cost_now / sc,
                    e.dual,
                    e.primal,
                    e.c0
                );
            }
            if e0 <= opts.tol && e.primal <= opts.constr_viol_tol.max(opts.tol) {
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
            if iter >= opts.max_iter || t0.elapsed().as_secs_f64() > opts.max_time_s {
                status = if e0 <= opts.acceptable_tol {
                    Status::Acceptable
                } else if best_viol > 1e-6 {
                    Status::Infeasible
                } else if iter >= opts.max_iter {
                    Status::MaxIterations
                } else {
                    Status::MaxTime
                };
                break;
            }
            if stall > 50 && viol > 1e-4 && iter > 100 {
                status = Status::Infeasible;
                break;
            }
            // monotone barrier update (Fiacco–McCormick), possibly several
            // decreases in one iteration
            let mut changed = false;
            for _ in 0..8 {
                let cmu = if e.cmin.is_finite() {
                    (e.c0 - mu).max(mu - e.cmin)
                } else {
                    0.0
                };
                let emu = (e.dual / e.sd).max(e.primal).max(cmu / e.sc);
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
            let tau = (1.0 - mu).max(0.99);
            let (amax, az, gphi) = self.slack_steps(tau, mu);
            let phi_now = cost_now - mu * lnsum_now;
            let mut alpha = amax;
            let mut accepted = false;
            let mut best_alpha = None;
            let mut best_theta = f64::INFINITY;
            for _ in 0..30 {
                if self.set_trial(prob, alpha) {
                    let (tt, ct, lt, vt) = self.theta_phi(true);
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
                        if !accepted
                            && theta < 1e-12
                            && (pt - phi_now).abs() <= 1e-13 * phi_now.abs().max(1.0)
                        {
                            accepted = true;
                        }
                    }
                    if accepted {
                        accepted_tp = Some((tt, ct, lt, vt));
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
            if trace {
                eprintln!(
                    "TRACE   alpha {alpha:.2e} amax {amax:.2e} az {az:.2e} delta {delta:.1e}"
                );
            }
            self.accept_trial(alpha, az, mu);
            iter += 1;
        }
        let use_best = status == Status::Infeasible;
        self.finish(prob, status, iter, mu, t0, use_best, at_w)
    }

    #[allow(clippy::too_many_arguments)]
    fn finish<P: OcpProblem>(
        &mut self,
        prob: &P,
        status: Status,
        iter: usize,
        mu: f64,
        t0: Instant,
        use_best: bool,
        at_w: Option<Errors>,
    ) -> SolveResult {
        let e = match at_w {
            Some(e) => e,
            None => self.errors(),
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
                s.w.clone()
            };
            objective += if costs_known {
                s.cost_raw
            } else {
                match prob.eval_values(k, &wk, &mut s.valt) {
                    Ok(()) => s.valt.cost,
                    Err(_) => f64::NAN,
                }
            };
            w.push(wk);
            lam.push(s.lam.iter().map(|v| v * inv).collect());
            let mut zl = vec![0.0; s.ng];
            let mut zu = vec![0.0; s.ng];
            for j in 0..s.z.len() {
                if s.side_sign[j] > 0.0 {
                    zl[s.side_row[j]] = s.z[j] * inv;
                } else {
                    zu[s.side_row[j]] = s.z[j] * inv;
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

/// The dual residual of stage `s` (`next`: the following stage, if any;
/// `first`: stage 0, whose state is fixed and has no `λ_0`):
/// `r = ∇l + Fᵀλ_{k+1} − λ_k − Jᵀ(σ z)` in internal (scaled) units.
fn stage_dual_residual(s: &mut Stage, next: Option<&Stage>, first: bool, r: &mut [f64]) {
    let (nx, n) = (s.nx, s.n);
    let d = &s.der;
    r.copy_from_slice(&d.grad);
    if let Some(t) = next {
        for i in 0..s.nx1 {
            let l = t.lam[i];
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
            r[j] -= s.lam[j];
        }
    }
    // r += Jᵀ·(−σ z), per column in side order (lower side before the
    // upper side of a row; a missing side contributes an exact zero, and r
    // is never −0, so adding it changes nothing)
    let (mlo, mhi) = (&mut s.row_mlo[..], &mut s.row_mhi[..]);
    mlo.iter_mut().for_each(|v| *v = 0.0);
    mhi.iter_mut().for_each(|v| *v = 0.0);
    for ((&i, &sg), &z) in s.side_row.iter().zip(&s.side_sign).zip(&s.z) {
        if sg > 0.0 {
            mlo[i] = -sg * z;
        } else {
            mhi[i] = -sg * z;
        }
    }
    let (mlo, mhi) = (&s.row_mlo[..], &s.row_mhi[..]);
    let gj = &d.gjac;
    let sp = &s.sp;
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
fn all_finite(v: &[f64]) -> bool {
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
