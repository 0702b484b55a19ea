"""Runs a study: serially in this process, or on Dask (a LocalCluster by default, or the
scheduler at `--scheduler ADDRESS`). Both give the same rows: a case's result depends on the
case only (docs/studies.md, "Running a study").
"""
from __future__ import annotations

import argparse
import fcntl
import os
import pathlib
import shutil
import sys
import threading
import time as wallclock

from . import case as case_runner
from . import figures, spec, store, system

ROOT = pathlib.Path(__file__).resolve().parents[2]


def ssprun_binary(explicit: str | None) -> str:
    """--ssprun, else $SSPRUN, else this checkout's release build, else its debug build (what
    `cargo test` builds; the FMUs are release builds either way), else ssprun on PATH."""
    for candidate in (explicit, os.environ.get("SSPRUN"), ROOT / "target" / "release" / "ssprun",
                      ROOT / "target" / "debug" / "ssprun"):
        if candidate and pathlib.Path(candidate).is_file():
            return str(pathlib.Path(candidate).resolve())
    found = shutil.which("ssprun")
    if found:
        return found
    raise spec.StudyError("ssprun is not built: run `cargo build --release -p ssprun` (or give --ssprun PATH)")


def job_of(study: spec.Study, ssprun: str) -> case_runner.Job:
    args: list[str] = ["--algorithm", study.algorithm]
    for s in study.ssv:
        args += ["--ssv", s]
    return case_runner.Job(ssprun=ssprun, ssp=str(study.ssp), arguments=tuple(args), step=study.step,
                           stop=study.stop if study.stop is not None else _default_stop(study),
                           timeout=study.timeout, metrics=study.metrics)


def _default_stop(study: spec.Study) -> float:
    import xml.etree.ElementTree as ET
    import zipfile

    with zipfile.ZipFile(study.ssp) as z:
        for e in ET.fromstring(z.read("SystemStructure.ssd")).iter():
            if e.tag.rpartition("}")[2] == "DefaultExperiment" and e.get("stopTime"):
                return float(e.get("stopTime"))
    raise spec.StudyError(f"{study.path.name}: study.stop is not given and the SSP has no DefaultExperiment stopTime")


def run_serial(job: case_runner.Job, todo: list[spec.Case], study: spec.Study, results: store.Results,
               show: bool) -> None:
    for n, c in enumerate(todo, 1):
        results.add(c, case_runner.run(job, c.index, c.sets(study), c.options(study)))
        if show:
            print(f"\r[{n}/{len(todo)}] cases", end="", file=sys.stderr, flush=True)
    if show and todo:
        print(file=sys.stderr)


def run_dask(job: case_runner.Job, todo: list[spec.Case], study: spec.Study, results: store.Results,
             workers: int | None, scheduler: str | None, show: bool) -> str:
    from distributed import Client, LocalCluster, as_completed, progress

    if scheduler:
        client = Client(scheduler)
        cluster = None
        where = f"on the scheduler at {scheduler}"
    else:
        n = workers or os.cpu_count() or 1
        # One single-threaded process per worker: a case is one ssprun process anyway, and
        # processes keep one case's Python work from holding up another's.
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                               silence_logs=50)
        client = Client(cluster)
        where = f"on a local cluster of {n} worker{'s' if n != 1 else ''}"
    try:
        by_key = {}
        futures = []
        for c in todo:
            # The key names the case (and makes every submission distinct).
            f = client.submit(case_runner.run, job, c.index, c.sets(study), c.options(study),
                              key=f"case-{c.index}-{c.case_id}")
            by_key[f.key] = c
            futures.append(f)
        def collect():
            for f in as_completed(futures):
                c = by_key[f.key]
                try:
                    row = f.result()
                except Exception as e:  # a lost worker, an exception outside the case's own guard
                    row = {"outcome": "crashed", "reason": f"the Dask task failed: {type(e).__name__}: {e}"}
                    row.update(case_runner.metric_columns.compute(job.metrics, None, job.stop))
                    row.update(diverged_at=float("nan"), wall_time=float("nan"))
                results.add(c, row)

        t = threading.Thread(target=collect, daemon=True)
        t.start()
        if show and futures:
            progress(futures)
            print(file=sys.stderr)
        t.join()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return where


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/study.sh", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", help="the study file (TOML)")
    ap.add_argument("--out", required=True, type=pathlib.Path, help="results folder: DIR/results.parquet")
    ap.add_argument("--workers", type=int, default=None,
                    help="workers of the local cluster (default: one per core); 0 runs serially in this process")
    ap.add_argument("--scheduler", default=None, help="address of a running Dask scheduler, e.g. tcp://host:8786")
    ap.add_argument("--serial", action="store_true", help="run in this process, without Dask (same as --workers 0)")
    ap.add_argument("--retry-failed", action="store_true", help="run again the cases whose outcome was error, crashed or timeout")
    ap.add_argument("--ssprun", default=None, help="the ssprun binary (default: $SSPRUN, then target/release/ssprun)")
    ap.add_argument("--no-figure", action="store_true", help="skip the study's figure")
    ap.add_argument("--first", type=int, default=None, metavar="N", help="run only the first N of the cases still to do (a quick look)")
    a = ap.parse_args(argv)
    try:
        study = spec.load(a.study)
        study, notes = system.check(study)
        ssprun = ssprun_binary(a.ssprun)
    except spec.StudyError as e:
        print(f"study: {e}", file=sys.stderr)
        return 2
    for n in notes:
        print(f"study: note: {n}", file=sys.stderr)
    if a.workers is not None and a.workers < 0:
        print("study: --workers must be 0 (serial) or more", file=sys.stderr)
        return 2
    serial = a.serial or a.workers == 0
    if serial and a.scheduler:
        print("study: --serial and --scheduler exclude each other", file=sys.stderr)
        return 2
    a.out.mkdir(parents=True, exist_ok=True)
    lock = open(a.out / ".lock", "a+")
    try:
        # Two runs into one folder would interleave their parts; the second one stops.
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        print(f"study: {a.out} is in use by another run of a study; wait for it or pick another --out",
              file=sys.stderr)
        return 2
    cases = study.cases()
    results = store.Results(study, a.out)
    todo = results.todo(cases, retry_failed=a.retry_failed)
    if a.first is not None:
        todo = todo[: a.first]
    if results.foreign:
        print(f"study: {results.foreign} stored rows belong to another definition of the study and are dropped",
              file=sys.stderr)
    print(f"study: {study.path.name}: {len(cases)} cases, {len(cases) - len(todo)} already done, {len(todo)} to run",
          file=sys.stderr)
    show = sys.stderr.isatty()
    job = job_of(study, ssprun)
    began = wallclock.perf_counter()
    where = "in this process"
    try:
        if serial:
            run_serial(job, todo, study, results, show)
        else:
            where = run_dask(job, todo, study, results, a.workers, a.scheduler, show)
    except KeyboardInterrupt:
        results.flush()
        print(f"study: interrupted; {len(results.rows)} rows kept in {a.out}/parts, a rerun goes on", file=sys.stderr)
        return 130
    elapsed = wallclock.perf_counter() - began
    path = results.finish()
    table = results.table()
    outcomes = {o: 0 for o in spec.OUTCOMES}
    for o in table.column("outcome").to_pylist():
        outcomes[o] = outcomes.get(o, 0) + 1
    summary = ", ".join(f"{n} {o}" for o, n in outcomes.items() if n)
    rate = f" ({len(todo) / elapsed:.1f} cases/s)" if todo and elapsed > 0 else ""
    print(f"study: {len(todo)} cases in {elapsed:.1f} s {where}{rate}; {path}: {table.num_rows} rows: {summary}",
          file=sys.stderr)
    if study.figure and not a.no_figure:
        for f in figures.draw(study, table, a.out):
            print(f"study: figure {f}", file=sys.stderr)
    return 0
