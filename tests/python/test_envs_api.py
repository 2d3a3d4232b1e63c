"""Gymnasium environments: the API contract (env_checker), spaces, and bad input."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import gustlab.envs
from gustlab import ConfigError
from gustlab.envs import ACTION_MODES, ENV_IDS, ActionError


@pytest.mark.parametrize("mode", ACTION_MODES)
@pytest.mark.parametrize("env_id", ENV_IDS)
def test_check_env_passes(env_id, mode):
    env = gym.make(env_id, action_mode=mode)
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


@pytest.mark.parametrize("airframe", ["thesis-tri", "thesis-hexa", "crazyflie"])
def test_any_preset_airframe_flies(airframe):
    env = gym.make("gustlab/HoverInWind-v0", airframe=airframe, action_mode="rotor_speeds")
    check_env(env.unwrapped, skip_render_check=True)
    n_rotors = gustlab.load_preset(airframe).airframe.rotors
    assert env.action_space.shape == (n_rotors,)
    assert env.observation_space.shape == (18 + n_rotors,)


def test_spaces_and_registration():
    for env_id in ENV_IDS:
        assert env_id in gym.registry
    env = gym.make("gustlab/Waypoints-v0")
    assert env.action_space == gym.spaces.Box(-1.0, 1.0, (4,), np.float32)
    obs, info = env.reset(seed=3)
    assert obs.shape == (22,) and obs.dtype == np.float32 and info == {}
    vec = gym.make_vec("gustlab/HoverInWind-v0", num_envs=3, vectorization_mode="vector_entry_point")
    assert isinstance(vec.unwrapped, gustlab.envs.GustlabVectorEnv)
    assert vec.observation_space.shape == (3, 22)


def test_zero_action_is_hover_in_calm_air():
    """a = 0 maps to hover: with no wind and no perturbation the vehicle stays put (rotor mode)."""
    env = gustlab.envs.GustlabEnv("GustRejection", action_mode="rotor_speeds", randomize=False,
                                  task_options={"gust_mps": 0.0})
    env.reset(seed=0)
    ep = env.episodes
    ep.batch.reset_vehicles(np.array([0], np.uint64), np.array([1], np.uint64), np.array([0], np.uint64),
                            np.array([[0, 0, 10, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0.0]]), np.array([[0, 0, 10, 0.0]]))
    for _ in range(100):
        obs, *_ = env.step(np.zeros(4, np.float32))
    assert np.max(np.abs(obs[0:6])) < 1e-6  # 1 s at hover speed: no drift (m, m/s)


@pytest.mark.parametrize("bad", [np.array([0.1, np.nan, 0.0, 0.0]), np.array([np.inf, 0, 0, 0])])
def test_non_finite_action_raises_naming_entry(bad):
    env = gym.make("gustlab/HoverInWind-v0").unwrapped
    env.reset(seed=0)
    with pytest.raises(ActionError, match=r"action\[\d\]: got (nan|inf); allowed finite"):
        env.step(bad)


def test_wrong_action_shape_raises():
    env = gym.make("gustlab/HoverInWind-v0").unwrapped
    env.reset(seed=0)
    with pytest.raises(ActionError, match=r"got shape \(3,\); allowed shape \(4,\)"):
        env.step(np.zeros(3))
    with pytest.raises(ActionError, match="not a numeric array"):
        env.step("up")
    venv = gustlab.envs.make_vec("gustlab/HoverInWind-v0", num_envs=2, seed=0)
    venv.reset()
    with pytest.raises(ActionError, match=r"got shape \(4,\); allowed shape \(2, 4\)"):
        venv.step(np.zeros(4))


def test_out_of_bounds_action_clipped_by_default_refused_on_request():
    clipped = gustlab.envs.GustlabEnv("HoverInWind", randomize=False)
    exact = gustlab.envs.GustlabEnv("HoverInWind", randomize=False)
    clipped.reset(seed=1)
    exact.reset(seed=1)
    a = np.array([3.0, -7.0, 0.5, 1.0])
    o1, *_ = clipped.step(a)
    o2, *_ = exact.step(np.clip(a, -1, 1))
    assert np.array_equal(o1, o2)
    assert np.array_equal(o1[18:], np.array([1.0, -1.0, 0.5, 1.0], np.float32))  # the last action, clipped
    strict = gustlab.envs.GustlabEnv("HoverInWind", clip_actions=False)
    strict.reset(seed=1)
    with pytest.raises(ActionError, match=r"action\[0\]: got 3.0; allowed -1 <= a <= 1"):
        strict.step(a)


def test_unknown_airframe_lists_presets():
    with pytest.raises(ConfigError) as err:
        gym.make("gustlab/HoverInWind-v0", airframe="x500")
    assert err.value.field == "airframe" and "thesis-quad" in str(err.value) and "crazyflie" in str(err.value)


def test_unknown_action_mode_lists_modes():
    with pytest.raises(ConfigError) as err:
        gym.make("gustlab/HoverInWind-v0", action_mode="velocity")
    assert err.value.field == "action_mode"
    assert all(m in str(err.value) for m in ACTION_MODES)


@pytest.mark.parametrize(
    "kwargs, field",
    [({"action_hz": 0}, "action_hz"), ({"action_hz": 300.0}, "action_hz"), ({"thrust_gain_spread": 0.7}, "thrust_gain_spread"),
     ({"task_options": {"gusts": 2}}, "task_options"), ({"task_options": {"episode_s": -1.0}}, "task_options.episode_s")],
)
def test_bad_options_name_the_field(kwargs, field):
    with pytest.raises(ConfigError) as err:
        gym.make("gustlab/GustRejection-v0", **kwargs)
    assert err.value.field == field


def test_render_modes_are_refused():
    # (gym.make would warn first that "human" is not in metadata["render_modes"], which is empty)
    with pytest.raises(ConfigError) as err:
        gustlab.envs.GustlabEnv(render_mode="human")
    assert err.value.field == "render_mode"


def test_bad_vector_options():
    with pytest.raises(ConfigError) as err:
        gustlab.envs.make_vec("gustlab/HoverInWind-v0", num_envs=0)
    assert err.value.field == "num_envs"
    with pytest.raises(ConfigError) as err:
        gustlab.envs.make_vec("gustlab/Hover-v0", num_envs=2)
    assert err.value.field == "env_id" and "gustlab/Waypoints-v0" in str(err.value)
    with pytest.raises(ConfigError) as err:
        gustlab.envs.make_vec("gustlab/HoverInWind-v0", num_envs=2, seed=[1, 2, 3])
    assert err.value.field == "seed"


def test_step_before_reset_raises():
    env = gustlab.envs.GustlabEnv()
    with pytest.raises(gym.error.ResetNeeded):
        env.step(np.zeros(4))
