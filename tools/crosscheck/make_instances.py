"""Generate the committed `ecodrive-ocp/1` instances (tooling only).

python3 tools/crosscheck/make_instances.py [--motors MOTORS.json] OUTDIR
Motors: the product's exported block if given, else a degree-5 least-squares
loss fit of data/motors (motorfit.py).
"""
import argparse, json, math, os
import numpy as np
from motorfit import default_motors

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def base(motors, n=150, dt=0.1):
    return {
        "format": "ecodrive-ocp/1",
        "horizon": {"n": n, "dt": dt},
        "vehicle": {"mass": 1780.0, "g": 9.81, "mu_r": 0.01, "k_w": 0.811, "ratio": 22.91, "v_eps": 0.1},
        "battery": {"u_oc": 384.0, "r_b": 0.228, "capacity_as": 540000.0, "p_aux": 0.0,
                    "p_min": -80000.0, "p_max": 140000.0},
        "motors": motors,
        "limits": {"a_min": -3.0, "a_max": 3.0, "f_brake_max": 15000.0, "torque_rate_max": 150.0,
                   "omega_max": 1400.0, "v_max": [20.0] * (n + 1)},
        "car_following": {"d_min": 1.0, "d_max": 80.0, "h_min": 0.5, "h_head": 2.5, "gap_hard_min": 0.5},
        "weights": {"w1": 10 ** 1.5, "w2": 1e-3, "w3": 10.0, "w4": 100.0, "w5": 1.0, "w6": 1.0},
        "initial": {"d": 0.0, "v": 12.0, "soc": 0.8, "t_front": 20.0, "t_rear": 25.0},
        "lead": {"d": [], "v": []},
        "grade": [0.0] * n,
        "position_upper": None,
        "position_lower": None,
        "options": {"same_sign_torques": True},
    }


def lead_from_accel(d0, v0, acc, n, dt):
    d, v = [d0], [v0]
    for k in range(n):
        a = acc(k * dt, v[-1])
        vn = max(0.0, v[-1] + dt * a)
        d.append(d[-1] + dt * 0.5 * (v[-1] + vn))
        v.append(vn)
    return d, v


def hold_torque(inst, v, grade=0.0, a=0.0):
    p = inst["vehicle"]
    f = p["mass"] * a + p["mass"] * p["g"] * math.sin(grade) + p["mu_r"] * p["mass"] * p["g"] * math.cos(grade) * math.tanh(v / p["v_eps"]) + 0.5 * p["k_w"] * v * v
    t = f / p["ratio"]
    return 0.5 * t, 0.5 * t


def scenarios(motors):
    n, dt = 150, 0.1
    out = {}

    def mk(name, v0, gap0, acc, lv0=None, t0=None, grade=None, pu=None, pl=None, n_=n, vmax=None, d0=0.0, soc=0.8, **over):
        inst = base(motors, n_, dt)
        lv0 = v0 if lv0 is None else lv0
        ld, lvv = lead_from_accel(d0 + gap0, lv0, acc, n_, dt)
        inst["lead"] = {"d": ld, "v": lvv}
        g = 0.0 if grade is None else grade
        inst["grade"] = [g if not callable(grade) else grade(k) for k in range(n_)] if grade is not None else [0.0] * n_
        if t0 is None:
            t0 = hold_torque(inst, v0, inst["grade"][0])
        inst["initial"] = {"d": d0, "v": v0, "soc": soc, "t_front": t0[0], "t_rear": t0[1]}
        if pu is not None:
            inst["position_upper"] = pu
        if pl is not None:
            inst["position_lower"] = pl
        if vmax is not None:
            inst["limits"]["v_max"] = vmax
        for k, v in over.items():
            sec, key = k.split("__")
            inst[sec][key] = v
        out[name] = inst

    const = lambda t, v: 0.0
    mk("cruise_12", 12.0, 30.0, const)
    mk("cruise_18_close", 18.0, 12.0, const)
    mk("cruise_far_gap", 14.0, 70.0, const, lv0=16.0)
    mk("cruise_slow_8", 8.0, 25.0, const, lv0=9.0)
    mk("lead_accelerates", 10.0, 25.0, lambda t, v: 1.2 if t < 6 else 0.0)
    mk("lead_brakes_hard", 15.0, 25.0, lambda t, v: -4.0 if 2 < t < 5.5 else 0.0)
    mk("lead_brakes_to_stop", 13.0, 20.0, lambda t, v: -2.5 if t > 1 else 0.0)
    mk("lead_stop_and_go", 10.0, 20.0, lambda t, v: -2.0 if t < 5 else (1.5 if t > 9 else 0.0))
    # approaching a red light: stop line 90 m ahead, red for the whole horizon; lead far away
    stop = 90.0
    mk("red_light_approach", 14.0, 200.0, const, lv0=14.0,
       pu=[stop if k * dt >= 0 else None for k in range(n + 1)])
    # red turns green at t = 9 s
    mk("red_then_green", 14.0, 200.0, const, pu=[stop - 20 if k * dt < 9 else None for k in range(n + 1)])
    # queued at red: lead stopped at the line 15 m ahead, ego rolling in at 6 m/s
    mk("queued_at_red", 6.0, 15.0, const, lv0=0.0, t0=(0.0, 0.0))
    mk("queued_stopped", 0.0, 2.0, const, lv0=0.0, t0=(0.0, 0.0))
    # leaving a stop: lead starts 1.5 s in at 1.5 m/s²
    mk("leaving_stop", 0.0, 2.5, lambda t, v: 1.5 if t > 1.5 and v < 13 else 0.0, lv0=0.0, t0=(0.0, 0.0))
    mk("leaving_stop_green", 0.0, 150.0, const, lv0=12.0, t0=(0.0, 0.0),
       pu=[5.0 if k * dt < 2.0 else None for k in range(n + 1)])
    mk("uphill_6pct", 12.0, 30.0, const, grade=math.atan(0.06))
    mk("downhill_5pct", 15.0, 30.0, const, grade=-math.atan(0.05))
    mk("rolling_grade", 13.0, 30.0, lambda t, v: 0.3 * math.sin(t), grade=lambda k: 0.04 * math.sin(k * dt / 3.0))
    mk("regen_initial_torques", 16.0, 20.0, lambda t, v: -1.0, t0=(-30.0, -40.0))
    mk("mixed_initial_torques", 12.0, 30.0, const, t0=(12.0, -6.0))
    mk("speed_limit_drop", 18.0, 60.0, const, lv0=18.0, vmax=[20.0 if k < 60 else 13.0 for k in range(n + 1)])
    mk("low_soc_high_speed", 19.0, 35.0, lambda t, v: 0.5 if t < 3 else -0.5, soc=0.15)
    mk("short_horizon_n50", 12.0, 25.0, lambda t, v: -1.0 if t < 2 else 0.0, n_=50)
    mk("long_horizon_n300", 12.0, 25.0, lambda t, v: -1.5 if 3 < t < 8 else (1.0 if 15 < t < 22 else 0.0), n_=300)
    mk("lead_cut_in_close", 14.0, 4.0, lambda t, v: -0.5, lv0=12.0)
    mk("no_hard_gap", 10.0, 3.0, const, lv0=8.0, car_following__gap_hard_min=None)
    # infeasible: red stop line 8 m ahead at 20 m/s
    mk("infeasible_red_too_close", 20.0, 200.0, const, pu=[8.0 for k in range(n + 1)])
    mk("infeasible_lead_overlap", 15.0, 1.0, lambda t, v: -6.0, lv0=10.0)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--motors")
    a = ap.parse_args()
    if a.motors:
        motors = json.load(open(a.motors))
        motors = motors.get("motors", motors)
    else:
        motors, _ = default_motors(ROOT)
    os.makedirs(a.outdir, exist_ok=True)
    for name, inst in scenarios(motors).items():
        with open(os.path.join(a.outdir, name + ".json"), "w") as f:
            json.dump(inst, f)
    print(len(scenarios(motors)), "instances")


if __name__ == "__main__":
    main()
