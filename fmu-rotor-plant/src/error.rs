//! Why the plant refused to be built or to take a step. A refused step changes nothing.

use std::fmt;

use crate::params::MAX_SUBSTEPS_PER_STEP;

#[derive(Clone, Debug, PartialEq)]
pub enum RotorPlantError {
    /// A parameter outside its inclusive range.
    InvalidParameter {
        name: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
    /// Parameters each in range that do not make a plant together; the message names them.
    InconsistentParameters(String),
    /// A `noise.*` or `gust.*` parameter the environment refuses; the message names it.
    Environment(String),
    /// The command history cannot be reserved.
    DelayLine(String),
    /// The step needs more commands within the last t_d than `delay_capacity` holds.
    DelayCapacityExceeded {
        needed: usize,
        capacity: usize,
    },
    /// The step would take more than [`MAX_SUBSTEPS_PER_STEP`] sub-steps.
    TooMuchWork {
        h_s: f64,
        substeps: u64,
        max_step: f64,
    },
    /// An input is not finite.
    NonFiniteInput {
        name: &'static str,
        value: f64,
    },
    /// The integration produced a non-finite value.
    NonFiniteState {
        time_s: f64,
    },
    /// A truth output is not finite for the current inputs.
    NonFiniteOutput {
        output: &'static str,
        time_s: f64,
    },
    /// The step does not start at the plant's time.
    TimeMismatch {
        expected_s: f64,
        got_s: f64,
    },
    NegativeStep {
        h_s: f64,
    },
    /// t + h (+ t_d) leaves the tick range.
    TimeOverflow {
        time_s: f64,
    },
}

impl fmt::Display for RotorPlantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use RotorPlantError::*;
        match self {
            InvalidParameter {
                name,
                value,
                min,
                max,
            } => write!(
                f,
                "parameter {name} = {value} is outside its range {min} to {max}"
            ),
            InconsistentParameters(msg) | Environment(msg) | DelayLine(msg) => f.write_str(msg),
            DelayCapacityExceeded { needed, capacity } => write!(
                f,
                "the step needs {needed} rotor commands within the last t_d (one per \
                 communication point, plus the one in force), but delay_capacity = {capacity}; \
                 raise delay_capacity or use larger communication steps"
            ),
            TooMuchWork {
                h_s,
                substeps,
                max_step,
            } => write!(
                f,
                "the step of h = {h_s} s needs {substeps} RK4 sub-steps (max_step = {max_step} s \
                 plus delay breakpoints), more than the {MAX_SUBSTEPS_PER_STEP} a step may take; \
                 split it into shorter steps or raise max_step"
            ),
            NonFiniteInput { name, value } => write!(
                f,
                "input {name} = {value} is not finite; the step was not taken"
            ),
            NonFiniteState { time_s } => write!(
                f,
                "the step was not taken: the state would become non-finite at t = {time_s} s \
                 (torques too large for the rigid-body equations, or rates too large for \
                 max_step)"
            ),
            NonFiniteOutput { output, time_s } => write!(
                f,
                "{output} is not finite at t = {time_s} s: the inputs are finite but too large \
                 for the plant"
            ),
            TimeMismatch { expected_s, got_s } => write!(
                f,
                "the step starts at t = {got_s} s but the plant is at t = {expected_s} s"
            ),
            NegativeStep { h_s } => write!(f, "communication step size h = {h_s} s is negative"),
            TimeOverflow { time_s } => write!(
                f,
                "time t = {time_s} s (plus t_d) is beyond the plant's time range"
            ),
        }
    }
}

impl std::error::Error for RotorPlantError {}
