"""API argument fuzz: hypothesis throws values of every type and size (None, bools, huge and
negative integers, NaN and inf, strings, bytes, nested lists, numpy scalars, dicts, objects) at the
Simulator's constructor and methods. Each call either works or raises ConfigError (bad argument)
or SimulationError — never a TypeError, ValueError, OverflowError, panic or abort. A small memory
limit keeps every accepted run short."""

from __future__ import annotations

import os
from contextlib import contextmanager

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from gustlab import ConfigError, SimulationError, Simulator, load_preset
from gustlab.limits import MEMORY_LIMIT_ENV

SCENARIO = load_preset("f450")

plausible = st.sampled_from([0, 1, 2, 3, 4, 10, 0.0, 0.01, 0.1, 0.5, 1.0, 2.0, 50.0, 100.0, "full", "measures",
                             "auto", "wrench", "rotor_speeds", [0.0, 0.0, 1.0], [500.0] * 4])
wild = st.one_of(
    st.none(), st.booleans(), st.integers(-2**70, 2**70), st.floats(), st.floats(-1e6, 1e6),
    st.text(max_size=5), st.binary(max_size=3),
    st.lists(st.one_of(st.floats(), st.integers(-2**66, 2**66), st.text(max_size=2)), max_size=6),
    st.lists(st.lists(st.floats(-1e3, 1e3), min_size=4, max_size=4), min_size=1, max_size=3),
    st.sampled_from([np.float64(0.5), np.int64(3), np.uint64(2**64 - 1), np.float32("nan"), np.bool_(True)]),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
    st.just(object()), st.just(lambda state: np.zeros((1, 4))),
)
value = st.one_of(plausible, wild)
ALLOWED = (ConfigError, SimulationError)


@contextmanager
def small_memory_limit(n_bytes: int = 4_000_000):
    old = os.environ.get(MEMORY_LIMIT_ENV)
    os.environ[MEMORY_LIMIT_ENV] = str(n_bytes)
    try:
        yield
    finally:
        if old is None:
            del os.environ[MEMORY_LIMIT_ENV]
        else:
            os.environ[MEMORY_LIMIT_ENV] = old


def _kwargs(draw, names):
    return {k: draw(value) for k in names if draw(st.booleans())}


@st.composite
def constructor_args(draw):
    return _kwargs(draw, ["n", "seed", "first_run_index", "threads"])


@settings(max_examples=120)
@given(constructor_args())
def test_constructor_arguments(kwargs):
    with small_memory_limit():
        try:
            sim = Simulator(SCENARIO, **kwargs)
        except ALLOWED:
            return
        assert sim.n >= 1


METHODS = {
    "run": ["seconds", "telemetry_hz", "record", "measure_start_s", "controller", "command"],
    "set_setpoint": ["position_m", "yaw_deg"],
    "set_manual": ["thrust", "roll", "pitch", "yaw_rate"],
    "set_rotor_speeds": ["rad_s", "servo_rad"],
    "set_wrench": ["thrust_n", "torque_B_nm"],
    "step": ["steps"],
    "step_sample": ["steps"],
    "steps_for": ["seconds"],
    "set_control": ["updates"],
}
REQUIRED = {"set_setpoint": ["position_m"], "set_rotor_speeds": ["rad_s"], "set_wrench": ["thrust_n"],
            "steps_for": ["seconds"], "set_control": ["updates"]}


@st.composite
def method_calls(draw):
    name = draw(st.sampled_from(sorted(METHODS)))
    kwargs = _kwargs(draw, METHODS[name])
    for k in REQUIRED.get(name, []):
        kwargs.setdefault(k, draw(value))
    # Keep accepted calls short (the sizes past the limits are refused, and tested, anyway).
    if name in ("step", "step_sample") and isinstance(kwargs.get("steps"), int) and kwargs["steps"] > 10**5:
        kwargs["steps"] = -kwargs["steps"]
    seconds = kwargs.get("seconds")
    if name == "run" and isinstance(seconds, (int, float)) and not isinstance(seconds, bool) and abs(seconds) > 2:
        kwargs["seconds"] = 1e12 if seconds > 0 else -1e12
    return name, kwargs


@settings(max_examples=300)
@given(st.integers(1, 5), st.lists(method_calls(), min_size=1, max_size=4))
def test_method_arguments(n, calls):
    with small_memory_limit():
        sim = Simulator(SCENARIO, n=n, threads=1)
        for name, kwargs in calls:
            try:
                out = getattr(sim, name)(**kwargs)
            except ALLOWED:
                continue
            if name == "run":
                summary = out.summary  # the result of any accepted run summarises
                assert summary["runs"] == n
                out.per_run()
        sim.run(0.01)  # the simulator survives whatever came before
