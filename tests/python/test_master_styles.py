"""Results must not depend on call history (issue 8, item 6): FMI 2.0 has no notion of "no
input was set since the last step". A master that feeds constant inputs once and one that
sets the same values before every step must get bit-identical outputs after every step."""

from __future__ import annotations

import pytest

from checks import show
from fmi2_ctypes import OK, input_signal
from fmi2_runner import run_case, scenario

N = 100


def _run(ctx, name: str, every_step: bool):
    m = ctx.model
    inst = ctx.instance(name)
    u = input_signal(m, 0.3)  # constant, nonzero values for every Real input
    prep = [inst.setup(m.start_time), inst.enter(), inst.set_values(u), inst.exit()]
    outs, statuses = [], []
    h = m.step_size
    for k in range(N):
        if every_step:
            statuses.append(inst.set_values(u))
        statuses.append(inst.do_step(m.start_time + k * h, h))
        outs.append(inst.read_outputs())
    return {"prep": prep, "statuses": statuses, "outs": outs, "log": inst.log.dump()[-5:]}


@scenario
def constant_inputs(ctx):
    return {"once": _run(ctx, "once", False), "every": _run(ctx, "every", True)}


def test_constant_inputs_set_once_or_every_step_give_identical_outputs(fmu):
    if not fmu.model.real_inputs:
        pytest.skip("no Real inputs")
    r = run_case(fmu, constant_inputs)
    for style in ("once", "every"):
        x = r[style]
        assert all(s == OK for s in x["prep"] + x["statuses"]), f"{style}: {show(x['log'])}"
    once, every = r["once"]["outs"], r["every"]["outs"]
    names = [v.name for v in fmu.model.outputs]
    diff_steps = [k for k in range(N) if once[k] != every[k]]
    if diff_steps:
        k = diff_steps[0]
        which = [names[i] for i, (a, b) in enumerate(zip(once[k], every[k])) if a != b]
        last = [names[i] for i, (a, b) in enumerate(zip(once[-1], every[-1])) if a != b]
        pytest.fail(
            f"inputs set once vs set before every step (same values): outputs differ after {len(diff_steps)} "
            f"of {N} steps, first after step {k + 1} in {which}; after step {N}, {len(last)} of "
            f"{len(names)} outputs differ",
            pytrace=False,
        )
    assert len({tuple(o) for o in once}) > 1, "the outputs never move: the comparison tests nothing"
