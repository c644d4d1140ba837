"""Drive a SUMO vehicle with the ecodrive MPC through TraCI (the Python side
of a live co-simulation).

SUMO simulates a two-intersection corridor (the importer's test network,
``tests/fixtures/sumo/mini.net.xml``, with fixed-time signal programs so that
the signal timing the car receives is exact). A connected lead vehicle
drives it under SUMO's own car-following model; the ego ``ego`` starts behind
it and is driven by :class:`ecodrive.Controller`: once per second the
controller gets the ego's measured state, the lead's predicted trajectory
(constant speed from its V2X state) and the signals' timing (SPaT, read from
the programs), and returns a plan whose speeds are commanded to SUMO step
by step (``traci.vehicle.setSpeed``). SUMO's own speed checks are off for
the ego, so the plan alone keeps it behind the lead and away from red lights.

    pip install eclipse-sumo==1.28.0 traci     # SUMO and TraCI from PyPI
    python python/examples/traci_controller.py [--gui] [--steps N]

Prints one line per controller update and a summary (minimum gap, signal
states at the stop lines, solve times).
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

import ecodrive

HERE = Path(__file__).resolve().parent
NET = HERE.parents[1] / "tests" / "fixtures" / "sumo" / "mini.net.xml"
ROUTE = "W_J1 W_J1.-60 J1_J2 J1_J2.-60 J2_E"  # eastbound through J1 and J2
DEPART_POS = 5.0  # front bumper at 5 m of the first lane: route position = 5 + odometer
LENGTH = 4.8

# Fixed-time programs with the net's own phase states: main road green 30 s,
# yellow 4 s, side phases 24 s (all red for the main road), cycle 62 s.
PROGRAMS = """<additional>
  <tlLogic id="{id}" type="static" programID="ecodrive-demo" offset="{offset}">
    <phase duration="30" state="rrrGGGrrrrGGGr"/>
    <phase duration="4"  state="rrryyyrrrryyyr"/>
    <phase duration="8"  state="rrrrrrGrrrrrrG"/>
    <phase duration="4"  state="rrrrrryrrrrrry"/>
    <phase duration="12" state="GGgrrrrGGgrrrr"/>
    <phase duration="4"  state="yyyrrrryyyrrrr"/>
  </tlLogic>
</additional>
"""

ROUTES = f"""<routes>
  <vType id="car" length="{LENGTH}" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="20"/>
  <route id="eastbound" edges="{ROUTE}"/>
  <vehicle id="lead" type="car" route="eastbound" depart="0" departPos="{DEPART_POS}" departSpeed="0"/>
  <vehicle id="ego" type="car" route="eastbound" depart="6" departPos="{DEPART_POS}" departSpeed="0"/>
</routes>
"""

STATE = {"G": "green", "g": "green", "o": "green", "O": "green", "y": "yellow", "Y": "yellow",
         "r": "red", "R": "red", "u": "red", "s": "red"}


def sumo_binary(gui: bool) -> str:
    name = "sumo-gui" if gui else "sumo"
    try:  # the eclipse-sumo wheel
        import sumo

        p = Path(sumo.SUMO_HOME) / "bin" / name
        if p.exists():
            return str(p)
    except ImportError:
        pass
    home = os.environ.get("SUMO_HOME")
    if home and (Path(home) / "bin" / name).exists():
        return str(Path(home) / "bin" / name)
    found = shutil.which(name)
    if not found:
        sys.exit(f"{name} not found: pip install eclipse-sumo==1.28.0 traci")
    return found


def spat(traci, tls: str, link: int, now: float, until: float) -> list[tuple[float, float, str]]:
    """The timeline of signal group `link` of `tls` from `now` to `until`
    (s, simulation time) from its running fixed-time program."""
    program = traci.trafficlight.getProgram(tls)
    logic = next(l for l in traci.trafficlight.getAllProgramLogics(tls) if l.programID == program)
    phases = logic.phases
    i = traci.trafficlight.getPhase(tls)
    t, end = now, traci.trafficlight.getNextSwitch(tls)
    out: list[tuple[float, float, str]] = []
    while t < until:
        state = STATE.get(phases[i].state[link], "red")
        if out and out[-1][2] == state:
            out[-1] = (out[-1][0], end, state)
        else:
            out.append((t, end, state))
        t = end
        i = (i + 1) % len(phases)
        end = t + phases[i].duration
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gui", action="store_true", help="run sumo-gui")
    ap.add_argument("--steps", type=int, default=3000, help="simulation steps of 0.1 s (default 3000)")
    args = ap.parse_args()
    import traci  # pip install traci

    car = ecodrive.Vehicle.defaults()
    n, dt = car.horizon_steps, car.dt_s
    every = round(car.get("controller.update_interval_s") / dt)
    controller = ecodrive.Controller(car, speed_limit=20.0)

    work = Path(tempfile.mkdtemp(prefix="ecodrive-traci-"))
    (work / "routes.rou.xml").write_text(ROUTES)
    (work / "tls.add.xml").write_text(
        PROGRAMS.format(id="J1", offset=0).replace("</additional>\n", "")
        + PROGRAMS.format(id="J2", offset=20).replace("<additional>\n", ""))
    traci.start([sumo_binary(args.gui), "-n", str(NET), "-r", str(work / "routes.rou.xml"),
                 "-a", str(work / "tls.add.xml"), "--step-length", str(dt), "--no-step-log", "true",
                 "--collision.action", "warn", "--time-to-teleport", "-1"])
    plan, k_plan = None, 0
    soc = car.get("simulation.soc0")
    soc0 = soc
    stop_lines: dict[str, float] = {}
    crossings: list[tuple[str, float, str]] = []
    min_gap, solve_ms, sources = np.inf, [], {}
    try:
        for step in range(args.steps):
            traci.simulationStep()
            now = traci.simulation.getTime()
            ids = traci.vehicle.getIDList()
            if "ego" not in ids:
                if step * dt > 10.0:
                    break  # the ego has arrived
                continue
            if plan is None:
                traci.vehicle.setSpeedMode("ego", 0)  # the plan alone decides
                traci.vehicle.setLaneChangeMode("ego", 0)
            d = DEPART_POS + traci.vehicle.getDistance("ego")
            v = traci.vehicle.getSpeed("ego")
            # stop lines ahead on the route axis, and the states when passed
            ahead = {f"{tls}:{link}": (d + dist, tls, link) for tls, link, dist, _ in traci.vehicle.getNextTLS("ego")}
            for sid, (pos, _, _) in ahead.items():
                stop_lines.setdefault(sid, pos)
            for sid, pos in stop_lines.items():
                if sid not in ahead and all(c[0] != sid for c in crossings):
                    tls, link = sid.split(":")
                    state = STATE.get(traci.trafficlight.getRedYellowGreenState(tls)[int(link)], "red")
                    crossings.append((sid, now, state))
            if "lead" in ids:
                d_lead = DEPART_POS + traci.vehicle.getDistance("lead")
                v_lead = traci.vehicle.getSpeed("lead")
                min_gap = min(min_gap, d_lead - LENGTH - d)
            else:  # the lead has left the network: a free road ahead
                d_lead, v_lead = d + 1000.0, 20.0
            k_plan += 1
            if plan is None or k_plan >= every:
                # V2X: the lead's constant-speed prediction and the SPaT ahead
                tk = dt * np.arange(n + 1)
                prediction = {"rear_m": d_lead - LENGTH + v_lead * tk, "v_mps": np.full(n + 1, v_lead)}
                signals = [
                    {"id": sid, "stop_line_m": pos,
                     "intervals": spat(traci, tls, link, now, now + n * dt + 60.0)}
                    for sid, (pos, tls, link) in sorted(ahead.items(), key=lambda kv: kv[1][0])
                ]
                if plan is not None and plan.soc.size:
                    soc = float(plan.soc[min(k_plan, plan.soc.size - 1)])
                plan = controller.update(now, {"d_m": d, "v_mps": v, "soc": soc}, prediction, signals)
                k_plan = 0
                solve_ms.append(1e3 * plan.solve_time_s)
                sources[plan.source] = sources.get(plan.source, 0) + 1
                print(f"t {now:6.1f} s  d {d:7.1f} m  v {v:5.2f} m/s  gap {d_lead - LENGTH - d:6.1f} m  "
                      f"{plan.source:13s} {plan.chosen:24s} {plan.iterations:3d} it  {solve_ms[-1]:6.2f} ms")
            # command the planned speed of the next step
            if plan.v_mps.size > k_plan + 1:
                v_cmd = float(plan.v_mps[k_plan + 1])
            else:  # a fallback plan (inputs only): the speed its inputs give
                tf, tr, fb = plan.input_at(now) or (plan.t_front_now, plan.t_rear_now, plan.brake_now)
                v_cmd = max(0.0, v + dt * ((tf + tr) * car.get("ratio_per_m") - fb) / car.mass_kg)
            traci.vehicle.setSpeed("ego", v_cmd)
    finally:
        traci.close()
        shutil.rmtree(work, ignore_errors=True)
    reds = [c for c in crossings if c[2] == "red"]
    print(f"\nminimum gap {min_gap:.2f} m; stop lines passed: "
          + ", ".join(f"{sid} at {t:.1f} s on {s}" for sid, t, s in crossings))
    print(f"updates {sum(sources.values())} ({', '.join(f'{k} {v}' for k, v in sources.items())}); "
          f"solve time median {np.median(solve_ms):.2f} ms, max {np.max(solve_ms):.2f} ms; "
          f"planned SOC {soc0:.4f} -> {soc:.4f}")
    ok = min_gap > 0 and not reds
    print("OK: no collision, no red-light crossing" if ok else "FAILED: collision or red-light crossing")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
