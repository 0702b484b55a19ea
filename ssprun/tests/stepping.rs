//! The stepping loop through the library: it allocates nothing, and `--realtime` statistics
//! cover every step and every FMU.

mod common;

use std::io::BufWriter;

use fmi2_export::in_process::{allocations, CountingAllocator};
use ssprun::csv::CsvRecorder;
use ssprun::pacing::Pacer;
use ssprun::{Algorithm, Settings, Simulation, System};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn simulation(stop: f64, algorithm: Algorithm) -> Simulation {
    let system = System::load(&common::ssp_path(), &[], &[]).unwrap();
    let settings = Settings {
        stop: Some(stop),
        record: true,
        ..Settings::default()
    };
    Simulation::new(system, &settings, algorithm).unwrap()
}

#[test]
fn the_stepping_loop_allocates_nothing() {
    for algorithm in [Algorithm::GaussSeidel, Algorithm::Jacobi] {
        let mut sim = simulation(1.0, algorithm);
        // Every output recorded as CSV and every step timed: the heaviest configuration.
        let mut csv = CsvRecorder::new(
            BufWriter::with_capacity(1 << 16, std::io::sink()),
            sim.recorded(),
        )
        .unwrap();
        let mut pacer = Pacer::new(1e9, sim.grid().steps as usize, 3);
        let before = allocations();
        sim.run(&mut csv, Some(&mut pacer), None).unwrap();
        let during = allocations() - before;
        assert_eq!(
            during, 0,
            "{algorithm:?}: {during} allocations over 1000 steps"
        );
        assert_eq!(pacer.report(&sim.component_names()).steps, 1000);
    }
}

#[test]
fn pacing_reports_every_step_and_every_fmu() {
    let mut sim = simulation(0.1, Algorithm::GaussSeidel);
    let mut pacer = Pacer::new(10.0, sim.grid().steps as usize, 3);
    sim.run(&mut ssprun::master::NoRecorder, Some(&mut pacer), None)
        .unwrap();
    let report = pacer.report(&sim.component_names());
    // Overruns are counted, never asserted: CI machines are noisy.
    assert!(report.overruns <= 100);
    assert_eq!(report.steps, 100);
    assert_eq!(report.total.samples, 100);
    let names: Vec<&str> = report.per_fmu.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["reference", "controller", "plant"]);
    for (name, l) in report
        .per_fmu
        .iter()
        .chain([&("total".into(), report.total)])
    {
        assert_eq!(l.samples, 100, "{name}");
        assert!(
            l.median <= l.p99 && l.p99 <= l.p999 && l.p999 <= l.max,
            "{name}: {l:?}"
        );
        assert!(l.max > std::time::Duration::ZERO, "{name}");
    }
    // A coupled step holds every FMU's step, so each order statistic is at least theirs.
    for (name, l) in &report.per_fmu {
        assert!(report.total.median >= l.median, "{name}");
        assert!(report.total.max >= l.max, "{name}");
    }
    let text = report.to_string();
    assert!(text.contains("plant fmi2DoStep"), "{text}");
}
