"""Shared fixtures: every generic test runs once per packaged FMU of this repository in target/fmu.

The FMUs are globbed at collection time, so a new FMU (the plant, the controller) is tested
as soon as `cargo xtask dist` writes it, with no change here. Only FMUs whose model description
is committed in modelDescription/ count: a plant of someone else's dropped into target/fmu is
checked by the plant conformance suite (scripts/check-plant.sh), not by our implementation tests. Building them is not this
suite's job: with no FMU at all, the tests fail and say what to run (a silent skip would
let CI pass with nothing tested).

FMU_DIR selects another folder of packaged FMUs, e.g. the debug build (overflow checks on)
that `cargo xtask dist --debug` writes: `FMU_DIR=target/fmu-debug pytest tests/python/...`
(a relative path is taken from the repository root).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from fmi2_ctypes import Model  # noqa: E402
from fmi2_runner import FmuUnderTest  # noqa: E402

ROOT = HERE.parent.parent
FMU_DIR = ROOT / os.environ["FMU_DIR"] if os.environ.get("FMU_DIR") else ROOT / "target" / "fmu"
FMU_PATHS = sorted(p for p in FMU_DIR.glob("*.fmu") if (ROOT / "modelDescription" / f"{p.stem}.xml").is_file())
DIST_COMMAND = "cargo xtask dist --debug" if FMU_DIR.name == "fmu-debug" else "cargo xtask dist"
NO_FMU = f"no FMU found in {FMU_DIR}: run `{DIST_COMMAND}` in {ROOT} first"


def pytest_report_header(config):
    return f"FMUs under test: {FMU_DIR} ({len(FMU_PATHS)} found)"


def pytest_generate_tests(metafunc):
    # Parametrize `fmu_path` (and so the `fmu` fixture built on it) over every FMU found.
    if "fmu_path" in metafunc.fixturenames:
        if FMU_PATHS:
            metafunc.parametrize("fmu_path", FMU_PATHS, ids=[p.stem for p in FMU_PATHS], scope="session")
        else:
            metafunc.parametrize("fmu_path", [None], ids=["no-FMU-found"], scope="session")


@pytest.fixture(scope="session")
def fmu(fmu_path, tmp_path_factory) -> FmuUnderTest:
    """The FMU extracted once per session into a directory whose name has a space (so the
    resource URI that FMPy-style masters pass carries a %20 escape)."""
    if fmu_path is None:
        pytest.fail(NO_FMU, pytrace=False)
    return extract(fmu_path, tmp_path_factory)


def extract(fmu_path: Path, tmp_path_factory) -> FmuUnderTest:
    import fmpy

    base = tmp_path_factory.mktemp(f"{fmu_path.stem} unzipped")
    d = base / "fmu dir"
    fmpy.extract(str(fmu_path), str(d))
    (d / "resources").mkdir(exist_ok=True)  # a URI to an existing folder, as masters pass
    tmp = base / "scratch"
    tmp.mkdir()
    return FmuUnderTest(path=fmu_path, dir=d, tmp=tmp, model=Model.read(d))


@pytest.fixture(scope="session")
def reference_fmu(tmp_path_factory) -> FmuUnderTest:
    """AttitudeReference, for its model-specific tests."""
    p = FMU_DIR / "AttitudeReference.fmu"
    if not p.exists():
        pytest.fail(f"{p} not found: run `{DIST_COMMAND}` in {ROOT} first", pytrace=False)
    return extract(p, tmp_path_factory)


@pytest.fixture(scope="session")
def all_fmus(tmp_path_factory) -> dict[str, FmuUnderTest]:
    """Every packaged FMU, extracted once, by model name: for tests that load several FMUs in
    one process (foreign handles, closed loops)."""
    if not FMU_PATHS:
        pytest.fail(NO_FMU, pytrace=False)
    return {p.stem: extract(p, tmp_path_factory) for p in FMU_PATHS}
