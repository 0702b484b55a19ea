"""The study runner: many closed-loop cases through ssprun, on Dask, into one Parquet table.

    scripts/study.sh STUDY.toml --out DIR [--workers N] [--scheduler ADDRESS]

docs/studies.md describes the study file, the metrics, the outcomes and how to run on a cluster.
"""
