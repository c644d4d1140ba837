"""Reference solutions with CasADi + IPOPT (tooling only; CI reads the
stored results and needs no CasADi).

python3 tools/crosscheck/crosscheck.py data/ocp_instances [--out refs.json] [--only NAME]

For each instance: IPOPT on the NLP as written (with T_f·T_r ≥ 0), cold; and
as written warm-started from the relaxed (no same-sign) solution. The
reference is the better feasible one. Objective and max violation are
evaluated on the returned point.
"""
import argparse, glob, json, os, time
import numpy as np
import casadi as ca
from ocp_casadi import build, guess, unpack

IPOPT = {"ipopt.print_level": 0, "print_time": 0, "ipopt.max_iter": 3000, "ipopt.tol": 1e-8,
         "ipopt.constr_viol_tol": 1e-8, "ipopt.sb": "yes"}


def max_violation(inst, prob, z):
    f = ca.Function("g", [prob["x"]], [prob["g"]])
    g = np.asarray(f(z)).flatten()
    z = np.asarray(z).flatten()
    v = max(0.0, float(np.max(prob["lbg"] - g)), float(np.max(g - prob["ubg"])),
            float(np.max(prob["lbx"] - z)), float(np.max(z - prob["ubx"])))
    return v


def solve(prob, x0, lam_g=None, lam_x=None, opts=None):
    o = dict(IPOPT)
    if opts:
        o.update(opts)
    s = ca.nlpsol("s", "ipopt", {k: prob[k] for k in ("x", "f", "g")}, o)
    args = dict(x0=x0, lbg=prob["lbg"], ubg=prob["ubg"], lbx=prob["lbx"], ubx=prob["ubx"])
    if lam_g is not None:
        args["lam_g0"] = lam_g
        args["lam_x0"] = lam_x
    t = time.perf_counter()
    r = s(**args)
    dt = time.perf_counter() - t
    st = s.stats()
    return r, st, dt


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--out")
    ap.add_argument("--only")
    a = ap.parse_args()
    out = a.out or os.path.join(a.dir, "refs", "ipopt.json")
    refs = json.load(open(out)) if os.path.exists(out) else {}
    for path in sorted(glob.glob(os.path.join(a.dir, "*.json"))):
        name = os.path.basename(path)[:-5]
        if a.only and a.only != name:
            continue
        inst = json.load(open(path))
        ss = inst.get("options", {}).get("same_sign_torques", True)
        prob = build(inst, ss)
        x0 = guess(inst)
        r1, s1, t1 = solve(prob, x0)
        cands = [("cold", r1, s1, t1)]
        if ss:
            relax = build(inst, False)
            r0, s0, t0 = solve(relax, x0)
            # relaxed multipliers for the as-written rows: the same-sign row
            # (every 12th row of the stage block) starts at zero
            lg0 = np.asarray(r0["lam_g"]).flatten()
            n = inst["horizon"]["n"]
            lg = np.zeros(prob["g"].shape[0])
            # stage rows: 11 relaxed / 12 as written for k < n, then the rest
            for k in range(n):
                lg[12 * k: 12 * k + 11] = lg0[11 * k: 11 * k + 11]
            lg[12 * n:] = lg0[11 * n:]
            r2, s2, t2 = solve(prob, r0["x"], lg, r0["lam_x"],
                               {"ipopt.warm_start_init_point": "yes", "ipopt.mu_init": 1e-4,
                                "ipopt.warm_start_bound_push": 1e-6, "ipopt.warm_start_mult_bound_push": 1e-6})
            cands.append(("warm_from_relaxed", r2, s2, t2 + t0))
        res = {}
        best = None
        for tag, r, s, t in cands:
            z = r["x"]
            v = max_violation(inst, prob, z)
            obj = float(r["f"])
            res[tag] = {"objective": obj, "status": s["return_status"], "iterations": s["iter_count"],
                        "time_s": t, "max_violation": v}
            ok = s["success"] and v <= 1e-6
            if ok and (best is None or obj < best[1]):
                best = (tag, obj, v)
        entry = {"feasible": best is not None, "runs": res}
        if best:
            entry.update({"objective": best[1], "best": best[0], "max_violation": best[2]})
        refs[name] = entry
        print(name, json.dumps({k: (v if k != "runs" else {t: (round(x["objective"], 6), x["status"], x["iterations"]) for t, x in v.items()}) for k, v in entry.items()}), flush=True)
        json.dump(refs, open(out, "w"), indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
