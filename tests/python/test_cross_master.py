"""The system file target/fmu/QuadrotorAttitudeLoop.ssp and the paper's scenario (1 ms, 50 s)
in every master: scripts/cosim.py (Gauss-Seidel and set-step-get), FMPy's `simulate_ssp`,
libcosim and a container FMU, all with the parameter values the file binds.

* The SSD and the three SSVs validate against the SSP 1.0 schemas FMPy ships, and hold what
  docs/masters.md ("Why the file looks like this") says the masters read.
* After initialization every master holds the .ssv values (plant.d_tau_x, controller.J_y).
* Masters with the same semantics give bit-identical trajectories: FMPy's runner is a Jacobi
  loop started from zero inputs, libcosim one started from the initial outputs; a plain loop
  written here with each start reproduces them bit for bit.
* The container FMU that fmu-manipulation-toolbox builds from the SSP (start values passed
  explicitly) validates, and runs in FMPy bit for bit as libcosim does.
* Every Jacobi master stays within 0.05 deg of the Gauss-Seidel one over the whole run, costs
  under 15 % in Table 2, and the default controller is at or below a tenth of the paper's
  Table 2 in every channel in every master.
"""
from __future__ import annotations

import re
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import cosim  # noqa: E402
import run_ssp_fmpy as fm  # noqa: E402
import run_ssp_libcosim as lc  # noqa: E402

SSP = fm.SSP
STEP = 1e-3
STOP = 50.0
COMPONENTS = {"reference": "AttitudeReference", "controller": "HosmdoAttitudeController",
              "plant": "QuadrotorAttitudePlant"}
CONTRACT = (
    [("reference", "controller", f"{a}_ref{d}") for a in fm.ANGLES for d in ("", "_d1", "_d2", "_d3")]
    + [("plant", "controller", n) for n in cosim.MEASURED]
    + [("controller", "plant", n) for n in cosim.COMMANDS]
)
GAUSS_SEIDEL = "cosim.py gauss-seidel"
CONTAINER = "container FMU"
JACOBI = ["cosim.py set-step-get", "FMPy simulate_ssp", "libcosim", CONTAINER]


@pytest.fixture(scope="module")
def ssp() -> Path:
    if not SSP.exists():
        pytest.fail(f"{SSP} is missing: run `cargo xtask dist` in {ROOT} first", pytrace=False)
    return SSP


@pytest.fixture(scope="module")
def bound(ssp) -> dict:
    return fm.bindings(ssp)


def _cosim(order: str, bound: dict) -> fm.Trajectory:
    r = cosim.run_closed_loop(step=STEP, stop=STOP, controller=bound["controller"], plant=bound["plant"],
                              reference=bound["reference"], order=order)
    assert r.diverged_at is None
    signals = {f"reference.{a}_ref": r.ref[:, i] for i, a in enumerate(fm.ANGLES)}
    signals.update({f"plant.{a}": r.measured[:, i] for i, a in enumerate(fm.ANGLES)})
    return fm.Trajectory(f"cosim.py {order}", r.time, signals, r.wall_time)


def _jacobi_loop(bound: dict, start: str) -> fm.Trajectory:
    """A plain Jacobi master: at t_k every input gets the value read after the previous step,
    then all three step. ``start``: "zero" (every input 0 before the first step) or
    "initial-outputs" (the inputs of the first step are the outputs after initialization,
    the controller's u evaluated from them)."""
    comps = [cosim.Component(cosim.fmu_path(COMPONENTS[c]), c, bound[c], 0.0, STOP) for c in ("reference", "controller", "plant")]
    ref, ctl, plt = comps
    try:
        read_ref, read_meas = ref.reader(cosim.REF_SIGNALS), plt.reader(cosim.MEASURED)
        read_u, write_u = ctl.reader(cosim.COMMANDS), plt.writer(cosim.COMMANDS)
        write_ctl = ctl.writer(cosim.MEASURED + cosim.REF_SIGNALS)
        n = int(round(STOP / STEP))
        rec = np.empty((n + 1, 6))
        r, m = read_ref(), read_meas()
        rec[0] = np.concatenate([r[:3], m[:3]])
        if start == "zero":
            ctl_in, u = np.zeros(len(cosim.MEASURED) + len(cosim.REF_SIGNALS)), np.zeros(3)
        else:
            ctl_in = np.concatenate([m, r])
            write_ctl(ctl_in)
            u = read_u()
        for k in range(n):
            write_ctl(ctl_in)
            write_u(u)
            for c in comps:
                c.step(k * STEP, STEP)
            r, m = read_ref(), read_meas()
            rec[k + 1] = np.concatenate([r[:3], m[:3]])
            ctl_in, u = np.concatenate([m, r]), read_u()
    finally:
        for c in comps:
            c.close()
    names = [f"reference.{a}_ref" for a in fm.ANGLES] + [f"plant.{a}" for a in fm.ANGLES]
    return fm.Trajectory(f"Jacobi loop ({start})", np.arange(n + 1) * STEP,
                         {k: rec[:, i] for i, k in enumerate(names)}, 0.0)


@pytest.fixture(scope="module")
def container(ssp, tmp_path_factory) -> Path:
    """The container FMU built from the SSP by fmu-manipulation-toolbox (start values explicit)."""
    return fm.build_container(ssp, tmp_path_factory.mktemp("container"), STEP)


@pytest.fixture(scope="module")
def runs(ssp, bound, container) -> dict[str, fm.Trajectory]:
    out = {GAUSS_SEIDEL: _cosim("gauss-seidel", bound), "cosim.py set-step-get": _cosim("set-step-get", bound)}
    out["FMPy simulate_ssp"] = fm.run(ssp, STEP, STOP)
    out["libcosim"], out["libcosim read-back"] = lc.run(ssp, STEP, STOP)
    out[CONTAINER] = fm.run_container(container, STEP, STOP)
    return out


# ---- the file ---------------------------------------------------------------------------------


def test_ssd_and_ssvs_validate_against_the_ssp_schemas(ssp):
    from fmpy.ssp.ssd import read_ssd, read_ssv

    ssd = read_ssd(str(ssp), validate=True)
    assert [e.name for e in ssd.system.elements] == list(COMPONENTS)
    for e in ssd.system.elements:
        assert e.source == f"resources/{COMPONENTS[e.name]}.fmu"
        assert [b.source for b in e.parameterBindings] == [f"resources/{e.name}.ssv"]
        ps = read_ssv(str(ssp), resource=f"resources/{e.name}.ssv", validate=True)
        assert ps.parameters and all(p.type in ("Real", "Integer") for p in ps.parameters)
    assert not ssd.system.parameterBindings, "a system-level binding is ignored by libcosim"
    with zipfile.ZipFile(ssp) as zf:
        names = set(zf.namelist())
        assert {"SystemStructure.ssd", *(f"resources/{m}.fmu" for m in COMPONENTS.values()),
                *(f"resources/{c}.ssv" for c in COMPONENTS)} <= names
        texts = [zf.read(n).decode() for n in names if n.endswith((".ssd", ".ssv"))]
    for t in texts:
        assert "Enumeration" not in t, "libcosim crashes on Enumerations"
    assert fm.experiment(ssp) == (0.0, 50.0, 1e-3)


def test_connections_are_the_contract_with_units_and_nothing_unconnected(ssp, tmp_path):
    from fmpy import read_model_description
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(ssp))
    made = {(c.startElement, c.endElement, c.startConnector) for c in ssd.system.connections
            if c.startConnector == c.endConnector}
    assert len(ssd.system.connections) == len(CONTRACT) == 24
    assert made == set(CONTRACT)
    ends = {(c.startElement, c.startConnector) for c in ssd.system.connections} | {
        (c.endElement, c.endConnector) for c in ssd.system.connections}
    with zipfile.ZipFile(ssp) as zf:
        ssd_text = zf.read("SystemStructure.ssd").decode()
    declared_units = set(re.findall(r'<ssc:Unit name="([^"]+)"', ssd_text))
    with zipfile.ZipFile(ssp) as zf:
        zf.extractall(tmp_path)
    for e in ssd.system.elements:
        var = {v.name: v for v in read_model_description(str(tmp_path / e.source)).modelVariables}
        for con in e.connectors:
            assert (e.name, con.name) in ends, f"{e.name}.{con.name} is declared but not connected"
            v = var[con.name]
            assert con.kind == v.causality
            m = re.search(rf'<ssd:Component name="{e.name}".*?<ssd:Connector name="{re.escape(con.name)}" '
                          rf'kind="\w+"><ssc:Real unit="([^"]+)"/>', ssd_text, re.S)
            assert m and m.group(1) == v.unit and v.unit in declared_units, f"{e.name}.{con.name}"


# ---- parameters -------------------------------------------------------------------------------


def _every_binding(bound):
    return {f"{c}.{n}": v for c, values in bound.items() for n, v in values.items()}


def test_the_ssv_holds_the_papers_disturbance(bound):
    assert {k: bound["plant"][k] for k in ("d_tau_x", "d_tau_y", "d_tau_z")} == cosim.PAPER_DISTURBANCE
    assert bound["controller"]["J_y"] == 0.0859


def test_cosim_holds_the_ssv_values_after_initialization(ssp, bound):
    # run_closed_loop instantiates its components exactly so (cosim.Component with the values),
    # and reads every binding back after initialization.
    for comp in ("reference", "controller", "plant"):
        c = cosim.Component(cosim.fmu_path(COMPONENTS[comp]), comp, bound[comp], 0.0, STOP)
        try:
            assert c.read_back == bound[comp], comp
            assert c.read_back == {n: c.get(n) for n in bound[comp]}
        finally:
            c.close()


def test_fmpy_holds_the_ssv_values_after_initialization(ssp, bound):
    assert fm.read_back(ssp) == _every_binding(bound)


def test_libcosim_holds_the_ssv_values(runs, bound):
    assert runs["libcosim read-back"] == _every_binding(bound)


def _container_start_values(fmu: Path) -> dict[str, dict[int, str]]:
    """{embedded FMU file: {value reference: start value}} from the container's configuration."""
    with zipfile.ZipFile(fmu) as zf:
        lines = zf.read("resources/container.txt").decode().splitlines()
    out: dict[str, dict[int, str]] = {}
    i = 0
    while i < len(lines):
        m = re.match(r"# Start values of (\S+) - \w+:", lines[i])
        if m:
            count = int(lines[i + 1].split()[0])
            for row in lines[i + 2:i + 2 + count]:
                vr, _dim, _reset, value = row.split(maxsplit=3)
                out.setdefault(m.group(1), {})[int(vr)] = value
            i += 2 + count
        else:
            i += 1
    return out


def test_the_container_fmu_validates(container):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(container)) == []
    md = read_model_description(str(container), validate=True)
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    assert outputs == {f"reference.{a}_ref" for a in fm.ANGLES} | {f"plant.{a}" for a in fm.ANGLES}


def test_the_container_passes_the_ssv_values_as_start_values(container, bound, ssp, tmp_path):
    # It cannot expose an embedded parameter or input to be read back (the toolbox refuses an
    # input as an output); what it sets at initialization is in its configuration, checked here,
    # and its trajectory is libcosim's bit for bit (below).
    from fmpy import read_model_description

    starts = _container_start_values(container)
    with zipfile.ZipFile(ssp) as zf:
        zf.extractall(tmp_path)
    for comp, values in bound.items():
        md = read_model_description(str(tmp_path / "resources" / f"{COMPONENTS[comp]}.fmu"))
        vrs = {v.name: v.valueReference for v in md.modelVariables}
        for name, value in values.items():
            assert float(starts[f"{COMPONENTS[comp]}.fmu"][vrs[name]]) == value, f"{comp}.{name}"


# ---- trajectories -----------------------------------------------------------------------------


@pytest.mark.parametrize("master,start", [("FMPy simulate_ssp", "zero"), ("libcosim", "initial-outputs"),
                                          (CONTAINER, "initial-outputs")])
def test_masters_with_the_same_semantics_are_bit_identical(runs, bound, master, start):
    theirs = runs[master]
    ours = _jacobi_loop(bound, start)
    idx = ours.at(theirs.time)
    assert len(idx) >= int(round(STOP / STEP))
    for key, values in theirs.signals.items():
        if key in ours.signals:
            assert np.array_equal(ours.signals[key][idx], values), f"{master} vs {ours.master}: {key}"


@pytest.mark.parametrize("master", JACOBI)
def test_a_jacobi_master_stays_within_005_deg_of_gauss_seidel(runs, master):
    gs, j = runs[GAUSS_SEIDEL], runs[master]
    assert j.time[-1] == pytest.approx(STOP)
    idx = gs.at(j.time)
    diff = np.abs(j.error_deg() - gs.error_deg()[idx]).max(axis=0)
    assert np.all(diff <= 0.05), f"{master}: max |e - e_GS| = {diff} deg"


@pytest.mark.parametrize("master", JACOBI)
def test_one_step_of_delay_costs_under_15_percent(runs, master):
    ratio = runs[master].rms_deg() / runs[GAUSS_SEIDEL].rms_deg()
    assert np.all(np.abs(ratio - 1) < 0.15), f"{master}: Table 2 / Gauss-Seidel's = {ratio}"


@pytest.mark.parametrize("master", [GAUSS_SEIDEL] + JACOBI)
def test_table2_at_most_a_tenth_of_the_papers(runs, master):
    rms = runs[master].rms_deg()
    assert np.all(rms <= fm.PAPER_TABLE2 / 10), f"{master}: {rms} deg vs {fm.PAPER_TABLE2 / 10}"
