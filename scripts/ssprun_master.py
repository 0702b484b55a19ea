"""The closed loop of ``cosim.run_closed_loop``, run by the native master ``ssprun`` on the SSP.

``run_closed_loop`` takes the same arguments and returns the same ``cosim.Result``: ssprun runs
target/fmu/QuadrotorAttitudeLoop.ssp (whose parameter sets hold the FMUs' defaults and the
paper's disturbance) with each given parameter as a ``--set``, writes the signals as CSV, and
this module reads them back. Its Gauss-Seidel order is cosim.py's, so the numbers are the same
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

SSP = cosim.FMU_DIR / "QuadrotorAttitudeLoop.ssp"
GROUPS = (
    ("ref", "reference", cosim.REF_SIGNALS),
    ("measured", "plant", cosim.MEASURED),
    ("truth", "plant", cosim.TRUTH),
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
    plant_params = dict(cosim.PAPER_DISTURBANCE)
    plant_params.update(plant or {})
    sets = []
    for comp, params in (("reference", reference), ("controller", controller), ("plant", plant_params)):
        sets += [arg for name, value in (params or {}).items() for arg in ("--set", f"{comp}.{name}={_text(value)}")]
    groups = [(k, c, names[:3] if tracking_only and k in ("ref", "measured") else names)
              for k, c, names in GROUPS if not tracking_only or k in ("ref", "measured")]
    signals = [f"{c}.{n}" for _, c, names in groups for n in names]
    with tempfile.TemporaryDirectory(prefix="ssprun-") as tmp:
        csv = pathlib.Path(tmp) / "run.csv"
        cmd = [str(binary(prefer)), "run", str(SSP), "--step", repr(step), "--stop", repr(stop),
               "--algorithm", algorithm, "--output", str(csv), "--signals", ",".join(signals), *sets]
        if not progress:
            cmd.append("--quiet")
        started = wallclock.perf_counter()
        proc = subprocess.run(cmd, stderr=None if progress else subprocess.PIPE, text=True)
        if proc.returncode not in (0, 4) or not csv.exists():
            sys.exit(f"ssprun failed ({proc.returncode}): {proc.stderr or ''}")
        data = read_csv(csv)
        wall = wallclock.perf_counter() - started
    stop_reason = None
    if proc.returncode == 4:  # an FMU refused a call (the plant at gimbal lock): rows up to it
        stop_reason = f"an FMU refused the step at t = {data[-1, 0]:g} s: {(proc.stderr or '').strip()}"
    arrays, col = {}, 1
    for key, _, names in groups:
        arrays[key] = data[:, col:col + len(names)]
        col += len(names)
    rows = len(data)
    for key, _, names in GROUPS:
        full = len(names)
        have = arrays.get(key)
        if have is None or have.shape[1] < full:
            pad = np.full((rows, full), np.nan)
            if have is not None:
                pad[:, :have.shape[1]] = have
            arrays[key] = pad
    # cosim.py stops at the first point whose tracking error is too large or not finite.
    err = np.rad2deg(np.abs(arrays["ref"][:, 0:3] - arrays["measured"][:, 0:3]))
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
        wall_time=wall,
        diverged_at=diverged,
        meta={"step": step, "order": order, "noise": 0.0, "controller": dict(controller or {}),
              "plant": plant_params, "stop_reason": stop_reason, "master": "ssprun"},
    )
