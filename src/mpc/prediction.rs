//! The lead vehicle's predicted trajectory over the horizon (V2X).
//!
//! With ideal V2X the prediction is the lead's recorded future. Past the end
//! of its recorded trip the lead is extrapolated at its last speed (holding
//! its last position would put a phantom stopped car in front of the ego,
//! SPEC §11).

use crate::scenario::{LeadSample, Scenario};

/// The lead's state at time `t_s` (s): its recorded sample, interpolated,
/// or extrapolated at the last speed beyond the recording.
pub fn lead_state(sc: &Scenario, t_s: f64) -> LeadSample {
    let last = sc.lead[sc.lead.len() - 1];
    if t_s > last.t {
        return LeadSample {
            t: t_s,
            d: last.d + last.v * (t_s - last.t),
            v: last.v,
            a: 0.0,
        };
    }
    sc.lead_at(t_s)
}

/// A prediction of the lead over `n + 1` samples at step `dt_s`.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    /// Rear-bumper position at k = 0..n, m (route coordinate of the ego's
    /// front bumper, so `rear_m[k] − d_k` is the gap).
    pub rear_m: Vec<f64>,
    /// Speed at k = 0..n, m/s.
    pub v_mps: Vec<f64>,
    /// Acceleration at k = 0..n, m/s² (used by the noise models).
    pub a_mps2: Vec<f64>,
}

impl Prediction {
    /// The ideal (perfect) prediction from time `t0_s` over `n` steps.
    pub fn ideal(sc: &Scenario, t0_s: f64, n: usize, dt_s: f64) -> Self {
        let mut p = Self {
            rear_m: Vec::with_capacity(n + 1),
            v_mps: Vec::with_capacity(n + 1),
            a_mps2: Vec::with_capacity(n + 1),
        };
        for k in 0..=n {
            let s = lead_state(sc, t0_s + k as f64 * dt_s);
            p.rear_m.push(s.d - sc.lead_length_m);
            p.v_mps.push(s.v);
            p.a_mps2.push(s.a);
        }
        p
    }
}

impl Prediction {
    /// A lead whose rear bumper is at `rear0_m` now and that keeps
    /// `v_mps` over `n` steps of `dt_s` (the constant-speed predictor).
    pub fn constant_speed(rear0_m: f64, v_mps: f64, n: usize, dt_s: f64) -> Self {
        Self {
            rear_m: (0..=n).map(|k| rear0_m + v_mps * k as f64 * dt_s).collect(),
            v_mps: vec![v_mps; n + 1],
            a_mps2: vec![0.0; n + 1],
        }
    }
}
