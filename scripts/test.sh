#!/usr/bin/env bash
# The whole test suite: formatting, lints, Rust unit and integration tests, packaging, and the
# pytest suites that drive the packaged FMUs through FMPy, then the bad-call battery and the
# fuzzer again against a debug build (overflow checks on), then the C library's C tests and the
# no_std proof of the control core. CI runs exactly this.
#
# FUZZ_SECONDS: the fuzzer's budget over the three FMUs (default 120 s on the release build;
# the debug pass gets FUZZ_DEBUG_SECONDS, default 45 s). FUZZ_SEED: its first seed (default 0).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo xtask dist"
cargo xtask dist
echo "== cargo xtask dist --debug"
cargo xtask dist --debug
echo "== cargo test (unit tests, then integration tests against target/fmu)"
cargo test --workspace --quiet
# Every later stage runs even if one fails, so one CI run reports everything.
status=0
# pytest-xdist spreads the tests over every core (PYTEST_WORKERS, default: one per core); every
# test runs its FMUs in its own process or instance, so the workers never share one.
workers="${PYTEST_WORKERS:-auto}"
echo "== pytest (release FMUs in target/fmu, fuzzer ${FUZZ_SECONDS:-120} s, $workers workers)"
.venv/bin/python -m pytest -q -n "$workers" tests/python || status=1
echo "== pytest: the bad-call battery and the fuzzer against the debug FMUs in target/fmu-debug"
FMU_DIR=target/fmu-debug FUZZ_SECONDS="${FUZZ_DEBUG_SECONDS:-45}" .venv/bin/python -m pytest -q -n "$workers" \
    tests/python/test_call_sequence.py tests/python/test_instantiate.py tests/python/test_values.py \
    tests/python/test_fmu_state.py tests/python/test_state_resealed.py tests/python/test_handles.py \
    tests/python/test_fuzz.py || status=1

# ---- hosmdo-capi (the controller as a C library) ---------------------------------------------
# `cargo xtask dist` above wrote target/include/hosmdo_capi.h and target/release/libhosmdo_capi.*;
# `cargo test` ran the header drift check and the Rust tests of the C API; pytest ran the
# bit-exactness test against the controller FMU (tests/python/test_capi_bitexact.py).
echo "== hosmdo-capi: C tests and the C example (gcc -std=c99 strict, then ASan/UBSan)"
hosmdo-capi/c/run.sh || status=1
echo "== hosmdo-capi: no_std proof of hosmdo-control"
hosmdo-capi/nostd-check/check.sh || status=1
# ---- end hosmdo-capi --------------------------------------------------------------------------
exit $status
