"""The C library computes, bit for bit, what the controller FMU computes.

The paper's 50 s closed loop runs through the packaged FMUs (``cosim.py``, Gauss-Seidel: at
t_k the controller's inputs are set, u(t_k) and the estimates are read, then every FMU
steps). The same inputs, sample by sample, then go through ``hosmdo_step`` of
``libhosmdo_capi.so`` via ctypes, and every command and estimate must have the same bits, in
every discretization (and with the virtual sensor, the reduced law and the adaptive gain rule of
presets/controller/adaptive.ssv).

Needs ``cargo xtask dist`` (the FMUs in target/fmu, the library in target/release).
"""

from __future__ import annotations

import ctypes
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import cosim  # noqa: E402

LIB_PATH = ROOT / "target" / "release" / "libhosmdo_capi.so"
STEP = 1e-3
STOP = 50.0

# hosmdo_capi.h, mirrored: 49 doubles (per axis k1, k2, k3 and the 10 betas, then the rest), then
# delay_capacity, mode, torque_source, discretization, then hosmdo_adaptive_t: time_constant,
# target, rate, bounds[3] and maxima[3] (HOSMDO1, 2, 3 each), enabled, reserved.
class Adaptive(ctypes.Structure):
    _fields_ = [("time_constant", ctypes.c_double), ("target", ctypes.c_double), ("rate", ctypes.c_double),
                ("bounds", ctypes.c_double * 9), ("maxima", ctypes.c_double * 9),
                ("enabled", ctypes.c_uint32), ("reserved", ctypes.c_uint32)]


class Params(ctypes.Structure):
    _fields_ = [("doubles", ctypes.c_double * 49), ("delay_capacity", ctypes.c_uint32),
                ("mode", ctypes.c_int32), ("torque_source", ctypes.c_int32),
                ("discretization", ctypes.c_int32), ("adaptive", Adaptive)]


AXES = ("roll", "pitch", "yaw")
BETAS = [f"hosmdo1.beta{i}" for i in range(4)] + [f"hosmdo{o}.beta{i}" for o in (2, 3) for i in range(3)]


def adaptive_preset() -> dict:
    import xml.etree.ElementTree as ET

    ns = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
    out = {}
    for p in ET.parse(ROOT / "presets" / "controller" / "adaptive.ssv").getroot().iter(f"{ns}Parameter"):
        for kind, cast in (("Real", float), ("Integer", int)):
            v = p.find(f"{ns}{kind}")
            if v is not None:
                out[p.get("name")] = cast(v.get("value"))
    return out


N_INPUTS = 21  # attitude 3, body_rates 3, torque 3, reference 3 x (angle, d1, d2, d3)
N_OUTPUTS = 34  # u 3, torque 3, axes 3 x 9, time

# The controller's FMU parameters (Enumeration items count from 1, the C constants from 0)
# and the run's length: the whole scenario in every discretization; the virtual sensor and the
# reduced law over its first 10 s (the CI budget), past the 40 ms delay many times over.
CONFIGS = {
    "implicit": ({"discretization": 1}, STOP),
    "taylor": ({"discretization": 2}, STOP),
    "euler": ({"discretization": 3}, STOP),
    "virtual_sensor": ({"torque_source": 2}, 10.0),
    "reduced_euler": ({"mode": 2, "discretization": 3}, 10.0),
    "adaptive": (adaptive_preset(), STOP),
}


@pytest.fixture(scope="module")
def lib():
    if not LIB_PATH.exists():
        pytest.fail(f"{LIB_PATH} is missing: run `cargo xtask dist` first")
    lib = ctypes.CDLL(str(LIB_PATH))
    # The mirror must be the header's size: hosmdo_params_default writes all of it.
    assert ctypes.sizeof(Params) == 49 * 8 + 4 * 4 + 21 * 8 + 2 * 4
    lib.hosmdo_params_default.argtypes = [ctypes.POINTER(Params)]
    lib.hosmdo_init.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.POINTER(Params),
                                ctypes.c_void_p, ctypes.c_size_t]
    lib.hosmdo_step.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_double, ctypes.c_void_p]
    lib.hosmdo_delay_buffer_size.argtypes = [ctypes.POINTER(Params), ctypes.POINTER(ctypes.c_size_t)]
    lib.hosmdo_state_size.restype = ctypes.c_size_t
    return lib


def run_c(lib, fmu_params: dict, inputs: np.ndarray) -> np.ndarray:
    """Steps the C library through `inputs` (rows of N_INPUTS doubles); the outputs per row."""
    p = Params()
    assert lib.hosmdo_params_default(ctypes.byref(p)) == 0
    p.mode = fmu_params.get("mode", 1) - 1
    p.torque_source = fmu_params.get("torque_source", 1) - 1
    p.discretization = fmu_params.get("discretization", 1) - 1
    if fmu_params.get("gain_rule") == 4:  # adaptive: the FMU's parameters in the C struct
        for a, axis in enumerate(AXES):
            names = [f"{axis}.k{i}" for i in (1, 2, 3)] + [f"{axis}.{b}" for b in BETAS]
            for i, name in enumerate(names):
                p.doubles[13 * a + i] = fmu_params[name]
            for o in range(3):
                p.adaptive.bounds[3 * a + o] = fmu_params[f"{axis}.hosmdo{o + 1}.L"]
                p.adaptive.maxima[3 * a + o] = fmu_params[f"{axis}.hosmdo{o + 1}.L_max"]
        p.adaptive.time_constant = fmu_params["adaptive.time_constant"]
        p.adaptive.target = fmu_params["adaptive.target"]
        p.adaptive.rate = fmu_params["adaptive.rate"]
        p.adaptive.enabled = 1
    size = ctypes.c_size_t()
    assert lib.hosmdo_delay_buffer_size(ctypes.byref(p), ctypes.byref(size)) == 0
    delay = (ctypes.c_double * max(1, size.value // 8))()
    state = (ctypes.c_double * (lib.hosmdo_state_size() // 8))()
    status = lib.hosmdo_init(state, ctypes.sizeof(state), ctypes.byref(p), delay, size.value)
    assert status == 0, status
    inputs = np.ascontiguousarray(inputs, dtype=np.float64)
    out = np.zeros((len(inputs), N_OUTPUTS))
    in_base, out_base = inputs.ctypes.data, out.ctypes.data
    in_row, out_row = N_INPUTS * 8, N_OUTPUTS * 8
    step = lib.hosmdo_step
    for k in range(len(inputs)):
        status = step(state, in_base + k * in_row, STEP, out_base + k * out_row)
        if status != 0:
            raise AssertionError(f"hosmdo_step failed at k = {k}: status {status}")
    return out


def bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize("config", list(CONFIGS))
def test_c_library_matches_the_fmu_bit_for_bit(lib, config):
    params, stop = CONFIGS[config]
    r = cosim.run_closed_loop(step=STEP, stop=stop, controller=params)
    assert r.diverged_at is None, r.meta["stop_reason"]
    n = len(r.time)
    assert n == int(round(stop / STEP)) + 1
    # The controller's inputs at each t_k, in hosmdo_inputs_t's layout.
    ref = r.ref.reshape(n, 4, 3).transpose(0, 2, 1).reshape(n, 12)  # derivative-major -> axis-major
    inputs = np.hstack([r.measured, ref])
    out = run_c(lib, params, inputs)
    assert np.array_equal(bits(out[:, 33]), bits(np.arange(n) * 1_000_000 / 1e9)), "sample times"
    u_c = out[:, 0:3]
    est_c = out[:, 6:33].reshape(n, 3, 9)  # [k, axis, quantity]
    est_fmu = r.estimates.reshape(n, 9, 3).transpose(0, 2, 1)  # cosim: quantity-major
    for name, c, f in (("u", u_c, r.command), ("estimates and errors", est_c, est_fmu)):
        differ = np.argwhere(bits(c) != bits(f))
        assert len(differ) == 0, (
            f"{config}: {name} differ from the FMU's at {len(differ)} places, first at row "
            f"{differ[0][0]} (t = {r.time[differ[0][0]]:g} s): C {c[tuple(differ[0])]!r}, "
            f"FMU {f[tuple(differ[0])]!r}")
    # Not a vacuous comparison: the run does something.
    assert np.max(np.abs(u_c)) > 0.01 and np.max(np.abs(est_c[:, :, 3])) > 0.01
