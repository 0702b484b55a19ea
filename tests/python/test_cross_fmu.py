"""Two different FMUs built on the same layer, loaded in one process (as any master of the
coupled system loads them): a component or an FMU state of one must never be taken for one
of the other's. Both binaries contain the same layer code, so a check that only recognizes
"an fmi2-export object" would accept the other model's object and read it with the wrong
layout."""

from __future__ import annotations

import ctypes as C

import pytest

from checks import ERROR, assert_logged, show
from conftest import FMU_PATHS, extract
from fmi2_ctypes import OK, Fmi2Binary, Instance, initialize, run_steps, vr_array
from fmi2_runner import run_case, scenario


@pytest.fixture(scope="session")
def partner_cache():
    return {}


@pytest.fixture
def partner(fmu, tmp_path_factory, partner_cache):
    """Another packaged FMU than `fmu` (the next one in the list)."""
    others = [p for p in FMU_PATHS if p != fmu.path]
    if not others:
        pytest.skip("only one FMU packaged: nothing to confuse it with")
    i = FMU_PATHS.index(fmu.path)
    p = FMU_PATHS[(i + 1) % len(FMU_PATHS)]
    if p not in partner_cache:
        partner_cache[p] = extract(p, tmp_path_factory)
    return partner_cache[p]


@scenario(fresh=True)
def foreign_objects(ctx, other_dir: str):
    mine = ctx.instance("mine")
    other_bin = Fmi2Binary(other_dir)
    other = other_bin.instance("other")
    prep = initialize(mine) + initialize(other)
    prep += [mine.do_step(mine.model.start_time, mine.model.step_size),
             other.do_step(other.model.start_time, other.model.step_size)]  # fmt: skip
    st, other_state = other.get_state()
    _, other_bytes = other.serialize(other_state)
    prep.append(st)
    f = mine.b.fn
    d, vr = (C.c_double * 4)(), vr_array([0])
    n = C.c_size_t()
    res = {}
    # The other FMU's component handed to this FMU's functions.
    foreign = Instance(mine.b, other.h.value, other.log, other.env, "other")
    res["component:DoStep"] = foreign.do_step(other.model.start_time + other.model.step_size, 1e-3)
    res["component:GetReal"] = f("fmi2GetReal")(other.h, vr, 1, d)
    res["component:SetReal"] = f("fmi2SetReal")(other.h, vr, 1, d)
    res["component:Terminate"] = f("fmi2Terminate")(other.h)
    res["component:Reset"] = f("fmi2Reset")(other.h)
    # The other FMU's state handed to this instance.
    mine.log.clear()
    res["state:Set"] = mine.set_state(other_state)
    res["state:Size"] = f("fmi2SerializedFMUstateSize")(mine.h, other_state, C.byref(n))
    into = C.c_void_p(other_state.value)
    res["state:GetInto"] = f("fmi2GetFMUstate")(mine.h, C.byref(into))
    res["state:Free"] = f("fmi2FreeFMUstate")(mine.h, C.byref(into))
    st_de, s = mine.deserialize(other_bytes)
    res["bytes:Deserialize"] = st_de
    log = mine.log.dump()
    # Both instances still work as before.
    after = run_steps(mine, 3, mine.model.step_size, mine.model.start_time + mine.model.step_size)[1]
    after += run_steps(other, 3, other.model.step_size, other.model.start_time + other.model.step_size)[1]
    after.append(other.free_state(other_state))
    return {"prep": prep, "res": res, "log": log, "after": after, "handle": s.value}


def test_objects_of_another_fmu_are_refused(fmu, partner):
    r = run_case(fmu, foreign_objects, other_dir=str(partner.dir))
    assert all(s == OK for s in r["prep"])
    bad = {k: s for k, s in r["res"].items() if s != ERROR}
    assert bad == {}, f"{partner.name}'s objects accepted by {fmu.name}: {bad}\n{show(r['log'])}"
    assert r["handle"] is None
    assert_logged(r["log"], "fmi2DeSerializeFMUstate", "GUID", status=ERROR)
    assert r["after"] == [OK] * 7, "an instance was damaged by the other FMU's calls"
