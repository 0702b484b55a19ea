"""A seeded, time-boxed random call-sequence fuzzer of the raw FMI 2.0 co-simulation API.

One *sequence* is a seeded random series of calls on one FMU (the primary): random
functions (all 34), in random states, with valid, unknown and wrong-type value references,
NULL arrays with nvr > 0, NaN/Inf/denormal/huge values, tiny (< 1 ns) and huge step sizes,
mutated and re-sealed serialized FMU states, freed handles, double frees, foreign handles
((void*)0x10, a Python buffer, a forged copy of a live instance, an instance of another of
our FMUs loaded in the same process) and freed, foreign and double-freed FMU states.

Every sequence runs in its own process: a "zygote" process loads the FMU binaries once and
forks one child per sequence, so a crash or a hang ends that sequence only and its process
starts from a clean heap. The child writes each call to a file *before* making it, so after
a crash the last line is the call that crashed. Besides "no crash, no hang", the child
checks after every call:

- the status is one of OK, Warning, Discard, Error, Fatal;
- every fmi2Error on a live instance of ours comes with a message logged as an error;
- an fmi2GetReal that returns OK returns finite values;
- a call refused for its arguments (legal in the state the instance is in) leaves the
  instance usable (README: "changes nothing ... the instance stays usable"): a probe call
  that is legal in that state must still return OK.

Usage (from the repository root):

    python tests/python/fuzz_fmi.py --seconds 60                 # a campaign over target/fmu
    python tests/python/fuzz_fmi.py --fmu target/fmu/X.fmu --replay SEED   # replay one sequence
    FMU_DIR=target/fmu-debug python tests/python/fuzz_fmi.py --seconds 30  # the debug build

`--replay` runs the sequence in a fresh child and prints every call with its status (and
the crash, hang or broken invariant that ended it). tests/python/test_fuzz.py runs the
campaign under pytest with the budget of the environment variable FUZZ_SECONDS.
"""

from __future__ import annotations

import argparse
import ctypes as C
import json
import math
import os
import random
import resource
import signal
import struct
import sys
import tempfile
import time
import traceback
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from fmi2_ctypes import (  # noqa: E402
    CO_SIMULATION,
    DISCARD,
    ERROR,
    FATAL,
    FMI2_FUNCTIONS,
    MODEL_EXCHANGE,
    OK,
    WARNING,
    CallbackFunctions,
    Fmi2Binary,
    LogRecorder,
    fmi2String,
    fmi2VR,
)

VALID_STATUSES = (OK, WARNING, DISCARD, ERROR, FATAL)
SEQUENCE_TIMEOUT_S = 20  # a sequence that takes longer hangs (one sequence is < 0.1 s normally)
MAX_FAILURES_PER_FMU = 5  # enough to show the pattern; the rest of the budget is not spent on it

# Model states of an instance, as the fuzzer tracks them (None: not known).
INST, INIT, STEP, TERM, ERR = "Instantiated", "InitializationMode", "StepComplete", "Terminated", "Error"

# Where a function may be called (FMI 2.0 co-simulation state table, the states used here).
ANY = {INST, INIT, STEP, TERM, ERR}
LEGAL = {
    "fmi2SetDebugLogging": ANY,
    "fmi2SetupExperiment": {INST},
    "fmi2EnterInitializationMode": {INST},
    "fmi2ExitInitializationMode": {INIT},
    "fmi2Terminate": {STEP},
    "fmi2Reset": ANY,
    "fmi2GetReal": {INIT, STEP, TERM},
    "fmi2GetInteger": {INIT, STEP, TERM},
    "fmi2GetBoolean": {INIT, STEP, TERM},
    "fmi2GetString": {INIT, STEP, TERM},
    "fmi2SetReal": {INST, INIT, STEP},
    "fmi2SetInteger": {INST, INIT, STEP},
    "fmi2SetBoolean": {INST, INIT, STEP},
    "fmi2SetString": {INST, INIT, STEP},
    "fmi2GetFMUstate": ANY,
    "fmi2SetFMUstate": ANY,
    "fmi2FreeFMUstate": ANY,
    "fmi2SerializedFMUstateSize": ANY,
    "fmi2SerializeFMUstate": ANY,
    "fmi2DeSerializeFMUstate": ANY,
    "fmi2GetDirectionalDerivative": {INIT, STEP, TERM},
    "fmi2SetRealInputDerivatives": {INIT, STEP},
    "fmi2GetRealOutputDerivatives": {STEP, TERM},
    "fmi2DoStep": {STEP},
    "fmi2CancelStep": set(),  # only while an asynchronous step is pending: never here
    "fmi2GetStatus": {STEP},
    "fmi2GetRealStatus": {STEP},
    "fmi2GetIntegerStatus": {STEP},
    "fmi2GetBooleanStatus": {STEP},
    "fmi2GetStringStatus": {STEP},
}
# An Error from these may be the model failing (not a refusal of the arguments): the state
# becomes unknown until a call whose success says where the instance is.
MAY_FAIL_THE_MODEL = {"fmi2DoStep", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Reset"}

# Relative weights of the functions in a sequence (all 34 appear).
WEIGHTS = {name: 1.0 for name in FMI2_FUNCTIONS}
WEIGHTS.update({
    "fmi2DoStep": 12, "fmi2SetReal": 8, "fmi2GetReal": 8, "fmi2SetInteger": 4, "fmi2GetInteger": 3,
    "fmi2SetupExperiment": 3, "fmi2EnterInitializationMode": 4, "fmi2ExitInitializationMode": 4,
    "fmi2GetFMUstate": 3, "fmi2SetFMUstate": 3, "fmi2FreeFMUstate": 2, "fmi2SerializedFMUstateSize": 2,
    "fmi2SerializeFMUstate": 3, "fmi2DeSerializeFMUstate": 4, "fmi2Reset": 1.5, "fmi2Terminate": 1.5,
    "fmi2Instantiate": 1.5, "fmi2FreeInstance": 1.5, "fmi2GetRealStatus": 2, "fmi2GetStatus": 1.5,
})  # fmt: skip

HOSTILE_REALS = [
    math.nan, -math.nan, math.inf, -math.inf, 5e-324, -5e-324, 2.2250738585072014e-308, 1e-300,
    1e308, -1e308, 1.7976931348623157e308, 1e300, -1e300, 1e10, -1e10, -1.0, 0.0, -0.0, 1e-9,
]  # fmt: skip
HOSTILE_INTS = [0, -1, 1, 2, 3, 7, 100, 2**31 - 1, -(2**31), 10_000_001, 10_000_000, 1000]
STEP_SIZES = [
    # (weight, h) -- mostly the model's own step, then the interesting ones
    (30, None), (6, 1e-3), (4, 1e-4), (3, 2.58e-11), (2, 1e-10), (2, 5e-10), (2, 1e-9), (2, 0.0),
    (2, -1e-3), (1, math.nan), (1, math.inf), (1, -math.inf), (1, 5e-324), (2, 0.1), (1, 10.0),
    (0.5, 1e4), (0.5, 1e9), (0.5, 1e300),
]  # fmt: skip


class Violation(Exception):
    """An invariant broke: the sequence ends and is reported."""


# --- handles ----------------------------------------------------------------------------------


class Slot:
    """One instance of ours (live or freed) as the fuzzer tracks it."""

    def __init__(self, idx: int, h: int, rec: LogRecorder, env: int, name: str):
        self.idx, self.h, self.rec, self.env, self.name = idx, h, rec, env, name
        self.alive = True
        self.state: str | None = INST
        self.t = 0.0  # the master's time: sum of accepted steps, in floating point
        self.last_change = "fmi2Instantiate"  # the last accepted call that changed it

    @property
    def label(self) -> str:
        return f"inst{self.idx}" + ("" if self.alive else "(freed)")


class StateSlot:
    """One fmi2FMUstate of ours (live or freed) and the instance state it holds."""

    def __init__(self, idx: int, value: int, holds: str | None, t: float):
        self.idx, self.value, self.holds, self.t = idx, value, holds, t
        self.alive = True

    @property
    def label(self) -> str:
        return f"state{self.idx}" + ("" if self.alive else "(freed)")


class World:
    """What the zygote loads once: the primary FMU's binary and the others', and foreign
    memory to pass as handles."""

    def __init__(self, primary_dir: str, other_dirs: list[str]):
        self.b = Fmi2Binary(primary_dir)
        self.others = [Fmi2Binary(d) for d in other_dirs]
        self.zeros = C.create_string_buffer(4096)
        self.noise = C.create_string_buffer(bytes(random.Random(7).randrange(256) for _ in range(4096)), 4096)


class Sequence:
    def __init__(self, world: World, seed: int, log_fd: int | None, echo: bool = False, wild: bool = True):
        self.wild = wild  # also pointers to unmapped, freed or forged memory
        self.w = world
        self.b = world.b
        self.m = world.b.model
        self.rng = random.Random(seed)
        self.seed = seed
        self.fd = log_fd
        self.echo = echo
        self.calls = 0
        self.slots: list[Slot] = []
        self.states: list[StateSlot] = []
        self.blobs: list[bytes] = []
        self.keep: list[object] = []  # ctypes objects that must outlive the calls
        self.forged: list[C.Array] = []
        self.foreign_insts: list[tuple[str, int]] = []  # (label, handle) of other FMUs' instances
        self.foreign_states: list[tuple[str, int]] = []
        self.vars_by_access: dict[str, list] = {a: self.m.select(access=a) for a in ("Real", "Integer", "Boolean", "String")}
        self.all_vrs = sorted({v.vr for v in self.m.variables})
        self.max_vr = max(self.all_vrs) if self.all_vrs else 0

    # --- the call log ------------------------------------------------------------------------

    def _write(self, s: str) -> None:
        if self.fd is not None:
            os.write(self.fd, s.encode("utf-8", "replace"))
        if self.echo:
            sys.stdout.write(s)
            sys.stdout.flush()

    CHANGES = ("fmi2Set", "fmi2ExitInitializationMode", "fmi2EnterInitializationMode", "fmi2DoStep",
               "fmi2Reset", "fmi2SetupExperiment")  # fmt: skip

    def call(self, fname: str, desc: str, *args):
        self.calls += 1
        self._write(f"{self.calls:4d} {fname}({desc})")
        r = self.b.fn(fname)(*args)
        self._write(f" -> {r}\n")
        if r in (OK, WARNING) and fname.startswith(self.CHANGES) and "[usability probe]" not in desc:
            for s in self.slots:
                if s.alive and args and s.h == args[0]:
                    s.last_change = f"#{self.calls} {fname}({desc})"
        return r

    def note(self, s: str) -> None:
        self._write(f"     # {s}\n")

    # --- choices ----------------------------------------------------------------------------

    def pick_instance(self):
        """A component argument: mostly a live instance of ours, sometimes anything else.
        Returns (label, handle, slot or None)."""
        live = [s for s in self.slots if s.alive]
        r = self.rng.random()
        if live and r < 0.82:
            s = self.rng.choice(live)
            return s.label, s.h, s
        r = self.rng.random()
        freed = [s for s in self.slots if not s.alive]
        if freed and r < 0.3 and self.wild:
            s = self.rng.choice(freed)
            return s.label, s.h, None
        if self.foreign_insts and r < 0.5:
            lab, h = self.rng.choice(self.foreign_insts)
            return lab, h, None
        if r < 0.6 and live and self.wild:
            return self.forge(self.rng.choice(live))
        return self.rng.choice([
            ("NULL", None, None),
            ("zeroed Python buffer", C.addressof(self.w.zeros), None),
            ("Python buffer of random bytes", C.addressof(self.w.noise), None),
        ] + ([("(void*)0x10", 0x10, None), ("(void*)0x1000", 0x1000, None)] if self.wild else []))  # fmt: skip

    def forge(self, slot: Slot):
        """A handle forged from a live one: a bit changed, a later generation of its slot, its
        low 48 bits, or a Python buffer holding its bytes. Handles are opaque numbers, so none
        of these may be taken for the instance or read through."""
        h = slot.h
        holder = C.create_string_buffer(h.to_bytes(8, "little"), 64)
        self.forged.append(holder)
        label, value = self.rng.choice([
            ("with one bit changed", h ^ (1 << self.rng.randrange(64))),
            ("of a later generation", (h + (2 << 20)) & (2**64 - 1)),
            ("as a 48-bit address", h & (2**48 - 1)),
            ("in a Python buffer", C.addressof(holder)),
        ])  # fmt: skip
        return f"forged handle of {slot.label} {label}", value, None

    def pick_state(self):
        """An fmi2FMUstate argument: (label, value, StateSlot or None)."""
        live = [s for s in self.states if s.alive]
        r = self.rng.random()
        if live and r < 0.7:
            s = self.rng.choice(live)
            return s.label, s.value, s
        freed = [s for s in self.states if not s.alive]
        if freed and r < 0.82 and self.wild:
            s = self.rng.choice(freed)
            return s.label, s.value, None
        if self.foreign_states and r < 0.88:
            lab, v = self.rng.choice(self.foreign_states)
            return lab, v, None
        if self.slots and r < 0.92:
            s = self.rng.choice(self.slots)
            return f"instance handle {s.label} as a state", s.h, None
        return self.rng.choice([
            ("NULL", None, None),
            ("zeroed Python buffer", C.addressof(self.w.zeros), None),
            ("Python buffer of random bytes", C.addressof(self.w.noise), None),
        ] + ([("(void*)0x10", 0x10, None)] if self.wild else []))  # fmt: skip

    def pick_vrs(self, access: str):
        n = self.rng.choice([0, 1, 1, 1, 2, 3, 5])
        own = self.vars_by_access.get(access, [])
        other = [v for v in self.m.variables if v.access != access]
        vrs, vs = [], []
        for _ in range(n):
            r = self.rng.random()
            if own and r < 0.8:
                v = self.rng.choice(own)
                vrs.append(v.vr)
                vs.append(v)
            elif other and r < 0.9:
                v = self.rng.choice(other)
                vrs.append(v.vr)
                vs.append(None)  # wrong type
            else:
                vrs.append(self.rng.choice([self.max_vr + 1, self.max_vr + 1000, 2**32 - 1, 2**31]))
                vs.append(None)  # unknown
        return vrs, vs

    def real_value(self, v):
        r = self.rng.random()
        if v is not None and r < 0.55:
            s = v.start_value() if v.start is not None else 0.0
            return self.rng.choice([s, s, s * 1.05, s * 0.9, -s, s + 1e-3])
        if r < 0.7:
            return self.rng.uniform(-2.0, 2.0)
        return self.rng.choice(HOSTILE_REALS)

    def int_value(self, v):
        r = self.rng.random()
        if v is not None and r < 0.5:
            if v.items:
                return self.rng.choice(v.items)[1]
            return v.start_value() if v.start is not None else 0
        return self.rng.choice(HOSTILE_INTS)

    def step_size(self) -> float:
        total = sum(w for w, _ in STEP_SIZES)
        x = self.rng.uniform(0, total)
        for w, h in STEP_SIZES:
            x -= w
            if x <= 0:
                break
        return self.m.step_size if h is None else h

    def maybe_null(self, arr, nvr: int, what: str, notes: list[str]):
        if nvr > 0 and self.rng.random() < 0.06:
            notes.append(f"{what}=NULL")
            return None
        return arr

    # --- invariants --------------------------------------------------------------------------

    def check_status(self, fname: str, st: int) -> None:
        if st not in VALID_STATUSES:
            raise Violation(f"{fname} returned status {st}, which is not OK/Warning/Discard/Error/Fatal")

    def check_error_logged(self, fname: str, st: int, slot: Slot | None, n_before: int) -> None:
        if slot is None or st != ERROR:
            return
        new = slot.rec.records[n_before:]
        if not any(r.status == ERROR for r in new):
            raise Violation(
                f"{fname} returned fmi2Error on live instance {slot.label} without logging an error "
                f"(logged instead: {[(r.status, r.text) for r in new]})"
            )

    def probe(self, slot: Slot, after: str) -> None:
        """The instance is usable: a call legal in its tracked state returns OK."""
        st_model = slot.state
        if st_model == INST:
            arr = (fmi2VR * 1)()
            vals = (C.c_double * 1)()
            st = self.call("fmi2SetReal", f"{slot.label}, vr=[], nvr=0 [usability probe]", slot.h, arr, 0, vals)
            what = "fmi2SetReal(nvr = 0)"
        elif st_model in (INIT, STEP, TERM):
            reals = self.vars_by_access["Real"]
            if not reals:
                return
            v = reals[0]
            arr = (fmi2VR * 1)(v.vr)
            vals = (C.c_double * 1)()
            st = self.call("fmi2GetReal", f"{slot.label}, [{v.name}], 1 [usability probe]", slot.h, arr, 1, vals)
            what = f"fmi2GetReal({v.name})"
        else:
            return
        if st != OK:
            tail = [r.text for r in slot.rec.records[-3:]]
            raise Violation(
                f"after {after} was refused, {slot.label} is no longer usable in {st_model}: "
                f"{what} returned {st}; the last accepted call that changed it was {slot.last_change}; "
                f"last log lines: {tail}"
            )

    def after_call(self, fname: str, st: int, slot: Slot | None, n_before: int, refused_ok: bool = True) -> None:
        """The invariants that hold for every call on a live instance, and the state update
        for an Error."""
        self.check_status(fname, st)
        self.check_error_logged(fname, st, slot, n_before)
        if slot is None or st != ERROR:
            return
        if fname in MAY_FAIL_THE_MODEL:
            slot.state = None
            return
        if refused_ok and slot.state is not None and slot.state in LEGAL.get(fname, ANY) and slot.state != ERR:
            self.probe(slot, fname)

    # --- the calls ---------------------------------------------------------------------------

    def instantiate(self, valid: bool = True) -> None:
        rec = LogRecorder()
        env = self.b.new_env()
        self.keep.append(rec)
        kind = "valid" if valid else self.rng.choice(
            ["valid", "valid", "wrong GUID", "NULL GUID", "NULL name", "empty name", "blank name",
             "ModelExchange", "NULL functions", "NULL logger", "NULL resource", "odd resource",
             "logging on"])  # fmt: skip
        idx = len(self.slots)
        name = f"fz{idx}".encode()
        kw = dict(name=name, recorder=rec, env=env)
        if kind == "wrong GUID":
            kw["guid"] = b"{00000000-1111-2222-3333-444444444444}"
        elif kind == "NULL GUID":
            kw["guid"] = None
        elif kind == "NULL name":
            kw["name"] = None
        elif kind == "empty name":
            kw["name"] = b""
        elif kind == "blank name":
            kw["name"] = b"   "
        elif kind == "ModelExchange":
            kw["fmu_type"] = MODEL_EXCHANGE
        elif kind == "NULL functions":
            kw["functions"] = None
        elif kind == "NULL logger":
            cb = CallbackFunctions()
            cb.componentEnvironment = env
            kw["functions"] = cb
        elif kind == "NULL resource":
            kw["resource"] = None
        elif kind == "odd resource":
            kw["resource"] = b"http://example.com/%zz"
        elif kind == "logging on":
            kw["logging_on"] = 1
        self.calls += 1
        self._write(f"{self.calls:4d} fmi2Instantiate({kind})")
        h = self.b.instantiate_raw(**kw)
        self._write(f" -> {'inst%d' % idx if h else 'NULL'}\n")
        if h:
            if kind in ("wrong GUID", "NULL GUID", "NULL name", "empty name", "ModelExchange", "NULL functions", "NULL logger"):
                raise Violation(f"fmi2Instantiate({kind}) returned a handle instead of NULL")
            self.slots.append(Slot(idx, h, rec, env, name.decode()))
            self.slots[-1].t = self.m.start_time
        elif kind in ("valid", "logging on", "odd resource", "NULL resource") and valid:
            raise Violation(f"fmi2Instantiate({kind}) returned NULL; log: {rec.texts()}")
        elif kind in ("wrong GUID", "NULL GUID", "NULL name", "empty name", "blank name", "ModelExchange") \
                and not any(r.status == ERROR for r in rec.records):
            raise Violation(f"fmi2Instantiate({kind}) returned NULL without logging an error: {rec.texts()}")

    def setup_foreign(self) -> None:
        """An instance (and a state) of each other FMU of ours, loaded in this process."""
        for ob in self.w.others:
            rec = LogRecorder()
            self.keep.append(rec)
            h = ob.instantiate_raw(name=b"foreign", recorder=rec, env=ob.new_env())
            if not h:
                continue
            lab = f"instance of {ob.model.model_name}"
            self.foreign_insts.append((lab, h))
            s = C.c_void_p(None)
            if ob.fn("fmi2GetFMUstate")(h, C.byref(s)) == OK and s.value:
                self.foreign_states.append((f"FMU state of {ob.model.model_name}", s.value))
            if ob.model.cs.get("canSerializeFMUstate") and s.value:
                n = C.c_size_t(0)
                if ob.fn("fmi2SerializedFMUstateSize")(h, s, C.byref(n)) == OK:
                    buf = C.create_string_buffer(n.value)
                    if ob.fn("fmi2SerializeFMUstate")(h, s, buf, n.value) == OK:
                        self.blobs.append(buf.raw)
        self.note(f"foreign handles: {[lab for lab, _ in self.foreign_insts]}")

    def do(self, fname: str) -> None:
        getattr(self, "c_" + fname[4:])(fname)

    # common
    def c_GetTypesPlatform(self, f):
        r = self.call(f, "", )
        if r != b"default":
            raise Violation(f"fmi2GetTypesPlatform returned {r!r}, not 'default'")

    def c_GetVersion(self, f):
        r = self.call(f, "")
        if r != b"2.0":
            raise Violation(f"fmi2GetVersion returned {r!r}, not '2.0'")

    def c_Instantiate(self, f):
        if sum(s.alive for s in self.slots) < 4:
            self.instantiate(valid=False)

    def c_FreeInstance(self, f):
        lab, h, slot = self.pick_instance()
        self.call(f, lab, h)
        if slot is not None:
            slot.alive = False
        else:
            for s in self.slots:  # a forged or freed handle must not have freed a live one
                if s.alive and s.h == h:
                    s.alive = False

    def c_SetDebugLogging(self, f):
        lab, h, slot = self.pick_instance()
        cats = list(self.m.log_categories) + [None, "no-such-category", ""]
        k = self.rng.choice([0, 0, 1, 2, 3])
        chosen = [self.rng.choice(cats) for _ in range(k)]
        arr = (fmi2String * max(k, 1))(*[c.encode() if c is not None else None for c in chosen])
        notes: list[str] = []
        arr = self.maybe_null(arr, k, "categories", notes)
        on = self.rng.choice([0, 1, 1, 2])
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, on={on}, {chosen} {' '.join(notes)}", h, on, k, arr)
        self.after_call(f, st, slot, n0)

    def c_SetupExperiment(self, f):
        lab, h, slot = self.pick_instance()
        tol_on = self.rng.random() < 0.3
        tol = self.rng.choice([1e-6, 0.0, -1.0, math.nan])
        start = self.rng.choice([0.0, 0.0, 0.0, self.m.start_time, 1.0, 2.7e7, -1.0, math.nan, math.inf, 1e300])
        stop_on = self.rng.random() < 0.5
        stop = self.rng.choice([50.0, 1.0, start + 0.01, start, start - 1.0, math.nan, math.inf])
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, tol={tol if tol_on else '-'}, start={start}, stop={stop if stop_on else '-'}",
                       h, int(tol_on), tol, start, int(stop_on), stop)  # fmt: skip
        if slot is not None and st in (OK, WARNING):
            slot.t = start
        self.after_call(f, st, slot, n0)

    def _transition(self, f, to: str):
        lab, h, slot = self.pick_instance()
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, lab, h)
        if slot is not None and st in (OK, WARNING):
            slot.state = to
        self.after_call(f, st, slot, n0)

    def c_EnterInitializationMode(self, f):
        self._transition(f, INIT)

    def c_ExitInitializationMode(self, f):
        self._transition(f, STEP)

    def c_Terminate(self, f):
        self._transition(f, TERM)

    def c_Reset(self, f):
        lab, h, slot = self.pick_instance()
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, lab, h)
        if slot is not None and st in (OK, WARNING):
            slot.state = INST
            slot.t = self.m.start_time
        self.after_call(f, st, slot, n0)

    _CT = {"Real": C.c_double, "Integer": C.c_int, "Boolean": C.c_int}

    def _get(self, f, access):
        lab, h, slot = self.pick_instance()
        vrs, vs = self.pick_vrs(access)
        n = len(vrs)
        notes: list[str] = []
        varr = self.maybe_null((fmi2VR * max(n, 1))(*vrs), n, "vr", notes)
        out = (fmi2String if access == "String" else self._CT[access]) * max(n, 1)
        vals = self.maybe_null(out(), n, "value", notes)
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, vr={vrs}, nvr={n} {' '.join(notes)}", h, varr, n, vals)
        if access == "Real" and st == OK and slot is not None and vals is not None:
            bad = [(vr, vals[i]) for i, vr in enumerate(vrs) if not math.isfinite(vals[i])]
            if bad:
                names = {v.vr: v.name for v in self.m.variables if v.access == "Real"}
                raise Violation(
                    "fmi2GetReal returned OK with non-finite values: "
                    + ", ".join(f"{names.get(vr, vr)} = {x}" for vr, x in bad)
                )
        self.after_call(f, st, slot, n0)

    def c_GetReal(self, f):
        self._get(f, "Real")

    def c_GetInteger(self, f):
        self._get(f, "Integer")

    def c_GetBoolean(self, f):
        self._get(f, "Boolean")

    def c_GetString(self, f):
        self._get(f, "String")

    def _set(self, f, access):
        lab, h, slot = self.pick_instance()
        vrs, vs = self.pick_vrs(access)
        n = len(vrs)
        if access == "Real":
            values = [self.real_value(v) for v in vs]
        elif access == "Integer":
            values = [self.int_value(v) for v in vs]
        elif access == "Boolean":
            values = [self.rng.choice([0, 1, 2, -1]) for _ in vs]
        else:
            values = [self.rng.choice([b"abc", b"", None, b"\xff\xfe", b"x" * 300]) for _ in vs]
        notes: list[str] = []
        varr = self.maybe_null((fmi2VR * max(n, 1))(*vrs), n, "vr", notes)
        ct = fmi2String if access == "String" else self._CT[access]
        vals = self.maybe_null((ct * max(n, 1))(*values), n, "value", notes)
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, vr={vrs}, values={values}, nvr={n} {' '.join(notes)}", h, varr, n, vals)
        self.after_call(f, st, slot, n0)

    def c_SetReal(self, f):
        self._set(f, "Real")

    def c_SetInteger(self, f):
        self._set(f, "Integer")

    def c_SetBoolean(self, f):
        self._set(f, "Boolean")

    def c_SetString(self, f):
        self._set(f, "String")

    # FMU state
    def c_GetFMUstate(self, f):
        lab, h, slot = self.pick_instance()
        r = self.rng.random()
        into = None
        if r < 0.6:
            s, slab = C.c_void_p(None), "&NULL"
        elif r < 0.85:
            slab, v, into = self.pick_state()
            s = C.c_void_p(v)
            slab = "&" + slab
        else:
            s, slab = None, "NULL"
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, {slab}", h, C.byref(s) if s is not None else None)
        if st == OK and slot is not None and s is not None and s.value:
            if into is not None and s.value == into.value:
                into.holds, into.t = slot.state, slot.t
            elif not any(x.alive and x.value == s.value for x in self.states):
                self.states.append(StateSlot(len(self.states), s.value, slot.state, slot.t))
                self.note(f"-> state{len(self.states) - 1}")
        self.after_call(f, st, slot, n0)

    def c_SetFMUstate(self, f):
        lab, h, slot = self.pick_instance()
        slab, v, ss = self.pick_state()
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, {slab}", h, v)
        if slot is not None and st in (OK, WARNING):
            slot.state = ss.holds if ss is not None else None
            slot.t = ss.t if ss is not None else slot.t
        self.after_call(f, st, slot, n0)

    def c_FreeFMUstate(self, f):
        lab, h, slot = self.pick_instance()
        slab, v, ss = self.pick_state()
        s = C.c_void_p(v)
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, &{slab}", h, C.byref(s))
        if st == OK and ss is not None and s.value is None:
            ss.alive = False
        self.after_call(f, st, slot, n0)

    def c_SerializedFMUstateSize(self, f):
        lab, h, slot = self.pick_instance()
        slab, v, _ = self.pick_state()
        n = C.c_size_t(0)
        null = self.rng.random() < 0.05
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, {slab}, {'NULL' if null else '&size'}", h, v, None if null else C.byref(n))
        self.after_call(f, st, slot, n0)

    def c_SerializeFMUstate(self, f):
        lab, h, slot = self.pick_instance()
        slab, v, _ = self.pick_state()
        n = C.c_size_t(0)
        size = 0
        if slot is not None and self.b.fn("fmi2SerializedFMUstateSize")(h, v, C.byref(n)) == OK:
            size = n.value
        delta = self.rng.choice([0, 0, 0, 0, -1, 1, -size])
        buf = C.create_string_buffer(max(size + 8, 1))
        null = self.rng.random() < 0.05
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, {slab}, {'NULL' if null else 'buf'}, size={size + delta}",
                       h, v, None if null else buf, max(size + delta, 0))  # fmt: skip
        if st == OK and delta == 0 and not null and size > 0:
            self.blobs.append(buf.raw[:size])
            if len(self.blobs) > 6:
                self.blobs.pop(1)
        self.after_call(f, st, slot, n0)

    def mutate(self, data: bytes) -> tuple[str, bytes]:
        r = self.rng.random()
        b = bytearray(data)
        if not b:
            return "empty", b""
        if r < 0.3:
            for _ in range(self.rng.randint(1, 4)):
                b[self.rng.randrange(len(b))] ^= 1 << self.rng.randrange(8)
            what = "bits flipped"
        elif r < 0.45:
            b = b[: self.rng.randrange(len(b))]
            what = "truncated"
        elif r < 0.5:
            b += bytes(self.rng.randrange(256) for _ in range(self.rng.randint(1, 16)))
            what = "extended"
        elif r < 0.6 and len(b) > 28:
            # The header's payload length replaced by something large.
            glen = struct.unpack_from("<I", b, 12)[0]
            off = 16 + glen
            if off + 8 <= len(b):
                struct.pack_into("<Q", b, off, self.rng.choice([2**64 - 1, 2**64 - 8, 2**63, 2**32, len(b) * 3]))
            what = "payload length changed"
        else:
            # Re-sealed: payload bytes changed, then the checksum recomputed, so the change
            # reaches the decoder and the restored-state checks.
            glen = struct.unpack_from("<I", b, 12)[0] if len(b) >= 16 else 0
            start = min(16 + glen + 8, max(len(b) - 9, 0))
            end = max(len(b) - 8, start + 1)
            for _ in range(self.rng.randint(1, 6)):
                i = self.rng.randrange(start, end) if end > start else 0
                if self.rng.random() < 0.5 and i + 8 <= end:
                    struct.pack_into("<d", b, i, self.rng.choice(HOSTILE_REALS))
                else:
                    b[i] = self.rng.randrange(256)
            b = b[:-8] + struct.pack("<Q", fnv1a(bytes(b[:-8])))
            what = "payload changed, re-sealed"
        return what, bytes(b)

    def c_DeSerializeFMUstate(self, f):
        lab, h, slot = self.pick_instance()
        r = self.rng.random()
        if self.blobs and r < 0.35:
            what, data = "a serialized state", self.rng.choice(self.blobs)
        elif self.blobs and r < 0.9:
            what, data = self.mutate(self.rng.choice(self.blobs))
        else:
            what, data = "random bytes", bytes(self.rng.randrange(256) for _ in range(self.rng.randint(0, 64)))
        buf = C.create_string_buffer(data, max(len(data), 1))
        null_buf = self.rng.random() < 0.04
        null_out = self.rng.random() < 0.04
        s = C.c_void_p(None)
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, {what} ({len(data)} bytes){' buf=NULL' if null_buf else ''}{' out=NULL' if null_out else ''}",
                       h, None if null_buf else buf, len(data), None if null_out else C.byref(s))  # fmt: skip
        if st == OK and s.value and slot is not None:
            # A state from intact bytes holds what its source held; the fuzzer does not know
            # which, nor what a mutated one that was accepted holds.
            self.states.append(StateSlot(len(self.states), s.value, None, slot.t))
            self.note(f"-> state{len(self.states) - 1}")
        self.after_call(f, st, slot, n0)

    # unsupported or rarely used
    def c_GetDirectionalDerivative(self, f):
        lab, h, slot = self.pick_instance()
        a, _ = self.pick_vrs("Real")
        b, _ = self.pick_vrs("Real")
        seed = (C.c_double * max(len(b), 1))(*[1.0] * len(b))
        out = (C.c_double * max(len(a), 1))()
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, unknowns={a}, knowns={b}", h, (fmi2VR * max(len(a), 1))(*a), len(a),
                       (fmi2VR * max(len(b), 1))(*b), len(b), seed, out)  # fmt: skip
        self.after_call(f, st, slot, n0)

    def _derivs(self, f):
        lab, h, slot = self.pick_instance()
        vrs, _ = self.pick_vrs("Real")
        n = len(vrs)
        orders = (C.c_int * max(n, 1))(*[self.rng.choice([0, 1, 2, -1]) for _ in vrs])
        vals = (C.c_double * max(n, 1))(*[self.real_value(None) for _ in vrs])
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, vr={vrs}", h, (fmi2VR * max(n, 1))(*vrs), n, orders, vals)
        self.after_call(f, st, slot, n0)

    def c_SetRealInputDerivatives(self, f):
        self._derivs(f)

    def c_GetRealOutputDerivatives(self, f):
        self._derivs(f)

    def c_DoStep(self, f):
        lab, h, slot = self.pick_instance()
        step = self.step_size()
        base = slot.t if slot is not None else 0.0
        r = self.rng.random()
        if r < 0.85:
            t = base
        else:
            t = self.rng.choice([base + 1e-3, base - 1e-3, base + 1e-10, 0.0, math.nan, math.inf, -1.0])
        nsp = self.rng.choice([0, 1, 1, 1])
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, t={t!r}, h={step!r}, noSetFMUStatePriorToCurrentPoint={nsp}", h, t, step, nsp)
        if slot is not None and st in (OK, WARNING):
            slot.t = t + step
            slot.state = STEP
        self.after_call(f, st, slot, n0)

    def c_CancelStep(self, f):
        lab, h, slot = self.pick_instance()
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, lab, h)
        self.after_call(f, st, slot, n0)

    def _status(self, f, ct):
        lab, h, slot = self.pick_instance()
        kind = self.rng.choice([0, 1, 2, 3, 3, 3, -1, 4, 99])
        val = ct()
        null = self.rng.random() < 0.05
        n0 = len(slot.rec.records) if slot else 0
        st = self.call(f, f"{lab}, kind={kind}{', value=NULL' if null else ''}", h, kind, None if null else C.byref(val))
        self.after_call(f, st, slot, n0)

    def c_GetStatus(self, f):
        self._status(f, C.c_int)

    def c_GetRealStatus(self, f):
        self._status(f, C.c_double)

    def c_GetIntegerStatus(self, f):
        self._status(f, C.c_int)

    def c_GetBooleanStatus(self, f):
        self._status(f, C.c_int)

    def c_GetStringStatus(self, f):
        self._status(f, C.c_char_p)

    # --- the sequence ------------------------------------------------------------------------

    def initialize(self, slot: Slot) -> None:
        """Often a sequence starts from StepComplete, so that the step functions are reached."""
        m = self.m
        for f, args in (("fmi2SetupExperiment", (slot.h, 0, 0.0, m.start_time, 0, 0.0)),
                        ("fmi2EnterInitializationMode", (slot.h,)),
                        ("fmi2ExitInitializationMode", (slot.h,))):  # fmt: skip
            n0 = len(slot.rec.records)
            st = self.call(f, slot.label, *args)
            self.after_call(f, st, slot, n0)
            if st != OK:
                slot.state = None
                return
        slot.state = STEP
        slot.t = m.start_time

    def run(self) -> None:
        n_calls = self.rng.randint(20, 250)
        self.setup_foreign()
        for _ in range(self.rng.choice([1, 1, 2])):
            self.instantiate(valid=True)
        for s in self.slots:
            if self.rng.random() < 0.7:
                self.initialize(s)
        names = list(WEIGHTS)
        weights = [WEIGHTS[n] for n in names]
        while self.calls < n_calls:
            fname = self.rng.choices(names, weights)[0]
            self.do(fname)
        # The end of the sequence: free what is left, each live state and instance once.
        for ss in self.states:
            owner = next((s for s in self.slots if s.alive), None)
            if ss.alive and owner is not None:
                s = C.c_void_p(ss.value)
                self.call("fmi2FreeFMUstate", f"{owner.label}, &{ss.label}", owner.h, C.byref(s))
        for s in self.slots:
            if s.alive:
                self.call("fmi2FreeInstance", s.label, s.h)
                s.alive = False


def fnv1a(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for x in data:
        h = ((h ^ x) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


# --- one sequence in a forked child -----------------------------------------------------------

EXIT_DONE, EXIT_VIOLATION, EXIT_HARNESS = 0, 3, 4


def wild_default() -> bool:
    """FUZZ_WILD=0 leaves out pointers to unmapped, freed or forged memory (to look for other
    bugs while those still crash); the default passes them, as the layer's contract says."""
    return os.environ.get("FUZZ_WILD", "1") != "0"


def _child(world: World, seed: int, log_path: str, echo: bool, mem_limit: int | None) -> None:
    """Runs in the forked child; never returns."""
    code = EXIT_HARNESS
    fd = None
    try:
        signal.signal(signal.SIGALRM, signal.SIG_DFL)  # a hang ends as a SIGALRM death
        signal.alarm(SEQUENCE_TIMEOUT_S)
        if mem_limit:
            resource.setrlimit(resource.RLIMIT_AS, (mem_limit, mem_limit))
        fd = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        seq = Sequence(world, seed, fd, echo, wild_default())
        try:
            seq.run()
            code = EXIT_DONE
            os.write(fd, f"@@calls {seq.calls}\n".encode())
        except Violation as v:
            os.write(fd, f"\n@@violation {v}\n@@calls {seq.calls}\n".encode())
            code = EXIT_VIOLATION
    except BaseException:
        if fd is not None:
            os.write(fd, ("\n@@harness " + traceback.format_exc()).encode())
    finally:
        if echo:
            sys.stdout.flush()
        os._exit(code)


def run_one(world: World, seed: int, log_path: str, echo: bool = False, mem_limit: int | None = None) -> dict:
    """Forks, runs sequence `seed` in the child, and classifies how it ended."""
    sys.stdout.flush()
    pid = os.fork()
    if pid == 0:
        _child(world, seed, log_path, echo, mem_limit)
    _, status = os.waitpid(pid, 0)
    with open(log_path, "rb") as f:
        text = f.read().decode("utf-8", "replace")
    calls = 0
    for line in reversed(text.splitlines()):
        if line.startswith("@@calls "):
            calls = int(line.split()[1])
            break
    else:
        calls = sum(1 for line in text.splitlines() if line[:5].strip().isdigit())
    out = {"seed": seed, "calls": calls}
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        if sig == signal.SIGALRM:
            out.update(kind="hang", detail=f"no return within {SEQUENCE_TIMEOUT_S} s")
        else:
            out.update(kind="crash", detail=f"killed by signal {signal.Signals(sig).name}")
    else:
        code = os.WEXITSTATUS(status)
        if code == EXIT_VIOLATION:
            line = next((x for x in text.splitlines() if x.startswith("@@violation ")), "@@violation ?")
            out.update(kind="violation", detail=line[len("@@violation "):])
        elif code == EXIT_HARNESS:
            out.update(kind="harness", detail=text[text.find("@@harness"):][-2000:])
        elif code != EXIT_DONE:
            out.update(kind="crash", detail=f"the process exited with status {code} (an abort in the FMU?)")
    if "kind" in out:
        calls_text = [x for x in text.splitlines() if not x.startswith("@@")]
        out["tail"] = calls_text[-40:]
    return out


def _mem_limit() -> int | None:
    """The child's address-space limit: what the zygote maps plus 1.5 GB, so that an FMU
    that tries to allocate gigabytes fails fast instead of swapping a shared machine."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmSize:"):
                    return int(line.split()[1]) * 1024 + (3 << 29)
    except OSError:
        pass
    return None


def campaign(primary_dir: str, other_dirs: list[str], seconds: float, first_seed: int = 0,
             max_failures: int = MAX_FAILURES_PER_FMU) -> dict:  # fmt: skip
    """Sequences first_seed, first_seed + 1, ... until `seconds` have passed (each sequence
    is finished once started) or max_failures sequences failed."""
    world = World(primary_dir, other_dirs)
    mem = _mem_limit()
    fd, log_path = tempfile.mkstemp(prefix="fuzz-fmi-", suffix=".log", dir="/dev/shm" if os.path.isdir("/dev/shm") else None)
    os.close(fd)
    t0 = time.monotonic()
    seed, n, calls, failures = first_seed, 0, 0, []
    try:
        while time.monotonic() - t0 < seconds and len(failures) < max_failures:
            r = run_one(world, seed, log_path, mem_limit=mem)
            n += 1
            calls += r["calls"]
            if "kind" in r:
                failures.append(r)
            seed += 1
    finally:
        os.unlink(log_path)
    elapsed = time.monotonic() - t0
    return {"fmu": world.b.model.model_name, "sequences": n, "calls": calls, "seconds": elapsed,
            "failures": failures, "first_seed": first_seed}  # fmt: skip


# --- command line -----------------------------------------------------------------------------


def _extract(fmu_paths: list[Path], base: Path) -> dict[str, str]:
    import fmpy

    dirs = {}
    for p in fmu_paths:
        d = base / p.stem
        fmpy.extract(str(p), str(d))
        (d / "resources").mkdir(exist_ok=True)
        dirs[p.stem] = str(d)
    return dirs


def _serve() -> int:
    """The zygote when started by test_fuzz.py: a JSON request on stdin, a JSON report on
    stdout."""
    req = json.load(sys.stdin)
    rep = campaign(req["primary"], req["others"], req["seconds"], req.get("first_seed", 0))
    sys.stdout.write("@@REPORT " + json.dumps(rep) + "\n")
    return 0


def format_failure(fmu_path: str, f: dict) -> str:
    env = "" if wild_default() else "FUZZ_WILD=0 "
    lines = [f"{Path(fmu_path).stem} seed {f['seed']}: {f['kind']}: {f['detail']}",
             f"  replay: {env}python tests/python/fuzz_fmi.py --fmu {fmu_path} --replay {f['seed']}",
             "  last calls:"]  # fmt: skip
    lines += ["    " + x for x in f.get("tail", [])]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu-dir", default=os.environ.get("FMU_DIR", str(HERE.parent.parent / "target" / "fmu")),
                    help="folder of packaged .fmu files (default: $FMU_DIR or target/fmu)")
    ap.add_argument("--fmu", help="only this .fmu (the others in its folder are loaded as foreign FMUs)")
    ap.add_argument("--replay", type=int, metavar="SEED", help="replay one sequence and print its calls")
    ap.add_argument("--seconds", type=float, default=float(os.environ.get("FUZZ_SECONDS", "60")),
                    help="campaign budget over all FMUs (default: $FUZZ_SECONDS or 60)")
    ap.add_argument("--first-seed", type=int, default=int(os.environ.get("FUZZ_SEED", "0")))
    ap.add_argument("--serve", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.serve:
        return _serve()
    folder = Path(a.fmu).parent if a.fmu else Path(a.fmu_dir)
    paths = sorted(folder.glob("*.fmu"))
    if not paths:
        print(f"no .fmu in {folder}: run `cargo xtask dist` first", file=sys.stderr)
        return 2
    primaries = [Path(a.fmu)] if a.fmu else paths
    with tempfile.TemporaryDirectory(prefix="fuzz-fmi ") as tmp:
        dirs = _extract(paths, Path(tmp))
        if a.replay is not None:
            if len(primaries) != 1:
                print("--replay needs --fmu", file=sys.stderr)
                return 2
            p = primaries[0].stem
            world = World(dirs[p], [d for k, d in dirs.items() if k != p])
            r = run_one(world, a.replay, str(Path(tmp) / "replay.log"), echo=True, mem_limit=_mem_limit())
            print(f"\n{p} seed {a.replay}: {r.get('kind', 'clean')}: {r.get('detail', '')} ({r['calls']} calls)")
            return 1 if "kind" in r else 0
        worst = 0
        for p in primaries:
            rep = campaign(dirs[p.stem], [d for k, d in dirs.items() if k != p.stem], a.seconds / len(primaries),
                           a.first_seed)  # fmt: skip
            print(f"{rep['fmu']}: {rep['sequences']} sequences, {rep['calls']} calls in {rep['seconds']:.1f} s "
                  f"({rep['sequences'] / rep['seconds']:.1f} seq/s, {rep['calls'] / rep['seconds']:.0f} calls/s), "
                  f"{len(rep['failures'])} failed")  # fmt: skip
            for f in rep["failures"]:
                print(format_failure(str(p), f))
                worst = 1
        return worst


if __name__ == "__main__":
    sys.exit(main())
