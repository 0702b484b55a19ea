//! The FMI 2.0 model description, read in full with `serde-xml-rs`.
//!
//! The `fmi` crate parses the file too (it needs the GUID and the model identifier to
//! instantiate), but its schema keeps neither the Enumeration items nor String starts, which
//! `info`, `check` and `--set controller.mode=reduced` need; so the variables, types,
//! dependencies and default experiment come from here.

use std::collections::HashMap;

use serde::Deserialize;

use crate::error::Error;

/// What a variable is for, as the model description declares it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    fn parse(s: Option<&str>) -> Result<Causality, String> {
        Ok(match s.unwrap_or("local") {
            "parameter" => Causality::Parameter,
            "calculatedParameter" => Causality::CalculatedParameter,
            "input" => Causality::Input,
            "output" => Causality::Output,
            "local" => Causality::Local,
            "independent" => Causality::Independent,
            other => return Err(format!("unknown causality {other:?}")),
        })
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// One item of an Enumeration type.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumItem {
    pub name: String,
    pub value: i32,
    pub description: Option<String>,
}

/// The type of a variable; Enumerations carry their items (from the declared type).
#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration {
        declared_type: String,
        items: Vec<EnumItem>,
    },
}

impl VarType {
    pub fn name(&self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration { .. } => "Enumeration",
        }
    }

    /// The FMI call family that reads and writes it (Enumerations go through Integer).
    pub fn storage(&self) -> Storage {
        match self {
            VarType::Real => Storage::Real,
            VarType::Integer | VarType::Enumeration { .. } => Storage::Integer,
            VarType::Boolean => Storage::Boolean,
            VarType::String => Storage::String,
        }
    }
}

/// Which `fmi2Get*`/`fmi2Set*` family a variable uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Storage {
    Real,
    Integer,
    Boolean,
    String,
}

/// One scalar variable.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: String,
    pub var_type: VarType,
    /// The unit, from the variable or else from its declared type.
    pub unit: Option<String>,
    /// The start value as written in the file.
    pub start: Option<String>,
    /// For outputs: the 0-based indices of the variables this output depends on directly;
    /// `None` when ModelStructure lists no dependencies (then it depends on every input).
    pub dependencies: Option<Vec<usize>>,
}

/// The default experiment of the model description.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
}

/// What the master needs of a model description.
#[derive(Clone, Debug)]
pub struct ModelDescription {
    pub model_name: String,
    pub guid: String,
    pub fmi_version: String,
    pub model_identifier: String,
    pub variables: Vec<Variable>,
    pub default_experiment: DefaultExperiment,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    /// Parses `modelDescription.xml`; `origin` names the file in error messages.
    pub fn parse(xml: &str, origin: &str) -> Result<ModelDescription, Error> {
        let bad = |what: String| Error::Model(format!("{origin}: {what}"));
        let raw: RawModelDescription =
            serde_xml_rs::from_str(xml).map_err(|e| bad(format!("unreadable XML: {e}")))?;
        if raw.fmi_version != "2.0" {
            return Err(bad(format!(
                "fmiVersion {:?}: only FMI 2.0 is supported",
                raw.fmi_version
            )));
        }
        let cs = raw
            .co_simulation
            .ok_or_else(|| bad("no <CoSimulation> element: not a co-simulation FMU".into()))?;
        let types: HashMap<&str, &RawSimpleType> = raw
            .type_definitions
            .iter()
            .flat_map(|t| t.simple_types.iter())
            .map(|t| (t.name.as_str(), t))
            .collect();
        let mut variables = Vec::with_capacity(raw.model_variables.variables.len());
        for v in &raw.model_variables.variables {
            let causality = Causality::parse(v.causality.as_deref())
                .map_err(|e| bad(format!("variable {}: {e}", v.name)))?;
            let declared = |t: &Option<String>| t.as_deref().and_then(|n| types.get(n)).copied();
            let (var_type, unit, start) = if let Some(r) = &v.real {
                let unit = r.unit.clone().or_else(|| {
                    declared(&r.declared_type).and_then(|t| t.real.as_ref()?.unit.clone())
                });
                (VarType::Real, unit, r.start.clone())
            } else if let Some(i) = &v.integer {
                (VarType::Integer, None, i.start.clone())
            } else if let Some(b) = &v.boolean {
                (VarType::Boolean, None, b.start.clone())
            } else if let Some(s) = &v.string {
                (VarType::String, None, s.start.clone())
            } else if let Some(e) = &v.enumeration {
                let t = declared(&e.declared_type).ok_or_else(|| {
                    bad(format!(
                        "variable {}: Enumeration type {:?} is not declared",
                        v.name, e.declared_type
                    ))
                })?;
                let items = t
                    .enumeration
                    .as_ref()
                    .ok_or_else(|| bad(format!("type {} is not an Enumeration", t.name)))?
                    .items
                    .iter()
                    .map(|i| EnumItem {
                        name: i.name.clone(),
                        value: i.value,
                        description: i.description.clone(),
                    })
                    .collect();
                let var_type = VarType::Enumeration {
                    declared_type: t.name.clone(),
                    items,
                };
                (var_type, None, e.start.clone())
            } else {
                return Err(bad(format!("variable {} has no type element", v.name)));
            };
            variables.push(Variable {
                name: v.name.clone(),
                value_reference: v.value_reference,
                description: v.description.clone(),
                causality,
                variability: v.variability.clone().unwrap_or_else(|| "continuous".into()),
                var_type,
                unit,
                start,
                dependencies: None,
            });
        }
        let outputs = raw
            .model_structure
            .and_then(|s| s.outputs)
            .map(|o| o.unknowns)
            .unwrap_or_default();
        for u in outputs {
            let n = variables.len();
            let index = u.index.checked_sub(1).filter(|&i| i < n).ok_or_else(|| {
                bad(format!(
                    "ModelStructure/Outputs: index {} out of range",
                    u.index
                ))
            })?;
            if let Some(deps) = u.dependencies {
                let parsed: Result<Vec<usize>, _> = deps
                    .split_whitespace()
                    .map(|d| match d.parse::<usize>() {
                        Ok(i) if (1..=n).contains(&i) => Ok(i - 1),
                        _ => Err(bad(format!(
                            "ModelStructure/Outputs: dependency {d:?} of index {} is no variable",
                            u.index
                        ))),
                    })
                    .collect();
                variables[index].dependencies = Some(parsed?);
            }
        }
        let by_name = variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let default_experiment = raw
            .default_experiment
            .map(|d| DefaultExperiment {
                start_time: d.start_time,
                stop_time: d.stop_time,
                step_size: d.step_size,
            })
            .unwrap_or_default();
        Ok(ModelDescription {
            model_name: raw.model_name,
            guid: raw.guid,
            fmi_version: raw.fmi_version,
            model_identifier: cs.model_identifier,
            variables,
            default_experiment,
            by_name,
        })
    }

    /// The index of the variable called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.index_of(name).map(|i| &self.variables[i])
    }

    /// The inputs output `index` depends on directly (every input when none are declared).
    pub fn output_dependencies(&self, index: usize) -> Vec<usize> {
        let inputs = || {
            self.variables
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == Causality::Input)
                .map(|(i, _)| i)
        };
        match &self.variables[index].dependencies {
            Some(d) => d
                .iter()
                .copied()
                .filter(|&i| self.variables[i].causality == Causality::Input)
                .collect(),
            None => inputs().collect(),
        }
    }
}

// ---- the XML as serde-xml-rs sees it (attributes are `@name`) ---------------------------

#[derive(Deserialize)]
struct RawModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<RawCoSimulation>,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: Option<RawTypeDefinitions>,
    #[serde(rename = "ModelVariables")]
    model_variables: RawModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: Option<RawModelStructure>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<RawDefaultExperiment>,
}

#[derive(Deserialize)]
struct RawCoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
}

#[derive(Deserialize)]
struct RawTypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    simple_types: Vec<RawSimpleType>,
}

#[derive(Deserialize)]
struct RawSimpleType {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Real")]
    real: Option<RawUnitOnly>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<RawEnumerationType>,
}

#[derive(Deserialize)]
struct RawUnitOnly {
    #[serde(rename = "@unit")]
    unit: Option<String>,
}

#[derive(Deserialize)]
struct RawEnumerationType {
    #[serde(rename = "Item", default)]
    items: Vec<RawItem>,
}

#[derive(Deserialize)]
struct RawItem {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@value")]
    value: i32,
    #[serde(rename = "@description")]
    description: Option<String>,
}

#[derive(Deserialize)]
struct RawModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<RawScalarVariable>,
}

#[derive(Deserialize)]
struct RawScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@causality")]
    causality: Option<String>,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "Real")]
    real: Option<RawTyped>,
    #[serde(rename = "Integer")]
    integer: Option<RawTyped>,
    #[serde(rename = "Boolean")]
    boolean: Option<RawTyped>,
    #[serde(rename = "String")]
    string: Option<RawTyped>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<RawTyped>,
}

#[derive(Deserialize)]
struct RawTyped {
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@start")]
    start: Option<String>,
}

#[derive(Deserialize)]
struct RawModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Option<RawUnknowns>,
}

#[derive(Deserialize)]
struct RawUnknowns {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<RawUnknown>,
}

#[derive(Deserialize)]
struct RawUnknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

#[derive(Deserialize)]
struct RawDefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    stop_time: Option<f64>,
    #[serde(rename = "@stepSize")]
    step_size: Option<f64>,
}
