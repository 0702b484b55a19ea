//! QuadrotorRotorPlant: the attitude plant at rotor level. The torque command and a collective
//! thrust are allocated to four rotors (X mixing, the paper's Eq. 5, with priorities when they
//! saturate); each rotor follows its command with a motor lag (spin-up and spin-down time
//! constants) after a transport delay; the rigid body turns under their thrust and drag as a
//! unit quaternion. Same contract as QuadrotorAttitudePlant (docs/interface.md,
//! docs/rotor-plant.md).
//!
//! The physics is plain Rust, FMI-free: [`params`], [`mixer`], [`rotor`], [`body`], [`jet`]
//! (time derivatives of the kinematics), [`delay_line`], `integrator` and [`plant`], which ties
//! them together. [`fmu`] is the variable table and the glue to the FMI layer.

pub mod body;
pub mod delay_line;
pub mod error;
pub mod fmu;
mod integrator;
pub mod jet;
pub mod mixer;
pub mod params;
pub mod plant;
pub mod rotor;

fmi2_export::export_fmu!(fmu::RotorPlantFmu);
