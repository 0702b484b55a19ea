"""QuadrotorRotorPlant keeps QuadrotorAttitudePlant's contract: its presets, its equivalence with
the FOPTD plant when its rotors are made FOPTD actuators, and the paper's loop on the
paper-matching preset (docs/rotor-plant.md).

Needs target/fmu (`cargo xtask dist`); FMU_DIR selects another folder. About 30 s.
"""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import FMU_DIR
from rotor_presets import PRESETS, ROTOR_PLANT, cosim, load_preset, replay_saturation, rotor_loop

ROTOR_FMU = FMU_DIR / f"{ROTOR_PLANT}.fmu"


def variables(fmu_name: str) -> dict:
    path = FMU_DIR / f"{fmu_name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo xtask dist`", pytrace=False)
    return {v.name: v for v in read_model_description(str(path)).modelVariables}


@pytest.mark.parametrize("preset", sorted(p.stem for p in PRESETS.glob("rotor-*.ssv")))
def test_a_preset_sets_only_parameters_and_inputs_the_fmus_have(preset):
    p = load_preset(preset)
    assert set(p) == {"plant", "controller"}
    for component, fmu_name in (("plant", ROTOR_PLANT), ("controller", "HosmdoAttitudeController")):
        vars_ = variables(fmu_name)
        for name, value in p[component].items():
            v = vars_.get(name)
            assert v is not None and v.causality in ("parameter", "input"), f"{preset}: {component}.{name}"
            lo = float(v.min) if v.min is not None else -np.inf
            hi = float(v.max) if v.max is not None else np.inf
            assert lo <= value <= hi, f"{preset}: {component}.{name} = {value} outside {lo}..{hi}"
    # The controller is designed on the plant it flies.
    for name in ("J_x", "J_y", "J_z", "T_a", "t_d"):
        assert p["controller"][name] == p["plant"][name], f"{preset}: {name}"


def test_the_paper_preset_is_the_fmus_default():
    vars_ = variables(ROTOR_PLANT)
    for name, value in load_preset("rotor-paper")["plant"].items():
        if vars_[name].causality == "parameter":
            assert float(vars_[name].start) == value, name
    assert load_preset("rotor-paper")["plant"]["d_tau_x"] == cosim.PAPER_DISTURBANCE["d_tau_x"]


def open_loop(fmu_name: str, params: dict, seconds: float, h: float = 1e-3) -> np.ndarray:
    """MEASURED and TRUTH at every communication point under a command that sweeps all axes."""
    comp = cosim.Component(FMU_DIR / f"{fmu_name}.fmu", "open", params, 0.0, seconds)
    try:
        write_u = comp.writer(cosim.COMMANDS)
        read = comp.reader(cosim.MEASURED + cosim.TRUTH)
        rows = []
        n = int(round(seconds / h))
        for k in range(n + 1):
            t = k * h
            write_u([0.3 * np.sin(2.0 * t), -0.2 * np.cos(3.0 * t), 0.1 * np.sin(1.3 * t + 0.5)])
            rows.append(read())
            if k < n:
                comp.step(t, h)
        return np.array(rows)
    finally:
        comp.close()


def test_with_foptd_rotors_it_is_the_attitude_plant():
    """Rotors with a first-order thrust response of T_a, equal up and down, and t_d: inside the
    thrust limits the mixing is linear and exact, so the delivered torque is the FOPTD's; the
    quaternion and the Euler-angle integrations agree to the RK4 error, with sensor noise and a
    gust on."""
    variables(ROTOR_PLANT)
    shared = {"phi_0": 0.2, "theta_0": -0.3, "psi_0": 0.1, "omega_x_0": 0.5, "omega_y_0": -0.4,
              "omega_z_0": 0.3, **cosim.PAPER_DISTURBANCE,
              # The shared environment too: the same noise samples and gust in both plants.
              "noise.angle_std": 1e-4, "noise.rate_std": 1e-3, "noise.torque_std": 1e-4, "noise.seed": 3,
              "gust.rms_x": 0.02, "gust.rms_y": 0.01, "gust.rms_z": 0.03, "gust.seed": 8}
    foptd = open_loop("QuadrotorAttitudePlant", shared, 3.0)
    rotor = {**shared, "rotor.response": 2, "rotor.T_up": 0.1, "rotor.T_down": 0.1}
    with_rotors = open_loop(ROTOR_PLANT, rotor, 3.0)
    names = cosim.MEASURED + cosim.TRUTH
    scale = np.maximum(np.abs(foptd).max(axis=0), 1e-3)
    worst = (np.abs(with_rotors - foptd) / scale).max(axis=0)
    print(dict(zip(names, worst)))
    assert np.abs(with_rotors[:, 6:9]).max() > 0.1, "the torque really moves"
    assert worst.max() < 1e-9, max(zip(worst, names))


def test_the_paper_loop_on_the_paper_preset_stays_within_005_deg_unsaturated():
    variables(ROTOR_PLANT)
    r = rotor_loop(FMU_DIR, "rotor-paper")
    rms = r.rms_deg()
    print(f"rotor-paper, proposed, 1 ms: RMS 40-50 s = {rms} deg")
    assert r.diverged_at is None, r.meta["stop_reason"]
    assert np.all(rms <= 0.05), rms
    # The commands are the paper's (peaks near 0.7 N m pitch, 0.27 N m yaw) ...
    peaks = np.abs(r.command).max(axis=0)
    assert 0.5 < peaks[1] < 0.9 and 0.2 < peaks[2] < 0.35, peaks
    # ... and the rotors never had to cut one.
    flags, counts, same = replay_saturation(FMU_DIR, r)
    assert same, "a replay of the recorded commands does not reproduce the loop"
    assert counts == [0, 0, 0], dict(zip(flags, counts))
