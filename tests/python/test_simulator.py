"""The Simulator through its public API: runs, determinism, inputs, user controllers, errors."""

import numpy as np
import pytest

import gustlab
from gustlab import ConfigError, SimulationError, Simulator, load_preset


def physical_quad(**updates):
    sc = load_preset("thesis-quad").with_overrides(
        ['fidelity="physical"', 'control.controller="pid"', "control.rate_hz=500"]
    )
    return sc.with_updates(updates) if updates else sc


def test_quickstart_one_liner_runs_a_batch():
    s = gustlab.Simulator(gustlab.load_preset("thesis-quad"), n=20, seed=1)
    r = s.run(5.0)
    assert r.summary["runs"] == 20
    assert set(r.summary["measures"]) == {"delta_att_rad_s", "delta_alt_m", "delta_pos_m"}
    assert r.data.shape == (20, 500, len(s.channels(False)))  # N > 16: measures only


def test_pid_climbs_to_the_setpoint_and_holds():
    r = Simulator(physical_quad()).run(20.0)
    z = r.channel("z_m")[0]
    assert abs(z[-1] - 15.0) < 0.3
    assert r.summary["crashed"] == 0


def test_same_seed_same_run_index_is_bit_identical_whatever_n():
    sc = physical_quad()
    alone = Simulator(sc, n=1, seed=7, first_run_index=3).run(2.0, record="full")
    batch = Simulator(sc, n=8, seed=7, first_run_index=0).run(2.0, record="full")
    assert np.array_equal(alone.data[0].view(np.uint64), batch.data[3].view(np.uint64))
    assert not np.array_equal(batch.data[2], batch.data[3])  # other run indices differ


def test_threads_do_not_change_results():
    sc = physical_quad()
    a = Simulator(sc, n=32, seed=2, threads=1).run(1.0)
    b = Simulator(sc, n=32, seed=2, threads=2).run(1.0)
    assert np.array_equal(a.data.view(np.uint64), b.data.view(np.uint64))


def test_reset_reproduces_the_run():
    s = Simulator(physical_quad(), n=2)
    a = s.run(1.0).data.copy()
    s.reset()
    b = s.run(1.0).data
    assert np.array_equal(a, b)


def test_changing_gains_between_steps_changes_the_flight():
    a = Simulator(physical_quad())
    b = Simulator(physical_quad())
    a.run(2.0)
    b.run(2.0)
    b.set_control({"pid": {"altitude": {"kp": 1.0}}})
    assert b.scenario.control.pid.altitude.kp == 1.0
    za = a.run(2.0).channel("z_m")
    zb = b.run(2.0).channel("z_m")
    assert not np.allclose(za, zb)


def test_bad_gain_update_is_a_config_error_and_keeps_the_old_gains():
    s = Simulator(physical_quad())
    with pytest.raises(ConfigError) as e:
        s.set_control({"pid": {"altitude": {"kp": -1.0}}})
    assert "control.pid.altitude.kp" in str(e.value)
    assert s.scenario.control.pid.altitude.kp == physical_quad().control.pid.altitude.kp


def test_setpoint_moves_the_vehicle():
    s = Simulator(physical_quad())
    s.run(10.0)
    s.set_setpoint([2.0, -1.0, 10.0], yaw_deg=30.0)
    r = s.run(15.0, record="full")
    st = s.state
    assert np.allclose(st["p_W"][0], [2.0, -1.0, 10.0], atol=0.2)
    assert abs(np.degrees(r.channel("yaw_rad")[0, -1]) - 30.0) < 2.0


def test_open_loop_rotor_speeds_hover_in_place():
    sc = physical_quad(initial={"position_m": [0.0, 0.0, 10.0], "rotors_at_hover": True}, wind=[],
                       aero={"drag_quadratic": [0.0, 0.0, 0.0]})
    s = Simulator(sc)
    hover = s.model_info["hover_speed_rad_s"]
    s.set_rotor_speeds([hover] * 4)
    s.run(2.0)
    assert np.allclose(s.state["p_W"][0], [0.0, 0.0, 10.0], atol=1e-6)


def test_user_wrench_controller_runs_at_the_control_rate():
    sc = physical_quad(initial={"position_m": [0.0, 0.0, 10.0], "rotors_at_hover": True}, wind=[])
    s = Simulator(sc)
    mass = s.model_info["mass_kg"]
    calls = []

    def hover_controller(state):
        calls.append(state["t_s"])
        z, vz = state["p_W"][:, 2], state["v_W"][:, 2]
        thrust = mass * (9.81 + 4.0 * (10.0 - z) - 3.0 * vz)
        w = state["w_B"]
        torque = -0.01 * w
        return np.column_stack([thrust, torque])

    s.run(2.0, controller=hover_controller, command="wrench")
    assert len(calls) == int(2.0 / s.control_dt_s)
    assert np.diff(calls) == pytest.approx(s.control_dt_s)
    assert abs(s.state["p_W"][0, 2] - 10.0) < 0.05


def test_user_controller_with_wrong_shape_is_a_clear_error():
    s = Simulator(physical_quad())
    with pytest.raises(SimulationError, match=r"expected \(1, 4\)"):
        s.run(0.1, controller=lambda st: np.zeros(3), command="rotor_speeds")
    with pytest.raises(SimulationError, match="ZeroDivisionError"):
        s.run(0.1, controller=lambda st: 1 / 0)
    s.run(0.1)  # the simulator stays usable


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda s: s.run(-1.0), "seconds"),
        (lambda s: s.run(0.0005), "seconds"),
        (lambda s: s.run(1.0, telemetry_hz=3.0), "telemetry_hz"),
        (lambda s: s.run(1.0, telemetry_hz=2.2e-309), "telemetry_hz"),  # 1/(dt·rate) overflows
        (lambda s: s.run(1.0, record="some"), "record"),
        (lambda s: s.set_setpoint([0.0, 0.0]), "setpoint.position_m"),
        (lambda s: s.set_setpoint([0.0, 0.0, float("nan")]), "setpoint.position_m"),
        (lambda s: s.set_manual(thrust=1.5), "manual.thrust"),
        (lambda s: s.set_rotor_speeds([1.0, 2.0]), "rotor_speeds_rad_s"),
        (lambda s: s.step(-3), "steps"),
    ],
)
def test_bad_api_input_names_the_field(call, field):
    s = Simulator(physical_quad())
    with pytest.raises(ConfigError) as e:
        call(s)
    assert field in str(e.value)


def test_engine_rejections_become_config_errors():
    # Valid for the schema, impossible for the engine: rotors too weak to lift the vehicle.
    sc = physical_quad().with_overrides(["rotor.speed_max_rad_s=100"])
    with pytest.raises(ConfigError) as e:
        Simulator(sc)
    assert "rotor.speed_max_rad_s" in str(e.value) and "cannot lift" in str(e.value)
    with pytest.raises(ConfigError, match="n"):
        Simulator(sc, n=0)


def test_crash_is_recorded_and_frozen():
    sc = physical_quad(initial={"position_m": [0.0, 0.0, 30.0]}, control={"controller": "open-loop"}, wind=[],
                       aero={"drag_quadratic": [0.0, 0.0, 0.0], "angular_damping": [0.0, 0.0, 0.0]})
    s = Simulator(sc)
    s.set_rotor_speeds([0.0] * 4)
    r = s.run(4.0, record="full")
    assert r.summary["crashed"] == 1
    assert r.final_status[0] == 1
    z = r.channel("z_m")[0]
    assert np.all(np.isfinite(r.data))
    assert z[-1] == 0.0 and np.all(z[-50:] == z[-1])
    assert s.state["status_time_s"][0] == pytest.approx(np.sqrt(2 * 30.0 / 9.81), abs=0.01)


def test_time_runs_on_for_frozen_vehicles():
    # Vehicle 0 crashes at once; the batch clock and the telemetry time must not stop with it.
    sc = physical_quad(control={"controller": "open-loop"}, wind=[],
                       initial={"position_m": [0.0, 0.0, 0.0], "attitude_deg": [80.0, 0.0, 0.0]})
    s = Simulator(sc, n=2)
    r = s.run(0.5, record="full")
    assert r.final_status[0] == 1
    assert s.time_s == pytest.approx(0.5)
    assert r.t_s[-1] == pytest.approx(0.5)
    assert np.allclose(r.channel("t_s")[0], r.channel("t_s")[1])
