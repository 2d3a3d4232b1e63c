"""Statistics of the study report, checked against scipy, statsmodels (if installed) and hand-worked values."""

import math

import numpy as np
import pytest
from scipy import stats as sps

from gustlab.report import stats

A = [0.31, 0.28, 0.35, 0.40, 0.22, 0.29, 0.33, 0.30]
B = [0.45, 0.38, 0.51, 0.47, 0.36, 0.49, 0.42]
C = [0.29, 0.41, 0.37, 0.33, 0.30, 0.35, 0.44, 0.39, 0.31]


def test_kruskal_wallis_matches_scipy_on_known_data():
    res = stats.kruskal_wallis({"a": A, "b": B, "c": C})
    ref = sps.kruskal(A, B, C)
    assert res.status == "ok"
    assert res.h == pytest.approx(ref.statistic, rel=1e-12)
    assert res.p == pytest.approx(ref.pvalue, rel=1e-12)
    assert (res.df, res.n, res.k) == (2, 24, 3)
    assert res.epsilon_sq == pytest.approx(ref.statistic * 25 / (24 ** 2 - 1), rel=1e-12)
    assert res.significant == (ref.pvalue < 0.05)


def test_epsilon_squared_hand_example():
    # groups 1..3, 4..6, 7..9: rank sums 6, 15, 24 → H = 12/(9·10)·(36+225+576)/3 − 3·10 = 7.2
    res = stats.kruskal_wallis({1: [1, 2, 3], 2: [4, 5, 6], 3: [7, 8, 9]})
    assert res.h == pytest.approx(7.2)
    assert res.epsilon_sq == pytest.approx(7.2 * 10 / 80)  # = 0.9
    assert stats.epsilon_squared(7.2, 9) == pytest.approx(0.9)
    assert res.magnitude == "large"


@pytest.mark.parametrize("e2, word", [(0.0, "negligible"), (0.0099, "negligible"), (0.01, "small"),
                                      (0.079, "small"), (0.08, "medium"), (0.2599, "medium"), (0.26, "large"),
                                      (float("nan"), "undefined")])
def test_epsilon_squared_wording_thresholds(e2, word):
    assert stats.epsilon_sq_magnitude(e2) == word


@pytest.mark.parametrize("r, word", [(0.1, "negligible"), (-0.2, "small"), (0.4, "medium"), (-0.9, "large")])
def test_rank_biserial_wording_uses_the_absolute_value(r, word):
    assert stats.r_magnitude(r) == word


def test_mann_whitney_matches_scipy_and_rank_biserial_sign_convention():
    res = stats.mann_whitney(A, B, "A", "B")
    ref = sps.mannwhitneyu(A, B, alternative="two-sided")
    assert res.u == pytest.approx(ref.statistic)
    assert res.p == pytest.approx(ref.pvalue, rel=1e-12)
    assert res.r == pytest.approx(1 - 2 * ref.statistic / (len(A) * len(B)))
    # r is Cliff's δ of the second group over the first: P(b > a) − P(a > b)
    cliff = np.mean([np.sign(b - a) for a in A for b in B])
    assert res.r == pytest.approx(cliff)
    assert res.r > 0  # B is larger
    # hand example: every b above every a → U₁ = 0, r = +1
    hand = stats.mann_whitney([1, 2, 3], [4, 5, 6])
    assert hand.u == 0 and hand.r == 1.0 and hand.magnitude == "large"
    assert stats.mann_whitney([4, 5, 6], [1, 2, 3]).r == -1.0


def test_holm_hand_example():
    # sorted 0.005·4 = 0.02, 0.01·3 = 0.03, 0.03·2 = 0.06, 0.04·1 = 0.04 → running max 0.06
    assert stats.holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    assert stats.holm([0.5, 0.6]) == [1.0, 1.0]  # capped at 1
    out = stats.holm([0.01, float("nan"), 0.02])  # NaN stays NaN and does not count towards m
    assert out[0] == pytest.approx(0.02) and math.isnan(out[1]) and out[2] == pytest.approx(0.02)
    assert stats.holm([]) == []


def test_holm_matches_statsmodels():
    from statsmodels.stats import multitest  # installed by the test extra; an independent Holm reference
    rng = np.random.default_rng(3)
    for m in (1, 2, 5, 15, 40):
        p = rng.uniform(0, 0.2, m) ** 2
        ref = multitest.multipletests(p, alpha=0.05, method="holm")[1]
        assert stats.holm(p) == pytest.approx(ref, rel=1e-12, abs=1e-15)


def test_pairwise_applies_holm_within_the_family():
    pairs = stats.pairwise_mann_whitney({"a": A, "b": B, "c": C})
    assert [(p.a, p.b) for p in pairs] == [("a", "b"), ("a", "c"), ("b", "c")]
    raw = [sps.mannwhitneyu(x, y, alternative="two-sided").pvalue for x, y in [(A, B), (A, C), (B, C)]]
    assert [p.p for p in pairs] == pytest.approx(raw)
    assert [p.p_holm for p in pairs] == pytest.approx(stats.holm(raw))


def test_bootstrap_median_ci_contains_the_median_and_is_reproducible():
    x = np.random.default_rng(11).lognormal(0, 0.5, 30)
    a, b = stats.median_ci(x), stats.median_ci(x)
    assert a.method == "percentile bootstrap" and a.n == 30
    assert a.median == pytest.approx(np.median(x))
    assert a.low <= a.median <= a.high and a.low < a.high
    assert (a.low, a.high) == (b.low, b.high)  # fixed seed: bit-for-bit the same
    ref = sps.bootstrap((x,), np.median, confidence_level=0.95, n_resamples=stats.BOOTSTRAP_RESAMPLES,
                        method="percentile", vectorized=True,
                        **{stats._SEED_KW: np.random.default_rng(stats.BOOTSTRAP_SEED)}).confidence_interval
    assert (a.low, a.high) == (ref.low, ref.high)


def test_bootstrap_small_and_degenerate_groups():
    empty = stats.median_ci([])
    assert empty.method == "empty" and math.isnan(empty.median)
    one = stats.median_ci([0.3])
    assert one.median == 0.3 and math.isnan(one.low) and one.method == "too few runs"
    two = stats.median_ci([0.3, 0.5])
    assert two.median == pytest.approx(0.4) and math.isnan(two.high)
    same = stats.median_ci([0.2] * 6)
    assert (same.median, same.low, same.high, same.method) == (0.2, 0.2, 0.2, "no variation")
    nan = stats.median_ci([0.1, float("nan"), 0.3, 0.2])  # non-finite values are dropped
    assert nan.n == 3 and nan.median == pytest.approx(0.2)


def test_degenerate_kruskal_wallis_cases_do_not_raise():
    same = stats.kruskal_wallis({1: [0.5] * 4, 2: [0.5] * 5})
    assert same.status == "no variation" and math.isnan(same.p) and not same.significant
    one = stats.kruskal_wallis({1: A})
    assert one.status == "too few groups" and one.k == 1
    none = stats.kruskal_wallis({})
    assert none.status == "too few groups"
    small = stats.kruskal_wallis({1: A, 2: B, 3: [0.9]})  # a group with one run is not tested
    assert small.status == "ok" and small.excluded_groups == (3,) and small.k == 2
    assert small.h == pytest.approx(sps.kruskal(A, B).statistic)
    starved = stats.kruskal_wallis({1: A, 2: [0.9], 3: []})
    assert starved.status == "too few groups" and starved.excluded_groups == (2, 3)


def test_degenerate_pairs_do_not_raise():
    few = stats.mann_whitney([0.1], [0.2, 0.3])
    assert few.status == "too few runs" and math.isnan(few.p)
    same = stats.mann_whitney([0.1] * 3, [0.1] * 4)
    assert same.status == "no variation" and same.p == 1.0 and same.r == 0.0
    pairs = stats.pairwise_mann_whitney({1: [0.1] * 3, 2: [0.1] * 3, 3: [0.4]})
    assert [p.status for p in pairs] == ["no variation", "too few runs", "too few runs"]
    assert pairs[0].p_holm == 1.0 and math.isnan(pairs[1].p_holm)
