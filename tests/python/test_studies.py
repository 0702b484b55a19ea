"""The study runner (studies/study, docs/studies.md): cases through ssprun, serially or on a
Dask LocalCluster, into one Parquet table.

What is checked: the same rows (metrics bit for bit) serially and on two workers; every case
that fails is a row with its reason (an FMU error, a divergence, a crash, a time-out); a rerun
runs only the missing cases, also after an interruption; the study file's mistakes are named
before anything runs; the metrics against a direct computation; the shipped smoke study and the
1-degree boundary against the phase-margin bound.
"""
from __future__ import annotations

import math
import pathlib
import struct
import subprocess
import sys
import textwrap

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "studies"))
sys.path.insert(0, str(ROOT / "scripts"))

from study import metrics, spec, store  # noqa: E402
from study import run as study_run  # noqa: E402

SSP = ROOT / "target" / "fmu" / "QuadrotorAttitudeLoop.ssp"
STUDY_SH = ROOT / "scripts" / "study.sh"
try:
    # The runner's own choice: the release build, else the debug build `cargo test` leaves.
    SSPRUN = pathlib.Path(study_run.ssprun_binary(None))
except spec.StudyError as e:
    pytest.fail(str(e), pytrace=False)
if not SSP.exists():
    pytest.fail(f"{SSP} is missing: run `cargo xtask dist` first", pytrace=False)

#: Six cases of 10 s: one diverges (the reduced controller at T_a = 0.7 s), two are refused by
#: the plant (a negative time constant), three run to the end.
TINY = """
[study]
description = "tiny"
ssp = "{ssp}"
step = 0.001
stop = 10.0

[parameters.T_a]
values = [0.1, 0.7, -1.0]
set = ["plant.T_a", "controller.T_a"]

[parameters.mode]
values = ["proposed", "reduced"]
set = ["controller.mode"]

[metrics]
window = [5.0, 10.0]
"""


def write_study(tmp_path: pathlib.Path, text: str, name: str = "tiny.toml") -> pathlib.Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text).replace("{ssp}", str(SSP)))
    return path


def shipped(tmp_path: pathlib.Path, name: str, *edits: tuple[str, str]) -> pathlib.Path:
    """studies/NAME.toml with the given (old, new) text replaced and the SSP made absolute."""
    text = (ROOT / "studies" / f"{name}.toml").read_text()
    for old, new in (*edits, ('ssp = "../target/fmu/QuadrotorAttitudeLoop.ssp"', f'ssp = "{SSP}"')):
        assert old in text, old
        text = text.replace(old, new)
    path = tmp_path / f"{name}.toml"
    path.write_text(text)
    return path


def study_cli(*args, ssprun: pathlib.Path | None = None, check: bool = True) -> subprocess.CompletedProcess:
    cmd = [str(STUDY_SH), *map(str, args)]
    if ssprun is not None:
        cmd += ["--ssprun", str(ssprun)]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if check:
        assert done.returncode == 0, done.stderr
    return done


def rows(out: pathlib.Path) -> list[dict]:
    return pq.read_table(out / "results.parquet").to_pylist()


def bits(v):
    """A value as its exact bits: NaN equals NaN, 0.0 differs from -0.0."""
    return struct.pack("<d", v) if isinstance(v, float) else v


def without_wall_time(rs: list[dict]) -> list[dict]:
    return [{k: bits(v) for k, v in r.items() if k != "wall_time"} for r in rs]


@pytest.fixture(scope="module")
def tiny_serial(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("tiny")
    study = write_study(tmp, TINY)
    study_cli(study, "--out", tmp / "serial", "--serial")
    return study, tmp


def test_two_workers_give_the_rows_of_a_serial_run_bit_for_bit(tiny_serial):
    study, tmp = tiny_serial
    done = study_cli(study, "--out", tmp / "dask", "--workers", "2")
    assert "a local cluster of 2 workers" in done.stderr
    serial, dask = rows(tmp / "serial"), rows(tmp / "dask")
    assert len(serial) == 6
    assert without_wall_time(serial) == without_wall_time(dask)
    assert [r["case"] for r in serial] == list(range(6))


def test_every_failure_is_a_row_with_its_reason(tiny_serial):
    _, tmp = tiny_serial
    by = {(r["T_a"], r["mode"]): r for r in rows(tmp / "serial")}
    for mode in ("proposed", "reduced"):
        refused = by[(-1.0, mode)]
        assert refused["outcome"] == "error"
        assert "exit code 4" in refused["reason"] and "T_a" in refused["reason"], refused["reason"]
        assert math.isnan(refused["rms_roll_deg"])
    diverged = by[(0.7, "reduced")]
    assert diverged["outcome"] == "diverged"
    assert "exceeds the limit 1.2" in diverged["reason"]
    assert 4.0 < diverged["diverged_at"] < 8.0, diverged
    assert math.isnan(diverged["rms_roll_deg"]) and diverged["peak_roll_all_deg"] > 50
    for key in ((0.1, "proposed"), (0.1, "reduced"), (0.7, "proposed")):
        r = by[key]
        assert r["outcome"] == "ok" and r["reason"] == "" and math.isnan(r["diverged_at"])
        assert 0 < r["rms_pitch_deg"] < 0.2, r
        assert r["wall_time"] > 0


def test_a_rerun_runs_only_the_missing_cases(tiny_serial, tmp_path):
    _, tmp = tiny_serial
    out = tmp_path / "rerun"
    out.mkdir()
    table = pq.read_table(tmp / "serial" / "results.parquet")
    kept = table.filter(pa.compute.is_in(table["case"], pa.array([0, 2, 3, 5])))
    pq.write_table(kept, out / "results.parquet")
    done = study_cli(tmp / "tiny.toml", "--out", out, "--serial")
    assert "6 cases, 4 already done, 2 to run" in done.stderr
    after = rows(out)
    assert without_wall_time(after) == without_wall_time(rows(tmp / "serial"))
    # The kept rows were not run again: their wall times are the stored ones.
    assert [r["wall_time"] for r in after if r["case"] in (0, 2, 3, 5)] == kept["wall_time"].to_pylist()
    again = study_cli(tmp / "tiny.toml", "--out", out, "--serial")
    assert "6 already done, 0 to run" in again.stderr


def test_retry_failed_runs_the_failed_cases_again(tiny_serial, tmp_path):
    _, tmp = tiny_serial
    out = tmp_path / "retry"
    out.mkdir()
    (out / "results.parquet").write_bytes((tmp / "serial" / "results.parquet").read_bytes())
    done = study_cli(tmp / "tiny.toml", "--out", out, "--serial", "--retry-failed")
    # The two refused cases; a divergence is a result, not a failure.
    assert "6 cases, 4 already done, 2 to run" in done.stderr


def test_an_interrupted_study_keeps_its_rows_and_goes_on(tmp_path):
    study = spec.load(write_study(tmp_path, TINY))
    cases = study.cases()
    results = store.Results(study, tmp_path / "out", flush_rows=1)
    row = {"outcome": "ok", "reason": "", "diverged_at": math.nan, "wall_time": 1.0,
           **{c: math.nan for c in metrics.columns(study.metrics)}}
    results.add(cases[1], row)  # flushed to parts/, never finished
    assert list((tmp_path / "out" / "parts").glob("*.parquet"))
    resumed = store.Results(study, tmp_path / "out")
    assert [c.index for c in resumed.todo(cases)] == [0, 2, 3, 4, 5]
    resumed.finish()
    assert not (tmp_path / "out" / "parts").exists()
    assert [r["case"] for r in rows(tmp_path / "out")] == [1]


def fake_ssprun(tmp_path: pathlib.Path, body: str) -> pathlib.Path:
    """An ssprun that misbehaves on the case whose T_a is -1 and is the real one otherwise."""
    p = tmp_path / "ssprun"
    p.write_text(f"#!/bin/sh\ncase \"$*\" in *plant.T_a=-1.0*) {body} ;; esac\nexec {SSPRUN} \"$@\"\n")
    p.chmod(0o755)
    return p


def test_a_crash_and_a_time_out_are_rows_not_lost_cases(tmp_path):
    study = write_study(tmp_path, TINY.replace("stop = 10.0", "stop = 1.0\ntimeout = 3"))
    crash = fake_ssprun(tmp_path, "kill -SEGV $$")
    study_cli(study, "--out", tmp_path / "crash", "--workers", "2", ssprun=crash)
    r = [r for r in rows(tmp_path / "crash") if r["T_a"] == -1.0]
    assert [x["outcome"] for x in r] == ["crashed", "crashed"]
    assert "SIGSEGV" in r[0]["reason"]
    (tmp_path / "slow").mkdir()
    slow = fake_ssprun(tmp_path / "slow", "sleep 30")
    study_cli(study, "--out", tmp_path / "timeout", "--serial", ssprun=slow)
    r = [r for r in rows(tmp_path / "timeout") if r["T_a"] == -1.0]
    assert [x["outcome"] for x in r] == ["timeout", "timeout"]
    assert "no result after 3.0 s" in r[0]["reason"]
    # The four other cases ran on (1 s is too short for the reduced controller to diverge).
    assert sum(x["outcome"] == "ok" for x in rows(tmp_path / "timeout")) == 4


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.replace('set = ["controller.mode"]', 'set = ["controller.mood"]'),
     "parameters.mode: controller.mood is not in the SSP (no variable 'mood' in controller)"),
    (lambda s: s.replace("[metrics]", "[metrics]\ntracking = { roll = [\"plant.phi\", \"reference.nope\"] }"),
     "metrics.tracking: reference.nope is not in the SSP"),
    (lambda s: s.replace("[metrics]", "[metric]"), "[metric]: unknown table"),
    (lambda s: s.replace("values = [0.1, 0.7, -1.0]", "valeus = [0.1]"), "unknown key 'valeus'"),
    (lambda s: s.replace("stop = 10.0", "stop = -1.0"), "study.stop: must be a positive number"),
    (lambda s: s.replace('ssp = "{ssp}"', 'ssp = "missing.ssp"'), "not a readable SSP archive"),
])
def test_a_broken_study_file_is_named_before_anything_runs(tmp_path, edit, message):
    study = write_study(tmp_path, edit(TINY))
    done = study_cli(study, "--out", tmp_path / "out", "--serial", check=False)
    assert done.returncode == 2
    assert message in done.stderr, done.stderr
    assert not (tmp_path / "out" / "results.parquet").exists()


def test_random_draws_depend_on_the_sample_only(tmp_path):
    text = TINY + textwrap.dedent("""
        [parameters.J_ratio]
        distribution = "uniform"
        low = 0.7
        high = 1.3
        set = { "plant.J_x" = 0.1025 }

        [sampling]
        samples = SAMPLES
        seed = 7
        seed_to = ["plant.noise.seed"]
        """)
    few = spec.load(write_study(tmp_path, text.replace("SAMPLES", "3"), "few.toml")).cases()
    many = spec.load(write_study(tmp_path, text.replace("SAMPLES", "8"), "many.toml")).cases()
    assert len(few) == 18 and len(many) == 48
    assert [(c.values, c.seed) for c in few] == [(c.values, c.seed) for c in many[:18]]
    draws = sorted({c.values["J_ratio"] for c in many})
    assert len(draws) == 8 and 0.7 <= draws[0] and draws[-1] <= 1.3
    study = spec.load(tmp_path / "few.toml")
    sets = few[0].sets(study)
    assert f"plant.J_x={few[0].values['J_ratio'] * 0.1025!r}" in sets
    assert f"plant.noise.seed={few[0].seed}" in sets


def test_metrics_against_a_direct_computation():
    m = spec.load_metrics({"window": [1.0, 2.0], "growth": {"early": [0.0, 1.0], "late": [1.0, 2.0],
                                                               "floor_deg": 0.5},
                           "tracking": {"a": ["p.x", "r.x"]}, "commands": {"signals": ["c.u"], "saturation": 0.8}})
    t = np.linspace(0.0, 2.0, 2001)
    err = 0.01 * np.exp(t) * np.sin(7 * t)
    data = np.zeros(len(t), dtype=[("time", "<f8"), ("p.x", "<f8"), ("r.x", "<f8"), ("c.u", "<f8")])
    data["time"], data["p.x"], data["r.x"], data["c.u"] = t, 0.3 - err, 0.3, np.cos(t)
    got = metrics.compute(m, data, stop=2.0)
    w = (t >= 1.0) & (t <= 2.0)
    e = np.degrees(err)
    assert got["rms_a_deg"] == pytest.approx(np.sqrt(np.mean(e[w] ** 2)), rel=1e-12)
    assert got["peak_a_deg"] == pytest.approx(np.abs(e[w]).max(), rel=1e-12)
    assert got["growth_a"] == pytest.approx(np.abs(e[w]).max() / np.abs(e[t <= 1.0]).max(), rel=1e-12)
    assert got["growing"] is True
    assert got["peak_u"] == 1.0 and got["saturated"] is True
    cut = metrics.compute(m, data[t <= 1.5], stop=2.0)
    assert math.isnan(cut["rms_a_deg"]) and not math.isnan(cut["peak_a_all_deg"])


def test_the_smoke_study_finds_the_reduced_controllers_boundary(tmp_path):
    """studies/smoke.toml: the reduced controller runs to the end up to T_a = 0.3 s and diverges
    from 0.35 s on, the proposed one nowhere."""
    import actuator_study

    out = tmp_path / "smoke"
    study_cli(ROOT / "studies" / "smoke.toml", "--out", out, "--workers", "2")
    rs = rows(out)
    assert len(rs) == 24
    assert (out / "smoke.png").stat().st_size > 10_000
    proposed = [r for r in rs if r["mode"] == "proposed"]
    assert all(r["outcome"] == "ok" and max(r["rms_roll_deg"], r["rms_pitch_deg"], r["rms_yaw_deg"]) <= 1.5e-4
               for r in proposed)
    reduced = {r["T_a"]: r for r in rs if r["mode"] == "reduced"}
    stable = [t for t, r in reduced.items() if r["outcome"] == "ok" and not r["growing"]]
    unstable = [t for t, r in reduced.items() if t not in stable]
    assert max(stable) == 0.3 and min(unstable) == 0.35
    assert all(reduced[t]["outcome"] == "diverged" for t in unstable)
    assert 20 < reduced[0.35]["diverged_at"] < 27 and 5 < reduced[0.7]["diverged_at"] < 6.5
    # The linear delay-aware bound is a little above the first unstable point: the 30-degree
    # manoeuvre moves the boundary down (test_the_30_degree_boundary_lies_between_0_315_and_0_320_s).
    assert 0.35 < actuator_study.delay_aware_bound() < 0.36


def test_the_1deg_boundary_is_within_0_02_s_of_the_phase_margin_bound(tmp_path):
    import actuator_study

    out = tmp_path / "boundary"
    # The shipped grid's points around the boundary (the study itself runs 0.25 to 0.45 s).
    study = shipped(tmp_path, "boundary-1deg", ("range = [0.25, 0.45, 41]", "values = [0.335, 0.345, 0.35, 0.355, 0.365]"))
    study_cli(study, "--out", out, "--workers", "2", "--no-figure")
    rs = sorted(rows(out), key=lambda r: r["T_a"])
    stable = [r["T_a"] for r in rs if r["outcome"] == "ok" and not r["growing"]]
    unstable = [r["T_a"] for r in rs if not (r["outcome"] == "ok" and not r["growing"])]
    assert stable and unstable and max(stable) < min(unstable), rs
    boundary = (max(stable) + min(unstable)) / 2
    assert abs(boundary - actuator_study.delay_aware_bound()) < 0.02, boundary


def test_an_existing_cluster_runs_the_study_given_its_scheduler_address(tiny_serial, monkeypatch):
    from distributed import LocalCluster

    study, tmp = tiny_serial
    # The workers import the cases' code as any cluster's workers would: from their PYTHONPATH.
    monkeypatch.setenv("PYTHONPATH", str(ROOT / "studies"))
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster:
        done = study_cli(study, "--out", tmp / "remote", "--scheduler", cluster.scheduler_address)
    assert f"the scheduler at {cluster.scheduler_address}" in done.stderr
    assert without_wall_time(rows(tmp / "remote")) == without_wall_time(rows(tmp / "serial"))


def test_two_runs_into_one_folder_do_not_mix(tiny_serial, tmp_path):
    import fcntl

    study, _ = tiny_serial
    out = tmp_path / "busy"
    out.mkdir()
    with open(out / ".lock", "a+") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        done = study_cli(study, "--out", out, "--serial", check=False)
    assert done.returncode == 2 and "is in use by another run" in done.stderr
    assert not (out / "results.parquet").exists()


def test_the_30_degree_boundary_lies_between_0_315_and_0_320_s(tmp_path):
    """docs/studies.md: on the paper's scenario the reduced controller's boundary along
    t_d = 40 ms is 0.3175 s, below the linear bound; the loop gain raised by 1/cos(30 deg)
    explains it."""
    study = shipped(tmp_path, "boundary-paper", ('range = [0.25, 0.45, 41]', 'values = [0.305, 0.315, 0.320, 0.330]'))
    study_cli(study, "--out", tmp_path / "out", "--workers", "2", "--no-figure")
    by = {r["T_a"]: r for r in rows(tmp_path / "out")}
    assert [by[t]["outcome"] for t in (0.305, 0.315)] == ["ok", "ok"]
    assert not by[0.305]["growing"] and not by[0.315]["growing"]
    assert [by[t]["outcome"] for t in (0.320, 0.330)] == ["diverged", "diverged"]
    assert by[0.320]["diverged_at"] > by[0.330]["diverged_at"]


def test_the_step_studys_figures(tmp_path):
    """docs/studies.md, `step.toml`: the implicit scheme barely moves from 0.1 ms to 1 ms and stays
    below 2e-3 deg at 20 ms; Taylor and Euler are over 10 times worse at 1 ms and degrees at 20 ms."""
    study = shipped(tmp_path, "step", ('logrange = [0.0001, 0.02, 13]', 'values = [0.0001, 0.001, 0.02]'))
    study_cli(study, "--out", tmp_path / "out", "--workers", "2", "--no-figure")
    worst = {(r["discretization"], r["step"]): max(r["rms_roll_deg"], r["rms_pitch_deg"], r["rms_yaw_deg"])
             for r in rows(tmp_path / "out")}
    assert all(not math.isnan(v) for v in worst.values()), worst
    assert 1.2e-4 < worst[("implicit", 0.0001)] < 2e-4 and 1.2e-4 < worst[("implicit", 0.001)] < 2e-4
    assert worst[("implicit", 0.02)] < 2e-3
    for scheme in ("taylor", "euler"):
        assert worst[(scheme, 0.001)] > 10 * worst[("implicit", 0.001)], worst
        assert worst[(scheme, 0.02)] > 1.0, worst
    assert worst[("euler", 0.001)] > worst[("taylor", 0.001)]


def test_the_proposed_controllers_weak_spot_is_an_underestimated_delay(tmp_path):
    """docs/studies.md, `mismatch.toml` without noise: every drawn plant on which the proposed
    controller exceeds 0.1 deg or diverges (7 of 60) has t_d >= 46 ms and T_a < 0.1 s; every
    plant with t_d <= 45 ms stays below 0.005 deg."""
    study = shipped(tmp_path, "mismatch", ('values = [0.0, 1.0, 3.0]', 'values = [0.0]'), ('values = ["proposed", "reduced"]', 'values = ["proposed"]'))
    study_cli(study, "--out", tmp_path / "out", "--workers", "2", "--no-figure")
    rs = rows(tmp_path / "out")
    assert len(rs) == 60

    def worst(r):
        return max(r["rms_roll_deg"], r["rms_pitch_deg"], r["rms_yaw_deg"]) if r["outcome"] == "ok" else math.inf

    bad = [(r["plant_t_d"], r["plant_T_a"]) for r in rs if worst(r) > 0.1]
    assert len(bad) == 7, bad
    assert all(t_d >= 0.046 and T_a < 0.1 for t_d, T_a in bad), bad
    assert all(worst(r) < 0.005 for r in rs if r["plant_t_d"] <= 0.045)
    assert np.median([worst(r) for r in rs]) < 3e-4


def test_the_stability_maps_figures(tmp_path):
    """docs/studies.md, `stability-map.toml` on a coarse grid: the reduced controller within
    Eq. (44) without delay and the delay-aware bound with it; the proposed controller stable and
    below 1e-3 deg for every T_a up to t_d = 50 ms, diverging at 70 ms."""
    import actuator_study

    study = shipped(tmp_path, "stability-map", ("range = [0.025, 0.8, 32]", "values = [0.2, 0.6, 0.8]"), ("range = [0.0, 0.1, 11]", "values = [0.0, 0.05, 0.07]"))
    study_cli(study, "--out", tmp_path / "out", "--workers", "2", "--no-figure")
    by = {(r["mode"], r["T_a"], r["t_d"]): r for r in rows(tmp_path / "out")}
    assert len(by) == 18

    def stable(r):
        return r["outcome"] == "ok" and not r["growing"]

    assert stable(by[("reduced", 0.6, 0.0)]) and not stable(by[("reduced", 0.8, 0.0)])
    assert 0.2 < actuator_study.delay_aware_bound(t_d=0.05) < 0.6
    assert stable(by[("reduced", 0.2, 0.05)]) and by[("reduced", 0.6, 0.05)]["outcome"] == "diverged"
    for T_a in (0.2, 0.6, 0.8):
        for t_d in (0.0, 0.05):
            r = by[("proposed", T_a, t_d)]
            assert stable(r) and max(r["rms_roll_deg"], r["rms_pitch_deg"], r["rms_yaw_deg"]) < 1e-3, r
        assert by[("proposed", T_a, 0.07)]["outcome"] == "diverged"


def test_the_tuners_runs_on_the_study_runner_are_cosims_bit_for_bit():
    """scripts/tune.py judges its candidates through the study runner: the figures of
    cosim.run_closed_loop, under sensor noise, with a preset's gains."""
    import cosim
    import tune

    controller = tune.read_ssv(ROOT / "presets" / "controller" / "noise.ssv")
    plant = {"noise.angle_std": 1e-4, "noise.rate_std": 1e-3, "noise.torque_std": 1e-4, "noise.seed": 3}
    runs = tune.Runs(workers=1, stop=12.0)
    ours = runs.rms(controller, plant)
    theirs = cosim.run_closed_loop(stop=12.0, controller=controller, plant=plant).rms_deg(2.0, 12.0)
    assert np.all(np.isfinite(ours)) and np.all(ours > 1e-3)
    # The runs are the same bit for bit; the RMS sums in another order (1-D here, a column of a
    # 2-D array in cosim), so the last bit may differ.
    np.testing.assert_allclose(ours, theirs, rtol=1e-13, atol=0)
