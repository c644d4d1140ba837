"""ecodrive.simulate against `ecodrive run`; baseline and sweep against the CLI."""

import csv
import json
import threading
import time

import numpy as np
import pytest

import ecodrive
from ecodrive import Scenario, Vehicle, baseline, simulate, sweep

TIMING = {"solve_time_mean_s", "solve_time_median_s", "solve_time_p95_s", "solve_time_max_s", "wall_s"}


def _same(a, b):
    if isinstance(a, float) or isinstance(b, float):
        if b is None:  # JSON writes non-finite floats as null
            return not np.isfinite(a)
        return a == pytest.approx(b, rel=1e-12, abs=1e-12)
    return a == b


@pytest.fixture(scope="module")
def run_101(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    cli.run("run", "--scenario", "analog-101", "--out", out, "--no-figures")
    return out, simulate(Vehicle.defaults(), "analog-101")


def test_summary_is_the_clis(run_101):
    out, res = run_101
    ref = json.loads((out / "summary.json").read_text())
    s = res.summary
    assert list(s) == list(ref)
    for k in ref:
        if k not in TIMING:
            assert _same(s[k], ref[k]), (k, s[k], ref[k])


def test_timeseries_are_the_csv_columns(run_101):
    out, res = run_101
    with open(out / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    ts = res.timeseries
    assert list(ts) == list(rows[0])
    n = len(rows)
    for k, a in ts.items():
        assert isinstance(a, np.ndarray) and a.shape == (n,), k
    assert ts["safety"].dtype == np.bool_
    assert ts["source"].dtype.kind == "U" and set(ts["source"]) <= {"mpc", "shifted_plan", "car_following"}
    for k in ("t_s", "ego_d_m", "ego_v_mps", "ego_soc", "p_bat_w", "gap_m"):
        assert ts[k].dtype == np.float64
        np.testing.assert_allclose(ts[k], [float(r[k]) for r in rows], rtol=1e-12, atol=1e-12, err_msg=k)
    with open(out / "updates.csv") as f:
        urows = list(csv.DictReader(f))
    up = res.updates
    assert list(up) == list(urows[0]) and len(up["t_s"]) == len(urows)
    assert up["iterations"].dtype == np.uint64
    np.testing.assert_array_equal(up["iterations"], [int(r["iterations"]) for r in urows])
    with open(out / "crossings.csv") as f:
        crows = list(csv.DictReader(f))
    assert list(res.crossings["signal"]) == [r["signal"] for r in crows]


def test_to_pandas(run_101):
    pd = pytest.importorskip("pandas")
    _, res = run_101
    df = res.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == list(res.timeseries)
    assert len(df) == len(res.timeseries["t_s"])


def test_options_and_exports():
    v = Vehicle.defaults()
    sc = Scenario.builtin("analog-101")
    r = simulate(v, sc, planned_split=True, safety=False, export_ocp=[0, 3])
    labels = [(k, label) for k, label, _ in r.exported_ocp]
    assert {k for k, _ in labels} == {0, 3}
    k, label, inst = r.exported_ocp[0]
    assert inst["format"] == "ecodrive-ocp/1"
    sol = ecodrive.solve_ocp(inst)
    assert sol.success


def test_noise_is_deterministic_per_seed_and_matches_sweep():
    v = Vehicle.defaults()
    noise = {"sigma_mps2": 0.5}
    a = simulate(v, "analog-101", noise, seed=7, deterministic=True).summary
    b = simulate(v, "analog-101", noise=noise, seed=7, deterministic=True).summary
    for k in a:
        if k not in TIMING:
            assert _same(a[k], b[k]), k
    table = sweep({"scenarios": ["analog-101"], "noise": [noise], "seeds": 1, "master_seed": 3}, output="numpy")
    seed = int(table["seed"][0])
    c = simulate(v, "analog-101", noise, seed=seed, deterministic=True).summary
    assert c["r_soc_pct"] == table["r_soc_pct"][0]
    assert c["updates"] == table["updates"][0]
    with pytest.raises(ValueError, match=r"noise: noise configuration field `sigma_mps2`|sigma_mps2"):
        simulate(v, "analog-101", {"sigma_mps2": -1.0})
    with pytest.raises(ValueError, match=r"unknown field `sigmaa`"):
        simulate(v, "analog-101", {"sigmaa": 1.0})
    with pytest.raises(TypeError):
        simulate(v, 42)


def test_gil_is_released_during_runs():
    ticks = 0
    done = threading.Event()
    results = []

    def work():
        results.append(simulate(Vehicle.defaults(), "analog-101"))
        done.set()

    t = threading.Thread(target=work)
    t0 = time.perf_counter()
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    elapsed = time.perf_counter() - t0
    assert results and results[0].summary["collisions"] == 0
    # the main thread kept running all along: with the GIL held by the run it
    # would have been stopped for the whole run (a tick or two at most)
    assert elapsed > 0.1 and ticks >= 20, (ticks, elapsed)


def test_runs_in_threads_equal_sequential_runs():
    v = Vehicle.defaults()
    names = ["analog-101", "corridor-lead00"]
    seq = {n: simulate(v, n, deterministic=True).summary for n in names}
    out = {}

    def work(n):
        out[n] = simulate(v, n, deterministic=True).summary

    ts = [threading.Thread(target=work, args=(n,)) for n in names]
    [t.start() for t in ts]
    [t.join() for t in ts]
    for n in names:
        for k in seq[n]:
            if k not in TIMING:
                assert _same(out[n][k], seq[n][k]), (n, k)


def test_baseline_is_the_clis(cli, repo):
    for cycle in ("udds", "us06"):
        ref = cli.json("baseline", "--cycle", cycle, "--json")
        r = baseline(cycle)
        assert list(r) == list(ref)
        assert r["rule"] == pytest.approx(ref["rule"], rel=1e-12)
        assert r["optimal_split"] == pytest.approx(ref["optimal_split"], rel=1e-12)
        assert r["optimal_split_saving_pct"] == pytest.approx(ref["optimal_split_saving_pct"], rel=1e-12)
    with open(repo / "data" / "cycles" / "hwfet.csv") as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    t = np.array([float(r["time_s"]) for r in rows])
    speed = np.array([float(r["speed_mps"]) for r in rows])
    ref = baseline("hwfet")
    arr = baseline((t, speed), name="hwfet")
    assert arr == ref
    assert baseline({"time_s": list(t), "speed_mps": speed}, name="hwfet") == ref
    heavy = baseline("hwfet", Vehicle.defaults().replace(mass_kg=2400))
    assert heavy["rule"]["kwh"] > ref["rule"]["kwh"]


def test_baseline_errors(cli):
    with pytest.raises(ValueError) as e:
        baseline("nosuch")
    assert str(e.value) == cli.error("baseline", "--cycle", "nosuch")
    with pytest.raises(ValueError, match=r"sample 2, field `speed_mps`: -1, expected a speed ≥ 0"):
        baseline(([0, 1, 2, 3], [0, 1, -1, 0]))
    with pytest.raises(ValueError, match=r"sample 2, field `time_s`: breaks the constant step"):
        baseline(([0, 1, 3, 4], [0, 1, 1, 0]))
    with pytest.raises(ValueError, match=r"3 times but 2 speeds"):
        baseline(([0, 1, 2], [0, 1]))
    with pytest.raises(ValueError, match=r"missing `speed_mps`"):
        baseline({"time_s": [0, 1]})
    with pytest.raises(TypeError):
        baseline(3.5)


GRID = {"scenarios": ["analog-101"], "noise": [{"sigma_mps2": 0.0}, {"sigma_mps2": 0.5, "phase_s": 2.0}],
        "seeds": 2, "master_seed": 11}


def test_sweep_is_the_clis(cli, tmp_path):
    grid = tmp_path / "grid.toml"
    grid.write_text('scenarios = ["analog-101"]\nseeds = 2\nmaster_seed = 11\n'
                    '[[noise]]\nsigma_mps2 = 0.0\n[[noise]]\nsigma_mps2 = 0.5\nphase_s = 2.0\n')
    cli.run("sweep", "--grid", grid, "--out", tmp_path / "out", "--quiet")
    with open(tmp_path / "out" / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    calls = []
    t = sweep(grid, output="numpy", progress=lambda done, total: calls.append((done, total)))
    assert sorted(calls) == [(1, 3), (2, 3), (3, 3)]
    assert list(t) == list(rows[0]) and len(rows) == 3
    for k, a in t.items():
        assert a.shape == (3,), k
        if k in TIMING:
            continue
        ref = [r[k] for r in rows]
        if a.dtype.kind == "f":
            np.testing.assert_allclose(a, [float(x) for x in ref], rtol=1e-12, err_msg=k)
        elif a.dtype.kind in "ui":
            np.testing.assert_array_equal(a, [int(x) for x in ref], err_msg=k)
        elif a.dtype == np.bool_:
            assert list(a) == [x == "true" for x in ref], k
        else:
            assert list(a) == ref, k
    d = sweep(GRID, output="numpy")
    np.testing.assert_array_equal(d["r_soc_pct"], t["r_soc_pct"])
    # shards together are the whole grid
    s1 = sweep(GRID, shard="1/2", output="numpy", threads=1)
    s2 = sweep(GRID, shard=(2, 2), output="numpy", threads=1)
    assert sorted(np.concatenate([s1["run_index"], s2["run_index"]])) == [0, 1, 2]
    both = dict(zip(np.concatenate([s1["run_index"], s2["run_index"]]), np.concatenate([s1["r_soc_pct"], s2["r_soc_pct"]])))
    assert [both[i] for i in range(3)] == list(t["r_soc_pct"])


def test_sweep_tables_and_errors():
    small = {"scenarios": ["analog-101"], "noise": [{}], "seeds": 1}
    pd = pytest.importorskip("pandas")
    df = sweep(small)
    assert isinstance(df, pd.DataFrame) and len(df) == 1 and df["noise_kind"][0] == "none"
    with pytest.raises(ValueError, match=r"grid field `seeds`: must be ≥ 1"):
        sweep({**small, "seeds": 0})
    with pytest.raises(ValueError, match=r"shard `3/2`: expected I/N"):
        sweep(small, shard="3/2")
    with pytest.raises(ValueError, match=r"loading scenario `nosuch`: unknown scenario `nosuch`"):
        sweep({**small, "scenarios": ["nosuch"]})
    with pytest.raises(ValueError, match="output"):
        sweep(small, output="excel")
    with pytest.raises(FileNotFoundError, match="reading grid"):
        sweep("/nonexistent/grid.toml")

    def boom(done, total):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        sweep(small, progress=boom)
