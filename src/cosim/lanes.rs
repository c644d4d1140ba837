//! Room for lane changes a route needs.
//!
//! SUMO changes the lanes of a controlled car itself (its lane-change
//! model stays on), but the car's speed is ecodrive's. SUMO's drivers make
//! a lane change that their route needs (*strategic*) possible by adapting
//! their speed: the one who wants to change falls back behind the vehicle
//! beside it on the target lane, and the follower on that lane lets it in.
//! A controlled car ignores those speed wishes, and two controlled cars
//! that drive the same plan side by side, each needing the other's lane,
//! reach the end of their lanes together and block each other for good.
//!
//! So the co-simulation reads SUMO's lane-change state of the vehicles and,
//! where a strategic change is blocked, the controlled cars involved make
//! room: the car that wants to change drops back behind the vehicle
//! blocking it on the target lane, and a controlled follower on the target
//! lane that blocks it drops back behind it ([`room_accel`]). The room is
//! only ever a cap on the planned acceleration, at most
//! [`ROOM_DECEL_MPS2`]: it never speeds a car up.

/// SUMO's lane-change state bits (`LCA_*`, TraCI's lane-change state).
pub mod lca {
    /// The model wants to change to the left.
    pub const LEFT: i32 = 1 << 1;
    /// The model wants to change to the right.
    pub const RIGHT: i32 = 1 << 2;
    /// The wish comes from the route (the lane does not lead on).
    pub const STRATEGIC: i32 = 1 << 3;
    /// Blocked by the leader on the left lane.
    pub const BLOCKED_BY_LEFT_LEADER: i32 = 1 << 9;
    /// Blocked by the follower on the left lane.
    pub const BLOCKED_BY_LEFT_FOLLOWER: i32 = 1 << 10;
    /// Blocked by the leader on the right lane.
    pub const BLOCKED_BY_RIGHT_LEADER: i32 = 1 << 11;
    /// Blocked by the follower on the right lane.
    pub const BLOCKED_BY_RIGHT_FOLLOWER: i32 = 1 << 12;
}

/// Neighbour query modes (TraCI's `VAR_NEIGHBORS` bits).
pub mod neighbors {
    /// The right lane (without it: the left lane).
    pub const RIGHT: u8 = 1;
    /// Leaders (without it: followers).
    pub const LEADERS: u8 = 2;
    /// Only the vehicles blocking a lane change.
    pub const BLOCKING: u8 = 4;
}

/// A strategic lane change that SUMO's lane-change model wants and that a
/// vehicle on the target lane blocks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BlockedChange {
    /// Towards the left lane (else the right).
    pub left: bool,
    /// The leader on the target lane blocks it.
    pub by_leader: bool,
    /// The follower on the target lane blocks it.
    pub by_follower: bool,
}

impl BlockedChange {
    /// The neighbour query for the vehicles blocking it on the target lane:
    /// its leaders (`leaders`) or its followers.
    pub fn neighbor_mode(&self, leaders: bool) -> u8 {
        let side = if self.left { 0 } else { neighbors::RIGHT };
        let along = if leaders { neighbors::LEADERS } else { 0 };
        side | along | neighbors::BLOCKING
    }
}

/// The blocked strategic change in a lane-change state `state` (SUMO's
/// model's bits) queried towards the left (`left`) or the right; `None`
/// when the model does not want a strategic change that way, or nothing
/// on the target lane blocks it.
pub fn blocked_strategic(left: bool, state: i32) -> Option<BlockedChange> {
    let (wish, by_leader, by_follower) = if left {
        (
            lca::LEFT,
            lca::BLOCKED_BY_LEFT_LEADER,
            lca::BLOCKED_BY_LEFT_FOLLOWER,
        )
    } else {
        (
            lca::RIGHT,
            lca::BLOCKED_BY_RIGHT_LEADER,
            lca::BLOCKED_BY_RIGHT_FOLLOWER,
        )
    };
    if state & lca::STRATEGIC == 0 || state & wish == 0 {
        return None;
    }
    let b = BlockedChange {
        left,
        by_leader: state & by_leader != 0,
        by_follower: state & by_follower != 0,
    };
    (b.by_leader || b.by_follower).then_some(b)
}

/// Hardest deceleration a car makes room at, m/s² (a comfortable one:
/// the vehicle it drops back from is on another lane).
pub const ROOM_DECEL_MPS2: f64 = 2.0;

/// Time gap the car makes room for behind the vehicle on the other lane,
/// s (SUMO's default driver's).
pub const ROOM_TIME_GAP_S: f64 = 1.0;

/// Time over which the law closes a gap or speed error, s.
pub const ROOM_RELAX_S: f64 = 2.0;

/// Acceleration (m/s²) at which a car at `v_mps` (m/s) makes room behind a
/// vehicle on the adjacent lane at `v_target_mps` (m/s) whose rear is
/// `gap_m` (m; negative: side by side) ahead of its front: it aims at
/// `min_gap_m` (m) plus [`ROOM_TIME_GAP_S`] of its speed behind it,
/// closing the gap and speed errors over [`ROOM_RELAX_S`], no harder than
/// [`ROOM_DECEL_MPS2`]. Only ever used as a cap on the planned
/// acceleration.
pub fn room_accel(gap_m: f64, v_mps: f64, v_target_mps: f64, min_gap_m: f64) -> f64 {
    let v = v_mps.max(0.0);
    let want = min_gap_m + ROOM_TIME_GAP_S * v;
    let a =
        (v_target_mps.max(0.0) - v) / ROOM_RELAX_S + (gap_m - want) / (ROOM_RELAX_S * ROOM_RELAX_S);
    a.max(-ROOM_DECEL_MPS2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_blocked_strategic_wish_is_read_from_sumos_bits() {
        // SUMO's state of a car that must go left, beside its left leader:
        // left | strategic | urgent | blocked by left leader | overlapping
        let s = lca::LEFT | lca::STRATEGIC | (1 << 8) | lca::BLOCKED_BY_LEFT_LEADER | (1 << 13);
        assert_eq!(
            blocked_strategic(true, s),
            Some(BlockedChange {
                left: true,
                by_leader: true,
                by_follower: false
            })
        );
        // not that way
        assert_eq!(blocked_strategic(false, s), None);
        // a wish to gain speed is not the route's
        let g = lca::RIGHT | (1 << 5) | lca::BLOCKED_BY_RIGHT_FOLLOWER;
        assert_eq!(blocked_strategic(false, g), None);
        // a strategic wish nobody blocks needs no room
        assert_eq!(blocked_strategic(false, lca::RIGHT | lca::STRATEGIC), None);
        let r = lca::RIGHT | lca::STRATEGIC | lca::BLOCKED_BY_RIGHT_FOLLOWER;
        let b = blocked_strategic(false, r).unwrap();
        assert!(b.by_follower && !b.by_leader && !b.left);
        // TraCI's modes: right followers blocking; left leaders blocking
        assert_eq!(b.neighbor_mode(false), 1 | 4);
        assert_eq!(
            blocked_strategic(true, s).unwrap().neighbor_mode(true),
            2 | 4
        );
    }

    #[test]
    fn room_is_made_behind_the_vehicle_beside_and_no_harder_than_comfort() {
        // side by side at the same speed: drop back, at the comfort bound
        assert_eq!(room_accel(-3.0, 13.0, 13.0, 2.5), -ROOM_DECEL_MPS2);
        // the room it aims at, at the same speed: no correction
        let want = 2.5 + ROOM_TIME_GAP_S * 10.0;
        assert!(room_accel(want, 10.0, 10.0, 2.5).abs() < 1e-12);
        // more room than that, or a faster vehicle: no cap below zero
        assert!(room_accel(want + 10.0, 10.0, 10.0, 2.5) > 0.0);
        assert!(room_accel(want, 10.0, 12.0, 2.5) > 0.0);
        // the cap grows as the gap closes and as the car is faster
        let a1 = room_accel(5.0, 10.0, 10.0, 2.5);
        let a2 = room_accel(0.0, 10.0, 10.0, 2.5);
        let a3 = room_accel(5.0, 12.0, 10.0, 2.5);
        assert!(a2 <= a1 && a3 < a1);
        // standing beside a standing vehicle: nothing to do but stand
        assert!(room_accel(-2.0, 0.0, 0.0, 2.5) < 0.0);
    }
}
