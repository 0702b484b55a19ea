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

# ---- hosmdo-capi (the controller as a C library) ---------------------------------------------
# `cargo xtask dist` above wrote target/include/hosmdo_capi.h and target/release/libhosmdo_capi.*;
# `cargo test` ran the header drift check and the Rust tests of the C API; pytest ran the
# bit-exactness test against the controller FMU (tests/python/test_capi_bitexact.py).
echo "== hosmdo-capi: C tests and the C example (gcc -std=c99 strict, then ASan/UBSan)"
hosmdo-capi/c/run.sh
echo "== hosmdo-capi: no_std proof of hosmdo-control"
hosmdo-capi/nostd-check/check.sh
# ---- end hosmdo-capi --------------------------------------------------------------------------
