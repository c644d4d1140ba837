"""Try Fatrop (CasADi 3.8.2 plugin) on the relaxed NLP (no same-sign), built
with Opti in stage order so that structure detection can find the stages.

python3 tools/crosscheck/fatrop_try.py data/ocp_instances/cruise_12.json
"""
import json, math, sys, time
import casadi as ca
sys.path.insert(0, __file__.rsplit("/", 1)[0])
from ocp_casadi import pw_linear, poly_power


def build(inst, solver="fatrop"):
    n = inst["horizon"]["n"]; dt = inst["horizon"]["dt"]
    veh, bat, lim, cf, W, ini, lead = (inst[k] for k in ("vehicle", "battery", "limits", "car_following", "weights", "initial", "lead"))
    pu = inst.get("position_upper") or [None] * (n + 1)
    ghard = cf.get("gap_hard_min")
    fr, rr = inst["motors"]["front"], inst["motors"]["rear"]
    mg = veh["mass"] * veh["g"]
    opti = ca.Opti()
    X = []; U = []; S = []
    for k in range(n + 1):
        X.append(opti.variable(5))  # d, v, soc, tf_prev, tr_prev
        if k < n:
            U.append(opti.variable(3))
        if k >= 1:
            S.append(opti.variable(2))
    J = 0
    opti.subject_to(X[0] == ca.vertcat(ini["d"], ini["v"], ini["soc"], ini["t_front"], ini["t_rear"]))
    for k in range(n + 1):
        if k >= 1:
            d, v = X[k][0], X[k][1]
            s1, s2 = S[k - 1][0], S[k - 1][1]
            ld = lead["d"][k]
            opti.subject_to(d - (ld - cf["d_max"] - s1) >= 0)
            opti.subject_to(d - (ld - (cf["d_min"] + cf["h_min"] * v) + s2) <= 0)
            ub = min(ld - ghard if ghard is not None else ca.inf, pu[k] if pu[k] is not None else ca.inf)
            if ub < ca.inf:
                opti.subject_to(d <= ub)
            opti.subject_to(opti.bounded(0, v, min(lim["v_max"][k], lim["omega_max"] / veh["ratio"])))
            opti.subject_to(s1 >= 0)
            opti.subject_to(s2 >= 0)
            J = J + W["w5"] * s1 ** 2 + W["w6"] * s2 ** 2
        if k == n:
            break
        d, v, soc, tfp, trp = (X[k][i] for i in range(5))
        tf, tr, fb = U[k][0], U[k][1], U[k][2]
        phi = inst["grade"][k]
        a = (veh["ratio"] * (tf + tr) - fb - mg * math.sin(phi) - veh["mu_r"] * mg * math.cos(phi) * ca.tanh(v / veh["v_eps"]) - 0.5 * veh["k_w"] * v ** 2) / veh["mass"]
        w = veh["ratio"] * v
        P = poly_power(fr["poly"], w, tf) + poly_power(rr["poly"], w, tr) + bat.get("p_aux", 0.0)
        I = (bat["u_oc"] - ca.sqrt(bat["u_oc"] ** 2 - 4 * P * bat["r_b"])) / (2 * bat["r_b"])
        opti.subject_to(opti.bounded(lim["a_min"], a, lim["a_max"]))
        opti.subject_to(opti.bounded(0, fb, lim["f_brake_max"]))
        for T, m in ((tf, fr), (tr, rr)):
            e = m["envelope"]
            opti.subject_to(T - pw_linear(w, e["omega"], e["t_max"]) <= 0)
            opti.subject_to(T - pw_linear(w, e["omega"], e["t_min"]) >= 0)
        r = lim["torque_rate_max"] * dt
        opti.subject_to(opti.bounded(-r, tf - tfp, r))
        opti.subject_to(opti.bounded(-r, tr - trp, r))
        opti.subject_to(opti.bounded(bat["p_min"], P, bat["p_max"]))
        J = J + W["w1"] * a ** 2 + W["w2"] * P
        opti.subject_to(X[k + 1] == ca.vertcat(d + dt * v, v + dt * a, soc - dt * I / bat["capacity_as"], tf, tr))
    J = J + W["w3"] * (lead["d"][n] - X[n][0] - cf["h_head"] * lead["v"][n] - cf["d_min"]) ** 2 + W["w4"] * (X[n][1] - lead["v"][n]) ** 2
    opti.minimize(J)
    for k in range(n + 1):
        opti.set_initial(X[k], [ini["d"] + ini["v"] * dt * k, ini["v"], ini["soc"], 0, 0])
    if solver == "fatrop":
        opti.solver("fatrop", {"structure_detection": "auto", "expand": True, "print_time": False, "fatrop.print_level": 0})
    else:
        opti.solver("ipopt", {"expand": True, "print_time": False, "ipopt.print_level": 0, "ipopt.mu_strategy": "adaptive", "ipopt.sb": "yes"})
    return opti, J


if __name__ == "__main__":
    inst = json.load(open(sys.argv[1]))
    for solver in ("fatrop", "ipopt"):
        try:
            opti, J = build(inst, solver)
            t = time.perf_counter()
            sol = opti.solve()
            dt = time.perf_counter() - t
            print(solver, "J", float(sol.value(J)), "time %.1f ms" % (dt * 1e3), sol.stats().get("iter_count"))
        except Exception as e:
            print(solver, "failed:", " | ".join(str(e).splitlines())[-900:])
