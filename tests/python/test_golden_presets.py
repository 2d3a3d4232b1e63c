"""The engine's golden-digest test flies the presets from JSON copies
(``crates/gustlab-core/tests/golden/presets/``): they must stay what the shipped TOML presets
resolve to, so that the digests pin the presets users fly."""

import json
from pathlib import Path

import pytest

from gustlab.config import load_preset, preset_names

GOLDEN = Path(__file__).resolve().parents[2] / "crates" / "gustlab-core" / "tests" / "golden" / "presets"


def test_every_preset_has_a_golden_copy():
    assert sorted(p.stem for p in GOLDEN.glob("*.json")) == preset_names()


@pytest.mark.parametrize("name", preset_names())
def test_golden_copy_is_the_preset(name):
    committed = json.loads((GOLDEN / f"{name}.json").read_text(encoding="utf-8"))
    # If a preset changed on purpose: regenerate the copy and update (with the reason) the
    # digests in crates/gustlab-core/tests/golden_digests.rs.
    assert json.loads(load_preset(name).to_core_json()) == committed
