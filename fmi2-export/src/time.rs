//! Simulation time as integer ticks of 1 ns, so that communication points never drift and
//! instants such as `t_k + t_d` are exact (as libcosim does).

use serde::{Deserialize, Serialize};

/// Ticks per second of [`Time`].
pub const TICKS_PER_SECOND: i64 = 1_000_000_000;

/// An instant, in integer nanoseconds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct Time(pub i64);

impl Time {
    pub const ZERO: Time = Time(0);

    /// Largest magnitude of a time in seconds (about 292 years would overflow the ticks; a
    /// billion seconds is plenty and keeps every sum of two times in range).
    pub const MAX_SECONDS: f64 = 1.0e9;
    const MAX_TICKS: i64 = 1_000_000_000 * TICKS_PER_SECOND;

    /// The nearest tick to `seconds`, or `None` for non-finite or out-of-range values.
    pub fn from_seconds(seconds: f64) -> Option<Time> {
        if !seconds.is_finite() || seconds.abs() > Self::MAX_SECONDS {
            return None;
        }
        Some(Time((seconds * TICKS_PER_SECOND as f64).round() as i64))
    }

    /// `ticks` as a time, or `None` beyond [`Self::MAX_SECONDS`].
    pub fn from_ticks(ticks: i64) -> Option<Time> {
        (ticks.checked_abs()? <= Self::MAX_TICKS).then_some(Time(ticks))
    }

    /// Seconds, as the nearest double to the exact tick count / 1e9.
    #[inline]
    pub fn seconds(self) -> f64 {
        self.0 as f64 / TICKS_PER_SECOND as f64
    }

    #[inline]
    pub fn ticks(self) -> i64 {
        self.0
    }
}

/// A communication step from `start` to `end` (`end > start`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Step {
    pub start: Time,
    pub end: Time,
}

impl Step {
    /// The step size in seconds.
    #[inline]
    pub fn h(&self) -> f64 {
        (self.end.0 - self.start.0) as f64 / TICKS_PER_SECOND as f64
    }
}

/// How far a requested communication point may lie from the FMU's own time and still count as
/// continuing it: 1 ns, growing with |t| so that a master that accumulates `t += h` in floating
/// point over a long run (FMIKit#310) is accepted.
pub fn communication_point_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accumulated_float_time_maps_to_exact_ticks() {
        let mut t = 0.0_f64;
        let mut ticks = Time::ZERO;
        for _ in 0..50_000 {
            let next = Time::from_seconds(t + 1e-3).unwrap();
            assert_eq!(next.0 - ticks.0, 1_000_000);
            ticks = next;
            t += 1e-3;
        }
        assert_eq!(ticks, Time(50 * TICKS_PER_SECOND));
        assert_eq!(ticks.seconds(), 50.0);
        assert!(
            (t - 50.0).abs() > 0.0,
            "the float sum drifts, the ticks do not"
        );
        assert!((t - 50.0).abs() < communication_point_tolerance(50.0));
    }

    #[test]
    fn non_finite_and_huge_times_are_refused() {
        assert_eq!(Time::from_seconds(f64::NAN), None);
        assert_eq!(Time::from_seconds(f64::INFINITY), None);
        assert_eq!(Time::from_seconds(1e300), None);
        assert_eq!(Time::from_seconds(-0.5e-9), Some(Time(-1)));
        assert_eq!(
            Step {
                start: Time(0),
                end: Time(7_000_000)
            }
            .h(),
            0.007
        );
    }
}
