//! `ssprun check`: connections, bindings, the algebraic loop and every FMU's GUID against its
//! binary, one finding per line.

use crate::fmu_log;
use crate::master::algebraic_loop;
use crate::system::{Finding, System};

/// Every finding: those found while resolving the system, an algebraic loop, and each
/// component whose binary refuses the GUID of its model description.
pub fn check(system: &System) -> Vec<Finding> {
    let mut findings = system.findings.clone();
    if let Some(cycle) = algebraic_loop(system) {
        let subject = cycle.split(" -> ").next().unwrap_or_default().to_string();
        findings.push(Finding {
            subject,
            message: format!(
                "algebraic loop {cycle}: Gauss-Seidel cannot order it (Jacobi delays it a step)"
            ),
            blocking: false,
        });
    }
    for c in &system.components {
        fmu_log::clear(&c.name);
        // The binary compares the GUID it is given with its own and refuses a mismatch.
        if let Err(e) = c.import.instantiate_cs(&c.name, false, false) {
            let said = fmu_log::last_message(&c.name).unwrap_or_else(|| "it logged nothing".into());
            findings.push(Finding {
                subject: c.name.clone(),
                message: format!(
                    "fmi2Instantiate refused the GUID {} of its modelDescription.xml ({e}): {said}",
                    c.md.guid
                ),
                blocking: true,
            });
        }
    }
    findings
}
