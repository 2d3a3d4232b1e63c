"""Per-run summary statistics of a measure (thesis §7.2 box plots, plus the figures a paper needs).

Whiskers follow Tukey: the most extreme samples within 1.5·IQR of the quartiles, as in the
box-whisker plots of thesis Figs. 19–24. Quantiles use numpy's default (linear) method.
"""

from __future__ import annotations

import numpy as np

STAT_NAMES = ("mean", "median", "q1", "q3", "whisker_low", "whisker_high", "p95", "max", "rms")


def summarize(samples: np.ndarray) -> dict[str, float]:
    """Statistics of a 1-D array of samples (NaN for an empty window)."""
    x = np.asarray(samples, dtype=float).ravel()
    if x.size == 0:
        return {k: float("nan") for k in STAT_NAMES}
    q1, med, q3, p95 = np.quantile(x, [0.25, 0.5, 0.75, 0.95])
    iqr = q3 - q1
    inside_low = x[x >= q1 - 1.5 * iqr]
    inside_high = x[x <= q3 + 1.5 * iqr]
    return {
        "mean": float(x.mean()),
        "median": float(med),
        "q1": float(q1),
        "q3": float(q3),
        "whisker_low": float(inside_low.min()),
        "whisker_high": float(inside_high.max()),
        "p95": float(p95),
        "max": float(x.max()),
        "rms": float(np.sqrt(np.mean(x * x))),
    }


def summarize_rows(samples: np.ndarray) -> dict[str, np.ndarray]:
    """Statistics of each row of a 2-D array (runs × samples), vectorised over runs."""
    x = np.asarray(samples, dtype=float)
    if x.ndim != 2:
        raise ValueError(f"samples: expected a 2-D array (runs, samples), got shape {x.shape}")
    if x.shape[1] == 0:
        nan = np.full(x.shape[0], np.nan)
        return {k: nan.copy() for k in STAT_NAMES}
    q1, med, q3, p95 = np.quantile(x, [0.25, 0.5, 0.75, 0.95], axis=1)
    iqr = q3 - q1
    lo_fence = (q1 - 1.5 * iqr)[:, None]
    hi_fence = (q3 + 1.5 * iqr)[:, None]
    return {
        "mean": x.mean(axis=1),
        "median": med,
        "q1": q1,
        "q3": q3,
        "whisker_low": np.where(x >= lo_fence, x, np.inf).min(axis=1),
        "whisker_high": np.where(x <= hi_fence, x, -np.inf).max(axis=1),
        "p95": p95,
        "max": x.max(axis=1),
        "rms": np.sqrt(np.mean(x * x, axis=1)),
    }
