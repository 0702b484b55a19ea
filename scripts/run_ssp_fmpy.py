#!/usr/bin/env python3
"""The paper's scenario from target/fmu/QuadrotorAttitudeLoop.ssp, run by FMPy's SSP runner.

`fmpy.ssp.simulate_ssp` neither applies the SSD's parameter bindings nor records anything but
connector values (docs/masters.md, "Why the file looks like this"), so this script reads the
bindings (`read_ssd`) and passes them as one ParameterSet whose parameters are named
`<component>.<variable>`. Its loop is a Jacobi master started from zero inputs: at t_k every
component gets the connector values read after the previous step (0.0 before the first), all
three step, then the connections are applied. The controller -> plant link therefore carries
one step of delay (u(t_k) is applied over [t_(k+1), t_(k+2)]); the plant's and the reference's
outputs, which depend on no input, reach the controller at the instant they describe.

Each recorded row is stamped with the time at the *start* of the step but holds the outputs
read *after* it, i.e. at t_k + h: this script stamps it t_k + h, so that the tracking error
e(t_k) = x1d(t_k) - x1(t_k) compares the reference and the plant at the same instant.

Also the shared helpers of the SSP masters (scripts/run_ssp_libcosim.py imports them).

    .venv/bin/python scripts/run_ssp_fmpy.py [--step 1e-3] [--ssp target/fmu/QuadrotorAttitudeLoop.ssp] [--container]
                                             [--plant PLANT.fmu [--ssv FILE]...]

--plant runs another plant in the system: scripts/swap_plant.py writes the system file around it
(in a temporary folder) first. Before the run, every binding is checked against the FMU it binds;
after initialization every bound value is read back and printed.

--container also builds a container FMU of the system from the SSP with fmu-manipulation-toolbox
(target/container/QuadrotorAttitudeLoop.fmu), validates it and runs it in FMPy.
"""
from __future__ import annotations

import argparse
import pathlib
import shutil
import sys
import time as wallclock
from dataclasses import dataclass, field

import numpy as np
from lxml import etree

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

ROOT = pathlib.Path(__file__).resolve().parents[1]
SSP = ROOT / "target" / "fmu" / "QuadrotorAttitudeLoop.ssp"
#: Where --container builds the container FMU (not target/fmu: the generic tests glob it).
CONTAINER_DIR = ROOT / "target" / "container"

ANGLES = ["phi", "theta", "psi"]
AXES = ["roll", "pitch", "yaw"]
#: The paper's Table 2: RMS tracking error 40-50 s (deg), roll, pitch, yaw.
PAPER_TABLE2 = np.array([0.0024, 0.0010, 0.0015])

_NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}


@dataclass
class Trajectory:
    """Signals of one run sampled at the communication points t_k (also t_0 where the master
    records it); ``signals`` is keyed ``<component>.<variable>``."""

    master: str
    time: np.ndarray
    signals: dict[str, np.ndarray]
    wall_time: float
    notes: list[str] = field(default_factory=list)

    def error_deg(self) -> np.ndarray:
        """x1d(t_k) - x1(t_k) in deg, columns roll, pitch, yaw."""
        ref = np.column_stack([self.signals[f"reference.{a}_ref"] for a in ANGLES])
        att = np.column_stack([self.signals[f"plant.{a}"] for a in ANGLES])
        return np.rad2deg(ref - att)

    def rms_deg(self, t0: float = 40.0, t1: float = 50.0) -> np.ndarray:
        sel = (self.time >= t0 - 1e-9) & (self.time <= t1 + 1e-9)
        return np.sqrt(np.mean(self.error_deg()[sel] ** 2, axis=0))

    def at(self, times: np.ndarray) -> np.ndarray:
        """Row indices of ``times`` (which must be communication points of this run)."""
        idx = np.searchsorted(self.time, times - 1e-9)
        if np.any(idx >= len(self.time)) or np.any(np.abs(self.time[idx] - times) > 1e-9):
            raise ValueError(f"{self.master}: not all instants were recorded")
        return idx


def experiment(ssp: pathlib.Path = SSP) -> tuple[float, float, float | None]:
    """(start, stop, step) of the SSD's DefaultExperiment; the step from its
    osp:FixedStepAlgorithm annotation (SSP 1.0 has no step there)."""
    import zipfile

    with zipfile.ZipFile(ssp) as zf, zf.open("SystemStructure.ssd") as f:
        root = etree.parse(f).getroot()
    de = root.find("ssd:DefaultExperiment", _NS)
    if de is None:
        return 0.0, 1.0, None
    fixed = de.find("ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", _NS)
    step = float(fixed.get("baseStepSize")) if fixed is not None else None
    return float(de.get("startTime", 0.0)), float(de.get("stopTime", 1.0)), step


def bindings(ssp: pathlib.Path = SSP, validate: bool = True) -> dict[str, dict[str, float | int]]:
    """The values the SSD binds, per component: {component: {variable: value}}, typed."""
    from fmpy.ssp.ssd import Component, read_ssd

    ssd = read_ssd(str(ssp), validate=validate)
    out: dict[str, dict[str, float | int]] = {}
    for element in ssd.system.elements:
        if not isinstance(element, Component):
            continue
        values = out.setdefault(element.name, {})
        for binding in element.parameterBindings:
            prefix = binding.prefix or ""
            for pset in binding.parameterValues:
                for p in pset.parameters:
                    if p.type == "Real":
                        values[prefix + p.name] = float(p.value)
                    elif p.type == "Integer":
                        values[prefix + p.name] = int(p.value)
                    else:
                        raise ValueError(f"{element.name}.{p.name}: {p.type} is not allowed in the .ssv")
    return out


def parameter_set(ssp: pathlib.Path = SSP):
    """The bindings as one fmpy ParameterSet named ``<component>.<variable>``."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    params = [
        Parameter(name=f"{c}.{n}", type="Integer" if isinstance(v, int) else "Real", value=v)
        for c, values in bindings(ssp).items()
        for n, v in values.items()
    ]
    return ParameterSet(name=ssp.stem, parameters=params)


def run(ssp: pathlib.Path = SSP, step: float = 1e-3, stop: float | None = None) -> Trajectory:
    """The scenario in `fmpy.ssp.simulate_ssp` with the file's bindings."""
    from fmpy.ssp.simulation import simulate_ssp

    start, default_stop, _ = experiment(ssp)
    stop = default_stop if stop is None else stop
    n = int(round((stop - start) / step))
    ps = parameter_set(ssp)
    began = wallclock.perf_counter()
    # simulate_ssp loops `while time < stop_time` on a time summed in floating point, which
    # ends just below 50 after 50000 steps of 1e-3 and would take one step more: ask for
    # half a step less to get exactly n steps.
    rows = simulate_ssp(str(ssp), start_time=start, stop_time=stop - 0.5 * step, step_size=step,
                        parameter_set=ps)
    wall = wallclock.perf_counter() - began
    if len(rows) != n:
        raise RuntimeError(f"simulate_ssp took {len(rows)} steps, expected {n}")
    # Row k holds the outputs read after the step from t_k: they are the values at t_(k+1).
    time = start + step * np.arange(1, n + 1)
    signals = {name: np.asarray(rows[name], dtype=float) for name in rows.dtype.names if name != "time"}
    return Trajectory("FMPy simulate_ssp", time, signals, wall,
                      notes=["Jacobi, inputs start from 0.0; no sample at t = 0 (rows hold the outputs after each step)"])


def model_descriptions(ssp: pathlib.Path) -> dict[str, "ModelDescription"]:
    """{component: the plant-contract view of its FMU's model description}."""
    import io
    import zipfile

    from plant_contract import ModelDescription

    with zipfile.ZipFile(ssp) as zf:
        root = etree.fromstring(zf.read("SystemStructure.ssd"))
        out = {}
        for c in root.iter(f"{{{_NS['ssd']}}}Component"):
            with zipfile.ZipFile(io.BytesIO(zf.read(c.get("source")))) as fz:
                out[c.get("name")] = ModelDescription.parse(fz.read("modelDescription.xml"))
    return out


def check_bindings(ssp: pathlib.Path) -> None:
    """Stops, naming the binding and the FMU, when the file binds a variable its FMU lacks
    (FMPy's runner would stop later with a bare KeyError; libcosim would skip it silently)."""
    mds = model_descriptions(ssp)
    problems = [f"{ssp}: {c}.{n} is bound, but {mds[c].model_name} (component {c}) has no variable {n!r}"
                for c, values in bindings(ssp).items() for n in values if n not in mds[c].variables]
    if problems:
        sys.exit("\n".join(problems))


def with_plant(ssp: pathlib.Path, plant: pathlib.Path | None, ssv: list[pathlib.Path], workdir: pathlib.Path) -> pathlib.Path:
    """``ssp`` itself, or with ``plant`` swapped in (scripts/swap_plant.py, report printed)."""
    if plant is None:
        return ssp
    from swap_plant import SwapError, swap

    out = workdir / f"{plant.stem}Loop.ssp"
    try:
        for line in swap(plant, out, ssv, base=ssp):
            print(f"swap-plant: {line}")
    except SwapError as e:
        sys.exit(f"swap-plant: {e}")
    return out


def add_system_options(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--ssp", type=pathlib.Path, default=SSP, help="the system file")
    ap.add_argument("--plant", type=pathlib.Path, help="run this plant FMU instead (docs/plant-contract.md)")
    ap.add_argument("--ssv", type=pathlib.Path, action="append", default=[], metavar="FILE",
                    help="with --plant: parameter values to bind (scripts/swap_plant.py --ssv)")


def print_read_back(values: dict[str, float], ssp: pathlib.Path) -> None:
    bound = bindings(ssp)
    for k, v in values.items():
        c, n = k.split(".", 1)
        print(f"read back after initialization: {k} = {v!r} (.ssv: {bound[c][n]!r})")


def read_back(ssp: pathlib.Path = SSP) -> dict[str, float]:
    """Instantiates the components as simulate_ssp does (`instantiate_fmu` with the same
    parameter set, through initialization) and reads every bound value back."""
    from fmpy import extract
    from fmpy.ssp.simulation import free_fmu, get_value, instantiate_fmu
    from fmpy.ssp.ssd import find_components, read_ssd

    start, stop, _ = experiment(ssp)
    ps = parameter_set(ssp)
    ssd = read_ssd(str(ssp))
    components = {c.name: c for c in find_components(ssd.system)}
    unzipdir = extract(str(ssp))
    done = []
    try:
        for c in components.values():
            instantiate_fmu(c, unzipdir, start, stop, ps)
            done.append(c)
        return {f"{c}.{v}": get_value(components[c], v) for c, values in bindings(ssp).items() for v in values}
    finally:
        for c in done:
            free_fmu(c)
        shutil.rmtree(unzipdir, ignore_errors=True)


def build_container(ssp: pathlib.Path = SSP, out_dir: pathlib.Path = CONTAINER_DIR,
                    step: float = 1e-3) -> pathlib.Path:
    """A container FMU of the system (fmu-manipulation-toolbox's fmucontainer, read from the SSP)
    in ``out_dir`` (never target/fmu, whose every .fmu the generic tests pick up). The toolbox's
    SSP reader ignores parameter bindings: the .ssv values are passed as explicit start values.
    It exposes the reference's and the plant's angles as outputs named ``<component>.<name>``."""
    import logging

    from fmu_manipulation_toolbox.assembly import Assembly

    # It reports every unconnected port, and the bound d_tau inputs as errors ("not connected"):
    # they are set by start values, as intended.
    logging.getLogger("fmu_manipulation_toolbox").setLevel(logging.CRITICAL)
    out_dir.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(ssp, out_dir / ssp.name)
    assembly = Assembly(ssp.name, fmu_directory=out_dir, default_step_size=step)
    root = assembly.root
    fmu = {c: next(f for f in root.fmu_names_list if pathlib.Path(f).name == f"{m}.fmu")
           for c, m in {"reference": "AttitudeReference", "controller": "HosmdoAttitudeController",
                        "plant": "QuadrotorAttitudePlant"}.items()}
    for component, values in bindings(ssp).items():
        for name, value in values.items():
            root.add_start_value(fmu[component], name, str(value))
    for a in ANGLES:
        root.add_output(fmu["reference"], f"{a}_ref", f"reference.{a}_ref")
        root.add_output(fmu["plant"], a, f"plant.{a}")
    assembly.make_fmu()
    return out_dir / f"{ssp.stem}.fmu"


def run_container(fmu: pathlib.Path, step: float = 1e-3, stop: float = 50.0) -> Trajectory:
    """The container FMU in FMPy's `simulate_fmu` (one FMU: the container is the master)."""
    from fmpy import simulate_fmu

    names = [f"reference.{a}_ref" for a in ANGLES] + [f"plant.{a}" for a in ANGLES]
    began = wallclock.perf_counter()
    rows = simulate_fmu(str(fmu), stop_time=stop, step_size=step, output_interval=step, output=names)
    wall = wallclock.perf_counter() - began
    n = int(round(stop / step))
    if len(rows) != n + 1:
        raise RuntimeError(f"simulate_fmu returned {len(rows)} rows, expected {n + 1}")
    return Trajectory("container FMU (fmucontainer) in FMPy", step * np.arange(n + 1),
                      {k: np.asarray(rows[k], dtype=float) for k in names}, wall,
                      notes=["Jacobi inside the container (its PARALLEL mode), initial outputs propagated"])


def table2(traj: Trajectory, step: float) -> str:
    rms = traj.rms_deg()
    lines = [
        f"{traj.master}: the paper's scenario (d_tau = (0.05, -0.05, 0.05) N m, 50 s) at a {step * 1e3:g} ms step",
        "Table 2: RMS tracking error x1d(t_k) - x1(t_k), 40-50 s (deg)",
        f"  {'':8s} {'this run':>11s} {'paper':>8s} {'ratio':>7s}",
    ]
    for ax, r, p in zip(AXES, rms, PAPER_TABLE2):
        lines.append(f"  {ax:8s} {r:11.3e} {p:8.4f} {r / p:7.3f}")
    lines.append(f"wall time: {traj.wall_time:.2f} s for {traj.time[-1]:g} s simulated")
    lines += [f"note: {n}" for n in traj.notes]
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--step", type=float, default=1e-3, help="communication step (s), default 1e-3")
    add_system_options(ap)
    ap.add_argument("--stop", type=float, default=None, help="stop time (s), default the file's")
    ap.add_argument("--container", action="store_true",
                    help="also build a container FMU from the SSP (target/container/) and run it in FMPy")
    args = ap.parse_args()
    if not args.ssp.exists():
        sys.exit(f"{args.ssp} is missing: run `cargo xtask dist` first")
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        main_on(with_plant(args.ssp, args.plant, args.ssv, pathlib.Path(tmp)), args)


def main_on(ssp: pathlib.Path, args: argparse.Namespace) -> None:
    check_bindings(ssp)
    args.ssp = ssp
    print_read_back(read_back(args.ssp), args.ssp)
    traj = run(args.ssp, args.step, args.stop)
    print(table2(traj, args.step))
    if args.container:
        fmu = build_container(args.ssp, CONTAINER_DIR, args.step)
        from fmpy.validation import validate_fmu

        problems = validate_fmu(str(fmu))
        print(f"\nbuilt {fmu}: FMPy validation {'passed' if not problems else problems}")
        print(table2(run_container(fmu, args.step, traj.time[-1]), args.step))


if __name__ == "__main__":
    main()
