"""ecodrive.Scenario: built-ins, files, arrays, the SUMO importer."""

import json

import numpy as np
import pytest

from ecodrive import Scenario

FIX = "tests/fixtures/sumo"


def test_builtins():
    names = Scenario.list_builtin()
    assert names[:4] == ["analog-101", "analog-9799", "analog-10196", "analog-11084"]
    assert {"udds", "hwfet", "us06", "corridor-lead00"} <= set(names)
    sc = Scenario.builtin("analog-11084")
    assert sc.reference_analog == "11084"
    assert sc.dt_s == pytest.approx(0.1)
    lead = sc.lead
    assert list(lead) == ["t_s", "d_m", "v_mps", "a_mps2"]
    n = len(lead["t_s"])
    for k, a in lead.items():
        assert a.dtype == np.float64 and a.shape == (n,), k
    assert lead["t_s"][-1] == pytest.approx(sc.duration_s)
    assert sc.signals and set(sc.signals[0]) == {"id", "stop_line_m", "intervals"}
    assert set(sc.signals[0]["intervals"][0]) == {"start_s", "end_s", "state"}
    assert sc.speed_limit["from_m"].dtype == np.float64
    assert sc.signal_states(0.0)[0] in ("green", "yellow", "red")
    assert sc.lead_at(0.0)["v"] == pytest.approx(lead["v_mps"][0])
    assert Scenario.load("analog-11084") == sc


def test_unknown_names_and_files_give_the_clis_messages(cli, tmp_path):
    with pytest.raises(ValueError) as e:
        Scenario.builtin("nosuch")
    assert str(e.value) == cli.error("run", "--scenario", "nosuch", "--no-figures", "--out", tmp_path)
    with pytest.raises(ValueError) as e2:
        Scenario.load("nosuch")
    assert str(e2.value) == str(e.value)
    missing = tmp_path / "missing.json"
    with pytest.raises(FileNotFoundError) as e:
        Scenario.load(missing)
    assert str(e.value) == cli.error("run", "--scenario", missing, "--no-figures", "--out", tmp_path)
    bad = tmp_path / "bad.json"
    doc = json.loads(Scenario.builtin("analog-101").to_json())
    doc["lead"]["samples"][5][2] = -1.0
    bad.write_text(json.dumps(doc))
    with pytest.raises(ValueError) as e:
        Scenario.load(bad)
    assert "lead.samples[5]" in str(e.value) and "v_mps" in str(e.value)
    assert str(e.value) == cli.error("run", "--scenario", bad, "--no-figures", "--out", tmp_path / "out")


def test_file_round_trip(tmp_path):
    sc = Scenario.builtin("analog-101")
    for name in ("s.json", "s.json.gz"):
        sc.save(tmp_path / name)
        assert Scenario.load(tmp_path / name) == sc
    assert Scenario.from_json(sc.to_json()) == sc


def test_from_arrays_reproduces_a_scenario():
    sc = Scenario.builtin("analog-101")
    lead = sc.lead
    signals = [
        {**s, "intervals": [(iv["start_s"], iv["end_s"], iv["state"]) for iv in s["intervals"]]}
        for s in sc.signals
    ]
    sl = sc.speed_limit
    again = Scenario.from_arrays(
        lead["t_s"], lead["d_m"], lead["v_mps"], a=lead["a_mps2"],
        signals=signals, grade=0.0,
        speed_limit=list(zip(sl["from_m"], sl["value"])),
        lead_length_m=sc.lead_length_m, name="again",
    )
    assert again.signals == sc.signals
    assert again.lead_length_m == sc.lead_length_m
    for k in lead:
        np.testing.assert_array_equal(again.lead[k], lead[k])
    np.testing.assert_array_equal(again.speed_limit["value"], sl["value"])
    assert again.grade_at(100.0) == 0.0
    # lists and dict profiles work too; a defaults to the forward difference of v
    t = [0.0, 0.1, 0.2, 0.3]
    s = Scenario.from_arrays(t, [0, 1, 2, 3], [10, 10, 11, 11], grade={"from_m": [0, 2], "value": [0, 0.05]})
    np.testing.assert_allclose(s.lead["a_mps2"], [0.0, 10.0, 0.0, 0.0], atol=1e-9)
    assert s.grade_at(2.5) == 0.05 and s.grade_at(1.0) == 0.0
    assert s.speed_limit_at(0.0) == 20.0


def test_from_arrays_errors_name_the_sample():
    t = np.arange(5) * 0.1
    with pytest.raises(ValueError, match=r"lead.samples\[2\]: field `v_mps`: expected a speed ≥ 0, found -1"):
        Scenario.from_arrays(t, np.arange(5.0), [1, 1, -1, 1, 1], name="mine")
    with pytest.raises(ValueError, match=r"^mine: lead.samples\[0\]: field `t_s`"):
        Scenario.from_arrays(t + 1.0, np.arange(5.0), np.ones(5), name="mine")
    with pytest.raises(ValueError, match=r"d: expected 5 values"):
        Scenario.from_arrays(t, np.arange(4.0), np.ones(5))
    with pytest.raises(ValueError, match=r"signals\[0\].intervals\[0\]: field `end_s`"):
        Scenario.from_arrays(t, np.arange(5.0), np.ones(5),
                             signals=[{"id": "s", "stop_line_m": 2.0, "intervals": [(1.0, 0.5, "red")]}])
    with pytest.raises(ValueError, match=r"signals: field `\[0\].intervals\[0\]\[2\]`: unknown variant `blue`, expected one of `green`, `yellow`, `red`"):
        Scenario.from_arrays(t, np.arange(5.0), np.ones(5),
                             signals=[{"id": "s", "stop_line_m": 2.0, "intervals": [(0.0, 1.0, "blue")]}])
    with pytest.raises(ValueError, match=r"grade_rad\[0\]: field `value`"):
        Scenario.from_arrays(t, np.arange(5.0), np.ones(5), grade=0.5)
    with pytest.raises(TypeError, match=r"^t: expected a one-dimensional sequence"):
        Scenario.from_arrays(np.zeros((2, 2)), np.arange(4.0), np.ones(4))


def test_import_sumo_matches_the_cli(cli, repo, tmp_path):
    out = tmp_path / "lead00.json"
    cli.run("scenario", "import-sumo", "--net", f"{FIX}/mini.net.xml", "--fcd", f"{FIX}/mini.fcd.xml.gz",
            "--tls", f"{FIX}/mini.tls.xml", "--vehicle", "lead00", "--out", out)
    sc = Scenario.import_sumo(repo / FIX / "mini.net.xml", repo / FIX / "mini.fcd.xml.gz",
                              repo / FIX / "mini.tls.xml", "lead00")
    ref = Scenario.load(out)
    # the file holds the imported scenario at its written precision
    assert Scenario.from_json(sc.to_json(), name=str(out)).lead.keys() == ref.lead.keys()
    again = Scenario.from_json(sc.to_json())
    for k in ref.lead:
        np.testing.assert_array_equal(again.lead[k], ref.lead[k])
    assert again.signals == ref.signals
    assert len(sc.signals) == 2
    with pytest.raises(ValueError) as e:
        Scenario.import_sumo(repo / FIX / "mini.net.xml", repo / FIX / "mini.fcd.xml.gz",
                             repo / FIX / "mini.tls.xml", "nobody")
    msg = cli.error("scenario", "import-sumo", "--net", f"{FIX}/mini.net.xml", "--fcd", f"{FIX}/mini.fcd.xml.gz",
                    "--tls", f"{FIX}/mini.tls.xml", "--vehicle", "nobody")
    # the CLI's relative paths vs the absolute ones given here
    assert str(e.value).replace(str(repo) + "/", "") == msg
    with pytest.raises(FileNotFoundError):
        Scenario.import_sumo(tmp_path / "no.net.xml", repo / FIX / "mini.fcd.xml.gz",
                             repo / FIX / "mini.tls.xml", "lead00")
