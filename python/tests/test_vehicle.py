"""ecodrive.Vehicle: presets, changed copies, the CLI's error messages."""

import pytest

import ecodrive
from ecodrive import Vehicle


def test_defaults_equal_the_shipped_preset(repo):
    v = Vehicle.defaults()
    assert v == Vehicle.from_toml(repo / "data" / "vehicles" / "default.toml")
    assert v == Vehicle.from_toml(str(repo / "data" / "vehicles" / "default.toml"))
    d = v.to_dict()
    assert list(d) == ["schema_version", "name", "vehicle", "motors", "battery", "surrogate", "controller", "simulation", "environment"]
    assert d["vehicle"]["mass_kg"] == 1780.0
    assert d["motors"]["rear"] == {"map": "MC_PM49", "torque_scale": 0.6, "speed_scale": 1.0}
    assert v.mass_kg == 1780.0 and v.horizon_steps == 150 and v.dt_s == pytest.approx(0.1)


def test_toml_text_and_round_trip():
    v = Vehicle.from_toml("[vehicle]\nmass_kg = 2000.0\n")
    assert v.mass_kg == 2000.0
    assert v.get("ratio_per_m") == 22.91
    assert Vehicle.from_toml(v.to_toml()) == v
    assert Vehicle.from_toml("") == Vehicle.defaults()
    assert Vehicle.from_dict(v.to_dict()) == v
    assert Vehicle.from_dict({"vehicle": {"mass_kg": 2000.0}}) == v


def test_replace_makes_changed_copies():
    v = Vehicle.defaults()
    heavy = v.replace(mass_kg=2100)
    assert heavy.mass_kg == 2100.0 and v.mass_kg == 1780.0
    assert heavy.get("vehicle.mass_kg") == 2100.0
    r = v.replace({"motors.rear.torque_scale": 0.8}, w1=10.0)
    assert r.get("motors.rear.torque_scale") == 0.8
    assert r.get("motors.front.torque_scale") == 0.75
    assert r.get("controller.weights.w1") == 10.0
    assert v.replace(rear__torque_scale=0.8) == v.replace({"motors.rear.torque_scale": 0.8})
    # a section given a dict changes only the fields it names
    # (the fixed-pack model, whose capacity and OCV table are preset fields)
    rint = v.replace(battery={"model": "rint", "capacity_ah": 150.0})
    b = rint.replace(battery={"capacity_ah": 100.0})
    assert b.get("capacity_ah") == 100.0
    assert b.get("battery.model") == "rint"
    assert b.get("battery")["initial_temperature_c"] == rint.get("battery")["initial_temperature_c"]
    # numpy values are accepted
    np = pytest.importorskip("numpy")
    assert v.replace(mass_kg=np.float64(1900.0)).mass_kg == 1900.0
    assert rint.replace(capacity_ah=np.float64(120.0)).get("capacity_ah") == 120.0


def test_replace_errors_name_the_field():
    v = Vehicle.defaults()
    with pytest.raises(ValueError, match=r"`torque_scale` is ambiguous: motors.front.torque_scale, motors.rear.torque_scale"):
        v.replace(torque_scale=0.8)
    with pytest.raises(ValueError, match=r"unknown preset field `mas_kg`; did you mean vehicle.mass_kg"):
        v.replace(mas_kg=2000)
    with pytest.raises(ValueError, match=r"field `vehicle.mass_kg` = -1: expected a finite number in \[100, 60000\]"):
        v.replace(mass_kg=-1.0)
    with pytest.raises(ValueError, match=r"field `vehicle.mass_kg`: invalid type: string \"heavy\", expected f64"):
        v.replace(mass_kg="heavy")
    with pytest.raises(ValueError, match=r"not finite"):
        v.replace(mass_kg=float("nan"))
    with pytest.raises(ValueError, match=r"unknown motor map `MC_NOPE`"):
        v.replace({"motors.front.map": "MC_NOPE"})
    with pytest.raises(ValueError, match=r"unknown preset field"):
        v.get("nothing_like_this")


def test_errors_are_the_clis(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[vehicle]\nmass_kg = -1.0\n")
    with pytest.raises(ValueError) as e:
        Vehicle.from_toml(bad)
    assert str(e.value) == cli.error("config", "--vehicle", bad)
    unknown = tmp_path / "unknown.toml"
    unknown.write_text("[vehicle]\nmas_kg = 2000.0\n")
    with pytest.raises(ValueError) as e:
        Vehicle.from_toml(unknown)
    assert str(e.value) == cli.error("config", "--vehicle", unknown)
    missing = tmp_path / "missing.toml"
    with pytest.raises(FileNotFoundError) as e:
        Vehicle.from_toml(missing)
    assert isinstance(e.value, OSError)
    assert str(e.value) == cli.error("config", "--vehicle", missing)


def test_type_errors():
    with pytest.raises(TypeError):
        Vehicle.from_toml(42)
    with pytest.raises(TypeError):
        Vehicle.from_dict({"vehicle": {"mass_kg": object()}})
