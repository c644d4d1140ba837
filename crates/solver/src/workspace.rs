//! The workspace: every buffer of a solve, allocated once per problem shape
//! ([`Solver::new`]); a solve does not allocate inside its iteration loop.
//!
//! Each stage keeps its data grouped by what it is: the shape, the rows
//! (bounds, sparsity, per-row sums), the sides (one per finite bound, see
//! `sides.rs`), the iterate, the Newton step, the trial point of the line
//! search, the evaluated derivatives and the Riccati factorization.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

use crate::{OcpProblem, StageDerivs, StageValues};

/// One stage of the workspace.
#[derive(Debug, Clone)]
pub(crate) struct Stage {
    /// State dimension `nx_k`.
    pub nx: usize,
    /// Input dimension `nu_k`.
    pub nu: usize,
    /// Number of rows `ng_k`.
    pub ng: usize,
    /// `nx + nu`.
    pub n: usize,
    /// Next stage's state dimension (0 at the last stage).
    pub nx1: usize,
    /// Rows `lo ≤ g ≤ hi`.
    pub rows: Rows,
    /// Sides (finite bounds) with their slacks and multipliers.
    pub sides: Sides,
    /// The current iterate.
    pub it: Iterate,
    /// The Newton step.
    pub step: Step,
    /// The trial point of the line search.
    pub trial: Trial,
    /// Derivatives at the current iterate.
    pub eval: Eval,
    /// Condensed stage QP and its Riccati factorization.
    pub kkt: Kkt,
    /// The least-violating iterate seen (returned when infeasible).
    pub best_w: Vec<f64>,
}

/// Per-row data of a stage.
#[derive(Debug, Clone)]
pub(crate) struct Rows {
    /// Lower bounds (−∞: none).
    pub lo: Vec<f64>,
    /// Upper bounds (+∞: none).
    pub hi: Vec<f64>,
    /// Jacobian pattern: row i's columns are `cols[ptr[i]..ptr[i + 1]]`.
    pub ptr: Vec<usize>,
    /// See `ptr`.
    pub cols: Vec<usize>,
    /// Row multipliers `ν = −σ z / sc` passed to `eval_derivs`.
    pub nu: Vec<f64>,
    /// Sum of Σ over the row's sides (condensation).
    pub sig: Vec<f64>,
    /// Sum of the sides' η (condensation right-hand side).
    pub eta: Vec<f64>,
    /// `J·dw` of rows with sides (slack steps).
    pub jd: Vec<f64>,
    /// `−σ z` of the row's lower side (dual residual).
    pub m_lo: Vec<f64>,
    /// `−σ z` of the row's upper side (dual residual).
    pub m_hi: Vec<f64>,
}

/// The sides of a stage: every finite bound of a row is a side
/// `h = σ·(g − b) ≥ 0` with a slack `s` and a multiplier `z` (in
/// [`Iterate`]), lower side before upper side, rows ascending.
#[derive(Debug, Clone)]
pub(crate) struct Sides {
    /// Row of each side.
    pub row: Vec<usize>,
    /// σ: +1 for a lower side, −1 for an upper side.
    pub sign: Vec<f64>,
    /// b: the bound.
    pub bound: Vec<f64>,
    /// Sides whose multiplier the warm start did not give (a row that had
    /// no finite bound in the solve the warm start comes from).
    pub z_unknown: Vec<bool>,
    /// `h = σ(g − b)` at the current point (set by `errors`).
    pub h: Vec<f64>,
    /// Σ = z/s at the current point (set by `condense`, reused by
    /// `slack_steps`).
    pub sig: Vec<f64>,
    /// μ/s at the current point (as `sig`).
    pub mus: Vec<f64>,
    /// Column views of the side rows' sparsity.
    pub sp: SideStructure,
}

/// Column-oriented views of the constraint-Jacobian pattern (built once
/// per workspace). The sums of `errors` (`Jᵀz`) and `condense` (`JᵀΣJ`,
/// `Jᵀη`) are accumulated per output entry in a register, over the same
/// terms in the same order as the row-by-row scatter over the sides would
/// add them (rows ascending, the lower side before the upper, pattern
/// positions ascending): bitwise the same result without the chains of
/// dependent stores.
#[derive(Debug, Clone, Default)]
pub(crate) struct SideStructure {
    /// For column c, entries `c_ent[c_ptr[c]..c_ptr[c + 1]]` = (flat index
    /// into the Jacobian, row), rows ascending.
    pub c_ptr: Vec<u32>,
    /// See `c_ptr`.
    pub c_ent: Vec<(u32, u32)>,
    /// `JᵀΣJ`: groups (flat Hessian index, start, end) into `h_ent` =
    /// (flat index of J_a, flat index of J_b, row).
    pub h_grp: Vec<(u32, u32, u32)>,
    /// See `h_grp`.
    pub h_ent: Vec<(u32, u32, u32)>,
    /// Rows with at least one side, ascending (set at the start of every
    /// solve).
    pub rows: Vec<u32>,
    /// `rows` fits the current side lists (unchanged since the last solve).
    pub rows_valid: bool,
}

/// The primal–dual iterate of a stage (internal, scaled units).
#[derive(Debug, Clone)]
pub(crate) struct Iterate {
    /// Stage variables `w = (x, u)`.
    pub w: Vec<f64>,
    /// Dynamics multiplier `λ_k` (unused at stage 0).
    pub lam: Vec<f64>,
    /// Slack per side.
    pub s: Vec<f64>,
    /// Multiplier per side.
    pub z: Vec<f64>,
}

/// The Newton step of a stage.
#[derive(Debug, Clone)]
pub(crate) struct Step {
    /// Primal step.
    pub dw: Vec<f64>,
    /// The new dynamics multiplier `λ_k⁺` (the step is `λ⁺ − λ`).
    pub lam_plus: Vec<f64>,
    /// Slack step per side.
    pub ds: Vec<f64>,
    /// Multiplier step per side.
    pub dz: Vec<f64>,
}

/// The trial point of the line search.
#[derive(Debug, Clone)]
pub(crate) struct Trial {
    /// `w + α·dw`.
    pub w: Vec<f64>,
    /// `s + α·ds`.
    pub s: Vec<f64>,
    /// Values at `w` (cost scaled).
    pub val: StageValues,
}

/// The derivatives at the current iterate.
#[derive(Debug, Clone)]
pub(crate) struct Eval {
    /// Values (cost scaled), gradient (scaled), Jacobians, Hessian
    /// (unscaled: the scale is applied in `condense`).
    pub der: StageDerivs,
    /// Unscaled cost of the last `eval_derivs` (at `w`).
    pub cost_raw: f64,
}

/// The barrier-condensed stage QP and its Riccati factorization.
#[derive(Debug, Clone)]
pub(crate) struct Kkt {
    /// Condensed Hessian `sc·∇²L + JᵀΣJ`, `n × n`.
    pub hq: Vec<f64>,
    /// Condensed gradient, length n.
    pub q: Vec<f64>,
    /// Cost-to-go Hessian `P_k`, `nx × nx`.
    pub pm: Vec<f64>,
    /// Cost-to-go gradient `p_k`.
    pub pv: Vec<f64>,
    /// Cholesky factor L of `Rbar = R + BᵀPB`, `nu × nu`.
    pub rl: Vec<f64>,
    /// `Y = L⁻¹·(S + BᵀPA)`, `nu × nx`.
    pub sbar: Vec<f64>,
    /// `L⁻¹·r̄`, length nu.
    pub kv: Vec<f64>,
}

/// Scratch buffers shared by the stages.
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    /// `n × n` (the generic factorization's `P₊F`).
    pub b: Vec<f64>,
    /// `n × n` (the generic factorization's stage Hessian).
    pub c: Vec<f64>,
    /// Length n (dual residual, `q̄`).
    pub v: Vec<f64>,
    /// Length n.
    pub v2: Vec<f64>,
    /// Scaled next-stage multipliers passed to `eval_derivs`.
    pub lam: Vec<f64>,
}

/// Reusable workspace of the solver (all buffers allocated once per
/// problem shape; a solve does not allocate inside its iteration loop).
///
/// ```
/// use ecodrive_solver::examples::Integrator;
/// use ecodrive_solver::{Options, Solver, WarmStart};
///
/// let prob = Integrator::new(20);
/// let mut solver = Solver::new(&prob);
/// assert!(solver.fits(&prob));
/// let cold = solver.solve(&prob, &Options::default(), &WarmStart::default());
/// // solve again in the same workspace, warm-started from the solution
/// let warm = solver.solve(&prob, &Options::default(), &cold.warm_start());
/// assert!(warm.status.is_success());
/// assert!(warm.iterations <= cold.iterations);
/// ```
#[derive(Debug, Clone)]
pub struct Solver {
    /// Horizon N (stages 0..=N).
    pub(crate) nn: usize,
    pub(crate) st: Vec<Stage>,
    pub(crate) scratch: Scratch,
    /// Objective scale `sc` of the current solve.
    pub(crate) obj_scale: f64,
}

impl Solver {
    /// Workspace for the shape of `prob`.
    pub fn new<P: OcpProblem + ?Sized>(prob: &P) -> Self {
        let nn = prob.horizon();
        let mut maxn = 0;
        let st: Vec<Stage> = (0..=nn)
            .map(|k| {
                let d = prob.dims(k);
                let nx1 = if k < nn { prob.dims(k + 1).nx } else { 0 };
                let n = d.nx + d.nu;
                maxn = maxn.max(n);
                let pattern = prob.jacobian_pattern(k);
                let mut ptr = vec![0];
                let mut cols = Vec::new();
                for i in 0..d.ng {
                    match &pattern {
                        Some(p) if p.len() == d.ng => {
                            cols.extend(p[i].iter().copied().filter(|&c| c < n))
                        }
                        _ => cols.extend(0..n),
                    }
                    ptr.push(cols.len());
                }
                let z = |m: usize| vec![0.0; m];
                let per_side = || Vec::<f64>::with_capacity(2 * d.ng);
                Stage {
                    nx: d.nx,
                    nu: d.nu,
                    ng: d.ng,
                    n,
                    nx1,
                    rows: Rows {
                        lo: z(d.ng),
                        hi: z(d.ng),
                        ptr,
                        cols,
                        nu: z(d.ng),
                        sig: z(d.ng),
                        eta: z(d.ng),
                        jd: z(d.ng),
                        m_lo: z(d.ng),
                        m_hi: z(d.ng),
                    },
                    sides: Sides {
                        row: Vec::with_capacity(2 * d.ng),
                        sign: per_side(),
                        bound: per_side(),
                        z_unknown: Vec::with_capacity(2 * d.ng),
                        h: per_side(),
                        sig: per_side(),
                        mus: per_side(),
                        sp: SideStructure::default(),
                    },
                    it: Iterate {
                        w: z(n),
                        lam: z(d.nx),
                        s: per_side(),
                        z: per_side(),
                    },
                    step: Step {
                        dw: z(n),
                        lam_plus: z(d.nx),
                        ds: per_side(),
                        dz: per_side(),
                    },
                    trial: Trial {
                        w: z(n),
                        s: per_side(),
                        val: StageValues {
                            cost: 0.0,
                            f: z(nx1),
                            g: z(d.ng),
                        },
                    },
                    eval: Eval {
                        der: StageDerivs {
                            val: StageValues {
                                cost: 0.0,
                                f: z(nx1),
                                g: z(d.ng),
                            },
                            grad: z(n),
                            fjac: z(nx1 * n),
                            gjac: z(d.ng * n),
                            hess: z(n * n),
                        },
                        cost_raw: 0.0,
                    },
                    kkt: Kkt {
                        hq: z(n * n),
                        q: z(n),
                        pm: z(d.nx * d.nx),
                        pv: z(d.nx),
                        rl: z(d.nu * d.nu),
                        sbar: z(d.nu * d.nx),
                        kv: z(d.nu),
                    },
                    best_w: z(n),
                }
            })
            .collect();
        let mut solver = Solver {
            nn,
            st,
            scratch: Scratch {
                b: vec![0.0; maxn * maxn],
                c: vec![0.0; maxn * maxn],
                v: vec![0.0; maxn],
                v2: vec![0.0; maxn],
                lam: vec![0.0; maxn],
            },
            obj_scale: 1.0,
        };
        solver.build_structure();
        solver
    }

    /// Whether this workspace fits the shape of `prob`.
    pub fn fits<P: OcpProblem + ?Sized>(&self, prob: &P) -> bool {
        prob.horizon() == self.nn
            && self.st.iter().enumerate().all(|(k, s)| {
                let d = prob.dims(k);
                d.nx == s.nx && d.nu == s.nu && d.ng == s.ng
            })
    }

    /// Build every stage's [`SideStructure`] from its Jacobian pattern.
    fn build_structure(&mut self) {
        for s in self.st.iter_mut() {
            let n = s.n;
            let sp = &mut s.sides.sp;
            let rows = &s.rows;
            let cols = |i: usize| &rows.cols[rows.ptr[i]..rows.ptr[i + 1]];
            // (column, flat J index, row) in row order, then stably by column
            let mut r: Vec<(usize, u32, u32)> = Vec::new();
            let mut h: Vec<(usize, u32, u32, u32)> = Vec::new();
            for i in 0..s.ng {
                for &a in cols(i) {
                    r.push((a, (i * n + a) as u32, i as u32));
                    for &b in cols(i) {
                        h.push((a * n + b, (i * n + a) as u32, (i * n + b) as u32, i as u32));
                    }
                }
            }
            r.sort_by_key(|e| e.0);
            sp.c_ptr.clear();
            sp.c_ent.clear();
            sp.c_ptr.push(0);
            let mut t = 0;
            for c in 0..n {
                while t < r.len() && r[t].0 == c {
                    sp.c_ent.push((r[t].1, r[t].2));
                    t += 1;
                }
                sp.c_ptr.push(sp.c_ent.len() as u32);
            }
            h.sort_by_key(|e| e.0);
            sp.h_grp.clear();
            sp.h_ent.clear();
            for (t, e) in h.iter().enumerate() {
                if t == 0 || h[t - 1].0 != e.0 {
                    sp.h_grp.push((e.0 as u32, t as u32, t as u32));
                }
                if let Some(g) = sp.h_grp.last_mut() {
                    g.2 = t as u32 + 1;
                }
                sp.h_ent.push((e.1, e.2, e.3));
            }
        }
    }
}
