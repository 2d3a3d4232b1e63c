# The targets are exactly what the README and CI run.
PYTHON ?= python3

.PHONY: install serve fly test test-rust test-python bench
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
