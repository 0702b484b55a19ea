#!/usr/bin/env bash
# Runs a study (docs/studies.md): scripts/study.sh STUDY.toml --out DIR [--workers N] [--scheduler ADDRESS]
# The cases run through target/release/ssprun on the SSP the study names; build both first
# (`cargo xtask dist` and `cargo build --release -p ssprun`, or scripts/main-job.sh).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
export PYTHONPATH="$root/studies${PYTHONPATH:+:$PYTHONPATH}"
exec "$root/.venv/bin/python" -m study "$@"
