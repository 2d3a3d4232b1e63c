"""The study's per-run measures on real flights: split identities, the zero-wind baseline, the
lost-station status and its time, the sinusoidal wind built from gusts, and bad study input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustlab import Simulator
from gustlab.config import load_scenario
from gustlab.errors import ConfigError
from gustlab.study.cells import study_from_dict
from gustlab.study.chunks import chunk_task, plan_chunks, run_chunk
from gustlab.study.options import sine_wind_components

PHYSICAL = {"extends": "thesis-quad", "fidelity": "physical", "control": {"controller": "pid", "rate_hz": 500.0}}


def _study(extra: dict, base: dict | None = None, axes: list | None = None, sine: dict | None = None):
    data = {"study": {"seeds": 3, "protocol": "clean", "settle_s": 2.0, "measure_s": 4.0, **extra},
            "base": base or PHYSICAL, "axis": axes or []}
    if sine is not None:
        data["sine_wind"] = sine
    return study_from_dict(data)


def _rows(study):
    return [run_chunk(chunk_task(study, c, 1))[0].to_pydict() for c in plan_chunks(study)]


def test_split_identities_and_baseline_on_a_real_flight():
    base = {**PHYSICAL, "wind": [{"type": "dryden", "wind_speed_20ft_mps": 4.0, "direction_deg": 0.0,
                                  "altitude_m": -1.0, "min_airspeed_mps": 1.0}]}
    (rows,) = _rows(_study({}, base))
    off, fl, rms = (np.array(rows[f"delta_alt_m_{k}"]) for k in ("offset", "fluctuation", "error_rms"))
    np.testing.assert_allclose(rms, np.array(rows["delta_alt_m_rms"]), rtol=1e-12)
    np.testing.assert_allclose(rms ** 2, off ** 2 + fl ** 2, rtol=1e-12)
    for m in ("delta_pos_m", "delta_att_rad_s"):
        e = np.array(rows[f"{m}_error_rms"])
        d = np.array(rows[f"{m}_rms"])
        assert np.all(d / math.sqrt(2) <= e * (1 + 1e-12)) and np.all(e <= d * (1 + 1e-12))
    # the baseline is the same cell without wind: a plain windless flight gives the same δ
    calm = load_scenario({**base, "wind": [], "run": {"duration_s": 6.0, "measure_start_s": 2.0},
                          "initial": {"position_m": [0, 0, 15], "rotors_at_hover": True}})
    ref = Simulator(calm, n=1).run(record="full").per_run()
    assert rows["baseline_delta_alt_m_mean"][0] == pytest.approx(float(ref["delta_alt_m_mean"][0]), rel=1e-12)
    assert rows["baseline_status"] == [0, 0, 0] and rows["status"] == [0, 0, 0]


def test_a_run_blown_out_of_its_station_is_lost_station_from_the_first_sample_outside():
    base = {**PHYSICAL, "control": {**PHYSICAL["control"], "keep_position": False},
            "wind": [{"type": "constant", "velocity_mps": [8.0, 0.0, 0.0]}]}
    study = _study({"station_radius_m": 1.0, "seeds": 1}, base)
    (rows,) = _rows(study)
    assert rows["status"] == [3] and not rows["crashed"][0]
    # independently: the first sample in the window farther than 1 m from the set-point
    sc = study.cells[0].scenario
    res = Simulator(sc, n=1).run(record="full")
    t = res.t_s
    d = np.sqrt(sum((res.channel(c)[0] - s) ** 2 for c, s in zip(("x_m", "y_m", "z_m"), (0.0, 0.0, 15.0))))
    outside = (t >= 2.0 - 1e-12) & (d > 1.0)
    assert outside.any()
    assert rows["status_time_s"][0] == pytest.approx(float(t[np.argmax(outside)]), abs=1e-12)
    assert math.isnan(rows["crash_time_s"][0])


def test_a_vehicle_held_at_the_tilt_limit_is_saturated():
    base = {**PHYSICAL, "control": {**PHYSICAL["control"], "max_tilt_deg": 3.0},
            "wind": [{"type": "constant", "velocity_mps": [6.0, 0.0, 0.0]}]}
    (rows,) = _rows(_study({"station_radius_m": 100.0, "saturation_max_s": 1.0, "seeds": 1}, base))
    assert rows["status"] == [4] and rows["saturated_longest_s"][0] > 1.0
    assert 2.0 <= rows["status_time_s"][0] <= 6.0


def test_the_gust_train_is_a_sinusoid():
    f, a = 0.5, 1.5
    wind = sine_wind_components(f, a, 30.0, 6.0)
    sc = load_scenario({**PHYSICAL, "wind": wind, "run": {"duration_s": 6.0}})
    res = Simulator(sc, n=1).run(record="full")
    t = res.t_s
    along = res.channel("wind_x_mps")[0] * math.cos(math.radians(30)) + \
        res.channel("wind_y_mps")[0] * math.sin(math.radians(30))
    # a sample at t records the wind of the physics step that ended at t, evaluated at its start
    np.testing.assert_allclose(along, -a * np.cos(2 * np.pi * f * (t - sc.simulation.dt_s)), atol=1e-12)


def test_bad_study_input_names_the_field_and_what_is_allowed():
    cases = [
        ({"study": {"base": "thesis-quad", "measures": ["delta_yaw"]}}, "study.measures"),
        ({"study": {"base": "thesis-quad"}, "axis": [{"path": "airframe.no_such_key", "values": [1, 2]}]},
         "axis[0].path"),
        ({"study": {"base": "thesis-quad", "event_metrics": ["delta_pos_m"]}}, "study.event_metrics"),
        ({"study": {"base": "thesis-quad", "envelope_axis": "wind_mps"}}, "study.envelope_axis"),
        ({"study": {"base": "thesis-quad", "event_s": "gust", "event_metrics": ["delta_pos_m"]}}, "study.event_s"),
    ]
    for data, where in cases:
        with pytest.raises(ConfigError) as err:
            study_from_dict(data)
        assert where in str(err.value), (where, str(err.value))
    with pytest.raises(ConfigError) as err:  # thesis-pid at 50 Hz: Nyquist 25 Hz
        study_from_dict({"study": {"base": "thesis-quad"}, "sine_wind": {"frequencies_hz": [0.1, 30.0]}})
    text = str(err.value)
    assert "sine_wind.frequencies_hz[1]" in text and "f < 25 Hz" in text and "control.rate_hz = 50" in text
    with pytest.raises(ConfigError) as err:  # one period must fit in the 30 s window
        study_from_dict({"study": {"base": "thesis-quad"}, "sine_wind": {"frequencies_hz": [0.01]}})
    assert "sine_wind.frequencies_hz[0]" in str(err.value) and "at least one period" in str(err.value)


def test_independent_design_gives_each_cell_its_own_seed():
    st = _study({"design": "independent", "seeds": 1}, axes=[{"path": "airframe.tilt_deg", "values": [0, 10]}])
    tasks = [chunk_task(st, c, 1) for c in plan_chunks(st)]
    assert [t["seed"] for t in tasks] == [1, 2]
    paired = _study({"seeds": 1}, axes=[{"path": "airframe.tilt_deg", "values": [0, 10]}])
    assert [chunk_task(paired, c, 1)["seed"] for c in plan_chunks(paired)] == [1, 1]
