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
    f"Unit of analysis: one number per run (the per-run statistic named in each figure). Runs that did not "
    f"hold — crashed, diverged, lost station (farther than the station radius from the set-point in the "
    f"window) or saturated (at the tilt limit or a rotor speed limit for longer than the configured time) — are "
    f"counted per group and excluded from the statistics. Each δ is split per run into its offset (the norm "
    f"of the mean signed error over the window) and its fluctuation (the RMS about that mean); the zero-wind "
    f"baseline is the same cell flown with the wind removed. "
    f"Paired design (cells share common random numbers: run i of every cell flies the same wind): Friedman "
    f"test across groups on the runs present in every group, effect size Kendall's W = χ²/(n(k−1)); pairs: "
    f"Wilcoxon signed-rank on matched runs, effect size the matched-pairs rank-biserial r = (T₊ − T₋)/(T₊ + T₋) "
    f"(with two groups the Wilcoxon test is the omnibus test). "
    f"Independent design (or pooled axes): Kruskal–Wallis H test, effect size ε² = H·(n+1)/(n²−1) (Tomczak & "
    f"Tomczak 2014); pairs: two-sided Mann–Whitney U, effect size rank-biserial r = 1 − 2U₁/(n₁n₂) = Cliff's δ "
    f"of the second group over the first. r > 0: the second group has larger values. Wording: ε² and W "
    f"negligible < 0.01 ≤ small < 0.08 ≤ medium < 0.26 ≤ large; |r| negligible < 0.147 ≤ small < 0.33 ≤ "
    f"medium < 0.474 ≤ large (Romano et al. 2006). Pairwise p values are Holm–Bonferroni adjusted within each "
    f"family (one measure × axis × panel). Groups whose runs are identical (relative spread ≤ 1e-9: no random "
    f"input reaches them) are reported as \"deterministic: no test\". "
    f"α = {stats.ALPHA}. Medians with {int(stats.CONFIDENCE * 100)} % percentile-bootstrap confidence intervals "
    f"({stats.BOOTSTRAP_RESAMPLES} resamples, fixed seed {stats.BOOTSTRAP_SEED}; no CI below {stats.MIN_CI_N} runs), "
    f"drawn on the figures as bars beside the boxes. Groups with fewer than {stats.MIN_TEST_N} runs are not "
    f"tested. Box plots: Tukey whiskers (1.5·IQR), outliers drawn. "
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


def _part(g: Any, key: str) -> str:
    v = g.parts.get(key, math.nan)
    return fmt_num(v) if math.isfinite(v) else "—"


def _group_rows(a: Analysis) -> list[list[str]]:
    rows = []
    for g in a.groups:
        d = g.to_dict()
        rows.append([format_label(g.label), _ci(d), _part(g, "offset"), _part(g, "fluctuation"),
                     _part(g, "baseline"), str(g.n), str(g.crashed), str(g.diverged), str(g.lost_station),
                     str(g.saturated), str(g.unsettled), str(g.runs)])
    return rows


GROUP_HEAD = ["{axis}", "median [95 % CI] ({unit})", "offset ({unit})", "fluctuation ({unit})",
              "zero-wind baseline ({unit})", "n", "crashed", "diverged", "lost station", "saturated", "unsettled",
              "runs"]
KW_HEAD = ["measure", "axis", "panel", "design", "test", "statistic", "df", "p", "effect size", "effect", "n",
           "significant"]
PAIR_HEAD = ["a", "b", "n_a", "n_b", "statistic", "p", "p (Holm)", "r", "effect", "significant"]


def _kw_row(a: Analysis) -> list[str]:
    o = a.omnibus
    panel = f"{a.panel_axis.name} = {format_label(a.panel)}" if a.panel_axis is not None else "—"
    if o.status != "ok":
        return [a.measure.symbol, a.axis.name, panel, a.design, o.test, o.status, str(o.df), "—", "—", "—", str(o.n),
                "no"]
    return [a.measure.symbol, a.axis.name, panel, a.design, o.test, f"{o.statistic:.3g}", str(o.df), fmt_p(o.p),
            f"{o.effect_name} = {o.effect:.3f}", o.magnitude, str(o.n), "yes" if o.significant else "no"]


def _pair_rows(a: Analysis) -> list[list[str]]:
    rows = []
    for p in a.pairs:
        if p.status in ("too few runs", "deterministic"):
            rows.append([format_label(p.a), format_label(p.b), str(p.n_a), str(p.n_b), "—", "—", "—", "—",
                         p.status, "no"])
            continue
        rows.append([format_label(p.a), format_label(p.b), str(p.n_a), str(p.n_b), f"{p.statistic:g}", fmt_p(p.p),
                     fmt_p(p.p_holm), f"{p.effect:+.2f}", p.magnitude, "yes" if p.significant else "no"])
    return rows


def _pair_title(a: Analysis) -> str:
    test = a.pairs[0].test if a.pairs and a.pairs[0].test != "none" else "pairwise"
    return f"Pairwise {test} (Holm-adjusted within this family):"


# ---------------------------------------------------------------- Markdown

def _md_table(head: list[str], rows: list[list[str]]) -> str:
    esc = [[c.replace("|", "\\|") for c in r] for r in [head, *rows]]
    lines = ["| " + " | ".join(esc[0]) + " |", "|" + "|".join("---" for _ in head) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in esc[1:]]
    return "\n".join(lines)


def _extra_sections(ctx: dict[str, Any]) -> list[tuple[str, list[str], list[list[str]], str | None]]:
    """(title, table head, rows, figure file) of the envelope and frequency-response sections."""
    out = []
    figs = {f["name"]: f for f in ctx.get("extra_figures", [])}
    env = ctx["extras"]["envelope"]
    if env:
        unit = env[0]["unit"]
        rows = [[", ".join(f"{k} = {format_label(v)}" for k, v in e["design"].items()) or "all runs",
                 fmt_num(e["critical"]), f"[{fmt_num(e['ci_low'])}, {fmt_num(e['ci_high'])}]", str(e["runs"])]
                for e in env]
        out.append((f"Critical {env[0]['axis']}: the highest level at which ≥ 95 % of runs hold station",
                    ["design", f"critical ({unit})", "95 % CI", "runs per level"], rows, "envelope"))
    bode = ctx["extras"]["frequency_response"]
    if bode:
        rows = []
        for b in bode:
            d = ", ".join(f"{k} = {format_label(v)}" for k, v in b["design"].items()) or "all runs"
            for p in b["points"]:
                ci = f"[{fmt_num(p['gain_ci_low'])}, {fmt_num(p['gain_ci_high'])}]"
                rows.append([d, f"{p['frequency_hz']:g}", fmt_num(p["gain"]), ci, f"{p['phase_unwrapped_deg']:.1f}",
                             str(p["n"]), f"{b['peak_hz']:g} Hz", b["bandwidth_text"], b["band_high_text"]])
        out.append(("Frequency response to a sinusoidal wind (position error along the wind)",
                    ["design", "f (Hz)", "gain (m per m/s)", "95 % CI", "phase (°)", "n", "peak at",
                     "rejection bandwidth (3 dB band, low edge)", "3 dB band, high edge"],
                    rows, "bode"))
    return [(t, h, r, figs[f]["png_rel"] if f in figs else None) for t, h, r, f in out]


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
                out += [_pair_title(a), "",
                        _md_table(PAIR_HEAD, _pair_rows(a)), ""]
    for title, head, rows, png in _extra_sections(ctx):
        out += [f"## {title}", ""] + ([f"![{title}]({png})", ""] if png else []) + [_md_table(head, rows), ""]
    out += ["## Tests across groups", "", _md_table(KW_HEAD, [_kw_row(a) for a in ctx["analyses"]]), ""]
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
                parts += [f"<p>{_h(_pair_title(a))}</p>",
                          _html_table(PAIR_HEAD, _pair_rows(a))]
    for title, head, rows, png in _extra_sections(ctx):
        parts.append(f"<h2>{_h(title)}</h2>")
        if png:
            data = base64.b64encode((Path(ctx["folder"]) / png).read_bytes()).decode("ascii")
            parts.append(f'<figure><img alt="{_h(title)}" src="data:image/png;base64,{data}"></figure>')
        parts.append(_html_table(head, rows))
    parts += ["<h2>Tests across groups</h2>", _html_table(KW_HEAD, [_kw_row(a) for a in ctx["analyses"]])]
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
