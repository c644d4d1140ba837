//! SUMO importer on the committed fixtures (tests/fixtures/sumo/, made by
//! `tools/sumo/pipeline.py fixtures`; no SUMO needed).

use ecodrive::scenario::{audit, sumo, AuditLimits, Scenario, ScenarioError};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

fn fx(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/sumo")
        .join(name)
}

fn opts() -> sumo::ImportOptions {
    sumo::ImportOptions {
        lead_length_m: 4.8,
        ..Default::default()
    }
}

fn import(vehicle: &str) -> Result<Scenario, ScenarioError> {
    sumo::import(
        &fx("mini.net.xml"),
        &fx("mini.fcd.xml.gz"),
        &fx("mini.tls.xml"),
        vehicle,
        &opts(),
    )
}

fn fcd_text() -> String {
    let mut s = String::new();
    flate2::read::MultiGzDecoder::new(std::fs::File::open(fx("mini.fcd.xml.gz")).unwrap())
        .read_to_string(&mut s)
        .unwrap();
    s
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::File::create(&p)
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    p
}

#[test]
fn imports_a_corridor_vehicle() {
    let sc = import("lead00").unwrap();
    assert_eq!(sc.metadata.source, "sumo");
    assert_eq!(sc.metadata.vehicle_id.as_deref(), Some("lead00"));
    assert_eq!(sc.metadata.sumo_version.as_deref(), Some("1.28.0"));
    assert!(sc.metadata.seed.is_some());
    assert!((sc.dt_s() - 0.1).abs() < 1e-9);
    assert_eq!(sc.lead_length_m, 4.8);
    // lead00 drives the whole mini corridor W -> E (1.3 km, J1 at x = 420 m,
    // J2 at x = 900 m): two stop lines a few metres before the junction centres
    assert_eq!(sc.signals.len(), 2, "{:?}", sc.signals);
    let s1 = sc.signals[0].stop_line_m;
    let s2 = sc.signals[1].stop_line_m;
    assert!(s1 > 400.0 && s1 < 420.0, "{s1}");
    assert!(s2 > 880.0 && s2 < 900.0, "{s2}");
    assert!(sc.signals[0].id.starts_with("J1:"));
    assert!(sc.signals[1].id.starts_with("J2:"));
    assert!(
        sc.distance_m() > 1250.0 && sc.distance_m() < 1310.0,
        "{}",
        sc.distance_m()
    );
    // signal timelines cover the trip and alternate states
    for s in &sc.signals {
        let (a, b) = s.coverage().unwrap();
        assert!(a <= 0.0 && b >= sc.duration_s());
        assert!(s.intervals.len() >= 3);
        for w in s.intervals.windows(2) {
            assert_ne!(w[0].state, w[1].state);
        }
    }
    // grade comes from the node elevations (J1 at 3 m, W at 0 m)
    assert!(
        sc.grade_at(200.0) > 0.003 && sc.grade_at(200.0) < 0.01,
        "{}",
        sc.grade_at(200.0)
    );
    assert!((sc.speed_limit_at(100.0) - 20.0).abs() < 1e-9);
    let rep = audit(&sc, &AuditLimits::default());
    assert!(rep.passed, "{:?}", rep.failures);
    assert_eq!(rep.red_crossings, 0);
}

#[test]
fn every_fixture_vehicle_imports_and_round_trips() {
    let dir = tempfile::tempdir().unwrap();
    for v in ["lead00", "lead01", "lead02", "lead03"] {
        let sc = match import(v) {
            Ok(sc) => sc,
            // a partial trip may legitimately avoid the signals
            Err(ScenarioError::NoSignal { .. }) => continue,
            Err(e) => panic!("{v}: {e}"),
        };
        let p = dir.path().join(format!("{v}.json"));
        sc.write(&p).unwrap();
        let back = Scenario::from_path(&p).unwrap();
        assert_eq!(back.signals.len(), sc.signals.len());
        assert_eq!(back.lead.len(), sc.lead.len());
        let rep = audit(&back, &AuditLimits::default());
        assert_eq!(rep.red_crossings, 0, "{v}: {:?}", rep.failures);
        assert!(
            rep.checks
                .iter()
                .find(|c| c.name == "kinematics")
                .unwrap()
                .passed,
            "{v}: {:?}",
            rep.failures
        );
    }
}

#[test]
fn plain_fcd_equals_gzip_fcd() {
    let dir = tempfile::tempdir().unwrap();
    let plain = write(dir.path(), "fcd.xml", &fcd_text());
    let a = import("lead00").unwrap();
    let b = sumo::import(
        &fx("mini.net.xml"),
        &plain,
        &fx("mini.tls.xml"),
        "lead00",
        &opts(),
    )
    .unwrap();
    assert_eq!(a.lead, b.lead);
    assert_eq!(a.signals, b.signals);
}

#[test]
fn unknown_vehicle_is_named_with_hint() {
    let err = import("nobody").unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, ScenarioError::UnknownVehicle { .. }), "{msg}");
    assert!(
        msg.contains("nobody") && msg.contains("mini.fcd.xml.gz"),
        "{msg}"
    );
    assert!(msg.contains("lead0"), "hint lists ids that exist: {msg}");
}

#[test]
fn truncated_fcd_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let text = fcd_text();
    // cut in the middle of the vehicle records, at a line boundary and mid-tag
    let cut = text[..text.len() / 2].rfind('\n').unwrap();
    for (name, t) in [
        ("cut_line.xml", &text[..cut]),
        ("cut_tag.xml", &text[..cut + 20]),
    ] {
        let p = write(dir.path(), name, t);
        let err = sumo::import(
            &fx("mini.net.xml"),
            &p,
            &fx("mini.tls.xml"),
            "lead00",
            &opts(),
        )
        .unwrap_err();
        let msg = err.to_string();
        assert!(matches!(err, ScenarioError::Syntax { .. }), "{msg}");
        assert!(msg.contains(name) && msg.contains("truncated"), "{msg}");
    }
    // truncated gzip stream
    let gz = std::fs::read(fx("mini.fcd.xml.gz")).unwrap();
    let p = dir.path().join("cut.xml.gz");
    std::fs::write(&p, &gz[..gz.len() / 2]).unwrap();
    let msg = sumo::import(
        &fx("mini.net.xml"),
        &p,
        &fx("mini.tls.xml"),
        "lead00",
        &opts(),
    )
    .unwrap_err()
    .to_string();
    assert!(msg.contains("cut.xml.gz"), "{msg}");
}

#[test]
fn truncated_net_and_tls_are_reported() {
    let dir = tempfile::tempdir().unwrap();
    let net = std::fs::read_to_string(fx("mini.net.xml")).unwrap();
    let p = write(dir.path(), "cut.net.xml", &net[..net.len() * 2 / 3]);
    let msg = sumo::import(
        &p,
        &fx("mini.fcd.xml.gz"),
        &fx("mini.tls.xml"),
        "lead00",
        &opts(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("cut.net.xml") && msg.contains("truncated"),
        "{msg}"
    );

    let tls = std::fs::read_to_string(fx("mini.tls.xml")).unwrap();
    let p = write(dir.path(), "cut.tls.xml", &tls[..tls.len() / 2]);
    let msg = sumo::import(
        &fx("mini.net.xml"),
        &fx("mini.fcd.xml.gz"),
        &p,
        "lead00",
        &opts(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("cut.tls.xml") && msg.contains("truncated"),
        "{msg}"
    );
}

#[test]
fn vehicle_without_signal_is_reported() {
    // the same net with every traffic-light attribute removed
    let dir = tempfile::tempdir().unwrap();
    let net = std::fs::read_to_string(fx("mini.net.xml")).unwrap();
    let stripped = net.replace(" tl=\"J1\"", "").replace(" tl=\"J2\"", "");
    assert_ne!(stripped, net);
    let p = write(dir.path(), "plain.net.xml", &stripped);
    let err = sumo::import(
        &p,
        &fx("mini.fcd.xml.gz"),
        &fx("mini.tls.xml"),
        "lead00",
        &opts(),
    )
    .unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, ScenarioError::NoSignal { .. }), "{msg}");
    assert!(
        msg.contains("lead00") && msg.contains("never meets a traffic light"),
        "{msg}"
    );
}

#[test]
fn inconsistent_files_are_reported() {
    let dir = tempfile::tempdir().unwrap();
    // TLS log without J1
    let tls = std::fs::read_to_string(fx("mini.tls.xml")).unwrap();
    let no_j1: String = tls
        .lines()
        .filter(|l| !l.contains("id=\"J1\""))
        .collect::<Vec<_>>()
        .join("\n");
    let p = write(dir.path(), "noj1.tls.xml", &no_j1);
    let msg = sumo::import(
        &fx("mini.net.xml"),
        &fx("mini.fcd.xml.gz"),
        &p,
        "lead00",
        &opts(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("noj1.tls.xml") && msg.contains("`J1`"),
        "{msg}"
    );

    // state strings shorter than the net's link indices
    let short = regex_lite_replace_states(&tls);
    let p = write(dir.path(), "short.tls.xml", &short);
    let msg = sumo::import(
        &fx("mini.net.xml"),
        &fx("mini.fcd.xml.gz"),
        &p,
        "lead00",
        &opts(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("short.tls.xml") && msg.contains("linkIndex"),
        "{msg}"
    );

    // FCD on a lane the net does not have
    let fcd = fcd_text().replace("lane=\"W_J1_1\"", "lane=\"nowhere_0\"");
    let p = write(dir.path(), "wrong.fcd.xml", &fcd);
    let msg = sumo::import(
        &fx("mini.net.xml"),
        &p,
        &fx("mini.tls.xml"),
        "lead00",
        &opts(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("wrong.fcd.xml") && msg.contains("nowhere_0"),
        "{msg}"
    );

    // a gap in the vehicle's records (e.g. a teleport)
    let text = fcd_text();
    let mut out = String::new();
    let mut n = 0usize;
    for line in text.lines() {
        if line.contains("id=\"lead00\"") {
            n += 1;
            // drop records 100..130 of the vehicle
            if (100..130).contains(&n) {
                continue;
            }
        }
        out.push_str(line);
        out.push('\n');
    }
    let p = write(dir.path(), "gap.fcd.xml", &out);
    let msg = sumo::import(
        &fx("mini.net.xml"),
        &p,
        &fx("mini.tls.xml"),
        "lead00",
        &opts(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("gap.fcd.xml") && msg.contains("not evenly spaced"),
        "{msg}"
    );

    // not a SUMO network at all
    let p = write(
        dir.path(),
        "wrong.net.xml",
        "<routes><vehicle id=\"x\"/></routes>",
    );
    let msg = sumo::import(
        &p,
        &fx("mini.fcd.xml.gz"),
        &fx("mini.tls.xml"),
        "lead00",
        &opts(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("wrong.net.xml") && msg.contains("<net>"),
        "{msg}"
    );
}

/// Cut every `state="..."` of the TLS log to 2 characters.
fn regex_lite_replace_states(tls: &str) -> String {
    let mut out = String::new();
    let mut rest = tls;
    while let Some(i) = rest.find("state=\"") {
        out.push_str(&rest[..i + 7]);
        rest = &rest[i + 7..];
        let j = rest.find('"').unwrap();
        out.push_str(&rest[..j.min(2)]);
        rest = &rest[j..];
    }
    out.push_str(rest);
    out
}

/// A hand-written network without internal lanes (`netconvert
/// --no-internal-links` style) where the FCD skips a short lane entirely:
/// the importer must recover the lane from the connections and keep the
/// route distance continuous.
#[test]
fn network_without_internal_lanes_and_skipped_lane() {
    let dir = tempfile::tempdir().unwrap();
    let net = r#"<?xml version="1.0"?>
<net version="1.20">
  <edge id="A" from="n0" to="n1" priority="1">
    <lane id="A_0" index="0" speed="15.00" length="100.00" shape="0,0 100,0"/>
  </edge>
  <edge id="B" from="n1" to="n2" priority="1">
    <lane id="B_0" index="0" speed="10.00" length="0.50" shape="100,0 100.5,0"/>
  </edge>
  <edge id="C" from="n2" to="n3" priority="1">
    <lane id="C_0" index="0" speed="15.00" length="200.00" shape="100.5,0,0 300.5,0,4"/>
  </edge>
  <tlLogic id="T" type="static" programID="0" offset="0">
    <phase duration="30" state="G"/>
    <phase duration="30" state="r"/>
  </tlLogic>
  <junction id="n1" type="traffic_light" x="100" y="0"/>
  <connection from="A" to="B" fromLane="0" toLane="0" tl="T" linkIndex="0" dir="s" state="O"/>
  <connection from="B" to="C" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
"#;
    let mut fcd = String::from("<fcd-export>\n");
    // 10 m/s from pos 5 on A; 0.1 s steps; the records on B are dropped
    let mut d: f64 = 5.0;
    let mut t = 0.0;
    let mut expected = Vec::new();
    while d < 250.0 {
        let (lane, pos) = if d <= 100.0 {
            ("A_0", d)
        } else if d <= 100.5 {
            ("B_0", d - 100.0)
        } else {
            ("C_0", d - 100.5)
        };
        fcd.push_str(&format!("  <timestep time=\"{:.2}\">\n", 10.0 + t));
        fcd.push_str(&format!(
            "    <vehicle id=\"v\" lane=\"{lane}\" pos=\"{pos:.4}\" speed=\"10.0000\"/>\n"
        ));
        fcd.push_str(
            "    <vehicle id=\"other\" lane=\"A_0\" pos=\"1.0\" speed=\"0\"/>\n  </timestep>\n",
        );
        assert_ne!(lane, "B_0", "the test wants the short lane skipped");
        expected.push(d);
        d += 1.0;
        t += 0.1;
    }
    fcd.push_str("</fcd-export>\n");
    let tls = "<tlsStates>\n  <tlsState time=\"0.00\" id=\"T\" programID=\"0\" phase=\"0\" state=\"G\"/>\n  <tlsState time=\"30.00\" id=\"T\" programID=\"0\" phase=\"1\" state=\"r\"/>\n</tlsStates>\n";
    let n = write(dir.path(), "x.net.xml", net);
    let f = write(dir.path(), "x.fcd.xml", &fcd);
    let l = write(dir.path(), "x.tls.xml", tls);
    let sc = sumo::import(&n, &f, &l, "v", &opts()).unwrap();
    assert_eq!(sc.lead.len(), expected.len());
    for (s, e) in sc.lead.iter().zip(&expected) {
        assert!((s.d - e).abs() < 1e-6, "t = {}: {} vs {e}", s.t, s.d);
    }
    assert_eq!(sc.signals.len(), 1);
    assert_eq!(sc.signals[0].id, "T:0");
    assert!((sc.signals[0].stop_line_m - 100.0).abs() < 1e-9);
    // trip starts at SUMO time 10 s: green until scenario time 20 s, then red
    assert_eq!(sc.metadata.time_offset_s, Some(10.0));
    assert_eq!(
        sc.signals[0].state_at(19.9),
        ecodrive::scenario::SignalState::Green
    );
    assert_eq!(
        sc.signals[0].state_at(20.0),
        ecodrive::scenario::SignalState::Red
    );
    // speed limit follows the lanes, grade from the 3-D shape of C (4 m over 200 m)
    assert_eq!(sc.speed_limit_at(50.0), 15.0);
    assert_eq!(sc.speed_limit_at(100.2), 10.0);
    assert!(
        (sc.grade_at(150.0) - (4.0f64).atan2(200.0)).abs() < 1e-4,
        "{}",
        sc.grade_at(150.0)
    );
    assert_eq!(sc.grade_at(50.0), 0.0);

    // a <stopOffset> moves the stop line upstream (not for an excepted class)
    let lane_a = r#"<lane id="A_0" index="0" speed="15.00" length="100.00" shape="0,0 100,0"/>"#;
    assert!(net.contains(lane_a));
    for (inner, stop) in [
        (r#"<stopOffset value="2.5"/>"#, 97.5),
        (r#"<stopOffset value="2.5" vClasses="bicycle"/>"#, 100.0),
        (r#"<stopOffset value="2.5" exceptions="passenger"/>"#, 100.0),
    ] {
        let with = net.replace(lane_a, &lane_a.replace("/>", &format!(">{inner}</lane>")));
        let n2 = write(dir.path(), "y.net.xml", &with);
        let sc2 = sumo::import(&n2, &f, &l, "v", &opts()).unwrap();
        assert!(
            (sc2.signals[0].stop_line_m - stop).abs() < 1e-9,
            "{inner}: {}",
            sc2.signals[0].stop_line_m
        );
        assert_eq!(sc2.lead, sc.lead);
    }
}

/// Streaming benchmark: the fixture's FCD padded with 880 background
/// vehicles per step to ≈ 600 MB; the import must stay fast and not load
/// the file. Ignored by default (writes 600 MB to a temp dir); run with
/// `cargo test --release --test scenario_sumo -- --ignored --nocapture`
/// (figures in docs/BENCHMARKS.md).
#[test]
#[ignore]
fn large_fcd_streams_in_seconds() {
    let text = fcd_text();
    let start = text.find("<fcd-export").unwrap();
    let body_start = start + text[start..].find('>').unwrap() + 1;
    let bg: String = (0..880)
        .map(|i| format!("        <vehicle id=\"bg{i}\" speed=\"12.3456\" pos=\"123.4567\" lane=\"W_J1_0\" acceleration=\"0.1234\"/>\n"))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("big.fcd.xml");
    {
        let mut w = std::io::BufWriter::new(std::fs::File::create(&p).unwrap());
        w.write_all(&text.as_bytes()[..body_start]).unwrap();
        w.write_all(b"\n").unwrap();
        for chunk in text[body_start..].split("<timestep ").skip(1) {
            // chunk = `time="…">…</timestep>` or `time="…"/>`
            let close = chunk.find('>').unwrap();
            let head = &chunk[..close].trim_end_matches('/');
            let inner = if chunk[..=close].ends_with("/>") {
                ""
            } else {
                chunk[close + 1..].split("</timestep>").next().unwrap()
            };
            write!(w, "    <timestep {head}>\n{bg}{inner}    </timestep>\n").unwrap();
        }
        w.write_all(b"</fcd-export>\n").unwrap();
    }
    let size = std::fs::metadata(&p).unwrap().len();
    let t = std::time::Instant::now();
    let sc = sumo::import(
        &fx("mini.net.xml"),
        &p,
        &fx("mini.tls.xml"),
        "lead00",
        &opts(),
    )
    .unwrap();
    let secs = t.elapsed().as_secs_f64();
    eprintln!(
        "{:.0} MB FCD imported in {secs:.2} s ({:.0} MB/s)",
        size as f64 / 1e6,
        size as f64 / 1e6 / secs
    );
    assert_eq!(sc.lead, import("lead00").unwrap().lead);
    assert!(size > 400_000_000, "{size}");
    assert!(secs < 20.0, "{secs} s");
}

// ---- the road ahead of a vehicle (`Network::ahead`, used by `cosim`) ----

/// The co-simulation's small network (tools/cosim/make_test_net.py).
fn small_net() -> sumo::Network {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/cosim/small.net.xml");
    sumo::Network::read(&p).unwrap()
}

/// (speed m/s, length m, shape points (x, y, z)) of a lane, read from the
/// network's text independently of the importer.
fn lane_attrs(id: &str) -> (f64, f64, Vec<[f64; 3]>) {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/cosim/small.net.xml");
    let text = std::fs::read_to_string(p).unwrap();
    let at = text.find(&format!("<lane id=\"{id}\"")).unwrap();
    let el = &text[at..at + text[at..].find("/>").unwrap()];
    let get = |k: &str| {
        let i = el.find(&format!(" {k}=\"")).unwrap() + k.len() + 3;
        el[i..i + el[i..].find('"').unwrap()].to_string()
    };
    let pts = get("shape")
        .split_whitespace()
        .map(|p| {
            let c: Vec<f64> = p.split(',').map(|x| x.parse().unwrap()).collect();
            [c[0], c[1], c.get(2).copied().unwrap_or(0.0)]
        })
        .collect();
    (
        get("speed").parse().unwrap(),
        get("length").parse().unwrap(),
        pts,
    )
}

#[test]
fn the_road_ahead_of_a_right_turn_has_the_junctions_lower_speed_where_the_car_reaches_it() {
    let net = small_net();
    let (v_in, l_in, _) = lane_attrs("W_J1_0");
    let (v_turn, l_turn, _) = lane_attrs(":J1_4_0");
    let (v_out, l_out, _) = lane_attrs("J1_S1_0");
    assert!(v_turn < v_in && v_turn < v_out);
    let a = net
        .ahead("W_J1_0", 100.0, &["J1_S1".into()], 5000.0)
        .unwrap();
    let rest = l_in - 100.0;
    let want = [(0.0, v_in), (rest, v_turn), (rest + l_turn, v_out)];
    assert_eq!(a.speed_mps.len(), want.len(), "{:?}", a.speed_mps);
    for (got, want) in a.speed_mps.iter().zip(want) {
        assert!(
            (got.0 - want.0).abs() < 1e-9 && got.1 == want.1,
            "{got:?} vs {want:?}"
        );
    }
    assert!((a.covered_m - (rest + l_turn + l_out)).abs() < 1e-9);
    // From the left lane the car changes to the right one first: the
    // change covers no distance.
    let b = net
        .ahead("W_J1_1", 100.0, &["J1_S1".into()], 5000.0)
        .unwrap();
    assert!((b.covered_m - a.covered_m).abs() < 1e-9, "{b:?}");
}

#[test]
fn the_grade_ahead_climbs_what_the_lanes_shapes_climb() {
    let net = small_net();
    let a = net.ahead("W_J1_0", 0.0, &["J1_J2".into()], 5000.0).unwrap();
    let (_, l_in, p_in) = lane_attrs("W_J1_0");
    let (_, l_x, _) = lane_attrs(":J1_5_0");
    let (_, l_out, p_out) = lane_attrs("J1_J2_0");
    assert!((a.covered_m - (l_in + l_x + l_out)).abs() < 1e-9);
    // Σ sin(grade)·length over the pieces is the climb from the first
    // shape point to the last (lane lengths are 3-D lengths here).
    let mut climb = 0.0;
    for (i, &(from, g)) in a.grade_rad.iter().enumerate() {
        let to = a.grade_rad.get(i + 1).map_or(a.covered_m, |p| p.0);
        assert!(to >= from);
        climb += (to - from) * g.sin();
    }
    let dz = p_out.last().unwrap()[2] - p_in[0][2];
    assert!(dz.abs() > 1.0, "the fixture has a crest: {dz}");
    assert!(
        (climb - dz).abs() < 0.02 * dz.abs(),
        "climb {climb} m, shapes {dz} m"
    );
    // the crest: uphill on the way in, downhill after it
    assert!(a.grade_rad[0].1 > 0.0 && a.grade_rad.last().unwrap().1 < 0.0);
}

#[test]
fn the_road_ahead_stops_where_the_route_cannot_be_followed() {
    let net = small_net();
    // J2_E is not reached from W_J1 through one junction.
    let a = net.ahead("W_J1_0", 0.0, &["J2_E".into()], 5000.0).unwrap();
    let (_, l_in, _) = lane_attrs("W_J1_0");
    assert!((a.covered_m - l_in).abs() < 1e-9);
    assert!(net.ahead("no_such_lane", 0.0, &[], 100.0).is_none());
    // a position past the lane's end is read as its end, a NaN as its start
    let end = net.ahead("W_J1_0", 1e9, &[], 100.0).unwrap();
    assert_eq!(end.covered_m, 0.0);
    let nan = net.ahead("W_J1_0", f64::NAN, &[], 100.0).unwrap();
    assert!((nan.covered_m - l_in).abs() < 1e-9);
}
