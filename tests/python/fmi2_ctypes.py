"""A thin ctypes binding of the raw FMI 2.0 co-simulation API of one FMU binary.

FMPy's own wrapper checks statuses and raises, refuses NULL arguments and formats the
logger's message itself, so it cannot express the bad calls these tests make. This module
calls the shared library directly, with every argtype/restype declared (a wrong declaration
would truncate a pointer on x86_64 and make a test lie), and records every logger call.

Nothing here imports pytest: the module runs inside the child processes of fmi2_runner.
"""

from __future__ import annotations

import ctypes as C
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

from fmpy import read_model_description

# --- FMI 2.0 constants --------------------------------------------------------------------

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

# --- C types --------------------------------------------------------------------------------

fmi2Component = C.c_void_p
fmi2FMUstate = C.c_void_p
fmi2Status = C.c_int
fmi2Real = C.c_double
fmi2Integer = C.c_int
fmi2Boolean = C.c_int
fmi2String = C.c_char_p
fmi2VR = C.c_uint
P = C.POINTER

# The logger is variadic in C (`const char* message, ...`). The layer passes a message that is
# already formatted (with '%' escaped as '%%') and no varargs, so a fixed-arity ctypes callback
# receives exactly what a C printf-style logger would use as its format string.
LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p)


class CallbackFunctions(C.Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", C.c_void_p),
        ("freeMemory", C.c_void_p),
        ("stepFinished", C.c_void_p),
        ("componentEnvironment", C.c_void_p),
    ]


assert C.sizeof(CallbackFunctions) == 40, "fmi2CallbackFunctions is 40 bytes on x86_64"

# Every one of the 34 FMI 2.0 common + co-simulation functions: (restype, argtypes).
SIGNATURES: dict[str, tuple[object, list[object]]] = {
    # common
    "fmi2GetTypesPlatform": (C.c_char_p, []),
    "fmi2GetVersion": (C.c_char_p, []),
    "fmi2SetDebugLogging": (fmi2Status, [fmi2Component, fmi2Boolean, C.c_size_t, P(fmi2String)]),
    "fmi2Instantiate": (
        fmi2Component,
        [fmi2String, C.c_int, fmi2String, fmi2String, P(CallbackFunctions), fmi2Boolean, fmi2Boolean],
    ),
    "fmi2FreeInstance": (None, [fmi2Component]),
    "fmi2SetupExperiment": (
        fmi2Status,
        [fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real],
    ),
    "fmi2EnterInitializationMode": (fmi2Status, [fmi2Component]),
    "fmi2ExitInitializationMode": (fmi2Status, [fmi2Component]),
    "fmi2Terminate": (fmi2Status, [fmi2Component]),
    "fmi2Reset": (fmi2Status, [fmi2Component]),
    "fmi2GetReal": (fmi2Status, [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2Real)]),
    "fmi2GetInteger": (fmi2Status, [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2Integer)]),
    "fmi2GetBoolean": (fmi2Status, [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2Boolean)]),
    "fmi2GetString": (fmi2Status, [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2String)]),
    "fmi2SetReal": (fmi2Status, [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2Real)]),
    "fmi2SetInteger": (fmi2Status, [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2Integer)]),
    "fmi2SetBoolean": (fmi2Status, [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2Boolean)]),
    "fmi2SetString": (fmi2Status, [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2String)]),
    "fmi2GetFMUstate": (fmi2Status, [fmi2Component, P(fmi2FMUstate)]),
    "fmi2SetFMUstate": (fmi2Status, [fmi2Component, fmi2FMUstate]),
    "fmi2FreeFMUstate": (fmi2Status, [fmi2Component, P(fmi2FMUstate)]),
    "fmi2SerializedFMUstateSize": (fmi2Status, [fmi2Component, fmi2FMUstate, P(C.c_size_t)]),
    "fmi2SerializeFMUstate": (fmi2Status, [fmi2Component, fmi2FMUstate, C.c_void_p, C.c_size_t]),
    "fmi2DeSerializeFMUstate": (
        fmi2Status,
        [fmi2Component, C.c_void_p, C.c_size_t, P(fmi2FMUstate)],
    ),
    "fmi2GetDirectionalDerivative": (
        fmi2Status,
        [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2VR), C.c_size_t, P(fmi2Real), P(fmi2Real)],
    ),
    # co-simulation
    "fmi2SetRealInputDerivatives": (
        fmi2Status,
        [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2Integer), P(fmi2Real)],
    ),
    "fmi2GetRealOutputDerivatives": (
        fmi2Status,
        [fmi2Component, P(fmi2VR), C.c_size_t, P(fmi2Integer), P(fmi2Real)],
    ),
    "fmi2DoStep": (fmi2Status, [fmi2Component, fmi2Real, fmi2Real, fmi2Boolean]),
    "fmi2CancelStep": (fmi2Status, [fmi2Component]),
    "fmi2GetStatus": (fmi2Status, [fmi2Component, C.c_int, P(fmi2Status)]),
    "fmi2GetRealStatus": (fmi2Status, [fmi2Component, C.c_int, P(fmi2Real)]),
    "fmi2GetIntegerStatus": (fmi2Status, [fmi2Component, C.c_int, P(fmi2Integer)]),
    "fmi2GetBooleanStatus": (fmi2Status, [fmi2Component, C.c_int, P(fmi2Boolean)]),
    "fmi2GetStringStatus": (fmi2Status, [fmi2Component, C.c_int, P(fmi2String)]),
}
assert len(SIGNATURES) == 34

FMI2_FUNCTIONS: tuple[str, ...] = tuple(SIGNATURES)


# --- values -----------------------------------------------------------------------------------


def vr_array(vrs: Sequence[int]):
    return (fmi2VR * len(vrs))(*vrs)


def hexs(values: Iterable[float]) -> list[str]:
    """Bit-exact, JSON-safe form of doubles (float.hex keeps -0.0, NaN payloads aside)."""
    return [float(v).hex() for v in values]


# --- model description ------------------------------------------------------------------------


@dataclass(eq=False)  # identity hash: Vars are dict keys
class Var:
    name: str
    vr: int
    type: str  # Real, Integer, Boolean, String, Enumeration
    causality: str
    variability: str
    start: str | None
    items: list[tuple[str, int]] = field(default_factory=list)  # Enumeration items
    min: float | None = None

    @property
    def access(self) -> str:
        """The fmi2Get*/fmi2Set* family (an Enumeration is accessed as Integer)."""
        return "Integer" if self.type == "Enumeration" else self.type

    def start_value(self):
        if self.start is None:
            return None
        if self.type == "Real":
            return float(self.start)
        if self.type == "Boolean":
            return 1 if self.start in ("true", "1") else 0
        if self.type in ("Integer", "Enumeration"):
            return int(self.start)
        return self.start


@dataclass
class Model:
    """What the generic tests need from one modelDescription.xml."""

    model_name: str
    identifier: str
    guid: str
    variables: list[Var]
    log_categories: list[str]
    start_time: float
    stop_time: float | None
    step_size: float
    cs: dict  # CoSimulation capability flags, by attribute name

    @classmethod
    def read(cls, path: str | os.PathLike) -> "Model":
        md = read_model_description(str(path))
        vs = []
        for v in md.modelVariables:
            items = []
            if v.type == "Enumeration" and v.declaredType is not None:
                items = [(i.name, int(i.value)) for i in v.declaredType.items]
            vs.append(
                Var(
                    name=v.name,
                    vr=v.valueReference,
                    type=v.type,
                    causality=v.causality,
                    variability=v.variability,
                    start=v.start,
                    items=items,
                    min=float(v.min) if getattr(v, "min", None) not in (None, "") else None,
                )
            )
        de = md.defaultExperiment
        return cls(
            model_name=md.modelName,
            identifier=md.coSimulation.modelIdentifier,
            guid=md.guid,
            variables=vs,
            log_categories=[c.name for c in md.logCategories],
            start_time=float(de.startTime) if de is not None and de.startTime else 0.0,
            stop_time=float(de.stopTime) if de is not None and de.stopTime else None,
            step_size=float(de.stepSize) if de is not None and de.stepSize else 1e-3,
            cs={
                k: getattr(md.coSimulation, k)
                for k in (
                    "providesDirectionalDerivative",
                    "canInterpolateInputs",
                    "maxOutputDerivativeOrder",
                    "canGetAndSetFMUstate",
                    "canSerializeFMUstate",
                    "canHandleVariableCommunicationStepSize",
                )
            },
        )

    def select(self, causality: str | None = None, type: str | None = None, access: str | None = None):
        return [
            v
            for v in self.variables
            if (causality is None or v.causality == causality)
            and (type is None or v.type == type)
            and (access is None or v.access == access)
        ]

    def by_name(self, name: str) -> Var:
        for v in self.variables:
            if v.name == name:
                return v
        raise KeyError(name)

    @property
    def outputs(self) -> list[Var]:
        return self.select(causality="output")

    @property
    def real_outputs(self) -> list[Var]:
        return self.select(causality="output", type="Real")

    @property
    def real_inputs(self) -> list[Var]:
        return self.select(causality="input", type="Real")

    @property
    def real_parameters(self) -> list[Var]:
        return self.select(causality="parameter", type="Real")

    @property
    def enumerations(self) -> list[Var]:
        return [v for v in self.variables if v.type == "Enumeration" and v.items]

    @property
    def fixed_parameters(self) -> list[Var]:
        return [v for v in self.select(causality="parameter") if v.variability == "fixed"]


# --- logging ----------------------------------------------------------------------------------


@dataclass
class LogRecord:
    env: int | None
    instance: str | None
    status: int
    category: str | None
    raw: str | None  # what arrived: a printf format string
    text: str  # what a printf-style logger prints: '%%' -> '%'
    bad_format: bool  # a conversion other than %% (would read a missing vararg)

    def as_dict(self) -> dict:
        return self.__dict__.copy()


def render_printf(fmt: str) -> tuple[str, bool]:
    """Renders a format string given no varargs, as printf would: '%%' is a literal '%';
    any other conversion would read a vararg that was never passed (undefined behaviour in
    C), so it is flagged instead of being interpreted."""
    out, bad, i = [], False, 0
    while i < len(fmt):
        ch = fmt[i]
        if ch == "%":
            if i + 1 < len(fmt) and fmt[i + 1] == "%":
                out.append("%")
                i += 2
                continue
            bad = True
        out.append(ch)
        i += 1
    return "".join(out), bad


class LogRecorder:
    """Keeps every logger call. The ctypes callback object is kept alive as long as this
    recorder: a collected CFUNCTYPE would leave the FMU calling freed memory."""

    def __init__(self) -> None:
        self.records: list[LogRecord] = []
        self.callback = LOGGER(self._on_log)

    def _on_log(self, env, instance, status, category, message):
        # An exception must never escape into the FMU's stack; ctypes would print and
        # swallow it, so record a marker that the tests will see instead.
        try:
            raw = message.decode("utf-8", "replace") if message is not None else None
            text, bad = render_printf(raw) if raw is not None else ("", False)
            self.records.append(
                LogRecord(
                    env=env,
                    instance=instance.decode("utf-8", "replace") if instance is not None else None,
                    status=status,
                    category=category.decode("utf-8", "replace") if category is not None else None,
                    raw=raw,
                    text=text,
                    bad_format=bad,
                )
            )
        except Exception as e:  # pragma: no cover - diagnostic only
            self.records.append(LogRecord(None, None, -1, None, None, f"recorder failed: {e}", True))

    def clear(self) -> None:
        self.records.clear()

    def texts(self) -> list[str]:
        return [r.text for r in self.records]

    def dump(self) -> list[dict]:
        return [r.as_dict() for r in self.records]


# --- the binary ---------------------------------------------------------------------------------


class Fmi2Binary:
    """One loaded `binaries/linux64/<modelIdentifier>.so` of an extracted FMU."""

    def __init__(self, fmu_dir: str | os.PathLike):
        self.dir = Path(fmu_dir)
        self.model = Model.read(self.dir)
        so = self.dir / "binaries" / "linux64" / f"{self.model.identifier}.so"
        self.dll = C.CDLL(str(so))
        for name, (restype, argtypes) in SIGNATURES.items():
            fn = getattr(self.dll, name)
            fn.restype = restype
            fn.argtypes = argtypes
        # Environments handed to fmi2Instantiate (distinct addresses that the FMU must hand
        # back unchanged; it never dereferences them) and callback structs, kept alive.
        self._keepalive: list[C.Array] = []

    def fn(self, name: str):
        return getattr(self.dll, name)

    @property
    def resource_uri(self) -> str:
        # What FMPy passes: pathlib's as_uri() (file:///..., percent-escaped, no trailing slash).
        return (self.dir / "resources").resolve().as_uri()

    def new_env(self) -> int:
        buf = C.create_string_buffer(16)
        self._keepalive.append(buf)
        return C.addressof(buf)

    def callbacks(self, recorder: LogRecorder | None, env: int | None, with_logger: bool = True):
        cb = CallbackFunctions()
        if with_logger and recorder is not None:
            cb.logger = recorder.callback
        cb.componentEnvironment = env
        return cb

    def instantiate_raw(
        self,
        name: bytes | None = b"inst",
        fmu_type: int = CO_SIMULATION,
        guid: bytes | None | str = "model",
        resource: bytes | None | str = "model",
        functions: CallbackFunctions | None | str = "new",
        logging_on: int = 0,
        recorder: LogRecorder | None = None,
        env: int | None = None,
    ):
        """fmi2Instantiate with any argument replaceable by a bad one; returns the handle
        (an int, or None for NULL). "model"/"new" mean: the correct value."""
        if guid == "model":
            guid = self.model.guid.encode()
        if resource == "model":
            resource = self.resource_uri.encode()
        if functions == "new":
            functions = self.callbacks(recorder, env)
        fptr = C.byref(functions) if functions is not None else None
        h = self.fn("fmi2Instantiate")(name, fmu_type, guid, resource, fptr, 0, logging_on)
        # The struct may be freed after the call (the FMU must copy it); keep it anyway so a
        # failure shows as a wrong value rather than as a crash in this harness.
        self._keepalive.append(functions)  # type: ignore[arg-type]
        return h

    def instance(self, name: str = "inst", logging_on: bool = False, **kw) -> "Instance":
        rec = LogRecorder()
        env = self.new_env()
        h = self.instantiate_raw(
            name=name.encode(), recorder=rec, env=env, logging_on=int(logging_on), **kw
        )
        if not h:
            raise RuntimeError(f"fmi2Instantiate returned NULL; log: {rec.texts()}")
        return Instance(self, h, rec, env, name)


class Instance:
    """One fmi2Component with its logger; every method returns the raw status."""

    def __init__(self, binary: Fmi2Binary, handle: int, log: LogRecorder, env: int, name: str):
        self.b = binary
        self.h = C.c_void_p(handle)
        self.log = log
        self.env = env
        self.name = name
        self.model = binary.model

    def _f(self, name):
        return self.b.fn(name)

    # lifecycle
    def setup(self, start: float = 0.0, stop: float | None = None, tol: float | None = None) -> int:
        return self._f("fmi2SetupExperiment")(
            self.h, int(tol is not None), tol or 0.0, start, int(stop is not None), stop or 0.0
        )

    def enter(self) -> int:
        return self._f("fmi2EnterInitializationMode")(self.h)

    def exit(self) -> int:
        return self._f("fmi2ExitInitializationMode")(self.h)

    def terminate(self) -> int:
        return self._f("fmi2Terminate")(self.h)

    def reset(self) -> int:
        return self._f("fmi2Reset")(self.h)

    def free(self) -> None:
        if self.h:
            self._f("fmi2FreeInstance")(self.h)
            self.h = C.c_void_p(None)

    def do_step(self, t: float, h: float, no_prior: int = 1) -> int:
        return self._f("fmi2DoStep")(self.h, t, h, no_prior)

    def cancel_step(self) -> int:
        return self._f("fmi2CancelStep")(self.h)

    def set_debug_logging(self, on: bool, categories: Sequence[str | None] | None, n: int | None = None) -> int:
        if categories is None:
            arr = None
            n = n or 0
        else:
            arr = (fmi2String * max(len(categories), 1))(
                *[c.encode() if c is not None else None for c in categories]
            )
            n = len(categories) if n is None else n
        return self._f("fmi2SetDebugLogging")(self.h, int(on), n, arr)

    # values
    _CT = {"Real": fmi2Real, "Integer": fmi2Integer, "Boolean": fmi2Boolean}

    def get(self, access: str, vrs: Sequence[int]):
        buf = (self._CT[access] * max(len(vrs), 1))()
        st = self._f(f"fmi2Get{access}")(self.h, vr_array(vrs), len(vrs), buf)
        return st, list(buf[: len(vrs)])

    def set(self, access: str, vrs: Sequence[int], values: Sequence) -> int:
        buf = (self._CT[access] * max(len(vrs), 1))(*values)
        return self._f(f"fmi2Set{access}")(self.h, vr_array(vrs), len(vrs), buf)

    def get_real(self, vrs):
        return self.get("Real", vrs)

    def set_real(self, vrs, values):
        return self.set("Real", vrs, values)

    def get_var(self, v: Var):
        st, vals = self.get(v.access, [v.vr])
        return st, vals[0]

    def set_var(self, v: Var, value) -> int:
        return self.set(v.access, [v.vr], [value])

    def set_values(self, values: dict[Var, object]) -> int:
        """Sets several variables (grouped by family); returns the worst status."""
        worst = OK
        for access in ("Real", "Integer", "Boolean"):
            group = [(v, x) for v, x in values.items() if v.access == access]
            if group:
                worst = max(worst, self.set(access, [v.vr for v, _ in group], [x for _, x in group]))
        return worst

    def read_outputs(self) -> list[str]:
        """Every output, as bit-exact hex strings (Reals) or ints; fails loudly on a bad status."""
        out: list = []
        for access in ("Real", "Integer", "Boolean"):
            vs = [v for v in self.model.outputs if v.access == access]
            if not vs:
                continue
            st, vals = self.get(access, [v.vr for v in vs])
            if st != OK:
                raise RuntimeError(f"fmi2Get{access} of the outputs returned {st}: {self.log.texts()[-3:]}")
            out += hexs(vals) if access == "Real" else vals
        return out

    # status queries
    def status(self, fn: str, kind: int, null_value: bool = False):
        ct = {
            "fmi2GetStatus": fmi2Status,
            "fmi2GetRealStatus": fmi2Real,
            "fmi2GetIntegerStatus": fmi2Integer,
            "fmi2GetBooleanStatus": fmi2Boolean,
            "fmi2GetStringStatus": fmi2String,
        }[fn]
        val = ct()
        st = self._f(fn)(self.h, kind, None if null_value else C.byref(val))
        v = val.value
        return st, (v.decode() if isinstance(v, bytes) else v)

    # FMU state
    def get_state(self, into: C.c_void_p | None = None):
        s = into if into is not None else C.c_void_p(None)
        st = self._f("fmi2GetFMUstate")(self.h, C.byref(s))
        return st, s

    def set_state(self, s) -> int:
        return self._f("fmi2SetFMUstate")(self.h, s)

    def free_state(self, s: C.c_void_p) -> int:
        return self._f("fmi2FreeFMUstate")(self.h, C.byref(s))

    def serialized_size(self, s):
        n = C.c_size_t(0)
        st = self._f("fmi2SerializedFMUstateSize")(self.h, s, C.byref(n))
        return st, n.value

    def serialize(self, s, size: int | None = None):
        st, n = self.serialized_size(s)
        if st != OK:
            return st, b""
        size = n if size is None else size
        buf = C.create_string_buffer(max(size, n, 1))
        st = self._f("fmi2SerializeFMUstate")(self.h, s, buf, size)
        return st, buf.raw[:n]

    def deserialize(self, data: bytes):
        s = C.c_void_p(None)
        buf = C.create_string_buffer(data, len(data)) if data else None
        st = self._f("fmi2DeSerializeFMUstate")(self.h, buf, len(data), C.byref(s))
        return st, s


# --- common sequences -------------------------------------------------------------------------


def input_signal(model: Model, t: float, variant: int = 0) -> dict[Var, float]:
    """Deterministic, small, time-varying values for every Real input (so a run with inputs
    exercises the model, and two runs can be compared bit by bit); `variant` gives another
    signal, for a second instance that must not be confused with the first."""
    a, w = 0.01 * (1 + variant), 0.5 + 0.37 * variant
    return {
        v: a * (i + 1) * math.sin(2.0 * math.pi * (w + 0.1 * i) * t + 0.3 * i + variant)
        for i, v in enumerate(model.real_inputs)
    }


def parameter_variants(model: Model) -> list[dict[Var, object]]:
    """Parameter sets different from the defaults, most different first. A set a model
    refuses (cross-parameter checks at initialization) falls back to the next one."""
    def real_variant(v: Var):
        s = v.start_value() or 0.0
        return s * 1.1 if s != 0.0 else 0.05

    reals = {v: real_variant(v) for v in model.real_parameters if v.variability in ("fixed", "tunable")}
    nonzero = {v: x for v, x in reals.items() if (v.start_value() or 0.0) != 0.0}
    enums = {v: v.items[-1][1] for v in model.enumerations if v.causality == "parameter"}
    return [{**reals, **enums}, reals, nonzero, {}]


def run_steps(
    inst: Instance,
    n: int,
    h: float,
    t0: float = 0.0,
    with_inputs: bool = True,
    record: bool = True,
    variant: int = 0,
) -> tuple[list[list], list[int], float]:
    """n steps of size h from t0 (t computed by the master as t0 + k h), inputs set before
    each step; returns (outputs after each step, statuses, end time)."""
    outs, statuses = [], []
    t = t0
    for k in range(n):
        if with_inputs and inst.model.real_inputs:
            inst.set_values(input_signal(inst.model, t, variant))
        statuses.append(inst.do_step(t, h))
        t = t0 + (k + 1) * h
        if record:
            outs.append(inst.read_outputs())
    return outs, statuses, t


def initialize(
    inst: Instance,
    params: dict[Var, object] | None = None,
    start: float | None = None,
    stop: float | None = None,
    variant: int = 0,
) -> list[int]:
    """The standard sequence up to StepComplete; returns the statuses of each call."""
    start = inst.model.start_time if start is None else start
    st = [inst.setup(start, stop)]
    if params:
        st.append(inst.set_values(params))
    st.append(inst.enter())
    if inst.model.real_inputs:
        st.append(inst.set_values(input_signal(inst.model, start, variant)))
    st.append(inst.exit())
    return st


def accepted_variant(binary: Fmi2Binary) -> dict[Var, object]:
    """The first of `parameter_variants` that the model accepts through initialization
    (probed on a throw-away instance), so two runs can differ in their parameters."""
    for params in parameter_variants(binary.model):
        inst = binary.instance("probe")
        try:
            if all(s == OK for s in initialize(inst, params)):
                return params
        finally:
            inst.free()
    return {}
