#!/usr/bin/env bash
# The whole test suite: formatting, lints, Rust unit and integration tests, packaging, and the
# pytest suites that drive the packaged FMUs through FMPy. CI runs exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo xtask dist"
cargo xtask dist
echo "== cargo test (unit tests, then integration tests against target/fmu)"
cargo test --workspace --quiet
echo "== pytest"
.venv/bin/python -m pytest -q tests/python
