//! Cost of one communication point of the HosmdoAttitudeController FMU at h = 1 ms, for each
//! observer discretization, through the real FMI entry code (`fmi2_export::ffi::*`), against a
//! hand-written loop over `hosmdo_control::AttitudeController::update` on the same samples.
//!
//! One FMI iteration is what a Gauss-Seidel master does at a communication point: set the 21
//! inputs (one `fmi2SetReal`), read u (`fmi2GetReal` of u_x, u_y, u_z: this evaluates), then
//! `fmi2DoStep` (this commits). One core iteration is one `update` call.
//!
//! Before Criterion runs, the binary checks (and panics otherwise) that
//! * the two paths give bit-identical u on the same samples, so they do the same math;
//! * neither path allocates per step: a counting global allocator sees zero allocations over
//!   1000 steps after warm-up. On failure it prints the backtrace of the first allocation.
//!
//! Run: `cargo bench -p fmu-controller --bench controller_do_step`.

use std::alloc::{GlobalAlloc, Layout, System};
use std::backtrace::Backtrace;
use std::cell::Cell;
use std::hint::black_box;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering::Relaxed};
use std::sync::Mutex;

use criterion::Criterion;
use fmi2_export::in_process::{check, InProcess};
use fmi2_export::sys::fmi2ValueReference;
use fmi2_export::TICKS_PER_SECOND;
use fmu_controller::fmu::ControllerFmu;
use hosmdo_control::{AttitudeController, AxisReference, ControllerParams, Discretization, Sample};

// ---------------------------------------------------------------------------------------------
// Counting allocator

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);
static ALLOCATED_BYTES: AtomicU64 = AtomicU64::new(0);
/// When set, the next counted allocation records its backtrace (and clears the flag).
static TRAP: AtomicBool = AtomicBool::new(false);
static TRAPPED: Mutex<Option<Backtrace>> = Mutex::new(None);

thread_local! {
    /// Set while the trap captures a backtrace, whose own allocations are not counted.
    static IN_TRAP: Cell<bool> = const { Cell::new(false) };
}

struct CountingAllocator;

impl CountingAllocator {
    fn note(&self, size: usize) {
        if IN_TRAP.with(Cell::get) {
            return;
        }
        ALLOCATIONS.fetch_add(1, Relaxed);
        ALLOCATED_BYTES.fetch_add(size as u64, Relaxed);
        if TRAP.swap(false, Relaxed) {
            IN_TRAP.with(|f| f.set(true));
            let bt = Backtrace::force_capture();
            if let Ok(mut slot) = TRAPPED.lock() {
                *slot = Some(bt);
            }
            IN_TRAP.with(|f| f.set(false));
        }
    }
}

// SAFETY: every call is forwarded to `System` unchanged; only counters are touched besides.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        self.note(layout.size());
        System.alloc(layout)
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        self.note(layout.size());
        System.alloc_zeroed(layout)
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        self.note(new_size);
        System.realloc(ptr, layout, new_size)
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations() -> (u64, u64) {
    (ALLOCATIONS.load(Relaxed), ALLOCATED_BYTES.load(Relaxed))
}

// ---------------------------------------------------------------------------------------------
// Synthetic trajectory

/// Communication step: 1 ms, in ticks of 1 ns as the FMU keeps time.
const H_TICKS: i64 = 1_000_000;
const H: f64 = H_TICKS as f64 / TICKS_PER_SECOND as f64;
/// Samples of one period of the trajectory (10 s at 1 ms): the tables repeat exactly.
const PERIOD_STEPS: usize = 10_000;
/// The 21 inputs in `Sample` order: attitude, rates, torque, then per axis angle, d1, d2, d3.
const N_INPUTS: usize = 21;

/// `a sin(w t + p)` and its first four derivatives.
fn sine(a: f64, w: f64, p: f64, t: f64) -> [f64; 5] {
    let (s, c) = (w * t + p).sin_cos();
    [
        a * s,
        a * w * c,
        -a * w * w * s,
        -a * w * w * w * c,
        a * w * w * w * w * s,
    ]
}

fn add(a: [f64; 5], b: [f64; 5]) -> [f64; 5] {
    std::array::from_fn(|i| a[i] + b[i])
}

/// The sample at time `t`: the paper's pitch reference theta_d = 30 deg sin(2 pi t / 10),
/// roll and yaw references of the same kind, and a measured attitude that lags its reference
/// by 20 ms with a 2 Hz wobble of 0.1 deg; rates are the derivative of the measured angles
/// (small-angle kinematics) and torques J times their second derivative plus a constant
/// disturbance, so every observer sees a smooth, non-trivial signal.
fn sample_at(t: f64) -> [f64; N_INPUTS] {
    let deg = std::f64::consts::PI / 180.0;
    let two_pi = 2.0 * std::f64::consts::PI;
    let inertia = ControllerParams::default().inertia;
    // (amplitude, angular frequency, phase) of each reference: periods 5 s, 10 s, 10 s.
    let refs = [
        (20.0 * deg, two_pi / 5.0, 0.0),
        (30.0 * deg, two_pi / 10.0, 0.0),
        (15.0 * deg, two_pi / 10.0, 0.5 * std::f64::consts::PI),
    ];
    let disturbance = [0.01, -0.02, 0.005];
    let mut x = [0.0; N_INPUTS];
    for (a, &(amp, w, p)) in refs.iter().enumerate() {
        let r = sine(amp, w, p, t);
        let wobble = sine(0.1 * deg, two_pi * 2.0, a as f64, t);
        let measured = add(sine(amp, w, p, t - 0.02), wobble);
        x[a] = measured[0];
        x[3 + a] = measured[1];
        x[6 + a] = inertia[a] * measured[2] + disturbance[a];
        x[9 + 4 * a..13 + 4 * a].copy_from_slice(&r[..4]);
    }
    x
}

fn trajectory() -> Vec<[f64; N_INPUTS]> {
    (0..PERIOD_STEPS).map(|k| sample_at(k as f64 * H)).collect()
}

fn to_sample(x: &[f64; N_INPUTS]) -> Sample {
    let reference = std::array::from_fn(|a| AxisReference {
        angle: x[9 + 4 * a],
        d1: x[10 + 4 * a],
        d2: x[11 + 4 * a],
        d3: x[12 + 4 * a],
    });
    Sample {
        attitude: [x[0], x[1], x[2]],
        body_rates: [x[3], x[4], x[5]],
        torque: [x[6], x[7], x[8]],
        reference,
    }
}

/// Seconds of step `k`, exactly as the FMU converts its tick count.
fn time_of(k: u64) -> f64 {
    (k as i64 * H_TICKS) as f64 / TICKS_PER_SECOND as f64
}

const SCHEMES: [(&str, i32, Discretization); 3] = [
    ("implicit", 1, Discretization::Implicit),
    ("taylor", 2, Discretization::Taylor),
    ("euler", 3, Discretization::Euler),
];

// ---------------------------------------------------------------------------------------------
// The FMI path

/// The FMU driven through the real FMI entry code as a co-simulation master would.
struct FmiController {
    fmu: InProcess<ControllerFmu>,
    inputs: [fmi2ValueReference; N_INPUTS],
    u: [fmi2ValueReference; 3],
    step: u64,
    /// Allocations (count, bytes) of fmi2Instantiate .. fmi2ExitInitializationMode.
    setup_allocations: (u64, u64),
}

impl FmiController {
    fn new(discretization: i32) -> Self {
        let before = allocations();
        let fmu = InProcess::<ControllerFmu>::new(&[], &[("discretization", discretization)]);
        let after = allocations();
        let mut names: Vec<String> = Vec::with_capacity(N_INPUTS);
        names.extend(["phi", "theta", "psi"].map(String::from));
        names.extend(["omega_x", "omega_y", "omega_z"].map(String::from));
        names.extend(["tau_x", "tau_y", "tau_z"].map(String::from));
        for angle in ["phi", "theta", "psi"] {
            names.push(format!("{angle}_ref"));
            for k in 1..=3 {
                names.push(format!("{angle}_ref_d{k}"));
            }
        }
        let inputs: [fmi2ValueReference; N_INPUTS] = std::array::from_fn(|i| fmu.vr(&names[i]));
        let u = fmu.vrs(["u_x", "u_y", "u_z"]);
        Self {
            fmu,
            inputs,
            u,
            step: 0,
            setup_allocations: (after.0 - before.0, after.1 - before.1),
        }
    }

    /// One communication point: set the inputs, get u (evaluates), do the step (commits).
    #[inline]
    fn step(&mut self, x: &[f64; N_INPUTS]) -> [f64; 3] {
        let mut u = [0.0; 3];
        let t = time_of(self.step);
        check(self.fmu.set_real(&self.inputs, x), "fmi2SetReal");
        check(self.fmu.get_real(&self.u, &mut u), "fmi2GetReal");
        check(self.fmu.do_step(t, H), "fmi2DoStep");
        self.step += 1;
        u
    }
}

// ---------------------------------------------------------------------------------------------
// The hand-written baseline: the same math with no FMI

struct CoreController {
    controller: AttitudeController,
    step: u64,
}

impl CoreController {
    fn new(discretization: Discretization) -> Self {
        let params = ControllerParams {
            discretization,
            ..ControllerParams::default()
        };
        Self {
            controller: AttitudeController::new(params).expect("valid parameters"),
            step: 0,
        }
    }

    #[inline]
    fn step(&mut self, x: &[f64; N_INPUTS]) -> [f64; 3] {
        let t = time_of(self.step);
        let out = self
            .controller
            .update(&to_sample(x), t, H, &mut [])
            .expect("update");
        self.step += 1;
        out.u
    }
}

// ---------------------------------------------------------------------------------------------
// Checks run before the benchmarks

const WARM_UP_STEPS: usize = 100;
const CHECKED_STEPS: usize = 1000;

/// Both paths on the same samples give bit-identical u (the FMU's defaults are the core's).
fn check_same_math(samples: &[[f64; N_INPUTS]]) {
    for (name, item, scheme) in SCHEMES {
        let mut fmi = FmiController::new(item);
        let mut core = CoreController::new(scheme);
        for (k, x) in samples.iter().enumerate().take(2 * PERIOD_STEPS / 10) {
            let (a, b) = (fmi.step(x), core.step(x));
            assert!(
                a.iter().zip(&b).all(|(p, q)| p.to_bits() == q.to_bits()),
                "{name}: step {k}: FMI u = {a:?}, core u = {b:?}"
            );
        }
    }
}

/// Counts allocations over `CHECKED_STEPS` steps after `WARM_UP_STEPS`; on any, prints the
/// backtrace of the first and returns the count.
fn count_allocations(
    label: &str,
    samples: &[[f64; N_INPUTS]],
    mut step: impl FnMut(&[f64; N_INPUTS]) -> [f64; 3],
) -> u64 {
    let mut it = samples.iter().cycle();
    for x in it.by_ref().take(WARM_UP_STEPS) {
        black_box(step(x));
    }
    let (n0, b0) = allocations();
    TRAP.store(true, Relaxed);
    for x in it.by_ref().take(CHECKED_STEPS) {
        black_box(step(x));
    }
    TRAP.store(false, Relaxed);
    let (n1, b1) = allocations();
    let (n, bytes) = (n1 - n0, b1 - b0);
    println!("allocations {label}: {n} ({bytes} bytes) in {CHECKED_STEPS} steps after warm-up");
    if n > 0 {
        if let Some(bt) = TRAPPED.lock().ok().and_then(|mut s| s.take()) {
            println!("first allocation of {label}:\n{bt}");
        }
    }
    n
}

fn check_no_allocations(samples: &[[f64; N_INPUTS]]) {
    let mut total = 0;
    for (name, item, scheme) in SCHEMES {
        let mut fmi = FmiController::new(item);
        let (n, bytes) = fmi.setup_allocations;
        println!(
            "allocations fmi/{name} fmi2Instantiate .. fmi2ExitInitializationMode: {n} ({bytes} bytes)"
        );
        total += count_allocations(&format!("fmi/{name}"), samples, |x| fmi.step(x));
        let mut core = CoreController::new(scheme);
        total += count_allocations(&format!("core/{name}"), samples, |x| core.step(x));
    }
    assert_eq!(total, 0, "a step allocated (see the backtraces above)");
}

// ---------------------------------------------------------------------------------------------
// Benchmarks

fn benches(c: &mut Criterion, samples: &[[f64; N_INPUTS]]) {
    for (name, item, scheme) in SCHEMES {
        let mut group = c.benchmark_group(format!("controller_step_1ms/{name}"));
        group.bench_function("fmi", |b| {
            let mut fmi = FmiController::new(item);
            let mut it = samples.iter().cycle();
            b.iter(|| fmi.step(black_box(it.next().unwrap())));
        });
        group.bench_function("core", |b| {
            let mut core = CoreController::new(scheme);
            let mut it = samples.iter().cycle();
            b.iter(|| core.step(black_box(it.next().unwrap())));
        });
        group.finish();
    }
}

fn main() {
    let samples = trajectory();
    check_same_math(&samples);
    check_no_allocations(&samples);
    let mut c = Criterion::default().configure_from_args();
    benches(&mut c, &samples);
    c.final_summary();
}
