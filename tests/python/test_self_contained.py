"""What a user gets names nothing outside it: no developers' folder, no path of the build machine.

The repository's tracked files, every member of the packaged FMUs and SSPs (and of the FMUs
inside the SSPs) and the C library's archive are searched for the developers' shared folder
and for this checkout's and this user's cargo home's absolute paths (release builds remap the
latter: `cargo_build_to_ship` in xtask/src/main.rs).
"""

from __future__ import annotations

import io
import os
import subprocess
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
DIST_DIR = ROOT / "target" / "dist"

# Spelled in pieces so that this file does not match itself.
SHARED = ["..", "/shared"]
FORBIDDEN_TEXT = ["".join(SHARED), "shared" + "/spec", "shared" + "/notes"]


def machine_paths() -> list[str]:
    cargo_home = os.environ.get("CARGO_HOME") or str(Path.home() / ".cargo")
    return [str(ROOT) + "/", str(Path(cargo_home).resolve()) + "/"]


def findings(name: str, data: bytes, needles: list[str]) -> list[str]:
    return [f"{name}: {n!r}" for n in needles if n.encode() in data]


def archive_findings(name: str, data: bytes, needles: list[str]) -> list[str]:
    out = []
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        for member in z.namelist():
            content = z.read(member)
            where = f"{name}!{member}"
            if member.endswith((".fmu", ".zip")):
                out += archive_findings(where, content, needles)
            else:
                out += findings(where, content, needles)
    return out


def test_tracked_files_point_nowhere_outside_the_repository():
    try:
        listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        pytest.fail(f"cannot list the tracked files with git: {e}")
    needles = FORBIDDEN_TEXT + machine_paths()
    bad = []
    for rel in filter(None, listed.decode().split("\0")):
        path = ROOT / rel
        if path.is_file():
            bad += findings(rel, path.read_bytes(), needles)
    assert not bad, "tracked files name places users do not have:\n" + "\n".join(bad)


def shipped() -> list[Path]:
    files = sorted(FMU_DIR.glob("*.fmu")) + sorted(FMU_DIR.glob("*.ssp")) + sorted(DIST_DIR.glob("*.zip"))
    if not files:
        pytest.fail(f"nothing packaged in {FMU_DIR}: run `cargo xtask dist` first", pytrace=False)
    return files


@pytest.mark.parametrize("package", shipped(), ids=lambda p: p.name)
def test_a_shipped_package_names_no_folder_of_the_build_machine(package):
    bad = archive_findings(package.name, package.read_bytes(), FORBIDDEN_TEXT + machine_paths())
    assert not bad, "\n".join(bad)
