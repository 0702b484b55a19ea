//! `fmi2SetFMUstate` clones a snapshot into the live instance with `clone_from`: into a plant of
//! the same `delay_capacity` that must not allocate (the delay line is 1.28 MB by default).
//! The gust and the sensor noise are on: neither may allocate, in a step or in a restore.

use fmi2_export::in_process::{allocations, CountingAllocator};

use fmi2_export::{Fmi2Model, Step, TableBuilder, Time, Values};
use fmu_plant::fmu::PlantFmu;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

const MS: i64 = 1_000_000;

#[test]
fn clone_from_a_snapshot_allocates_nothing_and_continues_bit_identically() {
    let mut table = TableBuilder::new();
    let vars = PlantFmu::declare(&mut table);
    let table = table.finish();
    let mut values = Values::new(table.start_values());
    let u_x = table.vr_of("u_x").unwrap() as usize;
    for (name, value) in [("gust.rms_y", 0.03), ("noise.angle_std", 1e-4)] {
        values.set_real(table.vr_of(name).unwrap() as usize, value);
    }
    let mut plant = PlantFmu::instantiate(&vars, &values, Time::ZERO).unwrap();
    let step = |plant: &mut PlantFmu, values: &mut Values, k: i64| {
        values.set_real(u_x, 0.01 * (k % 5) as f64);
        let s = Step {
            start: Time(k * MS),
            end: Time((k + 1) * MS),
        };
        plant.do_step(&vars, values, s).unwrap();
    };
    let before = allocations();
    for k in 0..30 {
        step(&mut plant, &mut values, k);
    }
    assert_eq!(allocations() - before, 0, "a step allocated");
    let snapshot = plant.clone();
    let mut replay = plant.clone();
    let mut reference = Vec::new();
    for k in 30..60 {
        step(&mut plant, &mut values, k);
        reference.push(serde_state(&plant));
    }

    let before = allocations();
    plant.clone_from(&snapshot);
    replay.clone_from(&snapshot);
    assert_eq!(allocations() - before, 0, "clone_from allocated");

    for (k, expected) in (30..60).zip(&reference) {
        step(&mut plant, &mut values, k);
        assert_eq!(&serde_state(&plant), expected, "step {k}");
    }
}

/// The plant's serialized bytes: equal bytes, equal state, bit for bit.
fn serde_state(p: &PlantFmu) -> Vec<u8> {
    postcard::to_allocvec(p).unwrap()
}
