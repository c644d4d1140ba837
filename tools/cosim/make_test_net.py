#!/usr/bin/env python3
"""Generate the small co-simulation test network (tests/fixtures/cosim/).

A 1.2 km two-lane eastbound arterial W -> J1 -> J2 -> E with one-lane side
streets (both directions) at J1 and J2:

- J1 (x = 400 m): fixed-time signal (netconvert's static program);
- J2 (x = 800 m): actuated signal (SUMO builds its induction loops);
- a crest: J1 is 3 m above W and E (grades about +0.75 % / -0.4 %);
- 13.89 m/s on the arterial, 11.11 m/s on the side streets.

Run with the Python of the venv that holds eclipse-sumo==1.28.0 (it finds
netconvert next to it, or through SUMO_HOME):

    /tmp/sumo-venv/bin/python tools/cosim/make_test_net.py

The route files (one per test situation) are written too; the tests load
them with `--net`/`--routes`.
"""
import os
import shutil
import subprocess
import sys
import tempfile

OUT = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "fixtures", "cosim")


def netconvert() -> str:
    here = os.path.join(os.path.dirname(sys.executable), "netconvert")
    if os.path.exists(here):
        return here
    home = os.environ.get("SUMO_HOME")
    if home and os.path.exists(os.path.join(home, "bin", "netconvert")):
        return os.path.join(home, "bin", "netconvert")
    found = shutil.which("netconvert")
    if not found:
        sys.exit("netconvert not found: pip install eclipse-sumo==1.28.0 in a venv and run with its python")
    return found


NODES = """<nodes>
  <node id="W"  x="0"    y="0"    z="0"/>
  <node id="J1" x="400"  y="0"    z="3" type="traffic_light" tlType="static"/>
  <node id="J2" x="800"  y="0"    z="1.4" type="traffic_light" tlType="actuated"/>
  <node id="E"  x="1200" y="0"    z="0"/>
  <node id="S1" x="400"  y="-250" z="3"/>
  <node id="N1" x="400"  y="250"  z="3"/>
  <node id="S2" x="800"  y="-250" z="1.4"/>
  <node id="N2" x="800"  y="250"  z="1.4"/>
</nodes>
"""

EDGES = """<edges>
  <edge id="W_J1" from="W"  to="J1" numLanes="2" speed="13.89"/>
  <edge id="J1_J2" from="J1" to="J2" numLanes="2" speed="13.89"/>
  <edge id="J2_E" from="J2" to="E"  numLanes="2" speed="13.89"/>
  <edge id="S1_J1" from="S1" to="J1" numLanes="1" speed="11.11"/>
  <edge id="J1_S1" from="J1" to="S1" numLanes="1" speed="11.11"/>
  <edge id="N1_J1" from="N1" to="J1" numLanes="1" speed="11.11"/>
  <edge id="J1_N1" from="J1" to="N1" numLanes="1" speed="11.11"/>
  <edge id="S2_J2" from="S2" to="J2" numLanes="1" speed="11.11"/>
  <edge id="J2_S2" from="J2" to="S2" numLanes="1" speed="11.11"/>
  <edge id="N2_J2" from="N2" to="J2" numLanes="1" speed="11.11"/>
  <edge id="J2_N2" from="J2" to="N2" numLanes="1" speed="11.11"/>
</edges>
"""

# Right turns only from lane 0, left turns only from lane 1 of the arterial.
CONNECTIONS = """<connections>
  <connection from="W_J1" to="J1_J2" fromLane="0" toLane="0"/>
  <connection from="W_J1" to="J1_J2" fromLane="1" toLane="1"/>
  <connection from="W_J1" to="J1_S1" fromLane="0" toLane="0"/>
  <connection from="W_J1" to="J1_N1" fromLane="1" toLane="0"/>
  <connection from="J1_J2" to="J2_E" fromLane="0" toLane="0"/>
  <connection from="J1_J2" to="J2_E" fromLane="1" toLane="1"/>
  <connection from="J1_J2" to="J2_S2" fromLane="0" toLane="0"/>
  <connection from="J1_J2" to="J2_N2" fromLane="1" toLane="0"/>
</connections>
"""

VTYPES = """  <vType id="car" vClass="passenger" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="40"/>
  <vType id="fast" vClass="passenger" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="40" speedFactor="1.25"/>
  <vType id="side" vClass="passenger" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="40"/>
"""

ROUTES = """  <route id="through" edges="W_J1 J1_J2 J2_E"/>
  <route id="right1" edges="W_J1 J1_S1"/>
  <route id="right2" edges="W_J1 J1_J2 J2_S2"/>
  <route id="side1" edges="S1_J1 J1_N1"/>
  <route id="side2" edges="N2_J2 J2_S2"/>
  <route id="left1" edges="N1_J1 J1_J2 J2_E"/>
"""

# Cross traffic so that the actuated J2 extends and the fixed-time J1 matters.
SIDE_FLOWS = """  <flow id="sideN1" type="side" route="side1" begin="0" end="600" vehsPerHour="180" departSpeed="max"/>
  <flow id="sideN2" type="side" route="side2" begin="0" end="600" vehsPerHour="240" departSpeed="max"/>
"""

SCENARIOS = {
    # The ego alone on the arterial, arriving at J1 during its red.
    "red.rou.xml": """  <vehicle id="ego" type="car" route="through" depart="15" departLane="0" departSpeed="13"/>
""",
    # A lead just ahead of the ego turns right at J1 (its leader changes).
    "turn.rou.xml": """  <vehicle id="far" type="car" route="through" depart="45" departLane="0" departSpeed="13"/>
  <vehicle id="lead" type="car" route="right1" depart="60" departLane="0" departSpeed="12"/>
  <vehicle id="ego" type="car" route="through" depart="63" departLane="0" departSpeed="12"/>
""",
    # A car in the left lane that must turn right at J2 cuts in ahead of the ego.
    # (the cutter starts 25 m ahead in the left lane and moves right in
    # front of the ego to turn at J1)
    "cutin.rou.xml": """  <vehicle id="ego" type="car" route="through" depart="5" departLane="0" departPos="0" departSpeed="13"/>
  <vehicle id="cutter" type="car" route="right1" depart="5" departLane="1" departPos="25" departSpeed="13"/>
""",
    # The ego comes south from N1 and turns left (east) at J1 on its
    # permissive green (link 1, `g` in J1's phase 0, 0-42 s of 90) across a
    # stream of northbound through cars (link 3, `G`; 1800 veh/h, one
    # every 2 s: a car that is not held meets one).
    "left.rou.xml": """  <flow id="oncoming" type="side" route="side1" begin="0" end="60" vehsPerHour="1800" departSpeed="max"/>
  <vehicle id="ego" type="side" route="left1" depart="8" departSpeed="max"/>
""",
    # The ego drives north through J1 (link 3, `G`) while SUMO's left
    # turners from N1 (link 1, `g`) must yield to it.
    "leftfoe.rou.xml": """  <flow id="turning" type="side" route="left1" begin="0" end="60" vehsPerHour="900" departSpeed="max"/>
  <vehicle id="ego" type="side" route="side1" depart="8" departSpeed="max"/>
""",
    # Two controlled left turners from N1, 3 s apart, across the oncoming
    # stream of left.rou.xml: SUMO holds the first inside J1 while its
    # plan says go; the second must not follow that plan.
    "leftpair.rou.xml": """  <flow id="oncoming" type="side" route="side1" begin="0" end="60" vehsPerHour="1800" departSpeed="max"/>
  <vehicle id="ego" type="side" route="left1" depart="8" departSpeed="max"/>
  <vehicle id="ego2" type="side" route="left1" depart="11" departSpeed="max"/>
""",
    # Two cars side by side on W_J1, each needing the other's lane at J1:
    # `a` in the left lane turns right (lane 0 only), `b` in the right lane
    # turns left (lane 1 only).
    "swap.rou.xml": """  <route id="leftN1" edges="W_J1 J1_N1"/>
  <vehicle id="a" type="car" route="right1" depart="2" departLane="1" departPos="10" departSpeed="13"/>
  <vehicle id="b" type="car" route="leftN1" depart="2" departLane="0" departPos="5" departSpeed="13"/>
""",
    # Mixed traffic for the CLI and the penetration tests.
    "traffic.rou.xml": """  <flow id="main" type="car" route="through" begin="0" end="240" vehsPerHour="600" departLane="best" departSpeed="max"/>
  <flow id="turners" type="car" route="right1" begin="0" end="240" vehsPerHour="120" departLane="best" departSpeed="max"/>
""",
}


def main() -> None:
    os.makedirs(OUT, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name, text in (("n.nod.xml", NODES), ("e.edg.xml", EDGES), ("c.con.xml", CONNECTIONS)):
            with open(os.path.join(tmp, name), "w") as f:
                f.write(text)
        subprocess.run(
            [
                netconvert(),
                "--node-files", os.path.join(tmp, "n.nod.xml"),
                "--edge-files", os.path.join(tmp, "e.edg.xml"),
                "--connection-files", os.path.join(tmp, "c.con.xml"),
                "--tls.default-type", "static",
                "--no-turnarounds", "true",
                "--output-file", os.path.join(OUT, "small.net.xml"),
                "--no-warnings", "true",
            ],
            check=True,
        )
    for name, vehicles in SCENARIOS.items():
        with open(os.path.join(OUT, name), "w") as f:
            f.write("<routes>\n" + VTYPES + ROUTES + SIDE_FLOWS + vehicles + "</routes>\n")
    print("wrote", os.path.abspath(OUT))


if __name__ == "__main__":
    main()
