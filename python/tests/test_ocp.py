"""ecodrive.solve_ocp against `ecodrive ocp solve` on every shipped instance."""

import json

import numpy as np
import pytest

import ecodrive
from ecodrive import SolverError, solve_ocp

from conftest import REPO

INSTANCES = sorted((REPO / "data" / "ocp_instances").glob("*.json"))


def test_there_are_instances():
    assert len(INSTANCES) >= 20


@pytest.mark.parametrize("path", INSTANCES, ids=lambda p: p.stem)
def test_matches_the_cli(cli, path, tmp_path):
    out = tmp_path / "sol.json"
    cli.run("ocp", "solve", path, "--out", out)
    ref = json.loads(out.read_text())
    sol = solve_ocp(path)
    doc = sol.to_dict()
    assert list(doc) == list(ref)
    assert doc["format"] == "ecodrive-ocp-solution/1"
    assert doc["status"] == ref["status"] == sol.status
    assert doc["iterations"] == ref["iterations"] == sol.iterations
    assert doc["objective"] == pytest.approx(ref["objective"], rel=1e-9, abs=1e-9)
    assert doc["max_violation"] == pytest.approx(ref["max_violation"], rel=1e-6, abs=1e-9)
    n = json.loads(path.read_text())["horizon"]["n"]
    for key, shape in (("x", (n + 1, 3)), ("u", (n, 3)), ("s", (n, 2))):
        a = doc[key]
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == shape, key
        np.testing.assert_allclose(a, np.array(ref[key]), rtol=1e-9, atol=1e-9, err_msg=key)
    np.testing.assert_array_equal(sol.x, doc["x"])
    np.testing.assert_array_equal(sol.d, doc["x"][:, 0])
    np.testing.assert_array_equal(sol.soc, doc["x"][:, 2])
    # the JSON text is the CLI's document (solve times aside)
    mine = json.loads(sol.to_json())
    mine.pop("solve_time_s"), ref.pop("solve_time_s")
    assert mine == ref


def test_dict_text_and_path_give_the_same_solution():
    path = REPO / "data" / "ocp_instances" / "cruise_12.json"
    a = solve_ocp(path)
    doc = json.loads(path.read_text())
    b = solve_ocp(doc)
    c = solve_ocp(path.read_text())
    # numpy arrays inside the dict are accepted
    doc["lead"]["d"] = np.array(doc["lead"]["d"])
    doc["grade"] = np.asarray(doc["grade"])
    doc["horizon"]["n"] = np.int64(doc["horizon"]["n"])
    d = solve_ocp(doc)
    # Python's float parsing is correctly rounded, serde_json's (the path and
    # the text) may differ from it in the last bit of an input
    np.testing.assert_array_equal(c.u, a.u)
    for s in (b, c, d):
        assert (s.status, s.iterations) == (a.status, a.iterations)
        assert s.objective == pytest.approx(a.objective, rel=1e-12)
        np.testing.assert_allclose(s.u, a.u, rtol=1e-9, atol=1e-9)


def test_warm_start_and_shift():
    path = REPO / "data" / "ocp_instances" / "lead_stop_and_go.json"
    cold = solve_ocp(path, check=True)
    warm = solve_ocp(path, warm_start=cold, check=True)
    assert warm.objective == pytest.approx(cold.objective, rel=1e-6)
    shifted = solve_ocp(path, warm_start=cold, shift=10)
    assert shifted.success
    short = REPO / "data" / "ocp_instances" / "short_horizon_n50.json"
    with pytest.raises(ValueError, match=r"warm_start: a solution of 150 steps cannot start a problem of 50 steps"):
        solve_ocp(short, warm_start=cold)
    with pytest.raises(ValueError, match=r"shift: expected at most"):
        solve_ocp(path, warm_start=cold, shift=1000)


def test_relaxed_drops_the_same_sign_rows(cli):
    path = REPO / "data" / "ocp_instances" / "mixed_initial_torques.json"
    r = solve_ocp(path, relaxed=True)
    ref = json.loads(cli.run("ocp", "solve", path, "--relaxed").stdout)
    assert r.iterations == ref["iterations"]
    assert r.objective == pytest.approx(ref["objective"], rel=1e-9)


def test_infeasible_status_and_solver_error():
    path = REPO / "data" / "ocp_instances" / "infeasible_lead_overlap.json"
    sol = solve_ocp(path)
    assert not sol.success and sol.status in ("infeasible", "max_iterations", "numerical_failure")
    with pytest.raises(SolverError, match=sol.status):
        sol.raise_for_status()
    with pytest.raises(SolverError):
        solve_ocp(path, check=True)
    assert issubclass(SolverError, RuntimeError)
    ok = solve_ocp(REPO / "data" / "ocp_instances" / "cruise_12.json")
    assert ok.raise_for_status() is ok


def test_errors_are_the_clis(cli, tmp_path):
    doc = json.loads((REPO / "data" / "ocp_instances" / "cruise_12.json").read_text())
    doc["horizon"]["dt"] = -0.1
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(ValueError) as e:
        solve_ocp(bad)
    assert str(e.value) == cli.error("ocp", "solve", bad)
    with pytest.raises(ValueError, match=r"^invalid instance: field `horizon.dt`: expected > 0$"):
        solve_ocp(doc)
    missing = tmp_path / "missing.json"
    with pytest.raises(FileNotFoundError) as e:
        solve_ocp(missing)
    assert str(e.value) == cli.error("ocp", "solve", missing)
    del doc["vehicle"]["mass"]
    with pytest.raises(ValueError, match=r"instance JSON: field `vehicle`: missing field `mass`"):
        solve_ocp(doc)
    doc = json.loads((REPO / "data" / "ocp_instances" / "cruise_12.json").read_text())
    doc["lead"]["v"][3] = "fast"
    with pytest.raises(ValueError, match=r"instance JSON: field `lead.v\[3\]`: invalid type: string \"fast\""):
        solve_ocp(doc)
    doc["lead"]["v"][3] = float("inf")
    with pytest.raises(ValueError, match=r"field `lead.v\[3\]`: value inf is not finite"):
        solve_ocp(doc)
    with pytest.raises(TypeError):
        solve_ocp(42)
    with pytest.raises(ValueError, match="max_time_s"):
        solve_ocp(REPO / "data" / "ocp_instances" / "cruise_12.json", max_time_s=0.0)


def test_panics_become_internal_error():
    with pytest.raises(ecodrive.InternalError, match="internal error in ecodrive"):
        ecodrive._ecodrive._panic_for_tests()
