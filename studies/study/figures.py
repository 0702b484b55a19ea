"""The figure a study file asks for in its `[figure]` table (docs/studies.md, "Figures").

kinds:
* `map`: a metric over two parameters (`x`, `y`), one panel per value of `panels`; diverged
  cases crossed, growing ones circled; `bounds = true` draws the reduced loop's stability bounds
  (the delay-aware phase-margin bound over t_d, and Eq. (44)'s Routh bound).
* `sweep`: a metric over one parameter `x`, one line per value of `series`; diverged cases
  as crosses at the top of the axis; `bounds = true` marks the bounds at the study's delay.
* `box`: the distribution of a metric (Monte Carlo samples) per value of `group`, one box per
  value of `series`.

The metric `rms_worst_deg` is the largest of the channels' RMS errors of a case.
"""
from __future__ import annotations

import math
import pathlib
import sys

import numpy as np
import pyarrow as pa

from .spec import Study

ROOT = pathlib.Path(__file__).resolve().parents[2]


def draw(study: Study, table: pa.Table, out: pathlib.Path) -> list[pathlib.Path]:
    import matplotlib

    matplotlib.use("Agg")
    fig = study.figure
    kind = fig.get("kind")
    rows = table.to_pylist()
    metric = fig.get("metric", "rms_worst_deg")
    for r in rows:
        r["rms_worst_deg"] = _worst(r, study)
    name = out / fig.get("file", f"{study.path.stem}.png")
    if kind == "map":
        _map(study, rows, metric, fig, name)
    elif kind == "sweep":
        _sweep(study, rows, metric, fig, name)
    elif kind == "box":
        _box(study, rows, metric, fig, name)
    else:
        raise ValueError(f"{study.path.name}: figure.kind {kind!r} is none of map, sweep, box")
    return [name]


def _worst(r: dict, study: Study) -> float:
    vals = [r[f"rms_{ch}_deg"] for ch in study.metrics.tracking]
    return math.nan if any(v is None or math.isnan(v) for v in vals) else max(vals)


def _bounds_module():
    sys.path.insert(0, str(ROOT / "scripts"))
    import actuator_study

    return actuator_study


def _fixed(study: Study, name: str, default: float) -> float:
    return float(study.fixed.get(name, default))


def _title(study: Study, fig: dict) -> str:
    return fig.get("title", study.description)


def _unstable(r: dict) -> bool:
    return r["outcome"] != "ok" or bool(r.get("growing"))


def _map(study: Study, rows: list[dict], metric: str, fig: dict, name: pathlib.Path) -> None:
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    x, y, panels = fig["x"], fig["y"], fig.get("panels")
    keys = sorted({r[panels] for r in rows}) if panels else [None]
    f, axes = plt.subplots(1, len(keys), figsize=(5.2 * len(keys), 4.4), squeeze=False, sharey=True)
    finite = [r[metric] for r in rows if r[metric] is not None and np.isfinite(r[metric]) and r[metric] > 0]
    norm = LogNorm(vmin=min(finite), vmax=max(finite)) if finite else None
    for ax, key in zip(axes[0], keys):
        mine = [r for r in rows if panels is None or r[panels] == key]
        ok = [r for r in mine if not _unstable(r) and r[metric] is not None and np.isfinite(r[metric])]
        sc = ax.scatter([r[x] for r in ok], [r[y] for r in ok], c=[r[metric] for r in ok], norm=norm,
                        cmap="viridis", marker="s", s=fig.get("marker_size", 40))
        grow = [r for r in mine if r["outcome"] == "ok" and r.get("growing")]
        ax.scatter([r[x] for r in grow], [r[y] for r in grow], facecolors="none", edgecolors="tab:orange",
                   marker="o", s=fig.get("marker_size", 40), label="growing")
        div = [r for r in mine if r["outcome"] != "ok"]
        ax.scatter([r[x] for r in div], [r[y] for r in div], c="tab:red", marker="x",
                   s=fig.get("marker_size", 40), label="diverged / failed")
        if fig.get("bounds"):
            _draw_bounds(ax, study, [r[y] for r in mine])
        ax.set_xlabel(x)
        ax.set_title(f"{panels} = {key}" if panels else "")
        ax.legend(loc="upper right", fontsize=7)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel(y)
    if finite:
        f.colorbar(sc, ax=axes[0].tolist(), label=metric)
    f.suptitle(_title(study, fig), fontsize=10)
    f.savefig(name, dpi=110, bbox_inches="tight")
    plt.close(f)


def _draw_bounds(ax, study: Study, delays: list[float]) -> None:
    a = _bounds_module()
    k1 = _fixed(study, "controller.roll.k1", a.K1)
    k2 = _fixed(study, "controller.roll.k2", a.K2)
    tds = np.linspace(max(min(delays), 0.0), max(delays), 40)
    ax.plot([a.delay_aware_bound(k1, k2, td) for td in tds], tds, "k-", lw=1.2,
            label="reduced: phase margin 0")
    ax.axvline(a.routh_bound(k1, k2), color="k", ls="--", lw=1.0, label="reduced: Routh, Eq. (44)")


def _sweep(study: Study, rows: list[dict], metric: str, fig: dict, name: pathlib.Path) -> None:
    import matplotlib.pyplot as plt

    x, series = fig["x"], fig.get("series")
    keys = sorted({r[series] for r in rows}) if series else [None]
    f, ax = plt.subplots(figsize=(6.4, 4.2))
    for key in keys:
        mine = sorted((r for r in rows if series is None or r[series] == key), key=lambda r: r[x])
        ok = [r for r in mine if not _unstable(r) and r[metric] is not None and np.isfinite(r[metric])]
        line, = ax.plot([r[x] for r in ok], [r[metric] for r in ok], "o-", ms=3,
                        label=str(key) if series else metric)
        bad = [r for r in mine if _unstable(r)]
        if bad:
            ax.plot([r[x] for r in bad], [1.0] * len(bad), "x", color=line.get_color(), ms=7,
                    transform=ax.get_xaxis_transform(), clip_on=False)
    if fig.get("bounds"):
        a = _bounds_module()
        td = _fixed(study, "plant.t_d", a.T_D)
        ax.axvline(a.delay_aware_bound(a.K1, a.K2, td), color="k", lw=1.0, label=f"phase margin 0 (t_d = {td} s)")
        ax.axvline(a.routh_bound(a.K1, a.K2), color="k", ls="--", lw=1.0, label="Routh, Eq. (44)")
    ax.set_xscale(fig.get("xscale", "linear"))
    ax.set_yscale(fig.get("yscale", "log"))
    ax.set_xlabel(x)
    ax.set_ylabel(metric)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, title=series or None)
    ax.set_title(_title(study, fig) + "\n(x at the top: diverged, failed or growing)", fontsize=9)
    f.savefig(name, dpi=110, bbox_inches="tight")
    plt.close(f)


def _box(study: Study, rows: list[dict], metric: str, fig: dict, name: pathlib.Path) -> None:
    import matplotlib.pyplot as plt

    group, series = fig["group"], fig.get("series")
    groups = sorted({r[group] for r in rows})
    keys = sorted({r[series] for r in rows}) if series else [None]
    f, ax = plt.subplots(figsize=(7.0, 4.2))
    width = 0.8 / len(keys)
    for j, key in enumerate(keys):
        data, pos = [], []
        for i, g in enumerate(groups):
            vals = [r[metric] for r in rows if r[group] == g and (series is None or r[series] == key)
                    and not _unstable(r) and r[metric] is not None and np.isfinite(r[metric])]
            data.append(vals if vals else [math.nan])
            pos.append(i + (j - (len(keys) - 1) / 2) * width)
        b = ax.boxplot(data, positions=pos, widths=width * 0.9, patch_artist=True, showfliers=True)
        color = plt.rcParams["axes.prop_cycle"].by_key()["color"][j % 10]
        for patch in b["boxes"]:
            patch.set_facecolor(color)
            patch.set_alpha(0.6)
        ax.plot([], [], "s", color=color, label=str(key))
    ax.set_xticks(range(len(groups)), [str(g) for g in groups])
    ax.set_xlabel(group)
    ax.set_ylabel(metric)
    ax.set_yscale(fig.get("yscale", "log"))
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, title=series)
    ax.set_title(_title(study, fig), fontsize=9)
    f.savefig(name, dpi=110, bbox_inches="tight")
    plt.close(f)
