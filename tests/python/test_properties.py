"""Property tests: every bad config raises ConfigError (never another exception), naming the field."""

import copy
import math

from hypothesis import given
from hypothesis import strategies as st

from gustlab.config import load_preset, load_scenario, loads_scenario, preset_names
from gustlab.config.schema import format_path
from gustlab.errors import ConfigError

PRESETS = preset_names()
BASES = {name: load_preset(name).to_dict() for name in PRESETS}
ENUMS = {("fidelity",), ("airframe", "mass_mode"), ("simulation", "integrator"), ("control", "controller"),
         ("airframe", "spin")}


def leaves(node, path=()):
    """(path, value) of every scalar leaf, including list elements."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, path + (i,))
    else:
        yield path, node


def tables(node, path=()):
    if isinstance(node, dict):
        yield path
        for k, v in node.items():
            yield from tables(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from tables(v, path + (i,))


def vectors(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from vectors(v, path + (k,))
    elif isinstance(node, list) and len(node) == 3 and all(isinstance(x, float) for x in node):
        yield path


def setpath(data, path, value):
    node = data
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


def delpath(data, path):
    node = data
    for p in path[:-1]:
        node = node[p]
    del node[path[-1]]


def wrong_type_for(value):
    if isinstance(value, bool):
        return st.sampled_from(["yes", 1, 0, 1.5, [True], {"a": 1}])
    if isinstance(value, int):
        return st.sampled_from(["6", True, 6.5, [6], {"n": 6}])
    if isinstance(value, float):
        return st.sampled_from(["1.0", True, False, [1.0], {"x": 1.0}, None])
    if isinstance(value, str):
        return st.sampled_from([5, 2.5, True, [value], {"s": value}])
    return st.just(object())


def check(data, expected_path):
    try:
        load_scenario(data)
    except ConfigError as e:
        text = str(e)
        assert expected_path in text, f"{expected_path!r} not in:\n{text}"
        return
    raise AssertionError(f"no ConfigError for mutation at {expected_path}")


@st.composite
def wrong_type_case(draw):
    data = copy.deepcopy(BASES[draw(st.sampled_from(PRESETS))])
    path, value = draw(st.sampled_from(list(leaves(data))))
    setpath(data, path, draw(wrong_type_for(value)))
    return data, path


@given(wrong_type_case())
def test_wrong_types_raise_config_error_naming_the_field(case):
    data, path = case
    check(data, format_path(path))


@st.composite
def whole_table_case(draw):
    data = copy.deepcopy(BASES[draw(st.sampled_from(PRESETS))])
    path = draw(st.sampled_from([p for p in tables(data) if p]))
    setpath(data, path, draw(st.sampled_from([5, "x", 1.5, True])))
    return data, path


@given(whole_table_case())
def test_tables_replaced_by_scalars(case):
    data, path = case
    check(data, format_path(path))


@st.composite
def unknown_key_case(draw):
    data = copy.deepcopy(BASES[draw(st.sampled_from(PRESETS))])
    path = draw(st.sampled_from(list(tables(data))))
    key = draw(st.from_regex(r"[a-z_]{1,12}", fullmatch=True).filter(lambda k: k != "extends"))
    node = data
    for p in path:
        node = node[p]
    if key in node:
        key = key + "_zz"
    node[key] = draw(st.sampled_from([1, "x", 2.0, True, [1]]))
    return data, path + (key,)


@given(unknown_key_case())
def test_unknown_keys_at_any_level(case):
    data, path = case
    check(data, format_path(path))


@st.composite
def non_finite_case(draw):
    data = copy.deepcopy(BASES[draw(st.sampled_from(PRESETS))])
    floats = [p for p, v in leaves(data) if isinstance(v, float)]
    path = draw(st.sampled_from(floats))
    setpath(data, path, draw(st.sampled_from([math.nan, math.inf, -math.inf])))
    return data, path


@given(non_finite_case())
def test_nan_and_inf_everywhere(case):
    data, path = case
    check(data, format_path(path))


@st.composite
def vector_length_case(draw):
    data = copy.deepcopy(BASES[draw(st.sampled_from(PRESETS))])
    path = draw(st.sampled_from(list(vectors(data))))
    n = draw(st.sampled_from([0, 1, 2, 4, 7]))
    setpath(data, path, [1.0] * n)
    return data, path


@given(vector_length_case())
def test_wrong_vector_lengths(case):
    data, path = case
    check(data, format_path(path))


@st.composite
def bad_enum_case(draw):
    data = copy.deepcopy(BASES[draw(st.sampled_from(PRESETS))])
    path = draw(st.sampled_from(sorted(ENUMS) + [("wind", 0, "type")]))
    bad = draw(st.text(min_size=0, max_size=12).filter(
        lambda s: s not in {"physical", "thesis", "parts", "constant_total", "rk4", "semi_implicit",
                            "thesis-pid", "pid", "open-loop", "alternating", "constant", "gust", "dryden"}))
    setpath(data, path, bad)
    return data, path


@given(bad_enum_case())
def test_bad_enum_strings(case):
    data, path = case
    check(data, format_path(path))


OUT_OF_RANGE = [
    (("airframe", "rotors"), [2, 13, 0, -1, 100]),
    (("airframe", "tilt_deg"), [60.5, -61.0, 1e9]),
    (("airframe", "cant_deg"), [45.5, -90.0]),
    (("airframe", "arm_length_m"), [0.0, -0.1]),
    (("airframe", "center_mass_kg"), [0.0, -1.0]),
    (("airframe", "body_size_m", 1), [0.0, -0.05]),
    (("airframe", "rotor_height_m"), [1.5, -2.0]),
    (("rotor", "thrust_coefficient"), [0.0, -1e-5]),
    (("rotor", "motor_time_constant_s"), [0.0]),
    (("aero", "air_density_kg_m3"), [0.0]),
    (("aero", "drag_quadratic", 2), [-0.1]),
    (("thesis_model", "frame_rate_hz"), [0.5, 20000.0]),
    (("simulation", "dt_s"), [0.1, 1e-6]),
    (("simulation", "gravity_mps2"), [-9.81, 200.0]),
    (("control", "rate_hz"), [0.5, 200000.0, 300.0, 333.0]),
    (("control", "max_tilt_deg"), [0.5, 81.0]),
    (("control", "thesis_pid", "position", "kd"), [-0.1]),
    (("ground", "crash_tilt_deg"), [181.0, 0.0]),
    (("ground", "crash_speed_mps"), [0.0]),
    (("wind", 0, "intensity"), [100.5, -1.0]),
    (("wind", 0, "noise_rate_per_s"), [1001.0]),
    (("run", "duration_s"), [0.0, -30.0]),
    (("run", "seed"), [-1, 2**64]),
    (("run", "telemetry_hz"), [0.0, 3000.0, 333.0]),
    (("run", "measure_start_s"), [-1.0, 30.0, 99.0]),
]


@given(st.sampled_from(PRESETS), st.sampled_from(OUT_OF_RANGE), st.data())
def test_out_of_range(preset, case, data_):
    path, values = case
    data = copy.deepcopy(BASES[preset])
    setpath(data, path, data_.draw(st.sampled_from(values)))
    check(data, format_path(path))


@st.composite
def missing_required_case(draw):
    data = copy.deepcopy(BASES[draw(st.sampled_from(PRESETS))])
    key = draw(st.sampled_from(sorted(data["wind"][0])))
    delpath(data, ("wind", 0, key))
    return data, ("wind", 0, key)


@given(missing_required_case())
def test_missing_wind_fields(case):
    data, path = case
    check(data, format_path(path))


# --- anything at all: ConfigError or a valid Scenario, never another exception ----------------
json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4),
    max_leaves=12,
)


@given(st.dictionaries(st.sampled_from(list(BASES["thesis-quad"]) + ["x", "extends"]), json_values, max_size=5))
def test_arbitrary_data_never_escapes(data):
    try:
        load_scenario(data)
    except ConfigError:
        pass


@given(st.text(max_size=200))
def test_arbitrary_toml_text_never_escapes(text):
    try:
        loads_scenario(text)
    except ConfigError:
        pass


SEGMENTS = st.sampled_from(["airframe", "rotors", "wind", "wind[0]", "wind[9]", "intensity", "control", "pid",
                            "rate", "kp", "bogus", "x", "[0]", "", " ", "run", "seed", "meta", "sources[0]"])


@given(st.lists(SEGMENTS, min_size=0, max_size=4), st.text(max_size=12))
def test_arbitrary_overrides_never_escape(segments, value):
    quad = load_preset("thesis-quad")
    try:
        quad.with_overrides([".".join(segments) + "=" + value])
    except ConfigError:
        pass


@given(st.text(max_size=40))
def test_arbitrary_override_strings_never_escape(item):
    try:
        load_preset("thesis-quad").with_overrides([item])
    except ConfigError:
        pass


@given(st.sampled_from(["airframe.rotorz", "airframe.yaw_servo.enable", "wind[0].intensit", "control.pid.ratee.kp",
                        "run.seeds", "meta.nam", "bogus"]), st.sampled_from(["1", "true", "x", "[1]"]))
def test_unknown_override_paths_name_the_path(key, value):
    try:
        load_preset("thesis-quad").with_overrides([f"{key}={value}"])
    except ConfigError as e:
        assert e.field == key and "unknown key" in str(e) and "keys of" in e.allowed
        return
    raise AssertionError("accepted an unknown path")
