"""Loading scenarios from TOML files, TOML text or dicts (with ``extends``).

``extends`` (top-level key, optional): the scenario starts from another one and changes what it
names. ``extends = "thesis-quad"`` names a preset; ``extends = "base.toml"`` (anything ending in
``.toml``) is a file, relative to the extending file. Tables are merged key by key, recursively;
anything else (numbers, strings, arrays, ``[[wind]]`` lists) is replaced whole. Chains are
allowed, cycles are an error. The resolved scenario has no ``extends`` (``to_toml`` writes it out
in full).
"""

from __future__ import annotations

import os
import re
import tomllib
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from ..errors import ConfigError, GustlabError, Problem
from .scenario import Scenario

Source = str | os.PathLike[str] | Mapping[str, Any]

_MAX_EXTENDS_DEPTH = 16


def deep_merge(base: Mapping[str, Any], top: Mapping[str, Any]) -> dict[str, Any]:
    """``top`` laid over ``base``: tables merge recursively, everything else is replaced."""
    out = dict(base)
    for key, value in top.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = value
    return out


def parse_toml(text: str, source: str = "<string>") -> dict[str, Any]:
    """TOML text → dict; a syntax error becomes a ConfigError naming the file, line and text."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        msg = str(exc)
        m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
        line = int(m.group(1)) if m else None
        lines = text.splitlines()
        snippet = lines[line - 1] if line and 0 < line <= len(lines) else ""
        reason = "invalid TOML: " + re.sub(r"\s*\(at line \d+, column \d+\)", "", msg)
        if m:
            reason += f" (column {m.group(2)})"
        raise ConfigError(problems=[Problem(source, snippet, "TOML syntax, see https://toml.io", reason, line)]) \
            from None


def read_toml_file(path: str | os.PathLike[str]) -> dict[str, Any]:
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError("scenario file", str(p), "an existing TOML file", reason="not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError("scenario file", str(p), "a readable UTF-8 TOML file", reason=str(exc)) from None
    return parse_toml(text, str(p))


def resolve_extends(
    data: Mapping[str, Any],
    base_dir: Path | None,
    *,
    chain: tuple[str, ...] = (),
    preset_reader: Callable[[str], dict[str, Any]] | None = None,
) -> dict[str, Any]:
    """Follow ``extends`` until none is left; returns the merged raw dict."""
    data = dict(data)
    if "extends" not in data:
        return data
    target = data.pop("extends")
    if not isinstance(target, str) or not target:
        raise ConfigError("extends", target, 'a preset name (e.g. "thesis-quad") or a path ending in .toml',
                          reason="not a preset name or file")
    if len(chain) >= _MAX_EXTENDS_DEPTH:
        raise ConfigError("extends", target, f"at most {_MAX_EXTENDS_DEPTH} levels", reason="chain too long")
    if target.endswith(".toml"):
        path = (base_dir or Path.cwd()) / target
        key = str(path.resolve())
        if key in chain:
            raise ConfigError("extends", target, "a scenario that does not extend itself", reason="cycle")
        base = read_toml_file(path)
        next_dir: Path | None = path.parent
    else:
        key = f"preset:{target}"
        if key in chain:
            raise ConfigError("extends", target, "a preset that does not extend itself", reason="cycle")
        if preset_reader is None:
            from .presets import read_preset_raw

            preset_reader = read_preset_raw
        base = preset_reader(target)
        next_dir = None
    base = resolve_extends(base, next_dir, chain=chain + (key,), preset_reader=preset_reader)
    return deep_merge(base, data)


def scenario_from_dict(data: Mapping[str, Any], *, base_dir: Path | None = None, source: str | None = None
                       ) -> Scenario:
    """Validate a raw dict (after resolving ``extends``) into a Scenario."""
    if not isinstance(data, Mapping):
        raise ConfigError("<scenario>", data, "a table (dict) of sections", reason="not a table")
    try:
        resolved = resolve_extends(data, base_dir)
        return Scenario.model_validate(resolved)
    except ConfigError as exc:
        raise (exc.with_source(source) if source and not exc.source else exc) from None


def load_scenario(source: Source) -> Scenario:
    """Load a scenario from a TOML file path or from a dict (the TOML structure as Python data).

    Raises :class:`~gustlab.errors.ConfigError` for anything wrong, naming field, value and what
    is allowed (for TOML syntax errors: the file and line).
    """
    try:
        if isinstance(source, Mapping):
            return scenario_from_dict(source)
        if isinstance(source, (str, os.PathLike)):
            path = Path(source)
            data = read_toml_file(path)
            return scenario_from_dict(data, base_dir=path.parent, source=str(path))
    except ConfigError:
        raise
    except GustlabError:
        raise
    except RecursionError:
        raise ConfigError("<scenario>", "…", "a reasonably nested configuration", reason="nested too deeply") \
            from None
    raise ConfigError("<scenario>", repr(source), "a path to a TOML file or a dict", reason="unsupported source")


def loads_scenario(text: str, *, source: str = "<string>", base_dir: str | os.PathLike[str] | None = None
                   ) -> Scenario:
    """Load a scenario from TOML text (``extends`` files resolve relative to ``base_dir``)."""
    if not isinstance(text, str):
        raise ConfigError("<scenario>", repr(text), "TOML text (str)", reason="not a string")
    data = parse_toml(text, source)
    return scenario_from_dict(data, base_dir=Path(base_dir) if base_dir else None,
                              source=None if source == "<string>" else source)
