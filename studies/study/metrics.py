"""The metrics of one run, from the signals ssprun recorded (docs/studies.md, "Metrics").

Every column a study writes is named here, so that every row has the same columns whatever
happened to its case: a metric that cannot be computed (the run stopped early, the plant gives
no truth) is NaN, never missing.
"""
from __future__ import annotations

import math

import numpy as np

from .spec import Metrics

RAD_TO_DEG = 180.0 / math.pi


def columns(m: Metrics) -> list[str]:
    """The metric columns of a study, in order."""
    cols = []
    for ch in m.tracking:
        cols += [f"rms_{ch}_deg", f"peak_{ch}_deg", f"peak_{ch}_all_deg"]
    if m.growth is not None:
        cols += [f"growth_{ch}" for ch in m.tracking] + ["growing"]
    cols += [f"peak_{_short(s)}" for s in m.commands]
    if m.commands:
        cols += ["peak_command"]
    if m.saturation is not None:
        cols += ["saturated"]
    cols += [f"rms_{name}" for name in [*m.observers, *m.absent_observers]]
    return cols


def _short(signal: str) -> str:
    return signal.rpartition(".")[2]


def compute(m: Metrics, data: np.ndarray | None, stop: float) -> dict[str, float | bool]:
    """The metrics from `data` (a structured array: `time` and one field per signal).

    `stop` is the run's intended stop time: the window metrics are NaN when the run ended before
    the window did, because an RMS over part of a window is not the same metric."""
    out: dict[str, float | bool] = {c: math.nan for c in columns(m)}
    if m.growth is not None:
        out["growing"] = False
    if m.saturation is not None:
        out["saturated"] = False
    if data is None or len(data) == 0:
        return out
    t = data["time"]
    complete = t[-1] >= min(m.window[1], stop) - 1e-9
    in_window = (t >= m.window[0] - 1e-9) & (t <= m.window[1] + 1e-9)
    for ch, (signal, reference) in m.tracking.items():
        err = (data[reference] - data[signal]) * RAD_TO_DEG
        out[f"peak_{ch}_all_deg"] = _peak(err)
        if complete and in_window.any():
            w = err[in_window]
            out[f"rms_{ch}_deg"] = float(np.sqrt(np.mean(w * w)))
            out[f"peak_{ch}_deg"] = _peak(w)
        if m.growth is not None:
            out[f"growth_{ch}"] = _growth(t, err, m.growth, complete)
    if m.growth is not None:
        floor = m.growth["floor_deg"]
        out["growing"] = any(
            out[f"growth_{ch}"] > m.growth["ratio"]
            and _peak(((data[r] - data[s]) * RAD_TO_DEG)[_mask(t, m.growth["late"])]) > floor
            for ch, (s, r) in m.tracking.items()
        )
    peaks = []
    for s in m.commands:
        p = _peak(data[s])
        out[f"peak_{_short(s)}"] = p
        peaks.append(p)
    if peaks:
        out["peak_command"] = max(peaks)
        if m.saturation is not None:
            out["saturated"] = bool(max(peaks) > m.saturation)
    for name, (estimate, truth) in m.observers.items():
        if complete and in_window.any():
            d = (data[estimate] - data[truth])[in_window]
            out[f"rms_{name}"] = float(np.sqrt(np.mean(d * d)))
    return out


def _peak(x: np.ndarray) -> float:
    """max |x|; NaN if any value is not finite (a peak over a broken signal means nothing)."""
    if len(x) == 0:
        return math.nan
    a = np.abs(x)
    return float(a.max()) if np.isfinite(a).all() else math.nan


def _mask(t: np.ndarray, window: tuple[float, float]) -> np.ndarray:
    return (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)


def _growth(t: np.ndarray, err: np.ndarray, g: dict, complete: bool) -> float:
    """Peak |e| over the late window divided by the peak over the early one."""
    early, late = _mask(t, g["early"]), _mask(t, g["late"])
    if not (complete and early.any() and late.any()):
        return math.nan
    a, b = _peak(err[early]), _peak(err[late])
    return b / a if a > 0 else math.inf
