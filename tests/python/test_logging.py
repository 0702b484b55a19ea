"""fmi2SetDebugLogging, the call trace, silence when logging is off, and messages that carry
'%' (the logger is printf-like: a stray conversion would read varargs that do not exist)."""

from __future__ import annotations

import pytest

from checks import ERROR, assert_log_sane, assert_logged, show
from fmi2_ctypes import LAST_SUCCESSFUL_TIME, OK, LogRecorder, initialize, input_signal, run_steps
from fmi2_runner import run_case, scenario

NASTY = "a%s%n%d"  # would crash or print garbage if passed to printf as a format


def _rec(inst, status, **kw):
    r = {"status": status, "log": inst.log.dump(), "env": inst.env, **kw}
    inst.log.clear()
    return r


@scenario
def set_debug_logging(ctx):
    inst = ctx.instance()
    cats = inst.model.log_categories
    out = {
        "unknown": _rec(inst, inst.set_debug_logging(True, ["logNoSuchCategory"])),
        "null_array": _rec(inst, inst.set_debug_logging(True, None, n=2)),
        "null_element": _rec(inst, inst.set_debug_logging(True, [cats[0] if cats else "logAll", None])),
        "all_on": _rec(inst, inst.set_debug_logging(True, None, n=0)),
        "all_off": _rec(inst, inst.set_debug_logging(False, None, n=0)),
        "declared_together": _rec(inst, inst.set_debug_logging(True, cats)),
    }
    for c in cats:
        out[f"on:{c}"] = _rec(inst, inst.set_debug_logging(True, [c]))
        out[f"off:{c}"] = _rec(inst, inst.set_debug_logging(False, [c]))
    # Legal in every state but start/end: try it after initialization and after a step too.
    initialize(inst)
    inst.do_step(inst.model.start_time, inst.model.step_size)
    inst.log.clear()
    out["after_step"] = _rec(inst, inst.set_debug_logging(True, cats[:1]))
    out["unknown_after_step"] = _rec(inst, inst.set_debug_logging(True, ["logNoSuchCategory"]))
    return out


def test_set_debug_logging_refusals(fmu):
    r = run_case(fmu, set_debug_logging)
    for key, needles in [
        ("unknown", ["logNoSuchCategory"]),
        ("unknown_after_step", ["logNoSuchCategory"]),
        ("null_array", ["NULL"]),
        ("null_element", ["NULL"]),
    ]:
        x = r[key]
        assert x["status"] == ERROR, f"{key}: {x['status']}"
        assert_logged(x["log"], "fmi2SetDebugLogging", *needles, status=ERROR)
        assert_log_sane(x["log"], x["env"])


def test_set_debug_logging_accepts_declared_categories(fmu):
    assert fmu.model.log_categories, "no LogCategories declared"
    r = run_case(fmu, set_debug_logging)
    for key, x in r.items():
        if key.startswith(("on:", "off:", "all_", "declared_", "after_step")):
            assert x["status"] == OK, f"{key}: {x['status']}\n{show(x['log'])}"


@scenario
def call_trace(ctx):
    inst = ctx.instance()
    m = inst.model
    prep = initialize(inst)
    inst.log.clear()
    st = inst.set_debug_logging(True, ["logCalls"])
    inst.log.clear()
    calls = {}

    def traced(name, fn):
        n0 = len(inst.log.records)
        status = fn()
        calls[name] = {"status": status, "log": [r.as_dict() for r in inst.log.records[n0:]]}

    t0, h = m.start_time, m.step_size
    if m.real_inputs:
        traced("fmi2SetReal", lambda: inst.set_values(input_signal(m, t0)))
    traced("fmi2DoStep", lambda: inst.do_step(t0, h))
    traced("fmi2GetReal", lambda: inst.get_real([v.vr for v in m.real_outputs])[0])
    traced("fmi2GetRealStatus", lambda: inst.status("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME)[0])
    traced("fmi2DoStep#2", lambda: inst.do_step(t0 + h, h))
    off = inst.set_debug_logging(False, ["logCalls"])
    inst.log.clear()
    _, statuses, _ = run_steps(inst, 10, h, t0 + 2 * h)
    return {"prep": prep, "on": st, "off": off, "calls": calls, "after_off": inst.log.dump(),
            "after_off_steps": statuses, "env": inst.env, "categories": m.log_categories}  # fmt: skip


def test_log_calls_traces_every_call(fmu):
    if "logCalls" not in fmu.model.log_categories:
        pytest.skip("no logCalls category declared")
    r = run_case(fmu, call_trace)
    assert r["on"] == OK and r["off"] == OK
    for name, c in r["calls"].items():
        fname = name.split("#")[0]
        assert c["status"] == OK, f"{name}: {c['status']}"
        hits = [x for x in c["log"] if x["category"] == "logCalls" and fname in x["text"]]
        assert hits, f"{name} was not traced:\n{show(c['log'])}"
        assert_log_sane(c["log"], r["env"], instance="inst")
        assert {x["category"] for x in c["log"]} <= set(r["categories"])
    assert r["after_off_steps"] == [OK] * 10
    assert r["after_off"] == [], f"trace still on after switching logCalls off:\n{show(r['after_off'])}"


@scenario
def silent_run(ctx):
    inst = ctx.instance(logging_on=False)
    prep = initialize(inst)
    off = inst.set_debug_logging(False, None, n=0)
    inst.log.clear()
    _, statuses, _ = run_steps(inst, 100, inst.model.step_size, inst.model.start_time)
    return {"prep": prep, "off": off, "statuses": statuses, "log": inst.log.dump()}


def test_no_message_at_all_when_logging_is_off(fmu):
    r = run_case(fmu, silent_run)
    assert all(s == OK for s in r["prep"]) and r["off"] == OK
    assert r["statuses"] == [OK] * 100
    assert r["log"] == [], f"{len(r['log'])} messages during 100 quiet steps:\n{show(r['log'][:10])}"


@scenario
def percent_in_values(ctx):
    b = ctx.binary
    out = {}
    # 1. An instance whose name is a printf bomb; it logs (logging on) and refuses things.
    inst = ctx.instance(NASTY, logging_on=True)
    initialize(inst)
    inst.set_debug_logging(True, [f"c{NASTY}"])
    inst.do_step(inst.model.start_time + 1.0, inst.model.step_size)  # refused: does not continue
    out["instance"] = {"log": inst.log.dump(), "env": inst.env}
    # 2. A wrong GUID and an unparsable resource URI, both echoed in the messages.
    for key, kw in [
        ("guid", {"guid": f"{{{NASTY}}}".encode()}),
        ("resource", {"resource": f"file:///tmp/{NASTY}".encode()}),
    ]:
        rec = LogRecorder()
        env = b.new_env()
        h = b.instantiate_raw(name=NASTY.encode(), recorder=rec, env=env, logging_on=1, **kw)
        if h:
            b.fn("fmi2FreeInstance")(h)
        out[key] = {"null": not h, "log": rec.dump(), "env": env}
    return out


def test_percent_in_messages_is_printed_verbatim(fmu):
    r = run_case(fmu, percent_in_values)
    for key, x in r.items():
        assert x["log"], f"{key}: nothing was logged"
        # instanceName is not a format string: it must arrive unescaped.
        assert_log_sane(x["log"], x["env"], instance=NASTY)
    assert_logged(r["instance"]["log"], f"c{NASTY}", status=ERROR)
    assert r["guid"]["null"]
    assert_logged(r["guid"]["log"], "GUID", f"{{{NASTY}}}", status=ERROR)
    assert not r["resource"]["null"], "a bad resource URI is reported, resources are optional"
    assert_logged(r["resource"]["log"], f"/tmp/{NASTY}")


@scenario
def callbacks_copied_by_value(ctx):
    b = ctx.binary
    rec = LogRecorder()
    env = b.new_env()
    cb = b.callbacks(rec, env)
    h = b.instantiate_raw(name=b"copy", functions=cb, recorder=rec, env=env)
    # The master reuses its struct after fmi2Instantiate returned: the FMU must have copied
    # the logger and the environment (notes 1.2), not kept the pointer.
    cb.logger = type(cb.logger)()  # NULL
    cb.componentEnvironment = b.new_env()
    from fmi2_ctypes import Instance

    inst = Instance(b, h, rec, env, "copy")
    st = inst.set_debug_logging(True, ["logNoSuchCategory"])
    inst.free()
    return {"null": not h, "status": st, "log": rec.dump(), "env": env}


def test_callbacks_are_copied_by_value(fmu):
    r = run_case(fmu, callbacks_copied_by_value)
    assert not r["null"]
    assert r["status"] == ERROR
    assert_logged(r["log"], "logNoSuchCategory", status=ERROR)
    assert_log_sane(r["log"], r["env"], instance="copy")
