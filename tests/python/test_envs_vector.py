"""The native vector environment equals N single environments, bit for bit, across autoresets."""

import numpy as np
import pytest

import gustlab.envs
from gustlab.envs import GustlabEnv, GustlabVectorEnv


def _random_actions(rng, steps, n, k):
    # Out-of-bounds entries too: both paths clip them the same way.
    return rng.uniform(-1.3, 1.3, size=(steps, n, k))


def _run_singles(task, seeds, actions, **kw):
    """Drive single envs like Gymnasium's NEXT_STEP autoreset: after an episode ends, the next
    action is replaced by a reset."""
    out = []
    for i, seed in enumerate(seeds):
        env = GustlabEnv(task, **kw)
        obs, _ = env.reset(seed=seed)
        rows, done = [(obs, 0.0, False, False)], False
        for t in range(actions.shape[0]):
            if done:
                obs, _ = env.reset()
                rows.append((obs, 0.0, False, False))
                done = False
            else:
                obs, r, term, trunc, _ = env.step(actions[t, i])
                rows.append((obs, r, term, trunc))
                done = term or trunc
        out.append(rows)
    return out


@pytest.mark.parametrize(
    "task, mode, opts",
    [
        # short episodes and small arenas: every environment ends episodes (both ways) within the run
        ("HoverInWind", "attitude", {"task_options": {"episode_s": 0.4, "arena_radius_m": 1.2}}),
        ("Waypoints", "rates", {"task_options": {"count": 2, "episode_s": 0.7, "arena_radius_m": 1.3}}),
        ("GustRejection", "rotor_speeds", {"task_options": {"episode_s": 0.6, "arena_radius_m": 0.5}}),
    ],
)
def test_vector_equals_singles_bit_for_bit_across_autoresets(task, mode, opts):
    n, steps = 6, 160  # n not a multiple of the engine's 4 lanes
    kw = {"action_mode": mode, **opts}
    venv = GustlabVectorEnv(n, task, threads=2, **kw)
    k = venv.single_action_space.shape[0]
    actions = _random_actions(np.random.default_rng(7), steps, n, k)
    singles = _run_singles(task, list(range(40, 40 + n)), actions, **kw)
    obs, _ = venv.reset(seed=40)
    for i in range(n):
        assert np.array_equal(obs[i], singles[i][0][0])
    terminated, truncated = np.zeros(n, int), np.zeros(n, int)
    for t in range(steps):
        obs, rew, term, trunc, _ = venv.step(actions[t])
        terminated += term
        truncated += trunc
        for i in range(n):
            s_obs, s_rew, s_term, s_trunc = singles[i][t + 1]
            assert np.array_equal(obs[i], s_obs), (t, i)
            assert rew[i] == s_rew and term[i] == s_term and trunc[i] == s_trunc, (t, i)
    assert np.all(terminated + truncated >= 2) and terminated.sum() >= 1 and truncated.sum() >= 1, (terminated, truncated)


def test_vector_reset_with_seed_is_reproducible():
    venv = gustlab.envs.make_vec("gustlab/HoverInWind-v0", num_envs=5, seed=11)
    a = np.random.default_rng(0).uniform(-1, 1, size=(30, 5, 4))
    runs = []
    for _ in range(2):
        obs, _ = venv.reset(seed=11)
        trace = [obs]
        for t in range(30):
            trace.append(venv.step(a[t])[0])
        runs.append(np.stack(trace))
    assert np.array_equal(runs[0], runs[1])
    other, _ = venv.reset(seed=12)
    assert not np.array_equal(other, runs[0][0])
    # seed + i: environment i of seed 11 is environment i - 1 of seed 12
    assert np.array_equal(other[:4], runs[0][0][1:])


def test_constructor_seed_is_used_by_the_first_reset():
    a = gustlab.envs.make_vec("gustlab/GustRejection-v0", num_envs=3, seed=5)
    b = gustlab.envs.make_vec("gustlab/GustRejection-v0", num_envs=3)
    assert np.array_equal(a.reset()[0], b.reset(seed=5)[0])


def test_single_env_reset_with_seed_is_reproducible():
    env = GustlabEnv("Waypoints")
    first = env.reset(seed=3)[0]
    env.step(np.full(4, 0.3))
    assert np.array_equal(env.reset(seed=3)[0], first)
    assert not np.array_equal(env.reset()[0], first)


def test_same_step_autoreset_equals_singles_reset_at_once():
    n, steps, kw = 5, 120, {"action_mode": "attitude", "task_options": {"episode_s": 0.3, "arena_radius_m": 1.2}}
    venv = GustlabVectorEnv(n, "HoverInWind", seed=3, autoreset_mode="same_step", **kw)
    actions = _random_actions(np.random.default_rng(1), steps, n, 4)
    singles = [GustlabEnv("HoverInWind", **kw) for _ in range(n)]
    obs, _ = venv.reset()
    s_obs = [env.reset(seed=3 + i)[0] for i, env in enumerate(singles)]
    assert all(np.array_equal(obs[i], s_obs[i]) for i in range(n))
    ends = 0
    for t in range(steps):
        obs, rew, term, trunc, info = venv.step(actions[t])
        for i, env in enumerate(singles):
            o, r, te, tr, _ = env.step(actions[t, i])
            assert rew[i] == r and term[i] == te and trunc[i] == tr
            if te or tr:
                ends += 1
                assert info["_final_obs"][i] and np.array_equal(info["final_obs"][i], o)
                o, _ = env.reset()
            else:
                assert "_final_obs" not in info or not info["_final_obs"][i]
            assert np.array_equal(obs[i], o), (t, i)
    assert ends >= 2 * n


def test_bad_autoreset_mode_lists_the_modes():
    from gustlab import ConfigError

    with pytest.raises(ConfigError, match="next_step, same_step"):
        GustlabVectorEnv(2, autoreset_mode="later")
