//! Gaussian sensor noise on the measured outputs, one independent sample per channel and
//! communication point.

use crate::counter::{self, Stream};
use crate::error::{check, EnvError};
use crate::range;

/// Measured channels: 0-2 the Euler angles phi, theta, psi (rad), 3-5 the body rates
/// omega_x, omega_y, omega_z (rad/s), 6-8 the actuator torques tau_x, tau_y, tau_z (N m).
pub const CHANNELS: usize = 9;

/// `noise.*`: standard deviations per kind of measurement and the seed. All zero is off.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NoiseParams {
    /// `noise.angle_std` (rad), on phi, theta, psi.
    pub angle_std: f64,
    /// `noise.rate_std` (rad/s), on omega_x, omega_y, omega_z.
    pub rate_std: f64,
    /// `noise.torque_std` (N m), on tau_x, tau_y, tau_z.
    pub torque_std: f64,
    /// `noise.seed`.
    pub seed: i32,
}

impl Default for NoiseParams {
    /// Off, seed 1.
    fn default() -> Self {
        NoiseParams {
            angle_std: 0.0,
            rate_std: 0.0,
            torque_std: 0.0,
            seed: 1,
        }
    }
}

impl NoiseParams {
    /// Checks every parameter against its [`range`]; the error names the first offending one.
    pub fn validate(&self) -> Result<(), EnvError> {
        check("noise.angle_std", self.angle_std, range::ANGLE_STD)?;
        check("noise.rate_std", self.rate_std, range::RATE_STD)?;
        check("noise.torque_std", self.torque_std, range::TORQUE_STD)?;
        check_seed("noise.seed", self.seed)
    }
}

pub(crate) fn check_seed(name: &'static str, seed: i32) -> Result<(), EnvError> {
    let (min, max) = range::SEED;
    check(name, seed.into(), (min.into(), max.into()))
}

/// The noise of one configuration; a pure function of time and channel.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SensorNoise {
    params: NoiseParams,
}

impl SensorNoise {
    /// The noise for validated `params`.
    pub fn new(params: NoiseParams) -> Result<Self, EnvError> {
        params.validate()?;
        Ok(SensorNoise { params })
    }

    /// The parameters it was built from.
    pub fn params(&self) -> &NoiseParams {
        &self.params
    }

    /// Whether every standard deviation is zero: the samples are all exactly 0.
    pub fn is_off(&self) -> bool {
        self.params.angle_std == 0.0 && self.params.rate_std == 0.0 && self.params.torque_std == 0.0
    }

    /// The standard deviation of `channel` (see [`CHANNELS`]); 0 beyond the last channel.
    pub fn std_dev(&self, channel: usize) -> f64 {
        match channel {
            0..=2 => self.params.angle_std,
            3..=5 => self.params.rate_std,
            6..=8 => self.params.torque_std,
            _ => 0.0,
        }
    }

    /// A standard normal number for `channel` at the communication point `time_ticks` (the
    /// FMI layer's integer nanoseconds): the same for the same seed, time and channel, and
    /// independent across times, channels and seeds.
    pub fn standard_sample(&self, time_ticks: i64, channel: usize) -> f64 {
        let at = |draw: u64| {
            counter::bits(
                Stream::Noise,
                self.params.seed,
                time_ticks as u64,
                ((channel as u64) << 1) | draw,
            )
        };
        counter::standard_normal(at(0), at(1))
    }

    /// The noise added to `channel` at `time_ticks`: [`Self::standard_sample`] times the
    /// channel's standard deviation. Exactly 0 when that is 0 (nothing is drawn).
    pub fn sample(&self, time_ticks: i64, channel: usize) -> f64 {
        let std_dev = self.std_dev(channel);
        if std_dev == 0.0 {
            0.0
        } else {
            std_dev * self.standard_sample(time_ticks, channel)
        }
    }

    /// Three measured values of channels `first_channel ..` with their noise at `time_ticks`;
    /// a channel whose standard deviation is 0 is returned exactly as it is.
    pub fn measured(&self, time_ticks: i64, first_channel: usize, values: [f64; 3]) -> [f64; 3] {
        core::array::from_fn(|i| {
            let channel = first_channel + i;
            if self.std_dev(channel) == 0.0 {
                values[i]
            } else {
                values[i] + self.sample(time_ticks, channel)
            }
        })
    }

    /// [`Self::sample`] for every channel, in the order of [`CHANNELS`].
    pub fn samples(&self, time_ticks: i64) -> [f64; CHANNELS] {
        core::array::from_fn(|channel| self.sample(time_ticks, channel))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;

    const MS: i64 = 1_000_000;

    fn noise(seed: i32) -> SensorNoise {
        SensorNoise::new(NoiseParams {
            angle_std: 1e-4,
            rate_std: 1e-3,
            torque_std: 2e-4,
            seed,
        })
        .unwrap()
    }

    fn mean_and_std(x: &[f64]) -> (f64, f64) {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0);
        (mean, var.sqrt())
    }

    #[test]
    fn each_channel_has_its_standard_deviation_and_zero_mean() {
        // 100 s at 1 ms: the sample standard deviation is within ~0.5 % (3 sigma ~ 0.7 %).
        let n = noise(7);
        for channel in 0..CHANNELS {
            let x: Vec<f64> = (0..100_000).map(|k| n.sample(k * MS, channel)).collect();
            let (mean, std_dev) = mean_and_std(&x);
            let expected = n.std_dev(channel);
            assert!(
                (std_dev / expected - 1.0).abs() < 0.01,
                "channel {channel}: std {std_dev:e} vs {expected:e}"
            );
            assert!(
                mean.abs() < 0.02 * expected,
                "channel {channel}: mean {mean:e}"
            );
        }
    }

    #[test]
    fn the_samples_are_gaussian() {
        // Fractions within 1, 2 and 3 standard deviations of a normal law.
        let n = noise(3);
        let x: Vec<f64> = (0..200_000).map(|k| n.standard_sample(k * MS, 4)).collect();
        for (k, expected) in [(1.0, 0.682_69), (2.0, 0.954_50), (3.0, 0.997_30)] {
            let inside = x.iter().filter(|v| v.abs() < k).count() as f64 / x.len() as f64;
            assert!((inside - expected).abs() < 0.004, "{k} sigma: {inside}");
        }
        // Heavy tails would show in the fourth moment (3 for a normal law).
        let kurtosis = x.iter().map(|v| v.powi(4)).sum::<f64>() / x.len() as f64;
        assert!((kurtosis - 3.0).abs() < 0.1, "kurtosis {kurtosis}");
    }

    #[test]
    fn channels_and_successive_points_are_uncorrelated() {
        let n = noise(1);
        let series = |channel: usize, shift: i64| -> Vec<f64> {
            (0..50_000)
                .map(|k| n.standard_sample((k + shift) * MS, channel))
                .collect()
        };
        let corr = |a: &[f64], b: &[f64]| {
            a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>() / a.len() as f64
        };
        let a = series(0, 0);
        // 1 / sqrt(50000) = 0.0045: 4 sigma.
        assert!(corr(&a, &series(1, 0)).abs() < 0.018);
        assert!(corr(&a, &series(0, 1)).abs() < 0.018);
        assert!(corr(&series(3, 0), &series(6, 0)).abs() < 0.018);
    }

    #[test]
    fn a_sample_depends_on_seed_time_and_channel_only() {
        let (a, b) = (noise(5), noise(5));
        let t = 12_345 * MS;
        // Any order of evaluation, any number of times.
        let first = a.samples(t);
        let _ = a.samples(t + MS);
        assert_eq!(first, b.samples(t));
        assert_eq!(first, a.samples(t));
        assert_ne!(first, noise(6).samples(t));
        assert_ne!(first, a.samples(t + 1));
        assert!(first.iter().all(|v| *v != 0.0));
    }

    #[test]
    fn off_is_exactly_zero_and_the_default() {
        let off = SensorNoise::new(NoiseParams::default()).unwrap();
        assert!(off.is_off());
        assert_eq!(off.samples(17 * MS), [0.0; CHANNELS]);
        let angles_only = SensorNoise::new(NoiseParams {
            angle_std: 1e-3,
            ..NoiseParams::default()
        })
        .unwrap();
        let s = angles_only.samples(MS);
        assert!(s[..3].iter().all(|v| *v != 0.0));
        assert_eq!(&s[3..], &[0.0; 6]);
    }

    #[test]
    fn measured_values_pass_untouched_where_the_noise_is_off() {
        let angles_only = SensorNoise::new(NoiseParams {
            angle_std: 1e-3,
            ..NoiseParams::default()
        })
        .unwrap();
        let rates = [-0.0, 1.5, f64::MIN_POSITIVE];
        let same = angles_only.measured(MS, 3, rates);
        assert_eq!(same.map(f64::to_bits), rates.map(f64::to_bits));
        let noisy = angles_only.measured(MS, 0, [0.1, 0.2, 0.3]);
        let expect = [0, 1, 2].map(|i| [0.1, 0.2, 0.3][i] + angles_only.sample(MS, i));
        assert_eq!(noisy, expect);
    }

    #[test]
    fn out_of_range_parameters_are_named() {
        let bad = |p: NoiseParams| SensorNoise::new(p).unwrap_err();
        let d = NoiseParams::default();
        for (p, name) in [
            (
                NoiseParams {
                    angle_std: -1e-9,
                    ..d
                },
                "noise.angle_std",
            ),
            (
                NoiseParams {
                    rate_std: f64::NAN,
                    ..d
                },
                "noise.rate_std",
            ),
            (
                NoiseParams {
                    torque_std: 2e3,
                    ..d
                },
                "noise.torque_std",
            ),
            (NoiseParams { seed: -1, ..d }, "noise.seed"),
        ] {
            let EnvError::InvalidParameter { name: got, .. } = bad(p) else {
                panic!("{name}: wrong error")
            };
            assert_eq!(got, name);
        }
    }
}
