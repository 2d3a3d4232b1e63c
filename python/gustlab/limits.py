"""Run-time limits: the memory a batch and its telemetry may take, engine threads, integer sizes.

A run is refused *before* anything is allocated when its estimated memory exceeds the limit:
by default 80 % of the memory available when the run starts (``psutil``), or the byte count in
the environment variable ``GUSTLAB_MEMORY_LIMIT_BYTES``. The error gives the figure, the limit and
what lowers it. Engine threads are bounded by the cores this process may use.
"""

from __future__ import annotations

import os

from .errors import ConfigError

__all__ = ["MEMORY_LIMIT_ENV", "U64_MAX", "memory_limit", "max_threads", "format_bytes",
           "check_batch_memory", "check_run_memory"]

MEMORY_LIMIT_ENV = "GUSTLAB_MEMORY_LIMIT_BYTES"
#: Share of the available memory a run may take.
MEMORY_FRACTION = 0.8
#: Peak memory of a run as a multiple of its telemetry buffer: the engine's buffer plus one copy
#: (the measurement window of the summary, or the long table ``gustlab fly --out`` writes).
TELEMETRY_COPIES = 2
U64_MAX = 2**64 - 1


def memory_limit() -> tuple[int, str]:
    """(bytes a run may take, where that figure comes from)."""
    text = os.environ.get(MEMORY_LIMIT_ENV)
    if text is not None:
        try:
            value = int(float(text))
        except ValueError:
            value = -1
        if value <= 0:
            raise ConfigError(MEMORY_LIMIT_ENV, text, "a number of bytes > 0, e.g. 2e9", reason="environment variable")
        return value, f"{MEMORY_LIMIT_ENV}"
    import psutil

    available = psutil.virtual_memory().available
    return int(available * MEMORY_FRACTION), f"{MEMORY_FRACTION:.0%} of the {format_bytes(available)} available now"


def max_threads() -> int:
    """Engine threads allowed: the cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):  # not Linux
        return max(1, os.cpu_count() or 1)


def format_bytes(n: float) -> str:
    """``26.4 TB``, ``512 MB`` (decimal units)."""
    for unit in ("B", "kB", "MB", "GB", "TB", "PB", "EB"):
        if abs(n) < 1000 or unit == "EB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.3g} {unit}"
        n /= 1000
    raise AssertionError  # pragma: no cover


def check_batch_memory(n: int, state_bytes: int) -> None:
    """Refuse a batch of ``n`` vehicles whose states would not fit (``ConfigError`` on ``n``)."""
    need = n * state_bytes
    limit, source = memory_limit()
    if need > limit:
        most = max(limit // state_bytes, 0)
        raise ConfigError("n", n, f"at most {most:,} vehicles in one batch on this machine",
                          reason=f"{n:,} vehicle states of {state_bytes:,} bytes take {format_bytes(need)}; "
                                 f"the limit is {format_bytes(limit)} ({source}); run fewer vehicles per batch "
                                 f"(a study splits them with batch_size)")


def check_run_memory(n: int, samples: int, width: int, *, seconds: float, telemetry_hz: float, full: bool) -> None:
    """Refuse a run whose telemetry (``n`` × ``samples`` × ``width`` float64, twice) would not fit."""
    need = TELEMETRY_COPIES * n * samples * width * 8
    limit, source = memory_limit()
    if need <= limit:
        return
    per_second = TELEMETRY_COPIES * n * width * 8 * samples / seconds if seconds > 0 else float("inf")
    longest = limit / per_second
    lower = ["fewer vehicles (n, --vehicles)", "a shorter run (seconds, --seconds)",
             "a lower telemetry rate (telemetry_hz, --telemetry-hz)"]
    if full:
        lower.append('record="measures" (δ measures and status only: 6 channels instead of '
                     f'{width}; record="auto" does it above 16 vehicles)')
    raise ConfigError(
        "seconds", seconds, f"at most {longest:.4g} s for {n:,} vehicle(s) at {telemetry_hz:g} Hz with "
                            f"{width} channels within the limit",
        reason=f"the telemetry would take {format_bytes(need)} ({n:,} vehicles × {samples:,} samples × {width} "
               f"channels × 8 bytes, {TELEMETRY_COPIES} copies); the limit is {format_bytes(limit)} ({source}); "
               f"lower it with " + ", ".join(lower))
