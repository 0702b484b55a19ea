"""Freed, double-freed, stale and foreign handles (issue 8, item 1).

The layer's contract: a component or FMU state that is not a live one of this FMU -- freed,
freed twice, pointing to unmapped memory, to some buffer, to another FMU's instance, or a
handle freed and whose memory now holds a new instance -- is refused with fmi2Error before
anything is read through it, and fmi2FreeInstance of such a handle does nothing. Every case
runs in its own child process (a crash fails that case only and cannot disturb the next).
"""

from __future__ import annotations

import ctypes as C

import pytest

from checks import ERROR, show
from fmi2_ctypes import OK, Fmi2Binary, LogRecorder, initialize, input_signal, run_steps
from fmi2_runner import run_case, scenario
from test_instantiate import NULL_FUNCTIONS, _null_call_args

WRONG_GUID = b"{00000000-1111-2222-3333-444444444444}"


def _call_all(binary, h) -> dict[str, list]:
    """Every function that takes a component, called with `h` and otherwise valid-looking
    arguments; the status of each, and whether it wrote an FMU-state handle."""
    out = {}
    for fname in NULL_FUNCTIONS:
        args, (s, _) = _null_call_args(fname)
        out[fname] = [binary.fn(fname)(h, *args), s.value]
    return out


def _not_refused(calls: dict[str, list]) -> dict[str, list]:
    return {f: v for f, v in calls.items() if v[0] != ERROR or v[1] is not None}


def _assert_refused_and_usable(r: dict, what: str) -> None:
    """Every call of `_call_all` was refused, and a new instance works afterwards."""
    bad = _not_refused(r["calls"])
    assert bad == {}, f"calls with {what} not refused with fmi2Error ([status, state handle written]): {bad}"
    if "after" in r:
        assert all(s == OK for s in r["after"]), f"a new instance fails after the calls with {what}: {r['after']}"


def _usable(ctx, name: str = "after") -> list[int]:
    """A new instance still works (the heap is intact)."""
    inst = ctx.instance(name)
    m = inst.model
    st = initialize(inst)
    _, steps, _ = run_steps(inst, 3, m.step_size, m.start_time, record=False)
    return st + steps


# --- freed and double-freed instances -------------------------------------------------------------


@scenario(fresh=True)
def double_free_instance(ctx):
    inst = ctx.instance("twice")
    initialize(inst)
    h = inst.h.value
    free = ctx.binary.fn("fmi2FreeInstance")
    free(h)
    free(h)  # today: "free(): double free detected" aborts the process
    inst.h = C.c_void_p(None)
    return {"after": _usable(ctx)}


def test_double_free_instance_is_harmless(fmu):
    r = run_case(fmu, double_free_instance)
    assert all(s == OK for s in r["after"]), f"a new instance fails after a double free: {r['after']}"


@scenario(fresh=True)
def calls_on_freed_handle(ctx):
    inst = ctx.instance("freed")
    initialize(inst)
    h = inst.h.value
    ctx.binary.fn("fmi2FreeInstance")(h)
    inst.h = C.c_void_p(None)
    return {"calls": _call_all(ctx.binary, h), "log": inst.log.dump(), "after": _usable(ctx)}


def test_every_call_on_a_freed_handle_is_an_error(fmu):
    _assert_refused_and_usable(run_case(fmu, calls_on_freed_handle), "a freed handle")


@scenario(fresh=True)
def stale_handle_after_reuse(ctx, n_steps: int = 20):
    """a is freed; b is instantiated, likely at a's address; a's stale handle must not drive b."""
    m = ctx.model
    h = m.step_size
    # b's expected run, on an instance of its own.
    ref = ctx.instance("ref")
    initialize(ref, variant=1)
    expected, _, _ = run_steps(ref, n_steps, h, m.start_time, variant=1)
    ref.free()
    a = ctx.instance("a")
    initialize(a)
    stale = a.h.value
    ctx.binary.fn("fmi2FreeInstance")(stale)
    a.h = C.c_void_p(None)
    b = ctx.instance("b")
    same_address = b.h.value == stale
    initialize(b, variant=1)
    got, statuses, stale_calls = [], [], []
    t = m.start_time
    for k in range(n_steps):
        b.set_values(input_signal(m, t, 1))
        # The stale handle tries to drive b: a step, a set of every input, a reset.
        stale_calls.append(ctx.binary.fn("fmi2DoStep")(stale, t, h, 1))
        if m.real_inputs:
            vrs = [v.vr for v in m.real_inputs]
            vals = (C.c_double * len(vrs))(*[0.5] * len(vrs))
            stale_calls.append(ctx.binary.fn("fmi2SetReal")(stale, (C.c_uint * len(vrs))(*vrs), len(vrs), vals))
        statuses.append(b.do_step(t, h))
        t = m.start_time + (k + 1) * h
        got.append(b.read_outputs())
    stale_calls.append(ctx.binary.fn("fmi2Terminate")(stale))
    stale_calls.append(ctx.binary.fn("fmi2Reset")(stale))
    ctx.binary.fn("fmi2FreeInstance")(stale)  # must not free b
    after = b.do_step(t, h)
    return {"same_address": same_address, "stale_calls": stale_calls, "statuses": statuses,
            "expected": expected, "got": got, "after": after, "log": b.log.dump()}  # fmt: skip


def test_stale_handle_does_not_drive_a_new_instance_at_the_same_address(fmu):
    r = run_case(fmu, stale_handle_after_reuse)
    not_refused = sorted({s for s in r["stale_calls"] if s != ERROR})
    where = "at the freed instance's address" if r["same_address"] else "at another address"
    assert not_refused == [], f"calls through a stale handle (new instance {where}) returned {not_refused}, not fmi2Error"
    assert r["statuses"] == [OK] * len(r["statuses"]), show(r["log"])
    assert r["got"] == r["expected"], f"the new instance ({where}) was changed through the stale handle"
    assert r["after"] == OK, f"fmi2FreeInstance(stale handle) freed the new instance {where}: {show(r['log'])}"


@scenario(fresh=True)
def wrong_guid_after_free(ctx):
    """The issue's sequence: the refused fmi2Instantiate builds an instance (magic included)
    where the freed one was, then drops it with the magic still set. Whether the magic then
    survives in the freed memory depends on the allocator (glibc writes its free-list
    pointers over the first bytes unless the block merges with a free neighbour), so today
    this case fails only for some heap layouts; the fuzzer meets the others."""
    a = ctx.instance("a")
    initialize(a)
    stale = a.h.value
    ctx.binary.fn("fmi2FreeInstance")(stale)
    a.h = C.c_void_p(None)
    rec = LogRecorder()
    refused = ctx.binary.instantiate_raw(name=b"wrong", guid=WRONG_GUID, recorder=rec, env=ctx.binary.new_env())
    calls = _call_all(ctx.binary, stale)
    ctx.binary.fn("fmi2FreeInstance")(stale)  # today: a double free, the process aborts
    return {"refused_null": not refused, "calls": calls, "after": _usable(ctx)}


def test_wrong_guid_instantiate_leaves_nothing_a_stale_pointer_can_use(fmu):
    r = run_case(fmu, wrong_guid_after_free)
    assert r["refused_null"], "fmi2Instantiate with a wrong GUID returned a component"
    _assert_refused_and_usable(r, "the stale handle of a freed instance, after a refused fmi2Instantiate")


# --- foreign handles ----------------------------------------------------------------------------


@scenario(fresh=True)
def wild_pointer(ctx):
    """(void*)0x10: not a pointer to anything; reading through it is a segmentation fault."""
    term = ctx.binary.fn("fmi2Terminate")(0x10)
    calls = _call_all(ctx.binary, 0x10)
    ctx.binary.fn("fmi2FreeInstance")(0x10)
    return {"terminate": term, "calls": calls, "after": _usable(ctx)}


def test_terminate_of_a_wild_pointer_is_an_error(fmu):
    r = run_case(fmu, wild_pointer)
    assert r["terminate"] == ERROR, f"fmi2Terminate((void*)0x10) returned {r['terminate']}"
    _assert_refused_and_usable(r, "component (void*)0x10")


@scenario(fresh=True)
def zeroed_buffer_as_handle(ctx):
    zeros = C.create_string_buffer(4096)
    calls = _call_all(ctx.binary, C.addressof(zeros))
    ctx.binary.fn("fmi2FreeInstance")(C.addressof(zeros))
    return {"calls": calls, "after": _usable(ctx)}


def test_a_python_buffer_is_not_a_component(fmu):
    _assert_refused_and_usable(run_case(fmu, zeroed_buffer_as_handle), "a zeroed Python buffer as component")


@scenario(fresh=True)
def forged_copy_as_handle(ctx):
    """Handles near a live one, as a master that mangles or forges them would pass: one bit
    changed, a later generation of the same slot, the handle's low 48 bits (what it would be if
    it were an address), and a buffer holding the handle's bytes. A handle is opaque: none of
    these may be taken for the live instance, and nothing may read memory through them."""
    inst = ctx.instance("original")
    initialize(inst)
    h = inst.h.value
    holder = C.create_string_buffer(h.to_bytes(8, "little"), 64)
    forged = [h ^ 1, h ^ (1 << 21), (h + (2 << 20)) & (2**64 - 1), h & (2**48 - 1), C.addressof(holder)]
    calls = {}
    for f in forged:
        for name, v in _call_all(ctx.binary, f).items():
            calls[f"{name}({f:#x})"] = v
        ctx.binary.fn("fmi2FreeInstance")(f)
    st = inst.do_step(inst.model.start_time, inst.model.step_size)
    return {"calls": calls, "original_step": st, "log": inst.log.dump()}


def test_a_forged_handle_is_not_a_component(fmu):
    r = run_case(fmu, forged_copy_as_handle)
    _assert_refused_and_usable(r, "a forged neighbour of a live instance handle as component")
    assert r["original_step"] == OK, show(r["log"])


@scenario(fresh=True)
def other_fmus_instance(ctx, other_dir: str):
    ob = Fmi2Binary(other_dir)
    other = ob.instance("other")
    initialize(other)
    calls = _call_all(ctx.binary, other.h.value)
    ctx.binary.fn("fmi2FreeInstance")(other.h.value)  # this FMU must not free the other's instance
    m = other.model
    _, steps, _ = run_steps(other, 3, m.step_size, m.start_time, record=False)
    other.free()
    return {"calls": calls, "other_steps": steps, "log": other.log.dump(), "after": _usable(ctx)}


def test_another_fmus_instance_is_refused(fmu, all_fmus):
    others = [f for name, f in all_fmus.items() if name != fmu.name]
    if not others:
        pytest.skip("only one FMU packaged")
    for o in others:
        r = run_case(fmu, other_fmus_instance, other_dir=str(o.dir))
        _assert_refused_and_usable(r, f"an instance of {o.name} as component of {fmu.name}")
        assert r["other_steps"] == [OK] * 3, (
            f"{o.name}'s instance no longer works after {fmu.name}'s calls on it:\n{show(r['log'])}"
        )


# --- FMU states --------------------------------------------------------------------------------------


def _state_calls(inst, s_value) -> dict[str, int]:
    """The FMU-state functions with state `s_value` (the instance is valid)."""
    f = inst.b.fn
    n = C.c_size_t(0)
    buf = C.create_string_buffer(64)
    into = C.c_void_p(s_value)
    return {
        "fmi2SetFMUstate": f("fmi2SetFMUstate")(inst.h, s_value),
        "fmi2SerializedFMUstateSize": f("fmi2SerializedFMUstateSize")(inst.h, s_value, C.byref(n)),
        "fmi2SerializeFMUstate": f("fmi2SerializeFMUstate")(inst.h, s_value, buf, 64),
        "fmi2GetFMUstate(into it)": f("fmi2GetFMUstate")(inst.h, C.byref(into)),
    }


def _freeing(inst, s_value) -> int:
    s = C.c_void_p(s_value)
    return inst.b.fn("fmi2FreeFMUstate")(inst.h, C.byref(s))


@scenario(fresh=True)
def freed_states(ctx):
    inst = ctx.instance()
    m = inst.model
    initialize(inst)
    run_steps(inst, 5, m.step_size, m.start_time, record=False)
    st, s = inst.get_state()
    stale = s.value
    first = inst.free_state(s)
    n_log = len(inst.log.records)
    calls = _state_calls(inst, stale)
    second = _freeing(inst, stale)  # a double free of the state
    log = inst.log.dump()[n_log:]
    step = inst.do_step(m.start_time + 5 * m.step_size, m.step_size)
    return {"get": st, "first_free": first, "calls": calls, "second_free": second, "log": log,
            "step": step, "after": _usable(ctx)}  # fmt: skip


def test_freed_and_double_freed_states_are_refused(fmu):
    if not fmu.model.cs["canGetAndSetFMUstate"]:
        pytest.skip("canGetAndSetFMUstate = false")
    r = run_case(fmu, freed_states)
    assert r["get"] == OK and r["first_free"] == OK
    bad = {k: v for k, v in r["calls"].items() if v != ERROR}
    assert bad == {}, f"calls with a freed FMU state not refused with fmi2Error: {bad}"
    assert r["second_free"] == ERROR, f"fmi2FreeFMUstate of a freed state returned {r['second_free']}"
    errors = [x for x in r["log"] if x["status"] == ERROR]
    assert len(errors) >= len(r["calls"]) + 1, f"each refusal must log why:\n{show(r['log'])}"
    assert r["step"] == OK, "the instance is not usable after the refused state calls"
    assert all(s == OK for s in r["after"]), r["after"]


@scenario(fresh=True)
def foreign_states(ctx, other_dir: str | None):
    inst = ctx.instance()
    m = inst.model
    initialize(inst)
    cases = {}
    zeros = C.create_string_buffer(4096)
    cases["zeroed Python buffer"] = C.addressof(zeros)
    cases["(void*)0x10"] = 0x10
    cases["the instance handle"] = inst.h.value
    st, s = inst.get_state()
    holder = C.create_string_buffer(s.value.to_bytes(8, "little"), 64)
    cases["a buffer holding a live state's handle"] = C.addressof(holder)
    cases["a live state's handle with one bit changed"] = s.value ^ 1
    cases["a later generation of a live state's slot"] = (s.value + (2 << 20)) & (2**64 - 1)
    keep = []
    if other_dir is not None:
        ob = Fmi2Binary(other_dir)
        other = ob.instance("other")
        keep.append(other)
        initialize(other)
        ost = C.c_void_p(None)
        ob.fn("fmi2GetFMUstate")(other.h, C.byref(ost))
        cases["another FMU's state"] = ost.value
    out = {}
    for name, v in cases.items():
        n_log = len(inst.log.records)
        calls = _state_calls(inst, v)
        calls["fmi2FreeFMUstate"] = _freeing(inst, v)
        out[name] = {"calls": calls, "log": inst.log.dump()[n_log:]}
    step = inst.do_step(m.start_time, m.step_size)
    inst.free_state(s)
    return {"cases": out, "step": step, "log": inst.log.dump()}


def test_foreign_state_pointers_are_refused(fmu, all_fmus):
    if not fmu.model.cs["canGetAndSetFMUstate"]:
        pytest.skip("canGetAndSetFMUstate = false")
    other = next((f for name, f in all_fmus.items() if name != fmu.name and f.model.cs["canGetAndSetFMUstate"]), None)
    r = run_case(fmu, foreign_states, other_dir=str(other.dir) if other else None)
    bad = {name: {k: v for k, v in c["calls"].items() if v != ERROR} for name, c in r["cases"].items()}
    bad = {k: v for k, v in bad.items() if v}
    assert bad == {}, f"foreign FMU-state pointers not refused with fmi2Error: {bad}"
    unlogged = [name for name, c in r["cases"].items() if sum(x["status"] == ERROR for x in c["log"]) < len(c["calls"])]
    assert unlogged == [], f"refusals without a logged reason for: {unlogged}\n{show(r['log'])}"
    assert r["step"] == OK, f"the instance is not usable after the refused state calls:\n{show(r['log'])}"
