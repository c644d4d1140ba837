"""Python overhead of ecodrive.Controller.update and ecodrive.solve_ocp
against the Rust call they wrap, measured in the same process and run.

For each call the wall time around the Python call (time.perf_counter) is
compared with the time the Rust side measured for its own work
(Plan.update_time_s: the library's Controller::update call, timed in the
binding around it; OcpSolution.solve_time_s: solve_instance). The
difference is what the binding adds: argument conversion, the GIL release
and reacquisition, building the Python result objects (and for solve_ocp
reading and validating the instance, which the CLI does too).

    python python/bench/overhead.py [--updates 150] [--repeats 5]

Prints medians (the machine is shared: medians, not means).
"""

import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np

import ecodrive

REPO = Path(__file__).resolve().parents[2]


def ideal_prediction(sc, t, n, dt):
    lead = sc.lead
    tt = t + dt * np.arange(n + 1)
    d = np.interp(tt, lead["t_s"], lead["d_m"])
    v = np.interp(tt, lead["t_s"], lead["v_mps"])
    past = tt > lead["t_s"][-1]
    d[past] = lead["d_m"][-1] + lead["v_mps"][-1] * (tt[past] - lead["t_s"][-1])
    return {"rear_m": d - sc.lead_length_m, "v_mps": v}


def controller_bench(updates, read_arrays):
    car = ecodrive.Vehicle.defaults()
    sc = ecodrive.Scenario.builtin("analog-11084")
    n, dt = car.horizon_steps, car.dt_s
    k = round(car.get("controller.update_interval_s") / dt)
    c = ecodrive.Controller(car, road=sc)
    ego = {"d_m": sc.lead["d_m"][0] - sc.lead_length_m - 40.0, "v_mps": sc.lead["v_mps"][0], "soc": 0.8}
    preds = [ideal_prediction(sc, i * k * dt, n, dt) for i in range(updates)]
    wall, rust = [], []
    for i in range(updates):
        t = i * k * dt
        t0 = time.perf_counter()
        plan = c.update(t, ego, preds[i])
        if read_arrays:
            arrays = (plan.t_front_nm, plan.t_rear_nm, plan.brake_n, plan.d_m, plan.v_mps, plan.soc)
        w = time.perf_counter() - t0
        if i > 0:  # warm updates only
            wall.append(w)
            rust.append(plan.update_time_s)
        ego = {"d_m": plan.d_m[k], "v_mps": plan.v_mps[k], "soc": plan.soc[k],
               "t_front_nm": plan.t_front_nm[k - 1], "t_rear_nm": plan.t_rear_nm[k - 1]}
    over = [w - r for w, r in zip(wall, rust)]
    return statistics.median(wall), statistics.median(rust), statistics.median(over)


def ocp_bench(repeats, as_dict):
    wall, rust = [], []
    for path in sorted((REPO / "data" / "ocp_instances").glob("*.json")):
        inst = json.loads(path.read_text()) if as_dict else path
        for _ in range(repeats):
            t0 = time.perf_counter()
            sol = ecodrive.solve_ocp(inst)
            wall.append(time.perf_counter() - t0)
            rust.append(sol.solve_time_s)
    over = [w - r for w, r in zip(wall, rust)]
    return statistics.median(wall), statistics.median(rust), statistics.median(over), \
        statistics.median([o / r for o, r in zip(over, rust)])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--updates", type=int, default=150)
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    for read in (False, True):
        w, r, o = controller_bench(a.updates, read)
        label = "update() + 6 plan arrays read" if read else "update()"
        print(f"Controller.{label:30s} warm median: Python call {1e6 * w:8.1f} µs, Rust Controller::update "
              f"{1e6 * r:8.1f} µs, overhead {1e6 * o:6.1f} µs ({100 * o / r:.2f} % of the update)")
    for as_dict in (False, True):
        w, r, o, rel = ocp_bench(a.repeats, as_dict)
        label = "dict" if as_dict else "path"
        print(f"solve_ocp(instance as {label:4s})             median: Python call {1e6 * w:8.1f} µs, "
              f"Rust solve {1e6 * r:8.1f} µs, overhead {1e6 * o:6.1f} µs "
              f"(median {100 * rel:.2f} % of the solve; includes reading and validating the instance)")


if __name__ == "__main__":
    main()
