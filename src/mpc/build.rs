//! Assemble one MPC update's OCP (`ecodrive-ocp/1`) from the vehicle
//! models, the battery state and a prediction.

use super::prediction::Prediction;
use crate::config::VehicleConfig;
use crate::maps::{MotorMap, Polynomial};
use crate::models::drivetrain::Surrogates;
use crate::models::Plant;
use crate::ocp::instance::{
    Battery, CarFollowing, Envelope, Horizon, Initial, Lead, Limits, Motor, MotorPoly, Motors,
    OcpInstance, OcpOptions, PolyKind, Vehicle, Weights,
};
use crate::scenario::Road;

/// The measured state at an update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    /// Front-bumper position, m.
    pub d_m: f64,
    /// Speed, m/s.
    pub v_mps: f64,
    /// State of charge, fraction.
    pub soc: f64,
    /// Front torque applied now, N·m.
    pub t_front_nm: f64,
    /// Rear torque applied now, N·m.
    pub t_rear_nm: f64,
}

fn motor(poly: &Polynomial, map: &MotorMap) -> Motor {
    Motor {
        poly: MotorPoly {
            kind: match poly.kind {
                crate::maps::PolyKind::Loss => PolyKind::Loss,
                crate::maps::PolyKind::Power => PolyKind::Power,
            },
            omega_scale: poly.omega_scale,
            torque_scale: poly.torque_scale,
            terms: poly
                .terms
                .iter()
                .map(|t| [t.a as f64, t.b as f64, t.c])
                .collect(),
        },
        envelope: Envelope {
            omega: map.envelope.omega.clone(),
            t_max: map.envelope.t_max.clone(),
            t_min: map.envelope.t_min.clone(),
        },
    }
}

/// Share of `|a_min|` of the braking envelope against which the hard
/// no-overlap row is checked and, where the ego cannot meet it, repaired
/// ([`repair_hard_gap`]). Below 1 so that the repaired problem keeps an
/// interior (braking between this share and `a_min`).
pub const HARD_GAP_BRAKING_SHARE: f64 = 0.9;

/// Tolerance of the hard-gap checks, m.
pub const HARD_GAP_TOL_M: f64 = 1e-3;

/// Positions (m, k = 0..n) of the ego braking at `decel_mps2` (> 0) from
/// `d0_m`, `v0_mps` in the OCP's discrete dynamics
/// (`d_{k+1} = d_k + dt·v_k`, speed clamped at 0).
pub fn braking_envelope(d0_m: f64, v0_mps: f64, decel_mps2: f64, dt_s: f64, n: usize) -> Vec<f64> {
    let (mut d, mut v) = (d0_m, v0_mps.max(0.0));
    let mut out = Vec::with_capacity(n + 1);
    out.push(d);
    for _ in 0..n {
        d += dt_s * v;
        v = (v - decel_mps2 * dt_s).max(0.0);
        out.push(d);
    }
    out
}

/// The least-violating form of the hard no-overlap row (SPEC §11.1).
/// Where the predicted lead rear minus `gap_hard_min` lies ahead of the
/// braking envelope `env` (k = 0..n), the row is unchanged; where the ego
/// cannot stay behind it even braking along `env` (a noisy prediction, or a
/// measured gap already below `gap_hard_min`), the row becomes
/// `d_k ≤ env_k`: the plan keeps the smallest violation the car can reach
/// and stays solvable. The repaired rows are folded into
/// `position_upper` and `gap_hard_min` is cleared, so the instance remains
/// an exact `ecodrive-ocp/1` problem. Returns whether a row was repaired.
pub fn repair_hard_gap(inst: &mut OcpInstance, env: &[f64]) -> bool {
    let Some(g) = inst.car_following.gap_hard_min else {
        return false;
    };
    let n = inst.horizon.n;
    let unreachable = (1..=n).any(|k| {
        let e = env.get(k).copied().unwrap_or(f64::NEG_INFINITY);
        e > inst.lead.d[k] - g + HARD_GAP_TOL_M
    });
    if !unreachable {
        return false;
    }
    let mut upper = inst
        .position_upper
        .clone()
        .unwrap_or_else(|| vec![None; n + 1]);
    for (k, u) in upper.iter_mut().enumerate().skip(1) {
        let e = env.get(k).copied().unwrap_or(f64::NEG_INFINITY);
        let row = (inst.lead.d[k] - g).max(e + HARD_GAP_TOL_M);
        *u = Some(u.map_or(row, |u| u.min(row)));
    }
    inst.position_upper = Some(upper);
    inst.car_following.gap_hard_min = None;
    true
}

/// Build the instance. The OCP needs the grade and the speed limit per
/// step, before it has chosen its positions: they are taken along
/// `positions` (k = 0..n, the controller's best guess: the previous plan's
/// positions shifted, or cruising at the current speed). The speed limit is
/// the minimum over the stretch up to there (never optimistic) and, so that
/// a guess that lags cannot hide a lower limit just ahead, over at least
/// the distance covered at 1 m/s.
#[allow(clippy::too_many_arguments)]
pub fn build_instance(
    cfg: &VehicleConfig,
    plant: &Plant,
    sur: &Surrogates,
    road: &Road,
    x: &Measured,
    pred: &Prediction,
    positions: &[f64],
    bounds: (&[Option<f64>], &[Option<f64>]),
) -> OcpInstance {
    let c = &cfg.controller;
    let n = cfg.horizon_steps();
    let dt = c.dt_s;
    let veh = &cfg.vehicle;
    let bat = &plant.battery;
    let v_lim = c.v_max_mps;
    let mut v_max = Vec::with_capacity(n + 1);
    let mut grade = Vec::with_capacity(n);
    let mut lim_so_far = road.speed_limit_at(x.d_m).min(v_lim);
    for k in 0..=n {
        let d_k = positions.get(k).copied().unwrap_or(x.d_m).max(x.d_m);
        let d_lim = d_k.max(x.d_m + k as f64 * dt);
        lim_so_far = lim_so_far.min(road.speed_limit_at(d_lim).min(v_lim));
        // A lower limit ahead (a turn) is approached along the braking
        // envelope at 80 % of |a_min|: the bound never asks for a speed drop
        // the car cannot make, whatever the position guess.
        let reachable = x.v_mps + 0.8 * c.a_min_mps2 * k as f64 * dt;
        v_max.push(lim_so_far.max(reachable).max(0.0));
        if k < n {
            grade.push(road.grade_at(d_k));
        }
    }
    let mut inst = OcpInstance {
        format: "ecodrive-ocp/1".into(),
        horizon: Horizon { n, dt },
        vehicle: Vehicle {
            mass: veh.mass_kg,
            g: veh.gravity_mps2,
            mu_r: veh.rolling_resistance,
            k_w: veh.k_w(),
            ratio: veh.ratio_per_m,
            v_eps: veh.v_eps_mps,
        },
        battery: Battery {
            u_oc: bat.ocv_v(x.soc),
            r_b: bat.resistance_ohm(x.soc),
            capacity_as: bat.capacity_as(),
            p_aux: bat.params.aux_power_w,
            p_min: bat.charge_limit_w(),
            p_max: bat.discharge_limit_w(x.soc),
        },
        motors: Motors {
            front: motor(&sur.front, &plant.drivetrain.front),
            rear: motor(&sur.rear, &plant.drivetrain.rear),
        },
        limits: Limits {
            a_min: c.a_min_mps2,
            a_max: c.a_max_mps2,
            f_brake_max: veh.brake_force_max_n,
            torque_rate_max: c.torque_rate_max_nmps,
            omega_max: veh.omega_max_radps,
            v_max,
        },
        car_following: CarFollowing {
            d_min: c.d_min_m,
            d_max: c.d_max_m,
            h_min: c.h_min_s,
            h_head: c.h_head_s,
            gap_hard_min: Some(c.gap_hard_min_m),
        },
        weights: Weights {
            w1: c.weights.w1,
            w2: c.weights.w2,
            w3: c.weights.w3,
            w4: c.weights.w4,
            w5: c.weights.w5,
            w6: c.weights.w6,
        },
        initial: Initial {
            d: x.d_m,
            v: x.v_mps,
            soc: x.soc,
            t_front: x.t_front_nm,
            t_rear: x.t_rear_nm,
        },
        lead: Lead {
            d: pred.rear_m.clone(),
            v: pred.v_mps.clone(),
        },
        grade,
        position_upper: bounds
            .0
            .iter()
            .any(Option::is_some)
            .then(|| bounds.0.to_vec()),
        position_lower: bounds
            .1
            .iter()
            .any(Option::is_some)
            .then(|| bounds.1.to_vec()),
        options: OcpOptions {
            same_sign_torques: true,
        },
    };
    let env = braking_envelope(
        x.d_m,
        x.v_mps,
        -HARD_GAP_BRAKING_SHARE * c.a_min_mps2,
        dt,
        n,
    );
    repair_hard_gap(&mut inst, &env);
    inst
}
