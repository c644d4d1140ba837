//! The safe car-following law used when no plan is available: the
//! Intelligent Driver Model (Treiber et al., 2000) with the controller's
//! limits, treating a red (or yellow) stop line ahead as a stopped vehicle
//! when the car can still stop before it, and the 1:1 rule-based split.

use crate::config::VehicleConfig;
use crate::models::{Plant, PlantInput};
use crate::scenario::{Road, SignalState};

/// Acceleration of the car-following law, m/s², aiming at the preset's top
/// speed `controller.v_max_mps`.
///
/// `gap_m` is the bumper gap to the lead, `v_mps` the ego's and
/// `v_lead_mps` the lead's speed.
pub fn idm_accel(cfg: &VehicleConfig, v_mps: f64, gap_m: f64, v_lead_mps: f64) -> f64 {
    idm_accel_towards(cfg, cfg.controller.v_max_mps, v_mps, gap_m, v_lead_mps)
}

/// [`idm_accel`] aiming at the desired speed `v_desired_mps` (m/s), e.g. a
/// lane's limit below the preset's top speed.
pub fn idm_accel_towards(
    cfg: &VehicleConfig,
    v_desired_mps: f64,
    v_mps: f64,
    gap_m: f64,
    v_lead_mps: f64,
) -> f64 {
    let c = &cfg.controller;
    let (a, b) = (c.a_max_mps2.min(1.5), 2.0);
    let v0 = v_desired_mps.max(0.1);
    let s0 = c.d_min_m + c.gap_hard_min_m + 1.0;
    let t_head = 1.5;
    let s_star =
        s0 + (v_mps * t_head + v_mps * (v_mps - v_lead_mps) / (2.0 * (a * b).sqrt())).max(0.0);
    let s = gap_m.max(0.1);
    (a * (1.0 - (v_mps / v0).powi(4) - (s_star / s).powi(2))).clamp(c.a_min_mps2, c.a_max_mps2)
}

/// Inputs of the car-following law at time `t_s` for the ego at `d_m`
/// (front bumper) with speed `v_mps`, behind a lead whose rear bumper is at
/// `lead_rear_m` moving at `v_lead_mps`, aiming at the lower of the
/// preset's top speed and the road's speed limit at `d_m` (the bound the
/// MPC plans under); the split is the 1:1 rule.
#[allow(clippy::too_many_arguments)]
pub fn car_following_input(
    cfg: &VehicleConfig,
    plant: &Plant,
    road: &Road,
    t_s: f64,
    d_m: f64,
    v_mps: f64,
    lead_rear_m: f64,
    v_lead_mps: f64,
) -> PlantInput {
    let v_desired_mps = cfg.controller.v_max_mps.min(road.speed_limit_at(d_m));
    let mut a = idm_accel_towards(cfg, v_desired_mps, v_mps, lead_rear_m - d_m, v_lead_mps);
    // A stop line ahead that is not green, and that the car can still stop
    // before at the controller's deceleration bound, acts as a stopped car.
    let decel = -cfg.controller.a_min_mps2;
    for s in &road.signals {
        let dist = s.stop_line_m - d_m;
        if dist <= 0.0 || dist > 200.0 {
            continue;
        }
        if s.state_at(t_s) != SignalState::Green && v_mps * v_mps / (2.0 * decel) <= dist {
            a = a.min(idm_accel_towards(
                cfg,
                v_desired_mps,
                v_mps,
                dist + cfg.controller.d_min_m + cfg.controller.gap_hard_min_m,
                0.0,
            ));
        }
    }
    let grade = road.grade_at(d_m);
    let force = plant.vehicle.required_force_n(v_mps, a, grade);
    if force < 0.0 && v_mps < STANDSTILL_BRAKE_MPS {
        // Near standstill the law brakes with the friction brake: a
        // regenerative torque there recovers nothing, and as the controller's
        // torque state it would make the next OCP infeasible (the torques
        // cannot ramp to zero within the rate limit before the speed would
        // turn negative).
        return PlantInput {
            t_front_nm: 0.0,
            t_rear_nm: 0.0,
            brake_n: -force,
        };
    }
    plant.drivetrain.rule_split(v_mps, force).into()
}

/// Below this speed the car-following law brakes with the friction brake
/// only, m/s.
pub const STANDSTILL_BRAKE_MPS: f64 = 1.0;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::car::Car;
    use crate::scenario::RouteProfile;

    /// Net longitudinal acceleration, m/s², an input gives the car at
    /// `v_mps` on a flat road, from the plant's own step.
    fn accel_of(car: &Car, u: &PlantInput, v_mps: f64) -> f64 {
        let x = crate::models::PlantState {
            t_s: 0.0,
            d_m: 0.0,
            v_mps,
            soc: 0.8,
            temp_c: 25.0,
        };
        let dt = 0.1;
        (car.plant().step(&x, u, 0.0, dt).next.v_mps - v_mps) / dt
    }

    #[test]
    fn the_law_aims_at_the_roads_limit_where_it_is_below_the_top_speed() {
        let car = Car::defaults().unwrap();
        let cfg = car.config();
        let limit = 10.0;
        assert!(cfg.controller.v_max_mps > limit + 5.0);
        let road = Road {
            speed_limit: RouteProfile::constant(limit),
            ..Road::default()
        };
        // Free road (lead 10 km ahead at the same speed), at the limit: the
        // law must not accelerate past it ...
        let at_limit = car_following_input(cfg, car.plant(), &road, 0.0, 0.0, limit, 1e4, limit);
        assert!(accel_of(&car, &at_limit, limit) <= 1e-9);
        // ... and below it still speeds up towards it.
        let below = car_following_input(cfg, car.plant(), &road, 0.0, 0.0, 5.0, 1e4, 5.0);
        assert!(accel_of(&car, &below, 5.0) > 0.1);
        // Where the road allows more than the preset, the preset's top speed
        // is the aim.
        let fast = Road {
            speed_limit: RouteProfile::constant(100.0),
            ..Road::default()
        };
        let v = cfg.controller.v_max_mps;
        let at_top = car_following_input(cfg, car.plant(), &fast, 0.0, 0.0, v, 1e4, v);
        assert!(accel_of(&car, &at_top, v) <= 1e-9);
        let under_top = car_following_input(cfg, car.plant(), &fast, 0.0, 0.0, limit, 1e4, limit);
        assert!(accel_of(&car, &under_top, limit) > 0.1);
    }
}
