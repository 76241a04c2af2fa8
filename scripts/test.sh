#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: Rust (unit, property, integration and CLI
# tests, doctests, benches once as smoke tests) and Python (the wheel built by maturin, pytest
# against independent references, mypy.stubtest). Creates its own virtual environment (.venv)
# and installs the Python test dependencies from PyPI.
set -euo pipefail
cd "$(dirname "$0")/.."
START=$SECONDS
# Each step header carries the seconds elapsed since the start (CI has 90 minutes in all).
step() { echo "== [$((SECONDS - START)) s] $* (disk free: $(df -h --output=avail . | tail -1 | tr -d ' '))"; }

step "cargo test (all crates but the pyo3 one; debug, doctests included)"
cargo test --locked

step "cargo test --benches (each criterion bench runs once as a smoke test)"
cargo test --locked --benches

step "release CLI (the Python tests compare the wheel with it)"
cargo build --locked --release -p ahv-cli
export AHV_BIN="$PWD/target/release/ahv"

step "Python: virtual environment and test dependencies"
PY="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
    "$PY" -m venv .venv
fi
VPY="$PWD/.venv/bin/python"
"$VPY" -m pip install --quiet --upgrade pip
"$VPY" -m pip install --quiet "maturin>=1.9,<2" pytest numpy scipy pygasflow ambiance mcap trimesh plot3d mypy cantera "dask[distributed]" openmdao meshio jsbsim scikit-learn
"$VPY" -m pip install --quiet xarray pandas control matplotlib  # the wheel's optional extras (issue 26)

step "Python: pip install ./crates/python (PEP 517, maturin backend)"
# The way a user installs it. pip builds the abi3 wheel through maturin in an isolated build
# environment; CARGO_TARGET_DIR points the build at the workspace target so the release
# dependencies of the CLI build above are reused.
CARGO_TARGET_DIR="$PWD/target" "$VPY" -m pip install --quiet --force-reinstall --no-deps ./crates/python

step "Python: pytest"
"$VPY" -m pytest -q crates/python/tests

step "Python: stubs match the module"
"$VPY" -m mypy.stubtest ahv._ahv
step "done: all tests passed"
