//! The controller's variable table and its glue to the FMI layer: which inputs form a sample,
//! what is committed when, and what a read shows. The control law is `hosmdo-control`.
//!
//! Timing: every `fmi2DoStep(t_k, h)` commits the sample at t_k, the inputs as they stand,
//! whether or not a master set them again since the last step, so a master that sets unchanged
//! values once gets the same trajectory as one that sets them every step. Whether a sample is
//! "new" only decides what a read shows: after an input was set since the last step, the
//! evaluation of the current inputs against the committed state (recomputed on each read
//! without changing it, reused by the commit); with no input set since the step, the outputs
//! that step committed (the same values, since the inputs are those of that sample).
//!
//! Work per step: one evaluation (three observers, each at most
//! `hosmdo_control::MAX_SOLVER_ITERATIONS` polynomial evaluations) and, with the virtual
//! sensor, at most `delay_capacity` (<= 1e6) delay-line entries consumed.

use fmi2_export::{
    DefaultExperiment, Dependencies, EnumType, Fmi2Model, ModelInfo, ParamBounds, Point, Step,
    StepError, TableBuilder, Time, Values, Vr,
};
use hosmdo_control::ControlError;
use hosmdo_control::{
    adaptation, gain_rule, range, Adaptation, AdaptationLaw, AttitudeController, Axis, AxisParams,
    AxisReference, CommandSample, ControlMode, ControllerParams, DerivativeBounds, Discretization,
    Evaluation, FeedbackGains, GainRule, HosmdoGains, Sample, TorqueSource,
};
use serde::{Deserialize, Serialize};

pub static MODE: EnumType = EnumType {
    name: "ControlMode",
    description: "Which control law computes u",
    items: &[
        (
            "proposed",
            "Eq. (30): designed with the actuator model, HOSMDO1-3",
        ),
        (
            "reduced",
            "Eq. (41): the same design with the actuator ignored, HOSMDO1-2",
        ),
    ],
};

pub static TORQUE_SOURCE: EnumType = EnumType {
    name: "TorqueSource",
    description: "Where the applied torque x3 comes from",
    items: &[
        ("measured", "the tau_x, tau_y, tau_z inputs"),
        (
            "virtual_sensor",
            "the actuator model run on the controller's own commands (Remark 3)",
        ),
    ],
};

pub static DISCRETIZATION: EnumType = EnumType {
    name: "Discretization",
    description: "How the observers are discretized",
    items: &[
        (
            "implicit",
            "backward Euler with the set-valued sign solved exactly, lag-corrected outputs",
        ),
        (
            "taylor",
            "explicit Euler plus Taylor terms (Livne and Levant)",
        ),
        ("euler", "explicit Euler, as in the paper"),
    ],
};

pub static GAIN_RULE: EnumType = EnumType {
    name: "GainRule",
    description: "How the observers' betas are chosen",
    items: &[
        ("table", "the betas as given (Table 1 by default)"),
        (
            "levant",
            "Levant's coefficients scaled by each observer's bound L: beta_i = lambda_i \
             L^((i+1)/(n+1)); the given betas are not used",
        ),
        (
            "scaled",
            "the given betas as the coefficients, scaled by each observer's bound L the same way",
        ),
        (
            "adaptive",
            "as scaled at the start; then each bound moves online between L and L_max so that \
             the observer's filtered switching value settles at adaptive.target",
        ),
    ],
};

const AXES: [&str; 3] = ["roll", "pitch", "yaw"];

/// Magnitude limits of the inputs, wide enough for any flight (an unwrapped yaw of 1e6 rad is
/// 160 000 turns; the reference FMU's own extremes are below 20 rad, 4e3 rad/s, 3e6 rad/s2 and
/// 2e9 rad/s3) and narrow enough that with every accepted gain the command and the estimates
/// stay finite: a set that succeeds never leaves the law unable to answer. Angles and the
/// reference by derivative order (rad, rad/s, rad/s2, rad/s3).
const INPUT_LIMITS: [f64; 4] = [1e6, 1e6, 1e9, 1e12];
/// rad/s.
const RATE_LIMIT: f64 = 1e4;
/// N.m.
const TORQUE_LIMIT: f64 = 1e6;
const XYZ: [&str; 3] = ["x", "y", "z"];
const ANGLES: [&str; 3] = ["phi", "theta", "psi"];

/// Handles of the variables (arrays in roll, pitch, yaw order).
pub struct Vars {
    attitude: [Vr; 3],
    rates: [Vr; 3],
    torque: [Vr; 3],
    /// `[axis][derivative order]`
    reference: [[Vr; 4]; 3],
    u: [Vr; 3],
    /// `[axis]`: f1_hat, f1_d1_hat, f1_d2_hat, f2_hat, f2_d1_hat, f3_hat, e1, e2, e3
    axis_outputs: [[Vr; 9]; 3],
    mode: Vr,
    torque_source: Vr,
    discretization: Vr,
    j: [Vr; 3],
    t_a: Vr,
    t_d: Vr,
    tau_0: [Vr; 3],
    delay_capacity: Vr,
    /// `[axis]`: k1, k2, k3
    k: [[Vr; 3]; 3],
    hosmdo1: [[Vr; 4]; 3],
    hosmdo2: [[Vr; 3]; 3],
    hosmdo3: [[Vr; 3]; 3],
    u_max: Vr,
    gain_rule: Vr,
    /// `[axis]`: `hosmdo1.L`, `hosmdo2.L`, `hosmdo3.L`
    bounds: [[Vr; 3]; 3],
    /// `[axis]`: the betas the observers use, HOSMDO1 beta0-3, HOSMDO2 beta0-2, HOSMDO3 beta0-2
    betas_used: [[Vr; 10]; 3],
    /// The 21 inputs of a sample in [`Sample`] order: attitude, rates, torque, then per axis
    /// the reference and its three derivatives.
    sample_inputs: [Vr; SAMPLE_INPUTS],
    /// `[axis]`: `hosmdo1.L_max`, `hosmdo2.L_max`, `hosmdo3.L_max` (gain_rule adaptive)
    bound_maxima: [[Vr; 3]; 3],
    /// `adaptive.time_constant`, `adaptive.target`, `adaptive.rate`
    adaptive_law: [Vr; 3],
}

const SAMPLE_INPUTS: usize = 21;

/// Everything that evolves. Serialized as the controller and the virtual sensor's pending
/// commands only: the ring is allocated at `delay_capacity` (up to 1e6 entries, 32 MB) and
/// rebuilt at full size when a state is read back, so a state's size follows what is in use.
#[derive(Debug, Deserialize)]
#[serde(from = "SerializedController<Vec<CommandSample>>")]
pub struct ControllerFmu {
    controller: AttitudeController,
    /// The virtual torque sensor's ring of `delay_capacity` commands (empty with measured
    /// torque); the sensor holds its head and length.
    delay_buffer: Vec<CommandSample>,
    /// The last evaluation of a new sample, so the commit in `do_step` reuses it instead of
    /// computing it again. A cache: not serialized, since the evaluation is pure and
    /// recomputing it gives the same bits.
    pending: Option<Pending>,
}

/// An evaluation and what it was made from: the 21 inputs in [`Sample`] order and the sample
/// time, as bits (NaN-safe, and -0.0 differs from 0.0, as determinism requires).
#[derive(Clone, Copy, Debug)]
struct Pending {
    key: [u64; KEY_LEN],
    evaluation: Evaluation,
}

const KEY_LEN: usize = SAMPLE_INPUTS + 1;

impl Clone for ControllerFmu {
    fn clone(&self) -> Self {
        ControllerFmu {
            controller: self.controller,
            delay_buffer: self.delay_buffer.clone(),
            pending: self.pending,
        }
    }

    /// Reuses the ring's allocation: `fmi2SetFMUstate` into an instance of the same
    /// `delay_capacity` allocates nothing.
    fn clone_from(&mut self, source: &Self) {
        self.controller = source.controller;
        self.delay_buffer.clone_from(&source.delay_buffer);
        self.pending = source.pending;
    }
}

/// The serialized form of [`ControllerFmu`].
#[derive(Serialize, Deserialize)]
#[serde(rename = "ControllerFmu")]
struct SerializedController<C> {
    controller: AttitudeController,
    /// The pending commands, oldest first.
    pending_commands: C,
}

/// The pending commands of the ring, written as a sequence without copying them.
struct PendingCommands<'a>(&'a ControllerFmu);

impl Serialize for PendingCommands<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let sensor = self.0.controller.virtual_sensor();
        let ring = &self.0.delay_buffer;
        // postcard needs the length first. The live state is always consistent (ours, or a
        // restore that passed validate_restored), so this takes every pending command.
        let slot = |i| sensor.pending_slot(i).filter(|&slot| slot < ring.len());
        let n = (0..sensor.pending())
            .take_while(|&i| slot(i).is_some())
            .count();
        let mut seq = s.serialize_seq(Some(n))?;
        for slot in (0..n).filter_map(slot) {
            seq.serialize_element(&ring[slot])?;
        }
        seq.end()
    }
}

impl Serialize for ControllerFmu {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        SerializedController {
            controller: self.controller,
            pending_commands: PendingCommands(self),
        }
        .serialize(s)
    }
}

impl From<SerializedController<Vec<CommandSample>>> for ControllerFmu {
    fn from(r: SerializedController<Vec<CommandSample>>) -> Self {
        let sensor = r.controller.virtual_sensor();
        let len = r.controller.params().delay_buffer_len();
        let fits = len <= range::DELAY_CAPACITY.1
            && r.pending_commands.len() == sensor.pending()
            && (len == 0 || sensor.capacity() == len);
        let delay_buffer = if fits {
            let mut ring = vec![CommandSample::ZERO; len];
            for (i, c) in r.pending_commands.iter().enumerate() {
                match sensor.pending_slot(i).and_then(|slot| ring.get_mut(slot)) {
                    Some(entry) => *entry = *c,
                    None => break,
                }
            }
            ring
        } else {
            // Not a state this code writes; validate_restored says what is wrong with it.
            r.pending_commands
        };
        ControllerFmu {
            controller: r.controller,
            delay_buffer,
            pending: None,
        }
    }
}

impl ControllerFmu {
    fn sample(vars: &Vars, v: &Values) -> Sample {
        let mut reference = [AxisReference::default(); 3];
        for (r, vrs) in reference.iter_mut().zip(&vars.reference) {
            *r = AxisReference {
                angle: v.real(vrs[0]),
                d1: v.real(vrs[1]),
                d2: v.real(vrs[2]),
                d3: v.real(vrs[3]),
            };
        }
        Sample {
            attitude: v.real3(&vars.attitude),
            body_rates: v.real3(&vars.rates),
            torque: v.real3(&vars.torque),
            reference,
        }
    }

    /// The cache key of the current inputs at `time`, read straight from the values.
    fn key(vars: &Vars, v: &Values, time: Time) -> [u64; KEY_LEN] {
        let mut key = [0u64; KEY_LEN];
        for (k, &vr) in key.iter_mut().zip(&vars.sample_inputs) {
            *k = v.real(vr).to_bits();
        }
        key[SAMPLE_INPUTS] = time.seconds().to_bits();
        key
    }

    /// The evaluation of the current inputs at `time`, held in the cache (where the commit
    /// takes it from, by reference): the cached one when inputs and time are bit-identical.
    fn evaluation(
        &mut self,
        vars: &Vars,
        v: &Values,
        time: Time,
    ) -> Result<&Evaluation, ControlError> {
        let key = Self::key(vars, v, time);
        if !matches!(&self.pending, Some(p) if p.key == key) {
            let evaluation = self.controller.evaluate(
                &Self::sample(vars, v),
                time.seconds(),
                &self.delay_buffer,
            )?;
            self.pending = Some(Pending { key, evaluation });
        }
        match &self.pending {
            Some(p) => Ok(&p.evaluation),
            None => unreachable!("the cache was just filled"),
        }
    }
}

fn bounds((min, max): (f64, f64)) -> ParamBounds {
    ParamBounds::Range(min, max)
}

fn write_outputs(vars: &Vars, v: &mut Values, out: &hosmdo_control::ControllerOutputs) {
    v.set_real3(&vars.u, out.u);
    for (vrs, a) in vars.axis_outputs.iter().zip(&out.axes) {
        let vals = a.to_array();
        for (vr, x) in vrs.iter().zip(vals) {
            v.set_real(*vr, x);
        }
    }
}

/// The betas of `axis` in the order of [`Vars::betas_used`].
fn betas(axis: &AxisParams) -> [f64; 10] {
    let (h1, h2, h3) = (axis.hosmdo1, axis.hosmdo2, axis.hosmdo3);
    [
        h1.beta(0),
        h1.beta(1),
        h1.beta(2),
        h1.beta(3),
        h2.beta(0),
        h2.beta(1),
        h2.beta(2),
        h3.beta(0),
        h3.beta(1),
        h3.beta(2),
    ]
}

/// The gain rule and the bounds as the variables hold them.
fn gain_rule_of(vars: &Vars, v: &Values) -> (GainRule, [DerivativeBounds; 3]) {
    let rule = match v.integer(vars.gain_rule) {
        2 => GainRule::Levant,
        3 => GainRule::Scaled,
        4 => GainRule::Adaptive,
        _ => GainRule::Table,
    };
    (rule, vars.bounds.map(|b| derivative_bounds(v.real3(&b))))
}

fn derivative_bounds([hosmdo1, hosmdo2, hosmdo3]: [f64; 3]) -> DerivativeBounds {
    DerivativeBounds {
        hosmdo1,
        hosmdo2,
        hosmdo3,
    }
}

/// `gain_rule = adaptive`'s law and ranges as the variables hold them, on the given betas.
fn adaptation_of(
    vars: &Vars,
    v: &Values,
    given: &ControllerParams,
    bounds: &[DerivativeBounds; 3],
) -> Adaptation {
    let [time_constant, target, rate] = v.real3(&vars.adaptive_law);
    let law = AdaptationLaw {
        time_constant,
        target,
        rate,
    };
    let maxima = vars.bound_maxima.map(|b| derivative_bounds(v.real3(&b)));
    Adaptation::new(law, &given.axes, bounds, &maxima)
}

/// The controller's parameters as the variables hold them, the gain rule applied.
fn controller_params(vars: &Vars, v: &Values) -> Result<ControllerParams, ControlError> {
    let mut params = given_params(vars, v);
    let (rule, bounds) = gain_rule_of(vars, v);
    if rule == GainRule::Adaptive {
        params.adaptation = Some(adaptation_of(vars, v, &params, &bounds));
    }
    for (a, axis) in params.axes.iter_mut().enumerate() {
        *axis = axis.with_gain_rule(rule, &bounds[a], a)?;
    }
    Ok(params)
}

/// The controller's parameters as the variables hold them, the betas as given.
fn given_params(vars: &Vars, v: &Values) -> ControllerParams {
    let axis = |a: usize| {
        let k = v.real3(&vars.k[a]);
        let h1 = vars.hosmdo1[a].map(|vr| v.real(vr));
        let h2 = vars.hosmdo2[a].map(|vr| v.real(vr));
        let h3 = vars.hosmdo3[a].map(|vr| v.real(vr));
        AxisParams {
            feedback: FeedbackGains {
                k1: k[0],
                k2: k[1],
                k3: k[2],
            },
            hosmdo1: HosmdoGains::new(h1[0], [h1[1], h1[2], h1[3]]),
            hosmdo2: HosmdoGains::new(h2[0], [h2[1], h2[2]]),
            hosmdo3: HosmdoGains::new(h3[0], [h3[1], h3[2]]),
        }
    };
    ControllerParams {
        axes: [axis(0), axis(1), axis(2)],
        inertia: v.real3(&vars.j),
        actuator_time_constant: v.real(vars.t_a),
        actuator_delay: v.real(vars.t_d),
        mode: match v.integer(vars.mode) {
            2 => ControlMode::Reduced,
            _ => ControlMode::Proposed,
        },
        torque_source: match v.integer(vars.torque_source) {
            2 => TorqueSource::VirtualSensor,
            _ => TorqueSource::Measured,
        },
        discretization: match v.integer(vars.discretization) {
            2 => Discretization::Taylor,
            3 => Discretization::Euler,
            _ => Discretization::Implicit,
        },
        command_limit: v.real(vars.u_max),
        initial_torque: v.real3(&vars.tau_0),
        delay_capacity: v.integer(vars.delay_capacity).max(1) as usize,
        adaptation: None,
    }
}

impl Fmi2Model for ControllerFmu {
    type Vars = Vars;

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "HosmdoAttitudeController",
            model_identifier: "hosmdo_attitude_controller",
            description: "Quadrotor attitude controller with high-order sliding-mode disturbance \
                          observers and actuator dynamics (FOPTD), sampled at the communication \
                          points",
            version: env!("CARGO_PKG_VERSION"),
            guid: env!("FMU_GUID"),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 50.0,
                step_size: 1e-3,
            },
        }
    }

    fn declare(t: &mut TableBuilder) -> Vars {
        let attitude = std::array::from_fn(|i| {
            t.real_input(
                ANGLES[i],
                "rad",
                0.0,
                INPUT_LIMITS[0],
                &format!("measured Euler angle {}", ANGLES[i]),
            )
        });
        let rates = std::array::from_fn(|i| {
            t.real_input(
                &format!("omega_{}", XYZ[i]),
                "rad/s",
                0.0,
                RATE_LIMIT,
                &format!("measured body rate about {}", XYZ[i]),
            )
        });
        let torque = std::array::from_fn(|i| {
            t.real_input(
                &format!("tau_{}", XYZ[i]),
                "N.m",
                0.0,
                TORQUE_LIMIT,
                &format!(
                    "measured actuator torque about {} (ignored with the virtual sensor)",
                    XYZ[i]
                ),
            )
        });
        // Same names and order as AttitudeReference's outputs, so a master connects by name.
        let mut reference = [[0; 4]; 3];
        let units = ["rad", "rad/s", "rad/s2", "rad/s3"];
        for (k, unit) in units.iter().enumerate() {
            for (a, angle) in ANGLES.iter().enumerate() {
                let name = if k == 0 {
                    format!("{angle}_ref")
                } else {
                    format!("{angle}_ref_d{k}")
                };
                reference[a][k] = t.real_input(
                    &name,
                    unit,
                    0.0,
                    INPUT_LIMITS[k],
                    &format!("desired {angle}, derivative {k}"),
                );
            }
        }
        let u = std::array::from_fn(|i| {
            t.real_output(
                &format!("u_{}", XYZ[i]),
                "N.m",
                Dependencies::AllInputs,
                &format!("torque command about {}", XYZ[i]),
            )
        });
        let outputs = [
            ("f1_hat", "rad/s", "estimate of f1 = Theta_dot - omega"),
            ("f1_d1_hat", "rad/s2", "estimate of f1'"),
            ("f1_d2_hat", "rad/s3", "estimate of f1''"),
            (
                "f2_hat",
                "N.m",
                "estimate of f2 = -omega x (J omega) + d_tau",
            ),
            ("f2_d1_hat", "N.m/s", "estimate of f2'"),
            (
                "f3_hat",
                "N.m",
                "estimate of f3 = u(t - t_d) - u(t) (0 with the reduced law)",
            ),
            ("e1", "rad", "tracking error e1 = x1d - x1"),
            ("e2", "rad/s", "tracking error e2 = x2d - x2"),
            ("e3", "N.m", "tracking error e3 = x3d - x3"),
        ];
        let axis_outputs = std::array::from_fn(|a| {
            std::array::from_fn(|i| {
                let (n, unit, d) = outputs[i];
                t.real_output(
                    &format!("{}.{n}", AXES[a]),
                    unit,
                    Dependencies::AllInputs,
                    &format!("{}: {d}", AXES[a]),
                )
            })
        });
        let mode = t.enum_parameter("mode", &MODE, "control law");
        let torque_source = t.enum_parameter("torque_source", &TORQUE_SOURCE, "source of x3");
        let discretization =
            t.enum_parameter("discretization", &DISCRETIZATION, "observer discretization");
        let d = ControllerParams::default();
        let j = std::array::from_fn(|i| {
            t.real_parameter(
                &format!("J_{}", XYZ[i]),
                "kg.m2",
                d.inertia[i],
                bounds(range::INERTIA),
                &format!(
                    "moment of inertia about {} the controller is designed on",
                    XYZ[i]
                ),
            )
        });
        let t_a = t.real_parameter(
            "T_a",
            "s",
            d.actuator_time_constant,
            bounds(range::TIME_CONSTANT),
            "actuator time constant the controller is designed on",
        );
        let t_d = t.real_parameter(
            "t_d",
            "s",
            d.actuator_delay,
            bounds(range::DELAY),
            "actuator transport delay (used by the virtual sensor)",
        );
        let tau_0 = std::array::from_fn(|i| {
            t.real_parameter(
                &format!("tau_{}_0", XYZ[i]),
                "N.m",
                d.initial_torque[i],
                bounds(range::TORQUE),
                "virtual sensor: initial torque and command history before the start",
            )
        });
        let delay_capacity = t.integer_parameter(
            "delay_capacity",
            d.delay_capacity as i32,
            range::DELAY_CAPACITY.0 as i32,
            range::DELAY_CAPACITY.1 as i32,
            "virtual sensor: commands its delay line holds within the last t_d",
        );
        let p = AxisParams::PAPER;
        let mut k = [[0; 3]; 3];
        let mut hosmdo1 = [[0; 4]; 3];
        let mut hosmdo2 = [[0; 3]; 3];
        let mut hosmdo3 = [[0; 3]; 3];
        for a in 0..3 {
            let ax = AXES[a];
            let fb = [p.feedback.k1, p.feedback.k2, p.feedback.k3];
            for i in 0..3 {
                // k3 > -1/T_a as well, judged by check_parameters with T_a.
                let r = [range::POLE_GAIN, range::POLE_GAIN, range::K3][i];
                k[a][i] = t.real_parameter(
                    &format!("{ax}.k{}", i + 1),
                    "1/s",
                    fb[i],
                    bounds(r),
                    &format!("{ax}: feedback gain k{}", i + 1),
                );
            }
            let b1 = [
                p.hosmdo1.beta0,
                p.hosmdo1.betas[0],
                p.hosmdo1.betas[1],
                p.hosmdo1.betas[2],
            ];
            for (i, b) in b1.iter().enumerate() {
                hosmdo1[a][i] = t.real_parameter(
                    &format!("{ax}.hosmdo1.beta{i}"),
                    "",
                    *b,
                    bounds(range::BETA),
                    &format!("{ax}: HOSMDO1 (f1) gain beta{i}, magnitude"),
                );
            }
            let b2 = [p.hosmdo2.beta0, p.hosmdo2.betas[0], p.hosmdo2.betas[1]];
            for (i, b) in b2.iter().enumerate() {
                hosmdo2[a][i] = t.real_parameter(
                    &format!("{ax}.hosmdo2.beta{i}"),
                    "",
                    *b,
                    bounds(range::BETA),
                    &format!("{ax}: HOSMDO2 (f2) gain beta{i}, magnitude"),
                );
            }
            let b3 = [p.hosmdo3.beta0, p.hosmdo3.betas[0], p.hosmdo3.betas[1]];
            for (i, b) in b3.iter().enumerate() {
                hosmdo3[a][i] = t.real_parameter(
                    &format!("{ax}.hosmdo3.beta{i}"),
                    "",
                    *b,
                    bounds(range::BETA),
                    &format!("{ax}: HOSMDO3 (f3) gain beta{i}, magnitude"),
                );
            }
        }
        let u_max = t.real_parameter(
            "u_max",
            "N.m",
            0.0,
            bounds(range::COMMAND_LIMIT),
            "command saturation per axis; 0 means none",
        );
        let gain_rule = t.enum_parameter("gain_rule", &GAIN_RULE, "how the betas are chosen");
        let bound_meaning = [
            ("HOSMDO1", "|f1'''|, rad/s4"),
            ("HOSMDO2", "|f2''|, N.m/s2"),
            ("HOSMDO3", "|f3''|, N.m/s2"),
        ];
        let bounds = std::array::from_fn(|a| {
            std::array::from_fn(|i| {
                let (observer, bound) = bound_meaning[i];
                t.real_parameter(
                    &format!("{}.hosmdo{}.L", AXES[a], i + 1),
                    "",
                    1.0,
                    bounds(gain_rule::BOUND),
                    &format!(
                        "{}: {observer} bound L on {bound} (gain_rule levant or scaled)",
                        AXES[a]
                    ),
                )
            })
        });
        let betas_used = std::array::from_fn(|a| {
            std::array::from_fn(|k| {
                let (observer, i) = match k {
                    0..=3 => (1, k),
                    4..=6 => (2, k - 4),
                    _ => (3, k - 7),
                };
                t.real_output(
                    &format!("{}.hosmdo{observer}.beta{i}_used", AXES[a]),
                    "",
                    Dependencies::None,
                    &format!(
                        "{}: HOSMDO{observer} gain beta{i} in use, after gain_rule \
                         (adaptive: as adapted up to the last step)",
                        AXES[a]
                    ),
                )
            })
        });
        // Read by the curious: written only when asked for (for the current point, adapted or
        // not).
        t.on_demand(betas_used.as_flattened());
        let bound_maxima = std::array::from_fn(|a| {
            std::array::from_fn(|i| {
                t.real_parameter(
                    &format!("{}.hosmdo{}.L_max", AXES[a], i + 1),
                    "",
                    1.0,
                    self::bounds(gain_rule::BOUND),
                    &format!(
                        "{}: HOSMDO{} ceiling of the bound L (gain_rule adaptive, which starts \
                         at L and adapts between L and L_max; at or below L: L fixed)",
                        AXES[a],
                        i + 1
                    ),
                )
            })
        });
        let law = AdaptationLaw::default();
        let adaptive_law = [
            t.real_parameter(
                "adaptive.time_constant",
                "s",
                law.time_constant,
                self::bounds(adaptation::TIME_CONSTANT),
                "gain_rule adaptive: time constant of the filter on each observer's switching \
                 value",
            ),
            t.real_parameter(
                "adaptive.target",
                "",
                law.target,
                self::bounds(adaptation::TARGET),
                "gain_rule adaptive: the filtered switching value's magnitude each bound \
                 settles at (share of the top gain in use)",
            ),
            t.real_parameter(
                "adaptive.rate",
                "1/s",
                law.rate,
                self::bounds(adaptation::RATE),
                "gain_rule adaptive: log-rate of each bound per unit of deficit (0 freezes \
                 the bounds)",
            ),
        ];
        Vars {
            attitude,
            rates,
            torque,
            reference,
            u,
            axis_outputs,
            mode,
            torque_source,
            discretization,
            j,
            t_a,
            t_d,
            tau_0,
            delay_capacity,
            k,
            hosmdo1,
            hosmdo2,
            hosmdo3,
            u_max,
            gain_rule,
            bounds,
            betas_used,
            sample_inputs: std::array::from_fn(|i| match i {
                0..=2 => attitude[i],
                3..=5 => rates[i - 3],
                6..=8 => torque[i - 6],
                _ => reference[(i - 9) / 4][(i - 9) % 4],
            }),
            bound_maxima,
            adaptive_law,
        }
    }

    fn check_parameters(vars: &Vars, v: &Values) -> Result<(), String> {
        // The given betas are checked whatever the rule, so that a set never depends on the
        // order in which gain_rule and the betas are set.
        given_params(vars, v)
            .validate()
            .and_then(|_| controller_params(vars, v)?.validate())
            .map_err(|e| e.to_string())
    }

    fn instantiate(vars: &Vars, v: &Values, _start: Time) -> Result<Self, String> {
        let params = controller_params(vars, v).map_err(|e| e.to_string())?;
        let controller = AttitudeController::new(params).map_err(|e| e.to_string())?;
        let delay_buffer = vec![CommandSample::ZERO; params.delay_buffer_len()];
        Ok(ControllerFmu {
            controller,
            delay_buffer,
            pending: None,
        })
    }

    fn calculate_outputs(
        &mut self,
        vars: &Vars,
        v: &mut Values,
        point: Point,
    ) -> Result<(), String> {
        // Before the first committed sample (initialization mode included) the current
        // inputs are always the sample: there is nothing else the outputs could describe.
        if point.inputs_set || self.controller.samples_committed() == 0 {
            let e = self
                .evaluation(vars, v, point.time)
                .map_err(|e| e.to_string())?;
            write_outputs(vars, v, e.outputs());
        } else {
            write_outputs(vars, v, self.controller.outputs());
        }
        Ok(())
    }

    fn calculate_on_demand_outputs(
        &mut self,
        vars: &Vars,
        v: &mut Values,
        _point: Point,
    ) -> Result<(), String> {
        for (vrs, axis) in vars.betas_used.iter().zip(Axis::ALL) {
            for (vr, beta) in vrs.iter().zip(betas(&self.controller.observer_gains(axis))) {
                v.set_real(*vr, beta);
            }
        }
        Ok(())
    }

    fn do_step(&mut self, vars: &Vars, v: &mut Values, step: Step) -> Result<(), StepError> {
        // Nothing has changed when any of these fails: evaluate is pure, commit is all or
        // nothing, and a failed advance is undone. Only the explicit schemes' advance does
        // anything (and so can fail): the controller is copied for the undo only for them.
        self.evaluation(vars, v, step.start).map_err(step_error)?;
        let Some(Pending { evaluation, .. }) = &self.pending else {
            unreachable!("evaluation fills the cache")
        };
        let before =
            (self.controller.params().discretization.is_explicit()).then_some(self.controller);
        self.controller
            .commit(evaluation, &mut self.delay_buffer)
            .map_err(step_error)?;
        if let Err(err) = self.controller.advance(step.h()) {
            if let Some(before) = before {
                self.controller = before;
            }
            return Err(step_error(err));
        }
        self.pending = None;
        Ok(())
    }

    fn validate_restored(&self, vars: &Vars, v: &Values, _now: Time) -> Result<(), String> {
        let params = controller_params(vars, v).map_err(|e| e.to_string())?;
        self.controller
            .check_state(&params, &self.delay_buffer)
            .map_err(|e| e.to_string())
    }
}

/// How a failed step is reported. The state is unchanged in every case; an overflow depends on
/// the inputs and the step (Discard: the master may retry), a full delay line on the step
/// sizes (Refused: the instance stays usable); anything else is the layer and the model
/// disagreeing about the instance (Error).
fn step_error(e: ControlError) -> StepError {
    match e {
        ControlError::NonFiniteResult { .. } => StepError::Discard(e.to_string()),
        ControlError::DelayLineFull => StepError::Refused(e.to_string()),
        _ => StepError::Error(e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::variables::VarType;
    use fmi2_export::VariableTable;

    fn setup() -> (Vars, VariableTable, Values) {
        let mut b = TableBuilder::new();
        let vars = ControllerFmu::declare(&mut b);
        let table = b.finish();
        let values = Values::new(table.start_values());
        (vars, table, values)
    }

    fn ms_step(k: i64) -> Step {
        Step {
            start: Time(k * 1_000_000),
            end: Time((k + 1) * 1_000_000),
        }
    }

    /// Plausible measurements and reference for step k.
    fn set_sane_inputs(vars: &Vars, v: &mut Values, k: i64) {
        let t = k as f64 * 1e-3;
        for a in 0..3 {
            v.set_real(vars.attitude[a], 0.1 * (t + a as f64).sin());
            v.set_real(vars.rates[a], 0.2 * (t - a as f64).cos());
            v.set_real(vars.torque[a], 0.01 * a as f64);
            v.set_real(vars.reference[a][0], 0.3);
            v.set_real(vars.reference[a][1], 0.1);
        }
    }

    #[test]
    fn every_value_a_set_accepts_leaves_every_later_call_working() {
        let (vars, table, start) = setup();
        let hostile = [1e10, 1e300, -1e300, 1e-300, -1e-300, 0.0, -5.0];
        let mut tried = 0;
        for (vr, var) in table.variables.iter().enumerate() {
            let VarType::Real {
                min: Some(min),
                max: Some(max),
                ..
            } = var.ty
            else {
                continue;
            };
            for value in hostile.into_iter().chain([min, max]) {
                let mut v = start.clone();
                v.set_real(vr, value);
                let set_ok = table.check_value(var, value).is_ok()
                    && ControllerFmu::check_parameters(&vars, &v).is_ok();
                assert_eq!(
                    set_ok,
                    (min..=max).contains(&value) && !(var.name.ends_with(".k3") && value <= -10.0),
                    "{} = {value}",
                    var.name
                );
                if !set_ok {
                    continue;
                }
                for (discretization, source) in [(1.0, 1.0), (2.0, 2.0), (3.0, 1.0)] {
                    tried += 1;
                    let mut v = v.clone();
                    v.set_real(vars.discretization, discretization);
                    v.set_real(vars.torque_source, source);
                    let what = format!("{} = {value}, discretization {discretization}", var.name);
                    let mut c = ControllerFmu::instantiate(&vars, &v, Time::ZERO).expect(&what);
                    for k in 0..3 {
                        set_sane_inputs(&vars, &mut v, k);
                        let point = Point {
                            time: ms_step(k).start,
                            inputs_set: true,
                        };
                        c.calculate_outputs(&vars, &mut v, point).expect(&what);
                        assert!(v.real(vars.u[0]).is_finite(), "{what}");
                        c.do_step(&vars, &mut v, ms_step(k)).expect(&what);
                    }
                }
            }
        }
        assert!(tried > 300, "{tried}");
    }

    /// All 30 outputs, as bits.
    fn outputs(vars: &Vars, v: &Values) -> std::vec::Vec<u64> {
        let mut out: std::vec::Vec<u64> = vars.u.iter().map(|&vr| v.real(vr).to_bits()).collect();
        for axis in &vars.axis_outputs {
            out.extend(axis.iter().map(|&vr| v.real(vr).to_bits()));
        }
        out
    }

    fn read(c: &mut ControllerFmu, vars: &Vars, v: &mut Values, time: Time, inputs_set: bool) {
        c.calculate_outputs(vars, v, Point { time, inputs_set })
            .unwrap();
    }

    #[test]
    fn setting_unchanged_inputs_every_step_or_once_gives_the_same_trajectory() {
        for discretization in [1.0, 2.0, 3.0] {
            let (vars, _, mut start) = setup();
            start.set_real(vars.discretization, discretization);
            set_sane_inputs(&vars, &mut start, 7);
            let mut every = ControllerFmu::instantiate(&vars, &start, Time::ZERO).unwrap();
            let mut once = every.clone();
            let (mut v_every, mut v_once) = (start.clone(), start.clone());
            read(&mut once, &vars, &mut v_once, Time::ZERO, true);
            for k in 0..100 {
                // One master sets the same values again before every step, the other never.
                set_sane_inputs(&vars, &mut v_every, 7);
                read(&mut every, &vars, &mut v_every, ms_step(k).start, true);
                every.do_step(&vars, &mut v_every, ms_step(k)).unwrap();
                once.do_step(&vars, &mut v_once, ms_step(k)).unwrap();
                // Both read after the step, with no input set since.
                read(&mut every, &vars, &mut v_every, ms_step(k).end, false);
                read(&mut once, &vars, &mut v_once, ms_step(k).end, false);
                let (a, b) = (outputs(&vars, &v_every), outputs(&vars, &v_once));
                assert_eq!(a, b, "discretization {discretization}, step {k}");
            }
            // The observers really evolve under the constant inputs.
            let f1 = v_once.real(vars.axis_outputs[0][0]);
            assert!(f1 != 0.0 && f1.is_finite(), "{f1}");
        }
    }

    #[test]
    fn a_read_between_a_set_and_the_step_shows_the_new_inputs_evaluation() {
        let (vars, _, mut v) = setup();
        let mut c = ControllerFmu::instantiate(&vars, &v, Time::ZERO).unwrap();
        for k in 0..10 {
            set_sane_inputs(&vars, &mut v, k);
            read(&mut c, &vars, &mut v, ms_step(k).start, true);
            c.do_step(&vars, &mut v, ms_step(k)).unwrap();
        }
        read(&mut c, &vars, &mut v, ms_step(9).end, false);
        let committed = outputs(&vars, &v);
        // A new measurement at t_10: a read shows its evaluation, not the committed outputs...
        v.set_real(vars.attitude[1], 0.25);
        read(&mut c, &vars, &mut v, ms_step(10).start, true);
        let shown = outputs(&vars, &v);
        assert_ne!(shown, committed);
        // ...reading again changes nothing, and the step commits exactly what was shown.
        read(&mut c, &vars, &mut v, ms_step(10).start, true);
        assert_eq!(outputs(&vars, &v), shown);
        c.do_step(&vars, &mut v, ms_step(10)).unwrap();
        read(&mut c, &vars, &mut v, ms_step(10).end, false);
        assert_eq!(outputs(&vars, &v), shown);
    }

    /// A controller with the virtual sensor at delay_capacity = 1e6 after 100 steps of 1 ms.
    fn virtual_sensor_run() -> (Vars, Values, ControllerFmu) {
        let (vars, _, mut v) = setup();
        v.set_real(vars.torque_source, 2.0);
        v.set_real(vars.delay_capacity, 1e6);
        let mut c = ControllerFmu::instantiate(&vars, &v, Time::ZERO).unwrap();
        for k in 0..100 {
            set_sane_inputs(&vars, &mut v, k);
            c.do_step(&vars, &mut v, ms_step(k)).unwrap();
        }
        (vars, v, c)
    }

    #[test]
    fn a_serialized_state_holds_the_pending_commands_not_the_ring() {
        let (vars, mut v, mut c) = virtual_sensor_run();
        assert_eq!(c.delay_buffer.len(), 1_000_000);
        let pending = c.controller.virtual_sensor().pending();
        assert_eq!(
            pending, 40,
            "t_d = 40 ms at 1 ms: 40 commands not acting yet"
        );
        let bytes = postcard::to_allocvec(&c).unwrap();
        // 40 commands of 4 doubles and the controller; the whole ring was 32 MB.
        // What the derived Serialize wrote: the controller and the whole ring.
        let whole_ring = postcard::to_allocvec(&(&c.controller, &c.delay_buffer))
            .unwrap()
            .len();
        println!(
            "serialized controller: {} bytes (whole ring: {whole_ring} bytes)",
            bytes.len()
        );
        assert!(whole_ring > 32_000_000);
        assert!(bytes.len() < 40 * 32 + 3000, "{} bytes", bytes.len());
        let mut back: ControllerFmu = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(
            back.delay_buffer.len(),
            1_000_000,
            "rebuilt at full capacity"
        );
        assert_eq!(back.validate_restored(&vars, &v, Time::ZERO), Ok(()));
        let mut w = v.clone();
        for k in 100..200 {
            set_sane_inputs(&vars, &mut v, k);
            set_sane_inputs(&vars, &mut w, k);
            c.do_step(&vars, &mut v, ms_step(k)).unwrap();
            back.do_step(&vars, &mut w, ms_step(k)).unwrap();
            read(&mut c, &vars, &mut v, ms_step(k).end, false);
            read(&mut back, &vars, &mut w, ms_step(k).end, false);
            assert_eq!(outputs(&vars, &v), outputs(&vars, &w), "step {k}");
        }
        assert_eq!(
            postcard::to_allocvec(&c).unwrap(),
            postcard::to_allocvec(&back).unwrap()
        );
    }

    #[test]
    fn a_restored_state_must_fit_the_parameters() {
        let (vars, v, c) = virtual_sensor_run();
        assert_eq!(c.validate_restored(&vars, &v, Time::ZERO), Ok(()));
        let mut short = c.clone();
        short.delay_buffer.truncate(10);
        let e = short.validate_restored(&vars, &v, Time::ZERO).unwrap_err();
        assert!(e.contains("ring indices"), "{e}");
        let mut other = v.clone();
        other.set_real(vars.j[0], 0.2);
        let e = c.validate_restored(&vars, &other, Time::ZERO).unwrap_err();
        assert!(e.contains("other parameters"), "{e}");
        // Bytes whose pending commands do not match the sensor's count: kept as they came,
        // and refused by name.
        let bytes = postcard::to_allocvec(&SerializedController {
            controller: c.controller,
            pending_commands: std::vec![CommandSample::ZERO; 3],
        })
        .unwrap();
        let back: ControllerFmu = postcard::from_bytes(&bytes).unwrap();
        let e = back.validate_restored(&vars, &v, Time::ZERO).unwrap_err();
        assert!(e.contains("ring indices"), "{e}");
    }

    #[test]
    fn overflow_from_huge_inputs_is_a_discard_naming_the_output() {
        let (vars, _, mut v) = setup();
        let mut c = ControllerFmu::instantiate(&vars, &v, Time::ZERO).unwrap();
        set_sane_inputs(&vars, &mut v, 0);
        c.do_step(&vars, &mut v, ms_step(0)).unwrap();
        v.set_real(vars.reference[0][0], 1e308);
        let e = c
            .calculate_outputs(
                &vars,
                &mut v,
                Point {
                    time: ms_step(1).start,
                    inputs_set: true,
                },
            )
            .unwrap_err();
        assert!(
            e.starts_with("`u_x` overflowed to a non-finite value"),
            "{e}"
        );
        let Err(StepError::Discard(msg)) = c.do_step(&vars, &mut v, ms_step(1)) else {
            panic!("not a discard")
        };
        assert_eq!(msg, e);
        // Nothing changed: with a sane reference the step goes on.
        v.set_real(vars.reference[0][0], 0.3);
        c.do_step(&vars, &mut v, ms_step(1)).unwrap();
    }

    /// `do_step` copies the controller for the undo of a failed advance only for the explicit
    /// schemes: with `implicit` the core's advance must change nothing (and so cannot fail).
    #[test]
    fn advance_does_nothing_with_the_implicit_scheme() {
        let (vars, _, mut v) = setup();
        let mut c = ControllerFmu::instantiate(&vars, &v, Time::ZERO).unwrap();
        for k in 0..20 {
            set_sane_inputs(&vars, &mut v, k);
            c.do_step(&vars, &mut v, ms_step(k)).unwrap();
            let before = c.controller;
            c.controller.advance(1e-3).unwrap();
            assert_eq!(c.controller, before, "step {k}");
        }
    }

    #[test]
    fn the_betas_in_use_are_the_rules() {
        let (vars, _, mut v) = setup();
        let used = |c: &mut ControllerFmu, v: &mut Values| {
            let point = Point {
                time: Time::ZERO,
                inputs_set: true,
            };
            c.calculate_on_demand_outputs(&vars, v, point).unwrap();
            vars.betas_used.map(|axis| axis.map(|vr| v.real(vr)))
        };
        let mut c = ControllerFmu::instantiate(&vars, &v, Time::ZERO).unwrap();
        assert_eq!(used(&mut c, &mut v), [betas(&AxisParams::PAPER); 3]);
        // Levant: beta_i = lambda_i L^((i+1)/(n+1)), each observer and axis its own L.
        v.set_real(vars.gain_rule, 2.0);
        let l = [[2.0, 0.1, 50.0], [1.0, 3.0, 0.5], [8.0, 1e-3, 1e3]];
        for (vrs, ls) in vars.bounds.iter().zip(l) {
            for (vr, x) in vrs.iter().zip(ls) {
                v.set_real(*vr, x);
            }
        }
        let mut c = ControllerFmu::instantiate(&vars, &v, Time::ZERO).unwrap();
        let lambda = [3.0, 4.16, 3.06, 1.1, 2.0, 2.12, 1.1, 2.0, 2.12, 1.1];
        for (a, axis) in used(&mut c, &mut v).iter().enumerate() {
            for (k, beta) in axis.iter().enumerate() {
                let (bound, i, n) = match k {
                    0..=3 => (l[a][0], k, 3),
                    4..=6 => (l[a][1], k - 4, 2),
                    _ => (l[a][2], k - 7, 2),
                };
                let expect = lambda[k] * bound.powf((i + 1) as f64 / (n + 1) as f64);
                assert!((beta / expect - 1.0).abs() < 1e-14, "axis {a} beta {k}");
            }
        }
        // A bound that leaves the betas' range is refused by name.
        v.set_real(vars.gain_rule, 3.0);
        v.set_real(vars.bounds[1][2], 1e-6);
        let e = ControllerFmu::check_parameters(&vars, &v).unwrap_err();
        assert!(e.contains("pitch.hosmdo3.L"), "{e}");
    }

    #[test]
    fn model_description_is_current() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        fmi2_export::check_committed_model_description::<ControllerFmu>(&root).unwrap();
    }
}
