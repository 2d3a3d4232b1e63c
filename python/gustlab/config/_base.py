"""Building blocks shared by every config section: strict scalar types, the field helper, the base.

Strictness (same for every field):
- numbers: ``int`` or ``float`` only; ``true``/``false`` and strings are rejected, NaN and ±inf too;
- integers: ``int`` only (``6.0`` is rejected, a count is a count);
- booleans: ``true``/``false`` only; strings: strings only;
- fixed-length vectors: exactly that many numbers (a TOML array or Python list/tuple);
- unknown keys are rejected at every level; every model is frozen (immutable, hashable).

Partial sections keep the defaults of what they do not name, *including inside nested tables*:
``[control.pid.rate] kp = 30`` keeps the default ``ki`` and ``kd`` of the rate loop (5, 0), not the
zeros of a bare ``PidGains``. (serde's ``#[serde(default)]`` would take ``PidGains::default()``
for the missing gains; the Python layer resolves everything and sends all fields, so the engine
receives what the user meant.)
"""

from __future__ import annotations

import math
from contextvars import ContextVar
from typing import Annotated, Any, ClassVar

from pydantic import BaseModel, ConfigDict, Field, Strict, ValidationError, model_validator
from pydantic_core import PydanticCustomError, PydanticUndefined

from ..errors import ConfigError
from . import engine_schema

# --- strict scalar types -----------------------------------------------------------------------
Float = Annotated[float, Strict()]
"""A finite number (int accepted, bool and str rejected; NaN/inf rejected by the model config)."""
Int = Annotated[int, Strict()]
Bool = Annotated[bool, Strict()]
Str = Annotated[str, Strict()]

Vec3 = tuple[Float, Float, Float]
"""Three finite numbers (x, y, z); their range is the schema's (``Section._schema_checks``)."""

_NESTING: ContextVar[bool] = ContextVar("gustlab_config_nesting", default=False)
"""True while a config model is being validated (nested constructions must not translate)."""

USIZE_MAX = 2**64 - 1
"""Largest value of a Rust ``usize``/``u64`` on the 64-bit targets we build for."""


def field(
    default: Any = PydanticUndefined,
    doc: str = "",
    unit: str = "–",
    *,
    ge: float | None = None,
    gt: float | None = None,
    le: float | None = None,
    lt: float | None = None,
    allowed: str | None = None,
) -> Any:
    """A documented field: ``doc`` in prose, ``unit`` in brackets (``–`` = dimensionless).

    ``allowed`` overrides the generated description of the accepted values (used in messages).
    """
    extra: dict[str, Any] = {"unit": unit}
    if allowed is not None:
        extra["allowed"] = allowed
    return Field(
        default,
        description=f"{doc} [{unit}]",
        ge=ge,
        gt=gt,
        le=le,
        lt=lt,
        json_schema_extra=extra,
    )


def cross_error(problems: list[tuple[str, Any, str, str | None]]) -> PydanticCustomError:
    """A cross-field error: ``(relative field path, value, allowed, reason)`` per problem.

    The translator in :mod:`._translate` joins each relative path onto the model's location, so
    the message names e.g. ``airframe.yaw_servo.enabled`` however deep the model sits.
    """
    return PydanticCustomError("gustlab_cross", "cross-field check failed", {"problems": problems})


class Section(BaseModel):
    """Base of every config model: frozen, no unknown keys, no NaN/inf, defaults merged deeply."""

    model_config = ConfigDict(
        frozen=True,
        extra="forbid",
        allow_inf_nan=False,
        validate_default=False,
        hide_input_in_errors=False,
        use_attribute_docstrings=False,
    )

    schema_struct: ClassVar[str | None] = None
    """The struct of the engine's schema this model mirrors (its fields, ranges, defaults)."""

    def __init__(self, /, **data: Any) -> None:
        # pydantic-core calls a custom __init__ for nested models too; only the outermost call
        # translates, so nested errors keep their full location (``airframe.rotors``).
        if _NESTING.get():
            super().__init__(**data)
            return
        token = _NESTING.set(True)
        try:
            super().__init__(**data)
        except ValidationError as exc:
            from ._translate import from_validation_error

            raise from_validation_error(exc, type(self), data) from None
        finally:
            _NESTING.reset(token)

    @classmethod
    def model_validate(cls, obj: Any, *args: Any, **kwargs: Any):  # type: ignore[override]
        """Validate ``obj``; raises :class:`~gustlab.errors.ConfigError` (never a pydantic error)."""
        if _NESTING.get():
            return super().model_validate(obj, *args, **kwargs)
        token = _NESTING.set(True)
        try:
            return super().model_validate(obj, *args, **kwargs)
        except ValidationError as exc:
            from ._translate import from_validation_error

            raise from_validation_error(exc, cls, obj) from None
        finally:
            _NESTING.reset(token)

    def __setattr__(self, name: str, value: Any) -> None:
        raise ConfigError(
            f"{type(self).__name__}.{name}",
            value,
            "no assignment: configs are frozen; build a new one (e.g. Scenario.with_overrides)",
        )

    @model_validator(mode="before")
    @classmethod
    def _merge_nested_defaults(cls, data: Any) -> Any:
        # A nested table given in part is laid over this field's own default (see module doc).
        if not isinstance(data, dict):
            return data
        merged = None
        for name, info in cls.model_fields.items():
            value = data.get(name)
            if isinstance(value, dict) and isinstance(info.default, BaseModel):
                if merged is None:
                    merged = dict(data)
                merged[name] = {**info.default.model_dump(), **value}
        return data if merged is None else merged

    @model_validator(mode="after")
    def _schema_checks(self) -> Any:
        # What pydantic's field constraints cannot say: vector items (or a vector's norm), and
        # ranges checked only while a flag is set (the yaw servo's) — from the same schema table.
        if self.schema_struct is None:
            return self
        problems: list[tuple[str, Any, str, str | None]] = []
        for entry in engine_schema.struct(self.schema_struct)["fields"]:
            name = entry["name"]
            value = getattr(self, name)
            if entry["kind"] == "vec3":
                if entry.get("range_of") == "norm":
                    words = engine_schema.range_words(entry, "|v|")
                    norm = math.sqrt(sum(x * x for x in value))
                    if not engine_schema.in_range(entry, norm):
                        problems.append((name, list(value), f"a vector v with {words}",
                                         f"length {norm:.6g}"))
                else:
                    for i, x in enumerate(value):
                        if not engine_schema.in_range(entry, x):
                            problems.append((f"{name}[{i}]", x, engine_schema.range_words(entry, f"{name}[{i}]"), None))
            flag = entry.get("only_when")
            if flag is not None and getattr(self, flag) is True and not engine_schema.in_range(entry, value):
                problems.append((name, value, engine_schema.range_words(entry, name) + f" (while {flag})", None))
        if problems:
            raise cross_error(problems)
        return self

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-compatible data (lists, dicts, numbers, strings, booleans)."""
        return self.model_dump(mode="json")
