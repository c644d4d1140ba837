//! The replay of a controlled car's own baseline trip: the reference's
//! protocol on the co-simulation's network, seed and baseline.
//!
//! The baseline run (SUMO drives every vehicle) records, for the cars
//! chosen by id, SUMO's floating-car data (`--fcd-output`, restricted to
//! those cars by `--device.fcd.explicit`) and the switches of every
//! traffic light (`SaveTLSSwitchStates`). [`replay`] imports one car's
//! trip with [`crate::scenario::sumo::import`] as a [`Scenario`] whose lead
//! is that trip, and drives the closed loop behind it with the ideal
//! prediction of the lead and of the signals ([`ClosedLoop`]). Its R_SOC is
//! measured against the same trip's energy on the plant, the co-simulation's
//! baseline for that car: the two R_SOC answer, for one car on one network
//! and seed, "behind a known lead through known signals" and "in its
//! place inside live traffic with a realistic predictor".

use super::CosimError;
use crate::scenario::sumo::{import_on, ImportOptions, Network};
use crate::scenario::Scenario;
use crate::sim::metrics::summarize;
use crate::sim::{ClosedLoop, SimOptions};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Attributes of the recorded FCD: what the importer needs.
const FCD_ATTRIBUTES: &str = "id,lane,pos,speed";

/// Decimals of the recorded FCD: a clean acceleration from the speeds
/// (SUMO's default of 2 decimals leaves steps of 0.1 m/s² at 0.1 s).
const FCD_PRECISION: &str = "4";

/// What the baseline run records for the replays, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayRecording {
    /// The cars recorded.
    pub vehicles: Vec<String>,
    /// SUMO's FCD output of those cars.
    pub fcd: PathBuf,
    /// The traffic lights' switch log.
    pub tls_log: PathBuf,
    /// The additional file asking SUMO for the switch log.
    pub additional: PathBuf,
}

impl ReplayRecording {
    /// A recording of `vehicles` into `dir` (`replay-fcd.xml`,
    /// `replay-tls.xml`, `replay-tls.add.xml`).
    ///
    /// A relative `dir` is made absolute: SUMO resolves a relative `dest`
    /// in an additional file against that file's folder, not the working
    /// directory.
    pub fn new(dir: &Path, vehicles: &[String]) -> Self {
        let dir = std::path::absolute(dir).unwrap_or_else(|_| dir.to_path_buf());
        Self {
            vehicles: vehicles.to_vec(),
            fcd: dir.join("replay-fcd.xml"),
            tls_log: dir.join("replay-tls.xml"),
            additional: dir.join("replay-tls.add.xml"),
        }
    }

    /// Write the additional file that logs the switches of every traffic
    /// light of `net_file`.
    pub fn write_additional(&self, net_file: &Path) -> Result<(), CosimError> {
        let net = Network::read(net_file).map_err(|e| CosimError::Input {
            file: net_file.display().to_string(),
            message: format!("the SUMO network: {e}"),
        })?;
        let dest = xml_attr(&self.tls_log.display().to_string());
        let mut xml = String::from("<additional>\n");
        for id in net.traffic_lights() {
            let _ = writeln!(
                xml,
                "    <timedEvent type=\"SaveTLSSwitchStates\" source=\"{}\" dest=\"{dest}\"/>",
                xml_attr(id)
            );
        }
        xml.push_str("</additional>\n");
        std::fs::write(&self.additional, xml).map_err(|e| CosimError::Input {
            file: self.additional.display().to_string(),
            message: format!("cannot write the traffic-light log request: {e}"),
        })
    }

    /// SUMO's command-line options of the recording (the additional file
    /// joins the run's other additional files separately).
    pub fn sumo_args(&self) -> Vec<String> {
        vec![
            "--fcd-output".into(),
            self.fcd.display().to_string(),
            "--fcd-output.attributes".into(),
            FCD_ATTRIBUTES.into(),
            "--device.fcd.explicit".into(),
            self.vehicles.join(","),
            "--precision".into(),
            FCD_PRECISION.into(),
        ]
    }
}

/// `text` as an XML attribute value.
fn xml_attr(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// One car's replay: the closed loop behind its own baseline trip.
#[derive(Debug, Clone, Serialize)]
pub struct ReplaySummary {
    /// R_SOC of the closed loop against the trip at the trip's end (the
    /// reference's metric: a closed loop that is still behind at that
    /// time has spent less for a shorter distance), %.
    pub r_soc_pct: f64,
    /// Saving against the trip over the same stretch of road, % of the
    /// trip's Wh/km: the like-for-like figure beside the co-simulation's
    /// R_SOC, which is over the distance both runs drove.
    pub saving_pct: f64,
    /// Wh/km of the closed loop over the trip's stretch of road.
    pub wh_per_km: f64,
    /// Wh/km of the trip (the lead) on the plant.
    pub lead_wh_per_km: f64,
    /// Collisions in the replay.
    pub collisions: usize,
    /// Stop-line crossings on red in the replay.
    pub red_crossings: usize,
    /// MPC fallbacks in the replay.
    pub fallbacks: usize,
    /// Length of the trip, m.
    pub distance_m: f64,
}

/// The replay scenario of `vehicle` from `rec` on the network `net`, read
/// from `net_file`; `seed` goes into its metadata (SUMO's version comes
/// from the FCD file).
pub fn scenario(
    rec: &ReplayRecording,
    net: &Network,
    net_file: &Path,
    vehicle: &str,
    seed: u64,
) -> Result<Scenario, CosimError> {
    let opts = ImportOptions {
        name: Some(format!("cosim-replay-{vehicle}")),
        generator: Some("ecodrive cosim (baseline run)".into()),
        seed: Some(seed),
        ..ImportOptions::default()
    };
    import_on(net, net_file, &rec.fcd, &rec.tls_log, vehicle, &opts).map_err(|e| {
        CosimError::Input {
            file: rec.fcd.display().to_string(),
            message: format!("replay of `{vehicle}`: {e}"),
        }
    })
}

/// Drive `car` behind the replay scenario `sc` ([`scenario`]) with the
/// default closed-loop options (ideal prediction) and summarise it.
pub fn replay(car: &crate::Car, sc: &Scenario) -> ReplaySummary {
    let res = ClosedLoop::new(car, sc, SimOptions::default()).run();
    let s = summarize(car.config(), car.plant(), sc, &res);
    ReplaySummary {
        r_soc_pct: s.r_soc_pct,
        saving_pct: s.segment_saving_pct,
        wh_per_km: s.ego_wh_per_km,
        lead_wh_per_km: s.lead_wh_per_km,
        collisions: s.collisions,
        red_crossings: s.red_crossings,
        fallbacks: s.fallbacks,
        distance_m: sc.distance_m(),
    }
}

/// One car's replay: its scenario and the closed loop's summary.
#[derive(Debug, Clone)]
pub struct Replay {
    /// The car's baseline trip as a replay scenario ([`scenario`]).
    pub scenario: Scenario,
    /// The closed loop behind it ([`replay`]).
    pub summary: ReplaySummary,
}

/// The replays of every car of `rec` ([`scenario`], then [`replay`]), in
/// parallel, in the order of `rec.vehicles`: each car's scenario and
/// summary, or why its trip could not be imported (for example a car that
/// did not depart before the run ended).
pub fn replay_all(
    car: &crate::Car,
    rec: &ReplayRecording,
    net_file: &Path,
    seed: u64,
) -> Vec<(String, Result<Replay, CosimError>)> {
    use rayon::prelude::*;
    // the network once for all the cars
    let net = Network::read(net_file).map_err(|e| e.to_string());
    rec.vehicles
        .par_iter()
        .map(|id| {
            let r = match &net {
                Ok(net) => scenario(rec, net, net_file, id, seed).map(|sc| Replay {
                    summary: replay(car, &sc),
                    scenario: sc,
                }),
                Err(e) => Err(CosimError::Input {
                    file: net_file.display().to_string(),
                    message: format!("replay of `{id}`: the SUMO network: {e}"),
                }),
            };
            (id.clone(), r)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_recording_asks_sumo_for_the_cars_fcd_at_four_decimals() {
        let rec = ReplayRecording::new(Path::new("/o"), &["a".into(), "b.1".into()]);
        let args = rec.sumo_args();
        let after = |opt: &str| {
            let i = args.iter().position(|a| a == opt).expect(opt);
            args[i + 1].clone()
        };
        assert_eq!(after("--fcd-output"), "/o/replay-fcd.xml");
        assert_eq!(after("--device.fcd.explicit"), "a,b.1");
        assert_eq!(after("--fcd-output.attributes"), "id,lane,pos,speed");
        assert_eq!(after("--precision"), "4");
    }

    #[test]
    fn attribute_values_are_escaped() {
        assert_eq!(xml_attr(r#"a&b"<c>"#), "a&amp;b&quot;&lt;c&gt;");
    }
}
