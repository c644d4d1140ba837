//! Mapping of an [`OcpInstance`] onto the generic stage-wise solver.
//!
//! Stage variables (internal units: torques in [`TORQUE_UNIT`] N·m, brake
//! force in [`BRAKE_UNIT`] N, the power row in [`POWER_UNIT`] W):
//!
//! - `x_k = (d, v, soc, T_f,k−1, T_r,k−1)` for k = 0..n (the previous
//!   torques make the torque-rate rows stage-local),
//! - `u_k = (T_f, T_r, F_b)` for k = 0..n−1; the last stage has no input.
//!
//! The car-following slacks are eliminated exactly: for fixed `(d, v)` the
//! optimal slacks are `s1 = max(0, lead.d − d_max − d)` and
//! `s2 = max(0, d − (lead.d − d_min − h_min·v))`, so the stage cost carries
//! `w5·max(0, r1)² + w6·max(0, r2)²` (C¹, piecewise quadratic). This removes
//! the degenerate complementarity pairs `s ≥ 0` (zero gradient and zero
//! multiplier at the optimum) that slow interior-point convergence, and two
//! inputs and four rows per stage.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use super::instance::{MotorPoly, OcpInstance, PolyKind, PowerDerivs};
use crate::solver::{EvalError, OcpProblem, StageDerivs, StageDims, StageValues};

/// Internal torque unit, N·m.
pub const TORQUE_UNIT: f64 = 100.0;
/// Internal brake-force unit, N.
pub const BRAKE_UNIT: f64 = 1000.0;
/// Internal unit of the battery-power row, W.
pub const POWER_UNIT: f64 = 1000.0;

/// Sign restriction of one stage's torques.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignPattern {
    /// No restriction (relaxed problem).
    Free,
    /// `T_f ≥ 0` and `T_r ≥ 0`.
    Positive,
    /// `T_f ≤ 0` and `T_r ≤ 0`.
    Negative,
}

/// The stage variables `w_k = (x_k, u_k)`: indices into `w_k` (internal
/// units, see the module documentation). The state part is also the
/// layout of the dynamics `f_k` and of the multipliers `λ_k`.
pub mod var {
    /// Position d, m.
    pub const D: usize = 0;
    /// Speed v, m/s.
    pub const V: usize = 1;
    /// State of charge.
    pub const SOC: usize = 2;
    /// Front torque of the previous stage, [`super::TORQUE_UNIT`].
    pub const TF_PREV: usize = 3;
    /// Rear torque of the previous stage, [`super::TORQUE_UNIT`].
    pub const TR_PREV: usize = 4;
    /// Front torque `T_f`, [`super::TORQUE_UNIT`].
    pub const TF: usize = 5;
    /// Rear torque `T_r`, [`super::TORQUE_UNIT`].
    pub const TR: usize = 6;
    /// Brake force `F_b`, [`super::BRAKE_UNIT`].
    pub const FB: usize = 7;
    /// State dimension (every stage).
    pub const NX: usize = 5;
    /// Input dimension (stages k < n; the last stage has none).
    pub const NU: usize = 3;
    /// Stage variables of a stage with inputs.
    pub const NW: usize = NX + NU;
    /// The state part of `w_k`.
    pub const STATES: std::ops::Range<usize> = 0..NX;
    /// The input part of `w_k`.
    pub const INPUTS: std::ops::Range<usize> = NX..NW;
}

/// The rows `g_k` of a stage: the control rows (stages k < n) come first,
/// then the state rows (stages k ≥ 1) at [`row::state_offset`].
pub mod row {
    /// Acceleration `a ∈ [a_min, a_max]`.
    pub const ACCEL: usize = 0;
    /// Brake force `F_b ∈ [0, F_max]`.
    pub const BRAKE: usize = 1;
    /// `T_f − t_max,f(ω) ≤ 0`.
    pub const TF_MAX: usize = 2;
    /// `T_f − t_min,f(ω) ≥ 0`.
    pub const TF_MIN: usize = 3;
    /// `T_r − t_max,r(ω) ≤ 0`.
    pub const TR_MAX: usize = 4;
    /// `T_r − t_min,r(ω) ≥ 0`.
    pub const TR_MIN: usize = 5;
    /// Front torque rate `|T_f − T_f,prev| ≤ rate·dt`.
    pub const TF_RATE: usize = 6;
    /// Rear torque rate `|T_r − T_r,prev| ≤ rate·dt`.
    pub const TR_RATE: usize = 7;
    /// Battery power `P ∈ [p_min, p_max]`, [`super::POWER_UNIT`].
    pub const POWER: usize = 8;
    /// Front sign row `T_f` (bounded by the stage's sign pattern).
    pub const SIGN_F: usize = 9;
    /// Rear sign row `T_r` (bounded by the stage's sign pattern).
    pub const SIGN_R: usize = 10;
    /// Number of control rows.
    pub const N_CTRL: usize = 11;
    /// The control rows of a stage k < n.
    pub const CTRL: std::ops::Range<usize> = 0..N_CTRL;
    /// State row: speed `v ∈ [0, min(v_max, ω_max/ratio)]` (offset from
    /// [`state_offset`]).
    pub const SPEED: usize = 0;
    /// State row: `soc ∈ [0, 1]` (offset from [`state_offset`]).
    pub const SOC: usize = 1;
    /// State row: position `d` between the position bounds (offset from
    /// [`state_offset`]).
    pub const POSITION: usize = 2;
    /// Number of state rows.
    pub const N_STATE: usize = 3;

    /// Index of the first state row of stage `k` (k ≥ 1) of a horizon of
    /// `n` steps: after the control rows, or 0 at the last stage.
    pub const fn state_offset(k: usize, n: usize) -> usize {
        if k < n {
            N_CTRL
        } else {
            0
        }
    }

    /// The state rows of a stage with `ng` rows (k ≥ 1): always the last
    /// [`N_STATE`] rows.
    pub const fn state_rows(ng: usize) -> std::ops::Range<usize> {
        ng - N_STATE..ng
    }
}

use row::{N_CTRL as N_CTRL_ROWS, N_STATE as N_STATE_ROWS};
use var::{D, FB, NW, NX, SOC, TF, TF_PREV as TFP, TR, TR_PREV as TRP, V};

/// A motor polynomial prepared for fast evaluation: the coefficients as a
/// dense table `c[a][b]` (row a trimmed to its highest listed power of z),
/// evaluated by nested Horner schemes in `z = T/T_s` (inner) and
/// `y = ω/ω_s` (outer) that carry the first and second derivatives along.
/// This is a reassociation of the term-by-term sum of
/// `MotorPoly::power_derivs` (the instance evaluator keeps that form).
#[derive(Debug, Clone)]
struct CPoly {
    /// Row a is `coef[row_ptr[a]..row_ptr[a + 1]]`, ascending powers of z.
    coef: Vec<f64>,
    row_ptr: Vec<usize>,
    inv_ws: f64,
    inv_ts: f64,
    loss: bool,
}

impl CPoly {
    fn new(p: &MotorPoly) -> Self {
        let terms: Vec<(usize, usize, f64)> = p
            .terms
            .iter()
            .map(|t| (t[0] as usize, t[1] as usize, t[2]))
            .collect();
        let na = terms.iter().map(|t| t.0 + 1).max().unwrap_or(0);
        let mut deg = vec![0usize; na];
        for &(a, b, _) in &terms {
            deg[a] = deg[a].max(b + 1);
        }
        let mut row_ptr = vec![0usize];
        for d in &deg {
            row_ptr.push(row_ptr[row_ptr.len() - 1] + d);
        }
        let mut coef = vec![0.0; row_ptr[na]];
        for &(a, b, c) in &terms {
            coef[row_ptr[a] + b] += c;
        }
        CPoly {
            coef,
            row_ptr,
            inv_ws: 1.0 / p.omega_scale,
            inv_ts: 1.0 / p.torque_scale,
            loss: p.kind == PolyKind::Loss,
        }
    }

    fn rows(&self) -> impl DoubleEndedIterator<Item = &[f64]> {
        self.row_ptr.windows(2).map(|w| &self.coef[w[0]..w[1]])
    }

    fn value(&self, om: f64, t: f64) -> f64 {
        let y = om * self.inv_ws;
        let z = t * self.inv_ts;
        let mut p = 0.0;
        for row in self.rows().rev() {
            let mut q = 0.0;
            for &c in row.iter().rev() {
                q = q * z + c;
            }
            p = p * y + q;
        }
        if self.loss {
            p += om * t;
        }
        p
    }

    /// Value and first derivatives only (the same chains as [`Self::derivs`],
    /// so bitwise the same numbers; second derivatives are zero).
    fn derivs1(&self, om: f64, t: f64) -> PowerDerivs {
        let y = om * self.inv_ws;
        let z = t * self.inv_ts;
        let (mut p0, mut p1) = (0.0, 0.0);
        let mut z0 = 0.0;
        for row in self.rows().rev() {
            let (mut q0, mut q1) = (0.0, 0.0);
            for &c in row.iter().rev() {
                q1 = q1 * z + q0;
                q0 = q0 * z + c;
            }
            p1 = p1 * y + p0;
            p0 = p0 * y + q0;
            z0 = z0 * y + q1;
        }
        let mut d = PowerDerivs {
            p: p0,
            p_w: p1 * self.inv_ws,
            p_t: z0 * self.inv_ts,
            ..PowerDerivs::default()
        };
        if self.loss {
            d.p += om * t;
            d.p_w += t;
            d.p_t += om;
        }
        d
    }

    fn derivs(&self, om: f64, t: f64) -> PowerDerivs {
        let y = om * self.inv_ws;
        let z = t * self.inv_ts;
        // outer chains: (P, P_y, P_yy/2) from Q_a, (P_z, P_yz) from Q_a',
        // P_zz/2 from Q_a''/2
        let (mut p0, mut p1, mut p2) = (0.0, 0.0, 0.0);
        let (mut z0, mut z1) = (0.0, 0.0);
        let mut w0 = 0.0;
        for row in self.rows().rev() {
            // inner: Q_a(z), Q_a'(z), Q_a''(z)/2
            let (mut q0, mut q1, mut q2) = (0.0, 0.0, 0.0);
            for &c in row.iter().rev() {
                q2 = q2 * z + q1;
                q1 = q1 * z + q0;
                q0 = q0 * z + c;
            }
            p2 = p2 * y + p1;
            p1 = p1 * y + p0;
            p0 = p0 * y + q0;
            z1 = z1 * y + z0;
            z0 = z0 * y + q1;
            w0 = w0 * y + q2;
        }
        let (sw, st) = (self.inv_ws, self.inv_ts);
        let mut d = PowerDerivs {
            p: p0,
            p_w: p1 * sw,
            p_t: z0 * st,
            p_ww: 2.0 * p2 * sw * sw,
            p_wt: z1 * sw * st,
            p_tt: 2.0 * w0 * st * st,
        };
        if self.loss {
            d.p += om * t;
            d.p_w += t;
            d.p_t += om;
            d.p_wt += 1.0;
        }
        d
    }
}

/// [`EcoOcp::soft_residuals`] without building the problem.
pub fn soft_residuals(inst: &OcpInstance, k: usize, d: f64, v: f64) -> (f64, f64) {
    let cf = &inst.car_following;
    let ld = inst.lead.d[k];
    (ld - cf.d_max - d, d - (ld - cf.d_min - cf.h_min * v))
}

/// The eco-driving OCP as a stage-wise problem with a per-stage sign
/// pattern.
#[derive(Debug, Clone)]
pub struct EcoOcp<'a> {
    /// The instance.
    pub inst: &'a OcpInstance,
    /// Sign pattern for k = 0..n−1.
    pub pattern: Vec<SignPattern>,
    polys: [CPoly; 2],
    /// `(sin φ_k, cos φ_k)` of the grade, k = 0..n−1.
    trig: Vec<(f64, f64)>,
}

/// Envelope values and slopes at one speed: `[(t_max, slope), (t_min,
/// slope)]` of the front and the rear motor (N·m, N·m·s).
type EnvAt = [((f64, f64), (f64, f64)); 2];

/// What [`EcoOcp::values`] computed on the way that the derivatives need.
struct ValAux {
    env: EnvAt,
    i1: f64,
    i2: f64,
}

struct Kin {
    a: f64,
    a_v: f64,
    a_vv: f64,
    p: f64,
    pg: [f64; 3], // dP/d(v, tf, tr)
    ph: [[f64; 3]; 3],
}

impl<'a> EcoOcp<'a> {
    /// Problem with all stages free (relaxed same-sign constraint).
    pub fn new(inst: &'a OcpInstance) -> Self {
        Self {
            inst,
            pattern: vec![SignPattern::Free; inst.n()],
            polys: [
                CPoly::new(&inst.motors.front.poly),
                CPoly::new(&inst.motors.rear.poly),
            ],
            trig: inst.grade.iter().map(|g| (g.sin(), g.cos())).collect(),
        }
    }

    /// Residuals of the soft car-following rows at stage k ≥ 1:
    /// `r1 = lead.d − d_max − d` (far), `r2 = d − (lead.d − d_min − h_min·v)`
    /// (near). The optimal slacks are `s = max(0, r)`.
    pub fn soft_residuals(&self, k: usize, d: f64, v: f64) -> (f64, f64) {
        soft_residuals(self.inst, k, d, v)
    }

    /// Kinematics and battery power at stage k with derivatives up to
    /// `order` (0: values, 1: first, 2: second).
    fn kin(&self, k: usize, w: &[f64], order: u8) -> Kin {
        let inst = self.inst;
        let veh = &inst.vehicle;
        let v = w[V];
        let tf = w[TF] * TORQUE_UNIT;
        let tr = w[TR] * TORQUE_UNIT;
        let fb = w[FB] * BRAKE_UNIT;
        let (sin_phi, cos_phi) = match self.trig.get(k) {
            Some(&t) => t,
            None => {
                let phi = inst.grade[k];
                (phi.sin(), phi.cos())
            }
        };
        let mg = veh.mass * veh.g;
        let th = (v / veh.v_eps).tanh();
        let sech2 = 1.0 - th * th;
        let a = (veh.ratio * (tf + tr)
            - fb
            - mg * sin_phi
            - veh.mu_r * mg * cos_phi * th
            - 0.5 * veh.k_w * v * v)
            / veh.mass;
        let a_v = (-veh.mu_r * mg * cos_phi * sech2 / veh.v_eps - veh.k_w * v) / veh.mass;
        let a_vv = (2.0 * veh.mu_r * mg * cos_phi * sech2 * th / (veh.v_eps * veh.v_eps) - veh.k_w)
            / veh.mass;
        let om = veh.ratio * v;
        let (pf, pr) = if order >= 2 {
            (self.polys[0].derivs(om, tf), self.polys[1].derivs(om, tr))
        } else if order == 1 {
            (self.polys[0].derivs1(om, tf), self.polys[1].derivs1(om, tr))
        } else {
            let mut a = PowerDerivs::default();
            let mut b = a;
            a.p = self.polys[0].value(om, tf);
            b.p = self.polys[1].value(om, tr);
            (a, b)
        };
        let r = veh.ratio;
        let tu = TORQUE_UNIT;
        Kin {
            a,
            a_v,
            a_vv,
            p: pf.p + pr.p + inst.battery.p_aux,
            pg: [r * (pf.p_w + pr.p_w), tu * pf.p_t, tu * pr.p_t],
            ph: [
                [
                    r * r * (pf.p_ww + pr.p_ww),
                    r * tu * pf.p_wt,
                    r * tu * pr.p_wt,
                ],
                [r * tu * pf.p_wt, tu * tu * pf.p_tt, 0.0],
                [r * tu * pr.p_wt, 0.0, tu * tu * pr.p_tt],
            ],
        }
    }

    fn current(&self, p: f64, k: usize) -> Result<(f64, f64, f64), EvalError> {
        let b = &self.inst.battery;
        let disc = b.u_oc * b.u_oc - 4.0 * p * b.r_b;
        if disc.is_nan() || disc <= 0.0 {
            return Err(EvalError {
                stage: k,
                message: format!("battery power {p} W outside the square-root domain"),
            });
        }
        let sq = disc.sqrt();
        Ok((
            (b.u_oc - sq) / (2.0 * b.r_b),
            1.0 / sq,
            2.0 * b.r_b / (disc * sq),
        ))
    }

    fn values(
        &self,
        k: usize,
        w: &[f64],
        out: &mut StageValues,
        kin: Option<&Kin>,
    ) -> Result<Option<ValAux>, EvalError> {
        let mut aux = None;
        let inst = self.inst;
        let n = inst.n();
        let wt = &inst.weights;
        let mut cost = 0.0;
        if k < n {
            let own;
            let kn = match kin {
                Some(k) => k,
                None => {
                    own = self.kin(k, w, 0);
                    &own
                }
            };
            let (cur, i1, i2) = self.current(kn.p, k)?;
            let dt = inst.horizon.dt;
            out.f[D] = w[D] + dt * w[V];
            out.f[V] = w[V] + dt * kn.a;
            out.f[SOC] = w[SOC] - dt * cur / inst.battery.capacity_as;
            out.f[TFP] = w[TF];
            out.f[TRP] = w[TR];
            cost += wt.w1 * kn.a * kn.a + wt.w2 * kn.p;
            let om = inst.vehicle.ratio * w[V];
            let env = [
                inst.motors.front.envelope.both_at(om),
                inst.motors.rear.envelope.both_at(om),
            ];
            let g = &mut out.g;
            g[row::ACCEL] = kn.a;
            g[row::BRAKE] = w[FB];
            g[row::TF_MAX] = w[TF] - env[0].0 .0 / TORQUE_UNIT;
            g[row::TF_MIN] = w[TF] - env[0].1 .0 / TORQUE_UNIT;
            g[row::TR_MAX] = w[TR] - env[1].0 .0 / TORQUE_UNIT;
            g[row::TR_MIN] = w[TR] - env[1].1 .0 / TORQUE_UNIT;
            g[row::TF_RATE] = w[TF] - w[TFP];
            g[row::TR_RATE] = w[TR] - w[TRP];
            g[row::POWER] = kn.p / POWER_UNIT;
            g[row::SIGN_F] = w[TF];
            g[row::SIGN_R] = w[TR];
            aux = Some(ValAux { env, i1, i2 });
        }
        if k >= 1 {
            let o = row::state_offset(k, n);
            let (r1, r2) = self.soft_residuals(k, w[D], w[V]);
            let (s1, s2) = (r1.max(0.0), r2.max(0.0));
            let g = &mut out.g;
            g[o + row::SPEED] = w[V];
            g[o + row::SOC] = w[SOC];
            g[o + row::POSITION] = w[D];
            cost += wt.w5 * s1 * s1 + wt.w6 * s2 * s2;
        }
        if k == n {
            let cf = &inst.car_following;
            let gap = inst.lead.d[n] - w[D] - cf.h_head * inst.lead.v[n] - cf.d_min;
            cost += wt.w3 * gap * gap + wt.w4 * (w[V] - inst.lead.v[n]).powi(2);
        }
        out.cost = cost;
        Ok(aux)
    }
}

impl OcpProblem for EcoOcp<'_> {
    fn horizon(&self) -> usize {
        self.inst.n()
    }

    fn dims(&self, k: usize) -> StageDims {
        let n = self.inst.n();
        if k == 0 {
            StageDims {
                nx: NX,
                nu: var::NU,
                ng: N_CTRL_ROWS,
            }
        } else if k < n {
            StageDims {
                nx: NX,
                nu: var::NU,
                ng: N_CTRL_ROWS + N_STATE_ROWS,
            }
        } else {
            StageDims {
                nx: NX,
                nu: 0,
                ng: N_STATE_ROWS,
            }
        }
    }

    fn initial_state(&self, x0: &mut [f64]) {
        let i = &self.inst.initial;
        x0.copy_from_slice(&[
            i.d,
            i.v,
            i.soc,
            i.t_front / TORQUE_UNIT,
            i.t_rear / TORQUE_UNIT,
        ]);
    }

    fn bounds(&self, k: usize, lo: &mut [f64], hi: &mut [f64]) {
        let inst = self.inst;
        let n = inst.n();
        let inf = f64::INFINITY;
        let l = &inst.limits;
        if k < n {
            let rate = l.torque_rate_max * inst.horizon.dt / TORQUE_UNIT;
            let rows: [(f64, f64); N_CTRL_ROWS] = [
                (l.a_min, l.a_max),
                (0.0, l.f_brake_max / BRAKE_UNIT),
                (-inf, 0.0),
                (0.0, inf),
                (-inf, 0.0),
                (0.0, inf),
                (-rate, rate),
                (-rate, rate),
                (
                    inst.battery.p_min / POWER_UNIT,
                    inst.battery.p_max / POWER_UNIT,
                ),
                (-inf, inf),
                (-inf, inf),
            ];
            for (i, (a, b)) in rows.into_iter().enumerate() {
                lo[i] = a;
                hi[i] = b;
            }
            let (a, b) = match self.pattern[k] {
                SignPattern::Free => (-inf, inf),
                SignPattern::Positive => (0.0, inf),
                SignPattern::Negative => (-inf, 0.0),
            };
            lo[row::SIGN_F] = a;
            hi[row::SIGN_F] = b;
            lo[row::SIGN_R] = a;
            hi[row::SIGN_R] = b;
        }
        if k >= 1 {
            let o = row::state_offset(k, n);
            // speed, soc, position (row::SPEED, row::SOC, row::POSITION)
            let rows: [(f64, f64); N_STATE_ROWS] = [
                (0.0, l.v_max[k].min(l.omega_max / inst.vehicle.ratio)),
                (0.0, 1.0),
                (inst.d_lower(k), inst.d_upper(k)),
            ];
            for (i, (a, b)) in rows.into_iter().enumerate() {
                lo[o + i] = a;
                hi[o + i] = b;
            }
        }
    }

    fn eval_values(&self, k: usize, w: &[f64], out: &mut StageValues) -> Result<(), EvalError> {
        self.values(k, w, out, None).map(|_| ())
    }

    fn jacobian_pattern(&self, k: usize) -> Option<Vec<Vec<usize>>> {
        let n = self.inst.n();
        let mut rows: Vec<Vec<usize>> = Vec::new();
        if k < n {
            rows.extend([
                vec![V, TF, TR, FB],
                vec![FB],
                vec![V, TF],
                vec![V, TF],
                vec![V, TR],
                vec![V, TR],
                vec![TFP, TF],
                vec![TRP, TR],
                vec![V, TF, TR],
                vec![TF],
                vec![TR],
            ]);
        }
        if k >= 1 {
            rows.extend([vec![V], vec![SOC], vec![D]]);
        }
        Some(rows)
    }

    fn eval_derivs(
        &self,
        k: usize,
        w: &[f64],
        lam_next: &[f64],
        nu: &[f64],
        out: &mut StageDerivs,
    ) -> Result<(), EvalError> {
        self.derivs(k, w, lam_next, nu, out, true)
    }

    fn eval_grad(&self, k: usize, w: &[f64], out: &mut StageDerivs) -> Result<(), EvalError> {
        self.derivs(k, w, &[], &[], out, false)
    }
}

impl EcoOcp<'_> {
    /// Values, cost gradient and (with `full`) the Jacobians and the
    /// Lagrangian Hessian; without `full`, `lam_next`, `nu` and the
    /// Jacobian/Hessian buffers are not touched. The gradient is computed
    /// by the same operations either way.
    fn derivs(
        &self,
        k: usize,
        w: &[f64],
        lam_next: &[f64],
        nu: &[f64],
        out: &mut StageDerivs,
        full: bool,
    ) -> Result<(), EvalError> {
        let inst = self.inst;
        let n = inst.n();
        let nw = w.len();
        out.grad.iter_mut().for_each(|v| *v = 0.0);
        if full {
            out.fjac.iter_mut().for_each(|v| *v = 0.0);
            out.gjac.iter_mut().for_each(|v| *v = 0.0);
            out.hess.iter_mut().for_each(|v| *v = 0.0);
        }
        let wt = &inst.weights;
        if k < n {
            if nw != NW
                || out.grad.len() != NW
                || (full
                    && (out.fjac.len() != NX * NW
                        || out.gjac.len() < N_CTRL_ROWS * NW
                        || out.hess.len() != NW * NW
                        || lam_next.len() != NX
                        || nu.len() < N_CTRL_ROWS))
            {
                return Err(EvalError {
                    stage: k,
                    message: "stage buffers of the wrong size".into(),
                });
            }
            let kn = self.kin(k, w, if full { 2 } else { 1 });
            let ValAux { env, i1, i2 } = match self.values(k, w, &mut out.val, Some(&kn))? {
                Some(a) => a,
                None => {
                    return Err(EvalError {
                        stage: k,
                        message: "internal: no stage values".into(),
                    })
                }
            };
            let veh = &inst.vehicle;
            // gradients of a and P over w (sparse)
            let mut ga = [0.0; NW];
            ga[V] = kn.a_v;
            ga[TF] = veh.ratio * TORQUE_UNIT / veh.mass;
            ga[TR] = ga[TF];
            ga[FB] = -BRAKE_UNIT / veh.mass;
            let mut gp = [0.0; NW];
            gp[V] = kn.pg[0];
            gp[TF] = kn.pg[1];
            gp[TR] = kn.pg[2];
            // cost gradient
            for j in 0..NW {
                out.grad[j] += 2.0 * wt.w1 * kn.a * ga[j] + wt.w2 * gp[j];
            }
            if full {
                self.jac_hess(&kn, &ga, &gp, env, i1, i2, lam_next, nu, out);
            }
        } else {
            self.values(k, w, &mut out.val, None)?;
        }
        if k >= 1 {
            let o = row::state_offset(k, n);
            // w5·max(0, r1)² + w6·max(0, r2)² (exact elimination of the
            // slacks: C¹, piecewise quadratic)
            let (r1, r2) = self.soft_residuals(k, w[D], w[V]);
            if r1 > 0.0 {
                out.grad[D] -= 2.0 * wt.w5 * r1;
                if full {
                    out.hess[D * nw + D] += 2.0 * wt.w5;
                }
            }
            if r2 > 0.0 {
                let hm = inst.car_following.h_min;
                out.grad[D] += 2.0 * wt.w6 * r2;
                out.grad[V] += 2.0 * wt.w6 * r2 * hm;
                if full {
                    out.hess[D * nw + D] += 2.0 * wt.w6;
                    out.hess[D * nw + V] += 2.0 * wt.w6 * hm;
                    out.hess[V * nw + D] += 2.0 * wt.w6 * hm;
                    out.hess[V * nw + V] += 2.0 * wt.w6 * hm * hm;
                }
            }
            if full {
                let gj = &mut out.gjac;
                gj[(o + row::SPEED) * nw + V] = 1.0;
                gj[(o + row::SOC) * nw + SOC] = 1.0;
                gj[(o + row::POSITION) * nw + D] = 1.0;
            }
        }
        if k == n {
            let cf = &inst.car_following;
            let gap = inst.lead.d[n] - w[D] - cf.h_head * inst.lead.v[n] - cf.d_min;
            out.grad[D] += -2.0 * wt.w3 * gap;
            out.grad[V] += 2.0 * wt.w4 * (w[V] - inst.lead.v[n]);
            if full {
                out.hess[D * nw + D] += 2.0 * wt.w3;
                out.hess[V * nw + V] += 2.0 * wt.w4;
            }
        }
        Ok(())
    }

    /// The Jacobians and the Lagrangian Hessian of a stage with inputs
    /// (k < n) from its kinematics.
    #[allow(clippy::too_many_arguments)]
    fn jac_hess(
        &self,
        kn: &Kin,
        ga: &[f64; NW],
        gp: &[f64; NW],
        env: EnvAt,
        i1: f64,
        i2: f64,
        lam_next: &[f64],
        nu: &[f64],
        out: &mut StageDerivs,
    ) {
        let inst = self.inst;
        let wt = &inst.weights;
        let dt = inst.horizon.dt;
        let cap = inst.battery.capacity_as;
        let veh = &inst.vehicle;
        {
            // dynamics Jacobian (rows d, v, soc, tfp, trp)
            let fj = &mut out.fjac[..NX * NW];
            fj[D * NW + D] = 1.0;
            fj[D * NW + V] = dt;
            fj[V * NW + V] = 1.0;
            for j in 0..NW {
                fj[V * NW + j] += dt * ga[j];
                fj[SOC * NW + j] = -dt * i1 * gp[j] / cap;
            }
            fj[SOC * NW + SOC] = 1.0;
            fj[TFP * NW + TF] = 1.0;
            fj[TRP * NW + TR] = 1.0;
            // constraint Jacobian
            let gj = &mut out.gjac[..N_CTRL_ROWS * NW];
            for j in 0..NW {
                gj[row::ACCEL * NW + j] = ga[j];
                gj[row::POWER * NW + j] = gp[j] / POWER_UNIT;
            }
            gj[row::BRAKE * NW + FB] = 1.0;
            let sf_max = env[0].0 .1;
            let sf_min = env[0].1 .1;
            let sr_max = env[1].0 .1;
            let sr_min = env[1].1 .1;
            gj[row::TF_MAX * NW + TF] = 1.0;
            gj[row::TF_MAX * NW + V] = -veh.ratio * sf_max / TORQUE_UNIT;
            gj[row::TF_MIN * NW + TF] = 1.0;
            gj[row::TF_MIN * NW + V] = -veh.ratio * sf_min / TORQUE_UNIT;
            gj[row::TR_MAX * NW + TR] = 1.0;
            gj[row::TR_MAX * NW + V] = -veh.ratio * sr_max / TORQUE_UNIT;
            gj[row::TR_MIN * NW + TR] = 1.0;
            gj[row::TR_MIN * NW + V] = -veh.ratio * sr_min / TORQUE_UNIT;
            gj[row::TF_RATE * NW + TF] = 1.0;
            gj[row::TF_RATE * NW + TFP] = -1.0;
            gj[row::TR_RATE * NW + TR] = 1.0;
            gj[row::TR_RATE * NW + TRP] = -1.0;
            gj[row::SIGN_F * NW + TF] = 1.0;
            gj[row::SIGN_R * NW + TR] = 1.0;
            // Hessian of the Lagrangian
            let lam_v = lam_next[V];
            let lam_soc = lam_next[SOC];
            let c_aa = 2.0 * wt.w1;
            let c_a = 2.0 * wt.w1 * kn.a + lam_v * dt + nu[row::ACCEL];
            let c_p = wt.w2 - lam_soc * dt * i1 / cap + nu[row::POWER] / POWER_UNIT;
            let c_pp = -lam_soc * dt * i2 / cap;
            let h = &mut out.hess[..NW * NW];
            // ga and gp vanish outside (v, T_f, T_r, F_b): the other
            // entries of the outer products are exact zeros
            let act = [V, TF, TR, FB];
            for &a in &act {
                for &b in &act {
                    h[a * NW + b] += c_aa * ga[a] * ga[b] + c_pp * gp[a] * gp[b];
                }
            }
            h[V * NW + V] += c_a * kn.a_vv;
            let idx = [V, TF, TR];
            for (ia, &a) in idx.iter().enumerate() {
                for (ib, &b) in idx.iter().enumerate() {
                    h[a * NW + b] += c_p * kn.ph[ia][ib];
                }
            }
        }
    }
}
