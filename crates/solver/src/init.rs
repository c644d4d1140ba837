//! The starting point: primal variables from the start, the objective
//! scaling, slacks and multipliers (cold or warm), and the initial barrier
//! parameter.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use crate::workspace::Solver;
use crate::{OcpProblem, Options, WarmStart};

impl Solver {
    /// Copy the start's stage variables and dynamics multipliers (missing
    /// or mis-sized stages start at zero) and set stage 0's state to the
    /// problem's initial state.
    pub(crate) fn load_primal<P: OcpProblem + ?Sized>(&mut self, prob: &P, start: &WarmStart) {
        for k in 0..=self.nn {
            let s = &mut self.st[k];
            match start.w.get(k) {
                Some(w) if w.len() == s.n => s.it.w.copy_from_slice(w),
                _ => s.it.w.iter_mut().for_each(|v| *v = 0.0),
            }
            match start.lam.as_ref().and_then(|l| l.get(k)) {
                Some(l) if l.len() == s.nx && k >= 1 => s.it.lam.copy_from_slice(l),
                _ => s.it.lam.iter_mut().for_each(|v| *v = 0.0),
            }
        }
        let nx0 = self.st[0].nx;
        prob.initial_state(&mut self.st[0].it.w[..nx0]);
    }

    /// Gradient-based objective scaling (as IPOPT): `sc` such that
    /// `max |∇f| ≤ opts.max_scaled_gradient` at the starting point (stage
    /// 0's fixed state excluded). Also leaves the row values of the start
    /// in every stage's `eval.der`. Returns false if an evaluation failed.
    pub(crate) fn scale_objective<P: OcpProblem + ?Sized>(
        &mut self,
        prob: &P,
        opts: &Options,
    ) -> bool {
        self.obj_scale = 1.0;
        let nx0 = self.st[0].nx;
        let mut gmax = 0.0f64;
        for k in 0..=self.nn {
            let s = &mut self.st[k];
            if prob.eval_grad(k, &s.it.w, &mut s.eval.der).is_err() {
                return false;
            }
            let j0 = if k == 0 { nx0 } else { 0 };
            for &g in &s.eval.der.grad[j0..] {
                gmax = gmax.max(g.abs());
            }
        }
        let gtarget = opts.max_scaled_gradient;
        if gmax.is_finite() && gmax > gtarget {
            self.obj_scale = gtarget / gmax;
        }
        true
    }

    /// Slacks and multipliers of every side, dynamics multipliers scaled;
    /// `mu` is the initial barrier parameter, raised here by the warm-start
    /// rules of [`Options`]. `warm`: the start gives row multipliers.
    pub(crate) fn init_slacks_and_multipliers(
        &mut self,
        opts: &Options,
        start: &WarmStart,
        warm: bool,
        mu: &mut f64,
    ) {
        let so = &opts.start;
        let sc = self.obj_scale;
        let mut push0 = if warm {
            opts.bound_push.min(so.warm_bound_push)
        } else {
            opts.bound_push
        };
        // a badly infeasible warm start is reset (see
        // `Options::warm_infeasible_tol`)
        let mut reset = false;
        if warm && self.start_violation() > opts.warm_infeasible_tol {
            *mu = mu.max(opts.warm_infeasible_mu);
            push0 = push0.max(opts.warm_infeasible_push);
            reset = true;
        }
        let mu = *mu;
        for k in 0..=self.nn {
            let s = &mut self.st[k];
            s.it.lam.iter_mut().for_each(|v| *v *= sc);
            let sd = &mut s.sides;
            for j in 0..sd.row.len() {
                let i = sd.row[j];
                let range = s.rows.hi[i] - s.rows.lo[i];
                let push = if range.is_finite() {
                    push0.min(so.bound_frac * range).max(so.min_push)
                } else {
                    push0
                };
                let h = sd.sign[j] * (s.eval.der.val.g[i] - sd.bound[j]);
                let given = if sd.sign[j] > 0.0 {
                    start.z_lo.as_ref()
                } else {
                    start.z_hi.as_ref()
                }
                .and_then(|z| z.get(k))
                .and_then(|z| z.get(i))
                .copied();
                // a given multiplier of exactly 0 marks a side the warm
                // start does not know (see `init_unknown_multipliers`)
                let known = given.filter(|&z| warm && z.is_finite() && z > 0.0);
                let push = match known {
                    Some(z) if opts.warm_push_to_centre && !reset => {
                        push.min((mu / (z * sc)).max(so.min_push))
                    }
                    _ => push,
                };
                let sj = h.max(push);
                s.it.s[j] = sj;
                sd.z_unknown[j] = warm && known.is_none();
                s.it.z[j] = match known {
                    Some(z) => {
                        let z = (z * sc)
                            .max(so.warm_z_centre_frac * mu / sj)
                            .max(so.warm_z_min);
                        if reset {
                            // keep the warm multipliers' pattern, but
                            // within a band around the raised barrier's
                            // centre μ/s
                            let band = so.warm_infeasible_z_band;
                            z.clamp((1.0 / band) * mu / sj, band * mu / sj)
                        } else {
                            z
                        }
                    }
                    _ => mu / sj,
                };
            }
        }
    }

    /// Largest row violation `max(−h)` of the start (internal units; the
    /// row values from [`Solver::scale_objective`]).
    fn start_violation(&self) -> f64 {
        let mut v0 = 0.0f64;
        for s in &self.st {
            let sd = &s.sides;
            for j in 0..sd.row.len() {
                let h = sd.sign[j] * (s.eval.der.val.g[sd.row[j]] - sd.bound[j]);
                v0 = v0.max(-h);
            }
        }
        v0
    }

    /// Multipliers of the sides a warm start did not know (`z_unknown`, a
    /// row that gained a finite bound since the solve the warm start comes
    /// from, such as a sign row of the fixed-pattern phase): `z = c̄/s`, with
    /// c̄ the average complementarity `s·z` of the known sides, so that the
    /// new side starts on the same level of the central path as the rest.
    /// The barrier centre μ/s of the new (smaller) μ is far below the force
    /// that holds a projected variable at its new bound: the first Newton
    /// steps then run back across it (docs/SOLVER.md §5).
    pub(crate) fn init_unknown_multipliers(&mut self) {
        let (mut sum, mut cnt) = (0.0, 0usize);
        for st in &self.st {
            for j in 0..st.it.z.len() {
                if !st.sides.z_unknown[j] {
                    sum += st.it.s[j] * st.it.z[j];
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
            for j in 0..st.it.z.len() {
                if st.sides.z_unknown[j] {
                    st.it.z[j] = (avg / st.it.s[j]).max(st.it.z[j]);
                }
            }
        }
    }

    /// The warm point's average complementarity `sᵀz/m`: μ₀ is raised to
    /// it (capped at `mu_init`) by `Options::warm_mu_from_complementarity`
    /// (a shifted point whose pairs sit far from μ·e otherwise takes short
    /// steps for tens of iterations).
    pub(crate) fn mu_from_complementarity(&self, opts: &Options, mu: f64) -> f64 {
        let (mut sum, mut cnt) = (0.0, 0usize);
        for st in &self.st {
            for j in 0..st.it.s.len() {
                sum += st.it.s[j] * st.it.z[j];
                cnt += 1;
            }
        }
        let avg = sum / cnt.max(1) as f64;
        if avg.is_finite() && avg > mu {
            avg.min(opts.mu_init)
        } else {
            mu
        }
    }
}
