//! Right of way for controlled cars (docs/COSIM.md, "Safety at junctions").
//!
//! A controlled car normally runs in SUMO with speed mode 0: SUMO applies
//! the speed ecodrive sets and checks nothing. On the approach to a link
//! that must yield (a permissive green `g`: a turn across opposing traffic,
//! or an unprioritised movement) and until it is through the junction, it
//! runs in [`SPEED_MODE_YIELD`] instead: SUMO caps the set speed by its
//! safe speed, which includes the junction's right of way (foes approaching
//! the junction and foes already inside it), but neither its red-light
//! braking (red lights stay the controller's job, and red crossings are
//! judged on what the controller drove) nor the lane's speed limit (the
//! controller keeps the legal limit itself). When SUMO drives the car
//! slower than set ([`sumo_held`]), the plant is brought to SUMO's speed
//! and position for that step.

/// Speed mode 0: SUMO applies the set speed with no check.
pub const SPEED_MODE_FREE: i32 = 0;

/// Speed mode in a yield zone: bit 0 (regard the safe speed), bit 3
/// (regard the right of way at intersections), bit 6 (disregard the speed
/// limit); bits 1, 2 (acceleration and deceleration bounds) and 4 (brake
/// hard for a red light) off, bit 5 off (the right of way of foes already
/// inside the junction is respected).
pub const SPEED_MODE_YIELD: i32 = 1 | 8 | 64;

/// How far before a permissive stop line the yield zone begins, m.
pub const ZONE_BEFORE_M: f64 = 100.0;

/// How far past the stop line the yield zone lasts (the car is through the
/// junction, including an internal waiting point), m.
pub const ZONE_AFTER_M: f64 = 40.0;

/// Speed below the set one, m/s, from which SUMO is taken to have held the
/// car (above the rounding of a double sent and read back).
pub const HOLD_TOLERANCE_MPS: f64 = 1e-3;

/// Whether a link state (SUMO's state character) must yield to foes: a
/// permissive green `g`, or an unsignalised minor link (`m` minor, `s`
/// stop, `w` allway stop, `=` priority to the right, `Z` zipper).
pub fn must_yield(state: char) -> bool {
    matches!(state, 'g' | 'm' | 's' | 'w' | '=' | 'Z')
}

/// The odometer up to which a car at `odo_m` stays in a yield zone, given
/// its next links as (distance to the stop line m, state): the end of the
/// first yielding link within [`ZONE_BEFORE_M`] plus [`ZONE_AFTER_M`], or
/// `current_until_m` when that is further (a zone already entered is kept
/// until the car is through).
pub fn zone_until(odo_m: f64, links: &[(f64, char)], current_until_m: f64) -> f64 {
    let new = links
        .iter()
        .filter(|(dist, st)| *dist >= 0.0 && *dist <= ZONE_BEFORE_M && must_yield(*st))
        .map(|(dist, _)| odo_m + dist + ZONE_AFTER_M)
        .fold(f64::NEG_INFINITY, f64::max);
    new.max(current_until_m)
}

/// The speed mode a car at `odo_m` needs, given the end of its yield zone.
pub fn speed_mode(odo_m: f64, zone_until_m: f64) -> i32 {
    if odo_m <= zone_until_m {
        SPEED_MODE_YIELD
    } else {
        SPEED_MODE_FREE
    }
}

/// Whether SUMO drove the car slower than `set_mps` in the step that just
/// ended (its right of way or safe speed held it).
pub fn sumo_held(set_mps: f64, sumo_mps: f64) -> bool {
    sumo_mps < set_mps - HOLD_TOLERANCE_MPS
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_yielding_links_within_reach_open_a_zone() {
        assert!(must_yield('g') && must_yield('m') && must_yield('s'));
        assert!(!must_yield('G') && !must_yield('r') && !must_yield('y') && !must_yield('O'));
        // a protected green does not, a permissive one 60 m ahead does
        assert_eq!(
            zone_until(500.0, &[(60.0, 'G')], f64::NEG_INFINITY),
            f64::NEG_INFINITY
        );
        assert_eq!(zone_until(500.0, &[(60.0, 'g')], f64::NEG_INFINITY), 600.0);
        // too far ahead: not yet
        assert_eq!(
            zone_until(500.0, &[(150.0, 'g')], f64::NEG_INFINITY),
            f64::NEG_INFINITY
        );
        // a zone entered is kept when the link turns protected or is passed
        assert_eq!(zone_until(590.0, &[], 600.0), 600.0);
        assert_eq!(speed_mode(590.0, 600.0), SPEED_MODE_YIELD);
        assert_eq!(speed_mode(600.5, 600.0), SPEED_MODE_FREE);
    }

    #[test]
    fn a_hold_is_a_speed_below_the_set_one() {
        assert!(!sumo_held(10.0, 10.0));
        assert!(!sumo_held(10.0, 10.0 - 1e-9));
        assert!(sumo_held(10.0, 9.5));
        assert!(!sumo_held(10.0, 10.2));
    }
}
