"""Group comparisons for the study report: Kruskal–Wallis, pairwise Mann–Whitney with Holm,
effect sizes and bootstrap confidence intervals of medians.

Conventions (stated once, used everywhere in the report):

* α = 0.05; a p value below α is "significant".
* Kruskal–Wallis effect size ε² = H·(n+1)/(n²−1) = H/(n−1) (Tomczak & Tomczak 2014), n = runs in
  all tested groups. Wording (Rea & Parker 1992, as commonly used): ε² < 0.01 negligible,
  < 0.08 small, < 0.26 medium, else large.
* Pairwise: two-sided Mann–Whitney U (scipy ``method="auto"``), U = U₁ of the first group
  (pairs with a > b, ties counted ½). Rank-biserial r = 1 − 2U₁/(n₁·n₂) = P(b > a) − P(a > b),
  i.e. Cliff's δ of the *second* group over the first: r > 0 means the second group tends to
  larger δ (less stable). |r| wording (Romano et al. 2006, thresholds for Cliff's δ):
  < 0.147 negligible, < 0.33 small, < 0.474 medium, else large.
* p values of the pairs of one family (one measure × axis × panel) are Holm–Bonferroni adjusted.
* Medians carry a percentile-bootstrap 95 % CI (scipy.stats.bootstrap, 9999 resamples, fixed seed
  :data:`BOOTSTRAP_SEED`, so a report is reproducible bit for bit).

Degenerate cases never raise:

* a group with fewer than :data:`MIN_TEST_N` (2) runs takes no part in the tests ("too few runs");
* fewer than two groups left → Kruskal–Wallis status ``"too few groups"``;
* every value identical → status ``"no variation"`` (H undefined; reported as such);
* a median CI needs at least :data:`MIN_CI_N` (3) runs; with identical values the CI is the value.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats as sps

ALPHA = 0.05
MIN_TEST_N = 2
MIN_CI_N = 3
BOOTSTRAP_SEED = 20_240_612
BOOTSTRAP_RESAMPLES = 9999
CONFIDENCE = 0.95

EPSILON_SQ_THRESHOLDS = ((0.01, "negligible"), (0.08, "small"), (0.26, "medium"))
CLIFF_DELTA_THRESHOLDS = ((0.147, "negligible"), (0.33, "small"), (0.474, "medium"))

__all__ = [
    "ALPHA", "MIN_TEST_N", "MIN_CI_N", "BOOTSTRAP_SEED", "BOOTSTRAP_RESAMPLES", "CONFIDENCE",
    "KruskalResult", "PairResult", "MedianCI",
    "epsilon_squared", "epsilon_sq_magnitude", "r_magnitude", "rank_biserial",
    "kruskal_wallis", "mann_whitney", "pairwise_mann_whitney", "holm", "median_ci",
]


def _clean(x: Sequence[float] | np.ndarray) -> np.ndarray:
    a = np.asarray(x, dtype=float).ravel()
    return a[np.isfinite(a)]


def _magnitude(value: float, thresholds: tuple[tuple[float, str], ...]) -> str:
    if not math.isfinite(value):
        return "undefined"
    for limit, word in thresholds:
        if value < limit:
            return word
    return "large"


def epsilon_squared(h: float, n: int) -> float:
    """ε² = H·(n+1)/(n²−1) for the Kruskal–Wallis H over n observations (NaN for n < 2)."""
    if n < 2 or not math.isfinite(h):
        return float("nan")
    return float(h * (n + 1) / (n * n - 1))


def epsilon_sq_magnitude(eps2: float) -> str:
    """Wording of ε²: negligible (< 0.01), small (< 0.08), medium (< 0.26), large."""
    return _magnitude(eps2, EPSILON_SQ_THRESHOLDS)


def r_magnitude(r: float) -> str:
    """Wording of |r| (= |Cliff's δ|): negligible (< 0.147), small (< 0.33), medium (< 0.474), large."""
    return _magnitude(abs(r), CLIFF_DELTA_THRESHOLDS)


def rank_biserial(u1: float, n1: int, n2: int) -> float:
    """r = 1 − 2U₁/(n₁n₂): positive when the second sample tends to be larger."""
    if n1 == 0 or n2 == 0:
        return float("nan")
    return float(1.0 - 2.0 * u1 / (n1 * n2))


@dataclass(frozen=True)
class KruskalResult:
    """Kruskal–Wallis across groups. ``status`` is "ok", "no variation" or "too few groups"."""

    status: str
    h: float
    p: float
    df: int
    n: int
    k: int
    epsilon_sq: float
    magnitude: str
    excluded_groups: tuple[Any, ...] = ()  # labels of groups with < MIN_TEST_N runs

    @property
    def significant(self) -> bool:
        return self.status == "ok" and self.p < ALPHA

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["excluded_groups"] = list(self.excluded_groups)
        d["significant"] = self.significant
        return d


def kruskal_wallis(groups: Mapping[Any, Sequence[float] | np.ndarray]) -> KruskalResult:
    """Kruskal–Wallis H test over the groups (label → values; non-finite values are dropped)."""
    clean = {k: _clean(v) for k, v in groups.items()}
    used = {k: v for k, v in clean.items() if v.size >= MIN_TEST_N}
    excluded = tuple(k for k, v in clean.items() if v.size < MIN_TEST_N)
    n = int(sum(v.size for v in used.values()))
    k = len(used)
    nan = float("nan")
    if k < 2:
        return KruskalResult("too few groups", nan, nan, max(k - 1, 0), n, k, nan, "undefined", excluded)
    allv = np.concatenate(list(used.values()))
    if np.all(allv == allv[0]):
        return KruskalResult("no variation", nan, nan, k - 1, n, k, nan, "undefined", excluded)
    res = sps.kruskal(*used.values())
    h, p = float(res.statistic), float(res.pvalue)
    e2 = epsilon_squared(h, n)
    return KruskalResult("ok", h, p, k - 1, n, k, e2, epsilon_sq_magnitude(e2), excluded)


@dataclass(frozen=True)
class PairResult:
    """One two-sided Mann–Whitney comparison ``a`` vs ``b`` (``p_holm`` filled in per family)."""

    a: Any
    b: Any
    n_a: int
    n_b: int
    status: str  # "ok", "no variation", "too few runs"
    u: float
    p: float
    r: float
    magnitude: str
    p_holm: float = float("nan")

    @property
    def significant(self) -> bool:
        return math.isfinite(self.p_holm) and self.p_holm < ALPHA

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["significant"] = self.significant
        return d


def mann_whitney(a: Sequence[float] | np.ndarray, b: Sequence[float] | np.ndarray, la: Any = "a", lb: Any = "b") -> PairResult:
    """Two-sided Mann–Whitney U of ``a`` vs ``b`` with rank-biserial r (see module docstring)."""
    x, y = _clean(a), _clean(b)
    nan = float("nan")
    if x.size < MIN_TEST_N or y.size < MIN_TEST_N:
        return PairResult(la, lb, x.size, y.size, "too few runs", nan, nan, nan, "undefined")
    both = np.concatenate([x, y])
    if np.all(both == both[0]):
        u = x.size * y.size / 2.0
        return PairResult(la, lb, x.size, y.size, "no variation", u, 1.0, 0.0, "negligible")
    res = sps.mannwhitneyu(x, y, alternative="two-sided")
    u = float(res.statistic)
    r = rank_biserial(u, x.size, y.size)
    return PairResult(la, lb, x.size, y.size, "ok", u, float(res.pvalue), r, r_magnitude(r))


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm–Bonferroni step-down adjusted p values, in the input order.

    With the m finite p values sorted ascending p₍₁₎ ≤ … ≤ p₍ₘ₎, the adjusted value of p₍ᵢ₎ is
    max_{j ≤ i} min(1, (m − j + 1)·p₍ⱼ₎). NaN inputs stay NaN and do not count towards m.
    """
    p = np.asarray(pvalues, dtype=float)
    out = np.full(p.shape, np.nan)
    idx = np.flatnonzero(np.isfinite(p))
    m = idx.size
    if m == 0:
        return out.tolist()
    order = idx[np.argsort(p[idx], kind="stable")]
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p[i]))
        out[i] = running
    return out.tolist()


def pairwise_mann_whitney(groups: Mapping[Any, Sequence[float] | np.ndarray]) -> list[PairResult]:
    """Every pair (in label order, a before b) with Holm-adjusted p over the testable pairs."""
    labels = list(groups)
    pairs = [mann_whitney(groups[a], groups[b], a, b) for i, a in enumerate(labels) for b in labels[i + 1:]]
    adj = holm([pr.p if pr.status == "ok" else float("nan") for pr in pairs])
    out = []
    for pr, pa in zip(pairs, adj):
        if pr.status == "no variation":
            pa = 1.0
        out.append(PairResult(**{**asdict(pr), "p_holm": float(pa)}))
    return out


@dataclass(frozen=True)
class MedianCI:
    """Median of a group with its bootstrap CI (NaN bounds when the group is too small)."""

    n: int
    median: float
    low: float
    high: float
    method: str  # "percentile bootstrap", "no variation", "too few runs", "empty"

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


_BOOT_PARAMS = inspect.signature(sps.bootstrap).parameters
_SEED_KW = "rng" if "rng" in _BOOT_PARAMS else "random_state"


def median_ci(values: Sequence[float], confidence: float = CONFIDENCE, n_resamples: int = BOOTSTRAP_RESAMPLES,
              seed: int = BOOTSTRAP_SEED) -> MedianCI:
    """Median with a percentile-bootstrap CI, reproducible through the fixed ``seed``."""
    x = _clean(values)
    nan = float("nan")
    if x.size == 0:
        return MedianCI(0, nan, nan, nan, "empty")
    med = float(np.median(x))
    if x.size < MIN_CI_N:
        return MedianCI(x.size, med, nan, nan, "too few runs")
    if np.all(x == x[0]):
        return MedianCI(x.size, med, med, med, "no variation")
    res = sps.bootstrap((x,), np.median, confidence_level=confidence, n_resamples=n_resamples,
                        method="percentile", vectorized=True, **{_SEED_KW: np.random.default_rng(seed)})
    ci = res.confidence_interval
    return MedianCI(x.size, med, float(ci.low), float(ci.high), "percentile bootstrap")

