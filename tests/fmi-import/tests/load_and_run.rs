//! Every packaged FMU loads through the `fmi` crate (whose fmi-schema parser is strict), runs
//! 2 s at 1 ms with finite outputs at every communication point, terminates, refuses a step
//! past the stop time, and resets to its start values.

mod common;

use std::collections::HashSet;

use common::{for_each_fmu, Settings, H};
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi2::schema::Causality;
use fmi::fmi2::Fmi2Error;

#[test]
fn every_fmu_loads_and_its_model_description_is_consistent() {
    for_each_fmu(|fmu| {
        let md = fmu.md();
        let file_stem = fmu.path.file_stem().unwrap().to_string_lossy();
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(
            md.model_name, file_stem,
            "the archive is named after the model"
        );
        assert!(!md.guid.is_empty(), "empty GUID");
        let cs = md
            .co_simulation
            .as_ref()
            .expect("no <CoSimulation> element");
        assert!(!cs.model_identifier.is_empty());

        // Names and value references are unique.
        let mut names = HashSet::new();
        let mut vrs = HashSet::new();
        for v in md.get_model_variables() {
            assert!(names.insert(&v.name), "variable {} declared twice", v.name);
            assert!(
                vrs.insert(v.value_reference),
                "value reference {} used twice ({})",
                v.value_reference,
                v.name
            );
        }

        // ModelStructure/Outputs lists exactly the outputs, in order (1-based indices).
        let output_indices: Vec<u32> = md
            .get_model_variables()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| i as u32 + 1)
            .collect();
        let listed: Vec<u32> = md
            .model_structure
            .outputs
            .unknowns
            .iter()
            .map(|u| u.index)
            .collect();
        assert_eq!(listed, output_indices, "ModelStructure/Outputs");
        assert!(!fmu.real_outputs().is_empty(), "the FMU has no Real output");
    });
}

#[test]
fn every_fmu_runs_two_seconds_with_finite_outputs() {
    for_each_fmu(|fmu| {
        let outputs = fmu.real_outputs();
        let mut sim = fmu.instantiate(&format!("{}-run", fmu.model_name()), false);
        assert_eq!(sim.inst.get_version(), "2.0");
        assert_eq!(sim.inst.get_types_platform(), "default");

        let t_end = 2.0;
        sim.init(fmu, &Settings::default(), Some(t_end));
        let check = |values: &[f64], t: f64| {
            for (v, x) in outputs.iter().zip(values) {
                assert!(x.is_finite(), "{} = {x} at t = {t}", v.name);
            }
        };
        let mut first = Vec::new();
        check(&sim.outputs(), 0.0);
        while sim.t < t_end - 0.5 * H {
            sim.step(H);
            let y = sim.outputs();
            check(&y, sim.t);
            if first.len() < 10 {
                first.push(y);
            }
        }
        assert_eq!(sim.t, t_end, "the run ends exactly at the stop time");
        sim.inst.terminate().expect("terminate");
        // After Terminate the final values can still be read.
        check(&sim.outputs(), sim.t);

        // Reset returns to the state after instantiation, start values included: a run with
        // other settings, a reset, then a run at the start values repeats the first run.
        sim.inst.reset().expect("reset");
        sim.init(fmu, &fmu.alternative_settings(), Some(t_end));
        let other = sim.run(first.len(), H);
        assert_ne!(other, first, "the alternative settings change nothing");
        // A step past the stop time is an error (FMI 2.0, fmi2SetupExperiment).
        sim.run_until(t_end, H);
        let r = sim.inst.do_step(t_end, H, true);
        assert!(
            matches!(r, Err(Fmi2Error::Error)),
            "do_step past the stop time returned {r:?}, expected Err(Error)"
        );
        sim.inst.reset().expect("reset after an error");
        sim.init(fmu, &Settings::default(), Some(t_end));
        let again = sim.run(first.len(), H);
        common::assert_same_run("after reset", &first, &again, &outputs);
        sim.inst.terminate().expect("terminate after reset");
    });
}
