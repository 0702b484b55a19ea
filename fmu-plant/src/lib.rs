//! QuadrotorAttitudePlant: rigid-body attitude dynamics (ZYX Euler angles, diagonal inertia)
//! with a first-order-plus-time-delay actuator per axis and an exact transport delay.
//!
//! [`physics`] holds the plant as plain Rust ([`physics::QuadrotorPlant`]), FMI-free; time is
//! integer ticks of 1 ns. [`delay_line`] is the actuator's bounded command history and
//! `integrator` the RK4 stepper that stops at every delay breakpoint; [`fmu`] is the variable
//! table and the glue to the FMI layer.

pub mod delay_line;
pub mod fmu;
mod integrator;
pub mod physics;

fmi2_export::export_fmu!(fmu::PlantFmu);
