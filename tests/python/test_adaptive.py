"""The adaptive gain rule (gain_rule = adaptive, presets/controller/adaptive.ssv) on the paper's
scenario: stable with and without sensor noise and under gusts, one configuration for all three,
with the figures docs/presets.md gives for it.

Six runs of 50 s at 1 ms through ssprun (a second or so each): adaptive.ssv and paper.ssv without
noise, with the plant's sensor noise and with its gusts (scripts/paper_scenario.py, CONDITIONS),
and two more that record the betas the adaptive rule chose.
"""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))

import cosim  # noqa: E402
import paper_scenario  # noqa: E402
import ssprun_master  # noqa: E402
import tune  # noqa: E402

TABLE2 = np.array([0.0024, 0.0010, 0.0015])
PRESETS = ROOT / "presets" / "controller"
CONDITIONS = dict(paper_scenario.CONDITIONS)


@pytest.fixture(scope="module")
def figures() -> dict[tuple[str, str], np.ndarray]:
    out = {}
    for preset in ("adaptive", "paper"):
        controller = tune.read_ssv(PRESETS / f"{preset}.ssv")
        for condition, plant in paper_scenario.CONDITIONS:
            r = ssprun_master.run_closed_loop(controller=controller, plant=plant, tracking_only=True)
            assert r.diverged_at is None, (preset, condition, r.meta["stop_reason"])
            out[(preset, condition)] = r.rms_deg()
            print(f"{preset:9s} {condition:9s} {out[(preset, condition)]}")
    return out


def test_the_preset_is_valid_ssv_and_selects_the_adaptive_rule():
    from fmpy.ssp.ssd import read_ssv

    path = PRESETS / "adaptive.ssv"
    values = tune.read_ssv(path)
    standard = read_ssv(str(path), validate=True)
    assert {p.name: type(values[p.name])(p.value) for p in standard.parameters} == values
    assert values["gain_rule"] == 4  # the Enumeration's fourth item, adaptive


def test_without_noise_it_stays_within_a_tenth_of_table_2(figures):
    # Measured: 1.31e-4 / 1.17e-5 / 3.78e-5 deg (Table 2 / 10: 2.4e-4 / 1e-4 / 1.5e-4).
    rms = figures[("adaptive", "no noise")]
    assert np.all(rms <= TABLE2 / 10), rms


def test_under_noise_it_is_below_0_012_deg_and_7_times_below_table_1(figures):
    # Measured: 0.0088 / 0.0043 / 0.0065 deg; Table 1 0.063 / 0.060 / 0.103 (7.2 / 14 / 16 times).
    rms, table1 = figures[("adaptive", "noise")], figures[("paper", "noise")]
    assert np.all(rms <= 0.012), rms
    assert np.all(table1 / rms >= 6.5), table1 / rms


def test_under_gusts_it_is_18_times_below_table_1(figures):
    # Measured: 0.0259 / 0.0249 / 0.0222 deg; Table 1 0.618 / 0.511 / 0.472 (24 / 21 / 21 times).
    rms, table1 = figures[("adaptive", "gusts")], figures[("paper", "gusts")]
    assert np.all(table1 / rms >= 18), table1 / rms


def top_betas(plant: dict, csv) -> np.ndarray:
    """HOSMDO2's top beta in use per axis over 40-50 s of the adaptive preset (rows: time)."""
    names = [f"controller.{a}.hosmdo2.beta2_used" for a in ("roll", "pitch", "yaw")]
    cmd = [str(ssprun_master.binary()), "run", str(ssprun_master.SSP), "--quiet",
           "--ssv", f"controller={PRESETS / 'adaptive.ssv'}", "--output", str(csv), "--signals", ",".join(names)]
    for name, value in {**cosim.PAPER_DISTURBANCE, **plant}.items():
        cmd += ["--set", f"plant.{name}={ssprun_master._text(value)}"]
    subprocess.run(cmd, check=True)
    data = ssprun_master.read_csv(csv)
    return data[data[:, 0] >= 40.0, 1:]


def test_the_rule_raises_hosmdo2_under_gusts_and_keeps_it_at_its_floor_under_noise(tmp_path):
    # Table 1's HOSMDO2 shape: top beta 0.1 L, so the floor L = 0.1 is 0.01 and L_max = 400 is 40.
    # Measured over 40-50 s: noise 0.01 throughout; gusts between 2.8 and 7.2 (L around 50).
    noisy = top_betas(CONDITIONS["noise"], tmp_path / "noise.csv")
    gusty = top_betas(CONDITIONS["gusts"], tmp_path / "gusts.csv")
    assert np.all(noisy >= 0.01 - 1e-12) and np.all(noisy <= 0.011), (noisy.min(), noisy.max())
    assert np.all(gusty >= 1.0) and np.all(gusty <= 40.0), (gusty.min(axis=0), gusty.max(axis=0))


def test_the_rule_by_name_on_the_command_line_is_the_preset(tmp_path):
    # --set controller.gain_rule=adaptive over the preset's Reals gives the same run bit for bit.
    signals = "plant.phi_true,plant.theta_true,plant.psi_true"
    reals = {n: v for n, v in tune.read_ssv(PRESETS / "adaptive.ssv").items() if n != "gain_rule"}
    runs = []
    for how in ("preset", "by name"):
        csv = tmp_path / f"{how.replace(' ', '_')}.csv"
        cmd = [str(ssprun_master.binary()), "run", str(ssprun_master.SSP), "--quiet", "--stop", "5",
               "--output", str(csv), "--signals", signals]
        if how == "preset":
            cmd += ["--ssv", f"controller={PRESETS / 'adaptive.ssv'}"]
        else:
            cmd += [a for n, v in reals.items() for a in ("--set", f"controller.{n}={ssprun_master._text(v)}")]
            cmd += ["--set", "controller.gain_rule=adaptive"]
        subprocess.run(cmd, check=True)
        runs.append(csv.read_bytes())
    assert runs[0] == runs[1]
