//! The system resolved against its FMUs: every component's model description, every
//! connection and binding looked up by name, and what is wrong with them ([`Finding`]s).

use std::fmt;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport as _;

use crate::error::{io, Error};
use crate::model_description::{Causality, ModelDescription, Storage, VarType, Variable};
use crate::ssp::{parse_bool, read_ssv_file, ParamValue, ParameterSet, SystemStructure};

/// A value to set on an FMU variable, in its storage type.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => write!(f, "{s:?}"),
        }
    }
}

/// One FMU instance of the system.
pub struct Component {
    pub name: String,
    pub source: PathBuf,
    pub md: ModelDescription,
    /// The unpacked FMU (its folder lives as long as this does).
    pub import: Fmi2Import,
}

/// A variable of a component: (component index, variable index in its model description).
pub type VarRef = (usize, usize);

/// A connection resolved to variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Link {
    pub from: VarRef,
    pub to: VarRef,
}

/// A value bound to a variable before initialization, with where it came from.
#[derive(Clone, Debug)]
pub struct Assignment {
    pub var: VarRef,
    pub value: Value,
    pub origin: String,
}

/// A defect `check` reports; `blocking` ones also stop `run`.
#[derive(Clone, Debug, PartialEq)]
pub struct Finding {
    /// `component.variable` (or the component alone).
    pub subject: String,
    pub message: String,
    pub blocking: bool,
}

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.subject, self.message)
    }
}

/// The system with its FMUs unpacked and their model descriptions read.
pub struct System {
    pub structure: SystemStructure,
    pub components: Vec<Component>,
    pub links: Vec<Link>,
    /// In the order they are applied: system-level sets, component-level sets, `--ssv` files,
    /// `--set`; a later value for the same variable replaces the earlier one in place.
    pub assignments: Vec<Assignment>,
    /// What is wrong with the connections and bindings.
    pub findings: Vec<Finding>,
}

impl System {
    /// Reads the SSP or SSD, unpacks every FMU and resolves connections and bindings, then
    /// the extra `.ssv` files and `--set COMPONENT.VARIABLE=VALUE`. An extra set is
    /// `FILE` (system level: names `component.variable`) or `COMPONENT=FILE` (bound to that
    /// component: names as in its FMU).
    pub fn load(path: &Path, extra_ssv: &[String], sets: &[String]) -> Result<System, Error> {
        let structure = SystemStructure::open(path)?;
        let mut components = Vec::new();
        for decl in &structure.components {
            let import: Fmi2Import = fmi::import::from_path(&decl.source).map_err(|e| {
                Error::Model(format!(
                    "{}: cannot load {}: {e}",
                    decl.name,
                    decl.source.display()
                ))
            })?;
            let md_path = import.archive_path().join("modelDescription.xml");
            let xml = std::fs::read_to_string(&md_path).map_err(|e| io(md_path.display(), e))?;
            let md =
                ModelDescription::parse(&xml, &format!("{}: modelDescription.xml", decl.name))?;
            components.push(Component {
                name: decl.name.clone(),
                source: decl.source.clone(),
                md,
                import,
            });
        }
        let mut system = System {
            structure,
            components,
            links: Vec::new(),
            assignments: Vec::new(),
            findings: Vec::new(),
        };
        system.resolve_connectors();
        system.resolve_connections();
        let system_sets = system.structure.system_bindings.clone();
        for set in &system_sets {
            system.bind_system_set(set);
        }
        for c in 0..system.components.len() {
            for set in system.structure.components[c].bindings.clone() {
                for p in &set.parameters {
                    let name = format!("{}{}", set.prefix, p.name);
                    system.bind(c, &name, &p.value, &set.origin);
                }
            }
        }
        for arg in extra_ssv {
            let target = arg
                .split_once('=')
                .and_then(|(c, file)| Some((system.component_index(c)?, file)));
            match target {
                Some((ci, file)) => {
                    let set = read_ssv_file(Path::new(file))?;
                    for p in &set.parameters {
                        system.bind(ci, &p.name, &p.value, &set.origin);
                    }
                }
                None => system.bind_system_set(&read_ssv_file(Path::new(arg))?),
            }
        }
        for s in sets {
            system.apply_set(s)?;
        }
        Ok(system)
    }

    pub fn component_index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    pub fn variable(&self, v: VarRef) -> &Variable {
        &self.components[v.0].md.variables[v.1]
    }

    /// `component.variable`.
    pub fn var_name(&self, v: VarRef) -> String {
        format!("{}.{}", self.components[v.0].name, self.variable(v).name)
    }

    /// Looks `component.variable` up (the component name is the text before the first dot).
    pub fn find(&self, qualified: &str) -> Result<VarRef, String> {
        let (c, v) = qualified
            .split_once('.')
            .ok_or_else(|| format!("{qualified:?} is not COMPONENT.VARIABLE"))?;
        let ci = self.component_index(c).ok_or_else(|| {
            let names: Vec<&str> = self.components.iter().map(|c| c.name.as_str()).collect();
            format!(
                "{qualified}: no component {c:?} (the system has {})",
                names.join(", ")
            )
        })?;
        let md = &self.components[ci].md;
        let vi = md.index_of(v).ok_or_else(|| {
            format!(
                "{qualified}: {c}'s FMU {} has no variable {v:?}",
                md.model_name
            )
        })?;
        Ok((ci, vi))
    }

    /// Every output of every component, in declaration order.
    pub fn all_outputs(&self) -> Vec<VarRef> {
        let mut out = Vec::new();
        for (ci, c) in self.components.iter().enumerate() {
            for (vi, v) in c.md.variables.iter().enumerate() {
                if v.causality == Causality::Output && v.var_type.storage() != Storage::String {
                    out.push((ci, vi));
                }
            }
        }
        out
    }

    fn finding(&mut self, subject: String, message: String, blocking: bool) {
        self.findings.push(Finding {
            subject,
            message,
            blocking,
        });
    }

    /// Each connector the SSD declares exists in the FMU, with its kind, type and unit.
    fn resolve_connectors(&mut self) {
        let mut found = Vec::new();
        for (ci, decl) in self.structure.components.iter().enumerate() {
            let md = &self.components[ci].md;
            for k in &decl.connectors {
                let subject = format!("{}.{}", decl.name, k.name);
                let Some(v) = md.variable(&k.name) else {
                    let m = format!(
                        "the SSD declares this connector, but {} has no such variable",
                        md.model_name
                    );
                    found.push((subject, m, true));
                    continue;
                };
                if k.kind != v.causality.as_str() {
                    let m = format!(
                        "the SSD declares kind {}, the FMU causality {}",
                        k.kind,
                        v.causality.as_str()
                    );
                    found.push((subject.clone(), m, false));
                }
                if let Some(t) = &k.type_name {
                    if t != v.var_type.name() {
                        let m = format!("the SSD declares type {t}, the FMU {}", v.var_type.name());
                        found.push((subject.clone(), m, false));
                    }
                }
                if k.unit.is_some() && k.unit != v.unit {
                    let m = format!(
                        "the SSD declares unit {}, the FMU {}",
                        show_unit(&k.unit),
                        show_unit(&v.unit)
                    );
                    found.push((subject, m, false));
                }
            }
        }
        for (s, m, b) in found {
            self.finding(s, m, b);
        }
    }

    /// Each connection joins an output to an input of the same type and unit; each input has
    /// at most one source.
    fn resolve_connections(&mut self) {
        let connections = self.structure.connections.clone();
        for c in &connections {
            let from = self.find(&format!("{}.{}", c.start_element, c.start_connector));
            let to = self.find(&format!("{}.{}", c.end_element, c.end_connector));
            let label = format!(
                "connection {}.{} -> {}.{}",
                c.start_element, c.start_connector, c.end_element, c.end_connector
            );
            let (from, to) = match (from, to) {
                (Ok(f), Ok(t)) => (f, t),
                (f, t) => {
                    for (end, r) in [(&c.start_element, f), (&c.end_element, t)] {
                        if let Err(m) = r {
                            let subject = m.split(':').next().unwrap_or(end).to_string();
                            self.finding(subject, format!("{label}: {}", tail(&m)), true);
                        }
                    }
                    continue;
                }
            };
            let (vf, vt) = (self.variable(from).clone(), self.variable(to).clone());
            let to_name = self.var_name(to);
            let mut blocking = Vec::new();
            if vf.causality != Causality::Output {
                blocking.push(format!(
                    "starts at causality {}, not output",
                    vf.causality.as_str()
                ));
            }
            if vt.causality != Causality::Input {
                blocking.push(format!(
                    "ends at causality {}, not input",
                    vt.causality.as_str()
                ));
            }
            if vf.var_type.storage() != vt.var_type.storage()
                || vf.var_type.name() != vt.var_type.name()
            {
                blocking.push(format!(
                    "joins type {} to type {}",
                    vf.var_type.name(),
                    vt.var_type.name()
                ));
            }
            if vf.var_type.storage() == Storage::String {
                blocking.push("joins Strings, which ssprun does not exchange".to_string());
            }
            for m in blocking {
                self.finding(to_name.clone(), format!("{label} {m}"), true);
            }
            if vf.unit != vt.unit {
                let m = format!(
                    "{label} joins unit {} to unit {}",
                    show_unit(&vf.unit),
                    show_unit(&vt.unit)
                );
                self.finding(to_name.clone(), m, false);
            }
            if let Some(other) = self.links.iter().find(|l| l.to == to) {
                let m = format!(
                    "{label}: the input is already fed by {}",
                    self.var_name(other.from)
                );
                self.finding(to_name, m, true);
                continue;
            }
            self.links.push(Link { from, to });
        }
    }

    fn bind_system_set(&mut self, set: &ParameterSet) {
        for p in &set.parameters {
            let name = format!("{}{}", set.prefix, p.name);
            match name
                .split_once('.')
                .and_then(|(c, v)| Some((self.component_index(c)?, v)))
            {
                Some((ci, v)) => self.bind(ci, v, &p.value, &set.origin),
                None => self.finding(
                    name.clone(),
                    format!(
                        "bound by {}, but no component is called {:?}",
                        set.origin,
                        name.split('.').next().unwrap_or("")
                    ),
                    true,
                ),
            }
        }
    }

    /// Binds `value` to `component.name`, or records why it cannot be.
    fn bind(&mut self, ci: usize, name: &str, value: &ParamValue, origin: &str) {
        let subject = format!("{}.{}", self.components[ci].name, name);
        let md = &self.components[ci].md;
        let Some(vi) = md.index_of(name) else {
            let m = format!(
                "bound by {origin}, but {}'s FMU {} has no such variable",
                self.components[ci].name, md.model_name
            );
            return self.finding(subject, m, true);
        };
        let var = &md.variables[vi];
        match convert(var, value) {
            Ok(value) => {
                if let Some(m) = settable(var) {
                    return self.finding(subject, format!("bound by {origin}, but {m}"), true);
                }
                self.assign((ci, vi), value, origin.to_string());
            }
            Err(m) => self.finding(subject, format!("bound by {origin}: {m}"), true),
        }
    }

    fn assign(&mut self, var: VarRef, value: Value, origin: String) {
        let a = Assignment { var, value, origin };
        match self.assignments.iter_mut().find(|x| x.var == var) {
            Some(old) => *old = a,
            None => self.assignments.push(a),
        }
    }

    /// `--set COMPONENT.VARIABLE=VALUE`: VALUE is parsed as the variable's type; an
    /// Enumeration takes an item name (or its number).
    fn apply_set(&mut self, text: &str) -> Result<(), Error> {
        let (name, value) = text.split_once('=').ok_or_else(|| {
            Error::Usage(format!("--set {text:?}: expected COMPONENT.VARIABLE=VALUE"))
        })?;
        let var = self
            .find(name.trim())
            .map_err(|m| Error::Usage(format!("--set: {m}")))?;
        let v = self.variable(var);
        let value =
            parse_value(v, value.trim()).map_err(|m| Error::Usage(format!("--set {name}: {m}")))?;
        if let Some(m) = settable(v) {
            return Err(Error::Usage(format!("--set {name}: {m}")));
        }
        self.assign(var, value, "--set".into());
        Ok(())
    }
}

/// Why a variable cannot be set before initialization, if it cannot.
fn settable(v: &Variable) -> Option<String> {
    match v.causality {
        Causality::Parameter | Causality::Input => None,
        c if v.variability == "constant" => Some(format!("it is a constant {}", c.as_str())),
        c => Some(format!("it is a {}, which cannot be set", c.as_str())),
    }
}

fn show_unit(u: &Option<String>) -> &str {
    u.as_deref().unwrap_or("(none)")
}

fn tail(m: &str) -> &str {
    m.split_once(": ").map_or(m, |(_, t)| t)
}

/// An SSV value as the variable's type (Integers widen to Real; Enumeration names resolve).
fn convert(var: &Variable, value: &ParamValue) -> Result<Value, String> {
    let mismatch = || {
        format!(
            "a {} value for a {} variable",
            kind(value),
            var.var_type.name()
        )
    };
    Ok(match (&var.var_type, value) {
        (VarType::Real, ParamValue::Real(x)) => Value::Real(*x),
        (VarType::Real, ParamValue::Integer(i)) => Value::Real(f64::from(*i)),
        (VarType::Integer, ParamValue::Integer(i)) => Value::Integer(*i),
        (VarType::Enumeration { items, .. }, ParamValue::Integer(i)) => {
            if !items.iter().any(|it| it.value == *i) {
                return Err(format!("{i} is no item of {}", item_list(var)));
            }
            Value::Integer(*i)
        }
        (VarType::Enumeration { .. }, ParamValue::Enumeration(name)) => {
            Value::Integer(enum_item(var, name)?)
        }
        (VarType::Boolean, ParamValue::Boolean(b)) => Value::Boolean(*b),
        (VarType::String, ParamValue::String(s)) => Value::String(s.clone()),
        _ => return Err(mismatch()),
    })
}

fn kind(value: &ParamValue) -> &'static str {
    match value {
        ParamValue::Real(_) => "Real",
        ParamValue::Integer(_) => "Integer",
        ParamValue::Boolean(_) => "Boolean",
        ParamValue::String(_) => "String",
        ParamValue::Enumeration(_) => "Enumeration",
    }
}

fn item_list(var: &Variable) -> String {
    match &var.var_type {
        VarType::Enumeration {
            declared_type,
            items,
        } => {
            let names: Vec<String> = items
                .iter()
                .map(|i| format!("{} ({})", i.name, i.value))
                .collect();
            format!("{declared_type}: {}", names.join(", "))
        }
        _ => String::new(),
    }
}

fn enum_item(var: &Variable, name: &str) -> Result<i32, String> {
    let VarType::Enumeration { items, .. } = &var.var_type else {
        return Err(format!("{} is not an Enumeration", var.name));
    };
    items
        .iter()
        .find(|i| i.name == name)
        .map(|i| i.value)
        .ok_or_else(|| format!("{name:?} is no item of {}", item_list(var)))
}

/// Parses command-line text as the variable's type.
pub fn parse_value(var: &Variable, text: &str) -> Result<Value, String> {
    let what = |t: &str| format!("{text:?} is not a {t}");
    Ok(match &var.var_type {
        VarType::Real => Value::Real(text.parse().map_err(|_| what("Real"))?),
        VarType::Integer => Value::Integer(text.parse().map_err(|_| what("Integer"))?),
        VarType::Boolean => {
            Value::Boolean(parse_bool(text).ok_or_else(|| what("Boolean (true or false)"))?)
        }
        VarType::String => Value::String(text.to_string()),
        VarType::Enumeration { .. } => match text.parse::<i32>() {
            Ok(i) => convert(var, &ParamValue::Integer(i))?,
            Err(_) => Value::Integer(enum_item(var, text)?),
        },
    })
}
