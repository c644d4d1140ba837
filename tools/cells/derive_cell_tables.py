#!/usr/bin/env python3
"""Derive ecodrive's cell table (ecodrive-cell/1) from a PyBaMM parameter set.

Default: the LG M50(T) 21700 cell of O'Regan et al. 2022 (PyBaMM set
"ORegan2022"), which extends Chen et al. 2020 with the temperature dependence
of every transport and kinetic parameter and the electrodes' entropic
coefficients. For each (T, SOC) of the grid the isothermal Doyle-Fuller-Newman
model (PyBaMM `lithium_ion.DFN`) is run from rest at SOC and T:

- U_oc(SOC, T): the terminal voltage at rest (zero current);
- R_dis, R_chg: 10 s pulse resistances at 1C (5 A) discharge and charge,
  R = |U_oc - V(10 s)| / I; the Rint model uses their mean R;
- I_dis,max: the largest 10 s discharge current (bisection, capped at
  `--max-c-rate` C) keeping V >= the lower cut-off (2.5 V) over the pulse;
- I_chg,max: the largest 10 s charge current (same cap) keeping V <= the upper
  cut-off (4.2 V, the LG M50 datasheet's charge voltage) and the
  lithium-plating overpotential phi_s - phi_e at the negative electrode /
  separator interface >= 0 over the pulse (no plating).

Writes a TOML file (units in the key names). Run it with
`python3 tools/cells/derive_cell_tables.py --out data/cells/LG_M50_ORegan2022.toml`
in a virtual environment with `pip install pybamm` (see README.md).
"""

import argparse
import datetime
import sys

import numpy as np
import pybamm

SOC = [0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0]
TEMPS_C = [-20.0, -10.0, 0.0, 10.0, 25.0, 40.0, 45.0]
PULSE_S = 10.0
V_MIN = 2.5
V_MAX = 4.2


def layer_heat_capacity(p):
    """Heat capacity (J/K) and mass (kg) of the electrode stack of the set:
    sum over current collectors, electrodes and separator of
    density * specific heat * thickness * electrode area, at 25 C."""
    area = p["Electrode height [m]"] * p["Electrode width [m]"]
    t_ref = 298.15
    layers = [
        "Negative current collector",
        "Negative electrode",
        "Separator",
        "Positive electrode",
        "Positive current collector",
    ]
    c_tot, m_tot = 0.0, 0.0
    for name in layers:
        rho = p[f"{name} density [kg.m-3]"]
        cp = p[f"{name} specific heat capacity [J.kg-1.K-1]"]
        if callable(cp):
            cp = float(np.asarray(p.evaluate(cp(pybamm.Scalar(t_ref)))).squeeze())
        thick = p[f"{name} thickness [m]"]
        m = rho * thick * area
        m_tot += m
        c_tot += m * cp
    return c_tot, m_tot


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", default="ORegan2022", help="PyBaMM parameter set")
    ap.add_argument("--out", required=True, help="output TOML file")
    ap.add_argument("--max-c-rate", type=float, default=5.0)
    args = ap.parse_args()

    p = pybamm.ParameterValues(args.set)
    # SOC 0 and 1 are the rest states at V_MIN and V_MAX (the datasheet's
    # window), whatever cut-offs the parameter set states.
    p.update(
        {
            "Lower voltage cut-off [V]": V_MIN,
            "Upper voltage cut-off [V]": V_MAX,
            "Open-circuit voltage at 0% SOC [V]": V_MIN,
            "Open-circuit voltage at 100% SOC [V]": V_MAX,
        },
        check_already_exists=False,
    )
    heat_capacity, stack_mass = layer_heat_capacity(p)
    c_n_max = p["Maximum concentration in negative electrode [mol.m-3]"]
    c_p_max = p["Maximum concentration in positive electrode [mol.m-3]"]
    stoich = {s: pybamm.lithium_ion.get_initial_stoichiometries(s, p) for s in SOC}
    x0, x100 = float(stoich[0.0][0]), float(stoich[1.0][0])
    area = p["Electrode height [m]"] * p["Electrode width [m]"]
    q_n = (
        c_n_max
        * p["Negative electrode active material volume fraction"]
        * p["Negative electrode thickness [m]"]
        * area
        * 96485.33212
        / 3600.0
    )
    cap = q_n * (x100 - x0)
    print(f"capacity between {V_MIN} and {V_MAX} V: {cap:.4f} A.h", file=sys.stderr)
    p.update(
        {
            "Current function [A]": "[input]",
            "Ambient temperature [K]": "[input]",
            "Initial temperature [K]": "[input]",
            "Initial concentration in negative electrode [mol.m-3]": "[input]",
            "Initial concentration in positive electrode [mol.m-3]": "[input]",
            # the pulses are judged against V_MIN / V_MAX here, not stopped
            "Lower voltage cut-off [V]": 1.0,
            "Upper voltage cut-off [V]": 5.0,
        }
    )
    model = pybamm.lithium_ion.DFN()
    i_cap = args.max_c_rate * cap
    nt, ns = len(TEMPS_C), len(SOC)
    ocv = np.full((nt, ns), np.nan)
    r_dis = np.full((nt, ns), np.nan)
    r_chg = np.full((nt, ns), np.nan)
    i_dis = np.zeros((nt, ns))
    i_chg = np.zeros((nt, ns))
    failed = []

    sim = pybamm.Simulation(model, parameter_values=p, solver=pybamm.IDAKLUSolver())
    for j, soc in enumerate(SOC):
        c_n0 = float(stoich[soc][0]) * c_n_max
        c_p0 = float(stoich[soc][1]) * c_p_max

        def pulse(current, temp_k):
            """(V(10 s), min V, max V, min plating overpotential) or None."""
            try:
                sol = sim.solve(
                    [0.0, PULSE_S],
                    inputs={
                        "Initial concentration in negative electrode [mol.m-3]": c_n0,
                        "Initial concentration in positive electrode [mol.m-3]": c_p0,
                        "Current function [A]": current,
                        "Ambient temperature [K]": temp_k,
                        "Initial temperature [K]": temp_k,
                    },
                )
            except Exception:  # noqa: BLE001 - a failed solve is recorded
                return None
            if sol.t[-1] < PULSE_S - 1e-6:
                return None
            v = sol["Voltage [V]"].entries
            eta = sol[
                "Negative electrode surface potential difference at separator interface [V]"
            ].entries
            return v[-1], v.min(), v.max(), eta.min()

        def limit(ok):
            """Largest current in [0, i_cap] with ok(current), by bisection."""
            if ok(i_cap):
                return i_cap
            lo, hi = 0.0, i_cap
            for _ in range(9):
                mid = 0.5 * (lo + hi)
                if ok(mid):
                    lo = mid
                else:
                    hi = mid
            return lo

        for i, tc in enumerate(TEMPS_C):
            tk = tc + 273.15
            rest = pulse(0.0, tk)
            ocv[i, j] = rest[0]
            # A discharge pulse from SOC 0 or a charge pulse from SOC 1
            # leaves the voltage window at once: not run.
            d = pulse(cap, tk) if soc > 0.0 else None
            if d is not None and d[1] > 1.5:
                r_dis[i, j] = (ocv[i, j] - d[0]) / cap
            else:
                failed.append(f"discharge pulse at SOC {soc}, {tc} C")
            c = pulse(-cap, tk) if soc < 1.0 else None
            if c is not None and c[2] < 4.8:
                r_chg[i, j] = (c[0] - ocv[i, j]) / cap
            else:
                failed.append(f"charge pulse at SOC {soc}, {tc} C")

            def dis_ok(cur):
                r = pulse(cur, tk)
                return r is not None and r[1] >= V_MIN

            def chg_ok(cur):
                r = pulse(-cur, tk)
                return r is not None and r[2] <= V_MAX and r[3] >= 0.0

            i_dis[i, j] = limit(dis_ok) if ocv[i, j] > V_MIN else 0.0
            i_chg[i, j] = limit(chg_ok) if ocv[i, j] < V_MAX else 0.0
            print(
                f"T {tc:6.1f} C SOC {soc:4.2f}: U_oc {ocv[i, j]:.4f} V "
                f"R_dis {1e3 * r_dis[i, j]:7.2f} mOhm R_chg {1e3 * r_chg[i, j]:7.2f} mOhm "
                f"I_dis,max {i_dis[i, j]:5.2f} A I_chg,max {i_chg[i, j]:5.2f} A",
                file=sys.stderr,
                flush=True,
            )

    # A pulse that cannot be run (discharging an empty cell, charging a full
    # one) takes the resistance of the same pulse at the nearest SOC.
    filled = []
    for arr, label in ((r_dis, "R_dis"), (r_chg, "R_chg")):
        for i in range(nt):
            for j in range(ns):
                if np.isnan(arr[i, j]):
                    k = min(
                        (k for k in range(ns) if not np.isnan(arr[i, k])),
                        key=lambda k: abs(k - j),
                    )
                    arr[i, j] = arr[i, k]
                    filled.append(f"{label} at T {TEMPS_C[i]} C, SOC {SOC[j]} <- SOC {SOC[k]}")
    r = 0.5 * (r_dis + r_chg)

    def rows(a, fmt):
        return "[\n" + "".join(
            "  [" + ", ".join(fmt.format(x) for x in row) + "],\n" for row in a
        ) + "]"

    out = []
    out.append("# ecodrive-cell/1: one lithium-ion cell, tables over (temperature, SOC).")
    out.append(f"# Generated by tools/cells/derive_cell_tables.py --set {args.set}")
    out.append(
        f"# on {datetime.date.today().isoformat()} with PyBaMM {pybamm.__version__}; "
        "see data/cells/PROVENANCE.md. Do not edit by hand."
    )
    out.append('format = "ecodrive-cell/1"')
    out.append(f'name = "LG M50 21700 (PyBaMM {args.set}, DFN pulse tests)"')
    out.append(f'source = "PyBaMM {pybamm.__version__} parameter set {args.set}"')
    out.append(f"capacity_ah = {cap:.5f}")
    out.append(f"voltage_min_v = {V_MIN}")
    out.append(f"voltage_max_v = {V_MAX}")
    out.append(f"pulse_s = {PULSE_S}")
    out.append(f"pulse_current_a = {cap:.5f}")
    out.append(f"current_cap_a = {i_cap:.5f}")
    out.append(f"# electrode-stack heat capacity and mass (density x cp x thickness x area, 25 C)")
    out.append(f"heat_capacity_j_per_k = {heat_capacity:.4f}")
    out.append(f"stack_mass_kg = {stack_mass:.5f}")
    out.append("# axes: rows are temperatures, columns are SOC breakpoints")
    out.append("temperature_c = [" + ", ".join(f"{t:.1f}" for t in TEMPS_C) + "]")
    out.append("soc = [" + ", ".join(f"{s:.2f}" for s in SOC) + "]")
    out.append("# open-circuit voltage at rest, V")
    out.append("ocv_v = " + rows(ocv, "{:.5f}"))
    out.append("# mean of the 1C 10 s charge and discharge pulse resistances, ohm")
    out.append("resistance_ohm = " + rows(r, "{:.6f}"))
    out.append("# 1C 10 s discharge pulse resistance, ohm")
    out.append("resistance_discharge_ohm = " + rows(r_dis, "{:.6f}"))
    out.append("# 1C 10 s charge pulse resistance, ohm")
    out.append("resistance_charge_ohm = " + rows(r_chg, "{:.6f}"))
    out.append("# largest 10 s discharge current keeping V >= voltage_min_v, A")
    out.append("discharge_current_max_a = " + rows(i_dis, "{:.3f}"))
    out.append("# largest 10 s charge current keeping V <= voltage_max_v and no Li plating, A")
    out.append("charge_current_max_a = " + rows(i_chg, "{:.3f}"))
    out.append("# resistances copied from the nearest SOC where a pulse could not be run")
    out.append("filled = [" + ", ".join(f'"{f}"' for f in filled) + "]")
    with open(args.out, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")
    print(f"wrote {args.out}; pulses not run: {failed}", file=sys.stderr)


if __name__ == "__main__":
    main()
