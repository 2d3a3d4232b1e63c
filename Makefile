# The targets are exactly what the README and CI run.
PYTHON ?= python3

.PHONY: install serve fly test test-rust test-python bench wheel wheel-smoke
install:
	$(PYTHON) -m pip install -q -e ".[test]"

# The browser simulator: prints its URL and opens a browser where there is one (Ctrl-C stops).
serve: install
	gustlab serve

# Fly the thesis quadrotor 30 s in the Table 1 wind and print its stability summary.
fly: install
	gustlab fly --preset thesis-quad --seconds 30 --seed 1 --out runs/q1

test-rust:
	cargo test --workspace --exclude gustlab-py

test-python: install
	$(PYTHON) -m pytest tests/python

test: test-rust test-python

bench: install
	gustlab bench
	cargo bench -p gustlab-core --bench step

# An abi3 manylinux wheel (CPython >= 3.11, web bundle and presets inside) in dist/: installs with
# pip on a machine without Rust.
wheel:
	$(PYTHON) -m pip install -q "maturin>=1.7,<2"
	rm -f dist/gustlab-*.whl
	$(PYTHON) -m maturin build --release --interpreter $(PYTHON) --out dist

# Install that wheel into a fresh virtual environment and smoke-test it from outside the source tree.
wheel-smoke: wheel
	PYTHON=$(PYTHON) bash .ci/wheel_smoke.sh
