"""The controller's sampling rules at the FMU boundary (docs/equations.md, "When a sample is committed")."""
import math
import pathlib
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

FMU = pathlib.Path(__file__).resolve().parents[2] / "target" / "fmu" / "HosmdoAttitudeController.fmu"


@pytest.fixture
def controller():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run `cargo xtask dist`")
    md = read_model_description(str(FMU))
    d = extract(str(FMU))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="ctl")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0, stopTime=1.0)
    yield fmu, vr
    fmu.freeInstance()
    shutil.rmtree(d, ignore_errors=True)


def test_command_read_in_initialization_is_the_first_sample(controller):
    fmu, vr = controller
    u = [vr["u_x"], vr["u_y"], vr["u_z"]]
    fmu.enterInitializationMode()
    fmu.setReal([vr["theta_ref"], vr["phi"]], [0.1, -0.02])
    in_init = fmu.getReal(u)
    assert any(abs(x) > 1e-6 for x in in_init), f"a 0.1 rad error must command a torque: {in_init}"
    fmu.exitInitializationMode()
    after = fmu.getReal(u)
    assert [x.hex() for x in after] == [x.hex() for x in in_init], (in_init, after)


def test_first_sample_is_replaced_not_absorbed_twice_before_the_first_step(controller):
    """Setting the inputs again at the start time only changes z0: the command then equals
    that of a fresh instance given the second values once."""
    fmu, vr = controller
    u = [vr["u_x"], vr["u_y"], vr["u_z"]]
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.setReal([vr["theta_ref"]], [0.3])
    fmu.getReal(u)
    fmu.setReal([vr["theta_ref"]], [0.1])
    twice = fmu.getReal(u)
    fmu.doStep(0.0, 1e-3)
    fmu.setReal([vr["theta_ref"]], [0.1])
    after_step_twice = fmu.getReal(u)

    fmu.reset()
    fmu.setupExperiment(startTime=0.0, stopTime=1.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.setReal([vr["theta_ref"]], [0.1])
    once = fmu.getReal(u)
    fmu.doStep(0.0, 1e-3)
    fmu.setReal([vr["theta_ref"]], [0.1])
    after_step_once = fmu.getReal(u)
    assert twice == once
    assert after_step_twice == after_step_once
    assert all(math.isfinite(x) for x in once)
