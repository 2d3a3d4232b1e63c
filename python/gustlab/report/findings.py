"""One written sentence per measure × axis × panel.

Template (significant; α = 0.05)::

    At {panel axis} = {panel label}, {axis title} has a significant effect on {δ} (Kruskal–Wallis
    H = {H}, p = {p}, ε² = {ε²}, {magnitude}); median {δ} {rises|falls} from {m₀} {unit}
    ({axis} = {first}, n = {n₀}) to {m₁} {unit} ({axis} = {last}, n = {n₁}); {j} of {J} pairs
    differ (Mann–Whitney, Holm-adjusted).{crashed}

Not significant: "… has no significant effect on {δ} (Kruskal–Wallis H = …, p = …, ε² = …,
{magnitude}); medians range from {lo} to {hi} {unit}.{crashed}". For an axis whose labels are
not all numbers, "rises/falls from … to …" becomes "is lowest at … and highest at …".
{crashed} is " Excluded crashed runs: 2 at rotors = 3, 1 at rotors = 4." when any run crashed.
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
        c = g.crashed + g.diverged
        if c:
            parts.append(f"{c} at {a.axis.fmt(g.label)}")
    nonfinite = sum(g.nonfinite for g in groups)
    text = f" Excluded crashed runs: {', '.join(parts)}." if parts else ""
    if nonfinite:
        text += f" {nonfinite} run(s) without a finite {a.measure.symbol} excluded."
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


def _sentence(a: Analysis) -> str:
    kw = a.kruskal
    sym = a.measure.symbol
    tested = [g for g in a.groups if g.n >= stats.MIN_TEST_N]
    crashed = excluded_clause(a.groups, a)
    head = f"{_at(a)}{_subject(a)}"
    if kw.status == "no variation":
        value = fmt_num(tested[0].median.median) if tested else "n/a"
        return (f"{_at(a)}the effect of {a.axis.title} on {sym} cannot be tested: no variation "
                f"(all {kw.n} runs give {sym} = {value} {a.measure.unit}).{crashed}")
    if kw.status != "ok":
        small = [format_label(g.label) for g in a.groups if g.n < stats.MIN_TEST_N]
        why = f"fewer than 2 groups with ≥ {stats.MIN_TEST_N} runs"
        if small:
            why += f"; too few runs at {a.axis.name} = " + ", ".join(small)
        return f"{_at(a)}the effect of {a.axis.title} on {sym} cannot be tested ({why}).{crashed}"
    numbers = f"Kruskal–Wallis H = {kw.h:.3g}, p = {fmt_p(kw.p)}, ε² = {kw.epsilon_sq:.2f}, {kw.magnitude}"
    skipped = ""
    if kw.excluded_groups:
        skipped = (f" Not tested (fewer than {stats.MIN_TEST_N} runs): "
                   + ", ".join(a.axis.fmt(x) for x in kw.excluded_groups) + ".")
    if kw.significant:
        testable = [p for p in a.pairs if p.status == "ok"]
        sig = sum(p.significant for p in testable)
        return (f"{head} has a significant effect on {sym} ({numbers}); {_trend(a, tested)}; "
                f"{sig} of {len(testable)} pairs differ (Mann–Whitney, Holm-adjusted).{skipped}{crashed}")
    meds = [g.median.median for g in tested]
    return (f"{head} has no significant effect on {sym} ({numbers}); medians range from "
            f"{fmt_num(min(meds))} to {fmt_num(max(meds))} {a.measure.unit}.{skipped}{crashed}")
