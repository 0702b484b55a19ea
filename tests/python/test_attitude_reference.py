"""AttitudeReference only: its outputs against the analytic trajectory of the paper
(docs/equations.md, "The paper's scenario") and of the `custom` profile."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from checks import show
from fmi2_ctypes import OK, initialize
from fmi2_runner import run_case, scenario

DEG = math.pi / 180.0
ANGLES = ("phi", "theta", "psi")
TOL = 1e-12


def output_names():
    return [f"{a}_ref" if k == 0 else f"{a}_ref_d{k}" for k in range(4) for a in ANGLES]


def sine_jet(a, w, p, t):
    s, c = math.sin(w * t + p), math.cos(w * t + p)
    return [a * s, a * w * c, -a * w * w * s, -a * w**3 * c]


def paper(t):
    """{output name: value} of the paper's reference at time t."""
    phi = [0.0] * 4
    theta = sine_jet(30 * DEG, 2 * math.pi / 10, 0.0, t)
    if t < 16.0:
        psi = [0.0] * 4
    elif t < 32.0:
        psi = [5 * DEG, 0.0, 0.0, 0.0]
    else:
        psi = sine_jet(10 * DEG, 2 * math.pi / 8, 0.0, t)
    return _named(phi, theta, psi)


def custom(axes, t):
    """axes: per angle dict(offset, step_time, step_height, amplitude, frequency, phase)."""
    jets = []
    for ax in axes:
        j = sine_jet(ax["amplitude"], 2 * math.pi * ax["frequency"], ax["phase"], t)
        j[0] += ax["offset"] + (ax["step_height"] if t >= ax["step_time"] else 0.0)
        jets.append(j)
    return _named(*jets)


def _named(phi, theta, psi):
    jets = dict(zip(ANGLES, (phi, theta, psi)))
    return {name: jets[name.split("_")[0]][0 if name.endswith("_ref") else int(name[-1])] for name in output_names()}


INSTANTS = [1.25, 2.5, 7.3, 15.999, 16.0, 20.0, 31.999, 32.0, 33.3, 41.7, 49.9, 50.0]

AXES = [
    dict(offset=0.1, step_time=1.0, step_height=0.2, amplitude=0.05, frequency=0.5, phase=0.3),
    dict(offset=-0.05, step_time=0.0, step_height=0.0, amplitude=0.3, frequency=0.2, phase=-1.0),
    dict(offset=0.0, step_time=2.0, step_height=-0.4, amplitude=0.0, frequency=0.0, phase=0.0),
]
CUSTOM_INSTANTS = [0.5, 0.999, 1.0, 1.7, 1.999999, 2.0, 3.3, 10.0]


def _sample(inst, instants):
    """Outputs (by name) at the start time and at each instant, reached by variable steps."""
    m = inst.model
    vrs = {name: m.by_name(name).vr for name in output_names()}
    out, statuses = [], []
    t = m.start_time
    st, vals = inst.get_real(list(vrs.values()))
    out.append([t, dict(zip(vrs, vals))])
    statuses.append(st)
    for ti in instants:
        statuses.append(inst.do_step(t, ti - t))
        t = ti
        st, vals = inst.get_real(list(vrs.values()))
        statuses.append(st)
        out.append([t, dict(zip(vrs, vals))])
    return out, statuses


@scenario
def paper_trajectory(ctx):
    inst = ctx.instance()
    prep = initialize(inst, stop=50.0)
    samples, statuses = _sample(inst, INSTANTS)
    return {"prep": prep, "samples": samples, "statuses": statuses, "log": inst.log.dump()}


def test_paper_trajectory(reference_fmu):
    r = run_case(reference_fmu, paper_trajectory)
    assert all(s == OK for s in r["prep"] + r["statuses"]), show(r["log"])
    assert [t for t, _ in r["samples"]] == [0.0] + INSTANTS
    for t, got in r["samples"]:
        want = paper(t)
        for name in output_names():
            assert abs(got[name] - want[name]) <= TOL, f"{name}({t}) = {got[name]!r}, expected {want[name]!r}"
    # The samples cover each piece of psi and the peaks of theta, so the check is not vacuous.
    by_t = dict((t, g) for t, g in r["samples"])
    assert abs(by_t[2.5]["theta_ref"] - 30 * DEG) <= TOL
    assert by_t[20.0]["psi_ref"] == pytest.approx(5 * DEG, abs=TOL)
    assert by_t[15.999]["psi_ref"] == 0.0


def _custom_params(inst, profile=2):
    values = {inst.model.by_name("profile"): profile}
    for angle, ax in zip(ANGLES, AXES):
        for key, x in ax.items():
            values[inst.model.by_name(f"{angle}.{key}")] = x
    return values


@scenario
def custom_trajectory(ctx):
    inst = ctx.instance()
    prep = initialize(inst, _custom_params(inst))
    samples, statuses = _sample(inst, CUSTOM_INSTANTS)
    # With profile = paper, the custom parameters change nothing.
    other = ctx.instance("paper")
    prep_p = initialize(other, _custom_params(other, profile=1))
    samples_p, statuses_p = _sample(other, [1.7, 20.0])
    return {"prep": prep + prep_p, "samples": samples, "statuses": statuses + statuses_p,
            "samples_paper": samples_p, "log": inst.log.dump() + other.log.dump()}  # fmt: skip


def test_custom_profile(reference_fmu):
    r = run_case(reference_fmu, custom_trajectory)
    assert all(s == OK for s in r["prep"] + r["statuses"]), show(r["log"])
    for t, got in r["samples"]:
        want = custom(AXES, t)
        for name in output_names():
            assert abs(got[name] - want[name]) <= TOL, f"custom {name}({t}) = {got[name]!r}, expected {want[name]!r}"
    by_t = dict((t, g) for t, g in r["samples"])
    # The step is a jump in the value only.
    assert by_t[1.0]["phi_ref"] - by_t[0.999]["phi_ref"] == pytest.approx(0.2, abs=1e-3)
    assert by_t[2.0]["psi_ref"] == pytest.approx(-0.4, abs=TOL) and by_t[2.0]["psi_ref_d1"] == 0.0
    for t, got in r["samples_paper"]:
        want = paper(t)
        for name in output_names():
            assert abs(got[name] - want[name]) <= TOL, f"paper {name}({t}) with custom parameters set"


def test_paper_trajectory_through_fmpy(reference_fmu):
    res = simulate_fmu(str(reference_fmu.path), fmi_type="CoSimulation", start_time=0.0, stop_time=2.0,
                       step_size=1e-3, output_interval=1e-3, output=output_names())  # fmt: skip
    t = res["time"]
    theta = 30 * DEG * np.sin(2 * np.pi * t / 10)
    np.testing.assert_allclose(res["theta_ref"], theta, rtol=0, atol=1e-12)
    np.testing.assert_allclose(res["theta_ref_d1"], 30 * DEG * (2 * np.pi / 10) * np.cos(2 * np.pi * t / 10), rtol=0, atol=1e-12)
    assert np.all(res["psi_ref"] == 0.0) and np.all(res["phi_ref"] == 0.0)
