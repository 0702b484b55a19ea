//! Why an environment could not be built.

use core::fmt;

/// A parameter the environment refuses; `name` is the FMU parameter's name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EnvError {
    /// A value outside its inclusive range `min ..= max` (NaN included).
    InvalidParameter {
        /// The FMU parameter, e.g. `noise.angle_std`.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Smallest accepted value.
        min: f64,
        /// Largest accepted value.
        max: f64,
    },
    /// `gust.f_min` is not below `gust.f_max`: the band is empty.
    EmptyGustBand {
        /// `gust.f_min` (Hz).
        f_min: f64,
        /// `gust.f_max` (Hz).
        f_max: f64,
    },
}

impl fmt::Display for EnvError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EnvError::InvalidParameter {
                name,
                value,
                min,
                max,
            } => write!(
                f,
                "parameter {name} = {value} is outside its range {min} to {max}"
            ),
            EnvError::EmptyGustBand { f_min, f_max } => write!(
                f,
                "gust.f_min = {f_min} Hz must be below gust.f_max = {f_max} Hz: the gust's \
                 components are spread over that band"
            ),
        }
    }
}

/// `Ok` when `value` is within `(min, max)` inclusive.
pub(crate) fn check(
    name: &'static str,
    value: f64,
    (min, max): (f64, f64),
) -> Result<(), EnvError> {
    // NaN fails both comparisons, so it is refused too.
    if value >= min && value <= max {
        Ok(())
    } else {
        Err(EnvError::InvalidParameter {
            name,
            value,
            min,
            max,
        })
    }
}
