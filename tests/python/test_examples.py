"""Examples are tests: every numbered script in examples/ runs to completion."""

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples").glob("[0-9][0-9]_*.py"))
# Arguments CI runs an example with (04 trains with numpy evolution strategies, a short run: the
# PPO run needs torch, which CI does not install; its figures are in benchmarks/results/ppo_hover.md).
ARGS = {"04_train_hover_ppo.py": ["--trainer", "es", "--steps", "12800"]}


def test_there_are_examples():
    assert len(EXAMPLES) >= 3


@pytest.mark.parametrize("script", EXAMPLES, ids=[p.name for p in EXAMPLES])
def test_example_runs(script, tmp_path):
    args = ARGS.get(script.name, [])
    if args:
        args = [*args, "--out", str(tmp_path / "out")]
    out = subprocess.run([sys.executable, str(script), *args], capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip()
