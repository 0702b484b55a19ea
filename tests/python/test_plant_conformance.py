"""The plant contract (docs/plant-contract.md): the conformance suite passes on our plant and on
an independently written one, catches every kind of defect, and the swap tools put any plant in
the loop with clear errors.

The independent plant is tests/plants/python_plant (Python, PythonFMU), built into a temporary
folder. Defects are made by mutating a model description, or the Python plant's source.
"""
from __future__ import annotations

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import FMU_DIR, ROOT

sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT / "tests" / "plants" / "python_plant"))

import build as python_plant_build  # noqa: E402
import cosim  # noqa: E402
import swap_plant  # noqa: E402

OUR_PLANT = FMU_DIR / "QuadrotorAttitudePlant.fmu"
CHECK = [sys.executable, str(ROOT / "scripts" / "check_plant.py")]
PLANT_SOURCE = ROOT / "tests" / "plants" / "python_plant" / "QuadrotorPythonPlant.py"


def check(fmu: Path, *args: str) -> tuple[int, str]:
    r = subprocess.run(CHECK + [str(fmu), *args], capture_output=True, text=True, timeout=600)
    return r.returncode, r.stdout + r.stderr


def failures(out: str) -> list[str]:
    return [line for line in out.splitlines() if line.startswith("FAIL")]


@pytest.fixture(scope="module")
def python_plant(tmp_path_factory) -> Path:
    return python_plant_build.build(tmp_path_factory.mktemp("python plant"))


def build_variant(tmp_path: Path, old: str, new: str) -> Path:
    """The Python plant with one line of its physics changed (the model description unchanged)."""
    src = PLANT_SOURCE.read_text()
    assert src.count(old) == 1, old
    variant = tmp_path / PLANT_SOURCE.name
    variant.write_text(src.replace(old, new))
    return python_plant_build.build(tmp_path / "fmu", variant)


def mutate(fmu: Path, out: Path, edit) -> Path:
    """``fmu`` with its modelDescription.xml passed through ``edit`` (the binary unchanged)."""
    with zipfile.ZipFile(fmu) as z:
        entries = {n: z.read(n) for n in z.namelist()}
    xml = entries["modelDescription.xml"].decode()
    changed = edit(xml)
    assert changed != xml, "the mutation changed nothing"
    entries["modelDescription.xml"] = changed.encode()
    with zipfile.ZipFile(out, "w") as z:
        for n, data in entries.items():
            z.writestr(n, data)
    return out


def _index(xml: str, name: str) -> int:
    names = re.findall(r'<ScalarVariable name="([^"]+)"', xml)
    return names.index(name) + 1


# ---- the suite passes on conforming plants ---------------------------------------------------


def test_our_plant_conforms():
    rc, out = check(OUR_PLANT)
    assert rc == 0 and not failures(out), out
    # One line per requirement, the closed loop among them, with its figures.
    assert "PASS  the paper's scenario with our controller" in out
    assert len(re.findall(r"^PASS ", out, re.M)) >= 60, out


def test_the_rotor_level_plant_conforms_unchanged():
    rc, out = check(FMU_DIR / "QuadrotorRotorPlant.fmu")
    assert rc == 0 and not failures(out), out
    # Extra inputs (its collective thrust) and truth outputs that depend on them are allowed.
    assert "PASS  extra inputs have start values" in out


def test_an_independently_written_plant_conforms(python_plant):
    rc, out = check(python_plant)
    assert rc == 0 and not failures(out), out
    # It has no truth outputs and claims no FMU state: optional requirements, reported as such.
    assert "SKIP  FMU state round trip" in out
    rms = [float(x) for x in re.search(r"roll ([\d.e-]+), pitch ([\d.e-]+), yaw ([\d.e-]+)", out).groups()]
    # Its own inertia (5 % above the paper's, which our controller assumes) moves the figures a
    # little, and they stay far under the paper's Table 2 (0.0024, 0.0010, 0.0015).
    assert 1.0e-4 < rms[0] < 2.4e-4 and 2.0e-5 < rms[1] < 1.0e-4 and 2.0e-5 < rms[2] < 1.5e-4, rms


# ---- the suite catches each defect -------------------------------------------------------------

MUTATIONS = {
    "a missing output": (lambda x: x.replace('name="tau_x"', 'name="tau_x_delivered"'),
                         "FAIL  output tau_x [N.m]: missing"),
    "a wrong unit": (lambda x: re.sub(r'(name="omega_x".*?<Real unit=)"rad/s"', r'\1"deg/s"', x, count=1, flags=re.S),
                     "FAIL  output omega_x [rad/s]: unit is 'deg/s', not 'rad/s'"),
    "a declared feedthrough": (lambda x: x.replace(f'<Unknown index="{_index(x, "phi")}" dependencies=""',
                                                   f'<Unknown index="{_index(x, "phi")}" dependencies="1"', 1),
                               "FAIL  output phi [rad]: declares a direct dependency on u_x (a measured output must not feed through)"),
    "no dependencies attribute": (lambda x: x.replace(f'<Unknown index="{_index(x, "psi")}" dependencies=""',
                                                      f'<Unknown index="{_index(x, "psi")}"', 1),
                                  "FAIL  output psi [rad]: no dependencies attribute"),
    "a wrong causality": (lambda x: re.sub(r'(name="theta" [^>]*causality=)"output"', r'\1"local"', x, count=1),
                          "FAIL  output theta [rad]: causality is 'local', not 'output'"),
    "an input that starts non-zero": (lambda x: re.sub(r'(name="d_tau_y".*?start=)"0.0"', r'\1"0.5"', x, count=1, flags=re.S),
                                      "FAIL  input d_tau_y [N.m]: start is 0.5, not 0"),
}


@pytest.mark.parametrize("defect", list(MUTATIONS))
def test_a_mutated_model_description_is_caught(defect, tmp_path):
    edit, finding = MUTATIONS[defect]
    fmu = mutate(OUR_PLANT, tmp_path / "QuadrotorAttitudePlant.fmu", edit)
    rc, out = check(fmu, "--only", "model-description")
    assert rc == 1, out
    assert finding in out, out
    assert 'docs/plant-contract.md, "' in out  # every finding says where the requirement is


PHYSICS_DEFECTS = {
    # The actuator's state is integrated, but tau_* reports the command: not the delivered torque.
    "tau reports the command": (
        "getter=lambda i=i: self.state[i]))",
        "getter=lambda i=i: self.state[i] if i < 6 else (self.u_x, self.u_y, self.u_z)[i - 6]))",
        "FAIL  constant torque about y"),
    # XYZ instead of ZYX: theta' = cos(phi) wy + sin(phi) wz.
    "angles of another convention": (
        "c * wy - sn * wz,", "c * wy + sn * wz,", "FAIL  angles are ZYX Euler angles"),
    # Integrating through the singularity instead of refusing the step.
    "gimbal lock integrated through": (
        "if abs(math.cos(s[1])) < 1e-2 or not all(math.isfinite(v) for v in s):", "if False:",
        "FAIL  gimbal lock"),
}


@pytest.mark.parametrize("defect", list(PHYSICS_DEFECTS))
def test_wrong_physics_is_caught(defect, tmp_path):
    old, new, finding = PHYSICS_DEFECTS[defect]
    rc, out = check(build_variant(tmp_path, old, new), "--only", "physics")
    assert rc == 1, out
    assert any(line.startswith(finding) for line in failures(out)), out


def test_a_plant_without_the_required_variables_stops_before_the_dynamic_stages(tmp_path):
    fmu = mutate(OUR_PLANT, tmp_path / "QuadrotorAttitudePlant.fmu",
                 lambda x: x.replace('name="omega_y"', 'name="q"'))
    rc, out = check(fmu, "--only", "physics")
    assert rc == 1
    assert "lacks omega_y, which the plant contract requires" in out, out


# ---- swapping the plant in ---------------------------------------------------------------------


def _params(ssp: Path, component: str) -> dict[str, str]:
    with zipfile.ZipFile(ssp) as z:
        xml = z.read(f"resources/{component}.ssv").decode()
    return dict(re.findall(r'<ssv:Parameter name="([^"]+)">\s*<ssv:\w+ value="([^"]+)"', xml))


def test_swap_binds_the_scenario_and_keeps_the_plants_own_defaults(python_plant, tmp_path):
    out = tmp_path / "PythonLoop.ssp"
    report = swap_plant.swap(python_plant, out, [])
    assert _params(out, "plant") == {"d_tau_x": "0.05", "d_tau_y": "-0.05", "d_tau_z": "0.05"}
    with zipfile.ZipFile(out) as z:
        names = z.namelist()
        ssd = z.read("SystemStructure.ssd").decode()
    assert "resources/QuadrotorPythonPlant.fmu" in names and "resources/QuadrotorAttitudePlant.fmu" not in names
    assert 'source="resources/QuadrotorPythonPlant.fmu"' in ssd
    assert ssd.count("<ssd:Connection ") == 24
    assert any("binds: d_tau_x = 0.05" in line for line in report)
    # Deterministic: the same inputs give the same archive.
    again = tmp_path / "again.ssp"
    swap_plant.swap(python_plant, again, [])
    assert again.read_bytes() == out.read_bytes()


def test_swap_reports_what_it_leaves_out_and_applies_ssv_files(python_plant, tmp_path):
    ssv = tmp_path / "inertia.ssv"
    ssv.write_text('<?xml version="1.0" encoding="UTF-8"?>\n'
                   '<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
                   'version="1.0" name="inertia"><ssv:Parameters>'
                   '<ssv:Parameter name="J_x"><ssv:Real value="0.11"/></ssv:Parameter>'
                   '<ssv:Parameter name="delay_capacity"><ssv:Integer value="50001"/></ssv:Parameter>'
                   '<ssv:Parameter name="controller.J_x"><ssv:Real value="0.11"/></ssv:Parameter>'
                   '</ssv:Parameters></ssv:ParameterSet>\n')
    ours = tmp_path / "OursWithInertia.ssp"
    swap_plant.swap(OUR_PLANT, ours, [ssv])
    assert _params(ours, "plant")["J_x"] == "0.11" and _params(ours, "plant")["delay_capacity"] == "50001"
    assert _params(ours, "controller")["J_x"] == "0.11"
    # Swapping the Python plant into that file: our plant's extra bindings are left out, said so.
    report = swap_plant.swap(python_plant, tmp_path / "Python.ssp", [], base=ours)
    assert any("left out of the plant's set: J_x, delay_capacity" in line for line in report), report
    # A binding the plant lacks is an error that names both, and nothing is written.
    with pytest.raises(swap_plant.SwapError, match=r"binds plant.delay_capacity, but QuadrotorPythonPlant has no variable 'delay_capacity'"):
        swap_plant.swap(python_plant, tmp_path / "Bad.ssp", [ssv])
    assert not (tmp_path / "Bad.ssp").exists()


def test_swap_refuses_a_plant_without_the_contract(tmp_path):
    fmu = mutate(OUR_PLANT, tmp_path / "Broken.fmu", lambda x: x.replace('name="tau_z"', 'name="torque_z"'))
    with pytest.raises(swap_plant.SwapError, match=r"lacks tau_z, which the plant contract requires "
                                                   r'\(docs/plant-contract.md, "Measured outputs"\)'):
        swap_plant.swap(fmu, tmp_path / "out.ssp", [])


def test_the_swap_command_needs_no_virtual_environment(python_plant, tmp_path):
    r = subprocess.run(["/usr/bin/env", "-i", "PATH=/usr/bin:/bin", "bash", str(ROOT / "scripts" / "swap-plant.sh"),
                        str(python_plant), str(tmp_path / "x.ssp")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "wrote" in r.stdout


def test_cosim_names_a_missing_variable_and_its_contract_section(tmp_path):
    fmu = mutate(OUR_PLANT, tmp_path / "Broken.fmu", lambda x: x.replace('name="omega_x"', 'name="p"'))
    with pytest.raises(SystemExit, match=r"Broken.fmu \(QuadrotorAttitudePlant\) lacks omega_x, which the plant "
                                         r'contract requires \(docs/plant-contract.md, "Measured outputs"\)'):
        cosim.run_closed_loop(stop=0.01, plant_fmu=fmu)


def test_cosim_refuses_a_binding_the_plant_lacks_before_the_run(python_plant):
    with pytest.raises(SystemExit, match=r"plant \(.*QuadrotorPythonPlant.fmu\) has no variable 'max_step'"):
        cosim.run_closed_loop(stop=0.01, plant_fmu=python_plant, plant={"max_step": 1e-3})


def test_cosim_runs_without_truth_outputs_and_reads_the_bindings_back(python_plant):
    r = cosim.run_closed_loop(stop=1.0, plant_fmu=python_plant, plant={"J_y": 0.09})
    assert r.diverged_at is None
    assert set(r.meta["missing_truth"]) == set(cosim.TRUTH) and np.all(np.isnan(r.truth))
    assert r.meta["read_back"] == {"plant.d_tau_x": 0.05, "plant.d_tau_y": -0.05, "plant.d_tau_z": 0.05,
                                   "plant.J_y": 0.09}


def test_the_ssp_masters_refuse_a_binding_the_fmu_lacks(tmp_path):
    import run_ssp_fmpy

    bad = tmp_path / "Bad.ssp"
    with zipfile.ZipFile(FMU_DIR / "QuadrotorAttitudeLoop.ssp") as z, zipfile.ZipFile(bad, "w") as out:
        for n in z.namelist():
            data = z.read(n)
            if n == "resources/controller.ssv":
                data = data.replace(b'name="J_y"', b'name="J_yy"')
            out.writestr(n, data)
    with pytest.raises(SystemExit, match=r"controller.J_yy is bound, but HosmdoAttitudeController \(component "
                                         r"controller\) has no variable 'J_yy'"):
        run_ssp_fmpy.check_bindings(bad)


def test_libcosim_runs_the_independent_plant_within_table_2(python_plant, tmp_path):
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_ssp_libcosim.py"), "--plant", str(python_plant)],
                       capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "resources/QuadrotorPythonPlant.fmu" not in r.stderr
    rms = [float(m) for m in re.findall(r"^  (?:roll|pitch|yaw)\s+([\d.e+-]+)", r.stdout, re.M)]
    assert len(rms) == 3 and all(v <= p for v, p in zip(rms, [0.0024, 0.0010, 0.0015])), r.stdout
    assert "read back after initialization: plant.d_tau_y = -0.05" in r.stdout


def test_fmpy_runs_the_independent_plant(python_plant, tmp_path):
    import run_ssp_fmpy

    ssp = run_ssp_fmpy.with_plant(FMU_DIR / "QuadrotorAttitudeLoop.ssp", python_plant, [], tmp_path)
    traj = run_ssp_fmpy.run(ssp, 1e-3, 10.0)
    e = np.abs(traj.error_deg()[traj.time >= 5.0])
    # Tracking after the first manoeuvres: the paper's own error bound at steady state is 0.01 deg.
    assert np.all(np.isfinite(e)) and e.max() < 0.01, e.max(axis=0)


def test_the_cosim_command_takes_a_plant(python_plant, capsys):
    assert cosim.main(["--plant", str(python_plant), "--stop", "0.5"]) == 0
    out = capsys.readouterr().out
    assert f"plant: {python_plant}" in out
    assert "bound after initialization: plant.d_tau_x = 0.05, plant.d_tau_y = -0.05, plant.d_tau_z = 0.05" in out
    assert "the plant has no truth outputs" in out


def test_the_main_jobs_native_master_runs_a_swapped_plant_as_cosim_does(python_plant):
    # The main job (paper_scenario.py --plant) runs through ssprun; a PythonFMU plant needs the
    # interpreter preloaded there, which ssprun_master does. Same trajectory as cosim.py's loop.
    import ssprun_master

    ours = ssprun_master.run_closed_loop(stop=2.0, plant_fmu=python_plant)
    theirs = cosim.run_closed_loop(stop=2.0, plant_fmu=python_plant)
    assert ours.diverged_at is None and theirs.diverged_at is None
    assert np.array_equal(ours.measured, theirs.measured) and np.array_equal(ours.command, theirs.command)
    assert np.all(np.isnan(ours.truth)) and set(ours.meta["missing_truth"]) == set(cosim.TRUTH)


def test_the_rotor_plant_in_the_papers_loop_gives_the_figures_the_readme_states():
    import ssprun_master

    rotor = FMU_DIR / "QuadrotorRotorPlant.fmu"
    proposed = ssprun_master.run_closed_loop(plant_fmu=rotor, tracking_only=True).rms_deg()
    reduced = ssprun_master.run_closed_loop(plant_fmu=rotor, tracking_only=True,
                                            controller={"mode": cosim.MODES["reduced"]}).rms_deg()
    assert np.allclose(proposed, [1.40e-4, 3.96e-5, 4.92e-5], rtol=0.02), proposed
    # The reduced controller's comparison holds: it is far worse, as on the first-order plant.
    assert np.all(reduced > 50 * proposed), reduced / proposed
