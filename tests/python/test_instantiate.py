"""fmi2Instantiate's refusals and the resource URIs it must accept; NULL components.

Each case is its own scenario, run in a child process (see fmi2_runner): a crash fails that
case only.
"""

from __future__ import annotations

import ctypes as C
from pathlib import Path

import pytest

from checks import ERROR, assert_log_sane, assert_logged, show
from fmi2_ctypes import MODEL_EXCHANGE, CallbackFunctions, LogRecorder, vr_array
from fmi2_runner import run_case, scenario

# --- refusals ------------------------------------------------------------------------------


def _instantiate(ctx, **kw) -> dict:
    rec = LogRecorder()
    env = ctx.binary.new_env()
    h = ctx.binary.instantiate_raw(recorder=rec, env=env, **kw)
    if h:
        ctx.binary.fn("fmi2FreeInstance")(h)
    return {"null": not h, "log": rec.dump(), "env": env}


@scenario
def instantiate_null_name(ctx):
    return _instantiate(ctx, name=None)


@scenario
def instantiate_empty_name(ctx):
    return _instantiate(ctx, name=b"")


@scenario
def instantiate_null_functions(ctx):
    return _instantiate(ctx, functions=None)


@scenario
def instantiate_null_logger(ctx):
    cb = CallbackFunctions()  # logger NULL, everything else NULL too
    cb.componentEnvironment = ctx.binary.new_env()
    return _instantiate(ctx, functions=cb)


@scenario
def instantiate_wrong_guid(ctx):
    return _instantiate(ctx, guid=b"{00000000-0000-0000-0000-000000000000}")


@scenario
def instantiate_null_guid(ctx):
    return _instantiate(ctx, guid=None)


@scenario
def instantiate_model_exchange(ctx):
    return _instantiate(ctx, fmu_type=MODEL_EXCHANGE)


REFUSALS = {
    # case: words the logged reason must contain (None: no logger to log through)
    "null_name": ["instanceName"],
    "empty_name": ["instanceName"],
    "null_functions": None,
    "null_logger": None,
    "wrong_guid": ["GUID", "{00000000-0000-0000-0000-000000000000}"],
    "null_guid": ["GUID"],
    "model_exchange": ["fmuType"],
}


@pytest.mark.parametrize("case", REFUSALS)
def test_instantiate_refuses(fmu, case):
    r = run_case(fmu, globals()[f"instantiate_{case}"])
    assert r["null"], f"fmi2Instantiate({case}) returned a component, expected NULL"
    needles = REFUSALS[case]
    if needles is None:
        assert r["log"] == [], "nothing to log through, yet the recorder was called"
    else:
        assert_logged(r["log"], *needles, status=ERROR)
        assert_log_sane(r["log"], r["env"])


# --- resource locations ---------------------------------------------------------------------


def _uri_forms(resources: Path) -> dict[str, str | None]:
    uri = resources.as_uri()  # file:///.../fmu%20dir/resources (the dir name has a space)
    assert "%20" in uri
    path_part = uri[len("file://"):]
    return {
        "triple_slash": uri,
        "triple_slash_trailing": uri + "/",
        "single_slash": "file:" + path_part,
        "single_slash_trailing": "file:" + path_part + "/",
        "localhost": "file://localhost" + path_part,
        "null": None,
        "empty": "",
    }


def _resource_case(form):
    def run(ctx):
        uri = _uri_forms(ctx.binary.dir / "resources")[form]
        rec = LogRecorder()
        env = ctx.binary.new_env()
        # loggingOn so that a complaint about the URI at any level would be seen.
        h = ctx.binary.instantiate_raw(
            resource=uri.encode() if uri is not None else None, recorder=rec, env=env, logging_on=1
        )
        statuses = []
        if h:
            from fmi2_ctypes import Instance, initialize

            inst = Instance(ctx.binary, h, rec, env, "inst")
            statuses = initialize(inst) + [inst.do_step(inst.model.start_time, inst.model.step_size)]
            inst.free()
        return {"null": not h, "uri": uri, "statuses": statuses, "log": rec.dump(), "env": env}

    run.__name__ = f"resource_{form}"
    return scenario(run)


RESOURCE_FORMS = ["triple_slash", "triple_slash_trailing", "single_slash", "single_slash_trailing",
                  "localhost", "null", "empty"]  # fmt: skip
RESOURCE_CASES = {f: _resource_case(f) for f in RESOURCE_FORMS}


@pytest.mark.parametrize("form", RESOURCE_FORMS)
def test_instantiate_accepts_resource_location(fmu, form):
    r = run_case(fmu, RESOURCE_CASES[form])
    assert not r["null"], f"fmi2Instantiate refused resource location {r['uri']!r}:\n{show(r['log'])}"
    assert all(s == 0 for s in r["statuses"]), r["statuses"]
    # A valid URI is not worth a warning (the layer warns only about ones it cannot parse).
    complaints = [x for x in r["log"] if x["status"] != 0]
    assert complaints == [], f"{r['uri']!r}:\n{show(complaints)}"
    assert_log_sane(r["log"], r["env"], instance="inst")


# --- NULL components -------------------------------------------------------------------------


def _null_call_args(name: str):
    """Valid-looking arguments besides the NULL component, so only the component is wrong."""
    d, i, vr = C.c_double(), C.c_int(), vr_array([0])
    s = C.c_void_p(None)
    n = C.c_size_t(0)
    buf = C.create_string_buffer(64)
    string = C.c_char_p()
    cats = (C.c_char_p * 1)(b"logAll")
    return {
        "fmi2SetDebugLogging": (1, 1, cats),
        "fmi2SetupExperiment": (0, 0.0, 0.0, 0, 0.0),
        "fmi2EnterInitializationMode": (),
        "fmi2ExitInitializationMode": (),
        "fmi2Terminate": (),
        "fmi2Reset": (),
        "fmi2GetReal": (vr, 1, C.byref(d)),
        "fmi2GetInteger": (vr, 1, C.byref(i)),
        "fmi2GetBoolean": (vr, 1, C.byref(i)),
        "fmi2GetString": (vr, 1, C.byref(string)),
        "fmi2SetReal": (vr, 1, C.byref(d)),
        "fmi2SetInteger": (vr, 1, C.byref(i)),
        "fmi2SetBoolean": (vr, 1, C.byref(i)),
        "fmi2SetString": (vr, 1, C.byref(string)),
        "fmi2GetFMUstate": (C.byref(s),),
        "fmi2SetFMUstate": (None,),
        "fmi2FreeFMUstate": (C.byref(s),),
        "fmi2SerializedFMUstateSize": (None, C.byref(n)),
        "fmi2SerializeFMUstate": (None, buf, 64),
        "fmi2DeSerializeFMUstate": (buf, 64, C.byref(s)),
        "fmi2GetDirectionalDerivative": (vr, 1, vr, 1, C.byref(d), C.byref(d)),
        "fmi2SetRealInputDerivatives": (vr, 1, C.byref(i), C.byref(d)),
        "fmi2GetRealOutputDerivatives": (vr, 1, C.byref(i), C.byref(d)),
        "fmi2DoStep": (0.0, 0.001, 1),
        "fmi2CancelStep": (),
        "fmi2GetStatus": (0, C.byref(i)),
        "fmi2GetRealStatus": (2, C.byref(d)),
        "fmi2GetIntegerStatus": (0, C.byref(i)),
        "fmi2GetBooleanStatus": (3, C.byref(i)),
        "fmi2GetStringStatus": (1, C.byref(string)),
    }[name], (s, d)


NULL_FUNCTIONS = [
    "fmi2SetDebugLogging", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
    "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
]  # fmt: skip


def _null_case(fname):
    def run(ctx):
        args, (s, _) = _null_call_args(fname)
        st = ctx.binary.fn(fname)(None, *args)
        return {"status": st, "state_out": s.value}

    run.__name__ = f"null_component_{fname}"
    return scenario(run)


NULL_CASES = {f: _null_case(f) for f in NULL_FUNCTIONS}


@pytest.mark.parametrize("fname", NULL_FUNCTIONS)
def test_null_component_is_an_error(fmu, fname):
    r = run_case(fmu, NULL_CASES[fname])
    assert r["status"] == ERROR, f"{fname}(NULL, ...) returned {r['status']}"
    assert r["state_out"] is None, f"{fname}(NULL, ...) wrote a state handle"


@scenario
def free_null_instance(ctx):
    ctx.binary.fn("fmi2FreeInstance")(None)
    # Still alive and still usable after it.
    inst = ctx.instance()
    from fmi2_ctypes import initialize

    return {"statuses": initialize(inst)}


def test_free_instance_null_is_a_noop(fmu):
    r = run_case(fmu, free_null_instance)
    assert r["statuses"] and all(s == 0 for s in r["statuses"]), r["statuses"]


@scenario
def platform_and_version(ctx):
    return {
        "platform": ctx.binary.fn("fmi2GetTypesPlatform")().decode(),
        "version": ctx.binary.fn("fmi2GetVersion")().decode(),
    }


def test_types_platform_and_version(fmu):
    r = run_case(fmu, platform_and_version)
    assert r == {"platform": "default", "version": "2.0"}


@scenario
def bad_resource_uri_logging_off(ctx):
    rec = LogRecorder()
    env = ctx.binary.new_env()
    h = ctx.binary.instantiate_raw(resource=b"http://example.com/resources", recorder=rec, env=env, logging_on=0)
    if h:
        ctx.binary.fn("fmi2FreeInstance")(h)
    return {"null": not h, "log": rec.dump(), "env": env}


def test_unusable_resource_uri_is_a_warning_even_with_logging_off(fmu):
    # Resources are optional for these models, so an unusable URI is not fatal; but the
    # master must hear about it: warnings are reported whatever the debug-logging setting
    # (notes 1.9), in the category declared for them.
    r = run_case(fmu, bad_resource_uri_logging_off)
    assert not r["null"]
    hit = assert_logged(r["log"], "http://example.com/resources", status=1)
    assert hit["category"] == "logStatusWarning", hit
    assert_log_sane(r["log"], r["env"])
