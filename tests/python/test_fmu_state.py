"""fmi2Reset and the FMU state functions: replays must be bit-exact, serialized states must be
plain bytes that restore in another process, and corrupt bytes must be refused."""

from __future__ import annotations

import ctypes as C
import struct

import pytest

from checks import ERROR, assert_log_sane, assert_logged, show
from fmi2_ctypes import OK, accepted_variant, initialize, input_signal, run_steps
from fmi2_runner import run_case, scenario

N = 40  # steps per run segment: enough for filters/observers/delay lines to carry state


@pytest.fixture(autouse=True)
def _needs_state(request):
    # Every test here but Reset needs canGetAndSetFMUstate; skip where the FMU says it has none.
    if "fmu" in request.fixturenames and "reset" not in request.node.name:
        fmu = request.getfixturevalue("fmu")
        if not fmu.model.cs["canGetAndSetFMUstate"]:
            pytest.skip("canGetAndSetFMUstate = false")
        if "serializ" in request.node.name and not fmu.model.cs["canSerializeFMUstate"]:
            pytest.skip("canSerializeFMUstate = false")


# --- reset -----------------------------------------------------------------------------------


@scenario
def reset_and_rerun(ctx):
    b = ctx.binary
    m = b.model
    params = accepted_variant(b)
    inst = ctx.instance()
    t0, h = m.start_time, m.step_size
    first = initialize(inst, params)
    outs1, st1, _ = run_steps(inst, N, h, t0)
    reset = inst.reset()
    # After Reset the instance is in Instantiated with the start values back; they can be
    # read only from initialization mode on.
    again = [inst.setup(t0), inst.enter()]
    starts = {}
    for v in m.variables:
        if v.causality in ("parameter", "input") and v.start is not None:
            st, got = inst.get_var(v)
            starts[v.name] = [st, got, v.start_value()]
    again.append(inst.set_values(params))
    if m.real_inputs:
        again.append(inst.set_values(input_signal(m, t0)))
    again.append(inst.exit())
    outs2, st2, _ = run_steps(inst, N, h, t0)
    return {"first": first, "reset": reset, "again": again, "st1": st1, "st2": st2,
            "outs1": outs1, "outs2": outs2, "starts": starts,
            "varied": sorted(v.name for v in params), "log": inst.log.dump()}  # fmt: skip


def test_reset_restores_start_values_and_replays_bit_exactly(fmu):
    r = run_case(fmu, reset_and_rerun)
    assert all(s == OK for s in r["first"]), show(r["log"])
    assert r["reset"] == OK
    assert all(s == OK for s in r["again"]), show(r["log"])
    assert r["st1"] == [OK] * N and r["st2"] == [OK] * N
    changed = {k: v for k, v in r["starts"].items() if v[0] != OK or v[1] != v[2]}
    assert changed == {}, f"not back at their start values after fmi2Reset: {changed}"
    if fmu.model.fixed_parameters:
        assert r["varied"], "no parameter variant accepted: the reset of parameters was not exercised"
    assert r["outs2"] == r["outs1"]


# --- get / set state ---------------------------------------------------------------------------


@scenario
def state_replay(ctx):
    b = ctx.binary
    m = b.model
    inst = ctx.instance()
    t0, h = m.start_time, m.step_size
    prep = initialize(inst, accepted_variant(b))
    run_steps(inst, N, h, t0, record=False)
    t1 = t0 + N * h
    st_get, s = inst.get_state()
    at_get = inst.read_outputs()
    outs_a, st_a, _ = run_steps(inst, N, h, t1)
    st_set = inst.set_state(s)
    at_set = inst.read_outputs()
    outs_b, st_b, _ = run_steps(inst, N, h, t1)
    # Overwrite the existing state in place with the current one (at t1 + N h).
    t2 = t1 + N * h
    handle_before = s.value
    st_over, s2 = inst.get_state(into=s)
    same_handle = s2.value == handle_before
    st_fresh, fresh = inst.get_state()
    ser_over = inst.serialize(s2)[1].hex() if m.cs["canSerializeFMUstate"] else None
    ser_fresh = inst.serialize(fresh)[1].hex() if m.cs["canSerializeFMUstate"] else None
    outs_c, _, _ = run_steps(inst, N, h, t2)
    st_set2 = inst.set_state(s2)
    outs_d, st_d, _ = run_steps(inst, N, h, t2)
    frees = [inst.free_state(s2), inst.free_state(fresh)]
    return {"prep": prep, "get": st_get, "set": st_set, "at_get": at_get, "at_set": at_set,
            "outs_a": outs_a, "outs_b": outs_b, "st_a": st_a, "st_b": st_b,
            "over": st_over, "same_handle": same_handle, "fresh": st_fresh,
            "ser_over": ser_over, "ser_fresh": ser_fresh, "set2": st_set2,
            "outs_c": outs_c, "outs_d": outs_d, "st_d": st_d, "frees": frees,
            "log": inst.log.dump()}  # fmt: skip


def test_state_get_set_replays_bit_exactly(fmu):
    r = run_case(fmu, state_replay)
    assert all(s == OK for s in r["prep"]), show(r["log"])
    assert r["get"] == OK and r["set"] == OK
    assert r["st_a"] == [OK] * N and r["st_b"] == [OK] * N, show(r["log"])
    assert r["at_set"] == r["at_get"], "outputs right after fmi2SetFMUstate differ from those when it was taken"
    assert r["outs_b"] == r["outs_a"]
    # The outputs move over the replayed steps, so the comparison above means something.
    assert len({tuple(o) for o in r["outs_a"]}) > 1


def test_get_state_into_existing_state_overwrites_it(fmu):
    r = run_case(fmu, state_replay)
    assert r["over"] == OK and r["fresh"] == OK
    assert r["same_handle"], "fmi2GetFMUstate allocated a new state although *FMUstate was not NULL"
    if r["ser_over"] is not None:
        assert r["ser_over"] == r["ser_fresh"], "the overwritten state differs from a fresh one"
    assert r["set2"] == OK and r["st_d"] == [OK] * N
    assert r["outs_d"] == r["outs_c"]
    assert r["frees"] == [OK, OK]


@scenario
def free_state_variants(ctx):
    inst = ctx.instance()
    initialize(inst)
    null_state = C.c_void_p(None)
    st_null_state = inst.free_state(null_state)
    st_null_ptr = inst.b.fn("fmi2FreeFMUstate")(inst.h, None)
    st_get, s = inst.get_state()
    had = s.value is not None
    st_free = inst.free_state(s)
    return {"null_state": [st_null_state, null_state.value], "null_ptr": st_null_ptr,
            "get": st_get, "had": had, "free": st_free, "after": s.value,
            "step": inst.do_step(inst.model.start_time, inst.model.step_size)}  # fmt: skip


def test_free_state(fmu):
    r = run_case(fmu, free_state_variants)
    assert r["null_state"] == [OK, None], "fmi2FreeFMUstate(c, &NULL) must be OK"
    assert r["null_ptr"] == OK, "fmi2FreeFMUstate(c, NULL) must be OK"
    assert r["get"] == OK and r["had"]
    assert r["free"] == OK
    assert r["after"] is None, "fmi2FreeFMUstate must set *FMUstate to NULL"
    assert r["step"] == OK


# --- serialization -----------------------------------------------------------------------------


@scenario
def serialize_roundtrip(ctx):
    b = ctx.binary
    m = b.model
    inst = ctx.instance()
    t0, h = m.start_time, m.step_size
    prep = initialize(inst, accepted_variant(b))
    run_steps(inst, N, h, t0, record=False)
    t1 = t0 + N * h
    st_get, s = inst.get_state()
    st_size, size = inst.serialized_size(s)
    st_ser, data = inst.serialize(s)
    outs_a, _, _ = run_steps(inst, N, h, t1)
    st_de, s2 = inst.deserialize(data)
    st_reser, data2 = inst.serialize(s2)
    st_set = inst.set_state(s2)
    outs_b, st_b, _ = run_steps(inst, N, h, t1)
    # The deserialized state works on another instance too (same FMU, fresh instance).
    other = ctx.instance("other")
    st_other = other.set_state(s2)
    outs_c, st_c, _ = run_steps(other, N, h, t1)
    frees = [inst.free_state(s), inst.free_state(s2)]
    return {"prep": prep, "statuses": [st_get, st_size, st_ser, st_de, st_reser, st_set, st_other],
            "size": size, "len": len(data), "same_bytes": data == data2, "outs_a": outs_a,
            "outs_b": outs_b, "outs_c": outs_c, "st_b": st_b, "st_c": st_c, "frees": frees,
            "log": inst.log.dump()}  # fmt: skip


def test_serialize_deserialize_roundtrip(fmu):
    r = run_case(fmu, serialize_roundtrip)
    assert all(s == OK for s in r["prep"])
    assert r["statuses"] == [OK] * 7, f"{r['statuses']}\n{show(r['log'])}"
    assert r["size"] > 0 and r["size"] == r["len"]
    assert r["same_bytes"], "serializing a deserialized state gives other bytes"
    assert r["st_b"] == [OK] * N and r["st_c"] == [OK] * N
    assert r["outs_b"] == r["outs_a"]
    assert r["outs_c"] == r["outs_a"], "a state restored into another instance replays differently"
    assert r["frees"] == [OK, OK]


def _fnv1a(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for x in data:
        h = ((h ^ x) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def _resealed(data: bytes) -> bytes:
    """`data` with its trailing checksum recomputed, if the layer's format ends in the FNV-1a
    of everything before it (state.rs); so a test can alter one field and hit that field's
    own check rather than the checksum."""
    return data[:-8] + struct.pack("<Q", _fnv1a(data[:-8]))


def _corruptions(data: bytes, guid: str) -> dict[str, bytes]:
    sealed = _resealed(data) == data
    out = {
        "wrong_magic": bytes([data[0] ^ 0xFF]) + data[1:],
        "flipped_payload_byte": data[: len(data) // 2] + bytes([data[len(data) // 2] ^ 0x01]) + data[len(data) // 2 + 1 :],
        "truncated_by_one": data[:-1],
        "truncated_to_half": data[: len(data) // 2],
        "header_only": data[:12],
        "appended_byte": data + b"\0",
        "empty": b"",
    }  # fmt: skip
    g = guid.encode()
    i = data.find(g)
    if i >= 0:
        # Same length, one character changed: only the GUID differs.
        wrong = data[:i] + g[:-2] + (b"0" if g[-2:-1] != b"0" else b"1") + g[-1:] + data[i + len(g) :]
        out["wrong_guid"] = _resealed(wrong) if sealed else wrong
    return out


@scenario
def corrupt_states(ctx):
    inst = ctx.instance()
    m = inst.model
    initialize(inst)
    run_steps(inst, 5, m.step_size, m.start_time, record=False)
    st, s = inst.get_state()
    _, data = inst.serialize(s)
    out = {"guid_found": data.find(m.guid.encode()) >= 0, "cases": {}}
    for name, bad in _corruptions(data, m.guid).items():
        inst.log.clear()
        st_de, s_bad = inst.deserialize(bad)
        out["cases"][name] = {"status": st_de, "handle": s_bad.value, "log": inst.log.dump(), "env": inst.env}
    # fmi2SerializeFMUstate with a size other than fmi2SerializedFMUstateSize's.
    _, n = inst.serialized_size(s)
    for name, size in (("size_minus_one", n - 1), ("size_plus_one", n + 1), ("size_zero", 0)):
        inst.log.clear()
        buf = C.create_string_buffer(n + 8)
        st_ser = inst.b.fn("fmi2SerializeFMUstate")(inst.h, s, buf, size)
        out["cases"][name] = {"status": st_ser, "handle": None, "log": inst.log.dump(), "env": inst.env}
    inst.log.clear()
    out["cases"]["set_null_state"] = {"status": inst.set_state(None), "handle": None,
                                      "log": inst.log.dump(), "env": inst.env}  # fmt: skip
    # The instance is still fine after all that.
    out["step"] = inst.do_step(m.start_time + 5 * m.step_size, m.step_size)
    return out


CORRUPT = ["wrong_magic", "flipped_payload_byte", "wrong_guid", "truncated_by_one", "truncated_to_half",
           "header_only", "appended_byte", "empty", "size_minus_one", "size_plus_one", "size_zero",
           "set_null_state"]  # fmt: skip


@pytest.mark.parametrize("case", CORRUPT)
def test_corrupt_serialized_state_is_refused(fmu, case):
    r = run_case(fmu, corrupt_states)
    assert r["guid_found"], "the serialized state does not carry the GUID"
    x = r["cases"][case]
    assert x["status"] == ERROR, f"{case}: status {x['status']}"
    assert x["handle"] is None, f"{case}: a state was allocated anyway"
    fname = (
        "fmi2SerializeFMUstate" if case.startswith("size_")
        else "fmi2SetFMUstate" if case.startswith("set_")
        else "fmi2DeSerializeFMUstate"
    )  # fmt: skip
    needles = [fname] + (["GUID"] if case == "wrong_guid" else [])
    assert_logged(x["log"], *needles, status=ERROR)
    assert_log_sane(x["log"], x["env"])
    assert r["step"] == OK


# --- across processes ----------------------------------------------------------------------------


@scenario(fresh=True)
def state_writer(ctx, path: str):
    b = ctx.binary
    m = b.model
    inst = ctx.instance()
    t0, h = m.start_time, m.step_size
    prep = initialize(inst, accepted_variant(b))
    run_steps(inst, N, h, t0, record=False)
    t1 = t0 + N * h
    st_get, s = inst.get_state()
    st_ser, data = inst.serialize(s)
    with open(path, "wb") as f:
        f.write(data)
    outs, statuses, _ = run_steps(inst, N, h, t1)
    return {"prep": prep, "get": st_get, "ser": st_ser, "t1": t1, "outs": outs, "statuses": statuses,
            "n": len(data)}  # fmt: skip


@scenario(fresh=True)
def state_reader(ctx, path: str, t1: float):
    m = ctx.model
    inst = ctx.instance("restored")
    with open(path, "rb") as f:
        data = f.read()
    st_de, s = inst.deserialize(data)
    st_set = inst.set_state(s)
    outs, statuses, _ = run_steps(inst, N, m.step_size, t1)
    return {"de": st_de, "set": st_set, "outs": outs, "statuses": statuses, "log": inst.log.dump()}


def test_serialized_state_restores_in_a_fresh_process(fmu, tmp_path):
    path = str(tmp_path / "state.bin")
    w = run_case(fmu, state_writer, path=path)
    assert all(s == OK for s in w["prep"]) and w["get"] == OK and w["ser"] == OK
    assert w["statuses"] == [OK] * N
    rd = run_case(fmu, state_reader, path=path, t1=w["t1"])
    assert rd["de"] == OK and rd["set"] == OK, show(rd["log"])
    assert rd["statuses"] == [OK] * N, show(rd["log"])
    assert rd["outs"] == w["outs"], "the state restored in a new process continues differently"
