"""The controller presets reach the figures docs/presets.md and the README claim for them.

Nine runs of the paper's scenario (50 s at 1 ms) through ssprun, a second or so each: every
preset without noise, with the plant's sensor noise, and with its gusts, as the main job's
preset table runs them (scripts/paper_scenario.py, CONDITIONS).
"""
from __future__ import annotations

import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))

import paper_scenario  # noqa: E402
import ssprun_master  # noqa: E402
import tune  # noqa: E402

TABLE2 = np.array([0.0024, 0.0010, 0.0015])
PRESETS = ("paper", "noise", "gusts")


@pytest.fixture(scope="module")
def figures() -> dict[tuple[str, str], np.ndarray]:
    out = {}
    for preset in PRESETS:
        controller = tune.read_ssv(ROOT / "presets" / "controller" / f"{preset}.ssv")
        for condition, plant in paper_scenario.CONDITIONS:
            r = ssprun_master.run_closed_loop(controller=controller, plant=plant, tracking_only=True)
            assert r.diverged_at is None, (preset, condition, r.meta["stop_reason"])
            out[(preset, condition)] = r.rms_deg()
    return out


@pytest.mark.parametrize("preset", PRESETS)
def test_every_preset_stays_within_a_tenth_of_table_2_without_noise(figures, preset):
    assert np.all(figures[(preset, "no noise")] <= TABLE2 / 10), figures[(preset, "no noise")]


def test_the_paper_preset_is_the_controllers_default(figures):
    default = ssprun_master.run_closed_loop(tracking_only=True).rms_deg()
    assert np.array_equal(figures[("paper", "no noise")], default)


def test_the_noise_preset_is_at_most_0_008_deg_under_noise_and_8_times_below_table_1(figures):
    noisy, table1 = figures[("noise", "noise")], figures[("paper", "noise")]
    assert np.all(noisy <= 0.008), noisy
    assert np.all(table1 / noisy >= 8), table1 / noisy


def test_the_gust_preset_follows_gusts_20_times_better_than_table_1(figures):
    gusty, table1 = figures[("gusts", "gusts")], figures[("paper", "gusts")]
    assert np.all(table1 / gusty >= 19.5), table1 / gusty


def test_each_preset_is_best_in_its_own_condition(figures):
    for preset, condition in (("noise", "noise"), ("gusts", "gusts")):
        for other in PRESETS:
            if other != preset:
                assert np.all(figures[(preset, condition)] < figures[(other, condition)]), (preset, other)
