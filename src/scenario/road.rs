//! [`Road`]: what the controller knows about the road ahead, apart from the
//! lead vehicle — the signals on the route with their timing (V2X), the
//! speed limit and the grade along the route.
//!
//! A replay takes it from a recorded [`Scenario`]; a live co-simulation
//! builds it from the running simulator at each update.

use super::{RouteProfile, Scenario, Signal, DEFAULT_SPEED_LIMIT_MPS};

/// The road ahead as the controller sees it. Positions are route
/// coordinates of the ego's front bumper, m.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Road {
    /// Signals on the route in order of stop-line position, each with its
    /// (recorded or predicted) timeline.
    pub signals: Vec<Signal>,
    /// Speed limit along the route, m/s ([`DEFAULT_SPEED_LIMIT_MPS`] where
    /// the profile is empty).
    pub speed_limit: RouteProfile,
    /// Road grade along the route, rad (positive uphill; 0 where empty).
    pub grade: RouteProfile,
}

impl Road {
    /// Speed limit at route position `d` (m), m/s.
    pub fn speed_limit_at(&self, d: f64) -> f64 {
        self.speed_limit.at(d, DEFAULT_SPEED_LIMIT_MPS)
    }

    /// Grade at route position `d` (m), rad.
    pub fn grade_at(&self, d: f64) -> f64 {
        self.grade.at(d, 0.0)
    }
}

impl Scenario {
    /// The scenario's road: its signals, speed limit and grade (copied).
    pub fn road(&self) -> Road {
        Road {
            signals: self.signals.clone(),
            speed_limit: self.speed_limit.clone(),
            grade: self.grade.clone(),
        }
    }
}
