"""README snippets that run: the Python quick start and the two set-up commands (and the Makefile
targets they name)."""

import re
import subprocess
import sys
from pathlib import Path

README = (Path(__file__).resolve().parents[2] / "README.md").read_text()


def test_readme_starts_with_exactly_two_setup_commands():
    first_block = re.search(r"```\n(.*?)```", README, re.S).group(1)
    commands = [line.split("#")[0].strip() for line in first_block.splitlines() if line.strip()]
    assert commands == ["make serve", "make test"]


def test_make_serve_installs_then_starts_the_simulator_and_make_fly_is_the_first_example():
    makefile = (Path(__file__).resolve().parents[2] / "Makefile").read_text()
    recipe = re.search(r"^serve: install(?:[ \t]+## .*)?\n((?:\t.*\n)+)", makefile, re.M)
    assert recipe is not None and recipe.group(1).split() == ["gustlab", "serve"]
    assert re.search(r"^fly: install(?:[ \t]+## .*)?$", makefile, re.M)
    use = re.search(r"## Use\n\n```\n(.*?)```", README, re.S).group(1)
    assert use.splitlines()[0].split("#")[0].strip() == "make fly"


def test_python_quickstart_runs():
    code = re.search(r"```python\n(.*?)```", README, re.S).group(1).replace("n=1000", "n=50").replace("30.0", "3.0")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "delta_pos_m" in out.stdout


def test_readme_toml_example_is_a_valid_scenario(tmp_path):
    from gustlab import Simulator, load_scenario

    toml = re.search(r"```toml\n(.*?)```", README, re.S).group(1)
    path = tmp_path / "my.toml"
    path.write_text(toml)
    sc = load_scenario(path)
    assert sc.airframe.rotors == 6 and sc.fidelity == "physical"
    Simulator(sc).run(1.0)
