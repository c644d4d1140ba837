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
//! Before its stop line, a car in a yield zone also waits while the
//! junction is occupied ([`occupied`]): while a foe that entered the
//! junction before it (a left turner still waiting at its internal stop
//! point when its phase has ended, a late crosser) has not cleared the
//! car's path, the car's link counts as red.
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

use super::traci::{ControlledLink, JunctionFoe};
use std::collections::HashMap;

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

/// The links of a traffic light as the occupancy rule reads them
/// ([`leftover_lanes`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TlsLinks {
    /// Per link index: the incoming lanes.
    pub from_lanes: Vec<Vec<String>>,
    /// Per link index: its internal lanes (each via lane and, past an
    /// internal junction, the lane after it).
    pub lanes: Vec<Vec<String>>,
    /// The link index of each internal lane.
    pub link_of: HashMap<String, usize>,
}

impl TlsLinks {
    /// From SUMO's controlled links (per link index) and, for each via
    /// lane, the internal lane that follows it past an internal junction.
    pub fn new(links: &[Vec<ControlledLink>], after: &HashMap<String, String>) -> Self {
        let mut out = Self::default();
        for (k, ls) in links.iter().enumerate() {
            let mut from = Vec::new();
            let mut lanes = Vec::new();
            for l in ls {
                from.push(l.from_lane.clone());
                let mut via = l.via_lane.as_str();
                while !via.is_empty() && !lanes.iter().any(|x: &String| x == via) {
                    lanes.push(via.to_string());
                    out.link_of.insert(via.to_string(), k);
                    via = after.get(via).map_or("", |s| s.as_str());
                }
            }
            out.from_lanes.push(from);
            out.lanes.push(lanes);
        }
        out
    }
}

/// The internal lanes on which a vehicle left in the junction from an
/// earlier phase could meet a car on link `k` of a light (`links`) whose
/// state string is now `state`: the internal foes of the car's own lanes
/// (SUMO's `lane.getInternalFoes`, by `foes_of`) that belong to links not
/// green now, other than those from the car's own incoming lanes (they
/// diverge from its lane; the vehicle on them was its leader), with the
/// internal lanes of the same link that lead to them (a left turner waits
/// at its internal stop point on a lane before the one that crosses).
pub fn leftover_lanes<'a>(
    k: usize,
    links: &'a TlsLinks,
    foes_of: &'a HashMap<String, Vec<String>>,
    state: &str,
) -> Vec<&'a str> {
    let (Some(own), Some(from)) = (links.lanes.get(k), links.from_lanes.get(k)) else {
        return Vec::new();
    };
    let states: Vec<char> = state.chars().collect();
    let mut out: Vec<&str> = Vec::new();
    for lane in own {
        for f in foes_of.get(lane).into_iter().flatten() {
            let Some(&kf) = links.link_of.get(f) else {
                continue;
            };
            let green = states
                .get(kf)
                .is_none_or(|c| matches!(c, 'G' | 'g' | 'O' | 'o'));
            let same_source = links
                .from_lanes
                .get(kf)
                .is_some_and(|fl| fl.iter().any(|l| from.contains(l)));
            if green || same_source {
                continue;
            }
            let chain = &links.lanes[kf];
            let upto = chain.iter().position(|l| l == f).map_or(0, |i| i + 1);
            for l in &chain[..upto] {
                if !out.contains(&l.as_str()) {
                    out.push(l);
                }
            }
        }
    }
    out
}

/// A vehicle on one of a car's leftover lanes ([`leftover_lanes`]) and,
/// when SUMO lists it among the car's junction foes, the conflict.
#[derive(Debug, Clone, Copy)]
pub struct Occupant<'a> {
    /// The vehicle's id.
    pub id: &'a str,
    /// Its speed, m/s.
    pub v_mps: f64,
    /// Its length, m.
    pub length_m: f64,
    /// The conflict SUMO reports for it (the one it clears last); `None`
    /// when SUMO lists none (a vehicle waiting at an internal stop point
    /// does not announce its next link).
    pub conflict: Option<&'a JunctionFoe>,
    /// How far it drives until its rear has left the junction's internal
    /// lanes, m (the rest of its lanes through the junction plus its
    /// length): when SUMO lists no conflict, the bound of its clearing.
    pub leave_m: f64,
}

/// A junction the controlled car must not enter yet.
#[derive(Debug, Clone, PartialEq)]
pub struct Occupied {
    /// The vehicle still in the junction (the one clearing last).
    pub foe_id: String,
    /// When it is expected to have cleared the conflict (without a
    /// conflict from SUMO: the junction), s from now; infinite when it is
    /// waiting inside the junction (at most [`WAITING_MPS`]) and may move
    /// off at any moment.
    pub clear_in_s: f64,
}

/// How much earlier than the controlled car can reach a conflict a
/// vehicle still in the junction must have cleared it, s.
pub const CLEAR_MARGIN_S: f64 = 1.5;

/// Speed below which a vehicle inside the junction counts as waiting
/// there (it may move off at any moment), m/s.
pub const WAITING_MPS: f64 = 0.5;

/// Whether the junction ahead of a controlled car is occupied: the car is
/// `stop_m` (m) before its stop line at `v_mps` (m/s), accelerating at
/// most at `a_max_mps2` (m/s²), and `occupants` are the vehicles on its
/// leftover lanes ([`leftover_lanes`]).
///
/// SUMO decides the right of way of vehicles approaching a junction, and
/// a signal separates the movements that cross. A vehicle left in the
/// junction from an earlier phase is another matter: a permissive left
/// turner still waiting at its internal stop point when its phase has
/// ended. Its internal junction lets it go as soon as the internal lanes
/// crossing its path are empty, without regard to a car still approaching
/// on the new green, and that car finds it in its path. A careful driver
/// waits until the junction is clear: so does the controlled car. An
/// occupant counts unless SUMO's conflict shows its rear out of the
/// conflict area, or, at its present speed, it will have cleared the
/// conflict (without a conflict from SUMO: the junction,
/// [`Occupant::leave_m`]) [`CLEAR_MARGIN_S`] before the car could reach
/// it (its conflict, or else its stop line).
pub fn occupied(
    stop_m: f64,
    v_mps: f64,
    a_max_mps2: f64,
    occupants: &[Occupant<'_>],
) -> Option<Occupied> {
    let mut out: Option<Occupied> = None;
    for o in occupants {
        let (clear_m, reach_m) = match o.conflict {
            Some(c) => (c.foe_exit_dist_m + o.length_m, c.ego_dist_m),
            None => (o.leave_m, stop_m),
        };
        if clear_m <= 0.0 {
            continue;
        }
        let clear_in_s = if o.v_mps > WAITING_MPS {
            clear_m / o.v_mps
        } else {
            f64::INFINITY
        };
        let reach_s = earliest_arrival_s(reach_m, v_mps, a_max_mps2);
        if clear_in_s + CLEAR_MARGIN_S <= reach_s {
            continue;
        }
        if out.as_ref().is_none_or(|x| clear_in_s > x.clear_in_s) {
            out = Some(Occupied {
                foe_id: o.id.to_string(),
                clear_in_s,
            });
        }
    }
    out
}

/// How much earlier or later a hold's expected end must move for the car
/// to re-plan before its next update, s; also how long a hold on a foe
/// that was waiting stands once nobody is listed in the junction.
pub const HOLD_REVIEW_S: f64 = 2.0;

/// How long ahead the link of a car held by a waiting foe is planned as
/// red, s: beyond the MPC's horizon, so that the car plans to stop at its
/// line (the hold itself is reviewed every step).
pub const HOLD_WAITING_RED_S: f64 = 60.0;

/// A controlled car held before its stop line by a vehicle left in the
/// junction ([`occupied`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Hold {
    /// The vehicle clearing last.
    pub foe: String,
    /// Until when the car's link is planned as red, s (simulation time).
    pub until_s: f64,
    /// Until when the hold stands once nobody is listed on the leftover
    /// lanes any more, s: the foe's expected clearing (a vehicle drops off
    /// a lane's list once its front is on the next lane, its rear perhaps
    /// still in the conflict), or a review for a foe that was waiting.
    pub unlisted_until_s: f64,
}

/// What a step shows of the junction ahead of a controlled car.
pub enum JunctionSeen<'a> {
    /// The car is not before the stop line of a yield zone.
    NotApproaching,
    /// Nobody is on its leftover lanes.
    Nobody,
    /// Vehicles are on its leftover lanes: `listed` says whether a vehicle
    /// is among them, `occupied` what [`occupied`] makes of them.
    Listed {
        /// Whether a vehicle (by id) is on the leftover lanes.
        listed: &'a dyn Fn(&str) -> bool,
        /// The junction occupied, or not.
        occupied: Option<Occupied>,
    },
}

/// A hold after one step's review ([`review_hold`]).
#[derive(Debug, Clone, PartialEq)]
pub struct HoldReview {
    /// The hold now.
    pub hold: Option<Hold>,
    /// A hold began this step.
    pub started: bool,
    /// The car re-plans now (a hold began, ended, or its end moved by
    /// more than [`HOLD_REVIEW_S`] earlier or 0.5 s later).
    pub replan: bool,
}

/// The hold of a controlled car after the step at `t_s` (s) showed it
/// `seen`, with `hold` its hold before. A hold on a moving foe lasts until
/// its expected clearing plus [`CLEAR_MARGIN_S`]; on a waiting foe the link
/// is planned red for [`HOLD_WAITING_RED_S`]. A hold ends when the foe is
/// still listed but no longer occupies the car's path, when the car is no
/// longer approaching, or when nobody has been listed past the hold's
/// [`Hold::unlisted_until_s`].
pub fn review_hold(hold: Option<&Hold>, t_s: f64, seen: JunctionSeen<'_>) -> HoldReview {
    let release = |had: bool| HoldReview {
        hold: None,
        started: false,
        replan: had,
    };
    let keep = |h: &Hold| HoldReview {
        hold: Some(h.clone()),
        started: false,
        replan: false,
    };
    match (seen, hold) {
        (JunctionSeen::NotApproaching, h) => release(h.is_some()),
        (JunctionSeen::Nobody, Some(h)) if t_s < h.unlisted_until_s => keep(h),
        (JunctionSeen::Nobody, h) => release(h.is_some()),
        (
            JunctionSeen::Listed {
                occupied: Some(o), ..
            },
            h,
        ) => {
            let (until_s, unlisted_until_s) = if o.clear_in_s.is_finite() {
                let u = t_s + o.clear_in_s + CLEAR_MARGIN_S;
                (u, u)
            } else {
                (t_s + HOLD_WAITING_RED_S, t_s + HOLD_REVIEW_S)
            };
            let replan =
                h.is_none_or(|h| until_s > h.until_s + 0.5 || until_s < h.until_s - HOLD_REVIEW_S);
            HoldReview {
                hold: Some(Hold {
                    foe: o.foe_id,
                    until_s,
                    unlisted_until_s,
                }),
                started: h.is_none(),
                replan,
            }
        }
        (
            JunctionSeen::Listed {
                listed,
                occupied: None,
            },
            Some(h),
        ) => {
            if listed(&h.foe) || t_s >= h.unlisted_until_s {
                release(true)
            } else {
                // the foe left the lanes, its rear perhaps not the conflict
                keep(h)
            }
        }
        (JunctionSeen::Listed { occupied: None, .. }, None) => release(false),
    }
}

/// The earliest time a car at `v_mps` (m/s) accelerating at `a_mps2`
/// (m/s²) covers `dist_m` (m), s.
pub fn earliest_arrival_s(dist_m: f64, v_mps: f64, a_mps2: f64) -> f64 {
    let (d, v) = (dist_m.max(0.0), v_mps.max(0.0));
    if a_mps2 <= 0.0 {
        return if v > 0.0 { d / v } else { f64::INFINITY };
    }
    (-v + (v * v + 2.0 * a_mps2 * d).sqrt()) / a_mps2
}

#[cfg(test)]
mod tests {
    use super::*;

    fn conflict(foe: &str, ego_dist: f64, foe_exit: f64) -> JunctionFoe {
        JunctionFoe {
            foe_id: foe.into(),
            ego_dist_m: ego_dist,
            foe_dist_m: foe_exit - 3.0,
            ego_exit_dist_m: ego_dist + 3.2,
            foe_exit_dist_m: foe_exit,
            ego_lane: ":J6_11_1".into(),
            foe_lane: ":J6_16_0".into(),
            ego_response: true,
            foe_response: true,
        }
    }

    /// The corridor's J6, in part: link 9 a left turn from S6 (via
    /// `:J6_9_0`, then `:J6_16_0` past its internal junction), links 10
    /// and 11 a right turn and the through lane from `J5_J6.-60_0`.
    fn j6() -> (TlsLinks, HashMap<String, Vec<String>>) {
        let cl = |f: &str, t: &str, v: &str| ControlledLink {
            from_lane: f.into(),
            to_lane: t.into(),
            via_lane: v.into(),
        };
        let mut links: Vec<Vec<ControlledLink>> = vec![vec![]; 9];
        links.push(vec![cl("S6_J6_0", "J6_J5_1", ":J6_9_0")]);
        links.push(vec![cl("J5_J6.-60_0", "J6_S6_0", ":J6_10_0")]);
        links.push(vec![cl("J5_J6.-60_0", "J6_J7_0", ":J6_11_0")]);
        let after: HashMap<String, String> =
            [(":J6_9_0".to_string(), ":J6_16_0".to_string())].into();
        let foes: HashMap<String, Vec<String>> = [(
            ":J6_11_0".to_string(),
            vec![
                ":J6_16_0".to_string(),
                ":J6_9_0".to_string(),
                ":J6_10_0".to_string(),
                ":J6_1_0".to_string(),
            ],
        )]
        .into();
        (TlsLinks::new(&links, &after), foes)
    }

    #[test]
    fn the_leftover_lanes_are_crossing_lanes_of_links_not_green_now() {
        let (links, foes) = j6();
        assert_eq!(links.link_of[":J6_16_0"], 9);
        assert_eq!(links.lanes[9], vec![":J6_9_0", ":J6_16_0"]);
        // the through lane's green, the left turn's red: the turner's lanes
        // (not the right turn from the car's own lane; not an unknown lane)
        let state = "rrrGGGrrrrGGGr";
        // (`:J6_9_0`, where the turner waits, leads to `:J6_16_0`)
        assert_eq!(
            leftover_lanes(11, &links, &foes, state),
            vec![":J6_9_0", ":J6_16_0"]
        );
        // the right turn from the car's own lane red as well: still not a
        // leftover (a vehicle there is behind the car or beside it)
        assert_eq!(
            leftover_lanes(11, &links, &foes, "rrrGGGrrrrrGGr"),
            vec![":J6_9_0", ":J6_16_0"]
        );
        // the turner's phase green as well (a permissive conflict): SUMO's
        // right of way, not a leftover
        let both = "rrrGGGrrrgGGGr";
        assert!(leftover_lanes(11, &links, &foes, both).is_empty());
        // a link index the light does not have: nothing
        assert!(leftover_lanes(40, &links, &foes, state).is_empty());
    }

    #[test]
    fn a_vehicle_left_in_the_junction_holds_a_car_that_could_reach_it() {
        // the corridor's case: a left turner waiting at its internal stop
        // point, unlisted by SUMO, a car 2 m before its line at 4.8 m/s
        let waiting = Occupant {
            id: "x6_sw.2",
            v_mps: 0.0,
            length_m: 4.8,
            conflict: None,
            leave_m: 21.4 + 4.8,
        };
        let o = occupied(2.0, 4.8, 2.5, &[waiting]).expect("held");
        assert_eq!(o.foe_id, "x6_sw.2");
        assert!(o.clear_in_s.is_infinite());
        // a listed occupant whose rear has left the conflict does not hold
        let gone = conflict("x6_sw.2", 8.0, -5.0);
        let out = Occupant {
            conflict: Some(&gone),
            v_mps: 6.0,
            ..waiting
        };
        assert_eq!(occupied(2.0, 4.8, 2.5, &[out]), None);
        // a moving occupant clearing well before the car can get there
        // does not hold it; one clearing as the car gets there does
        let far = conflict("x6_sw.2", 60.0, 6.0);
        let moving = Occupant {
            conflict: Some(&far),
            v_mps: 8.0,
            ..waiting
        };
        assert_eq!(
            occupied(55.0, 10.0, 2.5, &[moving]),
            None,
            "clears in 1.35 s, the car needs 4.0 s"
        );
        let near = conflict("x6_sw.2", 8.0, 6.0);
        let o = occupied(
            2.0,
            10.0,
            2.5,
            &[Occupant {
                conflict: Some(&near),
                ..moving
            }],
        )
        .expect("the car is 0.7 s away");
        assert!((o.clear_in_s - 10.8 / 8.0).abs() < 1e-12);
        // of several, the one clearing last
        let late = Occupant {
            id: "late",
            ..waiting
        };
        let both = [
            Occupant {
                conflict: Some(&near),
                ..moving
            },
            late,
        ];
        assert_eq!(occupied(2.0, 10.0, 2.5, &both).unwrap().foe_id, "late");
        assert_eq!(occupied(2.0, 10.0, 2.5, &[]), None);
        // unlisted and moving: it counts until it can have left the
        // junction, at its speed, before the car could reach the stop line
        let leaving = Occupant {
            v_mps: 8.0,
            leave_m: 10.0,
            ..waiting
        };
        assert!(
            occupied(2.0, 10.0, 2.5, &[leaving]).is_some(),
            "1.25 s to leave, 0.2 s away"
        );
        assert_eq!(occupied(60.0, 10.0, 2.5, &[leaving]), None, "4.0 s away");
    }

    #[test]
    fn a_hold_lasts_while_its_foe_blocks_and_until_its_rear_can_have_cleared() {
        let waiting = || Occupied {
            foe_id: "turner".into(),
            clear_in_s: f64::INFINITY,
        };
        let listed_turner = |v: &str| v == "turner";
        let nobody_else = |_: &str| false;
        let seen = |o: Option<Occupied>| JunctionSeen::Listed {
            listed: &listed_turner,
            occupied: o,
        };
        // a waiting foe: the hold begins, the link red beyond the horizon
        let r = review_hold(None, 10.0, seen(Some(waiting())));
        assert!(r.started && r.replan);
        let h = r.hold.clone().expect("held");
        assert_eq!(h.until_s, 10.0 + HOLD_WAITING_RED_S);
        assert_eq!(h.unlisted_until_s, 10.0 + HOLD_REVIEW_S);
        // still waiting a step later: kept, no re-plan before the update
        let r = review_hold(Some(&h), 10.1, seen(Some(waiting())));
        assert!(!r.started && !r.replan);
        let h = r.hold.unwrap();
        // it moves off, clearing in 3 s: much earlier, re-planned
        let moving = Occupied {
            clear_in_s: 3.0,
            ..waiting()
        };
        let r = review_hold(Some(&h), 10.2, seen(Some(moving.clone())));
        assert!(r.replan && !r.started);
        let h = r.hold.unwrap();
        assert!((h.until_s - (10.2 + 3.0 + CLEAR_MARGIN_S)).abs() < 1e-12);
        assert_eq!(h.unlisted_until_s, h.until_s);
        // its front on the next lane: nobody listed, the hold stands
        // until the clearing it was expected at, then ends
        let r = review_hold(Some(&h), 11.0, JunctionSeen::Nobody);
        assert_eq!(r.hold.as_ref(), Some(&h));
        assert!(!r.replan);
        let r = review_hold(Some(&h), h.unlisted_until_s, JunctionSeen::Nobody);
        assert_eq!(r.hold, None);
        assert!(r.replan);
        // listed and clear of the car's path: released at once
        let r = review_hold(Some(&h), 11.0, seen(None));
        assert_eq!(r.hold, None);
        assert!(r.replan);
        // gone from the lanes while another, harmless, vehicle is listed:
        // still held until its expected clearing
        let other = JunctionSeen::Listed {
            listed: &nobody_else,
            occupied: None,
        };
        assert_eq!(review_hold(Some(&h), 11.0, other).hold.as_ref(), Some(&h));
        // the car past its line (or out of its zone): released
        let r = review_hold(Some(&h), 11.0, JunctionSeen::NotApproaching);
        assert!(r.hold.is_none() && r.replan);
        // no hold, nothing in the way: nothing to do
        let r = review_hold(None, 11.0, JunctionSeen::Nobody);
        assert!(r.hold.is_none() && !r.replan && !r.started);
        // a foe that was waiting and vanished (removed): reviewed after 2 s
        let w = review_hold(None, 20.0, seen(Some(waiting()))).hold.unwrap();
        assert!(review_hold(Some(&w), 21.9, JunctionSeen::Nobody)
            .hold
            .is_some());
        assert!(review_hold(Some(&w), 22.0, JunctionSeen::Nobody)
            .hold
            .is_none());
        // clearing later by more than 0.5 s: re-planned
        let later = Occupied {
            clear_in_s: 4.0,
            ..waiting()
        };
        let r = review_hold(Some(&h), 10.3, seen(Some(later)));
        assert!(r.replan);
    }

    #[test]
    fn the_earliest_arrival_accelerates_from_the_present_speed() {
        assert!((earliest_arrival_s(8.0, 0.0, 2.0) - 8f64.sqrt()).abs() < 1e-12);
        assert!((earliest_arrival_s(10.0, 10.0, 0.0) - 1.0).abs() < 1e-12);
        assert_eq!(earliest_arrival_s(10.0, 0.0, 0.0), f64::INFINITY);
        // d = v t + a t²/2 at the returned t
        let t = earliest_arrival_s(30.0, 5.0, 2.5);
        assert!((5.0 * t + 1.25 * t * t - 30.0).abs() < 1e-9);
    }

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
