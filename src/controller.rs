//! The [`Controller`] trait: what any simulator loop needs from an
//! eco-driving controller, and the two controllers ecodrive ships — the
//! MPC ([`crate::mpc::Mpc`]) and the safe car-following law
//! ([`CarFollowing`], the MPC's last fallback).
//!
//! A controller is called once per update interval with the time, the
//! measured state, a prediction of the lead over the horizon and the road
//! ahead (signals with their timing, speed limit, grade); it returns a
//! [`Plan`]: the inputs to apply step by step until the next update. The
//! caller applies them to its own plant (or to ecodrive's,
//! [`crate::models::Plant::step`]).
//!
//! Driving the controller from your own loop takes a few lines:
//!
//! ```
//! use ecodrive::mpc::{Measured, Mpc, MpcOptions, Prediction};
//! use ecodrive::models::PlantState;
//! use ecodrive::{Car, Controller, Road};
//!
//! let car = Car::defaults()?;
//! let cfg = car.config();
//! let (n, dt) = (cfg.horizon_steps(), cfg.controller.dt_s);
//! let mut mpc = Mpc::new(&car, MpcOptions::default());
//! let mut x = PlantState { t_s: 0.0, d_m: 0.0, v_mps: 10.0, soc: 0.8 };
//! let (mut tf, mut tr) = (0.0, 0.0);
//! for update in 0..3 {
//!     let t = update as f64;
//!     // The lead: 25 m ahead at t = 0, cruising at 10 m/s.
//!     let lead = Prediction::constant_speed(25.0 + 10.0 * t, 10.0, n, dt);
//!     let now = Measured { d_m: x.d_m, v_mps: x.v_mps, soc: x.soc, t_front_nm: tf, t_rear_nm: tr };
//!     let plan = mpc.update(t, &now, &lead, &Road::default());
//!     for u in &plan.inputs[..10] {
//!         x = car.plant().step(&x, u, 0.0, dt).next;
//!         (tf, tr) = (u.t_front_nm, u.t_rear_nm);
//!     }
//! }
//! assert!((x.t_s - 3.0).abs() < 1e-9 && x.v_mps > 5.0);
//! # Ok::<(), ecodrive::Error>(())
//! ```

use crate::car::Car;
use crate::models::{PlantInput, PlantState};
use crate::mpc::fallback::car_following_input;
use crate::mpc::{Measured, Plan, PlanSource, Prediction, UpdateRecord};
use crate::scenario::Road;

/// An eco-driving controller that a simulator loop calls once per update.
pub trait Controller: Send {
    /// Plan from time `t_s` (s) and the measured state: the inputs to
    /// apply from now on, one per step of the car's `dt_s`, until the next
    /// update. `prediction` is the lead's predicted rear bumper and speed
    /// at k = 0..=n (k = 0 is now); `road` the road ahead.
    fn update(
        &mut self,
        t_s: f64,
        measured: &Measured,
        prediction: &Prediction,
        road: &Road,
    ) -> Plan;

    /// Forget everything learnt from earlier updates (warm starts, the
    /// previous plan): after an intervention from outside, such as a
    /// safety brake, or a jump in the measured state.
    fn reset(&mut self);

    /// What the last update did (solve status, time, iterations), where
    /// the controller keeps such a record.
    fn last_record(&self) -> Option<&UpdateRecord> {
        None
    }
}

/// The safe car-following law (the Intelligent Driver Model with the
/// controller's limits, red stop lines as stopped cars, the 1:1
/// rule-based split; [`crate::mpc::fallback`]) as a [`Controller`].
///
/// Its plan rolls the law forward over the horizon on the car's plant
/// against the prediction. A closed loop that can evaluate the law at every
/// step on the measured state should do so instead (the MPC's fallback in
/// [`crate::sim::ClosedLoop`] does).
#[derive(Debug, Clone)]
pub struct CarFollowing {
    car: Car,
}

impl CarFollowing {
    /// The car-following law of `car`'s preset.
    pub fn new(car: &Car) -> Self {
        Self { car: car.clone() }
    }
}

impl Controller for CarFollowing {
    fn update(
        &mut self,
        t_s: f64,
        measured: &Measured,
        prediction: &Prediction,
        road: &Road,
    ) -> Plan {
        let cfg = self.car.config();
        let plant = self.car.plant();
        let dt = cfg.controller.dt_s;
        let n = prediction.rear_m.len().saturating_sub(1);
        let mut x = PlantState {
            t_s,
            d_m: measured.d_m,
            v_mps: measured.v_mps,
            soc: measured.soc,
        };
        let mut inputs: Vec<PlantInput> = Vec::with_capacity(n);
        let (mut positions_m, mut speeds_mps) = (vec![x.d_m], vec![x.v_mps]);
        for k in 0..n {
            let u = car_following_input(
                cfg,
                plant,
                road,
                x.t_s,
                x.d_m,
                x.v_mps,
                prediction.rear_m[k],
                prediction.v_mps[k],
            );
            x = plant.step(&x, &u, road.grade_at(x.d_m), dt).next;
            inputs.push(u);
            positions_m.push(x.d_m);
            speeds_mps.push(x.v_mps);
        }
        Plan {
            t0_s: t_s,
            inputs,
            positions_m,
            speeds_mps,
            source: PlanSource::CarFollowing,
        }
    }

    fn reset(&mut self) {}
}
