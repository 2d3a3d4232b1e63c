# The targets are exactly what the README and CI run.
PYTHON ?= python3

.PHONY: help install serve fly test test-rust test-python lint lint-rust lint-python lint-web bench wheel wheel-smoke
help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/^([a-z-]+):.*## (.*)/  make \1\t\2/' | expand -t 24

install:  ## pip install -e ".[test]" (builds the Rust engine with maturin, release)
	$(PYTHON) -m pip install -q -e ".[test]"

# The browser simulator: prints its URL and opens a browser where there is one (Ctrl-C stops).
serve: install  ## the browser simulator
	gustlab serve

# Fly the thesis quadrotor 30 s in the Table 1 wind and print its stability summary.
fly: install  ## fly the thesis quadrotor 30 s and print its summary
	gustlab fly --preset thesis-quad --seconds 30 --seed 1 --out runs/q1

test-rust:  ## cargo test (the engine; no Python needed)
	cargo test --workspace --exclude gustlab-py

test-python: install  ## pytest tests/python (API, CLI, studies, server, browser)
	$(PYTHON) -m pytest tests/python

test: test-rust test-python  ## the whole test suite, as CI runs it

bench: install  ## engine throughput (gustlab bench, criterion); by hand, not in CI
	gustlab bench
	cargo bench -p gustlab-core --bench step

# Gates CI runs before the tests: formatting, lints, types, the native stub, the page's types.
lint: lint-rust lint-python lint-web  ## every formatter, linter and type check CI runs

lint-rust:  ## cargo fmt --check, clippy with warnings as errors
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings

lint-python: install  ## ruff, mypy on python/gustlab, stubtest of the _core.pyi stub
	$(PYTHON) -m ruff check .
	$(PYTHON) -m mypy
	$(PYTHON) -m mypy.stubtest gustlab._core

lint-web:  ## tsc --noEmit over web/src (installs the page's npm packages)
	cd web && npm ci --no-audit --no-fund --loglevel=error && npx tsc --noEmit

# An abi3 manylinux wheel (CPython >= 3.11, web bundle and presets inside) in dist/: installs with
# pip on a machine without Rust.
wheel:  ## an abi3 wheel in dist/ (engine, presets, web bundle inside): pip-installs without Rust
	$(PYTHON) -m pip install -q "maturin>=1.7,<2"
	rm -f dist/gustlab-*.whl
	$(PYTHON) -m maturin build --release --interpreter $(PYTHON) --out dist

# Install that wheel into a fresh virtual environment and smoke-test it from outside the source tree.
wheel-smoke: wheel  ## install that wheel into a fresh venv and smoke-test it outside the tree
	PYTHON=$(PYTHON) bash .ci/wheel_smoke.sh
