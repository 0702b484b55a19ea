#!/usr/bin/env python3
"""The plant conformance suite: does PLANT.fmu keep docs/plant-contract.md?

    scripts/check-plant.sh PLANT.fmu [--only STAGE]... [--ssv FILE] [--controller-ssv FILE]

Stages, in order: model-description, calling-sequence, physics, state, closed-loop. It prints one
line per requirement (PASS, FAIL with the reason and the contract section, or SKIP with why) and
exits 0 when nothing failed. It tests the contract and nothing else: the tolerances are those any
correct integrator meets, not those of our implementation. --ssv binds plant parameters for every
stage (e.g. a preset); --controller-ssv sets our controller's parameters in the closed loop (e.g.
its plant model J, T_a, t_d, to match the plant).
"""
from __future__ import annotations

import argparse
import math
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Callable

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import plant_contract as pc  # noqa: E402

STAGES = ("model-description", "calling-sequence", "physics", "state", "closed-loop")
PAPER_TABLE2 = np.array([0.0024, 0.0010, 0.0015])
CALLING = "Calling sequence and timing"
PHYSICS = "Physics the suite checks"
STATE = "FMU state"
CLOSED_LOOP = "Closed loop with our controller"


class Report:
    def __init__(self) -> None:
        self.failed = 0

    def add(self, finding: pc.Finding) -> None:
        self.failed += not finding.ok
        print(finding.line(), flush=True)

    def check(self, requirement: str, section: str, problems: list[str]) -> bool:
        self.add(pc.Finding(requirement, not problems, "; ".join(problems), section))
        return not problems

    def skip(self, requirement: str, why: str) -> None:
        print(f"SKIP  {requirement}: {why}", flush=True)


def read_ssv(path: Path) -> dict[str, float | int]:
    root = ET.parse(path).getroot()
    out: dict[str, float | int] = {}
    for p in root.iter("{http://ssp-standard.org/SSP1/SystemStructureParameterValues}Parameter"):
        value = next(iter(p))
        kind = value.tag.split("}")[1]
        out[p.get("name")] = float(value.get("value")) if kind == "Real" else int(value.get("value"))
    return out


class Plant:
    """One instance of the plant under test, driven as a master drives it, with its log."""

    def __init__(self, fmu: Path, unzipdir: str, params: dict[str, float | int], stop: float = 100.0,
                 name: str = "plant"):
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave

        import fmpy_logging

        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.log: list[str] = []
        self._callbacks = fmpy_logging.callbacks(
            lambda status, _category, message: self.log.append(f"[{status}] {message}"))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(callbacks=self._callbacks)
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        for k, v in params.items():
            self.set(k, v)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = 0.0

    def set(self, name: str, value: float | int) -> None:
        if self.types[name] in ("Integer", "Enumeration"):
            self.fmu.setInteger([self.vr[name]], [int(value)])
        else:
            self.fmu.setReal([self.vr[name]], [float(value)])

    def get(self, names: list[str]) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def step(self, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def last_log(self) -> str:
        return self.log[-1] if self.log else "(nothing logged)"

    def close(self) -> None:
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


class Suite:
    def __init__(self, fmu: Path, params: dict[str, float | int], controller: dict[str, float | int]):
        from fmpy import extract

        self.fmu = fmu
        self.params = params
        self.controller = controller
        self.md = pc.ModelDescription.of_fmu(fmu)
        self.unzipdir = extract(str(fmu))
        self.report = Report()

    def has(self, *names: str) -> bool:
        return all(n in self.md.variables for n in names)

    def plant(self, extra: dict[str, float | int] | None = None, name: str = "plant") -> Plant:
        return Plant(self.fmu, self.unzipdir, {**self.params, **(extra or {})}, name=name)

    def guarded(self, requirement: str, section: str, body: Callable[[], list[str]]) -> None:
        """Runs one dynamic check; an FMI error is a failure with the FMU's last message."""
        try:
            problems = body()
        except Exception as e:  # FMICallException, a missing variable, ...
            problems = [f"{type(e).__name__}: {e}"]
        self.report.check(requirement, section, problems)

    # ---- model description ---------------------------------------------------------------

    def model_description(self) -> None:
        for f in pc.check_model_description(self.md):
            self.report.add(f)
        from fmpy.validation import validate_fmu

        problems = validate_fmu(str(self.fmu))
        self.report.check("FMPy validates the FMU", "Model description", [str(p) for p in problems])

    # ---- calling sequence -----------------------------------------------------------------

    def calling_sequence(self) -> None:
        measured = pc.MEASURED_OUTPUTS

        def lifecycle() -> list[str]:
            p = self.plant()
            try:
                y0 = p.get(measured)
                for _ in range(100):
                    p.set("u_y", 0.01)
                    p.step(1e-3)
                y1 = p.get(measured)
            finally:
                p.close()
            bad = [n for n, a, b in zip(measured, y0, y1) if not (math.isfinite(a) and math.isfinite(b))]
            return [f"non-finite {', '.join(bad)}"] if bad else []

        self.guarded("instantiate, initialize, 100 steps of 1 ms, terminate, free", CALLING, lifecycle)

        def at_rest() -> list[str]:
            p = self.plant()
            try:
                y = p.get(measured)
            finally:
                p.close()
            off = [f"{n} = {v:g}" for n, v in zip(measured, y) if abs(v) > 1e-12]
            return [f"with no initial state bound the outputs should be 0: {', '.join(off)}"] if off else []

        self.guarded("the default initial state is at rest, level, with no torque", CALLING, at_rest)

        init = {"phi_0": 0.1, "theta_0": -0.2, "psi_0": 0.3, "omega_x_0": 0.01, "omega_y_0": -0.02,
                "omega_z_0": 0.03}
        present = {k: v for k, v in init.items() if k in self.md.variables}
        if present:
            def initial_state() -> list[str]:
                p = self.plant(present)
                try:
                    got = dict(zip([k[:-2] for k in present], p.get([k[:-2] for k in present])))
                finally:
                    p.close()
                return [f"{k[:-2]} = {got[k[:-2]]!r} after initialization, {k} = {v}"
                        for k, v in present.items() if abs(got[k[:-2]] - v) > 1e-12]

            self.guarded("the initial-state parameters are the outputs at t_0", CALLING, initial_state)
        else:
            self.report.skip("the initial-state parameters are the outputs at t_0", "the plant declares none")

        def step_sizes() -> list[str]:
            problems = []
            for h in (1e-4, 1e-3, 4e-3):
                p = self.plant()
                try:
                    for _ in range(int(round(0.2 / h))):
                        p.set("u_x", 0.01)
                        p.step(h)
                    if not np.all(np.isfinite(p.get(measured))):
                        problems.append(f"non-finite outputs at a {h * 1e3:g} ms step")
                except Exception as e:
                    problems.append(f"a {h * 1e3:g} ms step: {e}; last log: {p.last_log()}")
                finally:
                    p.close()
            return problems

        self.guarded("steps of 0.1, 1 and 4 ms", CALLING, step_sizes)

        def two_instances() -> list[str]:
            def alone(u: float) -> np.ndarray:
                p = self.plant()
                try:
                    rows = []
                    for _ in range(300):
                        p.set("u_y", u)
                        p.step(1e-3)
                        rows.append(p.get(measured))
                    return np.array(rows)
                finally:
                    p.close()

            ref_a, ref_b = alone(0.02), alone(-0.01)
            a, b = self.plant(name="a"), self.plant(name="b")
            try:
                rows_a, rows_b = [], []
                for _ in range(300):
                    a.set("u_y", 0.02)
                    b.set("u_y", -0.01)
                    a.step(1e-3)
                    b.step(1e-3)
                    rows_a.append(a.get(measured))
                    rows_b.append(b.get(measured))
            finally:
                a.close()
                b.close()
            same = np.array_equal(np.array(rows_a), ref_a) and np.array_equal(np.array(rows_b), ref_b)
            return [] if same else ["two interleaved instances differ from each run alone"]

        self.guarded("two instances in one process do not interfere (bit for bit)", CALLING, two_instances)

    # ---- physics --------------------------------------------------------------------------

    def physics(self) -> None:
        measured = pc.MEASURED_OUTPUTS

        def hover() -> list[str]:
            p = self.plant({"d_tau_x": 0.0, "d_tau_y": 0.0, "d_tau_z": 0.0})
            try:
                worst = 0.0
                for _ in range(2000):
                    p.step(1e-3)
                    worst = max(worst, float(np.max(np.abs(p.get(measured[:6])))))
            finally:
                p.close()
            return [f"attitude or rate moved by {worst:.3g} with no torque (limit 1e-6)"] if worst > 1e-6 else []

        self.guarded("hover: no command, no disturbance, 2 s: attitude and rates stay within 1e-6", PHYSICS, hover)

        axes = {"x": ("phi", 0), "y": ("theta", 1), "z": ("psi", 2)}
        for x, (angle, i) in axes.items():
            self.guarded(f"constant torque about {x}: the delivered tau_{x} turns the body", PHYSICS,
                         lambda x=x, angle=angle, i=i: self._constant_torque(x, angle, i))

        if self.has("phi_0", "theta_0", "psi_0", "omega_x_0", "omega_y_0", "omega_z_0"):
            self.guarded("angles are ZYX Euler angles of the body rates", PHYSICS, self._zyx)
        else:
            self.report.skip("angles are ZYX Euler angles of the body rates",
                             "needs the initial-state parameters phi_0 .. omega_z_0")
        if self.has("theta_0", "omega_y_0", "omega_z_0"):
            self.guarded("gimbal lock: reported, never integrated through", PHYSICS, self._gimbal_lock)
        else:
            self.report.skip("gimbal lock: reported, never integrated through",
                             "needs theta_0, omega_y_0 and omega_z_0")

    def _constant_torque(self, x: str, angle: str, i: int) -> list[str]:
        c, h, n = 0.01, 1e-3, 2000
        others = [o for o in ("phi", "theta", "psi") if o != angle]
        p = self.plant({"d_tau_x": 0.0, "d_tau_y": 0.0, "d_tau_z": 0.0})
        try:
            names = [angle, f"omega_{x}", f"tau_{x}"] + others
            rows = [p.get(names)]
            for _ in range(n):
                p.set(f"u_{x}", c)
                p.step(h)
                rows.append(p.get(names))
            J = p.get([f"J_{x}"])[0] if f"J_{x}" in p.vr else None
            lag = p.get(["T_a", "t_d"]) if "T_a" in p.vr and "t_d" in p.vr else None
        finally:
            p.close()
        y = np.array(rows)
        t = h * np.arange(n + 1)
        th, om, tau = y[:, 0], y[:, 1], y[:, 2]
        problems = []
        if abs(tau[-1] - c) > 0.02 * c:
            problems.append(f"tau_{x} is {tau[-1]:.4g} N m after 2 s of u_{x} = {c} N m (it must settle to u)")
        off = float(np.max(np.abs(y[:, 3:])))
        if off > 1e-9:
            problems.append(f"the other angles moved by {off:.3g} rad (a torque about one axis turns only that axis)")
        # Rigid body: J omega' = tau; the angle integrates the rate (one axis, no coupling).
        om_expected = np.concatenate([[0.0], np.cumsum(0.5 * (tau[1:] + tau[:-1]) * h)])
        if J is not None:
            om_expected /= J
            err = float(np.max(np.abs(om - om_expected)))
            if err > 0.01 * float(np.max(np.abs(om_expected))) + 1e-6:
                problems.append(f"omega_{x} differs from the integral of tau_{x} / J_{x} by {err:.3g} rad/s")
        th_expected = np.concatenate([[0.0], np.cumsum(0.5 * (om[1:] + om[:-1]) * h)])
        err = float(np.max(np.abs(th - th_expected)))
        if err > 0.01 * float(np.max(np.abs(th_expected))) + 1e-6:
            problems.append(f"{angle} differs from the integral of omega_{x} by {err:.3g} rad")
        if lag is not None:
            T_a, t_d = lag
            early = float(np.max(np.abs(tau[t < 0.5 * t_d]))) if t_d > 0 else 0.0
            if early > 0.01 * c:
                problems.append(f"tau_{x} reached {early:.3g} N m before half the delay t_d = {t_d:g} s")
            k63 = int(np.argmax(tau >= (1 - math.exp(-1)) * c))
            t63 = t[k63] if tau[k63] >= (1 - math.exp(-1)) * c else math.inf
            lo, hi = t_d + 0.75 * T_a - h, t_d + 1.25 * T_a + h
            if not lo <= t63 <= hi:
                problems.append(f"tau_{x} reaches 63 % of u at {t63:.4g} s, not within [{lo:.4g}, {hi:.4g}] s "
                                f"(t_d + T_a = {t_d + T_a:.4g} s)")
        return problems

    def _zyx(self) -> list[str]:
        init = {"phi_0": 0.3, "theta_0": 0.2, "psi_0": 0.1, "omega_x_0": 0.2, "omega_y_0": -0.1, "omega_z_0": 0.3,
                "d_tau_x": 0.0, "d_tau_y": 0.0, "d_tau_z": 0.0}
        p = self.plant(init)
        names = ["phi", "theta", "psi", "omega_x", "omega_y", "omega_z"]
        try:
            y0 = p.get(names)
            h = 1e-3
            p.step(h)
            y1 = p.get(names)
        finally:
            p.close()

        def rates(y):
            phi, th, _, wx, wy, wz = y
            return np.array([
                wx + math.sin(phi) * math.tan(th) * wy + math.cos(phi) * math.tan(th) * wz,
                math.cos(phi) * wy - math.sin(phi) * wz,
                (math.sin(phi) * wy + math.cos(phi) * wz) / math.cos(th),
            ])

        # The trapezoid rule over one 1 ms step: its error is far below the tolerance.
        expected = y0[:3] + 0.5 * h * (rates(y0) + rates(y1))
        err = float(np.max(np.abs(y1[:3] - expected)))
        return [] if err < 1e-6 else [f"the angles after 1 ms differ from the ZYX kinematics by {err:.3g} rad"]

    def _gimbal_lock(self) -> list[str]:
        # Pitching through 90 deg with a little yaw rate: the ZYX rates of phi and psi divide by
        # cos(theta) there. A plant may refuse the step (saying why), or carry on if its outputs
        # still describe the attitude that the body rates integrate to.
        h = 1e-3
        p = self.plant({"theta_0": 1.4, "omega_y_0": 2.0, "omega_z_0": 1e-3,
                        "d_tau_x": 0.0, "d_tau_y": 0.0, "d_tau_z": 0.0})
        names = ["phi", "theta", "psi", "omega_x", "omega_y", "omega_z"]
        # As a master with logging on: a refusal must say why (some exporters log only then).
        p.fmu.setDebugLogging(True, [])
        try:
            y = p.get(names)
            attitude = _rotation_zyx(*y[:3])
            for k in range(200):
                try:
                    p.step(h)
                except Exception:
                    y = p.get(names)
                    if not np.all(np.isfinite(y)):
                        return [f"after refusing the step at t = {k * h:g} s the outputs are not finite"]
                    if len(p.log) == 0:
                        return ["the step was refused without a logged message (logging on)"]
                    return []
                y1 = p.get(names)
                if not np.all(np.isfinite(y1)):
                    return [f"non-finite outputs at t = {(k + 1) * h:g} s"]
                attitude = attitude @ _rotation_about(0.5 * h * (y[3:] + y1[3:]))
                off = _rotation_angle(_rotation_zyx(*y1[:3]).T @ attitude)
                if off > 1e-4:
                    return [f"integrated through 90 deg of pitch without a refusal, and the angles at "
                            f"t = {(k + 1) * h:g} s are {off:.3g} rad off the attitude the body rates give"]
                y = y1
        finally:
            p.close()
        return []

    # ---- FMU state ------------------------------------------------------------------------

    def state(self) -> None:
        caps = self.md.capabilities
        if not caps.get("canGetAndSetFMUstate"):
            self.report.skip("FMU state round trip", "the plant does not declare canGetAndSetFMUstate")
            return
        measured = pc.MEASURED_OUTPUTS

        def run(p: Plant, n: int) -> np.ndarray:
            rows = []
            for k in range(n):
                p.set("u_y", 0.05 * math.sin(0.01 * k))
                p.step(1e-3)
                rows.append(p.get(measured))
            return np.array(rows)

        def get_set() -> list[str]:
            p = self.plant()
            try:
                run(p, 500)
                s, t = p.fmu.getFMUstate(), p.t
                first = run(p, 500)
                p.fmu.setFMUstate(s)
                p.t = t
                again = run(p, 500)
                p.fmu.freeFMUstate(s)
            finally:
                p.close()
            return [] if np.array_equal(first, again) else ["a restored state does not replay bit for bit"]

        self.guarded("get, set and free an FMU state: the run replays bit for bit", STATE, get_set)
        if not caps.get("canSerializeFMUstate"):
            self.report.skip("serialized FMU state", "the plant does not declare canSerializeFMUstate")
            return

        def serialized() -> list[str]:
            p = self.plant()
            try:
                run(p, 500)
                s = p.fmu.getFMUstate()
                blob = p.fmu.serializeFMUstate(s)
                p.fmu.freeFMUstate(s)
                t = p.t
                first = run(p, 500)
            finally:
                p.close()
            q = self.plant(name="restored")
            try:
                s = q.fmu.deSerializeFMUstate(blob)
                q.fmu.setFMUstate(s)
                q.fmu.freeFMUstate(s)
                q.t = t
                again = run(q, 500)
            finally:
                q.close()
            return [] if np.array_equal(first, again) else ["a deserialized state does not replay bit for bit"]

        self.guarded("serialize, deserialize into another instance: the run replays bit for bit", STATE, serialized)

    # ---- closed loop ----------------------------------------------------------------------

    def closed_loop(self) -> None:
        import cosim

        def loop() -> list[str]:
            r = cosim.run_closed_loop(step=1e-3, stop=50.0, plant_fmu=self.fmu, plant=self.params,
                                      controller=self.controller)
            if r.diverged_at is not None:
                return [f"the loop stopped: {r.meta['stop_reason']}"]
            rms = r.rms_deg()
            print(f"      RMS 40-50 s (deg): roll {rms[0]:.4g}, pitch {rms[1]:.4g}, yaw {rms[2]:.4g} "
                  f"(Table 2: 0.0024, 0.0010, 0.0015)", flush=True)
            over = [f"{ax} {v:.4g} > {lim:g}" for ax, v, lim in zip(cosim.AXES, rms, PAPER_TABLE2) if not v <= lim]
            return [f"above the paper's Table 2: {', '.join(over)}"] if over else []

        self.guarded("the paper's scenario with our controller, 1 ms, Gauss-Seidel: within Table 2",
                     CLOSED_LOOP, loop)

    def close(self) -> None:
        shutil.rmtree(self.unzipdir, ignore_errors=True)


def _rotation_zyx(phi: float, theta: float, psi: float) -> np.ndarray:
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    return np.array([
        [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
        [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
        [-st, sf * ct, cf * ct],
    ])


def _rotation_about(v: np.ndarray) -> np.ndarray:
    """exp([v]x): the rotation by |v| about v (Rodrigues)."""
    angle = float(np.linalg.norm(v))
    if angle == 0.0:
        return np.eye(3)
    k = v / angle
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * kx + (1.0 - math.cos(angle)) * kx @ kx


def _rotation_angle(r: np.ndarray) -> float:
    return math.acos(max(-1.0, min(1.0, (np.trace(r) - 1.0) / 2.0)))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Checks a plant FMU against docs/plant-contract.md.")
    ap.add_argument("fmu", type=Path, help="the plant FMU")
    ap.add_argument("--only", action="append", choices=STAGES, help="run only this stage (repeatable)")
    ap.add_argument("--ssv", type=Path, help="plant parameter values bound in every stage")
    ap.add_argument("--controller-ssv", type=Path, help="our controller's parameters in the closed loop")
    args = ap.parse_args(argv)
    if not args.fmu.is_file():
        print(f"check-plant: {args.fmu}: no such FMU", file=sys.stderr)
        return 2
    params = read_ssv(args.ssv) if args.ssv else {}
    controller = read_ssv(args.controller_ssv) if args.controller_ssv else {}
    suite = Suite(args.fmu, params, controller)
    print(f"plant: {args.fmu} ({suite.md.model_name}); contract: {pc.DOC}")
    try:
        stages = args.only or list(STAGES)
        if "model-description" in stages:
            suite.model_description()
        missing = pc.missing_message(suite.md, args.fmu, [r.name for r in pc.REQUIREMENTS if r.required])
        dynamic = [s for s in stages if s != "model-description"]
        if missing and dynamic:
            print(f"SKIP  {', '.join(dynamic)}: {missing}")
            suite.report.failed += 1
        else:
            for stage in dynamic:
                getattr(suite, stage.replace("-", "_"))()
    finally:
        suite.close()
    verdict = "conforms" if suite.report.failed == 0 else f"does not conform: {suite.report.failed} failed"
    print(f"{args.fmu.name}: {verdict}")
    return 0 if suite.report.failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
