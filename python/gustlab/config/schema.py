"""Walking the config models by path: which keys exist where, what a field accepts.

Used by the error translator (to name fields and say what is allowed) and by overrides (to
reject unknown paths with the list of valid keys at that level).
"""

from __future__ import annotations

import difflib
import json
import types
import typing
from dataclasses import dataclass
from typing import Any, Literal, Union

import annotated_types as at
from pydantic import BaseModel
from pydantic.fields import FieldInfo

Part = typing.Union[str, int]  # noqa: UP007 — a runtime alias


def unwrap(tp: Any) -> Any:
    """Strip ``Annotated[...]`` layers."""
    while typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    return tp


def is_model(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, BaseModel)


def union_members(tp: Any) -> tuple[Any, ...]:
    tp = unwrap(tp)
    if typing.get_origin(tp) in (Union, types.UnionType):
        return tuple(unwrap(a) for a in typing.get_args(tp))
    return ()


def tag_models(tp: Any) -> dict[str, type[BaseModel]]:
    """For a discriminated union on ``type``: tag → model; else {}."""
    out: dict[str, type[BaseModel]] = {}
    for m in union_members(tp):
        if is_model(m) and "type" in m.model_fields:
            lit = unwrap(m.model_fields["type"].annotation)
            for tag in typing.get_args(lit):
                out[tag] = m
    return out


def sequence_item(tp: Any, index: int) -> Any:
    """Element type of ``tuple[X, ...]``/``tuple[A, B, C]``/``list[X]`` at ``index`` (None if not a sequence)."""
    tp = unwrap(tp)
    origin = typing.get_origin(tp)
    if origin not in (tuple, list):
        return None
    args = typing.get_args(tp)
    if origin is list or (len(args) == 2 and args[1] is Ellipsis):
        return args[0]
    return args[index] if 0 <= index < len(args) else None


def format_path(parts: typing.Sequence[Part]) -> str:
    """``("wind", 0, "intensity")`` → ``wind[0].intensity``."""
    out = ""
    for p in parts:
        if isinstance(p, int):
            out += f"[{p}]"
        else:
            out += ("." if out else "") + str(p)
    return out


@dataclass
class Located:
    """Where a location points in the schema."""

    path: list[Part]  # the location without union tags
    container: type[BaseModel] | None  # model holding the last named key (None if the walk left the models)
    name: str | None  # last named key
    info: FieldInfo | None  # its field (None if unknown)
    unknown: bool  # the last named key is not a field of ``container``
    inside_field: bool  # the location points inside the field (e.g. an element of a vector)


def locate(root: type[BaseModel], loc: typing.Sequence[Part], data: Any = None) -> Located:
    """Follow ``loc`` from ``root``. Union tags in ``loc`` (as pydantic reports them) are dropped;
    without a tag, ``data`` (the raw input) decides the member of a tagged union."""
    cur: Any = root
    path: list[Part] = []
    container: type[BaseModel] | None = None
    name: str | None = None
    info: FieldInfo | None = None
    inside = False
    node = data
    for part in loc:
        tags = tag_models(cur)
        if tags:
            if isinstance(part, str) and part in tags:
                cur = tags[part]
                continue
            if isinstance(node, dict) and node.get("type") in tags:
                cur = tags[node["type"]]
            elif isinstance(part, str) and tags:
                # No tag known: use the union of all members' keys for naming purposes.
                cur = _first_with(tags, part)
        members = union_members(cur)
        if members and isinstance(part, str) and not is_model(cur):
            models = [m for m in members if is_model(m)]
            if part not in {k for m in models for k in m.model_fields}:
                continue  # a union-member label such as "literal['alternating']"
            cur = next(m for m in models if part in m.model_fields)
        if is_model(cur) and isinstance(part, str):
            container, name = cur, part
            info = cur.model_fields.get(part)
            path.append(part)
            node = node.get(part) if isinstance(node, dict) else None
            inside = False
            if info is None:
                return Located(path, container, name, None, True, False)
            cur = info.annotation
            continue
        if isinstance(part, int):
            path.append(part)
            node = node[part] if isinstance(node, (list, tuple)) and 0 <= part < len(node) else None
            item = sequence_item(cur, part)
            cur = item if item is not None else Any
            inside = inside or not is_model(unwrap(cur))
            if is_model(unwrap(cur)) or tag_models(cur):
                inside = False
            continue
        path.append(part)
        inside = True
    return Located(path, container, name, info, False, inside)


def _first_with(tags: dict[str, type[BaseModel]], key: str) -> type[BaseModel]:
    for m in tags.values():
        if key in m.model_fields:
            return m
    return next(iter(tags.values()))


def model_keys(model: type[BaseModel]) -> list[str]:
    return list(model.model_fields)


def suggest(word: str, choices: typing.Iterable[str]) -> str | None:
    match = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    return match[0] if match else None


def _num(x: Any) -> str:
    if isinstance(x, float) and x.is_integer():
        return str(int(x))
    return str(x)


def range_text(name: str, info: FieldInfo | None) -> str:
    """``3 ≤ rotors ≤ 12``, ``0 < arm_length_m``, or '' when the field has no range."""
    if info is None:
        return ""
    lo = hi = ""
    for m in info.metadata:
        if isinstance(m, at.Ge):
            lo = f"{_num(m.ge)} ≤ "
        elif isinstance(m, at.Gt):
            lo = f"{_num(m.gt)} < "
        elif isinstance(m, at.Le):
            hi = f" ≤ {_num(m.le)}"
        elif isinstance(m, at.Lt):
            hi = f" < {_num(m.lt)}"
    if not lo and not hi:
        return ""
    if hi == f" ≤ {2**64 - 1}":
        hi = ""
    return f"{lo}{name}{hi}"


def type_text(tp: Any) -> str:
    tp = unwrap(tp)
    if typing.get_origin(tp) is Literal:
        return "one of " + ", ".join(json.dumps(a) for a in typing.get_args(tp))
    if tp is bool:
        return "true or false"
    if tp is int:
        return "an integer"
    if tp is float:
        return "a finite number"
    if tp is str:
        return "a string"
    if is_model(tp):
        return "a table with keys: " + ", ".join(tp.model_fields)
    if typing.get_origin(tp) in (tuple, list):
        return "a list"
    return "a valid value"


def allowed_text(name: str, info: FieldInfo | None, *, range_only: bool = False) -> str:
    """What a field accepts, for messages."""
    if info is None:
        return "a valid value"
    extra = info.json_schema_extra if isinstance(info.json_schema_extra, dict) else {}
    if "allowed" in extra:
        return str(extra["allowed"])
    rng = range_text(name, info)
    if range_only and rng:
        return rng
    kind = type_text(info.annotation)
    return f"{kind}, {rng}" if rng else kind
