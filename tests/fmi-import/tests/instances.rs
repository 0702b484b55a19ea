//! Several instances of one FMU in one process do not interfere: two instances with different
//! settings, interleaved call by call or run on two threads at once, give exactly the outputs
//! of separate sequential runs.
//!
//! Both instances come from one import, so they share one loaded copy of the shared library
//! (two imports would extract two files, and the dynamic loader would map two independent
//! copies, hiding any global state). `Instance` is not `Send`: each thread instantiates its own.

mod common;

use std::sync::Barrier;

use common::{assert_same_run, for_each_fmu, Fmu, Settings, H};
use fmi::fmi2::instance::Common as _;

const STEPS: usize = 2000;

/// A run on its own: a fresh import and instance.
fn separate_run(fmu: &Fmu, settings: &Settings, name: &str) -> Vec<Vec<f64>> {
    let own = Fmu::load(&fmu.path);
    let mut sim = own.instantiate(name, false);
    sim.init(&own, settings, None);
    let out = sim.run(STEPS, H);
    sim.inst.terminate().expect("terminate");
    out
}

#[test]
fn interleaved_and_threaded_instances_match_separate_runs() {
    for_each_fmu(|fmu| {
        let model = fmu.model_name();
        let names = fmu.real_outputs();
        let settings = [Settings::default(), fmu.alternative_settings()];
        let expected = [
            separate_run(fmu, &settings[0], &format!("{model}-alone-a")),
            separate_run(fmu, &settings[1], &format!("{model}-alone-b")),
        ];
        assert_ne!(
            expected[0], expected[1],
            "the two settings give the same outputs: the test could not see interference"
        );

        // Interleaved, call by call, in one thread.
        let mut sims = [
            fmu.instantiate(&format!("{model}-interleaved-a"), false),
            fmu.instantiate(&format!("{model}-interleaved-b"), false),
        ];
        for sim in &mut sims {
            sim.setup(None);
        }
        for (sim, s) in sims.iter_mut().zip(&settings) {
            sim.apply(fmu, s);
        }
        for sim in &mut sims {
            sim.exit_init();
        }
        let mut got = [Vec::new(), Vec::new()];
        for _ in 0..STEPS {
            for sim in &mut sims {
                sim.step(H);
            }
            for (sim, g) in sims.iter_mut().zip(&mut got) {
                g.push(sim.outputs());
            }
        }
        for sim in &mut sims {
            sim.inst.terminate().expect("terminate");
        }
        assert_same_run("interleaved instance a", &expected[0], &got[0], &names);
        assert_same_run("interleaved instance b", &expected[1], &got[1], &names);

        // On two threads at once, each instantiating its own instance from the shared import.
        let barrier = Barrier::new(2);
        let threaded: Vec<Vec<Vec<f64>>> = std::thread::scope(|scope| {
            let handles: Vec<_> = settings
                .iter()
                .zip(["a", "b"])
                .map(|(s, tag)| {
                    let barrier = &barrier;
                    scope.spawn(move || {
                        barrier.wait();
                        let mut sim = fmu.instantiate(&format!("{model}-thread-{tag}"), false);
                        sim.init(fmu, s, None);
                        let out = sim.run(STEPS, H);
                        sim.inst.terminate().expect("terminate");
                        out
                    })
                })
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
                .collect()
        });
        assert_same_run("thread a", &expected[0], &threaded[0], &names);
        assert_same_run("thread b", &expected[1], &threaded[1], &names);
    });
}
