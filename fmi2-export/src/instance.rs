//! One FMU instance in safe Rust: the calling-sequence state machine, value checks, time
//! keeping and the model behind them. The C entry points (`ffi`) only check pointers, catch
//! panics and translate; every rule of the standard lives here, where unit tests reach it.

use serde::{Deserialize, Serialize};

use crate::logging::{Logger, Status, CAT_DISCARD, CAT_EVENTS};
use crate::model::{Fmi2Model, Point, StepError, Values};
use crate::model_description;
use crate::time::{communication_point_tolerance, Step, Time};
use crate::variables::{Access, Causality, TableBuilder, VariableTable};

/// The states of the FMI 2.0 co-simulation calling sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FsmState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

/// Sets of states in which a function may be called.
pub mod allowed {
    use super::FsmState::{self, *};
    pub type Mask = &'static [FsmState];
    pub const ANY: Mask = &[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    pub const SETUP: Mask = &[Instantiated];
    pub const EXIT_INIT: Mask = &[InitializationMode];
    pub const TERMINATE: Mask = &[StepComplete, StepFailed];
    pub const GET: Mask = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    pub const SET: Mask = &[Instantiated, InitializationMode, StepComplete];
    pub const DO_STEP: Mask = &[StepComplete];
    pub const STATUS: Mask = &[StepComplete, StepFailed, Terminated];
    pub const INPUT_DERIVATIVES: Mask = &[Instantiated, InitializationMode, StepComplete];
    pub const OUTPUT_DERIVATIVES: Mask = &[StepComplete, StepFailed, Terminated, Error];
    pub const DIRECTIONAL: Mask = &[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    /// CancelStep is allowed only while a step is pending, which never happens here.
    pub const NONE: Mask = &[];

    pub fn contains(mask: Mask, s: FsmState) -> bool {
        mask.contains(&s)
    }
}

/// A refused or failed call: the status to return and the message that explains it.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub status: Status,
    pub message: String,
}

impl Failure {
    pub fn error(message: impl Into<String>) -> Self {
        Failure {
            status: Status::Error,
            message: message.into(),
        }
    }
}

pub type CallResult = Result<Status, Failure>;

/// Everything of an instance that `fmi2GetFMUstate` captures and `fmi2SetFMUstate` restores.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(bound = "M: Fmi2Model")]
pub struct InstanceState<M: Fmi2Model> {
    pub fsm: FsmState,
    pub time: Time,
    pub start_time: Time,
    pub stop_time: Option<Time>,
    pub values: Values,
    pub model: Option<M>,
    /// An input was set since the last step (or since initialization): a new sample.
    pub inputs_set: bool,
    /// The outputs in `values` are not those of the current point and must be recalculated.
    pub outputs_stale: bool,
    pub last_successful_time: Time,
    pub terminated: bool,
}

/// Identifies a live instance behind an `fmi2Component` (and not a freed or foreign pointer).
pub const INSTANCE_MAGIC: u64 = 0x464d_4932_494e_5354; // "FMI2INST"

/// `base` mixed with the model identifier. Every FMU built on this layer shares the layer's
/// code, so a tag common to all of them would let an object of another such FMU loaded in the
/// same process (a master of the coupled system loads three) pass the check and be read with
/// the wrong layout. Never 0, the value a freed object is marked with.
pub fn model_magic<M: Fmi2Model>(base: u64) -> u64 {
    let mut h = base;
    for b in M::info().model_identifier.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h | 1
}

#[repr(C)]
pub struct Instance<M: Fmi2Model> {
    /// First field, so a pointer can be checked before anything else is read.
    pub magic: u64,
    pub logger: Logger,
    pub table: VariableTable,
    pub vars: M::Vars,
    pub guid: String,
    pub state: InstanceState<M>,
}

impl<M: Fmi2Model> Instance<M> {
    /// The model's table and GUID, as the model description writes them.
    pub fn interface() -> (VariableTable, M::Vars, String) {
        let mut b = TableBuilder::new();
        let vars = M::declare(&mut b);
        let table = b.finish();
        let guid = model_description::guid(&M::info(), &table)
            .unwrap_or_else(|e| format!("invalid model description: {e}"));
        (table, vars, guid)
    }

    pub fn new(logger: Logger) -> Self {
        let (table, vars, guid) = Self::interface();
        let state = Self::initial_state(&table);
        Instance {
            magic: model_magic::<M>(INSTANCE_MAGIC),
            logger,
            table,
            vars,
            guid,
            state,
        }
    }

    /// The state right after `fmi2Instantiate` (and `fmi2Reset`): start values, no model yet.
    fn initial_state(table: &VariableTable) -> InstanceState<M> {
        InstanceState {
            fsm: FsmState::Instantiated,
            time: Time::ZERO,
            start_time: Time::ZERO,
            stop_time: None,
            values: Values::new(table.start_values()),
            model: None,
            inputs_set: false,
            outputs_stale: true,
            last_successful_time: Time::ZERO,
            terminated: false,
        }
    }

    /// Refuses a call in a state the standard does not allow it in.
    pub fn check_state(&self, function: &str, mask: allowed::Mask) -> Result<(), Failure> {
        if allowed::contains(mask, self.state.fsm) {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "{function}: illegal call sequence: not allowed in state {:?}",
                self.state.fsm
            )))
        }
    }

    /// Moves to the Error state: the instance is unusable until Reset or SetFMUstate.
    pub fn fail(&mut self, message: String) -> Failure {
        self.state.fsm = FsmState::Error;
        Failure::error(message)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        self.check_state("fmi2SetupExperiment", allowed::SETUP)?;
        let t0 = Time::from_seconds(start).ok_or_else(|| {
            Failure::error(format!(
                "fmi2SetupExperiment: startTime = {start} is not a usable time"
            ))
        })?;
        let stop = match stop {
            None => None,
            Some(s) => {
                let ts = Time::from_seconds(s).ok_or_else(|| {
                    Failure::error(format!(
                        "fmi2SetupExperiment: stopTime = {s} is not a usable time"
                    ))
                })?;
                if ts < t0 {
                    return Err(Failure::error(format!(
                        "fmi2SetupExperiment: stopTime = {s} is before startTime = {start}"
                    )));
                }
                Some(ts)
            }
        };
        self.state.start_time = t0;
        self.state.time = t0;
        self.state.last_successful_time = t0;
        self.state.stop_time = stop;
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.check_state("fmi2EnterInitializationMode", allowed::SETUP)?;
        self.state.fsm = FsmState::InitializationMode;
        self.state.model = None;
        self.state.outputs_stale = true;
        Ok(Status::Ok)
    }

    /// Builds the model from the current parameters if it is not built yet.
    fn ensure_model(&mut self, function: &str) -> Result<(), Failure> {
        if self.state.model.is_none() {
            let m = M::instantiate(&self.vars, &self.state.values, self.state.start_time)
                .map_err(|e| Failure::error(format!("{function}: {e}")))?;
            self.state.model = Some(m);
            self.state.outputs_stale = true;
        }
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.check_state("fmi2ExitInitializationMode", allowed::EXIT_INIT)?;
        self.ensure_model("fmi2ExitInitializationMode")?;
        self.state.fsm = FsmState::StepComplete;
        // The values present at the start are the first sample, however they were set.
        self.state.inputs_set = true;
        self.state.outputs_stale = true;
        self.logger.log(
            Status::Ok,
            CAT_EVENTS,
            &format!("initialized at t = {}", self.state.time.seconds()),
        );
        Ok(Status::Ok)
    }

    pub fn terminate(&mut self) -> CallResult {
        self.check_state("fmi2Terminate", allowed::TERMINATE)?;
        self.state.fsm = FsmState::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> CallResult {
        self.check_state("fmi2Reset", allowed::ANY)?;
        self.state = Self::initial_state(&self.table);
        self.logger
            .log(Status::Ok, CAT_EVENTS, "reset to the start values");
        Ok(Status::Ok)
    }

    /// Recalculates the outputs if they are stale (and the model exists).
    fn refresh_outputs(&mut self, function: &str) -> Result<(), Failure> {
        if self.state.fsm == FsmState::InitializationMode {
            self.ensure_model(function)?;
        }
        if self.state.outputs_stale {
            if let Some(m) = self.state.model.as_mut() {
                let point = Point {
                    time: self.state.time,
                    inputs_set: self.state.inputs_set,
                };
                if let Err(e) = m.calculate_outputs(&self.vars, &mut self.state.values, point) {
                    return Err(self.fail(format!("{function}: {e}")));
                }
                self.state.outputs_stale = false;
            }
        }
        Ok(())
    }

    /// Checks the value references of a get or set; returns their indices.
    fn check_vrs(&self, function: &str, vrs: &[u32], access: Access) -> Result<(), Failure> {
        for &vr in vrs {
            match self.table.get(vr) {
                None => {
                    return Err(Failure::error(format!(
                    "{function}: unknown value reference {vr} (this FMU has {} variables, 0 .. {})",
                    self.table.len(),
                    self.table.len().saturating_sub(1)
                )))
                }
                Some(v) if v.ty.access() != access => {
                    return Err(Failure::error(format!(
                        "{function}: value reference {vr} is {} ({}), not a {} variable",
                        v.name,
                        v.ty.access().as_str(),
                        access.as_str()
                    )))
                }
                Some(_) => {}
            }
        }
        Ok(())
    }

    /// Reads values of one type into `out` (as f64; the caller converts).
    pub fn get(
        &mut self,
        function: &str,
        access: Access,
        vrs: &[u32],
        mut out: impl FnMut(usize, f64),
    ) -> CallResult {
        self.check_state(function, allowed::GET)?;
        self.check_vrs(function, vrs, access)?;
        self.refresh_outputs(function)?;
        for (i, &vr) in vrs.iter().enumerate() {
            out(i, self.state.values.0[vr as usize]);
        }
        Ok(Status::Ok)
    }

    /// Sets values of one type, all or none: every value is checked before any is written.
    pub fn set(&mut self, function: &str, access: Access, vrs: &[u32], vals: &[f64]) -> CallResult {
        self.check_state(function, allowed::SET)?;
        self.check_vrs(function, vrs, access)?;
        let after_init = self.state.fsm == FsmState::StepComplete;
        for (&vr, &x) in vrs.iter().zip(vals) {
            let v = &self.table.variables[vr as usize];
            let ok = if after_init {
                v.settable_after_init()
            } else {
                v.settable_before_init()
            };
            if !ok {
                let why = match (v.causality, after_init) {
                    (Causality::Parameter, true) => format!(
                        "{} is a {} parameter and cannot be set after initialization",
                        v.name,
                        v.variability.as_str()
                    ),
                    (c, _) => format!("{} is {} and cannot be set", v.name, causality_phrase(c)),
                };
                return Err(Failure::error(format!(
                    "{function}: value reference {vr}: {why}"
                )));
            }
            self.table
                .check_value(v, x)
                .map_err(|e| Failure::error(format!("{function}: {e}")))?;
        }
        // Parameters may constrain each other (k3 > -1/T_a): the model judges the values as
        // they would stand after this call, before any is written.
        if vrs
            .iter()
            .any(|&vr| self.table.variables[vr as usize].causality == Causality::Parameter)
        {
            let mut tentative = self.state.values.clone();
            for (&vr, &x) in vrs.iter().zip(vals) {
                tentative.0[vr as usize] = x;
            }
            M::check_parameters(&self.vars, &tentative).map_err(|e| {
                let set: Vec<String> = vrs
                    .iter()
                    .zip(vals)
                    .map(|(&vr, x)| format!("{} = {x}", self.table.variables[vr as usize].name))
                    .collect();
                Failure::error(format!(
                    "{function}: {e} (refused: this call sets {})",
                    set.join(", ")
                ))
            })?;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            let v = &self.table.variables[vr as usize];
            self.state.values.0[vr as usize] = x;
            match v.causality {
                Causality::Input => self.state.inputs_set = true,
                // A parameter changed before the end of initialization: rebuild the model.
                _ if !after_init => self.state.model = None,
                _ => {}
            }
        }
        if !vrs.is_empty() {
            self.state.outputs_stale = true;
        }
        Ok(Status::Ok)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        self.check_state("fmi2DoStep", allowed::DO_STEP)?;
        if !t.is_finite() {
            return Err(Failure::error(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} is not finite"
            )));
        }
        if !h.is_finite() || h <= 0.0 {
            return Err(Failure::error(format!(
                "fmi2DoStep: communicationStepSize = {h} must be finite and > 0"
            )));
        }
        let now = self.state.time.seconds();
        if (t - now).abs() > communication_point_tolerance(now) {
            return Err(Failure::error(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} does not continue the last \
                 communication point {now} (the FMU's time)"
            )));
        }
        let end = Time::from_seconds(now + h)
            .filter(|e| *e > self.state.time)
            .ok_or_else(|| {
                Failure::error(format!(
                    "fmi2DoStep: communicationStepSize = {h} is below the time resolution (1 ns) \
                     or too large"
                ))
            })?;
        // Resynchronise with the master's own sum t + h where it differs only by rounding, so a
        // master that steps by 1/3 s does not drift away from us one rounding at a time.
        let end = match Time::from_seconds(t + h) {
            Some(e) if e > self.state.time && (e.0 - end.0).abs() <= 1 => e,
            _ => end,
        };
        if let Some(stop) = self.state.stop_time {
            let tol = communication_point_tolerance(stop.seconds());
            if end.seconds() > stop.seconds() + tol {
                return Err(Failure::error(format!(
                    "fmi2DoStep: the step from t = {t} by h = {h} ends past the stop time {} \
                     given to fmi2SetupExperiment",
                    stop.seconds()
                )));
            }
        }
        let step = Step {
            start: self.state.time,
            end,
        };
        let model = match self.state.model.as_mut() {
            Some(m) => m,
            None => return Err(self.fail("fmi2DoStep: the model was not initialized".into())),
        };
        match model.do_step(&self.vars, &mut self.state.values, step) {
            Ok(()) => {
                self.state.time = end;
                self.state.last_successful_time = end;
                self.state.inputs_set = false;
                self.state.outputs_stale = true;
                self.state.terminated = model.wants_to_terminate();
                Ok(Status::Ok)
            }
            Err(StepError::Discard(msg)) => {
                self.state.fsm = FsmState::StepFailed;
                self.state.outputs_stale = true;
                let message = format!(
                    "fmi2DoStep: the step from t = {} to {} was not taken: {msg}",
                    step.start.seconds(),
                    step.end.seconds()
                );
                self.logger.log(Status::Discard, CAT_DISCARD, &message);
                Ok(Status::Discard)
            }
            Err(StepError::Refused(msg)) => Err(Failure::error(format!(
                "fmi2DoStep: the step from t = {} by h = {h} is refused: {msg}",
                step.start.seconds()
            ))),
            Err(StepError::Error(msg)) => Err(self.fail(format!(
                "fmi2DoStep: at t = {}: {msg}",
                step.start.seconds()
            ))),
        }
    }

    /// The captured state, for `fmi2GetFMUstate`.
    pub fn snapshot(&self) -> &InstanceState<M> {
        &self.state
    }

    pub fn restore(&mut self, s: &InstanceState<M>) -> CallResult {
        if s.values.len() != self.table.len() {
            return Err(Failure::error(
                "fmi2SetFMUstate: the state does not belong to this FMU (wrong number of variables)",
            ));
        }
        self.state.clone_from(s);
        Ok(Status::Ok)
    }
}

fn causality_phrase(c: Causality) -> &'static str {
    match c {
        Causality::Output => "an output",
        Causality::Local => "a local variable",
        Causality::CalculatedParameter => "a calculated parameter",
        Causality::Input => "an input",
        Causality::Parameter => "a parameter",
    }
}
