"""build_report and `gustlab report DIR` on synthetic study folders (docs/results-contract.md)."""

import html
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from gustlab.errors import ConfigError, GustlabError
from gustlab.report import ReportInputError, build_report, stats
from report_synth import FIDELITY, MEASURES, ROTORS, make_study, write_study

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    folder = make_study(tmp_path_factory.mktemp("study") / "rotors-by-fidelity")
    return folder, build_report(folder)


def _finding(info, measure, axis, panel):
    hits = [a["finding"] for a in info["analyses"]
            if a["measure"] == measure and a["axis"] == axis and a["panel"] == panel]
    assert len(hits) == 1, (measure, axis, panel)
    return hits[0]


def test_every_expected_figure_is_written(built):
    folder, info = built
    expected = {f"{m}__{axis}__by_{panel}" for m in MEASURES
                for axis, panel in [("rotors", "fidelity"), ("fidelity", "rotors")]}
    assert {f["name"] for f in info["figures"]} == expected
    for name in expected:
        png, svg = folder / "figures" / f"{name}.png", folder / "figures" / f"{name}.svg"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert "<svg" in svg.read_text(encoding="utf-8")[:2000]
    assert not list(folder.rglob("*.partial"))


def test_report_files_contain_a_finding_per_measure_axis_and_panel(built):
    folder, info = built
    md = (folder / "report.md").read_text(encoding="utf-8")
    page = (folder / "report.html").read_text(encoding="utf-8")
    expected = [(m, "rotors", f) for m in MEASURES for f in FIDELITY] + \
               [(m, "fidelity", r) for m in MEASURES for r in ROTORS]
    assert len(info["findings"]) == len(expected) == 24
    for key in expected:
        text = _finding(info, *key)
        assert text in md
        assert html.escape(text, quote=True) in page
    for m in MEASURES:
        assert f"figures/{m}__rotors__by_fidelity.png" in md  # figures linked relative
    assert "Tests across groups" in md and "p (Holm)" in md and "median [95 % CI]" in md


def test_findings_say_significant_for_pos_and_not_for_att(built):
    _, info = built
    for f in FIDELITY:
        pos = _finding(info, "delta_pos_m", "rotors", f)
        assert pos.startswith(f"At fidelity = {f}, rotor count has a significant effect on δ_pos (Kruskal–Wallis H = ")
        assert "large" in pos and "median δ_pos falls from" in pos
        att = _finding(info, "delta_att_rad_s", "rotors", f)
        assert f"At fidelity = {f}, rotor count has no significant effect on δ_att" in att
        assert re.search(r"p = 0\.\d{3}, ε² = \d\.\d\d, (negligible|small|medium)\)", att)


def test_crashed_runs_are_counted_and_excluded(built):
    folder, info = built
    assert "Excluded runs that did not hold: 2 crashed at rotors = 3." in _finding(info, "delta_pos_m", "rotors", "thesis")
    assert "Excluded runs that did not hold: 1 crashed at rotors = 4." in _finding(info, "delta_att_rad_s", "rotors", "physical")
    assert "Excluded runs" not in _finding(info, "delta_pos_m", "fidelity", 6)
    a = next(a for a in info["analyses"]
             if a["measure"] == "delta_pos_m" and a["axis"] == "rotors" and a["panel"] == "thesis")
    g3 = a["groups"][0]
    assert (g3["label"], g3["n"], g3["crashed"], g3["runs"]) == (3, 10, 2, 12)
    # the crashed runs' δ (40× the others) stays out of the median and its CI
    table = pq.read_table(folder / "results.parquet").to_pydict()
    ok = [v for v, r, f, c in zip(table["delta_pos_m_mean"], table["axis.rotors"], table["axis.fidelity"],
                                  table["crashed"]) if r == 3 and f == "thesis" and not c]
    assert g3["median"] == pytest.approx(float(np.median(ok)))
    assert g3["ci_low"] <= g3["median"] <= g3["ci_high"] < 1.0
    md = (folder / "report.md").read_text(encoding="utf-8")
    # label | median [CI] | offset | fluctuation | baseline | n | crashed | diverged | lost | saturated | unsettled | runs
    assert re.search(r"\| 3 \| [^|]+ \| — \| — \| — \| 10 \| 2 \| 0 \| 0 \| 0 \| 0 \| 12 \|", md)


def test_html_is_self_contained(built):
    folder, _ = built
    page = (folder / "report.html").read_text(encoding="utf-8")
    assert "http://" not in page and "https://" not in page
    assert "<link" not in page and "<script" not in page
    srcs = re.findall(r'src="([^"]*)"', page)
    assert len(srcs) == 6 and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert not re.findall(r'href="(?!#)', page)


def test_report_json_has_all_numbers_and_is_strict_json(built):
    folder, info = built

    def no_nan(x):
        raise AssertionError(f"non-standard JSON constant {x}")

    data = json.loads((folder / "report.json").read_text(encoding="utf-8"), parse_constant=no_nan)
    assert data["statistic"] == "mean" and data["alpha"] == 0.05
    assert data["bootstrap"] == {"method": "percentile", "resamples": 9999, "seed": stats.BOOTSTRAP_SEED}
    a = data["analyses"][0]
    assert a["design"] == "independent" and a["omnibus"]["test"] == "Kruskal–Wallis"
    assert set(a["omnibus"]) >= {"statistic", "p", "df", "effect", "effect_name", "magnitude", "status", "significant"}
    assert set(a["pairwise"][0]) >= {"test", "a", "b", "statistic", "p", "p_holm", "effect", "magnitude"}
    assert len(a["pairwise"]) == 15
    assert data["statistic_phrase"]["delta_pos_m"] == "per-run mean of δ_pos over the 30 s window (5–35 s)"


def test_report_is_reproducible(tmp_path):
    a = build_report(make_study(tmp_path / "s", runs_per_cell=5, rotors=[3, 4]))
    first = {p: Path(a[p]).read_bytes() for p in ("report_json", "report_md")}
    svg = (tmp_path / "s" / "figures" / "delta_pos_m__rotors__by_fidelity.svg").read_bytes()
    b = build_report(tmp_path / "s")
    assert {p: Path(b[p]).read_bytes() for p in ("report_json", "report_md")} == first
    assert (tmp_path / "s" / "figures" / "delta_pos_m__rotors__by_fidelity.svg").read_bytes() == svg


def test_statistic_from_study_json_and_override(tmp_path):
    folder = make_study(tmp_path / "s", runs_per_cell=4, rotors=[3, 4], statistic="median")
    info = build_report(folder)
    assert info["statistic"] == "median"
    assert "per-run median of δ_pos" in (folder / "report.md").read_text(encoding="utf-8")
    assert build_report(folder, statistic="p95")["statistic"] == "p95"
    with pytest.raises(ConfigError, match='statistic = "p96"'):
        build_report(folder, statistic="p96")


def test_one_varying_axis_has_no_panels_and_measures_can_be_chosen(tmp_path):
    folder = write_study(tmp_path / "tilt", {"tilt_deg": [0, 10, 20, 30, 40], "rotors": [4]}, runs_per_cell=6,
                         study={"measures": ["delta_att_rad_s", "δ_pos"]})
    info = build_report(folder)
    assert info["measures"] == ["delta_att_rad_s", "delta_pos_m"]
    assert [f["name"] for f in info["figures"]] == ["delta_att_rad_s__tilt_deg", "delta_pos_m__tilt_deg"]
    assert info["findings"][0].startswith("Tilt angle has no significant effect on δ_att (Kruskal–Wallis")
    with pytest.raises(ConfigError, match="study.measures"):
        build_report(write_study(tmp_path / "bad", {"tilt_deg": [0, 10]}, 3, study={"measures": ["δ_yaw"]}))


def test_no_variation_and_too_few_runs_are_reported_not_raised(tmp_path):
    def deltas(labels, rng):
        return {"delta_att_rad_s": 0.0, "delta_alt_m": rng.uniform(), "delta_pos_m": rng.uniform()}

    folder = write_study(tmp_path / "flat", {"rotors": [3, 4, 5]}, runs_per_cell=4, deltas=deltas,
                         crashes=lambda lab, i: lab["rotors"] != 3 and i > 0)  # 4 and 5: one run each left
    info = build_report(folder)
    att = info["findings"][0]
    assert att.startswith("The effect of rotor count on δ_att cannot be tested (fewer than 2 groups with ≥ 2 runs")
    assert "too few runs at rotors = 4, 5" in att and "Excluded runs that did not hold: 3 crashed at rotors = 4; 3 crashed at rotors = 5." in att
    flat = write_study(tmp_path / "flat2", {"rotors": [3, 4, 5]}, runs_per_cell=4, deltas=deltas)
    att2 = build_report(flat)["findings"][0]
    assert "cannot be tested: no variation (all 12 runs give δ_att = 0 rad/s)" in att2


def test_three_varying_axes_pool_the_third_with_a_note(tmp_path):
    folder = write_study(tmp_path / "three", {"rotors": [3, 4], "fidelity": FIDELITY, "tilt_deg": [0, 20]},
                         runs_per_cell=3, study={"measures": ["delta_pos_m"]})
    info = build_report(folder)
    assert len(info["figures"]) == 2 and any("pooled" in n and "tilt_deg" in n for n in info["notes"])
    assert "pooled" in (folder / "report.md").read_text(encoding="utf-8")


def test_bad_input_names_the_file_and_the_column(tmp_path):
    with pytest.raises(ReportInputError, match="no such folder"):
        build_report(tmp_path / "missing")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ReportInputError, match=r"study\.json: not found"):
        build_report(tmp_path / "empty")

    folder = make_study(tmp_path / "s", runs_per_cell=3, rotors=[3, 4])
    table = pq.read_table(folder / "results.parquet")
    pq.write_table(table.drop_columns(["delta_pos_m_mean"]), folder / "results.parquet")
    with pytest.raises(ReportInputError, match=r'results\.parquet: missing column "delta_pos_m_mean"'):
        build_report(folder)
    pq.write_table(table.slice(0, 0), folder / "results.parquet")
    with pytest.raises(ReportInputError, match="results table is empty"):
        build_report(folder)
    (folder / "results.parquet").write_bytes(b"not parquet")
    with pytest.raises(ReportInputError, match="cannot read it as Parquet"):
        build_report(folder)
    (folder / "results.parquet").unlink()
    (folder / "parts").mkdir()
    pq.write_table(table, folder / "parts" / "chunk-0000.parquet")
    with pytest.raises(ReportInputError, match="has not finished"):
        build_report(folder)
    (folder / "study.json").write_text("{not json")
    with pytest.raises(GustlabError, match=r"study\.json: cannot read it as JSON"):
        build_report(folder)


def _cli(*args):
    env = {**os.environ, "PYTHONPATH": str(ROOT / "python")}
    return subprocess.run([sys.executable, "-m", "gustlab", "report", *args], capture_output=True, text=True,
                          env=env, timeout=300)


def test_cli_report_prints_paths_and_a_line_per_measure(tmp_path):
    folder = make_study(tmp_path / "s", runs_per_cell=6, rotors=[3, 5, 8])
    out = _cli(str(folder))
    assert out.returncode == 0, out.stderr
    assert str(folder / "report.html") in out.stdout and str(folder / "report.md") in out.stdout
    lines = out.stdout.splitlines()
    for m in MEASURES:
        assert sum(line.startswith(f"{m}: ") for line in lines) == 1
    assert "delta_pos_m: rotors: significant in 2 of 2 panels" in out.stdout
    assert (folder / "report.html").is_file()


def test_cli_report_bad_input_exits_2_with_a_clear_message(tmp_path):
    out = _cli(str(tmp_path / "nowhere"))
    assert out.returncode == 2
    assert "nowhere: no such folder" in out.stderr and "Traceback" not in out.stderr
    folder = make_study(tmp_path / "s", runs_per_cell=3, rotors=[3, 4])
    pq.write_table(pq.read_table(folder / "results.parquet").drop_columns(["crashed"]), folder / "results.parquet")
    out = _cli(str(folder))
    assert out.returncode == 2 and 'missing column "crashed"' in out.stderr and "Traceback" not in out.stderr


def test_thesis_fig19_shape_rotor_count_matters_only_while_mass_grows(tmp_path):
    """Thesis §7.3: with the mass growing with n, δ_att falls with the rotor count; at a constant
    500 g it does not (the report must say so per panel, like Fig. 19 left/right)."""
    def deltas(labels, rng):
        kg = 0.1 * labels["rotors"] if labels["mass"] == "grows with n" else 0.5
        return {"delta_att_rad_s": rng.lognormal(np.log(0.15 / kg), 0.1), "delta_alt_m": rng.uniform(),
                "delta_pos_m": rng.uniform()}

    folder = write_study(tmp_path / "fig19", {"rotors": ROTORS, "mass": ["grows with n", "500 g"]}, runs_per_cell=8,
                         deltas=deltas, study={"measures": ["delta_att_rad_s"]})
    info = build_report(folder)
    grows = _finding(info, "delta_att_rad_s", "rotors", "grows with n")
    const = _finding(info, "delta_att_rad_s", "rotors", "500 g")
    assert grows.startswith("At mass = grows with n, rotor count has a significant effect on δ_att")
    assert const.startswith("At mass = 500 g, rotor count has no significant effect on δ_att (Kruskal–Wallis H = ")
    assert {f["name"] for f in info["figures"]} == {"delta_att_rad_s__rotors__by_mass", "delta_att_rad_s__mass__by_rotors"}
