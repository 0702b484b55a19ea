//! The parts of a `modelDescription.xml` the packager reads (with serde-xml-rs): the
//! identifier for the binary's name and the variables for the documentation.

use serde::Deserialize;

#[derive(Debug, Deserialize)]
pub struct ModelDescription {
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "@version", default)]
    pub version: String,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "TypeDefinitions", default)]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
}

#[derive(Debug, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
}

#[derive(Debug, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@stepSize")]
    pub step_size: Option<f64>,
}

#[derive(Debug, Deserialize, Default)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<SimpleType>,
}

#[derive(Debug, Deserialize)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<Enumeration>,
}

#[derive(Debug, Deserialize)]
pub struct Enumeration {
    #[serde(rename = "Item", default)]
    pub items: Vec<Item>,
}

#[derive(Debug, Deserialize)]
pub struct Item {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i32,
}

#[derive(Debug, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

#[derive(Debug, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "@causality", default)]
    pub causality: String,
    #[serde(rename = "Real")]
    pub real: Option<TypedAttrs>,
    #[serde(rename = "Integer")]
    pub integer: Option<TypedAttrs>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<TypedAttrs>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<TypedAttrs>,
}

#[derive(Debug, Deserialize, Default)]
pub struct TypedAttrs {
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub display_unit: Option<String>,
    #[serde(rename = "@start")]
    pub start: Option<String>,
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
}

impl ScalarVariable {
    /// (type name, attributes)
    pub fn typed(&self) -> (&'static str, &TypedAttrs) {
        static NONE: TypedAttrs = TypedAttrs {
            unit: None,
            display_unit: None,
            start: None,
            declared_type: None,
        };
        if let Some(a) = &self.real {
            ("Real", a)
        } else if let Some(a) = &self.integer {
            ("Integer", a)
        } else if let Some(a) = &self.boolean {
            ("Boolean", a)
        } else if let Some(a) = &self.enumeration {
            ("Enumeration", a)
        } else {
            ("?", &NONE)
        }
    }
}

pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    serde_xml_rs::from_str(xml).map_err(|e| format!("cannot parse the model description: {e}"))
}
