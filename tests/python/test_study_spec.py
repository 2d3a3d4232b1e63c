"""Study files: parsing, resolution into cells, and rejection of bad input before any run."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from gustlab.errors import ConfigError
from gustlab.study import load_study, plan_chunks, study_from_dict

ROOT = Path(__file__).resolve().parents[2]
STUDIES = ROOT / "studies"
BASE = {"study": {"base": "thesis-quad", "seeds": 2, "settle_s": 1.0, "measure_s": 1.0}}


def _study(axes, **settings):
    return study_from_dict({"study": {**BASE["study"], **settings}, "axis": axes})


def _error(axes, **settings) -> ConfigError:
    with pytest.raises(ConfigError) as info:
        _study(axes, **settings)
    return info.value


# -- the ready studies ---------------------------------------------------------------------------
@pytest.mark.parametrize("name,cells,axis", [
    ("thesis-rotor-count", 12, "rotors"), ("thesis-rotor-count-500g", 12, "rotors"), ("thesis-tilt", 10, "tilt_deg")])
def test_thesis_studies_resolve_with_both_fidelities_and_30_seeds(name, cells, axis):
    study = load_study(STUDIES / f"{name}.toml")
    assert len(study.cells) == cells and study.settings.seeds >= 30
    assert [a.name for a in study.axes] == [axis, "fidelity"]
    for c in study.cells:
        sc = c.scenario
        assert sc.fidelity == c.labels["fidelity"]
        if sc.fidelity == "physical":
            assert (sc.control.controller, sc.control.rate_hz) == ("pid", 500.0)
        else:
            assert (sc.control.controller, sc.control.rate_hz) == ("thesis-pid", 50.0)
        # thesis protocol and Table 1 settings
        assert sc.initial.position_m == (0.0, 0.0, 0.0) and not sc.initial.rotors_at_hover
        assert sc.control.setpoint_position_m == (0.0, 0.0, 15.0)
        assert (sc.run.duration_s, sc.run.measure_start_s) == (40.0, 10.0)
        w = sc.wind[0]
        assert (w.direction_deg, w.intensity, w.direction_fluctuation, w.intensity_fluctuation) == (45.0, 1.2, 1.0, 1.0)
        assert sc.control.thesis_pid.attitude.kd == 100.0
        if "rotors" in c.labels:
            assert sc.airframe.rotors == c.labels["rotors"]
            assert sc.airframe.yaw_servo.enabled == (sc.airframe.rotors == 3)
    if name == "thesis-rotor-count-500g":
        assert {c.scenario.airframe.mass_mode for c in study.cells} == {"constant_total"}
        assert {c.scenario.airframe.total_mass_kg for c in study.cells} == {0.5}
    if name == "thesis-tilt":
        assert [c.labels["tilt_deg"] for c in study.cells[::2]] == [0, 10, 20, 30, 40]
        assert {c.scenario.airframe.rotors for c in study.cells} == {4}


def test_cells_are_the_cartesian_product_in_file_order_and_zipped_axes_move_together():
    study = _study([
        {"path": "airframe.tilt_deg", "values": [0, 10.5]},
        {"name": "rotors", "zip": [{"path": "airframe.rotors", "values": [3, 6]},
                                   {"path": "airframe.yaw_servo.enabled", "values": [True, False]}]},
    ])
    assert [c.labels for c in study.cells] == [
        {"tilt_deg": 0.0, "rotors": 3}, {"tilt_deg": 0.0, "rotors": 6},
        {"tilt_deg": 10.5, "rotors": 3}, {"tilt_deg": 10.5, "rotors": 6}]
    assert study.axes[0].label_type == "float" and study.axes[1].label_type == "int"
    assert [(c.scenario.airframe.rotors, c.scenario.airframe.yaw_servo.enabled) for c in study.cells] == \
        [(3, True), (6, False)] * 2


def test_chunks_split_each_cell_into_batches_of_at_most_batch_size():
    study = _study([{"path": "airframe.tilt_deg", "values": [0, 10]}], seeds=5, batch_size=2)
    assert [c.name for c in plan_chunks(study)] == [
        "cell-0000_runs-0000-0001.parquet", "cell-0000_runs-0002-0003.parquet", "cell-0000_runs-0004-0004.parquet",
        "cell-0001_runs-0000-0001.parquet", "cell-0001_runs-0002-0003.parquet", "cell-0001_runs-0004-0004.parquet"]


def test_clean_protocol_starts_at_the_setpoint_with_rotors_at_hover():
    study = _study([], protocol="clean")
    sc = study.cells[0].scenario
    assert sc.initial.position_m == sc.control.setpoint_position_m and sc.initial.rotors_at_hover
    assert study.window_s == (1.0, 2.0)
    assert _study([], protocol="clean", settle_s=None).window_s == (5.0, 6.0)  # clean default settle 5 s


def test_inline_base_may_extend_a_preset():
    study = study_from_dict({"study": {"seeds": 1}, "base": {"extends": "thesis-quad", "airframe": {"rotors": 6}}})
    assert study.cells[0].scenario.airframe.rotors == 6 and study.window_s == (10.0, 40.0)


def test_fingerprint_ignores_names_but_not_seeds_or_values():
    a = _study([{"path": "airframe.tilt_deg", "values": [0, 10]}])
    assert a.fingerprint == _study([{"path": "airframe.tilt_deg", "values": [0, 10]}], name="other").fingerprint
    assert a.fingerprint != _study([{"path": "airframe.tilt_deg", "values": [0, 10]}], seeds=3).fingerprint
    assert a.fingerprint != _study([{"path": "airframe.tilt_deg", "values": [0, 20]}]).fingerprint


# -- bad input ----------------------------------------------------------------------------------
def test_unknown_axis_path_names_the_toml_path_and_suggests():
    err = _error([{"path": "airframe.tilt_deg", "values": [0]}, {"path": "airframe.tilt_dg", "values": [1]}])
    assert err.field == "axis[1].path" and err.value == "airframe.tilt_dg"
    assert "did you mean `tilt_deg`" in str(err)


def test_unknown_zip_member_path_names_the_member():
    err = _error([{"name": "r", "zip": [{"path": "airframe.rotors", "values": [4]},
                                        {"path": "airframe.yaw_servo.enable", "values": [False]}]}])
    assert err.field == "axis[0].zip[1].path"


@pytest.mark.parametrize("axis,field", [
    ({"path": "airframe.tilt_deg", "values": []}, "axis[0].values"),
    ({"path": "airframe.tilt_deg"}, "axis[0].values"),
    ({"values": [1, 2]}, "axis[0].path"),
    ({"name": "r", "zip": [{"path": "airframe.rotors", "values": [4, 5]},
                           {"path": "airframe.tilt_deg", "values": [0]}]}, "axis[0].zip[1].values"),
    ({"zip": [{"path": "airframe.rotors", "values": [4]}]}, "axis[0].name"),
    ({"path": "airframe.tilt_deg", "values": [1, 1]}, "axis[0].values"),
    ({"path": "airframe.tilt_deg", "values": [0], "bogus": 1}, "axis[0].bogus"),
])
def test_malformed_axes_are_rejected_with_their_toml_path(axis, field):
    assert field in _error([axis]).fields


def test_invalid_axis_value_names_the_value_and_the_allowed_range():
    err = _error([{"path": "airframe.rotors", "values": [4, 13]}])
    assert err.field == "axis[0].values[1]" and err.value == 13
    assert "3 ≤ rotors ≤ 12" in err.allowed and "airframe.rotors" in str(err)


def test_wrong_type_value_is_rejected():
    err = _error([{"path": "fidelity", "values": ["thesis", "fast"]}])
    assert err.field == "axis[0].values[1]"


def test_impossible_combination_names_the_cell_and_the_reason():
    err = _error([{"path": "airframe.rotors", "values": [3, 4]}])  # a tricopter without its yaw servo
    assert err.field.startswith("cell 0 (rotors=3)") and "airframe.yaw_servo.enabled" in err.field
    assert "impossible combination" in str(err)


def test_engine_rejection_is_reported_before_any_run():
    # passes the schema, but the engine refuses: the rotors cannot lift a 20 kg arm each
    err = _error([{"path": "fidelity", "values": ["physical"]}, {"path": "airframe.arm_mass_kg", "values": [0.125, 20.0]}])
    assert "rejected by the engine" in str(err) and "cannot lift" in str(err)
    assert "arm_mass_kg=20.0" in err.field


@pytest.mark.parametrize("path", ["run.duration_s", "run.seed", "initial.position_m", "initial.position_m[2]",
                                  "initial", "run"])
def test_paths_the_study_sets_itself_cannot_be_swept(path):
    err = _error([{"path": path, "values": [1]}])
    assert err.field == "axis[0].path" and "set by the study" in str(err)


def test_same_path_on_two_axes_and_repeated_axis_names_are_rejected():
    assert _error([{"path": "airframe.tilt_deg", "values": [0]},
                   {"path": "airframe.tilt_deg", "values": [1]}]).field == "axis[1].path"
    assert _error([{"path": "airframe.tilt_deg", "values": [0]},
                   {"name": "tilt_deg", "path": "airframe.cant_deg", "values": [1]}]).field == "axis[1].name"


@pytest.mark.parametrize("settings,field", [
    ({"seeds": 0}, "study.seeds"), ({"measure_s": 0.0}, "study.measure_s"), ({"settle_s": -1.0}, "study.settle_s"),
    ({"settle_s": 0.0015}, "study.settle_s"), ({"protocol": "fast"}, "study.protocol"),
    ({"statistic": "mode"}, "study.statistic"), ({"measures": []}, "study.measures"),
    ({"measures": ["delta_x"]}, "study.measures[0]"), ({"batch_size": 0}, "study.batch_size"),
    ({"base": "no-such-preset"}, "study.base"), ({"base": "missing.toml"}, "study.base"),
    ({"bogus": True}, "study.bogus"),
])
def test_bad_study_settings_are_rejected(settings, field):
    assert field in _error([], **settings).fields


def test_base_given_twice_or_not_at_all_is_rejected():
    with pytest.raises(ConfigError) as info:
        study_from_dict({"study": {"seeds": 1}})
    assert info.value.field == "study.base"
    with pytest.raises(ConfigError) as info:
        study_from_dict({"study": {"base": "thesis-quad"}, "base": {"extends": "thesis-quad"}})
    assert info.value.field == "study.base"


def test_bad_inline_base_is_named_under_base():
    with pytest.raises(ConfigError) as info:
        study_from_dict({"study": {}, "base": {"extends": "thesis-quad", "airframe": {"rotors": 99}}})
    assert info.value.field == "base.airframe.rotors"


def test_cli_rejects_a_bad_study_with_exit_2_and_runs_nothing(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text('[study]\nbase = "thesis-quad"\nseeds = 2\n[[axis]]\npath = "airframe.rotors"\nvalues = [4, 13]\n')
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": str(ROOT / "python")}
    r = subprocess.run([sys.executable, "-m", "gustlab", "study", str(f), "--out", str(out)], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    assert "axis[0].values[1] = 13" in r.stderr and "3 ≤ rotors ≤ 12" in r.stderr and str(f) in r.stderr
    assert not out.exists()


def test_cli_reports_toml_syntax_errors_with_the_line(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text('[study]\nbase = "thesis-quad"\nseeds = = 2\n')
    env = {**os.environ, "PYTHONPATH": str(ROOT / "python")}
    r = subprocess.run([sys.executable, "-m", "gustlab", "study", str(f), "--out", str(tmp_path / "o")], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and f"{f}:3" in r.stderr
