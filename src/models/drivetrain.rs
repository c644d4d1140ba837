//! The dual-motor drivetrain: both motors turn at ω = n·v; traction power
//! `P_f(ω, T_f) + P_r(ω, T_r)` on the plant maps; the torque-split rules
//! (SPEC §7): the fixed 1:1 rule with overflow, and the instantaneous
//! optimal split.

use crate::maps::{MotorMap, Polynomial};

/// How a net wheel-force demand is met at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Split {
    /// Front motor torque, N·m (positive propels).
    pub t_front_nm: f64,
    /// Rear motor torque, N·m (positive propels).
    pub t_rear_nm: f64,
    /// Friction brake force, N (≥ 0).
    pub brake_n: f64,
    /// Wheel force demanded but not delivered (the demand exceeded both
    /// motoring envelopes or the brake's limit), N; 0 when met.
    pub unmet_n: f64,
}

/// The two motors and the drivetrain ratio.
#[derive(Debug, Clone)]
pub struct Drivetrain {
    /// Front motor (induction motor by default).
    pub front: MotorMap,
    /// Rear motor (PMSM by default).
    pub rear: MotorMap,
    /// Lumped ratio n, 1/m.
    pub ratio_per_m: f64,
    /// Friction brake limit, N.
    pub brake_max_n: f64,
}

/// Feasible front torques for a same-sign split of `total` at ω, given the
/// two envelopes `(t_min, t_max)`; `None` if `total` is outside their sum.
pub fn same_sign_interval(total: f64, front: (f64, f64), rear: (f64, f64)) -> Option<(f64, f64)> {
    if total >= 0.0 {
        let lo = (total - rear.1).max(0.0);
        let hi = total.min(front.1);
        (lo <= hi + 1e-9).then_some((lo, hi.max(lo)))
    } else {
        let lo = total.max(front.0);
        let hi = (total - rear.0).min(0.0);
        (lo <= hi + 1e-9).then_some((lo, hi.max(lo)))
    }
}

/// Minimise `cost(t_front)` over `[lo, hi]`: a dense scan (`samples` points)
/// followed by golden-section refinement around the best sample. Suited to
/// piecewise-smooth costs such as bilinear map interpolation.
pub fn minimize_1d(lo: f64, hi: f64, samples: usize, cost: impl Fn(f64) -> f64) -> (f64, f64) {
    if hi - lo < 1e-9 {
        return (lo, cost(lo));
    }
    let n = samples.max(3);
    let h = (hi - lo) / (n - 1) as f64;
    let (mut best_x, mut best_c) = (lo, cost(lo));
    for i in 1..n {
        let x = lo + h * i as f64;
        let c = cost(x);
        if c < best_c {
            best_x = x;
            best_c = c;
        }
    }
    let (mut a, mut b) = ((best_x - h).max(lo), (best_x + h).min(hi));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (cost(x1), cost(x2));
    for _ in 0..40 {
        if f1 < f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = cost(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = cost(x2);
        }
    }
    let (x, c) = if f1 < f2 { (x1, f1) } else { (x2, f2) };
    if c < best_c {
        (x, c)
    } else {
        (best_x, best_c)
    }
}

impl Drivetrain {
    /// Motor speed at vehicle speed `v_mps`, rad/s.
    pub fn omega(&self, v_mps: f64) -> f64 {
        self.ratio_per_m * v_mps
    }

    /// Envelopes at ω: ((front t_min, t_max), (rear t_min, t_max)), N·m.
    pub fn envelopes(&self, omega: f64) -> ((f64, f64), (f64, f64)) {
        (
            (
                self.front.envelope.min_at(omega),
                self.front.envelope.max_at(omega),
            ),
            (
                self.rear.envelope.min_at(omega),
                self.rear.envelope.max_at(omega),
            ),
        )
    }

    /// Electric traction power P_f + P_r on the plant maps, W.
    pub fn traction_power_w(&self, omega: f64, t_front: f64, t_rear: f64) -> f64 {
        self.front.power_w(omega, t_front) + self.rear.power_w(omega, t_rear)
    }

    /// Total motor torque at ω that the motors can deliver toward a wheel
    /// force `force_n` (N), and the friction brake force for the rest:
    /// (motor torque N·m, brake N, unmet N).
    fn motor_total_and_brake(&self, omega: f64, force_n: f64) -> (f64, f64, f64) {
        let ((fmin, fmax), (rmin, rmax)) = self.envelopes(omega);
        let t_req = force_n / self.ratio_per_m;
        if t_req >= 0.0 {
            let t = t_req.min(fmax + rmax);
            (t, 0.0, (t_req - t) * self.ratio_per_m)
        } else {
            let t = t_req.max(fmin + rmin);
            let brake_req = (t - t_req) * self.ratio_per_m;
            let brake = brake_req.min(self.brake_max_n);
            (t, brake, brake_req - brake)
        }
    }

    /// The fixed-ratio 1:1 rule (SPEC §7): the demand is split equally;
    /// a share beyond one motor's envelope goes to the other motor;
    /// braking beyond both motors' regeneration limits goes to the
    /// friction brake.
    pub fn rule_split(&self, v_mps: f64, force_n: f64) -> Split {
        let omega = self.omega(v_mps);
        let ((fmin, fmax), (rmin, rmax)) = self.envelopes(omega);
        let (t, brake_n, unmet_n) = self.motor_total_and_brake(omega, force_n);
        let half = 0.5 * t;
        // Overflow: each motor takes what the other could not.
        let tf = (t - half.clamp(rmin, rmax)).clamp(fmin, fmax);
        let tr = (t - tf).clamp(rmin, rmax);
        Split {
            t_front_nm: tf,
            t_rear_nm: tr,
            brake_n,
            unmet_n,
        }
    }

    /// Best same-sign split of the motor total torque `total` (N·m) at ω
    /// under the power model `power(front?, ω, T)`: (t_front, t_rear, power W).
    pub fn best_split_for_total(
        &self,
        omega: f64,
        total: f64,
        power: &dyn Fn(bool, f64, f64) -> f64,
    ) -> Option<(f64, f64, f64)> {
        let (fe, re) = self.envelopes(omega);
        let (lo, hi) = same_sign_interval(total, fe, re)?;
        let (tf, p) = minimize_1d(lo, hi, 101, |tf| {
            power(true, omega, tf) + power(false, omega, total - tf)
        });
        Some((tf, total - tf, p))
    }

    /// The instantaneous optimal split: the same motor total torque and
    /// friction brake as the rule, distributed between the motors to
    /// minimise P_f + P_r on the plant maps (same-sign torques).
    pub fn optimal_split(&self, v_mps: f64, force_n: f64) -> Split {
        let rule = self.rule_split(v_mps, force_n);
        let omega = self.omega(v_mps);
        let total = rule.t_front_nm + rule.t_rear_nm;
        let maps = |front: bool, w: f64, t: f64| {
            if front {
                self.front.power_w(w, t)
            } else {
                self.rear.power_w(w, t)
            }
        };
        match self.best_split_for_total(omega, total, &maps) {
            Some((tf, tr, p))
                if p <= self.traction_power_w(omega, rule.t_front_nm, rule.t_rear_nm) =>
            {
                Split {
                    t_front_nm: tf,
                    t_rear_nm: tr,
                    ..rule
                }
            }
            _ => rule,
        }
    }
}

/// How well a pair of surrogates ranks torque splits on the plant maps
/// (SPEC §11): for a grid of speeds and total torques in the reachable
/// region, the map power of the surrogates' best split minus the map's best.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SplitRanking {
    /// Grid points evaluated (with a non-trivial split interval).
    pub points: usize,
    /// Mean of map(surrogate's best split) − map's best, W (≥ 0).
    pub mean_excess_w: f64,
    /// Largest such excess, W.
    pub max_excess_w: f64,
    /// Mean excess in % of the map-best traction power magnitude.
    pub mean_excess_pct: f64,
    /// Mean gain of the map's best split over 1:1, W (what is at stake).
    pub mean_rule_gain_w: f64,
    /// Share of that gain the surrogate's split captures,
    /// Σ(rule − surrogate-best) / Σ(rule − map-best), -.
    pub captured_gain: f64,
}

impl Drivetrain {
    /// Evaluate the split ranking of the surrogates `front` and `rear`
    /// over speeds up to `omega_max` (rad/s) on an `n_omega` × `n_torque`
    /// grid of (ω, total torque) spanning both envelopes.
    pub fn split_ranking(
        &self,
        front: &Polynomial,
        rear: &Polynomial,
        omega_max: f64,
        n_omega: usize,
        n_torque: usize,
    ) -> SplitRanking {
        let maps = |f: bool, w: f64, t: f64| {
            if f {
                self.front.power_w(w, t)
            } else {
                self.rear.power_w(w, t)
            }
        };
        let sur = |f: bool, w: f64, t: f64| {
            if f {
                front.power_w(w, t)
            } else {
                rear.power_w(w, t)
            }
        };
        let (mut n, mut sum, mut max, mut sum_pct, mut gain_map, mut gain_sur) =
            (0usize, 0.0, 0.0f64, 0.0, 0.0, 0.0);
        for i in 1..n_omega {
            let w = omega_max * i as f64 / (n_omega - 1) as f64;
            let ((fmin, fmax), (rmin, rmax)) = self.envelopes(w);
            let (tlo, thi) = (fmin + rmin, fmax + rmax);
            for j in 0..n_torque {
                let total = tlo + (thi - tlo) * (j as f64 + 0.5) / n_torque as f64;
                let (Some(best), Some(s)) = (
                    self.best_split_for_total(w, total, &maps),
                    self.best_split_for_total(w, total, &sur),
                ) else {
                    continue;
                };
                let p_sur_on_map = self.traction_power_w(w, s.0, s.1);
                let rule = self.rule_split(w / self.ratio_per_m, total * self.ratio_per_m);
                let p_rule = self.traction_power_w(w, rule.t_front_nm, rule.t_rear_nm);
                let excess = (p_sur_on_map - best.2).max(0.0);
                n += 1;
                sum += excess;
                max = max.max(excess);
                sum_pct += 100.0 * excess / best.2.abs().max(1.0);
                gain_map += p_rule - best.2;
                gain_sur += p_rule - p_sur_on_map;
            }
        }
        let nf = n.max(1) as f64;
        SplitRanking {
            points: n,
            mean_excess_w: sum / nf,
            max_excess_w: max,
            mean_excess_pct: sum_pct / nf,
            mean_rule_gain_w: gain_map / nf,
            captured_gain: if gain_map > 0.0 {
                gain_sur / gain_map
            } else {
                1.0
            },
        }
    }
}

/// The controller's polynomial surrogates of both motors with their fit
/// reports.
#[derive(Debug, Clone)]
pub struct Surrogates {
    /// Front motor polynomial.
    pub front: Polynomial,
    /// Rear motor polynomial.
    pub rear: Polynomial,
    /// Front fit quality.
    pub front_fit: crate::maps::FitReport,
    /// Rear fit quality.
    pub rear_fit: crate::maps::FitReport,
}

impl Drivetrain {
    /// Fit both surrogates per `settings` over the region the car can reach
    /// (ω ≤ `speed_margin`·n·`v_max_mps`).
    pub fn fit_surrogates(
        &self,
        settings: &crate::config::SurrogateSettings,
        v_max_mps: f64,
    ) -> Surrogates {
        let w_fit = settings.speed_margin * self.ratio_per_m * v_max_mps;
        let fit = |m: &MotorMap| {
            Polynomial::fit_loss(
                m,
                settings.degree,
                w_fit,
                settings.samples_speed,
                settings.samples_torque,
            )
        };
        let (front, front_fit) = fit(&self.front);
        let (rear, rear_fit) = fit(&self.rear);
        Surrogates {
            front,
            rear,
            front_fit,
            rear_fit,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::VehicleConfig;
    use crate::models::Plant;

    fn dt() -> Drivetrain {
        Plant::from_config(&VehicleConfig::default())
            .unwrap()
            .drivetrain
    }

    #[test]
    fn rule_respects_envelopes_and_overflows() {
        let d = dt();
        for v in [1.0, 5.0, 10.0, 15.0, 20.0] {
            let w = d.omega(v);
            let ((fmin, fmax), (rmin, rmax)) = d.envelopes(w);
            for k in -20..=20 {
                let force = 600.0 * k as f64;
                let s = d.rule_split(v, force);
                assert!(s.t_front_nm <= fmax + 1e-9 && s.t_front_nm >= fmin - 1e-9);
                assert!(s.t_rear_nm <= rmax + 1e-9 && s.t_rear_nm >= rmin - 1e-9);
                assert!(s.brake_n >= 0.0);
                let delivered = d.ratio_per_m * (s.t_front_nm + s.t_rear_nm) - s.brake_n;
                assert!(
                    (delivered + s.unmet_n - force).abs() < 1e-6,
                    "force balance at v={v} F={force}"
                );
                let total = s.t_front_nm + s.t_rear_nm;
                let half = 0.5 * total;
                if half <= fmax && half <= rmax && half >= fmin && half >= rmin {
                    assert!(
                        (s.t_front_nm - s.t_rear_nm).abs() < 1e-9,
                        "1:1 when both fit"
                    );
                } else if total > 0.0 {
                    // The motor at its limit is saturated, the other takes the excess.
                    assert!(
                        (s.t_front_nm - fmax).abs() < 1e-9 || (s.t_rear_nm - rmax).abs() < 1e-9
                    );
                }
            }
        }
    }

    #[test]
    fn overflow_goes_to_the_front_when_the_rear_saturates() {
        let d = dt();
        let v = 3.0;
        let w = d.omega(v);
        let ((_, fmax), (_, rmax)) = d.envelopes(w);
        assert!(fmax > rmax);
        let total = 2.0 * rmax + 10.0;
        let s = d.rule_split(v, total * d.ratio_per_m);
        assert!((s.t_rear_nm - rmax).abs() < 1e-9);
        assert!((s.t_front_nm - (total - rmax)).abs() < 1e-9);
    }

    #[test]
    fn optimal_split_never_worse_than_rule() {
        let d = dt();
        for v in [2.0, 6.0, 11.0, 17.0] {
            for k in -10..=10 {
                let f = 500.0 * k as f64;
                let r = d.rule_split(v, f);
                let o = d.optimal_split(v, f);
                let w = d.omega(v);
                assert!(
                    d.traction_power_w(w, o.t_front_nm, o.t_rear_nm)
                        <= d.traction_power_w(w, r.t_front_nm, r.t_rear_nm) + 1e-9
                );
                assert!(o.t_front_nm * o.t_rear_nm >= -1e-9, "same sign");
                assert!((o.t_front_nm + o.t_rear_nm - r.t_front_nm - r.t_rear_nm).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn minimize_1d_finds_kinked_minimum() {
        let (x, c) = minimize_1d(-3.0, 5.0, 21, |x| (x - 1.234).abs() + 0.1 * x * x);
        assert!((x - 1.234).abs() < 1e-6 && c > 0.0, "{x}");
    }
}
