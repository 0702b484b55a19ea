//! The variable table: the one source of truth for a model's interface.
//!
//! A model declares its variables once, through [`TableBuilder`]; the same table drives the
//! value checks of `fmi2Set*`/`fmi2Get*`, the generated `modelDescription.xml`, its GUID and the
//! packaged documentation, so none of them can drift from another.
//!
//! Value references are the variables' positions in the table (0-based), unique across types.

use std::fmt::Write as _;

/// FMI 2.0 causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI 2.0 variability of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI 2.0 `initial` attribute; `None` in [`Variable::initial`] means "not written" (inputs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// An Enumeration type of the `TypeDefinitions`: items are numbered from 1 in the order given.
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    /// (item name, item description); item `i` (0-based) has the value `i + 1`.
    pub items: &'static [(&'static str, &'static str)],
}

impl EnumType {
    /// The item's name for a value, if the value is an item.
    pub fn item_name(&self, value: i32) -> Option<&'static str> {
        usize::try_from(value)
            .ok()
            .and_then(|v| v.checked_sub(1))
            .and_then(|i| self.items.get(i))
            .map(|(n, _)| *n)
    }

    /// "1 = paper, 2 = custom", for error messages.
    pub fn items_listing(&self) -> String {
        let mut s = String::new();
        for (i, (n, _)) in self.items.iter().enumerate() {
            if i > 0 {
                s.push_str(", ");
            }
            let _ = write!(s, "{} = {}", i + 1, n);
        }
        s
    }
}

/// The base type of a variable, with its type-specific attributes.
#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Real {
        unit: Option<&'static str>,
        /// Inclusive bounds written to the model description and enforced on set, exactly as
        /// written: a value the XML allows is accepted and no other.
        min: Option<f64>,
        max: Option<f64>,
        start: Option<f64>,
    },
    Integer {
        min: Option<i32>,
        max: Option<i32>,
        start: Option<i32>,
    },
    Enumeration {
        ty: &'static EnumType,
        start: Option<i32>,
    },
}

impl VarType {
    /// The FMI getter/setter family this variable is accessed through.
    pub fn access(&self) -> Access {
        match self {
            VarType::Real { .. } => Access::Real,
            VarType::Integer { .. } | VarType::Enumeration { .. } => Access::Integer,
        }
    }

    /// The start value as stored in the instance's value array (all types are held as f64;
    /// every i32 is exact in an f64).
    pub fn start_value(&self) -> f64 {
        match self {
            VarType::Real { start, .. } => start.unwrap_or(0.0),
            VarType::Integer { start, .. } => f64::from(start.unwrap_or(0)),
            VarType::Enumeration { start, .. } => f64::from(start.unwrap_or(1)),
        }
    }
}

/// Which `fmi2Get*`/`fmi2Set*` family a variable belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    Real,
    Integer,
    Boolean,
    String,
}

impl Access {
    pub fn as_str(self) -> &'static str {
        match self {
            Access::Real => "Real",
            Access::Integer => "Integer",
            Access::Boolean => "Boolean",
            Access::String => "String",
        }
    }
}

/// Which inputs an output depends on directly (FMI `ModelStructure/Outputs`).
#[derive(Clone, Debug, PartialEq)]
pub enum Dependencies {
    /// No direct feedthrough: `dependencies=""`.
    None,
    /// Every input of the model.
    AllInputs,
    /// These inputs, by name.
    Inputs(Vec<String>),
}

/// One scalar variable of the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub ty: VarType,
    /// For outputs: their direct dependencies.
    pub dependencies: Dependencies,
}

impl Variable {
    pub fn unit(&self) -> Option<&'static str> {
        match self.ty {
            VarType::Real { unit, .. } => unit,
            _ => None,
        }
    }

    /// May this variable be set before initialization and in initialization mode? Inputs and
    /// parameters; outputs are calculated.
    pub fn settable_before_init(&self) -> bool {
        matches!(self.causality, Causality::Input | Causality::Parameter)
    }

    /// May this variable be set after initialization (step complete)? Inputs only: every
    /// parameter is fixed.
    pub fn settable_after_init(&self) -> bool {
        self.causality == Causality::Input
    }
}

/// The whole table of a model: its variables (value reference = index) and enumeration types.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VariableTable {
    pub variables: Vec<Variable>,
    pub enum_types: Vec<&'static EnumType>,
    /// What a get or set needs of each variable, packed (value reference = index): built by
    /// [`TableBuilder::finish`] from `variables`.
    slots: Vec<Slot>,
}

/// What a variable is to a get or a set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    Parameter,
    Input,
    /// Written by `Fmi2Model::calculate_outputs`.
    Output,
    /// Written by `Fmi2Model::calculate_on_demand_outputs`, only when a get asks for it.
    OnDemandOutput,
}

/// One variable as the get and set paths check it: 24 bytes, where a [`Variable`] is over 150
/// and holds its strings behind pointers, so the checks of a set of 21 inputs stay in a few
/// cache lines and inline. The messages of a refused call come from the [`Variable`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Slot {
    /// The inclusive range a set value must lie in, as held in the value array (an f64):
    /// for a Real its declared bounds within the finite range, for an Integer its bounds
    /// within the i32 range, for an Enumeration 1 ..= the number of items. NaN is in none, so
    /// `lo <= x && x <= hi` is [`VariableTable::check_value`] for every value a set can pass.
    pub lo: f64,
    pub hi: f64,
    pub access: Access,
    pub role: Role,
}

impl Slot {
    fn of(v: &Variable, on_demand: bool) -> Slot {
        let (lo, hi) = match v.ty {
            VarType::Real { min, max, .. } => (
                min.unwrap_or(f64::MIN).max(f64::MIN),
                max.unwrap_or(f64::MAX).min(f64::MAX),
            ),
            VarType::Integer { min, max, .. } => (
                f64::from(min.unwrap_or(i32::MIN)),
                f64::from(max.unwrap_or(i32::MAX)),
            ),
            VarType::Enumeration { ty, .. } => (1.0, ty.items.len() as f64),
        };
        let role = match v.causality {
            Causality::Parameter => Role::Parameter,
            Causality::Input => Role::Input,
            Causality::Output if on_demand => Role::OnDemandOutput,
            Causality::Output => Role::Output,
        };
        Slot {
            lo,
            hi,
            access: v.ty.access(),
            role,
        }
    }

    /// May a set in this phase (`after_init`: step complete) write this variable? Inputs
    /// always, parameters before the end of initialization, outputs never (as
    /// [`Variable::settable_before_init`] and [`Variable::settable_after_init`]).
    #[inline(always)]
    pub fn settable(&self, after_init: bool) -> bool {
        self.role == Role::Input || (self.role == Role::Parameter && !after_init)
    }

    #[inline(always)]
    pub fn accepts(&self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }

    #[inline(always)]
    pub fn is_output(&self) -> bool {
        matches!(self.role, Role::Output | Role::OnDemandOutput)
    }
}

impl VariableTable {
    pub fn len(&self) -> usize {
        self.variables.len()
    }

    pub fn is_empty(&self) -> bool {
        self.variables.is_empty()
    }

    /// The packed get/set view of a variable.
    #[inline(always)]
    pub(crate) fn slot(&self, vr: u32) -> Option<&Slot> {
        self.slots.get(vr as usize)
    }

    /// Whether the output `vr` is computed on demand ([`TableBuilder::on_demand`]).
    pub fn is_on_demand(&self, vr: Vr) -> bool {
        self.slots
            .get(vr)
            .is_some_and(|s| s.role == Role::OnDemandOutput)
    }

    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    /// The value reference of a variable by name.
    pub fn vr_of(&self, name: &str) -> Option<u32> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }

    /// The start values, in value-reference order.
    pub fn start_values(&self) -> Vec<f64> {
        self.variables.iter().map(|v| v.ty.start_value()).collect()
    }

    /// Checks a value for a variable against its declared type, bounds and items.
    /// Returns a message naming the variable when the value is refused.
    pub fn check_value(&self, var: &Variable, value: f64) -> Result<(), String> {
        match &var.ty {
            VarType::Real { min, max, unit, .. } => {
                if !value.is_finite()
                    && matches!(var.causality, Causality::Input | Causality::Parameter)
                {
                    return Err(format!(
                        "{} = {}: a non-finite value is not accepted for an {}",
                        var.name,
                        value,
                        var.causality.as_str()
                    ));
                }
                let below = min.filter(|m| value < *m).map(|m| format!(">= {}", Num(m)));
                let above = max.filter(|m| value > *m).map(|m| format!("<= {}", Num(m)));
                match below.or(above) {
                    None => Ok(()),
                    Some(rule) => {
                        let mut msg = format!("{} = {}: must be {rule}", var.name, Num(value));
                        if let (Some(lo), Some(hi)) = (min, max) {
                            let _ = write!(msg, " (range {} to {}", Num(*lo), Num(*hi));
                            if let Some(u) = unit {
                                let _ = write!(msg, " {u}");
                            }
                            msg.push(')');
                        }
                        Err(msg)
                    }
                }
            }
            VarType::Integer { min, max, .. } => {
                let v = value as i32;
                if let Some(m) = min {
                    if v < *m {
                        return Err(format!("{} = {}: must be >= {}", var.name, v, m));
                    }
                }
                if let Some(m) = max {
                    if v > *m {
                        return Err(format!("{} = {}: must be <= {}", var.name, v, m));
                    }
                }
                Ok(())
            }
            VarType::Enumeration { ty, .. } => {
                if ty.item_name(value as i32).is_none() {
                    return Err(format!(
                        "{} = {}: not an item of the enumeration {} (items: {})",
                        var.name,
                        value as i32,
                        ty.name,
                        ty.items_listing()
                    ));
                }
                Ok(())
            }
        }
    }
}

/// Declares the variables of a model. Each declaring call returns the value reference the
/// model keeps, so a model addresses its variables by handles taken from the same table.
#[derive(Debug, Default)]
pub struct TableBuilder {
    table: VariableTable,
    /// The outputs declared with [`TableBuilder::on_demand`].
    on_demand: Vec<Vr>,
}

/// A value reference handed to the model (the variable's index in the table).
pub type Vr = usize;

impl TableBuilder {
    pub fn new() -> Self {
        Self::default()
    }

    fn push(&mut self, v: Variable) -> Vr {
        assert!(
            self.table.variables.iter().all(|x| x.name != v.name),
            "variable {} declared twice",
            v.name
        );
        if let VarType::Enumeration { ty, .. } = v.ty {
            if !self.table.enum_types.iter().any(|t| t.name == ty.name) {
                self.table.enum_types.push(ty);
            }
        }
        self.table.variables.push(v);
        self.table.variables.len() - 1
    }

    /// A continuous Real input with a start value.
    ///
    /// `limit` bounds its magnitude (`-limit <= value <= limit`, declared as `min`/`max`): wide
    /// enough for any physical signal, narrow enough that every accepted value keeps the model's
    /// outputs finite, so a set that succeeds never leaves the model unable to answer.
    pub fn real_input(
        &mut self,
        name: &str,
        unit: &'static str,
        start: f64,
        limit: f64,
        desc: &str,
    ) -> Vr {
        assert!(
            limit > 0.0 && start.abs() <= limit,
            "input {name}: start {start} outside +-{limit}"
        );
        self.push(Variable {
            name: name.into(),
            description: desc.into(),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            ty: VarType::Real {
                unit: unit_opt(unit),
                min: Some(-limit),
                max: Some(limit),
                start: Some(start),
            },
            dependencies: Dependencies::None,
        })
    }

    /// A continuous Real output, calculated by the model.
    pub fn real_output(
        &mut self,
        name: &str,
        unit: &'static str,
        deps: Dependencies,
        desc: &str,
    ) -> Vr {
        self.push(Variable {
            name: name.into(),
            description: desc.into(),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            ty: VarType::Real {
                unit: unit_opt(unit),
                min: None,
                max: None,
                start: None,
            },
            dependencies: deps,
        })
    }

    /// A fixed Real parameter; refine its bounds with [`ParamBounds`].
    pub fn real_parameter(
        &mut self,
        name: &str,
        unit: &'static str,
        start: f64,
        bounds: ParamBounds,
        desc: &str,
    ) -> Vr {
        let (min, max) = match bounds {
            ParamBounds::Any => (None, None),
            ParamBounds::Range(lo, hi) => {
                assert!(
                    lo <= hi && (lo..=hi).contains(&start),
                    "parameter {name}: start {start} outside its range {lo} to {hi}"
                );
                (Some(lo), Some(hi))
            }
        };
        self.push(Variable {
            name: name.into(),
            description: desc.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            ty: VarType::Real {
                unit: unit_opt(unit),
                min,
                max,
                start: Some(start),
            },
            dependencies: Dependencies::None,
        })
    }

    /// A fixed Integer parameter with inclusive bounds.
    pub fn integer_parameter(
        &mut self,
        name: &str,
        start: i32,
        min: i32,
        max: i32,
        desc: &str,
    ) -> Vr {
        self.push(Variable {
            name: name.into(),
            description: desc.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            ty: VarType::Integer {
                min: Some(min),
                max: Some(max),
                start: Some(start),
            },
            dependencies: Dependencies::None,
        })
    }

    /// A fixed Enumeration parameter whose start is the first item.
    pub fn enum_parameter(&mut self, name: &str, ty: &'static EnumType, desc: &str) -> Vr {
        assert!(!ty.items.is_empty(), "enumeration {} has no item", ty.name);
        self.push(Variable {
            name: name.into(),
            description: desc.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            ty: VarType::Enumeration { ty, start: Some(1) },
            dependencies: Dependencies::None,
        })
    }

    /// Marks outputs as computed on demand: by `Fmi2Model::calculate_on_demand_outputs`, and
    /// only when a get asks for one of them (a plant's truth outputs, which a controller in
    /// the loop never reads). Nothing of this shows in the model description.
    pub fn on_demand(&mut self, vrs: &[Vr]) {
        for &vr in vrs {
            assert!(
                self.table
                    .variables
                    .get(vr)
                    .is_some_and(|v| v.causality == Causality::Output),
                "on_demand: value reference {vr} is no output"
            );
            self.on_demand.push(vr);
        }
    }

    pub fn finish(mut self) -> VariableTable {
        let names: Vec<&str> = self
            .table
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.name.as_str())
            .collect();
        for v in &self.table.variables {
            if let Dependencies::Inputs(deps) = &v.dependencies {
                for d in deps {
                    assert!(
                        names.contains(&d.as_str()),
                        "output {} depends on {}, which is no input",
                        v.name,
                        d
                    );
                }
            }
        }
        self.table.slots = (self.table.variables.iter().enumerate())
            .map(|(vr, v)| Slot::of(v, self.on_demand.contains(&vr)))
            .collect();
        self.table
    }
}

/// The range of values a Real parameter accepts (besides being finite). Bounds are inclusive,
/// because the model description can only say `min <= value <= max`: a strict bound such as
/// `J > 0` is written as the smallest value that still makes sense (`J >= 1e-6`), so the XML
/// and the check agree exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamBounds {
    /// Any finite value.
    Any,
    /// `min <= value <= max`, written as the XML's `min` and `max`.
    Range(f64, f64),
}

/// A number for a message: plain decimals where they are short, scientific notation for the
/// very large and very small (`{}` writes 1e300 with 301 digits).
struct Num(f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-4..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

fn unit_opt(unit: &'static str) -> Option<&'static str> {
    if unit.is_empty() || unit == "-" || unit == "1" {
        None
    } else {
        Some(unit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    static MODE: EnumType = EnumType {
        name: "Mode",
        description: "",
        items: &[("proposed", ""), ("reduced", "")],
    };

    #[test]
    fn value_references_are_positions_and_checks_name_the_variable() {
        let mut b = TableBuilder::new();
        let k = b.real_parameter("k1", "1/s", 2.0, ParamBounds::Range(1e-3, 1e3), "");
        let m = b.enum_parameter("mode", &MODE, "");
        let u = b.real_input("u", "N.m", 0.0, 1e6, "");
        let t = b.finish();
        assert_eq!((k, m, u), (0, 1, 2));
        assert_eq!(t.vr_of("mode"), Some(1));
        let err = t.check_value(&t.variables[0], 0.0).unwrap_err();
        assert_eq!(err, "k1 = 0: must be >= 0.001 (range 0.001 to 1000 1/s)");
        let err = t.check_value(&t.variables[0], 1e300).unwrap_err();
        assert!(err.starts_with("k1 = 1e300: must be <= 1000 ("), "{err}");
        assert!(
            t.check_value(&t.variables[0], 1e-3).is_ok(),
            "bounds are inclusive"
        );
        assert!(
            t.check_value(&t.variables[0], 1e3).is_ok(),
            "bounds are inclusive"
        );
        assert!(t.check_value(&t.variables[0], f64::NAN).is_err());
        assert!(t.check_value(&t.variables[2], f64::INFINITY).is_err());
        let err = t.check_value(&t.variables[1], 3.0).unwrap_err();
        assert!(err.contains("1 = proposed, 2 = reduced"), "{err}");
        assert!(t.check_value(&t.variables[1], 2.0).is_ok());
        assert_eq!(t.start_values(), vec![2.0, 1.0, 0.0]);
    }

    #[test]
    #[should_panic(expected = "declared twice")]
    fn duplicate_names_are_refused() {
        let mut b = TableBuilder::new();
        b.real_input("u", "N.m", 0.0, 1e6, "");
        b.real_input("u", "N.m", 0.0, 1e6, "");
    }
}
