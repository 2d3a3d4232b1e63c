"""``key.path=value`` overrides (the CLI's ``--set``), applied to a Scenario and re-validated.

- The key is a dotted path with optional list indices: ``airframe.rotors``, ``wind[0].intensity``,
  ``control.pid.rate.kp``. An index equal to the list's length appends (``wind[1]={type=...}``).
- The value is a TOML literal (``6``, ``20.5``, ``true``, ``"thesis"``, ``[0, 0, 15]``,
  ``{kp = 2}``); if it does not parse as one it is taken as a bare string (``fidelity=thesis``).
- A table value is merged into the existing table (``control.pid.rate={kp=30}`` keeps ki, kd);
  a wind component (a table with ``type``) replaces the element whole.
- Unknown paths are errors naming the path and the valid keys at that level; values go through
  the same validation as files.
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from ..errors import ConfigError
from .loading import deep_merge
from .schema import format_path, locate, model_keys, suggest

if TYPE_CHECKING:
    from .scenario import Scenario

_SEGMENT = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)")


def parse_key(key: str) -> list[str | int]:
    """``wind[0].intensity`` → ``["wind", 0, "intensity"]``; bad syntax → ConfigError."""
    parts: list[str | int] = []
    text = key.strip()
    if not text:
        raise ConfigError("<override>", key, "key.path=value, e.g. airframe.rotors=6", reason="empty key")
    for seg in text.split("."):
        m = _SEGMENT.fullmatch(seg)
        if not m:
            raise ConfigError(text, "…", "a dotted path of names with optional [index], e.g. wind[0].intensity",
                              reason=f"bad path segment {seg!r}")
        parts.append(m.group(1))
        parts.extend(int(i) for i in re.findall(r"\[(\d+)\]", m.group(2)))
    return parts


def parse_value(text: str) -> Any:
    """A TOML literal, or the stripped text as a bare string if it is not one."""
    raw = text.strip()
    if raw == "":
        raise ValueError("empty value")
    try:
        return tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        return raw


def parse_override(item: str) -> tuple[list[str | int], Any, str]:
    """``"airframe.rotors=6"`` → (path, value, key text)."""
    if not isinstance(item, str):
        raise ConfigError("<override>", item, 'a string "key.path=value"', reason="not a string")
    if "=" not in item:
        raise ConfigError("<override>", item, 'key.path=value, e.g. airframe.rotors=6', reason="no '='")
    key, _, value = item.partition("=")
    path = parse_key(key)
    try:
        parsed = parse_value(value)
    except ValueError:
        raise ConfigError(format_path(path), "", "a TOML value after '=' (6, 2.5, true, \"x\", [0, 0, 15])",
                          reason="empty value") from None
    return path, parsed, key.strip()


def _set(data: dict[str, Any], path: list[str | int], value: Any) -> None:
    """Set ``value`` at ``path`` in ``data`` (a Scenario dict), checking the path against the schema.

    Errors name the whole override path and, for an unknown key, the valid keys at that level.
    """
    from .scenario import Scenario

    full = format_path(path)
    node: Any = data
    for i, part in enumerate(path):
        last = i == len(path) - 1
        parent = format_path(path[:i]) or "the top level"
        if isinstance(part, str):
            where = locate(Scenario, path[: i + 1], data)
            if not isinstance(node, dict) or where.container is None:
                raise ConfigError(full, value, f"no key below {parent} (it is a value, not a table)",
                                  reason=f"unknown path: {parent} has no key `{part}`")
            keys = model_keys(where.container)
            if part not in keys:
                hint = suggest(part, keys)
                reason = f"unknown key `{part}` in {parent}" + (f" (did you mean `{hint}`?)" if hint else "")
                raise ConfigError(full, value, f"keys of {parent}: " + ", ".join(keys), reason=reason)
            if last:
                node[part] = _merge_value(node.get(part), value)
                return
            if part not in node:
                node[part] = {}
            node = node[part]
        else:
            if not isinstance(node, list):
                raise ConfigError(full, value, f"no index: {parent} is not a list",
                                  reason=f"unknown path: {parent} has no [{part}]")
            if part > len(node):
                raise ConfigError(full, value, f"an index 0 ≤ i ≤ {len(node)} in {parent} ({len(node)} appends)",
                                  reason="index out of range")
            if last:
                if part == len(node):
                    node.append(value)
                else:
                    node[part] = _merge_value(node[part], value)
                return
            if part == len(node):
                node.append({})
            node = node[part]


def _merge_value(old: Any, new: Any) -> Any:
    if isinstance(old, dict) and isinstance(new, dict) and "type" not in new:
        return deep_merge(old, new)
    return new


def apply_overrides(scenario: Scenario, overrides: Sequence[str] | str) -> Scenario:
    """A new Scenario with the overrides applied in order, validated as a whole."""
    from .scenario import Scenario

    items = [overrides] if isinstance(overrides, str) else list(overrides)
    data = scenario.to_dict()
    for item in items:
        path, value, _ = parse_override(item)
        _set(data, path, value)
    return Scenario.model_validate(data)


__all__ = ["apply_overrides", "parse_override", "parse_key", "parse_value", "deep_merge"]
