"""The packaged FMU as third-party tools see it: FMPy's validator and simulator, and the
dynamic symbol table of the binary."""

from __future__ import annotations

import subprocess

import numpy as np
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from fmi2_ctypes import FMI2_FUNCTIONS

# The 34 symbols every FMI 2.0 co-simulation binary must export (notes 1.1), spelled out so
# this list does not silently follow a change of fmi2_ctypes.SIGNATURES.
COMMON = [
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset",
    "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString",
    "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString",
    "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate", "fmi2GetDirectionalDerivative",
]  # fmt: skip
CO_SIMULATION = [
    "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep",
    "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
]  # fmt: skip


def test_symbol_list_is_complete():
    assert len(COMMON) == 25 and len(CO_SIMULATION) == 9
    assert sorted(COMMON + CO_SIMULATION) == sorted(FMI2_FUNCTIONS)


def test_fmpy_validation_finds_no_problem(fmu):
    problems = validate_fmu(str(fmu.path))
    assert problems == [], "\n".join(problems)


def test_binary_exports_all_34_functions(fmu):
    so = fmu.dir / "binaries" / "linux64" / f"{fmu.model.identifier}.so"
    assert so.is_file(), f"{so} missing: binaries/linux64/<modelIdentifier>.so is required"
    out = subprocess.run(
        ["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True
    ).stdout
    defined = {line.split()[-1] for line in out.splitlines() if line.split() and line.split()[-2] in "TtWi"}
    missing = [f for f in COMMON + CO_SIMULATION if f not in defined]
    assert missing == [], f"not exported: {missing}"


def test_fmpy_simulates_default_experiment(fmu):
    m = fmu.model
    # The default experiment, cut to 2 s so the suite stays fast for every FMU.
    stop = min(m.stop_time if m.stop_time is not None else 2.0, m.start_time + 2.0)
    res = simulate_fmu(
        str(fmu.path),
        fmi_type="CoSimulation",
        start_time=m.start_time,
        stop_time=stop,
        step_size=m.step_size,
        output_interval=m.step_size,  # one communication step per preferred step
        output=[v.name for v in m.outputs],
    )
    assert res["time"][0] == m.start_time
    assert abs(res["time"][-1] - stop) < 1e-9
    assert len(res) == round((stop - m.start_time) / m.step_size) + 1
    for v in m.outputs:
        col = np.asarray(res[v.name], dtype=float)
        assert np.all(np.isfinite(col)), f"{v.name} is not finite"
