"""Per-run summary statistics of a measure (thesis §7.2 box plots, plus the figures a paper needs).

Whiskers follow Tukey: the most extreme samples within 1.5·IQR of the quartiles, as in the
box-whisker plots of thesis Figs. 19–24. Quantiles use numpy's default (linear) method.

Infinite samples (a vehicle sent to a set-point of 1e308 m) are statistics like any other: the
quantiles, max, mean and RMS they reach become ±inf or NaN (inf − inf), and a whisker with no
sample inside its fence (an infinite IQR) is NaN. Nothing raises and nothing warns.
"""

from __future__ import annotations

import numpy as np

STAT_NAMES = ("mean", "median", "q1", "q3", "whisker_low", "whisker_high", "p95", "max", "rms")


def _quantiles(x: np.ndarray, probs: list[float]) -> np.ndarray:
    """Linear quantiles of each row; where both neighbours are the same infinity, that infinity
    (the interpolation a + (b − a)·t gives NaN there)."""
    q = np.quantile(x, probs, axis=1)
    bad = np.isnan(q) & ~np.isnan(x).any(axis=1)
    if bad.any():
        lo = np.quantile(x, probs, axis=1, method="lower")
        hi = np.quantile(x, probs, axis=1, method="higher")
        q = np.where(bad & (lo == hi), lo, q)
    return q


def summarize(samples: np.ndarray) -> dict[str, float]:
    """Statistics of a 1-D array of samples (NaN for an empty window)."""
    x = np.asarray(samples, dtype=float).ravel()
    return {k: float(v[0]) for k, v in summarize_rows(x[None, :]).items()}


def summarize_rows(samples: np.ndarray) -> dict[str, np.ndarray]:
    """Statistics of each row of a 2-D array (runs × samples), vectorised over runs."""
    x = np.asarray(samples, dtype=float)
    if x.ndim != 2:
        raise ValueError(f"samples: expected a 2-D array (runs, samples), got shape {x.shape}")
    if x.shape[1] == 0:
        nan = np.full(x.shape[0], np.nan)
        return {k: nan.copy() for k in STAT_NAMES}
    with np.errstate(invalid="ignore", over="ignore"):  # inf samples: inf − inf and x² overflow
        q1, med, q3, p95 = _quantiles(x, [0.25, 0.5, 0.75, 0.95])
        iqr = q3 - q1
        lo_fence = (q1 - 1.5 * iqr)[:, None]
        hi_fence = (q3 + 1.5 * iqr)[:, None]
        in_low, in_high = x >= lo_fence, x <= hi_fence
        # no sample inside a fence (NaN from an infinite IQR): no whisker, unless every sample is
        # the same value (the same infinity)
        same = np.where(np.all(x == x[:, :1], axis=1), x[:, 0], np.nan)
        low = np.where(in_low.any(axis=1), np.where(in_low, x, np.inf).min(axis=1), same)
        high = np.where(in_high.any(axis=1), np.where(in_high, x, -np.inf).max(axis=1), same)
        return {
            "mean": x.mean(axis=1),
            "median": med,
            "q1": q1,
            "q3": q3,
            "whisker_low": low,
            "whisker_high": high,
            "p95": p95,
            "max": x.max(axis=1),
            "rms": np.sqrt(np.mean(x * x, axis=1)),
        }
