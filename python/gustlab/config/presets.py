"""Presets: scenario TOMLs shipped in ``gustlab/presets/`` (package data, read via importlib.resources).

A preset may ``extends = "<other preset>"`` (see :mod:`.loading`). Every preset cites where its
numbers come from in ``[meta] sources``.
"""

from __future__ import annotations

from importlib import resources
from typing import Any

from ..errors import ConfigError
from .loading import parse_toml, scenario_from_dict
from .scenario import Scenario

_PACKAGE = "gustlab"
_DIR = "presets"


def _preset_files() -> dict[str, Any]:
    root = resources.files(_PACKAGE).joinpath(_DIR)
    return {f.name[: -len(".toml")]: f for f in root.iterdir() if f.name.endswith(".toml")}


def preset_names() -> list[str]:
    """Names of every shipped preset, sorted."""
    return sorted(_preset_files())


def read_preset_raw(name: str) -> dict[str, Any]:
    """The preset's TOML as a dict (``extends`` not yet resolved)."""
    files = _preset_files()
    if not isinstance(name, str) or name not in files:
        raise ConfigError("preset", name, "one of: " + ", ".join(sorted(files)), reason="unknown preset")
    return parse_toml(files[name].read_text(encoding="utf-8"), f"preset {name} ({name}.toml)")


def load_preset(name: str) -> Scenario:
    """Load a shipped preset by name (e.g. ``"thesis-quad"``)."""
    return scenario_from_dict(read_preset_raw(name), source=f"preset {name}")


def list_presets() -> list[tuple[str, str]]:
    """(name, one-line description) of every preset, sorted by name."""
    out = []
    for name in preset_names():
        desc = load_preset(name).meta.description.strip().splitlines()
        out.append((name, desc[0] if desc else ""))
    return out
