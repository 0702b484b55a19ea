//! The controller's worst case over the paper's 50 s scenario at 1 ms, per observer
//! discretization: the latency of `fmi2GetReal(u)` plus `fmi2DoStep` at every communication
//! point (the work a master waits for once the inputs are set), through the FMI entry code.
//!
//! The closed loop's controller inputs are replayed from the CSV that `ssprun` records of the
//! scenario (`scripts/benchmarks.py` writes them; by hand, for each discretization D):
//!
//! ```sh
//! target/release/ssprun run target/fmu/QuadrotorAttitudeLoop.ssp --set controller.discretization=D \
//!     --signals <the 21 inputs' sources>,controller.u_x,controller.u_y,controller.u_z \
//!     --output target/worst-case/D.csv
//! ```
//!
//! The controller is deterministic, so fed the recorded inputs it computes the recorded u bit
//! for bit (checked at every point): this is the closed loop as the controller sees it. Each
//! scenario runs `RUNS` times on fresh instances; the table gives the median, p99, p99.9 and
//! maximum over all points of all runs, and the bound the code guarantees: 9 observers per step,
//! each root solve at most `MAX_NEWTON_ITERATIONS` Newton and `MAX_BISECTION_ITERATIONS`
//! bisection steps.
//!
//! Run: `cargo bench -p fmu-controller --bench controller_worst_case` (`WORST_CASE_DIR`
//! overrides `target/worst-case`).

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use fmi2_export::in_process::{check, InProcess};
use fmi2_export::sys::fmi2ValueReference;
use fmu_controller::fmu::ControllerFmu;
use hosmdo_control::{MAX_BISECTION_ITERATIONS, MAX_NEWTON_ITERATIONS, MAX_SOLVER_ITERATIONS};

/// Where each controller input comes from in the loop (component.variable = input's name).
const INPUTS: [(&str, &str); 21] = [
    ("plant", "phi"),
    ("plant", "theta"),
    ("plant", "psi"),
    ("plant", "omega_x"),
    ("plant", "omega_y"),
    ("plant", "omega_z"),
    ("plant", "tau_x"),
    ("plant", "tau_y"),
    ("plant", "tau_z"),
    ("reference", "phi_ref"),
    ("reference", "phi_ref_d1"),
    ("reference", "phi_ref_d2"),
    ("reference", "phi_ref_d3"),
    ("reference", "theta_ref"),
    ("reference", "theta_ref_d1"),
    ("reference", "theta_ref_d2"),
    ("reference", "theta_ref_d3"),
    ("reference", "psi_ref"),
    ("reference", "psi_ref_d1"),
    ("reference", "psi_ref_d2"),
    ("reference", "psi_ref_d3"),
];
const U: [&str; 3] = ["u_x", "u_y", "u_z"];
const SCHEMES: [(&str, i32); 3] = [("implicit", 1), ("taylor", 2), ("euler", 3)];
const H: f64 = 1e-3;
/// Fresh instances per scenario: 5 x 50 001 points.
const RUNS: usize = 5;
/// Observers per step: HOSMDO1-3 on each of the three axes.
const OBSERVERS: u32 = 9;

/// The `--signals` list of the recording, inputs' sources then the commands.
fn signals() -> String {
    let mut s: Vec<String> = INPUTS.iter().map(|(c, v)| format!("{c}.{v}")).collect();
    s.extend(U.iter().map(|u| format!("controller.{u}")));
    s.join(",")
}

struct Scenario {
    time: Vec<f64>,
    inputs: Vec<[f64; 21]>,
    u: Vec<[f64; 3]>,
}

fn read(path: &PathBuf, scheme: &str) -> Scenario {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; record it with\n  target/release/ssprun run target/fmu/QuadrotorAttitudeLoop.ssp \
             --set controller.discretization={scheme} --signals {} --output {}",
            path.display(),
            signals(),
            path.display()
        )
    });
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{}: no column {name}", path.display()))
    };
    let input_cols: Vec<usize> = INPUTS
        .iter()
        .map(|(c, v)| col(&format!("{c}.{v}")))
        .collect();
    let u_cols: Vec<usize> = U.iter().map(|u| col(&format!("controller.{u}"))).collect();
    let mut s = Scenario {
        time: Vec::new(),
        inputs: Vec::new(),
        u: Vec::new(),
    };
    for line in lines.filter(|l| !l.is_empty()) {
        let x: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        s.time.push(x[0]);
        s.inputs.push(std::array::from_fn(|i| x[input_cols[i]]));
        s.u.push(std::array::from_fn(|i| x[u_cols[i]]));
    }
    s
}

/// The latencies (ns) of get u + do step at every point of one run on a fresh instance.
fn run(scheme: &str, item: i32, s: &Scenario, out: &mut Vec<u64>) {
    let mut fmu = InProcess::<ControllerFmu>::new(&[], &[("discretization", item)]);
    let names: Vec<&str> = INPUTS.iter().map(|(_, v)| *v).collect();
    let inputs: [fmi2ValueReference; 21] = std::array::from_fn(|i| fmu.vr(names[i]));
    let u_vrs = fmu.vrs(U);
    let mut u = [0.0; 3];
    // The last row is the stop time: no step from it.
    for k in 0..s.time.len() - 1 {
        check(fmu.set_real(&inputs, &s.inputs[k]), "fmi2SetReal");
        let began = Instant::now();
        check(fmu.get_real(&u_vrs, &mut u), "fmi2GetReal");
        check(fmu.do_step(s.time[k], H), "fmi2DoStep");
        out.push(began.elapsed().as_nanos() as u64);
        black_box(&u);
        assert!(
            u.iter()
                .zip(&s.u[k])
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "{scheme}: t = {}: u = {u:?}, the recording has {:?}",
            s.time[k],
            s.u[k]
        );
    }
}

fn quantile(sorted: &[u64], q: f64) -> f64 {
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i] as f64 / 1e3
}

fn main() {
    // `--signals`: print the recording's --signals list (scripts/benchmarks.py asks).
    if std::env::args().any(|a| a == "--signals") {
        println!("{}", signals());
        return;
    }
    // `cargo test --benches` runs bench binaries without `--bench`: nothing to time then.
    if !std::env::args().any(|a| a == "--bench") {
        println!("controller_worst_case: run it with `cargo bench`");
        return;
    }
    let dir = std::env::var_os("WORST_CASE_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/worst-case"));
    println!(
        "bound: {OBSERVERS} observer solves per step, each at most {MAX_NEWTON_ITERATIONS} Newton + \
         {MAX_BISECTION_ITERATIONS} bisection = {MAX_SOLVER_ITERATIONS} polynomial evaluations: \
         {} per step",
        OBSERVERS * MAX_SOLVER_ITERATIONS
    );
    println!();
    println!("| discretization | points | median (us) | p99 (us) | p99.9 (us) | max (us) |");
    println!("|---|---|---|---|---|---|");
    for (scheme, item) in SCHEMES {
        let s = read(&dir.join(format!("{scheme}.csv")), scheme);
        let mut ns = Vec::with_capacity(RUNS * s.time.len());
        for _ in 0..RUNS {
            run(scheme, item, &s, &mut ns);
        }
        ns.sort_unstable();
        println!(
            "| `{scheme}` | {} | {:.2} | {:.2} | {:.2} | {:.2} |",
            ns.len(),
            quantile(&ns, 0.5),
            quantile(&ns, 0.99),
            quantile(&ns, 0.999),
            quantile(&ns, 1.0)
        );
    }
}
