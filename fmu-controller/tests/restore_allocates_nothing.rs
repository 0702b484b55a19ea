//! `fmi2SetFMUstate` clones a snapshot into the live instance with `clone_from`: into a
//! controller of the same `delay_capacity` that must not allocate (the virtual sensor's ring is
//! 1.28 MB by default).

use fmi2_export::in_process::{allocations, CountingAllocator};

use fmi2_export::{Fmi2Model, Point, Step, TableBuilder, Time, Values};
use fmu_controller::fmu::ControllerFmu;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn clone_from_a_snapshot_allocates_nothing_and_continues_bit_identically() {
    let mut table = TableBuilder::new();
    let vars = ControllerFmu::declare(&mut table);
    let table = table.finish();
    let vr = |name: &str| table.vr_of(name).unwrap() as usize;
    let mut values = Values::new(table.start_values());
    values.set_real(vr("torque_source"), 2.0); // virtual sensor: the ring is in use
    let (theta, u_y) = (vr("theta"), vr("u_y"));
    let mut c = ControllerFmu::instantiate(&vars, &values, Time::ZERO).unwrap();
    let step = |c: &mut ControllerFmu, values: &mut Values, k: i64| {
        values.set_real(theta, 0.01 * (k % 9) as f64);
        let s = Step {
            start: Time(k * 1_000_000),
            end: Time((k + 1) * 1_000_000),
        };
        c.do_step(&vars, values, s).unwrap();
        let point = Point {
            time: s.end,
            inputs_set: false,
        };
        c.calculate_outputs(&vars, values, point).unwrap();
        values.real(u_y).to_bits()
    };
    for k in 0..30 {
        step(&mut c, &mut values, k);
    }
    let snapshot = c.clone();
    let mut expected = Vec::new();
    for k in 30..80 {
        expected.push(step(&mut c, &mut values, k));
    }

    let before = allocations();
    c.clone_from(&snapshot);
    assert_eq!(allocations() - before, 0, "clone_from allocated");

    let replayed: Vec<u64> = (30..80).map(|k| step(&mut c, &mut values, k)).collect();
    assert_eq!(replayed, expected);
}
