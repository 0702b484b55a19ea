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


def _on_threads(jobs: dict) -> tuple[dict, dict]:
    """Runs each job(barrier) on its own thread, all started together; (results, errors) by
    key, an exception being reported rather than lost in its thread."""
    barrier = threading.Barrier(len(jobs))
    results: dict = {}

    def run(key, job):
        try:
            results[key] = job(barrier)
        except Exception as e:
            barrier.abort()
            results[key] = repr(e)

    threads = [threading.Thread(target=run, args=kv) for kv in jobs.items()]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    errors = {k: v for k, v in results.items() if isinstance(v, str)}
    return results, errors


@scenario
def threaded(ctx):
    b = ctx.binary
    pa, pb = {}, accepted_variant(b)
    prep_a, solo_a, st_a = _alone(ctx, "a", pa, 0, N_THREADED)
    prep_b, solo_b, st_b = _alone(ctx, "b", pb, 1, N_THREADED)
    def worker(barrier, name, params, variant):
        # Instantiated inside its thread, as libcosim's per-FMU worker threads do.
        inst = b.instance(name)
        prep = initialize(inst, params, variant=variant)
        barrier.wait()  # start stepping together, so the calls overlap
        outs, statuses, _ = run_steps(inst, N_THREADED, inst.model.step_size, inst.model.start_time, variant=variant)
        inst.free()
        return prep, outs, statuses

    results, errors = _on_threads({"a": lambda bar: worker(bar, "a", pa, 0), "b": lambda bar: worker(bar, "b", pb, 1)})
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


# --- what the README claims: 2 threads x 8 instances ---------------------------------------------

THREADS, PER_THREAD, N_MANY = 2, 8, 300


def _config(b, k: int):
    """Instance k's parameters (every other one the accepted variant), input variant and start
    time (so that an FMU without inputs, the reference, runs 16 different trajectories too)."""
    return (accepted_variant(b) if k % 2 else {}), k, b.model.start_time + 0.0125 * k


def _run_group(b, ks, barrier=None):
    """Instances ks instantiated, initialized and stepped round-robin, one step each in turn,
    on the calling thread; their outputs after each step and every status that was not OK."""
    m = b.model
    insts = {k: b.instance(f"i{k}") for k in ks}
    bad = []
    starts = {}
    for k, inst in insts.items():
        params, variant, starts[k] = _config(b, k)
        bad += [(k, "init", s) for s in initialize(inst, params, start=starts[k], variant=variant) if s != OK]
    if barrier is not None:
        barrier.wait()
    outs = {k: [] for k in ks}
    h = m.step_size
    for n in range(N_MANY):
        for k, inst in insts.items():
            t = starts[k] + n * h
            if m.real_inputs:
                st = inst.set_values(input_signal(m, t, k))
                if st != OK:
                    bad.append((k, n, st))
            st = inst.do_step(t, h)
            if st != OK:
                bad.append((k, n, st))
            outs[k].append(inst.read_outputs())
    for inst in insts.values():
        inst.free()
    return outs, bad


@scenario
def many_threaded(ctx):
    b = ctx.binary
    n = THREADS * PER_THREAD
    # Sequential: each instance on its own, one after the other.
    solo, solo_bad = {}, []
    for k in range(n):
        o, bad = _run_group(b, [k])
        solo.update(o)
        solo_bad += bad
    results, errors = _on_threads(
        {j: (lambda bar, j=j: _run_group(b, range(j * PER_THREAD, (j + 1) * PER_THREAD), bar)) for j in range(THREADS)}
    )
    if errors:
        return {"errors": errors}
    threaded, bad = {}, []
    for o, bd in results.values():
        threaded.update(o)
        bad += bd
    differ = sorted(k for k in range(n) if threaded[k] != solo[k])
    first = {}
    for k in differ[:3]:
        step = next(i for i, (a, c) in enumerate(zip(solo[k], threaded[k])) if a != c)
        first[k] = step
    distinct = len({tuple(map(tuple, solo[k])) for k in range(n)})
    return {"errors": {}, "solo_bad": solo_bad, "bad": bad, "differ": differ, "first": first,
            "distinct": distinct, "n": n}  # fmt: skip


def test_two_threads_of_eight_instances_match_sequential_runs(fmu):
    r = run_case(fmu, many_threaded)
    assert r["errors"] == {}, r["errors"]
    assert r["solo_bad"] == [] and r["bad"] == [], f"statuses not OK (instance, step, status): {(r['solo_bad'] + r['bad'])[:5]}"
    assert r["distinct"] == r["n"], f"only {r['distinct']} of {r['n']} configurations differ: interference could hide"
    assert r["differ"] == [], (
        f"{len(r['differ'])} of {r['n']} instances run {THREADS} threads x {PER_THREAD} differ from their "
        f"sequential runs (instance: first differing step): {r['first']}"
    )
