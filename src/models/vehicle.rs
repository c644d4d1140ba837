//! Longitudinal vehicle dynamics (SPEC §1).
//!
//! `m·a = n·(T_f + T_r) − F_b − F_g − F_r − F_a` with the brake force
//! opposing motion, `F_g = m·g·sin φ`, `F_r = μ_r·m·g·cos φ·tanh(v/v_ε)`,
//! `F_a = ½·k_w·v²`, `k_w = C_D·ρ_a·A`.

use crate::config::VehicleParams;

/// The car's longitudinal model.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Parameters (mass, resistances, ratio).
    pub params: VehicleParams,
}

impl Vehicle {
    /// Wrap validated parameters.
    pub fn new(params: VehicleParams) -> Self {
        Self { params }
    }

    /// Resistive force F_g + F_r + F_a at speed `v_mps` (m/s) on grade
    /// `grade_rad` (rad, uphill positive), N. Positive opposes motion.
    pub fn road_load_n(&self, v_mps: f64, grade_rad: f64) -> f64 {
        let p = &self.params;
        let mg = p.mass_kg * p.gravity_mps2;
        mg * grade_rad.sin()
            + p.rolling_resistance * mg * grade_rad.cos() * (v_mps / p.v_eps_mps).tanh()
            + 0.5 * p.k_w() * v_mps * v_mps
    }

    /// Acceleration from the motor torques (N·m, positive propels), friction
    /// brake force (N, ≥ 0), speed (m/s) and grade (rad), m/s².
    pub fn acceleration(
        &self,
        t_front_nm: f64,
        t_rear_nm: f64,
        brake_n: f64,
        v_mps: f64,
        grade_rad: f64,
    ) -> f64 {
        let p = &self.params;
        (p.ratio_per_m * (t_front_nm + t_rear_nm) - brake_n - self.road_load_n(v_mps, grade_rad))
            / p.mass_kg
    }

    /// Inverse form: the net wheel force n·(T_f + T_r) − F_b needed for
    /// acceleration `a_mps2` at speed `v_mps` on grade `grade_rad`, N.
    pub fn required_force_n(&self, v_mps: f64, a_mps2: f64, grade_rad: f64) -> f64 {
        self.params.mass_kg * a_mps2 + self.road_load_n(v_mps, grade_rad)
    }

    /// Motor speed ω = n·v, rad/s.
    pub fn omega(&self, v_mps: f64) -> f64 {
        self.params.ratio_per_m * v_mps
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forward_and_inverse_forms_agree() {
        let veh = Vehicle::new(VehicleParams::default());
        for &(v, a, g) in &[(0.0, 1.0, 0.0), (12.0, -2.0, 0.03), (20.0, 0.5, -0.02)] {
            let f = veh.required_force_n(v, a, g);
            let t = f / veh.params.ratio_per_m / 2.0;
            assert!((veh.acceleration(t, t, 0.0, v, g) - a).abs() < 1e-12);
        }
    }

    #[test]
    fn brake_decelerates() {
        let veh = Vehicle::new(VehicleParams::default());
        let a0 = veh.acceleration(0.0, 0.0, 0.0, 10.0, 0.0);
        let a1 = veh.acceleration(0.0, 0.0, 1780.0, 10.0, 0.0);
        assert!((a0 - a1 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn at_rest_on_the_flat_needs_no_force() {
        let veh = Vehicle::new(VehicleParams::default());
        assert_eq!(veh.road_load_n(0.0, 0.0), 0.0);
        // Rolling resistance reaches its full value above v_eps.
        let full = 0.01 * 1780.0 * 9.81;
        let r = veh.road_load_n(1.0, 0.0) - 0.5 * veh.params.k_w();
        assert!((r - full).abs() < 1e-6 * full);
    }
}
