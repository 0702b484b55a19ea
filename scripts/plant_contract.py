"""The plant contract as data, and its static check against a model description.

docs/plant-contract.md is the same contract in words; the section names below are that page's
headings, so every finding can say where the requirement is written. This module uses the
standard library only: scripts/swap_plant.py must run with a bare `python3`.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass
from pathlib import Path

DOC = "docs/plant-contract.md"
XYZ = ("x", "y", "z")
ANGLES = ("phi", "theta", "psi")


@dataclass(frozen=True)
class Requirement:
    """One variable of the contract."""

    name: str
    causality: str
    unit: str
    section: str
    required: bool
    #: Outputs only: the inputs it may depend on directly; () means none ("dependencies=''"),
    #: None any (a truth output may depend on whatever inputs the plant has, extra ones too).
    may_depend_on: tuple[str, ...] | None = None
    type: str = "Real"


INPUTS = "Inputs"
MEASURED = "Measured outputs"
TRUTH = "Truth outputs (optional)"
PARAMETERS = "Parameters the tools read (optional)"
ENVIRONMENT = "Sensor noise and gusts (optional)"


REQUIREMENTS: tuple[Requirement, ...] = (
    *(Requirement(f"u_{x}", "input", "N.m", INPUTS, True) for x in XYZ),
    *(Requirement(f"d_tau_{x}", "input", "N.m", INPUTS, True) for x in XYZ),
    *(Requirement(a, "output", "rad", MEASURED, True, ()) for a in ANGLES),
    *(Requirement(f"omega_{x}", "output", "rad/s", MEASURED, True, ()) for x in XYZ),
    *(Requirement(f"tau_{x}", "output", "N.m", MEASURED, True, ()) for x in XYZ),
    *(Requirement(f"{a}_true", "output", "rad", TRUTH, False, ()) for a in ANGLES),
    *(Requirement(f"f1_{x}", "output", "rad/s", TRUTH, False) for x in XYZ),
    *(Requirement(f"f1_d1_{x}", "output", "rad/s2", TRUTH, False) for x in XYZ),
    *(Requirement(f"f1_d2_{x}", "output", "rad/s3", TRUTH, False) for x in XYZ),
    *(Requirement(f"f2_{x}", "output", "N.m", TRUTH, False) for x in XYZ),
    *(Requirement(f"f2_d1_{x}", "output", "N.m/s", TRUTH, False) for x in XYZ),
    *(Requirement(f"f3_{x}", "output", "N.m", TRUTH, False) for x in XYZ),
    *(Requirement(f"J_{x}", "parameter", "kg.m2", PARAMETERS, False) for x in XYZ),
    Requirement("T_a", "parameter", "s", PARAMETERS, False),
    Requirement("t_d", "parameter", "s", PARAMETERS, False),
    *(Requirement(f"{a}_0", "parameter", "rad", PARAMETERS, False) for a in ANGLES),
    *(Requirement(f"omega_{x}_0", "parameter", "rad/s", PARAMETERS, False) for x in XYZ),
    Requirement("noise.angle_std", "parameter", "rad", ENVIRONMENT, False),
    Requirement("noise.rate_std", "parameter", "rad/s", ENVIRONMENT, False),
    Requirement("noise.torque_std", "parameter", "N.m", ENVIRONMENT, False),
    Requirement("noise.seed", "parameter", "", ENVIRONMENT, False, type="Integer"),
    *(Requirement(f"gust.rms_{x}", "parameter", "N.m", ENVIRONMENT, False) for x in XYZ),
    Requirement("gust.f_min", "parameter", "Hz", ENVIRONMENT, False),
    Requirement("gust.f_max", "parameter", "Hz", ENVIRONMENT, False),
    Requirement("gust.components", "parameter", "", ENVIRONMENT, False, type="Integer"),
    Requirement("gust.seed", "parameter", "", ENVIRONMENT, False, type="Integer"),
)
BY_NAME = {r.name: r for r in REQUIREMENTS}
REQUIRED_INPUTS = [r.name for r in REQUIREMENTS if r.required and r.causality == "input"]
MEASURED_OUTPUTS = [r.name for r in REQUIREMENTS if r.section == MEASURED]


def where(section: str) -> str:
    return f'{DOC}, "{section}"'


@dataclass
class Variable:
    name: str
    index: int  # 1-based, as ModelStructure counts
    value_reference: int
    causality: str
    variability: str
    initial: str | None
    type: str
    unit: str | None
    start: str | None


@dataclass
class ModelDescription:
    """What the contract looks at in a modelDescription.xml."""

    model_name: str
    guid: str
    generation_tool: str
    model_identifier: str | None
    variables: dict[str, Variable]
    #: Output name -> the names it depends on directly; None when the attribute is absent
    #: (which FMI 2.0 reads as "depends on every input").
    output_dependencies: dict[str, list[str] | None]
    listed_outputs: list[str]
    capabilities: dict[str, bool]
    units: set[str]

    @classmethod
    def parse(cls, xml: bytes | str) -> "ModelDescription":
        root = ET.fromstring(xml)
        cs = root.find("CoSimulation")
        variables: dict[str, Variable] = {}
        by_index: list[str] = []
        for i, sv in enumerate(root.iter("ScalarVariable"), start=1):
            typed = next(iter(sv), None)
            kind = typed.tag if typed is not None else "?"
            v = Variable(
                name=sv.get("name", ""),
                index=i,
                value_reference=int(sv.get("valueReference", "-1")),
                causality=sv.get("causality", "local"),
                variability=sv.get("variability", "continuous" if kind == "Real" else "discrete"),
                initial=sv.get("initial"),
                type=kind,
                unit=typed.get("unit") if typed is not None else None,
                start=typed.get("start") if typed is not None else None,
            )
            variables[v.name] = v
            by_index.append(v.name)
        deps: dict[str, list[str] | None] = {}
        listed: list[str] = []
        outputs = root.find("ModelStructure/Outputs")
        for unknown in outputs.iter("Unknown") if outputs is not None else ():
            name = by_index[int(unknown.get("index")) - 1]
            listed.append(name)
            raw = unknown.get("dependencies")
            deps[name] = None if raw is None else [by_index[int(j) - 1] for j in raw.split()]
        caps = {k: v == "true" for k, v in (cs.attrib.items() if cs is not None else ())}
        units = {u.get("name") for u in root.iter("Unit")}
        return cls(
            model_name=root.get("modelName", "?"),
            guid=root.get("guid", ""),
            generation_tool=root.get("generationTool", ""),
            model_identifier=cs.get("modelIdentifier") if cs is not None else None,
            variables=variables,
            output_dependencies=deps,
            listed_outputs=listed,
            capabilities=caps,
            units=units,
        )

    @classmethod
    def of_fmu(cls, fmu: Path) -> "ModelDescription":
        with zipfile.ZipFile(fmu) as z:
            return cls.parse(z.read("modelDescription.xml"))


@dataclass
class Finding:
    """One checked requirement: ``ok`` or the reason it fails, and where it is written."""

    requirement: str
    ok: bool
    reason: str
    section: str

    def line(self) -> str:
        mark = "PASS" if self.ok else "FAIL"
        text = f"{mark}  {self.requirement}"
        return text if self.ok else f"{text}: {self.reason} ({where(self.section)})"


def check_model_description(md: ModelDescription) -> list[Finding]:
    """Every static requirement: presence, causality, variability, type, unit, dependencies,
    start values. One finding per requirement, passed or failed."""
    found: list[Finding] = []

    def add(req: str, problems: list[str], section: str) -> None:
        found.append(Finding(req, not problems, "; ".join(problems), section))

    add("co-simulation FMU", [] if md.model_identifier else ["the model description declares no CoSimulation"],
        INPUTS)
    for r in REQUIREMENTS:
        v = md.variables.get(r.name)
        label = f"{r.causality} {r.name} [{r.unit}]" if r.unit else f"{r.causality} {r.name} ({r.type})"
        if v is None:
            add(label, ["missing"] if r.required else [], r.section)
            if not r.required:
                found[-1].reason = "absent (optional)"
            continue
        problems = []
        if v.causality != r.causality:
            problems.append(f"causality is {v.causality!r}, not {r.causality!r}")
        if v.type != r.type:
            problems.append(f"type is {v.type}, not {r.type}")
        if (v.unit or "") != r.unit:
            problems.append(f"unit is {v.unit!r}, not {r.unit!r}")
        elif r.unit and r.unit not in md.units:
            problems.append(f"unit {r.unit!r} is not declared in UnitDefinitions")
        if r.causality in ("input", "output") and v.variability != "continuous":
            problems.append(f"variability is {v.variability!r}, not 'continuous'")
        if r.causality == "parameter" and v.variability not in ("fixed", "tunable"):
            problems.append(f"variability is {v.variability!r}, not 'fixed' or 'tunable'")
        if r.causality == "input":
            if v.start is None:
                problems.append("declares no start value")
            elif float(v.start) != 0.0:
                problems.append(f"start is {v.start}, not 0 (a start value must change nothing)")
        if r.section == ENVIRONMENT and r.name.split(".")[1].startswith(("rms", "angle", "rate", "torque")):
            if v.start is None or float(v.start) != 0.0:
                problems.append(f"start is {v.start}, not 0: noise and gusts are off by default")
        if r.causality == "output" and r.name not in md.output_dependencies:
            problems.append("not listed in ModelStructure/Outputs")
        elif r.causality == "output" and r.may_depend_on is not None:
            deps = md.output_dependencies[r.name]
            if deps is None:
                problems.append("no dependencies attribute, which FMI reads as a feedthrough from every input")
            elif any(d not in r.may_depend_on for d in deps):
                extra = [d for d in deps if d not in r.may_depend_on]
                problems.append(f"declares a direct dependency on {', '.join(extra)}"
                                + (" (a measured output must not feed through)" if r.section == MEASURED else ""))
        add(label, problems, r.section)
    # Extra inputs are allowed when their start values change nothing, which only the dynamic
    # checks can tell; they must at least have a start value.
    extra_inputs = [v for v in md.variables.values() if v.causality == "input" and v.name not in BY_NAME]
    missing_start = [v.name for v in extra_inputs if v.start is None]
    add("extra inputs have start values", [f"{', '.join(missing_start)} declare no start value"] if missing_start else [],
        "What a plant may add")
    return found


def missing_required(md: ModelDescription) -> list[str]:
    return [r.name for r in REQUIREMENTS if r.required and r.name not in md.variables]


def missing_message(md: ModelDescription, fmu: Path | str, names: list[str]) -> str | None:
    """The error for the ``names`` that ``md`` lacks: the FMU, each variable, the contract section."""
    missing = [n for n in names if n not in md.variables]
    if not missing:
        return None
    sections = sorted({BY_NAME[n].section for n in missing if n in BY_NAME})
    return (f"{fmu} ({md.model_name}) lacks {', '.join(missing)}, which the plant contract requires "
            f"({'; '.join(where(s) for s in sections) or DOC})")


def require(md: ModelDescription, fmu: Path | str, names: list[str]) -> None:
    """Stops with :func:`missing_message` when ``md`` lacks any of ``names``."""
    message = missing_message(md, fmu, names)
    if message:
        raise SystemExit(message)
