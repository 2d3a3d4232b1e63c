"""Group comparisons that fit the study's design.

* **Paired** (the study's cells share common random numbers: run i of every cell flies the wind of
  (seed, i)): the runs are blocks. Across groups the Friedman test on the complete blocks (run
  indices present in every tested group), effect size Kendall's W = χ²_F / (n(k − 1)); pairs: the
  Wilcoxon signed-rank test on the differences of matched runs (scipy defaults: zero differences
  dropped, exact or normal approximation chosen by scipy), effect size the matched-pairs
  rank-biserial r = (T₊ − T₋)/(T₊ + T₋) over the non-zero differences (r > 0: the second group
  larger), Holm-adjusted within the family. With two groups the omnibus test is that Wilcoxon test.
* **Independent**: Kruskal–Wallis and pairwise Mann–Whitney (:mod:`gustlab.report.stats`).
* **Deterministic replicates**: when every tested group's values are identical up to a relative
  spread of :data:`DETERMINISTIC_REL` (no random input reaches the runs), no test is run; the
  result says "deterministic: no test" and the group values speak for themselves.

|r| and W are worded with the same thresholds as Cliff's δ and ε² (see :mod:`gustlab.report.stats`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats as sps

from . import stats

#: Relative spread (max − min)/max(|median|, tiny) below which a group counts as deterministic.
DETERMINISTIC_REL = 1e-9

PAIRED_DESIGN = "paired"
INDEPENDENT_DESIGN = "independent"


@dataclass(frozen=True)
class Omnibus:
    """The test across all groups of one family."""

    test: str  # "Friedman", "Wilcoxon signed-rank", "Kruskal–Wallis", or "none"
    status: str  # "ok", "deterministic", "no variation", "too few groups"
    statistic: float  # χ²_F, T (Wilcoxon), H
    p: float
    df: int
    n: int  # blocks (paired) or runs (independent)
    k: int
    effect: float
    effect_name: str  # "Kendall's W", "rank-biserial r", "ε²"
    magnitude: str
    excluded_groups: tuple[Any, ...] = ()

    @property
    def significant(self) -> bool:
        return self.status == "ok" and self.p < stats.ALPHA

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["excluded_groups"] = list(self.excluded_groups)
        d["significant"] = self.significant
        return d


@dataclass(frozen=True)
class Pair:
    test: str  # "Wilcoxon signed-rank" or "Mann–Whitney"
    a: Any
    b: Any
    n_a: int
    n_b: int  # paired: both are the number of matched runs
    status: str  # "ok", "no variation", "too few runs", "deterministic"
    statistic: float
    p: float
    effect: float  # r > 0: b tends to larger values
    effect_name: str
    magnitude: str
    p_holm: float = float("nan")

    @property
    def significant(self) -> bool:
        return math.isfinite(self.p_holm) and self.p_holm < stats.ALPHA

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["significant"] = self.significant
        return d


Groups = Mapping[Any, tuple[np.ndarray, np.ndarray]]  # label → (run indices, values), finite values only


def is_deterministic(values: Mapping[Any, np.ndarray]) -> bool:
    """Every group with ≥ 2 values has (max − min) ≤ DETERMINISTIC_REL · max(|median|, 1e-300)."""
    tested = [np.asarray(v, float) for v in values.values() if np.asarray(v).size >= stats.MIN_TEST_N]
    if not tested:
        return False
    for v in tested:
        scale = max(abs(float(np.median(v))), 1e-300)
        if float(v.max() - v.min()) > DETERMINISTIC_REL * scale:
            return False
    return True


def kendall_w(chi2: float, n: int, k: int) -> float:
    """Kendall's W from Friedman's χ² over n blocks and k groups (NaN if undefined)."""
    if n < 1 or k < 2 or not math.isfinite(chi2):
        return float("nan")
    return float(chi2 / (n * (k - 1)))


def matched_rank_biserial(a: np.ndarray, b: np.ndarray) -> float:
    """(T₊ − T₋)/(T₊ + T₋) of the differences b − a with zeros dropped (ranks of |d|, average ties)."""
    d = np.asarray(b, float) - np.asarray(a, float)
    d = d[d != 0]
    if d.size == 0:
        return 0.0
    ranks = sps.rankdata(np.abs(d))
    t_plus, t_minus = float(ranks[d > 0].sum()), float(ranks[d < 0].sum())
    return (t_plus - t_minus) / (t_plus + t_minus)


def _matched(ga: tuple[np.ndarray, np.ndarray], gb: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    ia, va = ga
    ib, vb = gb
    common, xa, xb = np.intersect1d(np.asarray(ia), np.asarray(ib), return_indices=True)
    return np.asarray(va, float)[xa], np.asarray(vb, float)[xb]


def wilcoxon_pair(ga: tuple[np.ndarray, np.ndarray], gb: tuple[np.ndarray, np.ndarray], la: Any, lb: Any) -> Pair:
    """Two-sided Wilcoxon signed-rank test of the matched runs of two groups."""
    a, b = _matched(ga, gb)
    nan = float("nan")
    name, eff = "Wilcoxon signed-rank", "rank-biserial r"
    if a.size < stats.MIN_TEST_N:
        return Pair(name, la, lb, a.size, b.size, "too few runs", nan, nan, nan, eff, "undefined")
    if np.all(a == b):
        return Pair(name, la, lb, a.size, b.size, "no variation", 0.0, 1.0, 0.0, eff, "negligible")
    res = sps.wilcoxon(a, b, alternative="two-sided")
    r = matched_rank_biserial(a, b)
    return Pair(name, la, lb, a.size, b.size, "ok", float(res.statistic), float(res.pvalue), r, eff,
                stats.r_magnitude(r))


def _holm_pairs(pairs: list[Pair]) -> list[Pair]:
    adj = stats.holm([p.p if p.status == "ok" else float("nan") for p in pairs])
    out = []
    for p, pa in zip(pairs, adj):
        out.append(Pair(**{**asdict(p), "p_holm": 1.0 if p.status == "no variation" else float(pa)}))
    return out


def _deterministic(k: int, n: int, excluded: tuple[Any, ...], labels: list[Any]) -> tuple[Omnibus, list[Pair]]:
    nan = float("nan")
    omni = Omnibus("none", "deterministic", nan, nan, max(k - 1, 0), n, k, nan, "", "undefined", excluded)
    pairs = [Pair("none", a, b, 0, 0, "deterministic", nan, nan, nan, "", "undefined")
             for i, a in enumerate(labels) for b in labels[i + 1:]]
    return omni, pairs


def compare_paired(groups: Groups) -> tuple[Omnibus, list[Pair]]:
    """Friedman (k ≥ 3) or Wilcoxon (k = 2) on complete blocks, and pairwise Wilcoxon with Holm."""
    used = {k: v for k, v in groups.items() if np.asarray(v[1]).size >= stats.MIN_TEST_N}
    excluded = tuple(k for k in groups if k not in used)
    labels = list(used)
    nan = float("nan")
    if len(used) < 2:
        return (Omnibus("Friedman", "too few groups", nan, nan, 0, 0, len(used), nan, "Kendall's W", "undefined",
                        excluded), [])
    allv = np.concatenate([np.asarray(v[1], float) for v in used.values()])
    if np.all(allv == allv[0]):
        n_all = int(allv.size)
        return (Omnibus("Friedman", "no variation", nan, nan, len(used) - 1, n_all, len(used), nan, "Kendall's W",
                        "undefined", excluded),
                _holm_pairs([wilcoxon_pair(used[a], used[b], a, b) for i, a in enumerate(labels)
                             for b in labels[i + 1:]]))
    if is_deterministic({k: v[1] for k, v in used.items()}):
        return _deterministic(len(used), int(allv.size), excluded, labels)
    blocks = None
    for idx, _ in used.values():
        blocks = np.asarray(idx) if blocks is None else np.intersect1d(blocks, np.asarray(idx))
    assert blocks is not None
    matrix = []
    for idx, vals in used.values():
        pos = {int(r): j for j, r in enumerate(np.asarray(idx))}
        matrix.append(np.array([float(np.asarray(vals)[pos[int(r)]]) for r in blocks]))
    pairs = _holm_pairs([wilcoxon_pair(used[a], used[b], a, b) for i, a in enumerate(labels)
                         for b in labels[i + 1:]])
    n, k = int(blocks.size), len(used)
    if n < stats.MIN_TEST_N:
        return (Omnibus("Friedman", "too few groups", nan, nan, k - 1, n, k, nan, "Kendall's W", "undefined",
                        excluded), pairs)
    allv = np.concatenate(matrix)
    if np.all(allv == allv[0]) or all(np.array_equal(m, matrix[0]) for m in matrix):
        return (Omnibus("Friedman", "no variation", nan, nan, k - 1, n, k, nan, "Kendall's W", "undefined",
                        excluded), pairs)
    if k == 2:
        p0 = pairs[0]
        return (Omnibus("Wilcoxon signed-rank", "ok", p0.statistic, p0.p, 1, n, 2, p0.effect, p0.effect_name,
                        p0.magnitude, excluded), pairs)
    res = sps.friedmanchisquare(*matrix)
    w = kendall_w(float(res.statistic), n, k)
    return (Omnibus("Friedman", "ok", float(res.statistic), float(res.pvalue), k - 1, n, k, w, "Kendall's W",
                    stats.epsilon_sq_magnitude(w), excluded), pairs)


def compare_independent(groups: Groups) -> tuple[Omnibus, list[Pair]]:
    """Kruskal–Wallis and pairwise Mann–Whitney (Holm), unless the replicates are deterministic."""
    fam = {k: np.asarray(v[1], float) for k, v in groups.items()}
    labels = [k for k, v in fam.items() if v.size >= stats.MIN_TEST_N]
    excluded = tuple(k for k, v in fam.items() if v.size < stats.MIN_TEST_N)
    kw = stats.kruskal_wallis(fam)
    if kw.status == "ok" and is_deterministic(fam):
        return _deterministic(len(labels), sum(fam[k].size for k in labels), excluded, labels)
    omni = Omnibus("Kruskal–Wallis", kw.status, kw.h, kw.p, kw.df, kw.n, kw.k, kw.epsilon_sq, "ε²", kw.magnitude,
                   kw.excluded_groups)
    pairs = [Pair("Mann–Whitney", p.a, p.b, p.n_a, p.n_b, p.status, p.u, p.p, p.r, "rank-biserial r", p.magnitude,
                  p.p_holm) for p in stats.pairwise_mann_whitney(fam)]
    return omni, pairs


def compare(groups: Groups, design: str) -> tuple[Omnibus, list[Pair]]:
    """The comparison that fits ``design`` ("paired" or "independent")."""
    return compare_paired(groups) if design == PAIRED_DESIGN else compare_independent(groups)
