//! The controller's smooth surrogate of a motor map: a bivariate polynomial
//! in scaled (ω, T), fitted by least squares on the map's feasible region
//! (SPEC §2). The mechanical part ω·T is known exactly, so by default the
//! polynomial fits the loss and ω·T is added back ([`PolyKind::Loss`]).
//! Its terms are exactly the `poly` object of the `ecodrive-ocp/1` format.

use super::MotorMap;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// What the polynomial represents.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PolyKind {
    /// The polynomial is the loss; electric power = ω·T + polynomial.
    Loss,
    /// The polynomial is the whole electric power.
    Power,
}

/// One term `c·(ω/ω_s)^a·(T/T_s)^b`, serialized as `[a, b, c]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(from = "(u32, u32, f64)", into = "(u32, u32, f64)")]
pub struct Term {
    /// Power of the scaled speed.
    pub a: u32,
    /// Power of the scaled torque.
    pub b: u32,
    /// Coefficient, W.
    pub c: f64,
}

impl From<(u32, u32, f64)> for Term {
    fn from((a, b, c): (u32, u32, f64)) -> Self {
        Self { a, b, c }
    }
}
impl From<Term> for (u32, u32, f64) {
    fn from(t: Term) -> Self {
        (t.a, t.b, t.c)
    }
}

/// A motor power surrogate `P(ω, T)`, W (the `poly` object of
/// `ecodrive-ocp/1`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Polynomial {
    /// Loss or whole power.
    pub kind: PolyKind,
    /// Speed scale ω_s, rad/s.
    pub omega_scale: f64,
    /// Torque scale T_s, N·m.
    pub torque_scale: f64,
    /// The terms.
    pub terms: Vec<Term>,
}

/// Electric power and its first and second partial derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PowerDerivatives {
    /// P, W.
    pub p: f64,
    /// ∂P/∂ω, W·s/rad.
    pub dw: f64,
    /// ∂P/∂T, W/(N·m).
    pub dt: f64,
    /// ∂²P/∂ω².
    pub dww: f64,
    /// ∂²P/∂ω∂T.
    pub dwt: f64,
    /// ∂²P/∂T².
    pub dtt: f64,
}

/// Fit quality of a surrogate against its map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// RMS error of the electric power over the fit samples, W.
    pub rms_w: f64,
    /// Largest absolute error over the fit samples, W.
    pub max_w: f64,
    /// Number of fit samples inside the envelope.
    pub samples: usize,
    /// Upper speed of the fit region, rad/s.
    pub omega_fit_max: f64,
}

impl Polynomial {
    /// Electric power P(ω, T), W.
    pub fn power_w(&self, omega: f64, torque: f64) -> f64 {
        let x = omega / self.omega_scale;
        let y = torque / self.torque_scale;
        let mut s = 0.0;
        for t in &self.terms {
            s += t.c * powi(x, t.a) * powi(y, t.b);
        }
        match self.kind {
            PolyKind::Loss => s + omega * torque,
            PolyKind::Power => s,
        }
    }

    /// Loss part P(ω, T) − ω·T, W.
    pub fn loss_w(&self, omega: f64, torque: f64) -> f64 {
        self.power_w(omega, torque) - omega * torque
    }

    /// Power with exact first and second derivatives.
    pub fn eval(&self, omega: f64, torque: f64) -> PowerDerivatives {
        let (ws, ts) = (self.omega_scale, self.torque_scale);
        let x = omega / ws;
        let y = torque / ts;
        let mut r = PowerDerivatives::default();
        for t in &self.terms {
            let (a, b) = (t.a, t.b);
            let xa = powi(x, a);
            let yb = powi(y, b);
            let xa1 = if a >= 1 {
                a as f64 * powi(x, a - 1)
            } else {
                0.0
            };
            let yb1 = if b >= 1 {
                b as f64 * powi(y, b - 1)
            } else {
                0.0
            };
            let xa2 = if a >= 2 {
                (a * (a - 1)) as f64 * powi(x, a - 2)
            } else {
                0.0
            };
            let yb2 = if b >= 2 {
                (b * (b - 1)) as f64 * powi(y, b - 2)
            } else {
                0.0
            };
            r.p += t.c * xa * yb;
            r.dw += t.c * xa1 * yb;
            r.dt += t.c * xa * yb1;
            r.dww += t.c * xa2 * yb;
            r.dwt += t.c * xa1 * yb1;
            r.dtt += t.c * xa * yb2;
        }
        r.dw /= ws;
        r.dt /= ts;
        r.dww /= ws * ws;
        r.dwt /= ws * ts;
        r.dtt /= ts * ts;
        if self.kind == PolyKind::Loss {
            r.p += omega * torque;
            r.dw += torque;
            r.dt += omega;
            r.dwt += 1.0;
        }
        r
    }

    /// Least-squares fit of the loss of `map`, total degree `degree`, on
    /// the feasible region 0 ≤ ω ≤ `omega_fit_max`, t_min(ω) ≤ T ≤ t_max(ω),
    /// sampled on `n_omega` × `n_torque` points (torque samples spread over
    /// each speed's envelope). Returns the polynomial and its fit report.
    pub fn fit_loss(
        map: &MotorMap,
        degree: u32,
        omega_fit_max: f64,
        n_omega: usize,
        n_torque: usize,
    ) -> (Self, FitReport) {
        let omega_fit_max = omega_fit_max.min(map.speed_max());
        let samples = fit_samples(map, omega_fit_max, n_omega, n_torque);
        let torque_scale = map
            .envelope
            .t_max
            .iter()
            .chain(map.envelope.t_min.iter())
            .fold(0.0f64, |m, t| m.max(t.abs()));
        let omega_scale = omega_fit_max;
        let exps: Vec<(u32, u32)> = (0..=degree)
            .flat_map(|a| (0..=degree - a).map(move |b| (a, b)))
            .collect();
        let rows = samples.len();
        let mut a_mat = DMatrix::<f64>::zeros(rows, exps.len());
        let mut rhs = DVector::<f64>::zeros(rows);
        for (r, &(w, t, l)) in samples.iter().enumerate() {
            let x = w / omega_scale;
            let y = t / torque_scale;
            for (c, &(ea, eb)) in exps.iter().enumerate() {
                a_mat[(r, c)] = powi(x, ea) * powi(y, eb);
            }
            rhs[r] = l;
        }
        // Column equilibration, then an SVD solve (robust for high degree).
        let norms: Vec<f64> = (0..exps.len())
            .map(|c| a_mat.column(c).norm().max(1e-300))
            .collect();
        for (c, n) in norms.iter().enumerate() {
            a_mat.column_mut(c).scale_mut(1.0 / n);
        }
        let svd = a_mat.svd(true, true);
        let coef = svd
            .solve(&rhs, 1e-12)
            .unwrap_or_else(|_| DVector::zeros(exps.len()));
        let terms = exps
            .iter()
            .enumerate()
            .map(|(c, &(a, b))| Term {
                a,
                b,
                c: coef[c] / norms[c],
            })
            .collect();
        let poly = Self {
            kind: PolyKind::Loss,
            omega_scale,
            torque_scale,
            terms,
        };
        let report = poly.fit_report(map, &samples, omega_fit_max);
        (poly, report)
    }

    fn fit_report(
        &self,
        map: &MotorMap,
        samples: &[(f64, f64, f64)],
        omega_fit_max: f64,
    ) -> FitReport {
        let mut sq = 0.0;
        let mut max: f64 = 0.0;
        for &(w, t, _) in samples {
            let e = self.power_w(w, t) - map.power_w(w, t);
            sq += e * e;
            max = max.max(e.abs());
        }
        FitReport {
            rms_w: (sq / samples.len().max(1) as f64).sqrt(),
            max_w: max,
            samples: samples.len(),
            omega_fit_max,
        }
    }

    /// Fit report of this polynomial against `map` on a fresh sampling of
    /// the region (e.g. a denser one than the fit's).
    pub fn evaluate_against(
        &self,
        map: &MotorMap,
        omega_fit_max: f64,
        n_omega: usize,
        n_torque: usize,
    ) -> FitReport {
        let s = fit_samples(map, omega_fit_max.min(map.speed_max()), n_omega, n_torque);
        self.fit_report(map, &s, omega_fit_max)
    }
}

/// Samples (ω, T, loss) over the feasible region.
fn fit_samples(
    map: &MotorMap,
    omega_max: f64,
    n_omega: usize,
    n_torque: usize,
) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::with_capacity(n_omega * n_torque);
    for i in 0..n_omega {
        let w = omega_max * i as f64 / (n_omega - 1) as f64;
        let (lo, hi) = (map.envelope.min_at(w), map.envelope.max_at(w));
        for j in 0..n_torque {
            let t = lo + (hi - lo) * j as f64 / (n_torque - 1) as f64;
            out.push((w, t, map.loss_w(w, t)));
        }
    }
    out
}

#[inline]
fn powi(x: f64, n: u32) -> f64 {
    x.powi(n as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_poly() -> Polynomial {
        Polynomial {
            kind: PolyKind::Loss,
            omega_scale: 500.0,
            torque_scale: 200.0,
            terms: vec![
                Term {
                    a: 0,
                    b: 0,
                    c: 300.0,
                },
                Term {
                    a: 1,
                    b: 2,
                    c: 900.0,
                },
                Term {
                    a: 3,
                    b: 1,
                    c: -40.0,
                },
                Term {
                    a: 2,
                    b: 3,
                    c: 25.0,
                },
                Term {
                    a: 0,
                    b: 4,
                    c: 11.0,
                },
            ],
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let p = sample_poly();
        for &(w, t) in &[(120.0, 35.0), (400.0, -80.0), (1.0, 150.0)] {
            let d = p.eval(w, t);
            let h = 1e-4;
            let f = |w: f64, t: f64| p.power_w(w, t);
            let dw = (f(w + h, t) - f(w - h, t)) / (2.0 * h);
            let dt = (f(w, t + h) - f(w, t - h)) / (2.0 * h);
            let g = |w: f64, t: f64| p.eval(w, t);
            let dww = (g(w + h, t).dw - g(w - h, t).dw) / (2.0 * h);
            let dwt = (g(w, t + h).dw - g(w, t - h).dw) / (2.0 * h);
            let dtt = (g(w, t + h).dt - g(w, t - h).dt) / (2.0 * h);
            assert!((d.p - f(w, t)).abs() < 1e-9);
            for (a, b) in [
                (d.dw, dw),
                (d.dt, dt),
                (d.dww, dww),
                (d.dwt, dwt),
                (d.dtt, dtt),
            ] {
                assert!((a - b).abs() <= 1e-6 * (1.0 + b.abs()), "{a} vs {b}");
            }
        }
    }

    #[test]
    fn terms_serialize_as_triples() {
        let p = sample_poly();
        let s = serde_json::to_string(&p).unwrap();
        assert!(
            s.contains("\"kind\":\"loss\"") && s.contains("[0,0,300.0]"),
            "{s}"
        );
        let back: Polynomial = serde_json::from_str(&s).unwrap();
        assert_eq!(back, p);
    }

    #[test]
    fn fit_recovers_an_exact_polynomial_loss() {
        // A map whose loss is itself a low-degree polynomial is reproduced.
        let mut map = MotorMap::load("MC_PM49", 1.0, 1.0).unwrap();
        let truth = sample_poly();
        for (i, &w) in map.speed.clone().iter().enumerate() {
            for (j, &t) in map.torque.clone().iter().enumerate() {
                map.loss[i][j] = truth.loss_w(w, t);
            }
        }
        // Bilinear interpolation of a polynomial is not the polynomial, so
        // compare at the grid nodes only, where both agree.
        let (fit, _) = Polynomial::fit_loss(&map, 5, map.speed_max(), 60, 61);
        let mut worst: f64 = 0.0;
        for (i, &w) in map.speed.iter().enumerate() {
            for (j, &t) in map.torque.iter().enumerate() {
                if map.in_envelope(w, t) {
                    worst = worst.max((fit.loss_w(w, t) - map.loss[i][j]).abs());
                }
            }
        }
        assert!(worst < 0.05 * 300.0, "worst node error {worst} W");
    }
}
