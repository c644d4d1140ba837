//! Battery pack: equivalent-resistance (Rint) model (SPEC §3).
//!
//! `I = (U_oc − sqrt(U_oc² − 4·P·R_b)) / (2·R_b)`,
//! `SOC(k+1) = SOC(k) − I·dt / C_bat`. Positive power and current
//! discharge the battery. `U_oc(SOC)` is a tabulated open-circuit voltage.

use super::ModelError;
use crate::config::BatteryParams;
use crate::maps::motor_map_interp1 as interp1;

/// The battery model.
#[derive(Debug, Clone, PartialEq)]
pub struct Battery {
    /// Parameters.
    pub params: BatteryParams,
}

impl Battery {
    /// Wrap validated parameters.
    pub fn new(params: BatteryParams) -> Self {
        Self { params }
    }

    /// Capacity C_bat, A·s.
    pub fn capacity_as(&self) -> f64 {
        self.params.capacity_ah * 3600.0
    }

    /// Open-circuit voltage at `soc` (fraction), V (table clamped to its ends).
    pub fn ocv_v(&self, soc: f64) -> f64 {
        interp1(&self.params.ocv_soc, &self.params.ocv_v, soc)
    }

    /// Internal resistance R_b at `soc`, Ω (constant in this model).
    pub fn resistance_ohm(&self, _soc: f64) -> f64 {
        self.params.resistance_ohm
    }

    /// The Rint model's largest deliverable terminal power U_oc²/(4·R_b), W.
    pub fn rint_max_power_w(&self, soc: f64) -> f64 {
        let u = self.ocv_v(soc);
        u * u / (4.0 * self.resistance_ohm(soc))
    }

    /// Discharge power limit at `soc`, W: the configured limit, reduced to
    /// `power_margin`·U_oc²/(4·R_b) where that is lower.
    pub fn discharge_limit_w(&self, soc: f64) -> f64 {
        self.params
            .power_discharge_max_w
            .min(self.params.power_margin * self.rint_max_power_w(soc))
    }

    /// Charge power limit, W (negative: P_bat ≥ this).
    pub fn charge_limit_w(&self) -> f64 {
        -self.params.power_charge_max_w
    }

    /// Current for terminal power `power_w` at `soc`, A (positive discharges).
    pub fn current_a(&self, power_w: f64, soc: f64) -> Result<f64, ModelError> {
        let u = self.ocv_v(soc);
        let r = self.resistance_ohm(soc);
        let disc = u * u - 4.0 * power_w * r;
        if disc < 0.0 {
            return Err(ModelError::BatteryPower {
                power_w,
                max_w: self.rint_max_power_w(soc),
            });
        }
        Ok((u - disc.sqrt()) / (2.0 * r))
    }

    /// SOC after drawing `power_w` for `dt_s` seconds from `soc`, and the
    /// current, (fraction, A).
    pub fn step(&self, soc: f64, power_w: f64, dt_s: f64) -> Result<(f64, f64), ModelError> {
        let i = self.current_a(power_w, soc)?;
        Ok((soc - i * dt_s / self.capacity_as(), i))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bat() -> Battery {
        Battery::new(BatteryParams::default())
    }

    #[test]
    fn ocv_at_08_is_384_v() {
        assert!((bat().ocv_v(0.8) - 384.0).abs() < 1e-9);
    }

    #[test]
    fn current_satisfies_power_balance() {
        let b = bat();
        for p in [-60e3, -1e3, 0.0, 5e3, 80e3] {
            let i = b.current_a(p, 0.8).unwrap();
            // Terminal power = U_oc·I − R·I².
            assert!((384.0 * i - 0.228 * i * i - p).abs() < 1e-6 * p.abs().max(1.0));
        }
    }

    #[test]
    fn limits_keep_square_root_inside_domain() {
        let b = bat();
        for soc in [0.0, 0.3, 0.8, 1.0] {
            let lim = b.discharge_limit_w(soc);
            assert!(lim <= 0.8 * b.rint_max_power_w(soc) + 1e-9);
            assert!(b.current_a(lim, soc).is_ok());
        }
        assert!(b.current_a(2.0 * b.rint_max_power_w(0.8), 0.8).is_err());
    }

    #[test]
    fn soc_decreases_when_discharging() {
        let b = bat();
        let (s, i) = b.step(0.8, 20e3, 1.0).unwrap();
        assert!(i > 0.0 && s < 0.8);
        let (s, i) = b.step(0.8, -20e3, 1.0).unwrap();
        assert!(i < 0.0 && s > 0.8);
    }
}
