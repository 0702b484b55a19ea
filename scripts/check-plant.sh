#!/usr/bin/env bash
# The plant conformance suite: checks any plant FMU against docs/plant-contract.md, one line per
# requirement; exit status 0 when the plant conforms. Needs the virtual environment of
# scripts/setup.sh and our controller and reference in target/fmu (`cargo xtask dist`).
#   scripts/check-plant.sh PLANT.fmu [--only STAGE]... [--ssv FILE] [--controller-ssv FILE]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exec "$root/.venv/bin/python" "$root/scripts/check_plant.py" "$@"
