//! The gap guard: a per-plant-step check on the measured state that keeps
//! the bumper gap at or above the hard minimum whatever the controller's
//! prediction said.
//!
//! The guard keeps an invariant: from the measured state, braking at the
//! ego's emergency deceleration from this step on keeps the gap ≥ `g_hard`
//! at every later plant step, even if the lead brakes from now at its
//! worst-case deceleration. Before an input is applied, the guard steps the
//! ego's kinematics once with it and checks the invariant at the state it
//! leads to, against the lead after one step of worst-case braking (the
//! real lead can only be further ahead and faster). If the invariant would
//! break, the step brakes instead; that keeps the invariant, because
//! braking is the strategy the invariant is about. So the measured gap
//! never falls below `g_hard` as long as the lead brakes no harder than
//! assumed and the plant achieves the emergency deceleration.
//!
//! The ego's braking is modelled on the plant's own integration (explicit
//! Euler, SPEC §3: `d(k+1) = d(k) + dt·v(k)`, `v(k+1) = max(v(k) − b·dt, 0)`),
//! the lead's in continuous time (it is a recorded trajectory), and the gap
//! is checked at the plant's steps, where it is measured.

/// The braking the gap guard assumes, and what it keeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GapGuard {
    /// Hard minimum bumper gap kept on the measured state, m.
    pub gap_hard_m: f64,
    /// Deceleration of the ego's emergency brake, m/s² (positive); the
    /// plant must achieve it (the closed loop brakes with exactly it).
    pub ego_decel_mps2: f64,
    /// Hardest braking assumed of the lead, m/s² (positive). A lead
    /// measured braking harder is assumed to keep its measured deceleration.
    pub lead_decel_mps2: f64,
    /// Plant step, s.
    pub dt_s: f64,
}

/// Distance a car at `v` (m/s) covers in `t` (s) braking at `b` (m/s²,
/// positive) until it stops, continuous time, m.
fn braking_distance(v: f64, b: f64, t: f64) -> f64 {
    let v = v.max(0.0);
    if b <= 0.0 {
        return v * t;
    }
    let t = t.min(v / b);
    v * t - 0.5 * b * t * t
}

/// Longest chain of plant steps the guard looks at (a car at 1 000 m/s
/// braking at 0.5 m/s² over 0.1 s steps): beyond it the state counts as
/// unsafe, so a degenerate input can never make the check loop forever.
const MAX_STEPS: usize = 200_000;

impl GapGuard {
    /// The lead's worst-case deceleration given its measured acceleration
    /// `a_lead` (m/s²), m/s² (positive).
    fn lead_decel(&self, a_lead: f64) -> f64 {
        self.lead_decel_mps2.max(-a_lead).max(0.0)
    }

    /// Smallest bumper gap at the plant steps from now on, m, if the ego
    /// (at `v_ego`, m/s) brakes at its emergency deceleration from this step
    /// on and the lead (at `v_lead`, m/s, measured acceleration `a_lead`,
    /// m/s²) brakes at its worst case from now. `gap` is the bumper gap now, m.
    pub fn min_gap_braking(&self, gap: f64, v_ego: f64, v_lead: f64, a_lead: f64) -> f64 {
        let (dt, be, bl) = (self.dt_s, self.ego_decel_mps2, self.lead_decel(a_lead));
        if !(gap.is_finite() && v_ego.is_finite() && v_lead.is_finite()) || dt <= 0.0 || be <= 0.0 {
            return f64::NEG_INFINITY;
        }
        let (mut ego, mut v, mut min) = (0.0, v_ego.max(0.0), gap);
        let mut j = 0usize;
        // The ego moves by its speed at the start of each step, its speed
        // falls by be·dt per step (the plant's Euler rule); once it stands,
        // the gap cannot shrink any more (the lead never reverses).
        while v > 0.0 {
            if j >= MAX_STEPS {
                return f64::NEG_INFINITY;
            }
            ego += v * dt;
            v = (v - be * dt).max(0.0);
            j += 1;
            let lead = braking_distance(v_lead, bl, j as f64 * dt);
            min = min.min(gap + lead - ego);
        }
        min
    }

    /// Whether the state is safe: braking from now keeps the gap ≥ `g_hard`
    /// at every plant step against the lead's worst case.
    pub fn is_safe(&self, gap: f64, v_ego: f64, v_lead: f64, a_lead: f64) -> bool {
        self.min_gap_braking(gap, v_ego, v_lead, a_lead) >= self.gap_hard_m
    }

    /// Whether an input may be applied for one plant step: with the bumper
    /// gap `gap` (m), the ego at `v_ego` (m/s) now and at `v_ego_next`
    /// (m/s) after the step under that input, and the lead at `v_lead` (m/s)
    /// with measured acceleration `a_lead` (m/s²), the state after the step
    /// is safe ([`GapGuard::is_safe`]) even if the lead brakes at its worst
    /// case during the step. The ego's position after the step is
    /// `dt·v_ego` ahead whatever the input (the plant's Euler rule).
    pub fn allows(&self, gap: f64, v_ego: f64, v_ego_next: f64, v_lead: f64, a_lead: f64) -> bool {
        let bl = self.lead_decel(a_lead);
        let dt = self.dt_s;
        let gap_next = gap + braking_distance(v_lead, bl, dt) - dt * v_ego.max(0.0);
        let v_lead_next = (v_lead.max(0.0) - bl * dt).max(0.0);
        // During that step the lead braked at bl: it keeps braking at bl
        // (its measured acceleration then is −bl).
        gap_next >= self.gap_hard_m && self.is_safe(gap_next, v_ego_next, v_lead_next, -bl)
    }

    /// The highest speed after the step in `[v_floor, v_cap]` (m/s) that
    /// [`GapGuard::allows`] (it is monotone in that speed: a slower ego is
    /// never less safe), found by bisection to 1e-9 m/s and rounded down;
    /// `None` if even `v_floor` is refused.
    pub fn max_next_speed(
        &self,
        gap: f64,
        v_ego: f64,
        v_lead: f64,
        a_lead: f64,
        v_floor: f64,
        v_cap: f64,
    ) -> Option<f64> {
        let ok = |vn: f64| self.allows(gap, v_ego, vn, v_lead, a_lead);
        if !ok(v_floor) {
            return None;
        }
        if ok(v_cap) {
            return Some(v_cap);
        }
        let (mut lo, mut hi) = (v_floor, v_cap);
        while hi - lo > 1e-9 {
            let m = 0.5 * (lo + hi);
            if ok(m) {
                lo = m;
            } else {
                hi = m;
            }
        }
        Some(lo)
    }
}

#[cfg(test)]
mod tests {
    use super::GapGuard;

    const G: GapGuard = GapGuard {
        gap_hard_m: 0.5,
        ego_decel_mps2: 6.0,
        lead_decel_mps2: 6.0,
        dt_s: 0.1,
    };

    #[test]
    fn stopped_lead_needs_the_stopping_distance() {
        // 10 m/s braking at 6 m/s² with Euler steps: 0.1·(10 + 9.4 + … ) m.
        let mut d = 0.0;
        let mut v: f64 = 10.0;
        while v > 0.0 {
            d += 0.1 * v;
            v = (v - 0.6).max(0.0);
        }
        let m = G.min_gap_braking(20.0, 10.0, 0.0, 0.0);
        assert!((m - (20.0 - d)).abs() < 1e-12, "{m} vs {}", 20.0 - d);
        assert!(G.is_safe(0.5 + d + 1e-9, 10.0, 0.0, 0.0));
        assert!(!G.is_safe(0.5 + d - 1e-6, 10.0, 0.0, 0.0));
    }

    #[test]
    fn at_rest_nothing_shrinks() {
        assert_eq!(G.min_gap_braking(0.7, 0.0, 0.0, 0.0), 0.7);
        assert!(G.allows(0.7, 0.0, 0.0, 0.0, 0.0));
        // creeping forward from rest at 0.5 m behind a stopped lead is refused
        assert!(!G.allows(0.5, 0.0, 0.3, 0.0, 0.0));
    }

    #[test]
    fn equal_speeds_need_the_reaction_margin() {
        // Both at 15 m/s braking equally hard: the ego's Euler lag costs
        // about 1.5 steps of travel, so 1 m is not enough and 3 m is.
        assert!(!G.is_safe(1.0, 15.0, 15.0, 0.0));
        assert!(G.is_safe(3.0, 15.0, 15.0, 0.0));
        // A lead measured braking harder than assumed keeps that braking.
        assert!(!G.is_safe(3.0, 15.0, 15.0, -9.0));
    }

    #[test]
    fn allows_is_monotone_in_the_next_speed() {
        let ok = G.allows(2.5, 10.0, 9.0, 10.0, 0.0);
        let faster = G.allows(2.5, 10.0, 10.3, 10.0, 0.0);
        assert!(ok && !faster, "{ok} {faster}");
    }

    #[test]
    fn max_next_speed_is_the_allowed_edge() {
        let v = G.max_next_speed(2.5, 10.0, 10.0, 0.0, 9.4, 10.3).unwrap();
        assert!(v > 9.4 && v < 10.3, "{v}");
        assert!(G.allows(2.5, 10.0, v, 10.0, 0.0));
        assert!(!G.allows(2.5, 10.0, v + 1e-6, 10.0, 0.0));
        // nothing to limit
        assert_eq!(
            G.max_next_speed(50.0, 10.0, 10.0, 0.0, 9.4, 10.3),
            Some(10.3)
        );
        // even full braking is refused
        assert_eq!(G.max_next_speed(0.6, 10.0, 0.0, 0.0, 9.4, 10.3), None);
    }

    #[test]
    fn bad_numbers_are_unsafe() {
        assert!(!G.is_safe(f64::NAN, 1.0, 1.0, 0.0));
        assert!(!G.is_safe(10.0, f64::INFINITY, 1.0, 0.0));
    }
}
