//! The torque allocation beneath the MPC: the motor torques actually
//! applied at a plant step, within the torque-rate limit the OCP assumed.
//!
//! The OCP keeps each motor's torque change per step within
//! `controller.torque_rate_max_nmps · dt` (SPEC §4). The applied torques
//! keep the same limit against the torques applied at the previous step:
//! every motor stays in its *rate box* `[T_prev − r, T_prev + r]`,
//! `r = rate · dt`. With the re-split ([`crate::sim::SplitMode::Resplit`])
//! the split of the planned total is chosen only among the same-sign splits
//! in both boxes; it moves away from the previous split (the change of the
//! total shared equally) only when that saves more than
//! [`RESPLIT_HYSTERESIS_W`] of traction power on the plant maps, so two
//! nearly equal splits cannot take turns. When the planned total is out of
//! reach of the boxes, each motor goes as far as its box allows; braking
//! torque that is missing is made up by the friction brake (the
//! deceleration is kept), traction torque that is missing is reported.

use crate::models::drivetrain::{minimize_1d, same_sign_interval};
use crate::models::{Drivetrain, PlantInput};

/// Traction power a re-split must save over continuing the previous split
/// before it is taken, W.
pub const RESPLIT_HYSTERESIS_W: f64 = 1.0;

/// The applied input of one step and what the rate limit cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Allocation {
    /// The input to apply.
    pub input: PlantInput,
    /// Lowest torque each motor may take at this step (front, rear), N·m:
    /// what a later layer (the gap guard) may cut the torque down to.
    pub floor_nm: (f64, f64),
    /// Motor torque of the planned total that the rate boxes could not
    /// deliver, N·m (> 0: traction missing; < 0: braking torque missing,
    /// made up by the friction brake in `input`).
    pub shortfall_nm: f64,
}

/// One motor's rate box at motor speed ω, intersected with its torque
/// envelope `(min, max)` (N·m). Where the envelope has moved out of the
/// box (it shrinks with speed faster than the rate), the box is the
/// envelope's bound nearest the previous torque: the plant would clamp
/// there anyway.
fn rate_box(prev: f64, r: f64, env: (f64, f64)) -> (f64, f64) {
    let (lo, hi) = ((prev - r).max(env.0), (prev + r).min(env.1));
    if lo <= hi {
        (lo, hi)
    } else {
        let p = prev.clamp(env.0, env.1);
        (p, p)
    }
}

/// Allocate the planned input `u` at motor speed `omega` (rad/s), with the
/// torques applied at the previous step `prev` (front, rear, N·m) and the
/// largest change per step `r` (N·m). `resplit`: choose the split of the
/// planned total on the plant's maps (else keep the planned split as near
/// as the boxes allow).
pub fn allocate(
    dt: &Drivetrain,
    omega: f64,
    u: &PlantInput,
    prev: (f64, f64),
    r: f64,
    resplit: bool,
) -> Allocation {
    let (fe, re) = dt.envelopes(omega);
    let (bf, br) = (rate_box(prev.0, r, fe), rate_box(prev.1, r, re));
    let total = u.t_front_nm + u.t_rear_nm;
    let power = |tf: f64| dt.traction_power_w(omega, tf, total - tf);
    // The front torques whose split of `total` lies in both boxes (and is
    // same-signed, within the envelopes).
    let line = same_sign_interval(total, fe, re).and_then(|(lo, hi)| {
        let lo = lo.max(bf.0).max(total - br.1);
        let hi = hi.min(bf.1).min(total - br.0);
        (lo <= hi).then_some((lo, hi))
    });
    let (tf, tr) = match line {
        Some((lo, hi)) if resplit => {
            let keep = (prev.0 + 0.5 * (total - prev.0 - prev.1)).clamp(lo, hi);
            let planned = u.t_front_nm.clamp(lo, hi);
            let (best, p_best) = minimize_1d(lo, hi, 101, power);
            let (best, p_best) = if power(planned) < p_best {
                (planned, power(planned))
            } else {
                (best, p_best)
            };
            let tf = if p_best < power(keep) - RESPLIT_HYSTERESIS_W {
                best
            } else {
                keep
            };
            (tf, total - tf)
        }
        Some((lo, hi)) => {
            let tf = u.t_front_nm.clamp(lo, hi);
            (tf, total - tf)
        }
        None => (
            u.t_front_nm.clamp(bf.0, bf.1),
            u.t_rear_nm.clamp(br.0, br.1),
        ),
    };
    let shortfall = total - (tf + tr);
    let mut input = PlantInput {
        t_front_nm: tf,
        t_rear_nm: tr,
        brake_n: u.brake_n,
    };
    if shortfall < 0.0 {
        input.brake_n += -shortfall * dt.ratio_per_m;
    }
    Allocation {
        input,
        floor_nm: (bf.0, br.0),
        shortfall_nm: shortfall,
    }
}
