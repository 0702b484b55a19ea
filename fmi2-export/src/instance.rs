//! One FMU instance in safe Rust: value checks, time keeping, FMU-state validation and the
//! model behind them. The C entry points (`ffi`) resolve handles, check the calling-sequence
//! state first (one mask per entry point), then the pointers, catch panics and translate.

use std::any::{Any, TypeId};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use crate::logging::{Logger, Status, CAT_DISCARD, CAT_EVENTS};
use crate::model::{Fmi2Model, Point, StepError, Values};
use crate::time::{communication_point_tolerance, Step, Time, TICKS_PER_SECOND};
use crate::variables::{Access, Causality, Role, TableBuilder, VariableTable};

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
#[derive(Debug, Serialize, Deserialize)]
#[serde(bound = "M: Fmi2Model")]
pub struct InstanceState<M: Fmi2Model> {
    pub fsm: FsmState,
    pub time: Time,
    pub start_time: Time,
    pub stop_time: Option<Time>,
    /// The part of the requested step sizes below one tick not yet applied, in ticks
    /// (|r| <= 1/2): a master stepping by 1/300 s lands within half a tick of k/300 s forever.
    pub tick_remainder: f64,
    pub values: Values,
    pub model: Option<M>,
    /// An input was set since the last step (or since initialization).
    pub inputs_set: bool,
    /// The outputs in `values` are not those of the current point and must be recalculated.
    pub outputs_stale: bool,
    /// The on-demand outputs in `values` are those of the current point: cleared whenever the
    /// other outputs are recalculated. Not serialized: a state read back recomputes them
    /// when they are asked for, which gives the same bits.
    #[serde(skip)]
    pub on_demand_fresh: bool,
    pub last_successful_time: Time,
    pub terminated: bool,
}

impl<M: Fmi2Model> Clone for InstanceState<M> {
    fn clone(&self) -> Self {
        InstanceState {
            fsm: self.fsm,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tick_remainder: self.tick_remainder,
            values: self.values.clone(),
            model: self.model.clone(),
            inputs_set: self.inputs_set,
            outputs_stale: self.outputs_stale,
            on_demand_fresh: self.on_demand_fresh,
            last_successful_time: self.last_successful_time,
            terminated: self.terminated,
        }
    }

    /// Reuses the buffers already held (the values, and the model's own through its
    /// `clone_from`), so restoring a state into an instance of the same FMU allocates nothing.
    fn clone_from(&mut self, source: &Self) {
        self.fsm = source.fsm;
        self.time = source.time;
        self.start_time = source.start_time;
        self.stop_time = source.stop_time;
        self.tick_remainder = source.tick_remainder;
        self.values.clone_from(&source.values);
        self.model.clone_from(&source.model);
        self.inputs_set = source.inputs_set;
        self.outputs_stale = source.outputs_stale;
        self.on_demand_fresh = source.on_demand_fresh;
        self.last_successful_time = source.last_successful_time;
        self.terminated = source.terminated;
    }
}

/// Identifies this model's instances in the handle registry.
pub const INSTANCE_MAGIC: u64 = 0x464d_4932_494e_5354; // "FMI2INST"

/// `base` mixed with the model identifier. Every FMU built on this layer shares the layer's
/// code, so a tag common to all of them would let an object of another such FMU loaded in the
/// same process (a master of the coupled system loads three) be taken for one of ours.
pub fn model_magic<M: Fmi2Model>(base: u64) -> u64 {
    let mut h = base;
    for b in M::info().model_identifier.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h | 1
}

/// The model's variable table, its handles and its GUID.
pub struct Interface<M: Fmi2Model> {
    pub table: VariableTable,
    pub vars: M::Vars,
    /// [`crate::ModelInfo::guid`], fixed when the binary was built; each FMU crate's
    /// `model_description` test checks it against the committed description.
    pub guid: &'static str,
}

impl<M: Fmi2Model> Interface<M> {
    pub fn new() -> Self {
        let mut b = TableBuilder::new();
        let vars = M::declare(&mut b);
        let table = b.finish();
        Interface {
            table,
            vars,
            guid: M::info().guid,
        }
    }
}

impl<M: Fmi2Model> Interface<M> {
    /// The interface of `M`, built once per process and shared by all its instances: declaring
    /// the table is most of the cost of a first instantiation, and a Monte Carlo study makes
    /// tens of thousands of instances. (Rust has no generic statics, hence one small map keyed
    /// by type, locked only here.)
    pub fn shared() -> &'static Interface<M> {
        type Shared = &'static (dyn Any + Send + Sync);
        static MADE: Mutex<Vec<(TypeId, Shared)>> = Mutex::new(Vec::new());
        let mut made = MADE.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        let id = TypeId::of::<M>();
        if let Some(i) = made
            .iter()
            .find(|(t, _)| *t == id)
            .and_then(|(_, i)| i.downcast_ref::<Interface<M>>())
        {
            return i;
        }
        let i: &'static Interface<M> = Box::leak(Box::new(Interface::new()));
        made.push((id, i));
        i
    }
}

impl<M: Fmi2Model> Default for Interface<M> {
    fn default() -> Self {
        Self::new()
    }
}

pub struct Instance<M: Fmi2Model> {
    pub logger: Logger,
    pub table: &'static VariableTable,
    pub vars: &'static M::Vars,
    pub guid: &'static str,
    pub state: InstanceState<M>,
    /// Where a set's values are judged together before any is written (kept, so a set
    /// allocates nothing).
    tentative: Values,
    /// Handles of the FMU states this instance made; freed with it.
    pub snapshots: Vec<usize>,
}

impl<M: Fmi2Model> Instance<M> {
    pub fn from_interface(logger: Logger, interface: &'static Interface<M>) -> Self {
        let Interface { table, vars, guid } = interface;
        let state = Self::initial_state(table);
        Instance {
            logger,
            tentative: state.values.clone(),
            table,
            vars,
            guid,
            state,
            snapshots: Vec::new(),
        }
    }

    /// The state right after `fmi2Instantiate` (and `fmi2Reset`): start values, no model yet.
    fn initial_state(table: &VariableTable) -> InstanceState<M> {
        InstanceState {
            fsm: FsmState::Instantiated,
            time: Time::ZERO,
            start_time: Time::ZERO,
            stop_time: None,
            tick_remainder: 0.0,
            values: Values::new(table.start_values()),
            model: None,
            inputs_set: false,
            outputs_stale: true,
            on_demand_fresh: false,
            last_successful_time: Time::ZERO,
            terminated: false,
        }
    }

    /// Refuses a call in a state the standard does not allow it in. The C layer calls it
    /// first, for every entry point, before it looks at any other argument.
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
        let t0 = Time::from_seconds(start).ok_or_else(|| {
            Failure::error(format!(
                "fmi2SetupExperiment: startTime = {start} is not a usable time (finite, |t| <= {} s)",
                Time::MAX_SECONDS
            ))
        })?;
        let stop = match stop {
            None => None,
            Some(s) => {
                let ts = Time::from_seconds(s).ok_or_else(|| {
                    Failure::error(format!(
                        "fmi2SetupExperiment: stopTime = {s} is not a usable time (finite, |t| <= {} s)",
                        Time::MAX_SECONDS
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
        self.state.tick_remainder = 0.0;
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state.fsm = FsmState::InitializationMode;
        self.state.model = None;
        self.state.outputs_stale = true;
        Ok(Status::Ok)
    }

    /// Builds the model from the current parameters if it is not built yet.
    fn ensure_model(&mut self, function: &str) -> Result<(), Failure> {
        if self.state.model.is_none() {
            let m = M::instantiate(self.vars, &self.state.values, self.state.start_time)
                .map_err(|e| Failure::error(format!("{function}: {e}")))?;
            self.state.model = Some(m);
            self.state.outputs_stale = true;
        }
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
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
        self.state.fsm = FsmState::Terminated;
        Ok(Status::Ok)
    }

    /// Back to the state after `fmi2Instantiate`: start values, and the debug logging asked
    /// for there.
    pub fn reset(&mut self) -> CallResult {
        self.state = Self::initial_state(self.table);
        self.logger.restore_initial_setting();
        self.logger
            .log(Status::Ok, CAT_EVENTS, "reset to the start values");
        Ok(Status::Ok)
    }

    /// Recalculates the outputs if they are stale (and the model exists), and the on-demand
    /// ones too when `on_demand` asks for them.
    fn refresh_outputs(&mut self, function: &str, on_demand: bool) -> Result<(), Failure> {
        if self.state.fsm == FsmState::InitializationMode {
            self.ensure_model(function)?;
        }
        let point = Point {
            time: self.state.time,
            inputs_set: self.state.inputs_set,
        };
        let Some(m) = self.state.model.as_mut() else {
            return Ok(());
        };
        // A model that cannot compute its outputs from these inputs says why; the instance
        // stays as it is, so a master may set other inputs and read again.
        if self.state.outputs_stale {
            m.calculate_outputs(self.vars, &mut self.state.values, point)
                .map_err(|e| Failure::error(format!("{function}: {e}")))?;
            self.state.outputs_stale = false;
            self.state.on_demand_fresh = false;
        }
        if on_demand && !self.state.on_demand_fresh {
            m.calculate_on_demand_outputs(self.vars, &mut self.state.values, point)
                .map_err(|e| Failure::error(format!("{function}: {e}")))?;
            self.state.on_demand_fresh = true;
        }
        Ok(())
    }

    /// Checks the value references of a get or set against the table and the type.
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

    /// Reads values of one type into `out` (as f64; the caller converts). A value that is not
    /// finite is never handed out: the call fails naming the variable, and writes nothing.
    pub fn get(
        &mut self,
        function: &str,
        access: Access,
        vrs: &[u32],
        mut out: impl FnMut(usize, f64),
    ) -> CallResult {
        // One pass over the packed slots checks the references and sees which outputs are
        // asked for; the messages of a refusal are built apart, from the table.
        let (mut ok, mut outputs, mut on_demand) = (true, false, false);
        for &vr in vrs {
            match self.table.slot(vr) {
                Some(s) if s.access == access => {
                    outputs |= s.is_output();
                    on_demand |= s.role == Role::OnDemandOutput;
                }
                _ => ok = false,
            }
        }
        if !ok {
            return Err(self.refusal(function, vrs, access, None));
        }
        // Inputs and parameters are read as set; only outputs need the model.
        if outputs {
            self.refresh_outputs(function, on_demand)?;
        }
        if let Some(&vr) = vrs
            .iter()
            .find(|&&vr| !self.state.values.0[vr as usize].is_finite())
        {
            return Err(Failure::error(format!(
                "{function}: {} = {} at t = {}: the model cannot give a finite value here \
                 (an input or the state is out of the range it can handle)",
                self.table.variables[vr as usize].name,
                self.state.values.0[vr as usize],
                self.state.time.seconds()
            )));
        }
        for (i, &vr) in vrs.iter().enumerate() {
            out(i, self.state.values.0[vr as usize]);
        }
        Ok(Status::Ok)
    }

    /// Why a get or set of these references is refused (a set's values by `value`): the
    /// first reference that is unknown, of another type, not settable now or whose value is
    /// out of its range, in the words of the table. Only called once the packed check of
    /// [`Self::get`] or [`Self::set`] has failed.
    #[cold]
    #[inline(never)]
    fn refusal(
        &self,
        function: &str,
        vrs: &[u32],
        access: Access,
        value: Option<&dyn Fn(usize) -> f64>,
    ) -> Failure {
        if let Err(f) = self.check_vrs(function, vrs, access) {
            return f;
        }
        let after_init = self.state.fsm == FsmState::StepComplete;
        for (i, &vr) in vrs.iter().enumerate() {
            let Some(value) = value else { break };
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
                return Failure::error(format!("{function}: value reference {vr}: {why}"));
            }
            if let Err(e) = self.table.check_value(v, value(i)) {
                return Failure::error(format!("{function}: {e}"));
            }
        }
        Failure::error(format!("{function}: refused (internal: no reason found)"))
    }

    /// Sets values of one type, all or none: every value is checked before any is written.
    /// `value(i)` is the i-th value as an f64.
    pub fn set(
        &mut self,
        function: &str,
        access: Access,
        vrs: &[u32],
        value: impl Fn(usize) -> f64,
    ) -> CallResult {
        let after_init = self.state.fsm == FsmState::StepComplete;
        // One pass over the packed slots judges every reference and value (the type, whether
        // it may be set now, its range), branch-free per value; then the values are written.
        let (mut ok, mut touches_parameter, mut touches_input) = (true, false, false);
        for (i, &vr) in vrs.iter().enumerate() {
            match self.table.slot(vr) {
                Some(s) => {
                    ok &= (s.access == access) & s.settable(after_init) & s.accepts(value(i));
                    touches_parameter |= s.role == Role::Parameter;
                    touches_input |= s.role == Role::Input;
                }
                None => ok = false,
            }
        }
        if !ok {
            return Err(self.refusal(function, vrs, access, Some(&value)));
        }
        // Parameters may constrain each other (k3 > -1/T_a): the model judges the values as
        // they would stand after this call, before any is written.
        if touches_parameter {
            self.tentative.clone_from(&self.state.values);
            for (i, &vr) in vrs.iter().enumerate() {
                self.tentative.0[vr as usize] = value(i);
            }
            M::check_parameters(self.vars, &self.tentative).map_err(|e| {
                let set: Vec<String> = vrs
                    .iter()
                    .enumerate()
                    .map(|(i, &vr)| {
                        format!("{} = {}", self.table.variables[vr as usize].name, value(i))
                    })
                    .collect();
                Failure::error(format!(
                    "{function}: {e} (refused: this call sets {})",
                    set.join(", ")
                ))
            })?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            self.state.values.0[vr as usize] = value(i);
        }
        self.state.inputs_set |= touches_input;
        if touches_parameter {
            // A parameter changed before the end of initialization: rebuild the model.
            self.state.model = None;
        }
        if !vrs.is_empty() {
            self.state.outputs_stale = true;
        }
        Ok(Status::Ok)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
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
        // The step is added in ticks to the FMU's own time, never through t + h in floating
        // point, so no rounding of the master's sum can move the FMU's clock.
        let exact = h * TICKS_PER_SECOND as f64 + self.state.tick_remainder;
        let ticks = exact.round();
        if ticks < 1.0 {
            // Shorter than the tick resolution (a master's float sum reaching the stop time
            // 2.6e-11 s early asks for such a step): it lands on the FMU's own time.
            if self.logger.is_on(CAT_EVENTS) {
                self.logger.log(
                    Status::Ok,
                    CAT_EVENTS,
                    &format!(
                        "fmi2DoStep: h = {h} s is below the time resolution (1 ns); the step \
                         lands on the FMU's own time t = {now}"
                    ),
                );
            }
            return Ok(Status::Ok);
        }
        let end = Time::from_ticks(self.state.time.ticks().saturating_add(ticks as i64))
            .ok_or_else(|| {
                Failure::error(format!(
                    "fmi2DoStep: the step from t = {now} by h = {h} ends beyond the largest \
                     time this FMU represents ({} s)",
                    Time::MAX_SECONDS
                ))
            })?;
        let end = match self.state.stop_time {
            Some(stop) if end > stop => {
                let tol = communication_point_tolerance(stop.seconds());
                if end.seconds() - stop.seconds() > tol {
                    return Err(Failure::error(format!(
                        "fmi2DoStep: the step from t = {t} by h = {h} ends past the stop time {} \
                         given to fmi2SetupExperiment",
                        stop.seconds()
                    )));
                }
                // Within rounding of the stop time: land on it.
                stop
            }
            _ => end,
        };
        let step = Step {
            start: self.state.time,
            end,
        };
        let model = match self.state.model.as_mut() {
            Some(m) => m,
            None => return Err(self.fail("fmi2DoStep: the model was not initialized".into())),
        };
        match model.do_step(self.vars, &mut self.state.values, step) {
            Ok(()) => {
                self.state.time = end;
                self.state.tick_remainder = exact - ticks;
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

    /// Judges a state decoded from bytes as strictly as the calls that could have made it:
    /// every parameter and input as a set would, the parameters together, the times, and the
    /// model's own state through [`Fmi2Model::validate_restored`].
    pub fn validate(&self, s: &InstanceState<M>) -> Result<(), String> {
        if s.values.len() != self.table.len() {
            return Err(format!(
                "the state holds {} values, this FMU has {} variables",
                s.values.len(),
                self.table.len()
            ));
        }
        for (v, &x) in self.table.variables.iter().zip(&s.values.0) {
            if matches!(v.causality, Causality::Parameter | Causality::Input) {
                self.table.check_value(v, x)?;
            }
        }
        M::check_parameters(self.vars, &s.values)?;
        let times = [s.time, s.start_time, s.last_successful_time];
        if times.iter().any(|t| Time::from_ticks(t.ticks()).is_none()) {
            return Err("a time in the state is out of range".into());
        }
        if s.time < s.start_time || s.last_successful_time > s.time {
            return Err(format!(
                "inconsistent times: start {} s, current {} s, last successful {} s",
                s.start_time.seconds(),
                s.time.seconds(),
                s.last_successful_time.seconds()
            ));
        }
        if let Some(stop) = s.stop_time {
            if stop < s.start_time || s.time > stop {
                return Err(format!(
                    "inconsistent stop time {} s (start {} s, current {} s)",
                    stop.seconds(),
                    s.start_time.seconds(),
                    s.time.seconds()
                ));
            }
        }
        if s.tick_remainder.is_nan() || s.tick_remainder.abs() > 0.5 {
            return Err(format!(
                "the sub-tick remainder {} is not in [-0.5, 0.5]",
                s.tick_remainder
            ));
        }
        match &s.model {
            Some(m) => m.validate_restored(self.vars, &s.values, s.time)?,
            None if matches!(
                s.fsm,
                FsmState::StepComplete | FsmState::StepFailed | FsmState::Terminated
            ) =>
            {
                return Err(format!("the state is {:?} but holds no model state", s.fsm))
            }
            None => {}
        }
        Ok(())
    }

    /// Restores a captured state (one this FMU made, or one [`Self::validate`] accepted).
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
        Causality::Input => "an input",
        Causality::Parameter => "a parameter",
    }
}
