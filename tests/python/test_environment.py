"""The plant's sensor noise and gusts, the controller's gain rule and the presets, through the
packaged FMUs (FMPy, the plain master of scripts/cosim.py).

Fast: open-loop plant runs of a few thousand steps and two closed loops of 10 s (12-35 s in all,
measured on a loaded 2-core machine). Needs target/fmu (`cargo xtask dist`).
"""

from __future__ import annotations

import pathlib
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import cosim  # noqa: E402
import tune  # noqa: E402

NOISE = {"noise.angle_std": 1e-4, "noise.rate_std": 1e-3, "noise.torque_std": 1e-4}
GUST = {f"gust.rms_{x}": 0.03 for x in cosim.XYZ}
PRESETS = ROOT / "presets" / "controller"
STD_BY_CHANNEL = [1e-4] * 3 + [1e-3] * 3 + [1e-4] * 3


@pytest.fixture(scope="module", autouse=True)
def fmus_exist():
    for name in ("QuadrotorAttitudePlant", "HosmdoAttitudeController"):
        if not (cosim.FMU_DIR / f"{name}.fmu").exists():
            pytest.fail(f"{name}.fmu not found: run `cargo xtask dist` in {ROOT} first", pytrace=False)


def open_loop(params: dict, steps: int, h: float = 1e-3, read_order=None, restore_at=None) -> np.ndarray:
    """Plant outputs (measured, truth, true attitude) at every point of an open-loop run with a
    constant command. ``read_order`` permutes and repeats the reads; ``restore_at`` saves the
    FMU state at that step, runs 50 steps, restores it and runs them again."""
    names = cosim.MEASURED + cosim.TRUTH + cosim.TRUE_ANGLES
    plant = cosim.Component("QuadrotorAttitudePlant", "plant", params, 0.0, steps * h)
    try:
        order = read_order or [list(range(len(names)))]
        readers = [plant.reader([names[i] for i in o]) for o in order]
        write_u = plant.writer(cosim.COMMANDS)
        rows = []
        k = 0
        saved = None
        while k <= steps:
            row = np.empty(len(names))
            for o, read in zip(order, readers):
                row[o] = read()
            if len(rows) > k:
                rows[k] = row
            else:
                rows.append(row)
            if k == steps:
                break
            if restore_at is not None and k == restore_at and saved is None:
                saved = plant.fmu.getFMUstate()
            if restore_at is not None and k == restore_at + 50 and saved is not None:
                plant.fmu.setFMUstate(saved)
                plant.fmu.freeFMUstate(saved)
                restore_at, k = None, restore_at
                continue
            write_u([0.01, -0.02, 0.005])
            plant.step(k * h, h)
            k += 1
        return np.array(rows)
    finally:
        plant.close()


def bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a).view(np.uint64)


def test_plant_environment_off_is_exactly_the_default():
    # Every environment parameter moved except the levels: nothing may change, bit for bit.
    off = {"noise.seed": 7, "gust.seed": 9, "gust.components": 64, "gust.f_min": 3.0, "gust.f_max": 5.0}
    assert np.array_equal(bits(open_loop({}, 300)), bits(open_loop(off, 300)))


def test_plant_noise_and_gust_are_seeded():
    on = {**NOISE, **GUST}
    a, b = open_loop(on, 300), open_loop(on, 300)
    assert np.array_equal(bits(a), bits(b))
    for other in ({"noise.seed": 2}, {"gust.seed": 2}):
        c = open_loop({**on, **other}, 300)
        assert not np.array_equal(a, c), other
    # The noise seed moves only the measurements; the true attitude is the gust's alone.
    c = open_loop({**on, "noise.seed": 2}, 300)
    n = len(cosim.MEASURED)
    assert np.array_equal(bits(a[:, n:]), bits(c[:, n:]))


def test_plant_noise_samples_do_not_depend_on_reads_or_restores():
    on = {**NOISE, **GUST}
    plain = open_loop(on, 300)
    n = len(cosim.MEASURED + cosim.TRUTH + cosim.TRUE_ANGLES)
    backwards = [list(range(n))[::-1], list(range(0, n, 2))]
    assert np.array_equal(bits(plain), bits(open_loop(on, 300, read_order=backwards)))
    assert np.array_equal(bits(plain), bits(open_loop(on, 300, restore_at=120)))


def unforced(params: dict, names: list[str], steps: int, h: float) -> np.ndarray:
    """``names`` at every point of a plant run with no command and no d_tau."""
    plant = cosim.Component("QuadrotorAttitudePlant", "plant", params, 0.0, steps * h)
    try:
        read = plant.reader(names)
        rows = []
        for k in range(steps):
            rows.append(read())
            plant.step(k * h, h)
        return np.array(rows)
    finally:
        plant.close()


def test_plant_noise_has_its_statistics_at_the_outputs():
    # At rest the state is exactly zero, so the measured outputs are the noise itself.
    rows = unforced(NOISE, cosim.MEASURED + cosim.TRUE_ANGLES, 8000, 1e-3)
    assert np.all(rows[:, 9:] == 0.0), "the true attitude carries no noise"
    std, mean = rows[:, :9].std(axis=0), rows[:, :9].mean(axis=0)
    # 8000 samples: the standard deviation within 3 % (4 sigma), the mean within 5 % of it.
    assert np.all(np.abs(std / STD_BY_CHANNEL - 1) < 0.03), std
    assert np.all(np.abs(mean) < 0.05 * np.array(STD_BY_CHANNEL)), mean
    corr = np.corrcoef(rows[:, :9].T)
    assert np.max(np.abs(corr - np.eye(9))) < 0.05, "the channels are independent"


def test_plant_gust_reaches_its_rms_in_f2():
    # Equal inertias: the gyroscopic term vanishes and f2 = d_tau + gust exactly. 200 s at 20 ms.
    rms = [0.03, 0.01, 0.02]
    params = {**{f"gust.rms_{x}": r for x, r in zip(cosim.XYZ, rms)}, "J_x": 1e3, "J_y": 1e3, "J_z": 1e3}
    rows = unforced(params, [f"f2_{x}" for x in cosim.XYZ], 10_000, 0.02)
    got = np.sqrt(np.mean(rows**2, axis=0))
    assert np.all(np.abs(got / rms - 1) < 0.08), got


def controller_outputs(params: dict, names: list[str]) -> np.ndarray:
    comp = cosim.Component("HosmdoAttitudeController", "controller", params, 0.0, 1.0)
    try:
        return comp.reader(names)()
    finally:
        comp.close()


def test_controller_gain_rule_levant_betas_follow_the_formula():
    bounds = {"hosmdo1": [2.0, 1.0, 0.3], "hosmdo2": [0.1, 5.0, 40.0], "hosmdo3": [1.0, 0.01, 7.0]}
    params = {"gain_rule": 2}
    for observer, per_axis in bounds.items():
        params.update({f"{ax}.{observer}.L": v for ax, v in zip(cosim.AXES, per_axis)})
    names = [f"{ax}.{b}_used" for ax in cosim.AXES for b in tune.BETA_NAMES]
    got = controller_outputs(params, names).reshape(3, 10)
    lambdas = {"hosmdo1": (3.0, 4.16, 3.06, 1.1), "hosmdo2": (2.0, 2.12, 1.1), "hosmdo3": (2.0, 2.12, 1.1)}
    for a in range(3):
        want = [lam * bounds[o][a] ** ((i + 1) / len(lambdas[o]))
                for o in ("hosmdo1", "hosmdo2", "hosmdo3") for i, lam in enumerate(lambdas[o])]
        np.testing.assert_allclose(got[a], want, rtol=1e-14)
    # The default rule uses Table 1 as it is.
    table = controller_outputs({}, names).reshape(3, 10)
    flat = [b for o in ("hosmdo1", "hosmdo2", "hosmdo3") for b in tune.TABLE1[o]]
    assert np.array_equal(table, np.array([flat] * 3))


@pytest.mark.parametrize("preset", ["paper", "noise", "gusts"])
def test_presets_load_and_are_used_as_written(preset):
    from fmpy.ssp.ssd import read_ssv

    path = PRESETS / f"{preset}.ssv"
    values = tune.read_ssv(path)
    # Valid SSV 1.0 (FMPy checks it against the standard's schema), read the same by FMPy.
    standard = read_ssv(str(path), validate=True)
    assert {p.name: float(p.value) for p in standard.parameters} == values
    betas = {n: v for n, v in values.items() if ".beta" in n}
    assert len(betas) == 30 and len(values) == 39, sorted(values)
    got = controller_outputs(values, [f"{n}_used" for n in betas])
    assert np.array_equal(got, np.array(list(betas.values())))


def test_controller_noise_preset_beats_table1_under_noise():
    # 10 s of the paper's scenario under the noise the preset was tuned for, RMS over 5-10 s.
    def rms(controller):
        r = cosim.run_closed_loop(stop=10.0, controller=controller, plant=NOISE)
        assert r.diverged_at is None
        return r.rms_deg(5.0, 10.0)

    paper, preset = rms({}), rms(tune.read_ssv(PRESETS / "noise.ssv"))
    print(f"RMS 5-10 s under noise: Table 1 {paper}, noise.ssv {preset}")
    assert np.all(paper / preset > 4.0), paper / preset


def test_plant_environment_is_the_same_in_another_master(all_fmus):
    # The suite's own ctypes binding (no FMPy), noise and gusts on, against the FMPy run.
    from fmi2_ctypes import Fmi2Binary

    plant = all_fmus["QuadrotorAttitudePlant"]
    var = {n: plant.model.by_name(n) for n in cosim.MEASURED + cosim.TRUTH + cosim.TRUE_ANGLES}
    on = {**NOISE, **GUST, "noise.seed": 3}
    inst = Fmi2Binary(plant.dir).instance("ctypes master")
    try:
        assert inst.setup(0.0, 0.3) == 0
        assert inst.set_values({plant.model.by_name(n): v for n, v in on.items()}) == 0
        assert inst.enter() == 0 and inst.exit() == 0
        u = [plant.model.by_name(n).vr for n in cosim.COMMANDS]
        rows = []
        for k in range(301):
            st, row = inst.get_real([v.vr for v in var.values()])
            assert st == 0
            rows.append(row)
            if k < 300:
                assert inst.set_real(u, [0.01, -0.02, 0.005]) == 0
                assert inst.do_step(k * 1e-3, 1e-3) == 0
    finally:
        inst.terminate()
        inst.free()
    assert np.array_equal(bits(np.array(rows)), bits(open_loop(on, 300)))
