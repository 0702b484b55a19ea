#!/usr/bin/env python3
"""Actuator study (the paper's Section 5.2, Figs. 11-14): the proposed controller (Eq. 30) against
the reduced controller (Eq. 41, designed without the actuator) for actuator time constants T_a.

Every run is the paper's Section 5 scenario (the FMUs' defaults: d_tau = (0.05, -0.05, 0.05) N m,
t_d = 0.04 s, k = (2, 8, 10), the paper's reference, 50 s), driven through the packaged FMUs by
scripts/cosim.py, with `T_a` set to the same value on the plant and on the controller.

Verdict (stable / unstable) of one run:

  unstable (a) if the run was stopped before its end: a tracking error |e| exceeded 90 deg, a signal
               became non-finite, or an FMU refused a step (the plant does at gimbal lock); or
           (b) if on some channel the peak |e| over its late window exceeds GROWTH (1.5) times the
               peak |e| over its early window AND exceeds FLOOR_DEG (1 deg);
  stable otherwise.
  Windows (early -> late) for the 50 s scenario: roll and pitch 20-30 s -> 40-50 s, yaw 34-42 s -> 42-50 s.

Why (b): each pair of windows holds no reference step (16 s, 32 s) and sees the channel's own
reference shifted by whole periods (phi_d = 0; theta_d has a 10 s period; psi_d is a sine of period
8 s from 32 s). In a stable loop the error over the later window is then the same periodic response or
a decayed transient (ratio <= ~1); a ratio above 1.5 means a mode that grows by more than 50 % within
8-20 s, which a growing oscillation shows long before it reaches 90 deg. The match is not exact: the
channels are coupled (roll has no reference of its own and is driven by the pitch and yaw motion, so
its error rises from ~2e-4 deg over 20-30 s, yaw constant, to ~1e-2 deg over 40-50 s, yaw a sine:
ratios up to ~60 on stable runs), and 1e-4 deg errors chatter. The absolute floor of 1 deg keeps such
ratios of small errors from counting; a divergence worth the name is well above 1 deg by the last
window. (Comparing yaw over 20-30 s with 40-50 s would add the same problem for yaw.) For another
--stop the windows are shifted with the end of the run (roll, pitch: the last 10 s and the 10 s 20 s
before; yaw: the last 8 s and the 8 s before, if stop >= 48 s, else as roll); runs shorter than 30 s
use the last two thirds split in two for every channel (e.g. 5-10 s -> 10-15 s for 15 s).
The RMS is over the last 10 s (the paper's 40-50 s).

Stability bounds of the reduced loop (per channel, linear, J cancels):
  Routh, Eq. (44):  T_a < 1/k1 + 1/k2   (0.625 s for k1 = 2, k2 = 8);
  delay-aware:      the T_a where the phase margin of
                        L(s) = (k1 k2 + (k1 + k2) s) e^(-s t_d) / ((T_a s + 1) s^2)
                    reaches zero. |L(jw)| decreases monotonically, so the gain crossover w_c is the one
                    root of log|L(jw)| = 0 (brentq over log w); PM = 180 deg + arg L(j w_c), the phase
                    taken as the sum of the factors' phases (numerator in (0, 90) deg, lag in (-90, 0)
                    deg, -180 deg for s^2, -w t_d for the delay), so it is unwrapped by construction
                    and checked against numpy's angle of L modulo 360 deg; then brentq over T_a for
                    PM = 0. With t_d = 0 it equals the Routh bound.

Outputs in --out: actuator_study.csv, actuator_study.md and the figures actuator_fig11_roll.png,
actuator_fig12_pitch.png, actuator_fig13_yaw.png (both controllers' errors for a few T_a),
actuator_fig14_proposed.png (the proposed controller for every T_a), actuator_rms_vs_Ta.png and
actuator_phase_margin.png. Progress (one line per run) goes to stderr.
"""
from __future__ import annotations

import argparse
import csv
import math
import pathlib
import sys
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim  # noqa: E402

ROOT = cosim.ROOT
TA_GRID = (0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7)
FIGURE_TA = (0.1, 0.3, 0.5)
#: Label -> controller `mode` item name.
CONTROLLERS = {"proposed (Eq. 30)": "proposed", "reduced (Eq. 41)": "reduced"}
PROPOSED, REDUCED = list(CONTROLLERS)
AXES = cosim.AXES
DIVERGENCE_DEG = 90.0
GROWTH = 1.5
FLOOR_DEG = 1.0
#: The paper's gains and delay; main() reads the values the FMUs actually use.
K1, K2, T_D = 2.0, 8.0, 0.04


# --------------------------------------------------------------------------- stability bounds
def loop_gain(w: float, T_a: float, k1: float = K1, k2: float = K2, t_d: float = T_D) -> complex:
    """L(jw) of the reduced loop."""
    s = 1j * w
    return (k1 * k2 + (k1 + k2) * s) * np.exp(-s * t_d) / ((T_a * s + 1.0) * s**2)


def gain_crossover(T_a: float, k1: float = K1, k2: float = K2, t_d: float = T_D) -> float:
    """The frequency w_c (rad/s) where |L(j w_c)| = 1 (unique: |L(jw)| falls monotonically)."""
    f = lambda lw: math.log(abs(loop_gain(math.exp(lw), T_a, k1, k2, t_d)))  # noqa: E731
    return math.exp(brentq(f, math.log(1e-6), math.log(1e6), xtol=1e-14, rtol=1e-15))


def phase_deg(w: float, T_a: float, k1: float = K1, k2: float = K2, t_d: float = T_D) -> float:
    """arg L(jw) in degrees, continuous in w (sum of the factors' phases), checked against np.angle."""
    ph = (math.atan2((k1 + k2) * w, k1 * k2)  # zero at -k1 k2/(k1 + k2): in (0, pi/2)
          - math.atan(T_a * w)  # actuator lag: in (-pi/2, 0)
          - math.pi  # double integrator
          - w * t_d)  # transport delay
    L = loop_gain(w, T_a, k1, k2, t_d)
    wrapped = (ph - np.angle(L) + math.pi) % (2 * math.pi) - math.pi
    assert abs(wrapped) < 1e-9, "phase sum disagrees with angle(L)"
    return math.degrees(ph)


def phase_margin_deg(T_a: float, k1: float = K1, k2: float = K2, t_d: float = T_D) -> float:
    """Phase margin of L (deg): 180 + arg L(j w_c)."""
    return 180.0 + phase_deg(gain_crossover(T_a, k1, k2, t_d), T_a, k1, k2, t_d)


def routh_bound(k1: float = K1, k2: float = K2) -> float:
    """Eq. (44): the reduced loop without delay is stable iff T_a < 1/k1 + 1/k2."""
    return 1.0 / k1 + 1.0 / k2


def delay_aware_bound(k1: float = K1, k2: float = K2, t_d: float = T_D) -> float:
    """The smallest T_a > 0 where the phase margin of L reaches zero (s)."""
    pm = lambda T: phase_margin_deg(T, k1, k2, t_d)  # noqa: E731
    grid = np.linspace(1e-4, 2.0 * routh_bound(k1, k2), 401)
    vals = [pm(T) for T in grid]
    if vals[0] <= 0:
        raise ValueError(f"no positive phase margin even at T_a = {grid[0]} s (t_d = {t_d} s)")
    i = next(i for i, v in enumerate(vals) if v <= 0)
    if vals[i] == 0.0:
        return float(grid[i])
    return float(brentq(pm, grid[i - 1], grid[i], xtol=1e-13, rtol=1e-15))


# --------------------------------------------------------------------------- runs and verdict
@dataclass
class Run:
    controller: str
    T_a: float
    stop: float
    time: np.ndarray
    err: np.ndarray  # tracking errors x1d - x1 (deg), columns roll, pitch, yaw
    diverged_at: float | None
    wall_time: float

    def window(self, t0: float, t1: float) -> np.ndarray:
        sel = (self.time >= t0 - 1e-9) & (self.time <= t1 + 1e-9)
        return self.err[sel]

    def rms(self, t0: float, t1: float) -> np.ndarray:
        e = self.window(t0, t1)
        return np.sqrt(np.mean(e**2, axis=0)) if len(e) else np.full(3, np.nan)

    def peak(self, t0: float = 0.0, t1: float = math.inf) -> np.ndarray:
        e = self.window(t0, t1)
        return np.max(np.abs(e), axis=0) if len(e) else np.full(3, np.nan)

    def stop_reason(self) -> str:
        if self.diverged_at is None:
            return ""
        last = self.err[-1]
        if not np.all(np.isfinite(last)):
            return "non-finite signal"
        if np.any(np.abs(last) > DIVERGENCE_DEG):
            return f"|e| > {DIVERGENCE_DEG:g} deg"
        return "FMU refused a step"


Window = tuple[float, float]


def rms_window(stop: float) -> Window:
    """The metric's window: the last 10 s (the paper's 40-50 s)."""
    return (max(0.0, stop - 10.0), stop)


def growth_windows(stop: float) -> list[tuple[Window, Window]]:
    """Per channel (roll, pitch, yaw), the (early, late) windows of the growth test (module docstring)."""
    if stop < 30.0:
        return [((stop / 3.0, 2.0 * stop / 3.0), (2.0 * stop / 3.0, stop))] * 3
    rp = ((stop - 30.0, stop - 20.0), (stop - 10.0, stop))
    yaw = ((stop - 16.0, stop - 8.0), (stop - 8.0, stop)) if stop >= 48.0 else rp
    return [rp, rp, yaw]


def describe_windows(stop: float) -> str:
    w = growth_windows(stop)
    f = lambda x: f"{x[0][0]:g}-{x[0][1]:g} s -> {x[1][0]:g}-{x[1][1]:g} s"  # noqa: E731
    if w[0] == w[2]:
        return f"all channels {f(w[0])}"
    return f"roll, pitch {f(w[0])}; yaw {f(w[2])}"


@dataclass
class Verdict:
    stable: bool
    reason: str
    growth: np.ndarray  # peak(late) / peak(early) per channel (nan when not reached)
    peak_early: np.ndarray
    peak_late: np.ndarray

    def __str__(self) -> str:
        return ("stable" if self.stable else "UNSTABLE") + (f" ({self.reason})" if self.reason else "")


def verdict(run: Run, windows: list[tuple[Window, Window]] | None = None,
            growth: float = GROWTH, floor_deg: float = FLOOR_DEG) -> Verdict:
    """The module docstring's definition: stopped early, or on a channel a late-window peak |e| above
    ``growth`` x the early-window peak and above ``floor_deg``. ``windows``: per channel (early, late),
    default ``growth_windows(run.stop)``."""
    windows = windows or growth_windows(run.stop)
    nan = np.full(3, np.nan)
    if run.diverged_at is not None:
        return Verdict(False, f"stopped at {run.diverged_at:.2f} s: {run.stop_reason()}", nan, nan, nan)
    end = max(late[1] for _, late in windows)
    if run.time[-1] < end - 1e-9:
        raise ValueError(f"run ends at {run.time[-1]} s, before the end of the growth windows ({end} s)")
    p_early = np.array([run.peak(*windows[i][0])[i] for i in range(3)])
    p_late = np.array([run.peak(*windows[i][1])[i] for i in range(3)])
    ratio = p_late / np.maximum(p_early, 1e-300)
    bad = [i for i in range(3) if p_late[i] > growth * p_early[i] and p_late[i] > floor_deg]
    if bad:
        what = ", ".join(f"{AXES[i]} {p_early[i]:.3g} -> {p_late[i]:.3g} deg" for i in bad)
        return Verdict(False, f"growing peak |e|: {what}", ratio, p_early, p_late)
    return Verdict(True, "", ratio, p_early, p_late)


def simulate(controller: str, T_a: float, step: float, stop: float) -> Run:
    """One closed-loop run of the three FMUs, T_a on both the controller and the plant."""
    mode = cosim.MODES[CONTROLLERS[controller]]
    r = cosim.run_closed_loop(step, stop, controller={"mode": mode, "T_a": T_a}, plant={"T_a": T_a},
                              divergence_deg=DIVERGENCE_DEG)
    return Run(controller, T_a, stop, r.time, r.error_deg(), r.diverged_at, r.wall_time)


def fmu_defaults() -> dict[str, float]:
    """The gains and delay the FMUs use by default, read from their model descriptions."""
    from fmpy import read_model_description

    ctl = {v.name: v.start for v in read_model_description(str(cosim.fmu_path("HosmdoAttitudeController"))).modelVariables}
    plt = {v.name: v.start for v in read_model_description(str(cosim.fmu_path("QuadrotorAttitudePlant"))).modelVariables}
    k1 = {float(ctl[f"{a}.k1"]) for a in AXES}
    k2 = {float(ctl[f"{a}.k2"]) for a in AXES}
    if len(k1) != 1 or len(k2) != 1:
        raise SystemExit(f"channels have different gains (k1 {k1}, k2 {k2}): the bounds here assume one set")
    return {"k1": k1.pop(), "k2": k2.pop(), "t_d": float(plt["t_d"]), "t_d_controller": float(ctl["t_d"])}


# --------------------------------------------------------------------------- output
def table_rows(runs: list[Run]) -> tuple[list[str], list[list[str]]]:
    late = rms_window(runs[0].stop)
    head = (["T_a (s)", "controller"]
            + [f"RMS{late[0]:g}-{late[1]:g} {a}" for a in AXES]
            + [f"peak {a}" for a in AXES]
            + ["growth", "verdict"])
    rows = []
    for r in runs:
        v = verdict(r)
        rms = r.rms(*late) if r.diverged_at is None else np.full(3, np.nan)
        rows.append([f"{r.T_a:g}", r.controller]
                    + [f"{x:.4g}" if np.isfinite(x) else "-" for x in rms]
                    + [f"{x:.4g}" for x in r.peak()]
                    + [f"{np.nanmax(v.growth):.3g}" if np.any(np.isfinite(v.growth)) else "-", str(v)])
    return head, rows


def text_table(head: list[str], rows: list[list[str]]) -> str:
    w = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(head)]
    line = lambda cells: "  ".join(c.rjust(w[i]) if i != 1 and i != len(w) - 1 else c.ljust(w[i])  # noqa: E731
                                   for i, c in enumerate(cells)).rstrip()
    return "\n".join([line(head), line(["-" * x for x in w])] + [line(r) for r in rows])


def markdown_table(head: list[str], rows: list[list[str]]) -> str:
    out = ["| " + " | ".join(head) + " |", "|" + "|".join("---" for _ in head) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def plots(runs: list[Run], out: pathlib.Path, bounds: dict, k: dict, sim_limit: float | None) -> list[pathlib.Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by = {(r.controller, r.T_a): r for r in runs}
    tas = sorted({r.T_a for r in runs})
    written = []
    colors = {PROPOSED: "tab:blue", REDUCED: "tab:red"}

    # Figs. 11-13: per channel, both controllers for a few T_a (own y scale per controller).
    fig_tas = [t for t in FIGURE_TA if t in tas] or tas[:3]
    for i, (axis, sym, num) in enumerate(zip(AXES, (r"\tilde\phi", r"\tilde\theta", r"\tilde\psi"), (11, 12, 13))):
        fig, axs = plt.subplots(len(fig_tas), 2, figsize=(11, 2.6 * len(fig_tas)), sharex=True, squeeze=False)
        for row, ta in enumerate(fig_tas):
            for col, c in enumerate((PROPOSED, REDUCED)):
                ax = axs[row][col]
                r = by.get((c, ta))
                if r is None:
                    continue
                ax.plot(r.time, r.err[:, i], color=colors[c], lw=0.8)
                v = verdict(r)
                ax.set_title(f"{c}, T_a = {ta:g} s: {'stable' if v.stable else 'unstable'}", fontsize=9)
                if r.diverged_at is not None:
                    ax.axvline(r.diverged_at, color="k", ls=":", lw=0.8)
                ax.set_ylabel(f"${sym}$ (deg)")
                ax.grid(True, alpha=0.4)
        for ax in axs[-1]:
            ax.set_xlabel("time (s)")
            ax.set_xlim(0, runs[0].stop)
        fig.suptitle(f"Tracking error ${sym}$: proposed vs reduced controller (cf. Fig. {num})")
        fig.tight_layout()
        p = out / f"actuator_fig{num}_{axis}.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)

    # Fig. 14: the proposed controller for every T_a.
    fig, axs = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    cmap = plt.get_cmap("viridis")
    for j, ta in enumerate(tas):
        r = by.get((PROPOSED, ta))
        if r is None:
            continue
        for i in range(3):
            axs[i].plot(r.time, r.err[:, i], color=cmap(j / max(1, len(tas) - 1)), lw=0.7, label=f"T_a = {ta:g} s")
    for i, sym in enumerate((r"\tilde\phi", r"\tilde\theta", r"\tilde\psi")):
        axs[i].set_ylabel(f"${sym}$ (deg)")
        axs[i].grid(True, alpha=0.4)
    axs[0].legend(fontsize=7, ncol=3)
    axs[-1].set_xlabel("time (s)")
    fig.suptitle("Proposed controller (Eq. 30) for different T_a (cf. Fig. 14)")
    fig.tight_layout()
    p = out / "actuator_fig14_proposed.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    written.append(p)

    # RMS vs T_a, log y; unstable runs marked on top.
    late = rms_window(runs[0].stop)
    fig, axs = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for i, axis in enumerate(AXES):
        ax = axs[i]
        for c in (PROPOSED, REDUCED):
            xs, ys, xu = [], [], []
            for ta in tas:
                r = by.get((c, ta))
                if r is None:
                    continue
                if verdict(r).stable:
                    xs.append(ta)
                    ys.append(r.rms(*late)[i])
                else:
                    xu.append(ta)
            ax.semilogy(xs, ys, "o-", color=colors[c], label=c, ms=4)
            if xu:
                ax.plot(xu, [0.97] * len(xu), "x", color=colors[c], ms=8, transform=ax.get_xaxis_transform(),
                        label=f"{c}: unstable")
        ax.axvline(bounds["routh"], color="k", ls="--", lw=0.8, label=f"Routh (44): {bounds['routh']:.3f} s")
        ax.axvline(bounds["delay"], color="k", ls="-.", lw=0.8, label=f"PM = 0 (t_d = {k['t_d']:g} s): {bounds['delay']:.3f} s")
        ax.set_title(axis)
        ax.set_xlabel("T_a (s)")
        ax.grid(True, which="both", alpha=0.4)
    axs[0].set_ylabel(f"RMS error {late[0]:g}-{late[1]:g} s (deg)")
    axs[0].legend(fontsize=7)
    fig.suptitle("RMS tracking error vs actuator time constant")
    fig.tight_layout()
    p = out / "actuator_rms_vs_Ta.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    written.append(p)

    # Phase margin of the reduced loop vs T_a.
    fig, ax = plt.subplots(figsize=(8, 4.5))
    grid = np.linspace(0.01, max(0.8, 1.1 * max(tas)), 300)
    ax.plot(grid, [phase_margin_deg(t, k["k1"], k["k2"], k["t_d"]) for t in grid], "k-",
            label=f"PM, t_d = {k['t_d']:g} s")
    ax.plot(grid, [phase_margin_deg(t, k["k1"], k["k2"], 0.0) for t in grid], "k:", label="PM, t_d = 0")
    ax.axhline(0, color="gray", lw=0.8)
    ax.axvline(bounds["routh"], color="tab:purple", ls="--", label=f"Routh bound (44): {bounds['routh']:.3f} s")
    ax.axvline(bounds["delay"], color="tab:orange", ls="-.", label=f"delay-aware bound: {bounds['delay']:.3f} s")
    for ta in tas:
        r = by.get((REDUCED, ta))
        if r is None:
            continue
        st = verdict(r).stable
        ax.plot(ta, phase_margin_deg(ta, k["k1"], k["k2"], k["t_d"]), "o" if st else "x",
                color="tab:green" if st else "tab:red", ms=7)
    ax.plot([], [], "o", color="tab:green", label="simulation: reduced stable")
    ax.plot([], [], "x", color="tab:red", label="simulation: reduced unstable")
    if sim_limit is not None:
        ax.axvline(sim_limit, color="tab:red", lw=0.6, alpha=0.6,
                   label=f"smallest unstable T_a simulated: {sim_limit:g} s")
    ax.set_xlabel("T_a (s)")
    ax.set_ylabel("phase margin (deg)")
    ax.set_title(r"Reduced loop $L(s) = (k_1k_2 + (k_1+k_2)s)e^{-st_d}/((T_as+1)s^2)$")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8)
    fig.tight_layout()
    p = out / "actuator_phase_margin.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    written.append(p)
    return written


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--step", type=float, default=1e-3, help="communication step (s)")
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out", help="folder for the table and figures")
    ap.add_argument("--stop", type=float, default=50.0, help="simulated time per run (s)")
    ap.add_argument("--ta", type=float, nargs="+", default=list(TA_GRID), help="the T_a grid (s)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    k = fmu_defaults()
    if k["t_d"] != k["t_d_controller"]:
        print(f"note: plant t_d {k['t_d']} s, controller t_d {k['t_d_controller']} s", file=sys.stderr)
    bounds = {"routh": routh_bound(k["k1"], k["k2"]), "delay": delay_aware_bound(k["k1"], k["k2"], k["t_d"]),
              "delay_free": delay_aware_bound(k["k1"], k["k2"], 0.0)}

    runs: list[Run] = []
    n = len(args.ta) * len(CONTROLLERS)
    for ta in args.ta:
        for c in CONTROLLERS:
            r = simulate(c, ta, args.step, args.stop)
            runs.append(r)
            print(f"[{len(runs):2d}/{n}] {c:17s} T_a = {ta:<5g} s: {r.time[-1]:6.2f} s simulated in "
                  f"{r.wall_time:5.2f} s wall, {verdict(r)}", file=sys.stderr, flush=True)

    late = rms_window(args.stop)
    head, rows = table_rows(runs)
    print(f"Actuator study: the paper's scenario, T_a on plant and controller, step {args.step:g} s, {args.stop:g} s")
    print(f"Verdict: UNSTABLE if the run stopped early (|e| > {DIVERGENCE_DEG:g} deg, a non-finite signal, or an "
          f"FMU refusing a step),\n  or if on a channel the peak |e| over a late window > {GROWTH:g} x the peak over "
          f"an early one with the same reference\n  and > {FLOOR_DEG:g} deg ({describe_windows(args.stop)}); "
          "stable otherwise.")
    print(f"RMS over {late[0]:g}-{late[1]:g} s and peak |e| over the whole run, per channel, in deg; 'growth' = the "
          "largest peak ratio of the two windows over the channels; '-' = the run did not reach the window.\n")
    print(text_table(head, rows))

    reduced = [r for r in runs if r.controller == REDUCED]
    unstable = sorted(r.T_a for r in reduced if not verdict(r).stable)
    stable = sorted(r.T_a for r in reduced if verdict(r).stable)
    sim_limit = unstable[0] if unstable else None
    below = [t for t in stable if sim_limit is None or t < sim_limit]
    prop_unstable = sorted(r.T_a for r in runs if r.controller == PROPOSED and not verdict(r).stable)

    lines = [
        f"Stability bounds of the reduced loop (k1 = {k['k1']:g}, k2 = {k['k2']:g}, from the controller FMU; "
        f"t_d = {k['t_d']:g} s, from the plant FMU):",
        f"  Routh, Eq. (44): T_a < 1/k1 + 1/k2 = {bounds['routh']:.6f} s",
        f"  delay-aware (phase margin of L = 0), t_d = {k['t_d']:g} s: T_a < {bounds['delay']:.6f} s "
        f"(w_c = {gain_crossover(bounds['delay'], k['k1'], k['k2'], k['t_d']):.4f} rad/s)",
        f"  check: the same with t_d = 0 gives {bounds['delay_free']:.9f} s "
        f"({'equals' if abs(bounds['delay_free'] - bounds['routh']) < 1e-6 else 'DIFFERS FROM'} Routh)",
        "  phase margin of L (deg) on the grid: "
        + ", ".join(f"{t:g}: {phase_margin_deg(t, k['k1'], k['k2'], k['t_d']):+.1f}" for t in args.ta),
        "",
        "Simulation, reduced (Eq. 41): "
        + (f"smallest unstable T_a of the grid = {sim_limit:g} s"
           + (f" (largest stable below it: {max(below):g} s)" if below else "")
           if sim_limit is not None else "stable for every T_a of the grid"),
        f"  against the bounds: Routh {bounds['routh']:.3f} s, delay-aware {bounds['delay']:.3f} s"
        + (f" -> the simulated limit lies in ({max(below) if below else 0:g}, {sim_limit:g}] s"
           if sim_limit is not None else ""),
        "Simulation, proposed (Eq. 30): "
        + ("stable for every T_a of the grid" if not prop_unstable else f"UNSTABLE at T_a = {prop_unstable}"),
    ]
    print("\n" + "\n".join(lines))

    csv_path = args.out / "actuator_study.csv"
    with csv_path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["T_a_s", "controller"]
                   + [f"rms_{late[0]:g}_{late[1]:g}_{a}_deg" for a in AXES]
                   + [f"peak_{a}_deg" for a in AXES]
                   + [f"peak_early_{a}_deg" for a in AXES]
                   + [f"peak_late_{a}_deg" for a in AXES]
                   + ["stable", "verdict", "stopped_at_s", "wall_s", "phase_margin_reduced_loop_deg"])
        for r in runs:
            v = verdict(r)
            rms = r.rms(*late) if r.diverged_at is None else np.full(3, np.nan)
            w.writerow([r.T_a, r.controller] + [f"{x:.6g}" for x in rms] + [f"{x:.6g}" for x in r.peak()]
                       + [f"{x:.6g}" for x in v.peak_early] + [f"{x:.6g}" for x in v.peak_late]
                       + [int(v.stable), str(v), "" if r.diverged_at is None else r.diverged_at, f"{r.wall_time:.3f}",
                          f"{phase_margin_deg(r.T_a, k['k1'], k['k2'], k['t_d']):.4f}"])
    md_path = args.out / "actuator_study.md"
    md_path.write_text(
        "# Actuator study (Section 5.2)\n\n"
        f"Step {args.step:g} s, {args.stop:g} s, T_a on plant and controller, the paper's scenario otherwise.\n\n"
        f"Verdict: unstable if the run stopped early (|e| > {DIVERGENCE_DEG:g} deg, non-finite signal, FMU refusing "
        f"a step) or if on a channel the peak |e| over a late window > {GROWTH:g} x the peak over an early one "
        f"with the same reference and > {FLOOR_DEG:g} deg ({describe_windows(args.stop)}).\n\n"
        + f"RMS over {late[0]:g}-{late[1]:g} s and peak |e| over the run per channel (deg); growth = the largest "
          "late/early peak ratio over the channels (the CSV has the peaks; early/late windows as above).\n\n"
        + markdown_table(head, rows) + "\n\n```\n" + "\n".join(lines) + "\n```\n")

    figs = plots(runs, args.out, bounds, k, sim_limit)
    print("\nwrote " + ", ".join(str(p) for p in [csv_path, md_path, *figs]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
