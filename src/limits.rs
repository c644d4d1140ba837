//! Named size limits, checked before anything is allocated.
//!
//! Every input that decides how much memory or time ecodrive spends (a
//! horizon's step count, a trace's duration, a grid's run count, a
//! benchmark's update count) is checked against one of these limits first,
//! and refused with an error naming the field and the limit, instead of
//! aborting on an allocation or running for days. The limits are far above
//! anything a real study needs; they exist so that a typo (`1e6` for `1e1`)
//! fails at once.

/// Most steps N of one optimal control problem (a controller horizon
/// `horizon_s / dt_s`, an `ecodrive-ocp/1` instance's `horizon.n`, a
/// benchmark's `--n`). 150 by default; 10 000 steps of 0.1 s is 1000 s.
pub const MAX_HORIZON_STEPS: usize = 10_000;

/// Most samples of a speed trace or lead trajectory after resampling to the
/// plant step (5 million samples of 0.1 s ≈ 5.8 days of driving).
pub const MAX_TRACE_SAMPLES: usize = 5_000_000;

/// Most runs of one sweep shard (each run's result is kept in memory).
pub const MAX_SHARD_RUNS: usize = 1_000_000;

/// Most MPC updates of one `ocp bench` sequence, and most steps of its
/// synthetic lead profile (`updates · shift + n`).
pub const MAX_BENCH_STEPS: usize = 10_000_000;

/// Most signal intervals one signal timeline may grow to when the closed
/// loop extends it periodically past its recorded end.
pub const MAX_SIGNAL_INTERVALS: usize = 1_000_000;

/// A size `found` of `what` exceeds `limit`: the error text used by every
/// limit check ("`field` = found: more than the limit of … (name)").
pub fn exceeded(field: &str, found: impl std::fmt::Display, limit: usize, name: &str) -> String {
    format!("`{field}` = {found}: more than the limit of {limit} ({name} in ecodrive::limits)")
}
