//! Motor efficiency maps (`motor-map/1`), their conversion to loss maps,
//! interpolation, torque/speed scaling, and the controller's polynomial
//! surrogate.
//!
//! Sign convention: torque `T > 0` propels (motoring), `T < 0` regenerates;
//! electric power `P_map(ω, T) = ω·T + P_loss(ω, T)` is the battery side of
//! the inverter, positive when the battery discharges. Losses are ≥ 0.

mod motor_map;
mod surrogate;

pub(crate) use motor_map::interp1 as motor_map_interp1;
pub use motor_map::{
    Envelope, MapError, MotorMap, MotorMapFile, RegenLossConvention, BUILTIN_MAPS,
};
pub use surrogate::{FitReport, PolyKind, Polynomial, PowerDerivatives, Term};
