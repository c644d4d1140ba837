"""ecodrive.Controller: the MPC in a Python loop, its errors, threads."""

import threading

import numpy as np
import pytest

from ecodrive import Controller, Scenario, Vehicle, simulate


def ideal_prediction(sc, t, n, dt):
    """The lead's recorded future (ideal V2X), as the closed loop predicts it."""
    lead = sc.lead
    tt = t + dt * np.arange(n + 1)
    d = np.interp(tt, lead["t_s"], lead["d_m"])
    v = np.interp(tt, lead["t_s"], lead["v_mps"])
    past = tt > lead["t_s"][-1]
    d[past] = lead["d_m"][-1] + lead["v_mps"][-1] * (tt[past] - lead["t_s"][-1])
    return {"rear_m": d - sc.lead_length_m, "v_mps": v}


@pytest.fixture(scope="module")
def setup():
    v = Vehicle.defaults()
    sc = Scenario.builtin("analog-101")
    return v, sc


def start_state(v, sc):
    gap0 = v.get("simulation.initial_gap_m")
    return {"d_m": sc.lead["d_m"][0] - sc.lead_length_m - gap0, "v_mps": sc.lead["v_mps"][0],
            "soc": v.get("simulation.soc0")}


def test_plan_arrays_and_first_update_of_the_closed_loop(setup):
    v, sc = setup
    n, dt = v.horizon_steps, v.dt_s
    c = Controller(v, road=sc)
    ego = start_state(v, sc)
    # the closed loop starts at the lead's speed with the torques that hold it
    tf, tr, _ = v.cruise_inputs(ego["v_mps"], sc.grade_at(ego["d_m"]))
    plan = c.update(0.0, {**ego, "t_front_nm": tf, "t_rear_nm": tr}, ideal_prediction(sc, 0.0, n, dt))
    assert plan.source == "mpc" and plan.status in ("optimal", "acceptable")
    for a, shape in ((plan.t_front_nm, (n,)), (plan.t_rear_nm, (n,)), (plan.brake_n, (n,)),
                     (plan.d_m, (n + 1,)), (plan.v_mps, (n + 1,)), (plan.soc, (n + 1,))):
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == shape
    assert (plan.t_front_now, plan.t_rear_now, plan.brake_now) == (plan.t_front_nm[0], plan.t_rear_nm[0], plan.brake_n[0])
    assert plan.input_at(0.55) == (plan.t_front_nm[5], plan.t_rear_nm[5], plan.brake_n[5])
    assert plan.input_at(-1.0) is None and plan.input_at(100.0) is None
    assert plan.d_m[0] == pytest.approx(ego["d_m"]) and plan.v_mps[0] == ego["v_mps"]
    ref = simulate(v, sc).updates
    assert plan.chosen == ref["chosen"][0]
    assert plan.iterations == ref["iterations"][0]
    assert plan.objective == pytest.approx(ref["objective"][0], rel=1e-12)
    assert set(plan.record) == set(ref)


def drive(c, v, sc, updates, t0=0.0):
    """A closed loop in Python whose plant is the OCP model (the plan's own
    predicted states one update interval later)."""
    n, dt = v.horizon_steps, v.dt_s
    k = round(v.get("controller.update_interval_s") / dt)
    ego = start_state(v, sc)
    out = []
    for i in range(updates):
        t = t0 + i * k * dt
        pred = ideal_prediction(sc, t, n, dt)
        plan = c.update(t, ego, pred)
        out.append(plan)
        assert plan.source == "mpc", (t, plan)
        ego = {"d_m": plan.d_m[k], "v_mps": plan.v_mps[k], "soc": plan.soc[k],
               "t_front_nm": plan.t_front_nm[k - 1], "t_rear_nm": plan.t_rear_nm[k - 1]}
        gap = pred["rear_m"][k] - ego["d_m"]
        assert gap > v.get("controller.gap_hard_min_m") - 1e-3, (t, gap)
    return out


def test_a_python_loop_follows_the_lead_and_warm_starts(setup):
    v, sc = setup
    plans = drive(Controller(v, road=sc), v, sc, 30)
    # warm-started updates take fewer iterations than the first one on average
    its = [p.iterations for p in plans]
    assert np.mean(its[1:]) < its[0]
    assert all(p.solve_time_s > 0 for p in plans)


def test_reset_forgets_the_warm_start(setup):
    v, sc = setup
    n, dt = v.horizon_steps, v.dt_s
    ego = start_state(v, sc)
    a = Controller(v, road=sc)
    first = a.update(0.0, ego, ideal_prediction(sc, 0.0, n, dt))
    a.update(1.0, ego, ideal_prediction(sc, 1.0, n, dt))
    a.reset()
    again = a.update(0.0, ego, ideal_prediction(sc, 0.0, n, dt))
    assert (again.iterations, again.objective) == (first.iterations, first.objective)


def test_signals_per_update_and_road_profiles(setup):
    v, sc = setup
    n, dt = v.horizon_steps, v.dt_s
    ego = start_state(v, sc)
    pred = ideal_prediction(sc, 0.0, n, dt)
    with_road = Controller(v, road=sc).update(0.0, ego, pred)
    given = Controller(v, speed_limit=list(zip(sc.speed_limit["from_m"], sc.speed_limit["value"])),
                       grade=sc.grade).update(0.0, ego, pred, signals=sc.signals)
    assert (given.chosen, given.iterations, given.objective) == (with_road.chosen, with_road.iterations, with_road.objective)
    # no signals: a different problem
    free = Controller(v).update(0.0, ego, pred, signals=[])
    assert free.chosen != with_road.chosen or free.objective != with_road.objective


def test_errors(setup):
    v, sc = setup
    n, dt = v.horizon_steps, v.dt_s
    c = Controller(v, road=sc)
    ego = start_state(v, sc)
    pred = ideal_prediction(sc, 0.0, n, dt)
    with pytest.raises(ValueError, match=r"lead_prediction\[\"rear_m\"\]: expected 151 values"):
        c.update(0.0, ego, {"rear_m": pred["rear_m"][:-1], "v_mps": pred["v_mps"]})
    with pytest.raises(ValueError, match=r"missing key \"v_mps\""):
        c.update(0.0, ego, {"rear_m": pred["rear_m"]})
    with pytest.raises(ValueError, match=r"lead_prediction\[\"v_mps\"\]\[3\]: expected a finite number, found NaN"):
        c.update(0.0, ego, {"rear_m": pred["rear_m"], "v_mps": np.where(np.arange(n + 1) == 3, np.nan, 1.0)})
    with pytest.raises(TypeError, match="lead_prediction"):
        c.update(0.0, ego, [1, 2, 3])
    with pytest.raises(ValueError, match=r"ego_state\[\"soc\"\]: expected a fraction in \[0, 1\], found 2"):
        c.update(0.0, {**ego, "soc": 2.0}, pred)
    with pytest.raises(ValueError, match=r"missing key \"d_m\""):
        c.update(0.0, {"v_mps": 1.0, "soc": 0.5}, pred)
    with pytest.raises(ValueError, match=r"found 4 values"):
        c.update(0.0, (1.0, 2.0, 0.5, 0.0), pred)
    with pytest.raises(ValueError, match=r"t: expected a finite time"):
        c.update(float("nan"), ego, pred)
    with pytest.raises(ValueError, match=r"signals\[0\].intervals\[1\]: field `start_s`: expected contiguous"):
        c.update(0.0, ego, pred, signals=[{"id": "x", "stop_line_m": 50.0,
                                          "intervals": [(0, 10, "red"), (11, 20, "green")]}])
    with pytest.raises(ValueError, match=r"unknown controller option `tol`"):
        Controller(v, {"tol": 1e-3})
    with pytest.raises(ValueError, match=r"option first_max_iter: expected a positive integer, found 0"):
        Controller(v, first_max_iter=0)
    with pytest.raises(ValueError, match="either road or speed_limit"):
        Controller(v, road=sc, grade=0.0)
    # the controller still works after the errors
    assert c.update(0.0, ego, pred).source == "mpc"


def test_controllers_in_threads(setup):
    v, sc = setup
    ref = [(p.iterations, p.objective) for p in drive(Controller(v, road=sc), v, sc, 8)]
    results = [None] * 3
    errors = []

    def work(i):
        try:
            results[i] = [(p.iterations, p.objective) for p in drive(Controller(v, road=sc), v, sc, 8)]
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    ts = [threading.Thread(target=work, args=(i,)) for i in range(3)]
    [t.start() for t in ts]
    [t.join() for t in ts]
    assert not errors
    assert all(r == ref for r in results)
    # one controller shared by threads: updates are serialized, none fails
    shared = Controller(v, road=sc)
    n, dt = v.horizon_steps, v.dt_s
    ego = start_state(v, sc)
    plans = []

    def hammer():
        for _ in range(3):
            plans.append(shared.update(0.0, ego, ideal_prediction(sc, 0.0, n, dt)))

    ts = [threading.Thread(target=hammer) for _ in range(3)]
    [t.start() for t in ts]
    [t.join() for t in ts]
    assert len(plans) == 9 and all(p.source == "mpc" for p in plans)
