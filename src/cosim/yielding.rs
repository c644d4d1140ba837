//! Right of way for controlled cars (docs/COSIM.md, "Safety at junctions").
//!
//! A controlled car normally runs in SUMO with speed mode 0: SUMO applies
//! the speed ecodrive sets and checks nothing. From [`ZONE_BEFORE_M`]
//! before a signalised junction's stop line until [`ZONE_AFTER_M`] past it
//! (a *yield zone*) it runs in [`SPEED_MODE_YIELD`] instead: SUMO caps the
//! set speed by its safe speed, which includes the junction's right of way
//! (foes approaching the junction, foes already inside it, a vehicle ahead
//! that has turned onto another lane of the junction), but neither its
//! red-light braking (red lights stay the controller's job, and red
//! crossings are judged on what the controller drove) nor the lane's speed
//! limit (the controller keeps the legal limit itself). When SUMO drives
//! the car slower than set ([`sumo_held`]), the plant is brought to SUMO's
//! speed and position for that step. Inside a junction whose link must
//! yield (a permissive green `g`: a turn across opposing traffic) the car
//! clears the junction at the controller's acceleration bound
//! ([`clearing_accel`]).
//!
//! SUMO's safe speed is its car-following model's next speed. For the
//! intelligent-driver family (IDM, EIDM) that speed carries the model's
//! whole driving style (its desired gap, its acceleration and comfortable
//! approach), so a car of such a type would be driven by SUMO's model in
//! every zone. A controlled car therefore takes the vehicle type
//! [`CONTROLLED_VTYPE`] ([`controlled_vtype_xml`]): Krauss without
//! dawdling, whose safe speed is a collision bound only (the speed from
//! which the car still stops behind its leader braking), with the
//! controller's hard gap as minimum gap and its minimum time gap as
//! reaction time, so SUMO caps the car only where the controller's own
//! hard limits or the right of way would; the car keeps its own length,
//! class, and takes the controller's acceleration limits
//! ([`ControlledType`]).

/// The vehicle type a controlled car takes in SUMO.
pub const CONTROLLED_VTYPE: &str = "ecodrive.controlled";

/// An additional file defining [`CONTROLLED_VTYPE`]: Krauss with σ = 0,
/// minimum gap `min_gap_m` (m) and reaction time `tau_s` (s), speed factor
/// exactly 1. Length, class and acceleration limits are set per car when
/// it takes the type ([`ControlledType`]).
pub fn controlled_vtype_xml(min_gap_m: f64, tau_s: f64) -> String {
    format!(
        "<!-- Written by ecodrive cosim: the vehicle type of the cars it controls. -->\n\
         <additional>\n    \
         <vType id=\"{CONTROLLED_VTYPE}\" vClass=\"passenger\" carFollowModel=\"Krauss\" \
         sigma=\"0\" minGap=\"{min_gap_m}\" tau=\"{tau_s}\" speedFactor=\"1\" speedDev=\"0\"/>\n\
         </additional>\n"
    )
}

/// The per-car values of [`CONTROLLED_VTYPE`], set on a car after the
/// type: its own length and class, and the controller's acceleration
/// limits, so that SUMO's estimates (a junction's arrival and leave times,
/// the safe speed's braking) are the controlled car's.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlledType {
    /// Length (the car's own), m.
    pub length_m: f64,
    /// Maximum acceleration, m/s²: [`ACCEL_MARGIN_MPS2`] above the
    /// controller's bound, because Krauss caps its safe speed at the
    /// type's acceleration and the controller's own bound must not be met
    /// by a hold.
    pub accel_mps2: f64,
    /// Comfortable deceleration: the controller's bound, m/s² (positive).
    pub decel_mps2: f64,
    /// Emergency deceleration: the car's own, at least the comfortable
    /// one, m/s² (positive).
    pub emergency_decel_mps2: f64,
    /// Vehicle class (the car's own).
    pub vclass: String,
}

/// How far the controlled type's acceleration lies above the controller's
/// bound, m/s² ([`ControlledType::accel_mps2`]).
pub const ACCEL_MARGIN_MPS2: f64 = 0.5;

impl ControlledType {
    /// The values for a car of `length_m` (m), class `vclass` and own
    /// emergency deceleration `own_emergency_decel_mps2` (m/s², positive),
    /// driven by a controller with acceleration bounds `a_min_mps2` < 0 <
    /// `a_max_mps2` (m/s²).
    pub fn new(
        length_m: f64,
        vclass: &str,
        own_emergency_decel_mps2: f64,
        a_min_mps2: f64,
        a_max_mps2: f64,
    ) -> Self {
        let decel = -a_min_mps2;
        Self {
            length_m,
            accel_mps2: a_max_mps2 + ACCEL_MARGIN_MPS2,
            decel_mps2: decel,
            emergency_decel_mps2: own_emergency_decel_mps2.max(decel),
            vclass: vclass.to_string(),
        }
    }

    /// SUMO's vehicle variables and their values, in the order to set them.
    pub fn settings(&self) -> [(u8, TypeValue<'_>); 5] {
        use crate::cosim::traci::id;
        [
            (id::VAR_LENGTH, TypeValue::F64(self.length_m)),
            (id::VAR_ACCEL, TypeValue::F64(self.accel_mps2)),
            (id::VAR_DECEL, TypeValue::F64(self.decel_mps2)),
            (
                id::VAR_EMERGENCY_DECEL,
                TypeValue::F64(self.emergency_decel_mps2),
            ),
            (id::VAR_VEHICLECLASS, TypeValue::Str(&self.vclass)),
        ]
    }
}

/// A value set on a vehicle variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TypeValue<'a> {
    /// A double.
    F64(f64),
    /// A string.
    Str(&'a str),
}

impl TypeValue<'_> {
    /// The value as a TraCI set command's typed parameter.
    pub fn writer(&self) -> crate::cosim::traci::wire::Writer {
        let mut w = crate::cosim::traci::wire::Writer::default();
        match self {
            Self::F64(x) => w.typed_f64(*x),
            Self::Str(x) => w.typed_string(x),
        };
        w
    }
}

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
/// car (a double is sent and read back exactly; SUMO's small holds count
/// too, so that the plant's position stays SUMO's).
pub const HOLD_TOLERANCE_MPS: f64 = 1e-9;

/// Whether a link state (SUMO's state character) must yield to foes: a
/// permissive green `g`, or an unsignalised minor link (`m` minor, `s`
/// stop, `w` allway stop, `=` priority to the right, `Z` zipper).
pub fn must_yield(state: char) -> bool {
    matches!(state, 'g' | 'm' | 's' | 'w' | '=' | 'Z')
}

/// A yield zone: from [`ZONE_BEFORE_M`] before a signalised stop line to
/// [`ZONE_AFTER_M`] past it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zone {
    /// Odometer of the stop line, m.
    pub stop_m: f64,
    /// The car's link was seen in a state that must yield ([`must_yield`]).
    pub permissive: bool,
}

impl Zone {
    /// Odometer where the zone ends, m.
    pub fn until_m(&self) -> f64 {
        self.stop_m + ZONE_AFTER_M
    }

    /// Whether a car at `odo_m` is past the stop line of a link that must
    /// yield, inside the junction (it clears it: [`clearing_accel`]).
    pub fn clearing(&self, odo_m: f64) -> bool {
        self.permissive && odo_m > self.stop_m && odo_m <= self.until_m()
    }
}

/// The zone of a car at `odo_m` after this step, given its zone so far and
/// its next signalised links as (distance to the stop line m, state): the
/// first link within [`ZONE_BEFORE_M`] opens a zone (or moves it on to a
/// later junction); a zone entered is kept until the car is through (the
/// link is no longer reported once passed); a link seen in a state that
/// must yield marks its zone permissive for good.
pub fn update_zone(odo_m: f64, links: &[(f64, char)], zone: Option<Zone>) -> Option<Zone> {
    let next = links
        .iter()
        .find(|(dist, _)| *dist >= 0.0 && *dist <= ZONE_BEFORE_M)
        .map(|(dist, st)| Zone {
            stop_m: odo_m + dist,
            permissive: must_yield(*st),
        });
    match (zone, next) {
        (Some(z), Some(n)) if n.stop_m <= z.stop_m + 1.0 => Some(Zone {
            stop_m: n.stop_m,
            permissive: z.permissive || n.permissive,
        }),
        (_, Some(n)) => Some(n),
        (Some(z), None) if odo_m <= z.until_m() => Some(z),
        _ => None,
    }
}

/// The speed mode a car needs in `zone`.
pub fn speed_mode(zone: Option<Zone>) -> i32 {
    if zone.is_some() {
        SPEED_MODE_YIELD
    } else {
        SPEED_MODE_FREE
    }
}

/// Acceleration of a car inside a junction it yields in, m/s²: towards
/// `v_desired_mps` at `a_max_mps2` (free-road IDM term). SUMO accepts a gap
/// on the assumption that the car then drives like its own model; a car
/// that crept through at an economical acceleration would still be in the
/// foes' path when they come. SUMO's safe speed, on in the zone, still caps
/// it for the vehicle ahead and for foes.
pub fn clearing_accel(a_max_mps2: f64, v_mps: f64, v_desired_mps: f64) -> f64 {
    let v0 = v_desired_mps.max(0.1);
    (a_max_mps2 * (1.0 - (v_mps / v0).powi(4))).max(0.0)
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
    fn signals_within_reach_open_a_zone_permissive_ones_mark_it() {
        assert!(must_yield('g') && must_yield('m') && must_yield('s'));
        assert!(!must_yield('G') && !must_yield('r') && !must_yield('y') && !must_yield('O'));
        // a signal 60 m ahead opens a zone; only a `g` makes it permissive
        let zp = update_zone(500.0, &[(60.0, 'G')], None).unwrap();
        assert!(!zp.permissive && !zp.clearing(565.0));
        let z = update_zone(500.0, &[(60.0, 'g')], None).unwrap();
        assert_eq!(z.stop_m, 560.0);
        assert_eq!(z.until_m(), 600.0);
        assert!(z.permissive);
        // too far ahead: not yet
        assert_eq!(update_zone(500.0, &[(150.0, 'g')], None), None);
        // a zone entered is kept when the link turns protected or is passed
        assert_eq!(update_zone(550.0, &[(10.0, 'G')], Some(z)), Some(z));
        assert!(
            update_zone(550.0, &[(10.0, 'g')], Some(zp))
                .unwrap()
                .permissive
        );
        assert_eq!(update_zone(590.0, &[], Some(z)), Some(z));
        assert_eq!(speed_mode(Some(z)), SPEED_MODE_YIELD);
        assert_eq!(update_zone(600.5, &[], Some(z)), None);
        assert_eq!(speed_mode(None), SPEED_MODE_FREE);
        // clearing: past the stop line, within the zone
        assert!(!z.clearing(559.0) && z.clearing(561.0) && !z.clearing(601.0));
        // the next junction's link moves the zone on
        let z2 = update_zone(590.0, &[(80.0, 'G')], Some(z)).unwrap();
        assert_eq!(z2.stop_m, 670.0);
        assert!(!z2.permissive);
    }

    #[test]
    fn clearing_accelerates_at_the_bound_from_a_stop_and_not_beyond_the_speed() {
        assert_eq!(clearing_accel(3.0, 0.0, 13.9), 3.0);
        assert!(clearing_accel(3.0, 7.0, 13.9) > 2.5);
        assert_eq!(clearing_accel(3.0, 14.0, 13.9), 0.0);
    }

    #[test]
    fn the_controlled_type_is_krauss_without_dawdling_with_the_given_gaps() {
        let xml = controlled_vtype_xml(0.5, 0.8);
        let doc = xml.replace('\n', " ");
        assert!(doc.contains(&format!("id=\"{CONTROLLED_VTYPE}\"")));
        for attr in [
            "carFollowModel=\"Krauss\"",
            "sigma=\"0\"",
            "minGap=\"0.5\"",
            "tau=\"0.8\"",
            "speedFactor=\"1\"",
        ] {
            assert!(doc.contains(attr), "{attr} missing in {xml}");
        }
        let ty = ControlledType::new(4.2, "passenger", 6.0, -3.5, 2.5);
        assert_eq!(ty.accel_mps2, 2.5 + ACCEL_MARGIN_MPS2);
        assert_eq!(ty.decel_mps2, 3.5);
        assert_eq!(
            ControlledType::new(4.2, "bus", 3.0, -3.5, 2.5).emergency_decel_mps2,
            3.5
        );
        let set = ty.settings();
        assert!(set.contains(&(crate::cosim::traci::id::VAR_LENGTH, TypeValue::F64(4.2))));
        assert!(set.contains(&(
            crate::cosim::traci::id::VAR_VEHICLECLASS,
            TypeValue::Str("passenger")
        )));
    }

    #[test]
    fn a_hold_is_a_speed_below_the_set_one() {
        assert!(!sumo_held(10.0, 10.0));
        assert!(!sumo_held(10.0, 10.0 - 1e-12));
        assert!(sumo_held(10.0, 10.0 - 1e-6));
        assert!(sumo_held(10.0, 9.5));
        assert!(!sumo_held(10.0, 10.2));
    }
}
