"""Defaults of every model equal the Rust ``Default`` impls in crates/gustlab-core/src/config.rs.

The engine is the reference: the expected values come from `_core.default_config_json()`.
"""

import json

from gustlab import _core
from gustlab.config import Meta, Run, Scenario, SimConfig

# The engine is the reference: the Python schema must send exactly its defaults.
RUST_DEFAULTS = json.loads(_core.default_config_json())


def _types_equal(a, b):
    """Equal values *and* the same JSON types (a float stays a float, an int an int)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(_types_equal(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(_types_equal(x, y) for x, y in zip(a, b))
    return type(a) is type(b) and a == b


def test_sim_config_defaults_equal_rust_defaults():
    assert SimConfig().to_core_dict() == RUST_DEFAULTS
    assert _types_equal(json.loads(SimConfig().to_core_json()), RUST_DEFAULTS)


def test_scenario_defaults_are_sim_defaults_plus_meta_and_run():
    s = Scenario()
    assert s.sim_config.to_core_dict() == RUST_DEFAULTS
    assert s.run.to_dict() == {"duration_s": 30.0, "seed": 1, "telemetry_hz": 100.0, "measure_start_s": 0.0}
    assert s.meta == Meta()
    assert Run().duration_s == 30.0


def test_every_field_documents_its_unit():
    from gustlab.config import models, scenario

    seen = set()

    def visit(cls):
        if cls in seen:
            return
        seen.add(cls)
        for name, info in cls.model_fields.items():
            assert info.description and "[" in info.description and info.description.endswith("]"), (
                f"{cls.__name__}.{name} lacks a description with [unit]"
            )

    for cls in [scenario.Scenario, scenario.Meta, scenario.Run, models.SimConfig, *_all_sections()]:
        visit(cls)
    assert len(seen) >= 20


def _all_sections():
    from gustlab.config._base import Section

    out, todo = [], list(Section.__subclasses__())
    while todo:
        c = todo.pop()
        out.append(c)
        todo.extend(c.__subclasses__())
    return out


def test_models_are_frozen_and_hashable():
    s = Scenario()
    assert hash(s) == hash(Scenario())
    import pytest

    from gustlab.errors import ConfigError

    with pytest.raises(ConfigError):
        s.airframe.rotors = 6  # type: ignore[misc]
