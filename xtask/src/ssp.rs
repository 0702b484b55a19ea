//! `target/fmu/QuadrotorAttitudeLoop.ssp`: the contract's coupled system as an SSP 1.0 archive.
//!
//! Generated from the committed model descriptions (the same source of truth as the FMUs):
//! components `reference`, `controller` and `plant`; a connection for every output of one
//! component that has a same-named input in the component the contract feeds
//! (reference -> controller, plant -> controller, controller -> plant), checked against the
//! contract's list so that a renamed variable fails the build instead of leaving a dangling
//! connection; connectors (with units) only for connected variables; one parameter set per
//! component: the reference's and the controller's hold every Real and Integer parameter at its
//! start value, the plant's only the paper's Section 5 disturbance (a swapped plant keeps its own
//! parameters); the default experiment with the step in an
//! `osp:FixedStepAlgorithm` annotation. No Enumeration appears anywhere (libcosim crashes on
//! them; the contract chooses Enumeration defaults that need no setting).
//! `docs/masters.md`, "Why the file looks like this", says why each choice is made.

use std::collections::{BTreeMap, BTreeSet};
use std::io::Write as _;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::md::{self, ModelDescription, ScalarVariable};

/// The archive's name (without `.ssp`) and the system's name.
pub const NAME: &str = "QuadrotorAttitudeLoop";

/// (component name, model name), in the order the SSD lists them.
pub const COMPONENTS: [(&str, &str); 3] = [
    ("reference", "AttitudeReference"),
    ("controller", "HosmdoAttitudeController"),
    ("plant", "QuadrotorAttitudePlant"),
];

/// Which component feeds which: every output of the first with a same-named input in the
/// second is connected.
const FEEDS: [(&str, &str); 3] = [
    ("reference", "controller"),
    ("plant", "controller"),
    ("controller", "plant"),
];

/// The paper's Section 5 scenario on top of the FMUs' defaults: d_tau = (0.05, -0.05, 0.05) N m.
const SCENARIO: [(&str, &str, f64); 3] = [
    ("plant", "d_tau_x", 0.05),
    ("plant", "d_tau_y", -0.05),
    ("plant", "d_tau_z", 0.05),
];

const NS: &str = concat!(
    r#"xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" "#,
    r#"xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" "#,
    r#"xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" "#,
    r#"xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations""#,
);

/// The connections the contract requires (docs/interface.md, "The coupled system"):
/// (start component, end component, variable name on both sides).
pub fn contract_connections() -> Vec<(&'static str, &'static str, String)> {
    let angles = ["phi", "theta", "psi"];
    let xyz = ["x", "y", "z"];
    let mut v = Vec::new();
    for a in angles {
        v.push(("reference", "controller", format!("{a}_ref")));
        for k in 1..=3 {
            v.push(("reference", "controller", format!("{a}_ref_d{k}")));
        }
    }
    for a in angles {
        v.push(("plant", "controller", a.to_string()));
    }
    for p in ["omega", "tau"] {
        for x in xyz {
            v.push(("plant", "controller", format!("{p}_{x}")));
        }
    }
    for x in xyz {
        v.push(("controller", "plant", format!("u_{x}")));
    }
    v
}

/// `UnitDefinitions` of a model description (md.rs does not read them).
#[derive(Debug, Deserialize, Default)]
struct UnitDoc {
    #[serde(rename = "UnitDefinitions", default)]
    unit_definitions: Option<UnitDefinitions>,
}

#[derive(Debug, Deserialize, Default)]
struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    units: Vec<Unit>,
}

#[derive(Debug, Deserialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base_unit: Option<BaseUnit>,
}

/// SI exponents, factor and offset: the same attributes in FMI 2.0 and SSP 1.0.
#[derive(Debug, Deserialize, Default, Clone, PartialEq)]
struct BaseUnit {
    #[serde(rename = "@kg")]
    kg: Option<i32>,
    #[serde(rename = "@m")]
    m: Option<i32>,
    #[serde(rename = "@s")]
    s: Option<i32>,
    #[serde(rename = "@A")]
    a: Option<i32>,
    #[serde(rename = "@K")]
    k: Option<i32>,
    #[serde(rename = "@mol")]
    mol: Option<i32>,
    #[serde(rename = "@cd")]
    cd: Option<i32>,
    #[serde(rename = "@rad")]
    rad: Option<i32>,
    #[serde(rename = "@factor")]
    factor: Option<f64>,
    #[serde(rename = "@offset")]
    offset: Option<f64>,
}

impl BaseUnit {
    fn attrs(&self) -> String {
        let mut s = String::new();
        let exps = [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("K", self.k),
            ("mol", self.mol),
            ("cd", self.cd),
            ("rad", self.rad),
        ];
        for (n, e) in exps {
            if let Some(e) = e.filter(|&e| e != 0) {
                s += &format!(r#" {n}="{e}""#);
            }
        }
        if let Some(f) = self.factor.filter(|&f| f != 1.0) {
            s += &format!(r#" factor="{}""#, real(f));
        }
        if let Some(o) = self.offset.filter(|&o| o != 0.0) {
            s += &format!(r#" offset="{}""#, real(o));
        }
        s
    }
}

/// One FMU of the system.
struct Model {
    component: &'static str,
    model_name: &'static str,
    md: ModelDescription,
    units: BTreeMap<String, BaseUnit>,
}

impl Model {
    fn parse(component: &'static str, model_name: &'static str, xml: &str) -> Result<Self, String> {
        let md = md::parse(xml)?;
        if md.model_name != model_name {
            return Err(format!(
                "component {component} must be {model_name}, but its model description is {}",
                md.model_name
            ));
        }
        let doc: UnitDoc = serde_xml_rs::from_str(xml)
            .map_err(|e| format!("cannot read the unit definitions of {model_name}: {e}"))?;
        let units = doc
            .unit_definitions
            .unwrap_or_default()
            .units
            .into_iter()
            .map(|u| (u.name, u.base_unit.unwrap_or_default()))
            .collect();
        Ok(Model {
            component,
            model_name,
            md,
            units,
        })
    }

    fn var(&self, name: &str) -> Option<&ScalarVariable> {
        self.md
            .model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
    }

    fn describe(&self) -> String {
        format!("{} ({})", self.component, self.model_name)
    }
}

/// A connector type: `Real` with its unit, or `Integer`.
fn connector_type(m: &Model, v: &ScalarVariable) -> Result<(&'static str, Option<String>), String> {
    match v.typed() {
        ("Real", a) => Ok(("Real", a.unit.clone())),
        ("Integer", _) => Ok(("Integer", None)),
        (t, _) => Err(format!(
            "{}.{} is a {t}: only Real and Integer variables can be connected \
             (libcosim cannot handle the others)",
            m.component, v.name
        )),
    }
}

/// A connection: (component, variable) -> (component, variable).
struct Connection {
    start: (String, String),
    end: (String, String),
}

/// One `ssv:Parameter`.
struct Param {
    name: String,
    ty: &'static str,
    value: String,
    unit: Option<String>,
}

/// The generated files of the archive except the FMUs: the SSD, and (path, text) per SSV.
pub struct Files {
    pub ssd: String,
    pub ssv: Vec<(String, String)>,
}

/// Formats a double for XML (shortest text that reads back to the same value).
fn real(x: f64) -> String {
    format!("{x:?}")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The default experiment all three model descriptions agree on: (start, stop, step).
fn default_experiment(models: &[Model]) -> Result<(f64, f64, f64), String> {
    let mut found: Option<(f64, f64, f64)> = None;
    for m in models {
        let d =
            m.md.default_experiment
                .as_ref()
                .ok_or_else(|| format!("{} has no DefaultExperiment", m.describe()))?;
        let e = (
            d.start_time.unwrap_or(0.0),
            d.stop_time
                .ok_or_else(|| format!("{} has no DefaultExperiment stopTime", m.describe()))?,
            d.step_size
                .ok_or_else(|| format!("{} has no DefaultExperiment stepSize", m.describe()))?,
        );
        match found {
            Some(f) if f != e => {
                return Err(format!(
                    "the default experiments disagree: {f:?} and {e:?} ({})",
                    m.describe()
                ))
            }
            _ => found = Some(e),
        }
    }
    found.ok_or_else(|| "no model descriptions".into())
}

/// Builds the SSD and the SSVs from the three model descriptions, given as
/// (component name, model description XML) in any order.
pub fn generate(xmls: &[(&str, &str)]) -> Result<Files, String> {
    let mut models = Vec::new();
    for (component, model_name) in COMPONENTS {
        let xml = xmls
            .iter()
            .find(|(c, _)| *c == component)
            .map(|(_, x)| *x)
            .ok_or_else(|| format!("no model description for component {component}"))?;
        models.push(Model::parse(component, model_name, xml)?);
    }
    let model = |c: &str| {
        models
            .iter()
            .find(|m| m.component == c)
            .expect("known component")
    };

    // Connections by name, then checked against the contract.
    let mut connections = Vec::new();
    let mut fed: BTreeMap<(String, String), (String, String)> = BTreeMap::new();
    for (from, to) in FEEDS {
        let (src, dst) = (model(from), model(to));
        for out in src.md.model_variables.variables.iter() {
            if out.causality != "output" {
                continue;
            }
            let Some(inp) = dst.var(&out.name).filter(|v| v.causality == "input") else {
                continue;
            };
            let (ts, us) = connector_type(src, out)?;
            let (td, ud) = connector_type(dst, inp)?;
            if ts != td || us != ud {
                return Err(format!(
                    "{from}.{n} ({ts}, unit {us:?}) cannot feed {to}.{n} ({td}, unit {ud:?})",
                    n = out.name
                ));
            }
            let end = (to.to_string(), inp.name.clone());
            let start = (from.to_string(), out.name.clone());
            if let Some(prev) = fed.insert(end.clone(), start.clone()) {
                return Err(format!(
                    "{to}.{} would be fed by both {}.{} and {from}.{}",
                    inp.name, prev.0, prev.1, out.name
                ));
            }
            connections.push(Connection { start, end });
        }
    }
    for (from, to, name) in contract_connections() {
        let present = connections
            .iter()
            .any(|c| c.start.0 == from && c.end.0 == to && c.start.1 == name && c.end.1 == name);
        if !present {
            let why = match (model(from).var(&name), model(to).var(&name)) {
                (None, _) => format!("{} has no variable {name}", model(from).describe()),
                (_, None) => format!("{} has no variable {name}", model(to).describe()),
                (Some(a), Some(b)) => format!(
                    "{from}.{name} is {} and {to}.{name} is {}",
                    a.causality, b.causality
                ),
            };
            return Err(format!(
                "the contract connection {from}.{name} -> {to}.{name} cannot be made: {why}"
            ));
        }
    }

    // Connectors: only connected variables, in the model description's order.
    let mut connected: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for c in &connections {
        connected
            .entry(c.start.0.as_str())
            .or_default()
            .insert(&c.start.1);
        connected
            .entry(c.end.0.as_str())
            .or_default()
            .insert(&c.end.1);
    }

    // Parameter sets: every Real and Integer parameter of the reference and the controller at
    // its start value, then the scenario. The plant's set holds the scenario only, so a plant
    // swapped in keeps its own parameters instead of ours (docs/plant-contract.md).
    let mut params: BTreeMap<&str, Vec<Param>> = BTreeMap::new();
    for m in &models {
        let set = params.entry(m.component).or_default();
        if m.component == "plant" {
            continue;
        }
        for v in &m.md.model_variables.variables {
            if v.causality != "parameter" {
                continue;
            }
            let (t, a) = v.typed();
            let start = a.start.as_deref().ok_or_else(|| {
                format!(
                    "{}.{} is a parameter without a start value",
                    m.component, v.name
                )
            })?;
            let value =
                match t {
                    "Real" => real(start.trim().parse::<f64>().map_err(|e| {
                        format!("{}.{}: start {start:?}: {e}", m.component, v.name)
                    })?),
                    "Integer" => start
                        .trim()
                        .parse::<i32>()
                        .map_err(|e| format!("{}.{}: start {start:?}: {e}", m.component, v.name))?
                        .to_string(),
                    // Enumerations never go into an .ssv (libcosim crashes, FMPy's runner fails);
                    // Booleans and Strings: none in the contract.
                    _ => continue,
                };
            set.push(Param {
                name: v.name.clone(),
                ty: if t == "Real" { "Real" } else { "Integer" },
                value,
                unit: a.unit.clone(),
            });
        }
    }
    for (component, name, value) in SCENARIO {
        let m = model(component);
        let v = m.var(name).ok_or_else(|| {
            format!(
                "the scenario sets {component}.{name}, which {} lacks",
                m.describe()
            )
        })?;
        if !matches!(v.causality.as_str(), "parameter" | "input") || v.typed().0 != "Real" {
            return Err(format!(
                "the scenario sets {component}.{name}, which is no Real parameter or input"
            ));
        }
        if connected.get(component).is_some_and(|s| s.contains(name)) {
            return Err(format!(
                "the scenario sets {component}.{name}, which a connection overwrites"
            ));
        }
        let set = params.entry(component).or_default();
        let entry = Param {
            name: name.to_string(),
            ty: "Real",
            value: real(value),
            unit: v.typed().1.unit.clone(),
        };
        match set.iter_mut().find(|p| p.name == name) {
            Some(p) => *p = entry,
            None => set.push(entry),
        }
    }

    let unit_def = |m: &Model, unit: &str, what: &str| -> Result<BaseUnit, String> {
        m.units.get(unit).cloned().ok_or_else(|| {
            format!(
                "unit {unit} of {}.{what} is not defined in {}'s UnitDefinitions",
                m.component, m.model_name
            )
        })
    };
    let add_unit =
        |units: &mut BTreeMap<String, BaseUnit>, name: &str, def: BaseUnit| match units.get(name) {
            Some(d) if *d != def => Err(format!("unit {name} is defined differently in two FMUs")),
            _ => {
                units.insert(name.to_string(), def);
                Ok(())
            }
        };

    let (start, stop, step) = default_experiment(&models)?;
    let mut ssd_units = BTreeMap::new();
    let mut ssd = String::new();
    ssd += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    ssd += &format!(
        "<ssd:SystemStructureDescription {NS} version=\"1.0\" name=\"{NAME}\" \
         generationTool=\"cargo xtask dist\">\n"
    );
    ssd += &format!(
        "  <ssd:System name=\"{NAME}\" description=\"Quadrotor attitude loop: reference, HOSMDO \
         controller and plant, coupled as the project's docs/interface.md says\">\n"
    );
    ssd += "    <ssd:Elements>\n";
    for m in &models {
        ssd += &format!(
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" \
             source=\"resources/{}.fmu\">\n",
            m.component, m.model_name
        );
        ssd += "        <ssd:Connectors>\n";
        let names = connected.get(m.component).cloned().unwrap_or_default();
        for v in
            m.md.model_variables
                .variables
                .iter()
                .filter(|v| names.contains(v.name.as_str()))
        {
            let (t, unit) = connector_type(m, v)?;
            let ty = match &unit {
                Some(u) => {
                    add_unit(&mut ssd_units, u, unit_def(m, u, &v.name)?)?;
                    format!("<ssc:{t} unit=\"{}\"/>", esc(u))
                }
                None => format!("<ssc:{t}/>"),
            };
            ssd += &format!(
                "          <ssd:Connector name=\"{}\" kind=\"{}\">{ty}</ssd:Connector>\n",
                esc(&v.name),
                v.causality
            );
        }
        ssd += "        </ssd:Connectors>\n";
        ssd += "        <ssd:ParameterBindings>\n";
        ssd += &format!(
            "          <ssd:ParameterBinding source=\"resources/{}.ssv\"/>\n",
            m.component
        );
        ssd += "        </ssd:ParameterBindings>\n";
        ssd += "      </ssd:Component>\n";
    }
    ssd += "    </ssd:Elements>\n";
    ssd += "    <ssd:Connections>\n";
    for c in &connections {
        ssd += &format!(
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" \
             endConnector=\"{}\"/>\n",
            c.start.0,
            esc(&c.start.1),
            c.end.0,
            esc(&c.end.1)
        );
    }
    ssd += "    </ssd:Connections>\n";
    ssd += "  </ssd:System>\n";
    ssd += &units_xml("ssd", &ssd_units, "  ");
    ssd += &format!(
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n",
        real(start),
        real(stop)
    );
    ssd += "    <ssd:Annotations>\n";
    ssd += "      <ssc:Annotation type=\"com.opensimulationplatform\">\n";
    ssd += &format!(
        "        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/></osp:Algorithm>\n",
        real(step)
    );
    ssd += "      </ssc:Annotation>\n";
    ssd += "    </ssd:Annotations>\n";
    ssd += "  </ssd:DefaultExperiment>\n";
    ssd += "</ssd:SystemStructureDescription>\n";

    let mut ssv = Vec::new();
    for m in &models {
        let mut units = BTreeMap::new();
        let mut x = String::new();
        x += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
        x += &format!(
            "<ssv:ParameterSet {NS} version=\"1.0\" name=\"{}\" generationTool=\"cargo xtask dist\">\n",
            m.component
        );
        x += "  <ssv:Parameters>\n";
        for p in params.get(m.component).map(Vec::as_slice).unwrap_or(&[]) {
            let (name, t, value) = (&p.name, p.ty, &p.value);
            let unit_attr = match &p.unit {
                Some(u) if t == "Real" => {
                    add_unit(&mut units, u, unit_def(m, u, name)?)?;
                    format!(" unit=\"{}\"", esc(u))
                }
                _ => String::new(),
            };
            x += &format!(
                "    <ssv:Parameter name=\"{}\"><ssv:{t} value=\"{value}\"{unit_attr}/></ssv:Parameter>\n",
                esc(name)
            );
        }
        x += "  </ssv:Parameters>\n";
        x += &units_xml("ssv", &units, "  ");
        x += "</ssv:ParameterSet>\n";
        ssv.push((format!("resources/{}.ssv", m.component), x));
    }
    Ok(Files { ssd, ssv })
}

fn units_xml(prefix: &str, units: &BTreeMap<String, BaseUnit>, indent: &str) -> String {
    if units.is_empty() {
        return String::new();
    }
    let mut s = format!("{indent}<{prefix}:Units>\n");
    for (name, def) in units {
        s += &format!(
            "{indent}  <ssc:Unit name=\"{}\"><ssc:BaseUnit{}/></ssc:Unit>\n",
            esc(name),
            def.attrs()
        );
    }
    s += &format!("{indent}</{prefix}:Units>\n");
    s
}

/// Writes `<out_dir>/QuadrotorAttitudeLoop.ssp` from `modelDescription/*.xml` and the packaged
/// FMUs in `out_dir`; `packaged` are the model names `dist` has just written.
pub fn write(workspace_root: &Path, out_dir: &Path, packaged: &[&str]) -> Result<PathBuf, String> {
    let mut xmls = Vec::new();
    for (component, model_name) in COMPONENTS {
        if !packaged.contains(&model_name) {
            return Err(format!(
                "{NAME}.ssp needs {model_name} (component {component}), which no FMU crate declares"
            ));
        }
        let path = workspace_root
            .join("modelDescription")
            .join(format!("{model_name}.xml"));
        let xml = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        xmls.push((component, xml));
    }
    let refs: Vec<(&str, &str)> = xmls.iter().map(|(c, x)| (*c, x.as_str())).collect();
    let files = generate(&refs)?;

    let ssp_path = out_dir.join(format!("{NAME}.ssp"));
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", ssp_path.display());
    let file = std::fs::File::create(&ssp_path).map_err(|e| err(&e))?;
    let mut zip = zip::ZipWriter::new(file);
    let text = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    // The FMUs are archives already: stored as they are.
    let stored = text.compression_method(zip::CompressionMethod::Stored);
    let mut entries: Vec<(String, Vec<u8>, zip::write::SimpleFileOptions)> =
        vec![("SystemStructure.ssd".into(), files.ssd.into_bytes(), text)];
    for (_, model_name) in COMPONENTS {
        let fmu = out_dir.join(format!("{model_name}.fmu"));
        let bytes = std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        entries.push((format!("resources/{model_name}.fmu"), bytes, stored));
    }
    for (name, x) in files.ssv {
        entries.push((name, x.into_bytes(), text));
    }
    for (name, data, opts) in entries {
        zip.start_file(name.as_str(), opts).map_err(|e| err(&e))?;
        zip.write_all(&data).map_err(|e| err(&e))?;
    }
    zip.finish().map_err(|e| err(&e))?;
    Ok(ssp_path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn committed() -> Vec<(&'static str, String)> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        COMPONENTS
            .iter()
            .map(|(c, m)| {
                let p = root.join("modelDescription").join(format!("{m}.xml"));
                (*c, std::fs::read_to_string(p).unwrap())
            })
            .collect()
    }

    fn gen(xmls: &[(&'static str, String)]) -> Result<Files, String> {
        let refs: Vec<(&str, &str)> = xmls.iter().map(|(c, x)| (*c, x.as_str())).collect();
        generate(&refs)
    }

    #[test]
    fn every_contract_connection_and_nothing_unconnected() {
        let f = gen(&committed()).unwrap();
        assert_eq!(f.ssd.matches("<ssd:Connection ").count(), 24);
        for (from, to, name) in contract_connections() {
            assert!(f.ssd.contains(&format!(
                "startElement=\"{from}\" startConnector=\"{name}\" endElement=\"{to}\" endConnector=\"{name}\""
            )));
        }
        // d_tau is bound, not connected (FMPy would overwrite a declared input connector).
        assert!(!f.ssd.contains("name=\"d_tau_x\""));
        assert_eq!(f.ssd.matches("<ssd:Connector ").count(), 48);
        assert!(!f.ssd.contains("Enumeration"));
        assert!(f
            .ssd
            .contains("<ssd:Connector name=\"phi\" kind=\"output\"><ssc:Real unit=\"rad\"/>"));
        assert!(f.ssd.contains("baseStepSize=\"0.001\""));
        assert!(f.ssd.contains("startTime=\"0.0\" stopTime=\"50.0\""));
    }

    #[test]
    fn parameter_sets_hold_the_scenario_and_no_enumeration() {
        let f = gen(&committed()).unwrap();
        let plant = &f
            .ssv
            .iter()
            .find(|(p, _)| p == "resources/plant.ssv")
            .unwrap()
            .1;
        assert!(plant.contains(
            "<ssv:Parameter name=\"d_tau_y\"><ssv:Real value=\"-0.05\" unit=\"N.m\"/></ssv:Parameter>"
        ));
        // Only the scenario: a swapped plant keeps its own parameters.
        assert!(!plant.contains("name=\"J_x\""), "{plant}");
        assert_eq!(plant.matches("<ssv:Parameter ").count(), 3, "{plant}");
        let ctl = &f
            .ssv
            .iter()
            .find(|(p, _)| p == "resources/controller.ssv")
            .unwrap()
            .1;
        assert!(ctl.contains("name=\"J_y\""));
        for (_, x) in &f.ssv {
            assert!(!x.contains("Enumeration"));
            assert!(!x.contains("name=\"mode\"") && !x.contains("name=\"profile\""));
        }
    }

    #[test]
    fn a_renamed_variable_fails_the_build() {
        let mut xmls = committed();
        xmls[0].1 = xmls[0]
            .1
            .replace("name=\"theta_ref_d2\"", "name=\"theta_ref_dd\"");
        let e = gen(&xmls).err().expect("must fail");
        assert!(
            e.contains("reference.theta_ref_d2 -> controller.theta_ref_d2"),
            "{e}"
        );

        let mut xmls = committed();
        xmls[2].1 = xmls[2].1.replace("name=\"u_y\"", "name=\"u_pitch\"");
        let e = gen(&xmls).err().expect("must fail");
        assert!(e.contains("controller.u_y -> plant.u_y"), "{e}");

        let mut xmls = committed();
        xmls[2].1 = xmls[2].1.replace("name=\"d_tau_z\"", "name=\"dist_z\"");
        let e = gen(&xmls).err().expect("must fail");
        assert!(e.contains("plant.d_tau_z"), "{e}");
    }
}
