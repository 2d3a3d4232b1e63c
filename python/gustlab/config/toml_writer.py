"""A small TOML writer for resolved scenarios (tables, arrays of tables, scalars, arrays).

Floats are written with ``repr`` (shortest round-tripping form), so ``load(to_toml(s)) == s``.
"""

from __future__ import annotations

import json
import math
import re
from typing import Any

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k: str) -> str:
    return k if _BARE_KEY.match(k) else json.dumps(k, ensure_ascii=False)


def _value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):  # never happens for validated configs
            raise ValueError(f"cannot write non-finite float {v!r}")
        text = repr(v)
        return text if any(c in text for c in ".en") else text + ".0"
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def _is_table_array(v: Any) -> bool:
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(x, dict) for x in v)


def _emit(lines: list[str], path: list[str], table: dict[str, Any], header: str | None) -> None:
    simple = [(k, v) for k, v in table.items() if not isinstance(v, dict) and not _is_table_array(v)]
    tables = [(k, v) for k, v in table.items() if isinstance(v, dict)]
    arrays = [(k, v) for k, v in table.items() if _is_table_array(v)]
    if header is not None:
        if lines:
            lines.append("")
        lines.append(header)
    for k, v in simple:
        lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in tables:
        sub = path + [_key(k)]
        _emit(lines, sub, v, f"[{'.'.join(sub)}]")
    for k, items in arrays:
        sub = path + [_key(k)]
        for item in items:
            _emit(lines, sub, item, f"[[{'.'.join(sub)}]]")


def dumps(data: dict[str, Any], comment: str | None = None) -> str:
    lines: list[str] = []
    if comment:
        lines.extend(f"# {c}" if c else "#" for c in comment.splitlines())
    _emit(lines, [], data, None)
    return "\n".join(lines) + "\n"


def scenario_to_toml(scenario: Any) -> str:
    data = scenario.to_dict()
    ordered = {"fidelity": data.pop("fidelity"), "meta": data.pop("meta"), "run": data.pop("run"), **data}
    return dumps(ordered, comment="gustlab scenario, fully resolved (written by Scenario.to_toml)")
