"""The random call-sequence fuzzer (fuzz_fmi.py) as a test: per FMU, a time-boxed campaign of
seeded sequences, each in its own forked process. Any crash, hang or broken invariant fails
the test with the seed, the command that replays it and the calls that led there.

Budget: FUZZ_SECONDS over all FMUs (default 120 s, a third per FMU); FUZZ_SEED is the first
seed (default 0), so a run is reproducible sequence by sequence; FUZZ_WILD=0 leaves out
pointers to unmapped, freed or forged memory.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from conftest import FMU_PATHS
from fuzz_fmi import HERE, SEQUENCE_TIMEOUT_S, format_failure

BUDGET_S = float(os.environ.get("FUZZ_SECONDS", "120"))
FIRST_SEED = int(os.environ.get("FUZZ_SEED", "0"))
MIN_SEQUENCES = 3  # a campaign that ran fewer tested nothing worth the name


def test_random_call_sequences_neither_crash_nor_hang_nor_break_invariants(fmu, all_fmus, record_property):
    seconds = BUDGET_S / max(len(FMU_PATHS), 1)
    others = [str(f.dir) for name, f in all_fmus.items() if name != fmu.name]
    req = {"primary": str(fmu.dir), "others": others, "seconds": seconds, "first_seed": FIRST_SEED}
    # The zygote finishes the sequence it started when the budget ends; each sequence is killed
    # after SEQUENCE_TIMEOUT_S, and at most a few fail, so this bound is only for a stuck zygote.
    limit = seconds + 8 * SEQUENCE_TIMEOUT_S + 60
    try:
        proc = subprocess.run(
            [sys.executable, str(HERE / "fuzz_fmi.py"), "--serve"],
            input=json.dumps(req), capture_output=True, text=True, timeout=limit, cwd=str(HERE),
        )  # fmt: skip
    except subprocess.TimeoutExpired:
        pytest.fail(f"{fmu.name}: the fuzzer's zygote did not finish within {limit:.0f} s", pytrace=False)
    lines = [x for x in proc.stdout.splitlines() if x.startswith("@@REPORT ")]
    assert proc.returncode == 0 and lines, (
        f"{fmu.name}: the fuzzer's zygote failed (exit status {proc.returncode}):\n{proc.stderr[-3000:]}"
    )
    rep = json.loads(lines[-1][len("@@REPORT "):])
    rate = f"{rep['sequences']} sequences, {rep['calls']} calls in {rep['seconds']:.1f} s"
    record_property("fuzz", rate)
    print(f"\n{fmu.name}: {rate}")
    failures = rep["failures"]
    if failures:
        shown = "\n\n".join(format_failure(str(fmu.path), f) for f in failures[:3])
        kinds = ", ".join(f"seed {f['seed']}: {f['kind']}" for f in failures)
        pytest.fail(
            f"{fmu.name}: {len(failures)} of {rep['sequences']} random call sequences failed ({kinds}); "
            f"{rate}.\n\n{shown}",
            pytrace=False,
        )
    assert rep["sequences"] >= MIN_SEQUENCES, f"{fmu.name}: only {rate}: the budget of {seconds:.0f} s tested nothing"
