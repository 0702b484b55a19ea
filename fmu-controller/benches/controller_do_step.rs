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
//! `controller_calls/*` times pieces of the FMI path alone: `fmi2SetReal` of the 21 inputs,
//! `fmi2GetReal` of u when the outputs are current, and a whole instance's life with default
//! parameters (`fmi2Instantiate`, `fmi2SetupExperiment`, `fmi2EnterInitializationMode`,
//! `fmi2ExitInitializationMode`, `fmi2FreeInstance`), whose allocations the binary prints
//! before Criterion runs (the first instantiation in a process builds the variable table the
//! later ones share, so it is counted apart).
//!
//! It also prints fmi / core from the fastest of 200 interleaved blocks of 1000 steps of each
//! path, a ratio that the load of a shared machine moves far less than Criterion's.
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
// The ratio on a loaded machine

/// Blocks of this many steps, FMI and core alternating.
const BLOCK: usize = 1000;
const BLOCKS: usize = 200;

/// fmi / core per discretization from the fastest of `BLOCKS` interleaved blocks of `BLOCK`
/// steps each: other jobs on the machine only ever add time, and alternating the two paths
/// block by block exposes both to the same load, where Criterion times them seconds apart.
fn print_interleaved_ratios(samples: &[[f64; N_INPUTS]]) {
    for (name, item, scheme) in SCHEMES {
        let mut fmi = FmiController::new(item);
        let mut core = CoreController::new(scheme);
        let (mut it_f, mut it_c) = (samples.iter().cycle(), samples.iter().cycle());
        let (mut best_f, mut best_c) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..BLOCKS {
            let began = std::time::Instant::now();
            for x in it_f.by_ref().take(BLOCK) {
                black_box(fmi.step(black_box(x)));
            }
            best_f = best_f.min(began.elapsed().as_secs_f64());
            let began = std::time::Instant::now();
            for x in it_c.by_ref().take(BLOCK) {
                black_box(core.step(black_box(x)));
            }
            best_c = best_c.min(began.elapsed().as_secs_f64());
        }
        let us = |s: f64| s / BLOCK as f64 * 1e6;
        println!(
            "interleaved {name}: fmi {:.3} us, core {:.3} us per step, fmi / core {:.2}x",
            us(best_f),
            us(best_c),
            best_f / best_c
        );
    }
}

// ---------------------------------------------------------------------------------------------
// A whole instance's life

struct Life {
    name: std::ffi::CString,
    guid: std::ffi::CString,
    callbacks: Box<fmi2_export::sys::fmi2CallbackFunctions>,
}

impl Life {
    fn new() -> Self {
        // From the committed description, so that nothing of the model is built before the
        // first life.
        let xml = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../modelDescription/HosmdoAttitudeController.xml"
        ))
        .expect("the committed model description");
        let at = xml.find(" guid=\"").expect("a guid attribute") + 7;
        let guid = xml[at..at + xml[at..].find('"').unwrap()].to_string();
        Life {
            name: std::ffi::CString::new("controller").unwrap(),
            guid: std::ffi::CString::new(guid).unwrap(),
            callbacks: Box::new(fmi2_export::sys::fmi2CallbackFunctions {
                logger: Some(fmi2_export::sys::logger::callback_logger_handler),
                allocateMemory: None,
                freeMemory: None,
                stepFinished: None,
                componentEnvironment: std::ptr::null_mut(),
            }),
        }
    }

    /// Instantiate, set up, initialize with the defaults, free.
    fn cycle(&self) {
        use fmi2_export::ffi;
        type M = ControllerFmu;
        // SAFETY: valid strings and callbacks that outlive the instance; the handle is used
        // only while live.
        unsafe {
            let c = ffi::instantiate::<M>(
                self.name.as_ptr(),
                fmi2_export::sys::fmi2Type_fmi2CoSimulation,
                self.guid.as_ptr(),
                std::ptr::null(),
                &*self.callbacks,
                0,
                0,
            );
            assert!(!c.is_null(), "fmi2Instantiate failed");
            check(
                ffi::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
                "fmi2SetupExperiment",
            );
            check(
                ffi::enter_initialization_mode::<M>(c),
                "fmi2EnterInitializationMode",
            );
            check(
                ffi::exit_initialization_mode::<M>(c),
                "fmi2ExitInitializationMode",
            );
            ffi::free_instance::<M>(black_box(c));
        }
    }
}

/// Allocations of the first instance's life in this process and of each later one.
fn print_life_allocations() {
    let life = Life::new();
    for which in ["first", "later"] {
        let before = allocations();
        let began = std::time::Instant::now();
        life.cycle();
        let took = began.elapsed();
        let after = allocations();
        println!(
            "an instance's life (instantiate .. free, defaults), {which}: {:.1} us, {} allocations ({} bytes)",
            took.as_secs_f64() * 1e6,
            after.0 - before.0,
            after.1 - before.1
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Benchmarks

fn call_benches(c: &mut Criterion, samples: &[[f64; N_INPUTS]]) {
    let mut group = c.benchmark_group("controller_calls");
    group.bench_function("set_21_inputs", |b| {
        let mut fmi = FmiController::new(1);
        let mut it = samples.iter().cycle();
        b.iter(|| {
            let x = black_box(it.next().unwrap());
            check(fmi.fmu.set_real(&fmi.inputs, x), "fmi2SetReal")
        });
    });
    group.bench_function("get_u_current", |b| {
        let mut fmi = FmiController::new(1);
        fmi.step(&samples[0]);
        let mut u = [0.0; 3];
        check(fmi.fmu.get_real(&fmi.u, &mut u), "fmi2GetReal");
        b.iter(|| check(fmi.fmu.get_real(&fmi.u, black_box(&mut u)), "fmi2GetReal"));
    });
    group.bench_function("instance_life", |b| {
        let life = Life::new();
        b.iter(|| life.cycle());
    });
    group.finish();
}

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
    // First, so that the first life is the process's first instantiation.
    print_life_allocations();
    let samples = trajectory();
    check_same_math(&samples);
    check_no_allocations(&samples);
    print_interleaved_ratios(&samples);
    let mut c = Criterion::default().configure_from_args();
    benches(&mut c, &samples);
    call_benches(&mut c, &samples);
    c.final_summary();
}
