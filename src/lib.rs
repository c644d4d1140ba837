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
//!   importer (`scenario::sumo`, feature `sumo`), figures
//!   (`scenario::plot`, feature `figures`).
//! - [`solver`] — the structure-exploiting interior-point OCP solver (the
//!   `ecodrive-solver` crate, re-exported).
//! - [`ocp`] — the eco-driving optimal control problem and its interchange
//!   format.
//! - [`mpc`] — the model predictive controller: prediction, signal
//!   windows, OCP assembly, fallback.
//! - [`sim`] — the closed loop (plant, split layer, safety layer) and its
//!   metrics.
//! - [`study`] — batches of runs (reproduction of the reference, sweeps:
//!   grid, shards, the typed table with CSV and Parquet I/O, merge,
//!   statistics; the temperature study).
//! - [`report`] — rendering: the markdown reports and, with the `figures`
//!   feature, every figure.
//! - `cosim` — live co-simulation in SUMO over TraCI (feature `sumo`).
//!
//! # Cargo features
//!
//! All three are on by default, so `ecodrive = "0.1"` is the whole
//! library; `default-features = false` is the controller-only build (car,
//! MPC, closed loop, scenarios, studies with CSV tables), which compiles
//! neither plotters, Parquet nor quick-xml.
//!
//! | feature | adds | dependency |
//! |---|---|---|
//! | `figures` | every PNG figure (`report::*` plots, `scenario::plot`, `cosim::plots`) | plotters (bitmap backend, no image codecs), png |
//! | `parquet` | `sweep.parquet` beside `sweep.csv` (`Table::write_parquet`) | parquet (no Arrow) |
//! | `sumo` | the SUMO importer `scenario::sumo` and the co-simulation `cosim` | quick-xml |
//!
//! The solver alone is the `ecodrive-solver` crate (no dependency but
//! `thiserror`); the `ecodrive` command-line tool is the `ecodrive-cli`
//! crate, which enables every feature.
//!
//! The embedding API: [`Car`] (a preset with its plant and surrogates,
//! built once), the [`Controller`] trait (implemented by [`mpc::Mpc`] and
//! by [`controller::CarFollowing`]), the [`Road`] a controller reads, and
//! [`ClosedLoop`] (the MPC behind a recorded lead, step by step).
//!
//! # Quick start
//!
//! Solve one MPC problem in the `ecodrive-ocp/1` format:
//!
//! ```
//! use ecodrive::ocp::{solve::{solve_instance, SolveOptions}, OcpInstance};
//!
//! let text = std::fs::read_to_string("data/ocp_instances/cruise_12.json").unwrap();
//! let instance = OcpInstance::from_json(&text)?;
//! let solution = solve_instance(&instance, &SolveOptions::default(), None);
//! assert!(solution.status.is_success());
//! println!("J = {:.3} in {} iterations", solution.objective, solution.iterations);
//! # Ok::<(), ecodrive::Error>(())
//! ```
//!
//! Run one closed loop behind a shipped lead and summarise it:
//!
//! ```no_run
//! use ecodrive::sim::{metrics::summarize, ClosedLoop, SimOptions};
//!
//! let car = ecodrive::Car::defaults()?;
//! let scenario = ecodrive::scenario::load("analog-101")?;
//! let result = ClosedLoop::new(&car, &scenario, SimOptions::default()).run();
//! let summary = summarize(car.config(), car.plant(), &scenario, &result);
//! println!("R_SOC {:.1} %, {} collisions", summary.r_soc_pct, summary.collisions);
//! # Ok::<(), ecodrive::Error>(())
//! ```
//!
//! Drive the controller from your own simulator loop: one [`Controller::update`]
//! per update interval with the measured state, the lead's prediction and
//! the road; apply the returned plan's inputs to your plant until the next
//! update:
//!
//! ```
//! use ecodrive::mpc::{Measured, Mpc, MpcOptions, Prediction};
//! use ecodrive::{Car, Controller, Road};
//!
//! let car = Car::defaults()?;
//! let (n, dt) = (car.config().horizon_steps(), car.config().controller.dt_s);
//! let mut mpc = Mpc::new(&car, MpcOptions::default());
//! // Your simulator's state: the car 30 m behind a lead cruising at 12 m/s.
//! let lead = Prediction::constant_speed(30.0, 12.0, n, dt);
//! let now = Measured {
//!     d_m: 0.0, v_mps: 12.0, soc: 0.8, temp_c: 25.0, t_front_nm: 20.0, t_rear_nm: 20.0,
//! };
//! let plan = mpc.update(0.0, &now, &lead, &Road::default());
//! let first = &plan.inputs[0]; // front/rear torque N·m and brake force N for the next dt
//! assert!(first.t_front_nm.is_finite() && first.t_rear_nm.is_finite());
//! # Ok::<(), ecodrive::Error>(())
//! ```
//!
//! A whole loop on ecodrive's plant is in [`controller`]'s docs.
#![warn(missing_docs)]

pub mod baseline;
pub mod car;
pub mod config;
pub mod controller;
#[cfg(feature = "sumo")]
pub mod cosim;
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
pub mod study;

pub use car::Car;
pub use controller::Controller;
pub use ecodrive_solver as solver;
pub use error::Error;
pub use scenario::{Road, Scenario};
pub use sim::ClosedLoop;
