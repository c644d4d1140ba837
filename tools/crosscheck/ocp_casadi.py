"""The `ecodrive-ocp/1` NLP in CasADi, exactly as docs/OCP_FORMAT.md writes it.

build(inst, same_sign=True) -> dict with nlp, bounds, helpers.
"""
import math
import casadi as ca
import numpy as np


def pw_linear(x, xs, ys):
    """Linear interpolation, constant beyond the ends (SX-friendly)."""
    f = ys[0]
    for i in range(len(xs) - 1):
        s = (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i])
        f = f + s * (ca.fmin(ca.fmax(x, xs[i]), xs[i + 1]) - xs[i])
    return f


def poly_power(p, w, t):
    y = w / p["omega_scale"]
    z = t / p["torque_scale"]
    val = 0
    for a, b, c in p["terms"]:
        val = val + c * y ** int(a) * z ** int(b)
    if p["kind"] == "loss":
        val = val + w * t
    return val


def build(inst, same_sign=None):
    n = inst["horizon"]["n"]
    dt = inst["horizon"]["dt"]
    veh = inst["vehicle"]
    bat = inst["battery"]
    lim = inst["limits"]
    cf = inst["car_following"]
    W = inst["weights"]
    ini = inst["initial"]
    lead = inst["lead"]
    if same_sign is None:
        same_sign = inst.get("options", {}).get("same_sign_torques", True)
    pu = inst.get("position_upper") or [None] * (n + 1)
    pl = inst.get("position_lower") or [None] * (n + 1)
    ghard = cf.get("gap_hard_min")
    X = ca.SX.sym("X", 3, n + 1)
    U = ca.SX.sym("U", 3, n)
    S = ca.SX.sym("S", 2, n)
    g, lbg, ubg = [], [], []
    J = 0
    inf = ca.inf

    def con(e, lo, hi):
        g.append(e)
        lbg.append(lo)
        ubg.append(hi)

    mg = veh["mass"] * veh["g"]
    fr, rr = inst["motors"]["front"], inst["motors"]["rear"]
    tprev = [ini["t_front"], ini["t_rear"]]
    for k in range(n):
        d, v, soc = X[0, k], X[1, k], X[2, k]
        tf, tr, fb = U[0, k], U[1, k], U[2, k]
        phi = inst["grade"][k]
        a = (veh["ratio"] * (tf + tr) - fb - mg * math.sin(phi) - veh["mu_r"] * mg * math.cos(phi) * ca.tanh(v / veh["v_eps"]) - 0.5 * veh["k_w"] * v ** 2) / veh["mass"]
        w = veh["ratio"] * v
        P = poly_power(fr["poly"], w, tf) + poly_power(rr["poly"], w, tr) + bat.get("p_aux", 0.0)
        I = (bat["u_oc"] - ca.sqrt(bat["u_oc"] ** 2 - 4 * P * bat["r_b"])) / (2 * bat["r_b"])
        con(X[0, k + 1] - (d + dt * v), 0, 0)
        con(X[1, k + 1] - (v + dt * a), 0, 0)
        con((X[2, k + 1] - (soc - dt * I / bat["capacity_as"])) * 1e3, 0, 0)
        con(a, lim["a_min"], lim["a_max"])
        for T, m in ((tf, fr), (tr, rr)):
            e = m["envelope"]
            con(T - pw_linear(w, e["omega"], e["t_max"]), -inf, 0)
            con(T - pw_linear(w, e["omega"], e["t_min"]), 0, inf)
        con(tf - tprev[0], -lim["torque_rate_max"] * dt, lim["torque_rate_max"] * dt)
        con(tr - tprev[1], -lim["torque_rate_max"] * dt, lim["torque_rate_max"] * dt)
        tprev = [tf, tr]
        con(P, bat["p_min"], bat["p_max"])
        if same_sign:
            con(tf * tr, 0, inf)
        J = J + W["w1"] * a ** 2 + W["w2"] * P
    for k in range(1, n + 1):
        d, v = X[0, k], X[1, k]
        s1, s2 = S[0, k - 1], S[1, k - 1]
        ld = lead["d"][k]
        con(d - (ld - cf["d_max"] - s1), 0, inf)
        con(d - (ld - (cf["d_min"] + cf["h_min"] * v) + s2), -inf, 0)
        ub = inf
        if ghard is not None:
            ub = min(ub, ld - ghard)
        if pu[k] is not None:
            ub = min(ub, pu[k])
        lb = pl[k] if pl[k] is not None else -inf
        if ub < inf or lb > -inf:
            con(d, lb, ub)
        J = J + W["w5"] * s1 ** 2 + W["w6"] * s2 ** 2
    J = J + W["w3"] * (lead["d"][n] - X[0, n] - cf["h_head"] * lead["v"][n] - cf["d_min"]) ** 2 + W["w4"] * (X[1, n] - lead["v"][n]) ** 2
    # simple bounds
    lbx = np.zeros((3, n + 1)); ubx = np.zeros((3, n + 1))
    vmax = [min(lim["v_max"][k], lim["omega_max"] / veh["ratio"]) for k in range(n + 1)]
    lbx[0, :] = -inf; ubx[0, :] = inf
    lbx[1, :] = 0; ubx[1, :] = vmax
    lbx[2, :] = 0; ubx[2, :] = 1
    x0 = [ini["d"], ini["v"], ini["soc"]]
    lbx[:, 0] = x0; ubx[:, 0] = x0
    lbu = np.zeros((3, n)); ubu = np.zeros((3, n))
    lbu[0:2, :] = -inf; ubu[0:2, :] = inf
    lbu[2, :] = 0; ubu[2, :] = lim["f_brake_max"]
    lbs = np.zeros((2, n)); ubs = np.full((2, n), inf)
    z = ca.vertcat(ca.vec(X), ca.vec(U), ca.vec(S))
    lbz = np.concatenate([lbx.flatten("F"), lbu.flatten("F"), lbs.flatten("F")])
    ubz = np.concatenate([ubx.flatten("F"), ubu.flatten("F"), ubs.flatten("F")])
    return {"x": z, "f": J, "g": ca.vertcat(*g), "lbg": np.array(lbg, float), "ubg": np.array(ubg, float),
            "lbx": lbz, "ubx": ubz, "n": n}


def unpack(prob, z):
    n = prob["n"]
    z = np.asarray(z).flatten()
    X = z[: 3 * (n + 1)].reshape((n + 1, 3))
    U = z[3 * (n + 1): 3 * (n + 1) + 3 * n].reshape((n, 3))
    S = z[3 * (n + 1) + 3 * n:].reshape((n, 2))
    return X, U, S


def guess(inst):
    """Cold guess: constant speed, zero torques and slacks."""
    n = inst["horizon"]["n"]; dt = inst["horizon"]["dt"]; ini = inst["initial"]
    X = np.array([[ini["d"] + ini["v"] * dt * k, ini["v"], ini["soc"]] for k in range(n + 1)])
    U = np.zeros((n, 3)); S = np.zeros((n, 2))
    return np.concatenate([X.flatten(), U.flatten(), S.flatten()])
