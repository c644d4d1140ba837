//! Battery pack: equivalent-resistance (Rint) model (SPEC §3) with a
//! lumped thermal state.
//!
//! `I = (U_oc − sqrt(U_oc² − 4·P·R_b)) / (2·R_b)`,
//! `SOC(k+1) = SOC(k) − I·dt / C_bat`. Positive power and current
//! discharge the battery. With the `cells` model (default) `U_oc` and `R_b`
//! come from a cell table ([`CellTable`]) at the pack's SOC and temperature:
//! `U_oc = n_s·U_cell`, `R_b = (n_s/n_p)·R_cell`, `C_bat = n_p·C_cell`, and
//! the cells' 10 s current limits bound the pack power. With `rint` they are
//! the fixed values of SPEC §9.
//!
//! Thermal state: `C·dT/dt = I²·R_b + Q_heater − Q_cooler − G·(T − T_amb)`
//! ([`Battery::temperature_next`]); the heater and cooler draw their electric
//! power as an auxiliary load ([`Battery::thermal_aux_w`]).

use super::cell::CellTable;
use super::ModelError;
use crate::config::{BatteryModel, BatteryParams};
use crate::maps::motor_map_interp1 as interp1;
use std::path::Path;
use std::sync::Arc;

/// The battery model.
#[derive(Debug, Clone, PartialEq)]
pub struct Battery {
    /// Parameters.
    pub params: BatteryParams,
    /// The cell table of the `cells` model (`None` for `rint`).
    pub cell: Option<Arc<CellTable>>,
}

impl Battery {
    /// Build the pack of validated parameters: loads the cell table of the
    /// `cells` model (a relative path is taken relative to `base_dir`).
    pub fn new(params: BatteryParams, base_dir: Option<&Path>) -> Result<Self, crate::Error> {
        let cell = match params.model {
            BatteryModel::Cells => Some(Arc::new(CellTable::load(&params.cells.cell, base_dir)?)),
            BatteryModel::Rint => None,
        };
        Ok(Self { params, cell })
    }

    fn counts(&self) -> (f64, f64) {
        (
            f64::from(self.params.cells.series),
            f64::from(self.params.cells.parallel),
        )
    }

    /// Capacity C_bat, A·s.
    pub fn capacity_as(&self) -> f64 {
        match &self.cell {
            Some(c) => self.counts().1 * c.capacity_ah * 3600.0,
            None => self.params.capacity_ah * 3600.0,
        }
    }

    /// Open-circuit voltage at `soc` (fraction) and pack temperature
    /// `temp_c` (°C), V (tables clamped to their ends).
    pub fn ocv_v(&self, soc: f64, temp_c: f64) -> f64 {
        match &self.cell {
            Some(c) => self.counts().0 * c.ocv_v(soc, temp_c),
            None => interp1(&self.params.ocv_soc, &self.params.ocv_v, soc),
        }
    }

    /// Internal resistance R_b at `soc` and `temp_c` (°C), Ω.
    pub fn resistance_ohm(&self, soc: f64, temp_c: f64) -> f64 {
        match &self.cell {
            Some(c) => {
                let (s, p) = self.counts();
                s / p * c.resistance_ohm(soc, temp_c)
            }
            None => self.params.resistance_ohm,
        }
    }

    /// The Rint model's largest deliverable terminal power U_oc²/(4·R_b), W.
    pub fn rint_max_power_w(&self, soc: f64, temp_c: f64) -> f64 {
        let u = self.ocv_v(soc, temp_c);
        u * u / (4.0 * self.resistance_ohm(soc, temp_c))
    }

    /// Discharge power limit at `soc`, `temp_c`, W: the configured limit,
    /// reduced to `power_margin`·U_oc²/(4·R_b) and to the cells' pulse
    /// discharge current limit where those are lower.
    pub fn discharge_limit_w(&self, soc: f64, temp_c: f64) -> f64 {
        let mut lim = self
            .params
            .power_discharge_max_w
            .min(self.params.power_margin * self.rint_max_power_w(soc, temp_c));
        if let Some(c) = &self.cell {
            let (s, p) = self.counts();
            let i = c.discharge_current_max_a(soc, temp_c);
            let r = c.resistance_ohm(soc, temp_c);
            let u = c.ocv_v(soc, temp_c);
            // terminal power at the limit current, the current capped at
            // the Rint maximum-power point
            let i = i.min(u / (2.0 * r));
            lim = lim.min(s * p * i * (u - r * i));
        }
        lim.max(0.0)
    }

    /// Charge power limit at `soc`, `temp_c`, W (negative: P_bat ≥ this):
    /// the configured limit, reduced to the cells' pulse charge current
    /// limit (lithium plating, upper voltage) where that is lower.
    pub fn charge_limit_w(&self, soc: f64, temp_c: f64) -> f64 {
        let mut lim = self.params.power_charge_max_w;
        if let Some(c) = &self.cell {
            let (s, p) = self.counts();
            let i = c.charge_current_max_a(soc, temp_c);
            lim = lim.min(s * p * i * (c.ocv_v(soc, temp_c) + c.resistance_ohm(soc, temp_c) * i));
        }
        -lim.max(0.0)
    }

    /// Current for terminal power `power_w` at `soc`, `temp_c`, A (positive
    /// discharges).
    pub fn current_a(&self, power_w: f64, soc: f64, temp_c: f64) -> Result<f64, ModelError> {
        let u = self.ocv_v(soc, temp_c);
        let r = self.resistance_ohm(soc, temp_c);
        let disc = u * u - 4.0 * power_w * r;
        if disc < 0.0 {
            return Err(ModelError::BatteryPower {
                power_w,
                max_w: self.rint_max_power_w(soc, temp_c),
            });
        }
        Ok((u - disc.sqrt()) / (2.0 * r))
    }

    /// SOC after drawing `power_w` for `dt_s` seconds from `soc` at
    /// `temp_c`, and the current, (fraction, A).
    pub fn step(
        &self,
        soc: f64,
        temp_c: f64,
        power_w: f64,
        dt_s: f64,
    ) -> Result<(f64, f64), ModelError> {
        let i = self.current_a(power_w, soc, temp_c)?;
        Ok((soc - i * dt_s / self.capacity_as(), i))
    }

    /// Heat capacity of the pack, J/K: `battery.thermal.heat_capacity_j_per_k`,
    /// else the cell table's × number of cells (for `rint` without a
    /// stated value: that of the default pack's cells).
    pub fn heat_capacity_j_per_k(&self) -> f64 {
        if let Some(c) = self.params.thermal.heat_capacity_j_per_k {
            return c;
        }
        let (s, p) = self.counts();
        let per_cell = match &self.cell {
            Some(c) => c.heat_capacity_j_per_k,
            None => CellTable::load(super::cell::DEFAULT_CELL, None)
                .map_or(0.0, |c| c.heat_capacity_j_per_k),
        };
        s * p * per_cell
    }

    /// Pack temperature at the start of a run, °C, in ambient `ambient_c`.
    pub fn initial_temperature_c(&self, ambient_c: f64) -> f64 {
        self.params.initial_temperature_c.unwrap_or(ambient_c)
    }

    /// Heater and cooler heat flows into the pack at `temp_c`, W
    /// (heater ≥ 0, cooler ≤ 0).
    fn thermostat_heat_w(&self, temp_c: f64) -> f64 {
        let th = &self.params.thermal;
        let mut q = 0.0;
        if th.heater_power_w > 0.0 && temp_c < th.heater_on_below_c {
            q += th.heater_power_w;
        }
        if th.cooler_power_w > 0.0 && temp_c > th.cooler_on_above_c {
            q -= th.cooler_power_w;
        }
        q
    }

    /// Electric power of the pack's heater and cooler at `temp_c`, W.
    pub fn thermal_aux_w(&self, temp_c: f64) -> f64 {
        let q = self.thermostat_heat_w(temp_c);
        if q >= 0.0 {
            q
        } else {
            -q / self.params.thermal.cooler_cop
        }
    }

    /// Joule heat I²·R_b at current `i_a`, `soc`, `temp_c`, W.
    pub fn joule_heat_w(&self, i_a: f64, soc: f64, temp_c: f64) -> f64 {
        i_a * i_a * self.resistance_ohm(soc, temp_c)
    }

    /// Pack temperature after `dt_s` (explicit Euler) with Joule heat
    /// `heat_w` in ambient `ambient_c`, °C.
    pub fn temperature_next(&self, temp_c: f64, heat_w: f64, ambient_c: f64, dt_s: f64) -> f64 {
        let c = self.heat_capacity_j_per_k();
        let q = heat_w + self.thermostat_heat_w(temp_c)
            - self.params.thermal.conductance_w_per_k * (temp_c - ambient_c);
        if c > 0.0 {
            temp_c + dt_s * q / c
        } else {
            temp_c
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bat() -> Battery {
        Battery::new(BatteryParams::default(), None).unwrap()
    }

    fn rint() -> Battery {
        Battery::new(
            BatteryParams {
                model: BatteryModel::Rint,
                ..BatteryParams::default()
            },
            None,
        )
        .unwrap()
    }

    #[test]
    fn rint_pack_is_spec_pack() {
        let b = rint();
        assert!((b.ocv_v(0.8, -10.0) - 384.0).abs() < 1e-9);
        assert_eq!(b.resistance_ohm(0.5, 40.0), 0.228);
        for p in [-60e3, -1e3, 0.0, 5e3, 80e3] {
            let i = b.current_a(p, 0.8, 25.0).unwrap();
            // Terminal power = U_oc·I − R·I².
            assert!((384.0 * i - 0.228 * i * i - p).abs() < 1e-6 * p.abs().max(1.0));
        }
    }

    #[test]
    fn default_pack_is_about_384_v_and_150_ah() {
        let b = bat();
        let u = b.ocv_v(0.8, 25.0);
        assert!((u - 384.0).abs() < 10.0, "{u}");
        let ah = b.capacity_as() / 3600.0;
        assert!((ah - 150.0).abs() < 5.0, "{ah}");
    }

    #[test]
    fn current_satisfies_power_balance() {
        let b = bat();
        for t in [-10.0, 25.0] {
            let (u, r) = (b.ocv_v(0.8, t), b.resistance_ohm(0.8, t));
            for p in [-20e3, -1e3, 0.0, 5e3, 80e3] {
                let i = b.current_a(p, 0.8, t).unwrap();
                assert!((u * i - r * i * i - p).abs() < 1e-6 * p.abs().max(1.0));
            }
        }
    }

    #[test]
    fn cold_limits_charge_power() {
        let b = bat();
        // |limit| at −10 °C below half of that at 25 °C (lithium plating).
        assert!(-b.charge_limit_w(0.8, -10.0) < 0.5 * -b.charge_limit_w(0.8, 25.0));
        assert!(b.charge_limit_w(0.5, 25.0) < 0.0);
        assert_eq!(b.charge_limit_w(1.0, 25.0), 0.0);
    }

    #[test]
    fn limits_keep_square_root_inside_domain() {
        for b in [bat(), rint()] {
            for t in [-20.0, 25.0, 45.0] {
                for soc in [0.0, 0.3, 0.8, 1.0] {
                    let lim = b.discharge_limit_w(soc, t);
                    assert!(lim <= 0.8 * b.rint_max_power_w(soc, t) + 1e-9);
                    assert!(b.current_a(lim, soc, t).is_ok());
                }
            }
            assert!(b
                .current_a(2.0 * b.rint_max_power_w(0.8, 25.0), 0.8, 25.0)
                .is_err());
        }
    }

    #[test]
    fn soc_decreases_when_discharging() {
        let b = bat();
        let (s, i) = b.step(0.8, 25.0, 20e3, 1.0).unwrap();
        assert!(i > 0.0 && s < 0.8);
        let (s, i) = b.step(0.8, 25.0, -20e3, 1.0).unwrap();
        assert!(i < 0.0 && s > 0.8);
    }
}
