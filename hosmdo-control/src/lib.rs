//! Quadrotor attitude control with high-order sliding-mode disturbance observers (HOSMDO):
//! the control core of the HOSMDO attitude controller FMU, for flight software too.
//!
//! `#![no_std]`, no allocation, no FMI, no panics: every fallible call returns
//! [`ControlError`], and non-finite inputs are rejected, never propagated. All state is
//! `Copy` (the virtual sensor's delay line is a buffer the caller owns), and with the
//! `serde` feature every state and parameter struct serializes bit-exactly.
//!
//! The equations are `docs/equations.md` (the paper's misprints corrected): observers in
//! [`observer`], laws in [`laws`], the actuator model in [`virtual_sensor`], and the
//! 3-channel controller with its evaluate / commit / advance timing in [`controller`].
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(test)]
extern crate std;

pub mod adaptation;
pub mod controller;
pub mod error;
pub mod gain_rule;
pub mod laws;
pub mod observer;
pub mod range;
pub mod virtual_sensor;

#[cfg(test)]
mod tests;

pub use adaptation::{Adaptation, AdaptationLaw, AdaptiveAxis, AdaptiveBound, AdaptiveState};
pub use controller::{
    AttitudeController, Axis, AxisOutputs, AxisParams, AxisState, ControlMode, ControllerOutputs,
    ControllerParams, Evaluation, Sample, TorqueSource,
};
pub use error::ControlError;
pub use gain_rule::{DerivativeBounds, GainRule, LEVANT_ORDER_2, LEVANT_ORDER_3};
pub use laws::{
    proposed_law, reduced_law, AxisReference, ChannelState, DisturbanceEstimates, FeedbackGains,
    LawOutput,
};
pub use observer::{
    Discretization, HosmdoGains, HosmdoObserver, ImplicitStep, MAX_BISECTION_ITERATIONS,
    MAX_NEWTON_ITERATIONS, MAX_SOLVER_ITERATIONS,
};
pub use virtual_sensor::{CommandSample, VirtualTorqueSensor, DEFAULT_DELAY_CAPACITY};
