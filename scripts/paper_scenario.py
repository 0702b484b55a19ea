#!/usr/bin/env python3
"""The paper's Section 5 scenario, run through the three packaged FMUs.

Couples AttitudeReference, HosmdoAttitudeController and QuadrotorAttitudePlant in the
Gauss-Seidel order of ``cosim.py`` (the controller's command at t_k is computed from the
samples of t_k), run by the native master ``ssprun`` on the SSP (``--master fmpy``: by
cosim.py's FMPy loop itself; both give the same numbers bit for bit), with the paper's
parameter set (the FMUs' defaults) and the disturbance d_tau = (0.05, -0.05, 0.05) N m, for
both controllers and every discretization, and

* prints Table 2 beside the paper's values (RMS of the tracking errors over 40-50 s, deg);
* reproduces the paper's explicit-Euler figures at a 0.1 ms step (median and spread of five
  runs with theta_0 perturbed by 1e-9 rad, since explicit Euler is chaotic at that level);
* prints how well the observers track the true disturbances the plant reports;
* writes figures like the paper's: the reference (Fig. 3), the tracking errors of both
  controllers (Fig. 4), each estimate with its true value and the estimation error (Figs. 5-10);
* prints a second table: each controller preset of presets/controller (docs/presets.md) in the
  paper's scenario without noise, with the plant's sensor noise and with its gusts.

``--noise SIGMA`` adds seeded Gaussian noise to what the controller measures (angles SIGMA rad,
rates 10 SIGMA rad/s, torques SIGMA N m).
"""
from __future__ import annotations

import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim  # noqa: E402
import plant_contract  # noqa: E402
import ssprun_master  # noqa: E402
import tune  # noqa: E402

PAPER_PROPOSED = np.array([0.0024, 0.0010, 0.0015])
PAPER_CMUDE = np.array([0.3338, 0.0947, 0.0793])
CONTROLLERS = [("proposed (Eq. 30)", "proposed"), ("reduced (Eq. 41)", "reduced")]


#: Which master runs the closed loop: "ssprun" (scripts/ssprun_master.py) or "fmpy" (cosim.py).
MASTER = "ssprun"
#: The plant FMU (None: ours); --plant runs any plant that keeps docs/plant-contract.md.
PLANT_FMU = None


def closed_loop(tracking_only: bool = False, **options) -> cosim.Result:
    """The paper's scenario (50 s) in the chosen master, around the chosen plant."""
    if MASTER == "ssprun":
        return ssprun_master.run_closed_loop(stop=50.0, tracking_only=tracking_only, plant_fmu=PLANT_FMU, **options)
    return cosim.run_closed_loop(stop=50.0, plant_fmu=PLANT_FMU, **options)


def run(mode: str, disc: str, step: float, noise: float, seed: int, progress: bool, plant=None,
        tracking_only: bool = False):
    controller = {"mode": cosim.MODES[mode], "discretization": cosim.DISCRETIZATIONS[disc]}
    return closed_loop(step=step, controller=controller, plant=plant, noise=noise, seed=seed, progress=progress,
                       tracking_only=tracking_only)


def fmt(x: np.ndarray) -> str:
    return "  ".join(f"{v:10.6f}" if v >= 1e-3 else f"{v:10.2e}" for v in x)


def print_table2(results: dict, step: float, noise: float) -> None:
    print()
    title = f"Table 2: RMS of the attitude tracking errors over 40-50 s (deg), step {step * 1e3:g} ms"
    if noise:
        title += f", measurement noise {noise:g}"
    print(title)
    print(f"{'controller':20s} {'discretization':15s} {'roll':>10s}  {'pitch':>10s}  {'yaw':>10s}   vs paper")
    print(f"{'paper, proposed':20s} {'(Table 2)':15s} {fmt(PAPER_PROPOSED)}")
    for label, mode in CONTROLLERS:
        if mode == "reduced":
            print(f"{'paper, CMUDE-based':20s} {'(Table 2)':15s} {fmt(PAPER_CMUDE)}   (a different controller; not ours)")
        for disc in cosim.DISCRETIZATIONS:
            r = results[(mode, disc)]
            rms = r.rms_deg()
            note = ""
            if mode == "proposed":
                ratio = PAPER_PROPOSED / rms
                note = "  " + "/".join(f"{q:.3g}x" for q in ratio) + " below"
            if r.diverged_at is not None:
                note = f"  DIVERGED at t = {r.diverged_at:.3f} s"
            print(f"{label:20s} {disc:15s} {fmt(rms)}{note}")
    print("(\"x below\": how many times smaller than the paper's Table 2, per channel)")


def observer_table(r: cosim.Result) -> None:
    sel = (r.time >= 40.0 - 1e-9) & (r.time <= 50.0 + 1e-9)
    print()
    if r.meta.get("missing_truth"):
        print(f"Observer accuracy: skipped, the plant has no truth outputs {', '.join(r.meta['missing_truth'])}")
        return
    print("Observer accuracy, proposed controller, default discretization, 40-50 s:")
    print("RMS(estimate - truth) / RMS(truth), same instants t_k, roll / pitch / yaw")
    pairs = [("f1", "f1_hat", "f1"), ("f1'", "f1_d1_hat", "f1_d1"), ("f1''", "f1_d2_hat", "f1_d2"),
             ("f2", "f2_hat", "f2"), ("f2'", "f2_d1_hat", "f2_d1"), ("f3", "f3_hat", "f3")]
    for label, est, true in pairs:
        rel = []
        for ax, x in zip(cosim.AXES, cosim.XYZ):
            e = r.signal(f"{ax}.{est}")[sel]
            t = r.signal(f"{true}_{x}")[sel]
            rt = np.sqrt(np.mean(t**2))
            rel.append(np.sqrt(np.mean((e - t) ** 2)) / rt if rt > 0 else np.nan)
        note = "  (not tracked with the paper's gains, even in continuous time)" if label == "f3" else ""
        print(f"  {label:5s} " + "  ".join(f"{100 * q:10.2e} %" for q in rel) + note)


def figures(results: dict, out: pathlib.Path) -> list[pathlib.Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    written = []
    r = results[("proposed", "implicit")]
    red = results[("reduced", "implicit")]

    fig, ax = plt.subplots(figsize=(8, 4))
    for name, label in zip(cosim.REF_SIGNALS[:3], [r"$\phi_d$", r"$\theta_d$", r"$\psi_d$"]):
        ax.plot(r.time, np.rad2deg(r.signal(name)), label=label)
    ax.set(xlabel="time (s)", ylabel="angle (deg)", title="Fig. 3: reference attitude")
    ax.legend()
    ax.grid(True)
    fig.tight_layout()
    written.append(out / "fig03_reference.png")
    fig.savefig(written[-1], dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for i, (ax, name) in enumerate(zip(axes, ["roll", "pitch", "yaw"])):
        ax.plot(red.time, red.error_deg()[:, i], label="reduced (Eq. 41)", lw=0.8)
        ax.plot(r.time, r.error_deg()[:, i], label="proposed (Eq. 30)", lw=0.8)
        ax.set_ylabel(f"{name} error (deg)")
        ax.set_yscale("symlog", linthresh=1e-4)
        ax.grid(True)
    axes[0].legend()
    axes[0].set_title("Fig. 4: tracking errors e1 = x1d - x1 (symlog scale)")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    written.append(out / "fig04_tracking_errors.png")
    fig.savefig(written[-1], dpi=110)
    plt.close(fig)

    estimates = [(5, "f1_hat", "f1", "rad/s", "f1 (kinematic coupling)"),
                 (6, "f1_d1_hat", "f1_d1", "rad/s^2", "f1'"),
                 (7, "f1_d2_hat", "f1_d2", "rad/s^3", "f1''"),
                 (8, "f2_hat", "f2", "N m", "f2 (lumped torque disturbance)"),
                 (9, "f2_d1_hat", "f2_d1", "N m/s", "f2'"),
                 (10, "f3_hat", "f3", "N m", "f3 (actuator delay; not tracked with the paper's gains)")]
    if r.meta.get("missing_truth"):
        print("Figs. 5-10 skipped: the plant has no truth outputs to compare the estimates with", file=sys.stderr)
        estimates = []
    for num, est, true, unit, title in estimates:
        fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
        for i, (ax_name, x) in enumerate(zip(cosim.AXES, cosim.XYZ)):
            e = r.signal(f"{ax_name}.{est}")
            t = r.signal(f"{true}_{x}")
            axes[i, 0].plot(r.time, t, label="true (plant)", lw=1.2)
            axes[i, 0].plot(r.time, e, "--", label="estimate", lw=0.9)
            axes[i, 0].set_ylabel(f"{ax_name} ({unit})")
            axes[i, 1].plot(r.time, e - t, lw=0.8)
            axes[i, 1].set_ylabel("estimate - true")
            for a in axes[i]:
                a.grid(True)
        axes[0, 0].legend()
        axes[0, 0].set_title(f"Fig. {num}: {title}")
        axes[0, 1].set_title("estimation error")
        axes[-1, 0].set_xlabel("time (s)")
        axes[-1, 1].set_xlabel("time (s)")
        fig.tight_layout()
        written.append(out / f"fig{num:02d}_{true}.png")
        fig.savefig(written[-1], dpi=100)
        plt.close(fig)
    return written


def euler_reproduction(progress: bool, runs: int = 5) -> None:
    """Explicit Euler at 0.1 ms: the step at which the paper's Table 2 is reached."""
    print()
    print(f"Reproduction: proposed controller, euler (the paper's scheme), step 0.1 ms, {runs} runs "
          "with theta_0 perturbed by k * 1e-9 rad")
    rows = []
    for k in range(runs):
        r = run("proposed", "euler", 1e-4, 0.0, 1, progress, plant={"theta_0": k * 1e-9}, tracking_only=True)
        rows.append(r.rms_deg())
        print(f"  theta_0 = {k}e-9 rad: {fmt(rows[-1])}   ({r.wall_time:.1f} s)", flush=True)
    rows = np.array(rows)
    med = np.median(rows, axis=0)
    print(f"  {'median':17s} {fmt(med)}")
    print(f"  {'spread (min)':17s} {fmt(rows.min(axis=0))}")
    print(f"  {'spread (max)':17s} {fmt(rows.max(axis=0))}")
    print(f"  {'paper Table 2':17s} {fmt(PAPER_PROPOSED)}   "
          f"median at or below the paper: {bool(np.all(med <= PAPER_PROPOSED))}")


#: The conditions of the presets' table: plant parameters on top of the paper's scenario.
CONDITIONS = [
    ("no noise", {}),
    ("noise", {"noise.angle_std": 1e-4, "noise.rate_std": 1e-3, "noise.torque_std": 1e-4}),
    ("gusts", {f"gust.rms_{x}": 0.03 for x in cosim.XYZ}),
]


def preset_table() -> None:
    """Every preset in every condition: RMS 40-50 s (deg), roll / pitch / yaw."""
    presets = sorted((cosim.ROOT / "presets" / "controller").glob("*.ssv"))
    print()
    print("Presets (presets/controller, docs/presets.md): RMS of the tracking errors over 40-50 s (deg), 1 ms, "
          "implicit; noise 1e-4 rad, 1e-3 rad/s, 1e-4 N m; gusts 0.03 N m RMS over 0.1-2 Hz")
    print(f"{'preset':10s} {'condition':10s} {'roll':>10s}  {'pitch':>10s}  {'yaw':>10s}")
    for path in presets:
        controller = tune.read_ssv(path)
        for label, plant in CONDITIONS:
            print(f"running preset {path.stem}, {label} ...", file=sys.stderr, flush=True)
            r = closed_loop(controller=controller, plant=plant)
            note = f"  DIVERGED at t = {r.diverged_at:.3f} s" if r.diverged_at is not None else ""
            if label == "no noise" and r.diverged_at is None:
                note = f"  within Table 2 / 10: {bool(np.all(r.rms_deg() <= PAPER_PROPOSED / 10))}"
            print(f"{path.stem:10s} {label:10s} {fmt(r.rms_deg())}{note}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--step", type=float, default=1e-3, help="communication step (s), default 1 ms")
    ap.add_argument("--noise", type=float, default=0.0, metavar="SIGMA",
                    help="measurement noise: angles SIGMA rad, rates 10 SIGMA rad/s, torques SIGMA N m")
    ap.add_argument("--seed", type=int, default=1, help="noise seed")
    ap.add_argument("--out", type=pathlib.Path, default=cosim.ROOT / "out", help="folder for the figures")
    ap.add_argument("--no-reproduction", action="store_true",
                    help="skip the five explicit-Euler runs at 0.1 ms (seconds each with ssprun, minutes with fmpy)")
    ap.add_argument("--plant", type=pathlib.Path, metavar="PLANT.fmu",
                    help="run this plant instead of ours (docs/plant-contract.md)")
    ap.add_argument("--master", choices=["ssprun", "fmpy"], default="ssprun",
                    help="ssprun (native, default) or fmpy (cosim.py's loop); the same numbers")
    ap.add_argument("--no-presets", action="store_true",
                    help="skip the presets' table (nine runs, about 3 minutes)")
    args = ap.parse_args()
    global MASTER, PLANT_FMU
    MASTER = args.master
    PLANT_FMU = args.plant
    if args.plant:
        print(f"plant: {args.plant}")

    results = {}
    for label, mode in CONTROLLERS:
        for disc in cosim.DISCRETIZATIONS:
            print(f"running {label}, {disc}, step {args.step * 1e3:g} ms ...", file=sys.stderr, flush=True)
            results[(mode, disc)] = run(mode, disc, args.step, args.noise, args.seed, progress=True)
            print(f"  done in {results[(mode, disc)].wall_time:.1f} s", file=sys.stderr, flush=True)
    print_table2(results, args.step, args.noise)
    observer_table(results[("proposed", "implicit")])
    perturbable = args.plant is None or "theta_0" in plant_contract.ModelDescription.of_fmu(args.plant).variables
    if not args.no_reproduction and args.noise == 0.0 and not perturbable:
        print("\nThe explicit-Euler reproduction is skipped: the plant has no theta_0 to perturb")
    elif not args.no_reproduction and args.noise == 0.0:
        euler_reproduction(progress=True)
    environment = [n for _, plant in CONDITIONS for n in plant]
    if not args.no_presets and args.plant and plant_contract.missing_message(
            plant_contract.ModelDescription.of_fmu(args.plant), args.plant, environment):
        print("\nThe presets' table is skipped: the plant has no sensor noise or gust parameters")
    elif not args.no_presets:
        preset_table()
    print()
    for p in figures(results, args.out):
        print(f"wrote {p}")


if __name__ == "__main__":
    main()
