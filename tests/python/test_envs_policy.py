"""Saved numpy policies: the file format, and `gustlab fly --policy` flying one."""

import json
import subprocess
import sys

import numpy as np
import pytest

from gustlab import ConfigError
from gustlab.envs import GustlabVectorEnv
from gustlab.envs.fly_policy import fly_policy
from gustlab.envs.policies import MlpPolicy, PositionHold

KW = {"action_mode": "attitude"}


def _policy(seed=0, hidden=8):
    rng = np.random.default_rng(seed)
    return MlpPolicy("gustlab/GustRejection-v0", KW, [rng.normal(size=(22, hidden)) * 0.1, rng.normal(size=(hidden, 4)) * 0.1],
                     [np.zeros(hidden), np.zeros(4)], np.zeros(22), np.ones(22), meta={"trainer": "test"})


def test_policy_round_trips_through_the_file(tmp_path):
    p = _policy()
    p.save(tmp_path / "p.npz")
    q = MlpPolicy.load(tmp_path / "p.npz")
    obs = np.random.default_rng(1).normal(size=(5, 22))
    assert np.array_equal(p(obs), q(obs))
    assert q.env_id == p.env_id and q.env_kwargs == KW and q.meta == {"trainer": "test"}


def test_mlp_is_the_documented_formula():
    p = _policy(hidden=3)
    p.obs_mean, p.obs_std, p.clip_obs = np.full(22, 0.5), np.full(22, 2.0), 10.0
    x = np.linspace(-1, 1, 22)
    h = np.tanh(((x - 0.5) / 2.0) @ p.weights[0] + p.biases[0])
    assert np.allclose(p(x[None, :])[0], h @ p.weights[1] + p.biases[1], rtol=0, atol=1e-15)


def test_bad_policy_files_are_named(tmp_path):
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(ConfigError) as err:
        MlpPolicy.load(tmp_path / "junk.npz")
    assert err.value.field == "policy"
    np.savez(tmp_path / "other.npz", x=np.zeros(2))
    with pytest.raises(ConfigError) as err:
        MlpPolicy.load(tmp_path / "other.npz")
    assert err.value.field == "policy.format"
    with pytest.raises(ConfigError) as err:
        MlpPolicy("gustlab/HoverInWind-v0", {}, [np.zeros((5, 4))], [np.zeros(4)], np.zeros(22), np.ones(22))
    assert err.value.field == "w0"


def test_policy_for_another_shape_is_refused(tmp_path):
    p = _policy()
    p.env_kwargs = {"action_mode": "rotor_speeds", "airframe": "thesis-hexa"}  # 24 inputs, 6 outputs
    p.save(tmp_path / "p.npz")
    with pytest.raises(ConfigError, match=r"a policy for observations \(24,\)"):
        fly_policy(tmp_path / "p.npz", episodes=1)


def test_fly_policy_runs_every_episode_to_its_end(tmp_path):
    _policy().save(tmp_path / "p.npz")
    s = fly_policy(tmp_path / "p.npz", episodes=3, seed=4)
    assert [e["seed"] for e in s["episodes"]] == [4, 5, 6]
    for e in s["episodes"]:
        assert 1 <= e["steps"] <= 500 and e["outcome"] in ("time limit", "crashed", "terminated")
        assert (e["steps"] == 500) == (e["outcome"] == "time limit")


def test_cli_flies_a_saved_policy(tmp_path):
    """A linear policy fitted to the hand-written PositionHold by least squares, saved and flown by the CLI."""
    kw = {"action_mode": "attitude", "task_options": {"start_yaw_deg": 0.0}}  # heading 0: the hold is ~linear
    venv = GustlabVectorEnv(64, "GustRejection", seed=0, **kw)
    hold = PositionHold.for_env(venv)
    obs, _ = venv.reset()
    xs, ys = [], []
    for _ in range(300):
        a = hold(obs)
        xs.append(obs.astype(float))
        ys.append(a)
        obs, *_ = venv.step(a)
    x, y = np.concatenate(xs), np.concatenate(ys)
    xb = np.column_stack([x, np.ones(len(x))])
    w = np.linalg.lstsq(xb, y, rcond=None)[0]
    MlpPolicy("gustlab/GustRejection-v0", kw, [w[:22]], [w[22]], np.zeros(22), np.ones(22)).save(tmp_path / "fit.npz")
    out = subprocess.run([sys.executable, "-m", "gustlab", "fly", "--policy", str(tmp_path / "fit.npz"), "--episodes", "4",
                          "--json", "--out", str(tmp_path / "o")], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    summary = json.loads(out.stdout)
    assert summary == json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["time_limit_fraction"] == 1.0  # the fitted hold survives the gust in every episode
    assert summary["mean_rms_position_error_m"] < 1.0


def test_cli_policy_errors_exit_2(tmp_path):
    out = subprocess.run([sys.executable, "-m", "gustlab", "fly", "--policy", str(tmp_path / "none.npz")],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "policy" in out.stderr
    _policy().save(tmp_path / "p.npz")
    out = subprocess.run([sys.executable, "-m", "gustlab", "fly", "--policy", str(tmp_path / "p.npz"), "--seconds", "3"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "--policy" in out.stderr


def test_recorded_ppo_policy_still_holds_station():
    """The PPO policy of benchmarks/results/ppo_hover.md, flown in today's environment: it must
    still hold station (the recorded result stays true while the env's semantics do not drift)."""
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "benchmarks" / "results" / "ppo_hover_policy.npz"
    s = fly_policy(path, episodes=4, seed=500)
    assert s["time_limit_fraction"] == 1.0
    assert s["mean_return"] > 900 and s["mean_rms_position_error_m"] < 0.6
