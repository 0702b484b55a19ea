"""Runs ctypes scenarios against an FMU binary in child processes.

A bad call that crashes the FMU (segfault, abort, a Rust panic escaping `extern "C"`) must be
one failed test, not a dead test session. So every scenario runs in a child Python process.
To keep the suite fast, the scenarios of one test module run in one child, one after another;
the child announces each scenario before running it, so when the child dies the parent knows
which scenario killed it, records that one as crashed and starts a new child for the rest.
Crash isolation therefore stays per scenario, at the cost of one process per module.

A scenario is a plain function `f(ctx, **args) -> dict` decorated with `@scenario` in a test
module. It only *does* things and reports what it observed (statuses, values, log records);
the test function in the parent asserts on that report.

Child usage (internal): python fmi2_runner.py  < JSON {"fmu_dir", "module", "cases", "tmp"}
"""

from __future__ import annotations

import importlib
import json
import os
import subprocess
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

HERE = Path(__file__).resolve().parent
START, RESULT = "@@FMI2-START ", "@@FMI2-RESULT "

# module name -> {scenario name: function}, in definition order
SCENARIOS: dict[str, dict[str, Callable]] = {}
FRESH: set[tuple[str, str]] = set()


def scenario(fn=None, *, fresh: bool = False):
    """Registers a scenario. `fresh=True`: never batched, always its own new process (for
    scenarios that need a process that has never seen this FMU, or that take arguments)."""

    def register(f):
        SCENARIOS.setdefault(f.__module__, {})[f.__name__] = f
        if fresh:
            FRESH.add((f.__module__, f.__name__))
        return f

    return register(fn) if fn is not None else register


# --- child side -----------------------------------------------------------------------------------


class Ctx:
    """What a scenario gets: the loaded binary, its model, a scratch directory, and
    instances that are freed when the scenario ends."""

    def __init__(self, binary, tmp: str):
        self.binary = binary
        self.model = binary.model
        self.tmp = Path(tmp)
        self._instances = []

    def instance(self, name: str = "inst", logging_on: bool = False, **kw):
        inst = self.binary.instance(name, logging_on=logging_on, **kw)
        self._instances.append(inst)
        return inst

    def close(self):
        for inst in self._instances:
            inst.free()
        self._instances.clear()


def _child_main() -> int:
    req = json.load(sys.stdin)
    sys.path.insert(0, str(HERE))
    from fmi2_ctypes import Fmi2Binary  # after sys.path: the child may start anywhere

    binary = Fmi2Binary(req["fmu_dir"])
    mod = importlib.import_module(req["module"])
    table = SCENARIOS[req["module"]]
    out = sys.stdout
    for name, args in req["cases"]:
        out.write(START + name + "\n")
        out.flush()
        ctx = Ctx(binary, req["tmp"])
        try:
            result = {"result": table[name](ctx, **args)}
        except Exception:
            result = {"exception": traceback.format_exc()}
        finally:
            ctx.close()
        out.write(RESULT + json.dumps({"case": name, **result}) + "\n")
        out.flush()
    del mod
    return 0


# --- parent side ----------------------------------------------------------------------------------


@dataclass
class FmuUnderTest:
    path: Path  # the .fmu
    dir: Path  # where it was extracted (has a space in its name)
    tmp: Path  # scratch space for scenarios
    model: object  # fmi2_ctypes.Model

    @property
    def name(self) -> str:
        return self.path.stem


_cache: dict[tuple[str, str], dict[str, dict]] = {}

BATCH_TIMEOUT_S = 180.0


def _spawn(fmu: FmuUnderTest, module: str, cases: list[tuple[str, dict]]) -> dict[str, dict]:
    """Runs cases in children until each has a result; a child that dies marks the case it
    was running as crashed and a new child takes the remaining ones."""
    results: dict[str, dict] = {}
    pending = list(cases)
    env = dict(os.environ)
    env["PYTHONPATH"] = str(HERE) + os.pathsep + env.get("PYTHONPATH", "")
    env.setdefault("RUST_BACKTRACE", "1")
    while pending:
        req = {"fmu_dir": str(fmu.dir), "module": module, "cases": pending, "tmp": str(fmu.tmp)}
        try:
            proc = subprocess.run(
                [sys.executable, "-c", "import fmi2_runner, sys; sys.exit(fmi2_runner._child_main())"],
                input=json.dumps(req),
                capture_output=True,
                text=True,
                cwd=str(HERE),
                env=env,
                timeout=BATCH_TIMEOUT_S,
            )
            stdout, stderr, rc = proc.stdout, proc.stderr, proc.returncode
        except subprocess.TimeoutExpired as e:
            stdout = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
            stderr = e.stderr.decode() if isinstance(e.stderr, bytes) else (e.stderr or "")
            rc = f"timeout after {BATCH_TIMEOUT_S} s"
        running = None
        for line in stdout.splitlines():
            if line.startswith(START):
                running = line[len(START):]
            elif line.startswith(RESULT):
                r = json.loads(line[len(RESULT):])
                results[r["case"]] = r
                running = None
        done = set(results)
        if running is not None and running not in done:
            results[running] = {
                "case": running,
                "crash": f"the child process died while running it (exit status {rc}); "
                f"stderr tail:\n{stderr[-3000:]}",
            }
        before = len(pending)
        pending = [(n, a) for n, a in pending if n not in results]
        if pending and len(pending) == before:
            # The child died before starting any case (import error, bad FMU dir...).
            for n, _ in pending:
                results[n] = {"case": n, "crash": f"the child never ran it (exit status {rc}):\n{stderr[-3000:]}"}
            pending = []
    return results


def run_case(fmu: FmuUnderTest, fn: Callable, **args) -> dict:
    """The report of scenario `fn` on this FMU; fails the calling test if the scenario
    crashed its process or raised."""
    import pytest

    module, name = fn.__module__, fn.__name__
    if (module, name) in FRESH or args:
        r = _spawn(fmu, module, [(name, args)])[name]
    else:
        key = (str(fmu.dir), module)
        if key not in _cache:
            batch = [(n, {}) for n in SCENARIOS[module] if (module, n) not in FRESH]
            _cache[key] = _spawn(fmu, module, batch)
        r = _cache[key][name]
    if "crash" in r:
        pytest.fail(f"{fmu.name}: scenario {name} crashed: {r['crash']}", pytrace=False)
    if "exception" in r:
        pytest.fail(f"{fmu.name}: scenario {name} raised in the child:\n{r['exception']}", pytrace=False)
    return r["result"]


if __name__ == "__main__":
    sys.exit(_child_main())
