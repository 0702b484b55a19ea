//! A step, an output calculation and a restore into an instance of the same `delay_capacity`
//! allocate nothing: the command history is reserved once, at instantiation.

use fmi2_export::in_process::{allocations, CountingAllocator};

use fmi2_export::{Fmi2Model, Point, Step, TableBuilder, Time, Values};
use fmu_rotor_plant::fmu::RotorPlantFmu;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

const MS: i64 = 1_000_000;

#[test]
fn steps_outputs_and_restores_allocate_nothing() {
    let mut table = TableBuilder::new();
    let vars = RotorPlantFmu::declare(&mut table);
    let table = table.finish();
    let mut values = Values::new(table.start_values());
    let vr = |name: &str| table.vr_of(name).unwrap() as usize;
    let (u_x, u_z, gust_x) = (vr("u_x"), vr("u_z"), vr("gust.rms_x"));
    values.set_real(gust_x, 0.02);
    values.set_real(vr("noise.angle_std"), 1e-4);
    let mut plant = RotorPlantFmu::instantiate(&vars, &values, Time::ZERO).unwrap();
    let snapshot = plant.clone();
    let step = |plant: &mut RotorPlantFmu, values: &mut Values, k: i64| {
        values.set_real(u_x, 0.05 * (k % 7) as f64);
        values.set_real(u_z, 2.0 * (k % 3) as f64); // beyond the yaw authority: saturates
        let point = Point {
            time: Time(k * MS),
            inputs_set: true,
        };
        plant.calculate_outputs(&vars, values, point).unwrap();
        let s = Step {
            start: Time(k * MS),
            end: Time((k + 1) * MS),
        };
        plant.do_step(&vars, values, s).unwrap();
    };
    step(&mut plant, &mut values, 0);
    let before = allocations();
    for k in 1..500 {
        step(&mut plant, &mut values, k);
    }
    plant.clone_from(&snapshot);
    assert_eq!(
        allocations() - before,
        0,
        "a step, an output or a restore allocated"
    );
}
