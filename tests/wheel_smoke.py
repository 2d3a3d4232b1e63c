"""Smoke test of an installed wheel, run by .ci/wheel_smoke.sh from a folder outside the source tree.

    python wheel_smoke.py VENV_DIR

Checks that gustlab (package, engine, presets, web bundle, CLI, Gymnasium environments) comes
from VENV_DIR and works, and that every dependency the wheel declares is installed.
"""

import re
import subprocess
import sys
from importlib import metadata, resources
from pathlib import Path

venv = Path(sys.argv[1]).resolve()

import gustlab  # noqa: E402
import gustlab._core  # noqa: E402

for mod in (gustlab, gustlab._core):
    assert Path(mod.__file__).resolve().is_relative_to(venv), f"{mod.__name__} imported from {mod.__file__}, not the wheel"

for req in metadata.requires("gustlab") or []:
    if "extra ==" in req:
        continue
    name = re.match(r"[A-Za-z0-9_.\-]+", req).group(0)
    metadata.version(name)  # raises PackageNotFoundError if a declared dependency is missing

presets = gustlab.list_presets()
assert len(presets) >= 8, presets
summary = gustlab.Simulator(gustlab.load_preset("f450"), n=4, seed=1).run(1.0).summary
assert summary["runs"] == 4 and "delta_pos_m" in summary["measures"], summary

static = resources.files("gustlab.server").joinpath("static")
index = static.joinpath("index.html").read_text(encoding="utf-8")
assets = re.findall(r'(?:src|href)="\.?/?(assets/[^"]+)"', index)
assert assets, "index.html references no bundled assets"
for asset in assets:
    assert static.joinpath(asset).is_file(), f"web bundle file missing from the wheel: {asset}"

import gymnasium as gym  # noqa: E402

import gustlab.envs  # noqa: E402

env = gym.make("gustlab/HoverInWind-v0", airframe="crazyflie")
obs, _ = env.reset(seed=0)
for _ in range(10):
    obs, reward, term, trunc, _ = env.step(env.action_space.sample())
venv_env = gustlab.envs.make_vec("gustlab/GustRejection-v0", num_envs=8, seed=0)
venv_env.reset()
venv_env.step(venv_env.action_space.sample())

cli = venv / "bin" / "gustlab"
out = subprocess.run([str(cli), "fly", "--preset", "crazyflie", "--seconds", "1", "--json"], capture_output=True, text=True)
assert out.returncode == 0 and '"delta_pos_m"' in out.stdout, out.stderr
print(f"wheel smoke test passed: gustlab {gustlab.__version__} from {Path(gustlab.__file__).parent}, "
      f"{len(presets)} presets, {len(assets)} web assets, envs and CLI ok")
