//! Inclusive ranges `(min, max)` of the environment's parameters. A plant declares these same
//! numbers in its variable table, so a value its model description allows is one
//! [`crate::SensorNoise::new`] and [`crate::Gust::new`] accept.

/// `noise.angle_std` (rad): 1 rad of noise on an attitude means no measurement at all.
pub const ANGLE_STD: (f64, f64) = (0.0, 1.0);
/// `noise.rate_std` (rad/s): ten times a poor MEMS gyro's noise over a wide bandwidth.
pub const RATE_STD: (f64, f64) = (0.0, 10.0);
/// `noise.torque_std` (N m): the torque range of the largest multirotors.
pub const TORQUE_STD: (f64, f64) = (0.0, 1e3);
/// `gust.rms_*` (N m): as [`TORQUE_STD`].
pub const GUST_RMS: (f64, f64) = (0.0, 1e3);
/// `gust.f_min` (Hz): from constant up to well above any attitude loop's bandwidth. Below the
/// least `gust.f_max`'s top, so that every `gust.f_min` the range allows has a band.
pub const GUST_F_MIN: (f64, f64) = (0.0, 100.0);
/// `gust.f_max` (Hz): above the least `gust.f_min`, so that every value has a band.
pub const GUST_F_MAX: (f64, f64) = (1e-3, 1e3);
/// `gust.components`: one to [`crate::MAX_GUST_COMPONENTS`].
pub const GUST_COMPONENTS: (i32, i32) = (1, crate::MAX_GUST_COMPONENTS as i32);
/// `noise.seed`, `gust.seed`: any non-negative Integer.
pub const SEED: (i32, i32) = (0, i32::MAX);
