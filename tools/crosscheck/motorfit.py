"""Least-squares loss-polynomial fits of the motor maps (tooling only).

Builds the loss map of a `motor-map/1` file with the published conventions
(see each file's `notes`), scales the torque axis, and fits
loss(ω, T) = Σ c·(ω/ωs)^a·(T/Ts)^b of total degree `deg` on the feasible
region (|T| within the envelope). Used until the product's own surrogate
(`ecodrive motors --export-ocp-motors`) is available.
"""
import json
import numpy as np


def loss_grid(m):
    w = np.array(m["speed_rad_s"], float)
    t = np.array(m["torque_nm"], float)
    eff = np.array(m["efficiency"], float)
    W, T = np.meshgrid(w, t, indexing="ij")
    loss = np.zeros_like(eff)
    pos = (W > 0) & (T > 0)
    neg = (W > 0) & (T < 0)
    loss[pos] = (1.0 / eff[pos] - 1.0) * W[pos] * T[pos]
    if m["name"] == "MC_AC75":
        # mirror positive-torque losses to negative torque
        for j, tj in enumerate(t):
            if tj < 0:
                jj = int(np.argmin(np.abs(t + tj)))
                loss[:, j] = loss[:, jj]
    else:
        loss[neg] = (eff[neg] - 1.0) * W[neg] * T[neg]
    # zero torque: lowest positive torque's losses
    j0 = int(np.argmin(np.abs(t)))
    jp = j0 + 1
    loss[:, j0] = loss[:, jp]
    # zero speed: next speed row
    loss[0, :] = loss[1, :]
    return w, t, loss


def fit(path, tscale, deg=5, omega_scale=1000.0, torque_scale=200.0, wmax=None):
    m = json.load(open(path))
    w, t, loss = loss_grid(m)
    tmax = np.array(m["max_torque_nm"], float) * tscale
    tmin = -np.array(m["max_regen_torque_nm"], float) * tscale
    ts = t * tscale
    ls = loss * tscale
    X, Y = [], []
    for i, wi in enumerate(w):
        if wmax is not None and wi > wmax * 1.05:
            continue
        for j, tj in enumerate(ts):
            if tmin[i] - 1e-9 <= tj <= tmax[i] + 1e-9:
                X.append((wi, tj))
                Y.append(ls[i, j])
    X = np.array(X)
    Y = np.array(Y)
    terms = [(a, b) for a in range(deg + 1) for b in range(deg + 1 - a)]
    A = np.stack([(X[:, 0] / omega_scale) ** a * (X[:, 1] / torque_scale) ** b for a, b in terms], 1)
    c, *_ = np.linalg.lstsq(A, Y, rcond=None)
    rms = float(np.sqrt(np.mean((A @ c - Y) ** 2)))
    motor = {
        "poly": {
            "kind": "loss",
            "omega_scale": omega_scale,
            "torque_scale": torque_scale,
            "terms": [[a, b, float(ci)] for (a, b), ci in zip(terms, c)],
        },
        "envelope": {"omega": [float(x) for x in w], "t_max": [float(x) for x in tmax],
                     "t_min": [float(x) for x in tmin]},
    }
    return motor, rms


def default_motors(root):
    front, rf = fit(f"{root}/data/motors/MC_AC75.json", 0.75)
    rear, rr = fit(f"{root}/data/motors/MC_PM49.json", 0.6)
    return {"front": front, "rear": rear}, (rf, rr)


if __name__ == "__main__":
    import sys
    mot, rms = default_motors(sys.argv[1] if len(sys.argv) > 1 else ".")
    print("rms W", rms)
