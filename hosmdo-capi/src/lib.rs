//! The HOSMDO attitude controller of `hosmdo-control` as a C library for flight software.
//!
//! * Caller-owned memory: the caller asks for the size and alignment of the controller state
//!   ([`hosmdo_state_size`], [`hosmdo_state_align`], or the constants [`HOSMDO_STATE_SIZE`],
//!   [`HOSMDO_STATE_ALIGN`]) and of the virtual sensor's delay buffer
//!   ([`hosmdo_delay_buffer_size`]) and passes its own buffers to [`hosmdo_init`]. The library
//!   allocates nothing, ever.
//! * Every call returns a [`HosmdoStatus`]; a refused call changes nothing (state, outputs and
//!   the delay line's live entries are left as they were).
//! * Every pointer is checked for NULL, and for size and alignment where it is a buffer; a
//!   state that was never initialized (or was deinitialized) is refused by its magic number.
//! * A panic never crosses the C ABI: every export runs inside `catch_unwind` and reports
//!   [`HOSMDO_ERR_INTERNAL`] with the state unchanged. That needs `panic = "unwind"` (the
//!   workspace profiles); a build with `panic = "abort"` aborts instead. The code paths are
//!   written not to panic in the first place.
//! * Time is the FMU's: integer nanoseconds, the step added in ticks with its rounding carried
//!   over, so the C library and the controller FMU sample at bit-identical instants and
//!   compute bit-identical commands and estimates.
//!
//! # Safety (every export)
//! Pointer arguments are NULL or point to memory of their type (buffers: of the size passed)
//! that stays valid for the call; the library checks NULL, size and alignment, and a state
//! given to `hosmdo_init` must not be written by anyone else. That one contract is why the
//! exports carry no `# Safety` section of their own.
//!
//! The header `include/hosmdo_capi.h` is generated from this file by cbindgen
//! (`cbindgen.toml`); the doc comments here are the header's documentation.
#![warn(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn)]
#![allow(clippy::missing_safety_doc)]

mod fields;
mod saved;
mod state;

use core::ffi::{c_char, c_void, CStr};
use core::mem::{align_of, size_of};
use core::ptr;
use std::panic::{catch_unwind, AssertUnwindSafe};

use hosmdo_control::{
    Adaptation, AdaptationLaw, AdaptiveAxis, AxisParams, AxisReference, CommandSample,
    ControlError, ControlMode, ControllerOutputs, ControllerParams, DerivativeBounds,
    Discretization, FeedbackGains, GainRule, HosmdoGains, Sample, TorqueSource,
};

use state::Block;

// ---------------------------------------------------------------------------------------------
// Status codes

/// What a call did: `HOSMDO_OK` (0) or one of the `HOSMDO_ERR_*` codes. On any error the
/// state, the outputs and the delay line's live entries are unchanged.
pub type HosmdoStatus = i32;

/// Success.
pub const HOSMDO_OK: HosmdoStatus = 0;
/// A required pointer argument is NULL.
pub const HOSMDO_ERR_NULL_POINTER: HosmdoStatus = 1;
/// A buffer (state, delay buffer, saved-state buffer) is smaller than the size asked for.
pub const HOSMDO_ERR_BUFFER_TOO_SMALL: HosmdoStatus = 2;
/// A pointer is not aligned as its type (or the size query) requires.
pub const HOSMDO_ERR_MISALIGNED: HosmdoStatus = 3;
/// The state was never initialized by `hosmdo_init` or `hosmdo_restore` (or was
/// deinitialized).
pub const HOSMDO_ERR_NOT_INITIALIZED: HosmdoStatus = 4;
/// A parameter is outside its meaning; `hosmdo_params_validate` names the field.
pub const HOSMDO_ERR_INVALID_PARAMETER: HosmdoStatus = 5;
/// An input is NaN or infinite; it is rejected, never propagated into the state.
pub const HOSMDO_ERR_NON_FINITE_INPUT: HosmdoStatus = 6;
/// `dt` is not finite, not > 0, or shorter than the time resolution (1 ns).
pub const HOSMDO_ERR_INVALID_STEP: HosmdoStatus = 7;
/// A computed value overflowed to a non-finite number (the controller diverged).
pub const HOSMDO_ERR_NON_FINITE_RESULT: HosmdoStatus = 8;
/// Virtual sensor: the delay line would hold more than `delay_capacity` commands (steps
/// shorter than the capacity was sized for; see `hosmdo_required_delay_capacity`).
pub const HOSMDO_ERR_DELAY_LINE_FULL: HosmdoStatus = 9;
/// The delay buffer overlaps the state buffer (or, on restore, the saved bytes overlap
/// either buffer).
pub const HOSMDO_ERR_DELAY_BUFFER: HosmdoStatus = 10;
/// A call out of order: `hosmdo_commit` with no evaluation since the last commit or advance,
/// or `hosmdo_evaluate` / `hosmdo_step` after the sample at the current time was committed
/// (call `hosmdo_advance` first).
pub const HOSMDO_ERR_SEQUENCE: HosmdoStatus = 11;
/// Saved-state bytes refused: not a saved state, another format version, a wrong length or
/// checksum, or parameters that do not validate.
pub const HOSMDO_ERR_SAVED_STATE: HosmdoStatus = 12;
/// The controller's time would leave its range (|t| <= 1e9 s).
pub const HOSMDO_ERR_TIME_RANGE: HosmdoStatus = 13;
/// A bug: a panic was caught at the boundary, or an internal invariant failed. The state is
/// unchanged; please report it.
pub const HOSMDO_ERR_INTERNAL: HosmdoStatus = 14;

// ---------------------------------------------------------------------------------------------
// Choices

/// Which control law computes u: one of the `HOSMDO_MODE_*` values.
pub type HosmdoMode = i32;
/// Eq. (30): designed with the actuator model; uses all three observers (the default).
pub const HOSMDO_MODE_PROPOSED: HosmdoMode = 0;
/// Eq. (41): the actuator ignored; HOSMDO3 unused (`f3_hat` = 0).
pub const HOSMDO_MODE_REDUCED: HosmdoMode = 1;

/// Where x3, the applied torque, comes from: one of the `HOSMDO_TORQUE_*` values.
pub type HosmdoTorqueSource = i32;
/// The `torque` inputs (the default).
pub const HOSMDO_TORQUE_MEASURED: HosmdoTorqueSource = 0;
/// The actuator model run on the controller's own saturated commands (needs a delay buffer);
/// the `torque` inputs are ignored.
pub const HOSMDO_TORQUE_VIRTUAL_SENSOR: HosmdoTorqueSource = 1;

/// How the observers are discretized: one of the `HOSMDO_DISCRETIZATION_*` values.
pub type HosmdoDiscretization = i32;
/// Backward Euler with the set-valued sign solved exactly (the default).
pub const HOSMDO_DISCRETIZATION_IMPLICIT: HosmdoDiscretization = 0;
/// Explicit Euler plus Taylor terms (Livne and Levant).
pub const HOSMDO_DISCRETIZATION_TAYLOR: HosmdoDiscretization = 1;
/// Explicit Euler, as in the paper.
pub const HOSMDO_DISCRETIZATION_EULER: HosmdoDiscretization = 2;

/// How `hosmdo_apply_gain_rule` chooses an axis's betas: one of the `HOSMDO_GAIN_RULE_*` values.
pub type HosmdoGainRule = i32;
/// Levant's coefficients scaled by the bounds: beta_i = lambda_i L^((i + 1) / (n + 1)), with
/// lambda = (3, 4.16, 3.06, 1.1) for HOSMDO1 and (2, 2.12, 1.1) for HOSMDO2 and HOSMDO3.
pub const HOSMDO_GAIN_RULE_LEVANT: HosmdoGainRule = 0;
/// The axis's betas as the coefficients, scaled the same way (bounds of 1 keep them).
pub const HOSMDO_GAIN_RULE_SCALED: HosmdoGainRule = 1;

// ---------------------------------------------------------------------------------------------
// Sizes and versions

/// Bytes of the controller state: what `hosmdo_state_size()` returns, as a compile-time
/// constant for static allocation (an upper bound on every supported target).
pub const HOSMDO_STATE_SIZE: usize = 4096;
/// Alignment (bytes) the state buffer needs: what `hosmdo_state_align()` returns.
pub const HOSMDO_STATE_ALIGN: usize = 8;
/// Bytes of one delay-buffer entry (a held command: time and 3 torques).
pub const HOSMDO_DELAY_ENTRY_SIZE: usize = 32;
/// Alignment (bytes) the delay buffer needs.
pub const HOSMDO_DELAY_BUFFER_ALIGN: usize = 8;
/// Format version of the saved-state bytes (`hosmdo_save`): restore refuses any other.
pub const HOSMDO_SAVED_STATE_FORMAT: u32 = 2;
/// Library version, major.
pub const HOSMDO_VERSION_MAJOR: u32 = 0;
/// Library version, minor.
pub const HOSMDO_VERSION_MINOR: u32 = 1;
/// Library version, patch.
pub const HOSMDO_VERSION_PATCH: u32 = 0;

const _: () = assert!(size_of::<Block>() <= HOSMDO_STATE_SIZE);
// No padding anywhere in the parameters: C callers compare them with memcmp.
const _: () = assert!(size_of::<HosmdoAdaptive>() == 21 * 8 + 2 * 4);
const _: () = assert!(size_of::<HosmdoParams>() == 49 * 8 + 4 * 4 + size_of::<HosmdoAdaptive>());
const _: () = assert!(align_of::<Block>() <= HOSMDO_STATE_ALIGN);
const _: () = assert!(size_of::<CommandSample>() == HOSMDO_DELAY_ENTRY_SIZE);
const _: () = assert!(align_of::<CommandSample>() <= HOSMDO_DELAY_BUFFER_ALIGN);

// ---------------------------------------------------------------------------------------------
// Plain C structs

/// Gains of one channel (the paper's Table 1 by default; betas are positive magnitudes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HosmdoAxisParams {
    /// Feedback gain k1 (1/s), > 0.
    pub k1: f64,
    /// Feedback gain k2 (1/s), > 0.
    pub k2: f64,
    /// Feedback gain k3 (1/s), > -1/T_a (unused by the reduced law).
    pub k3: f64,
    /// HOSMDO1 (f1, order 3) gains beta0 .. beta3 (dimensionless), each > 0.
    pub hosmdo1_beta: [f64; 4],
    /// HOSMDO2 (f2, order 2) gains beta0 .. beta2 (dimensionless), each > 0.
    pub hosmdo2_beta: [f64; 3],
    /// HOSMDO3 (f3, order 2) gains beta0 .. beta2 (dimensionless), each > 0.
    pub hosmdo3_beta: [f64; 3],
}

/// The bounds L that size one axis's observers from their disturbance: HOSMDO1 on |f1'''|
/// (rad/s^4), HOSMDO2 on |f2''| and HOSMDO3 on |f3''| (N m/s^2); each 1e-6 to 9e5.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HosmdoDerivativeBounds {
    /// HOSMDO1's bound.
    pub hosmdo1: f64,
    /// HOSMDO2's bound.
    pub hosmdo2: f64,
    /// HOSMDO3's bound.
    pub hosmdo3: f64,
}

/// Everything the controller is designed on. Fill it with `hosmdo_params_default` (the
/// paper's Section 5, the controller FMU's defaults), then change what differs.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HosmdoParams {
    /// Roll, pitch, yaw gains.
    pub axes: [HosmdoAxisParams; 3],
    /// J_x, J_y, J_z: moments of inertia (kg m^2), each > 0.
    pub inertia: [f64; 3],
    /// T_a: actuator time constant (s), > 0.
    pub actuator_time_constant: f64,
    /// t_d: actuator transport delay (s), >= 0; used by the virtual sensor only.
    pub actuator_delay: f64,
    /// u_max: per-axis command saturation (N m), >= 0; 0 means none.
    pub command_limit: f64,
    /// tau_x_0, tau_y_0, tau_z_0: the virtual sensor's initial torque and command history
    /// before the start (N m), finite.
    pub initial_torque: [f64; 3],
    /// t_0: time of the first sample (s), |t_0| <= 1e9; rounded to whole nanoseconds.
    pub start_time: f64,
    /// Entries of the virtual sensor's delay buffer, >= 1 (at least
    /// `hosmdo_required_delay_capacity(t_d, smallest dt)`); ignored with measured torque.
    pub delay_capacity: u32,
    /// Control law: `HOSMDO_MODE_*`.
    pub mode: HosmdoMode,
    /// Source of x3: `HOSMDO_TORQUE_*`.
    pub torque_source: HosmdoTorqueSource,
    /// Observer discretization: `HOSMDO_DISCRETIZATION_*`.
    pub discretization: HosmdoDiscretization,
    /// The adaptive gain rule (the controller FMU's `gain_rule = adaptive`); off by default.
    pub adaptive: HosmdoAdaptive,
}

/// The adaptive gain rule: each observer's bound L moves online between its floor and its
/// ceiling, driven by the observer's filtered switching value (docs/equations.md, "Adapting the
/// bounds online"). With `enabled` = 1 the betas in `axes` are each observer's coefficients
/// lambda, as `HOSMDO_GAIN_RULE_SCALED` takes them, and the observers start at `bounds`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HosmdoAdaptive {
    /// Time constant of the filter on the switching value (s), 1e-4 to 1e3 (FMU
    /// `adaptive.time_constant`).
    pub time_constant: f64,
    /// The filtered switching value's magnitude each bound settles at, 0.01 to 0.99 (FMU
    /// `adaptive.target`).
    pub target: f64,
    /// Log-rate of each bound per unit of deficit (1/s), 0 to 1e3; 0 freezes them (FMU
    /// `adaptive.rate`).
    pub rate: f64,
    /// Per axis: each observer's floor and starting bound (FMU `<axis>.hosmdoN.L`).
    pub bounds: [HosmdoDerivativeBounds; 3],
    /// Per axis: each observer's ceiling; at or below the floor the bound stays at the floor
    /// (FMU `<axis>.hosmdoN.L_max`).
    pub maxima: [HosmdoDerivativeBounds; 3],
    /// 0: off, the betas of `axes` throughout (the default); 1: on.
    pub enabled: u32,
    /// 0. Keeps the struct free of padding, so that two parameter sets compare with memcmp.
    pub reserved: u32,
}

/// The desired angle of one channel and its first three time derivatives.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HosmdoReference {
    /// Desired angle x1d (rad).
    pub angle: f64,
    /// First derivative (rad/s).
    pub d1: f64,
    /// Second derivative (rad/s^2).
    pub d2: f64,
    /// Third derivative (rad/s^3).
    pub d3: f64,
}

/// One sample of the controller's inputs, all finite (arrays: roll, pitch, yaw).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HosmdoInputs {
    /// Measured Euler angles phi, theta, psi (rad), ZYX convention.
    pub attitude: [f64; 3],
    /// Measured body rates omega_x, omega_y, omega_z (rad/s).
    pub body_rates: [f64; 3],
    /// Measured actuator torques tau_x, tau_y, tau_z (N m); ignored (not even checked) with
    /// the virtual sensor.
    pub torque: [f64; 3],
    /// Reference per channel: the desired angle and its derivatives.
    pub reference: [HosmdoReference; 3],
}

/// Estimates and errors of one channel.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HosmdoAxisOutputs {
    /// Estimate of f1 = Theta_dot - omega (rad/s).
    pub f1_hat: f64,
    /// Estimate of f1' (rad/s^2).
    pub f1_d1_hat: f64,
    /// Estimate of f1'' (rad/s^3).
    pub f1_d2_hat: f64,
    /// Estimate of f2 = -omega x (J omega) + d_tau (N m).
    pub f2_hat: f64,
    /// Estimate of f2' (N m/s).
    pub f2_d1_hat: f64,
    /// Estimate of f3 = u(t - t_d) - u(t) (N m); 0 with the reduced law.
    pub f3_hat: f64,
    /// Tracking error e1 = x1d - x1 (rad).
    pub e1: f64,
    /// Tracking error e2 = x2d - x2 (rad/s).
    pub e2: f64,
    /// Tracking error e3 = x3d - x3 (N m); reduced law: u before saturation - x3.
    pub e3: f64,
}

/// What the controller computed for one sample.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HosmdoOutputs {
    /// Torque commands u_x, u_y, u_z (N m), after saturation.
    pub u: [f64; 3],
    /// The torque x3 the law used (N m): the measured one, or the virtual sensor's.
    pub torque: [f64; 3],
    /// Roll, pitch, yaw estimates and errors.
    pub axes: [HosmdoAxisOutputs; 3],
    /// Time of the sample these outputs are for (s).
    pub time: f64,
}

/// The controller state: opaque, in a buffer of `hosmdo_state_size()` bytes aligned to
/// `hosmdo_state_align()` that the caller owns. It holds no pointer but the one to the delay
/// buffer given to `hosmdo_init`; `hosmdo_save` turns it into portable bytes.
pub struct HosmdoState {
    _opaque: [u8; 0],
}

// ---------------------------------------------------------------------------------------------
// Conversions

impl HosmdoAxisParams {
    fn from_core(a: &AxisParams) -> Self {
        let h1 = &a.hosmdo1;
        let h2 = &a.hosmdo2;
        let h3 = &a.hosmdo3;
        Self {
            k1: a.feedback.k1,
            k2: a.feedback.k2,
            k3: a.feedback.k3,
            hosmdo1_beta: [h1.beta0, h1.betas[0], h1.betas[1], h1.betas[2]],
            hosmdo2_beta: [h2.beta0, h2.betas[0], h2.betas[1]],
            hosmdo3_beta: [h3.beta0, h3.betas[0], h3.betas[1]],
        }
    }

    fn to_core(self) -> AxisParams {
        let [b10, b11, b12, b13] = self.hosmdo1_beta;
        let [b20, b21, b22] = self.hosmdo2_beta;
        let [b30, b31, b32] = self.hosmdo3_beta;
        AxisParams {
            feedback: FeedbackGains {
                k1: self.k1,
                k2: self.k2,
                k3: self.k3,
            },
            hosmdo1: HosmdoGains::new(b10, [b11, b12, b13]),
            hosmdo2: HosmdoGains::new(b20, [b21, b22]),
            hosmdo3: HosmdoGains::new(b30, [b31, b32]),
        }
    }
}

/// Largest |t| (s) of the controller's clock.
pub(crate) const MAX_SECONDS: f64 = 1.0e9;

impl HosmdoAdaptive {
    /// Off, with the FMU's defaults for the law and bounds of 1 (what `hosmdo_params_default`
    /// writes).
    pub fn off() -> Self {
        let law = AdaptationLaw::default();
        let ones = HosmdoDerivativeBounds {
            hosmdo1: 1.0,
            hosmdo2: 1.0,
            hosmdo3: 1.0,
        };
        HosmdoAdaptive {
            enabled: 0,
            reserved: 0,
            time_constant: law.time_constant,
            target: law.target,
            rate: law.rate,
            bounds: [ones; 3],
            maxima: [ones; 3],
        }
    }
}

impl HosmdoParams {
    /// The paper's Section 5, as the controller FMU's defaults.
    pub fn paper() -> Self {
        Self::from_core(&ControllerParams::default(), 0.0)
    }

    fn from_core(p: &ControllerParams, start_time: f64) -> Self {
        let mut axes = p.axes.each_ref().map(HosmdoAxisParams::from_core);
        let adaptive = match &p.adaptation {
            None => HosmdoAdaptive::off(),
            Some(ad) => {
                for (axis, adapted) in axes.iter_mut().zip(&ad.axes) {
                    let coefficients = AxisParams {
                        hosmdo1: adapted.hosmdo1.coefficients,
                        hosmdo2: adapted.hosmdo2.coefficients,
                        hosmdo3: adapted.hosmdo3.coefficients,
                        ..axis.to_core()
                    };
                    *axis = HosmdoAxisParams::from_core(&coefficients);
                }
                let bound = |f: fn(&AdaptiveAxis) -> [f64; 3]| {
                    ad.axes.each_ref().map(|a| {
                        let [hosmdo1, hosmdo2, hosmdo3] = f(a);
                        HosmdoDerivativeBounds {
                            hosmdo1,
                            hosmdo2,
                            hosmdo3,
                        }
                    })
                };
                HosmdoAdaptive {
                    enabled: 1,
                    reserved: 0,
                    time_constant: ad.law.time_constant,
                    target: ad.law.target,
                    rate: ad.law.rate,
                    bounds: bound(|a| [a.hosmdo1.min, a.hosmdo2.min, a.hosmdo3.min]),
                    maxima: bound(|a| [a.hosmdo1.max, a.hosmdo2.max, a.hosmdo3.max]),
                }
            }
        };
        Self {
            axes,
            adaptive,
            inertia: p.inertia,
            actuator_time_constant: p.actuator_time_constant,
            actuator_delay: p.actuator_delay,
            command_limit: p.command_limit,
            initial_torque: p.initial_torque,
            start_time,
            delay_capacity: u32::try_from(p.delay_capacity).unwrap_or(u32::MAX),
            mode: match p.mode {
                ControlMode::Proposed => HOSMDO_MODE_PROPOSED,
                ControlMode::Reduced => HOSMDO_MODE_REDUCED,
            },
            torque_source: match p.torque_source {
                TorqueSource::Measured => HOSMDO_TORQUE_MEASURED,
                TorqueSource::VirtualSensor => HOSMDO_TORQUE_VIRTUAL_SENSOR,
            },
            discretization: match p.discretization {
                Discretization::Implicit => HOSMDO_DISCRETIZATION_IMPLICIT,
                Discretization::Taylor => HOSMDO_DISCRETIZATION_TAYLOR,
                Discretization::Euler => HOSMDO_DISCRETIZATION_EULER,
            },
        }
    }

    /// The core's parameters, validated; the error is the C path of the first bad field.
    pub fn to_core(&self) -> Result<ControllerParams, &'static CStr> {
        let mode = match self.mode {
            HOSMDO_MODE_PROPOSED => ControlMode::Proposed,
            HOSMDO_MODE_REDUCED => ControlMode::Reduced,
            _ => return Err(c"mode"),
        };
        let torque_source = match self.torque_source {
            HOSMDO_TORQUE_MEASURED => TorqueSource::Measured,
            HOSMDO_TORQUE_VIRTUAL_SENSOR => TorqueSource::VirtualSensor,
            _ => return Err(c"torque_source"),
        };
        let discretization = match self.discretization {
            HOSMDO_DISCRETIZATION_IMPLICIT => Discretization::Implicit,
            HOSMDO_DISCRETIZATION_TAYLOR => Discretization::Taylor,
            HOSMDO_DISCRETIZATION_EULER => Discretization::Euler,
            _ => return Err(c"discretization"),
        };
        if !(self.start_time.is_finite() && self.start_time.abs() <= MAX_SECONDS) {
            return Err(c"start_time");
        }
        let given = self.axes.map(HosmdoAxisParams::to_core);
        if self.adaptive.reserved != 0 {
            return Err(c"adaptive.reserved");
        }
        let (axes, adaptation) = match self.adaptive.enabled {
            0 => (given, None),
            1 => {
                let ad = &self.adaptive;
                let core_bounds = |b: &[HosmdoDerivativeBounds; 3]| {
                    b.map(|b| DerivativeBounds {
                        hosmdo1: b.hosmdo1,
                        hosmdo2: b.hosmdo2,
                        hosmdo3: b.hosmdo3,
                    })
                };
                let (bounds, maxima) = (core_bounds(&ad.bounds), core_bounds(&ad.maxima));
                let law = AdaptationLaw {
                    time_constant: ad.time_constant,
                    target: ad.target,
                    rate: ad.rate,
                };
                let adaptation = Adaptation::new(law, &given, &bounds, &maxima);
                let mut axes = given;
                for (a, axis) in axes.iter_mut().enumerate() {
                    *axis = axis
                        .with_gain_rule(GainRule::Adaptive, &bounds[a], a)
                        .map_err(|e| e.name().map_or(c"adaptive", fields::c_field))?;
                }
                (axes, Some(adaptation))
            }
            _ => return Err(c"adaptive.enabled"),
        };
        let p = ControllerParams {
            axes,
            inertia: self.inertia,
            actuator_time_constant: self.actuator_time_constant,
            actuator_delay: self.actuator_delay,
            mode,
            torque_source,
            discretization,
            command_limit: self.command_limit,
            initial_torque: self.initial_torque,
            delay_capacity: self.delay_capacity as usize,
            adaptation,
        };
        match p.validate() {
            Ok(()) => Ok(p),
            Err(
                ControlError::InvalidParameter { name, .. } | ControlError::OutOfRange { name, .. },
            ) => Err(fields::c_field(name)),
            Err(_) => Err(c"params"),
        }
    }

    /// Bytes of the delay buffer these parameters need (0 with measured torque), `None` when
    /// it does not fit in `usize`.
    fn delay_buffer_bytes(&self) -> Option<usize> {
        if self.torque_source == HOSMDO_TORQUE_VIRTUAL_SENSOR {
            (self.delay_capacity as usize).checked_mul(HOSMDO_DELAY_ENTRY_SIZE)
        } else {
            Some(0)
        }
    }
}

impl HosmdoInputs {
    /// The core's sample (for the bench and tests).
    pub fn to_sample(self) -> Sample {
        Sample {
            attitude: self.attitude,
            body_rates: self.body_rates,
            torque: self.torque,
            reference: self.reference.map(|r| AxisReference {
                angle: r.angle,
                d1: r.d1,
                d2: r.d2,
                d3: r.d3,
            }),
        }
    }
}

impl HosmdoOutputs {
    pub(crate) fn from_core(o: &ControllerOutputs, time: f64) -> Self {
        let axes = o.axes.map(|a| HosmdoAxisOutputs {
            f1_hat: a.f1_hat,
            f1_d1_hat: a.f1_d1_hat,
            f1_d2_hat: a.f1_d2_hat,
            f2_hat: a.f2_hat,
            f2_d1_hat: a.f2_d1_hat,
            f3_hat: a.f3_hat,
            e1: a.e1,
            e2: a.e2,
            e3: a.e3,
        });
        Self {
            u: o.u,
            torque: o.torque,
            axes,
            time,
        }
    }
}

/// The status a core error maps to.
pub(crate) fn status_of(e: ControlError) -> HosmdoStatus {
    match e {
        ControlError::InvalidParameter { .. } | ControlError::OutOfRange { .. } => {
            HOSMDO_ERR_INVALID_PARAMETER
        }
        ControlError::CorruptState { .. } => HOSMDO_ERR_SAVED_STATE,
        ControlError::NonFiniteInput { .. } => HOSMDO_ERR_NON_FINITE_INPUT,
        ControlError::InvalidStepSize => HOSMDO_ERR_INVALID_STEP,
        ControlError::NonFiniteResult { .. } => HOSMDO_ERR_NON_FINITE_RESULT,
        ControlError::DelayLineFull => HOSMDO_ERR_DELAY_LINE_FULL,
        ControlError::StaleEvaluation => HOSMDO_ERR_SEQUENCE,
        // The library's clock and buffer bookkeeping rule these out.
        ControlError::SampleTimeNotIncreasing
        | ControlError::DelayBufferMismatch { .. }
        | ControlError::CommandTimeNotIncreasing => HOSMDO_ERR_INTERNAL,
    }
}

// ---------------------------------------------------------------------------------------------
// Boundary helpers

type CallResult = Result<(), HosmdoStatus>;

/// Runs `f` with panics contained: a panic becomes [`HOSMDO_ERR_INTERNAL`].
pub(crate) fn guard(f: impl FnOnce() -> CallResult) -> HosmdoStatus {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => HOSMDO_OK,
        Ok(Err(status)) => status,
        Err(_) => HOSMDO_ERR_INTERNAL,
    }
}

/// A copy of `*p`, refusing NULL and misaligned pointers.
///
/// # Safety
/// A non-NULL `p` must point to a readable `T`.
pub(crate) unsafe fn read_arg<T: Copy>(p: *const T) -> Result<T, HosmdoStatus> {
    if p.is_null() {
        return Err(HOSMDO_ERR_NULL_POINTER);
    }
    if !p.is_aligned() {
        return Err(HOSMDO_ERR_MISALIGNED);
    }
    // SAFETY: non-NULL and aligned; readable by the caller's contract.
    Ok(unsafe { ptr::read(p) })
}

/// Checks an output pointer: NULL and misaligned are refused.
pub(crate) fn check_out<T>(p: *mut T) -> CallResult {
    if p.is_null() {
        return Err(HOSMDO_ERR_NULL_POINTER);
    }
    if !p.is_aligned() {
        return Err(HOSMDO_ERR_MISALIGNED);
    }
    Ok(())
}

/// Writes `value` to a pointer checked by [`check_out`].
///
/// # Safety
/// `p` must be checked and point to writable memory for a `T`.
pub(crate) unsafe fn write_out<T>(p: *mut T, value: T) {
    // SAFETY: by the caller's contract.
    unsafe { ptr::write(p, value) }
}

/// A value computed from an initialized state, written to `*out`.
///
/// # Safety
/// The pointer contract of the exports.
unsafe fn query<T>(
    state: *const HosmdoState,
    out: *mut T,
    f: impl FnOnce(&Block) -> Result<T, HosmdoStatus>,
) -> HosmdoStatus {
    guard(|| {
        check_out(out)?;
        // SAFETY: state::block_ref checks the pointer.
        let value = f(unsafe { state::block_ref(state) }?)?;
        // SAFETY: checked.
        unsafe { write_out(out, value) };
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------------
// Exports: versions, messages, parameters, sizes

const VERSION: &CStr =
    match CStr::from_bytes_with_nul(concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes()) {
        Ok(v) => v,
        Err(_) => panic!("the package version contains a NUL"),
    };

/// The library version as "major.minor.patch" (a static string; never NULL).
#[no_mangle]
pub extern "C" fn hosmdo_version() -> *const c_char {
    VERSION.as_ptr()
}

/// The library version as major * 10000 + minor * 100 + patch.
#[no_mangle]
pub extern "C" fn hosmdo_version_number() -> u32 {
    HOSMDO_VERSION_MAJOR * 10_000 + HOSMDO_VERSION_MINOR * 100 + HOSMDO_VERSION_PATCH
}

/// A static English description of a status code (never NULL; "unknown status" for a value
/// that is no `HOSMDO_*` code).
#[no_mangle]
pub extern "C" fn hosmdo_status_message(status: HosmdoStatus) -> *const c_char {
    let m: &CStr = match status {
        HOSMDO_OK => c"ok",
        HOSMDO_ERR_NULL_POINTER => c"a required pointer argument is NULL",
        HOSMDO_ERR_BUFFER_TOO_SMALL => c"a buffer is smaller than the size asked for",
        HOSMDO_ERR_MISALIGNED => c"a pointer is not aligned as required",
        HOSMDO_ERR_NOT_INITIALIZED => c"the state was not initialized (hosmdo_init)",
        HOSMDO_ERR_INVALID_PARAMETER => {
            c"a parameter is outside its meaning (hosmdo_params_validate names it)"
        }
        HOSMDO_ERR_NON_FINITE_INPUT => c"an input is NaN or infinite",
        HOSMDO_ERR_INVALID_STEP => c"dt must be finite, > 0 and at least 1 ns",
        HOSMDO_ERR_NON_FINITE_RESULT => c"a computed value overflowed; state unchanged",
        HOSMDO_ERR_DELAY_LINE_FULL => {
            c"virtual sensor delay line full: raise delay_capacity (hosmdo_required_delay_capacity)"
        }
        HOSMDO_ERR_DELAY_BUFFER => c"the delay buffer is NULL or overlaps the state",
        HOSMDO_ERR_SEQUENCE => {
            c"call out of order: commit needs an evaluation; after a commit, advance first"
        }
        HOSMDO_ERR_SAVED_STATE => {
            c"saved-state bytes refused (format, length, checksum or content)"
        }
        HOSMDO_ERR_TIME_RANGE => c"time would leave the range |t| <= 1e9 s",
        HOSMDO_ERR_INTERNAL => c"internal error (a contained panic); state unchanged",
        _ => c"unknown status",
    };
    m.as_ptr()
}

/// Fills `*params` with the paper's Section 5 (the controller FMU's defaults): Table 1 gains,
/// J = (0.1025, 0.0859, 0.115) kg m^2, T_a = 0.1 s, t_d = 0.04 s, no saturation, proposed
/// law, measured torque, implicit observers, t_0 = 0, delay_capacity = 40001.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_params_default(params: *mut HosmdoParams) -> HosmdoStatus {
    guard(|| {
        check_out(params)?;
        // SAFETY: checked; writable by the caller's contract.
        unsafe { write_out(params, HosmdoParams::paper()) };
        Ok(())
    })
}

/// Checks every field. On `HOSMDO_ERR_INVALID_PARAMETER`, `*bad_field` (if `bad_field` is not
/// NULL) is set to the C path of the first bad field, e.g. "axes[1].hosmdo2_beta[0]" or
/// "actuator_time_constant" (a static string); on success it is set to NULL.
///
/// Rules: inertia, T_a > 0; t_d >= 0; u_max >= 0; tau_0 finite; |t_0| <= 1e9;
/// delay_capacity >= 1; k1, k2 > 0; k3 > -1/T_a; every beta > 0; all finite; mode,
/// torque_source, discretization one of their constants.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_params_validate(
    params: *const HosmdoParams,
    bad_field: *mut *const c_char,
) -> HosmdoStatus {
    guard(|| {
        if !bad_field.is_null() {
            check_out(bad_field)?;
        }
        // SAFETY: read_arg checks NULL and alignment.
        let p = unsafe { read_arg(params) }?;
        let (field, result) = match p.to_core() {
            Ok(_) => (ptr::null(), Ok(())),
            Err(name) => (name.as_ptr(), Err(HOSMDO_ERR_INVALID_PARAMETER)),
        };
        if !bad_field.is_null() {
            // SAFETY: checked above.
            unsafe { write_out(bad_field, field) };
        }
        result
    })
}

/// Replaces the betas of `params->axes[axis]` (0 roll, 1 pitch, 2 yaw) by those `rule` gives
/// for `*bounds`: the controller FMU's `gain_rule` `levant` or `scaled`, bit for bit.
/// `HOSMDO_ERR_INVALID_PARAMETER`, with `*params` unchanged, for an axis above 2, an unknown
/// rule, a bound outside 1e-6 to 9e5 (or not finite) or, with `HOSMDO_GAIN_RULE_SCALED`, a
/// resulting beta outside 1e-6 to 1e6.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_apply_gain_rule(
    params: *mut HosmdoParams,
    axis: u32,
    rule: HosmdoGainRule,
    bounds: *const HosmdoDerivativeBounds,
) -> HosmdoStatus {
    guard(|| {
        check_out(params)?;
        // SAFETY: read_arg checks NULL and alignment; params was checked as well.
        let (mut p, b) = unsafe { (read_arg(params.cast_const())?, read_arg(bounds)?) };
        let rule = match rule {
            HOSMDO_GAIN_RULE_LEVANT => GainRule::Levant,
            HOSMDO_GAIN_RULE_SCALED => GainRule::Scaled,
            _ => return Err(HOSMDO_ERR_INVALID_PARAMETER),
        };
        let index = usize::try_from(axis).map_err(|_| HOSMDO_ERR_INVALID_PARAMETER)?;
        let slot = p.axes.get_mut(index).ok_or(HOSMDO_ERR_INVALID_PARAMETER)?;
        let bounds = DerivativeBounds {
            hosmdo1: b.hosmdo1,
            hosmdo2: b.hosmdo2,
            hosmdo3: b.hosmdo3,
        };
        let ruled = slot
            .to_core()
            .with_gain_rule(rule, &bounds, index)
            .map_err(status_of)?;
        *slot = HosmdoAxisParams::from_core(&ruled);
        // SAFETY: checked; writable by the caller's contract.
        unsafe { write_out(params, p) };
        Ok(())
    })
}

/// The smallest `delay_capacity` that cannot overflow with steps no shorter than
/// `smallest_dt` (s) for a transport delay `t_d` (s): floor(t_d / smallest_dt) + 1
/// (41 for the paper's t_d = 0.04 s at 1 ms). `HOSMDO_ERR_INVALID_PARAMETER` for a negative
/// or non-finite `t_d`, `HOSMDO_ERR_INVALID_STEP` for a bad `smallest_dt`, and
/// `HOSMDO_ERR_BUFFER_TOO_SMALL` when the count exceeds UINT32_MAX.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_required_delay_capacity(
    t_d: f64,
    smallest_dt: f64,
    capacity: *mut u32,
) -> HosmdoStatus {
    guard(|| {
        check_out(capacity)?;
        if !(t_d.is_finite() && t_d >= 0.0) {
            return Err(HOSMDO_ERR_INVALID_PARAMETER);
        }
        if !(smallest_dt.is_finite() && smallest_dt > 0.0) {
            return Err(HOSMDO_ERR_INVALID_STEP);
        }
        let n = ControllerParams {
            actuator_delay: t_d,
            ..ControllerParams::default()
        }
        .required_delay_capacity(smallest_dt)
        .and_then(|n| u32::try_from(n).ok())
        .ok_or(HOSMDO_ERR_BUFFER_TOO_SMALL)?;
        // SAFETY: checked.
        unsafe { write_out(capacity, n) };
        Ok(())
    })
}

/// Bytes the state buffer must have (`HOSMDO_STATE_SIZE`).
#[no_mangle]
pub extern "C" fn hosmdo_state_size() -> usize {
    HOSMDO_STATE_SIZE
}

/// Alignment (bytes) the state buffer must have (`HOSMDO_STATE_ALIGN`).
#[no_mangle]
pub extern "C" fn hosmdo_state_align() -> usize {
    HOSMDO_STATE_ALIGN
}

/// Bytes of the delay buffer `params` need: delay_capacity * HOSMDO_DELAY_ENTRY_SIZE with the
/// virtual sensor, 0 with measured torque (then pass NULL, 0 to `hosmdo_init`). Refuses
/// parameters that do not validate.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_delay_buffer_size(
    params: *const HosmdoParams,
    size: *mut usize,
) -> HosmdoStatus {
    guard(|| {
        check_out(size)?;
        // SAFETY: read_arg checks NULL and alignment.
        let p = unsafe { read_arg(params) }?;
        p.to_core().map_err(|_| HOSMDO_ERR_INVALID_PARAMETER)?;
        let bytes = p.delay_buffer_bytes().ok_or(HOSMDO_ERR_BUFFER_TOO_SMALL)?;
        // SAFETY: checked.
        unsafe { write_out(size, bytes) };
        Ok(())
    })
}

/// Alignment (bytes) the delay buffer must have (`HOSMDO_DELAY_BUFFER_ALIGN`).
#[no_mangle]
pub extern "C" fn hosmdo_delay_buffer_align() -> usize {
    HOSMDO_DELAY_BUFFER_ALIGN
}

// ---------------------------------------------------------------------------------------------
// Exports: the controller

/// Initializes a controller in the caller's `state` buffer (`state_size` bytes, at least
/// `hosmdo_state_size()`, aligned to `hosmdo_state_align()`), with no sample yet and the clock
/// at `params->start_time`.
///
/// With the virtual sensor, `delay_buffer` is the caller's buffer of `delay_buffer_size`
/// bytes (at least `hosmdo_delay_buffer_size(params)`, aligned to
/// `hosmdo_delay_buffer_align()`, not overlapping the state); it must stay valid and
/// untouched for as long as the state is used, and the state refers to it. With measured
/// torque pass NULL and 0 (a buffer given is ignored).
///
/// Errors: NULL, too small, misaligned, overlapping buffers; `HOSMDO_ERR_INVALID_PARAMETER`
/// (`hosmdo_params_validate` says which field). On error the buffers are not written.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_init(
    state: *mut HosmdoState,
    state_size: usize,
    params: *const HosmdoParams,
    delay_buffer: *mut c_void,
    delay_buffer_size: usize,
) -> HosmdoStatus {
    guard(|| {
        // SAFETY: the buffer contracts of this function are passed on.
        unsafe { state::init(state, state_size, params, delay_buffer, delay_buffer_size) }
    })
}

/// Marks the state as uninitialized (every later call on it but `hosmdo_init` and
/// `hosmdo_restore` gives `HOSMDO_ERR_NOT_INITIALIZED`). The buffers are the caller's to
/// free or reuse afterwards.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_deinit(state: *mut HosmdoState) -> HosmdoStatus {
    // SAFETY: state::block checks the pointer; the caller owns the buffer.
    guard(|| unsafe { state::deinit(state) })
}

/// Back to just after `hosmdo_init` with the same parameters: no sample, clock at t_0, the
/// delay buffer cleared.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_reset(state: *mut HosmdoState) -> HosmdoStatus {
    // SAFETY: state::block checks the pointer.
    guard(|| unsafe { state::block(state) }?.reset())
}

/// One fixed-rate controller step: the sample `*inputs` taken now (at the controller's time
/// t_k) is evaluated and committed, and the explicit observers are advanced over `dt`
/// seconds; the clock moves to t_(k+1) = t_k + dt (added in whole nanoseconds, the rounding
/// carried to the next step). `*outputs` receives the command to apply from t_k on.
///
/// This is exactly what the controller FMU computes when a master sets the inputs at t_k,
/// reads u and calls fmi2DoStep(t_k, dt): bit for bit.
///
/// `dt` is the step the gains assume (1 ms in the paper); it may vary from step to step.
/// Errors: NULL/misaligned pointers, not initialized, `HOSMDO_ERR_NON_FINITE_INPUT`,
/// `HOSMDO_ERR_INVALID_STEP`, `HOSMDO_ERR_TIME_RANGE`, `HOSMDO_ERR_NON_FINITE_RESULT`,
/// `HOSMDO_ERR_DELAY_LINE_FULL`, `HOSMDO_ERR_SEQUENCE` (a sample was already committed at
/// t_k by `hosmdo_commit`: advance first). On error nothing changes.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_step(
    state: *mut HosmdoState,
    inputs: *const HosmdoInputs,
    dt: f64,
    outputs: *mut HosmdoOutputs,
) -> HosmdoStatus {
    guard(|| {
        check_out(outputs)?;
        // SAFETY: read_arg checks NULL and alignment.
        let inputs = unsafe { read_arg(inputs) }?;
        // SAFETY: state::block checks the pointer.
        let block = unsafe { state::block(state) }?;
        let out = block.step(&inputs, dt)?;
        // SAFETY: checked.
        unsafe { write_out(outputs, out) };
        Ok(())
    })
}

/// Computes the outputs for the sample `*inputs` taken at the controller's current time t_k,
/// without committing it: the committed state does not move, so this may be called any
/// number of times (the last evaluation is kept for `hosmdo_commit`). Use it to compute the
/// command as soon as the sensors are read and commit later in the cycle.
///
/// Errors as `hosmdo_step` (but no `dt`); `HOSMDO_ERR_SEQUENCE` after a commit at t_k.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_evaluate(
    state: *mut HosmdoState,
    inputs: *const HosmdoInputs,
    outputs: *mut HosmdoOutputs,
) -> HosmdoStatus {
    guard(|| {
        check_out(outputs)?;
        // SAFETY: read_arg checks NULL and alignment.
        let inputs = unsafe { read_arg(inputs) }?;
        // SAFETY: state::block checks the pointer.
        let block = unsafe { state::block(state) }?;
        let out = block.evaluate(&inputs)?;
        // SAFETY: checked.
        unsafe { write_out(outputs, out) };
        Ok(())
    })
}

/// Commits the last evaluation (`hosmdo_evaluate` at the current time): the observers absorb
/// that sample and, with the virtual sensor, its command enters the delay line.
/// `HOSMDO_ERR_SEQUENCE` when there is no evaluation since the last commit or advance.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_commit(state: *mut HosmdoState) -> HosmdoStatus {
    // SAFETY: state::block checks the pointer.
    guard(|| unsafe { state::block(state) }?.commit())
}

/// Moves the clock by `dt` seconds (as `hosmdo_step` does) and the explicit observers over
/// the step with the committed sample held. Without a commit at t_k it only moves the clock
/// (a missed sample: the next sample's step is then the whole gap). Drops an uncommitted
/// evaluation. Errors: `HOSMDO_ERR_INVALID_STEP`, `HOSMDO_ERR_TIME_RANGE`,
/// `HOSMDO_ERR_NON_FINITE_RESULT`.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_advance(state: *mut HosmdoState, dt: f64) -> HosmdoStatus {
    // SAFETY: state::block checks the pointer.
    guard(|| unsafe { state::block(state) }?.advance(dt))
}

/// The controller's current time t_k (s): when the next sample is taken.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_time(state: *const HosmdoState, time: *mut f64) -> HosmdoStatus {
    // SAFETY: passed on.
    unsafe { query(state, time, |b| Ok(b.time())) }
}

/// The outputs of the last committed sample (all 0 before the first).
#[no_mangle]
pub unsafe extern "C" fn hosmdo_last_outputs(
    state: *const HosmdoState,
    outputs: *mut HosmdoOutputs,
) -> HosmdoStatus {
    // SAFETY: passed on.
    unsafe { query(state, outputs, |b| Ok(b.last_outputs())) }
}

/// The parameters the state was initialized with.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_get_params(
    state: *const HosmdoState,
    params: *mut HosmdoParams,
) -> HosmdoStatus {
    // SAFETY: passed on.
    unsafe { query(state, params, |b| Ok(b.params())) }
}

// ---------------------------------------------------------------------------------------------
// Exports: saved state

/// Bytes `hosmdo_save` will write for this state (it depends on the parameters and, with the
/// virtual sensor, on delay_capacity: 32 bytes per entry).
#[no_mangle]
pub unsafe extern "C" fn hosmdo_saved_size(
    state: *const HosmdoState,
    size: *mut usize,
) -> HosmdoStatus {
    // SAFETY: passed on.
    unsafe { query(state, size, saved::size) }
}

/// Writes the whole state (parameters, clock, observers, pending evaluation, delay line) as
/// portable bytes into `buffer` (`buffer_size` bytes, no alignment needed): a magic number,
/// `HOSMDO_SAVED_STATE_FORMAT`, the length, the payload and a checksum. `*written` (may be
/// NULL) receives the byte count. `HOSMDO_ERR_BUFFER_TOO_SMALL` below `hosmdo_saved_size`.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_save(
    state: *const HosmdoState,
    buffer: *mut u8,
    buffer_size: usize,
    written: *mut usize,
) -> HosmdoStatus {
    guard(|| {
        if !written.is_null() {
            check_out(written)?;
        }
        if buffer.is_null() {
            return Err(HOSMDO_ERR_NULL_POINTER);
        }
        // SAFETY: state::block_ref checks the pointer.
        let block = unsafe { state::block_ref(state) }?;
        // SAFETY: non-NULL; `buffer_size` writable bytes by the caller's contract.
        let out = unsafe { core::slice::from_raw_parts_mut(buffer, buffer_size) };
        let n = saved::save(block, out)?;
        if !written.is_null() {
            // SAFETY: checked.
            unsafe { write_out(written, n) };
        }
        Ok(())
    })
}

/// Initializes `state` (as `hosmdo_init` does, same buffer rules) from bytes written by
/// `hosmdo_save`, possibly by another process or after a reboot: the controller continues
/// exactly where it was saved. The delay buffer must be at least as large as the saved
/// delay_capacity needs. `HOSMDO_ERR_SAVED_STATE` for bytes that are not a saved state of
/// this format (magic, version, length, checksum) or whose parameters do not validate.
/// On error the buffers are not written.
#[no_mangle]
pub unsafe extern "C" fn hosmdo_restore(
    state: *mut HosmdoState,
    state_size: usize,
    bytes: *const u8,
    bytes_size: usize,
    delay_buffer: *mut c_void,
    delay_buffer_size: usize,
) -> HosmdoStatus {
    guard(|| {
        if bytes.is_null() {
            return Err(HOSMDO_ERR_NULL_POINTER);
        }
        // SAFETY: non-NULL; `bytes_size` readable bytes by the caller's contract.
        let bytes = unsafe { core::slice::from_raw_parts(bytes, bytes_size) };
        // SAFETY: the buffer contracts of this function are passed on.
        unsafe { saved::restore(state, state_size, bytes, delay_buffer, delay_buffer_size) }
    })
}

#[cfg(test)]
mod tests;
