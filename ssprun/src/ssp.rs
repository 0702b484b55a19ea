//! The system structure: an SSP archive (unpacked to a temporary folder) or a bare `.ssd`
//! whose sources are relative to its folder, and the `.ssv` parameter sets it binds, read with
//! `serde-xml-rs`. Elements are matched by their usual prefixes (`ssd:`, `ssc:`, `ssv:`,
//! `osp:`), which is what the SSP tools we know of write.

use std::fs;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{io, Error};

/// A connector of a component as the SSD declares it.
#[derive(Clone, Debug)]
pub struct ConnectorDecl {
    pub name: String,
    pub kind: String,
    /// `Real`, `Integer`, `Boolean`, `String` or `Enumeration` when the SSD gives a type.
    pub type_name: Option<String>,
    pub unit: Option<String>,
}

/// A component: an FMU instance.
#[derive(Clone, Debug)]
pub struct ComponentDecl {
    pub name: String,
    /// The FMU file, resolved against the SSP's root.
    pub source: PathBuf,
    pub connectors: Vec<ConnectorDecl>,
    pub bindings: Vec<ParameterSet>,
}

/// A connection `start_element.start_connector -> end_element.end_connector`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
}

/// A value in a parameter set.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
    /// An Enumeration item, by name.
    Enumeration(String),
}

impl std::fmt::Display for ParamValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamValue::Real(x) => write!(f, "{x}"),
            ParamValue::Integer(i) => write!(f, "{i}"),
            ParamValue::Boolean(b) => write!(f, "{b}"),
            ParamValue::String(s) | ParamValue::Enumeration(s) => write!(f, "{s:?}"),
        }
    }
}

/// One parameter of a set.
#[derive(Clone, Debug)]
pub struct Parameter {
    pub name: String,
    pub value: ParamValue,
    pub unit: Option<String>,
}

/// A parameter set bound to a component or to the system.
#[derive(Clone, Debug)]
pub struct ParameterSet {
    /// Where it came from (the `.ssv` path in the archive, or "inline"), for messages.
    pub origin: String,
    /// Prepended to every parameter name when the set is applied.
    pub prefix: String,
    pub parameters: Vec<Parameter>,
}

/// The SSD's default experiment and the OSP base step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Experiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    /// `osp:FixedStepAlgorithm baseStepSize`.
    pub base_step: Option<f64>,
}

/// A parsed system structure, with the folder its sources live in.
#[derive(Debug)]
pub struct SystemStructure {
    pub name: String,
    pub components: Vec<ComponentDecl>,
    pub connections: Vec<Connection>,
    /// Parameter sets bound at system level: names are `component.variable`.
    pub system_bindings: Vec<ParameterSet>,
    pub experiment: Experiment,
    root: PathBuf,
    _unpacked: Option<tempfile::TempDir>,
}

impl SystemStructure {
    /// Reads an `.ssp` archive or a bare `.ssd` file.
    pub fn open(path: &Path) -> Result<SystemStructure, Error> {
        let (root, ssd_path, unpacked) = if path.extension().is_some_and(|e| e == "ssd") {
            let root = path.parent().unwrap_or(Path::new(".")).to_path_buf();
            (root, path.to_path_buf(), None)
        } else {
            let dir = tempfile::Builder::new()
                .prefix("ssprun-")
                .tempdir()
                .map_err(|e| io("cannot create a temporary folder", e))?;
            let file = fs::File::open(path).map_err(|e| io(path.display(), e))?;
            let mut zip = zip::ZipArchive::new(file)
                .map_err(|e| Error::Model(format!("{}: not a zip archive: {e}", path.display())))?;
            zip.extract(dir.path())
                .map_err(|e| io(format!("cannot unpack {}", path.display()), e))?;
            let ssd = dir.path().join("SystemStructure.ssd");
            (dir.path().to_path_buf(), ssd, Some(dir))
        };
        let text = fs::read_to_string(&ssd_path).map_err(|e| io(ssd_path.display(), e))?;
        let origin = ssd_path.file_name().map_or_else(
            || ssd_path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        let raw: RawSsd = serde_xml_rs::from_str(&text)
            .map_err(|e| Error::Model(format!("{origin}: unreadable SSD: {e}")))?;
        let mut components = Vec::new();
        for c in raw.system.elements.components {
            let source = c.source.trim_start_matches("./").to_string();
            let bindings = read_bindings(&root, c.bindings)?;
            let connectors = c
                .connectors
                .map(|l| l.connectors)
                .unwrap_or_default()
                .into_iter()
                .map(|k| {
                    let (type_name, unit) = k.type_and_unit();
                    ConnectorDecl {
                        name: k.name,
                        kind: k.kind,
                        type_name,
                        unit,
                    }
                })
                .collect();
            components.push(ComponentDecl {
                name: c.name,
                source: root.join(source),
                connectors,
                bindings,
            });
        }
        let mut connections = Vec::new();
        for c in raw
            .system
            .connections
            .map(|c| c.connections)
            .unwrap_or_default()
        {
            match (c.start_element, c.end_element) {
                (Some(start_element), Some(end_element)) => connections.push(Connection {
                    start_element,
                    start_connector: c.start_connector,
                    end_element,
                    end_connector: c.end_connector,
                }),
                _ => {
                    return Err(Error::Model(format!(
                        "{origin}: a connection to a connector of the system itself ({} -> {}) is not supported",
                        c.start_connector, c.end_connector
                    )))
                }
            }
        }
        let system_bindings = read_bindings(&root, raw.system.bindings)?;
        let experiment = raw
            .default_experiment
            .map(|d| Experiment {
                start_time: d.start_time,
                stop_time: d.stop_time,
                base_step: d
                    .annotations
                    .into_iter()
                    .flat_map(|a| a.annotations)
                    .filter_map(|a| a.algorithm?.fixed_step?.base_step_size)
                    .next(),
            })
            .unwrap_or_default();
        Ok(SystemStructure {
            name: raw.system.name,
            components,
            connections,
            system_bindings,
            experiment,
            root,
            _unpacked: unpacked,
        })
    }

    /// The folder the SSD's relative sources are resolved against.
    pub fn root(&self) -> &Path {
        &self.root
    }
}

/// Reads an `.ssv` file given on the command line (a system-level set: `component.variable`).
pub fn read_ssv_file(path: &Path) -> Result<ParameterSet, Error> {
    let text = fs::read_to_string(path).map_err(|e| io(path.display(), e))?;
    parse_ssv(&text, &path.display().to_string(), String::new())
}

fn read_bindings(root: &Path, raw: Option<RawBindings>) -> Result<Vec<ParameterSet>, Error> {
    let mut out = Vec::new();
    for b in raw.map(|b| b.bindings).unwrap_or_default() {
        let prefix = b.prefix.unwrap_or_default();
        match (b.source, b.values) {
            (Some(source), _) => {
                let source = source.trim_start_matches("./");
                let path = root.join(source);
                let text = fs::read_to_string(&path).map_err(|e| io(source, e))?;
                out.push(parse_ssv(&text, source, prefix)?);
            }
            (None, Some(values)) => out.push(convert_set(values.set, "inline", prefix)?),
            (None, None) => {}
        }
    }
    Ok(out)
}

fn parse_ssv(text: &str, origin: &str, prefix: String) -> Result<ParameterSet, Error> {
    let raw: RawParameterSet = serde_xml_rs::from_str(text)
        .map_err(|e| Error::Model(format!("{origin}: unreadable SSV: {e}")))?;
    convert_set(raw, origin, prefix)
}

fn convert_set(raw: RawParameterSet, origin: &str, prefix: String) -> Result<ParameterSet, Error> {
    let bad =
        |name: &str, what: String| Error::Model(format!("{origin}: parameter {name}: {what}"));
    let mut parameters = Vec::new();
    for p in raw.parameters.map(|p| p.parameters).unwrap_or_default() {
        let (value, unit) = if let Some(v) = p.real {
            let x = v.value.trim().parse::<f64>();
            let x = x.map_err(|_| bad(&p.name, format!("{:?} is not a Real", v.value)))?;
            (ParamValue::Real(x), v.unit)
        } else if let Some(v) = p.integer {
            let i = v.value.trim().parse::<i32>();
            let i = i.map_err(|_| bad(&p.name, format!("{:?} is not an Integer", v.value)))?;
            (ParamValue::Integer(i), None)
        } else if let Some(v) = p.boolean {
            let b = parse_bool(&v.value)
                .ok_or_else(|| bad(&p.name, format!("{:?} is not a Boolean", v.value)))?;
            (ParamValue::Boolean(b), None)
        } else if let Some(v) = p.string {
            (ParamValue::String(v.value), None)
        } else if let Some(v) = p.enumeration {
            (ParamValue::Enumeration(v.value), None)
        } else {
            return Err(bad(&p.name, "no value of a supported type".into()));
        };
        parameters.push(Parameter {
            name: p.name,
            value,
            unit,
        });
    }
    Ok(ParameterSet {
        origin: origin.to_string(),
        prefix,
        parameters,
    })
}

/// `true`/`false` (and `1`/`0`, as XML Schema allows).
pub fn parse_bool(s: &str) -> Option<bool> {
    match s.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

// ---- the XML as serde-xml-rs sees it ----------------------------------------------------

#[derive(Deserialize)]
struct RawSsd {
    #[serde(rename = "ssd:System")]
    system: RawSystem,
    #[serde(rename = "ssd:DefaultExperiment")]
    default_experiment: Option<RawDefaultExperiment>,
}

#[derive(Deserialize)]
struct RawSystem {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssd:Elements")]
    elements: RawElements,
    #[serde(rename = "ssd:Connections")]
    connections: Option<RawConnections>,
    #[serde(rename = "ssd:ParameterBindings")]
    bindings: Option<RawBindings>,
}

#[derive(Deserialize)]
struct RawElements {
    #[serde(rename = "ssd:Component", default)]
    components: Vec<RawComponent>,
}

#[derive(Deserialize)]
struct RawComponent {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors")]
    connectors: Option<RawConnectors>,
    #[serde(rename = "ssd:ParameterBindings")]
    bindings: Option<RawBindings>,
}

#[derive(Deserialize)]
struct RawConnectors {
    #[serde(rename = "ssd:Connector", default)]
    connectors: Vec<RawConnector>,
}

#[derive(Deserialize)]
struct RawConnector {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@kind")]
    kind: String,
    #[serde(rename = "ssc:Real")]
    real: Option<RawConnectorType>,
    #[serde(rename = "ssc:Integer")]
    integer: Option<RawConnectorType>,
    #[serde(rename = "ssc:Boolean")]
    boolean: Option<RawConnectorType>,
    #[serde(rename = "ssc:String")]
    string: Option<RawConnectorType>,
    #[serde(rename = "ssc:Enumeration")]
    enumeration: Option<RawConnectorType>,
}

impl RawConnector {
    fn type_and_unit(&self) -> (Option<String>, Option<String>) {
        let typed = [
            ("Real", &self.real),
            ("Integer", &self.integer),
            ("Boolean", &self.boolean),
            ("String", &self.string),
            ("Enumeration", &self.enumeration),
        ];
        typed
            .into_iter()
            .find_map(|(n, t)| t.as_ref().map(|t| (Some(n.to_string()), t.unit.clone())))
            .unwrap_or((None, None))
    }
}

#[derive(Deserialize)]
struct RawConnectorType {
    #[serde(rename = "@unit")]
    unit: Option<String>,
}

#[derive(Deserialize)]
struct RawConnections {
    #[serde(rename = "ssd:Connection", default)]
    connections: Vec<RawConnection>,
}

#[derive(Deserialize)]
struct RawConnection {
    #[serde(rename = "@startElement")]
    start_element: Option<String>,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement")]
    end_element: Option<String>,
    #[serde(rename = "@endConnector")]
    end_connector: String,
}

#[derive(Deserialize)]
struct RawBindings {
    #[serde(rename = "ssd:ParameterBinding", default)]
    bindings: Vec<RawBinding>,
}

#[derive(Deserialize)]
struct RawBinding {
    #[serde(rename = "@source")]
    source: Option<String>,
    #[serde(rename = "@prefix")]
    prefix: Option<String>,
    #[serde(rename = "ssd:ParameterValues")]
    values: Option<RawInlineValues>,
}

#[derive(Deserialize)]
struct RawInlineValues {
    #[serde(rename = "ssv:ParameterSet")]
    set: RawParameterSet,
}

#[derive(Deserialize)]
struct RawDefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    stop_time: Option<f64>,
    #[serde(rename = "ssd:Annotations", default)]
    annotations: Vec<RawAnnotations>,
}

#[derive(Deserialize)]
struct RawAnnotations {
    #[serde(rename = "ssc:Annotation", default)]
    annotations: Vec<RawAnnotation>,
}

#[derive(Deserialize)]
struct RawAnnotation {
    #[serde(rename = "osp:Algorithm")]
    algorithm: Option<RawOspAlgorithm>,
}

#[derive(Deserialize)]
struct RawOspAlgorithm {
    #[serde(rename = "osp:FixedStepAlgorithm")]
    fixed_step: Option<RawFixedStep>,
}

#[derive(Deserialize)]
struct RawFixedStep {
    #[serde(rename = "@baseStepSize")]
    base_step_size: Option<f64>,
}

#[derive(Deserialize)]
struct RawParameterSet {
    #[serde(rename = "ssv:Parameters")]
    parameters: Option<RawParameters>,
}

#[derive(Deserialize)]
struct RawParameters {
    #[serde(rename = "ssv:Parameter", default)]
    parameters: Vec<RawParameter>,
}

#[derive(Deserialize)]
struct RawParameter {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Real")]
    real: Option<RawParamValue>,
    #[serde(rename = "ssv:Integer")]
    integer: Option<RawParamValue>,
    #[serde(rename = "ssv:Boolean")]
    boolean: Option<RawParamValue>,
    #[serde(rename = "ssv:String")]
    string: Option<RawParamValue>,
    #[serde(rename = "ssv:Enumeration")]
    enumeration: Option<RawParamValue>,
}

#[derive(Deserialize)]
struct RawParamValue {
    #[serde(rename = "@value")]
    value: String,
    #[serde(rename = "@unit")]
    unit: Option<String>,
}
