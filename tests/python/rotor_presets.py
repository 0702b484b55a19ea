"""The rotor plant's presets (presets/plant/*.ssv) and the paper's loop run on QuadrotorRotorPlant.

`load_preset(name)` reads an SSV whose parameter names are `component.variable` and returns the
values per component. `rotor_loop(...)` is scripts/cosim.py's closed loop with
QuadrotorRotorPlant.fmu as its plant. Run as a script, it prints Table 2 (RMS of the
tracking errors over 40-50 s, deg) for both presets and both controllers:

    .venv/bin/python tests/python/rotor_presets.py [--fmu-dir target/fmu]
"""

from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import cosim  # noqa: E402

PRESETS = ROOT / "presets" / "plant"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
ROTOR_PLANT = "QuadrotorRotorPlant"


def load_preset(name: str) -> dict[str, dict[str, float]]:
    """{component: {variable: value}} of presets/plant/<name>.ssv."""
    out: dict[str, dict[str, float]] = {}
    for p in ET.parse(PRESETS / f"{name}.ssv").getroot().iter(f"{SSV}Parameter"):
        component, variable = p.get("name").split(".", 1)
        (value,) = list(p)
        out.setdefault(component, {})[variable] = float(value.get("value"))
    return out


def rotor_loop(fmu_dir: Path, preset: str, controller: dict | None = None, plant: dict | None = None,
               stop: float = 50.0) -> cosim.Result:
    """The paper's scenario at 1 ms on the rotor plant with a preset (plant and controller
    parameters), `controller` and `plant` overriding it."""
    p = load_preset(preset)
    return cosim.run_closed_loop(step=1e-3, stop=stop, controller={**p["controller"], **(controller or {})},
                                 plant={**p["plant"], **(plant or {})}, plant_fmu=fmu_dir / f"{ROTOR_PLANT}.fmu")


def replay_saturation(fmu_dir: Path, result: cosim.Result) -> tuple[list[str], "list[int]", bool]:
    """Drives a fresh rotor plant with the commands a closed loop recorded and counts the steps
    in which each saturation flag was set. The replay must reproduce the loop's measurements bit
    for bit (the plant is deterministic), which the third value says."""
    import numpy as np

    flags = ["saturated.roll_pitch", "saturated.thrust", "saturated.yaw"]
    params = dict(result.meta["plant"])
    stop = float(result.time[-1])
    plant = cosim.Component(fmu_dir / f"{ROTOR_PLANT}.fmu", "replay", params, 0.0, stop)
    try:
        write_u, read_flags, read_meas = plant.writer(cosim.COMMANDS), plant.reader(flags), plant.reader(cosim.MEASURED)
        counts = np.zeros(3, dtype=int)
        same = True
        for k, t in enumerate(result.time):
            same &= bool(np.array_equal(read_meas(), result.measured[k]))
            if k == len(result.time) - 1:
                break
            write_u(result.command[k])
            plant.step(float(t), result.meta["step"])
            counts += read_flags() > 0.5
        return flags, counts.tolist(), same
    finally:
        plant.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu-dir", type=Path, default=ROOT / "target" / "fmu")
    args = ap.parse_args()
    print("Table 2 on QuadrotorRotorPlant (RMS of e over 40-50 s, deg; FMPy, Gauss-Seidel, 1 ms)")
    print("| preset | controller | roll | pitch | yaw | saturated steps (rp/thrust/yaw) |")
    print("|---|---|---|---|---|---|")
    for preset in ("rotor-paper", "rotor-small-quad"):
        for label, ctl in (("proposed", {}), ("reduced", {"mode": cosim.MODES["reduced"]})):
            r = rotor_loop(args.fmu_dir, preset, ctl)
            rms = " | ".join(f"{x:.3g}" for x in r.rms_deg())
            _, counts, _ = replay_saturation(args.fmu_dir, r)
            note = f" (stopped: {r.meta['stop_reason']})" if r.diverged_at is not None else ""
            print(f"| {preset} | {label} | {rms} | {'/'.join(map(str, counts))}{note} |", flush=True)


if __name__ == "__main__":
    main()
