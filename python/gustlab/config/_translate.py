"""pydantic ``ValidationError`` → :class:`~gustlab.errors.ConfigError` (field path, value, allowed)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel, ValidationError

from ..errors import MISSING, ConfigError, Problem
from .schema import (
    allowed_text,
    format_path,
    is_model,
    locate,
    model_keys,
    suggest,
    tag_models,
    unwrap,
)

_REASONS = {
    "int_type": "not an integer",
    "int_from_float": "not an integer",
    "float_type": "not a number",
    "finite_number": "not a finite number",
    "bool_type": "not a boolean (true/false)",
    "string_type": "not a string",
    "literal_error": "not one of the choices",
    "tuple_type": "not a list",
    "list_type": "not a list",
    "model_type": "not a table",
    "model_attributes_type": "not a table",
    "dict_type": "not a table",
    "frozen_instance": "frozen",
}
_RANGE_TYPES = {"greater_than", "greater_than_equal", "less_than", "less_than_equal"}


def from_validation_error(exc: ValidationError, root: type[BaseModel], data: Any) -> ConfigError:
    """Translate every pydantic error of ``exc`` (raised validating ``data`` as ``root``)."""
    problems: list[Problem] = []
    for err in exc.errors(include_url=False):
        for p in _problems(err, root, data):
            if p not in problems:
                problems.append(p)
    if not problems:  # pragma: no cover - pydantic always reports at least one error
        problems.append(Problem("<config>", data, "a valid configuration", str(exc).splitlines()[0]))
    return ConfigError(problems=problems)


def _lookup(data: Any, path: list[Any]) -> Any:
    node = data
    for part in path:
        if isinstance(part, int) and isinstance(node, (list, tuple)) and 0 <= part < len(node):
            node = node[part]
        elif isinstance(part, str) and isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(part, str) and isinstance(node, BaseModel) and part in type(node).model_fields:
            node = getattr(node, part)
        else:
            return MISSING
    return node


def _problems(err: Mapping[str, Any], root: type[BaseModel], data: Any) -> list[Problem]:
    kind: str = err["type"]
    loc = list(err["loc"])
    where = locate(root, loc, data if isinstance(data, dict) else None)
    path = where.path
    name = where.name or ""
    info = where.info
    value = err.get("input", MISSING)
    ctx = err.get("ctx") or {}

    if kind == "gustlab_cross":
        base = format_path(path)
        out = []
        for rel, val, allowed, reason in ctx["problems"]:
            full = f"{base}.{rel}" if base and not rel.startswith("[") else f"{base}{rel}"
            out.append(Problem(full, val, allowed, reason))
        return out

    field = format_path(path)
    if kind == "extra_forbidden":
        keys = model_keys(where.container) if where.container else []
        hint = suggest(name, keys)
        section = format_path(path[:-1]) or "the top level"
        reason = f"unknown key (did you mean `{hint}`?)" if hint else "unknown key"
        return [Problem(field, value, f"keys of {section}: " + ", ".join(keys), reason)]

    if kind in ("union_tag_invalid", "union_tag_not_found"):
        tp = _field_type_at(root, loc)
        tags = list(tag_models(tp)) if tp is not None else []
        allowed = "one of " + ", ".join(f'"{t}"' for t in tags) if tags else "a known type"
        if kind == "union_tag_not_found":
            return [Problem(f"{field}.type", MISSING, allowed, "missing (required: which wind component)")]
        tag = value.get("type", MISSING) if isinstance(value, dict) else MISSING
        return [Problem(f"{field}.type", tag, allowed, "unknown component type")]

    if kind == "missing":
        if path and isinstance(path[-1], int) and where.inside_field:
            # A fixed-length vector with too few items: report the vector.
            vec_path = path[:-1]
            return [Problem(format_path(vec_path), _lookup(data, vec_path), allowed_text(name, info),
                            "too few items")]
        return [Problem(field, MISSING, allowed_text(name, info), "missing (required)")]

    if kind in ("too_long", "too_short"):
        return [Problem(field, value, allowed_text(name, info), f"{ctx.get('actual_length', '?')} items")]

    if kind == "gustlab_spin":
        return [Problem(field, value, allowed_text(name, info), "not a valid spin rule")]

    if kind in _RANGE_TYPES:
        if where.inside_field:
            return [Problem(field, value, allowed_text(name, info), None)]
        return [Problem(field, value, allowed_text(name, info, range_only=True), None)]

    reason = _REASONS.get(kind, err.get("msg", kind).rstrip(".").lower())
    if value is None:  # JSON null (an input left empty in the browser); TOML has no null
        reason = f"empty, {reason}"
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        tp = _field_type_at(root, loc)
        model = unwrap(tp) if tp is not None else None
        if model is not None and is_model(model):
            return [Problem(field, value, "a table with keys: " + ", ".join(model.model_fields), reason)]
        if tp is not None and tag_models(tp):
            return [Problem(field, value, "a wind table with type = " + ", ".join(f'"{t}"' for t in tag_models(tp)),
                            reason)]
    return [Problem(field or "<config>", value, allowed_text(name, info) if info else "a valid value", reason)]


def _field_type_at(root: type[BaseModel], loc: list[Any]) -> Any:
    """The declared type at ``loc`` (for list items: the item type)."""
    from .schema import sequence_item

    where = locate(root, loc)
    if where.info is None:
        return root if not loc else None
    tp = where.info.annotation
    if loc and isinstance(loc[-1], int):
        return sequence_item(tp, loc[-1])
    return tp
