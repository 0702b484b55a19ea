//! `documentation/index.html`, generated from the model description and the crate's
//! `doc/equations.html` (the equations in words).

use std::fmt::Write as _;

use crate::md::ModelDescription;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

pub fn index_html(md: &ModelDescription, equations_html: &str) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}</style>\
         </head><body>\n<h1>{name}</h1>\n<p>{desc}</p>\n<p>FMI 2.0 co-simulation, model identifier \
         <code>{id}</code>, version {ver}, GUID <code>{guid}</code>.</p>\n",
        name = esc(&md.model_name),
        desc = esc(&md.description),
        id = esc(&md.co_simulation.model_identifier),
        ver = esc(&md.version),
        guid = esc(&md.guid),
    );
    if let Some(de) = &md.default_experiment {
        let _ = writeln!(
            h,
            "<p>Default experiment: {} s to {} s, preferred communication step {} s.</p>",
            de.start_time.unwrap_or(0.0),
            de.stop_time.unwrap_or(0.0),
            de.step_size.unwrap_or(0.0)
        );
    }
    let _ = writeln!(h, "<h2>What it computes</h2>\n{equations_html}");
    if let Some(td) = &md.type_definitions {
        if !td.simple_types.is_empty() {
            h.push_str("<h2>Choices</h2>\n<ul>\n");
            for t in &td.simple_types {
                let items = t
                    .enumeration
                    .as_ref()
                    .map(|e| {
                        e.items
                            .iter()
                            .map(|i| format!("{} = <code>{}</code>", i.value, esc(&i.name)))
                            .collect::<Vec<_>>()
                            .join(", ")
                    })
                    .unwrap_or_default();
                let _ = writeln!(
                    h,
                    "<li><b>{}</b>: {items} (set with fmi2SetInteger)</li>",
                    esc(&t.name)
                );
            }
            h.push_str("</ul>\n");
        }
    }
    for (title, causality) in [
        ("Inputs", "input"),
        ("Outputs", "output"),
        ("Parameters", "parameter"),
    ] {
        let vars: Vec<_> = md
            .model_variables
            .variables
            .iter()
            .filter(|v| v.causality == causality)
            .collect();
        if vars.is_empty() {
            continue;
        }
        let _ = writeln!(
            h,
            "<h2>{title}</h2>\n<table><tr><th>name</th><th>value reference</th><th>type</th>\
             <th>unit</th><th>default</th><th>description</th></tr>"
        );
        for v in vars {
            let (ty, a) = v.typed();
            let ty = a.declared_type.clone().unwrap_or_else(|| ty.to_string());
            let unit = match (&a.unit, &a.display_unit) {
                (Some(u), Some(d)) => format!("{u} (shown in {d})"),
                (Some(u), None) => u.clone(),
                _ => "-".into(),
            };
            let _ = writeln!(
                h,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                esc(&v.name),
                v.value_reference,
                esc(&ty),
                esc(&unit),
                esc(a.start.as_deref().unwrap_or("")),
                esc(&v.description)
            );
        }
        h.push_str("</table>\n");
    }
    h.push_str("</body></html>\n");
    h
}
