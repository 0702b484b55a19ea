"""The closed loop of ``cosim.run_closed_loop``, run by the native master ``ssprun`` on the SSP.

``run_closed_loop`` takes the same arguments and returns the same ``cosim.Result``: ssprun runs
target/fmu/QuadrotorAttitudeLoop.ssp (whose parameter sets hold the FMUs' defaults and the
paper's disturbance) with each given parameter as a ``--set``, writes the signals as CSV, and
this module reads them back. ``plant_fmu=PATH`` runs another plant: scripts/swap_plant.py writes
the system file around it first, and the signals it lacks (truth outputs are optional in
docs/plant-contract.md) are NaN in the result. Its Gauss-Seidel order is cosim.py's, so the numbers are the same
bit for bit; ``set-step-get`` maps to ssprun's Jacobi algorithm. Measurement noise is drawn in
cosim.py's loop, so a run with ``noise > 0`` goes through cosim.py.
"""
from __future__ import annotations

import os
import pathlib
import subprocess
import sys
import tempfile
import time as wallclock

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim  # noqa: E402
import plant_contract  # noqa: E402

SSP = cosim.FMU_DIR / "QuadrotorAttitudeLoop.ssp"
GROUPS = (
    ("ref", "reference", cosim.REF_SIGNALS),
    ("measured", "plant", cosim.MEASURED),
    ("truth", "plant", cosim.TRUTH),
    ("attitude", "plant", cosim.TRUE_ANGLES),
    ("estimates", "controller", cosim.ESTIMATES),
    ("command", "controller", cosim.COMMANDS),
)


def binary(prefer: str = "release") -> pathlib.Path:
    """``$SSPRUN``, else target/<prefer>/ssprun, else the other profile's build."""
    if os.environ.get("SSPRUN"):
        return pathlib.Path(os.environ["SSPRUN"])
    order = ["release", "debug"] if prefer == "release" else ["debug", "release"]
    for profile in order:
        p = cosim.ROOT / "target" / profile / "ssprun"
        if p.exists():
            return p
    sys.exit("ssprun is not built: run `cargo build --release -p ssprun` first")


def host_environment(plant_md: plant_contract.ModelDescription) -> dict[str, str]:
    """The environment ssprun runs in. A PythonFMU binary does not link libpython: it expects
    the interpreter in the host process, as it is in a Python master. A native master must
    preload it (docs/plant-contract.md, "Writing a plant, step by step")."""
    import sysconfig

    env = dict(os.environ)
    if plant_md.generation_tool.startswith("PythonFMU"):
        libpython = pathlib.Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("LDLIBRARY")
        env["LD_PRELOAD"] = " ".join(filter(None, [env.get("LD_PRELOAD"), str(libpython)]))
    return env


def read_csv(path: pathlib.Path) -> np.ndarray:
    """ssprun's CSV as one float array (rows: communication points; column 0: time)."""
    import pyarrow as pa
    import pyarrow.csv as pc

    with open(path) as f:
        names = f.readline().strip().split(",")
    table = pc.read_csv(path, convert_options=pc.ConvertOptions(column_types={n: pa.float64() for n in names}))
    return np.column_stack([c.to_numpy() for c in table.columns]) if table.num_rows else np.empty((0, len(names)))


def _text(value: float | int) -> str:
    """Integers as they are, floats in the shortest form that reads back to the same double."""
    return str(int(value)) if isinstance(value, (int, np.integer)) else repr(float(value))


def run_closed_loop(step: float = 1e-3, stop: float = 50.0, *, tracking_only: bool = False,
                    prefer: str = "release", **options) -> cosim.Result:
    """As ``cosim.run_closed_loop(step, stop, **options)``. ``tracking_only`` records the
    reference and measured angles alone (the other signals are NaN), for long runs whose RMS
    is all that is read; ``prefer`` picks the release or debug build of ssprun."""
    if options.get("noise", 0.0) > 0:
        return cosim.run_closed_loop(step=step, stop=stop, **options)
    controller, plant, reference = (options.get(k) for k in ("controller", "plant", "reference"))
    order = options.get("order", "gauss-seidel")
    divergence_deg = options.get("divergence_deg", 90.0)
    progress = options.get("progress", False)
    algorithm = {"gauss-seidel": "gauss-seidel", "set-step-get": "jacobi"}[order]
    if not SSP.exists():
        sys.exit(f"{SSP} is missing: run `cargo xtask dist` first")
    plant_fmu = options.get("plant_fmu")
    plant_path = pathlib.Path(plant_fmu) if plant_fmu else cosim.fmu_path("QuadrotorAttitudePlant")
    plant_md = plant_contract.ModelDescription.of_fmu(plant_path)
    plant_contract.require(plant_md, plant_path, plant_contract.REQUIRED_INPUTS + cosim.MEASURED)
    plant_params = dict(cosim.PAPER_DISTURBANCE)
    plant_params.update(plant or {})
    sets = []
    for comp, params in (("reference", reference), ("controller", controller), ("plant", plant_params)):
        sets += [arg for name, value in (params or {}).items() for arg in ("--set", f"{comp}.{name}={_text(value)}")]
    # What is recorded: (group, column, component.variable); a plant's optional outputs only if it has them.
    recorded = [(k, i, f"{c}.{n}") for k, c, names in GROUPS
                if not tracking_only or k in ("ref", "measured", "attitude")
                for i, n in enumerate(names[:3] if tracking_only else names)
                if c != "plant" or n in plant_md.variables]
    signals = [name for _, _, name in recorded]
    with tempfile.TemporaryDirectory(prefix="ssprun-") as tmp:
        csv = pathlib.Path(tmp) / "run.csv"
        ssp = SSP
        if plant_fmu:
            from swap_plant import SwapError, swap

            ssp = pathlib.Path(tmp) / f"{plant_path.stem}Loop.ssp"
            try:
                swap(plant_path, ssp, [])
            except SwapError as e:
                sys.exit(f"swap-plant: {e}")
        cmd = [str(binary(prefer)), "run", str(ssp), "--step", repr(step), "--stop", repr(stop),
               "--algorithm", algorithm, "--output", str(csv), "--signals", ",".join(signals), *sets]
        if not progress:
            cmd.append("--quiet")
        started = wallclock.perf_counter()
        proc = subprocess.run(cmd, stderr=None if progress else subprocess.PIPE, text=True,
                              env=host_environment(plant_md))
        if proc.returncode not in (0, 4) or not csv.exists():
            sys.exit(f"ssprun failed ({proc.returncode}): {proc.stderr or ''}")
        data = read_csv(csv)
        wall = wallclock.perf_counter() - started
    stop_reason = None
    if proc.returncode == 4:  # an FMU refused a call (the plant at gimbal lock): rows up to it
        stop_reason = f"an FMU refused the step at t = {data[-1, 0]:g} s: {(proc.stderr or '').strip()}"
    arrays = {key: np.full((len(data), len(names)), np.nan) for key, _, names in GROUPS}
    for col, (key, i, _) in enumerate(recorded, start=1):
        arrays[key][:, i] = data[:, col]
    true_angles = all(f"plant.{n}" in signals for n in cosim.TRUE_ANGLES)
    # cosim.py stops at the first point whose tracking error is too large or not finite.
    x1 = arrays["attitude"] if true_angles else arrays["measured"][:, 0:3]
    err = np.rad2deg(np.abs(arrays["ref"][:, 0:3] - x1))
    finite = np.all(np.isfinite(arrays["measured"][:, 0:3]), axis=1)
    bad = np.flatnonzero(~finite | np.any(err > divergence_deg, axis=1))
    diverged = data[-1, 0] if proc.returncode == 4 else None
    if len(bad):
        k = bad[0]
        diverged = data[k, 0]
        stop_reason = (f"non-finite plant output at t = {diverged:g} s" if not finite[k]
                       else f"|e| > {divergence_deg:g} deg at t = {diverged:g} s")
        data = data[:k + 1]
        arrays = {key: a[:k + 1] for key, a in arrays.items()}
    return cosim.Result(
        time=data[:, 0],
        ref=arrays["ref"],
        measured=arrays["measured"],
        truth=arrays["truth"],
        estimates=arrays["estimates"],
        command=arrays["command"],
        attitude=arrays["attitude"] if true_angles else None,
        wall_time=wall,
        diverged_at=diverged,
        meta={"step": step, "order": order, "noise": 0.0, "controller": dict(controller or {}),
              "plant": plant_params, "stop_reason": stop_reason, "master": "ssprun", "plant_fmu": str(plant_path),
              "missing_truth": [n for n in cosim.TRUTH if n not in plant_md.variables]},
    )
