"""Write report.md (figures linked relative), report.html (self-contained: PNGs embedded as
base64 data URIs, inline CSS, no external resource) and report.json (every number), atomically."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path
from typing import Any

from ..output import atomic_path, write_json
from . import stats
from .analysis import Analysis
from .findings import fmt_num, fmt_p
from .load import format_label

METHODS = (
    f"Unit of analysis: one number per run (the per-run statistic named in each figure). Crashed and "
    f"diverged runs are counted per group and excluded from the δ statistics. "
    f"Across groups: Kruskal–Wallis H test, effect size ε² = H·(n+1)/(n²−1) (Tomczak & Tomczak 2014), "
    f"worded negligible < 0.01 ≤ small < 0.08 ≤ medium < 0.26 ≤ large (Rea & Parker 1992, as commonly used). "
    f"Pairs: two-sided Mann–Whitney U with Holm–Bonferroni step-down correction within each family "
    f"(one measure × axis × panel); effect size rank-biserial r = 1 − 2U₁/(n₁n₂) = Cliff's δ of the second "
    f"group over the first (r > 0: the second group has larger δ, i.e. is less stable), worded by |r| "
    f"negligible < 0.147 ≤ small < 0.33 ≤ medium < 0.474 ≤ large (Romano et al. 2006). "
    f"α = {stats.ALPHA}. Medians with {int(stats.CONFIDENCE * 100)} % percentile-bootstrap confidence intervals "
    f"({stats.BOOTSTRAP_RESAMPLES} resamples, fixed seed {stats.BOOTSTRAP_SEED}; no CI below {stats.MIN_CI_N} runs). "
    f"Groups with fewer than {stats.MIN_TEST_N} runs are not tested; a family whose values are all identical "
    f"is reported as \"no variation\". Box plots: Tukey whiskers (1.5·IQR), outliers drawn. "
    f"There is no correction across families: among many findings, about one in twenty is expected to be "
    f"\"significant\" at α = {stats.ALPHA} by chance when nothing matters."
)


def _ci(g: dict[str, Any]) -> str:
    if not math.isfinite(g["median"]):
        return "n/a"
    if not math.isfinite(g["ci_low"]):
        return f"{fmt_num(g['median'])} [no CI: n < {stats.MIN_CI_N}]"
    return f"{fmt_num(g['median'])} [{fmt_num(g['ci_low'])}, {fmt_num(g['ci_high'])}]"


def _title(a: Analysis) -> str:
    t = f"{a.measure.symbol} by {a.axis.name}"
    return t + (f" at {a.panel_axis.name} = {format_label(a.panel)}" if a.panel_axis is not None else "")


def _group_rows(a: Analysis) -> list[list[str]]:
    rows = []
    for g in a.groups:
        d = g.to_dict()
        rows.append([format_label(g.label), _ci(d), str(g.n), str(g.crashed), str(g.diverged), str(g.runs)])
    return rows


GROUP_HEAD = ["{axis}", "median [95 % CI] ({unit})", "n", "crashed", "diverged", "runs"]
KW_HEAD = ["measure", "axis", "panel", "H", "df", "p", "ε²", "effect", "n", "significant"]
PAIR_HEAD = ["a", "b", "n_a", "n_b", "U", "p", "p (Holm)", "r", "effect", "significant"]


def _kw_row(a: Analysis) -> list[str]:
    kw = a.kruskal
    panel = f"{a.panel_axis.name} = {format_label(a.panel)}" if a.panel_axis is not None else "—"
    if kw.status != "ok":
        return [a.measure.symbol, a.axis.name, panel, kw.status, str(kw.df), "—", "—", "—", str(kw.n), "no"]
    return [a.measure.symbol, a.axis.name, panel, f"{kw.h:.3g}", str(kw.df), fmt_p(kw.p), f"{kw.epsilon_sq:.3f}",
            kw.magnitude, str(kw.n), "yes" if kw.significant else "no"]


def _pair_rows(a: Analysis) -> list[list[str]]:
    rows = []
    for p in a.pairs:
        if p.status == "too few runs":
            rows.append([format_label(p.a), format_label(p.b), str(p.n_a), str(p.n_b), "—", "—", "—", "—",
                         "too few runs", "no"])
            continue
        rows.append([format_label(p.a), format_label(p.b), str(p.n_a), str(p.n_b), f"{p.u:g}", fmt_p(p.p),
                     fmt_p(p.p_holm), f"{p.r:+.2f}", p.magnitude, "yes" if p.significant else "no"])
    return rows


# ---------------------------------------------------------------- Markdown

def _md_table(head: list[str], rows: list[list[str]]) -> str:
    esc = [[c.replace("|", "\\|") for c in r] for r in [head, *rows]]
    lines = ["| " + " | ".join(esc[0]) + " |", "|" + "|".join("---" for _ in head) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in esc[1:]]
    return "\n".join(lines)


def render_markdown(ctx: dict[str, Any]) -> str:
    out = [f"# Study report: {ctx['title']}", "", ctx["header"], ""]
    out += [f"> {n}" for n in ctx["notes"]] + ([""] if ctx["notes"] else [])
    out += ["## Findings", ""] + [f"- {a.finding}" for a in ctx["analyses"]] + [""]
    for fig in ctx["figures"]:
        fam = [a for a in ctx["analyses"] if a.measure.column == fig["measure"] and a.axis.name == fig["axis"]]
        out += [f"## {fam[0].measure.symbol} ({fam[0].measure.what}) by {fig['axis']}"
                + (f", per {fig['panel_axis']}" if fig["panel_axis"] else ""), ""]
        out += [f"Each value: the {ctx['phrase'][fig['measure']]}.", ""]
        out += [f"![{fig['name']}]({fig['png_rel']})", "", f"[SVG]({fig['svg_rel']})", ""]
        for a in fam:
            out += [f"### {_title(a)}", "", a.finding, ""]
            head = [h.format(axis=a.axis.name, unit=a.measure.unit) for h in GROUP_HEAD]
            out += [_md_table(head, _group_rows(a)), ""]
            if a.pairs:
                out += ["Pairwise Mann–Whitney (Holm-adjusted within this family):", "",
                        _md_table(PAIR_HEAD, _pair_rows(a)), ""]
    out += ["## Kruskal–Wallis tests", "", _md_table(KW_HEAD, [_kw_row(a) for a in ctx["analyses"]]), ""]
    out += ["## Methods", "", METHODS, ""]
    return "\n".join(out)


# ---------------------------------------------------------------- HTML

CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;max-width:72rem;margin:2rem auto;
padding:0 1rem;color:#222;line-height:1.45}
h1{font-size:1.6rem}h2{font-size:1.25rem;margin-top:2.2rem;border-bottom:1px solid #ddd}h3{font-size:1.05rem}
table{border-collapse:collapse;margin:.6rem 0 1.2rem;font-size:.88rem}
th,td{border:1px solid #ccc;padding:.2rem .5rem;text-align:right}th{background:#f3f3f3}
td:first-child,th:first-child{text-align:left}
img{max-width:100%;height:auto}.finding{background:#f7f9fc;border-left:3px solid #4a78b5;padding:.4rem .8rem}
.note{background:#fff8e5;border-left:3px solid #d9a300;padding:.4rem .8rem}.meta{color:#555;font-size:.9rem}
"""


def _h(s: Any) -> str:
    return html.escape(str(s), quote=True)


def _html_table(head: list[str], rows: list[list[str]]) -> str:
    th = "".join(f"<th>{_h(c)}</th>" for c in head)
    body = "".join("<tr>" + "".join(f"<td>{_h(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"


def render_html(ctx: dict[str, Any]) -> str:
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             f"<title>{_h('Study report: ' + ctx['title'])}</title><style>{CSS}</style></head><body>",
             f"<h1>{_h('Study report: ' + ctx['title'])}</h1>", f"<p class=\"meta\">{_h(ctx['header'])}</p>"]
    parts += [f'<p class="note">{_h(n)}</p>' for n in ctx["notes"]]
    parts += ["<h2>Findings</h2><ul>"] + [f"<li>{_h(a.finding)}</li>" for a in ctx["analyses"]] + ["</ul>"]
    for fig in ctx["figures"]:
        fam = [a for a in ctx["analyses"] if a.measure.column == fig["measure"] and a.axis.name == fig["axis"]]
        title = f"{fam[0].measure.symbol} ({fam[0].measure.what}) by {fig['axis']}" + \
            (f", per {fig['panel_axis']}" if fig["panel_axis"] else "")
        data = base64.b64encode(Path(fig["png"]).read_bytes()).decode("ascii")
        parts += [f"<h2>{_h(title)}</h2>", f"<p>Each value: the {_h(ctx['phrase'][fig['measure']])}.</p>",
                  f'<figure><img alt="{_h(fig["name"])}" src="data:image/png;base64,{data}"></figure>']
        for a in fam:
            head = [h.format(axis=a.axis.name, unit=a.measure.unit) for h in GROUP_HEAD]
            parts += [f"<h3>{_h(_title(a))}</h3>", f'<p class="finding">{_h(a.finding)}</p>',
                      _html_table(head, _group_rows(a))]
            if a.pairs:
                parts += ["<p>Pairwise Mann–Whitney (Holm-adjusted within this family):</p>",
                          _html_table(PAIR_HEAD, _pair_rows(a))]
    parts += ["<h2>Kruskal–Wallis tests</h2>", _html_table(KW_HEAD, [_kw_row(a) for a in ctx["analyses"]])]
    parts += ["<h2>Methods</h2>", f"<p>{_h(METHODS)}</p>", "</body></html>", ""]
    return "\n".join(parts)


def write_text(path: Path, text: str) -> Path:
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return path


def write_all(folder: Path, ctx: dict[str, Any], numbers: dict[str, Any]) -> dict[str, Path]:
    return {"report_md": write_text(folder / "report.md", render_markdown(ctx)),
            "report_html": write_text(folder / "report.html", render_html(ctx)),
            "report_json": write_json(folder / "report.json", numbers)}
