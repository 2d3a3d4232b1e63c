"""Learn to hold station in wind on gustlab's native vector environment.

    python examples/04_train_hover_ppo.py                          # PPO (stable-baselines3 + torch), ~10 min
    python examples/04_train_hover_ppo.py --trainer es --steps 20000   # numpy evolution strategies, no torch

Environment: gustlab/HoverInWind-v0, F450 airframe, attitude + thrust actions at 100 Hz (physics
RK4 at 1 kHz), steady wind + Dryden turbulence + a gust, wind direction and thrust gain randomised
per episode. Both trainers step the same GustlabVectorEnv (one engine call for all environments)
and write to --out (default runs/train-hover):

    learning_curve.png / .csv   mean episode return against environment steps
    policy.npz                  the policy as a numpy MLP: gustlab fly --policy OUT/policy.npz
    ppo_model.zip, vecnormalize.pkl   (PPO only) the stable-baselines3 model and its normalisation

``--trainer ppo`` needs ``pip install torch stable-baselines3`` (not a gustlab dependency);
``--trainer es`` (OpenAI-style evolution strategies on a linear policy, numpy only) is what CI runs.
"""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gustlab.envs  # noqa: E402
from gustlab.envs.policies import MlpPolicy, PositionHold  # noqa: E402

ENV_ID = "gustlab/HoverInWind-v0"
# The policy flies in the task frame with heading 0 there (the wind direction is still random).
ENV_KWARGS = {"airframe": "f450", "action_mode": "attitude", "task_options": {"start_yaw_deg": 0.0}}
# Observation scales for the linear ES policy: position (m), velocity (m/s), R_TB, rates (rad/s), last action.
ES_OBS_STD = np.array([2.0] * 3 + [2.0] * 3 + [1.0] * 9 + [2.0] * 3 + [1.0] * 4)


def evaluate(policy, episodes: int = 16, seed: int = 10_000) -> float:
    """Mean return of ``policy`` over fresh episodes (seeds not used in training)."""
    venv = gustlab.envs.make_vec(ENV_ID, episodes, seed=seed, **ENV_KWARGS)
    obs, _ = venv.reset()
    total, alive = np.zeros(episodes), np.ones(episodes, bool)
    while alive.any():
        obs, r, term, trunc, _ = venv.step(policy(obs))
        total += r * alive
        alive &= ~(term | trunc)
    return float(total.mean())


# -- evolution strategies (numpy) ---------------------------------------------------------------
def train_es(steps: int, out: Path, seed: int, minutes: float, num_envs: int = 64, horizon: int = 200) -> tuple[list, MlpPolicy]:
    """Antithetic ES: each environment flies its own perturbation of a linear policy for
    ``horizon`` steps; the rank-weighted perturbations estimate the gradient of the return."""
    venv = gustlab.envs.make_vec(ENV_ID, num_envs, seed=seed, **ENV_KWARGS)
    d, k = venv.single_observation_space.shape[0], venv.single_action_space.shape[0]
    rng = np.random.default_rng(seed)
    theta = np.zeros((d + 1, k))  # weights and bias; zero = hover
    sigma, lr, half = 0.05, 0.02, num_envs // 2
    curve, done_steps = [], 0
    obs, _ = venv.reset()
    deadline = time.perf_counter() + 60.0 * minutes
    while done_steps < steps and time.perf_counter() < deadline:
        eps = rng.standard_normal((half, d + 1, k))
        params = theta + sigma * np.concatenate([eps, -eps])  # (N, d + 1, k)
        ret, alive = np.zeros(num_envs), np.ones(num_envs, bool)
        obs, _ = venv.reset()
        for _ in range(horizon):
            x = np.clip(obs / ES_OBS_STD, -10, 10)
            act = np.einsum("nd,ndk->nk", x, params[:, :d]) + params[:, d]
            obs, r, term, trunc, _ = venv.step(act)
            ret += r * alive
            alive &= ~(term | trunc)
            done_steps += num_envs
        ranks = np.argsort(np.argsort(ret)) / (num_envs - 1) - 0.5
        grad = np.einsum("j,jdk->dk", ranks[:half] - ranks[half:], eps) / (half * sigma)
        theta += lr * grad
        curve.append((done_steps, float(ret.mean())))
        print(f"es: {done_steps:>8} steps, mean return over {horizon} steps {ret.mean():8.1f}", flush=True)
    policy = MlpPolicy(ENV_ID, ENV_KWARGS, [theta[:d].copy()], [theta[d].copy()], np.zeros(d), ES_OBS_STD.copy(),
                       meta={"trainer": "es", "steps": done_steps})
    return curve, policy


# -- PPO (stable-baselines3) --------------------------------------------------------------------
def train_ppo(steps: int, out: Path, seed: int, minutes: float, num_envs: int = 32) -> tuple[list, MlpPolicy]:
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from sb3_adapter import Sb3VecEnv  # examples/sb3_adapter.py

    torch.set_num_threads(1)  # small networks: more threads only contend
    deadline = time.perf_counter() + 60.0 * minutes
    venv = gustlab.envs.make_vec(ENV_ID, num_envs, seed=seed, autoreset_mode="same_step", **ENV_KWARGS)
    env = VecNormalize(VecMonitor(Sb3VecEnv(venv)), norm_obs=True, norm_reward=True, clip_obs=10.0, gamma=0.99)
    curve: list = []

    class Curve(BaseCallback):
        def _on_rollout_end(self) -> None:
            buf = self.model.ep_info_buffer
            if buf:
                curve.append((self.num_timesteps, float(np.mean([e["r"] for e in buf]))))
                print(f"ppo: {self.num_timesteps:>8} steps, mean episode return {curve[-1][1]:8.1f} "
                      f"(last {len(buf)} episodes)", flush=True)

        def _on_step(self) -> bool:
            return time.perf_counter() < deadline  # the --minutes budget ends training early

    model = PPO("MlpPolicy", env, n_steps=256, batch_size=1024, n_epochs=10, learning_rate=3e-4, gamma=0.99,
                gae_lambda=0.95, clip_range=0.2, ent_coef=0.0, seed=seed, verbose=0,
                policy_kwargs={"net_arch": {"pi": [64, 64], "vf": [64, 64]}, "log_std_init": -1.0})
    model.learn(total_timesteps=steps, callback=Curve())
    model.save(out / "ppo_model.zip")
    env.save(str(out / "vecnormalize.pkl"))
    return curve, export_ppo(model, env, venv.single_observation_space.shape[0], model.num_timesteps)


def export_ppo(model, env, d: int, steps: int) -> MlpPolicy:
    """The deterministic PPO actor (its mean action) and VecNormalize's statistics as a numpy MLP."""
    import torch

    layers = [m for m in model.policy.mlp_extractor.policy_net if isinstance(m, torch.nn.Linear)]
    layers.append(model.policy.action_net)
    weights = [layer.weight.detach().cpu().numpy().T.astype(np.float64) for layer in layers]
    biases = [layer.bias.detach().cpu().numpy().astype(np.float64) for layer in layers]
    rms = env.obs_rms
    policy = MlpPolicy(ENV_ID, ENV_KWARGS, weights, biases, rms.mean.astype(np.float64),
                       np.sqrt(rms.var + env.epsilon), clip_obs=float(env.clip_obs), activation="tanh",
                       meta={"trainer": "ppo", "steps": steps})
    # The export must act as the model does (before either clips to the action space).
    probe = np.random.default_rng(0).normal(size=(8, d)) * np.sqrt(rms.var) + rms.mean
    with torch.no_grad():
        ref = model.policy.get_distribution(model.policy.obs_to_tensor(env.normalize_obs(probe))[0]).distribution.mean
    assert np.allclose(policy(probe), ref.cpu().numpy(), atol=1e-4), "exported policy differs from the PPO model"
    return policy


def plot_curve(curve: list, out: Path, label: str, reference: float) -> None:
    with open(out / "learning_curve.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["env_steps", "mean_return"])
        w.writerows(curve)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    xs, ys = zip(*curve) if curve else ((), ())
    ax.plot(xs, ys, marker=".", label=label)
    ax.axhline(reference, color="grey", ls="--", label="PositionHold (hand-written PD)")
    ax.set_xlabel("environment steps")
    ax.set_ylabel("mean episode return")
    ax.set_title("HoverInWind-v0, F450, attitude actions")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out / "learning_curve.png", dpi=120)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trainer", choices=["ppo", "es"], default="ppo")
    ap.add_argument("--steps", type=int, default=None, help="environment steps (default: ppo 3,000,000; es 200,000)")
    ap.add_argument("--out", default="runs/train-hover")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--minutes", type=float, default=float("inf"), help="stop training after this wall time")
    args = ap.parse_args()
    steps = args.steps or (3_000_000 if args.trainer == "ppo" else 200_000)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    curve, policy = (train_ppo if args.trainer == "ppo" else train_es)(steps, out, args.seed, args.minutes)
    steps = int(policy.meta["steps"])
    train_s = time.perf_counter() - t0
    policy.save(out / "policy.npz")
    reference_env = gustlab.envs.make_vec(ENV_ID, 1, **ENV_KWARGS)
    learned, hand = evaluate(policy), evaluate(PositionHold.for_env(reference_env))
    plot_curve(curve, out, args.trainer, hand)
    summary = {"trainer": args.trainer, "env_steps": steps, "train_s": train_s, "eval_mean_return": learned,
               "position_hold_mean_return": hand, "curve": curve}
    (out / "training.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"{args.trainer}: {steps} steps in {train_s:.0f} s; evaluation mean return {learned:.1f} "
          f"(hand-written PositionHold {hand:.1f}, max 1000)")
    print(f"wrote {out / 'learning_curve.png'}, {out / 'policy.npz'}; flying it:")
    fly = subprocess.run([sys.executable, "-m", "gustlab", "fly", "--policy", str(out / "policy.npz"), "--episodes", "4"],
                         capture_output=True, text=True)
    print(fly.stdout.strip() or fly.stderr.strip())
    return fly.returncode


if __name__ == "__main__":
    sys.exit(main())
