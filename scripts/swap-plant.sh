#!/usr/bin/env bash
# Writes the closed-loop system file around any plant FMU; needs python3 only (no Rust, no venv).
#   scripts/swap-plant.sh PLANT.fmu OUT.ssp [--ssv FILE]... [--base SSP]
# docs/plant-contract.md, "Swapping the plant in", says what it binds and what it checks.
set -euo pipefail
exec python3 "$(dirname "$0")/swap_plant.py" "$@"
