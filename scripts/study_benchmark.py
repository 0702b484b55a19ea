#!/usr/bin/env python3
"""How fast the study runner goes: N runs of the paper's 50 s scenario at 1 ms, and the scaling
from one worker to two, measured in one go and written as a Markdown table
(out/benchmarks-studies.md) that docs/studies.md quotes.

The study: the paper's scenario over a fine grid of T_a in [0.02, 0.3] s for both controllers
(every case stable, so every case runs the whole 50 000 steps; a diverging case would stop early
and flatter the figure). The scaling runs take the first `--scaling` cases with `--workers 1` and
`--workers 2`; the full run takes `--cases` cases with `--workers 2`. Wall time is the whole
command, cluster start-up and Parquet included; the rate is cases over that.

    .venv/bin/python scripts/study_benchmark.py [--cases 10000] [--scaling 400]
"""
from __future__ import annotations

import argparse
import os
import pathlib
import shutil
import subprocess
import tempfile
import time as wallclock

ROOT = pathlib.Path(__file__).resolve().parent.parent
STUDY = """
[study]
description = "benchmark: the paper's scenario over T_a, both controllers"
ssp = "{ssp}"
step = 0.001
stop = 50.0

[parameters.T_a]
range = [0.02, 0.3, {n_ta}]
set = ["plant.T_a", "controller.T_a"]

[parameters.mode]
values = ["proposed", "reduced"]
set = ["controller.mode"]
"""


def run(study: pathlib.Path, out: pathlib.Path, workers: int, limit: int) -> tuple[float, str]:
    cmd = [str(ROOT / "scripts" / "study.sh"), str(study), "--out", str(out), "--workers", str(workers),
           "--first", str(limit), "--no-figure"]
    began = wallclock.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return wallclock.perf_counter() - began, done.stderr.strip().splitlines()[-1]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", type=int, default=10_000)
    ap.add_argument("--scaling", type=int, default=400)
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "benchmarks-studies.md")
    a = ap.parse_args()
    ssp = ROOT / "target" / "fmu" / "QuadrotorAttitudeLoop.ssp"
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="study-bench-"))
    try:
        study = tmp / "bench.toml"
        study.write_text(STUDY.format(ssp=ssp, n_ta=(max(a.cases, a.scaling) + 1) // 2))
        rows = []
        one, _ = run(study, tmp / "w1", 1, a.scaling)
        two, _ = run(study, tmp / "w2", 2, a.scaling)
        rows.append((f"{a.scaling} cases, 1 worker", one, a.scaling / one, ""))
        rows.append((f"{a.scaling} cases, 2 workers", two, a.scaling / two, f"{one / two:.2f}x"))
        full = None
        if a.cases:
            full, _ = run(study, tmp / "full", 2, a.cases)
            rows.append((f"{a.cases} cases, 2 workers", full, a.cases / full, ""))
        load = os.getloadavg()
        lines = [f"Study runner, the paper's 50 s scenario at 1 ms per case, {os.cpu_count()} cores "
                 f"(load average after the runs {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f}):", "",
                 "| run | wall time (s) | cases/s | speed-up over 1 worker |", "|---|---|---|---|"]
        lines += [f"| {name} | {t:.1f} | {rate:.1f} | {s} |" for name, t, rate, s in rows]
        text = "\n".join(lines) + "\n"
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(text)
        print(text)
        print(f"written to {a.out}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
