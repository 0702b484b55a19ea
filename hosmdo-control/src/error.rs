//! The one error type of the crate: every fallible call returns it, nothing panics.

use core::fmt;

/// Why a call was refused. Every variant is `Copy` and allocation-free; names are the FMU
/// variable names (`roll.k1`, `J_x`, `theta_ref_d2`, `delay_capacity`, ...), so an FMU can
/// forward the message as it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ControlError {
    /// A parameter is outside its inclusive range (the [`crate::range`] constants).
    OutOfRange {
        /// FMU variable name of the parameter, e.g. `pitch.hosmdo2.beta1`.
        name: &'static str,
        /// The value refused.
        value: f64,
        /// The range.
        min: f64,
        /// The range.
        max: f64,
    },
    /// A parameter is outside its meaning given the others (see `requirement`).
    InvalidParameter {
        /// FMU variable name of the parameter, e.g. `pitch.hosmdo2.beta1`.
        name: &'static str,
        /// What the value must satisfy, e.g. `> 0`.
        requirement: &'static str,
    },
    /// An input is NaN or infinite; it is rejected, never propagated into the state.
    NonFiniteInput {
        /// FMU variable name of the input (`phi`, `omega_y`, `psi_ref_d3`, ...) or the argument.
        name: &'static str,
    },
    /// A sample time is not after the last committed sample, or is not finite.
    SampleTimeNotIncreasing,
    /// A step size is not finite and > 0.
    InvalidStepSize,
    /// A computed value overflowed to a non-finite number; the state was left unchanged.
    NonFiniteResult {
        /// What overflowed (e.g. `u_x`, `roll.f1_hat`, `observer`).
        name: &'static str,
    },
    /// The virtual torque sensor's delay line would hold more commands than `delay_capacity`.
    DelayLineFull,
    /// The caller's delay buffer does not have `delay_capacity` entries, or its bookkeeping
    /// does not fit the buffer passed.
    DelayBufferMismatch {
        /// Entries the controller expects (`delay_capacity`).
        expected: usize,
        /// Entries in the buffer passed.
        actual: usize,
    },
    /// A command was pushed into the delay line with a time before the sensor's time.
    CommandTimeNotIncreasing,
    /// `commit` was given an evaluation computed from another committed state.
    StaleEvaluation,
    /// A state that did not come from this code (e.g. restored from foreign bytes) is not one
    /// it could have produced.
    CorruptState {
        /// What is wrong, e.g. `roll.hosmdo1 state is not finite`.
        what: &'static str,
    },
}

impl ControlError {
    /// A fixed description of the error kind (the offending name is in [`Self::name`]).
    pub fn message(&self) -> &'static str {
        match self {
            Self::OutOfRange { .. } => "parameter outside its range",
            Self::InvalidParameter { .. } => "parameter outside its meaning",
            Self::NonFiniteInput { .. } => "input is not finite",
            Self::SampleTimeNotIncreasing => {
                "sample time must be finite and after the last committed sample"
            }
            Self::InvalidStepSize => "step size must be finite and > 0",
            Self::NonFiniteResult { .. } => "computation overflowed; state left unchanged",
            Self::DelayLineFull => {
                "virtual torque sensor delay line full: increase delay_capacity \
                 (needed: floor(t_d / smallest step) + 1)"
            }
            Self::DelayBufferMismatch { .. } => {
                "delay buffer length differs from delay_capacity (or its indices do not fit)"
            }
            Self::CommandTimeNotIncreasing => "delay line commands must be pushed in time order",
            Self::StaleEvaluation => {
                "evaluation was computed from a different committed state; evaluate again"
            }
            Self::CorruptState { .. } => "the state is not one the controller can produce",
        }
    }

    /// The parameter or input the error is about, if any.
    pub fn name(&self) -> Option<&'static str> {
        match self {
            Self::OutOfRange { name, .. }
            | Self::InvalidParameter { name, .. }
            | Self::NonFiniteInput { name }
            | Self::NonFiniteResult { name } => Some(name),
            Self::DelayLineFull | Self::DelayBufferMismatch { .. } => Some("delay_capacity"),
            Self::SampleTimeNotIncreasing
            | Self::InvalidStepSize
            | Self::CommandTimeNotIncreasing
            | Self::StaleEvaluation
            | Self::CorruptState { .. } => None,
        }
    }
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::OutOfRange {
                name,
                value,
                min,
                max,
            } => write!(
                f,
                "invalid parameter `{name}` = {value}: must be in the range {min} to {max}"
            ),
            Self::CorruptState { what } => write!(f, "{}: {what}", self.message()),
            Self::InvalidParameter { name, requirement } => {
                write!(f, "invalid parameter `{name}`: must be {requirement}")
            }
            Self::NonFiniteInput { name } => write!(f, "input `{name}` is not finite"),
            Self::NonFiniteResult { name } => write!(
                f,
                "`{name}` overflowed to a non-finite value: the inputs are finite but too large \
                 for the gains and the observer state; state left unchanged"
            ),
            Self::DelayBufferMismatch { expected, actual } => write!(
                f,
                "delay buffer has {actual} entries, delay_capacity is {expected}"
            ),
            other => f.write_str(other.message()),
        }
    }
}
