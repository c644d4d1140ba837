//! Exact first and second derivatives of the eco-driving OCP stages against
//! central finite differences.
#![allow(clippy::needless_range_loop)]

use ecodrive::ocp::problem::EcoOcp;
use ecodrive::ocp::OcpInstance;
use ecodrive::solver::{OcpProblem, StageDerivs, StageValues};
use std::path::Path;

fn load(name: &str) -> OcpInstance {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data/ocp_instances")
        .join(name);
    OcpInstance::from_json(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn bufs(p: &EcoOcp, k: usize) -> (StageDerivs, StageValues) {
    let d = p.dims(k);
    let n = d.nx + d.nu;
    let nx1 = if k < p.horizon() { p.dims(k + 1).nx } else { 0 };
    let v = StageValues {
        cost: 0.0,
        f: vec![0.0; nx1],
        g: vec![0.0; d.ng],
    };
    (
        StageDerivs {
            val: v.clone(),
            grad: vec![0.0; n],
            fjac: vec![0.0; nx1 * n],
            gjac: vec![0.0; d.ng * n],
            hess: vec![0.0; n * n],
        },
        v,
    )
}

/// Lagrangian value l + λ·f + ν·g at w.
fn lagr(p: &EcoOcp, k: usize, w: &[f64], lam: &[f64], nu: &[f64], v: &mut StageValues) -> f64 {
    p.eval_values(k, w, v).unwrap();
    v.cost
        + lam.iter().zip(&v.f).map(|(a, b)| a * b).sum::<f64>()
        + nu.iter().zip(&v.g).map(|(a, b)| a * b).sum::<f64>()
}

fn check_instance(name: &str) {
    let inst = load(name);
    let p = EcoOcp::new(&inst);
    let n_st = p.horizon();
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for &k in &[0usize, 1, 7, n_st / 2, n_st - 1, n_st] {
        let d = p.dims(k);
        let n = d.nx + d.nu;
        let nx1 = if k < n_st { p.dims(k + 1).nx } else { 0 };
        for _trial in 0..4 {
            // a random point in the operating region (internal units)
            let mut w = vec![0.0; n];
            w[0] = 50.0 + 20.0 * rnd();
            w[1] = 9.0 + 8.0 * rnd();
            w[2] = 0.7 + 0.1 * rnd();
            w[3] = 0.5 * rnd();
            w[4] = 0.5 * rnd();
            for j in 5..n {
                w[j] = 0.8 * rnd();
            }
            if k < n_st {
                w[7] = w[7].abs();
            }
            let lam: Vec<f64> = (0..nx1).map(|_| 10.0 * rnd()).collect();
            let nu: Vec<f64> = (0..d.ng).map(|_| rnd()).collect();
            let (mut der, mut v) = bufs(&p, k);
            p.eval_derivs(k, &w, &lam, &nu, &mut der).unwrap();
            let h = 1e-6;
            for j in 0..n {
                let mut wp = w.clone();
                let mut wm = w.clone();
                wp[j] += h;
                wm[j] -= h;
                let (_, mut vp) = bufs(&p, k);
                let (_, mut vm) = bufs(&p, k);
                p.eval_values(k, &wp, &mut vp).unwrap();
                p.eval_values(k, &wm, &mut vm).unwrap();
                let fd = (vp.cost - vm.cost) / (2.0 * h);
                let tol = 1e-5 * (1.0 + fd.abs()) + 1e-13 * vp.cost.abs().max(vm.cost.abs()) / h;
                assert!(
                    (der.grad[j] - fd).abs() < tol,
                    "{name} k={k} grad[{j}] {} vs fd {fd}",
                    der.grad[j]
                );
                for i in 0..nx1 {
                    let fd = (vp.f[i] - vm.f[i]) / (2.0 * h);
                    let a = der.fjac[i * n + j];
                    assert!(
                        (a - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                        "{name} k={k} fjac[{i},{j}] {a} vs fd {fd}"
                    );
                }
                for i in 0..d.ng {
                    let fd = (vp.g[i] - vm.g[i]) / (2.0 * h);
                    let a = der.gjac[i * n + j];
                    assert!(
                        (a - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                        "{name} k={k} gjac[{i},{j}] {a} vs fd {fd}"
                    );
                }
                // Hessian column j from differences of the Lagrangian gradient
                // (second differences of the Lagrangian value).
                for i in 0..n {
                    let hh = 1e-3;
                    let mut f = [[0.0; 2]; 2];
                    for (a, si) in [1.0f64, -1.0].iter().enumerate() {
                        for (b, sj) in [1.0f64, -1.0].iter().enumerate() {
                            let mut ww = w.clone();
                            ww[i] += si * hh;
                            ww[j] += sj * hh;
                            f[a][b] = lagr(&p, k, &ww, &lam, &nu, &mut v);
                        }
                    }
                    let fd = (f[0][0] - f[0][1] - f[1][0] + f[1][1]) / (4.0 * hh * hh);
                    let a = der.hess[i * n + j];
                    let round = 1e-14 * f[0][0].abs() / (hh * hh);
                    assert!(
                        (a - fd).abs() < 1e-4 * (1.0 + fd.abs()) + round,
                        "{name} k={k} hess[{i},{j}] {a} vs fd {fd}"
                    );
                }
            }
            // symmetry
            for i in 0..n {
                for j in 0..n {
                    let (a, b) = (der.hess[i * n + j], der.hess[j * n + i]);
                    assert!(
                        (a - b).abs() <= 1e-12 * (1.0 + a.abs()),
                        "{name} k={k} hess asymmetric [{i},{j}]"
                    );
                }
            }
        }
    }
}

#[test]
fn ocp_derivatives_flat_road() {
    check_instance("cruise_12.json");
}

#[test]
fn ocp_derivatives_grade_and_no_hard_gap() {
    check_instance("rolling_grade.json");
    check_instance("no_hard_gap.json");
}
