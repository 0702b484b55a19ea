"""ssprun, the native master, against the Python masters it replaces (2 s runs at 1 ms):

* Gauss-Seidel is cosim.py's gauss-seidel order bit for bit, every signal at every point,
  through the same wrapper the main job uses (scripts/ssprun_master.py), for both controllers;
* Jacobi is the plain Jacobi loop of test_cross_master.py started from the initial outputs
  (libcosim's semantics) bit for bit.

ssprun is the debug build `cargo test` leaves in target/debug (or $SSPRUN).
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import cosim  # noqa: E402
import run_ssp_fmpy as fm  # noqa: E402
import ssprun_master  # noqa: E402
import test_cross_master as cross  # noqa: E402

STOP = 2.0


@pytest.fixture(scope="module")
def bound() -> dict:
    if not ssprun_master.SSP.exists():
        pytest.fail(f"{ssprun_master.SSP} is missing: run `cargo xtask dist` first", pytrace=False)
    return fm.bindings(ssprun_master.SSP)


@pytest.mark.parametrize("mode,disc", [("proposed", "implicit"), ("reduced", "euler")])
def test_gauss_seidel_is_cosim_py_bit_for_bit(bound, mode, disc):
    controller = {"mode": cosim.MODES[mode], "discretization": cosim.DISCRETIZATIONS[disc]}
    ours = ssprun_master.run_closed_loop(step=1e-3, stop=STOP, controller=controller, prefer="debug")
    theirs = cosim.run_closed_loop(step=1e-3, stop=STOP, controller=controller)
    assert ours.diverged_at is None and theirs.diverged_at is None
    assert np.array_equal(ours.time, theirs.time)
    for key in ("ref", "measured", "truth", "estimates", "command"):
        a, b = getattr(ours, key), getattr(theirs, key)
        assert a.shape == b.shape and np.array_equal(a, b), f"{key}: max |diff| {np.nanmax(np.abs(a - b))}"
    # and the SSP's own bindings are those defaults: the same run with them set explicitly
    explicit = cosim.run_closed_loop(step=1e-3, stop=STOP, controller={**bound["controller"], **controller},
                                     plant=bound["plant"], reference=bound["reference"])
    assert np.array_equal(explicit.measured, ours.measured)


def test_a_refused_step_ends_the_run_where_cosim_py_ends_it():
    # gimbal lock: a disturbance the saturated command cannot hold
    args = dict(step=1e-3, stop=5.0, controller={"u_max": 0.01}, plant={"d_tau_y": 20.0})
    ours = ssprun_master.run_closed_loop(**args, prefer="debug")
    theirs = cosim.run_closed_loop(**args)
    assert theirs.diverged_at is not None and ours.diverged_at == theirs.diverged_at
    assert "gimbal lock" in ours.meta["stop_reason"]
    assert np.array_equal(ours.time, theirs.time) and np.array_equal(ours.measured, theirs.measured)


def test_jacobi_is_the_plain_jacobi_loop_bit_for_bit(bound, tmp_path, monkeypatch):
    monkeypatch.setattr(cross, "STOP", STOP)
    loop = cross._jacobi_loop(bound, "initial-outputs")
    csv = tmp_path / "jacobi.csv"
    names = list(loop.signals)
    subprocess.run([str(ssprun_master.binary("debug")), "run", str(ssprun_master.SSP), "--stop", str(STOP),
                    "--algorithm", "jacobi", "--signals", ",".join(names), "--output", str(csv), "--quiet"],
                   check=True)
    data = ssprun_master.read_csv(csv)
    assert len(data) == len(loop.time) == int(round(STOP / 1e-3)) + 1
    assert np.array_equal(data[:, 0], loop.time)
    for i, name in enumerate(names):
        assert np.array_equal(data[:, 1 + i], loop.signals[name]), name
