//! The environment the plants share: seeded Gaussian sensor noise on the measured outputs and a
//! seeded gust torque added to the disturbance input. Both are off by default.
//!
//! Neither has state. A noise sample is a pure function of the seed, the communication point's
//! time in integer ticks and the channel (a counter-based generator: a hash, then Box-Muller),
//! so it is the same in every master, whatever the order of the get calls and after any FMU
//! state restore. The gust is a fixed sum of sinusoids built once from its seed, so its value and
//! derivatives at any time are known in closed form, smooth, and can be evaluated inside an
//! integrator at its stage times.
//!
//! `#![no_std]`, no allocation (the gust's components live in fixed arrays of
//! [`MAX_GUST_COMPONENTS`]), and pure-Rust math ([`libm`]), so the numbers are the same on every
//! platform.
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(test)]
extern crate std;

mod counter;
mod error;
#[cfg(feature = "fmi")]
mod fmi;
mod gust;
mod noise;
pub mod range;

pub use error::EnvError;
#[cfg(feature = "fmi")]
pub use fmi::EnvironmentVars;
pub use gust::{Gust, GustParams, GustSample, MAX_GUST_COMPONENTS};
pub use noise::{NoiseParams, SensorNoise, CHANNELS};
