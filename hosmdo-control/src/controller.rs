//! The 3-channel attitude controller: three HOSMDOs and a law per channel, an optional
//! virtual torque sensor, and the evaluate / commit / advance split the FMU timing needs.
//!
//! Channels: roll (phi, omega_x, tau_x, J_x), pitch (theta, omega_y, tau_y, J_y),
//! yaw (psi, omega_z, tau_z, J_z).
//!
//! # Timing contract
//!
//! * [`AttitudeController::evaluate`] is pure: the outputs for a sample taken at t, computed
//!   from the committed state, and the state that sample would commit. Call it as often as
//!   the inputs change; the committed state never moves.
//! * [`AttitudeController::commit`] makes one evaluation the committed state (the implicit
//!   observers have then absorbed the sample) and pushes its command into the caller's delay
//!   line (virtual sensor only).
//! * [`AttitudeController::advance`] then moves the explicit observers (`euler`, `taylor`)
//!   over the step with the sample held; for `implicit` it does nothing.
//! * [`AttitudeController::update`] is the three in a row, for a plain fixed-rate loop.
//!
//! Every communication point is a sample: an FMU step evaluates and commits the inputs as they
//! stand, whether or not they were set again, so a master that feeds constant inputs once gets
//! the trajectory of one that sets them every step. What is "new" only decides what a read
//! between a step and the next set shows: [`AttitudeController::outputs`] (the committed
//! sample) until an input is set, then the evaluation of the current inputs.
//!
//! Work per call is bounded: the observers' implicit solve takes at most
//! [`crate::MAX_SOLVER_ITERATIONS`] evaluations, and the virtual sensor consumes at most
//! `delay_capacity` (<= [`crate::range::DELAY_CAPACITY`]) commands.

use crate::adaptation::{Adaptation, AdaptiveState};
use crate::error::ControlError;
use crate::laws::{
    proposed_law, reduced_law, AxisReference, ChannelState, DisturbanceEstimates, FeedbackGains,
};
use crate::observer::{Discretization, HosmdoGains, HosmdoObserver};
use crate::range;
use crate::virtual_sensor::{CommandSample, VirtualTorqueSensor, DEFAULT_DELAY_CAPACITY};

/// Which law computes u.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ControlMode {
    /// Eq. (30): designed with the actuator model; uses all three observers.
    #[default]
    Proposed,
    /// Eq. (41): actuator ignored; HOSMDO3 unused (`f3_hat` = 0).
    Reduced,
}

/// Where x3, the applied torque, comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum TorqueSource {
    /// The `tau` inputs of the sample.
    #[default]
    Measured,
    /// The actuator model run on the controller's own saturated commands (Remark 3); the
    /// sample's torque is ignored.
    VirtualSensor,
}

/// A channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Axis {
    /// phi, omega_x, tau_x.
    Roll = 0,
    /// theta, omega_y, tau_y.
    Pitch = 1,
    /// psi, omega_z, tau_z.
    Yaw = 2,
}

impl Axis {
    /// Roll, pitch, yaw: the order of every 3-array of this crate.
    pub const ALL: [Axis; 3] = [Axis::Roll, Axis::Pitch, Axis::Yaw];

    /// Index into the 3-arrays.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// Gains of one channel.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AxisParams {
    /// k1, k2, k3 (1/s); FMU `<axis>.k1` ...
    pub feedback: FeedbackGains,
    /// HOSMDO1 (f1, n = 3); FMU `<axis>.hosmdo1.beta0` .. `beta3`.
    pub hosmdo1: HosmdoGains<3>,
    /// HOSMDO2 (f2, n = 2); FMU `<axis>.hosmdo2.beta0` .. `beta2`.
    pub hosmdo2: HosmdoGains<2>,
    /// HOSMDO3 (f3, n = 2); FMU `<axis>.hosmdo3.beta0` .. `beta2`.
    pub hosmdo3: HosmdoGains<2>,
}

impl AxisParams {
    /// The paper's Table 1 (betas as magnitudes): k = (2, 8, 10).
    pub const PAPER: Self = Self {
        feedback: FeedbackGains {
            k1: 2.0,
            k2: 8.0,
            k3: 10.0,
        },
        hosmdo1: HosmdoGains::new(10.0, [100.0, 100.0, 30.0]),
        hosmdo2: HosmdoGains::new(1.0, [1.0, 0.1]),
        hosmdo3: HosmdoGains::new(1.0, [0.1, 0.01]),
    };
}

impl Default for AxisParams {
    fn default() -> Self {
        Self::PAPER
    }
}

/// Everything the controller is designed on. `Default` is the paper's Section 5.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ControllerParams {
    /// Roll, pitch, yaw gains.
    pub axes: [AxisParams; 3],
    /// J_x, J_y, J_z (kg m^2).
    pub inertia: [f64; 3],
    /// T_a, actuator time constant (s).
    pub actuator_time_constant: f64,
    /// t_d, actuator transport delay (s); used by the virtual sensor only.
    pub actuator_delay: f64,
    /// `mode`.
    pub mode: ControlMode,
    /// `torque_source`.
    pub torque_source: TorqueSource,
    /// `discretization`.
    pub discretization: Discretization,
    /// u_max, per-axis command saturation (N m); 0 means none.
    pub command_limit: f64,
    /// tau_x_0, tau_y_0, tau_z_0 (N m): the virtual sensor's initial torque and command history.
    pub initial_torque: [f64; 3],
    /// `delay_capacity`: entries of the virtual sensor's delay buffer.
    pub delay_capacity: usize,
    /// `gain_rule = adaptive`: the bounds adapted online ([`crate::adaptation`]); `None`: the
    /// betas of `axes` throughout. With `Some`, each observer's betas in `axes` must be its
    /// coefficients at its starting bound, as [`AxisParams::with_gain_rule`] gives them.
    pub adaptation: Option<Adaptation>,
}

impl Default for ControllerParams {
    fn default() -> Self {
        Self {
            axes: [AxisParams::PAPER; 3],
            inertia: [0.1025, 0.0859, 0.115],
            actuator_time_constant: 0.1,
            actuator_delay: 0.04,
            mode: ControlMode::Proposed,
            torque_source: TorqueSource::Measured,
            discretization: Discretization::Implicit,
            command_limit: 0.0,
            initial_torque: [0.0; 3],
            delay_capacity: DEFAULT_DELAY_CAPACITY,
            adaptation: None,
        }
    }
}

const K1_NAMES: [&str; 3] = ["roll.k1", "pitch.k1", "yaw.k1"];
const K2_NAMES: [&str; 3] = ["roll.k2", "pitch.k2", "yaw.k2"];
const K3_NAMES: [&str; 3] = ["roll.k3", "pitch.k3", "yaw.k3"];
const HOSMDO1_NAMES: [[&str; 4]; 3] = [
    [
        "roll.hosmdo1.beta0",
        "roll.hosmdo1.beta1",
        "roll.hosmdo1.beta2",
        "roll.hosmdo1.beta3",
    ],
    [
        "pitch.hosmdo1.beta0",
        "pitch.hosmdo1.beta1",
        "pitch.hosmdo1.beta2",
        "pitch.hosmdo1.beta3",
    ],
    [
        "yaw.hosmdo1.beta0",
        "yaw.hosmdo1.beta1",
        "yaw.hosmdo1.beta2",
        "yaw.hosmdo1.beta3",
    ],
];
const HOSMDO2_NAMES: [[&str; 3]; 3] = [
    [
        "roll.hosmdo2.beta0",
        "roll.hosmdo2.beta1",
        "roll.hosmdo2.beta2",
    ],
    [
        "pitch.hosmdo2.beta0",
        "pitch.hosmdo2.beta1",
        "pitch.hosmdo2.beta2",
    ],
    [
        "yaw.hosmdo2.beta0",
        "yaw.hosmdo2.beta1",
        "yaw.hosmdo2.beta2",
    ],
];
const HOSMDO3_NAMES: [[&str; 3]; 3] = [
    [
        "roll.hosmdo3.beta0",
        "roll.hosmdo3.beta1",
        "roll.hosmdo3.beta2",
    ],
    [
        "pitch.hosmdo3.beta0",
        "pitch.hosmdo3.beta1",
        "pitch.hosmdo3.beta2",
    ],
    [
        "yaw.hosmdo3.beta0",
        "yaw.hosmdo3.beta1",
        "yaw.hosmdo3.beta2",
    ],
];
const INERTIA_NAMES: [&str; 3] = ["J_x", "J_y", "J_z"];
const ATTITUDE_NAMES: [&str; 3] = ["phi", "theta", "psi"];
const RATE_NAMES: [&str; 3] = ["omega_x", "omega_y", "omega_z"];
const TORQUE_NAMES: [&str; 3] = ["tau_x", "tau_y", "tau_z"];
const REFERENCE_NAMES: [[&str; 4]; 3] = [
    ["phi_ref", "phi_ref_d1", "phi_ref_d2", "phi_ref_d3"],
    ["theta_ref", "theta_ref_d1", "theta_ref_d2", "theta_ref_d3"],
    ["psi_ref", "psi_ref_d1", "psi_ref_d2", "psi_ref_d3"],
];
/// Per axis, in the order `evaluate` checks them: u, e1, e2, e3, then the estimates.
const OUTPUT_NAMES: [[&str; 10]; 3] = [
    [
        "u_x",
        "roll.e1",
        "roll.e2",
        "roll.e3",
        "roll.f1_hat",
        "roll.f1_d1_hat",
        "roll.f1_d2_hat",
        "roll.f2_hat",
        "roll.f2_d1_hat",
        "roll.f3_hat",
    ],
    [
        "u_y",
        "pitch.e1",
        "pitch.e2",
        "pitch.e3",
        "pitch.f1_hat",
        "pitch.f1_d1_hat",
        "pitch.f1_d2_hat",
        "pitch.f2_hat",
        "pitch.f2_d1_hat",
        "pitch.f3_hat",
    ],
    [
        "u_z",
        "yaw.e1",
        "yaw.e2",
        "yaw.e3",
        "yaw.f1_hat",
        "yaw.f1_d1_hat",
        "yaw.f1_d2_hat",
        "yaw.f2_hat",
        "yaw.f2_d1_hat",
        "yaw.f3_hat",
    ],
];
const F1_NAMES: [&str; 3] = ["roll.f1_hat", "pitch.f1_hat", "yaw.f1_hat"];
const F2_NAMES: [&str; 3] = ["roll.f2_hat", "pitch.f2_hat", "yaw.f2_hat"];
const F3_NAMES: [&str; 3] = ["roll.f3_hat", "pitch.f3_hat", "yaw.f3_hat"];

fn invalid(name: &'static str, requirement: &'static str) -> ControlError {
    ControlError::InvalidParameter { name, requirement }
}

impl ControllerParams {
    /// Checks every parameter against its [`range`] and k3 > -1/T_a; the error names the first
    /// bad one by its FMU variable name.
    pub fn validate(&self) -> Result<(), ControlError> {
        let check = |name, value, r: (f64, f64)| {
            if range::contains(r, value) {
                Ok(())
            } else {
                Err(ControlError::OutOfRange {
                    name,
                    value,
                    min: r.0,
                    max: r.1,
                })
            }
        };
        for (&j, name) in self.inertia.iter().zip(INERTIA_NAMES) {
            check(name, j, range::INERTIA)?;
        }
        let t_a = self.actuator_time_constant;
        check("T_a", t_a, range::TIME_CONSTANT)?;
        check("t_d", self.actuator_delay, range::DELAY)?;
        check("u_max", self.command_limit, range::COMMAND_LIMIT)?;
        // The sensor checks tau_0 and delay_capacity with the same names.
        VirtualTorqueSensor::new(
            t_a,
            self.actuator_delay,
            self.initial_torque,
            self.delay_capacity,
        )?;
        for (a, axis) in self.axes.iter().enumerate() {
            check(K1_NAMES[a], axis.feedback.k1, range::POLE_GAIN)?;
            check(K2_NAMES[a], axis.feedback.k2, range::POLE_GAIN)?;
            let k3 = axis.feedback.k3;
            check(K3_NAMES[a], k3, range::K3)?;
            if k3 <= -1.0 / t_a {
                return Err(invalid(K3_NAMES[a], "> -1/T_a"));
            }
            if let Some(i) = axis.hosmdo1.first_invalid() {
                check(HOSMDO1_NAMES[a][i], axis.hosmdo1.beta(i), range::BETA)?;
            }
            if let Some(i) = axis.hosmdo2.first_invalid() {
                check(HOSMDO2_NAMES[a][i], axis.hosmdo2.beta(i), range::BETA)?;
            }
            if let Some(i) = axis.hosmdo3.first_invalid() {
                check(HOSMDO3_NAMES[a][i], axis.hosmdo3.beta(i), range::BETA)?;
            }
        }
        if let Some(adaptation) = &self.adaptation {
            adaptation.validate()?;
            for (axis, adaptive) in self.axes.iter().zip(&adaptation.axes) {
                let starts = axis.hosmdo1 == adaptive.hosmdo1.gains(adaptive.hosmdo1.min)
                    && axis.hosmdo2 == adaptive.hosmdo2.gains(adaptive.hosmdo2.min)
                    && axis.hosmdo3 == adaptive.hosmdo3.gains(adaptive.hosmdo3.min);
                if !starts {
                    return Err(invalid(
                        "gain_rule",
                        "adaptive: the betas must be the coefficients at the starting bounds",
                    ));
                }
            }
        }
        Ok(())
    }

    /// Length of the delay buffer the caller must pass: `delay_capacity` with the virtual
    /// sensor, 0 (an empty slice will do) with measured torque.
    pub fn delay_buffer_len(&self) -> usize {
        match self.torque_source {
            TorqueSource::VirtualSensor => self.delay_capacity,
            TorqueSource::Measured => 0,
        }
    }

    /// The smallest `delay_capacity` that cannot overflow with steps no shorter than
    /// `smallest_step` (s): `floor(t_d / smallest_step) + 1`; `None` for a bad step.
    pub fn required_delay_capacity(&self, smallest_step: f64) -> Option<usize> {
        VirtualTorqueSensor::required_capacity(self.actuator_delay, smallest_step)
    }
}

/// One sample of the controller's inputs (arrays are roll, pitch, yaw).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Sample {
    /// phi, theta, psi (rad).
    pub attitude: [f64; 3],
    /// omega_x, omega_y, omega_z (rad/s).
    pub body_rates: [f64; 3],
    /// tau_x, tau_y, tau_z measured (N m); ignored (not even checked) with the virtual sensor.
    pub torque: [f64; 3],
    /// Desired angles and their first three derivatives.
    pub reference: [AxisReference; 3],
}

/// Per-channel outputs (FMU `<axis>.f1_hat` ...).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AxisOutputs {
    /// f1 estimate (rad/s).
    pub f1_hat: f64,
    /// f1' estimate (rad/s^2).
    pub f1_d1_hat: f64,
    /// f1'' estimate (rad/s^3).
    pub f1_d2_hat: f64,
    /// f2 estimate (N m).
    pub f2_hat: f64,
    /// f2' estimate (N m/s).
    pub f2_d1_hat: f64,
    /// f3 estimate (N m); 0 with the reduced law.
    pub f3_hat: f64,
    /// e1 = x1d - x1 (rad).
    pub e1: f64,
    /// e2 = x2d - x2 (rad/s).
    pub e2: f64,
    /// e3 = x3d - x3 (N m); reduced law: u (before saturation) - x3.
    pub e3: f64,
}

impl AxisOutputs {
    /// The outputs in the FMU's declaration order: f1_hat, f1_d1_hat, f1_d2_hat, f2_hat,
    /// f2_d1_hat, f3_hat, e1, e2, e3.
    pub fn to_array(&self) -> [f64; 9] {
        [
            self.f1_hat,
            self.f1_d1_hat,
            self.f1_d2_hat,
            self.f2_hat,
            self.f2_d1_hat,
            self.f3_hat,
            self.e1,
            self.e2,
            self.e3,
        ]
    }
}

/// What the controller outputs for one sample.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ControllerOutputs {
    /// u_x, u_y, u_z (N m), after saturation.
    pub u: [f64; 3],
    /// x3 the law used (N m): the measured torque, or the virtual sensor's.
    pub torque: [f64; 3],
    /// Roll, pitch, yaw estimates and errors.
    pub axes: [AxisOutputs; 3],
}

/// The committed per-channel state: observers and the sample they last absorbed.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AxisState {
    /// HOSMDO1: eps = 1, y = x1, g = x2.
    pub hosmdo1: HosmdoObserver<3>,
    /// HOSMDO2: eps = J, y = x2, g = x3.
    pub hosmdo2: HosmdoObserver<2>,
    /// HOSMDO3: eps = T_a, y = x3, g = -x3 + u (not run by the reduced law).
    pub hosmdo3: HosmdoObserver<2>,
    /// x2 of the last sample (rad/s).
    pub rate: f64,
    /// x3 of the last sample (N m).
    pub torque: f64,
    /// u of the last sample (N m, saturated): held until the next sample.
    pub command: f64,
    /// The adaptive rule's bounds and filtered switching values (all 0 without it).
    pub adaptive: AdaptiveState,
}

#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
struct CommittedState {
    /// Samples committed so far (0: none, the next one starts the observers).
    samples: u64,
    /// Time of the last committed sample (s).
    time: f64,
    /// Whether the explicit observers were advanced since the last commit.
    advanced: bool,
    axes: [AxisState; 3],
    virtual_sensor: VirtualTorqueSensor,
    outputs: ControllerOutputs,
}

/// A pure evaluation: outputs plus the state committing it would produce.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Evaluation {
    /// `samples` of the state it was computed from (to refuse a stale commit).
    base_samples: u64,
    /// `time` bits of that state.
    base_time_bits: u64,
    next: CommittedState,
}

impl Evaluation {
    /// The outputs for the evaluated sample.
    pub fn outputs(&self) -> &ControllerOutputs {
        &self.next.outputs
    }

    /// The sample time (s).
    pub fn time(&self) -> f64 {
        self.next.time
    }
}

/// The HOSMDO attitude controller of the three channels. `Copy`, no buffers: the FMU
/// snapshots it by value (and the caller's delay buffer alongside).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AttitudeController {
    params: ControllerParams,
    state: CommittedState,
}

impl AttitudeController {
    /// A controller with no sample yet; `params` are validated.
    pub fn new(params: ControllerParams) -> Result<Self, ControlError> {
        params.validate()?;
        let placeholder = |a: &AxisParams, j: f64| -> Result<AxisState, ControlError> {
            Ok(AxisState {
                hosmdo1: HosmdoObserver::new(1.0, a.hosmdo1, 0.0)?,
                hosmdo2: HosmdoObserver::new(j, a.hosmdo2, 0.0)?,
                hosmdo3: HosmdoObserver::new(params.actuator_time_constant, a.hosmdo3, 0.0)?,
                rate: 0.0,
                torque: 0.0,
                command: 0.0,
                adaptive: AdaptiveState::default(),
            })
        };
        let axes = [
            placeholder(&params.axes[0], params.inertia[0])?,
            placeholder(&params.axes[1], params.inertia[1])?,
            placeholder(&params.axes[2], params.inertia[2])?,
        ];
        Ok(Self {
            params,
            state: CommittedState {
                samples: 0,
                time: 0.0,
                advanced: false,
                axes,
                virtual_sensor: VirtualTorqueSensor::new(
                    params.actuator_time_constant,
                    params.actuator_delay,
                    params.initial_torque,
                    params.delay_capacity,
                )?,
                outputs: ControllerOutputs::default(),
            },
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ControllerParams {
        &self.params
    }

    /// Outputs of the last committed evaluation (all 0 before the first).
    pub fn outputs(&self) -> &ControllerOutputs {
        &self.state.outputs
    }

    /// Samples committed so far.
    pub fn samples_committed(&self) -> u64 {
        self.state.samples
    }

    /// Time (s) of the last committed sample, `None` before the first.
    pub fn last_sample_time(&self) -> Option<f64> {
        (self.state.samples > 0).then_some(self.state.time)
    }

    /// The committed state of one channel.
    pub fn axis_state(&self, axis: Axis) -> &AxisState {
        &self.state.axes[axis.index()]
    }

    /// The adaptive state of one channel, to build corrupt states in tests.
    #[cfg(test)]
    pub(crate) fn adaptive_mut_for_tests(&mut self, axis: usize) -> &mut AdaptiveState {
        &mut self.state.axes[axis].adaptive
    }

    /// The parameters, to build corrupt states in tests.
    #[cfg(test)]
    pub(crate) fn params_mut_for_tests(&mut self) -> &mut ControllerParams {
        &mut self.params
    }

    /// The betas the observers of one channel hold now (the feedback gains are the
    /// parameters'): with the adaptive rule, those adapted up to the last committed sample.
    pub fn observer_gains(&self, axis: Axis) -> AxisParams {
        let s = &self.state.axes[axis.index()];
        AxisParams {
            hosmdo1: *s.hosmdo1.gains(),
            hosmdo2: *s.hosmdo2.gains(),
            hosmdo3: *s.hosmdo3.gains(),
            ..self.params.axes[axis.index()]
        }
    }

    /// Whether a controller that may come from foreign bytes (a restored FMU state) is one this
    /// code could have produced with `params`, `delay_buffer` its delay line: the same valid
    /// parameters, observers built on them with finite states, finite outputs and sample time,
    /// a consistent virtual sensor. [`ControlError::CorruptState`] says what is wrong.
    pub fn check_state(
        &self,
        params: &ControllerParams,
        delay_buffer: &[CommandSample],
    ) -> Result<(), ControlError> {
        let corrupt = |what| Err(ControlError::CorruptState { what });
        if self.params != *params {
            return corrupt("the controller was built with other parameters");
        }
        params.validate()?;
        let s = &self.state;
        if !s.time.is_finite() || (s.samples == 0 && s.advanced) {
            return corrupt("the sample time or count is inconsistent");
        }
        for (a, axis) in s.axes.iter().enumerate() {
            let eps = [1.0, params.inertia[a], params.actuator_time_constant];
            // The gains the observers must hold: the parameters', or with the adaptive rule
            // (after the first sample) those of the bounds in the state.
            let mut p = params.axes[a];
            match (&params.adaptation, s.samples) {
                (Some(ad), 1..) => {
                    let (ad, st) = (&ad.axes[a], &axis.adaptive);
                    let in_range = |l: f64, b: (f64, f64)| l >= b.0 && l <= b.1;
                    let ok = in_range(st.bounds[0], (ad.hosmdo1.min, ad.hosmdo1.max))
                        && in_range(st.bounds[1], (ad.hosmdo2.min, ad.hosmdo2.max))
                        && in_range(st.bounds[2], (ad.hosmdo3.min, ad.hosmdo3.max))
                        && st.switching.iter().all(|v| v.abs() <= 1.0);
                    if !ok {
                        return corrupt(CORRUPT_ADAPTIVE[a]);
                    }
                    p.hosmdo1 = ad.hosmdo1.gains(st.bounds[0]);
                    p.hosmdo2 = ad.hosmdo2.gains(st.bounds[1]);
                    p.hosmdo3 = ad.hosmdo3.gains(st.bounds[2]);
                }
                // No adaptation, or no sample yet: nothing adapted.
                _ => {
                    if axis.adaptive != AdaptiveState::default() {
                        return corrupt(CORRUPT_ADAPTIVE[a]);
                    }
                }
            }
            let ok = observer_ok(&axis.hosmdo1, eps[0], &p.hosmdo1)
                && observer_ok(&axis.hosmdo2, eps[1], &p.hosmdo2)
                && observer_ok(&axis.hosmdo3, eps[2], &p.hosmdo3);
            if !ok {
                return corrupt(CORRUPT_OBSERVER[a]);
            }
            let held = [axis.rate, axis.torque, axis.command];
            let out = &s.outputs;
            let finite = held
                .iter()
                .chain(&out.axes[a].to_array())
                .chain([&out.u[a], &out.torque[a]])
                .all(|v| v.is_finite());
            if !finite {
                return corrupt(CORRUPT_CHANNEL[a]);
            }
        }
        let expected = VirtualTorqueSensor::new(
            params.actuator_time_constant,
            params.actuator_delay,
            params.initial_torque,
            params.delay_capacity,
        )?;
        if params.torque_source == TorqueSource::VirtualSensor {
            s.virtual_sensor
                .check_state(&expected, delay_buffer)
                .or_else(corrupt)?;
        } else if !delay_buffer.is_empty() {
            return corrupt("a delay line is present with measured torque");
        }
        Ok(())
    }

    /// The virtual torque sensor (unused with measured torque).
    pub fn virtual_sensor(&self) -> &VirtualTorqueSensor {
        &self.state.virtual_sensor
    }

    /// Pure: the outputs for `sample` taken at time `t` (s), and the state committing it
    /// would produce; `self` is not changed, so this can be called any number of times.
    ///
    /// The first sample starts the observers (z0 = eps x, others 0, no lag terms) and the
    /// virtual sensor (at rest at tau_0); later samples need `t` after the last committed
    /// one (h = t - t_last). `delay_buffer` is only read, and only with the virtual sensor
    /// (then its length must be `delay_capacity`; otherwise pass `&[]`).
    pub fn evaluate(
        &self,
        sample: &Sample,
        t: f64,
        delay_buffer: &[CommandSample],
    ) -> Result<Evaluation, ControlError> {
        let params = &self.params;
        check_sample(sample, params.torque_source)?;
        if !t.is_finite() {
            return Err(ControlError::SampleTimeNotIncreasing);
        }
        let first = self.state.samples == 0;
        // Both times are finite, so h is never NaN.
        let h = t - self.state.time;
        if !first && h <= 0.0 {
            return Err(ControlError::SampleTimeNotIncreasing);
        }
        let mut next = self.state;
        let torque = match params.torque_source {
            TorqueSource::Measured => sample.torque,
            TorqueSource::VirtualSensor => {
                next.virtual_sensor = self.state.virtual_sensor.advanced_to(t, delay_buffer)?;
                next.virtual_sensor.torque()
            }
        };
        let proposed = params.mode == ControlMode::Proposed;
        let scheme = params.discretization;
        for a in 0..3 {
            let axis_params = &params.axes[a];
            let previous = &self.state.axes[a];
            let j = params.inertia[a];
            let t_a = params.actuator_time_constant;
            let x1 = sample.attitude[a];
            let x2 = sample.body_rates[a];
            let x3 = torque[a];
            let (mut hosmdo1, mut hosmdo2, mut hosmdo3, switching) = if first {
                (
                    HosmdoObserver::new(1.0, axis_params.hosmdo1, x1)?,
                    HosmdoObserver::new(j, axis_params.hosmdo2, x2)?,
                    HosmdoObserver::new(t_a, axis_params.hosmdo3, x3)?,
                    [0.0; 3],
                )
            } else {
                // Known inputs integrated by the trapezoid over the last interval; the
                // command is zero-order held, so its integral is exact.
                let (hosmdo1, v1) =
                    absorb_switching(&previous.hosmdo1, scheme, x1, 0.5 * (previous.rate + x2), h)
                        .map_err(|e| rename_overflow(e, F1_NAMES[a]))?;
                let (hosmdo2, v2) = absorb_switching(
                    &previous.hosmdo2,
                    scheme,
                    x2,
                    0.5 * (previous.torque + x3),
                    h,
                )
                .map_err(|e| rename_overflow(e, F2_NAMES[a]))?;
                let (hosmdo3, v3) = if proposed {
                    let mean = previous.command - 0.5 * (previous.torque + x3);
                    absorb_switching(&previous.hosmdo3, scheme, x3, mean, h)
                        .map_err(|e| rename_overflow(e, F3_NAMES[a]))?
                } else {
                    (previous.hosmdo3, 0.0)
                };
                (hosmdo1, hosmdo2, hosmdo3, [v1, v2, v3])
            };
            let adaptive = match (&params.adaptation, first) {
                (None, _) => AdaptiveState::default(),
                (Some(ad), true) => {
                    let ad = &ad.axes[a];
                    AdaptiveState {
                        bounds: [ad.hosmdo1.min, ad.hosmdo2.min, ad.hosmdo3.min],
                        switching: [0.0; 3],
                    }
                }
                (Some(ad), false) => {
                    // The bounds for the next sample, from the switching of this one.
                    let (law, ad, old) = (&ad.law, &ad.axes[a], &previous.adaptive);
                    let step = |i: usize, (min, max)| {
                        law.step(old.bounds[i], old.switching[i], switching[i], h, (min, max))
                    };
                    let (l1, s1) = step(0, (ad.hosmdo1.min, ad.hosmdo1.max))?;
                    let (l2, s2) = step(1, (ad.hosmdo2.min, ad.hosmdo2.max))?;
                    // HOSMDO3 is not run by the reduced law: its bound stays.
                    let (l3, s3) = if proposed {
                        step(2, (ad.hosmdo3.min, ad.hosmdo3.max))?
                    } else {
                        (old.bounds[2], old.switching[2])
                    };
                    // The betas change only when L does.
                    if l1.to_bits() != old.bounds[0].to_bits() {
                        hosmdo1 = hosmdo1.with_gains(ad.hosmdo1.gains(l1))?;
                    }
                    if l2.to_bits() != old.bounds[1].to_bits() {
                        hosmdo2 = hosmdo2.with_gains(ad.hosmdo2.gains(l2))?;
                    }
                    if l3.to_bits() != old.bounds[2].to_bits() {
                        hosmdo3 = hosmdo3.with_gains(ad.hosmdo3.gains(l3))?;
                    }
                    AdaptiveState {
                        bounds: [l1, l2, l3],
                        switching: [s1, s2, s3],
                    }
                }
            };
            let [f1, f1_d1, f1_d2] = hosmdo1.estimates();
            let [f2, f2_d1] = hosmdo2.estimates();
            let f3 = if proposed {
                hosmdo3.estimates()[0]
            } else {
                0.0
            };
            let estimates = DisturbanceEstimates {
                f1,
                f1_d1,
                f1_d2,
                f2,
                f2_d1,
                f3,
            };
            let channel = ChannelState {
                angle: x1,
                rate: x2,
                torque: x3,
            };
            let law = if proposed {
                proposed_law(
                    &axis_params.feedback,
                    j,
                    t_a,
                    &sample.reference[a],
                    &channel,
                    &estimates,
                )
            } else {
                reduced_law(
                    &axis_params.feedback,
                    j,
                    &sample.reference[a],
                    &channel,
                    &estimates,
                )
            };
            let u = saturate(law.command, params.command_limit);
            let values = [u, law.e1, law.e2, law.e3, f1, f1_d1, f1_d2, f2, f2_d1, f3];
            if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                return Err(ControlError::NonFiniteResult {
                    name: OUTPUT_NAMES[a][i],
                });
            }
            next.axes[a] = AxisState {
                hosmdo1,
                hosmdo2,
                hosmdo3,
                rate: x2,
                torque: x3,
                command: u,
                adaptive,
            };
            next.outputs.u[a] = u;
            next.outputs.torque[a] = x3;
            next.outputs.axes[a] = AxisOutputs {
                f1_hat: f1,
                f1_d1_hat: f1_d1,
                f1_d2_hat: f1_d2,
                f2_hat: f2,
                f2_d1_hat: f2_d1,
                f3_hat: f3,
                e1: law.e1,
                e2: law.e2,
                e3: law.e3,
            };
        }
        next.samples = self.state.samples.saturating_add(1);
        next.time = t;
        next.advanced = false;
        Ok(Evaluation {
            base_samples: self.state.samples,
            base_time_bits: self.state.time.to_bits(),
            next,
        })
    }

    /// Makes `evaluation` (from [`Self::evaluate`] on the current state) the committed state
    /// and, with the virtual sensor, pushes its command into `delay_buffer` (length
    /// `delay_capacity`; pass `&mut []` with measured torque). All or nothing: on error
    /// (stale evaluation, [`ControlError::DelayLineFull`]) neither state nor buffer changes.
    pub fn commit(
        &mut self,
        evaluation: &Evaluation,
        delay_buffer: &mut [CommandSample],
    ) -> Result<(), ControlError> {
        if evaluation.base_samples != self.state.samples
            || evaluation.base_time_bits != self.state.time.to_bits()
        {
            return Err(ControlError::StaleEvaluation);
        }
        let mut next = evaluation.next;
        if self.params.torque_source == TorqueSource::VirtualSensor {
            next.virtual_sensor.push(
                delay_buffer,
                CommandSample {
                    time: next.time,
                    command: next.outputs.u,
                },
            )?;
        }
        self.state = next;
        Ok(())
    }

    /// After a commit, moves the explicit observers (`euler`, `taylor`) over the step of
    /// `h` s (> 0) with the committed sample and known inputs held (g = x2, x3, -x3 + u at
    /// t_k). Does nothing for `implicit`, before the first commit, or when already advanced
    /// since the last commit (a held sample is not integrated twice).
    pub fn advance(&mut self, h: f64) -> Result<(), ControlError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(ControlError::InvalidStepSize);
        }
        let scheme = self.params.discretization;
        if self.state.samples == 0 || !scheme.is_explicit() || self.state.advanced {
            return Ok(());
        }
        let proposed = self.params.mode == ControlMode::Proposed;
        let mut next = self.state;
        for (a, (axis, previous)) in next.axes.iter_mut().zip(self.state.axes.iter()).enumerate() {
            axis.hosmdo1 = previous
                .hosmdo1
                .advance(scheme, previous.rate, h)
                .map_err(|e| rename_overflow(e, F1_NAMES[a]))?;
            axis.hosmdo2 = previous
                .hosmdo2
                .advance(scheme, previous.torque, h)
                .map_err(|e| rename_overflow(e, F2_NAMES[a]))?;
            if proposed {
                axis.hosmdo3 = previous
                    .hosmdo3
                    .advance(scheme, previous.command - previous.torque, h)
                    .map_err(|e| rename_overflow(e, F3_NAMES[a]))?;
            }
        }
        next.advanced = true;
        self.state = next;
        Ok(())
    }

    /// A plain fixed-rate loop step: evaluate, commit, advance over `h` s. All or nothing.
    pub fn update(
        &mut self,
        sample: &Sample,
        t: f64,
        h: f64,
        delay_buffer: &mut [CommandSample],
    ) -> Result<ControllerOutputs, ControlError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(ControlError::InvalidStepSize);
        }
        let evaluation = self.evaluate(sample, t, delay_buffer)?;
        let before = *self;
        self.commit(&evaluation, delay_buffer)?;
        if let Err(error) = self.advance(h) {
            // Undo the commit; the pushed delay-line entry is then simply not referenced.
            *self = before;
            return Err(error);
        }
        Ok(*evaluation.outputs())
    }
}

const CORRUPT_OBSERVER: [&str; 3] = [
    "a roll observer is not built on the parameters or its state is not finite",
    "a pitch observer is not built on the parameters or its state is not finite",
    "a yaw observer is not built on the parameters or its state is not finite",
];
const CORRUPT_ADAPTIVE: [&str; 3] = [
    "the roll channel's adaptive bounds are outside their range or not finite",
    "the pitch channel's adaptive bounds are outside their range or not finite",
    "the yaw channel's adaptive bounds are outside their range or not finite",
];
const CORRUPT_CHANNEL: [&str; 3] = [
    "the roll channel's held sample or outputs are not finite",
    "the pitch channel's held sample or outputs are not finite",
    "the yaw channel's held sample or outputs are not finite",
];

/// An observer restored from bytes is built on `epsilon` and `gains`, its state finite.
fn observer_ok<const N: usize>(
    o: &HosmdoObserver<N>,
    epsilon: f64,
    gains: &HosmdoGains<N>,
) -> bool {
    let finite = [o.last_measurement(), o.sigma(), o.lag_step()]
        .iter()
        .chain(o.states())
        .all(|v| v.is_finite());
    finite
        && o.lag_step() >= 0.0
        && o.epsilon().to_bits() == epsilon.to_bits()
        && o.gains() == gains
}

/// An absorption and the switching value it selected (the adaptive rule's input): for
/// `implicit` the set-valued sign's value in [-1, 1]; for the explicit schemes the sign of the
/// new sigma, which their step integrates with.
fn absorb_switching<const N: usize>(
    observer: &HosmdoObserver<N>,
    scheme: Discretization,
    measurement: f64,
    known_input_mean: f64,
    h: f64,
) -> Result<(HosmdoObserver<N>, f64), ControlError> {
    match scheme {
        Discretization::Implicit => {
            let step = observer.absorb_implicit(measurement, known_input_mean, h)?;
            Ok((step.observer, step.switching))
        }
        Discretization::Euler | Discretization::Taylor => {
            let next = observer.absorb(scheme, measurement, known_input_mean, h)?;
            Ok((next, crate::observer::signum0(next.sigma())))
        }
    }
}

fn saturate(u: f64, limit: f64) -> f64 {
    if limit > 0.0 {
        u.clamp(-limit, limit)
    } else {
        u
    }
}

fn rename_overflow(error: ControlError, name: &'static str) -> ControlError {
    match error {
        ControlError::NonFiniteResult { .. } => ControlError::NonFiniteResult { name },
        other => other,
    }
}

fn check_sample(sample: &Sample, source: TorqueSource) -> Result<(), ControlError> {
    let reject = |name| Err(ControlError::NonFiniteInput { name });
    for a in 0..3 {
        if !sample.attitude[a].is_finite() {
            return reject(ATTITUDE_NAMES[a]);
        }
        if !sample.body_rates[a].is_finite() {
            return reject(RATE_NAMES[a]);
        }
        if source == TorqueSource::Measured && !sample.torque[a].is_finite() {
            return reject(TORQUE_NAMES[a]);
        }
        let r = &sample.reference[a];
        for (value, name) in [r.angle, r.d1, r.d2, r.d3].iter().zip(REFERENCE_NAMES[a]) {
            if !value.is_finite() {
                return reject(name);
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec;

    /// A controller with the virtual sensor after `steps` samples of 1 ms, and its ring.
    fn running(steps: usize) -> (AttitudeController, std::vec::Vec<CommandSample>) {
        let params = ControllerParams {
            torque_source: TorqueSource::VirtualSensor,
            delay_capacity: 64,
            ..ControllerParams::default()
        };
        let mut c = AttitudeController::new(params).unwrap();
        let mut ring = vec![CommandSample::ZERO; 64];
        for k in 0..steps {
            let t = k as f64 * 1e-3;
            let mut sample = Sample {
                attitude: [0.1 * t, -0.05, 0.02],
                ..Sample::default()
            };
            sample.reference[1].angle = 0.3;
            c.update(&sample, t, 1e-3, &mut ring).unwrap();
        }
        (c, ring)
    }

    #[test]
    fn check_state_accepts_what_the_controller_produces_and_names_corruption() {
        let (c, ring) = running(20);
        let params = *c.params();
        assert_eq!(c.check_state(&params, &ring), Ok(()));
        assert_eq!(
            AttitudeController::new(params)
                .unwrap()
                .check_state(&params, &ring),
            Ok(())
        );

        type Corrupt = fn(&mut AttitudeController, &mut std::vec::Vec<CommandSample>);
        let cases: [(Corrupt, &str); 8] = [
            (
                |c, _| c.state.axes[1].hosmdo2.sigma_mut_for_tests(f64::NAN),
                "pitch observer",
            ),
            (
                |c, _| c.state.axes[0].command = f64::INFINITY,
                "roll channel",
            ),
            (|c, _| c.state.outputs.axes[2].e1 = f64::NAN, "yaw channel"),
            (|c, _| c.state.time = f64::NAN, "sample time"),
            (|c, _| c.params.inertia[0] = 0.2, "other parameters"),
            (
                |c, r| {
                    let last = c
                        .state
                        .virtual_sensor
                        .pending_slot(c.virtual_sensor().pending() - 1);
                    r[last.unwrap()].time = 1.0;
                },
                "after its time",
            ),
            (|_, r| r.truncate(10), "ring indices"),
            (
                |c, r| {
                    let slot = c.state.virtual_sensor.pending_slot(0).unwrap();
                    r[slot].command[1] = f64::NAN;
                },
                "non-finite command",
            ),
        ];
        for (corrupt, what) in cases {
            let (mut c, mut ring) = running(20);
            corrupt(&mut c, &mut ring);
            let e = c.check_state(&params, &ring).unwrap_err();
            let ControlError::CorruptState { what: got } = e else {
                panic!("{what}: {e:?}")
            };
            assert!(got.contains(what), "{what}: {got}");
        }
    }
}
