//! [`Car`]: one vehicle preset with the models built from it, once.
//!
//! A preset ([`VehicleConfig`]) is what a user writes; a `Car` is what the
//! rest of the library needs from it: the plant (vehicle dynamics, both
//! motors' published maps, the battery) and the controller's polynomial
//! surrogates of the two motors, fitted over the speed range the car can
//! reach. Building a car validates the preset, loads the maps and fits the
//! surrogates (a few milliseconds); everything after that only reads it.
//!
//! `Car` is a shared handle: cloning it is cheap, and it is `Send + Sync`,
//! so one car can drive many controllers and closed loops in parallel.
//!
//! ```
//! use ecodrive::Car;
//!
//! let car = Car::defaults()?;
//! assert_eq!(car.config().vehicle.mass_kg, 1780.0);
//! // The controller's surrogate of the rear motor at 300 rad/s, 100 N·m (W).
//! let p = car.surrogates().rear.power_w(300.0, 100.0);
//! assert!(p > 300.0 * 100.0); // motoring: electric power above shaft power
//! # Ok::<(), ecodrive::Error>(())
//! ```

use crate::config::VehicleConfig;
use crate::models::drivetrain::Surrogates;
use crate::models::Plant;
use std::path::Path;
use std::sync::Arc;

/// A vehicle preset with its plant and surrogates (see the module docs).
#[derive(Debug, Clone)]
pub struct Car(Arc<Parts>);

#[derive(Debug)]
struct Parts {
    config: VehicleConfig,
    plant: Plant,
    surrogates: Surrogates,
}

impl Car {
    /// Build the car of a preset: loads both motor maps and fits the
    /// controller's surrogates. The preset is validated as
    /// [`VehicleConfig::from_file`] does for `origin` (the file named in
    /// errors; `Path::new("<preset>")` for one built in code).
    pub fn from_config(config: VehicleConfig, origin: &Path) -> Result<Self, crate::Error> {
        config.validate(origin)?;
        let plant = Plant::from_config(&config)?;
        let surrogates = plant
            .drivetrain
            .fit_surrogates(&config.surrogate, config.controller.v_max_mps);
        Ok(Self(Arc::new(Parts {
            config,
            plant,
            surrogates,
        })))
    }

    /// The car of a preset built in code (validated; errors name
    /// `<preset>` as the file).
    pub fn new(config: VehicleConfig) -> Result<Self, crate::Error> {
        Self::from_config(config, Path::new("<preset>"))
    }

    /// The built-in default car (`data/vehicles/default.toml`, SPEC §9).
    pub fn defaults() -> Result<Self, crate::Error> {
        Self::from_config(VehicleConfig::builtin()?, Path::new("<built-in preset>"))
    }

    /// The car of a TOML preset file; fields left out take the defaults.
    pub fn from_file(path: &Path) -> Result<Self, crate::Error> {
        Self::from_config(VehicleConfig::from_file(path)?, path)
    }

    /// The car of a TOML preset given as text; `origin` names it in errors
    /// and resolves relative motor-map paths.
    pub fn from_toml_str(text: &str, origin: &Path) -> Result<Self, crate::Error> {
        Self::from_config(VehicleConfig::from_toml_str(text, origin)?, origin)
    }

    /// The preset.
    pub fn config(&self) -> &VehicleConfig {
        &self.0.config
    }

    /// The plant: what the car really does (published maps, battery).
    pub fn plant(&self) -> &Plant {
        &self.0.plant
    }

    /// The controller's polynomial surrogates of both motors.
    pub fn surrogates(&self) -> &Surrogates {
        &self.0.surrogates
    }
}
