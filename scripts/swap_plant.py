#!/usr/bin/env python3
"""Writes the closed-loop system file around any plant FMU: `scripts/swap-plant.sh`.

    python3 scripts/swap_plant.py PLANT.fmu OUT.ssp [--ssv FILE]... [--base SSP]

It starts from the system file `cargo xtask dist` writes (target/fmu/QuadrotorAttitudeLoop.ssp,
or --base), puts PLANT.fmu in the place of the `plant` component and rewrites the plant's
parameter set, so every master that reads the original reads the new one the same way
(docs/plant-contract.md, "Swapping the plant in"):

- the plant must have every required variable of the contract, and every connector of the
  `plant` component must exist in it with the same causality, type and unit;
- the plant's parameter set holds the scenario (the disturbance d_tau, which is the paper's
  Section 5, not a property of our plant) and what --ssv files bind, nothing else: the plant
  keeps its own defaults otherwise;
- a --ssv parameter named `<component>.<variable>` goes to that component (`reference`,
  `controller`, `plant`); an unprefixed one goes to the plant. A name the component lacks is an
  error that names both, before anything is written.

Standard library only: no Rust, no virtual environment.
"""
from __future__ import annotations

import argparse
import io
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from plant_contract import BY_NAME, DOC, REQUIREMENTS, ModelDescription, missing_message, where  # noqa: E402

ROOT = HERE.parent
BASE_SSP = ROOT / "target" / "fmu" / "QuadrotorAttitudeLoop.ssp"
NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
for prefix, uri in NS.items():
    ET.register_namespace(prefix, uri)
COMPONENTS = ("reference", "controller", "plant")
#: What the system file's plant set keeps whatever the plant: the scenario's disturbance.
SCENARIO_NAMES = ("d_tau_x", "d_tau_y", "d_tau_z")


class SwapError(Exception):
    pass


def q(tag: str) -> str:
    prefix, local = tag.split(":")
    return f"{{{NS[prefix]}}}{local}"


def read_ssv(xml: bytes, origin: str) -> list[tuple[str, str, str, str | None]]:
    """(name, type, value, unit) of every parameter of an SSV file."""
    root = ET.fromstring(xml)
    out = []
    for p in root.iter(q("ssv:Parameter")):
        value = next(iter(p), None)
        if value is None:
            raise SwapError(f"{origin}: parameter {p.get('name')!r} has no value")
        out.append((p.get("name"), value.tag.split("}")[1], value.get("value"), value.get("unit")))
    return out


def ssv_xml(name: str, base: bytes | None, params: list[tuple[str, str, str, str | None]]) -> bytes:
    """The parameter set ``name`` holding ``params``, keeping the unit definitions of ``base``
    (the set it replaces); a unit that no definition names is left off its value."""
    root = ET.fromstring(base) if base else ET.Element(q("ssv:ParameterSet"), {"version": "1.0", "name": name})
    root.set("generationTool", "scripts/swap_plant.py")
    for old in root.findall("ssv:Parameters", NS):
        root.remove(old)
    defined = {u.get("name") for u in root.iter(q("ssc:Unit"))}
    ps = ET.Element(q("ssv:Parameters"))
    root.insert(0, ps)
    for pname, ty, value, unit in params:
        p = ET.SubElement(ps, q("ssv:Parameter"), {"name": pname})
        attrs = {"value": value}
        if unit and unit in defined:
            attrs["unit"] = unit
        ET.SubElement(p, q(f"ssv:{ty}"), attrs)
    ET.indent(root)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root) + b"\n"


def check_binding(md: ModelDescription, component: str, pname: str, ty: str, origin: str) -> None:
    v = md.variables.get(pname)
    if v is None:
        raise SwapError(f"{origin} binds {component}.{pname}, but {md.model_name} has no variable {pname!r}")
    if v.causality not in ("parameter", "input"):
        raise SwapError(f"{origin} binds {component}.{pname}, but it is {v.causality!r} in {md.model_name}, "
                        "not a parameter or input")
    kind = {"Enumeration": "Integer"}.get(v.type, v.type)
    if kind != ty:
        raise SwapError(f"{origin} binds {component}.{pname} as {ty}, but it is {v.type} in {md.model_name}")


def swap(plant_fmu: Path, out: Path, ssv_files: list[Path], base: Path = BASE_SSP) -> list[str]:
    """Writes ``out``; returns the lines of its report."""
    if not plant_fmu.is_file():
        raise SwapError(f"{plant_fmu}: no such FMU")
    if not base.is_file():
        raise SwapError(f"{base}: no base system file (run `cargo xtask dist`, or pass --base)")
    plant = ModelDescription.of_fmu(plant_fmu)
    message = missing_message(plant, plant_fmu, [r.name for r in REQUIREMENTS if r.required])
    if message:
        raise SwapError(message)
    report = [f"plant: {plant_fmu} ({plant.model_name}, GUID {plant.guid})"]

    with zipfile.ZipFile(base) as z:
        entries = {n: z.read(n) for n in z.namelist()}
    ssd = ET.fromstring(entries["SystemStructure.ssd"])
    comps = {c.get("name"): c for c in ssd.iter(q("ssd:Component"))}
    for name in COMPONENTS:
        if name not in comps:
            raise SwapError(f"{base}: no component {name!r}")
    models = {}
    for name in ("reference", "controller"):
        src = comps[name].get("source")
        with zipfile.ZipFile(io.BytesIO(entries[src])) as fz:
            models[name] = ModelDescription.parse(fz.read("modelDescription.xml"))
    models["plant"] = plant

    # Every connector of the plant must exist in the new plant, the same way round.
    for conn in comps["plant"].iter(q("ssd:Connector")):
        cname, kind = conn.get("name"), conn.get("kind")
        typed = next(iter(conn), None)
        unit = typed.get("unit") if typed is not None else None
        v = plant.variables.get(cname)
        if v is None:
            raise SwapError(f"{plant_fmu} lacks {cname!r}, which the system connects ({where(BY_NAME[cname].section)})"
                            if cname in BY_NAME else f"{plant_fmu} lacks {cname!r}, which the system connects")
        if v.causality != kind or v.type != "Real" or v.unit != unit:
            raise SwapError(f"{plant_fmu}: {cname} is {v.causality} {v.type} [{v.unit}], the system connects it as "
                            f"{kind} Real [{unit}] ({DOC})")

    # Parameter sets: the base sets of the reference and the controller, the scenario on the plant,
    # then every --ssv binding, checked against the FMU it binds.
    ssv_path = {}
    for name in COMPONENTS:
        binding = comps[name].find("ssd:ParameterBindings/ssd:ParameterBinding", NS)
        ssv_path[name] = binding.get("source") if binding is not None else f"resources/{name}.ssv"
    sets: dict[str, dict[str, tuple[str, str, str | None]]] = {}
    for name in COMPONENTS:
        params = read_ssv(entries[ssv_path[name]], ssv_path[name]) if ssv_path[name] in entries else []
        sets[name] = {p: (t, v, u) for p, t, v, u in params}
    left_out = sorted(p for p in sets["plant"] if p not in SCENARIO_NAMES)
    sets["plant"] = {p: sets["plant"][p] for p in SCENARIO_NAMES if p in sets["plant"]}
    if left_out:
        report.append(f"left out of the plant's set: {', '.join(left_out)} (the new plant's own defaults apply)")
    for ssv in ssv_files:
        for pname, ty, value, unit in read_ssv(ssv.read_bytes(), str(ssv)):
            component, _, var = pname.partition(".")
            if component not in COMPONENTS or not var:
                component, var = "plant", pname
            check_binding(models[component], component, var, ty, str(ssv))
            sets[component][var] = (ty, value, unit)
    for name in COMPONENTS:
        for pname, (ty, _, _) in sets[name].items():
            check_binding(models[name], name, pname, ty, ssv_path[name])
    bound = ", ".join(f"{p} = {v}" for p, (_, v, _) in sets["plant"].items())
    report.append(f"the plant's set binds: {bound}")

    new_source = f"resources/{plant_fmu.stem}.fmu"
    old_source = comps["plant"].get("source")
    comps["plant"].set("source", new_source)
    entries.pop(old_source, None)
    entries[new_source] = plant_fmu.read_bytes()
    for name in COMPONENTS:
        entries[ssv_path[name]] = ssv_xml(name, entries.get(ssv_path[name]),
                                          [(p, t, v, u) for p, (t, v, u) in sets[name].items()])
    system = ssd.find("ssd:System", NS)
    system.set("description", f"Quadrotor attitude loop around {plant.model_name}, written by scripts/swap_plant.py")
    ssd.set("generationTool", "scripts/swap_plant.py")
    entries["SystemStructure.ssd"] = b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(ssd) + b"\n"

    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(out.suffix + ".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        # Fixed timestamps: the same inputs give the same archive, byte for byte.
        for n in ["SystemStructure.ssd"] + sorted(set(entries) - {"SystemStructure.ssd"}):
            # The FMUs are archives already: stored as they are, as cargo xtask dist stores them.
            method = zipfile.ZIP_STORED if n.endswith(".fmu") else zipfile.ZIP_DEFLATED
            z.writestr(zipfile.ZipInfo(n, date_time=(1980, 1, 1, 0, 0, 0)), entries[n], method)
    tmp.replace(out)
    report.append(f"wrote {out}")
    return report


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("plant", type=Path, help="the plant FMU")
    ap.add_argument("out", type=Path, help="the system file to write (.ssp)")
    ap.add_argument("--ssv", type=Path, action="append", default=[], metavar="FILE",
                    help="parameter values to bind (repeatable; later files win)")
    ap.add_argument("--base", type=Path, default=BASE_SSP, help=f"the system file to start from (default {BASE_SSP})")
    args = ap.parse_args(argv)
    try:
        for line in swap(args.plant, args.out, args.ssv, args.base):
            print(line)
    except SwapError as e:
        print(f"swap-plant: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
