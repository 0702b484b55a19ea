"""The controller's parameter contract: values outside a parameter's meaning are refused with
fmi2Error and a message naming the parameter (docs/interface.md)."""
import ctypes
import pathlib
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

FMU = pathlib.Path(__file__).resolve().parents[2] / "target" / "fmu" / "HosmdoAttitudeController.fmu"


@pytest.fixture
def ctl():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run `cargo xtask dist`")
    md = read_model_description(str(FMU))
    d = extract(str(FMU))
    messages = []

    def logger(env, name, status, category, message):
        messages.append(message.decode())

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(lambda n, s: None)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(lambda p: None)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="ctl")
    fmu.instantiate(callbacks=callbacks)
    fmu.setupExperiment(startTime=0.0)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    yield fmu, vr, messages
    fmu.freeInstance()
    shutil.rmtree(d, ignore_errors=True)


def set_status(fmu, vrs, values):
    arr_vr = (ctypes.c_uint * len(vrs))(*vrs)
    arr = (ctypes.c_double * len(values))(*values)
    # The raw library function: the status itself, not FMPy's exception.
    return fmu.dll.fmi2SetReal(fmu.component, arr_vr, len(vrs), arr)


@pytest.mark.parametrize("name,value", [
    ("roll.k1", 0.0), ("pitch.k2", -1.0), ("yaw.hosmdo1.beta3", 0.0), ("roll.hosmdo2.beta0", -0.1),
    ("pitch.hosmdo3.beta2", 0.0), ("J_y", 0.0), ("T_a", -0.1), ("t_d", -1e-3), ("u_max", -1.0),
    ("roll.k3", -10.0), ("yaw.k3", -11.0), ("J_x", float("nan")),
])
def test_value_outside_its_meaning_is_refused_naming_it(ctl, name, value):
    fmu, vr, messages = ctl
    assert set_status(fmu, [vr[name]], [value]) == 3
    assert any(name in m for m in messages), messages
    fmu.enterInitializationMode()
    got = fmu.getReal([vr[name]])[0]
    assert got != value and got == got, f"the refused value was written: {got}"


def test_k3_is_judged_against_the_t_a_it_will_stand_with(ctl):
    fmu, vr, messages = ctl
    # -15 > -1/0.05 = -20: fine together in one call, refused against the default T_a = 0.1.
    assert set_status(fmu, [vr["roll.k3"]], [-15.0]) == 3
    assert set_status(fmu, [vr["T_a"], vr["roll.k3"]], [0.05, -15.0]) == 0
    # Raising T_a to 0.5 would make k3 = -15 < -2 invalid: the T_a change is refused.
    assert set_status(fmu, [vr["T_a"]], [0.5]) == 3
    assert "roll.k3" in messages[-1] and "T_a = 0.5" in messages[-1], messages[-1]
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    assert fmu.getReal([vr["T_a"], vr["roll.k3"]]) == [0.05, -15.0]
