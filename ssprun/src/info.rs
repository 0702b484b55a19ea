//! `ssprun info`: what an SSP holds, before anything runs.

use std::fmt::Write as _;

use crate::model_description::VarType;
use crate::system::System;

/// The report: experiment, components with every variable, connections, bindings.
pub fn describe(system: &System) -> String {
    let mut s = String::new();
    let e = system.structure.experiment;
    let show = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |x| format!("{x} s"));
    let _ = writeln!(s, "system {}", system.structure.name);
    let _ = writeln!(
        s,
        "default experiment: start {}, stop {}, step {} (osp:FixedStepAlgorithm)",
        show(e.start_time),
        show(e.stop_time),
        show(e.base_step)
    );
    for c in &system.components {
        let md = &c.md;
        let _ = writeln!(
            s,
            "\ncomponent {}: {} (FMI {}, GUID {})",
            c.name, md.model_name, md.fmi_version, md.guid
        );
        let d = md.default_experiment;
        let _ = writeln!(
            s,
            "  its default experiment: start {}, stop {}, step {}",
            show(d.start_time),
            show(d.stop_time),
            show(d.step_size)
        );
        let _ = writeln!(
            s,
            "  {:32} {:20} {:12} {:8} start",
            "variable", "causality", "type", "unit"
        );
        for v in &md.variables {
            let _ = writeln!(
                s,
                "  {:32} {:20} {:12} {:8} {}",
                v.name,
                v.causality.as_str(),
                v.var_type.name(),
                v.unit.as_deref().unwrap_or("-"),
                v.start.as_deref().unwrap_or("-")
            );
            if let VarType::Enumeration {
                declared_type,
                items,
            } = &v.var_type
            {
                let _ = writeln!(s, "      {declared_type}:");
                for i in items {
                    let what = i.description.as_deref().unwrap_or("");
                    let _ = writeln!(s, "        {} = {}  {what}", i.name, i.value);
                }
            }
        }
    }
    let _ = writeln!(s, "\nconnections ({}):", system.links.len());
    for l in &system.links {
        let _ = writeln!(
            s,
            "  {} -> {}",
            system.var_name(l.from),
            system.var_name(l.to)
        );
    }
    let _ = writeln!(s, "\nparameter sets:");
    let system_sets = system
        .structure
        .system_bindings
        .iter()
        .map(|set| ("system", set));
    let component_sets = system
        .structure
        .components
        .iter()
        .flat_map(|c| c.bindings.iter().map(move |set| (c.name.as_str(), set)));
    for (level, set) in system_sets.chain(component_sets) {
        let _ = writeln!(
            s,
            "  {} bound to {level}: {} values",
            set.origin,
            set.parameters.len()
        );
        for p in &set.parameters {
            let unit = p
                .unit
                .as_deref()
                .map(|u| format!(" {u}"))
                .unwrap_or_default();
            let _ = writeln!(s, "    {}{} = {}{unit}", set.prefix, p.name, p.value);
        }
    }
    if !system.findings.is_empty() {
        let _ = writeln!(
            s,
            "\n{} finding(s); `ssprun check` lists them",
            system.findings.len()
        );
    }
    s
}
