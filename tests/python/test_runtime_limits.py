"""Run-time limits of the Simulator API: runs too large for memory refused before allocating (with
the figure, the limit and how to lower it), bounded threads, seeds and run indices, arguments of
the wrong type or out of range as ConfigError naming the argument, non-finite controller output an
error naming it, and summaries that survive infinite δ and empty windows."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustlab import ConfigError, SimulationError, Simulator, load_preset
from gustlab.limits import MEMORY_LIMIT_ENV, max_threads
from gustlab.stats import summarize, summarize_rows


def quad(**sections):
    sc = load_preset("f450")
    return sc.with_updates(sections) if sections else sc


# -- memory ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("n", [10**9, 2**64 - 1])
def test_a_batch_too_large_for_memory_is_refused_naming_n_and_the_figures(n):
    with pytest.raises(ConfigError) as e:
        Simulator(quad(), n=n)
    assert e.value.field == "n"
    text = str(e.value)
    assert "the limit is" in text and "at most" in text and "batch_size" in text


@pytest.mark.parametrize("n, kwargs", [(16, {}), (20_000, {"record": "measures"})])
def test_a_run_too_large_for_memory_is_refused_before_a_step(n, kwargs):
    s = Simulator(quad(), n=n)  # a day's flight: tens of GB (all channels) or TB (measures, 20,000)
    with pytest.raises(ConfigError) as e:
        s.run(86_400.0, **kwargs)
    text = str(e.value)
    assert e.value.field == "seconds"
    assert ("GB" in text or "TB" in text) and "the limit is" in text
    assert "fewer vehicles" in text and "lower telemetry rate" in text
    assert ('record="measures"' in text) == (kwargs == {})
    assert s.time_s == 0.0  # nothing ran
    s.run(0.1)  # still usable


def test_the_memory_limit_comes_from_the_environment_and_names_itself(monkeypatch):
    s = Simulator(quad(), n=4)
    s.run(1.0, record="measures")  # 4 × 100 × 6 × 8 × 2 = 38.4 kB
    monkeypatch.setenv(MEMORY_LIMIT_ENV, "30000")
    with pytest.raises(ConfigError) as e:
        s.run(1.0, record="measures")
    assert "38.4 kB" in str(e.value) and MEMORY_LIMIT_ENV in str(e.value)
    assert "at most 0.7812 s for 4 vehicle(s) at 100 Hz" in str(e.value)
    monkeypatch.setenv(MEMORY_LIMIT_ENV, "lots")
    with pytest.raises(ConfigError) as e:
        s.run(1.0, record="measures")
    assert e.value.field == MEMORY_LIMIT_ENV


@pytest.mark.parametrize("seconds", [1e15, 1e308])
def test_huge_durations_are_config_errors_not_panics_or_overflows(seconds):
    s = Simulator(quad())
    with pytest.raises(ConfigError) as e:
        s.run(seconds)
    assert e.value.field == "seconds"


# -- integers ------------------------------------------------------------------------------------

def test_threads_are_bounded_by_the_cores_and_the_error_says_the_bound():
    top = max_threads()
    Simulator(quad(), threads=top)
    with pytest.raises(ConfigError) as e:
        Simulator(quad(), threads=top + 1)
    assert e.value.field == "threads" and f"≤ {top}" in str(e.value)
    with pytest.raises(ConfigError):
        Simulator(quad(), threads=10_000)


@pytest.mark.parametrize("kwargs, field", [
    ({"seed": 2**64}, "seed"),
    ({"seed": 1180591620717411303424}, "seed"),
    ({"seed": -1}, "seed"),
    ({"first_run_index": 2**63}, "first_run_index"),
    ({"n": 3, "first_run_index": 2**63 - 2}, "first_run_index"),
    ({"n": 2**70}, "n"),
])
def test_integers_past_the_engine_range_are_config_errors(kwargs, field):
    with pytest.raises(ConfigError) as e:
        Simulator(quad(), **kwargs)
    assert e.value.field == field


def test_the_largest_seed_and_run_index_run():
    r = Simulator(quad(), n=2, seed=2**64 - 1, first_run_index=2**63 - 2).run(0.1)
    assert list(r.per_run()["run_index"]) == [2**63 - 2, 2**63 - 1]


# -- argument values and types ---------------------------------------------------------------------

@pytest.mark.parametrize("start", [float("nan"), -0.5, 1.01, float("inf")])
def test_measure_start_outside_the_run_is_refused(start):
    s = Simulator(quad())
    with pytest.raises(ConfigError) as e:
        s.run(1.0, measure_start_s=start)
    assert e.value.field == "measure_start_s"


def test_measure_start_at_either_end_of_the_run_is_accepted():
    s = Simulator(quad())
    assert s.run(1.0, measure_start_s=0.0).summary["samples_per_run"] == 100
    assert s.run(1.0, measure_start_s=1.0).summary["samples_per_run"] == 1


def test_a_scenario_measure_start_after_a_shorter_run_is_refused_naming_the_scenario_field():
    s = Simulator(quad(run={"measure_start_s": 5.0}))
    with pytest.raises(ConfigError) as e:
        s.run(1.0)
    assert e.value.field == "run.measure_start_s"


@pytest.mark.parametrize("call, field", [
    (lambda s: s.run("5"), "seconds"),
    (lambda s: s.run(1.0, telemetry_hz="100"), "telemetry_hz"),
    (lambda s: s.run(1.0, telemetry_hz=5e-324), "telemetry_hz"),
    (lambda s: s.run(1.0, measure_start_s="0"), "measure_start_s"),
    (lambda s: s.run(1.0, measure_start_s=10**400), "measure_start_s"),
    (lambda s: s.run(1.0, record=["full"]), "record"),
    (lambda s: s.run(1.0, controller=42), "controller"),
    (lambda s: s.run(1.0, controller=lambda st: 0, command=3), "command"),
    (lambda s: s.step(2**64), "steps"),
    (lambda s: s.step(1.5), "steps"),
    (lambda s: s.step_sample(0), "steps"),
    (lambda s: s.set_setpoint("abc"), "setpoint.position_m"),
    (lambda s: s.set_setpoint([0, 0, 1], yaw_deg="north"), "setpoint.yaw_deg"),
    (lambda s: s.set_setpoint([0, 0, 1], yaw_deg=[1, 2, 3]), "setpoint.yaw_deg"),
    (lambda s: s.set_manual(thrust=None), "manual.thrust"),
    (lambda s: s.set_manual(roll={"a": 1}), "manual.roll"),
    (lambda s: s.set_rotor_speeds([1, 2, 3, 4], servo_rad="x"), "servo_rad"),
    (lambda s: s.set_wrench("x"), "thrust_n"),
    (lambda s: s.set_wrench(1.0, torque_B_nm=[1, "a", 2]), "torque_B_nm"),
    (lambda s: s.set_control(42), "control"),
    (lambda s: s.steps_for(True), "seconds"),
])
def test_wrong_types_are_config_errors_naming_the_argument(call, field):
    s = Simulator(quad())
    with pytest.raises(ConfigError) as e:
        call(s)
    assert e.value.field == field, str(e.value)


@pytest.mark.parametrize("source", [42, None, b"f450", 3.5])
def test_a_scenario_of_the_wrong_type_is_a_config_error(source):
    with pytest.raises(ConfigError) as e:
        Simulator(source)
    assert e.value.field == "scenario"


def test_numpy_numbers_are_accepted_where_python_numbers_are():
    s = Simulator(quad(), n=np.int64(2), seed=np.uint64(3))
    r = s.run(np.float32(0.5), telemetry_hz=np.int64(50), measure_start_s=np.float64(0.1))
    assert r.data.shape[:2] == (2, 25)


# -- user controllers ------------------------------------------------------------------------------

@pytest.mark.parametrize("bad, what", [(float("nan"), "torque_y_nm"), (float("inf"), "torque_y_nm")])
def test_a_controller_returning_non_finite_values_is_an_error_naming_the_output(bad, what):
    s = Simulator(quad(), n=2)
    calls = []

    def controller(state):
        calls.append(state["t_s"])
        out = np.zeros((2, 4))
        out[:, 0] = 15.0
        if len(calls) == 3:
            out[1, 2] = bad
        return out

    with pytest.raises(SimulationError) as e:
        s.run(1.0, controller=controller)
    text = str(e.value)
    assert what in text and "vehicle 1" in text and ("nan" in text or "inf" in text)
    assert s.run(0.1).data.shape[1] == 10  # usable afterwards


def test_a_rotor_speed_controller_names_the_rotor():
    s = Simulator(quad())
    with pytest.raises(SimulationError, match="rotor3_speed_rad_s"):
        s.run(0.1, controller=lambda st: np.array([[500.0, 500.0, np.nan, 500.0]]), command="rotor_speeds")
    with pytest.raises(SimulationError, match="not an array of numbers"):
        s.run(0.1, controller=lambda st: [["a", "b", "c", "d"]], command="rotor_speeds")


# -- summaries -----------------------------------------------------------------------------------

def test_a_set_point_of_1e308_gives_a_summary_with_infinite_delta_not_a_traceback():
    s = Simulator(quad())
    s.set_setpoint([1e308, 1e308, 1.0])
    r = s.run(0.5)
    assert r.summary["measures"]["delta_pos_m"]["max"] == math.inf
    assert r.per_run()["delta_pos_m_max"][0] == math.inf


@pytest.mark.parametrize("path, value", [
    ("control.setpoint_position_m", [1e308, 1e308, 1.0]),
    ("initial.position_m", [1e308, 0.0, 0.0]),
    ("initial.body_rates_rad_s", [1e308, 0.0, 0.0]),
])
def test_extreme_scenario_values_are_refused_by_validation_or_give_a_summary(path, value):
    section, key = path.split(".")
    try:
        sc = quad(**{section: {key: value}})
    except ConfigError as e:  # a validation range: then it must name the field
        assert e.field.startswith(path)  # the vector, or its first bad component
        return
    r = Simulator(sc).run(0.5)
    assert set(r.summary["measures"]) == {"delta_att_rad_s", "delta_alt_m", "delta_pos_m"}
    assert r.per_run()["status"].shape == (1,)


def test_summaries_of_infinite_samples_are_inf_or_nan_without_warnings():
    x = np.array([1.0, 2.0, np.inf, np.inf, np.inf])
    s = summarize(x)
    assert s["max"] == math.inf and s["mean"] == math.inf and s["rms"] == math.inf
    assert s["median"] == math.inf and s["q1"] == 2.0
    assert s["whisker_low"] == 1.0 and s["whisker_high"] == math.inf  # the fences are ∓inf
    both = summarize(np.array([-np.inf, 0.0, np.inf]))
    assert both["median"] == 0.0 and math.isnan(both["q3"])  # 0 + (inf − 0)·t with numpy's lerp: undefined
    assert math.isnan(both["whisker_low"]) and math.isnan(both["mean"])
    all_inf = summarize(np.full(4, np.inf))
    assert all_inf["whisker_low"] == math.inf and all_inf["whisker_high"] == math.inf
    rows = summarize_rows(np.array([[1.0, 2.0, 3.0], [1e308, 1e308, -1e308]]))
    assert rows["median"][0] == 2.0 and rows["rms"][1] == math.inf
    # a finite window keeps the plain Tukey figures
    assert summarize(np.array([1.0, 2.0, 3.0, 4.0, 100.0]))["whisker_high"] == 4.0


@pytest.mark.parametrize("seconds", [0.0, 1e-300])
def test_a_run_of_no_samples_is_refused_naming_seconds(seconds):
    # the one run-length check (the same as `gustlab validate`): at least one telemetry period
    with pytest.raises(ConfigError) as e:
        Simulator(quad()).run(seconds)
    assert e.value.field == "seconds"


def test_a_study_seed_past_int64_is_refused_naming_the_field():
    from gustlab.study import study_from_dict

    spec = {"study": {"base": "thesis-quad", "seeds": 1, "settle_s": 0.1, "measure_s": 0.1, "seed": 2**63}}
    with pytest.raises(ConfigError) as e:
        study_from_dict(spec)
    assert "seed" in e.value.field
    spec["study"]["seed"] = 2**63 - 1
    study_from_dict(spec)
