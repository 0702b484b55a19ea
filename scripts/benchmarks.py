#!/usr/bin/env python3
"""The paper's 50 s scenario in every master we run, timed side by side in one run, loading
apart from stepping, and written as a Markdown table (out/benchmarks.md) with ratios to ssprun.

* ssprun: the release build, no output file (its own timings: loading = unpacking,
  instantiation and initialization; stepping = the loop);
* cosim.py: loading = the call minus the loop it times itself;
* FMPy simulate_ssp (does everything in one call): loading = a 10-step run, stepping = the full
  run minus that;
* libcosim (libcosimpy): loading = the call minus `simulate_until`.

A second table gives the latency distribution of each FMU's ``fmi2DoStep`` over the whole
scenario per controller discretization, from ssprun's ``--realtime`` statistics (paced so fast
that it never waits).

A third table is the controller's worst case: the latency of ``fmi2GetReal(u)`` plus
``fmi2DoStep`` at every point of the scenario per discretization (the Criterion-free bench
``cargo bench -p fmu-controller --bench controller_worst_case``, which replays the controller
inputs ssprun recorded here, bit for bit), with the iteration bound the code guarantees.

Each figure of the first table is the minimum over ``--repeat`` runs (the machine's load only ever adds time).
``--fine`` adds the 0.1 ms step. The Criterion bench `cargo bench -p ssprun --bench stepping`
gives ssprun's loop against a hand-written loop over the same binaries (the floor).

    .venv/bin/python scripts/benchmarks.py [--repeat 3] [--fine]
"""
from __future__ import annotations

import argparse
import os
import pathlib
import re
import subprocess
import sys
import time as wallclock

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim  # noqa: E402
import run_ssp_fmpy as fm  # noqa: E402
import run_ssp_libcosim as lc  # noqa: E402
import ssprun_master  # noqa: E402

STOP = 50.0


def ssprun(step: float) -> tuple[float, float]:
    cmd = [str(ssprun_master.binary("release")), "run", str(ssprun_master.SSP), "--step", repr(step),
           "--stop", repr(STOP)]
    err = subprocess.run(cmd, check=True, capture_output=True, text=True).stderr
    m = re.search(r"loading ([\d.]+) s, stepping ([\d.]+) s", err)
    if not m:
        raise RuntimeError(f"no timings in ssprun's output: {err}")
    return float(m.group(1)), float(m.group(2))


def cosim_py(step: float) -> tuple[float, float]:
    began = wallclock.perf_counter()
    r = cosim.run_closed_loop(step=step, stop=STOP)
    total = wallclock.perf_counter() - began
    return total - r.wall_time, r.wall_time


def fmpy_simulate_ssp(step: float) -> tuple[float, float]:
    short = fm.run(fm.SSP, step, 10 * step).wall_time
    full = fm.run(fm.SSP, step, STOP).wall_time
    return short, full - short


def libcosim(step: float) -> tuple[float, float]:
    began = wallclock.perf_counter()
    traj, _ = lc.run(lc.SSP, step, STOP)
    total = wallclock.perf_counter() - began
    return total - traj.wall_time, traj.wall_time


MASTERS = [
    ("ssprun (Gauss-Seidel)", ssprun),
    ("cosim.py (FMPy, Gauss-Seidel)", cosim_py),
    ("FMPy simulate_ssp (Jacobi)", fmpy_simulate_ssp),
    ("libcosim (Jacobi)", libcosim),
]


def measure(step: float, repeat: int) -> list[tuple[str, float, float]]:
    rows = []
    for name, fn in MASTERS:
        runs = [fn(step) for _ in range(repeat)]
        loading, stepping = min(r[0] for r in runs), min(r[1] for r in runs)
        print(f"  {name}: loading {loading:.3f} s, stepping {stepping:.3f} s", file=sys.stderr, flush=True)
        rows.append((name, loading, stepping))
    return rows


def do_step_latency(disc: str) -> dict[str, list[float]]:
    """{component: [median, p99, p99.9, max] of its fmi2DoStep in us} over 50 s at 1 ms."""
    cmd = [str(ssprun_master.binary("release")), "run", str(ssprun_master.SSP), "--realtime", "1e9",
           "--set", f"controller.discretization={disc}", "--quiet"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = re.findall(r"^(\w+) fmi2DoStep\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)$", out, re.M)
    return {name: [float(x) for x in values] for name, *values in rows}


def latency_table() -> str:
    lines = ["fmi2DoStep latency over 50 s at 1 ms (us; ssprun --realtime statistics):", "",
             "| controller discretization | FMU | median | p99 | p99.9 | max |", "|---|---|---|---|---|---|"]
    for disc in cosim.DISCRETIZATIONS:
        for name, (med, p99, p999, mx) in do_step_latency(disc).items():
            lines.append(f"| {disc} | {name} | {med:.2f} | {p99:.2f} | {p999:.2f} | {mx:.1f} |")
    return "\n".join(lines) + "\n"


WORST_CASE_DIR = cosim.ROOT / "target" / "worst-case"


def worst_case_table() -> str:
    """Records each discretization's scenario (the controller's 21 inputs and u) with ssprun,
    then runs the replaying bench on them."""
    WORST_CASE_DIR.mkdir(parents=True, exist_ok=True)
    bench = ["cargo", "bench", "-q", "-p", "fmu-controller", "--bench", "controller_worst_case"]
    signals = subprocess.run(bench + ["--", "--signals"], check=True, capture_output=True, text=True,
                             cwd=cosim.ROOT).stdout.strip()
    for disc in cosim.DISCRETIZATIONS:
        subprocess.run([str(ssprun_master.binary("release")), "run", str(ssprun_master.SSP), "--quiet",
                        "--set", f"controller.discretization={disc}", "--signals", signals,
                        "--output", str(WORST_CASE_DIR / f"{disc}.csv")], check=True)
    out = subprocess.run(bench, check=True, capture_output=True, text=True, cwd=cosim.ROOT,
                         env={**os.environ, "WORST_CASE_DIR": str(WORST_CASE_DIR)}).stdout
    kept = [line for line in out.splitlines() if line.startswith(("|", "bound"))]
    return ("The controller's fmi2GetReal(u) + fmi2DoStep over 50 s at 1 ms, 5 runs each "
            "(`cargo bench -p fmu-controller --bench controller_worst_case`):\n\n"
            + "\n".join(kept[1:]) + "\n\n" + kept[0] + "\n")


def table(step: float, rows: list[tuple[str, float, float]]) -> str:
    steps = int(round(STOP / step))
    base = rows[0][2]
    lines = [f"50 s at {step * 1e3:g} ms ({steps} coupled steps):", "",
             "| master | loading (s) | stepping (s) | per coupled step (us) | stepping / ssprun's |",
             "|---|---|---|---|---|"]
    for i, (name, loading, stepping) in enumerate(rows):
        ratio = "1" if i == 0 else f"{stepping / base:.3g}x"
        lines.append(f"| {name} | {loading:.3f} | {stepping:.3f} | {stepping / steps * 1e6:.2f} | {ratio} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3, help="runs per master and step (minimum kept)")
    ap.add_argument("--fine", action="store_true", help="also the 0.1 ms step")
    ap.add_argument("--no-worst-case", action="store_true", help="skip the controller's worst-case table")
    ap.add_argument("--out", type=pathlib.Path, default=cosim.ROOT / "out" / "benchmarks.md")
    args = ap.parse_args()
    if not ssprun_master.SSP.exists():
        sys.exit(f"{ssprun_master.SSP} is missing: run `cargo xtask dist` first")
    text = ""
    for step in [1e-3] + ([1e-4] if args.fine else []):
        print(f"step {step * 1e3:g} ms:", file=sys.stderr, flush=True)
        text += table(step, measure(step, args.repeat)) + "\n"
    text += latency_table()
    if not args.no_worst_case:
        text += "\n" + worst_case_table()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(text, end="")
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
