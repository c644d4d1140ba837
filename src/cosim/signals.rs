//! Signal windows from a running SUMO: the future state of one link of a
//! traffic light, built from its program (phases, durations) and its
//! current phase and next scheduled switch.
//!
//! **Fixed-time programs** (SUMO logic type 0, static): the current phase
//! ends at SUMO's next switch, the following phases last their programmed
//! durations, in program order (or the first `next` index when a phase
//! names its successors). This is exact as long as nobody changes the
//! program.
//!
//! **Actuated programs** (any other type): the future is a prediction.
//! The current phase ends at SUMO's currently scheduled switch
//! (`getNextSwitch`: for an actuated phase the end that the detector
//! gaps allow so far; traffic arriving later may still extend it up to
//! `maxDur`), and the following phases last their programmed `duration`
//! clamped to `[minDur, maxDur]`. A car that reaches its link's detector
//! before that switch keeps the green for itself ([`own_approach_switch`]):
//! the switch it plans against is later by the time its detection keeps
//! the phase going, up to `maxDur`. The co-simulation measures this
//! prediction's error against the switch SUMO actually makes
//! ([`crate::cosim::run`] records each predicted next change of a link's
//! state and the time it happened).

use super::traci::Logic;
use crate::scenario::{SignalInterval, SignalState};

/// The state of a SUMO link character (`G g o O` green, `y Y` yellow,
/// `r R u s` red; anything else, e.g. `O` off, counts as green: the
/// signal does not stop the car).
pub fn link_state(c: char) -> SignalState {
    match c {
        'y' | 'Y' => SignalState::Yellow,
        'r' | 'R' | 'u' | 's' => SignalState::Red,
        _ => SignalState::Green,
    }
}

/// Whether a logic type is fixed-time (SUMO's `TrafficLightType::STATIC`).
pub fn is_fixed_time(logic: &Logic) -> bool {
    logic.kind == 0
}

/// The predicted state intervals of link `link` from `t_now_s` to at
/// least `until_s` (absolute simulation time, s), given the program, the
/// current phase and SUMO's next switch time. Consecutive equal states
/// are merged. Returns `None` if the link index or the phase is not in
/// the program.
pub fn link_timeline(
    logic: &Logic,
    current_phase: usize,
    next_switch_s: f64,
    link: usize,
    t_now_s: f64,
    until_s: f64,
) -> Option<Vec<SignalInterval>> {
    let n = logic.phases.len();
    if n == 0 || current_phase >= n {
        return None;
    }
    let state_of = |p: usize| -> Option<SignalState> {
        logic.phases[p].state.chars().nth(link).map(link_state)
    };
    let fixed = is_fixed_time(logic);
    let mut out: Vec<SignalInterval> = Vec::new();
    let mut push = |a: f64, b: f64, s: SignalState| {
        if b <= a {
            return;
        }
        match out.last_mut() {
            Some(last) if last.state == s => last.end_s = b,
            _ => out.push(SignalInterval {
                start_s: a,
                end_s: b,
                state: s,
            }),
        }
    };
    let mut p = current_phase;
    let mut t = t_now_s;
    let mut end = next_switch_s.max(t_now_s);
    push(t, end, state_of(p)?);
    // Guard against programs of zero-length phases only.
    let mut guard = 0usize;
    while end < until_s && guard < 100_000 {
        guard += 1;
        t = end;
        p = logic.phases[p]
            .next
            .first()
            .copied()
            .filter(|&q| q < n)
            .unwrap_or((p + 1) % n);
        let ph = &logic.phases[p];
        let d = if fixed {
            ph.duration_s
        } else {
            let lo = ph.min_dur_s.max(0.0);
            let hi = if ph.max_dur_s >= lo {
                ph.max_dur_s
            } else {
                f64::INFINITY
            };
            ph.duration_s.clamp(lo, hi)
        };
        end = t + d.max(0.0);
        push(t, end, state_of(p)?);
    }
    if out.is_empty() {
        return None;
    }
    // The controller's `state_at` holds the last state past the end; make
    // the timeline reach `until_s` in any case.
    if let Some(last) = out.last_mut() {
        last.end_s = last.end_s.max(until_s);
    }
    Some(out)
}

/// SUMO's defaults of the actuated program's parameters `detector-gap`
/// (the detectors lie this many seconds at the lane's speed before the
/// stop line) and `max-gap` (a phase is extended while vehicles pass its
/// detectors less than this far apart), s.
pub const DEFAULT_DETECTOR_GAP_S: f64 = 2.0;
/// See [`DEFAULT_DETECTOR_GAP_S`].
pub const DEFAULT_MAX_GAP_S: f64 = 3.0;

/// The time a car detected at an actuated light keeps a green going past
/// the switch scheduled before its detection, s: it crosses the stop line
/// `detector_gap_s` after its detector (at the lane's speed, sooner than
/// that never), and the phase lasts `max_gap_s` past the detection.
pub fn own_actuation_s(detector_gap_s: f64, max_gap_s: f64) -> f64 {
    detector_gap_s.min(max_gap_s).max(0.0)
}

/// The switch a car approaching link `link` plans against: SUMO's
/// scheduled switch `next_switch_s` of the current phase, extended by
/// `extension_s` ([`own_actuation_s`]) when the program is actuated, the
/// phase is green for the link and can still be extended (it began at
/// `phase_start_s`, and it ends by `maxDur` whatever the traffic). A car
/// that crosses by the extended switch at no more than the lane's speed
/// has passed its detector by the scheduled one, so the detection that
/// keeps the green going is its own.
pub fn own_approach_switch(
    logic: &Logic,
    phase: usize,
    next_switch_s: f64,
    phase_start_s: f64,
    link: usize,
    extension_s: f64,
) -> f64 {
    let Some(ph) = logic.phases.get(phase) else {
        return next_switch_s;
    };
    let green = matches!(ph.state.chars().nth(link), Some('G' | 'g'));
    let extendable = ph.max_dur_s > ph.min_dur_s;
    if is_fixed_time(logic) || !green || !extendable {
        return next_switch_s;
    }
    let latest = phase_start_s + ph.max_dur_s;
    next_switch_s.max((next_switch_s + extension_s).min(latest))
}

/// `intervals` (a link's timeline from [`link_timeline`]) with the link
/// red from `t_s` until `until_s` (s): the junction is not to be entered
/// before then, whatever the light shows (a crossing vehicle still in it:
/// [`super::yielding::occupied`]). What the timeline said before `t_s`
/// and after `until_s` stays; equal neighbours are merged.
pub fn red_until(intervals: &[SignalInterval], t_s: f64, until_s: f64) -> Vec<SignalInterval> {
    if until_s <= t_s {
        return intervals.to_vec();
    }
    let mut out: Vec<SignalInterval> = Vec::with_capacity(intervals.len() + 2);
    let push = |iv: SignalInterval, out: &mut Vec<SignalInterval>| {
        if iv.end_s <= iv.start_s {
            return;
        }
        match out.last_mut() {
            Some(last) if last.state == iv.state && (last.end_s - iv.start_s).abs() < 1e-9 => {
                last.end_s = iv.end_s;
            }
            _ => out.push(iv),
        }
    };
    for iv in intervals.iter().filter(|iv| iv.start_s < t_s) {
        push(
            SignalInterval {
                end_s: iv.end_s.min(t_s),
                ..*iv
            },
            &mut out,
        );
    }
    let first = intervals.first().map_or(t_s, |iv| iv.start_s.min(t_s));
    push(
        SignalInterval {
            start_s: t_s.max(first),
            end_s: until_s,
            state: SignalState::Red,
        },
        &mut out,
    );
    for iv in intervals.iter().filter(|iv| iv.end_s > until_s) {
        push(
            SignalInterval {
                start_s: iv.start_s.max(until_s),
                ..*iv
            },
            &mut out,
        );
    }
    if intervals.last().is_none_or(|iv| iv.end_s <= until_s) {
        // the timeline ended within the hold: its last state follows it
        if let Some(last) = intervals.last() {
            push(
                SignalInterval {
                    start_s: until_s,
                    end_s: until_s + 1.0,
                    state: last.state,
                },
                &mut out,
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::traci::Phase;

    fn logic(kind: i32) -> Logic {
        let ph = |d: f64, s: &str, lo: f64, hi: f64| Phase {
            duration_s: d,
            state: s.to_string(),
            min_dur_s: lo,
            max_dur_s: hi,
            next: vec![],
        };
        Logic {
            program_id: "0".into(),
            kind,
            current_phase: 0,
            phases: vec![
                ph(30.0, "Gr", 10.0, 40.0),
                ph(3.0, "yr", 3.0, 3.0),
                ph(20.0, "rG", 5.0, 50.0),
                ph(3.0, "ry", 3.0, 3.0),
            ],
        }
    }

    #[test]
    fn fixed_time_timeline_repeats_the_cycle() {
        let l = logic(0);
        let tl = link_timeline(&l, 0, 110.0, 0, 100.0, 200.0).unwrap();
        // green to the switch, yellow 3 s, red 23 s, green 30 s, ...
        assert_eq!(tl[0].state, SignalState::Green);
        assert_eq!(tl[0].end_s, 110.0);
        assert_eq!(tl[1].state, SignalState::Yellow);
        assert_eq!(tl[1].end_s, 113.0);
        assert_eq!(tl[2].state, SignalState::Red);
        assert_eq!(tl[2].end_s, 136.0);
        assert_eq!(tl[3].state, SignalState::Green);
        assert_eq!(tl[3].end_s, 166.0);
        assert!(tl.last().unwrap().end_s >= 200.0);
        // link 1 is red through phases 0 and 1 (merged)
        let tl1 = link_timeline(&l, 0, 110.0, 1, 100.0, 150.0).unwrap();
        assert_eq!(tl1[0].state, SignalState::Red);
        assert_eq!(tl1[0].end_s, 113.0);
    }

    #[test]
    fn a_car_keeps_an_actuated_green_by_its_own_detection_up_to_max_dur() {
        let ext = own_actuation_s(DEFAULT_DETECTOR_GAP_S, DEFAULT_MAX_GAP_S);
        assert_eq!(ext, 2.0);
        assert_eq!(
            own_actuation_s(2.0, 1.5),
            1.5,
            "the phase ends max-gap after the detection"
        );
        let l = logic(3);
        // phase 0 (green for link 0, 10–40 s) began at 100 s, scheduled to end at 110 s
        assert_eq!(own_approach_switch(&l, 0, 110.0, 100.0, 0, ext), 112.0);
        // near maxDur: the phase ends at 140 s whatever the traffic
        assert_eq!(own_approach_switch(&l, 0, 139.0, 100.0, 0, ext), 140.0);
        assert_eq!(own_approach_switch(&l, 0, 140.0, 100.0, 0, ext), 140.0);
        // red for link 1: nothing to keep
        assert_eq!(own_approach_switch(&l, 0, 110.0, 100.0, 1, ext), 110.0);
        // a fixed phase (yellow, minDur = maxDur) and a fixed-time program
        assert_eq!(own_approach_switch(&l, 1, 110.0, 100.0, 0, ext), 110.0);
        assert_eq!(
            own_approach_switch(&logic(0), 0, 110.0, 100.0, 0, ext),
            110.0
        );
    }

    #[test]
    fn actuated_durations_clamped_and_bad_links_rejected() {
        let mut l = logic(3);
        l.phases[2].duration_s = 80.0; // above maxDur 50
        let tl = link_timeline(&l, 1, 101.0, 1, 100.0, 200.0).unwrap();
        assert_eq!(tl[0].state, SignalState::Red);
        assert_eq!(tl[1].state, SignalState::Green);
        assert_eq!(tl[1].end_s - tl[1].start_s, 50.0);
        assert!(link_timeline(&l, 0, 101.0, 7, 100.0, 200.0).is_none());
        assert!(link_timeline(&l, 9, 101.0, 0, 100.0, 200.0).is_none());
    }

    #[test]
    fn a_hold_is_red_until_its_end_and_leaves_the_rest_of_the_timeline() {
        let iv = |a: f64, b: f64, st: SignalState| SignalInterval {
            start_s: a,
            end_s: b,
            state: st,
        };
        use SignalState::{Green as G, Red as R, Yellow as Y};
        let tl = vec![
            iv(100.0, 110.0, G),
            iv(110.0, 113.0, Y),
            iv(113.0, 140.0, R),
        ];
        // a hold within the green: red, then the rest of the green
        let h = red_until(&tl, 100.0, 104.0);
        assert_eq!(h[0], iv(100.0, 104.0, R));
        assert_eq!(h[1], iv(104.0, 110.0, G));
        assert_eq!(&h[2..], &tl[1..]);
        // a hold into the red merges with it
        let h = red_until(&tl, 100.0, 120.0);
        assert_eq!(h, vec![iv(100.0, 140.0, R)]);
        // past the timeline's end: the last state follows the hold
        let h = red_until(&[iv(100.0, 110.0, G)], 100.0, 115.0);
        assert_eq!(h, vec![iv(100.0, 115.0, R), iv(115.0, 116.0, G)]);
        // what lay before the hold stays; an empty hold changes nothing
        let h = red_until(&tl, 105.0, 107.0);
        assert_eq!(h[0], iv(100.0, 105.0, G));
        assert_eq!(h[1], iv(105.0, 107.0, R));
        assert_eq!(h[2], iv(107.0, 110.0, G));
        assert_eq!(red_until(&tl, 105.0, 105.0), tl);
        for w in h.windows(2) {
            assert_eq!(w[0].end_s, w[1].start_s, "contiguous: {h:?}");
        }
    }
}
