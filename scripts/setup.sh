#!/usr/bin/env bash
# Installs what a fresh machine lacks: libclang-dev (fmi-sys runs bindgen), valgrind, and the Python
# virtual environment in .venv from the pinned requirements. Idempotent and quiet when done.
set -euo pipefail
cd "$(dirname "$0")/.."

# libclang-dev: fmi-sys runs bindgen. valgrind: the C master's hostile calls run under it.
# g++: the C library's header is compiled as C++ too.
missing=""
for pkg in libclang-dev valgrind g++; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing="$missing $pkg"
done
if [ -n "$missing" ]; then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    echo "setup: installing$missing"
    $SUDO apt-get update -qq
    # shellcheck disable=SC2086
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing >/dev/null
fi

stamp=.venv/.requirements.sha
want=$(sha256sum requirements.txt | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "setup: creating the Python environment in .venv"
    python3 -m venv .venv
    .venv/bin/pip install -q --disable-pip-version-check -r requirements.txt
    echo "$want" > "$stamp"
fi
