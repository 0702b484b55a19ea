//! Writes `modelDescription.xml` from the variable table, and derives the GUID from it.
//!
//! The GUID is a UUIDv5 of the description written with an empty `guid` attribute, so it
//! changes whenever anything in the interface changes and is the same on every build.

use std::fmt::Write as _;

use crate::logging::CATEGORIES;
use crate::model::ModelInfo;
use crate::variables::{Causality, Dependencies, Initial, VarType, VariableTable};

/// A unit of the `UnitDefinitions`: SI base-unit exponents and an optional display unit.
struct UnitDef {
    name: &'static str,
    /// (exponent name, exponent): kg, m, s, A, K, mol, cd, rad.
    base: &'static [(&'static str, i32)],
    display: Option<(&'static str, f64)>,
}

const DEG_PER_RAD: f64 = 57.29577951308232;

/// Every unit a model may use. A unit not listed here is a programming error caught by the
/// model-description test of each FMU crate.
const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "rad",
        base: &[("rad", 1)],
        display: Some(("deg", DEG_PER_RAD)),
    },
    UnitDef {
        name: "rad/s",
        base: &[("s", -1), ("rad", 1)],
        display: Some(("deg/s", DEG_PER_RAD)),
    },
    UnitDef {
        name: "rad/s2",
        base: &[("s", -2), ("rad", 1)],
        display: Some(("deg/s2", DEG_PER_RAD)),
    },
    UnitDef {
        name: "rad/s3",
        base: &[("s", -3), ("rad", 1)],
        display: Some(("deg/s3", DEG_PER_RAD)),
    },
    UnitDef {
        name: "N.m",
        base: &[("kg", 1), ("m", 2), ("s", -2)],
        display: None,
    },
    UnitDef {
        name: "N.m/s",
        base: &[("kg", 1), ("m", 2), ("s", -3)],
        display: None,
    },
    UnitDef {
        name: "kg.m2",
        base: &[("kg", 1), ("m", 2)],
        display: None,
    },
    UnitDef {
        name: "N",
        base: &[("kg", 1), ("m", 1), ("s", -2)],
        display: None,
    },
    UnitDef {
        name: "kg",
        base: &[("kg", 1)],
        display: None,
    },
    UnitDef {
        name: "m",
        base: &[("m", 1)],
        display: None,
    },
    // Rotor coefficients: thrust k_F w^2 and drag k_M w^2 with w in rad/s.
    UnitDef {
        name: "N.s2/rad2",
        base: &[("kg", 1), ("m", 1), ("rad", -2)],
        display: None,
    },
    UnitDef {
        name: "N.m.s2/rad2",
        base: &[("kg", 1), ("m", 2), ("rad", -2)],
        display: None,
    },
    UnitDef {
        name: "s",
        base: &[("s", 1)],
        display: None,
    },
    UnitDef {
        name: "1/s",
        base: &[("s", -1)],
        display: None,
    },
    UnitDef {
        name: "Hz",
        base: &[("s", -1)],
        display: None,
    },
];

fn unit_def(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}

/// Escapes a string for an XML attribute value. Tab, newline and carriage return are written
/// as references (an attribute would otherwise normalize them to spaces); [`check_text`] has
/// refused every other control character, which XML 1.0 forbids even as a reference.
fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c if c.is_ascii() && !c.is_ascii_control() => o.push(c),
            c => {
                let _ = write!(o, "&#{};", c as u32);
            }
        }
    }
    o
}

/// Refuses text that XML 1.0 cannot carry: control characters other than tab, newline and
/// carriage return, and the non-characters U+FFFE and U+FFFF.
fn check_text(what: &str, s: &str) -> Result<(), String> {
    match s.chars().find(|&c| {
        ((c as u32) < 0x20 && !matches!(c, '\t' | '\n' | '\r'))
            || c == '\u{fffe}'
            || c == '\u{ffff}'
    }) {
        Some(c) => Err(format!(
            "{what} contains U+{:04X}, which XML 1.0 cannot carry",
            c as u32
        )),
        None => Ok(()),
    }
}

/// Shortest decimal that reads back to the same f64 (Rust's `Display` for f64 does this), in
/// the xs:double lexical space: `INF`, `-INF` and `NaN` for the special values.
fn num(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "INF" } else { "-INF" }.into();
    }
    let s = format!("{x}");
    if s.contains('.') || s.contains('e') {
        s
    } else {
        format!("{s}.0")
    }
}

/// Every text of the interface, checked before anything is written.
fn check_texts(info: &ModelInfo, table: &VariableTable) -> Result<(), String> {
    check_text("modelName", info.model_name)?;
    check_text("modelIdentifier", info.model_identifier)?;
    check_text("description", info.description)?;
    check_text("version", info.version)?;
    for v in &table.variables {
        check_text(&format!("variable name {:?}", v.name), &v.name)?;
        check_text(&format!("description of {}", v.name), &v.description)?;
    }
    for t in &table.enum_types {
        check_text(&format!("type {}", t.name), t.name)?;
        check_text(&format!("description of type {}", t.name), t.description)?;
        for (n, d) in t.items {
            check_text(&format!("item {n} of {}", t.name), n)?;
            check_text(&format!("description of item {n} of {}", t.name), d)?;
        }
    }
    Ok(())
}

/// The model description for a table, with the given GUID.
pub fn write(info: &ModelInfo, table: &VariableTable, guid: &str) -> Result<String, String> {
    check_texts(info, table)?;
    let mut x = String::with_capacity(32 * 1024);
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" \
         version=\"{}\" generationTool=\"fmi2-export (Rust)\" variableNamingConvention=\"structured\">",
        esc(info.model_name),
        esc(guid),
        esc(info.description),
        esc(info.version)
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" \
         canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" \
         maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" \
         canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" \
         providesDirectionalDerivative=\"false\"/>",
        esc(info.model_identifier)
    );

    // Units, in the order of first use.
    let mut used: Vec<&'static UnitDef> = Vec::new();
    for v in &table.variables {
        if let Some(u) = v.unit() {
            let def = unit_def(u).ok_or_else(|| {
                format!(
                    "variable {}: unit {u} has no definition in fmi2-export",
                    v.name
                )
            })?;
            if !used.iter().any(|d| d.name == def.name) {
                used.push(def);
            }
        }
    }
    if !used.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in &used {
            let _ = write!(x, "    <Unit name=\"{}\">\n      <BaseUnit", esc(u.name));
            for (k, e) in u.base {
                let _ = write!(x, " {k}=\"{e}\"");
            }
            x.push_str("/>\n");
            if let Some((d, f)) = u.display {
                let _ = writeln!(
                    x,
                    "      <DisplayUnit name=\"{}\" factor=\"{}\"/>",
                    esc(d),
                    num(f)
                );
            }
            x.push_str("    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n");
    }

    if !table.enum_types.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for t in &table.enum_types {
            let _ = writeln!(
                x,
                "    <SimpleType name=\"{}\" description=\"{}\">\n      <Enumeration>",
                esc(t.name),
                esc(t.description)
            );
            for (i, (n, d)) in t.items.iter().enumerate() {
                let _ = writeln!(
                    x,
                    "        <Item name=\"{}\" value=\"{}\" description=\"{}\"/>",
                    esc(n),
                    i + 1,
                    esc(d)
                );
            }
            x.push_str("      </Enumeration>\n    </SimpleType>\n");
        }
        x.push_str("  </TypeDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for (name, desc) in CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{}\" description=\"{}\"/>",
            esc(name),
            esc(desc)
        );
    }
    x.push_str("  </LogCategories>\n");

    let de = &info.default_experiment;
    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        num(de.start_time),
        num(de.stop_time),
        num(de.step_size)
    );

    x.push_str("  <ModelVariables>\n");
    for (i, v) in table.variables.iter().enumerate() {
        let _ = write!(
            x,
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" \
             causality=\"{}\" variability=\"{}\"",
            esc(&v.name),
            i,
            esc(&v.description),
            v.causality.as_str(),
            v.variability.as_str()
        );
        if let Some(init) = v.initial {
            let _ = write!(x, " initial=\"{}\"", init.as_str());
        }
        x.push_str(">\n      ");
        let has_start = v.causality == Causality::Input || v.initial == Some(Initial::Exact);
        match &v.ty {
            VarType::Real {
                unit,
                min,
                max,
                start,
                ..
            } => {
                x.push_str("<Real");
                if let Some(u) = unit {
                    let _ = write!(x, " unit=\"{}\"", esc(u));
                    if let Some((d, _)) = unit_def(u).and_then(|d| d.display) {
                        let _ = write!(x, " displayUnit=\"{}\"", esc(d));
                    }
                }
                if let Some(m) = min {
                    let _ = write!(x, " min=\"{}\"", num(*m));
                }
                if let Some(m) = max {
                    let _ = write!(x, " max=\"{}\"", num(*m));
                }
                if has_start {
                    let _ = write!(x, " start=\"{}\"", num(start.unwrap_or(0.0)));
                }
                x.push_str("/>\n");
            }
            VarType::Integer { min, max, start } => {
                x.push_str("<Integer");
                if let Some(m) = min {
                    let _ = write!(x, " min=\"{m}\"");
                }
                if let Some(m) = max {
                    let _ = write!(x, " max=\"{m}\"");
                }
                if has_start {
                    let _ = write!(x, " start=\"{}\"", start.unwrap_or(0));
                }
                x.push_str("/>\n");
            }
            VarType::Enumeration { ty, start } => {
                let _ = write!(x, "<Enumeration declaredType=\"{}\"", esc(ty.name));
                if has_start {
                    let _ = write!(x, " start=\"{}\"", start.unwrap_or(1));
                }
                x.push_str("/>\n");
            }
        }
        x.push_str("    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    // ModelStructure: indices are 1-based positions in ModelVariables.
    let index_of = |name: &str| -> Option<usize> {
        table
            .variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i + 1)
    };
    let inputs: Vec<usize> = table
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(i, _)| i + 1)
        .collect();
    x.push_str("  <ModelStructure>\n");
    let outputs: Vec<(usize, &crate::variables::Variable)> = table
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    // Each output's direct dependencies on inputs, as 1-based indices.
    let mut output_deps: Vec<(usize, Vec<usize>)> = Vec::with_capacity(outputs.len());
    for (i, v) in &outputs {
        let deps: Vec<usize> = match &v.dependencies {
            Dependencies::None => vec![],
            Dependencies::AllInputs => inputs.clone(),
            Dependencies::Inputs(names) => {
                let mut d = Vec::new();
                for n in names {
                    d.push(index_of(n).ok_or_else(|| {
                        format!("output {} depends on unknown variable {n}", v.name)
                    })?);
                }
                d.sort_unstable();
                d
            }
        };
        output_deps.push((*i, deps));
    }
    let list = |deps: &[usize]| {
        deps.iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    if !output_deps.is_empty() {
        x.push_str("    <Outputs>\n");
        for (i, deps) in &output_deps {
            if deps.is_empty() {
                let _ = writeln!(x, "      <Unknown index=\"{i}\" dependencies=\"\"/>");
            } else {
                let kinds = vec!["dependent"; deps.len()].join(" ");
                let _ = writeln!(
                    x,
                    "      <Unknown index=\"{i}\" dependencies=\"{}\" dependenciesKind=\"{kinds}\"/>",
                    list(deps)
                );
            }
        }
        x.push_str("    </Outputs>\n");
    }
    // InitialUnknowns: every calculated output. At initialization an output depends on the
    // inputs it depends on in a step and on the parameters (the initial state, the model's
    // constants); listing them, rather than omitting the attribute ("depends on every known",
    // inputs included), tells a master such as OMSimulator that the plant's measured outputs
    // close no algebraic loop with the controller.
    let parameters: Vec<usize> = table
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Parameter)
        .map(|(i, _)| i + 1)
        .collect();
    let initial_unknowns: Vec<(usize, Vec<usize>)> = output_deps
        .iter()
        .filter(|(i, _)| matches!(table.variables[i - 1].initial, Some(Initial::Calculated)))
        .map(|(i, deps)| {
            let mut d: Vec<usize> = deps.iter().chain(&parameters).copied().collect();
            d.sort_unstable();
            (*i, d)
        })
        .collect();
    if !initial_unknowns.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for (i, deps) in &initial_unknowns {
            let _ = writeln!(
                x,
                "      <Unknown index=\"{i}\" dependencies=\"{}\"/>",
                list(deps)
            );
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    Ok(x)
}

/// The GUID of a model: a UUIDv5 (URL namespace) of its description written with `guid=""`.
pub fn guid(info: &ModelInfo, table: &VariableTable) -> Result<String, String> {
    let blank = write(info, table, "")?;
    let id = uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_URL, blank.as_bytes());
    Ok(format!("{{{id}}}"))
}

/// The complete model description, with its GUID filled in.
pub fn generate(info: &ModelInfo, table: &VariableTable) -> Result<String, String> {
    let g = guid(info, table)?;
    write(info, table, &g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::DefaultExperiment;
    use crate::variables::{ParamBounds, TableBuilder};

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Demo",
            model_identifier: "demo",
            description: "a <demo> & more",
            version: "0.1.0",
            guid: "",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 50.0,
                step_size: 1e-3,
            },
        }
    }

    #[test]
    fn guid_follows_the_interface() {
        let mut b = TableBuilder::new();
        b.real_input("u", "N.m", 0.0, 1e6, "");
        b.real_output("y", "rad", Dependencies::AllInputs, "");
        let t1 = b.finish();
        let mut b = TableBuilder::new();
        b.real_input("u", "N.m", 0.0, 1e6, "");
        b.real_output("y", "rad/s", Dependencies::AllInputs, "");
        let t2 = b.finish();
        let g1 = guid(&info(), &t1).unwrap();
        assert_eq!(g1, guid(&info(), &t1).unwrap(), "reproducible");
        assert_ne!(
            g1,
            guid(&info(), &t2).unwrap(),
            "a unit change changes the GUID"
        );
        let xml = generate(&info(), &t1).unwrap();
        assert!(xml.contains(&format!("guid=\"{g1}\"")));
        assert!(xml.contains("a &lt;demo&gt; &amp; more"));
        assert!(xml
            .contains("<Unknown index=\"2\" dependencies=\"1\" dependenciesKind=\"dependent\"/>"));
        assert!(!xml.contains("generationDateAndTime"));
    }

    #[test]
    fn unknown_units_are_refused() {
        let mut b = TableBuilder::new();
        b.real_parameter("x", "furlong", 1.0, ParamBounds::Any, "");
        let err = generate(&info(), &b.finish()).unwrap_err();
        assert!(err.contains("furlong"));
    }
}
