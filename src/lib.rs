//! # ecodrive
//!
//! Predictive eco-driving of a connected, automated, dual-motor battery
//! electric car. A model predictive controller looks 15 s ahead at a
//! connected lead vehicle's predicted trajectory and the traffic signals'
//! timing, and co-optimizes the car's speed and the torque split between its
//! front induction motor and rear PMSM to minimise battery energy while
//! following safely and never crossing on red.
//!
//! The physics and the optimal control problem are specified in
//! `docs/SPEC.md`. Units are SI everywhere (m, s, kg, N, N·m, rad/s, W, V, A,
//! A·s). Positive power means the battery discharges; positive torque
//! propels the car.
//!
//! Module map (dependencies point down the list):
//!
//! - [`config`] — vehicle presets and all defaults, serde/TOML.
//! - [`maps`] — motor efficiency maps (`motor-map/1`), interpolation, the
//!   polynomial surrogate.
//! - [`models`] — vehicle dynamics, battery, the dual-motor drivetrain and
//!   torque-split rules, the plant step.
//! - [`cycles`] — EPA drive cycles and speed traces.
//! - [`baseline`] — lead-vehicle energy with the 1:1 rule and the
//!   instantaneous optimal split.
//! - [`scenario`] — traffic scenarios (lead trajectory + signals), the SUMO
//!   importer.
//! - [`solver`] — the structure-exploiting interior-point OCP solver.
//! - [`ocp`] — the eco-driving optimal control problem and its interchange
//!   format.
//! - [`mpc`] — the model predictive controller: prediction, signal
//!   windows, OCP assembly, fallback.
//! - [`sim`] — the closed loop (plant, split layer, safety layer) and its
//!   metrics.
//! - [`study`] — batches of runs (reproduction of the reference, sweeps).
//! - [`report`] — figures.
#![warn(missing_docs)]

pub mod baseline;
pub mod config;
pub mod cycles;
pub mod error;
pub mod io;
pub mod limits;
pub mod maps;
pub mod models;
pub mod mpc;
pub mod ocp;
pub mod report;
pub mod scenario;
pub mod sim;
pub mod solver;
pub mod study;

pub use error::Error;
