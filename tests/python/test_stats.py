"""Summary statistics against independent definitions (numpy/scipy, hand-computed Tukey whiskers)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy import stats as sps

from gustlab.stats import summarize, summarize_rows


def test_known_data():
    x = np.array([1.0, 2.0, 3.0, 4.0, 100.0])
    s = summarize(x)
    assert s["median"] == 3.0 and s["q1"] == 2.0 and s["q3"] == 4.0
    assert s["whisker_high"] == 4.0  # 100 lies beyond q3 + 1.5·IQR = 7: an outlier
    assert s["whisker_low"] == 1.0
    assert s["max"] == 100.0
    assert s["rms"] == pytest.approx(np.sqrt(np.mean(x**2)))
    assert s["p95"] == pytest.approx(sps.scoreatpercentile(x, 95))


@given(st.lists(st.floats(-1e6, 1e6), min_size=1, max_size=60), st.integers(1, 4))
def test_rows_equal_one_at_a_time(values, rows):
    x = np.tile(np.array(values), (rows, 1)) * np.arange(1, rows + 1)[:, None]
    many = summarize_rows(x)
    for i in range(rows):
        one = summarize(x[i])
        for k, v in one.items():
            assert many[k][i] == pytest.approx(v, rel=1e-12, abs=1e-9)
    for k in ("whisker_low", "whisker_high"):
        assert np.all(many[k] >= many["q1"] - 1.5 * (many["q3"] - many["q1"]) - 1e-9)


def test_empty_window_is_nan():
    assert np.isnan(summarize(np.array([]))["median"])
