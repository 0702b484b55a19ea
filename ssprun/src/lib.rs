//! `ssprun`: a fixed-step co-simulation master for SSP files, as a library and a command.
//!
//! Which library does what:
//! * `serde-xml-rs` reads the SSD, the `.ssv` parameter sets and each FMU's model
//!   description in full ([`ssp`], [`model_description`]): the `fmi` crate's schema drops the
//!   Enumeration items and String starts.
//! * `zip` unpacks the SSP archive; the `fmi` crate unpacks each FMU to a temporary folder,
//!   dlopens its binary and makes every FMI call of the master ([`master`]).
//! * `fmi-sys` (through the `fmi` crate) installs the FMI logger callback and forwards each
//!   message to the `log` crate, where [`fmu_log`] keeps the last one per instance.
//! * `libloading` with the `fmi-sys` types drives the same binaries in the benchmark's
//!   hand-written floor loop, which has no master around it.

pub mod check;
pub mod csv;
pub mod error;
pub mod fmu_log;
pub mod info;
pub mod master;
pub mod model_description;
pub mod npy;
pub mod pacing;
pub mod ssp;
pub mod system;

pub use error::Error;
pub use master::{Algorithm, Settings, Simulation};
pub use system::System;
