"""Our FMPy callbacks (scripts/fmpy_logging.py) leave FMPy's process-wide logger proxy alone.

Before they existed, tests/python/test_plant.py and scripts/check_plant.py registered their
loggers through `fmpy.logging.addLoggerProxy`, which re-points one global C pointer: FMUs on
FMPy's default callbacks then logged into those loggers, and into freed memory once they were
collected, which crashed a pytest worker inside the next `fmi2DoStep` that logged (the
gimbal-lock refusal of test_ssprun.py).
"""

from __future__ import annotations

import gc
import shutil
import sys
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import fmpy_logging  # noqa: E402

FMU = ROOT / "target" / "fmu" / "QuadrotorAttitudePlant.fmu"
UNKNOWN_VR = 987654


@pytest.fixture(scope="module")
def plant():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run `cargo xtask dist` first", pytrace=False)
    md = read_model_description(str(FMU))
    d = extract(str(FMU))
    yield md, d
    shutil.rmtree(d, ignore_errors=True)


def instance(plant, name: str, callbacks=None) -> FMU2Slave:
    md, d = plant
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate(callbacks=callbacks)
    return fmu


def refuse_a_set(fmu: FMU2Slave) -> None:
    with pytest.raises(Exception):
        fmu.setReal([UNKNOWN_VR], [1.0])


def test_messages_reach_our_logger_verbatim(plant):
    got = []
    cb = fmpy_logging.callbacks(lambda status, category, message: got.append((status, category, message)))
    fmu = instance(plant, "ours", cb)
    try:
        refuse_a_set(fmu)
        # The FMU escapes '%' for a printf-like logger; nothing formats here, so it comes back whole.
        with pytest.raises(Exception):
            fmu.setDebugLogging(True, ["log50%"])
    finally:
        fmu.freeInstance()
    assert any(s == 3 and str(UNKNOWN_VR) in m for s, _, m in got), got
    assert any("log50%" in m and "%%" not in m for _, _, m in got), got


def test_fmpys_default_logger_still_gets_its_own_fmus_messages(plant, capfd):
    got = []
    ours = instance(plant, "ours", fmpy_logging.callbacks(lambda *m: got.append(m)))
    # A second set made and dropped: with the proxy this left FMPy's global pointing at freed memory.
    fmpy_logging.callbacks(lambda *m: got.append(m))
    gc.collect()
    default = instance(plant, "default")
    try:
        capfd.readouterr()
        refuse_a_set(default)
        printed = capfd.readouterr().out
    finally:
        default.freeInstance()
        ours.freeInstance()
    assert str(UNKNOWN_VR) in printed, f"FMPy's default logger printed {printed!r}"
    assert got == [], f"the default-callback instance logged into ours: {got}"
