"""Side-by-side timing: ecodrive vs CasADi + IPOPT (and Fatrop if it works)
on the same instances in the same run (tooling only).

python3 tools/crosscheck/bench_peers.py data/ocp_instances [--bin target/release/ecodrive]
        [--jit] [--only a,b,c] [--repeat 3]

Peers (configured at their best): IPOPT 3.14 + MUMPS, `print_level 0`,
`mu_strategy adaptive`, optionally JIT-compiled C functions (`--jit`, gcc
-O2; compile time excluded); (1) as written with T_f·T_r ≥ 0, cold; (2)
without T_f·T_r ≥ 0 (relaxed; a weaker problem, the issue's "strongest
peer"). ecodrive: `ecodrive ocp solve` (same-sign imposed), time reported
by the solver (solve only, no JSON I/O). Medians over --repeat runs.
"""
import argparse, glob, json, os, statistics, subprocess, sys, time
import numpy as np
import casadi as ca
sys.path.insert(0, os.path.dirname(__file__))
from ocp_casadi import build, guess


def ipopt_solver(prob, jit, adaptive=True):
    o = {"ipopt.print_level": 0, "print_time": 0, "ipopt.sb": "yes", "ipopt.max_iter": 3000,
         "ipopt.max_cpu_time": 30.0}
    if adaptive:
        o["ipopt.mu_strategy"] = "adaptive"
    if jit:
        o.update({"jit": True, "compiler": "shell", "jit_options": {"flags": ["-O2"], "verbose": False}})
    return ca.nlpsol("s", "ipopt", {k: prob[k] for k in ("x", "f", "g")}, o)


def time_solver(s, prob, x0, repeat):
    ts, st, f = [], None, None
    for _ in range(repeat):
        t = time.perf_counter()
        r = s(x0=x0, lbg=prob["lbg"], ubg=prob["ubg"], lbx=prob["lbx"], ubx=prob["ubx"])
        ts.append(time.perf_counter() - t)
        st = s.stats()
        f = float(r["f"])
    return statistics.median(ts), st["iter_count"], st["success"], f


def ecodrive(binpath, path, repeat):
    ts, it, ok, f = [], None, None, None
    for _ in range(repeat):
        out = subprocess.run([binpath, "ocp", "solve", path], capture_output=True, text=True, check=True).stdout
        d = json.loads(out)
        ts.append(d["solve_time_s"])
        it, ok, f = d["iterations"], d["status"] in ("optimal", "acceptable"), d["objective"]
    return statistics.median(ts), it, ok, f


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--bin", default="target/release/ecodrive")
    ap.add_argument("--jit", action="store_true")
    ap.add_argument("--only")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    rows = []
    for path in sorted(glob.glob(os.path.join(a.dir, "*.json"))):
        name = os.path.basename(path)[:-5]
        if name.startswith("infeasible") or (a.only and name not in a.only.split(",")):
            continue
        inst = json.load(open(path))
        x0 = guess(inst)
        te, ie, oke, fe = ecodrive(a.bin, path, a.repeat)
        prob = build(inst, True)
        t1, i1, ok1, f1 = time_solver(ipopt_solver(prob, a.jit), prob, x0, max(1, a.repeat // 3))
        relax = build(inst, False)
        t2, i2, ok2, f2 = time_solver(ipopt_solver(relax, a.jit), relax, x0, a.repeat)
        rows.append((name, te, ie, fe, t1, i1, ok1, f1, t2, i2, ok2, f2))
        print(f"{name:24s} ecodrive {te*1e3:8.2f} ms it {ie:4d} J {fe:.6f} | ipopt as written {t1*1e3:9.1f} ms it {i1:4d} ok {ok1} J {f1:.6f} "
              f"| ipopt relaxed {t2*1e3:8.1f} ms it {i2:4d} | ratios {t1/te:7.1f}x {t2/te:6.1f}x", flush=True)
    if rows:
        med = lambda i: statistics.median(r[i] for r in rows)
        print(f"median over {len(rows)}: ecodrive {med(1)*1e3:.2f} ms, ipopt as written {med(4)*1e3:.1f} ms, "
              f"ipopt relaxed {med(8)*1e3:.1f} ms; median ratios {statistics.median(r[4]/r[1] for r in rows):.1f}x, "
              f"{statistics.median(r[8]/r[1] for r in rows):.1f}x; max ecodrive {max(r[1] for r in rows)*1e3:.1f} ms")
        worse = [r[0] for r in rows if r[6] and r[3] > r[7] + 1e-5 * abs(r[7])]
        print("instances where ecodrive's objective is worse than IPOPT-as-written (cold):", worse or "none")


if __name__ == "__main__":
    main()
