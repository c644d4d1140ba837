//! Repair of SUMO's saved simulation state before it is loaded again.
//!
//! SUMO 1.28 writes each vehicle's lane-change model state as
//! `lcStateBase="OWN a₁ t₁ a₂ t₂ …"`: its own state, then the speed
//! advices it holds (acceleration, advice type). A state saved, loaded,
//! and saved again holds every advice several times (the restored copies
//! are kept beside the new ones), and the list grows geometrically with
//! the save/load cycles: in the corridor a vehicle's attribute reached
//! 43 MB after ~25 look-aheads of the oracle, the state file 570 MB, and
//! SUMO then spent minutes writing and reading it (docs/COSIM.md, "The
//! oracle"). Each advice bounds the vehicle's next speed, and a repeated
//! identical advice bounds it the same, so each vehicle's list is cut to
//! its distinct pairs, in their first order, before the state is loaded.

use std::path::Path;

const KEY: &str = "lcStateBase=\"";

/// Rewrite one `lcStateBase` value: the first token, then each distinct
/// (acceleration, type) pair once, in first-seen order (tokens kept as
/// SUMO wrote them). Returns `None` when nothing repeats.
fn dedupe_value(v: &str) -> Option<String> {
    let tok: Vec<&str> = v.split_ascii_whitespace().collect();
    if tok.len() < 5 || tok.len() % 2 == 0 {
        return None;
    }
    let mut seen: Vec<(&str, &str)> = Vec::new();
    for p in tok[1..].chunks_exact(2) {
        let pair = (p[0], p[1]);
        if !seen.contains(&pair) {
            seen.push(pair);
        }
    }
    if 2 * seen.len() + 1 == tok.len() {
        return None;
    }
    let mut out = String::with_capacity(v.len().min(64 * (seen.len() + 1)));
    out.push_str(tok[0]);
    for (a, t) in seen {
        out.push(' ');
        out.push_str(a);
        out.push(' ');
        out.push_str(t);
    }
    Some(out)
}

/// The state text with every vehicle's repeated lane-change advices
/// removed, and how many values were dropped.
pub fn dedupe_lane_change_advices(text: &str) -> (String, usize) {
    let mut out = String::with_capacity(text.len());
    let mut dropped = 0;
    let mut rest = text;
    while let Some(i) = rest.find(KEY) {
        let start = i + KEY.len();
        out.push_str(&rest[..start]);
        let Some(len) = rest[start..].find('"') else {
            rest = &rest[start..];
            break;
        };
        let v = &rest[start..start + len];
        match dedupe_value(v) {
            Some(d) => {
                dropped += v.split_ascii_whitespace().count() - d.split_ascii_whitespace().count();
                out.push_str(&d);
            }
            None => out.push_str(v),
        }
        rest = &rest[start + len..];
    }
    out.push_str(rest);
    (out, dropped)
}

/// [`dedupe_lane_change_advices`] on a state file, in place (rewritten only
/// when something was dropped). Returns the number of values dropped.
pub fn repair_state_file(path: &Path) -> std::io::Result<usize> {
    let text = std::fs::read_to_string(path)?;
    let (fixed, dropped) = dedupe_lane_change_advices(&text);
    if dropped > 0 {
        std::fs::write(path, fixed)?;
    }
    Ok(dropped)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeated_advices_are_kept_once_and_the_rest_is_untouched() {
        let s = concat!(
            "<vehicle id=\"a\" lcStateBase=\"0.000000000 -0.011098999 524288.000000000 ",
            "-0.011098999 524288.000000000 -0.011098999 524288.000000000\" speed=\"1 2\"/>\n",
            "<vehicle id=\"b\" lcStateBase=\"12297.000000000\"/>\n",
            "<vehicle id=\"c\" lcStateBase=\"0 1.5 2 -0.5 4 1.5 2\"/>\n",
            "<vehicle id=\"d\" lcStateBase=\"0 1.5 2 -0.5 4\"/>\n",
        );
        let (out, dropped) = dedupe_lane_change_advices(s);
        assert_eq!(dropped, 4 + 2);
        assert_eq!(
            out,
            concat!(
                "<vehicle id=\"a\" lcStateBase=\"0.000000000 -0.011098999 524288.000000000\" ",
                "speed=\"1 2\"/>\n",
                "<vehicle id=\"b\" lcStateBase=\"12297.000000000\"/>\n",
                "<vehicle id=\"c\" lcStateBase=\"0 1.5 2 -0.5 4\"/>\n",
                "<vehicle id=\"d\" lcStateBase=\"0 1.5 2 -0.5 4\"/>\n",
            )
        );
        // nothing to drop: the text is returned as it was
        let (again, none) = dedupe_lane_change_advices(&out);
        assert_eq!((again.as_str(), none), (out.as_str(), 0));
    }
}
