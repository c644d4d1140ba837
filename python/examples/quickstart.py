"""ecodrive from Python in one page: the car, a scenario, a closed-loop run,
one OCP solved, a drive-cycle baseline and a small sweep.

    python3 -m venv v && v/bin/pip install ./python
    v/bin/python python/examples/quickstart.py
"""

import ecodrive
from ecodrive import Scenario, Vehicle

# The default car (1780 kg, MC_AC75 x 0.75 front, MC_PM49 x 0.6 rear,
# 150 Ah / 384 V) and a heavier variant with a bigger rear motor.
car = Vehicle.defaults()
heavy = car.replace(mass_kg=2100, rear__torque_scale=0.8)
print(car)
print(heavy)

# A built-in SUMO scenario: the lead's trajectory, the signals, the route.
sc = Scenario.builtin("analog-101")
print(sc, "stop lines at", [round(s["stop_line_m"]) for s in sc.signals], "m")

# One closed-loop run, as `ecodrive run --scenario analog-101` does it.
for name, v in (("default", car), ("heavy", heavy)):
    res = ecodrive.simulate(v, sc)
    s = res.summary
    print(f"{name:8s} R_SOC {s['r_soc_pct']:5.1f} %  ego {s['ego_wh_per_km']:6.1f} Wh/km  "
          f"lead {s['lead_wh_per_km']:6.1f} Wh/km  collisions {s['collisions']}  "
          f"red crossings {s['red_crossings']}  solve mean {1e3 * s['solve_time_mean_s']:.2f} ms")
ts = res.timeseries  # dict of numpy arrays: the columns of timeseries.csv
print("time series columns:", ", ".join(list(ts)[:6]), "...;", len(ts["t_s"]), "steps")
try:
    df = res.to_pandas()
    print(df[["t_s", "ego_v_mps", "gap_m", "p_bat_w"]].describe().loc[["mean", "min", "max"]])
except ImportError:
    pass

# The OCP of one MPC update, exported from a run and solved on its own.
res = ecodrive.simulate(car, sc, export_ocp=[20])
update, label, instance = res.exported_ocp[0]
sol = ecodrive.solve_ocp(instance)
warm = ecodrive.solve_ocp(instance, warm_start=sol)
print(f"update {update} ({label}): {sol.status}, {sol.iterations} iterations cold, "
      f"{warm.iterations} warm, J = {sol.objective:.4f}, "
      f"speeds {sol.v.min():.1f}..{sol.v.max():.1f} m/s")

# Energy of a drive cycle with the 1:1 rule and the optimal split.
b = ecodrive.baseline("udds", car)
print(f"UDDS: 1:1 rule {b['rule']['wh_per_km']:.1f} Wh/km, optimal split "
      f"{b['optimal_split']['wh_per_km']:.1f} Wh/km ({b['optimal_split_saving_pct']:.2f} % less)")

# A small Monte Carlo sweep over prediction noise (a DataFrame with pandas).
table = ecodrive.sweep({"scenarios": ["analog-101"], "noise": [{}, {"sigma_mps2": 0.5}], "seeds": 2})
print(table[["scenario", "noise", "seed_index", "r_soc_pct", "collisions"]]
      if hasattr(table, "columns") else table["r_soc_pct"])
