"""Config fuzz suite (issue 12): random scenarios through `gustlab validate` and `gustlab fly` in
one process, under a watchdog.

Each example is a preset, up to three `--set` overrides of fields drawn from the engine's schema
(values from the edges of every range, far outside them, denormals, wrong types) and a flight
time (short valid ones, non-multiples of dt, tiny and huge ones). Required: no case runs longer
than 10 s (faulthandler's watchdog thread needs no GIL, so it also fires inside a stuck engine
call: it dumps every thread's stack and exits the test process with an error; the case is in
``$TMPDIR/gustlab-fuzz-case.txt``), `main` returns 0 or 2 and never raises, and `fly` succeeds
exactly when `validate` does, refusing with the same first problem.

Valid flights are kept short (≤ 0.3 s simulated) so that the suite runs in about a minute.
"""

from __future__ import annotations

import contextlib
import faulthandler
import io
import sys
import tempfile
from pathlib import Path

from hypothesis import event, given, settings
from hypothesis import strategies as st

from gustlab import cli
from gustlab.config import engine_schema

WATCHDOG_S = 10.0
CASE_FILE = Path(tempfile.gettempdir()) / "gustlab-fuzz-case.txt"
PRESETS = Path(cli.__file__).parent / "presets"


def _leaves(struct: str, prefix: str) -> list[tuple[str, dict]]:
    """Every settable leaf of a struct: (dotted path, schema entry)."""
    out: list[tuple[str, dict]] = []
    for f in engine_schema.struct(struct)["fields"]:
        path = f"{prefix}{f['name']}"
        if f["kind"] == "table":
            out += _leaves(f["struct"], path + ".")
        elif f["kind"] in ("float", "int", "bool", "enum", "vec3"):
            out.append((path, f))
    return out


LEAVES = _leaves("SimConfig", "") + [(p, e) for p, e in _leaves("RunConfig", "run.") if p != "run.duration_s"]

WILD = [0.0, -0.0, -1.0, 1.0, 5e-324, 1e-300, 1e-12, 1e-5, 0.5, 3.0, 12.0, 13.0, 1e6, 1e15, 1e200, 1e308,
        -1e308, 2.0**64, 1.5]


def _edges(entry: dict) -> list[float]:
    """Values at and just beyond each end of a field's range."""
    rng = entry.get("range") or {}
    out: list[float] = []
    for end in (rng.get("min"), rng.get("max")):
        if end is not None:
            v = float(end["value"])
            out += [v, v * (1 + 1e-9) + 1e-12, v * (1 - 1e-9) - 1e-12]
    return out


def _inside(entry: dict) -> st.SearchStrategy[float]:
    """Numbers inside the field's range (most of them then fly)."""
    rng = entry.get("range") or {}
    lo = rng["min"]["value"] if rng.get("min") else -1e3
    hi = rng["max"]["value"] if rng.get("max") else 1e3
    return st.floats(float(lo), float(min(hi, 1e6)), allow_nan=False)


def _number(entry: dict) -> st.SearchStrategy[str]:
    nums = st.one_of(st.sampled_from(WILD + _edges(entry)), _inside(entry), _inside(entry),
                     st.floats(-1e3, 1e3, allow_nan=False), st.floats(min_value=1e-320, max_value=1e308))
    text = nums.map(repr)
    if entry["kind"] == "int":
        text = st.one_of(st.integers(-5, 20).map(str), st.sampled_from(["2", "3", "12", "13", "6.6", "-1", "1e3",
                                                                        str(2**64), str(2**64 - 1)]))
    return st.one_of(text, st.sampled_from(["nan", "inf", "-inf", "true", '"x"', "[1, 2]"]))


@st.composite
def override(draw) -> str:
    path, entry = draw(st.sampled_from(LEAVES))
    kind = entry["kind"]
    if kind == "bool":
        value = draw(st.sampled_from(["true", "false", "1", '"yes"']))
    elif kind == "enum":
        value = draw(st.sampled_from([f'"{v}"' for v in entry["values"]] + ['"nope"', "3"]))
    elif kind == "vec3":
        item = _number({**entry, "kind": "float"})
        value = "[" + ", ".join(draw(st.lists(item, min_size=3, max_size=3))) + "]"
        value = draw(st.sampled_from([value, "[0, 0]", "[0, 0, 15]", "[1e308, 1e308, 1]"]))
    else:
        value = draw(_number(entry))
    return f"{path}={value}"


SECONDS = st.one_of(
    st.sampled_from(["0.01", "0.05", "0.1", "0.2", "0.25", "0.3", "1.0005", "1.005", "0.0001", "1e-300", "0",
                     "-1", "1e308", "1e15", "86400.01", "inf", "nan"]),
    st.floats(0.0, 0.3, allow_nan=False).map(repr),
)


def _run(argv: list[str]) -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(argv)
    return code, err.getvalue()


def _first_problem(stderr: str) -> str:
    lines = [x for x in stderr.splitlines() if x.strip() and not x.startswith("gustlab:")]
    return lines[0].strip() if lines else stderr.strip()


@settings(max_examples=200)
@given(preset=st.sampled_from(["thesis-quad", "f450", "crazyflie", "thesis-tri", "thesis-hexa"]),
       overrides=st.lists(override(), max_size=3), seconds=SECONDS)
def test_validate_and_fly_agree_without_hang_or_traceback(preset, overrides, seconds):
    path = str(PRESETS / f"{preset}.toml")
    sets = [a for o in overrides for a in ("--set", o)]
    CASE_FILE.write_text(f"preset {preset}\nseconds {seconds}\n" + "\n".join(overrides) + "\n")
    faulthandler.dump_traceback_later(WATCHDOG_S, exit=True, file=sys.__stderr__)
    try:
        v_code, v_err = _run(["validate", path, "--seconds", seconds, *sets])
        f_code, f_err = _run(["fly", "--config", path, "--seconds", seconds, "--json", *sets])
    finally:
        faulthandler.cancel_dump_traceback_later()
    assert v_code in (0, 2), v_err
    assert f_code in (0, 2), f_err
    assert "Traceback" not in v_err + f_err
    assert v_code == f_code, f"validate exit {v_code} ({v_err!r}) but fly exit {f_code} ({f_err!r})"
    event("flown" if v_code == 0 else "refused by both")
    if v_code == 2:
        assert _first_problem(v_err) == _first_problem(f_err)
