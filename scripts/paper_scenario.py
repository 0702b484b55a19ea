#!/usr/bin/env python3
"""The paper's Section 5 scenario, driven through the packaged FMUs with FMPy.

Until the plant and controller FMUs land, this simulates AttitudeReference alone and writes
the reference trajectory figure (the paper's Fig. 3).
"""
import argparse
import pathlib

import numpy as np
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--step", type=float, default=1e-3, help="communication step (s)")
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out", help="folder for the figures")
    args = ap.parse_args()

    res = simulate_fmu(
        str(FMU_DIR / "AttitudeReference.fmu"),
        fmi_type="CoSimulation",
        stop_time=50.0,
        step_size=args.step,
        output_interval=args.step,
        output=["phi_ref", "theta_ref", "psi_ref"],
    )
    args.out.mkdir(parents=True, exist_ok=True)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4))
    for name, label in [("phi_ref", r"$\phi_d$"), ("theta_ref", r"$\theta_d$"), ("psi_ref", r"$\psi_d$")]:
        ax.plot(res["time"], np.rad2deg(res[name]), label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("angle (deg)")
    ax.set_title("Reference attitude (Fig. 3)")
    ax.legend()
    ax.grid(True)
    fig.tight_layout()
    path = args.out / "fig03_reference.png"
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")
    print(f"theta_ref peak {np.rad2deg(res['theta_ref']).max():.3f} deg, psi_ref at 50 s {np.rad2deg(res['psi_ref'][-1]):.3f} deg")


if __name__ == "__main__":
    main()
