"""Statistics that fit the design (gustlab.report.design_stats, gustlab.report.extras) against
scipy on fixed data, and on synthetic studies with known answers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats as sps

from gustlab.report import build_report
from gustlab.report import design_stats as ds
from gustlab.report.extras import critical_level, critical_with_ci
from report_synth import write_study

A = np.array([1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30, 2.01])
B = np.array([0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29, 1.50])
C = np.array([1.20, 0.77, 1.11, 2.30, 1.41, 1.70, 1.33, 3.01, 1.26, 1.79])
RUNS = np.arange(10)


def _g(*cols):
    return {f"g{i}": (RUNS, c) for i, c in enumerate(cols)}


def test_friedman_and_kendall_w_match_scipy():
    omni, pairs = ds.compare_paired(_g(A, B, C))
    ref = sps.friedmanchisquare(A, B, C)
    assert omni.test == "Friedman" and omni.status == "ok"
    assert omni.statistic == pytest.approx(ref.statistic, rel=1e-14) and omni.p == pytest.approx(ref.pvalue, rel=1e-14)
    assert omni.effect == pytest.approx(ref.statistic / (10 * 2), rel=1e-14)  # Kendall's W = χ²/(n(k−1))
    assert omni.n == 10 and omni.df == 2


def test_pairwise_wilcoxon_with_holm_and_matched_rank_biserial_match_scipy():
    _, pairs = ds.compare_paired(_g(A, B, C))
    refs = [sps.wilcoxon(x, y) for x, y in ((A, B), (A, C), (B, C))]
    for p, ref in zip(pairs, refs):
        assert p.test == "Wilcoxon signed-rank"
        assert p.statistic == pytest.approx(ref.statistic) and p.p == pytest.approx(ref.pvalue, rel=1e-14)
    raw = sorted(r.pvalue for r in refs)
    holm = [min(1, 3 * raw[0]), max(min(1, 3 * raw[0]), min(1, 2 * raw[1]))]
    adjusted = sorted(p.p_holm for p in pairs)
    assert adjusted[0] == pytest.approx(holm[0], rel=1e-14) and adjusted[1] == pytest.approx(holm[1], rel=1e-14)
    # r = (T+ − T−)/(T+ + T−) of b − a, from scipy's ranks
    d = B - A
    ranks = sps.rankdata(np.abs(d))
    r = (ranks[d > 0].sum() - ranks[d < 0].sum()) / ranks.sum()
    assert pairs[0].effect == pytest.approx(r, rel=1e-14) and pairs[0].effect < 0


def test_paired_runs_are_matched_by_run_index_not_by_position():
    shuffled = np.random.default_rng(1).permutation(10)
    groups = {"a": (RUNS, A), "b": (shuffled, B[shuffled])}  # the same pairs, listed in another order
    p = ds.compare_paired(groups)[1][0]
    assert p.p == pytest.approx(sps.wilcoxon(A, B).pvalue, rel=1e-14)


def test_independent_design_uses_kruskal_wallis_and_mann_whitney():
    omni, pairs = ds.compare_independent(_g(A, B, C))
    assert omni.test == "Kruskal–Wallis" and omni.p == pytest.approx(sps.kruskal(A, B, C).pvalue, rel=1e-14)
    assert pairs[0].test == "Mann–Whitney" and pairs[0].p == pytest.approx(
        sps.mannwhitneyu(A, B, alternative="two-sided").pvalue, rel=1e-14)


def test_a_small_paired_effect_is_found_where_the_unpaired_test_sees_nothing():
    rng = np.random.default_rng(5)
    weather = rng.lognormal(0.0, 0.5, 30)  # run-to-run spread (the wind realisation) ≫ the effect
    groups = {tilt: (np.arange(30), weather * (1.0 + 0.018 * j) + rng.normal(0, 1e-4, 30))
              for j, tilt in enumerate((0, 10, 20, 30, 40))}
    paired, _ = ds.compare_paired(groups)
    unpaired, _ = ds.compare_independent(groups)
    assert paired.significant and paired.p < 1e-20 and paired.effect > 0.9
    assert not unpaired.significant and unpaired.p > 0.5


def test_deterministic_replicates_get_no_test():
    groups = {k: (RUNS, np.full(10, v)) for k, v in (("a", 0.1), ("b", 0.2), ("c", 0.3))}
    for compare in (ds.compare_paired, ds.compare_independent):
        omni, pairs = compare(groups)
        assert omni.status == "deterministic" and math.isnan(omni.p) and not omni.significant
        assert all(p.status == "deterministic" and not p.significant for p in pairs)
    # a spread of a few ulps (rounding) still counts as deterministic
    jitter = {k: (RUNS, v[1] * (1 + 1e-15 * np.arange(10))) for k, v in groups.items()}
    assert ds.compare_paired(jitter)[0].status == "deterministic"


def test_a_deterministic_study_reports_no_test(tmp_path):
    """A gust study without random wind: every seed flies the same; the report must not print a p value."""
    def deltas(labels, rng):
        g = labels["gust_mps"]
        return {"delta_att_rad_s": 0.01 * g, "delta_alt_m": 0.002 * g, "delta_pos_m": 0.05 * g}

    folder = write_study(tmp_path / "gust", {"gust_mps": [1.0, 2.0, 4.0]}, runs_per_cell=10, deltas=deltas)
    info = build_report(folder)
    assert all("deterministic: no test" in f for f in info["findings"])
    assert all("p =" not in f for f in info["findings"])
    assert all(a["omnibus"]["status"] == "deterministic" for a in info["analyses"])


def test_report_pairs_runs_when_the_study_says_common_random_numbers(tmp_path):
    rng = np.random.default_rng(2)
    weather = rng.lognormal(0, 0.5, 30)

    def deltas(labels, rng_):
        i = deltas.calls // 1 % 30
        deltas.calls += 1
        j = labels["tilt_deg"] // 10
        v = weather[i] * (1 + 0.02 * j)
        return {"delta_att_rad_s": v, "delta_alt_m": v, "delta_pos_m": v}

    deltas.calls = 0
    folder = write_study(tmp_path / "tilt", {"tilt_deg": [0, 10, 20]}, runs_per_cell=30, deltas=deltas)
    import json

    meta = json.loads((folder / "study.json").read_text())
    meta["design"] = "paired"
    (folder / "study.json").write_text(json.dumps(meta))
    info = build_report(folder)
    a = info["analyses"][0]
    assert a["design"] == "paired" and a["omnibus"]["test"] == "Friedman" and a["omnibus"]["significant"]
    assert "Friedman" in info["findings"][0] and "30 paired runs" in info["findings"][0]


def test_critical_level_with_a_sharp_threshold_and_its_ci():
    levels = np.arange(0.0, 16.0)
    held = np.tile(levels <= 8.0, (30, 1))  # every run holds up to 8 m/s and none above
    assert critical_level(levels, held.mean(axis=0)) == 8.0
    assert critical_with_ci(levels, held, paired=True, resamples=500) == (8.0, 8.0, 8.0)


def test_critical_level_with_a_spread_threshold_brackets_the_truth():
    rng = np.random.default_rng(11)
    levels = np.arange(0.0, 16.0)
    thresholds = rng.normal(9.0, 1.0, 200)  # run i holds while the wind ≤ its own threshold
    held = levels[None, :] <= thresholds[:, None]
    truth = math.floor(9.0 - 1.6448536269514722 * 1.0)  # the 5 % quantile of N(9, 1) is 7.36: level 7
    crit, lo, hi = critical_with_ci(levels, held, paired=True, resamples=500)
    assert crit == truth and lo <= truth <= hi and hi - lo <= 2.0
    # 95 % holding: at the critical level, at least 95 % held; one level up, fewer
    frac = held.mean(axis=0)
    assert frac[int(crit)] >= 0.95 and frac[int(crit) + 1] < 0.95


def test_critical_level_is_nan_when_even_the_calmest_level_fails():
    levels = np.array([0.0, 5.0])
    assert math.isnan(critical_level(levels, np.array([0.5, 0.2])))


def test_rejection_bandwidth_of_a_known_band_pass_gain():
    from gustlab.report.extras import _bandwidth

    f = np.logspace(-2, 2, 81)
    b = _bandwidth(f, f / (1 + f ** 2))  # peak 1/2 at 1 Hz; within 3 dB on [√2 − 1, √2 + 1]
    assert b["peak_hz"] == pytest.approx(1.0) and b["peak_gain"] == pytest.approx(0.5)
    assert b["bandwidth_hz"] == pytest.approx(math.sqrt(2) - 1, rel=2e-3)
    assert b["band_high_hz"] == pytest.approx(math.sqrt(2) + 1, rel=2e-3)
    unresolved = _bandwidth(f[40:], (f / (1 + f ** 2))[40:])  # the sweep starts at the peak
    assert math.isnan(unresolved["bandwidth_hz"]) and "not resolved" in unresolved["bandwidth_text"]
