"""Closed-loop acceptance tests: the three FMUs coupled as the contract's "coupled system".

Most figures come from full 50 s runs of the paper's scenario (Section 5) with scripts/cosim.py,
each configuration run once per module and cached. Tests 8 and 10 drive the FMUs directly with
`fmpy.fmi2.FMU2Slave` to check the controller's FMU-level timing (docs/equations.md, "When a sample
is new").

The FMUs are copied from target/fmu once, at the start of the module, so that a concurrent
`cargo xtask dist` cannot mix versions within one run. Run with `-s` to see every figure (they
are also recorded with record_property).

Metric (docs/equations.md): RMS of the tracking error x1d(t_k) - x1(t_k) over 40..50 s, in degrees,
per channel roll / pitch / yaw.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import cosim  # noqa: E402

FMU_NAMES = ("AttitudeReference", "HosmdoAttitudeController", "QuadrotorAttitudePlant")
AXES = cosim.AXES
XYZ = cosim.XYZ

#: Paper, Table 2, proposed controller (deg, roll / pitch / yaw).
TABLE2 = np.array([0.0024, 0.0010, 0.0015])

IMPLICIT = cosim.DISCRETIZATIONS["implicit"]
TAYLOR = cosim.DISCRETIZATIONS["taylor"]
EULER = cosim.DISCRETIZATIONS["euler"]
NOISE = 1e-4
NOISE_SEED = 20240611

#: Every full 50 s configuration used below; each is run at most once per module.
CONFIGS: dict[str, dict] = {
    "implicit_1ms": dict(step=1e-3),
    "implicit_4ms": dict(step=4e-3),
    "taylor_1ms": dict(step=1e-3, controller={"discretization": TAYLOR}),
    "euler_1ms": dict(step=1e-3, controller={"discretization": EULER}),
    "reduced_1ms": dict(step=1e-3, controller={"mode": cosim.MODES["reduced"]}),
    "implicit_1ms_set_step_get": dict(step=1e-3, order="set-step-get"),
    "virtual_sensor_1ms": dict(step=1e-3, controller={"torque_source": cosim.TORQUE_SOURCES["virtual_sensor"]}),
}
for _name, _d in cosim.DISCRETIZATIONS.items():
    CONFIGS[f"noisy_{_name}_1ms"] = dict(step=1e-3, controller={"discretization": _d}, noise=NOISE, seed=NOISE_SEED)


def fmt(a) -> str:
    return " / ".join(f"{x:.3g}" for x in np.atleast_1d(a))


def report(record_property, name: str, value) -> None:
    value = np.asarray(value, dtype=float)
    text = fmt(value) if value.ndim else f"{float(value):.4g}"
    record_property(name, text)
    print(f"  {name}: {text}")


# --- fixtures ----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def fmu_dir(tmp_path_factory) -> Path:
    """A private copy of target/fmu (so a rebuild during the run changes nothing), used by cosim too."""
    snap = tmp_path_factory.mktemp("closed_loop_fmus")
    for name in FMU_NAMES:
        src = ROOT / "target" / "fmu" / f"{name}.fmu"
        if not src.exists():
            pytest.fail(f"{src} not found: run `cargo xtask dist` in {ROOT} first", pytrace=False)
        shutil.copy2(src, snap / src.name)
    saved = cosim.FMU_DIR
    cosim.FMU_DIR = snap
    yield snap
    cosim.FMU_DIR = saved


@pytest.fixture(scope="module")
def run(fmu_dir):
    """run(name) -> cosim.Result of CONFIGS[name] (50 s), computed once per module."""
    cache: dict[str, cosim.Result] = {}

    def get(name: str) -> cosim.Result:
        if name not in cache:
            cfg = dict(CONFIGS[name])
            cache[name] = cosim.run_closed_loop(stop=50.0, **cfg)
        return cache[name]

    return get


def completed(r: cosim.Result, label: str) -> np.ndarray:
    """The RMS of a run that must have completed."""
    assert r.diverged_at is None, f"{label}: diverged at t = {r.diverged_at} s"
    rms = r.rms_deg()
    assert np.all(np.isfinite(rms)), f"{label}: RMS not finite: {rms}"
    return rms


# --- 1, 2: the proposed controller against Table 2 --------------------------------------------


def test_implicit_1ms_a_tenth_of_table2(run, record_property):
    rms = completed(run("implicit_1ms"), "implicit 1 ms")
    report(record_property, "rms_deg_implicit_1ms", rms)
    target = TABLE2 / 10
    assert np.all(rms <= target), (
        f"implicit 1 ms RMS {fmt(rms)} deg exceeds a tenth of Table 2 ({fmt(target)}) in "
        f"{[a for a, bad in zip(AXES, rms > target) if bad]}"
    )


def test_implicit_4ms_within_table2(run, record_property):
    rms = completed(run("implicit_4ms"), "implicit 4 ms")
    report(record_property, "rms_deg_implicit_4ms", rms)
    assert np.all(rms <= TABLE2), (
        f"implicit 4 ms RMS {fmt(rms)} deg exceeds Table 2 ({fmt(TABLE2)}) in "
        f"{[a for a, bad in zip(AXES, rms > TABLE2) if bad]}"
    )


# --- 3: the explicit schemes -------------------------------------------------------------------


def test_taylor_beats_euler_and_euler_bounded(run, record_property):
    taylor = completed(run("taylor_1ms"), "taylor 1 ms")
    euler = completed(run("euler_1ms"), "euler 1 ms")
    report(record_property, "rms_deg_taylor_1ms", taylor)
    report(record_property, "rms_deg_euler_1ms", euler)
    assert np.all(taylor < euler), f"taylor 1 ms {fmt(taylor)} deg is not below euler 1 ms {fmt(euler)} in every channel"
    assert np.all(euler <= 0.015), f"euler 1 ms RMS {fmt(euler)} deg exceeds 0.015 deg"


# --- 4: proposed against reduced ---------------------------------------------------------------


def test_proposed_beats_reduced(run, record_property):
    proposed = completed(run("implicit_1ms"), "proposed 1 ms")
    reduced = completed(run("reduced_1ms"), "reduced 1 ms")
    report(record_property, "rms_deg_reduced_1ms", reduced)
    report(record_property, "ratio_reduced_over_proposed", reduced / proposed)
    assert np.all(proposed < reduced), f"proposed {fmt(proposed)} deg is not below reduced {fmt(reduced)} in every channel"


# --- 5: observer accuracy ----------------------------------------------------------------------


def window(r: cosim.Result, t0: float = 40.0, t1: float = 50.0) -> np.ndarray:
    return (r.time >= t0 - 1e-9) & (r.time <= t1 + 1e-9)


def estimate_errors(r: cosim.Result, axis: str, x: str, est: str) -> tuple[float, float]:
    """(RMS(estimate - truth), RMS(truth)) over 40..50 s; both sampled at the same t_k."""
    sel = window(r)
    truth = r.signal(f"{est}_{x}")[sel]
    hat = r.signal(f"{axis}.{est}_hat")[sel]
    return float(np.sqrt(np.mean((hat - truth) ** 2))), float(np.sqrt(np.mean(truth**2)))


OBSERVER_CASES = [
    pytest.param(
        axis, x, est,
        id=f"{axis}-{est}",
        marks=[pytest.mark.xfail(
            strict=True,
            reason="the truth f1_y is ~2.5e-7 rad/s in this scenario (phi stays ~0), below the "
                   "estimate's floor h^2/12 RMS(omega_y'') ~ 7.7e-9 rad/s: the relative error is ~3%; "
                   "test_f1_error_at_trapezoid_floor asserts the absolute accuracy instead",
        )] if (axis, est) == ("pitch", "f1") else [],
    )
    for est in ("f1", "f2")
    for axis, x in zip(AXES, XYZ)
]


@pytest.mark.parametrize("axis,x,est", OBSERVER_CASES)
def test_observer_f1_f2_within_1_percent(run, record_property, axis, x, est):
    r = run("implicit_1ms")
    assert r.diverged_at is None, f"implicit 1 ms diverged at {r.diverged_at} s"
    err, scale = estimate_errors(r, axis, x, est)
    rel = err / scale
    report(record_property, f"{axis}.{est}: rms_err / rms_truth", rel)
    report(record_property, f"{axis}.{est}: rms_err", err)
    report(record_property, f"{axis}.{est}: rms_truth", scale)
    assert rel <= 0.01, (
        f"{axis}.{est}_hat: RMS error {err:.3g} is {100 * rel:.3g}% of RMS(truth) {scale:.3g} (target <= 1%)"
    )


def test_f1_error_at_trapezoid_floor(run, record_property):
    """The f1 estimate error in every axis is at the floor set by integrating the known input
    g = omega by the trapezoidal rule, h^2/12 RMS(omega''), computed from the run's own rates
    (the relative criterion above is meaningless for pitch, whose truth is almost 0)."""
    r = run("implicit_1ms")
    h = r.meta["step"]
    sel = window(r)
    errs, floors = [], []
    for axis, x in zip(AXES, XYZ):
        err, _ = estimate_errors(r, axis, x, "f1")
        w = r.signal(f"omega_{x}")
        wdd = np.gradient(np.gradient(w, h), h)
        errs.append(err)
        floors.append(h * h / 12 * float(np.sqrt(np.mean(wdd[sel] ** 2))))
    errs, floors = np.array(errs), np.array(floors)
    report(record_property, "f1 rms_err (rad/s)", errs)
    report(record_property, "f1 floor h^2/12 rms(omega'') (rad/s)", floors)
    assert np.all(errs <= 2 * floors), f"f1 RMS errors {fmt(errs)} rad/s exceed twice the floor {fmt(floors)}"


def test_observer_derivatives(run, record_property):
    """f1' asserted loosely (measured ~1.4% in pitch, ~3e-6 elsewhere); f1'', f2', f3 recorded only.
    f3 is not tracked with the paper's gains (docs/equations.md)."""
    r = run("implicit_1ms")
    assert r.diverged_at is None, f"implicit 1 ms diverged at {r.diverged_at} s"
    rel = {}
    for est in ("f1_d1", "f1_d2", "f2_d1", "f3"):
        rel[est] = np.array([np.divide(*estimate_errors(r, a, x, est)) for a, x in zip(AXES, XYZ)])
        report(record_property, f"{est}: rms_err / rms_truth", rel[est])
    assert np.all(rel["f1_d1"] <= 0.03), f"f1' relative errors {fmt(rel['f1_d1'])} exceed 3%"


# --- 6: measurement noise ----------------------------------------------------------------------


@pytest.mark.parametrize("disc", list(cosim.DISCRETIZATIONS))
def test_noise_no_divergence(run, record_property, disc):
    r = run(f"noisy_{disc}_1ms")
    assert r.diverged_at is None, f"{disc} with noise {NOISE}: diverged at t = {r.diverged_at} s"
    rms = r.rms_deg()
    report(record_property, f"rms_deg_{disc}_noise_{NOISE:g}", rms)
    report(record_property, f"peak_deg_40_50_{disc}_noise_{NOISE:g}", r.peak_deg(40, 50))
    for what, data in (("command", r.command), ("estimates", r.estimates), ("states", r.measured)):
        assert np.all(np.isfinite(data)), f"{disc} with noise: non-finite {what}"
    assert np.all(rms < 0.5), f"{disc} with noise {NOISE}: RMS {fmt(rms)} deg, not below 0.5 deg"


# --- 7: the reduced controller and the actuator lag --------------------------------------------

SHORT = 15.0  # s: ends before the 16 s yaw step, so every peak after the start is the loop's own


def test_reduced_diverges_beyond_routh_bound(fmu_dir, record_property):
    r = cosim.run_closed_loop(1e-3, SHORT, controller={"mode": cosim.MODES["reduced"], "T_a": 0.7}, plant={"T_a": 0.7})
    record_property("diverged_at", r.diverged_at)
    print(f"  reduced, T_a = 0.7 s: diverged_at = {r.diverged_at}")
    early = r.peak_deg(0, 2)
    late = r.peak_deg(r.time[-1] - 2, r.time[-1])
    report(record_property, "peak_deg_0_2", early)
    report(record_property, "peak_deg_last_2s", late)
    assert r.diverged_at is not None or np.any(late > 10 * early), (
        f"reduced controller at T_a = 0.7 s did not diverge within {SHORT} s: "
        f"peak {fmt(early)} deg over 0-2 s, {fmt(late)} deg over the last 2 s"
    )


def test_reduced_stable_at_default_lag(fmu_dir, record_property):
    r = cosim.run_closed_loop(1e-3, SHORT, controller={"mode": cosim.MODES["reduced"]})
    assert r.diverged_at is None, f"reduced controller at T_a = 0.1 s diverged at {r.diverged_at} s"
    whole = r.peak_deg()
    settled = r.peak_deg(2.0, SHORT)
    report(record_property, "peak_deg_whole_run", whole)
    report(record_property, "peak_deg_2_15", settled)
    assert np.all(settled < 1.0), f"reduced at T_a = 0.1 s: peak error {fmt(settled)} deg over 2-{SHORT:g} s, not < 1 deg"
    assert np.all(whole < 10.0), f"reduced at T_a = 0.1 s: peak error {fmt(whole)} deg over the run, not < 10 deg"


def test_reduced_diverges_beyond_delay_aware_margin_proposed_does_not(fmu_dir, record_property):
    """docs/equations.md: with t_d = 40 ms the reduced loop is lost from T_a ~ 0.35 s (below the Routh
    bound 0.625 s), while the proposed controller stays accurate up to at least T_a = 0.7 s."""
    red = cosim.run_closed_loop(1e-3, SHORT, controller={"mode": cosim.MODES["reduced"], "T_a": 0.5}, plant={"T_a": 0.5})
    pro = cosim.run_closed_loop(1e-3, SHORT, controller={"T_a": 0.7}, plant={"T_a": 0.7})
    record_property("reduced_T_a_0.5_diverged_at", red.diverged_at)
    print(f"  reduced, T_a = 0.5 s: diverged_at = {red.diverged_at}")
    assert red.diverged_at is not None or np.any(red.peak_deg(SHORT - 2, SHORT) > 10 * red.peak_deg(0, 2)), (
        f"reduced at T_a = 0.5 s did not diverge within {SHORT} s (peak over the last 2 s {fmt(red.peak_deg(SHORT - 2, SHORT))} deg)"
    )
    assert pro.diverged_at is None, f"proposed at T_a = 0.7 s diverged at {pro.diverged_at} s"
    settled = pro.peak_deg(2.0, SHORT)
    report(record_property, "proposed_T_a_0.7_peak_deg_2_15", settled)
    assert np.all(settled < 1.0), f"proposed at T_a = 0.7 s: peak error {fmt(settled)} deg over 2-{SHORT:g} s"


# --- direct FMU2Slave driving (8, 10) ----------------------------------------------------------

CTL_INPUTS = cosim.MEASURED + cosim.REF_SIGNALS
CTL_OUTPUTS = cosim.COMMANDS + cosim.ESTIMATES


class Direct:
    """One FMU instance driven with fmpy.fmi2.FMU2Slave, as cosim.Component does."""

    def __init__(self, fmu_dir: Path, name: str, instance: str, params: dict, stop: float):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        path = fmu_dir / f"{name}.fmu"
        md = read_model_description(str(path))
        self.unzipdir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        types = {v.name: v.type for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=instance)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        for n, v in params.items():
            if types[n] in ("Integer", "Enumeration"):
                self.fmu.setInteger([self.vr[n]], [int(v)])
            else:
                self.fmu.setReal([self.vr[n]], [float(v)])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def set(self, names, values) -> None:
        self.fmu.setReal([self.vr[n] for n in names], [float(v) for v in values])

    def step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        try:
            self.fmu.terminate()
            self.fmu.freeInstance()
        finally:
            shutil.rmtree(self.unzipdir, ignore_errors=True)


def garbage(rng: np.random.Generator) -> np.ndarray:
    """Finite but wrong controller inputs: angles, rates, torques, then the 12 reference signals."""
    scale = np.array([1.0] * 3 + [5.0] * 3 + [1.0] * 3 + [1.0] * 12)
    return scale * rng.uniform(-1, 1, len(scale))


def direct_loop(fmu_dir: Path, variant: str, stop: float = 2.0, step: float = 1e-3,
                controller: dict | None = None) -> dict[str, np.ndarray]:
    """A Gauss-Seidel loop; variant 'normal', 'garbage' (garbage inputs set and u read, then the
    true inputs) or 'same' (the true inputs set twice, u read in between). At every point the
    controller's outputs are read twice and must agree."""
    rng = np.random.default_rng(7)
    ref = Direct(fmu_dir, "AttitudeReference", "reference", {}, stop)
    ctl = Direct(fmu_dir, "HosmdoAttitudeController", "controller", controller or {}, stop)
    plt = Direct(fmu_dir, "QuadrotorAttitudePlant", "plant", dict(cosim.PAPER_DISTURBANCE), stop)
    meas, outs, reread_mismatch = [], [], []
    try:
        n = int(round(stop / step))
        for k in range(n + 1):
            t = k * step
            inputs = np.concatenate([plt.get(cosim.MEASURED), ref.get(cosim.REF_SIGNALS)])
            if variant == "garbage":
                ctl.set(CTL_INPUTS, garbage(rng))
                ctl.get(CTL_OUTPUTS)
            elif variant == "same":
                ctl.set(CTL_INPUTS, inputs)
                ctl.get(CTL_OUTPUTS)
            ctl.set(CTL_INPUTS, inputs)
            o1 = ctl.get(CTL_OUTPUTS)
            o2 = ctl.get(CTL_OUTPUTS)
            if not np.array_equal(o1, o2):
                reread_mismatch.append(t)
            plt.set(cosim.COMMANDS, o1[:3])
            meas.append(inputs[:9])
            outs.append(o1)
            if k < n:
                for c in (ref, ctl, plt):
                    c.step(t, step)
    finally:
        for c in (ref, ctl, plt):
            c.close()
    return {"meas": np.array(meas), "out": np.array(outs), "reread_mismatch": np.array(reread_mismatch)}


@pytest.mark.parametrize("disc", list(cosim.DISCRETIZATIONS))
def test_setting_inputs_twice_changes_nothing(fmu_dir, record_property, disc):
    ctl = {"discretization": cosim.DISCRETIZATIONS[disc]}
    normal = direct_loop(fmu_dir, "normal", controller=ctl)
    for variant in ("garbage", "same"):
        other = direct_loop(fmu_dir, variant, controller=ctl)
        for run_ in (normal, other):
            assert run_["reread_mismatch"].size == 0, (
                f"{disc}: reading the controller's outputs twice gave different values at t = {run_['reread_mismatch'][:5]} ..."
            )
        for key, what in (("meas", "plant states"), ("out", "controller outputs")):
            diff = np.abs(other[key] - normal[key])
            worst = float(np.max(diff))
            record_property(f"{variant}_{key}_max_abs_diff", worst)
            first = normal["meas"].shape[0] if worst == 0 else int(np.argmax(np.any(diff > 0, axis=1)))
            assert np.array_equal(other[key], normal[key]), (
                f"{disc}, inputs set twice ({variant}): {what} differ from the normal run, "
                f"max |diff| {worst:.3g}, first at t = {first * 1e-3:.3f} s"
            )


def test_held_inputs_are_committed_at_every_step_whoever_sets_them(fmu_dir, record_property):
    """Every fmi2DoStep commits a sample from the inputs as they stand (FMI 2.0 has no "no new
    input"). Closed loop, 2 s at 1 ms, inputs changing every 2 ms: controller `every` has its
    (unchanged) inputs set again before the odd steps, controller `once` only before the even
    ones. (a) Both give bit-identical outputs after every step and after every set of new
    values: how often a master sets unchanged values does not change the physics. (b) Outputs
    read right after fmi2DoStep (no input set since) equal those read before it: they describe
    the sample the step committed. (c) The step with held inputs commits that sample again at
    t + h, so the observers move on."""
    stop, h = 2.0, 1e-3
    ref = Direct(fmu_dir, "AttitudeReference", "reference", {}, stop)
    every = Direct(fmu_dir, "HosmdoAttitudeController", "controller_every", {}, stop)
    once = Direct(fmu_dir, "HosmdoAttitudeController", "controller_once", {}, stop)
    plt = Direct(fmu_dir, "QuadrotorAttitudePlant", "plant", dict(cosim.PAPER_DISTURBANCE), stop)
    after_step_mismatch, style_mismatch = [], []
    max_held_change = 0.0
    try:
        n = int(round(stop / h))
        for k in range(0, n + 1, 2):
            t = k * h
            inputs = np.concatenate([plt.get(cosim.MEASURED), ref.get(cosim.REF_SIGNALS)])
            every.set(CTL_INPUTS, inputs)
            once.set(CTL_INPUTS, inputs)
            oa, ob = every.get(CTL_OUTPUTS), once.get(CTL_OUTPUTS)
            if not np.array_equal(oa, ob):
                style_mismatch.append(t)
            plt.set(cosim.COMMANDS, oa[:3])
            if k >= n:
                break
            for c, o in ((every, oa), (once, ob)):
                c.step(t, h)
                if not np.array_equal(c.get(CTL_OUTPUTS), o):
                    after_step_mismatch.append((c, t))
            every.set(CTL_INPUTS, inputs)  # the same values again; `once` sets nothing
            # A read after a set shows the evaluation of the held sample at t + h (the one the
            # next step commits); without a set, the outputs the step at t committed. Only
            # this read depends on whether inputs were set.
            held = every.get(CTL_OUTPUTS)
            max_held_change = max(max_held_change, float(np.max(np.abs(held - oa))))
            if not np.array_equal(once.get(CTL_OUTPUTS), ob):
                after_step_mismatch.append((once, t))
            every.step(t + h, h)
            once.step(t + h, h)
            if not np.array_equal(every.get(CTL_OUTPUTS), once.get(CTL_OUTPUTS)):
                style_mismatch.append(t + h)
            for j in (0, 1):
                ref.step(t + j * h, h)
                plt.step(t + j * h, h)
    finally:
        for c in (ref, every, once, plt):
            c.close()
    record_property("max_change_of_outputs_over_a_held_step", max_held_change)
    assert not style_mismatch, f"setting unchanged inputs again changed the outputs at t = {style_mismatch[:5]}"
    assert not after_step_mismatch, f"outputs changed across fmi2DoStep with no input set: {after_step_mismatch[:5]}"
    assert max_held_change > 1e-6, "the step with held inputs committed nothing"


# --- 9: master order ---------------------------------------------------------------------------


def test_set_step_get_close_to_gauss_seidel(run, record_property):
    gs = completed(run("implicit_1ms"), "Gauss-Seidel")
    ssg = completed(run("implicit_1ms_set_step_get"), "set-step-get")
    ratio = ssg / gs
    report(record_property, "rms_deg_set_step_get", ssg)
    report(record_property, "ratio_set_step_get_over_gauss_seidel", ratio)
    assert np.all(np.abs(ratio - 1) <= 0.15), (
        f"set-step-get RMS {fmt(ssg)} deg vs Gauss-Seidel {fmt(gs)}: ratios {fmt(ratio)}, not within 15%"
    )


# --- 11: virtual sensor ------------------------------------------------------------------------


def test_virtual_sensor_within_table2(run, record_property):
    rms = completed(run("virtual_sensor_1ms"), "virtual sensor 1 ms")
    measured = run("implicit_1ms").rms_deg()
    report(record_property, "rms_deg_virtual_sensor_1ms", rms)
    report(record_property, "ratio_virtual_over_measured", rms / measured)
    assert np.all(rms <= TABLE2), f"virtual sensor 1 ms RMS {fmt(rms)} deg exceeds Table 2 ({fmt(TABLE2)})"
