#!/usr/bin/env python3
"""Searches the controller's bounds L and feedback gains k for a noise and gust level.

The runs are the paper's scenario (target/fmu/QuadrotorAttitudeLoop.ssp: the three FMUs, 1 ms,
implicit observers, d_tau = (0.05, -0.05, 0.05) N m) with the plant's own sensor noise and gust
parameters, each a case of the study runner (docs/studies.md) run by ssprun, a batch of them on
a local Dask cluster (``--workers``, default 2; the figures are those of ``cosim.run_closed_loop``
bit for bit, only faster). The betas follow the controller's ``gain_rule = scaled``: HOSMDO1 takes Levant's
coefficients and HOSMDO2, HOSMDO3 Table 1's, each scaled by its bound L per axis
(docs/equations.md, "Gain design beyond Table 1").

The search is a coordinate search, sequential (the two moves of a parameter are run at once,
the second again if the first is kept): each parameter in turn is multiplied and divided
by a factor on all three axes at once (the axes barely couple, so one run judges three
moves), and an axis keeps a move when its RMS under the given condition falls while its
noise-free RMS stays within Table 2 / 10. The factors shrink each round. The result is
checked again as a whole, then written as an SSV 1.0 parameter set of plain Reals (the betas
the rule gives, read back from the controller FMU, and the k's), so that every master loads it
with ``gain_rule`` at its default; a short report goes beside it.

The shipped presets are this command's output:

    scripts/tune.py --rounds 0 --out presets/controller/paper.ssv
    scripts/tune.py --noise-angle 1e-4 --noise-rate 1e-3 --noise-torque 1e-4 \\
        --out presets/controller/noise.ssv
    scripts/tune.py --gust-rms 0.03 --out presets/controller/gusts.ssv
"""
from __future__ import annotations

import argparse
import pathlib
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim  # noqa: E402

#: The paper's Table 2 (proposed controller, deg): a preset's noise-free figures stay within a tenth.
TABLE2 = np.array([0.0024, 0.0010, 0.0015])
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
#: gain_rule's item `scaled` (FMI Enumeration, set as an Integer).
SCALED = 3
LEVANT_ORDER_3 = (3.0, 4.16, 3.06, 1.1)
TABLE1 = {"hosmdo1": (10.0, 100.0, 100.0, 30.0), "hosmdo2": (1.0, 1.0, 0.1), "hosmdo3": (1.0, 0.1, 0.01)}
PAPER_K = (2.0, 8.0, 10.0)
#: What the search may move, per axis, and the first round's factor.
FACTORS = {"hosmdo1.L": 2.0, "hosmdo2.L": 2.0, "hosmdo3.L": 2.0, "k1": 1.3, "k2": 1.3, "k3": 1.3}
#: What it moves by default: the observer that meets the condition and the feedback gains.
SEARCHED_FOR_NOISE = ["hosmdo1.L", "k1", "k2"]
SEARCHED_FOR_GUSTS = ["hosmdo2.L", "k1", "k2"]
BETA_NAMES = [f"hosmdo1.beta{i}" for i in range(4)] + [f"hosmdo{o}.beta{i}" for o in (2, 3) for i in range(3)]


def read_ssv(path: pathlib.Path) -> dict[str, float | int]:
    """The Real and Integer parameters of an SSV 1.0 file, by name."""
    out: dict[str, float | int] = {}
    for p in ET.parse(path).getroot().iter(f"{{{SSV_NS}}}Parameter"):
        for kind, cast in (("Real", float), ("Integer", int)):
            value = p.find(f"{{{SSV_NS}}}{kind}")
            if value is not None:
                out[p.get("name")] = cast(value.get("value"))
    return out


def write_ssv(path: pathlib.Path, name: str, params: dict[str, float], comment: str) -> None:
    # "--" may not appear inside an XML comment.
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {comment.replace('--', '- -')} -->",
             f'<ssv:ParameterSet xmlns:ssv="{SSV_NS}" version="1.0" name="{name}" '
             'generationTool="scripts/tune.py">', "  <ssv:Parameters>"]
    for n, v in params.items():
        lines.append(f'    <ssv:Parameter name="{n}"><ssv:Real value="{float(v)!r}"/></ssv:Parameter>')
    lines += ["  </ssv:Parameters>", "</ssv:ParameterSet>", ""]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines))


class Point:
    """A candidate: per axis its bounds L and k's; the betas follow gain_rule = scaled."""

    def __init__(self, values: dict[str, list[float]]):
        self.values = {k: list(v) for k, v in values.items()}

    @staticmethod
    def start() -> Point:
        # The point the independent study reports for noise (docs/equations.md).
        return Point({"hosmdo1.L": [2.0] * 3, "hosmdo2.L": [0.1] * 3, "hosmdo3.L": [0.1] * 3,
                      "k1": [3.0] * 3, "k2": [12.0] * 3, "k3": [10.0] * 3})

    def moved(self, name: str, factor: float) -> Point:
        p = Point(self.values)
        p.values[name] = [v * factor for v in p.values[name]]
        return p

    def with_axis(self, other: Point, name: str, axis: int) -> Point:
        p = Point(self.values)
        p.values[name][axis] = other.values[name][axis]
        return p

    def controller(self) -> dict[str, float | int]:
        c: dict[str, float | int] = {"gain_rule": SCALED}
        for a, ax in enumerate(cosim.AXES):
            for i, b in enumerate(LEVANT_ORDER_3):
                c[f"{ax}.hosmdo1.beta{i}"] = b
            for name, v in self.values.items():
                c[f"{ax}.{name}"] = v[a]
        return c

    def describe(self) -> str:
        return "; ".join(f"{n} = " + " / ".join(f"{v:.4g}" for v in vs) for n, vs in self.values.items())


def paper_controller() -> dict[str, float]:
    """Table 1 written out: what the FMU's defaults are."""
    c = {}
    for ax in cosim.AXES:
        for observer, betas in TABLE1.items():
            for i, b in enumerate(betas):
                c[f"{ax}.{observer}.beta{i}"] = b
        for i, k in enumerate(PAPER_K):
            c[f"{ax}.k{i + 1}"] = k
    return c


def plain_parameters(controller: dict[str, float | int]) -> dict[str, float]:
    """The betas the controller FMU uses for ``controller`` (read from its *_used outputs) and
    its k's: the same controller with gain_rule at its default."""
    comp = cosim.Component("HosmdoAttitudeController", "tune", controller, 0.0, 1.0)
    try:
        names = [f"{ax}.{b}_used" for ax in cosim.AXES for b in BETA_NAMES]
        betas = comp.reader(names)()
        k = comp.reader([f"{ax}.k{i}" for ax in cosim.AXES for i in (1, 2, 3)])()
    finally:
        comp.close()
    out = {n.removesuffix("_used"): float(v) for n, v in zip(names, betas)}
    out.update({f"{ax}.k{i}": float(v) for (ax, i), v in
                zip([(ax, i) for ax in cosim.AXES for i in (1, 2, 3)], k)})
    return out


def condition(args) -> dict[str, float]:
    plant = {}
    for name, value in (("noise.angle_std", args.noise_angle), ("noise.rate_std", args.noise_rate),
                        ("noise.torque_std", args.noise_torque)):
        if value:
            plant[name] = value
    if args.gust_rms:
        plant.update({f"gust.rms_{x}": args.gust_rms for x in cosim.XYZ})
        plant.update({"gust.f_min": args.gust_f_min, "gust.f_max": args.gust_f_max})
    plant["noise.seed"] = args.seed
    plant["gust.seed"] = args.seed
    return plant


class Runs:
    """The search's closed loops as cases of the study runner (studies/study, docs/studies.md):
    each run is one ssprun process on target/fmu/QuadrotorAttitudeLoop.ssp (the paper's scenario
    as ``cosim.run_closed_loop`` runs it, bit for bit), a batch runs on a local Dask cluster of
    ``workers`` (serially for 1). The figure is the RMS over the last 10 s (the paper's 40-50 s).
    A run that diverges or fails counts as infinitely bad."""

    def __init__(self, workers: int, stop: float = 50.0):
        sys.path.insert(0, str(cosim.ROOT / "studies"))
        from study import case, run, spec

        self.case = case
        self.job = case.Job(ssprun=run.ssprun_binary(None), ssp=str(cosim.FMU_DIR / "QuadrotorAttitudeLoop.ssp"),
                            arguments=("--algorithm", "gauss-seidel"), step=1e-3, stop=stop, timeout=900.0,
                            metrics=spec.load_metrics({"window": [stop - 10.0, stop]}))
        self.client = self.cluster = None
        if workers > 1:
            from distributed import Client, LocalCluster

            self.cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                        dashboard_address=":0", silence_logs=50)
            self.client = Client(self.cluster)

    def close(self) -> None:
        if self.client is not None:
            self.client.close()
            self.cluster.close()

    def rms(self, controller, plant) -> np.ndarray:
        return self.many([(controller, plant)])[0]

    def many(self, runs: list[tuple[dict, dict]]) -> list[np.ndarray]:
        sets = [[f"controller.{k}={_text(v)}" for k, v in c.items()] + [f"plant.{k}={_text(v)}" for k, v in p.items()]
                for c, p in runs]
        if self.client is None:
            rows = [self.case.run(self.job, i, s) for i, s in enumerate(sets)]
        else:
            rows = self.client.gather(self.client.map(self.case.run, [self.job] * len(sets), range(len(sets)), sets,
                                                      pure=False))
        return [np.array([r[f"rms_{ch}_deg"] for ch in ("roll", "pitch", "yaw")]) if r["outcome"] == "ok"
                else np.full(3, np.inf) for r in rows]


def _text(v: float | int) -> str:
    return str(v) if isinstance(v, (int, np.integer)) else repr(float(v))


def search(args, runs: Runs, log) -> Point:
    rms = runs.rms
    plant = condition(args)
    limit = TABLE2 / 10
    best = Point.start()
    searched = args.search or (SEARCHED_FOR_GUSTS if args.gust_rms else SEARCHED_FOR_NOISE)
    if args.gust_rms:
        # HOSMDO2's top gain (Table 1's 0.1 L) at twice rms (2 pi f_max)^2, a scale of
        # sup |d_tau''|; HOSMDO3 at Table 1 (L = 1), the largest that keeps the noise-free figure.
        top = 2 * args.gust_rms * (2 * np.pi * args.gust_f_max) ** 2
        best.values["hosmdo2.L"] = [top / 0.1] * 3
        best.values["hosmdo3.L"] = [1.0] * 3
    best_obj = rms(best.controller(), plant)
    log(f"start: {best.describe()}\n  condition {best_obj}")
    for rnd in range(args.rounds):
        for name in searched:
            factor = FACTORS[name] ** (0.5 ** rnd)
            # Both moves from the same point and their noise-free runs at once, in parallel; the
            # second move is run again only if the first one is kept (the search is sequential).
            moves = {f: best.moved(name, f) for f in (factor, 1 / factor)}
            figures = runs.many([(m.controller(), p) for m in moves.values() for p in (plant, {})])
            ahead = {f: (m, figures[2 * i], figures[2 * i + 1]) for i, (f, m) in enumerate(moves.items())}
            start = best
            for f in (factor, 1 / factor):
                cand, obj, clean = ahead[f]
                if best is not start:
                    cand = best.moved(name, f)
                    obj, clean = runs.many([(cand.controller(), plant), (cand.controller(), {})])
                better = obj < best_obj
                if not better.any():
                    log(f"round {rnd + 1}, {name} x {f:.3g}: {obj} (no axis better)")
                    continue
                keep = better & (clean <= limit)
                log(f"round {rnd + 1}, {name} x {f:.3g}: {obj}, noise-free {clean}, better on axes "
                    f"{[cosim.AXES[a] for a in np.flatnonzero(keep)]}")
                if not keep.any():
                    continue
                if keep.all():
                    best, best_obj = cand, obj
                    continue
                # The axes couple a little (gyroscopic terms): a point that mixes the move on
                # some axes only is judged again as a whole, and dropped if it breaks the limit.
                mixed = best
                for a in np.flatnonzero(keep):
                    mixed = mixed.with_axis(cand, name, a)
                mixed_clean = rms(mixed.controller(), {})
                if np.all(mixed_clean <= limit):
                    best, best_obj = mixed, rms(mixed.controller(), plant)
                    log(f"  kept on those axes: {best_obj}, noise-free {mixed_clean}")
                else:
                    log(f"  dropped: together the noise-free figure is {mixed_clean}")
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--noise-angle", type=float, default=0.0, help="noise.angle_std (rad)")
    ap.add_argument("--noise-rate", type=float, default=0.0, help="noise.rate_std (rad/s)")
    ap.add_argument("--noise-torque", type=float, default=0.0, help="noise.torque_std (N m)")
    ap.add_argument("--gust-rms", type=float, default=0.0, help="gust.rms_x, _y, _z (N m)")
    ap.add_argument("--gust-f-min", type=float, default=0.1, help="gust.f_min (Hz)")
    ap.add_argument("--gust-f-max", type=float, default=2.0, help="gust.f_max (Hz)")
    ap.add_argument("--seed", type=int, default=1, help="noise.seed and gust.seed")
    ap.add_argument("--rounds", type=int, default=1,
                    help="search rounds, the factors halved (in log) each round (0: write Table 1 as "
                         "it is, the paper preset)")
    ap.add_argument("--search", nargs="+", choices=sorted(FACTORS),
                    help="what to move (default: hosmdo1.L k1 k2 for noise, hosmdo2.L k1 k2 for gusts)")
    ap.add_argument("--out", type=pathlib.Path, required=True, help="the .ssv to write")
    ap.add_argument("--workers", type=int, default=2,
                    help="workers of the local Dask cluster the runs go to (1: serially in this process)")
    args = ap.parse_args()
    runs = Runs(args.workers)
    try:
        tune(args, runs)
    finally:
        runs.close()


def tune(args, runs: Runs) -> None:
    rms = runs.rms

    report_path = args.out.with_suffix(".report.txt")
    lines: list[str] = []

    def log(msg: str) -> None:
        print(msg, flush=True)
        lines.append(msg)

    started = time.perf_counter()
    plant = condition(args)
    log(f"condition (plant parameters): {plant}")
    if args.rounds == 0:
        params = paper_controller()
        comment = "Table 1 of the paper, written out (the controller's defaults)"
    else:
        best = search(args, runs, log)
        params = plain_parameters(best.controller())
        comment = (f"gain_rule scaled, HOSMDO1 on Levant's coefficients, HOSMDO2/3 on Table 1's: "
                   f"{best.describe()}; searched for plant {plant}")
    # The figures of what is written, through the plain parameters every master loads.
    clean = rms(params, {})
    conditioned = any(not name.endswith(".seed") for name in plant)
    obj = rms(params, plant) if conditioned else clean
    paper_obj = rms(paper_controller(), plant) if args.rounds else obj
    log(f"result: {comment}")
    log(f"  RMS 40-50 s (deg) under the condition: {obj} (Table 1: {paper_obj}, "
        f"ratio {paper_obj / obj})")
    log(f"  noise-free: {clean} (Table 2 / 10: {TABLE2 / 10}, within: {bool(np.all(clean <= TABLE2 / 10))})")
    log(f"  {time.perf_counter() - started:.0f} s")
    write_ssv(args.out, args.out.stem, params, comment)
    report_path.write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out} and {report_path}")


if __name__ == "__main__":
    main()
