//! Markdown of a sweep: per-configuration statistics and safety totals.

use crate::study::sweep::{SafetyTotals, Table};

/// Markdown summary of a sweep table: per-group statistics and safety.
pub fn markdown(table: &Table, title: &str) -> String {
    use std::fmt::Write as _;
    let mut md = String::new();
    let _ = writeln!(md, "# {title}\n");
    let _ = writeln!(md, "| scenario | noise | σ m/s² | μ m/s² | P_s s | runs | R_SOC mean % | std | p5 | p95 | min gap m | below 1 s headway % | hard-gap infeasible updates | fallbacks | safety | guard steps | collisions | red |");
    let _ = writeln!(
        md,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for g in table.group_stats() {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {} | {} | {} | {} | {} | {} |",
            g.scenario, g.noise, g.sigma_mps2, g.mu_mps2, g.phase_s, g.r_soc.n, g.r_soc.mean, g.r_soc.std,
            g.r_soc.p5, g.r_soc.p95, g.min_gap_m, g.time_headway_below_1s_pct, g.hard_gap_infeasible_updates, g.fallbacks,
            g.safety_interventions, g.guard_steps, g.collisions, g.red_crossings
        );
    }
    md.push('\n');
    md.push_str(&safety_markdown(&table.safety_totals()));
    md
}

/// One paragraph on the safety totals.
pub fn safety_markdown(s: &SafetyTotals) -> String {
    format!(
        "Safety across all {} runs: {} collisions, {} red-light crossings, worst minimum gap {:.2} m; \
         {} of {} updates had a prediction that made the hard gap infeasible; {} fallbacks \
         ({} to the car-following law); {} safety-layer interventions ({} steps; {} scheduled \
         updates skipped while the brake held, their plans would not have been applied); \
         {} steps capped by the gap guard; {:.1} % of the moving time below a 1 s time headway \
         (mean over the runs).\n",
        s.runs,
        s.collisions,
        s.red_crossings,
        s.min_gap_m,
        s.hard_gap_infeasible_updates,
        s.updates,
        s.fallbacks,
        s.fallbacks_car_following,
        s.safety_interventions,
        s.safety_steps,
        s.updates_skipped_safety,
        s.guard_steps,
        s.time_headway_below_1s_pct
    )
}
