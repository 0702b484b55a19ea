//! Cost of one communication step of QuadrotorAttitudePlant at h = 1 ms.
//!
//! `fmi2/set_u+do_step+get_9` goes through the real FMI entry code: the generic functions of
//! `fmi2_export::ffi` that the exported `fmi2*` symbols call (pointer checks, panic
//! containment, the state machine, lazy output calculation), with a non-NULL logger and
//! logging off. Per iteration: `fmi2SetReal` of u_x, u_y, u_z, `fmi2DoStep(t, 1 ms)`,
//! `fmi2GetReal` of the 9 measured outputs (phi .. tau_z), as a master that connects the plant
//! to the controller does.
//!
//! `physics/step` is the plain `QuadrotorPlant::step` with the same inputs and
//! `physics/step+truth` adds the lumped-disturbance (truth) outputs. They are on-demand
//! outputs: a get of the 9 measured ones no longer computes them, so the FMI layer's own
//! overhead is the difference between the first and `physics/step`. Before Criterion runs, the
//! binary prints that ratio from the fastest of 200 interleaved blocks of 1000 steps of each
//! path (a shared machine's load moves it far less than Criterion's figures taken seconds
//! apart).
//!
//! Run: `CARGO_TARGET_DIR=/tmp/target-bench cargo bench -p fmu-plant`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use fmi2_export::in_process::{check, InProcess};
use fmi2_export::sys::fmi2ValueReference;
use fmu_plant::fmu::PlantFmu;
use fmu_plant::physics::{PlantParams, QuadrotorPlant, TICKS_PER_SECOND};
use plant_environment::GustParams;

const H: f64 = 1e-3;
const H_TICKS: i64 = TICKS_PER_SECOND / 1000;
/// Feed-forward commands cycled through: one period of a sinusoid per axis over 1 s.
const N_CMD: usize = 1000;
/// A weak PD law on the measured outputs is added to the feed-forward, as a controller in the
/// loop would: open loop, the delayed, lagged sinusoid leaves a DC rate that makes the angles
/// drift without bound over the millions of steps criterion runs (towards gimbal lock).
const KP: f64 = 0.05;
const KD: f64 = 0.1;

/// u = feed-forward - KP * angle - KD * rate, from `y` = [phi, theta, psi, omega_x, ...].
#[inline]
fn law(ff: &[f64; 3], y: &[f64]) -> [f64; 3] {
    std::array::from_fn(|i| ff[i] - KP * y[i] - KD * y[3 + i])
}

fn commands() -> Vec<[f64; 3]> {
    (0..N_CMD)
        .map(|k| {
            let s = 2.0 * std::f64::consts::PI * k as f64 / N_CMD as f64;
            [
                0.02 * s.cos(),
                0.015 * (s + 0.3).cos(),
                0.01 * (2.0 * s).cos(),
            ]
        })
        .collect()
}

/// One plant instance driven through the real FMI entry code, initialized at t = 0.
struct FmiPlant {
    fmu: InProcess<PlantFmu>,
    u_vr: [fmi2ValueReference; 3],
    y_vr: [fmi2ValueReference; 9],
    steps: u64,
}

impl FmiPlant {
    fn new() -> Self {
        let fmu = InProcess::<PlantFmu>::new(&[], &[]);
        let u_vr = fmu.vrs(["u_x", "u_y", "u_z"]);
        let y_vr = fmu.vrs([
            "phi", "theta", "psi", "omega_x", "omega_y", "omega_z", "tau_x", "tau_y", "tau_z",
        ]);
        FmiPlant {
            fmu,
            u_vr,
            y_vr,
            steps: 0,
        }
    }

    /// set u, step 1 ms, get the 9 measured outputs.
    #[inline]
    fn step(&mut self, u: &[f64; 3], y: &mut [f64; 9]) {
        // The communication point as a master computes it from a step counter (a float sum
        // t += h would drift past the FMU's 1e-9 relative tolerance over ~1e7 steps).
        let t = self.steps as f64 * H;
        check(self.fmu.set_real(&self.u_vr, u), "fmi2SetReal");
        check(self.fmu.do_step(t, H), "fmi2DoStep");
        check(self.fmu.get_real(&self.y_vr, y), "fmi2GetReal");
        self.steps += 1;
    }
}

/// fmi2 / physics from the fastest of interleaved blocks (see the module's documentation).
fn print_interleaved_ratio(cmds: &[[f64; 3]]) {
    const BLOCK: i64 = 1000;
    let mut fmi = FmiPlant::new();
    let mut y = [0.0; 9];
    let mut plant = QuadrotorPlant::new(PlantParams::default(), 0).unwrap();
    let (mut k_f, mut k_p) = (0i64, 0i64);
    let (mut best_f, mut best_p) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..200 {
        let began = std::time::Instant::now();
        for _ in 0..BLOCK {
            let u = law(&cmds[k_f as usize % N_CMD], &y);
            fmi.step(black_box(&u), &mut y);
            k_f += 1;
        }
        best_f = best_f.min(began.elapsed().as_secs_f64());
        let began = std::time::Instant::now();
        for _ in 0..BLOCK {
            let u = law(&cmds[k_p as usize % N_CMD], plant.state());
            plant
                .step(k_p * H_TICKS, H_TICKS, black_box(u), [0.0; 3])
                .unwrap();
            k_p += 1;
            black_box(plant.state());
        }
        best_p = best_p.min(began.elapsed().as_secs_f64());
    }
    let us = |s: f64| s / BLOCK as f64 * 1e6;
    println!(
        "interleaved: fmi2/set_u+do_step+get_9 {:.3} us, physics/step {:.3} us, ratio {:.2}x",
        us(best_f),
        us(best_p),
        best_f / best_p
    );
}

fn bench(c: &mut Criterion) {
    let cmds = commands();
    print_interleaved_ratio(&cmds);
    let d_tau = [0.0; 3];
    let mut g = c.benchmark_group("plant_1ms");

    {
        let mut plant = FmiPlant::new();
        let mut y = [0.0; 9];
        let mut k = 0usize;
        g.bench_function("fmi2/set_u+do_step+get_9", |b| {
            b.iter(|| {
                let u = law(&cmds[k % N_CMD], &y);
                plant.step(black_box(&u), &mut y);
                k += 1;
                black_box(&y);
            })
        });
        println!("fmi2: {k} steps, final outputs {y:?}");
        assert!(y.iter().all(|v| v.is_finite() && v.abs() < 1.0), "{y:?}");
    }

    // The gust adds 16 sinusoids per axis at each of the 4 RK4 stages of every sub-step.
    let gust = PlantParams {
        gust: GustParams {
            rms: [0.03; 3],
            ..GustParams::default()
        },
        ..PlantParams::default()
    };
    for (name, params) in [
        ("physics/step", PlantParams::default()),
        ("physics/step+gust", gust),
    ] {
        let mut plant = QuadrotorPlant::new(params, 0).unwrap();
        let mut k = 0i64;
        g.bench_function(name, |b| {
            b.iter(|| {
                let u = law(&cmds[k as usize % N_CMD], plant.state());
                plant
                    .step(k * H_TICKS, H_TICKS, black_box(u), black_box(d_tau))
                    .unwrap();
                k += 1;
                black_box(plant.state());
            })
        });
        println!("{name}: {k} steps, final state {:?}", plant.state());
        assert!(plant.state().iter().all(|v| v.is_finite() && v.abs() < 1.0));
    }

    {
        let mut plant = QuadrotorPlant::new(PlantParams::default(), 0).unwrap();
        let mut k = 0i64;
        g.bench_function("physics/step+truth", |b| {
            b.iter(|| {
                let u = law(&cmds[k as usize % N_CMD], plant.state());
                plant
                    .step(k * H_TICKS, H_TICKS, black_box(u), black_box(d_tau))
                    .unwrap();
                k += 1;
                black_box(plant.state());
                black_box(plant.truth(u, d_tau));
            })
        });
        assert!(plant.state().iter().all(|v| v.is_finite() && v.abs() < 1.0));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
