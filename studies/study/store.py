"""The results of a study on disk: `DIR/results.parquet`, one row per case, sorted by case.

While a study runs, finished rows go to `DIR/parts/` in batches, so a study that is stopped
(Ctrl-C, a lost cluster, a power cut) keeps what it did; the next run reads the parts and the
results, skips the cases already there and writes one `results.parquet` again when it ends.
"""
from __future__ import annotations

import os
import pathlib
import time as wallclock
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from . import metrics
from .spec import Case, Study

FAILED = ("error", "crashed", "timeout")


def schema(study: Study) -> pa.Schema:
    fields = [pa.field("case", pa.int64()), pa.field("case_id", pa.string()), pa.field("sample", pa.int64())]
    for p in study.parameters:
        fields.append(pa.field(p.name, _type(p.values) if p.values is not None else pa.float64()))
    fields += [pa.field("seed", pa.int64()), pa.field("outcome", pa.string()), pa.field("reason", pa.string()),
               pa.field("diverged_at", pa.float64())]
    for c in metrics.columns(study.metrics):
        fields.append(pa.field(c, pa.bool_() if c in ("growing", "saturated") else pa.float64()))
    fields.append(pa.field("wall_time", pa.float64()))
    return pa.schema(fields, metadata={"study": study.path.name, "description": study.description})


def _type(values) -> pa.DataType:
    if all(isinstance(v, bool) for v in values):
        return pa.bool_()
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return pa.int64()
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return pa.float64()
    return pa.string()


class Results:
    """The rows of one study in `out`: those already there, and those being added."""

    def __init__(self, study: Study, out: pathlib.Path, flush_rows: int = 200, flush_seconds: float = 10.0):
        self.study = study
        self.out = out
        self.parts = out / "parts"
        self.schema = schema(study)
        self.pending: list[dict[str, Any]] = []
        self.flush_rows = flush_rows
        self.flush_seconds = flush_seconds
        self.last_flush = wallclock.monotonic()
        self.rows: dict[str, dict[str, Any]] = {}
        self.foreign = 0
        self.parts.mkdir(parents=True, exist_ok=True)
        # A case keeps its id when the grid is reordered; its index is the current one.
        index_of = {c.case_id: c.index for c in study.cases()}
        for table in self._stored():
            for row in table.to_pylist():
                if row["case_id"] in index_of:
                    row["case"] = index_of[row["case_id"]]
                    self.rows[row["case_id"]] = row
                else:
                    self.foreign += 1

    def _stored(self):
        files = ([self.out / "results.parquet"] if (self.out / "results.parquet").exists() else [])
        files += sorted(self.parts.glob("*.parquet"))
        for f in files:
            table = pq.read_table(f)
            # Columns of an older schema (another metric set) cannot be mixed in: such rows count
            # as foreign and are run again.
            if table.schema.remove_metadata().equals(self.schema.remove_metadata()):
                yield table
            else:
                self.foreign += table.num_rows

    def todo(self, cases: list[Case], retry_failed: bool = False) -> list[Case]:
        def done(c: Case) -> bool:
            row = self.rows.get(c.case_id)
            return row is not None and not (retry_failed and row["outcome"] in FAILED)
        return [c for c in cases if not done(c)]

    def add(self, case: Case, result: dict[str, Any]) -> None:
        row = {"case": case.index, "case_id": case.case_id, "sample": case.sample, **case.values,
               "seed": case.seed}
        row.update({k: v for k, v in result.items() if k != "case"})
        self.rows[case.case_id] = row
        self.pending.append(row)
        if len(self.pending) >= self.flush_rows or wallclock.monotonic() - self.last_flush > self.flush_seconds:
            self.flush()

    def flush(self) -> None:
        if self.pending:
            name = self.parts / f"part-{wallclock.time_ns()}-{os.getpid()}.parquet"
            tmp = name.with_suffix(".tmp")
            pq.write_table(pa.Table.from_pylist(self.pending, schema=self.schema), tmp)
            tmp.replace(name)
            self.pending = []
        self.last_flush = wallclock.monotonic()

    def table(self) -> pa.Table:
        rows = sorted(self.rows.values(), key=lambda r: r["case"])
        return pa.Table.from_pylist(rows, schema=self.schema)

    def finish(self) -> pathlib.Path:
        """Writes results.parquet (every row, sorted by case) and removes the parts."""
        self.flush()
        path = self.out / "results.parquet"
        tmp = path.with_suffix(".tmp")
        pq.write_table(self.table(), tmp)
        tmp.replace(path)
        for f in self.parts.glob("*.parquet"):
            f.unlink()
        self.parts.rmdir()
        return path
