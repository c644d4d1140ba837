#!/usr/bin/env python3
"""Reproducible SUMO pipeline for ecodrive's shipped traffic scenarios.

A signalized arterial in the spirit of Shallowford Road (Chattanooga, TN):
4.75 km, 8 actuated intersections at uneven spacing (390-750 m), two lanes
per direction with 60 m left-turn pockets, 20 m/s speed limit, side streets
with cross traffic, rolling terrain (grades up to ~1.6 %).

Steps (each writes into --work, default ``out/sumo``):

  net        nodes/edges -> netconvert (actuated TLS) -> corridor.net.xml,
             plus our own actuated programs (cycles ~90-150 s) in tls.add.xml
  demand     seeded background flows + the explicit candidate lead vehicles
  simulate   sumo at 0.1 s, IDM car following; FCD of the candidates only
             (--device.fcd.explicit) and the signal switch log
             (SaveTLSSwitchStates)
  bundle     imports every candidate with ``ecodrive scenario import-sumo``,
             audits it with ``ecodrive scenario check``, keeps the passing
             ones, designates the four reference analogs by trip duration and
             writes data/scenarios/ (gzip'd JSON + manifest.toml) and the
             generated list src/scenario/builtin_list.rs
  fixtures   a tiny 2-intersection run for the Rust tests
             (tests/fixtures/sumo/)
  all        net, demand, simulate, bundle

Only the Python standard library and the pinned ``eclipse-sumo==1.28.0``
wheel are needed (see requirements.txt). Everything is deterministic for a
given --seed.
"""

from __future__ import annotations

import argparse
import gzip
import json
import os
import random
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SUMO_VERSION = "1.28.0"

# Corridor geometry: main-road x positions (m) and elevations (m) of the
# nodes from west (W) to east (E); J1..J8 are the signalized intersections.
MAIN_NODES = [
    ("W", 0.0, 0.0),
    ("J1", 450.0, 4.0),
    ("J2", 870.0, 10.0),
    ("J3", 1620.0, 8.0),
    ("J4", 2010.0, 14.0),
    ("J5", 2640.0, 6.0),
    ("J6", 3060.0, 2.0),
    ("J7", 3810.0, 9.0),
    ("J8", 4300.0, 12.0),
    ("E", 4750.0, 10.0),
]
SIDE_LEN = 400.0  # m, side street length each side
POCKET_LEN = 60.0  # m, left-turn pocket
MAIN_SPEED = 20.0  # m/s
SIDE_SPEED = 13.89  # m/s

# Actuated signal timing per intersection: (main through minDur, maxDur),
# (main left min, max), (side min, max). Yellow 4 s, all-red 2 s after each
# yellow. Cycle = sum of greens + 3*(4+2) = 18 s of clearance.
TIMING = {
    "J1": ((44, 72), (8, 14), (18, 38)),
    "J2": ((48, 76), (8, 16), (20, 40)),
    "J3": ((50, 76), (8, 16), (20, 38)),
    "J4": ((44, 70), (8, 14), (18, 36)),
    "J5": ((52, 78), (10, 16), (22, 38)),
    "J6": ((46, 72), (8, 14), (18, 38)),
    "J7": ((48, 74), (8, 16), (20, 40)),
    "J8": ((44, 72), (8, 14), (18, 38)),
}

# Program offsets (s) so the signals do not start in step.
OFFSETS = {"J1": 0, "J2": 37, "J3": 81, "J4": 12, "J5": 58, "J6": 95, "J7": 23, "J8": 66}

# Small fixture network for the Rust tests: 2 intersections, 1.3 km.
FIXTURE_NODES = [
    ("W", 0.0, 0.0),
    ("J1", 420.0, 3.0),
    ("J2", 900.0, 1.0),
    ("E", 1300.0, 2.0),
]


def sumo_bin(name: str) -> str:
    """Path of a SUMO executable from the pinned wheel (or $SUMO_HOME/bin)."""
    here = Path(sys.executable).parent / name
    if here.exists():
        return str(here)
    home = os.environ.get("SUMO_HOME")
    if home and (Path(home) / "bin" / name).exists():
        return str(Path(home) / "bin" / name)
    found = shutil.which(name)
    if found:
        return found
    sys.exit(f"{name} not found: pip install eclipse-sumo=={SUMO_VERSION}")


def check_sumo_version() -> str:
    out = subprocess.run([sumo_bin("sumo"), "--version"], capture_output=True, text=True).stdout
    first = out.splitlines()[0] if out else ""
    version = first.split()[-1] if first else "unknown"
    if version != SUMO_VERSION:
        print(f"warning: SUMO {version}, the pipeline is pinned to {SUMO_VERSION}", file=sys.stderr)
    return version


def run(cmd: list[str], cwd: Path) -> None:
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, cwd=cwd, check=True)


# ---------------------------------------------------------------- network


def write_plain_net(work: Path, nodes: list[tuple[str, float, float]]) -> list[str]:
    """Write nodes/edges XML; returns the signalized junction ids."""
    signals = [n for n, _, _ in nodes[1:-1]]
    nod = ET.Element("nodes")
    for nid, x, z in nodes:
        attrs = {"id": nid, "x": f"{x:.1f}", "y": "0.0", "z": f"{z:.1f}"}
        if nid in signals:
            attrs["type"] = "traffic_light"
            attrs["tlType"] = "actuated"
        ET.SubElement(nod, "node", attrs)
        if nid in signals:
            for side, y in (("N", SIDE_LEN), ("S", -SIDE_LEN)):
                ET.SubElement(nod, "node", {"id": f"{side}{nid[1:]}", "x": f"{x:.1f}", "y": f"{y:.1f}", "z": f"{z:.1f}"})
    edg = ET.Element("edges")

    def main_edge(a: str, b: str) -> None:
        e = ET.SubElement(edg, "edge", {"id": f"{a}_{b}", "from": a, "to": b, "numLanes": "2", "speed": f"{MAIN_SPEED}"})
        if b in signals:
            ET.SubElement(e, "split", {"pos": f"{-POCKET_LEN:.1f}", "lanes": "0 1 2"})

    ids = [n for n, _, _ in nodes]
    for a, b in zip(ids, ids[1:]):
        main_edge(a, b)
        main_edge(b, a)
    for j in signals:
        k = j[1:]
        for side in ("N", "S"):
            s = f"{side}{k}"
            ET.SubElement(edg, "edge", {"id": f"{s}_{j}", "from": s, "to": j, "numLanes": "1", "speed": f"{SIDE_SPEED}"})
            ET.SubElement(edg, "edge", {"id": f"{j}_{s}", "from": j, "to": s, "numLanes": "1", "speed": f"{SIDE_SPEED}"})
    ET.indent(nod)
    ET.indent(edg)
    ET.ElementTree(nod).write(work / "corridor.nod.xml", encoding="unicode")
    ET.ElementTree(edg).write(work / "corridor.edg.xml", encoding="unicode")
    return signals


def write_tls_programs(work: Path, signals: list[str]) -> None:
    """Replace netconvert's guessed actuated programs by our timing.

    netconvert's program for a 4-arm junction with pockets has three green
    phases (main through, main protected left, side) each followed by a
    yellow. We keep its state strings, set yellow to 4 s, insert a 2 s
    all-red after each yellow and set minDur/maxDur per intersection.
    """
    net = ET.parse(work / "corridor.net.xml").getroot()
    add = ET.Element("additional")
    for tl in net.iter("tlLogic"):
        tid = tl.get("id")
        timing = TIMING.get(tid, TIMING["J1"])
        greens = [p for p in tl.iter("phase") if "y" not in p.get("state")]
        if len(greens) != 3:
            sys.exit(f"unexpected program for {tid}: {len(greens)} green phases")
        offset = OFFSETS.get(tid, 0)
        logic = ET.SubElement(add, "tlLogic", {"id": tid, "type": "actuated", "programID": "ecodrive", "offset": str(offset)})
        ET.SubElement(logic, "param", {"key": "detector-gap", "value": "2.0"})
        ET.SubElement(logic, "param", {"key": "max-gap", "value": "3.0"})
        gi = 0
        for p in tl.iter("phase"):
            state = p.get("state")
            if "y" in state:
                ET.SubElement(logic, "phase", {"duration": "4", "state": state})
                allred = "".join("r" if c in "GgyrRsu" else c for c in state)
                ET.SubElement(logic, "phase", {"duration": "2", "state": allred})
            else:
                lo, hi = timing[gi]
                gi += 1
                ET.SubElement(logic, "phase", {"duration": str((lo + hi) // 2), "minDur": str(lo), "maxDur": str(hi), "state": state})
        # TLS switch log for this junction
    for tid in signals:
        ET.SubElement(add, "timedEvent", {"type": "SaveTLSSwitchStates", "source": tid, "dest": "tls.xml"})
    ET.indent(add)
    ET.ElementTree(add).write(work / "tls.add.xml", encoding="unicode")


def build_net(work: Path, nodes: list[tuple[str, float, float]]) -> list[str]:
    work.mkdir(parents=True, exist_ok=True)
    signals = write_plain_net(work, nodes)
    run(
        [
            sumo_bin("netconvert"),
            "-n", "corridor.nod.xml",
            "-e", "corridor.edg.xml",
            "-o", "corridor.net.xml",
            "--no-turnarounds", "true",
            "--tls.default-type", "actuated",
            "--junctions.corner-detail", "5",
            # A left turn from a 1-lane side street waits inside the junction
            # for the opposing through traffic. With netconvert's default
            # (1.8 m) that waiting point lies on the lane boundary, so the
            # waiting car's front corner overlaps the opposing lane and
            # every SUMO driver passing it collides (junction collision
            # check). 2.5 m moves the point 3.3 m back (docs/COSIM.md).
            "--internal-junctions.vehicle-width", "2.5",
            "--output.street-names", "false",
        ],
        work,
    )
    write_tls_programs(work, signals)
    return signals


# ---------------------------------------------------------------- demand

VTYPES = """
    <vType id="car" vClass="passenger" length="4.8" minGap="2.5" carFollowModel="EIDM"
           accel="2.0" decel="3.0" emergencyDecel="6.0" tau="1.0" delta="4" stepping="0.25" jerkmax="3.0"
           speedFactor="normc(0.97,0.05,0.85,1.0)" lcStrategic="1.0" lcCooperative="1.0"/>
    <vType id="lead" vClass="passenger" length="4.8" minGap="2.5" carFollowModel="EIDM"
           accel="2.0" decel="3.0" emergencyDecel="6.0" tau="1.0" delta="4" stepping="0.25" jerkmax="3.0"
           speedFactor="normc(0.97,0.04,0.88,1.0)" color="1,0,0"/>
"""


def write_demand(work: Path, signals: list[str], seed: int, end: float, n_leads: int,
                 main_vph: float, side_vph: float, turn_vph: float,
                 warm: float = 600.0, margin: float = 600.0) -> list[str]:
    """Background flows + explicit candidate leads; returns candidate ids."""
    rng = random.Random(seed)
    first, last = "W", "E"
    ids = [first] + signals + [last]
    west_in = f"{first}_{ids[1]}"
    east_out = f"{ids[-2]}_{last}"
    east_in = f"{last}_{ids[-2]}"
    west_out = f"{ids[1]}_{first}"
    lines = ["<routes>", VTYPES]
    flows = []

    def flow(fid: str, frm: str, to: str, vph: float) -> None:
        if vph <= 0:
            return
        flows.append(
            f'    <flow id="{fid}" type="car" begin="0" end="{end:.0f}" from="{frm}" to="{to}" '
            f'probability="{vph / 3600.0:.5f}" departLane="best" departSpeed="desired"/>'
        )

    flow("main_eb", west_in, east_out, main_vph)
    flow("main_wb", east_in, west_out, main_vph)
    for j in signals:
        k = j[1:]
        n_in, s_in, n_out, s_out = f"N{k}_{j}", f"S{k}_{j}", f"{j}_N{k}", f"{j}_S{k}"
        f = rng.uniform(0.8, 1.25)
        flow(f"x{k}_ns", n_in, s_out, side_vph * f)
        flow(f"x{k}_sn", s_in, n_out, side_vph * f)
        for src, tag in ((n_in, "n"), (s_in, "s")):
            flow(f"x{k}_{tag}e", src, east_out, turn_vph * f)
            flow(f"x{k}_{tag}w", src, west_out, turn_vph * f)
        for dst, tag in ((n_out, "n"), (s_out, "s")):
            flow(f"t{k}_e{tag}", west_in, dst, turn_vph * f)
            flow(f"t{k}_w{tag}", east_in, dst, turn_vph * f)
    lines += flows

    # Candidate leads: full corridor both ways plus partial trips that
    # enter or leave by a side street, spread over the simulated hour.
    cands = []
    span = end - warm - margin
    for i in range(n_leads):
        kind = i % 4
        if kind == 0:
            frm, to = west_in, east_out
        elif kind == 1:
            frm, to = east_in, west_out
        else:
            a, b = sorted(rng.sample(range(len(signals)), 2))
            ka, kb = signals[a][1:], signals[b][1:]
            if kind == 2:  # side street in, side street out, eastbound
                frm, to = f"{rng.choice('NS')}{ka}_{signals[a]}", f"{signals[b]}_{rng.choice('NS')}{kb}"
            else:  # main road in from the east, out by a side street
                frm, to = east_in, f"{signals[a]}_{rng.choice('NS')}{ka}"
        t = warm + span * i / max(1, n_leads - 1) + rng.uniform(-10, 10)
        cands.append((t, f"lead{i:02d}", frm, to))
    for t, vid, frm, to in sorted(cands):
        lines.append(
            f'    <trip id="{vid}" type="lead" depart="{t:.1f}" from="{frm}" to="{to}" '
            f'departLane="best" departSpeed="desired"/>'
        )
    lines.append("</routes>")
    # SUMO wants vehicles sorted by departure; flows are fine anywhere.
    (work / "corridor.rou.xml").write_text("\n".join(lines) + "\n")
    return [vid for _, vid, _, _ in sorted(cands)]


def simulate(work: Path, leads: list[str], seed: int, end: float) -> None:
    run(
        [
            sumo_bin("sumo"),
            "-n", "corridor.net.xml",
            "-r", "corridor.rou.xml",
            "-a", "tls.add.xml",
            "--begin", "0",
            "--end", f"{end:.0f}",
            "--step-length", "0.1",
            "--precision", "4",
            "--seed", str(seed),
            "--default.speeddev", "0.05",
            "--time-to-teleport", "-1",
            "--collision.action", "warn",
            "--device.fcd.explicit", ",".join(leads),
            "--fcd-output", "fcd.xml.gz",
            "--fcd-output.attributes", "id,lane,pos,speed,acceleration",
            "--tripinfo-output", "tripinfo.xml",
            "--device.tripinfo.explicit", ",".join(leads),
            "--no-step-log", "true",
            "--duration-log.statistics", "true",
        ],
        work,
    )


# ---------------------------------------------------------------- bundle

REFERENCE = [("101", 163.4), ("9799", 293.7), ("10196", 363.9), ("11084", 303.9)]


def ecodrive_bin() -> list[str]:
    """The ecodrive CLI: $ECODRIVE_BIN, else target/{release,debug}/ecodrive
    (built with cargo when neither exists)."""
    env = os.environ.get("ECODRIVE_BIN")
    if env:
        return [env]
    for prof in ("release", "debug"):
        exe = REPO / "target" / prof / "ecodrive"
        if exe.exists():
            return [str(exe)]
    run(["cargo", "build", "--bin", "ecodrive"], REPO)
    return [str(REPO / "target" / "debug" / "ecodrive")]


def describe(route: tuple[str, str]) -> str:
    """Human-readable route, e.g. 'eastbound W -> E (full corridor)'."""
    frm, to = route
    a, b = frm.split("_")[0], to.split("_")[-1]
    main = [n for n, _, _ in MAIN_NODES]

    def x(node: str) -> float:
        k = node.lstrip("NS")
        return dict((n, xx) for n, xx, _ in MAIN_NODES).get(node if node in main else f"J{k}", 0.0)

    direction = "eastbound" if x(b) > x(a) else "westbound"
    full = " (full corridor)" if {a, b} == {"W", "E"} else ""
    return f"{direction} {a} -> {b}{full}"


def bundle(work: Path, seed: int, generator: str) -> None:
    exe = ecodrive_bin()
    leads = json.loads((work / "leads.json").read_text())
    tmp = work / "imported"
    tmp.mkdir(exist_ok=True)
    routes = {t.get("id"): (t.get("from"), t.get("to"))
              for t in ET.parse(work / "corridor.rou.xml").getroot().iter("trip")}
    passed = []
    for vid in leads:
        out = tmp / f"{vid}.json"
        cmd = exe + [
            "scenario", "import-sumo",
            "--net", str(work / "corridor.net.xml"),
            "--fcd", str(work / "fcd.xml.gz"),
            "--tls", str(work / "tls.xml"),
            "--vehicle-id", vid,
            "--name", f"corridor-{vid}",
            "--length", "4.8",
            "--seed", str(seed),
            "--generator", generator,
            "--sumo-version", SUMO_VERSION,
            "--out", str(out),
        ]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            print(f"{vid}: import failed: {r.stderr.strip()}")
            continue
        chk = subprocess.run(exe + ["scenario", "check", str(out), "--json"], capture_output=True, text=True)
        rep = json.loads(chk.stdout)
        status = "pass" if rep["passed"] else "FAIL"
        print(f"{vid}: {status} {rep['duration_s']:.1f} s {rep['distance_m']:.0f} m "
              f"{rep['signals']} signals {rep['stops']} stops  a=[{rep['min_accel_mps2']:.2f},{rep['max_accel_mps2']:.2f}]"
              f" chatter={rep['chatter_events']} {'' if rep['passed'] else rep['failures']}")
        if rep["passed"]:
            passed.append((vid, rep))
    if len(passed) < 24:
        sys.exit(f"only {len(passed)} candidates pass the audit; need 24 (20 + 4 analogs)")

    # Reference analogs: closest trip duration, each vehicle used once,
    # preferring trips that stop at least once.
    analogs = {}
    used = set()
    for ref, dur in REFERENCE:
        best = min(
            (p for p in passed if p[0] not in used),
            key=lambda p: abs(p[1]["duration_s"] - dur) + (0 if p[1]["stops"] > 0 else 30),
        )
        analogs[best[0]] = (ref, dur)
        used.add(best[0])

    dest = REPO / "data" / "scenarios"
    if dest.exists():
        for f in dest.glob("*.json.gz"):
            f.unlink()
    dest.mkdir(parents=True, exist_ok=True)
    manifest = [
        "# ecodrive built-in scenarios (generated by tools/sumo/pipeline.py bundle; do not edit).",
        f"# SUMO {SUMO_VERSION}, seed {seed}. Reference analogs: closest trip duration to the",
        "# reference vehicles of docs/SPEC.md section 10.",
        "",
    ]
    entries = []
    for vid, rep in passed:
        sc = json.loads((tmp / f"{vid}.json").read_text())
        if vid in analogs:
            ref, dur = analogs[vid]
            name = f"analog-{ref}"
            sc["reference_analog"] = ref
            sc["description"] = (f"Reference-analog of vehicle {ref} ({dur} s in the reference): "
                                 f"SUMO vehicle {vid}, {describe(routes[vid])}")
        else:
            name = f"corridor-{vid}"
            sc["description"] = f"SUMO vehicle {vid}, {describe(routes[vid])}"
        sc["name"] = name
        raw = json.dumps(sc, separators=(",", ":")).encode()
        # Write the human-readable form through ecodrive itself (one row per line).
        plain = tmp / f"{name}.json"
        plain.write_bytes(raw)
        run(exe + ["scenario", "show", str(plain), "--export", str(plain)], REPO)
        with open(plain, "rb") as fi, gzip.GzipFile(dest / f"{name}.json.gz", "wb", mtime=0) as fo:
            fo.write(fi.read())
        entries.append((name, vid, rep, analogs.get(vid, (None, None))[0]))
    ref_order = [r for r, _ in REFERENCE]
    entries.sort(key=lambda e: (e[3] is None, ref_order.index(e[3]) if e[3] else 0, e[0]))
    for name, vid, rep, ref in entries:
        manifest += [
            "[[scenario]]",
            f'name = "{name}"',
            f'file = "{name}.json.gz"',
            f'sumo_vehicle = "{vid}"',
            f"duration_s = {rep['duration_s']:.1f}",
            f"distance_m = {rep['distance_m']:.1f}",
            f"signals = {rep['signals']}",
            f"stops = {rep['stops']}",
        ]
        if ref:
            manifest.append(f'reference_analog = "{ref}"')
        manifest.append("")
    (dest / "manifest.toml").write_text("\n".join(manifest))
    rs = [
        "// Generated by tools/sumo/pipeline.py bundle; do not edit.",
        "",
        "/// Built-in SUMO scenarios: (name, gzip'd scenario JSON).",
        "pub(crate) static BUILTIN_SUMO: &[(&str, &[u8])] = &[",
    ]
    for name, _, _, _ in entries:
        rs.append(f'    ("{name}", include_bytes!("../../data/scenarios/{name}.json.gz")),')
    rs.append("];")
    (REPO / "src" / "scenario" / "builtin_list.rs").write_text("\n".join(rs) + "\n")
    print(f"bundled {len(entries)} scenarios; analogs: " +
          ", ".join(f"{r[0]} <- {v}" for v, r in analogs.items()))


# ---------------------------------------------------------------- main


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("step", choices=["net", "demand", "simulate", "bundle", "fixtures", "all"])
    ap.add_argument("--work", type=Path, default=None,
                    help="work directory (default out/sumo, out/sumo-fixture for fixtures)")
    ap.add_argument("--dest", type=Path, default=REPO / "tests" / "fixtures" / "sumo",
                    help="where the fixtures step writes mini.*")
    ap.add_argument("--seed", type=int, default=20261213)
    ap.add_argument("--end", type=float, default=3600.0, help="simulation end, s")
    ap.add_argument("--leads", type=int, default=40, help="candidate lead vehicles")
    ap.add_argument("--main-vph", type=float, default=650.0)
    ap.add_argument("--side-vph", type=float, default=130.0)
    ap.add_argument("--turn-vph", type=float, default=30.0)
    a = ap.parse_args()
    generator = (f"python3 tools/sumo/pipeline.py all --seed {a.seed} --end {a.end:g} --leads {a.leads} "
                 f"--main-vph {a.main_vph:g} --side-vph {a.side_vph:g} --turn-vph {a.turn_vph:g}")
    check_sumo_version()
    if a.step == "fixtures":
        work = a.work or REPO / "out" / "sumo-fixture"
        signals = build_net(work, FIXTURE_NODES)
        leads = write_demand(work, signals, a.seed, 700.0, 4, 700.0, 150.0, 40.0, warm=150.0, margin=300.0)
        # fixture leads depart early so the run stays short
        simulate(work, leads, a.seed, 700.0)
        dest = a.dest
        dest.mkdir(parents=True, exist_ok=True)
        shutil.copy(work / "corridor.net.xml", dest / "mini.net.xml")
        shutil.copy(work / "fcd.xml.gz", dest / "mini.fcd.xml.gz")
        shutil.copy(work / "tls.xml", dest / "mini.tls.xml")
        (dest / "README.md").write_text(
            "# SUMO fixtures for the importer tests\n\n"
            f"Generated by `python3 tools/sumo/pipeline.py fixtures` (SUMO {SUMO_VERSION}, seed {a.seed}).\n"
            "A 1.3 km corridor with two actuated signals (J1, J2); candidate vehicles: "
            + ", ".join(leads) + ".\n"
        )
        return
    work = a.work or REPO / "out" / "sumo"
    if a.step in ("net", "all"):
        signals = build_net(work, MAIN_NODES)
        (work / "signals.json").write_text(json.dumps(signals))
    if a.step in ("demand", "all"):
        signals = json.loads((work / "signals.json").read_text())
        leads = write_demand(work, signals, a.seed, a.end, a.leads, a.main_vph, a.side_vph, a.turn_vph)
        (work / "leads.json").write_text(json.dumps(leads))
    if a.step in ("simulate", "all"):
        leads = json.loads((work / "leads.json").read_text())
        simulate(work, leads, a.seed, a.end)
    if a.step in ("bundle", "all"):
        bundle(work, a.seed, generator)


if __name__ == "__main__":
    main()
