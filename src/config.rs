//! Vehicle presets and every default of ecodrive, in one place.
//!
//! A preset is a TOML file ([`VehicleConfig`]); the default preset
//! (`data/vehicles/default.toml`, SPEC §9) is embedded in the binary and any
//! field may be overridden by a user file (`--vehicle FILE`): missing fields
//! take their defaults, unknown fields are rejected. All defaults live in
//! the `impl Default` of each struct; serde's `#[serde(default)]` reads them
//! from there, so TOML, JSON and Rust literals agree.

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The default preset, as shipped (`data/vehicles/default.toml`).
pub const DEFAULT_PRESET_TOML: &str = include_str!("../data/vehicles/default.toml");

/// Most fit samples of the surrogate along one axis (the fit's matrix has
/// `samples_speed · samples_torque` rows).
pub const MAX_SURROGATE_SAMPLES: usize = 1000;

/// Current preset schema version.
pub const SCHEMA_VERSION: u32 = 1;

/// Error in a vehicle/controller configuration.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read vehicle preset {path}: {source}")]
    Io {
        /// File path.
        path: PathBuf,
        /// Underlying I/O error.
        source: std::io::Error,
    },
    /// The file is not valid TOML for a preset (syntax, type, unknown field).
    #[error("invalid vehicle preset {path}: {message}")]
    Parse {
        /// File path (or `<built-in>`).
        path: PathBuf,
        /// Parser message, which names the line and the field.
        message: String,
    },
    /// A field has a value outside its domain.
    #[error("invalid vehicle preset {path}: field `{field}` = {value}: expected {expected}")]
    Invalid {
        /// File path (or `<built-in>`).
        path: PathBuf,
        /// Dotted field name, e.g. `vehicle.mass_kg`.
        field: String,
        /// The offending value, printed.
        value: String,
        /// What was expected.
        expected: String,
    },
    /// A motor's map cannot be loaded or does not fit the car.
    #[error("invalid vehicle preset {path}: field `{field}` = \"{map}\": {source}")]
    Motor {
        /// File path (or `<built-in>`).
        path: PathBuf,
        /// Dotted field name, `motors.front.map` or `motors.rear.map`.
        field: String,
        /// The map reference as written in the preset.
        map: String,
        /// Why the map was refused.
        #[source]
        source: Box<crate::maps::MapError>,
    },
}

/// Longitudinal vehicle parameters (SPEC §1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleParams {
    /// Vehicle mass m, kg. Default 1780.
    pub mass_kg: f64,
    /// Gravitational acceleration g, m/s². Default 9.81.
    pub gravity_mps2: f64,
    /// Aerodynamic drag coefficient C_D, -. Default 0.306.
    pub drag_coefficient: f64,
    /// Air density ρ_a, kg/m³. Default 1.205.
    pub air_density_kgpm3: f64,
    /// Frontal area A, m². Default 2.2.
    pub frontal_area_m2: f64,
    /// Rolling resistance coefficient μ_r, -. Default 0.01.
    pub rolling_resistance: f64,
    /// Lumped drivetrain ratio n = final drive / tyre radius, 1/m
    /// (ω = n·v, wheel force = n·T). Default 22.91.
    pub ratio_per_m: f64,
    /// Smoothing speed v_ε of the rolling resistance `tanh(v/v_ε)`, m/s.
    /// Default 0.1.
    pub v_eps_mps: f64,
    /// Maximum motor speed ω_max, rad/s. Default 1400.
    pub omega_max_radps: f64,
    /// Maximum friction brake force F_b,max, N. Default 15000.
    pub brake_force_max_n: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        Self {
            mass_kg: 1780.0,
            gravity_mps2: 9.81,
            drag_coefficient: 0.306,
            air_density_kgpm3: 1.205,
            frontal_area_m2: 2.2,
            rolling_resistance: 0.01,
            ratio_per_m: 22.91,
            v_eps_mps: 0.1,
            omega_max_radps: 1400.0,
            brake_force_max_n: 15000.0,
        }
    }
}

impl VehicleParams {
    /// Wind resistance coefficient k_w = C_D·ρ_a·A, kg/m (F_a = ½·k_w·v²).
    pub fn k_w(&self) -> f64 {
        self.drag_coefficient * self.air_density_kgpm3 * self.frontal_area_m2
    }
}

/// Which motor map a motor uses, and how it is scaled to the vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorSpec {
    /// A built-in map name (`MC_AC75`, `MC_PM49`) or a path to a
    /// `motor-map/1` JSON file (relative paths are relative to the preset).
    pub map: String,
    /// Torque-axis scale factor (torques, envelope and losses scale
    /// together), -. Default 1.
    #[serde(default = "one")]
    pub torque_scale: f64,
    /// Speed-axis scale factor (speeds scale, losses scale with speed so the
    /// efficiency is preserved), -. Default 1.
    #[serde(default = "one")]
    pub speed_scale: f64,
}

fn one() -> f64 {
    1.0
}

/// A motor table as written in a preset: every field may be left out and
/// then takes the default of that motor ([`MotorsConfig::default`]).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct PartialMotorSpec {
    map: Option<String>,
    torque_scale: Option<f64>,
    speed_scale: Option<f64>,
}

impl PartialMotorSpec {
    fn or_defaults(self, d: MotorSpec) -> MotorSpec {
        MotorSpec {
            map: self.map.unwrap_or(d.map),
            torque_scale: self.torque_scale.unwrap_or(d.torque_scale),
            speed_scale: self.speed_scale.unwrap_or(d.speed_scale),
        }
    }
}

/// The `[motors]` table as written in a preset.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct PartialMotors {
    front: PartialMotorSpec,
    rear: PartialMotorSpec,
}

impl From<PartialMotors> for MotorsConfig {
    fn from(p: PartialMotors) -> Self {
        let d = MotorsConfig::default();
        Self {
            front: p.front.or_defaults(d.front),
            rear: p.rear.or_defaults(d.rear),
        }
    }
}

/// Both motors of the dual-motor drivetrain. In a preset, every field of
/// `[motors.front]` and `[motors.rear]` may be left out and takes that
/// motor's default (`[motors.rear]` with only `torque_scale = 0.8` keeps
/// the rear map `MC_PM49`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(from = "PartialMotors")]
pub struct MotorsConfig {
    /// Front axle motor (the induction motor by default: MC_AC75 × 0.75).
    pub front: MotorSpec,
    /// Rear axle motor (the PMSM by default: MC_PM49 × 0.6).
    pub rear: MotorSpec,
}

impl Default for MotorsConfig {
    fn default() -> Self {
        Self {
            front: MotorSpec {
                map: "MC_AC75".into(),
                torque_scale: 0.75,
                speed_scale: 1.0,
            },
            rear: MotorSpec {
                map: "MC_PM49".into(),
                torque_scale: 0.6,
                speed_scale: 1.0,
            },
        }
    }
}

/// Battery pack (SPEC §3): Rint model with a tabulated open-circuit voltage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BatteryParams {
    /// Capacity C_bat, A·h. Default 150.
    pub capacity_ah: f64,
    /// Internal resistance R_b, Ω. Default 0.228.
    pub resistance_ohm: f64,
    /// SOC breakpoints of the OCV table, fraction, strictly increasing,
    /// covering [0, 1].
    pub ocv_soc: Vec<f64>,
    /// Pack open-circuit voltage at each breakpoint, V, non-decreasing.
    /// Default: a 96-series NMC/graphite pack, 384 V at SOC 0.8 (see
    /// `docs/BATTERY.md`).
    pub ocv_v: Vec<f64>,
    /// Maximum discharge power at the terminals, W (positive). Default 140 kW.
    pub power_discharge_max_w: f64,
    /// Maximum charge power at the terminals, W (positive magnitude;
    /// P_bat ≥ −this). Default 80 kW.
    pub power_charge_max_w: f64,
    /// Fraction of the Rint model's maximum deliverable power
    /// U_oc²/(4·R_b) that the discharge limit may reach, so that the square
    /// root stays well inside its domain, -. Default 0.8.
    pub power_margin: f64,
    /// Auxiliary load P_aux, W. Default 0.
    pub aux_power_w: f64,
    /// Which pack model: `cells` (default: series × parallel cells with
    /// temperature-dependent tables, [`PackCells`]) or `rint` (the fixed
    /// `resistance_ohm`, `capacity_ah` and `ocv_soc`/`ocv_v` table of
    /// SPEC §9, independent of temperature).
    pub model: BatteryModel,
    /// Pack temperature at the start of a run, °C. Default: the ambient
    /// temperature (a car soaked at `environment.ambient_temperature_c`,
    /// 25 °C by default).
    pub initial_temperature_c: Option<f64>,
    /// The cells of the `cells` model.
    pub cells: PackCells,
    /// The lumped thermal model of the pack.
    pub thermal: PackThermal,
}

impl Default for BatteryParams {
    fn default() -> Self {
        // 96 cells in series of a representative NMC/graphite cell (3.30 V
        // empty, 4.00 V at SOC 0.8, 4.18 V full); see docs/BATTERY.md.
        Self {
            capacity_ah: 150.0,
            resistance_ohm: 0.228,
            ocv_soc: vec![0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0],
            ocv_v: vec![
                316.8, 331.2, 340.8, 348.48, 353.28, 358.08, 363.84, 370.56, 377.28, 384.0, 391.68,
                401.28,
            ],
            power_discharge_max_w: 140_000.0,
            power_charge_max_w: 80_000.0,
            power_margin: 0.8,
            aux_power_w: 0.0,
            model: BatteryModel::Cells,
            initial_temperature_c: None,
            cells: PackCells::default(),
            thermal: PackThermal::default(),
        }
    }
}

// ---- Battery temperature (issue #16): pack from cells, thermal model,
// ---- environment. Validated by `VehicleConfig::validate_thermal`.

/// The pack model of [`BatteryParams`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum BatteryModel {
    /// Series × parallel cells with U_oc(SOC, T), R(SOC, T) and the cells'
    /// current limits (`battery.cells`).
    #[default]
    Cells,
    /// The fixed Rint pack of SPEC §9 (`battery.resistance_ohm`,
    /// `battery.capacity_ah`, `battery.ocv_soc`/`ocv_v`).
    Rint,
}

/// The pack's cells (`[battery.cells]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PackCells {
    /// A built-in cell table (`LG_M50_ORegan2022`) or the path of an
    /// `ecodrive-cell/1` TOML file (relative to the preset).
    pub cell: String,
    /// Cells in series, -. Default 96 (384 V at SOC 0.8... see MODELS.md).
    pub series: u32,
    /// Cells in parallel, -. Default 30 (150 A·h with 5 A·h cells).
    pub parallel: u32,
}

impl Default for PackCells {
    fn default() -> Self {
        Self {
            cell: crate::models::cell::DEFAULT_CELL.into(),
            series: 96,
            parallel: 30,
        }
    }
}

/// Lumped thermal model of the pack (`[battery.thermal]`):
/// `C·dT/dt = I²·R_b + Q_heater − Q_cooler − G·(T − T_ambient)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PackThermal {
    /// Heat capacity C of the pack, J/K. Default: the cell table's
    /// heat capacity × number of cells.
    pub heat_capacity_j_per_k: Option<f64>,
    /// Conductance G between the pack and the ambient, W/K. Default 30.
    pub conductance_w_per_k: f64,
    /// Heater power (electric = heat), W; 0 = no heater. Default 0.
    pub heater_power_w: f64,
    /// The heater runs while the pack is below this, °C. Default 10.
    pub heater_on_below_c: f64,
    /// Heat the cooler removes, W; 0 = no cooler. Default 0.
    pub cooler_power_w: f64,
    /// The cooler runs while the pack is above this, °C. Default 35.
    pub cooler_on_above_c: f64,
    /// Cooler coefficient of performance (heat removed / electric power), -.
    /// Default 2.5.
    pub cooler_cop: f64,
}

impl Default for PackThermal {
    fn default() -> Self {
        Self {
            heat_capacity_j_per_k: None,
            conductance_w_per_k: 30.0,
            heater_power_w: 0.0,
            heater_on_below_c: 10.0,
            cooler_power_w: 0.0,
            cooler_on_above_c: 35.0,
            cooler_cop: 2.5,
        }
    }
}

/// The surroundings of the car (`[environment]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnvironmentParams {
    /// Ambient air temperature, °C. Default 25.
    pub ambient_temperature_c: f64,
    /// Cabin heating / air conditioning as an auxiliary load.
    pub cabin: CabinHvac,
}

impl Default for EnvironmentParams {
    fn default() -> Self {
        Self {
            ambient_temperature_c: 25.0,
            cabin: CabinHvac::default(),
        }
    }
}

/// Steady-state cabin HVAC load (`[environment.cabin]`): heat flow
/// `UA·(T_low − T_amb)` below the comfort band, `UA·(T_amb − T_high)` above
/// it, electric power = heat flow / COP (see docs/MODELS.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CabinHvac {
    /// Count the cabin HVAC load. Default false.
    pub enabled: bool,
    /// Lower edge of the comfort band (heating below), °C. Default 18.
    pub heat_below_c: f64,
    /// Upper edge of the comfort band (cooling above), °C. Default 24.
    pub cool_above_c: f64,
    /// Cabin conductance to the outside (shell and ventilation), W/K.
    /// Default 100.
    pub conductance_w_per_k: f64,
    /// Heater coefficient of performance, -. Default 1 (resistive PTC).
    pub heating_cop: f64,
    /// Air-conditioning coefficient of performance, -. Default 2.5.
    pub cooling_cop: f64,
}

impl Default for CabinHvac {
    fn default() -> Self {
        Self {
            enabled: false,
            heat_below_c: 18.0,
            cool_above_c: 24.0,
            conductance_w_per_k: 100.0,
            heating_cop: 1.0,
            cooling_cop: 2.5,
        }
    }
}

impl CabinHvac {
    /// Electric power of the cabin HVAC at ambient `t_amb_c`, W (0 when off).
    pub fn power_w(&self, t_amb_c: f64) -> f64 {
        if !self.enabled {
            return 0.0;
        }
        let heat = self.conductance_w_per_k * (self.heat_below_c - t_amb_c).max(0.0);
        let cool = self.conductance_w_per_k * (t_amb_c - self.cool_above_c).max(0.0);
        heat / self.heating_cop + cool / self.cooling_cop
    }
}

/// How the controller's polynomial motor surrogates are fitted (SPEC §2, §11).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SurrogateSettings {
    /// Total degree of the bivariate polynomial, -. Default 5 (the
    /// reference's choice).
    pub degree: u32,
    /// Fit region upper speed, as a multiple of the reachable motor speed
    /// n·v_max (the fit covers 0 ≤ ω ≤ this·n·v_max, capped at the map's
    /// last grid speed), -. Default 1.1.
    pub speed_margin: f64,
    /// Samples of the fit along the speed axis, -. Default 60.
    pub samples_speed: usize,
    /// Samples of the fit along the torque axis (from −regen to +motoring
    /// envelope at each speed), -. Default 61.
    pub samples_torque: usize,
}

impl Default for SurrogateSettings {
    fn default() -> Self {
        Self {
            degree: 5,
            speed_margin: 1.1,
            samples_speed: 60,
            samples_torque: 61,
        }
    }
}

/// Controller limits, car-following rules, weights and horizon (SPEC §4, §6, §9).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerSettings {
    /// Prediction horizon, s. Default 15.
    pub horizon_s: f64,
    /// Step length dt, s. Default 0.1.
    pub dt_s: f64,
    /// Interval between MPC updates, s. Default 1.
    pub update_interval_s: f64,
    /// Acceleration lower bound a_min, m/s². Default −3.
    pub a_min_mps2: f64,
    /// Acceleration upper bound a_max, m/s². Default 3.
    pub a_max_mps2: f64,
    /// Speed limit v_max where the route gives none, m/s. Default 20.
    pub v_max_mps: f64,
    /// Torque change rate limit ΔT_max per motor, N·m/s. Default 150.
    pub torque_rate_max_nmps: f64,
    /// Comfort jerk limit j_max (reported), m/s³. Default 3.
    pub jerk_max_mps3: f64,
    /// Maximum following distance d_max, m. Default 80.
    pub d_max_m: f64,
    /// Standstill gap d_min: the near band of car following keeps the
    /// bumper gap ≥ d_min + h_min·v (soft, SPEC §4), so d_min is the gap
    /// the car aims to keep when stopped behind the lead; also in the
    /// terminal gap d_min + h_head·v. Also accepted as `standstill_gap_m`.
    /// m, in [gap_hard_min_m, 20]. Default 1.
    #[serde(alias = "standstill_gap_m")]
    pub d_min_m: f64,
    /// Hard minimum bumper gap g_hard (SPEC §11): a hard row of the OCP and
    /// what the closed loop's gap guard keeps on the measured gap, m, in
    /// [0, 10]. Default 0.5.
    pub gap_hard_min_m: f64,
    /// Terminal time headway h_head (the gap the terminal cost aims at is
    /// d_min + h_head·v), s, in [h_min_s, 10]. Default 2.5.
    pub h_head_s: f64,
    /// Minimum moving time gap h_min: the time-headway part of the near
    /// band (soft), s, in [0, 5]. ISO 15622 asks ACC systems for a time gap
    /// ≥ 0.8 s in steady state; the reference's 0.5 s is the default, and
    /// every run reports the share of its moving time below h_min and below
    /// 1 s. Also accepted as `min_time_gap_s`. Default 0.5.
    #[serde(alias = "min_time_gap_s")]
    pub h_min_s: f64,
    /// Weights w1…w6 of the cost (SPEC §4).
    pub weights: Weights,
    /// Yellow counts as red for planning. Default true.
    pub yellow_is_red: bool,
}

/// Cost weights (SPEC §4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Weights {
    /// w1, on a² (s⁴/m²). Default 10^1.5.
    pub w1: f64,
    /// w2, on battery power (1/W). Default 1e-3.
    pub w2: f64,
    /// w3, on the terminal gap error (1/m²). Default 10.
    pub w3: f64,
    /// w4, on the terminal speed error (s²/m²). Default 100.
    pub w4: f64,
    /// w5, on the far-band slack s1² (1/m²). Default 1.
    pub w5: f64,
    /// w6, on the near-band slack s2² (1/m²). Default 1.
    pub w6: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Self {
            w1: 10f64.powf(1.5),
            w2: 1e-3,
            w3: 10.0,
            w4: 100.0,
            w5: 1.0,
            w6: 1.0,
        }
    }
}

impl Default for ControllerSettings {
    fn default() -> Self {
        Self {
            horizon_s: 15.0,
            dt_s: 0.1,
            update_interval_s: 1.0,
            a_min_mps2: -3.0,
            a_max_mps2: 3.0,
            v_max_mps: 20.0,
            torque_rate_max_nmps: 150.0,
            jerk_max_mps3: 3.0,
            d_max_m: 80.0,
            d_min_m: 1.0,
            gap_hard_min_m: 0.5,
            h_head_s: 2.5,
            h_min_s: 0.5,
            weights: Weights::default(),
            yellow_is_red: true,
        }
    }
}

/// Simulation protocol (SPEC §7).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationSettings {
    /// Initial bumper gap behind the lead, m. Default 40.
    pub initial_gap_m: f64,
    /// Initial state of charge, fraction. Default 0.8.
    pub soc0: f64,
    /// Plant integration step, s. Default 0.1.
    pub plant_dt_s: f64,
}

impl Default for SimulationSettings {
    fn default() -> Self {
        Self {
            initial_gap_m: 40.0,
            soc0: 0.8,
            plant_dt_s: 0.1,
        }
    }
}

/// A complete vehicle + controller preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleConfig {
    /// Preset schema version (currently 1).
    pub schema_version: u32,
    /// Human-readable preset name.
    pub name: String,
    /// Longitudinal dynamics.
    pub vehicle: VehicleParams,
    /// The two motors.
    pub motors: MotorsConfig,
    /// The battery pack.
    pub battery: BatteryParams,
    /// Surrogate fitting.
    pub surrogate: SurrogateSettings,
    /// The MPC controller.
    pub controller: ControllerSettings,
    /// Simulation protocol.
    pub simulation: SimulationSettings,
    /// Ambient temperature and cabin HVAC.
    pub environment: EnvironmentParams,
    /// Directory that relative map paths are resolved against (not
    /// serialized; set by [`VehicleConfig::from_file`]).
    #[serde(skip)]
    pub base_dir: Option<PathBuf>,
    /// The preset file this configuration was read from (not serialized;
    /// set by [`VehicleConfig::from_file`]; `None` for the built-in one).
    #[serde(skip)]
    pub source_path: Option<PathBuf>,
}

impl Default for VehicleConfig {
    fn default() -> Self {
        Self {
            schema_version: SCHEMA_VERSION,
            name: "default dual-motor BEV (SPEC §9)".into(),
            vehicle: VehicleParams::default(),
            motors: MotorsConfig::default(),
            battery: BatteryParams::default(),
            surrogate: SurrogateSettings::default(),
            controller: ControllerSettings::default(),
            simulation: SimulationSettings::default(),
            environment: EnvironmentParams::default(),
            base_dir: None,
            source_path: None,
        }
    }
}

impl VehicleConfig {
    /// The built-in default preset (parsed from the embedded TOML).
    pub fn builtin() -> Result<Self, ConfigError> {
        Self::from_toml_str(DEFAULT_PRESET_TOML, Path::new("<built-in>"))
    }

    /// Read and validate a preset file.
    pub fn from_file(path: &Path) -> Result<Self, ConfigError> {
        let text = crate::io::read_text(path).map_err(|source| ConfigError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let mut cfg: Self = toml::from_str(&text).map_err(|e| ConfigError::Parse {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        // Relative map and cell paths are checked relative to the preset.
        cfg.base_dir = path.parent().map(Path::to_path_buf);
        cfg.source_path = Some(path.to_path_buf());
        cfg.validate(path)?;
        Ok(cfg)
    }

    /// Parse and validate a preset from TOML text; `path` names it in errors.
    pub fn from_toml_str(text: &str, path: &Path) -> Result<Self, ConfigError> {
        let cfg: Self = toml::from_str(text).map_err(|e| ConfigError::Parse {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        cfg.validate(path)?;
        Ok(cfg)
    }

    /// Serialize to TOML (the format of preset files).
    pub fn to_toml(&self) -> String {
        // A struct of plain numbers, strings and vectors always serializes.
        toml::to_string_pretty(self).unwrap_or_default()
    }

    /// Check every field's domain; the error names the field.
    pub fn validate(&self, path: &Path) -> Result<(), ConfigError> {
        // A field that also takes a descriptive name is named both ways, so
        // a file that used the alias finds what it wrote.
        let bad = |field: &str, value: f64, expected: &str| ConfigError::Invalid {
            path: path.to_path_buf(),
            field: match field {
                "controller.d_min_m" => "controller.d_min_m (alias standstill_gap_m)".into(),
                "controller.h_min_s" => "controller.h_min_s (alias min_time_gap_s)".into(),
                _ => field.into(),
            },
            value: crate::error::show_f64(value),
            expected: expected.into(),
        };
        if self.schema_version != SCHEMA_VERSION {
            return Err(bad(
                "schema_version",
                self.schema_version as f64,
                "1 (the only version this ecodrive reads)",
            ));
        }
        let v = &self.vehicle;
        let (b, c) = (&self.battery, &self.controller);
        let (mf, mr) = (&self.motors.front, &self.motors.rear);
        // (field, value, lower, upper, lower bound included): the plausible
        // range of each physical parameter of a road vehicle; outside it the
        // models produce numbers that cannot be a car's.
        #[rustfmt::skip]
        let ranges: [(&str, f64, f64, f64, bool); 34] = [
            ("vehicle.mass_kg", v.mass_kg, 100.0, 60_000.0, true),
            ("vehicle.gravity_mps2", v.gravity_mps2, 1.0, 30.0, true),
            ("vehicle.drag_coefficient", v.drag_coefficient, 0.0, 2.0, false),
            ("vehicle.air_density_kgpm3", v.air_density_kgpm3, 0.5, 2.0, true),
            ("vehicle.frontal_area_m2", v.frontal_area_m2, 0.3, 15.0, true),
            ("vehicle.rolling_resistance", v.rolling_resistance, 0.0, 0.1, true),
            ("vehicle.ratio_per_m", v.ratio_per_m, 0.0, 200.0, false),
            ("vehicle.v_eps_mps", v.v_eps_mps, 0.0, 5.0, false),
            ("vehicle.omega_max_radps", v.omega_max_radps, 0.0, 20_000.0, false),
            ("vehicle.brake_force_max_n", v.brake_force_max_n, 0.0, 1e6, false),
            ("motors.front.torque_scale", mf.torque_scale, 0.05, 20.0, true),
            ("motors.front.speed_scale", mf.speed_scale, 0.05, 20.0, true),
            ("motors.rear.torque_scale", mr.torque_scale, 0.05, 20.0, true),
            ("motors.rear.speed_scale", mr.speed_scale, 0.05, 20.0, true),
            ("battery.capacity_ah", b.capacity_ah, 0.0, 10_000.0, false),
            ("battery.resistance_ohm", b.resistance_ohm, 0.0, 10.0, false),
            ("battery.power_discharge_max_w", b.power_discharge_max_w, 0.0, 5e6, false),
            ("battery.power_charge_max_w", b.power_charge_max_w, 0.0, 5e6, false),
            ("battery.power_margin", b.power_margin, 0.0, 1.0, false),
            ("battery.aux_power_w", b.aux_power_w, 0.0, 1e5, true),
            ("surrogate.speed_margin", self.surrogate.speed_margin, 1.0, 5.0, true),
            ("controller.horizon_s", c.horizon_s, 0.0, f64::MAX, false),
            ("controller.dt_s", c.dt_s, 0.0, 10.0, false),
            ("controller.update_interval_s", c.update_interval_s, 0.0, c.horizon_s, false),
            ("controller.a_max_mps2", c.a_max_mps2, 0.0, 20.0, false),
            ("controller.v_max_mps", c.v_max_mps, 0.0, 100.0, false),
            ("controller.torque_rate_max_nmps", c.torque_rate_max_nmps, 0.0, 1e6, false),
            ("controller.jerk_max_mps3", c.jerk_max_mps3, 0.0, 1000.0, true),
            ("controller.d_max_m", c.d_max_m, 0.0, 10_000.0, false),
            ("controller.gap_hard_min_m", c.gap_hard_min_m, 0.0, 10.0, true),
            ("controller.d_min_m", c.d_min_m, 0.0, 20.0, true),
            ("controller.h_min_s", c.h_min_s, 0.0, 5.0, true),
            ("controller.h_head_s", c.h_head_s, 0.0, 10.0, true),
            ("simulation.initial_gap_m", self.simulation.initial_gap_m, 0.0, 10_000.0, true),
        ];
        for (field, value, lo, hi, lo_in) in ranges {
            let above = if lo_in { value >= lo } else { value > lo };
            if !(value.is_finite() && above && value <= hi) {
                let open = if lo_in { "[" } else { "(" };
                let expected = if hi == f64::MAX {
                    format!("a finite number > {lo}")
                } else if field == "controller.update_interval_s" {
                    format!("a finite number in {open}{lo}, controller.horizon_s]")
                } else {
                    format!(
                        "a finite number in {open}{lo}, {}] (the plausible range of this parameter)",
                        crate::error::show_f64(hi)
                    )
                };
                return Err(bad(field, value, &expected));
            }
        }
        if !(self.simulation.plant_dt_s.is_finite()
            && self.simulation.plant_dt_s > 0.0
            && self.simulation.plant_dt_s <= 1.0)
        {
            return Err(bad(
                "simulation.plant_dt_s",
                self.simulation.plant_dt_s,
                "a finite step > 0 and ≤ 1 s",
            ));
        }
        let w = &self.controller.weights;
        for (field, value) in [
            ("controller.weights.w1", w.w1),
            ("controller.weights.w2", w.w2),
            ("controller.weights.w3", w.w3),
            ("controller.weights.w4", w.w4),
            ("controller.weights.w5", w.w5),
            ("controller.weights.w6", w.w6),
        ] {
            if !(value.is_finite() && (0.0..=1e12).contains(&value)) {
                return Err(bad(field, value, "a finite weight ≥ 0 and ≤ 1e12"));
            }
        }
        if !(c.a_min_mps2.is_finite() && c.a_min_mps2 < 0.0 && c.a_min_mps2 >= -20.0) {
            return Err(bad(
                "controller.a_min_mps2",
                c.a_min_mps2,
                "a finite number < 0 and ≥ -20 (the plausible range of this parameter)",
            ));
        }
        if c.d_min_m < c.gap_hard_min_m {
            return Err(bad(
                "controller.d_min_m",
                c.d_min_m,
                "a standstill gap ≥ controller.gap_hard_min_m (the hard minimum gap)",
            ));
        }
        if c.h_head_s < c.h_min_s {
            return Err(bad(
                "controller.h_head_s",
                c.h_head_s,
                "a terminal time headway ≥ controller.h_min_s (the minimum moving time gap)",
            ));
        }
        if c.d_min_m >= c.d_max_m {
            return Err(bad(
                "controller.d_min_m",
                c.d_min_m,
                "less than controller.d_max_m",
            ));
        }
        if !(0.0..=1.0).contains(&self.simulation.soc0) {
            return Err(bad(
                "simulation.soc0",
                self.simulation.soc0,
                "a fraction in [0, 1]",
            ));
        }
        let steps = c.horizon_s / c.dt_s;
        if (steps - steps.round()).abs() > 1e-9 || steps.round() < 1.0 {
            return Err(bad(
                "controller.horizon_s",
                c.horizon_s,
                "a whole multiple of controller.dt_s",
            ));
        }
        if steps.round() > crate::limits::MAX_HORIZON_STEPS as f64 {
            return Err(bad(
                "controller.horizon_s",
                c.horizon_s,
                &format!(
                    "at most {} steps of controller.dt_s (MAX_HORIZON_STEPS in ecodrive::limits)",
                    crate::limits::MAX_HORIZON_STEPS
                ),
            ));
        }
        let s = &self.surrogate;
        if !(1..=12).contains(&s.degree) {
            return Err(bad(
                "surrogate.degree",
                s.degree as f64,
                "an integer in 1..=12",
            ));
        }
        for (field, n) in [
            ("surrogate.samples_speed", s.samples_speed),
            ("surrogate.samples_torque", s.samples_torque),
        ] {
            if !(4..=MAX_SURROGATE_SAMPLES).contains(&n) {
                return Err(bad(
                    field,
                    n as f64,
                    &format!("an integer in 4..={MAX_SURROGATE_SAMPLES} (samples of the fit along one axis)"),
                ));
            }
        }
        if b.ocv_soc.len() != b.ocv_v.len() || b.ocv_soc.len() < 2 {
            return Err(bad(
                "battery.ocv_v",
                b.ocv_v.len() as f64,
                "as many voltages as battery.ocv_soc breakpoints (at least 2)",
            ));
        }
        for (i, pair) in b.ocv_soc.windows(2).enumerate() {
            if pair[1].partial_cmp(&pair[0]) != Some(std::cmp::Ordering::Greater) {
                return Err(bad(
                    &format!("battery.ocv_soc[{}]", i + 1),
                    pair[1],
                    "strictly increasing SOC breakpoints",
                ));
            }
        }
        if b.ocv_soc[0] > 0.0 || b.ocv_soc[b.ocv_soc.len() - 1] < 1.0 {
            return Err(bad(
                "battery.ocv_soc",
                b.ocv_soc[0],
                "breakpoints covering SOC 0 to 1",
            ));
        }
        for (i, &u) in b.ocv_v.iter().enumerate() {
            if !(u.is_finite() && u > 0.0 && u <= 2000.0) {
                return Err(bad(
                    &format!("battery.ocv_v[{i}]"),
                    u,
                    "a pack voltage > 0 and ≤ 2000 V",
                ));
            }
            if i > 0 && u < b.ocv_v[i - 1] {
                return Err(bad(
                    &format!("battery.ocv_v[{i}]"),
                    u,
                    "non-decreasing voltages",
                ));
            }
        }
        self.validate_thermal(path)
    }

    /// Check the battery-temperature fields (issue #16): cells, thermal
    /// model, environment; the error names the field and its range.
    pub fn validate_thermal(&self, path: &Path) -> Result<(), ConfigError> {
        let bad = |field: &str, value: String, expected: &str| ConfigError::Invalid {
            path: path.to_path_buf(),
            field: field.into(),
            value,
            expected: expected.into(),
        };
        let range = |field: &str, v: f64, lo: f64, hi: f64, what: &str| {
            if v.is_finite() && (lo..=hi).contains(&v) {
                Ok(())
            } else {
                Err(bad(
                    field,
                    format!("{v}"),
                    &format!("{what} in [{lo}, {hi}]"),
                ))
            }
        };
        let e = &self.environment;
        range(
            "environment.ambient_temperature_c",
            e.ambient_temperature_c,
            -40.0,
            60.0,
            "a temperature (°C)",
        )?;
        let b = &self.battery;
        if let Some(t) = b.initial_temperature_c {
            range(
                "battery.initial_temperature_c",
                t,
                -40.0,
                60.0,
                "a temperature (°C)",
            )?;
        }
        let th = &b.thermal;
        if let Some(c) = th.heat_capacity_j_per_k {
            range(
                "battery.thermal.heat_capacity_j_per_k",
                c,
                1e3,
                1e8,
                "a heat capacity (J/K)",
            )?;
        }
        range(
            "battery.thermal.conductance_w_per_k",
            th.conductance_w_per_k,
            0.0,
            1e5,
            "a conductance (W/K)",
        )?;
        range(
            "battery.thermal.heater_power_w",
            th.heater_power_w,
            0.0,
            1e5,
            "a power (W)",
        )?;
        range(
            "battery.thermal.cooler_power_w",
            th.cooler_power_w,
            0.0,
            1e5,
            "a power (W)",
        )?;
        range(
            "battery.thermal.heater_on_below_c",
            th.heater_on_below_c,
            -40.0,
            60.0,
            "a temperature (°C)",
        )?;
        range(
            "battery.thermal.cooler_on_above_c",
            th.cooler_on_above_c,
            -40.0,
            80.0,
            "a temperature (°C)",
        )?;
        range(
            "battery.thermal.cooler_cop",
            th.cooler_cop,
            0.1,
            10.0,
            "a coefficient of performance",
        )?;
        let h = &e.cabin;
        range(
            "environment.cabin.heat_below_c",
            h.heat_below_c,
            -40.0,
            40.0,
            "a temperature (°C)",
        )?;
        range(
            "environment.cabin.cool_above_c",
            h.cool_above_c,
            h.heat_below_c,
            60.0,
            "a temperature (°C) ≥ environment.cabin.heat_below_c",
        )?;
        range(
            "environment.cabin.conductance_w_per_k",
            h.conductance_w_per_k,
            0.0,
            1e4,
            "a conductance (W/K)",
        )?;
        range(
            "environment.cabin.heating_cop",
            h.heating_cop,
            0.1,
            10.0,
            "a coefficient of performance",
        )?;
        range(
            "environment.cabin.cooling_cop",
            h.cooling_cop,
            0.1,
            10.0,
            "a coefficient of performance",
        )?;
        if b.model == BatteryModel::Cells {
            let c = &b.cells;
            for (field, n) in [
                ("battery.cells.series", c.series),
                ("battery.cells.parallel", c.parallel),
            ] {
                if !(1..=1000).contains(&n) {
                    return Err(bad(field, n.to_string(), "a cell count in [1, 1000]"));
                }
            }
            // The fixed-pack fields belong to the `rint` model: a preset
            // that changes them with the `cells` model would be ignored.
            let d = BatteryParams::default();
            for (field, differs) in [
                ("battery.capacity_ah", b.capacity_ah != d.capacity_ah),
                (
                    "battery.resistance_ohm",
                    b.resistance_ohm != d.resistance_ohm,
                ),
                ("battery.ocv_soc", b.ocv_soc != d.ocv_soc),
                ("battery.ocv_v", b.ocv_v != d.ocv_v),
            ] {
                if differs {
                    return Err(bad(
                        field,
                        "(set)".into(),
                        "left out with battery.model = \"cells\" (the pack comes from \
                         battery.cells); set battery.model = \"rint\" to use a fixed pack",
                    ));
                }
            }
            let cell = crate::models::cell::CellTable::load(&c.cell, self.base_dir.as_deref())
                .map_err(|e| {
                    bad(
                        "battery.cells.cell",
                        format!("\"{}\"", c.cell),
                        &e.to_string(),
                    )
                })?;
            let (lo, hi) = cell.temperature_range_c();
            range(
                "environment.ambient_temperature_c",
                e.ambient_temperature_c,
                lo,
                hi,
                "a temperature (°C) within the cell table's range",
            )?;
            if let Some(t) = b.initial_temperature_c {
                range(
                    "battery.initial_temperature_c",
                    t,
                    lo,
                    hi,
                    "a temperature (°C) within the cell table's range",
                )?;
            }
        }
        Ok(())
    }

    /// Number of steps N of the MPC horizon.
    pub fn horizon_steps(&self) -> usize {
        (self.controller.horizon_s / self.controller.dt_s).round() as usize
    }

    /// Resolve a motor map reference: built-in name or file path (relative
    /// to the preset's directory).
    pub fn resolve_map_path(&self, map: &str) -> PathBuf {
        let p = Path::new(map);
        match (&self.base_dir, p.is_relative()) {
            (Some(dir), true) => dir.join(p),
            _ => p.to_path_buf(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_preset_equals_rust_defaults() {
        let cfg = VehicleConfig::builtin().unwrap();
        assert_eq!(cfg, VehicleConfig::default());
        assert!((cfg.vehicle.k_w() - 0.811).abs() < 1e-3);
        assert_eq!(cfg.horizon_steps(), 150);
    }

    #[test]
    fn defaults_round_trip_through_toml() {
        let cfg = VehicleConfig::default();
        let back = VehicleConfig::from_toml_str(&cfg.to_toml(), Path::new("x")).unwrap();
        assert_eq!(cfg, back);
    }

    #[test]
    fn partial_file_overrides_only_its_fields() {
        let cfg =
            VehicleConfig::from_toml_str("[vehicle]\nmass_kg = 2000.0\n", Path::new("p.toml"))
                .unwrap();
        assert_eq!(cfg.vehicle.mass_kg, 2000.0);
        assert_eq!(cfg.vehicle.ratio_per_m, 22.91);
    }

    #[test]
    fn unknown_field_is_named() {
        let err = VehicleConfig::from_toml_str("[vehicle]\nmas_kg = 2000.0\n", Path::new("p.toml"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("p.toml") && err.contains("mas_kg"), "{err}");
    }

    #[test]
    fn negative_mass_is_rejected_with_field_name() {
        let err = VehicleConfig::from_toml_str("[vehicle]\nmass_kg = -1.0\n", Path::new("p.toml"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("vehicle.mass_kg") && err.contains("[100, 60000]"),
            "{err}"
        );
    }

    #[test]
    fn non_monotone_ocv_is_rejected() {
        let text =
            "[battery]\nocv_soc = [0.0, 0.6, 0.5, 1.0]\nocv_v = [300.0, 350.0, 360.0, 400.0]\n";
        let err = VehicleConfig::from_toml_str(text, Path::new("p.toml"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("battery.ocv_soc[2]"), "{err}");
    }
}
