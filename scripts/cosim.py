"""A plain, readable co-simulation master for the three FMUs, written with FMPy.

It couples AttitudeReference, HosmdoAttitudeController and QuadrotorAttitudePlant as the
contract's "coupled system" says, and steps them with a fixed communication step. Two
orders are offered, because real masters differ:

* ``gauss-seidel`` (default): at each communication point t_k, read the reference and the
  plant, set the controller's inputs, read its command u(t_k), set it on the plant, then
  step all three. The controller's u depends directly on its inputs, so this adds no delay.
* ``set-step-get`` (libcosim, FMPy's simulate_ssp): at t_k set every input from the outputs
  read after the previous step, step all three, then read the outputs. The plant receives
  u computed from the samples of t_(k-1): one step of delay on the controller -> plant link.

Errors are sampled at the same communication point: e(t_k) = x1d(t_k) - x1(t_k).

Any plant that keeps docs/plant-contract.md runs in the place of ours (``plant_fmu=PATH``, or
``--plant PATH`` on the command line). Its truth outputs are optional: those it lacks are NaN in
the result and listed in ``Result.meta["missing_truth"]``.

    .venv/bin/python scripts/cosim.py [--plant PATH] [--step 1e-3] [--stop 50] [--order gauss-seidel]
"""
from __future__ import annotations

import ctypes
import pathlib
import shutil
import sys
import time as wallclock
from dataclasses import dataclass, field

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import plant_contract  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"

ANGLES = ["phi", "theta", "psi"]
AXES = ["roll", "pitch", "yaw"]
XYZ = ["x", "y", "z"]
REF_SIGNALS = [f"{a}_ref" for a in ANGLES] + [
    f"{a}_ref_d{k}" for k in (1, 2, 3) for a in ANGLES
]
MEASURED = ANGLES + [f"omega_{x}" for x in XYZ] + [f"tau_{x}" for x in XYZ]
#: The plant's attitude without its sensor noise: what the tracking errors are judged on.
TRUE_ANGLES = [f"{a}_true" for a in ANGLES]
TRUTH = (
    [f"f1_{x}" for x in XYZ]
    + [f"f1_d1_{x}" for x in XYZ]
    + [f"f1_d2_{x}" for x in XYZ]
    + [f"f2_{x}" for x in XYZ]
    + [f"f2_d1_{x}" for x in XYZ]
    + [f"f3_{x}" for x in XYZ]
)
ESTIMATES = [
    f"{ax}.{n}"
    for n in ("f1_hat", "f1_d1_hat", "f1_d2_hat", "f2_hat", "f2_d1_hat", "f3_hat", "e1", "e2", "e3")
    for ax in AXES
]
COMMANDS = [f"u_{x}" for x in XYZ]

#: The paper's Section 5 disturbance.
PAPER_DISTURBANCE = {"d_tau_x": 0.05, "d_tau_y": -0.05, "d_tau_z": 0.05}
#: Enumeration items of the controller (FMI Enumerations, set with fmi2SetInteger).
MODES = {"proposed": 1, "reduced": 2}
DISCRETIZATIONS = {"implicit": 1, "taylor": 2, "euler": 3}
TORQUE_SOURCES = {"measured": 1, "virtual_sensor": 2}


def fmu_path(name: str) -> pathlib.Path:
    p = FMU_DIR / f"{name}.fmu"
    if not p.exists():
        sys.exit(f"{p} is missing: run `cargo xtask dist` first")
    return p


class Component:
    """One FMU instance with pre-built ctypes arrays for the signals read or written each step."""

    def __init__(self, path: str | pathlib.Path, instance: str, params: dict[str, float | int], start: float,
                 stop: float, required: list[str] | None = None):
        # A bare model name is one of ours, packaged in FMU_DIR.
        path = pathlib.Path(path) if str(path).endswith(".fmu") else FMU_DIR / f"{path}.fmu"
        if not path.is_file():
            raise SystemExit(f"{path}: no such FMU")
        self.path, self.instance = path, instance
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        if required:
            plant_contract.require(plant_contract.ModelDescription.of_fmu(path), path, required)
        # Every binding is checked before anything is instantiated: a typo stops the run here.
        unknown = [n for n in params if n not in self.vr]
        if unknown:
            raise SystemExit(f"{instance} ({path}) has no variable {', '.join(map(repr, unknown))}, "
                             f"which the run binds")
        self.unzipdir = extract(str(path))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=start, stopTime=stop)
        self.set_parameters(params)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        #: What every binding holds after initialization, read back from the FMU.
        self.read_back = {name: self.get(name) for name in params}

    def set_parameters(self, params: dict[str, float | int]) -> None:
        for name, value in params.items():
            if self.types[name] in ("Integer", "Enumeration"):
                self.fmu.setInteger([self.vr[name]], [int(value)])
            else:
                self.fmu.setReal([self.vr[name]], [float(value)])

    def get(self, name: str) -> float | int:
        if self.types[name] in ("Integer", "Enumeration"):
            return self.fmu.getInteger([self.vr[name]])[0]
        return self.fmu.getReal([self.vr[name]])[0]

    def reader(self, names: list[str]):
        vrs = (ctypes.c_uint * len(names))(*[self.vr[n] for n in names])
        buf = (ctypes.c_double * len(names))()
        fmu, n = self.fmu, len(names)

        def read() -> np.ndarray:
            fmu.fmi2GetReal(fmu.component, vrs, n, buf)
            return np.frombuffer(buf, dtype=np.float64, count=n).copy()

        return read

    def writer(self, names: list[str]):
        vrs = (ctypes.c_uint * len(names))(*[self.vr[n] for n in names])
        buf = (ctypes.c_double * len(names))()
        fmu, n = self.fmu, len(names)

        def write(values) -> None:
            for i, x in enumerate(values):
                buf[i] = x
            fmu.fmi2SetReal(fmu.component, vrs, n, buf)

        return write

    def step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()
            shutil.rmtree(self.unzipdir, ignore_errors=True)


@dataclass
class Result:
    """Signals sampled at every communication point t_k (rows), names as in the FMUs."""

    time: np.ndarray
    ref: np.ndarray  # REF_SIGNALS
    measured: np.ndarray  # MEASURED (plant outputs)
    truth: np.ndarray  # TRUTH (plant outputs)
    estimates: np.ndarray  # ESTIMATES (controller outputs)
    command: np.ndarray  # u
    wall_time: float
    diverged_at: float | None = None
    meta: dict = field(default_factory=dict)
    attitude: np.ndarray | None = None  # TRUE_ANGLES (plant outputs, no sensor noise)

    def error_deg(self) -> np.ndarray:
        """Tracking errors x1d - x1 (deg) of the true attitude, columns roll, pitch, yaw."""
        x1 = self.measured[:, 0:3] if self.attitude is None else self.attitude
        return np.rad2deg(self.ref[:, 0:3] - x1)

    def rms_deg(self, t0: float = 40.0, t1: float = 50.0) -> np.ndarray:
        """RMS per channel over [t0, t1]; NaN when the run stopped before the window."""
        sel = (self.time >= t0 - 1e-9) & (self.time <= t1 + 1e-9)
        e = self.error_deg()[sel]
        if len(e) == 0:
            return np.full(3, np.nan)
        return np.sqrt(np.mean(e**2, axis=0))

    def peak_deg(self, t0: float = 0.0, t1: float = 1e9) -> np.ndarray:
        """Peak |error| per channel over [t0, t1]; NaN when the run stopped before the window."""
        sel = (self.time >= t0 - 1e-9) & (self.time <= t1 + 1e-9)
        e = self.error_deg()[sel]
        if len(e) == 0:
            return np.full(3, np.nan)
        return np.max(np.abs(e), axis=0)

    def signal(self, name: str) -> np.ndarray:
        for names, data in ((REF_SIGNALS, self.ref), (MEASURED, self.measured), (TRUTH, self.truth),
                            (ESTIMATES, self.estimates), (COMMANDS, self.command)):
            if name in names:
                return data[:, names.index(name)]
        raise KeyError(name)


def run_closed_loop(
    step: float = 1e-3,
    stop: float = 50.0,
    controller: dict[str, float | int] | None = None,
    plant: dict[str, float | int] | None = None,
    reference: dict[str, float | int] | None = None,
    order: str = "gauss-seidel",
    noise: float = 0.0,
    seed: int = 1,
    divergence_deg: float = 90.0,
    progress: bool = False,
    plant_fmu: pathlib.Path | str | None = None,
) -> Result:
    """Runs the coupled system from 0 to ``stop`` with communication step ``step``.

    ``plant_fmu`` is the plant (default: ours, target/fmu/QuadrotorAttitudePlant.fmu); it must
    keep docs/plant-contract.md. ``plant`` binds its parameters on top of the paper's disturbance.

    ``noise`` is the standard deviation of seeded Gaussian noise added to what the controller
    receives: angles ``noise`` rad, rates ``10 noise`` rad/s, torques ``noise`` N m.
    A run stops early (``diverged_at`` set) when a tracking error exceeds ``divergence_deg``
    or a signal is not finite, or when the plant refuses a step (gimbal lock).
    """
    if order not in ("gauss-seidel", "set-step-get"):
        raise ValueError(f"unknown order {order!r}")
    plant_params = dict(PAPER_DISTURBANCE)
    plant_params.update(plant or {})
    n_steps = int(round(stop / step))
    plant_path = pathlib.Path(plant_fmu) if plant_fmu else fmu_path("QuadrotorAttitudePlant")
    plt = Component(plant_path, "plant", plant_params, 0.0, stop, required=plant_contract.REQUIRED_INPUTS + MEASURED)
    comps = [plt]
    try:
        comps.insert(0, Component(fmu_path("HosmdoAttitudeController"), "controller", controller or {}, 0.0, stop))
        comps.insert(0, Component(fmu_path("AttitudeReference"), "reference", reference or {}, 0.0, stop))
    except BaseException:
        for c in comps:
            c.close()
        raise
    ref, ctl, _ = comps
    try:
        read_ref = ref.reader(REF_SIGNALS)
        read_meas = plt.reader(MEASURED)
        # The truth outputs are optional in the contract: read those the plant has.
        truth_present = [n for n in TRUTH if n in plt.vr]
        truth_cols = [TRUTH.index(n) for n in truth_present]
        read_truth_present = plt.reader(truth_present) if truth_present else (lambda: np.empty(0))
        truth_row = np.full(len(TRUTH), np.nan)

        def read_truth() -> np.ndarray:
            truth_row[truth_cols] = read_truth_present()
            return truth_row
        # The attitude without sensor noise, where the plant gives it (optional in the contract);
        # otherwise the measured angles, which are the attitude for a plant without noise.
        true_angles = TRUE_ANGLES if all(n in plt.vr for n in TRUE_ANGLES) else ANGLES
        read_attitude = plt.reader(true_angles)
        write_ctl = ctl.writer(MEASURED + REF_SIGNALS)
        read_u = ctl.reader(COMMANDS)
        read_est = ctl.reader(ESTIMATES)
        write_u = plt.writer(COMMANDS)
        rng = np.random.default_rng(seed)
        scale = np.array([1.0] * 3 + [10.0] * 3 + [1.0] * 3) * noise

        rows = n_steps + 1
        out = {k: np.full((rows, len(v)), np.nan) for k, v in
               (("ref", REF_SIGNALS), ("meas", MEASURED), ("truth", TRUTH), ("est", ESTIMATES), ("u", COMMANDS),
                ("att", TRUE_ANGLES))}
        times = np.arange(rows) * step
        diverged = None
        stop_reason = None
        started = wallclock.perf_counter()
        last_report = started
        u = np.zeros(3)
        # set-step-get: the inputs for the first step are the outputs at t_0.
        for k in range(rows):
            t = k * step
            r = read_ref()
            m = read_meas()
            noisy = m + scale * rng.standard_normal(9) if noise > 0 else m
            if order == "gauss-seidel":
                write_ctl(np.concatenate([noisy, r]))
                u = read_u()
                write_u(u)
            else:
                # The command applied now was read after the previous step (one step old).
                write_u(u)
                write_ctl(np.concatenate([noisy, r]))
            out["ref"][k], out["meas"][k], out["truth"][k] = r, m, read_truth()
            out["att"][k] = x1 = read_attitude()
            out["est"][k] = read_est() if order == "gauss-seidel" else out["est"][k - 1] if k else read_est()
            out["u"][k] = u
            err = np.rad2deg(np.abs(r[0:3] - x1))
            if not np.all(np.isfinite(m)) or np.any(err > divergence_deg):
                diverged = t
                stop_reason = (f"non-finite plant output at t = {t:g} s" if not np.all(np.isfinite(m))
                               else f"|e| > {divergence_deg:g} deg at t = {t:g} s")
                break
            if k == rows - 1:
                break
            try:
                for c in comps:
                    c.step(t, step)
            except Exception as exc:  # the plant refuses a step at gimbal lock
                diverged = t
                stop_reason = f"an FMU refused the step at t = {t:g} s: {exc}"
                break
            if order == "set-step-get":
                u = read_u()
                out["est"][k] = read_est()
            if progress and wallclock.perf_counter() - last_report > 2.0:
                last_report = wallclock.perf_counter()
                print(f"  t = {t:6.2f} s of {stop:g} s", file=sys.stderr, flush=True)
        wall = wallclock.perf_counter() - started
        n = k + 1
        return Result(
            time=times[:n],
            ref=out["ref"][:n],
            measured=out["meas"][:n],
            truth=out["truth"][:n],
            estimates=out["est"][:n],
            command=out["u"][:n],
            attitude=out["att"][:n],
            wall_time=wall,
            diverged_at=diverged,
            meta={"step": step, "order": order, "noise": noise, "controller": dict(controller or {}),
                  "plant": plant_params, "stop_reason": stop_reason, "plant_fmu": str(plant_path),
                  "missing_truth": [n for n in TRUTH if n not in plt.vr],
                  "read_back": {f"{c.instance}.{n}": v for c in comps for n, v in c.read_back.items()}},
        )
    finally:
        for c in comps:
            c.close()


def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description="The paper's scenario in this FMPy master: Table 2 and the bindings.")
    ap.add_argument("--plant", type=pathlib.Path, help="a plant FMU that keeps docs/plant-contract.md (default: ours)")
    ap.add_argument("--step", type=float, default=1e-3)
    ap.add_argument("--stop", type=float, default=50.0)
    ap.add_argument("--order", choices=["gauss-seidel", "set-step-get"], default="gauss-seidel")
    args = ap.parse_args(argv)
    r = run_closed_loop(step=args.step, stop=args.stop, order=args.order, plant_fmu=args.plant)
    print(f"plant: {r.meta['plant_fmu']}")
    print("bound after initialization: " + ", ".join(f"{k} = {v:g}" for k, v in r.meta["read_back"].items()))
    if r.meta["missing_truth"]:
        print(f"the plant has no truth outputs {', '.join(r.meta['missing_truth'])}: observer errors are not computed")
    if r.diverged_at is not None:
        print(f"stopped early: {r.meta['stop_reason']}")
        return 1
    rms = r.rms_deg()
    print(f"RMS tracking error 40-50 s (deg): roll {rms[0]:.4g}, pitch {rms[1]:.4g}, yaw {rms[2]:.4g} "
          f"(paper's Table 2: 0.0024, 0.0010, 0.0015); {r.wall_time:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
