//! The plant: the simulated car advanced one step with the interpolated
//! motor maps (never the polynomial surrogate), SPEC §6.
//!
//! Explicit Euler, as the controller's model: `d ← d + dt·v`,
//! `v ← max(0, v + dt·a)` (brakes hold a car at rest),
//! `SOC ← SOC − dt·I/C_bat`, pack temperature
//! `T ← T + dt·(I²·R_b + Q_thermostat − G·(T − T_amb))/C` (all at the
//! step's start). Inputs outside their limits are clamped and
//! the clamping is reported in [`PlantStep`], never silent.

use super::{Battery, Drivetrain, Vehicle};

/// The car's state.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PlantState {
    /// Time, s.
    pub t_s: f64,
    /// Front-bumper position along the route, m.
    pub d_m: f64,
    /// Speed, m/s (≥ 0).
    pub v_mps: f64,
    /// State of charge, fraction.
    pub soc: f64,
    /// Pack temperature, °C.
    pub temp_c: f64,
}

/// Reference temperature of the plant state's default, °C.
pub const REFERENCE_TEMPERATURE_C: f64 = 25.0;

impl Default for PlantState {
    /// At rest at the origin, SOC 0, pack at [`REFERENCE_TEMPERATURE_C`].
    fn default() -> Self {
        Self {
            t_s: 0.0,
            d_m: 0.0,
            v_mps: 0.0,
            soc: 0.0,
            temp_c: REFERENCE_TEMPERATURE_C,
        }
    }
}

/// One step of the battery's electrical and thermal state.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BatteryStep {
    /// SOC at the end of the step.
    pub soc: f64,
    /// Pack temperature at the end of the step, °C.
    pub temp_c: f64,
    /// Current, A (positive discharges).
    pub i_a: f64,
    /// Open-circuit voltage at the step's start, V.
    pub u_oc_v: f64,
    /// Joule heat I²·R_b, W.
    pub heat_w: f64,
}

/// The inputs applied over one step.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct PlantInput {
    /// Front motor torque, N·m (positive propels).
    pub t_front_nm: f64,
    /// Rear motor torque, N·m (positive propels).
    pub t_rear_nm: f64,
    /// Friction brake force, N (≥ 0).
    pub brake_n: f64,
}

impl From<super::drivetrain::Split> for PlantInput {
    /// The torques and brake force of a split (what it could not deliver,
    /// `unmet_n`, is not an input).
    fn from(s: super::drivetrain::Split) -> Self {
        Self {
            t_front_nm: s.t_front_nm,
            t_rear_nm: s.t_rear_nm,
            brake_n: s.brake_n,
        }
    }
}

/// Result of one plant step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PlantStep {
    /// State at the end of the step.
    pub next: PlantState,
    /// Inputs actually applied (after clamping to the limits).
    pub applied: PlantInput,
    /// Acceleration over the step, m/s² (before the v ≥ 0 clamp).
    pub a_mps2: f64,
    /// Motor speed, rad/s.
    pub omega_radps: f64,
    /// Front motor electric power, W.
    pub p_front_w: f64,
    /// Rear motor electric power, W.
    pub p_rear_w: f64,
    /// Battery terminal power P_trac + P_aux, W (positive discharges).
    pub p_bat_w: f64,
    /// Battery current, A.
    pub i_bat_a: f64,
    /// Open-circuit voltage at the step's start, V (chemical power U_oc·I).
    pub u_oc_v: f64,
    /// Joule heat I²·R_b in the pack, W.
    pub heat_w: f64,
    /// Auxiliary load included in `p_bat_w` (constant, cabin HVAC, pack
    /// heater/cooler), W.
    pub aux_w: f64,
    /// An input was outside its envelope or limit and was clamped.
    pub clamped: bool,
    /// The battery power limit bound the step (power was reduced).
    pub power_limited: bool,
    /// The motor speed is beyond a map's grid (losses extrapolated flat).
    pub off_map: bool,
}

/// The simulated car.
#[derive(Debug, Clone)]
pub struct Plant {
    /// Longitudinal dynamics.
    pub vehicle: Vehicle,
    /// Motors and ratio.
    pub drivetrain: Drivetrain,
    /// Battery pack.
    pub battery: Battery,
    /// Ambient temperature and cabin HVAC.
    pub environment: crate::config::EnvironmentParams,
}

impl Plant {
    /// Ambient temperature, °C.
    pub fn ambient_c(&self) -> f64 {
        self.environment.ambient_temperature_c
    }

    /// Pack temperature at the start of a run, °C.
    pub fn initial_temperature_c(&self) -> f64 {
        self.battery.initial_temperature_c(self.ambient_c())
    }

    /// Auxiliary load at pack temperature `temp_c`: the constant
    /// `battery.aux_power_w`, the cabin HVAC at the ambient and the pack's
    /// heater/cooler, W.
    pub fn aux_power_w(&self, temp_c: f64) -> f64 {
        self.battery.params.aux_power_w
            + self.environment.cabin.power_w(self.ambient_c())
            + self.battery.thermal_aux_w(temp_c)
    }

    /// Draw `p_bat_w` (within the limits) for `dt_s` from (`soc`, `temp_c`).
    /// Outside the Rint domain the state is held and the current is 0 (the
    /// limits keep callers inside it).
    pub fn battery_step(&self, soc: f64, temp_c: f64, p_bat_w: f64, dt_s: f64) -> BatteryStep {
        let b = &self.battery;
        let (soc_next, i) = b.step(soc, temp_c, p_bat_w, dt_s).unwrap_or((soc, 0.0));
        let heat = b.joule_heat_w(i, soc, temp_c);
        BatteryStep {
            soc: soc_next,
            temp_c: b.temperature_next(temp_c, heat, self.ambient_c(), dt_s),
            i_a: i,
            u_oc_v: b.ocv_v(soc, temp_c),
            heat_w: heat,
        }
    }
}

impl Plant {
    /// Advance `state` by `dt_s` with inputs `input` on grade `grade_rad`.
    pub fn step(
        &self,
        state: &PlantState,
        input: &PlantInput,
        grade_rad: f64,
        dt_s: f64,
    ) -> PlantStep {
        let dt = &self.drivetrain;
        let omega = dt.omega(state.v_mps);
        let ((fmin, fmax), (rmin, rmax)) = dt.envelopes(omega);
        let mut applied = PlantInput {
            t_front_nm: input.t_front_nm.clamp(fmin, fmax),
            t_rear_nm: input.t_rear_nm.clamp(rmin, rmax),
            brake_n: input.brake_n.clamp(0.0, dt.brake_max_n),
        };
        let mut clamped = applied != *input;
        let off_map = omega > dt.front.speed_max() || omega > dt.rear.speed_max();
        let aux = self.aux_power_w(state.temp_c);
        let mut p_front = dt.front.power_w(omega, applied.t_front_nm);
        let mut p_rear = dt.rear.power_w(omega, applied.t_rear_nm);
        let (lo, hi) = (
            self.battery.charge_limit_w(state.soc, state.temp_c),
            self.battery.discharge_limit_w(state.soc, state.temp_c),
        );
        let mut power_limited = false;
        let p_total = p_front + p_rear + aux;
        if p_total > hi || p_total < lo {
            // Scale both torques back until the battery limit holds
            // (bisection on a common factor; power is monotone in it
            // where it matters). Regen beyond the charge limit is replaced
            // by friction braking, which keeps the deceleration.
            power_limited = true;
            let target = if p_total > hi { hi } else { lo };
            let (mut a, mut b) = (0.0, 1.0);
            for _ in 0..50 {
                let m = 0.5 * (a + b);
                let p = dt.front.power_w(omega, m * applied.t_front_nm)
                    + dt.rear.power_w(omega, m * applied.t_rear_nm)
                    + aux;
                if (p - target) * (p_total - target) > 0.0 {
                    b = m;
                } else {
                    a = m;
                }
            }
            let k = a;
            let removed = (1.0 - k) * (applied.t_front_nm + applied.t_rear_nm);
            applied.t_front_nm *= k;
            applied.t_rear_nm *= k;
            if removed < 0.0 {
                applied.brake_n = (applied.brake_n - removed * dt.ratio_per_m).min(dt.brake_max_n);
            }
            p_front = dt.front.power_w(omega, applied.t_front_nm);
            p_rear = dt.rear.power_w(omega, applied.t_rear_nm);
            clamped = true;
        }
        let p_bat = p_front + p_rear + aux;
        // Within the limits the Rint square root is always defined.
        let bs = self.battery_step(state.soc, state.temp_c, p_bat, dt_s);
        let a = self.vehicle.acceleration(
            applied.t_front_nm,
            applied.t_rear_nm,
            applied.brake_n,
            state.v_mps,
            grade_rad,
        );
        let next = PlantState {
            t_s: state.t_s + dt_s,
            d_m: state.d_m + dt_s * state.v_mps,
            v_mps: (state.v_mps + dt_s * a).max(0.0),
            soc: bs.soc,
            temp_c: bs.temp_c,
        };
        PlantStep {
            next,
            applied,
            a_mps2: a,
            omega_radps: omega,
            p_front_w: p_front,
            p_rear_w: p_rear,
            p_bat_w: p_bat,
            i_bat_a: bs.i_a,
            u_oc_v: bs.u_oc_v,
            heat_w: bs.heat_w,
            aux_w: aux,
            clamped,
            power_limited,
            off_map,
        }
    }
}

impl Plant {
    /// Build the plant of a vehicle preset (loads both motor maps).
    pub fn from_config(cfg: &crate::config::VehicleConfig) -> Result<Self, crate::Error> {
        let preset = cfg
            .source_path
            .clone()
            .unwrap_or_else(|| std::path::PathBuf::from("<built-in>"));
        // The top motor speed the car reaches, n·v_max, rad/s.
        let omega_top = cfg.vehicle.ratio_per_m * cfg.controller.v_max_mps;
        let load = |which: &str, spec: &crate::config::MotorSpec| {
            let is_builtin = crate::maps::BUILTIN_MAPS
                .iter()
                .any(|(n, _)| *n == spec.map);
            let name = if is_builtin {
                spec.map.clone()
            } else {
                cfg.resolve_map_path(&spec.map).display().to_string()
            };
            let err = |source| crate::config::ConfigError::Motor {
                path: preset.clone(),
                field: format!("motors.{which}.map"),
                map: spec.map.clone(),
                source: Box::new(source),
            };
            let m = crate::maps::MotorMap::load(&name, spec.torque_scale, spec.speed_scale)
                .map_err(err)?;
            let top = m.speed.last().copied().unwrap_or(0.0);
            // The plant would extrapolate the map beyond its last speed.
            if top < omega_top * (1.0 - 1e-9) {
                return Err(err(crate::maps::MapError::Invalid {
                    path: std::path::PathBuf::from(&name),
                    field: "speed_rad_s".into(),
                    message: format!(
                        "the map ends at {top:.1} rad/s (× motors.{which}.speed_scale = {}), below the car's top motor speed n·v_max = {:.2} 1/m × {:.2} m/s = {omega_top:.1} rad/s (vehicle.ratio_per_m × controller.v_max_mps); raise motors.{which}.speed_scale to ≥ {:.3}, use a map that reaches {omega_top:.0} rad/s, or lower controller.v_max_mps to ≤ {:.2} m/s",
                        spec.speed_scale,
                        cfg.vehicle.ratio_per_m,
                        cfg.controller.v_max_mps,
                        spec.speed_scale * omega_top / top.max(1e-300),
                        top / cfg.vehicle.ratio_per_m,
                    ),
                }));
            }
            Ok(m)
        };
        Ok(Self {
            vehicle: Vehicle::new(cfg.vehicle.clone()),
            drivetrain: Drivetrain {
                front: load("front", &cfg.motors.front)?,
                rear: load("rear", &cfg.motors.rear)?,
                ratio_per_m: cfg.vehicle.ratio_per_m,
                brake_max_n: cfg.vehicle.brake_force_max_n,
            },
            battery: Battery::new(cfg.battery.clone(), cfg.base_dir.as_deref())?,
            environment: cfg.environment.clone(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::VehicleConfig;

    fn plant() -> Plant {
        Plant::from_config(&VehicleConfig::default()).unwrap()
    }

    #[test]
    fn cruise_battery_power_is_road_load_plus_losses() {
        let p = plant();
        let v = 15.0;
        let f = p.vehicle.road_load_n(v, 0.0);
        let t = f / p.drivetrain.ratio_per_m;
        let s = PlantState {
            v_mps: v,
            soc: 0.8,
            ..Default::default()
        };
        let u = PlantInput {
            t_front_nm: 0.5 * t,
            t_rear_nm: 0.5 * t,
            brake_n: 0.0,
        };
        let r = p.step(&s, &u, 0.0, 0.1);
        assert!(r.a_mps2.abs() < 1e-12);
        let w = p.drivetrain.omega(v);
        let losses = p.drivetrain.front.loss_w(w, 0.5 * t) + p.drivetrain.rear.loss_w(w, 0.5 * t);
        assert!(
            (r.p_bat_w - (f * v + losses)).abs() < 1e-6,
            "{} vs {}",
            r.p_bat_w,
            f * v + losses
        );
        assert!(losses > 0.0 && !r.clamped);
    }

    #[test]
    fn regeneration_returns_less_than_mechanical_power() {
        let p = plant();
        for v in [2.0, 8.0, 15.0, 19.9] {
            let w = p.drivetrain.omega(v);
            for motor in [&p.drivetrain.front, &p.drivetrain.rear] {
                let tmin = motor.envelope.min_at(w);
                for k in 1..=10 {
                    let t = tmin * k as f64 / 10.0;
                    let mech = -w * t; // mechanical power into the motor, W
                    let elec = -motor.power_w(w, t); // electric power returned, W
                    assert!(
                        elec <= mech + 1e-9,
                        "{} at v={v} T={t}: {elec} > {mech}",
                        motor.name
                    );
                }
            }
        }
    }

    #[test]
    fn torque_outside_envelope_is_clamped_and_reported() {
        let p = plant();
        let s = PlantState {
            v_mps: 10.0,
            soc: 0.8,
            ..Default::default()
        };
        let r = p.step(
            &s,
            &PlantInput {
                t_front_nm: 1e4,
                t_rear_nm: 0.0,
                brake_n: 0.0,
            },
            0.0,
            0.1,
        );
        assert!(r.clamped);
        assert!(
            r.applied.t_front_nm
                <= p.drivetrain.front.envelope.max_at(p.drivetrain.omega(10.0)) + 1e-9
        );
    }

    #[test]
    fn brakes_hold_a_car_at_rest() {
        let p = plant();
        let s = PlantState {
            v_mps: 0.05,
            soc: 0.8,
            ..Default::default()
        };
        let r = p.step(
            &s,
            &PlantInput {
                brake_n: 5000.0,
                ..Default::default()
            },
            0.0,
            0.1,
        );
        assert_eq!(r.next.v_mps, 0.0);
    }
}
