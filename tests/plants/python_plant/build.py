"""Builds QuadrotorPythonPlant.fmu with PythonFMU, then completes its model description.

PythonFMU (0.6) writes no units, no output dependencies and no InitialUnknowns. Without
`dependencies`, FMI 2.0 reads an output as depending on every input, i.e. a feedthrough, and the
contract requires the measured outputs to declare none; without units, a system file cannot check
its connections; without InitialUnknowns the model description is invalid (FMPy's validation
says so). So this script adds them, which is what a plant author using PythonFMU must do too.

    .venv/bin/python tests/plants/python_plant/build.py OUT_DIR
"""
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
UNITS = {
    "N.m": {"kg": "1", "m": "2", "s": "-2"},
    "rad": {"rad": "1"},
    "rad/s": {"rad": "1", "s": "-1"},
    "kg.m2": {"kg": "1", "m": "2"},
    "s": {"s": "1"},
}


def unit_of(name: str) -> str:
    if name.startswith(("u_", "d_tau_", "tau_")):
        return "N.m"
    if name.startswith("omega_"):
        return "rad/s"
    if name in ("phi", "theta", "psi", "phi_0", "theta_0", "psi_0"):
        return "rad"
    if name.startswith("J_"):
        return "kg.m2"
    return "s"  # T_a, t_d


def complete(xml: bytes) -> bytes:
    root = ET.fromstring(xml)
    units = ET.Element("UnitDefinitions")
    for name, base in UNITS.items():
        ET.SubElement(ET.SubElement(units, "Unit", name=name), "BaseUnit", base)
    after = list(root).index(root.find("CoSimulation")) + 1
    root.insert(after, units)
    for sv in root.iter("ScalarVariable"):
        sv.find("Real").set("unit", unit_of(sv.get("name")))
    structure = root.find("ModelStructure")
    outputs = structure.find("Outputs")
    for unknown in outputs:
        unknown.set("dependencies", "")
    for old in structure.findall("InitialUnknowns"):
        structure.remove(old)
    initial = ET.SubElement(structure, "InitialUnknowns")
    for unknown in outputs:
        ET.SubElement(initial, "Unknown", index=unknown.get("index"))
    ET.indent(root)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root)


def build(out_dir: Path, source: Path = HERE / "QuadrotorPythonPlant.py") -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(source), "-d", str(out_dir),
                    "--no-external-tool"], check=True, capture_output=True)
    fmu = out_dir / f"{source.stem}.fmu"
    with zipfile.ZipFile(fmu) as z:
        entries = {n: z.read(n) for n in z.namelist()}
    entries["modelDescription.xml"] = complete(entries["modelDescription.xml"])
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        for n, data in entries.items():
            z.writestr(n, data)
    return fmu


if __name__ == "__main__":
    print(build(Path(sys.argv[1])))
