"""What importers read from modelDescription.xml beyond FMPy's validation (issue 8, item 10
and the writer's deviations):

- every InitialUnknowns/Unknown carries a `dependencies` attribute (without one it depends on
  every input, and OMSimulator reports an algebraic loop of size 12 between plant and
  controller when it loads the SSP);
- with the SSP's connections, the initialization dependency graph has no cycle;
- no attribute value spelled `inf`, `-inf` or `nan` (xs:double spells INF, -INF, NaN);
- no `&#N;` character reference to a control character (XML 1.0 forbids them);
- every min <= start <= max.

Parsed with lxml from the packaged .fmu, as a tool reads it.
"""

from __future__ import annotations

import re
import zipfile

import pytest
from lxml import etree

from conftest import FMU_DIR

SSP = FMU_DIR / "QuadrotorAttitudeLoop.ssp"
XS_DOUBLE_SPECIALS = {"INF", "+INF", "-INF", "NaN"}
BAD_SPECIAL = re.compile(r"[+-]?(inf|infinity|nan)", re.I)
CHAR_REF = re.compile(rb"&#(x[0-9a-fA-F]+|[0-9]+);")


def _raw(fmu) -> bytes:
    return (fmu.dir / "modelDescription.xml").read_bytes()


def _tree(data: bytes):
    return etree.fromstring(data)


def _variables(root) -> list:
    return root.findall("./ModelVariables/ScalarVariable")


def test_every_initial_unknown_declares_its_dependencies(fmu):
    root = _tree(_raw(fmu))
    names = [v.get("name") for v in _variables(root)]
    missing = [names[int(u.get("index")) - 1] for u in root.findall("./ModelStructure/InitialUnknowns/Unknown")
               if u.get("dependencies") is None]  # fmt: skip
    assert missing == [], (
        f"{len(missing)} InitialUnknowns without a dependencies attribute (so they depend on every "
        f"input, as importers read it): {missing}"
    )


def test_no_non_xs_double_special_values(fmu):
    root = _tree(_raw(fmu))
    bad = [(el.tag, el.getparent().get("name") if el.getparent() is not None else None, k, v)
           for el in root.iter() for k, v in el.attrib.items()
           if BAD_SPECIAL.fullmatch(v.strip()) and v.strip() not in XS_DOUBLE_SPECIALS]  # fmt: skip
    assert bad == [], f"attribute values that are not xs:double (INF, -INF, NaN): {bad}"


def test_no_character_references_to_control_characters(fmu):
    data = _raw(fmu)
    bad = []
    for m in CHAR_REF.finditer(data):
        s = m.group(1).decode()
        code = int(s[1:], 16) if s.startswith("x") else int(s)
        if code < 0x20 and code not in (0x9, 0xA, 0xD) or code in (0xFFFE, 0xFFFF):
            bad.append(data[max(m.start() - 40, 0): m.end()].decode("utf-8", "replace"))
    raw_ctl = [i for i, b in enumerate(data) if b < 0x20 and b not in (0x9, 0xA, 0xD)]
    assert bad == [], f"character references to characters XML 1.0 forbids: {bad}"
    assert raw_ctl == [], f"raw control characters at byte offsets {raw_ctl[:10]}"


def _num(s: str | None):
    if s is None:
        return None
    s = s.strip()
    if s in ("INF", "+INF"):
        return float("inf")
    if s == "-INF":
        return float("-inf")
    return float(s)


def test_every_start_within_min_and_max(fmu):
    root = _tree(_raw(fmu))
    types = {t.get("name"): t[0] for t in root.findall("./TypeDefinitions/SimpleType") if len(t)}
    bad = []
    for v in _variables(root):
        el = v[0]
        declared = types.get(el.get("declaredType"))

        def attr(k):
            x = el.get(k)
            return x if x is not None or declared is None else declared.get(k)

        lo, hi, start = _num(attr("min")), _num(attr("max")), _num(el.get("start"))
        if el.tag == "Enumeration" and declared is not None and lo is None:
            vals = [int(i.get("value")) for i in declared.findall("Item")]
            lo, hi = (min(vals), max(vals)) if vals else (None, None)
        if lo is not None and hi is not None and lo > hi:
            bad.append(f"{v.get('name')}: min {lo} > max {hi}")
        if start is not None and lo is not None and start < lo:
            bad.append(f"{v.get('name')}: start {start} < min {lo}")
        if start is not None and hi is not None and start > hi:
            bad.append(f"{v.get('name')}: start {start} > max {hi}")
    assert bad == [], "start values outside their bounds: " + "; ".join(bad)


# --- the coupled system's initialization graph ---------------------------------------------------


def _init_edges(root, component: str) -> list[tuple[tuple[str, str], tuple[str, str]]]:
    """Edges known -> unknown of one FMU during initialization; an Unknown without a
    dependencies attribute depends on every input."""
    vs = _variables(root)
    names = [v.get("name") for v in vs]
    inputs = [v.get("name") for v in vs if v.get("causality") == "input"]
    edges = []
    for u in root.findall("./ModelStructure/InitialUnknowns/Unknown"):
        target = (component, names[int(u.get("index")) - 1])
        deps = u.get("dependencies")
        srcs = inputs if deps is None else [names[int(i) - 1] for i in deps.split()]
        edges += [((component, s), target) for s in srcs]
    return edges


def _find_cycle(edges) -> list | None:
    graph: dict = {}
    for a, b in edges:
        graph.setdefault(a, []).append(b)
    color: dict = {}
    stack: list = []

    def visit(n):
        color[n] = 1
        stack.append(n)
        for m in graph.get(n, []):
            if color.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if color.get(m) is None:
                c = visit(m)
                if c:
                    return c
        color[n] = 2
        stack.pop()
        return None

    for n in list(graph):
        if color.get(n) is None:
            c = visit(n)
            if c:
                return c
    return None


def test_ssp_initialization_has_no_algebraic_loop():
    if not SSP.exists():
        pytest.fail(f"{SSP} not found: run `cargo xtask dist`", pytrace=False)
    with zipfile.ZipFile(SSP) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        ns = {"ssd": ssd.nsmap.get("ssd", "http://ssp-standard.org/SSP1/SystemStructureDescription")}
        edges, sizes = [], {}
        for comp in ssd.iterfind(".//ssd:Component", ns):
            with zipfile.ZipFile(z.open(comp.get("source"))) as fmu:
                root = etree.fromstring(fmu.read("modelDescription.xml"))
            e = _init_edges(root, comp.get("name"))
            sizes[comp.get("name")] = len(e)
            edges += e
        conns = list(ssd.iterfind(".//ssd:Connection", ns))
        edges += [((c.get("startElement"), c.get("startConnector")), (c.get("endElement"), c.get("endConnector")))
                  for c in conns]  # fmt: skip
    assert conns, "the SSP has no connections: nothing was checked"
    cycle = _find_cycle(edges)
    assert cycle is None, (
        "the initialization dependency graph of the SSP has a cycle (an algebraic loop for masters "
        "such as OMSimulator): " + " -> ".join(f"{c}.{v}" for c, v in cycle)
    )
