"""What the study's SSP holds: each component's variables, read from the FMUs' model descriptions.

A study is checked against it before any case runs, so that a misspelt parameter is one clear
error, not ten thousand rows that all failed the same way.
"""
from __future__ import annotations

import io
import pathlib
import xml.etree.ElementTree as ET
import zipfile

from .spec import RUN_OPTIONS, Metrics, StudyError, Study


def variables(ssp: pathlib.Path) -> dict[str, dict[str, str]]:
    """component -> {variable name: causality} for every component of the SSP's system."""
    try:
        archive = zipfile.ZipFile(ssp)
    except (OSError, zipfile.BadZipFile) as e:
        raise StudyError(f"{ssp}: not a readable SSP archive ({e}); build it with `cargo xtask dist`") from None
    with archive:
        ssd = ET.fromstring(archive.read("SystemStructure.ssd"))
        out = {}
        for comp in ssd.iter():
            if comp.tag.rpartition("}")[2] != "Component":
                continue
            source = comp.get("source", "")
            with zipfile.ZipFile(io.BytesIO(archive.read(source))) as fmu:
                md = ET.fromstring(fmu.read("modelDescription.xml"))
            out[comp.get("name")] = {v.get("name"): v.get("causality", "local") for v in md.iter("ScalarVariable")}
        return out


def check(study: Study) -> tuple[Study, list[str]]:
    """The study with its metrics' signals resolved against the SSP, and notes on what changed.

    A tracked `*_true` signal the plant does not give falls back to the measured one (truth
    outputs are optional for a plant); every other unknown name is an error."""
    found = variables(study.ssp)
    notes: list[str] = []

    def exists(name: str) -> bool:
        component, _, variable = name.partition(".")
        return variable in found.get(component, {})

    def need(name: str, where: str) -> None:
        if not exists(name):
            component = name.partition(".")[0]
            known = ", ".join(sorted(found)) if component not in found else f"no variable {name.partition('.')[2]!r} in {component}"
            raise StudyError(f"{study.path.name}: {where}: {name} is not in the SSP ({known})")

    for p in study.parameters:
        for target, _ in p.targets:
            if target not in RUN_OPTIONS:
                need(target, f"parameters.{p.name}")
    for target in study.fixed:
        need(target, "study.set")
    for target in study.seed_targets:
        need(target, "sampling.seed_to")

    def resolve(name: str) -> str:
        if not exists(name) and name.endswith("_true") and exists(name.removesuffix("_true")):
            notes.append(f"{name} is not in the SSP: {name.removesuffix('_true')} (measured) is used instead")
            return name.removesuffix("_true")
        return name

    m = study.metrics
    tracking = {ch: (resolve(s), r) for ch, (s, r) in m.tracking.items()}
    limit_signals = tuple(resolve(s) for s in m.limit_signals)
    observers = {}
    for name, (estimate, truth) in m.observers.items():
        if exists(estimate) and exists(truth):
            observers[name] = (estimate, truth)
        else:
            lacking = estimate if not exists(estimate) else truth
            notes.append(f"{lacking} is not in the SSP: the column rms_{name} stays NaN")
    absent = tuple(k for k in m.observers if k not in observers)
    resolved = Metrics(m.window, tracking, limit_signals, m.limit_bound, m.commands, m.saturation,
                       observers, m.growth, absent)
    for group, names in (("metrics.tracking", [s for pair in tracking.values() for s in pair]),
                         ("metrics.limit", limit_signals), ("metrics.commands", m.commands)):
        for n in names:
            need(n, group)
    study.metrics = resolved
    return study, notes
