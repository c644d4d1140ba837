//! Sides: every finite side of a row `lo ≤ g(w) ≤ hi` becomes a *side*
//! `h = σ·(g − b) ≥ 0` (σ = +1, b = lo for a lower side; σ = −1, b = hi for
//! an upper side) with a slack `s > 0` (`h − s = 0`, infeasible start
//! allowed) and a multiplier `z > 0`.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use crate::workspace::Solver;
use crate::OcpProblem;

impl Solver {
    /// Read every stage's bounds and rebuild its side lists where the set
    /// of finite sides changed since the last solve (as across the phases
    /// of an MPC update usually only the bound values change, and the side
    /// buffers and the rows-with-sides list are kept).
    pub(crate) fn set_sides<P: OcpProblem + ?Sized>(&mut self, prob: &P) {
        for k in 0..=self.nn {
            let s = &mut self.st[k];
            prob.bounds(k, &mut s.rows.lo, &mut s.rows.hi);
            let (rows, sd) = (&s.rows, &mut s.sides);
            // the same finite sides as in the last solve: only the bounds
            // are new
            let mut same = true;
            let mut j = 0;
            for i in 0..s.ng {
                for (b, sign) in [(rows.lo[i], 1.0), (rows.hi[i], -1.0)] {
                    if b.is_finite() {
                        if j < sd.row.len() && sd.row[j] == i && sd.sign[j] == sign {
                            sd.bound[j] = b;
                        } else {
                            same = false;
                        }
                        j += 1;
                    }
                }
            }
            if same && j == sd.row.len() && s.it.s.len() == j {
                sd.sp.rows_valid = true;
                continue;
            }
            sd.sp.rows_valid = false;
            sd.row.clear();
            sd.sign.clear();
            sd.bound.clear();
            for i in 0..s.ng {
                if rows.lo[i].is_finite() {
                    sd.row.push(i);
                    sd.sign.push(1.0);
                    sd.bound.push(rows.lo[i]);
                }
                if rows.hi[i].is_finite() {
                    sd.row.push(i);
                    sd.sign.push(-1.0);
                    sd.bound.push(rows.hi[i]);
                }
            }
            let m = sd.row.len();
            sd.z_unknown.clear();
            sd.z_unknown.resize(m, false);
            for v in [
                &mut s.it.s,
                &mut s.it.z,
                &mut s.trial.s,
                &mut s.step.ds,
                &mut s.step.dz,
                &mut sd.h,
                &mut sd.sig,
                &mut sd.mus,
            ] {
                v.clear();
                v.resize(m, 0.0);
            }
        }
        for s in self.st.iter_mut() {
            let sp = &mut s.sides.sp;
            if sp.rows_valid {
                continue;
            }
            sp.rows.clear();
            for &i in &s.sides.row {
                if sp.rows.last() != Some(&(i as u32)) {
                    sp.rows.push(i as u32);
                }
            }
        }
    }
}
