"""One case: ssprun runs it in its own process, the metrics are computed from what it recorded.

A case never raises: whatever happens (a limit exceeded, an FMU error, ssprun killed by a signal,
a time-out, a file that cannot be read) becomes its row's outcome and reason. An FMU that crashes
takes only its ssprun process down, never the worker.
"""
from __future__ import annotations

import dataclasses
import math
import os
import pathlib
import signal
import subprocess
import tempfile
import time as wallclock
from typing import Any

import numpy as np

from . import metrics as metric_columns
from .spec import Metrics

#: ssprun's exit code when a --limit is exceeded (docs/ssprun.md, "Exit codes").
LIMIT_EXCEEDED = 6


@dataclasses.dataclass(frozen=True)
class Job:
    """Everything a worker needs to run a case: paths, the fixed arguments, the metrics."""

    ssprun: str
    ssp: str
    arguments: tuple[str, ...]  # --algorithm, --ssv ...
    step: float | None  # None: the SSP's
    stop: float
    timeout: float
    metrics: Metrics
    environment: tuple[tuple[str, str], ...] = ()


def scratch_dir() -> str | None:
    """A RAM-backed folder for the recorded signals where there is one."""
    shm = pathlib.Path("/dev/shm")
    return str(shm) if shm.is_dir() and os.access(shm, os.W_OK) else None


def run(job: Job, index: int, sets: list[str], options: dict[str, float] | None = None) -> dict[str, Any]:
    """Runs one case; returns its outcome, reason, diverged_at, wall_time and metrics.

    `options` overrides the study's `step` and `stop` for this case."""
    options = options or {}
    step = options.get("step", job.step)
    stop = options.get("stop", job.stop)
    began = wallclock.perf_counter()
    row: dict[str, Any] = {"outcome": "ok", "reason": "", "diverged_at": math.nan}
    data = None
    with tempfile.TemporaryDirectory(prefix="study-", dir=scratch_dir()) as tmp:
        out = pathlib.Path(tmp) / "signals.npy"
        cmd = [job.ssprun, "run", job.ssp, *job.arguments, "--stop", repr(stop), "--quiet", "--output", str(out),
               "--signals", ",".join(job.metrics.signals())]
        for s in job.metrics.limit_signals:
            cmd += ["--limit", f"{s}={job.metrics.limit_bound!r}"]
        if step is not None:
            cmd += ["--step", repr(step)]
        for s in sets:
            cmd += ["--set", s]
        env = dict(os.environ, **dict(job.environment))
        # ssprun unpacks the SSP and each FMU into a temporary folder: RAM is faster than a disk.
        if "TMPDIR" not in env and scratch_dir():
            env["TMPDIR"] = scratch_dir()
        try:
            done = _run(cmd, env, job.timeout)
        except subprocess.TimeoutExpired:
            row.update(outcome="timeout", reason=f"no result after {job.timeout} s (the process was killed)")
        except OSError as e:
            row.update(outcome="error", reason=f"ssprun could not start: {e}")
        else:
            message = _last_line(done.stderr)
            if done.returncode == LIMIT_EXCEEDED:
                row.update(outcome="diverged", reason=message)
            elif done.returncode < 0:
                name = signal.Signals(-done.returncode).name
                row.update(outcome="crashed", reason=f"ssprun was killed by {name}" + (f": {message}" if message else ""))
            elif done.returncode != 0:
                row.update(outcome="error", reason=f"ssprun exit code {done.returncode}: {message}")
        try:
            if out.exists() and out.stat().st_size > 0:
                data = np.load(out)
        except (OSError, ValueError) as e:
            if row["outcome"] == "ok":
                row.update(outcome="error", reason=f"the recorded signals are unreadable: {e}")
    if data is not None and len(data) and row["outcome"] == "diverged":
        row["diverged_at"] = float(data["time"][-1])
    row.update(metric_columns.compute(job.metrics, data, stop))
    if row["outcome"] == "ok" and data is not None and not math.isfinite(row.get("peak_command", 0.0)):
        row.update(outcome="diverged", reason="a command became non-finite")
    row["wall_time"] = wallclock.perf_counter() - began
    row["case"] = index
    return row


def _run(cmd: list[str], env: dict[str, str], timeout: float) -> subprocess.CompletedProcess:
    """`subprocess.run` in a process group of its own: on a time-out the whole group is killed,
    so no child left behind keeps the pipes (and this worker) waiting."""
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                          start_new_session=True) as p:
        try:
            out, err = p.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
            raise
        return subprocess.CompletedProcess(cmd, p.returncode, out, err)


def _last_line(text: str) -> str:
    lines = [ln.strip() for ln in text.strip().splitlines() if ln.strip()]
    msg = lines[-1] if lines else ""
    return msg.removeprefix("ssprun: ")
