#!/usr/bin/env python3
"""The paper's scenario from target/fmu/QuadrotorAttitudeLoop.ssp, run by libcosim (libcosimpy).

libcosim's SSP loader reads the archive as it is: components, connections, the parameter set
bound inside each component (applied as start values before initialization) and the
osp:FixedStepAlgorithm step; this script passes the step explicitly too (--step). Its fixed-step
algorithm is a Jacobi master: during initialization it propagates outputs to inputs (so no input
starts from zero), then at each step all components step in parallel from the inputs
transferred after the previous step. The controller -> plant link carries one step of delay;
the plant's and the reference's outputs, which depend on no input, reach the controller at the
instant they describe. The time-series observer records every variable it watches at t_0 and
after every step, all at the same instants.

libcosim ignores FMI Enumeration variables (it warns and cannot set them): the controller's
`mode`, `torque_source`, `discretization` and the reference's `profile` run at their defaults
(proposed, measured, implicit, paper), which is the paper's scenario.

    .venv/bin/python scripts/run_ssp_libcosim.py [--step 1e-3] [--ssp target/fmu/QuadrotorAttitudeLoop.ssp]
                                                 [--plant PLANT.fmu [--ssv FILE]...]

--plant, the binding check and the read-back work as in scripts/run_ssp_fmpy.py.
"""
from __future__ import annotations

import argparse
import ctypes
import pathlib
import sys
import time as wallclock

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from run_ssp_fmpy import (ANGLES, SSP, Trajectory, add_system_options, bindings, check_bindings,  # noqa: E402
                          experiment, print_read_back, table2, with_plant)

ENUM_NOTE = ("libcosim cannot set Enumerations: mode, torque_source, discretization (controller) "
             "and profile (reference) run at their defaults (proposed, measured, implicit, paper)")
#: What is recorded: the signals the errors need and the commands.
RECORDED = {
    "reference": [f"{a}_ref" for a in ANGLES],
    "plant": list(ANGLES),
    "controller": ["u_x", "u_y", "u_z"],
}


def _ns(seconds: float) -> int:
    return int(round(seconds * 1e9))


def _real_samples(observer, slave: int, vr: int, n: int):
    """All samples from step 0 (libcosimpy's own wrapper drops the one at step 0)."""
    from libcosimpy._internal import libcosimc, wrap_function
    from libcosimpy.CosimObserver import CosimObserver

    values = (ctypes.c_double * n)()
    steps = (ctypes.c_int64 * n)()
    times = (ctypes.c_int64 * n)()
    f = wrap_function(
        lib=libcosimc(),
        funcname="cosim_observer_slave_get_real_samples",
        argtypes=[ctypes.POINTER(CosimObserver), ctypes.c_int, ctypes.c_uint32, ctypes.c_int64,
                  ctypes.c_size_t, ctypes.c_double * n, ctypes.c_int64 * n, ctypes.c_int64 * n],
        restype=ctypes.c_int64,
    )
    got = f(observer.ptr(), slave, vr, 0, n, values, steps, times)
    if got < 0:
        raise RuntimeError(f"libcosim returned no samples for slave {slave}, reference {vr}")
    return (np.frombuffer(times, dtype=np.int64, count=got).copy(),
            np.frombuffer(steps, dtype=np.int64, count=got).copy(),
            np.frombuffer(values, dtype=np.float64, count=got).copy())


def run(ssp: pathlib.Path = SSP, step: float = 1e-3, stop: float | None = None,
        log_level: str = "ERROR") -> tuple[Trajectory, dict[str, float]]:
    """The scenario in libcosim; also returns every bound value as the FMUs hold it, read by a
    last-value observer after the run (the bound parameters are fixed: they hold what they held
    after initialization; the bound d_tau inputs are connected to nothing, so nothing moves them)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel[log_level])
    start, default_stop, _ = experiment(ssp)
    stop = default_stop if stop is None else stop
    n = int(round((stop - start) / step))
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=_ns(step))
    slaves = {s.name.decode(): s.index for s in execution.slave_infos()}
    refs = {name: {v.name.decode(): v.reference for v in execution.slave_variables(i)}
            for name, i in slaves.items()}
    observer = CosimObserver.create_time_series(buffer_size=n + 10)
    execution.add_observer(observer)
    last = CosimObserver.create_last_value()
    execution.add_observer(last)
    for comp, names in RECORDED.items():
        for name in names:
            if not observer.start_time_series(slaves[comp], refs[comp][name], CosimVariableType.REAL):
                raise RuntimeError(f"libcosim cannot observe {comp}.{name}")
    began = wallclock.perf_counter()
    if not execution.simulate_until(_ns(stop)):
        raise RuntimeError(f"libcosim failed: {execution.status()}")
    wall = wallclock.perf_counter() - began

    signals = {}
    time = None
    for comp, names in RECORDED.items():
        for name in names:
            t_ns, steps, values = _real_samples(observer, slaves[comp], refs[comp][name], n + 10)
            if time is None:
                time_ns, steps0 = t_ns, steps
                time = (t_ns - _ns(start)) * 1e-9 + start
            elif not (np.array_equal(t_ns, time_ns) and np.array_equal(steps, steps0)):
                raise RuntimeError(f"{comp}.{name} was sampled at other instants")
            signals[f"{comp}.{name}"] = values
    if len(time) != n + 1 or steps0[0] != 0:
        raise RuntimeError(f"libcosim recorded {len(time)} samples from step {steps0[0]}, expected {n + 1} from 0")
    read_back = {}
    for c, values in bindings(ssp).items():
        for v, value in values.items():
            get = last.last_integer_values if isinstance(value, int) else last.last_real_values
            read_back[f"{c}.{v}"] = get(slaves[c], [refs[c][v]])[0]
    traj = Trajectory("libcosim (libcosimpy)", time, signals, wall,
                      notes=["Jacobi, initial outputs propagated to the inputs before the first step", ENUM_NOTE])
    return traj, read_back


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--step", type=float, default=1e-3, help="communication step (s), default 1e-3")
    add_system_options(ap)
    ap.add_argument("--stop", type=float, default=None, help="stop time (s), default the file's")
    ap.add_argument("--log-level", default="ERROR", choices=["TRACE", "DEBUG", "INFO", "WARNING", "ERROR", "FATAL"],
                    help="libcosim's log level (WARNING shows the ignored Enumerations)")
    args = ap.parse_args()
    if not args.ssp.exists():
        sys.exit(f"{args.ssp} is missing: run `cargo xtask dist` first")
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        ssp = with_plant(args.ssp, args.plant, args.ssv, pathlib.Path(tmp))
        check_bindings(ssp)
        traj, values = run(ssp, args.step, args.stop, args.log_level)
        print_read_back(values, ssp)
        print(table2(traj, args.step))


if __name__ == "__main__":
    main()
