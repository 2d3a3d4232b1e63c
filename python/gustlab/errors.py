"""The one error tree of gustlab.

    GustlabError
    ├── ConfigError       a configuration the engine cannot run with (bad value, unknown key,
    │                     bad TOML, bad override); names the field, the value and what is allowed
    └── SimulationError   something went wrong while running a simulation

    KeyboardInterrupt
    └── RunInterrupted    Ctrl-C stopped ``Simulator.run``; ``.result`` holds what was flown

A :class:`ConfigError` carries one or more :class:`Problem` s; ``str(err)`` prints one problem
per line in the form ``airframe.rotors = 13: allowed 3 ≤ rotors ≤ 12``. The attributes
``field``, ``value`` and ``allowed`` of the error are those of its first problem.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

__all__ = ["GustlabError", "ConfigError", "SimulationError", "RunInterrupted", "Problem", "MISSING", "format_value"]


class _Missing:
    """Sentinel for "no value was given" (a required field left out)."""

    _instance: _Missing | None = None

    def __new__(cls) -> _Missing:
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __repr__(self) -> str:
        return "<missing>"


MISSING: Any = _Missing()


def format_value(value: Any, limit: int = 80) -> str:
    """Render a config value the way it would be written in TOML (``true``, ``"thesis"``, ``nan``)."""
    text = _fmt(value)
    if len(text) > limit:
        text = text[: limit - 1] + "…"
    return text


def _fmt(v: Any) -> str:
    if v is MISSING:
        return "<missing>"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {_fmt(x)}" for k, x in v.items()) + "}"
    if v is None:
        return "<none>"
    return repr(v)


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a configuration.

    field:   dotted path of the offending field, e.g. ``airframe.rotors`` or ``wind[0].intensity``
             (for a TOML syntax error: the file name).
    value:   the offending value as given (``MISSING`` if a required field was left out).
    allowed: what would be accepted, e.g. ``3 ≤ rotors ≤ 12`` or ``one of "rk4", "semi_implicit"``.
    reason:  optional short statement of what is wrong, e.g. ``not a finite number``.
    line:    1-based line in the source file, when known (TOML syntax errors).
    """

    field: str
    value: Any
    allowed: str
    reason: str | None = None
    line: int | None = None

    def __str__(self) -> str:
        if self.line is not None:
            head = f"{self.field}:{self.line}: {format_value(self.value)}"
        else:
            head = f"{self.field} = {format_value(self.value)}"
        if self.reason and not self.allowed:
            body = self.reason
        else:
            body = f"{self.reason}; allowed {self.allowed}" if self.reason else f"allowed {self.allowed}"
        return f"{head}: {body}"


class GustlabError(Exception):
    """Base class of every error gustlab raises on purpose."""


class ConfigError(GustlabError):
    """A configuration value the engine cannot run with.

    Construct either with one problem (``ConfigError("airframe.rotors", 13, "3 ≤ rotors ≤ 12")``)
    or with several (``ConfigError(problems=[...])``). ``source`` names the file (or preset)
    the configuration came from, if any.
    """

    def __init__(
        self,
        field: str | None = None,
        value: Any = MISSING,
        allowed: str = "",
        *,
        reason: str | None = None,
        problems: Iterable[Problem] | None = None,
        source: str | None = None,
    ) -> None:
        probs = list(problems or [])
        if field is not None:
            probs.insert(0, Problem(field, value, allowed, reason))
        if not probs:
            raise TypeError("ConfigError needs a field or at least one problem")
        self.problems: tuple[Problem, ...] = tuple(probs)
        self.source = source
        super().__init__(str(self))

    # The first problem's parts, for the common single-problem case.
    @property
    def field(self) -> str:
        return self.problems[0].field

    @property
    def value(self) -> Any:
        return self.problems[0].value

    @property
    def allowed(self) -> str:
        return self.problems[0].allowed

    @property
    def fields(self) -> tuple[str, ...]:
        """Every offending field path, in the order reported."""
        return tuple(p.field for p in self.problems)

    def with_source(self, source: str) -> ConfigError:
        """The same problems, attributed to ``source`` (a file path or preset name)."""
        return ConfigError(problems=self.problems, source=source)

    def __str__(self) -> str:
        text = "\n".join(str(p) for p in self.problems)
        if self.source:
            text += f"\n(in {self.source})"
        return text

    def __reduce__(self):  # picklable (studies ship errors between processes)
        return (_rebuild_config_error, (self.problems, self.source))


def _rebuild_config_error(problems: tuple[Problem, ...], source: str | None) -> ConfigError:
    return ConfigError(problems=problems, source=source)


class SimulationError(GustlabError):
    """A simulation could not be built or run (raised by the simulator layer)."""


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) stopped :meth:`gustlab.Simulator.run` within about 0.1 s of engine work.

    A ``KeyboardInterrupt``, so code that stops on Ctrl-C still does. ``result`` is the
    :class:`~gustlab.RunResult` of the samples recorded before the interrupt (every vehicle at the
    same time; fewer samples than asked for); ``seconds`` is the length asked for and ``flown_s``
    the time simulated before the stop. The simulator stays usable, at the time of the stop.
    """

    def __init__(self, result: Any, seconds: float, flown_s: float) -> None:
        self.result = result
        self.seconds = seconds
        self.flown_s = flown_s
        super().__init__(f"interrupted after {flown_s:g} s of a {seconds:g} s run")
