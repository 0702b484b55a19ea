"""Re-sealed FMU states (issue 8, item 7): bytes that pass every format check -- magic,
version, GUID, lengths, the FNV-1a checksum recomputed -- but carry values that fmi2SetReal
would refuse. A restored state must be validated as strictly as a set: refused, with a message
naming the variable, and the instance left as it was and usable.

The serialized format (little-endian): magic[8] | format version u32 | GUID length u32 |
GUID | payload length u64 | payload (postcard) | FNV-1a 64 of everything before it. Postcard
writes an f64 as its 8 little-endian bytes, so a value set to a distinctive number can be
found in the payload and replaced.
"""

from __future__ import annotations

import math
import re
import struct

import pytest

from checks import ERROR, matching, show
from fmi2_ctypes import OK, initialize
from fmi2_runner import run_case, scenario

DISTINCT_INPUT = 0.123456789
STEPS = 3


@pytest.fixture(autouse=True)
def _needs_serialization(request):
    fmu = request.getfixturevalue("fmu")
    if not (fmu.model.cs["canGetAndSetFMUstate"] and fmu.model.cs["canSerializeFMUstate"]):
        pytest.skip("the FMU cannot serialize its state")


def fnv1a(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for x in data:
        h = ((h ^ x) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def payload_span(data: bytes) -> tuple[int, int]:
    """Where the payload is: [start, end) of `data`."""
    glen = struct.unpack_from("<I", data, 12)[0]
    off = 16 + glen
    plen = struct.unpack_from("<Q", data, off)[0]
    return off + 8, off + 8 + plen


def reseal(data: bytes) -> bytes:
    return data[:-8] + struct.pack("<Q", fnv1a(data[:-8]))


def replace_value(data: bytes, old: float, new: float) -> tuple[bytes, int]:
    """Every occurrence of the f64 `old` in the payload replaced by `new`, re-sealed; and how
    many there were."""
    a, b = payload_span(data)
    pat = struct.pack("<d", old)
    payload = data[a:b]
    n = payload.count(pat)
    return reseal(data[:a] + payload.replace(pat, struct.pack("<d", new)) + data[b:]), n


def _parameter(model):
    """A Real parameter that must be positive (so -1 is out of bounds), J_x where there is one;
    else any Real parameter (NaN is refused for every one)."""
    cands = [v for v in model.real_parameters
             if v.min is not None and v.min >= 0.0 and v.start is not None and float(v.start) > 0.0]  # fmt: skip
    named = [v for v in cands if v.name == "J_x"]
    free = [v for v in model.real_parameters if v.min is None and v.variability in ("fixed", "tunable")]
    return (named or cands or free or [None])[0]


def _distinct(v) -> float:
    # Within the bounds, and a bit pattern nothing else in the state has.
    if v.min is not None and v.start is not None and float(v.start) > 0.0:
        return float(v.start) * 1.000000123
    return 0.0123456789


def _refused(v) -> list[float]:
    return [-1.0, math.nan] if v.min is not None and v.min >= 0.0 else [math.nan]


def _prepare(ctx):
    """An instance at StepComplete after a few steps with a distinctive parameter and input;
    its serialized state; the variables and values to look for."""
    m = ctx.model
    inst = ctx.instance()
    par = _parameter(m)
    inp = m.real_inputs[0] if m.real_inputs else None
    params = {par: _distinct(par)} if par is not None else {}
    prep = [inst.setup(m.start_time)]
    if params:
        prep.append(inst.set_values(params))
    prep += [inst.enter()]
    if inp is not None:
        prep.append(inst.set_var(inp, DISTINCT_INPUT))
    prep.append(inst.exit())
    t = m.start_time
    for k in range(STEPS):
        if inp is not None:
            prep.append(inst.set_var(inp, DISTINCT_INPUT))
        prep.append(inst.do_step(t, m.step_size))
        t = m.start_time + (k + 1) * m.step_size
    st_get, s = inst.get_state()
    st_ser, data = inst.serialize(s)
    prep += [st_get, st_ser]
    return inst, par, inp, params, prep, s, data, t


def _attempt(inst, bad: bytes) -> dict:
    """Deserialize `bad`, then set it if that was accepted; what happened and what was logged."""
    n0 = len(inst.log.records)
    st_de, s_bad = inst.deserialize(bad)
    st_set = None
    if st_de == OK and s_bad.value:
        st_set = inst.set_state(s_bad)
        inst.free_state(s_bad)
    return {"de": st_de, "set": st_set, "log": inst.log.dump()[n0:]}


def _unchanged(inst, clean_state, t, par, inp) -> dict:
    """After the attempts: the values still those of before, and the next step is the same
    as the one from the clean state."""
    m = inst.model
    outs_now = inst.read_outputs()
    vals = {}
    for v in (par, inp):
        if v is not None:
            vals[v.name] = inst.get_var(v)
    if inp is not None:
        inst.set_var(inp, DISTINCT_INPUT)
    step = inst.do_step(t, m.step_size)
    after = inst.read_outputs() if step == OK else None
    return {"outs_now": outs_now, "vals": vals, "step": step, "after": after}


@scenario
def resealed_values(ctx):
    inst, par, inp, params, prep, s, data, t = _prepare(ctx)
    outs_clean = inst.read_outputs()
    cases = {}
    if par is not None:
        p = params[par]
        for new in _refused(par):
            bad, n = replace_value(data, p, new)
            cases[f"{par.name} = {new}"] = {"var": par.name, "found": n, **_attempt(inst, bad)}
    if inp is not None:
        for new in (math.nan, -math.inf):
            bad, n = replace_value(data, DISTINCT_INPUT, new)
            cases[f"{inp.name} = {new}"] = {"var": inp.name, "found": n, **_attempt(inst, bad)}
    now = _unchanged(inst, s, t, par, inp)
    # The same step from the clean state, for comparison.
    inst.set_state(s)
    if inp is not None:
        inst.set_var(inp, DISTINCT_INPUT)
    ref_step = inst.do_step(t, ctx.model.step_size)
    ref_after = inst.read_outputs() if ref_step == OK else None
    inst.free_state(s)
    return {"prep": prep, "cases": cases, "outs_clean": outs_clean, "now": now,
            "ref_after": ref_after, "expect": {par.name: params[par]} if par is not None else {},
            "inp": inp.name if inp is not None else None, "log": inst.log.dump()}  # fmt: skip


CASES = ["parameter = -1.0", "parameter = nan", "input = nan", "input = -inf"]


@pytest.mark.parametrize("case", CASES)
def test_resealed_state_with_a_refused_value_is_refused(fmu, case):
    r = run_case(fmu, resealed_values)
    assert all(s == OK for s in r["prep"]), show(r["log"])
    which, value = case.split(" = ")
    keys = [k for k in r["cases"] if k.endswith(f" = {value}") and (r["cases"][k]["var"] == r["inp"]) == (which == "input")]
    if not keys:
        what = "Real parameter with a lower bound >= 0" if value == "-1.0" else f"Real {which}"
        pytest.skip(f"{fmu.name} has no {what} to test with")
    x = r["cases"][keys[0]]
    assert x["found"] >= 1, f"{x['var']}'s value was not found in the serialized payload: the test cannot alter it"
    if x["de"] == OK:
        assert x["set"] == ERROR, (
            f"a re-sealed state with {keys[0]} was accepted by fmi2DeSerializeFMUstate and by "
            f"fmi2SetFMUstate (status {x['set']}); fmi2SetReal refuses that value.\n{show(x['log'])}"
        )
        fname = "fmi2SetFMUstate"
    else:
        assert x["de"] == ERROR, f"fmi2DeSerializeFMUstate returned {x['de']}"
        fname = "fmi2DeSerializeFMUstate"
    hits = matching(x["log"], fname, status=ERROR)
    assert hits, f"{fname} refused {keys[0]} without logging an error:\n{show(x['log'])}"
    assert any(x["var"].lower() in h["text"].lower() for h in hits), (
        f"{fname}'s message does not name {x['var']}:\n{show(x['log'])}"
    )


def test_instance_unchanged_after_refused_resealed_states(fmu):
    r = run_case(fmu, resealed_values)
    now = r["now"]
    assert now["outs_now"] == r["outs_clean"], "the outputs changed after the refused states"
    for name, want in r["expect"].items():
        st, got = now["vals"][name]
        assert st == OK and got == want, f"{name} is {got} (status {st}) after the refused states, was {want}"
    assert now["step"] == OK, f"the instance cannot step after the refused states:\n{show(r['log'][-5:])}"
    assert now["after"] == r["ref_after"], "the step after the refused states differs from the one from the clean state"


@scenario
def huge_payload_length(ctx):
    inst, par, inp, params, prep, s, data, t = _prepare(ctx)
    glen = struct.unpack_from("<I", data, 12)[0]
    off = 16 + glen
    out = {}
    for plen in (2**64 - 1, 2**64 - 8, 2**63):
        bad = bytearray(data)
        struct.pack_into("<Q", bad, off, plen)
        out[str(plen)] = _attempt(inst, reseal(bytes(bad)))
    now = _unchanged(inst, s, t, None, None)
    inst.free_state(s)
    return {"prep": prep, "cases": out, "step": now["step"], "log": inst.log.dump()}


def _clear(text: str, plen: int) -> bool:
    """The message gives the announced length (alone or with the header's), or says that the
    payload length is out of range; a wrapped-around size ("announces 57 bytes") is not clear."""
    if any(int(n) >= plen for n in re.findall(r"\d+", text)):
        return True
    return bool(re.search(r"payload length.*(range|large|exceed|more than|too)", text, re.I))


@pytest.mark.parametrize("plen", [2**64 - 1, 2**64 - 8, 2**63])
def test_payload_length_near_2_64_is_refused_clearly(fmu, plen):
    r = run_case(fmu, huge_payload_length)
    assert all(s == OK for s in r["prep"]), show(r["log"])
    x = r["cases"][str(plen)]
    assert x["de"] == ERROR, f"a header announcing a payload of {plen} bytes: fmi2DeSerializeFMUstate returned {x['de']}"
    errs = matching(x["log"], "fmi2DeSerializeFMUstate", status=ERROR)
    assert errs, f"refused without a logged error:\n{show(x['log'])}"
    assert not any("panic" in e["text"] for e in errs), f"the size arithmetic panicked:\n{show(x['log'])}"
    assert any(_clear(e["text"], plen) for e in errs), (
        f"the message does not give the announced payload length {plen} nor say it is out of range:\n{show(x['log'])}"
    )


def test_instance_usable_after_huge_payload_lengths(fmu):
    r = run_case(fmu, huge_payload_length)
    assert r["step"] == OK, f"the instance cannot step after the refused states (a panic moves it to Error):\n{show(r['log'][-5:])}"
