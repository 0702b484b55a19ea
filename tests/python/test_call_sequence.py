"""The co-simulation state machine, fmi2DoStep's time rules, the status queries and the
unsupported functions, through the raw C API."""

from __future__ import annotations

import ctypes as C
import math

import pytest

from checks import ERROR, assert_log_sane, assert_logged, assert_refused, show
from fmi2_ctypes import (
    DISCARD,
    DO_STEP_STATUS,
    LAST_SUCCESSFUL_TIME,
    OK,
    PENDING_STATUS,
    TERMINATED,
    initialize,
    run_steps,
    vr_array,
)
from fmi2_runner import run_case, scenario


def report(inst, status, **extra) -> dict:
    return {"status": status, "log": inst.log.dump(), "env": inst.env, **extra}


# --- illegal call sequences ------------------------------------------------------------------


def _illegal(name, fname, prepare, call):
    def run(ctx):
        inst = ctx.instance()
        prep = prepare(inst)
        inst.log.clear()  # only what the illegal call logs
        return report(inst, call(inst), prep=prep)

    run.__name__ = f"illegal_{name}"
    scenario(run)
    return name, (run, fname)


def _first_output_vr(inst):
    outs = inst.model.real_outputs
    return [outs[0].vr] if outs else [0]


def _to_step_complete(inst):
    return initialize(inst)


def _to_terminated(inst):
    return initialize(inst) + [inst.do_step(inst.model.start_time, inst.model.step_size), inst.terminate()]


ILLEGAL = dict(
    [
        _illegal("dostep_before_exit", "fmi2DoStep",
                 lambda i: [i.setup(), i.enter()], lambda i: i.do_step(0.0, 1e-3)),
        _illegal("dostep_in_instantiated", "fmi2DoStep",
                 lambda i: [], lambda i: i.do_step(0.0, 1e-3)),
        _illegal("setup_after_enter", "fmi2SetupExperiment",
                 lambda i: [i.setup(), i.enter()], lambda i: i.setup(0.0, None)),
        _illegal("getreal_in_instantiated", "fmi2GetReal",
                 lambda i: [], lambda i: i.get_real(_first_output_vr(i))[0]),
        _illegal("dostep_after_terminate", "fmi2DoStep",
                 _to_terminated, lambda i: i.do_step(i.model.start_time + i.model.step_size, i.model.step_size)),
        _illegal("exit_twice", "fmi2ExitInitializationMode",
                 _to_step_complete, lambda i: i.exit()),
        _illegal("enter_twice", "fmi2EnterInitializationMode",
                 lambda i: [i.setup(), i.enter()], lambda i: i.enter()),
        _illegal("terminate_in_instantiated", "fmi2Terminate",
                 lambda i: [], lambda i: i.terminate()),
        _illegal("cancel_in_instantiated", "fmi2CancelStep",
                 lambda i: [], lambda i: i.cancel_step()),
        _illegal("cancel_in_init", "fmi2CancelStep",
                 lambda i: [i.setup(), i.enter()], lambda i: i.cancel_step()),
        _illegal("cancel_after_step", "fmi2CancelStep",
                 lambda i: initialize(i) + [i.do_step(i.model.start_time, i.model.step_size)],
                 lambda i: i.cancel_step()),
        _illegal("cancel_after_terminate", "fmi2CancelStep", _to_terminated, lambda i: i.cancel_step()),
        _illegal("status_in_instantiated", "fmi2GetRealStatus",
                 lambda i: [], lambda i: i.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME)[0]),
    ]
)  # fmt: skip


@pytest.mark.parametrize("case", ILLEGAL)
def test_illegal_call_sequence(fmu, case):
    fn, fname = ILLEGAL[case]
    r = run_case(fmu, fn)
    assert all(s == OK for s in r["prep"]), f"the legal calls before it failed: {r['prep']}"
    assert_refused(r, "illegal call sequence", fname)


@scenario
def illegal_call_leaves_instance_usable(ctx):
    # The importer's mistake is refused, not fatal: the instance keeps its state and a
    # correct call afterwards works (Reference FMUs behave the same).
    inst = ctx.instance()
    st = [inst.setup(), inst.enter(), inst.do_step(0.0, 1e-3), inst.exit()]
    st.append(inst.do_step(inst.model.start_time, inst.model.step_size))
    return {"statuses": st}


def test_illegal_call_leaves_instance_usable(fmu):
    r = run_case(fmu, illegal_call_leaves_instance_usable)
    assert r["statuses"] == [OK, OK, ERROR, OK, OK]


# --- fmi2DoStep's arguments ------------------------------------------------------------------


def _bad_step(name, t_of, h_of, *needles):
    def run(ctx):
        inst = ctx.instance()
        prep = initialize(inst)
        m = inst.model
        t, h = t_of(m), h_of(m)
        inst.log.clear()
        st = inst.do_step(t, h)
        # A refused step must not have moved time: the right step is accepted afterwards.
        after = inst.do_step(m.start_time, m.step_size)
        return report(inst, st, prep=prep, after=after)

    run.__name__ = f"bad_step_{name}"
    scenario(run)
    return name, (run, needles)


BAD_STEPS = dict(
    [
        _bad_step("h_zero", lambda m: m.start_time, lambda m: 0.0, "fmi2DoStep", "communicationStepSize"),
        _bad_step("h_negative", lambda m: m.start_time, lambda m: -m.step_size, "fmi2DoStep", "communicationStepSize"),
        _bad_step("h_nan", lambda m: m.start_time, lambda m: math.nan, "fmi2DoStep", "communicationStepSize"),
        _bad_step("h_inf", lambda m: m.start_time, lambda m: math.inf, "fmi2DoStep", "communicationStepSize"),
        _bad_step("t_nan", lambda m: math.nan, lambda m: m.step_size, "fmi2DoStep", "currentCommunicationPoint"),
        _bad_step("t_ahead", lambda m: m.start_time + 0.5, lambda m: m.step_size, "fmi2DoStep", "currentCommunicationPoint"),
    ]
)  # fmt: skip


@pytest.mark.parametrize("case", BAD_STEPS)
def test_bad_step_arguments_are_refused(fmu, case):
    fn, needles = BAD_STEPS[case]
    r = run_case(fmu, fn)
    assert all(s == OK for s in r["prep"]), r["prep"]
    assert_refused(r, *needles)
    assert r["after"] == OK, "a refused step must leave the instance at its time"


@scenario
def step_not_continuing(ctx):
    inst = ctx.instance()
    t0, h = inst.model.start_time, 1e-3
    prep = initialize(inst) + [inst.do_step(t0, h)]
    inst.log.clear()
    return report(inst, inst.do_step(t0 + 0.5, h), prep=prep)


def test_step_must_continue_last_communication_point(fmu):
    r = run_case(fmu, step_not_continuing)
    assert r["prep"][-1] == OK
    assert_refused(r, "fmi2DoStep", "does not continue")


@scenario
def step_past_stop_time(ctx):
    inst = ctx.instance()
    t0, h = inst.model.start_time, 1e-3
    stop = t0 + 10 * h
    prep = initialize(inst, stop=stop)
    _, statuses, t = run_steps(inst, 10, h, t0, record=False)
    inst.log.clear()
    return report(inst, inst.do_step(t, h), prep=prep, steps=statuses, stop=stop)


def test_step_past_stop_time_is_refused(fmu):
    r = run_case(fmu, step_past_stop_time)
    assert all(s == OK for s in r["prep"])
    assert r["steps"] == [OK] * 10, "steps up to the stop time itself are legal"
    assert_refused(r, "fmi2DoStep", "stop time")


@scenario
def accumulated_float_time(ctx):
    # A master that keeps t as a float sum (FMIKit#310): after 5000 additions t differs from
    # k*h by rounding; the FMU must accept it every step.
    inst = ctx.instance()
    prep = initialize(inst)
    t, h = inst.model.start_time, 0.001
    statuses = []
    for _ in range(5000):
        statuses.append(inst.do_step(t, h))
        t += h
    st, last = inst.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME)
    return {"prep": prep, "bad": [(k, s) for k, s in enumerate(statuses) if s != OK][:5],
            "float_t": t, "last": last, "log": inst.log.dump()}  # fmt: skip


def test_master_accumulating_float_time_is_accepted(fmu):
    r = run_case(fmu, accumulated_float_time)
    assert all(s == OK for s in r["prep"])
    assert r["bad"] == [], f"refused steps (index, status): {r['bad']}\n{show(r['log'])}"
    t_end = fmu.model.start_time + 5.0
    assert r["float_t"] != t_end, "the float sum was meant to drift (else this tests nothing)"
    assert abs(r["last"] - t_end) < 1e-9


@scenario
def no_stop_time(ctx):
    # No stop time at all, starting just before the default experiment's stop time and
    # stepping past it: there is no hidden limit.
    inst = ctx.instance()
    m = inst.model
    t0 = (m.stop_time if m.stop_time is not None else 10.0) - 0.05
    prep = initialize(inst, start=t0, stop=None)
    outs, statuses, t = run_steps(inst, 100, 1e-3, t0)
    st, last = inst.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME)
    return {"prep": prep, "statuses": statuses, "last": last, "t_end": t, "outs": outs[-1]}


def test_no_stop_time_defined(fmu):
    r = run_case(fmu, no_stop_time)
    assert all(s == OK for s in r["prep"])
    assert r["statuses"] == [OK] * 100
    assert abs(r["last"] - r["t_end"]) < 1e-9
    assert all(math.isfinite(float.fromhex(x)) for x in r["outs"] if isinstance(x, str))


@scenario
def variable_steps(ctx):
    inst = ctx.instance()
    prep = initialize(inst)
    t = inst.model.start_time
    sizes = [0.001, 0.0007, 0.0033, 0.0001, 0.002, 0.00025, 0.0049, 0.001] * 5
    statuses, outs = [], []
    for h in sizes:
        statuses.append(inst.do_step(t, h))
        t += h
        outs.append(inst.read_outputs())
    st, last = inst.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME)
    return {"prep": prep, "statuses": statuses, "last": last, "t": t, "outs": outs}


def test_variable_step_sizes_are_accepted(fmu):
    if not fmu.model.cs["canHandleVariableCommunicationStepSize"]:
        pytest.skip("canHandleVariableCommunicationStepSize = false")
    r = run_case(fmu, variable_steps)
    assert all(s == OK for s in r["prep"])
    assert r["statuses"] == [OK] * 40
    assert abs(r["last"] - r["t"]) < 1e-9
    for row in r["outs"]:
        assert all(math.isfinite(float.fromhex(x)) for x in row if isinstance(x, str))


# --- status queries ----------------------------------------------------------------------------


@scenario
def status_queries(ctx):
    inst = ctx.instance()
    t0, h = inst.model.start_time, inst.model.step_size
    prep = initialize(inst) + [inst.do_step(t0, h), inst.do_step(t0 + h, h)]
    q = {
        "last_time": inst.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME),
        "terminated": inst.status("fmi2GetBooleanStatus", TERMINATED),
        "do_step_status": inst.status("fmi2GetStatus", DO_STEP_STATUS),
        "pending_status": inst.status("fmi2GetStringStatus", PENDING_STATUS),
        "integer_status": inst.status("fmi2GetIntegerStatus", DO_STEP_STATUS),
        "real_status_other_kind": inst.status("fmi2GetRealStatus", DO_STEP_STATUS),
    }
    inst.log.clear()
    nulls = {
        fn: inst.status(fn, kind, null_value=True)[0]
        for fn, kind in [
            ("fmi2GetStatus", DO_STEP_STATUS),
            ("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME),
            ("fmi2GetIntegerStatus", DO_STEP_STATUS),
            ("fmi2GetBooleanStatus", TERMINATED),
            ("fmi2GetStringStatus", PENDING_STATUS),
        ]
    }
    return {"prep": prep, "q": q, "nulls": nulls, "end": t0 + 2 * h, "log": inst.log.dump(), "env": inst.env}


def test_status_queries_after_a_step(fmu):
    r = run_case(fmu, status_queries)
    assert all(s == OK for s in r["prep"])
    q = r["q"]
    assert q["last_time"][0] == OK and abs(q["last_time"][1] - r["end"]) < 1e-12
    assert q["terminated"] == [OK, 0]
    # Nothing is ever pending (canRunAsynchronuously = false): these statuses do not exist.
    assert q["do_step_status"][0] == DISCARD
    assert q["pending_status"][0] == DISCARD
    assert q["integer_status"][0] == DISCARD
    assert q["real_status_other_kind"][0] == DISCARD
    for fn, st in r["nulls"].items():
        assert st == ERROR, f"{fn} with a NULL value pointer returned {st}"
        assert_logged(r["log"], fn, "NULL", status=ERROR)
    assert_log_sane(r["log"], r["env"])


# --- unsupported functions -------------------------------------------------------------------


@scenario
def unsupported_functions(ctx):
    inst = ctx.instance()
    prep = initialize(inst) + [inst.do_step(inst.model.start_time, inst.model.step_size)]
    out_vr = vr_array(_first_output_vr(inst))
    in_vr = vr_array([v.vr for v in inst.model.real_inputs][:1] or [0])
    d, dv, order = (C.c_double * 1)(1.0), (C.c_double * 1)(), (C.c_int * 1)(1)
    res = {}
    for fname, args in [
        ("fmi2GetDirectionalDerivative", (out_vr, 1, in_vr, 1, d, dv)),
        ("fmi2SetRealInputDerivatives", (in_vr, 1, order, d)),
        ("fmi2GetRealOutputDerivatives", (out_vr, 1, order, dv)),
    ]:
        inst.log.clear()
        st = inst.b.fn(fname)(inst.h, *args)
        res[fname] = {"status": st, "log": inst.log.dump(), "env": inst.env}
    return {"prep": prep, "res": res}


@pytest.mark.parametrize(
    "fname", ["fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives"]
)
def test_unsupported_function_is_an_error_with_reason(fmu, fname):
    flag, supported = {
        "fmi2GetDirectionalDerivative": ("providesDirectionalDerivative", bool),
        "fmi2SetRealInputDerivatives": ("canInterpolateInputs", bool),
        "fmi2GetRealOutputDerivatives": ("maxOutputDerivativeOrder", lambda x: int(x or 0) > 0),
    }[fname]
    if supported(fmu.model.cs[flag]):
        pytest.skip(f"{flag} declares it supported; this test is about the unsupported case")
    r = run_case(fmu, unsupported_functions)
    assert all(s == OK for s in r["prep"])
    assert_refused(r["res"][fname], fname, "not supported")


@scenario
def setup_experiment_values(ctx):
    out = {}
    for key, start, stop in [("start_nan", math.nan, None), ("stop_before_start", 1.0, 0.5),
                             ("start_inf", math.inf, None)]:  # fmt: skip
        inst = ctx.instance(key)
        out[key] = report(inst, inst.setup(start, stop))
    # A valid start time other than 0 is where the first step must begin.
    inst = ctx.instance("late")
    t0 = 1.5
    prep = initialize(inst, start=t0)
    st0, last0 = inst.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME)
    out["late"] = {"prep": prep, "last_before_step": [st0, last0], "from_zero": inst.do_step(0.0, 1e-3),
                   "from_t0": inst.do_step(t0, 1e-3), "t0": t0}  # fmt: skip
    return out


@pytest.mark.parametrize("case", ["start_nan", "stop_before_start", "start_inf"])
def test_setup_experiment_refuses_unusable_times(fmu, case):
    r = run_case(fmu, setup_experiment_values)[case]
    assert_refused(r, "fmi2SetupExperiment")


def test_start_time_is_the_first_communication_point(fmu):
    r = run_case(fmu, setup_experiment_values)["late"]
    assert all(s == OK for s in r["prep"])
    assert r["last_before_step"] == [OK, r["t0"]]
    assert r["from_zero"] == ERROR, "a first step from 0 although startTime = 1.5"
    assert r["from_t0"] == OK
