//! `--realtime [FACTOR]`: communication point t_k is due at wall time origin + (t_k - t_0) /
//! FACTOR on the monotonic clock (absolute deadlines, so lateness never accumulates into drift),
//! and the latency of every coupled step and of every FMU's `fmi2DoStep` is kept in buffers
//! sized before the run.

use std::time::{Duration, Instant};

/// Pacing state and latency records of one run.
pub struct Pacer {
    factor: f64,
    origin: Instant,
    n_components: usize,
    /// Wall time of each coupled step: exchange at t_k plus every `fmi2DoStep` (ns).
    step_ns: Vec<u64>,
    /// `fmi2DoStep` of component c in step k at `k * n_components + c` (ns).
    do_step_ns: Vec<u64>,
    overruns: u64,
    worst_lateness: Duration,
}

impl Pacer {
    /// `factor` 1 is real time, 2 twice as fast; buffers for `n_steps` steps.
    pub fn new(factor: f64, n_steps: usize, n_components: usize) -> Pacer {
        Pacer {
            factor,
            origin: Instant::now(),
            n_components,
            step_ns: Vec::with_capacity(n_steps),
            do_step_ns: Vec::with_capacity(n_steps * n_components),
            overruns: 0,
            worst_lateness: Duration::ZERO,
        }
    }

    /// Starts the clock: t_0 is due now.
    pub(crate) fn start(&mut self) {
        self.origin = Instant::now();
    }

    /// Waits until the point `elapsed` simulated seconds after t_0 is due; counts an overrun
    /// when the previous step ended after that deadline. Returns when the step's work starts.
    pub(crate) fn wait_for(&mut self, elapsed: f64) -> Instant {
        let deadline = self.origin + Duration::from_secs_f64(elapsed / self.factor);
        let now = Instant::now();
        if now < deadline {
            std::thread::sleep(deadline - now);
        } else if elapsed > 0.0 {
            self.overruns += 1;
            self.worst_lateness = self.worst_lateness.max(now - deadline);
        }
        Instant::now()
    }

    pub(crate) fn record_do_step(&mut self, started: Instant) {
        if self.do_step_ns.len() < self.do_step_ns.capacity() {
            self.do_step_ns.push(started.elapsed().as_nanos() as u64);
        }
    }

    pub(crate) fn record_step(&mut self, started: Instant) {
        if self.step_ns.len() < self.step_ns.capacity() {
            self.step_ns.push(started.elapsed().as_nanos() as u64);
        }
    }

    /// The statistics of the run so far; `names` are the components in order.
    pub fn report(&self, names: &[String]) -> PacingReport {
        let per_fmu = names
            .iter()
            .enumerate()
            .map(|(c, name)| {
                let samples = self
                    .do_step_ns
                    .iter()
                    .skip(c)
                    .step_by(self.n_components.max(1))
                    .copied()
                    .collect();
                (name.clone(), Latency::of(samples))
            })
            .collect();
        PacingReport {
            factor: self.factor,
            steps: self.step_ns.len(),
            overruns: self.overruns,
            worst_lateness: self.worst_lateness,
            total: Latency::of(self.step_ns.clone()),
            per_fmu,
        }
    }
}

/// A latency distribution (nearest-rank percentiles).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Latency {
    pub samples: usize,
    pub median: Duration,
    pub p99: Duration,
    pub p999: Duration,
    pub max: Duration,
}

impl Latency {
    pub fn of(mut ns: Vec<u64>) -> Latency {
        if ns.is_empty() {
            return Latency::default();
        }
        ns.sort_unstable();
        let at = |q: f64| {
            let rank = (q * ns.len() as f64).ceil() as usize;
            Duration::from_nanos(ns[rank.clamp(1, ns.len()) - 1])
        };
        Latency {
            samples: ns.len(),
            median: at(0.5),
            p99: at(0.99),
            p999: at(0.999),
            max: Duration::from_nanos(ns[ns.len() - 1]),
        }
    }
}

/// What `--realtime` prints at the end of a run.
#[derive(Clone, Debug)]
pub struct PacingReport {
    pub factor: f64,
    pub steps: usize,
    pub overruns: u64,
    pub worst_lateness: Duration,
    pub total: Latency,
    pub per_fmu: Vec<(String, Latency)>,
}

impl std::fmt::Display for PacingReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let us = |d: Duration| d.as_secs_f64() * 1e6;
        writeln!(
            f,
            "real time x{}: {} steps, {} overruns (worst {:.1} us late)",
            self.factor,
            self.steps,
            self.overruns,
            us(self.worst_lateness)
        )?;
        writeln!(
            f,
            "{:24} {:>10} {:>10} {:>10} {:>10}",
            "latency (us)", "median", "p99", "p99.9", "max"
        )?;
        let mut row = |name: &str, l: &Latency| {
            writeln!(
                f,
                "{:24} {:>10.2} {:>10.2} {:>10.2} {:>10.2}",
                name,
                us(l.median),
                us(l.p99),
                us(l.p999),
                us(l.max)
            )
        };
        row("coupled step", &self.total)?;
        for (name, l) in &self.per_fmu {
            row(&format!("{name} fmi2DoStep"), l)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_are_nearest_rank() {
        let l = Latency::of((1..=1000).collect());
        assert_eq!(l.median, Duration::from_nanos(500));
        assert_eq!(l.p99, Duration::from_nanos(990));
        assert_eq!(l.p999, Duration::from_nanos(999));
        assert_eq!(l.max, Duration::from_nanos(1000));
        assert_eq!(Latency::of(vec![7]).p999, Duration::from_nanos(7));
    }
}
