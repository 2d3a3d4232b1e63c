"""The controllers' gains as the gains panel sees them, all from the engine's config schema.

Every controller with gains (the schema's controller list: ``gains`` = its ``control`` key) has a
table (``control.<key>``, a schema struct). Its PID tables (``PidGains``) and its numbers are what
the page sets live: :func:`gain_fields` describes them once (Hello), :func:`gains_of` carries their
values (every ControlState), and :func:`loop_update` / :func:`number_update` check a change
(SetGains / SetGain) against the schema's ranges before the Simulator sees it, so a bad value is
refused with its field, value and what is allowed, and the vehicle keeps its gains. Fields of
other kinds (none today) are set through Settings or the config, not the panel.
A new controller needs nothing here: its table is read from the schema.
"""

from __future__ import annotations

import math
from typing import Any

from ..config import engine_schema
from ..config.control import ControlConfig
from ..errors import ConfigError
from . import protocol as P

PID_STRUCT = "PidGains"
"""The schema struct of one PID table (its fields: kp, ki, kd)."""


def gains_keys() -> list[str]:
    """The ``control`` keys of the controllers with gains, in the schema's order."""
    return [c["gains"] for c in engine_schema.controllers() if c["gains"] is not None]


def flyable_names() -> list[str]:
    """The controllers the page may switch to: those with gains."""
    return [c["name"] for c in engine_schema.controllers() if c["gains"] is not None]


def _is_pid(entry: dict[str, Any]) -> bool:
    return entry["kind"] == "table" and entry.get("struct") == PID_STRUCT


def _panel_entries(key: str) -> list[dict[str, Any]]:
    """The schema entries of ``control.<key>`` the panel sets: PID tables and floats, in order."""
    struct = engine_schema.spec("ControlConfig", key)["struct"]
    return [f for f in engine_schema.struct(struct)["fields"] if _is_pid(f) or f["kind"] == "float"]


def _number_field(entry: dict[str, Any], path: str) -> P.GainField:
    return P.GainField(name=entry["name"], path=path, kind="float", unit=entry["unit"], doc=entry["doc"], terms=[],
                       **engine_schema.limits(entry))


def _field(key: str, entry: dict[str, Any]) -> P.GainField:
    path = f"control.{key}.{entry['name']}"
    if not _is_pid(entry):
        return _number_field(entry, path)
    terms = [_number_field(t, f"{path}.{t['name']}") for t in engine_schema.struct(PID_STRUCT)["fields"]]
    return P.GainField(name=entry["name"], path=path, kind="pid", unit=entry["unit"], doc=entry["doc"], min=None,
                       min_inclusive=False, max=None, max_inclusive=False, terms=terms)


def gain_fields() -> dict[str, list[P.GainField]]:
    """Per control key, the fields of its gains table with unit, doc and range (sent in Hello)."""
    return {key: [_field(key, e) for e in _panel_entries(key)] for key in gains_keys()}


def gains_of(control: ControlConfig) -> dict[str, dict[str, P.GainValue]]:
    """The current value of every field of :func:`gain_fields` (for ControlState)."""
    c = control.to_dict()
    out: dict[str, dict[str, P.GainValue]] = {}
    for key in gains_keys():
        out[key] = {e["name"]: P.Gains(**c[key][e["name"]]) if _is_pid(e) else float(c[key][e["name"]])
                    for e in _panel_entries(key)}
    return out


def check_flyable(name: str) -> None:
    """Refuse a switch to a controller without gains (the page offers only the others)."""
    if name not in flyable_names():
        raise ConfigError("controller", name, "one of the controllers with gains: " + ", ".join(flyable_names()))


def _entry(key: str, name: str, pid: bool, what: str) -> dict[str, Any]:
    """The schema entry of ``control.<key>.<name>``, which must be a PID table (``pid``) or a
    number; ``what`` is the message's field (``loop`` or ``field``) an error names."""
    entries = {e["name"]: e for e in _panel_entries(key)}
    wanted = [n for n, e in entries.items() if _is_pid(e) == pid]
    allowed = f"one of the {key} {'PID tables' if pid else 'numbers'}: {', '.join(wanted) or 'none'}"
    entry = entries.get(name)
    if entry is None:
        raise ConfigError(what, name, allowed, reason=f"control.{key} has no such {'PID table' if pid else 'number'}")
    if _is_pid(entry) != pid:
        other = ('a number: set it with a "gain" message (field, value)' if pid
                 else 'a PID table: set it with a "gains" message (loop, kp, ki, kd)')
        raise ConfigError(what, name, allowed, reason=f"control.{key}.{name} is {other}")
    return entry


def _checked(entry: dict[str, Any], path: str, value: float) -> float:
    """``value`` if it is finite and in the schema's range of ``entry``; else a ConfigError naming ``path``."""
    allowed = engine_schema.range_words(entry, entry["name"])
    if not math.isfinite(value):
        raise ConfigError(path, value, allowed, reason="not a finite number")
    if not engine_schema.in_range(entry, value):
        raise ConfigError(path, value, allowed)
    return float(value)


def loop_update(msg: P.SetGains) -> dict[str, Any]:
    """The ``control`` update of a SetGains (the given terms of one PID table), checked."""
    _entry(msg.controller, msg.loop, pid=True, what="loop")
    path = f"control.{msg.controller}.{msg.loop}"
    terms = {t["name"]: t for t in engine_schema.struct(PID_STRUCT)["fields"]}
    gains = {k: _checked(t, f"{path}.{k}", getattr(msg, k)) for k, t in terms.items() if getattr(msg, k) is not None}
    return {msg.controller: {msg.loop: gains}}


def number_update(msg: P.SetGain) -> dict[str, Any]:
    """The ``control`` update of a SetGain (one number of a gains table), checked."""
    entry = _entry(msg.controller, msg.field, pid=False, what="field")
    value = _checked(entry, f"control.{msg.controller}.{msg.field}", msg.value)
    return {msg.controller: {msg.field: value}}
