"""The Settings panel's server side (issue 16, Missing 9): errors name the field the user typed
in, non-integers are refused, the inputs and controllers come from the engine's schema."""

import json

import pytest

from gustlab.config import engine_schema, load_preset
from gustlab.server.app import handle_text
from gustlab.server.session import Session


@pytest.fixture(scope="module")
def session():
    return Session(load_preset("thesis-quad"))


def apply(session, **changes):
    settings = {**session.hello().settings.model_dump(), **changes}
    replies = handle_text(session, json.dumps({"type": "apply", "settings": settings}))
    return [r.model_dump() for r in replies]


def only_error(replies):
    assert len(replies) == 1 and replies[0]["type"] == "error", replies
    return replies[0]


def test_a_huge_payload_names_the_payload(session):
    err = only_error(apply(session, payload_kg=1e9))
    assert err["field"] == "airframe.payload_kg", err
    assert "1000000000.0" in err["message"] and "<none>" not in err["message"]


def test_a_payload_too_heavy_to_hover_names_the_payload_and_the_reason(session):
    # In range (≤ 1000 kg) but more than the thesis model's 10 N per rotor can hold.
    err = only_error(apply(session, payload_kg=50.0))
    assert err["field"] == "airframe.payload_kg", err
    assert "50.0" in err["message"] and "hover" in err["message"] and "<none>" not in err["message"]


def test_an_empty_wind_field_names_that_field(session):
    wind = session.hello().settings.wind
    gust = {"type": "gust", "amplitude_mps": 3.0, "direction_deg": 0.0, "start_s": 5.0, "rise_time_s": None,
            "hold": False}
    err = only_error(apply(session, wind=[*wind, gust]))
    assert err["field"] == f"wind[{len(wind)}].rise_time_s", err
    assert ".bool" not in err["message"] and "not a number" in err["message"]


def test_fractional_rotors_are_refused_not_rounded(session):
    err = only_error(apply(session, rotors=6.6))
    assert err["field"] == "airframe.rotors", err
    assert "6.6" in err["message"] and "not an integer" in err["message"]
    assert session.hello().settings.rotors == 4  # the old vehicle stays


def test_an_empty_settings_number_names_its_config_field(session):
    err = only_error(apply(session, arm_length_m=None))
    assert err["field"] == "airframe.arm_length_m", err


def test_a_good_apply_still_rebuilds(session):
    replies = apply(session, rotors=6)
    assert replies[-1]["type"] == "hello" and replies[-1]["model"]["rotors"] == 6
    apply(session, rotors=4)


def test_the_inputs_and_controllers_come_from_the_engine_schema(session):
    hello = session.hello()
    fields = {f.name: f for f in hello.settings_fields}
    rotors = engine_schema.spec("AirframeConfig", "rotors")
    assert fields["rotors"].kind == "int" and fields["rotors"].path == "airframe.rotors"
    assert (fields["rotors"].min, fields["rotors"].max) == (rotors["range"]["min"]["value"],
                                                            rotors["range"]["max"]["value"])
    arm = engine_schema.spec("AirframeConfig", "arm_length_m")
    assert fields["arm_length_m"].max == arm["range"]["max"]["value"] and fields["arm_length_m"].unit == "m"
    assert fields["fidelity"].values == engine_schema.spec("SimConfig", "fidelity")["values"]
    assert [c.name for c in hello.controllers] == engine_schema.spec("ControlConfig", "controller")["values"]
    assert {c.name: c.gains for c in hello.controllers}["thesis-pid"] == "thesis_pid"


def test_the_wind_fields_carry_the_schema_ranges(session):
    gust = next(t for t in session.hello().wind_types if t.type == "gust")
    rise = next(f for f in gust.fields if f.name == "rise_time_s")
    entry = engine_schema.spec("GustWind", "rise_time_s")
    assert (rise.min, rise.max) == (entry["range"]["min"]["value"], entry["range"]["max"]["value"])
    constant = next(t for t in session.hello().wind_types if t.type == "constant")
    assert constant.fields[0].max is None  # a speed limit on the vector's length, not on each item
