"""Speed of the Gymnasium environments: env-steps/s of the native vector env and of one env.

    python benchmarks/gym_speed.py [--quick] [--out benchmarks/results]

Writes gym.md and gym.json. Each env-step is one 100 Hz action = 10 RK4 physics steps at 1 kHz
(the inner pid loops at 500 Hz in the rates and attitude modes). Figures are medians of
``--repeats`` timed runs after a warm-up; the actions are drawn in advance (uniform in [−1, 1])
so only the environment is timed. The engine-only figure is the same batch stepped without
actions, observation or reward: what the Python layer costs is the difference.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import gustlab
import gustlab.envs


def _cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def vector_rate(n: int, mode: str, steps: int, repeats: int, threads: int) -> dict:
    venv = gustlab.envs.make_vec("gustlab/HoverInWind-v0", num_envs=n, seed=0, action_mode=mode, threads=threads)
    k = venv.single_action_space.shape[0]
    actions = np.random.default_rng(0).uniform(-1, 1, size=(8, n, k))
    venv.reset()
    for t in range(5):
        venv.step(actions[t % 8])
    env_rates, engine_rates, cpu_rates = [], [], []
    batch, per = venv.episodes.batch, venv.episodes.steps_per_action
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        for t in range(steps):
            venv.step(actions[t % 8])
        env_rates.append(n * steps / (time.perf_counter() - t0))
        cpu_rates.append(n * steps / (time.process_time() - c0))
        t0 = time.perf_counter()
        for _ in range(steps):
            batch.step(per)
        engine_rates.append(n * steps / (time.perf_counter() - t0))
    return {"num_envs": n, "action_mode": mode, "steps": steps, "repeats": repeats,
            "env_steps_per_s": statistics.median(env_rates), "env_steps_per_s_all": env_rates,
            "env_steps_per_cpu_s": statistics.median(cpu_rates),
            "engine_only_env_steps_per_s": statistics.median(engine_rates)}


def single_rate(mode: str, steps: int, repeats: int) -> dict:
    env = gym.make("gustlab/HoverInWind-v0", action_mode=mode)
    k = env.action_space.shape[0]
    actions = np.random.default_rng(0).uniform(-1, 1, size=(64, k)).astype(np.float32) * 0.2
    env.reset(seed=0)
    rates, cpu_rates = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        for t in range(steps):
            _, _, term, trunc, _ = env.step(actions[t % 64])
            if term or trunc:
                env.reset()
        rates.append(steps / (time.perf_counter() - t0))
        cpu_rates.append(steps / (time.process_time() - c0))
    return {"action_mode": mode, "steps": steps, "repeats": repeats, "env_steps_per_s": statistics.median(rates),
            "env_steps_per_cpu_s": statistics.median(cpu_rates),
            "env_steps_per_s_all": rates, "api": "gym.make (with Gymnasium's default wrappers)"}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="benchmarks/results")
    ap.add_argument("--quick", action="store_true", help="smaller runs (smoke test)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=0, help="engine threads of the vector env (0 = all cores)")
    args = ap.parse_args()
    n = 256 if args.quick else 4096
    vsteps, ssteps, reps = (20, 500, 2) if args.quick else (100, 5000, args.repeats)
    vec = [vector_rate(n, mode, vsteps, reps, args.threads) for mode in ("attitude", "rates", "rotor_speeds")]
    single = [single_rate(mode, ssteps, reps) for mode in ("attitude", "rotor_speeds")]
    meta = {"when": time.strftime("%Y-%m-%d %H:%M:%S %Z"), "cpu": _cpu(), "cores": os.cpu_count(),
            "gustlab": gustlab.__version__, "gymnasium": gym.__version__, "quick": args.quick,
            "load_average": os.getloadavg()}
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "gym.json").write_text(json.dumps({"meta": meta, "vector": vec, "single": single}, indent=2) + "\n")
    lines = [
        "# Gymnasium environment speed",
        "",
        f"`python benchmarks/gym_speed.py` on {meta['cpu']} ({meta['cores']} cores), {meta['when']}; "
        f"load average at the end {meta['load_average'][0]:.1f} (the machine is shared: figures are noisy).",
        "gustlab/HoverInWind-v0, F450; one env-step = one 100 Hz action = 10 RK4 steps at 1 kHz. "
        f"Medians of {reps} runs.",
        "",
        "| env | action mode | N | env-steps/s (wall) | env-steps per CPU-s | engine alone, env-steps/s (wall) |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for v in vec:
        lines.append(f"| native vector env | {v['action_mode']} | {v['num_envs']} | {v['env_steps_per_s']:,.0f} | "
                     f"{v['env_steps_per_cpu_s']:,.0f} | {v['engine_only_env_steps_per_s']:,.0f} |")
    for s in single:
        lines.append(f"| one env, `gym.make` | {s['action_mode']} | 1 | {s['env_steps_per_s']:,.0f} | "
                     f"{s['env_steps_per_cpu_s']:,.0f} | |")
    lines += ["", "Targets (issue 17): vector env at N = 4,096 ≥ 500,000 env-steps/s; one env ≥ 20,000 env-steps/s "
              "(wall clock). Env-steps per CPU-second is the process's CPU time (all its threads): on a busy host it "
              "shows what the code costs apart from waiting for a core, though contention for caches still inflates it.", ""]
    (out / "gym.md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
