"""fmi2Get*/fmi2Set* rules: references, types, NULL arrays, causality and variability,
value checks, all-or-nothing sets. Variables come from each FMU's model description."""

from __future__ import annotations

import math

import pytest

from checks import ERROR, assert_log_sane, assert_logged, show
from fmi2_ctypes import OK, initialize, vr_array
from fmi2_runner import run_case, scenario

FAMILIES = ("Real", "Integer", "Boolean")
UNKNOWN_VR = 99999


def _rec(inst, status, **kw):
    r = {"status": status, "log": inst.log.dump(), "env": inst.env, **kw}
    inst.log.clear()
    return r


@scenario
def unknown_vr(ctx):
    inst = ctx.instance()
    out = {}
    for fam in FAMILIES:
        out[f"set_{fam}"] = _rec(inst, inst.set(fam, [UNKNOWN_VR], [0]))
    initialize(inst)
    inst.log.clear()
    for fam in FAMILIES:
        out[f"get_{fam}"] = _rec(inst, inst.get(fam, [UNKNOWN_VR])[0])
    return out


@pytest.mark.parametrize("op", [f"{a}_{f}" for a in ("set", "get") for f in FAMILIES])
def test_unknown_value_reference(fmu, op):
    r = run_case(fmu, unknown_vr)[op]
    assert r["status"] == ERROR
    assert_logged(r["log"], str(UNKNOWN_VR), status=ERROR)
    assert_log_sane(r["log"], r["env"])


@scenario
def wrong_type(ctx):
    inst = ctx.instance()
    m = inst.model
    initialize(inst)
    inst.log.clear()
    out = {}
    # Every variable read through every family but its own.
    for v in m.variables:
        for fam in FAMILIES:
            if fam != v.access:
                out[f"{v.name}:{fam}"] = _rec(inst, inst.get(fam, [v.vr])[0], vr=v.vr)
    return out


def test_wrong_type_value_reference(fmu):
    r = run_case(fmu, wrong_type)
    assert any(k.endswith(":Integer") for k in r), "no Real variable to read as Integer?"
    for key, x in r.items():
        assert x["status"] == ERROR, f"{key}: status {x['status']}"
        assert_logged(x["log"], str(x["vr"]), status=ERROR)


@scenario
def null_arrays(ctx):
    inst = ctx.instance()
    m = inst.model
    initialize(inst)
    inst.log.clear()
    out = {}
    for fam in FAMILIES:
        ct = inst._CT[fam]
        vs = [v for v in m.variables if v.access == fam]
        vr = vr_array([vs[0].vr] if vs else [0])
        val = (ct * 1)()
        for op in ("Get", "Set"):
            f = inst.b.fn(f"fmi2{op}{fam}")
            out[f"{op}{fam}:null_vr"] = _rec(inst, f(inst.h, None, 1, val))
            out[f"{op}{fam}:null_value"] = _rec(inst, f(inst.h, vr, 1, None))
            out[f"{op}{fam}:zero"] = _rec(inst, f(inst.h, None, 0, None))
    return out


def test_null_arrays(fmu):
    r = run_case(fmu, null_arrays)
    for key, x in r.items():
        if key.endswith(":zero"):
            assert x["status"] == OK, f"{key}: nvr = 0 with NULL arrays must be OK, got {x['status']}"
            assert x["log"] == [], show(x["log"])
        else:
            assert x["status"] == ERROR, f"{key}: {x['status']}"
            assert_logged(x["log"], "NULL", status=ERROR)


@scenario
def set_outputs(ctx):
    inst = ctx.instance()
    out = {}
    for phase in ("instantiated", "step_complete"):
        if phase == "step_complete":
            initialize(inst)
            inst.log.clear()
        for v in inst.model.outputs:
            out[f"{phase}:{v.name}"] = _rec(inst, inst.set_var(v, 0), name=v.name)
    return out


def test_setting_an_output_is_refused(fmu):
    r = run_case(fmu, set_outputs)
    assert r, "the model has no output"
    for key, x in r.items():
        assert x["status"] == ERROR, f"{key}: {x['status']}"
        assert_logged(x["log"], x["name"], "output", status=ERROR)


@scenario
def set_fixed_after_init(ctx):
    inst = ctx.instance()
    initialize(inst)
    inst.log.clear()
    out = {}
    for v in inst.model.fixed_parameters:
        before = inst.get_var(v)
        st = inst.set_var(v, v.start_value())
        out[v.name] = _rec(inst, st, before=before, after=inst.get_var(v))
    return out


def test_setting_fixed_parameter_after_init_is_refused(fmu):
    r = run_case(fmu, set_fixed_after_init)
    assert r, "the model has no fixed parameter"
    for name, x in r.items():
        assert x["status"] == ERROR, f"{name}: {x['status']}"
        assert_logged(x["log"], name, status=ERROR)
        assert x["after"] == x["before"]


@scenario
def non_finite_reals(ctx):
    inst = ctx.instance()
    out = {}
    for v in inst.model.real_parameters + inst.model.real_inputs:
        for label, x in (("nan", math.nan), ("+inf", math.inf), ("-inf", -math.inf)):
            out[f"{v.causality}:{v.name}:{label}"] = _rec(inst, inst.set_var(v, x), name=v.name)
    # Inputs are settable after initialization too: the check must hold there as well.
    initialize(inst)
    inst.log.clear()
    for v in inst.model.real_inputs:
        out[f"input-after-init:{v.name}:nan"] = _rec(inst, inst.set_var(v, math.nan), name=v.name)
    return out


@pytest.mark.parametrize("causality", ["parameter", "input"])
def test_non_finite_real_is_refused(fmu, causality):
    r = run_case(fmu, non_finite_reals)
    cases = {k: x for k, x in r.items() if k.startswith(causality)}
    if not cases:
        pytest.skip(f"{fmu.name} has no Real {causality}")
    for key, x in cases.items():
        assert x["status"] == ERROR, f"{key}: {x['status']}"
        assert_logged(x["log"], x["name"], status=ERROR)


@scenario
def enumerations(ctx):
    inst = ctx.instance()
    out = {}
    for v in inst.model.enumerations:
        n = len(v.items)
        for bad in (0, n + 1, -1):
            out[f"{v.name}:{bad}"] = _rec(inst, inst.set_var(v, bad), name=v.name, items=v.items)
        # every item is accepted, and reads back (in initialization mode, where get is legal)
        out[f"{v.name}:valid"] = {
            "statuses": [inst.set_var(v, value) for _, value in v.items],
            "log": inst.log.dump(),
        }
        inst.log.clear()
    inst.setup()
    inst.enter()
    readback = {}
    for v in inst.model.enumerations:
        readback[v.name] = [(inst.set_var(v, value), inst.get_var(v)) for _, value in v.items]
    return {"cases": out, "readback": readback}


def test_enumeration_out_of_range_is_refused_listing_items(fmu):
    if not fmu.model.enumerations:
        pytest.skip(f"{fmu.name} has no Enumeration variable")
    r = run_case(fmu, enumerations)["cases"]
    for key, x in r.items():
        if key.endswith(":valid"):
            continue
        assert x["status"] == ERROR, f"{key}: {x['status']}"
        hit = assert_logged(x["log"], x["name"], status=ERROR)
        for item, value in x["items"]:
            assert item in hit["text"] and str(value) in hit["text"], f"{item} not listed: {hit['text']}"


def test_enumeration_items_are_accepted(fmu):
    if not fmu.model.enumerations:
        pytest.skip(f"{fmu.name} has no Enumeration variable")
    r = run_case(fmu, enumerations)
    for v in fmu.model.enumerations:
        assert r["cases"][f"{v.name}:valid"]["statuses"] == [OK] * len(v.items)
        assert r["readback"][v.name] == [[OK, [OK, value]] for _, value in v.items]


@scenario
def refused_set_changes_nothing(ctx):
    inst = ctx.instance()
    m = inst.model
    reals = m.real_parameters
    result = {"calls": {}}
    if len(reals) >= 1:
        p = reals[0]
        good = (p.start_value() or 0.0) * 1.25 + 0.125  # inside the first parameter's range in every FMU
        result["calls"]["accepted"] = inst.set_var(p, good)
        # All or nothing: one valid value and one NaN in the same call -> nothing written.
        others = reals[1:2] or [p]
        arr = [p.vr, others[0].vr]
        result["calls"]["mixed"] = inst.set_real(arr, [good * 2.0, math.nan])
        result["p"] = {"name": p.name, "expected": good}
    for v in m.enumerations:
        result["calls"][f"enum:{v.name}"] = inst.set_var(v, 0)
    result["calls"].update({f"init{i}": s for i, s in enumerate(initialize(inst))})
    if reals:
        result["p"]["after_init"] = inst.get_var(p)
        result["calls"]["fixed_after_init"] = inst.set_var(p, good * 3.0)
        result["p"]["after_refused"] = inst.get_var(p)
    result["enums"] = {v.name: (inst.get_var(v), v.start_value()) for v in m.enumerations}
    result["log"] = inst.log.dump()
    return result


def test_refused_set_changes_nothing(fmu):
    r = run_case(fmu, refused_set_changes_nothing)
    c = r["calls"]
    if "p" not in r and not r["enums"]:
        pytest.skip("no Real parameter and no Enumeration")
    if "p" in r:
        assert c["accepted"] == OK, show(r["log"])
        assert c["mixed"] == ERROR
        assert c["fixed_after_init"] == ERROR
        p = r["p"]
        assert p["after_init"] == [OK, p["expected"]], f"{p['name']}: {p}"
        assert p["after_refused"] == [OK, p["expected"]]
    for k, s in c.items():
        if k.startswith("enum:"):
            assert s == ERROR
        if k.startswith("init"):
            assert s == OK, f"{k}: {s}\n{show(r['log'])}"
    for name, (got, start) in r["enums"].items():
        assert got == [OK, start], f"{name}: refused set changed it to {got}"


@scenario
def valid_sets(ctx):
    # Values the model description itself gives (start values) are accepted in every phase
    # where the variable is settable; inputs also after initialization, and read back.
    inst = ctx.instance()
    m = inst.model
    out = {"instantiated": {}, "init_mode": {}, "step_complete": {}}
    settable = [v for v in m.variables if v.causality in ("parameter", "input") and v.start is not None]
    for v in settable:
        out["instantiated"][v.name] = inst.set_var(v, v.start_value())
    inst.setup()
    inst.enter()
    for v in settable:
        out["init_mode"][v.name] = inst.set_var(v, v.start_value())
    inst.exit()
    for i, v in enumerate(m.real_inputs):
        x = 0.001 * (i + 1)
        out["step_complete"][v.name] = [inst.set_var(v, x), inst.get_var(v), x]
    return {"out": out, "log": inst.log.dump()}


def test_valid_sets_are_accepted(fmu):
    r = run_case(fmu, valid_sets)
    out = r["out"]
    for phase in ("instantiated", "init_mode"):
        bad = {k: s for k, s in out[phase].items() if s != OK}
        assert bad == {}, f"{phase}: {bad}\n{show(r['log'])}"
    for name, (st, (gst, got), want) in out["step_complete"].items():
        assert st == OK and gst == OK and got == want, name
