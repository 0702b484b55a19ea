//! With `gain_rule = adaptive` a step and an output calculation allocate nothing, while the
//! bounds really move (the betas in use change), and the same inputs give the same bits.

use fmi2_export::in_process::{allocations, CountingAllocator};

use fmi2_export::{Fmi2Model, Point, Step, TableBuilder, Time, Values};
use fmu_controller::fmu::ControllerFmu;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

const MS: i64 = 1_000_000;

/// u_y and the pitch HOSMDO2 top beta in use after each of `steps` steps of 1 ms, and the
/// allocations the steps made after the first.
fn run(steps: i64) -> (Vec<u64>, Vec<f64>, u64) {
    let mut table = TableBuilder::new();
    let vars = ControllerFmu::declare(&mut table);
    let table = table.finish();
    let vr = |name: &str| table.vr_of(name).unwrap() as usize;
    let mut values = Values::new(table.start_values());
    values.set_real(vr("gain_rule"), 4.0); // adaptive
    for axis in ["roll", "pitch", "yaw"] {
        values.set_real(vr(&format!("{axis}.hosmdo2.L")), 0.1);
        values.set_real(vr(&format!("{axis}.hosmdo2.L_max")), 400.0);
        values.set_real(vr(&format!("{axis}.hosmdo3.L_max")), 10.0);
    }
    let (theta, omega_y, tau_y) = (vr("theta"), vr("omega_y"), vr("tau_y"));
    let (u_y, top) = (vr("u_y"), vr("pitch.hosmdo2.beta2_used"));
    let mut c = ControllerFmu::instantiate(&vars, &values, Time::ZERO).unwrap();
    // Reserved up front, so that only the controller could allocate in the loop.
    let mut u = Vec::with_capacity(steps as usize);
    let mut betas = Vec::with_capacity(steps as usize);
    let mut before = 0;
    for k in 0..steps {
        if k == 1 {
            before = allocations();
        }
        // A 2 Hz motion whose f2 = J omega_y' - tau_y has |f2''| = 5.3 N m/s^2, far above what
        // HOSMDO2 at L = 0.1 follows, so its bound has to rise.
        let t = k as f64 * 1e-3;
        let w = 4.0 * std::f64::consts::PI;
        values.set_real(theta, 0.01 * (w * t).sin());
        values.set_real(omega_y, 0.01 * w * (w * t).cos());
        values.set_real(tau_y, 0.02 * (w * t).sin());
        let point = Point {
            time: Time(k * MS),
            inputs_set: true,
        };
        c.calculate_outputs(&vars, &mut values, point).unwrap();
        u.push(values.real(u_y).to_bits());
        c.do_step(
            &vars,
            &mut values,
            Step {
                start: Time(k * MS),
                end: Time((k + 1) * MS),
            },
        )
        .unwrap();
        let after = Point {
            time: Time((k + 1) * MS),
            inputs_set: false,
        };
        c.calculate_outputs(&vars, &mut values, after).unwrap();
        // The betas in use are on-demand outputs: a get of one computes them.
        c.calculate_on_demand_outputs(&vars, &mut values, after)
            .unwrap();
        betas.push(values.real(top));
    }
    (u, betas, allocations() - before)
}

#[test]
fn adaptive_steps_allocate_nothing_and_are_deterministic() {
    let (u, betas, allocated) = run(2000);
    assert_eq!(
        allocated, 0,
        "an adaptive step or output calculation allocated"
    );
    // Table 1's HOSMDO2 shape (top beta 0.1 at L = 1) at L = 0.1 to start; then it adapts.
    assert!((betas[0] - 0.01).abs() < 1e-12, "{}", betas[0]);
    let (low, high) = betas
        .iter()
        .fold((f64::MAX, 0.0f64), |(l, h), &b| (l.min(b), h.max(b)));
    assert!(
        low >= 0.01 - 1e-12 && high <= 40.0 + 1e-9,
        "{low} .. {high}"
    );
    // At most 1.4 e-folds per second (adaptive.rate 2 times 1 - adaptive.target): in 2 s the
    // top beta rose from 0.01 to 0.057.
    assert!(high > 0.03, "the bound never rose: top beta at most {high}");
    let (u2, betas2, _) = run(2000);
    assert_eq!(u, u2);
    assert_eq!(
        betas.iter().map(|b| b.to_bits()).collect::<Vec<_>>(),
        betas2.iter().map(|b| b.to_bits()).collect::<Vec<_>>()
    );
}
