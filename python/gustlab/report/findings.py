"""One written sentence per measure × axis × panel.

Template (significant; α = 0.05)::

    At {panel axis} = {panel label}, {axis title} has a significant effect on {δ} ({test}
    {statistic} = …, p = {p}, {effect size} = …, {magnitude}[, {n} paired runs]); median {δ}
    {rises|falls} from {m₀} {unit} ({axis} = {first}, n = {n₀}) to {m₁} {unit} ({axis} = {last},
    n = {n₁}); {j} of {J} pairs differ ({pair test}, Holm-adjusted). Medians (first → last):
    zero-wind baseline …; offset …; fluctuation … {unit}.{excluded}

The test is Friedman / Wilcoxon signed-rank (χ², T; Kendall's W, rank-biserial r) for a paired
design, Kruskal–Wallis (H, ε²) for an independent one; identical replicates read
"… deterministic: no test (…)".

Not significant: "… has no significant effect on {δ} (Kruskal–Wallis H = …, p = …, ε² = …,
{magnitude}); medians range from {lo} to {hi} {unit}.{crashed}". For an axis whose labels are
not all numbers, "rises/falls from … to …" becomes "is lowest at … and highest at …".
{excluded} is " Excluded runs that did not hold: 2 crashed at rotors = 3; 1 lost station at rotors = 4."
when any run did not hold, plus a count of unsettled runs.
Without a panel axis the sentence starts with the axis title ("Rotor count has …").
Untestable families: "…: the effect of {axis title} on {δ} cannot be tested ({reason})."

ε² wording: < 0.01 negligible, < 0.08 small, < 0.26 medium, else large (Rea & Parker 1992, as
commonly used for ε²).
"""

from __future__ import annotations

import math

from . import stats
from .analysis import Analysis, Group
from .load import format_label


def fmt_p(p: float) -> str:
    """3 significant digits; scientific below 0.001 (``3.1e-7``)."""
    if not math.isfinite(p):
        return "n/a"
    if p < 1e-3:
        mant, exp = f"{p:.1e}".split("e")
        return f"{mant}e{int(exp)}"
    return f"{p:.3f}"


def fmt_num(x: float) -> str:
    if not math.isfinite(x):
        return "n/a"
    if x == 0:
        return "0"
    return f"{x:.3g}" if 1e-3 <= abs(x) < 1e4 else f"{x:.2e}"


def _at(a: Analysis) -> str:
    return f"At {a.panel_axis.name} = {format_label(a.panel)}, " if a.panel_axis is not None else ""


def _subject(a: Analysis) -> str:
    title = a.axis.title
    return title if a.panel_axis is not None else title[:1].upper() + title[1:]


def _med(g: Group, a: Analysis) -> str:
    return f"{fmt_num(g.median.median)} {a.measure.unit} ({a.axis.fmt(g.label)}, n = {g.n})"


def excluded_clause(groups: list[Group], a: Analysis) -> str:
    parts = []
    for g in groups:
        bits = [f"{k} {w}" for k, w in ((g.crashed + g.diverged, "crashed"), (g.lost_station, "lost station"),
                                        (g.saturated, "saturated")) if k]
        if bits:
            parts.append(f"{' and '.join(bits)} at {a.axis.fmt(g.label)}")
    nonfinite = sum(g.nonfinite for g in groups)
    text = f" Excluded runs that did not hold: {'; '.join(parts)}." if parts else ""
    if nonfinite:
        text += f" {nonfinite} run(s) without a finite {a.measure.symbol} excluded."
    unsettled = sum(g.unsettled for g in groups)
    if unsettled:
        text += f" {unsettled} run(s) had not settled (offset still drifting in the window)."
    return text


def _trend(a: Analysis, tested: list[Group]) -> str:
    sym = a.measure.symbol
    if a.axis.numeric and len(tested) >= 2:
        g0, g1 = tested[0], tested[-1]
        verb = "rises" if g1.median.median > g0.median.median else \
            "falls" if g1.median.median < g0.median.median else "stays"
        if verb == "stays":
            return f"median {sym} is {_med(g0, a)} and {_med(g1, a)} at the ends"
        return f"median {sym} {verb} from {_med(g0, a)} to {_med(g1, a)}"
    lo = min(tested, key=lambda g: g.median.median)
    hi = max(tested, key=lambda g: g.median.median)
    return f"median {sym} is lowest at {_med(lo, a)} and highest at {_med(hi, a)}"


def finding(a: Analysis) -> str:
    """The sentence for one family (see the module docstring for the template)."""
    text = _sentence(a)
    return text[:1].upper() + text[1:]


def parts_clause(a: Analysis, tested: list[Group]) -> str:
    """" Zero-wind baseline 0.366 → 0.49 m; offset … ; fluctuation … (medians)." when recorded."""
    if not tested or not tested[0].parts:
        return ""
    g0, g1 = tested[0], tested[-1]
    bits = []
    for key, name in (("baseline", "zero-wind baseline"), ("offset", "offset"), ("fluctuation", "fluctuation")):
        v0, v1 = g0.parts.get(key, math.nan), g1.parts.get(key, math.nan)
        if math.isfinite(v0) or math.isfinite(v1):
            bits.append(f"{name} {fmt_num(v0)}" + (f" → {fmt_num(v1)}" if g1 is not g0 else ""))
    if not bits:
        return ""
    ends = f" ({a.axis.fmt(g0.label)} → {format_label(g1.label)})" if g1 is not g0 else ""
    return f" Medians{ends}: " + "; ".join(bits) + f" {a.measure.unit}."


def _numbers(a: Analysis) -> str:
    o = a.omnibus
    stat = {"Friedman": "χ²", "Wilcoxon signed-rank": "T", "Kruskal–Wallis": "H"}.get(o.test, "statistic")
    paired = f", {o.n} paired runs" if a.design == "paired" else ""
    return (f"{o.test} {stat} = {o.statistic:.3g}, p = {fmt_p(o.p)}, {o.effect_name} = {o.effect:.2f}, "
            f"{o.magnitude}{paired}")


def _sentence(a: Analysis) -> str:
    o = a.omnibus
    sym = a.measure.symbol
    tested = [g for g in a.groups if g.n >= stats.MIN_TEST_N]
    crashed = excluded_clause(a.groups, a)
    head = f"{_at(a)}{_subject(a)}"
    if o.status == "deterministic":
        values = ", ".join(f"{fmt_num(g.median.median)} ({a.axis.fmt(g.label)})" for g in tested)
        return (f"{_at(a)}{a.axis.title} and {sym}: deterministic: no test (the runs of each group are identical; "
                f"{sym} = {values} {a.measure.unit}).{parts_clause(a, tested)}{crashed}")
    if o.status == "no variation":
        value = fmt_num(tested[0].median.median) if tested else "n/a"
        return (f"{_at(a)}the effect of {a.axis.title} on {sym} cannot be tested: no variation "
                f"(all {o.n} runs give {sym} = {value} {a.measure.unit}).{crashed}")
    if o.status != "ok":
        small = [format_label(g.label) for g in a.groups if g.n < stats.MIN_TEST_N]
        why = f"fewer than 2 groups with ≥ {stats.MIN_TEST_N} runs"
        if small:
            why += f"; too few runs at {a.axis.name} = " + ", ".join(small)
        return f"{_at(a)}the effect of {a.axis.title} on {sym} cannot be tested ({why}).{crashed}"
    numbers = _numbers(a)
    skipped = ""
    if o.excluded_groups:
        skipped = (f" Not tested (fewer than {stats.MIN_TEST_N} runs): "
                   + ", ".join(a.axis.fmt(x) for x in o.excluded_groups) + ".")
    if o.significant:
        testable = [p for p in a.pairs if p.status == "ok"]
        sig = sum(p.significant for p in testable)
        test = testable[0].test if testable else "pairwise"
        return (f"{head} has a significant effect on {sym} ({numbers}); {_trend(a, tested)}; "
                f"{sig} of {len(testable)} pairs differ ({test}, Holm-adjusted).{parts_clause(a, tested)}"
                f"{skipped}{crashed}")
    meds = [g.median.median for g in tested]
    return (f"{head} has no significant effect on {sym} ({numbers}); medians range from "
            f"{fmt_num(min(meds))} to {fmt_num(max(meds))} {a.measure.unit}.{parts_clause(a, tested)}"
            f"{skipped}{crashed}")
