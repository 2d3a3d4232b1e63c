"""Per-run study measures on signals with known answers (gustlab.study.flight_metrics)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gustlab.stats import summarize_rows
from gustlab.study import flight_metrics as fm


def _signals(seed: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 10.0, 1001)
    e = np.stack([0.3 + 0.05 * np.sin(2 * np.pi * t) + 0.01 * rng.standard_normal(t.size),
                  -0.1 + 0.2 * rng.standard_normal(t.size)], axis=1)
    return np.stack([e, 0.5 * e[::-1]])  # (2 runs, T, 2 components)


def test_offset_and_fluctuation_sum_back_to_the_error_rms_exactly():
    e = _signals()
    s = fm.offset_fluctuation(e)
    np.testing.assert_allclose(s["error_rms"] ** 2, s["offset"] ** 2 + s["fluctuation"] ** 2, rtol=1e-13)
    np.testing.assert_allclose(s["offset"], np.linalg.norm(e.mean(axis=1), axis=1), rtol=1e-14)
    np.testing.assert_allclose(s["fluctuation"] ** 2, e.var(axis=1).sum(axis=1), rtol=1e-13)


def test_one_component_split_is_the_delta_statistics_it_came_from():
    e = _signals()[:, :, 0]  # altitude error: δ_alt = |e|
    s = fm.offset_fluctuation(e)
    delta = summarize_rows(np.abs(e))
    np.testing.assert_allclose(s["error_rms"], delta["rms"], rtol=1e-14)  # rms(δ_alt) = error_rms
    np.testing.assert_allclose(s["error_rms"] ** 2, s["offset"] ** 2 + s["fluctuation"] ** 2, rtol=1e-13)
    # the error never changes sign here, so the offset is the mean of δ
    np.testing.assert_allclose(s["offset"], delta["mean"], rtol=1e-13)


def test_two_component_error_rms_is_bounded_by_the_l1_delta_rms():
    e = _signals()
    s = fm.offset_fluctuation(e)
    rms_l1 = summarize_rows(np.abs(e).sum(axis=2))["rms"]
    assert np.all(rms_l1 / math.sqrt(2) <= s["error_rms"] + 1e-15) and np.all(s["error_rms"] <= rms_l1 + 1e-15)


def test_a_constant_offset_has_no_fluctuation_and_a_zero_mean_sine_no_offset():
    t = np.linspace(0, 4, 400, endpoint=False)
    const = fm.offset_fluctuation(np.full((1, 400), -0.366))
    assert const["offset"][0] == pytest.approx(0.366, abs=1e-15) and const["fluctuation"][0] < 1e-15
    sine = fm.offset_fluctuation(np.sin(2 * np.pi * t)[None, :])
    assert sine["offset"][0] < 1e-12 and sine["fluctuation"][0] == pytest.approx(1 / math.sqrt(2), rel=1e-12)


def test_offset_drift_sees_a_converging_offset():
    t = np.linspace(0, 30, 3000)
    converging = (0.5 * np.exp(-t / 10.0))[None, :]
    assert fm.offset_drift(converging)[0] > 0.1
    assert fm.offset_drift(np.full((1, 3000), 0.5))[0] == 0.0


def test_first_exit_from_the_station_is_timed():
    t = np.arange(0, 10, 0.01)
    dist = np.vstack([0.5 * t, np.full(t.size, 1.0)])  # run 0 leaves a 2 m radius at t = 4 s
    at = fm.first_true_time(dist > 2.0, t)
    assert at[0] == pytest.approx(4.01, abs=1e-9) and math.isnan(at[1])


def test_saturation_needs_one_stretch_longer_than_the_limit():
    t = np.arange(0, 10, 0.1)
    flag = np.zeros((3, t.size), bool)
    flag[0, 10:35] = True  # 2.5 s in one stretch: saturated when the stretch passes 2 s
    flag[1, 10:25] = True
    flag[1, 30:45] = True  # two 1.5 s stretches: not saturated
    longest, onset = fm.saturation_onset(flag, t, 2.0)
    assert longest.tolist() == pytest.approx([2.5, 1.5, 0.0])
    assert onset[0] == pytest.approx(t[10 + 20]) and math.isnan(onset[1]) and math.isnan(onset[2])


def test_tilt_from_roll_and_pitch():
    assert fm.tilt_deg(np.radians(25.0), 0.0) == pytest.approx(25.0)
    assert fm.tilt_deg(np.radians(30.0), np.radians(40.0)) == pytest.approx(
        math.degrees(math.acos(math.cos(math.radians(30)) * math.cos(math.radians(40)))))


def test_event_metrics_peak_and_recovery_of_a_known_response():
    t = np.arange(0, 20, 0.01)
    ev = 5.0
    base = 0.1
    # δ rises after the event to 0.1 + 1 at 6 s, then decays exponentially with τ = 1 s
    d = np.where(t < ev, base, base + np.where(t < 6.0, (t - ev), np.exp(-(t - 6.0))))
    m = fm.event_metrics(t, d[None, :], ev, 20.0, recovery_fraction=0.1)
    assert m["level"][0] == pytest.approx(base)
    assert m["peak"][0] == pytest.approx(base + 1.0, abs=1e-9)
    assert m["peak_time_s"][0] == pytest.approx(1.0, abs=0.011)
    # within level + 0.1·(peak − level) from exp(−(t − 6)) ≤ 0.1: t = 6 + ln 10
    assert m["recovery_s"][0] == pytest.approx(1.0 + math.log(10.0), abs=0.011)


def test_event_metrics_not_recovered_is_nan():
    t = np.arange(0, 10, 0.01)
    d = np.where(t < 5, 0.0, 1.0)[None, :]  # steps up and stays
    assert math.isnan(fm.event_metrics(t, d, 5.0, 10.0)["recovery_s"][0])


@pytest.mark.parametrize("f", [0.05, 0.3, 2.0, 5.0])
def test_frequency_response_of_a_known_linear_response(f):
    t = np.arange(1, 4001) * 0.01  # as recorded: a sample after each 10 ms, the last at 40 s
    gain, phase = 0.37, -63.0
    u = -1.5 * np.cos(2 * np.pi * f * t)
    y = -1.5 * gain * np.cos(2 * np.pi * f * t + math.radians(phase)) + 0.2  # an offset must not leak in
    r = fm.frequency_response(t, u[None, :], y[None, :], f, 10.0, 40.0)
    assert r["gain_m_per_mps"][0] == pytest.approx(gain, rel=1e-9)
    assert r["phase_deg"][0] == pytest.approx(phase, abs=1e-7)
    assert r["wind_amplitude_mps"][0] == pytest.approx(1.5, rel=1e-9)


def test_frequency_response_needs_a_whole_period():
    t = np.arange(0, 40, 0.01)
    r = fm.frequency_response(t, np.ones((1, t.size)), np.ones((1, t.size)), 0.02, 10.0, 40.0)
    assert math.isnan(r["gain_m_per_mps"][0])
