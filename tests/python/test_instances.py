"""Several instances of one FMU in one process (canBeInstantiatedOnlyOncePerProcess=false):
interleaved on one thread, and in parallel on two threads. Each instance gets different
parameters and inputs, so any state shared between instances would change the outputs."""

from __future__ import annotations

import threading

from checks import show
from fmi2_ctypes import OK, accepted_variant, initialize, input_signal, run_steps
from fmi2_runner import run_case, scenario

N = 300
N_THREADED = 2000  # long enough that the two threads' calls really overlap


def _alone(ctx, name, params, variant, n):
    inst = ctx.instance(name)
    prep = initialize(inst, params, variant=variant)
    outs, statuses, _ = run_steps(inst, n, inst.model.step_size, inst.model.start_time, variant=variant)
    inst.free()
    return prep, outs, statuses


@scenario
def interleaved(ctx):
    b = ctx.binary
    m = b.model
    pa, pb = {}, accepted_variant(b)
    prep_a, solo_a, st_a = _alone(ctx, "a", pa, 0, N)
    prep_b, solo_b, st_b = _alone(ctx, "b", pb, 1, N)
    a, bb = ctx.instance("a"), ctx.instance("b")
    # Initialize both before either steps, interleaving the calls as well.
    prep = [a.setup(m.start_time), bb.setup(m.start_time), bb.set_values(pb), a.enter(), bb.enter()]
    if m.real_inputs:
        prep += [a.set_values(input_signal(m, m.start_time, 0)), bb.set_values(input_signal(m, m.start_time, 1))]
    prep += [bb.exit(), a.exit()]
    out_a, out_b, statuses = [], [], []
    h = m.step_size
    for k in range(N):
        t = m.start_time + k * h
        # Set both, step both, read in the opposite order: a shared buffer anywhere between
        # set, step and get would mix the two.
        if m.real_inputs:
            statuses += [a.set_values(input_signal(m, t, 0)), bb.set_values(input_signal(m, t, 1))]
        statuses += [a.do_step(t, h), bb.do_step(t, h)]
        out_b.append(bb.read_outputs())
        out_a.append(a.read_outputs())
    return {"prep_solo": prep_a + prep_b, "st_solo": st_a + st_b, "prep": prep,
            "bad": [s for s in statuses if s != OK], "solo_a": solo_a, "solo_b": solo_b,
            "out_a": out_a, "out_b": out_b, "varied": sorted(v.name for v in pb),
            "log": a.log.dump() + bb.log.dump()}  # fmt: skip


def _check_pair(r, out_a, out_b):
    assert all(s == OK for s in r["prep_solo"] + r["st_solo"])
    assert r["solo_a"] != r["solo_b"], "the two configurations give the same outputs: nothing is tested"
    assert out_a == r["solo_a"], "instance a changed when run beside instance b"
    assert out_b == r["solo_b"], "instance b changed when run beside instance a"


def test_two_instances_interleaved_match_separate_runs(fmu):
    r = run_case(fmu, interleaved)
    assert all(s == OK for s in r["prep"]), show(r["log"])
    assert r["bad"] == []
    _check_pair(r, r["out_a"], r["out_b"])


@scenario
def threaded(ctx):
    b = ctx.binary
    pa, pb = {}, accepted_variant(b)
    prep_a, solo_a, st_a = _alone(ctx, "a", pa, 0, N_THREADED)
    prep_b, solo_b, st_b = _alone(ctx, "b", pb, 1, N_THREADED)
    barrier = threading.Barrier(2)
    results: dict[str, object] = {}

    def worker(name, params, variant):
        try:
            # Instantiated inside its thread, as libcosim's per-FMU worker threads do.
            inst = b.instance(name)
            prep = initialize(inst, params, variant=variant)
            barrier.wait()  # start stepping together, so the calls overlap
            outs, statuses, _ = run_steps(inst, N_THREADED, inst.model.step_size, inst.model.start_time, variant=variant)
            inst.free()
            results[name] = (prep, outs, statuses)
        except Exception as e:  # reported, not lost in the thread
            barrier.abort()
            results[name] = repr(e)

    threads = [threading.Thread(target=worker, args=("a", pa, 0)), threading.Thread(target=worker, args=("b", pb, 1))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    errors = {k: v for k, v in results.items() if isinstance(v, str)}
    if errors:
        return {"errors": errors}
    (pra, oa, sa), (prb, ob, sb) = results["a"], results["b"]
    return {"errors": {}, "prep_solo": prep_a + prep_b, "st_solo": st_a + st_b, "prep": pra + prb,
            "bad": [s for s in sa + sb if s != OK], "solo_a": solo_a, "solo_b": solo_b,
            "out_a": oa, "out_b": ob}  # fmt: skip


def test_two_instances_on_two_threads_match_separate_runs(fmu):
    r = run_case(fmu, threaded)
    assert r["errors"] == {}
    assert all(s == OK for s in r["prep"])
    assert r["bad"] == []
    _check_pair(r, r["out_a"], r["out_b"])
