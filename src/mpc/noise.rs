//! Prediction uncertainty (SPEC §8): noisy V2X predictions of the lead.
//!
//! Three models, re-drawn at every MPC update from a seeded generator:
//!
//! - **Gaussian acceleration noise** (a Wiener process on speed): at every
//!   horizon step `i` the predicted acceleration gets `N(μ, σ²)` added,
//!   `ã(i) = â(i) + n_i`, and the speed is integrated from the measured lead
//!   speed, `ṽ(k+1) = max(ṽ(k) + ã(k)·dt, 0)` (clamped at zero at every
//!   step, so the noisy lead never reverses). `â(i)` is the finite
//!   difference of the ideal speed, so with `σ = μ = 0` the prediction is
//!   exactly the ideal one. Positions are integrated from the measured lead
//!   position: the ideal positions plus the trapezoidal integral of the
//!   speed perturbation `ṽ − v̂`.
//! - **Phase shift**: `v̆(k) = v̂(k + N_s)` with `N_s` a uniform integer
//!   number of steps in `[−P_s/2, P_s/2]` s (`|N_s| ≤ ⌊P_s/(2·dt)⌋`);
//!   indices outside the horizon are padded with the nearest available
//!   sample. The position starts at the measured lead position and advances
//!   by the ideal increments of the shifted samples (by `v̆·dt` where padded).
//! - **Both combined**: the phase shift first, then the acceleration noise
//!   on the shifted prediction.
//!
//! The plant always replays the true lead: only the controller's prediction
//! is noisy (see [`crate::sim::SimOptions::predictor`]).
//!
//! **Seeding.** A run has one 64-bit seed ([`run_seed`]); the generator of
//! update `u` is `ChaCha8Rng::seed_from_u64(run_seed)` switched to stream
//! `u` ([`update_rng`]). Every update's draw therefore depends only on the
//! run seed and the update index, not on the thread, the order of
//! execution or how many numbers earlier updates drew. Within an update the
//! phase shift is drawn first (when `P_s > 0`), then the `n` acceleration
//! samples (when `σ > 0` or `μ ≠ 0`).

use super::prediction::Prediction;
use crate::sim::Predictor;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// A noise configuration (SPEC §8). All zero = ideal V2X.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseConfig {
    /// Standard deviation σ of the Gaussian acceleration noise, m/s² (0 = off).
    #[serde(default, alias = "sigma")]
    pub sigma_mps2: f64,
    /// Mean μ of the Gaussian acceleration noise, m/s².
    #[serde(default, alias = "mu")]
    pub mu_mps2: f64,
    /// Width P_s of the uniform phase-shift window, s (0 = off); the shift
    /// is drawn in `[−P_s/2, P_s/2]`.
    #[serde(default, alias = "phase")]
    pub phase_s: f64,
}

/// Which noise models a configuration switches on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NoiseKind {
    /// Ideal V2X.
    None,
    /// Gaussian acceleration noise only.
    Acceleration,
    /// Phase shift only.
    Phase,
    /// Both.
    Combined,
}

impl NoiseKind {
    /// Lower-case name (`none`, `acceleration`, `phase`, `combined`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Acceleration => "acceleration",
            Self::Phase => "phase",
            Self::Combined => "combined",
        }
    }
}

/// An invalid noise configuration.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NoiseError {
    /// A field is negative or not finite.
    #[error("noise configuration field `{field}`: {value} is not allowed ({expected})")]
    Invalid {
        /// Field name.
        field: &'static str,
        /// The value given.
        value: f64,
        /// What is allowed.
        expected: &'static str,
    },
}

impl NoiseConfig {
    /// Ideal V2X.
    pub const IDEAL: Self = Self {
        sigma_mps2: 0.0,
        mu_mps2: 0.0,
        phase_s: 0.0,
    };

    /// Check the fields: σ ≥ 0, P_s ≥ 0, all finite.
    pub fn validate(&self) -> Result<(), NoiseError> {
        let checks = [
            ("sigma_mps2", self.sigma_mps2, true),
            ("mu_mps2", self.mu_mps2, false),
            ("phase_s", self.phase_s, true),
        ];
        for (field, value, non_negative) in checks {
            if !value.is_finite() {
                return Err(NoiseError::Invalid {
                    field,
                    value,
                    expected: "a finite number",
                });
            }
            if non_negative && value < 0.0 {
                return Err(NoiseError::Invalid {
                    field,
                    value,
                    expected: "≥ 0",
                });
            }
        }
        Ok(())
    }

    /// Whether the acceleration noise is on (σ > 0 or μ ≠ 0).
    pub fn has_accel(&self) -> bool {
        self.sigma_mps2 > 0.0 || self.mu_mps2 != 0.0
    }

    /// Whether the phase shift is on.
    pub fn has_phase(&self) -> bool {
        self.phase_s > 0.0
    }

    /// The models switched on.
    pub fn kind(&self) -> NoiseKind {
        match (self.has_accel(), self.has_phase()) {
            (false, false) => NoiseKind::None,
            (true, false) => NoiseKind::Acceleration,
            (false, true) => NoiseKind::Phase,
            (true, true) => NoiseKind::Combined,
        }
    }

    /// A short stable label, e.g. `sigma0.75_mu0_ps3` or `ideal`; used as
    /// the configuration key in tables and in seed derivation.
    pub fn label(&self) -> String {
        if self.kind() == NoiseKind::None {
            return "ideal".into();
        }
        let mut parts = Vec::new();
        if self.has_accel() {
            parts.push(format!("sigma{}_mu{}", self.sigma_mps2, self.mu_mps2));
        }
        if self.has_phase() {
            parts.push(format!("ps{}", self.phase_s));
        }
        parts.join("_")
    }

    /// Largest phase shift in steps, `⌊P_s/(2·dt)⌋`.
    pub fn max_shift_steps(&self, dt_s: f64) -> usize {
        if !self.has_phase() || dt_s <= 0.0 {
            return 0;
        }
        (self.phase_s / (2.0 * dt_s) + 1e-9).floor() as usize
    }

    /// The noisy version of `ideal` (samples at step `dt_s`), drawing from
    /// `rng`. Returns `ideal` unchanged for the ideal configuration or a
    /// configuration that fails [`NoiseConfig::validate`].
    pub fn apply<R: Rng + ?Sized>(&self, ideal: &Prediction, dt_s: f64, rng: &mut R) -> Prediction {
        if self.validate().is_err() || ideal.v_mps.is_empty() {
            return ideal.clone();
        }
        let mut p = ideal.clone();
        if self.has_phase() {
            let m = self.max_shift_steps(dt_s) as i64;
            let shift = rng.gen_range(-m..=m);
            p = phase_shift(&p, shift, dt_s);
        }
        if self.has_accel() {
            let n = p.v_mps.len() - 1;
            let noise: Vec<f64> = match Normal::new(self.mu_mps2, self.sigma_mps2) {
                Ok(d) => (0..n).map(|_| d.sample(rng)).collect(),
                Err(_) => vec![self.mu_mps2; n],
            };
            p = accel_noise(&p, &noise, dt_s);
        }
        p
    }
}

/// Shift a prediction by `shift` steps (`v̆(k) = v̂(k + shift)`), padding
/// with the nearest sample; the position starts at `pred.rear_m[0]` (the
/// measured lead) and advances by the ideal increments of the shifted
/// samples, or by the padded speed × `dt_s` outside the horizon.
pub fn phase_shift(pred: &Prediction, shift: i64, dt_s: f64) -> Prediction {
    let n = pred.v_mps.len() as i64 - 1;
    if n < 0 || shift == 0 {
        return pred.clone();
    }
    let idx = |k: i64| (k + shift).clamp(0, n) as usize;
    let mut out = Prediction {
        rear_m: Vec::with_capacity(pred.rear_m.len()),
        v_mps: Vec::with_capacity(pred.v_mps.len()),
        a_mps2: Vec::with_capacity(pred.a_mps2.len()),
    };
    let mut rear = pred.rear_m[0];
    for k in 0..=n {
        let j = idx(k);
        out.v_mps.push(pred.v_mps[j]);
        out.a_mps2.push(if (0..=n).contains(&(k + shift)) {
            pred.a_mps2[j]
        } else {
            0.0
        });
        out.rear_m.push(rear);
        if k < n {
            let s = k + shift;
            rear += if s >= 0 && s < n {
                pred.rear_m[s as usize + 1] - pred.rear_m[s as usize]
            } else {
                pred.v_mps[j] * dt_s
            };
        }
    }
    out
}

/// Add acceleration noise `noise[i]` (m/s², i = 0..n−1) to a prediction:
/// `ṽ(0) = v̂(0)`, `ṽ(k+1) = max(ṽ(k) + (â(k) + noise[k])·dt, 0)` with
/// `â(k) = (v̂(k+1) − v̂(k))/dt`; positions are the ideal ones plus the
/// trapezoidal integral of `ṽ − v̂`; `a_mps2[k] = (ṽ(k+1) − ṽ(k))/dt`
/// (the last sample repeats the previous one).
pub fn accel_noise(pred: &Prediction, noise: &[f64], dt_s: f64) -> Prediction {
    let n = pred.v_mps.len().saturating_sub(1);
    if n == 0 || noise.len() < n || dt_s <= 0.0 {
        return pred.clone();
    }
    let mut v = Vec::with_capacity(n + 1);
    v.push(pred.v_mps[0]);
    for k in 0..n {
        let a_hat = (pred.v_mps[k + 1] - pred.v_mps[k]) / dt_s;
        v.push((v[k] + (a_hat + noise[k]) * dt_s).max(0.0));
    }
    let mut rear = Vec::with_capacity(n + 1);
    rear.push(pred.rear_m[0]);
    let mut offset = 0.0;
    for k in 0..n {
        let dv0 = v[k] - pred.v_mps[k];
        let dv1 = v[k + 1] - pred.v_mps[k + 1];
        offset += 0.5 * (dv0 + dv1) * dt_s;
        rear.push(pred.rear_m[k + 1] + offset);
    }
    let mut a: Vec<f64> = (0..n).map(|k| (v[k + 1] - v[k]) / dt_s).collect();
    a.push(a[n - 1]);
    Prediction {
        rear_m: rear,
        v_mps: v,
        a_mps2: a,
    }
}

/// The generator of update `update_index` of the run seeded `run_seed`:
/// ChaCha8 seeded with `run_seed`, stream `update_index`.
pub fn update_rng(run_seed: u64, update_index: usize) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(run_seed);
    rng.set_stream(update_index as u64);
    rng
}

/// SplitMix64 finalizer (Steele, Lea & Flood 2014).
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// FNV-1a 64-bit hash of `bytes`.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01B3);
    }
    h
}

/// The seed of one run: `splitmix64(fnv1a64("{master}|{scenario}|{label}|{seed_index}"))`
/// with `label` = [`NoiseConfig::label`]. It depends only on the master
/// seed, the scenario name, the noise configuration and the seed index, so
/// a run keeps its seed when the grid grows or is sharded.
pub fn run_seed(master_seed: u64, scenario: &str, noise: &NoiseConfig, seed_index: usize) -> u64 {
    let key = format!("{master_seed}|{scenario}|{}|{seed_index}", noise.label());
    splitmix64(fnv1a64(key.as_bytes()))
}

/// A [`Predictor`] for the closed loop: the ideal prediction over `n`
/// steps of `dt_s` from the update time, made noisy with `noise` and the
/// generator [`update_rng`]`(run_seed, update index)`.
pub fn predictor(noise: NoiseConfig, run_seed: u64, n: usize, dt_s: f64) -> Predictor {
    Arc::new(move |sc, t_s, update| {
        let ideal = Prediction::ideal(sc, t_s, n, dt_s);
        let mut rng = update_rng(run_seed, update);
        noise.apply(&ideal, dt_s, &mut rng)
    })
}
