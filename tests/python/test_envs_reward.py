"""Reward, termination and truncation on hand-made states; the task frame; a good policy beats a random one."""

import math
from dataclasses import replace

import numpy as np
import pytest

from gustlab.envs import GustlabEnv, GustlabVectorEnv
from gustlab.envs.core import EpisodeBatch
from gustlab.envs.frames import quat_wxyz_from_rpy
from gustlab.envs.policies import PositionHold
from gustlab.envs.tasks import RATE_WEIGHT_S_PER_RAD, VELOCITY_WEIGHT_S_PER_M, hover_in_wind


def _place(env, p_W, v_W=(0, 0, 0), rpy=(0, 0, 0), w_B=(0, 0, 0)):
    """Put environment 0's vehicle in a hand-made state (world frame) without stepping."""
    q = quat_wxyz_from_rpy(*rpy)
    body = np.array([[*p_W, *v_W, *q, *w_B]], dtype=float)
    env.episodes.batch.reset_vehicles(np.array([0], np.uint64), np.array([9], np.uint64), np.array([0], np.uint64),
                                      body, np.array([[*p_W, rpy[2]]], dtype=float))


def _judge(env, k=4):
    """Reward and flags of the current state (as after a step) without stepping the engine."""
    a = np.zeros((1, k))
    obs, r, term, trunc = env.episodes.observe(a, None)
    return obs[0], r[0], bool(term[0]), bool(trunc[0])


def _env(task="HoverInWind", **kw):
    env = GustlabEnv(task, randomize=False, **kw)
    env.reset(seed=0)
    return env


def test_reward_at_target_at_rest_is_one():
    env = _env()
    _place(env, (0, 0, 10))
    obs, r, term, trunc = _judge(env)
    assert r == 1.0 and not term and not trunc
    assert np.array_equal(obs[0:6], np.zeros(6, np.float32))


def test_reward_terms_on_hand_made_states():
    env = _env()
    _place(env, (0, 2.5, 10), v_W=(3, 4, 0), w_B=(0, 0, 2))
    _, r, term, _ = _judge(env)
    expected = 1 - 2.5 / 5.0 - VELOCITY_WEIGHT_S_PER_M * 5.0 - RATE_WEIGHT_S_PER_RAD * 2.0
    assert r == pytest.approx(expected, abs=1e-12) and not term


def test_leaving_the_arena_terminates_with_the_penalty():
    env = _env()
    _place(env, (0, 0, 16))  # 6 m above the target, arena radius 5 m
    _, r, term, trunc = _judge(env)
    assert term and not trunc
    assert r == pytest.approx(1 - 6 / 5 - 10.0, abs=1e-12)


def test_crash_terminates():
    env = _env()
    _place(env, (0, 0, 0.05), v_W=(0, 0, -6))  # hits the ground at 6 m/s (crash speed 2 m/s)
    env.step(np.zeros(4))
    assert env.episodes.batch.kinematics()[1][0] == 1  # the engine's crashed status
    _, r, term, _ = _judge(env)
    assert term and r < -9


def test_time_limit_truncates():
    env = _env("GustRejection")
    steps = env.episodes.max_steps
    assert steps == 500  # 5 s at 100 Hz
    hold, obs = PositionHold.for_env(env), env.reset(seed=0)[0]
    for t in range(steps):
        obs, r, term, trunc, _ = env.step(hold(obs))
        assert not term
        assert trunc == (t == steps - 1)


def test_waypoint_reached_gives_bonus_and_advances():
    env = _env("Waypoints", task_options={"count": 2})
    ep = env.episodes
    wp = ep.targets_T[0]
    _place(env, tuple(wp[0] + [0.1, 0, 0]))
    obs, r, term, _ = _judge(env)
    assert ep.target_index[0] == 1 and not term
    assert r == pytest.approx(1 - 0.1 / 8.0 + 10.0, abs=1e-9)
    assert np.allclose(obs[0:3], wp[0] + [0.1, 0, 0] - wp[1], atol=1e-5)  # error to the next waypoint
    _place(env, tuple(wp[1]))
    _, r, term, _ = _judge(env)
    assert term and r == pytest.approx(11.0, abs=1e-9)  # the last one: done


def test_task_frame_turns_position_and_attitude():
    """With a turned task frame ψ, a vehicle with world heading ψ + 0.3 has heading 0.3 in the
    task frame, and a world offset reads back turned by −ψ."""
    env = GustlabEnv("HoverInWind", randomize=True)
    env.reset(seed=4)
    ep = env.episodes
    psi = math.atan2(ep.sin_psi[0], ep.cos_psi[0])
    assert abs(psi) > 1e-3
    _place(env, (1.0, 0.0, 10.0), rpy=(0, 0, psi + 0.3))
    obs, *_ = _judge(env)
    assert np.allclose(obs[0:3], [math.cos(psi), -math.sin(psi), 0], atol=1e-6)
    r = obs[6:15].reshape(3, 3)
    assert np.allclose(r, [[math.cos(0.3), -math.sin(0.3), 0], [math.sin(0.3), math.cos(0.3), 0], [0, 0, 1]], atol=1e-6)


def test_turned_task_frame_is_a_turned_wind():
    """The wind-direction randomisation: an episode whose task frame is turned by ψ (wind along
    world +x) flies exactly like an unturned episode in the same wind turned by −ψ — checked
    against a second engine batch built with that turned wind."""
    wind = {"mean_wind_mps": 6.0, "turbulence_mps": 0.0, "gust_mps": 0.0}
    turned = GustlabVectorEnv(3, "HoverInWind", thrust_gain_spread=0.0, task_options=wind)
    turned.reset(seed=5)
    ep = turned.episodes
    psi = np.arctan2(ep.sin_psi, ep.cos_psi)
    yaw_T = np.array([0.3, -1.0, 2.0])
    p_T = np.array([[0.5, -0.2, 10.3], [-0.4, 0.1, 9.8], [0.0, 0.6, 10.1]])
    rows = [EpisodeBatch(replace(hover_in_wind(**wind), wind=({"type": "constant", "velocity_mps":
                                 [6.0 * math.cos(-a), 6.0 * math.sin(-a), 0.0]},)), 1, randomize=False) for a in psi]
    for i, ref in enumerate(rows):
        c, s = math.cos(psi[i]), math.sin(psi[i])
        p_W = (c * p_T[i, 0] - s * p_T[i, 1], s * p_T[i, 0] + c * p_T[i, 1], p_T[i, 2])
        _place_row(ep, i, p_W, psi[i] + yaw_T[i])
        ref.reset([0], [np.random.default_rng(0)])
        _place_row(ref, 0, p_T[i], yaw_T[i])
    actions = np.random.default_rng(3).uniform(-0.5, 0.5, size=(150, 3, 4))
    for t in range(150):
        obs, *_ = turned.step(actions[t])
        ref_obs = []
        for i, ref in enumerate(rows):
            ref.advance(actions[t, i : i + 1])
            ref_obs.append(ref.observe(actions[t, i : i + 1], None)[0][0])
    assert np.abs(obs[:, 3:6]).max() > 0.5  # the wind moved them
    assert np.allclose(obs, np.array(ref_obs), rtol=0, atol=1e-4)  # float32 observations


def _place_row(episodes, i, p_W, yaw_W):
    q = quat_wxyz_from_rpy(0.0, 0.0, yaw_W)
    episodes.batch.reset_vehicles(np.array([i], np.uint64), np.array([1], np.uint64), np.array([0], np.uint64),
                                  np.array([[*p_W, 0, 0, 0, *q, 0, 0, 0]], dtype=float), np.array([[*p_W, yaw_W]], dtype=float))


def _returns(policy, n=8, seed=100, steps=1000):
    venv = GustlabVectorEnv(n, "HoverInWind", action_mode="attitude", seed=seed)
    obs, _ = venv.reset()
    total, alive = np.zeros(n), np.ones(n, bool)
    for _ in range(steps):
        obs, r, term, trunc, _ = venv.step(policy(obs))
        total += r * alive
        alive &= ~(term | trunc)
        if not alive.any():
            break
    return total


def test_position_hold_beats_random_actions():
    venv = GustlabVectorEnv(1, "HoverInWind", action_mode="attitude")
    hold = PositionHold.for_env(venv)
    rng = np.random.default_rng(0)
    good = _returns(hold)
    random = _returns(lambda o: rng.uniform(-1, 1, size=(o.shape[0], 4)))
    assert good.mean() > 500  # 1000 steps of reward ≤ 1: holds station most of the 10 s in the wind
    assert good.mean() > random.mean() + 300
    assert good.min() > random.max()
