//! TraCI client against the real SUMO (no mock): handshake, steps, typed
//! getters, leaders, next signals, programs, set speed / speed mode, state
//! save/load, errors, batches, clean shutdown.

mod cosim_common;

use ecodrive::cosim::sumo::{LaunchOptions, Sumo};
use ecodrive::cosim::traci::{id, Batch, TraciError};
use ecodrive::cosim::SumoInputs;

fn start(routes: &str, seed: u64, dir: &std::path::Path) -> Option<Sumo> {
    let bin = cosim_common::sumo()?;
    let opts = LaunchOptions {
        binary: bin,
        inputs: SumoInputs::Files {
            net: cosim_common::fixture("small.net.xml"),
            routes: vec![cosim_common::fixture(routes)],
            additional: vec![],
        },
        seed,
        step_s: 0.1,
        save_rng: true,
        log_file: dir.join("sumo.log"),
        extra_additional: vec![],
        extra_args: vec![],
    };
    Some(Sumo::start(&opts).expect("SUMO starts"))
}

#[test]
fn protocol_against_real_sumo() {
    let dir = tempfile::tempdir().unwrap();
    let Some(mut s) = start("turn.rou.xml", 7, dir.path()) else {
        return;
    };
    assert_eq!(s.api, 22, "TraCI API of SUMO 1.28: {}", s.version);
    assert!(
        s.version.contains("1.28") || s.version.contains("1_28"),
        "{}",
        s.version
    );
    let c = &mut s.conn;
    assert_eq!(c.time().unwrap(), 0.0);
    // an empty batch (e.g. a step with no vehicle on the road) costs no
    // round trip and leaves the connection usable (SUMO answers a message
    // without commands with nothing: waiting for it would hang)
    c.set_timeout(Some(std::time::Duration::from_secs(5)))
        .unwrap();
    c.run(&Batch::new())
        .expect("an empty batch returns at once");
    assert_eq!(c.time().unwrap(), 0.0);
    // step to 64 s: lead (60 s), ego (63 s) and far (45 s) are on the road
    c.step(64.0).unwrap();
    assert!((c.time().unwrap() - 64.0).abs() < 1e-9);
    c.step(0.0).unwrap();
    assert!((c.time().unwrap() - 64.1).abs() < 1e-9, "one 0.1 s step");
    let ids = c.get_string_list(id::GET_VEHICLE, id::ID_LIST, "").unwrap();
    for v in ["lead", "ego", "far"] {
        assert!(ids.contains(&v.to_string()), "{v} in {ids:?}");
    }
    // typed getters
    let v = c.get_f64(id::GET_VEHICLE, id::VAR_SPEED, "ego").unwrap();
    assert!(v > 5.0 && v < 15.0, "speed {v}");
    assert_eq!(
        c.get_string(id::GET_VEHICLE, id::VAR_ROAD_ID, "ego")
            .unwrap(),
        "W_J1"
    );
    assert_eq!(
        c.get_string(id::GET_VEHICLE, id::VAR_TYPE, "ego").unwrap(),
        "car"
    );
    let edges = c
        .get_string_list(id::GET_VEHICLE, id::VAR_EDGES, "lead")
        .unwrap();
    assert_eq!(edges, vec!["W_J1".to_string(), "J1_S1".to_string()]);
    let pos_ego = c
        .get_f64(id::GET_VEHICLE, id::VAR_LANEPOSITION, "ego")
        .unwrap();
    let pos_lead = c
        .get_f64(id::GET_VEHICLE, id::VAR_LANEPOSITION, "lead")
        .unwrap();
    // leader: the lead, at (pos_lead − length) − pos_ego − minGap
    let (l, dist) = c.leader("ego", 300.0).unwrap().expect("a leader");
    assert_eq!(l, "lead");
    assert!(
        (dist - (pos_lead - 5.0 - pos_ego - 2.5)).abs() < 1e-6,
        "dist {dist}"
    );
    // next TLS: J1 ahead at the end of W_J1 (400 m lane minus junction)
    let tls = c.next_tls("ego").unwrap();
    assert_eq!(tls[0].tls_id, "J1");
    let lane_len = c.get_f64(id::GET_LANE, id::VAR_LENGTH, "W_J1_0").unwrap();
    assert!((tls[0].distance_m - (lane_len - pos_ego)).abs() < 1e-6);
    let state = c
        .get_string(id::GET_TL, id::TL_RED_YELLOW_GREEN_STATE, "J1")
        .unwrap();
    assert_eq!(state.chars().nth(tls[0].link_index), Some(tls[0].state));
    assert_eq!(tls.len(), 2, "J1 and J2 on the through route: {tls:?}");
    // programs: J1 static with 4 phases, J2 actuated
    let p1 = c.tls_programs("J1").unwrap();
    assert_eq!(p1.len(), 1);
    assert_eq!(p1[0].kind, 0);
    assert_eq!(p1[0].phases.len(), 4);
    assert_eq!(p1[0].phases[0].duration_s, 42.0);
    assert_eq!(p1[0].phases[0].state, "GgGGrrrr");
    let p2 = c.tls_programs("J2").unwrap();
    assert_eq!(p2[0].kind, 3, "actuated");
    assert_eq!(p2[0].phases[0].max_dur_s, 50.0);
    let next = c.get_f64(id::GET_TL, id::TL_NEXT_SWITCH, "J1").unwrap();
    assert!(next > 64.0 && next <= 64.1 + 45.0, "next switch {next}");
    // a lane's shape and speed
    let shape = c.lane_shape("W_J1_0").unwrap();
    assert!(shape.len() >= 2);
    assert_eq!(
        c.get_f64(id::GET_LANE, id::VAR_MAXSPEED, "W_J1_0").unwrap(),
        13.89
    );
    // set speed with speed mode 0: followed exactly (Euler: x += v·dt)
    c.set_speed_mode("ego", 0).unwrap();
    c.set_speed("ego", 3.0).unwrap();
    let odo0 = c.get_f64(id::GET_VEHICLE, id::VAR_DISTANCE, "ego").unwrap();
    c.step(0.0).unwrap();
    assert_eq!(
        c.get_f64(id::GET_VEHICLE, id::VAR_SPEED, "ego").unwrap(),
        3.0
    );
    let odo1 = c.get_f64(id::GET_VEHICLE, id::VAR_DISTANCE, "ego").unwrap();
    assert!((odo1 - odo0 - 0.3).abs() < 1e-9, "moved {}", odo1 - odo0);
    // state save/load restores time and positions
    let path = dir.path().join("state.xml").display().to_string();
    c.save_state(&path).unwrap();
    let t_save = c.time().unwrap();
    let x_save = c
        .get_f64(id::GET_VEHICLE, id::VAR_LANEPOSITION, "far")
        .unwrap();
    c.step(t_save + 5.0).unwrap();
    assert!(
        c.get_f64(id::GET_VEHICLE, id::VAR_LANEPOSITION, "far")
            .unwrap()
            != x_save
    );
    c.load_state(&path).unwrap();
    assert!((c.time().unwrap() - t_save).abs() < 1e-9);
    assert!(
        (c.get_f64(id::GET_VEHICLE, id::VAR_LANEPOSITION, "far")
            .unwrap()
            - x_save)
            .abs()
            < 1e-6
    );
    // a batch: one round trip, answers in order
    let rt = c.round_trips;
    let mut b = Batch::new();
    b.get(id::GET_SIM, id::VAR_TIME, "", None);
    b.get(id::GET_VEHICLE, id::VAR_SPEED, "far", None);
    b.get(id::GET_VEHICLE, id::VAR_ROAD_ID, "far", None);
    let a = c.run(&b).unwrap();
    assert_eq!(c.round_trips, rt + 1);
    assert!((a.f64(0).unwrap() - t_save).abs() < 1e-9);
    assert!(a.f64(1).unwrap() >= 0.0);
    assert!(
        a.string(2).unwrap().starts_with('J')
            || a.string(2).unwrap().starts_with(':')
            || a.string(2).unwrap().starts_with('W')
    );
    assert!(a.string(1).is_err(), "a double is not a string");
    // SUMO's refusal is an error naming the object
    match c.get_f64(id::GET_VEHICLE, id::VAR_SPEED, "nobody") {
        Err(TraciError::Refused {
            object, message, ..
        }) => {
            assert_eq!(object, "nobody");
            assert!(message.contains("nobody"), "{message}");
        }
        other => panic!("expected a refusal, got {other:?}"),
    }
    // the connection still works after a refusal
    assert!(c.time().is_ok());
    s.shutdown().unwrap();
}

/// The junction queries of the right-of-way rules (`cosim::yielding`):
/// a light's controlled links, a lane's links, an internal lane's foes,
/// the vehicles on a lane and a vehicle's junction foes, decoded from the
/// real SUMO on J1 of the small network (link 1 the left turn from N1,
/// which waits at an internal stop point on `:J1_1_0` and crosses on
/// `:J1_8_0`; link 5 the through lane from the west).
#[test]
fn junction_queries_against_real_sumo() {
    use ecodrive::cosim::traci::{
        decode_controlled_links, decode_junction_foes, decode_lane_links, wire::Writer,
    };
    let dir = tempfile::tempdir().unwrap();
    let Some(mut s) = start("left.rou.xml", 7, dir.path()) else {
        return;
    };
    let c = &mut s.conn;
    let mut b = Batch::new();
    b.get(id::GET_TL, id::TL_CONTROLLED_LINKS, "J1", None);
    b.get(id::GET_LANE, id::LANE_LINKS, ":J1_1_0", None);
    let mut empty = Writer::default();
    empty.typed_string("");
    b.get(id::GET_LANE, id::VAR_FOES, ":J1_5_0", Some(&empty));
    let a = c.run(&b).unwrap();
    let links = decode_controlled_links(&mut a.value(0)).unwrap();
    assert_eq!(links.len(), 8, "J1 has 8 link indices: {links:?}");
    assert_eq!(links[1].len(), 1);
    assert_eq!(links[1][0].from_lane, "N1_J1_0");
    assert_eq!(links[1][0].to_lane, "J1_J2_1");
    assert_eq!(links[1][0].via_lane, ":J1_1_0");
    assert_eq!(links[5][0].via_lane, ":J1_5_0");
    // the left turn continues past its internal junction on `:J1_8_0`,
    // a minor link
    let after = decode_lane_links(&mut a.value(1)).unwrap();
    assert_eq!(after.len(), 1);
    assert_eq!(after[0].lane, "J1_J2_1");
    assert_eq!(after[0].via_lane, ":J1_8_0");
    assert_eq!(after[0].state, "m");
    // the through lane crosses the turn's second part, not its first
    let foes = a.string_list(2).unwrap();
    assert!(foes.iter().any(|l| l == ":J1_8_0"), "{foes:?}");
    assert!(
        !foes.iter().any(|l| l == ":J1_1_0" || l == ":J1_5_0"),
        "{foes:?}"
    );
    // at 33 s the ego waits on `:J1_1_0`; the vehicles on that lane
    c.step(33.0).unwrap();
    let on = c
        .get_string_list(id::GET_LANE, id::LAST_STEP_VEHICLE_ID_LIST, ":J1_1_0")
        .unwrap();
    assert_eq!(on, vec!["ego".to_string()]);
    // its junction foes ahead: the side street's cars at J2, whose links
    // have the right of way over the ego's through link there
    let jf = c.junction_foes("ego", 400.0).unwrap();
    let f = jf
        .iter()
        .find(|f| f.foe_id.starts_with("sideN2."))
        .unwrap_or_else(|| panic!("a side-street foe at J2: {jf:?}"));
    assert!(
        f.ego_lane.starts_with(":J2_") && f.foe_lane.starts_with(":J2_"),
        "{f:?}"
    );
    assert!(!f.ego_response && f.foe_response, "{f:?}");
    assert!(
        f.ego_exit_dist_m > f.ego_dist_m && f.ego_dist_m > 300.0,
        "{f:?}"
    );
    assert!(f.foe_exit_dist_m > f.foe_dist_m, "{f:?}");
    // the same value from a batch decodes alike
    let mut p = Writer::default();
    p.typed_f64(400.0);
    let mut b = Batch::new();
    b.get(id::GET_VEHICLE, id::VAR_FOES, "ego", Some(&p));
    let a = c.run(&b).unwrap();
    assert_eq!(decode_junction_foes(&mut a.value(0)).unwrap(), jf);
    s.shutdown().unwrap();
}

#[test]
fn missing_inputs_and_bad_networks_are_clear_errors() {
    let Some(bin) = cosim_common::sumo() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.net.xml");
    std::fs::write(&bad, "<net><edge id=").unwrap();
    let mk = |net: std::path::PathBuf| LaunchOptions {
        binary: bin.clone(),
        inputs: SumoInputs::Files {
            net,
            routes: vec![cosim_common::fixture("red.rou.xml")],
            additional: vec![],
        },
        seed: 1,
        step_s: 0.1,
        save_rng: false,
        log_file: dir.path().join("sumo.log"),
        extra_additional: vec![],
        extra_args: vec![],
    };
    let e = Sumo::start(&mk(dir.path().join("none.net.xml")))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("none.net.xml") && e.contains("no such file"),
        "{e}"
    );
    let e = Sumo::start(&mk(bad)).unwrap_err().to_string();
    assert!(e.contains("did not start") && e.contains("exited"), "{e}");
}

/// A configuration's own additional files and the co-simulation's extra
/// one (the controlled cars' vehicle type) are both loaded: the extra file
/// goes on the command line with the configuration's list, which it would
/// otherwise replace. A controlled car takes that type and keeps its own
/// length and class.
#[test]
fn extra_additional_files_join_the_configurations_own() {
    use ecodrive::cosim::yielding::{controlled_vtype_xml, ControlledType, CONTROLLED_VTYPE};
    let Some(bin) = cosim_common::sumo() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("own.add.xml"),
        r#"<additional><vType id="cfgtype" vClass="passenger" length="7.5"/></additional>"#,
    )
    .unwrap();
    let cfg = d.join("run.sumocfg");
    std::fs::write(
        &cfg,
        format!(
            r#"<configuration><input><net-file value="{}"/><route-files value="{}"/><additional-files value="own.add.xml"/></input></configuration>"#,
            cosim_common::fixture("small.net.xml").display(),
            cosim_common::fixture("red.rou.xml").display()
        ),
    )
    .unwrap();
    let inputs = SumoInputs::Config(cfg);
    assert_eq!(
        inputs.additional_files().unwrap(),
        vec![d.join("own.add.xml")]
    );
    let extra = d.join("ctl.add.xml");
    std::fs::write(&extra, controlled_vtype_xml(0.5, 0.5)).unwrap();
    let opts = LaunchOptions {
        binary: bin,
        inputs,
        seed: 1,
        step_s: 0.1,
        save_rng: false,
        log_file: d.join("sumo.log"),
        extra_additional: vec![extra],
        extra_args: vec![],
    };
    let mut s = Sumo::start(&opts).expect("SUMO starts");
    let c = &mut s.conn;
    const GET_VEHICLETYPE: u8 = 0xa5;
    let types = c.get_string_list(GET_VEHICLETYPE, id::ID_LIST, "").unwrap();
    for t in ["cfgtype", CONTROLLED_VTYPE, "car"] {
        assert!(types.contains(&t.to_string()), "{t} in {types:?}");
    }
    // reaction time (tau, 0x48) and minimum gap of the controlled type
    assert_eq!(
        c.get_f64(GET_VEHICLETYPE, 0x48, CONTROLLED_VTYPE).unwrap(),
        0.5
    );
    assert_eq!(
        c.get_f64(GET_VEHICLETYPE, id::VAR_MINGAP, CONTROLLED_VTYPE)
            .unwrap(),
        0.5
    );
    // the ego (type `car`, 5 m) departs at 15 s and takes the type
    c.step(16.0).unwrap();
    let ty = ControlledType::new(5.0, "passenger", 9.0, -3.0, 3.0);
    let mut b = Batch::new();
    let mut w = ecodrive::cosim::traci::wire::Writer::default();
    w.typed_string(CONTROLLED_VTYPE);
    b.set(id::SET_VEHICLE, id::VAR_TYPE, "ego", &w);
    for (var, value) in ty.settings() {
        b.set(id::SET_VEHICLE, var, "ego", &value.writer());
    }
    c.run(&b).unwrap();
    c.step(0.0).unwrap();
    assert_eq!(
        c.get_f64(id::GET_VEHICLE, id::VAR_LENGTH, "ego").unwrap(),
        5.0
    );
    assert_eq!(
        c.get_f64(id::GET_VEHICLE, id::VAR_MINGAP, "ego").unwrap(),
        0.5
    );
    assert_eq!(
        c.get_f64(id::GET_VEHICLE, id::VAR_DECEL, "ego").unwrap(),
        3.0
    );
    assert_eq!(
        c.get_f64(id::GET_VEHICLE, id::VAR_ACCEL, "ego").unwrap(),
        ty.accel_mps2
    );
}

/// A `.sumocfg` without `<net-file>`: ecodrive's own check speaks before
/// either SUMO starts (SUMO's own message would be a failed handshake),
/// naming the file and the missing `<net-file value=…>`, for the pair of
/// runs the CLI starts and for a run alone.
#[test]
fn a_configuration_without_a_network_is_named_before_sumo_starts() {
    use ecodrive::cosim::{run, run_with_baseline, CosimOptions};
    let Some(bin) = cosim_common::sumo() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("nonet.sumocfg");
    std::fs::write(
        &cfg,
        format!(
            "<configuration>\n  <input>\n    <route-files value=\"{}\"/>\n  </input>\n</configuration>\n",
            cosim_common::fixture("red.rou.xml").display()
        ),
    )
    .unwrap();
    let car = ecodrive::Car::defaults().unwrap();
    let mut o = CosimOptions::new(
        bin,
        SumoInputs::Config(cfg.clone()),
        dir.path().join("work"),
    );
    o.ego = vec!["ego".into()];
    o.until_s = 5.0;
    let mut b = o.clone();
    b.control = false;
    let named = |e: String| {
        assert!(e.contains("nonet.sumocfg"), "names the file: {e}");
        assert!(e.contains("<net-file"), "names the missing element: {e}");
        assert!(!e.contains("handshake"), "not SUMO's failure: {e}");
    };
    let (base, res) = run_with_baseline(&car, &o, &b, &|_, _| {});
    named(base.unwrap_err().to_string());
    named(res.unwrap_err().to_string());
    named(run(&car, &b, &|_| {}).unwrap_err().to_string());
    named(run(&car, &o, &|_| {}).unwrap_err().to_string());
    assert!(
        !dir.path().join("work").join("sumo-baseline.log").exists(),
        "no SUMO was started"
    );
}

/// SUMO's lane-change state and neighbour queries, as `cosim::lanes` reads
/// them: two cars side by side on W_J1 that need each other's lanes at J1
/// (`swap.rou.xml`), both held at 13 m/s by TraCI as the co-simulation
/// holds controlled cars to their plans. Once `a` (left lane) wants its
/// strategic change to the right, SUMO reports it blocked by `b`, the
/// follower on the right lane, and lists `b` as the blocker, overlapping
/// (`b`'s front 5 m behind `a`'s, less its minimum gap of 2.5 m).
#[test]
fn lane_change_state_and_neighbors_against_real_sumo() {
    use ecodrive::cosim::lanes::{blocked_strategic, lca};
    use ecodrive::cosim::traci::{decode_lane_change_state, decode_neighbors, wire::Writer};
    let dir = tempfile::tempdir().unwrap();
    let Some(mut s) = start("swap.rou.xml", 7, dir.path()) else {
        return;
    };
    let c = &mut s.conn;
    c.step(2.1).unwrap();
    let mut v13 = Writer::default();
    v13.typed_f64(13.0);
    let mut b = Batch::new();
    b.set(id::SET_VEHICLE, id::VAR_SPEED, "a", &v13);
    b.set(id::SET_VEHICLE, id::VAR_SPEED, "b", &v13);
    c.run(&b).unwrap();
    let mut t = 2.2;
    let mut seen = None;
    while t < 30.0 && seen.is_none() {
        c.step(t).unwrap();
        t += 0.1;
        let mut right = Writer::default();
        right.typed_i32(-1);
        let mut b = Batch::new();
        b.get(id::GET_VEHICLE, id::CMD_CHANGELANE, "a", Some(&right));
        let a = c.run(&b).unwrap();
        let (model, traci) = decode_lane_change_state(&mut a.value(0)).unwrap();
        // no TraCI request: both states alike
        assert_eq!(model, traci);
        if model & lca::STRATEGIC != 0 {
            assert!(
                model & lca::RIGHT != 0,
                "a's strategic wish is to the right: {model:#x}"
            );
            seen = Some(blocked_strategic(false, model).expect("blocked by b beside it"));
        }
    }
    let bc = seen.expect("a wants its strategic change before J1");
    assert!(bc.by_follower && !bc.left, "{bc:?}");
    let mut m = Writer::default();
    m.typed_u8(bc.neighbor_mode(false));
    let mut b = Batch::new();
    b.get(id::GET_VEHICLE, id::VAR_NEIGHBORS, "a", Some(&m));
    let a = c.run(&b).unwrap();
    let nb = decode_neighbors(&mut a.value(0)).unwrap();
    assert_eq!(nb.len(), 1, "{nb:?}");
    assert_eq!(nb[0].0, "b");
    assert!((nb[0].1 + 2.5).abs() < 0.1, "{nb:?}");
    s.shutdown().unwrap();
}
