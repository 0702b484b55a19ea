//! What one implicit observer absorption costs, and what the iteration limit guarantees in time.
//!
//! The work of a backward-Euler absorption (`absorb_implicit`) is bounded by its root solve:
//! at most `MAX_NEWTON_ITERATIONS` Newton and `MAX_BISECTION_ITERATIONS` bisection steps, one
//! polynomial evaluation each. This bench
//! 1. searches a grid of inputs (gains over the whole accepted range, steps of 0.1 to 20 ms,
//!    samples from 1e-12 to 1e6 away from the prediction, both signs) for the most iterations
//!    any absorption takes, per observer order;
//! 2. times absorptions that take 0 iterations (inside the sliding band), the paper's typical
//!    count and the most found;
//! 3. bounds the time of an absorption at `MAX_SOLVER_ITERATIONS` from the worst found, and of
//!    the nine solves of a controller step at that limit.
//!
//! `cargo bench -p hosmdo-control --bench observer_solve`

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::Criterion;
use hosmdo_control::{
    AxisParams, HosmdoGains, HosmdoObserver, ImplicitStep, MAX_SOLVER_ITERATIONS,
};

/// One absorption's inputs: an observer started at 0 and the sample it absorbs.
#[derive(Clone, Copy, Debug)]
struct Case<const N: usize> {
    observer: HosmdoObserver<N>,
    measurement: f64,
    known_input: f64,
    h: f64,
}

impl<const N: usize> Case<N> {
    fn new(gains: HosmdoGains<N>, measurement: f64, h: f64) -> Option<Self> {
        let observer = HosmdoObserver::new(1.0, gains, 0.0).ok()?;
        Some(Self {
            observer,
            measurement,
            known_input: 0.0,
            h,
        })
    }

    fn absorb(&self) -> ImplicitStep<N> {
        self.observer
            .absorb_implicit(self.measurement, self.known_input, self.h)
            .expect("the grid holds valid inputs only")
    }

    fn iterations(&self) -> u32 {
        self.absorb().iterations
    }
}

/// Every beta the observer accepts, on a log grid (range::BETA is 1e-6 to 1e6).
const BETA_DECADES: [f64; 7] = [1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6];
const STEPS: [f64; 5] = [1e-4, 5e-4, 1e-3, 4e-3, 2e-2];

fn sample_offsets() -> impl Iterator<Item = f64> {
    (-12..=6).flat_map(|e| {
        let m = 10f64.powi(e);
        [m, 3.0 * m, -m, -3.0 * m]
    })
}

/// The input with the most iterations over the grid, with every beta scaled from `base` by one
/// decade factor per beta (so the grid covers steep and flat polynomials alike).
fn worst<const N: usize>(base: HosmdoGains<N>) -> (Case<N>, u32, u64) {
    let mut best: Option<(Case<N>, u32)> = None;
    let mut tried = 0u64;
    let combos = BETA_DECADES.len().pow(N as u32 + 1);
    for combo in 0..combos {
        let mut rest = combo;
        let mut scale = |b: f64| {
            let f = BETA_DECADES[rest % BETA_DECADES.len()];
            rest /= BETA_DECADES.len();
            (b * f).clamp(1e-6, 1e6)
        };
        let beta0 = scale(base.beta0);
        let betas = base.betas.map(&mut scale);
        let gains = HosmdoGains::new(beta0, betas);
        for &h in &STEPS {
            for x in sample_offsets() {
                let Some(case) = Case::new(gains, x, h) else {
                    continue;
                };
                tried += 1;
                let it = case.iterations();
                if best.is_none_or(|(_, b)| it > b) {
                    best = Some((case, it));
                }
            }
        }
    }
    let (case, it) = best.expect("the grid is not empty");
    (case, it, tried)
}

/// Median time of one absorption, measured over batches.
fn time_of<const N: usize>(case: &Case<N>) -> Duration {
    const BATCH: u32 = 2000;
    let mut samples: Vec<Duration> = (0..41)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..BATCH {
                black_box(black_box(case).absorb());
            }
            start.elapsed() / BATCH
        })
        .collect();
    samples.sort_unstable();
    samples[samples.len() / 2]
}

fn report<const N: usize>(name: &str, base: HosmdoGains<N>, typical: Case<N>) -> Duration {
    let sliding = Case::new(base, 0.0, 1e-3).expect("valid");
    let (worst_case, worst_it, tried) = worst(base);
    let points = [
        (sliding.iterations(), time_of(&sliding)),
        (typical.iterations(), time_of(&typical)),
        (worst_it, time_of(&worst_case)),
    ];
    // Each iteration is one polynomial evaluation (a bisection step costs no more than a Newton
    // step), so with a fixed cost F and p per iteration, t = F + k p, and scaling the worst
    // found (k iterations) to the limit, t_k * LIMIT / k >= F + LIMIT * p, bounds the time of
    // an absorption at the limit from above.
    let (worst_it_at, worst_t) = points[2];
    let at_limit =
        worst_t.as_nanos() as f64 * MAX_SOLVER_ITERATIONS as f64 / worst_it_at.max(1) as f64;
    println!("{name}: the most iterations in {tried} grid inputs: {worst_it} (limit {MAX_SOLVER_ITERATIONS})");
    println!("  {:>12} {:>12} {:>12}", "iterations", "ns", "what");
    for ((it, t), what) in points
        .iter()
        .zip(["sliding band", "paper, 1 ms", "worst found"])
    {
        println!("  {it:>12} {:>12.1} {what:>12}", t.as_nanos() as f64);
    }
    println!("  an absorption at the limit: at most {at_limit:.0} ns ({worst_t:?} x {MAX_SOLVER_ITERATIONS} / {worst_it_at})");
    Duration::from_nanos(at_limit.max(0.0) as u64)
}

fn main() {
    let paper = AxisParams::PAPER;
    // A typical sample of the paper's loop: a 1 ms step, a sample 1e-6 off the prediction.
    let typical3 = Case::new(paper.hosmdo1, 1e-6, 1e-3).expect("valid");
    let typical2 = Case::new(paper.hosmdo2, 1e-6, 1e-3).expect("valid");
    let order3 = report("HOSMDO1 (n = 3)", paper.hosmdo1, typical3);
    let order2 = report("HOSMDO2/3 (n = 2)", paper.hosmdo2, typical2);
    // A controller step solves HOSMDO1, HOSMDO2 and HOSMDO3 on each of the three axes.
    let step = 3 * order3 + 6 * order2;
    println!(
        "nine solves at the limit: at most {:.2} us per controller step, on top of the rest of its work",
        step.as_secs_f64() * 1e6
    );

    let mut c = Criterion::default().configure_from_args();
    let mut group = c.benchmark_group("absorb_implicit");
    group.bench_function("HOSMDO1, paper, 1 ms", |b| {
        b.iter(|| black_box(black_box(&typical3).absorb()))
    });
    group.bench_function("HOSMDO2, paper, 1 ms", |b| {
        b.iter(|| black_box(black_box(&typical2).absorb()))
    });
    group.finish();
    c.final_summary();
}
