#!/usr/bin/env bash
# The main job: set up, build and package the FMUs, run the paper's scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo xtask dist
.venv/bin/python scripts/paper_scenario.py "$@"
