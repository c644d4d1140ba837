//! Fixed-size stage kernels of the Riccati recursion.
//!
//! The generic kernels in `kkt.rs` work on runtime sizes. When a stage has
//! one of the common shapes listed in [`with_fixed`] (and `nx_{k+1} = nx_k`
//! or it is the last stage), the same arithmetic runs on compile-time
//! sizes: the loops unroll, bounds checks vanish and the `n × n` work
//! matrices live on the stack. Every kernel performs the same floating-point
//! operations in the same order as its generic counterpart (terms that are
//! skipped because a factor is zero are skipped in both), so the iterates
//! are bitwise identical whichever path runs.
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels
#![allow(clippy::too_many_arguments)]

/// `Some($f::<NX, NU, N>($args…))` if `(nx, nu)` is one of the
/// instantiated shapes, else `$fallback` (an `Option` too).
macro_rules! with_fixed {
    ($nx:expr, $nu:expr, $f:ident($($a:expr),* $(,)?), $fallback:expr) => {
        match ($nx, $nu) {
            (2, 0) => Some($f::<2, 0, 2>($($a),*)),
            (2, 1) => Some($f::<2, 1, 3>($($a),*)),
            (2, 2) => Some($f::<2, 2, 4>($($a),*)),
            (3, 0) => Some($f::<3, 0, 3>($($a),*)),
            (3, 1) => Some($f::<3, 1, 4>($($a),*)),
            (3, 2) => Some($f::<3, 2, 5>($($a),*)),
            (4, 0) => Some($f::<4, 0, 4>($($a),*)),
            (4, 1) => Some($f::<4, 1, 5>($($a),*)),
            (4, 2) => Some($f::<4, 2, 6>($($a),*)),
            (4, 3) => Some($f::<4, 3, 7>($($a),*)),
            (5, 0) => Some($f::<5, 0, 5>($($a),*)),
            (5, 1) => Some($f::<5, 1, 6>($($a),*)),
            (5, 2) => Some($f::<5, 2, 7>($($a),*)),
            (5, 3) => Some($f::<5, 3, 8>($($a),*)),
            (6, 0) => Some($f::<6, 0, 6>($($a),*)),
            (6, 2) => Some($f::<6, 2, 8>($($a),*)),
            (6, 3) => Some($f::<6, 3, 9>($($a),*)),
            _ => $fallback,
        }
    };
}
pub(crate) use with_fixed;

/// One stage of the backward factorization (see `Solver::factor`):
/// `H = hq + δI (+ FᵀP₊F)`, `Rbar = H_uu = L·Lᵀ` (into `rl`), `Y =
/// L⁻¹·H_ux` (into `sbar`), `P = H_xx − YᵀY` (into `pm` if given).
/// `next = Some((P₊, F))` unless this is the last stage. Returns false if
/// `Rbar` is not positive definite or `P` is not finite.
pub fn factor_stage<const NX: usize, const NU: usize, const N: usize>(
    hq: &[f64],
    delta: f64,
    next: Option<(&[f64], &[f64])>,
    rl: &mut [f64],
    sbar: &mut [f64],
    pm: Option<&mut [f64]>,
) -> bool {
    let hq = &hq[..N * N];
    let mut h = [[0.0f64; N]; N];
    for i in 0..N {
        h[i].copy_from_slice(&hq[i * N..(i + 1) * N]);
        h[i][i] += delta;
    }
    if let Some((p1, fj)) = next {
        // local copies: the compiler keeps everything in registers/stack
        // without aliasing concerns
        let mut p = [[0.0f64; NX]; NX];
        for (i, pi) in p.iter_mut().enumerate() {
            pi.copy_from_slice(&p1[i * NX..(i + 1) * NX]);
        }
        let mut f = [[0.0f64; N]; NX];
        for (l, fl) in f.iter_mut().enumerate() {
            fl.copy_from_slice(&fj[l * N..(l + 1) * N]);
        }
        // PF = P·F. Terms with P_il = 0 are not skipped here (the generic
        // path skips them): P and F are finite (checked), so such a term
        // adds an exact +0 to a sum that started at +0 — bitwise the same.
        let mut pf = [[0.0f64; N]; NX];
        for i in 0..NX {
            let mut acc = [0.0f64; N];
            for l in 0..NX {
                let pil = p[i][l];
                for c in 0..N {
                    acc[c] += pil * f[l][c];
                }
            }
            pf[i] = acc;
        }
        for l in 0..NX {
            for i in 0..N {
                let fli = f[l][i];
                if fli != 0.0 {
                    for c in 0..N {
                        h[i][c] += fli * pf[l][c];
                    }
                }
            }
        }
    }
    let rl = &mut rl[..NU * NU];
    let sbar = &mut sbar[..NU * NX];
    let mut r = [[0.0f64; NU]; NU];
    let mut y = [[0.0f64; NX]; NU];
    for i in 0..NU {
        r[i].copy_from_slice(&h[NX + i][NX..]);
        y[i].copy_from_slice(&h[NX + i][..NX]);
    }
    // Cholesky (as dense::cholesky)
    for j in 0..NU {
        let mut d = r[j][j];
        for k in 0..j {
            d -= r[j][k] * r[j][k];
        }
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        r[j][j] = d;
        for i in j + 1..NU {
            let mut s = r[i][j];
            for k in 0..j {
                s -= r[i][k] * r[j][k];
            }
            r[i][j] = s / d;
        }
    }
    // Y = L⁻¹·Sbar, row-oriented forward substitution
    for i in 0..NU {
        let d = r[i][i];
        for l in 0..i {
            let c = r[i][l];
            if c != 0.0 {
                let yl = y[l];
                for j in 0..NX {
                    y[i][j] += -c * yl[j];
                }
            }
        }
        for v in y[i].iter_mut() {
            *v /= d;
        }
    }
    for i in 0..NU {
        rl[i * NU..(i + 1) * NU].copy_from_slice(&r[i]);
        sbar[i * NX..(i + 1) * NX].copy_from_slice(&y[i]);
    }
    if let Some(pm) = pm {
        let pm = &mut pm[..NX * NX];
        let mut p = [[0.0f64; NX]; NX];
        for i in 0..NX {
            p[i].copy_from_slice(&h[i][..NX]);
        }
        for l in 0..NU {
            let yl = y[l];
            for i in 0..NX {
                let a = yl[i];
                if a != 0.0 {
                    for j in 0..NX {
                        p[i][j] += -a * yl[j];
                    }
                }
            }
        }
        let mut fin = 0.0;
        for i in 0..NX {
            pm[i * NX..(i + 1) * NX].copy_from_slice(&p[i]);
            for j in 0..NX {
                fin += p[i][j] * 0.0;
            }
        }
        if fin != 0.0 {
            return false;
        }
    }
    true
}

/// Five slices of the next stage's data (see the kernels' docs for the
/// order).
pub type Next5<'a> = (&'a [f64], &'a [f64], &'a [f64], &'a [f64], &'a [f64]);

/// One stage of the backward right-hand-side pass (see
/// `Solver::solve_rhs`): `q̄ = q (+ Fᵀ(p₊ + P₊(f − x₊)))`, `kv = L⁻¹q̄_u`,
/// `p = q̄_x − Yᵀkv` (if `pv` is given). `next = Some((P₊, p₊, f, x₊, F))`.
pub fn rhs_back_stage<const NX: usize, const NU: usize, const N: usize>(
    q: &[f64],
    next: Option<Next5<'_>>,
    rl: &[f64],
    sbar: &[f64],
    kv: &mut [f64],
    pv: Option<&mut [f64]>,
) {
    let mut qb = [0.0f64; N];
    qb.copy_from_slice(&q[..N]);
    if let Some((pm1, pv1, f, w1, fj)) = next {
        let (pm1, pv1, f, w1, fj) = (
            &pm1[..NX * NX],
            &pv1[..NX],
            &f[..NX],
            &w1[..NX],
            &fj[..NX * N],
        );
        let mut tmp = [0.0f64; NX];
        for i in 0..NX {
            let mut v = pv1[i];
            for l in 0..NX {
                v += pm1[i * NX + l] * (f[l] - w1[l]);
            }
            tmp[i] = v;
        }
        for l in 0..NX {
            let t = tmp[l];
            for c in 0..N {
                qb[c] += t * fj[l * N + c];
            }
        }
    }
    let rl = &rl[..NU * NU];
    let sbar = &sbar[..NU * NX];
    let kv = &mut kv[..NU];
    // forward substitution (as dense::forward_subst)
    for i in 0..NU {
        let mut s = qb[NX + i];
        for k in 0..i {
            s -= rl[i * NU + k] * kv[k];
        }
        kv[i] = s / rl[i * NU + i];
    }
    if let Some(pv) = pv {
        let pv = &mut pv[..NX];
        pv.copy_from_slice(&qb[..NX]);
        for l in 0..NU {
            let a = -kv[l];
            for j in 0..NX {
                pv[j] += a * sbar[l * NX + j];
            }
        }
    }
}

/// One stage of the forward pass: `du = −L⁻ᵀ(Y·dx + kv)` into `dw[NX..]`;
/// if `next = Some((f, x₊, F, P₊, p₊))`, the next state step
/// `dx₊ = f − x₊ + F·dw` into `dx1` and `λ₊ = P₊dx₊ + p₊` into `lam1`.
pub fn rhs_fwd_stage<const NX: usize, const NU: usize, const N: usize>(
    dw: &mut [f64],
    rl: &[f64],
    sbar: &[f64],
    kv: &[f64],
    next: Option<Next5<'_>>,
    dx1: &mut [f64],
    lam1: &mut [f64],
) {
    let dw = &mut dw[..N];
    let rl = &rl[..NU * NU];
    let sbar = &sbar[..NU * NX];
    let kv = &kv[..NU];
    let mut du = [0.0f64; NU];
    for i in 0..NU {
        let mut v = kv[i];
        for j in 0..NX {
            v += sbar[i * NX + j] * dw[j];
        }
        du[i] = -v;
    }
    // back substitution (as dense::back_subst)
    for i in (0..NU).rev() {
        let mut s = du[i];
        for k in i + 1..NU {
            s -= rl[k * NU + i] * du[k];
        }
        du[i] = s / rl[i * NU + i];
    }
    dw[NX..].copy_from_slice(&du);
    if let Some((f, w1, fj, pm1, pv1)) = next {
        let (f, w1, fj, pm1, pv1) = (
            &f[..NX],
            &w1[..NX],
            &fj[..NX * N],
            &pm1[..NX * NX],
            &pv1[..NX],
        );
        let dx1 = &mut dx1[..NX];
        for i in 0..NX {
            let mut v = f[i] - w1[i];
            for c in 0..N {
                v += fj[i * N + c] * dw[c];
            }
            dx1[i] = v;
        }
        let lam1 = &mut lam1[..NX];
        for i in 0..NX {
            let mut v = pv1[i];
            for l in 0..NX {
                v += pm1[i * NX + l] * dx1[l];
            }
            lam1[i] = v;
        }
    }
}
