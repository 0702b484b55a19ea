"""QuadrotorAttitudePlant through FMPy, driven as a co-simulation master drives it.

These are the tests of our implementation, at its own tolerances (a correct plant with another
integrator may well fail some of them). What any plant must do is the plant contract, tested
by scripts/check-plant.sh and tests/python/test_plant_conformance.py.

Each test instantiates the packaged FMU with `fmpy.fmi2.FMU2Slave` (instantiate,
setupExperiment, enter/exitInitializationMode), sets the inputs at every communication point,
calls doStep and reads the outputs, and checks the result against an independent model
(plant_reference.py: SciPy, written from docs/equations.md) or against closed forms.

Self-contained: it needs only target/fmu/QuadrotorAttitudePlant.fmu (`cargo xtask dist`).
Run with `-s` to see the achieved errors (they are also recorded with record_property).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))

import plant_reference as ref  # noqa: E402

FMU_PATH = Path(__file__).resolve().parents[2] / "target" / "fmu" / "QuadrotorAttitudePlant.fmu"
ROOT = Path(__file__).resolve().parents[2]
MS = 1_000_000  # ticks (ns) per millisecond
NS = ref.NS

MEASURED = ["phi", "theta", "psi", "omega_x", "omega_y", "omega_z", "tau_x", "tau_y", "tau_z"]
TRUTH = [
    f"{name}_{ax}" for name in ("f1", "f2", "f3", "f1_d1", "f1_d2", "f2_d1") for ax in "xyz"
]
OUTPUTS = MEASURED + TRUTH
INPUTS_U = ["u_x", "u_y", "u_z"]
INPUTS_D = ["d_tau_x", "d_tau_y", "d_tau_z"]

FMI2_OK, FMI2_DISCARD, FMI2_ERROR = 0, 2, 3
FMI2_LAST_SUCCESSFUL_TIME = 2


# --- the master --------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def plant_fmu(tmp_path_factory):
    """(model description, unzip directory) of the packaged plant."""
    if not FMU_PATH.exists():
        pytest.fail(f"{FMU_PATH} not found: run `cargo xtask dist` in {ROOT} first", pytrace=False)
    import fmpy

    md = fmpy.read_model_description(str(FMU_PATH))
    d = tmp_path_factory.mktemp("plant") / "fmu"
    fmpy.extract(str(FMU_PATH), str(d))
    return md, d


class Plant:
    """One FMU instance with a capturing logger, stepped in integer nanoseconds."""

    def __init__(self, plant_fmu, start_values: dict | None = None, start_ticks: int = 0):
        from fmpy.fmi2 import FMU2Slave

        import fmpy_logging

        md, unzip_dir = plant_fmu
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.types = {v.name: v.type for v in md.modelVariables}
        self.log: list[tuple[int, str, str]] = []  # (status, category, message)
        cb = fmpy_logging.callbacks(lambda status, category, message: self.log.append((status, category, message)))
        self._callbacks = cb  # keep the ctypes objects alive as long as the instance

        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=str(unzip_dir),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="plant",
        )
        self.fmu.instantiate(callbacks=cb, loggingOn=False)
        self.ticks = start_ticks
        self.fmu.setupExperiment(startTime=start_ticks / NS)
        for name, value in (start_values or {}).items():
            if self.types[name] == "Integer":
                self.fmu.setInteger([self.vr[name]], [int(value)])
            else:
                self.fmu.setReal([self.vr[name]], [float(value)])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.failed = False

    def set_inputs(self, u, d=None):
        names = INPUTS_U + (INPUTS_D if d is not None else [])
        values = list(map(float, u)) + (list(map(float, d)) if d is not None else [])
        self.fmu.setReal([self.vr[n] for n in names], values)

    def get(self, names=OUTPUTS) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def do_step(self, h_ticks: int) -> int:
        """fmi2DoStep(t, h) with the status, not an exception; time advances on OK only."""
        from fmpy.fmi1 import FMICallException

        try:
            self.fmu.doStep(self.ticks / NS, h_ticks / NS)
            status = FMI2_OK
        except FMICallException as e:
            status = e.status
        if status == FMI2_OK:
            self.ticks += h_ticks
        return status

    def last_successful_time(self) -> float:
        return self.fmu.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME)

    def close(self):
        try:
            if not self.failed:
                self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()

    def run(self, ticks: list[int], u: np.ndarray, d: np.ndarray) -> np.ndarray:
        """Sets u[k], d[k] at ticks[k], reads every output, steps to ticks[k+1]; at the last
        point reads the outputs again (inputs still held). Returns the outputs (OUTPUTS
        order) at every t_k."""
        assert ticks[0] == self.ticks
        out = np.empty((len(ticks), len(OUTPUTS)))
        for k in range(len(ticks) - 1):
            self.set_inputs(u[k], d[k])
            out[k] = self.get()
            status = self.do_step(ticks[k + 1] - ticks[k])
            assert status == FMI2_OK, f"doStep at t = {ticks[k] / NS} returned {status}: {self.log[-3:]}"
        out[-1] = self.get()
        return out


def grid(steps_ticks: list[int], stop_ticks: int, start_ticks: int = 0) -> list[int]:
    """Communication points from start, cycling through the step sizes, up to stop (no step
    ends past it)."""
    ticks = [start_ticks]
    k = 0
    while ticks[-1] + steps_ticks[k % len(steps_ticks)] <= stop_ticks:
        ticks.append(ticks[-1] + steps_ticks[k % len(steps_ticks)])
        k += 1
    return ticks


def smooth_command(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """u = (0.02 cos 2t, 0.015 cos(3t + 0.3), 0.01 cos 1.3t) N m and
    d_tau = (0.004 sin 5t, -0.003 cos 4t, 0.002 sin 7t) N m."""
    u = np.stack([0.02 * np.cos(2 * t), 0.015 * np.cos(3 * t + 0.3), 0.01 * np.cos(1.3 * t)], 1)
    d = np.stack([0.004 * np.sin(5 * t), -0.003 * np.cos(4 * t), 0.002 * np.sin(7 * t)], 1)
    return u, d


def max_abs(a) -> float:
    return float(np.max(np.abs(a)))


# --- 1. open-loop accuracy against SciPy -----------------------------------------------------

OPEN_LOOP_STEPS = {
    "1ms": [1 * MS],
    "10ms": [10 * MS],
    "7ms": [7 * MS],  # does not divide t_d = 40 ms: t_k + t_d falls inside a step
    "3.3ms": [3_300_000],
    "varied": [1 * MS, 2_500_000, 3_300_000, 700_000, 4_100_000],  # 1, 2.5, 3.3, 0.7, 4.1 ms
}


@pytest.mark.parametrize("steps", OPEN_LOOP_STEPS.values(), ids=OPEN_LOOP_STEPS.keys())
def test_open_loop_attitude_matches_scipy(plant_fmu, steps, record_property):
    """Open loop, paper's J, T_a = 0.1 s, t_d = 0.04 s, omega_z_0 = 0.05 rad/s, otherwise at
    rest, over 10 s, with
        u     = (0.02 cos 2t, 0.015 cos(3t + 0.3), 0.01 cos 1.3t) N m,
        d_tau = (0.004 sin 5t, -0.003 cos 4t, 0.002 sin 7t) N m,
    both sampled at each communication point t_k and held over the step, as a master does.
    The reference integrates the same held, delayed command with solve_ivp (DOP853,
    rtol 1e-11, atol 1e-13), restarting at every t_k and t_k + t_d. Max |attitude error|
    over all t_k < 1e-7 rad; the motion must be real (max |phi|, |theta| > 0.05 rad) and
    stay far from gimbal lock (< 1 rad)."""
    params = ref.PlantParameters(omega_0=(0.0, 0.0, 0.05))
    ticks = grid(steps, 10 * NS)
    t = np.array(ticks[:-1]) / NS
    u, d = smooth_command(t)

    plant = Plant(plant_fmu, params.fmu_start_values())
    try:
        out = plant.run(ticks, u, d)
    finally:
        plant.close()
    x_ref = ref.simulate(params, ticks, u, d)

    att_err = max_abs(out[:, 0:3] - x_ref[:, 0:3])
    rate_err = max_abs(out[:, 3:6] - x_ref[:, 3:6])
    tau_err = max_abs(out[:, 6:9] - x_ref[:, 6:9])
    motion = max_abs(out[:, 0:2])
    msg = (
        f"open loop vs SciPy, steps {[s / MS for s in steps]} ms, {len(ticks) - 1} steps to "
        f"t = {ticks[-1] / NS} s: max |attitude error| {att_err:.3e} rad, rates {rate_err:.3e} "
        f"rad/s, torques {tau_err:.3e} N m (max |phi|,|theta| {motion:.3f} rad, "
        f"final psi {out[-1, 2]:.3f} rad)"
    )
    print("\n" + msg)
    record_property("max_attitude_error_rad", att_err)
    record_property("summary", msg)
    assert 0.05 < motion < 1.0, msg
    assert ticks[-1] > 9.99 * NS
    assert att_err < 1e-7, msg
    assert rate_err < 1e-7, msg
    assert tau_err < 1e-9, msg


# --- 2. variable steps against fixed steps -----------------------------------------------------


def grid10(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A command and disturbance piecewise constant on a 10 ms grid."""
    k = np.floor(np.asarray(t) * 100 + 1e-9)
    u = np.stack(
        [0.03 * np.sin(0.09 * k), -0.02 * np.cos(0.037 * k), 0.015 * np.sin(0.13 * k + 0.5)], 1
    )
    d = np.stack([0.004 * np.cos(0.2 * k), -0.002 + 0 * k, 0.003 * np.sin(0.5 * k)], 1)
    return u, d


@pytest.mark.parametrize(
    "sequence",
    [[2 * MS, 3 * MS, 5 * MS], [5 * MS, 1 * MS, 4 * MS], [1_500_000, 2_500_000, 6 * MS]],
    ids=["2-3-5ms", "5-1-4ms", "1.5-2.5-6ms"],
)
def test_variable_steps_agree_with_fixed_steps(plant_fmu, sequence, record_property):
    """A command and disturbance that change only on a 10 ms grid (so both masters hold the
    same values), 3 s, phi_0 = 0.1, omega_z_0 = 0.3: fixed 1 ms steps against a repeating
    sequence summing to 10 ms. At every shared instant (every point of the sequence) all
    nine states agree to
    1e-12 (the 1.5 ms and 2.5 ms steps use other RK sub-steps: 0.75 and 0.83 ms, so that case
    also measures the integrator's own truncation error)."""
    assert sum(sequence) == 10 * MS
    params = ref.PlantParameters(attitude_0=(0.1, 0.0, 0.0), omega_0=(0.0, 0.0, 0.3))
    stop = 3 * NS
    runs = {}
    for name, steps in (("fixed", [MS]), ("variable", sequence)):
        ticks = grid(steps, stop)
        u, d = grid10(np.array(ticks[:-1]) / NS)
        p = Plant(plant_fmu, params.fmu_start_values())
        try:
            out = p.run(ticks, u, d)
        finally:
            p.close()
        runs[name] = {tk: row[:9] for tk, row in zip(ticks, out)}
    shared = sorted(set(runs["fixed"]) & set(runs["variable"]))
    assert set(range(0, stop + 1, 10 * MS)) <= set(shared)
    diff = max(max_abs(runs["fixed"][tk] - runs["variable"][tk]) for tk in shared)
    span = max_abs(runs["fixed"][stop] - runs["fixed"][0])
    msg = (
        f"1 ms vs {[s / MS for s in sequence]} ms: max |state difference| {diff:.3e} at "
        f"{len(shared)} shared instants (motion {span:.3f})"
    )
    print("\n" + msg)
    record_property("max_state_difference", diff)
    assert span > 0.05, "the command moves the plant"
    assert diff < 1e-12, msg


# --- 3. FOPTD step response --------------------------------------------------------------------


@pytest.mark.parametrize(
    "h_ticks, start_ticks",
    [(1 * MS, 0), (7 * MS, 0), (3_300_000, 250 * MS), (40 * MS, 0), (30 * MS, 5 * MS)],
    ids=["1ms", "7ms", "3.3ms-start0.25", "40ms", "30ms-start0.005"],
)
def test_foptd_step_response(plant_fmu, h_ticks, start_ticks, record_property):
    """A constant command u = (0.03, 0.01, -0.015) N m from the start t_0, no disturbance, at
    rest: tau(t) = u (1 - exp(-(t - t_0 - t_d) / T_a)) for t > t_0 + t_d and exactly 0 before,
    at every communication point over 1 s, to 1e-12 N m; also with T_a = 0.02 s and
    t_d = 0.013 s (a delay that is no multiple of any step)."""
    worst = 0.0
    for T_a, t_d in ((0.1, 0.04), (0.02, 0.013)):
        params = ref.PlantParameters(T_a=T_a, t_d=t_d)
        u = np.array([0.03, 0.01, -0.015])
        ticks = grid([h_ticks], start_ticks + NS, start_ticks)
        n = len(ticks) - 1
        p = Plant(plant_fmu, params.fmu_start_values(), start_ticks=start_ticks)
        try:
            out = p.run(ticks, np.tile(u, (n, 1)), np.zeros((n, 3)))
        finally:
            p.close()
        td = ref.seconds_to_ticks(t_d)
        for tk, row in zip(ticks, out):
            s = (tk - start_ticks - td) / NS
            expected = -u * math.expm1(-s / T_a) if s > 0 else np.zeros(3)
            if s <= 0:
                assert np.all(row[6:9] == 0.0), f"t = {tk / NS}: tau {row[6:9]} before t_0 + t_d"
            worst = max(worst, max_abs(row[6:9] - expected))
        # The response has really happened.
        assert max_abs(out[-1, 6:9] - u) < 0.01 * max_abs(u) + 1e-12
    msg = (
        f"FOPTD step response, h = {h_ticks / MS} ms, t_0 = {start_ticks / NS} s: "
        f"max |tau error| {worst:.3e} N m"
    )
    print("\n" + msg)
    record_property("max_tau_error", worst)
    assert worst < 1e-12, msg


# --- 4. gimbal lock ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "start, u, h_ticks",
    [
        # Pure pitch from 1.5707 rad: no term is singular, theta would cross 90 deg.
        ({"theta_0": 1.5707, "omega_y_0": 0.01}, (0.0, 0.0, 0.0), 1 * MS),
        # Pitching up through the pole with a little yaw rate, commanded: phi, psi whirl.
        ({"theta_0": 1.5, "omega_y_0": 0.5, "omega_z_0": 0.02, "phi_0": 0.01}, (0.0, 0.05, 0.0), 7 * MS),
    ],
    ids=["pure-pitch-1.5707", "pitch-with-yaw-1.5"],
)
def test_gimbal_lock_is_discarded_and_changes_nothing(plant_fmu, start, u, h_ticks):
    """Starting near theta = 90 deg with the body pitching up, a doStep eventually returns
    fmi2Discard (after at least one step that succeeds). The outputs read afterwards (all 27)
    are finite and equal to those read before the refused step, fmi2GetRealStatus(
    fmi2LastSuccessfulTime) is the end of the last completed step, and the logged discard
    says gimbal lock."""
    p = Plant(plant_fmu, start)
    try:
        ok_steps = 0
        status = FMI2_OK
        while ok_steps < 2000:
            p.set_inputs(u, (0.0, 0.0, 0.0))
            before = p.get()
            assert np.all(np.isfinite(before))
            t_before = p.ticks
            status = p.do_step(h_ticks)
            if status != FMI2_OK:
                break
            ok_steps += 1
        assert status == FMI2_DISCARD, f"status {status} after {ok_steps} steps; log {p.log[-3:]}"
        p.failed = True
        assert ok_steps >= 1, "the start state itself is fine: some steps must succeed first"
        after = p.get()
        assert np.all(np.isfinite(after)), after
        np.testing.assert_array_equal(after, before, "a discarded step changes the outputs")
        assert before[1] < math.pi / 2
        assert p.last_successful_time() == t_before / NS
        discards = [m for s, _c, m in p.log if s == FMI2_DISCARD]
        assert discards and "gimbal lock" in discards[-1], p.log
        print(
            f"\ngimbal lock {start}: discarded at t = {t_before / NS} s, "
            f"theta = {before[1]:.6f}: {discards[-1][:120]}..."
        )
    finally:
        p.close()


# --- 5. delay line overflow --------------------------------------------------------------------


@pytest.mark.parametrize("capacity", [10, 40, 41])
def test_delay_capacity_overflow_is_an_error_naming_it(plant_fmu, capacity):
    """t_d = 0.04 s at 1 ms steps needs 41 commands (40 within the last t_d plus the one in
    force). With delay_capacity = 10 or 40 a doStep fails with fmi2Error once the history
    would hold capacity + 1 commands (at t = capacity ms), and the logged error names
    delay_capacity with its value; with 41, 0.3 s of steps all succeed."""
    p = Plant(plant_fmu, {"delay_capacity": capacity})
    try:
        status = FMI2_OK
        k = 0
        while k < 300:
            t = k * 1e-3
            p.set_inputs((0.01 * math.sin(30 * t), -0.005, 0.002 * k), (0.0, 0.0, 0.0))
            status = p.do_step(MS)
            if status != FMI2_OK:
                break
            k += 1
        if capacity >= 41:
            assert status == FMI2_OK and k == 300, p.log[-3:]
            return
        p.failed = True
        assert status == FMI2_ERROR, f"status {status} at step {k}"
        assert k == capacity, f"failed at step {k} (t = {k} ms), expected at t = {capacity} ms"
        errors = [m for s, _c, m in p.log if s == FMI2_ERROR]
        assert errors, p.log
        assert f"delay_capacity = {capacity}" in errors[-1], errors[-1]
        print(f"\ndelay_capacity = {capacity}: fmi2Error at t = {k} ms: {errors[-1]}")
    finally:
        p.close()


# --- 6. the truth outputs ----------------------------------------------------------------------


def truth_command(t: np.ndarray) -> np.ndarray:
    """u = (0.02 sin 3t, 0.01 cos 2t, -0.015 sin(t + 0.2)) N m."""
    return np.stack([0.02 * np.sin(3 * t), 0.01 * np.cos(2 * t), -0.015 * np.sin(t + 0.2)], 1)


@pytest.mark.parametrize(
    "h_ticks, t_d", [(1 * MS, 0.04), (7 * MS, 0.04), (3 * MS, 0.0)], ids=["1ms", "7ms", "3ms-no-delay"]
)
def test_truth_outputs(plant_fmu, h_ticks, t_d, record_property):
    """d_tau = (0.05, -0.05, 0.05) N m held, zero initial state, u as truth_command, 1 s;
    outputs read at each t_k after setting the inputs at t_k (f2, f3 and the derivatives feed
    through from the inputs):
      - at t = 0: f2 = d_tau exactly (w = 0), f1 = 0, f3 = u(-t_d) - u(0) = -u(0);
      - f3 = u(t_k - t_d) - u(t_k) at every t_k (the held sample in force at t_k - t_d, 0
        before the start), exactly;
      - f1 = Theta_dot - w and f2 = -w x (J w) + d_tau from the attitude and rate outputs
        with the reference formulas, to 1e-14;
      - f1 + w against central differences of the attitude outputs over the run (second
        order: Theta'' is continuous since d_tau is constant and tau continuous), within
        2 h^2/6 max|Theta'''| (bounded by third differences);
      - f1_d1, f2_d1, f1_d2 against the derivatives of f1, f2 along the plant's vector field
        at the output state (right derivative of tau, d_tau held), computed by complex step
        (first) and a Richardson central difference of it (second): relative 1e-12, 1e-12,
        1e-10. With t_d = 0 the command acts at once: f3 = 0 and f1_d2 feeds through from u."""
    params = ref.PlantParameters(t_d=t_d)
    J = np.array(params.J)
    d = np.array([0.05, -0.05, 0.05])
    ticks = grid([h_ticks], NS)
    n = len(ticks) - 1
    t = np.array(ticks) / NS
    u_all = truth_command(t)  # a sample at every t_k, the last one only set, never stepped
    p = Plant(plant_fmu, params.fmu_start_values())
    try:
        out = np.empty((n + 1, len(OUTPUTS)))
        for k in range(n + 1):
            p.set_inputs(u_all[k], d)
            out[k] = p.get()
            if k < n:
                assert p.do_step(ticks[k + 1] - ticks[k]) == FMI2_OK
    finally:
        p.close()
    col = {name: i for i, name in enumerate(OUTPUTS)}

    def block(prefix):
        return out[:, [col[f"{prefix}_{ax}"] for ax in "xyz"]]

    att, w = out[:, 0:3], out[:, 3:6]
    f1, f2, f3 = block("f1"), block("f2"), block("f3")
    f1_d1, f1_d2, f2_d1 = block("f1_d1"), block("f1_d2"), block("f2_d1")

    # At the start.
    assert f2[0, 0] == 0.05 and np.all(f2[0] == d), f2[0]
    assert np.all(f1[0] == 0.0)
    np.testing.assert_array_equal(f3[0], -u_all[0] if t_d > 0 else np.zeros(3))

    # f3: the delayed sample minus the current one.
    u_del = ref.delayed_samples(params, ticks + [ticks[-1] + h_ticks], u_all)
    f3_err = max_abs(f3 - (u_del - u_all))
    assert f3_err == 0.0, f3_err
    if t_d > 0:
        assert max_abs(f3[t > params.t_d + 0.1]) > 1e-3, "the delay makes a real difference"
    else:
        assert np.all(f3 == 0.0)

    # f1, f2 from the state with the reference formulas.
    f1_formula_err = f2_formula_err = 0.0
    for k in range(n + 1):
        g1, g2, _ = ref.lumped_truth(out[k, :9], J, u_del[k], u_all[k], d)
        f1_formula_err = max(f1_formula_err, max_abs(f1[k] - g1))
        f2_formula_err = max(f2_formula_err, max_abs(f2[k] - g2))
    assert max_abs(f1) > 0.02 and max_abs(f2 - d) > 1e-4, "the run exercises the coupling"
    assert f1_formula_err < 1e-14 and f2_formula_err < 1e-14, (f1_formula_err, f2_formula_err)

    h = h_ticks / NS
    results = {}
    # Theta_dot = f1 + w against the trajectory: Theta'' is continuous (tau is), so the
    # central difference is second order, error <= h^2/6 max|Theta'''|; that bound is taken
    # from third differences, with a factor 2 of margin and the rounding of the quotient.
    fd = (att[2:] - att[:-2]) / (2 * h)
    err = max_abs(fd - (f1 + w)[1:-1])
    theta3 = max_abs(np.diff(att, 3, axis=0)) / h**3
    tol = 2 * h**2 / 6 * theta3 + 1e-13 / h
    results["f1 + w vs dTheta/dt (central differences)"] = (err, tol, max_abs(f1))
    # The derivative outputs against derivatives along the vector field computed with no
    # hand derivation (complex step; Richardson central difference of it for the second).
    ref_d = [ref.truth_derivatives(out[k, :9], J, params.T_a, u_del[k], d) for k in range(n + 1)]
    for i, (name, y) in enumerate((("f1_d1", f1_d1), ("f1_d2", f1_d2), ("f2_d1", f2_d1))):
        exact = np.array([r[i] for r in ref_d])
        rel = 1e-10 if name == "f1_d2" else 1e-12
        results[f"{name} vs derivative along the field"] = (
            max_abs(y - exact),
            rel * max_abs(exact),
            max_abs(exact),
        )

    lines = [
        f"truth outputs, h = {h * 1e3} ms, t_d = {t_d} s: f3 exact, f1/f2 formula errors "
        f"{f1_formula_err:.1e}/{f2_formula_err:.1e}"
    ]
    for name, (err, tol, mag) in results.items():
        lines.append(f"  {name}: max error {err:.3e} (tolerance {tol:.3e}, signal {mag:.3e})")
        record_property(name, err)
    msg = "\n".join(lines)
    print("\n" + msg)
    for name, (err, tol, mag) in results.items():
        assert tol < 0.01 * mag, f"{name}: tolerance {tol:.2e} not meaningful against {mag:.2e}"
        assert err < tol, msg
