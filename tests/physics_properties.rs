//! Property tests of physics invariants (issue #15): the plant step's
//! energy balance and bounds, the motor maps' losses, the optimal split
//! against the 1:1 rule, the torque-rate allocation and the gap guard's
//! promise.

use ecodrive::config::VehicleConfig;
use ecodrive::models::{Plant, PlantInput, PlantState};
use ecodrive::sim::allocation::allocate;
use ecodrive::sim::GapGuard;
use ecodrive::Car;
use proptest::prelude::*;
use std::sync::OnceLock;

fn car() -> &'static Car {
    static CAR: OnceLock<Car> = OnceLock::new();
    CAR.get_or_init(|| Car::new(VehicleConfig::builtin().unwrap()).unwrap())
}

fn plant() -> &'static Plant {
    car().plant()
}

/// The highest speed the car is specified for, m/s.
fn v_top() -> f64 {
    car().config().controller.v_max_mps
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// One plant step: the battery supplies both motors and the auxiliaries
    /// (P_bat = P_f + P_r + P_aux), the SOC falls when the battery
    /// discharges and rises when it charges and stays in [0, 1], the Joule
    /// heat is ≥ 0, the applied inputs stay within the envelopes and the
    /// brake limit, and the position advances by dt·v (Euler).
    #[test]
    fn plant_step_energy_balance_and_bounds(
        v in 0.0f64..1.0,
        soc in 0.02f64..0.99,
        tf in -1.0f64..1.0,
        tr in -1.0f64..1.0,
        brake in 0.0f64..20_000.0,
        grade in -0.08f64..0.08,
    ) {
        let p = plant();
        let v = v * v_top();
        let x = PlantState { t_s: 0.0, d_m: 100.0, v_mps: v, soc, temp_c: 25.0 };
        let w = p.drivetrain.omega(v);
        let ((fmin, fmax), (rmin, rmax)) = p.drivetrain.envelopes(w);
        let tf = if tf >= 0.0 { tf * fmax } else { -tf * fmin };
        let tr = if tr >= 0.0 { tr * rmax } else { -tr * rmin };
        let u = PlantInput { t_front_nm: tf, t_rear_nm: tr, brake_n: brake };
        let r = p.step(&x, &u, grade, 0.1);
        let aux = p.aux_power_w(x.temp_c);
        prop_assert!((r.p_bat_w - (r.p_front_w + r.p_rear_w + aux)).abs() <= 1e-6 * (1.0 + r.p_bat_w.abs()));
        prop_assert!(r.heat_w >= -1e-9, "heat {}", r.heat_w);
        prop_assert!((0.0..=1.0).contains(&r.next.soc), "soc {}", r.next.soc);
        if r.p_bat_w > 1e-6 {
            prop_assert!(r.next.soc <= soc, "discharging raised the SOC");
        } else if r.p_bat_w < -1e-6 {
            prop_assert!(r.next.soc >= soc, "charging lowered the SOC");
        }
        prop_assert!(r.applied.t_front_nm >= fmin - 1e-9 && r.applied.t_front_nm <= fmax + 1e-9);
        prop_assert!(r.applied.t_rear_nm >= rmin - 1e-9 && r.applied.t_rear_nm <= rmax + 1e-9);
        prop_assert!(r.applied.brake_n >= 0.0 && r.applied.brake_n <= p.drivetrain.brake_max_n + 1e-9);
        prop_assert_eq!(r.next.d_m, x.d_m + 0.1 * v);
        prop_assert!(r.next.v_mps >= 0.0 && r.next.v_mps.is_finite());
    }

    /// The motor maps never create energy: the loss P_map − ω·T is ≥ 0
    /// over the envelope; it grows with |T| on either side of zero, so the
    /// electric power grows with a motoring torque. (It need not with a
    /// regenerating one: at low speed the copper loss of a braking torque
    /// exceeds its mechanical power, e.g. the rear motor at 4.6 rad/s draws
    /// 276 W at −22.8 N·m and 86 W at zero torque.)
    #[test]
    fn motor_losses_are_non_negative_and_power_grows_with_torque(
        v in 0.01f64..1.0,
        a in -1.0f64..1.0,
        b in -1.0f64..1.0,
        front in any::<bool>(),
    ) {
        let d = &plant().drivetrain;
        let w = d.omega(v * v_top());
        let (m, (lo, hi)) = if front {
            (&d.front, d.envelopes(w).0)
        } else {
            (&d.rear, d.envelopes(w).1)
        };
        let t = |s: f64| if s >= 0.0 { s * hi } else { -s * lo };
        let (t1, t2) = (t(a.min(b)), t(a.max(b)));
        prop_assert!(m.loss_w(w, t1) >= -1e-9, "loss {} at ({w}, {t1})", m.loss_w(w, t1));
        // same side of zero: the larger |T| loses at least as much
        if t1 * t2 >= 0.0 {
            let (small, large) = if t1.abs() <= t2.abs() { (t1, t2) } else { (t2, t1) };
            prop_assert!(
                m.loss_w(w, large) >= m.loss_w(w, small) - 1e-6,
                "loss({w}, {large}) = {} < loss({w}, {small}) = {}", m.loss_w(w, large), m.loss_w(w, small)
            );
        }
        if t1 >= 0.0 {
            prop_assert!(m.power_w(w, t2) >= m.power_w(w, t1) - 1e-6);
        }
    }

    /// The instantaneous optimal split delivers the 1:1 rule's total torque
    /// and brake, same-signed, and never needs more traction power on the
    /// maps than the rule.
    #[test]
    fn optimal_split_is_never_worse_than_the_rule(v in 0.5f64..1.0, force in -8000.0f64..6000.0) {
        let d = &plant().drivetrain;
        let v = v * v_top();
        let w = d.omega(v);
        let rule = d.rule_split(v, force);
        let best = d.optimal_split(v, force);
        prop_assert!((best.t_front_nm + best.t_rear_nm - rule.t_front_nm - rule.t_rear_nm).abs() < 1e-6);
        prop_assert_eq!(best.brake_n, rule.brake_n);
        prop_assert!(best.t_front_nm * best.t_rear_nm >= -1e-9);
        prop_assert!(
            d.traction_power_w(w, best.t_front_nm, best.t_rear_nm)
                <= d.traction_power_w(w, rule.t_front_nm, rule.t_rear_nm) + 1e-9
        );
    }

    /// The torque allocation keeps each motor within its rate box around
    /// the previous torque, and accounts for every N·m of the planned total:
    /// delivered, made up by the friction brake (braking), or reported
    /// (traction).
    #[test]
    fn allocation_keeps_the_rate_box_and_the_total(
        v in 0.0f64..1.0,
        pf in -100.0f64..100.0,
        pr in -100.0f64..100.0,
        uf in -150.0f64..150.0,
        ur in -150.0f64..150.0,
        resplit in any::<bool>(),
    ) {
        let d = &plant().drivetrain;
        let w = d.omega(v * v_top());
        let ((fmin, fmax), (rmin, rmax)) = d.envelopes(w);
        let prev = (pf.clamp(fmin, fmax), pr.clamp(rmin, rmax));
        let u = PlantInput { t_front_nm: uf, t_rear_nm: ur, brake_n: 0.0 };
        let r = 15.0;
        let a = allocate(d, w, &u, prev, r, resplit);
        let inside = |t: f64, p: f64, lo: f64, hi: f64| {
            (t - p).abs() <= r + 1e-9 || (t >= lo - 1e-9 && t <= hi + 1e-9 && (p < lo || p > hi))
        };
        prop_assert!(inside(a.input.t_front_nm, prev.0, fmin, fmax), "{a:?}");
        prop_assert!(inside(a.input.t_rear_nm, prev.1, rmin, rmax), "{a:?}");
        let total = uf + ur;
        let applied = a.input.t_front_nm + a.input.t_rear_nm;
        prop_assert!((total - applied - a.shortfall_nm).abs() < 1e-9);
        let made_up = (-a.shortfall_nm).max(0.0) * d.ratio_per_m;
        prop_assert!((a.input.brake_n - made_up).abs() < 1e-6);
    }

    /// The gap guard's promise: from a state it lets through, braking at
    /// the ego's deceleration keeps the gap ≥ g_hard at every plant step
    /// whatever the lead does within its assumed braking (here: a random
    /// acceleration in [−b_lead, 2] m/s² each step).
    #[test]
    fn an_allowed_step_keeps_the_hard_gap_against_any_admissible_lead(
        gap in 0.5f64..40.0,
        v_ego in 0.0f64..25.0,
        dv_next in -0.6f64..0.3,
        v_lead in 0.0f64..25.0,
        lead_acc in proptest::collection::vec(-6.0f64..2.0, 400),
    ) {
        let g = GapGuard { gap_hard_m: 0.5, ego_decel_mps2: 6.0, lead_decel_mps2: 6.0, dt_s: 0.1 };
        let v_next = (v_ego + dv_next).max(0.0);
        prop_assume!(g.allows(gap, v_ego, v_next, v_lead, 0.0));
        let dt = 0.1;
        // the step with the allowed input, then emergency braking
        let (mut d_e, mut v_e) = (0.0, v_ego);
        let (mut d_l, mut v_l) = (gap, v_lead);
        for (k, &a) in lead_acc.iter().enumerate() {
            let v_e_next = if k == 0 { v_next } else { (v_e - 6.0 * dt).max(0.0) };
            d_e += dt * v_e;
            v_e = v_e_next;
            // the lead: constant acceleration over the step, never reversing
            let t_stop = if a < 0.0 { (v_l / -a).min(dt) } else { dt };
            d_l += v_l * t_stop + 0.5 * a * t_stop * t_stop;
            v_l = (v_l + a * dt).max(0.0);
            prop_assert!(d_l - d_e >= 0.5 - 1e-9, "step {k}: gap {}", d_l - d_e);
        }
    }
}
