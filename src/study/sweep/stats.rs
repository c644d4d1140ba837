//! Statistics of a sweep table: per-configuration groups and safety totals.

use super::table::Table;
use crate::study::Stats;
use serde::Serialize;

/// Statistics of one (scenario, noise) group of a table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupStats {
    /// Scenario.
    pub scenario: String,
    /// Noise label.
    pub noise: String,
    /// σ, m/s².
    pub sigma_mps2: f64,
    /// μ, m/s².
    pub mu_mps2: f64,
    /// P_s, s.
    pub phase_s: f64,
    /// R_SOC statistics, %.
    pub r_soc: Stats,
    /// Worst (smallest) minimum gap, m.
    pub min_gap_m: f64,
    /// Collisions, summed.
    pub collisions: u64,
    /// Red-light crossings, summed.
    pub red_crossings: u64,
    /// Updates with an infeasible hard gap, summed.
    pub hard_gap_infeasible_updates: u64,
    /// Fallbacks, summed.
    pub fallbacks: u64,
    /// Safety-layer interventions, summed.
    pub safety_interventions: u64,
    /// Mean over the runs of the share of moving time below a 1 s time
    /// headway, % (NaN for tables without the column).
    pub time_headway_below_1s_pct: f64,
    /// Steps whose speed the gap guard capped, summed.
    pub guard_steps: u64,
}

/// Safety totals over a whole table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SafetyTotals {
    /// Runs.
    pub runs: usize,
    /// Collisions.
    pub collisions: u64,
    /// Red-light crossings.
    pub red_crossings: u64,
    /// Worst minimum gap, m.
    pub min_gap_m: f64,
    /// Updates whose prediction made the hard gap infeasible.
    pub hard_gap_infeasible_updates: u64,
    /// MPC updates in all.
    pub updates: u64,
    /// Fallbacks (shifted plan or car-following law).
    pub fallbacks: u64,
    /// Fallbacks to the car-following law.
    pub fallbacks_car_following: u64,
    /// Safety-layer interventions (episodes).
    pub safety_interventions: u64,
    /// Safety-layer steps.
    pub safety_steps: u64,
    /// MPC updates skipped while the safety layer braked.
    pub updates_skipped_safety: u64,
    /// Steps whose speed the gap guard capped.
    pub guard_steps: u64,
    /// Mean over the runs of the share of moving time below a 1 s time
    /// headway, %.
    pub time_headway_below_1s_pct: f64,
}

impl Table {
    fn sum(&self, rows: &[usize], name: &str) -> u64 {
        let Some(c) = self.col(name) else { return 0 };
        rows.iter().map(|&i| self.rows[i][c].as_f64() as u64).sum()
    }

    fn min(&self, rows: &[usize], name: &str) -> f64 {
        let Some(c) = self.col(name) else {
            return f64::NAN;
        };
        rows.iter()
            .map(|&i| self.rows[i][c].as_f64())
            .fold(f64::INFINITY, f64::min)
    }

    fn mean(&self, rows: &[usize], name: &str) -> f64 {
        let Some(c) = self.col(name) else {
            return f64::NAN;
        };
        rows.iter().map(|&i| self.rows[i][c].as_f64()).sum::<f64>() / rows.len().max(1) as f64
    }

    fn text(&self, row: usize, name: &str) -> String {
        self.col(name)
            .map(|c| self.rows[row][c].to_text())
            .unwrap_or_default()
    }

    /// Per (scenario, ambient temperature, noise) statistics, groups in
    /// first-seen order.
    pub fn group_stats(&self) -> Vec<GroupStats> {
        let mut keys: Vec<(String, String)> = Vec::new();
        let mut members: Vec<Vec<usize>> = Vec::new();
        let temps: Vec<String> = (0..self.rows.len())
            .map(|i| self.text(i, "ambient_temperature_c"))
            .collect();
        let several_temps = temps.iter().any(|t| *t != temps[0]);
        for (i, temp) in temps.iter().enumerate() {
            let scenario = if several_temps {
                format!("{} @ {temp} °C", self.text(i, "scenario"))
            } else {
                self.text(i, "scenario")
            };
            let k = (scenario, self.text(i, "noise"));
            match keys.iter().position(|x| *x == k) {
                Some(j) => members[j].push(i),
                None => {
                    keys.push(k);
                    members.push(vec![i]);
                }
            }
        }
        let r_soc = self.f64s("r_soc_pct");
        let first = |rows: &[usize], name: &str| {
            self.col(name)
                .map_or(f64::NAN, |c| self.rows[rows[0]][c].as_f64())
        };
        keys.into_iter()
            .zip(members)
            .map(|((scenario, noise), rows)| GroupStats {
                scenario,
                noise,
                sigma_mps2: first(&rows, "sigma_mps2"),
                mu_mps2: first(&rows, "mu_mps2"),
                phase_s: first(&rows, "phase_s"),
                r_soc: Stats::of(&rows.iter().map(|&i| r_soc[i]).collect::<Vec<_>>()),
                min_gap_m: self.min(&rows, "min_gap_m"),
                collisions: self.sum(&rows, "collisions"),
                red_crossings: self.sum(&rows, "red_crossings"),
                hard_gap_infeasible_updates: self.sum(&rows, "hard_gap_infeasible_updates"),
                fallbacks: self.sum(&rows, "fallbacks"),
                safety_interventions: self.sum(&rows, "safety_interventions"),
                time_headway_below_1s_pct: self.mean(&rows, "time_headway_below_1s_pct"),
                guard_steps: self.sum(&rows, "guard_steps"),
            })
            .collect()
    }

    /// Safety totals over every row.
    pub fn safety_totals(&self) -> SafetyTotals {
        let all: Vec<usize> = (0..self.rows.len()).collect();
        SafetyTotals {
            runs: all.len(),
            collisions: self.sum(&all, "collisions"),
            red_crossings: self.sum(&all, "red_crossings"),
            min_gap_m: self.min(&all, "min_gap_m"),
            hard_gap_infeasible_updates: self.sum(&all, "hard_gap_infeasible_updates"),
            updates: self.sum(&all, "updates"),
            fallbacks: self.sum(&all, "fallbacks"),
            fallbacks_car_following: self.sum(&all, "fallbacks_car_following"),
            safety_interventions: self.sum(&all, "safety_interventions"),
            safety_steps: self.sum(&all, "safety_steps"),
            updates_skipped_safety: self.sum(&all, "updates_skipped_safety"),
            guard_steps: self.sum(&all, "guard_steps"),
            time_headway_below_1s_pct: self.mean(&all, "time_headway_below_1s_pct"),
        }
    }
}
