"""Time through the C API (issue 8, items 2, 4, 5): communication points a real master asks
for, checked against exact time in integer nanoseconds.

- Far from zero: from t = 2.7e7 s, 2000 steps of 1e-4 s with the master's float sum
  `t += h`; every step accepted and fmi2GetRealStatus(LastSuccessfulTime) the exact
  start + k * 1e-4 (to the double nearest to it: within one ulp).
- OMSimulator's last step: 50000 steps of 1e-3 s summed in floating point end at
  49.99999999997417; the sliver 50 - sum (2.58e-11 s, below the 1 ns tick) up to the stop
  time 50 must be accepted and land on 50.
- Bounded work: a plant step of 1e9 s without a stop time must be refused (fmi2Error with a
  message) rather than computed for a day. Run in a child with a timeout: today it hangs.
"""

from __future__ import annotations

from fractions import Fraction
import math

import fmi2_runner
from checks import ERROR, assert_logged, show
from fmi2_ctypes import LAST_SUCCESSFUL_TIME, OK
from fmi2_runner import run_case, scenario

T0_FAR = 2.7e7
H_FAR = 1e-4
N_FAR = 2000
HANG_TIMEOUT_S = 40.0


def _init_at_rest(inst, start: float, stop: float | None = None) -> list[int]:
    """Setup, enter, exit with every input at its start value (0): the plant stays at rest, so
    a long run never reaches a physical limit (gimbal lock) and only time is tested."""
    return [inst.setup(start, stop), inst.enter(), inst.exit()]


def _exact_ticks(t0: float, k: int, h_ns: int) -> int:
    return round(Fraction(t0) * 10**9) + k * h_ns


@scenario
def far_from_zero(ctx):
    inst = ctx.instance()
    prep = _init_at_rest(inst, T0_FAR)
    t = T0_FAR
    rows = []  # (status, LastSuccessfulTime status, LastSuccessfulTime)
    for _ in range(N_FAR):
        st = inst.do_step(t, H_FAR)
        sst, lst = inst.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME)
        rows.append([st, sst, lst.hex() if isinstance(lst, float) else None])
        t += H_FAR
    return {"prep": prep, "rows": rows, "log": inst.log.dump()[-10:]}


def test_steps_far_from_zero_keep_exact_time(fmu):
    r = run_case(fmu, far_from_zero)
    assert all(s == OK for s in r["prep"]), show(r["log"])
    refused = [(k, row[0]) for k, row in enumerate(r["rows"]) if row[0] != OK]
    assert refused == [], f"steps of the float sum t += 1e-4 from 2.7e7 s refused (step, status): {refused[:5]}\n{show(r['log'])}"
    off = []
    for k, (_, sst, lst) in enumerate(r["rows"]):
        assert sst == OK, f"fmi2GetRealStatus(LastSuccessfulTime) after step {k} returned {sst}"
        got = float.fromhex(lst)
        exact = _exact_ticks(T0_FAR, k + 1, 100_000)
        nearest = float(Fraction(exact, 10**9))
        if abs(got - nearest) > math.ulp(nearest):
            off.append((k + 1, round(Fraction(got) * 10**9) - exact))
    assert off == [], (
        f"LastSuccessfulTime is not start + k * 1e-4 s at {len(off)} of {N_FAR} steps; "
        f"(k, FMU time - exact time in ns), first and last: {off[:3]} ... {off[-3:]}"
    )


@scenario
def omsimulator_last_step(ctx):
    inst = ctx.instance()
    prep = _init_at_rest(inst, 0.0, 50.0)
    t, h = 0.0, 1e-3
    bad = []
    for k in range(50_000):
        st = inst.do_step(t, h)
        if st != OK:
            bad.append([k, st])
            if len(bad) > 3:
                break
        t += h
    sliver = 50.0 - t
    n0 = len(inst.log.records)
    st_last = inst.do_step(t, sliver)
    last_log = inst.log.dump()[n0:]
    sst, lst = inst.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME)
    return {"prep": prep, "bad": bad, "sum": t.hex(), "sliver": sliver, "last": st_last,
            "last_log": last_log, "lst": [sst, lst], "log": inst.log.dump()[-5:]}  # fmt: skip


def test_omsimulator_sliver_step_to_stop_time_is_accepted(fmu):
    r = run_case(fmu, omsimulator_last_step)
    assert all(s == OK for s in r["prep"]), show(r["log"])
    assert r["bad"] == [], f"steps of 1 ms refused (step, status): {r['bad']}\n{show(r['log'])}"
    assert float.fromhex(r["sum"]) == 49.99999999997417, "the float sum of 50000 x 1e-3 is not OMSimulator's"
    assert 0 < r["sliver"] < 1e-9
    assert r["last"] == OK, (
        f"the last step of {r['sliver']:.3g} s from {float.fromhex(r['sum'])!r} to the stop time 50 returned "
        f"{r['last']}, not fmi2OK:\n{show(r['last_log'])}"
    )
    sst, lst = r["lst"]
    assert sst == OK and abs(lst - 50.0) <= 1e-9, f"after the last step LastSuccessfulTime = {lst!r} (status {sst}), not 50"


@scenario
def huge_plant_step(ctx):
    inst = ctx.instance()
    prep = _init_at_rest(inst, inst.model.start_time)  # no stop time; at rest: no physical limit ends it early
    n0 = len(inst.log.records)
    st = inst.do_step(inst.model.start_time, 1e9)
    log = inst.log.dump()[n0:]
    after = inst.do_step(inst.model.start_time, inst.model.step_size)
    return {"prep": prep, "status": st, "log": log, "after": after, "env": inst.env}


def test_plant_step_of_1e9_s_is_refused_not_computed(all_fmus, monkeypatch):
    plant = all_fmus.get("QuadrotorAttitudePlant")
    assert plant is not None, "QuadrotorAttitudePlant.fmu not packaged"
    # A step of 1e9 s at the default 1 ms sub-step is 1e12 RK4 steps: a hang, caught here.
    monkeypatch.setattr(fmi2_runner, "BATCH_TIMEOUT_S", HANG_TIMEOUT_S)
    r = run_case(plant, huge_plant_step)
    assert all(s == OK for s in r["prep"]), show(r["log"])
    assert r["status"] == ERROR, (
        f"fmi2DoStep(h = 1e9 s) returned {r['status']}, expected a refusal (fmi2Error):\n{show(r['log'])}"
    )
    assert_logged(r["log"], "fmi2DoStep", status=ERROR)
    assert r["after"] == OK, f"a refused step of 1e9 s leaves the plant unable to step 1 ms:\n{show(r['log'])}"
