"""A study file (TOML) read, checked and expanded into cases (docs/studies.md, "The study file").

Every case is one point of the grid (the product of every `values` parameter) for one sample
(`[sampling] samples`, default 1): the sample draws the random parameters and the seed. Draws
come from a generator seeded with (study seed, sample index) only, so a case's values never
depend on how many cases there are, in which order they run or on which worker.
"""
from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import pathlib
import tomllib
from typing import Any

import numpy as np


#: The paper's three channels: what is tracked, against which reference output.
PAPER_TRACKING = {
    "roll": ["plant.phi_true", "reference.phi_ref"],
    "pitch": ["plant.theta_true", "reference.theta_ref"],
    "yaw": ["plant.psi_true", "reference.psi_ref"],
}
PAPER_COMMANDS = ["controller.u_x", "controller.u_y", "controller.u_z"]
DISTRIBUTIONS = {"uniform": ("low", "high"), "normal": ("mean", "std"), "lognormal": ("mean", "sigma")}
#: Parameters may set these options of the run besides FMU variables.
RUN_OPTIONS = {"study.step": "step", "study.stop": "stop"}
OUTCOMES = ("ok", "diverged", "error", "crashed", "timeout")


class StudyError(ValueError):
    """A study file that cannot be run; the message names the file and the key."""


@dataclasses.dataclass(frozen=True)
class Parameter:
    """One study parameter and the FMU variables it sets (value times the multiplier)."""

    name: str
    targets: tuple[tuple[str, float], ...]
    values: tuple[Any, ...] | None = None  # a grid axis
    distribution: str | None = None  # or a random draw per sample
    arguments: tuple[float, float] | None = None


@dataclasses.dataclass(frozen=True)
class Metrics:
    window: tuple[float, float]
    tracking: dict[str, tuple[str, str]]
    limit_signals: tuple[str, ...]
    limit_bound: float
    commands: tuple[str, ...]
    saturation: float | None
    observers: dict[str, tuple[str, str]]
    growth: dict[str, float] | None
    #: Observer metrics whose signals the SSP lacks: their columns stay NaN.
    absent_observers: tuple[str, ...] = ()

    def signals(self) -> list[str]:
        """Every signal a case records, in a fixed order, each once."""
        names: list[str] = []
        for group in (
            [s for pair in self.tracking.values() for s in pair],
            list(self.limit_signals),
            list(self.commands),
            [s for pair in self.observers.values() for s in pair],
        ):
            names.extend(n for n in group if n not in names)
        return names


@dataclasses.dataclass(frozen=True)
class Case:
    """One run: its index in the study, a stable id, the parameter values, the seed."""

    index: int
    case_id: str
    sample: int
    values: dict[str, Any]
    seed: int | None

    def sets(self, study: "Study") -> list[str]:
        """The `--set C.V=VALUE` arguments of this case, after the study's own."""
        out = [f"{k}={_text(v)}" for k, v in study.fixed.items()]
        for target, v in self._targets(study):
            if target not in RUN_OPTIONS:
                out.append(f"{target}={_text(v)}")
        if self.seed is not None:
            out.extend(f"{target}={self.seed}" for target in study.seed_targets)
        return out

    def options(self, study: "Study") -> dict[str, float]:
        """The run options this case sets (`study.step`, `study.stop`) by option name."""
        return {RUN_OPTIONS[t]: float(v) for t, v in self._targets(study) if t in RUN_OPTIONS}

    def _targets(self, study: "Study"):
        for p in study.parameters:
            v = self.values[p.name]
            for target, multiplier in p.targets:
                yield target, (v if multiplier == 1.0 else v * multiplier)


@dataclasses.dataclass
class Study:
    path: pathlib.Path
    description: str
    ssp: pathlib.Path
    step: float | None
    stop: float | None
    algorithm: str
    ssv: list[str]
    fixed: dict[str, Any]
    timeout: float
    parameters: list[Parameter]
    samples: int
    seed: int
    seed_targets: list[str]
    metrics: Metrics
    figure: dict[str, Any]
    definition: str  # what the case ids hash: everything that changes a case's result

    def cases(self) -> list[Case]:
        grid = [p for p in self.parameters if p.values is not None]
        drawn = [p for p in self.parameters if p.distribution is not None]
        seeded = self.samples > 1 or bool(drawn) or bool(self.seed_targets)
        out = []
        points = list(itertools.product(*(p.values for p in grid)))
        for sample in range(self.samples):
            rng = np.random.Generator(np.random.PCG64([self.seed, sample]))
            draws = {p.name: _draw(rng, p) for p in drawn}
            case_seed = int(rng.integers(1, 2**31 - 1)) if seeded else None
            for point in points:
                values = dict(zip((p.name for p in grid), point))
                values.update(draws)
                out.append(Case(len(out), self.case_id(values, case_seed), sample, values, case_seed))
        return out

    def case_id(self, values: dict[str, Any], seed: int | None) -> str:
        key = json.dumps({"study": self.definition, "values": values, "seed": seed},
                         sort_keys=True, default=repr)
        return hashlib.sha256(key.encode()).hexdigest()[:16]


def _draw(rng: np.random.Generator, p: Parameter) -> float:
    a, b = p.arguments
    if p.distribution == "uniform":
        return float(rng.uniform(a, b))
    if p.distribution == "normal":
        return float(rng.normal(a, b))
    return float(rng.lognormal(a, b))


def _text(v: Any) -> str:
    """A value as ssprun's --set reads it: floats in the shortest form that reads back the same."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def load(path: str | pathlib.Path) -> Study:
    path = pathlib.Path(path).resolve()
    try:
        raw = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise StudyError(f"{path}: {e}") from None
    where = lambda key: f"{path.name}: {key}"  # noqa: E731
    known = {"study", "parameters", "sampling", "metrics", "figure"}
    for key in raw:
        if key not in known:
            raise StudyError(f"{where(f'[{key}]')}: unknown table (expected one of {', '.join(sorted(known))})")
    s = raw.get("study")
    if not isinstance(s, dict) or "ssp" not in s:
        raise StudyError(f"{where('[study]')}: a [study] table with `ssp` is required")
    _only(s, {"description", "ssp", "step", "stop", "algorithm", "ssv", "set", "timeout"}, where("[study]"))
    base = path.parent
    ssp = (base / s["ssp"]).resolve()
    ssv = []
    for entry in s.get("ssv", []):
        component, _, file = entry.rpartition("=")
        resolved = (base / file).resolve()
        if not resolved.exists():
            raise StudyError(f"{where('study.ssv')}: {file} does not exist (resolved to {resolved})")
        ssv.append(f"{component}={resolved}" if component else str(resolved))
    algorithm = s.get("algorithm", "gauss-seidel")
    if algorithm not in ("gauss-seidel", "jacobi"):
        raise StudyError(f"{where('study.algorithm')}: {algorithm!r} is neither gauss-seidel nor jacobi")
    fixed = dict(s.get("set", {}))

    parameters = []
    for name, p in raw.get("parameters", {}).items():
        parameters.append(_parameter(name, p, where(f"parameters.{name}")))
    sampling = raw.get("sampling", {})
    _only(sampling, {"samples", "seed", "seed_to"}, where("[sampling]"))
    samples = int(sampling.get("samples", 1))
    if samples < 1:
        raise StudyError(f"{where('sampling.samples')}: must be at least 1")
    if any(p.distribution for p in parameters) and "samples" not in sampling:
        raise StudyError(f"{where('sampling.samples')}: random parameters need a number of samples")

    metrics = _metrics(raw.get("metrics", {}), where)
    definition = json.dumps({k: raw[k] for k in ("parameters", "sampling", "metrics") if k in raw}
                            | {"study": {k: v for k, v in s.items() if k not in ("description", "timeout")},
                               "ssv": [_digest(e.rpartition("=")[2]) for e in ssv]},
                            sort_keys=True, default=repr)
    return Study(
        path=path,
        description=str(s.get("description", "")),
        ssp=ssp,
        step=_positive(s.get("step"), where("study.step")),
        stop=_positive(s.get("stop"), where("study.stop")),
        algorithm=algorithm,
        ssv=ssv,
        fixed=fixed,
        timeout=float(s.get("timeout", 300.0)),
        parameters=parameters,
        samples=samples,
        seed=int(sampling.get("seed", 0)),
        seed_targets=list(sampling.get("seed_to", [])),
        metrics=metrics,
        figure=dict(raw.get("figure", {})),
        definition=definition,
    )


def _digest(file: str) -> str:
    return hashlib.sha256(pathlib.Path(file).read_bytes()).hexdigest()


def _only(table: dict, allowed: set[str], where: str) -> None:
    for key in table:
        if key not in allowed:
            raise StudyError(f"{where}: unknown key {key!r} (expected one of {', '.join(sorted(allowed))})")


def _positive(v: Any, where: str) -> float | None:
    if v is None:
        return None
    if not isinstance(v, (int, float)) or not v > 0:
        raise StudyError(f"{where}: must be a positive number, not {v!r}")
    return float(v)


def _parameter(name: str, p: Any, where: str) -> Parameter:
    if not isinstance(p, dict):
        raise StudyError(f"{where}: must be a table")
    _only(p, {"values", "range", "logrange", "distribution", "set", *itertools.chain(*DISTRIBUTIONS.values())}, where)
    targets_raw = p.get("set", [name])
    if isinstance(targets_raw, dict):
        targets = tuple((str(k), float(v)) for k, v in targets_raw.items())
    elif isinstance(targets_raw, list) and targets_raw:
        targets = tuple((str(k), 1.0) for k in targets_raw)
    else:
        raise StudyError(f"{where}.set: a list of COMPONENT.VARIABLE or a table of them with multipliers")
    for target, _ in targets:
        if target.startswith("study.") and target not in RUN_OPTIONS:
            raise StudyError(f"{where}.set: {target!r}: a parameter can set {', '.join(RUN_OPTIONS)} of the run")
        if "." not in target:
            raise StudyError(f"{where}.set: {target!r} is not COMPONENT.VARIABLE")
    kinds = [k for k in ("values", "range", "logrange", "distribution") if k in p]
    if len(kinds) != 1:
        raise StudyError(f"{where}: give exactly one of values, range, logrange, distribution")
    kind = kinds[0]
    if kind == "values":
        values = p["values"]
        if not isinstance(values, list) or not values:
            raise StudyError(f"{where}.values: a non-empty list")
        return Parameter(name, targets, values=tuple(values))
    if kind in ("range", "logrange"):
        r = p[kind]
        if not (isinstance(r, list) and len(r) == 3 and int(r[2]) >= 1):
            raise StudyError(f"{where}.{kind}: [first, last, count]")
        first, last, count = float(r[0]), float(r[1]), int(r[2])
        if kind == "logrange":
            if not (first > 0 and last > 0):
                raise StudyError(f"{where}.logrange: first and last must be positive")
            grid = np.geomspace(first, last, count)
        else:
            grid = np.linspace(first, last, count)
        return Parameter(name, targets, values=tuple(float(v) for v in grid))
    dist = p["distribution"]
    if dist not in DISTRIBUTIONS:
        raise StudyError(f"{where}.distribution: {dist!r} is none of {', '.join(DISTRIBUTIONS)}")
    a, b = DISTRIBUTIONS[dist]
    if a not in p or b not in p:
        raise StudyError(f"{where}: a {dist} distribution needs {a} and {b}")
    return Parameter(name, targets, distribution=dist, arguments=(float(p[a]), float(p[b])))


def load_metrics(table: dict, origin: str = "metrics") -> Metrics:
    """A `[metrics]` table on its own (what `load` does with the study file's)."""
    return _metrics(table, lambda key: f"{origin}: {key}")


def _metrics(m: dict, where) -> Metrics:
    _only(m, {"window", "tracking", "limit", "commands", "observers", "growth"}, where("[metrics]"))
    window = m.get("window", [40.0, 50.0])
    if not (isinstance(window, list) and len(window) == 2 and window[0] < window[1]):
        raise StudyError(f"{where('metrics.window')}: [start, end] with start < end")
    tracking = {k: tuple(v) for k, v in m.get("tracking", PAPER_TRACKING).items()}
    for k, v in tracking.items():
        if len(v) != 2:
            raise StudyError(f"{where(f'metrics.tracking.{k}')}: [signal, reference]")
    limit = m.get("limit", {})
    _only(limit, {"signals", "bound"}, where("metrics.limit"))
    commands = m.get("commands", {})
    _only(commands, {"signals", "saturation"}, where("metrics.commands"))
    observers = {k: tuple(v) for k, v in m.get("observers", {}).items()}
    for k, v in observers.items():
        if len(v) != 2:
            raise StudyError(f"{where(f'metrics.observers.{k}')}: [estimate, truth]")
    growth = m.get("growth")
    if growth is not None:
        _only(growth, {"early", "late", "ratio", "floor_deg"}, where("metrics.growth"))
        growth = {"early": tuple(growth.get("early", [20.0, 30.0])), "late": tuple(growth.get("late", [40.0, 50.0])),
                  "ratio": float(growth.get("ratio", 1.5)), "floor_deg": float(growth.get("floor_deg", 1.0))}
    return Metrics(
        window=(float(window[0]), float(window[1])),
        tracking=tracking,
        limit_signals=tuple(limit.get("signals", [v[0] for v in tracking.values()])),
        limit_bound=float(limit.get("bound", 1.2)),
        commands=tuple(commands.get("signals", PAPER_COMMANDS)),
        saturation=float(commands["saturation"]) if "saturation" in commands else None,
        observers=observers,
        growth=growth,
    )
