//! Observers of an OCP solve: the phases of the same-sign strategy
//! (docs/SOLVER.md §4), every interior-point iterate of each, and the flip
//! candidates of the refinement. The library never prints; a caller (the
//! CLI's `ecodrive ocp solve --trace`) passes an [`OcpObserver`] to
//! [`solve_instance_observed`](super::solve::solve_instance_observed) and
//! logs, counts or plots what it receives. Observing does not change the
//! result.

use crate::solver::{IterationRecord, SolverObserver, Status};

/// Which solve of the same-sign strategy a phase is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhaseKind {
    /// Without the sign rows (chooses the sign pattern; the only phase
    /// when same-sign is off).
    Relaxed,
    /// With the sign pattern fixed.
    Fixed,
    /// The fixed-pattern solve repeated from the same primal point with a
    /// cold dual start (after a failure).
    FixedColdRetry,
    /// A refinement trial with some stages' quadrants flipped.
    Refinement,
}

impl PhaseKind {
    /// Lower-case name.
    pub fn as_str(&self) -> &'static str {
        match self {
            PhaseKind::Relaxed => "relaxed",
            PhaseKind::Fixed => "fixed",
            PhaseKind::FixedColdRetry => "fixed (cold dual retry)",
            PhaseKind::Refinement => "refinement",
        }
    }
}

/// One interior-point solve (phase) of an OCP solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PhaseInfo {
    /// 0-based position among the solve's phases.
    pub index: usize,
    /// What the phase solves.
    pub kind: PhaseKind,
}

/// A stage the refinement may flip into the other torque quadrant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlipCandidate {
    /// Stage k.
    pub stage: usize,
    /// The sign-row multiplier pushing across (internal units).
    pub push: f64,
    /// Both torques sit at zero (otherwise: a switch point whose pinned
    /// torque is pushed across).
    pub both_zero: bool,
}

/// The end of a phase.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseRecord {
    /// The phase.
    pub phase: PhaseInfo,
    /// Its status.
    pub status: Status,
    /// Its iterations.
    pub iterations: usize,
    /// Its objective (internal formulation, at the returned point).
    pub objective: f64,
    /// Its largest primal residual at the returned point.
    pub primal_inf: f64,
}

/// Receives what an OCP solve does. Every method has an empty default.
pub trait OcpObserver {
    /// A phase starts.
    fn phase_start(&mut self, phase: &PhaseInfo) {
        let _ = phase;
    }
    /// An iterate of the current phase.
    fn iteration(&mut self, phase: &PhaseInfo, record: &IterationRecord) {
        let _ = (phase, record);
    }
    /// A phase ended.
    fn phase_end(&mut self, record: &PhaseRecord) {
        let _ = record;
    }
    /// A refinement round found these candidates (strongest first; empty:
    /// the refinement stops).
    fn flip_candidates(&mut self, round: usize, candidates: &[FlipCandidate]) {
        let _ = (round, candidates);
    }
}

/// The observer that ignores everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoOcpObserver;

impl OcpObserver for NoOcpObserver {}

/// An observer that keeps everything.
///
/// ```
/// use ecodrive::ocp::observer::{OcpRecorder, PhaseKind};
/// use ecodrive::ocp::{solve_instance_observed, OcpInstance, OcpWorkspace, SolveOptions};
///
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/ocp_instances/cruise_12.json");
/// let inst = OcpInstance::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
/// let mut rec = OcpRecorder::default();
/// let r = solve_instance_observed(
///     &mut OcpWorkspace::default(),
///     &inst,
///     &SolveOptions::default(),
///     None,
///     &mut rec,
/// );
/// // a cold solve starts with the relaxed phase; every iteration is recorded
/// assert_eq!(rec.phases[0].phase.kind, PhaseKind::Relaxed);
/// assert_eq!(rec.phases.len(), r.phases);
/// let iterations: usize = rec.phases.iter().map(|p| p.iterations).sum();
/// assert_eq!(iterations, r.iterations);
/// assert_eq!(rec.iterations.len(), r.iterations + r.phases);
/// ```
#[derive(Debug, Clone, Default)]
pub struct OcpRecorder {
    /// Every iterate of every phase, in order.
    pub iterations: Vec<(PhaseInfo, IterationRecord)>,
    /// Every phase's end, in order.
    pub phases: Vec<PhaseRecord>,
    /// Every refinement round's candidates (round, candidates).
    pub flips: Vec<(usize, Vec<FlipCandidate>)>,
}

impl OcpObserver for OcpRecorder {
    fn iteration(&mut self, phase: &PhaseInfo, record: &IterationRecord) {
        self.iterations.push((*phase, *record));
    }
    fn phase_end(&mut self, record: &PhaseRecord) {
        self.phases.push(*record);
    }
    fn flip_candidates(&mut self, round: usize, candidates: &[FlipCandidate]) {
        self.flips.push((round, candidates.to_vec()));
    }
}

/// Forwards a phase's solver records to an [`OcpObserver`].
pub(crate) struct PhaseObserver<'o> {
    pub phase: PhaseInfo,
    pub inner: &'o mut dyn OcpObserver,
}

impl SolverObserver for PhaseObserver<'_> {
    fn iteration(&mut self, record: &IterationRecord) {
        self.inner.iteration(&self.phase, record);
    }
}
