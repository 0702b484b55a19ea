"""A minimal C master (tests/c/minimal_master.c), as a user's own tool would be: it dlopens the
three FMU binaries, couples them Gauss-Seidel, and makes the calls a careless or hostile master
makes. Compiled warning-free with the system C compiler; the hostile calls and a short closed
loop also run under valgrind, which reports any read of freed or foreign memory.

* The C loop reproduces scripts/cosim.py's Gauss-Seidel trajectory bit for bit (50 s, 1 ms):
  the FMUs compute the same whoever calls them.
* Every hostile call is answered as the README says (fmi2Error with a message, nothing crashes),
  and valgrind finds no invalid access and no leak.
"""
from __future__ import annotations

import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
from fmpy import extract, read_model_description

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import cosim  # noqa: E402

SOURCE = ROOT / "tests" / "c" / "minimal_master.c"
FMUS = {"reference": "AttitudeReference", "controller": "HosmdoAttitudeController",
        "plant": "QuadrotorAttitudePlant"}


@pytest.fixture(scope="module")
def fmu_dir() -> pathlib.Path:
    return cosim.FMU_DIR


@pytest.fixture(scope="module")
def master(tmp_path_factory) -> pathlib.Path:
    exe = tmp_path_factory.mktemp("c-master") / "minimal_master"
    flags = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-g"]
    r = subprocess.run(["gcc", *flags, str(SOURCE), "-o", str(exe), "-ldl", "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, f"gcc failed:\n{r.stderr}"
    return exe


def write_config(fmu_dir: pathlib.Path, tmp: pathlib.Path, steps: int, step: float) -> pathlib.Path:
    lines, vr = [], {}
    for role, name in FMUS.items():
        path = fmu_dir / f"{name}.fmu"
        md = read_model_description(str(path))
        unzip = pathlib.Path(extract(str(path), str(tmp / name)))
        so = unzip / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
        lines.append(f"fmu {role} {so} {md.guid}")
        vr[role] = {v.name: v.valueReference for v in md.modelVariables}
    lists = {
        "ref_out": ("reference", cosim.REF_SIGNALS),
        "ctl_in": ("controller", cosim.MEASURED + cosim.REF_SIGNALS),
        "ctl_u": ("controller", cosim.COMMANDS),
        "plant_meas": ("plant", cosim.MEASURED),
        "plant_u": ("plant", cosim.COMMANDS),
        "plant_dtau": ("plant", list(cosim.PAPER_DISTURBANCE)),
    }
    for key, (role, names) in lists.items():
        lines.append(f"vrs {key} {len(names)} " + " ".join(str(vr[role][n]) for n in names))
    lines.append(f"run {steps} {step!r} {steps * step!r}")
    cfg = tmp / f"config-{steps}.txt"
    cfg.write_text("\n".join(lines) + "\n")
    return cfg


def valgrind(*args: str) -> list[str]:
    exe = shutil.which("valgrind")
    assert exe, "valgrind is not installed (scripts/setup.sh installs it)"
    return [exe, "--quiet", "--error-exitcode=99", "--leak-check=full",
            "--errors-for-leak-kinds=definite", "--show-leak-kinds=definite", *args]


def test_c_loop_reproduces_cosim_gauss_seidel_bit_for_bit(master, fmu_dir, tmp_path, record_property):
    cfg = write_config(fmu_dir, tmp_path, 50_000, 1e-3)
    out = tmp_path / "loop.bin"
    r = subprocess.run([str(master), "loop", str(cfg), str(out)], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    rows = np.fromfile(out, dtype=np.float64).reshape(-1, 6)
    res = cosim.run_closed_loop(step=1e-3, stop=50.0)
    assert rows.shape == (50_001, 6)
    ref_same = np.array_equal(rows[:, 0:3], res.ref[:, 0:3])
    plant_same = np.array_equal(rows[:, 3:6], res.measured[:, 0:3])
    e = np.rad2deg(rows[:, 0:3] - rows[:, 3:6])[40_000:]
    rms = np.sqrt(np.mean(e**2, axis=0))
    record_property("c_master_rms_deg", rms.tolist())
    assert ref_same and plant_same, (
        f"the C loop differs from cosim.py: max |diff| "
        f"{np.max(np.abs(rows[:, 3:6] - res.measured[:, 0:3])):.3g} rad")
    assert np.all(rms < np.array([0.0024, 0.0010, 0.0015]) / 10), rms


def test_hostile_calls_are_answered_and_valgrind_finds_nothing(master, fmu_dir, tmp_path):
    cfg = write_config(fmu_dir, tmp_path, 2000, 1e-3)
    r = subprocess.run([str(master), "hostile", str(cfg)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "0 findings" in r.stdout, r.stdout + r.stderr
    r = subprocess.run(valgrind(str(master), "hostile", str(cfg)), capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, f"valgrind (exit {r.returncode}):\n{r.stdout}\n{r.stderr[-4000:]}"


def heap_allocations(valgrind_stderr: str) -> int:
    m = re.search(r"total heap usage: ([\d,]+) allocs", valgrind_stderr)
    assert m, f"no heap summary in valgrind's output:\n{valgrind_stderr[-2000:]}"
    return int(m.group(1).replace(",", ""))


def test_the_closed_loop_allocates_nothing_per_step(master, fmu_dir, tmp_path, record_property):
    """fmi2GetReal, fmi2SetReal and fmi2DoStep of the three shipped binaries, counted by
    valgrind: a run of 1500 steps makes exactly as many heap allocations as one of 500."""
    counts = []
    for steps in (500, 1500):
        cfg = write_config(fmu_dir, tmp_path, steps, 1e-3)
        cmd = [a for a in valgrind(str(master), "loop", str(cfg), str(tmp_path / "a.bin"))
               if a != "--quiet"]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr[-4000:]
        counts.append(heap_allocations(r.stderr))
    record_property("heap_allocations_500_1500_steps", counts)
    assert counts[0] == counts[1], f"{counts[1] - counts[0]} allocations in 1000 more steps"


def test_a_short_loop_under_valgrind(master, fmu_dir, tmp_path):
    cfg = write_config(fmu_dir, tmp_path, 2000, 1e-3)
    r = subprocess.run(valgrind(str(master), "loop", str(cfg), str(tmp_path / "short.bin")),
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"valgrind (exit {r.returncode}):\n{r.stderr[-4000:]}"
