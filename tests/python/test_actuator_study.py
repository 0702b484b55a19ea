"""Fast checks of scripts/actuator_study.py: the stability bounds of the reduced loop, the run verdict on
synthetic errors, and two short closed-loop runs of the reduced controller (Eq. 41) through the FMUs."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import actuator_study as st  # noqa: E402


# ------------------------------------------------------------------ bounds
def test_routh_bound_of_eq_44():
    assert st.routh_bound(2.0, 8.0) == pytest.approx(0.625, abs=1e-15)


def test_phase_margin_bound_without_delay_is_routh():
    assert abs(st.delay_aware_bound(2.0, 8.0, 0.0) - 0.625) < 1e-6
    # And for other gains: 1/k1 + 1/k2.
    assert abs(st.delay_aware_bound(3.0, 5.0, 0.0) - (1 / 3 + 1 / 5)) < 1e-6


def test_phase_margin_bound_with_the_paper_delay():
    b = st.delay_aware_bound(2.0, 8.0, 0.04)
    assert 0.3 < b < 0.4
    assert st.phase_margin_deg(b, 2.0, 8.0, 0.04) == pytest.approx(0.0, abs=1e-6)
    assert st.phase_margin_deg(0.3, 2.0, 8.0, 0.04) > 0 > st.phase_margin_deg(0.4, 2.0, 8.0, 0.04)


def test_gain_crossover_and_unwrapped_phase():
    for ta, td in ((0.1, 0.04), (0.5, 0.0), (0.02, 0.3)):
        wc = st.gain_crossover(ta, 2.0, 8.0, td)
        assert abs(st.loop_gain(wc, ta, 2.0, 8.0, td)) == pytest.approx(1.0, rel=1e-9)
    # Beyond one turn of delay phase the phase keeps going down (no wrap back to (-180, 180]).
    w, td = 200.0, 0.04  # w t_d = 8 rad
    expected = math.degrees(math.atan2(10 * w, 16) - math.atan(0.1 * w) - math.pi - w * td)
    assert st.phase_deg(w, 0.1, 2.0, 8.0, td) == pytest.approx(expected, abs=1e-9)
    assert expected < -540


# ------------------------------------------------------------------ verdict on synthetic errors
def synthetic(err_fn, stop=50.0, diverged_at=None, h=1e-2):
    t = np.arange(0.0, stop + h / 2, h)
    e = np.column_stack([err_fn(t)] * 3)
    return st.Run("reduced (Eq. 41)", 0.3, stop, t, e, diverged_at, 0.0)


def test_verdict_growing_oscillation_is_unstable():
    v = st.verdict(synthetic(lambda t: 0.5 * np.exp(0.05 * t) * np.sin(5 * t)))
    assert not v.stable and "growing" in v.reason


def test_verdict_decaying_or_periodic_is_stable():
    assert st.verdict(synthetic(lambda t: 5 * np.exp(-0.05 * t) * np.sin(5 * t))).stable
    assert st.verdict(synthetic(lambda t: 3 * np.sin(2 * np.pi * t / 10))).stable


def test_verdict_floor_ignores_growth_of_tiny_errors():
    assert st.verdict(synthetic(lambda t: 1e-4 * np.exp(0.1 * t) * np.sin(5 * t))).stable


def test_verdict_stopped_run_is_unstable():
    r = synthetic(lambda t: np.where(t < 7.0, 10 * t, 95.0), stop=50.0)
    r = st.Run(r.controller, r.T_a, r.stop, r.time[:701], r.err[:701], 7.0, 0.0)
    v = st.verdict(r)
    assert not v.stable and "> 90 deg" in v.reason


def test_growth_windows_match_the_reference_periods():
    rp, _, yaw = st.growth_windows(50.0)
    assert rp == ((20.0, 30.0), (40.0, 50.0))
    assert yaw == ((34.0, 42.0), (42.0, 50.0))
    assert st.rms_window(50.0) == (40.0, 50.0)


# ------------------------------------------------------------------ short closed-loop runs
@pytest.fixture(scope="module")
def fmus_present():
    missing = [n for n in ("AttitudeReference", "HosmdoAttitudeController", "QuadrotorAttitudePlant")
               if not (st.cosim.FMU_DIR / f"{n}.fmu").exists()]
    if missing:
        pytest.fail(f"{missing} not in {st.cosim.FMU_DIR}: run `cargo xtask dist` in {ROOT} first", pytrace=False)


@pytest.mark.parametrize("T_a, stable", [(0.7, False), (0.1, True)])
def test_reduced_controller_verdict_in_closed_loop(fmus_present, T_a, stable):
    # 15 s: the growth windows are 5-10 s -> 10-15 s; at T_a = 0.7 s the reduced loop hits 90 deg near 6 s.
    run = st.simulate(st.REDUCED, T_a, 1e-3, 15.0)
    v = st.verdict(run)
    assert v.stable is stable, str(v)
    if not stable:
        assert run.diverged_at is not None and run.diverged_at < 15.0
