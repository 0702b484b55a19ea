#!/usr/bin/env bash
# The main job: set up, build and package the FMUs and the native master, run the paper's
# scenario (through ssprun; `--master fmpy` runs cosim.py's FMPy loop instead).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo xtask dist
cargo build --release -p ssprun
.venv/bin/python scripts/paper_scenario.py "$@"
