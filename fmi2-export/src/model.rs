//! The seam between the FMI layer and a model: a trait that knows nothing of C.

use serde::{de::DeserializeOwned, Serialize};

use crate::time::{Step, Time};
use crate::variables::{TableBuilder, Vr};

/// Static facts about a model, written to its model description.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    /// `modelName`, also the FMU's file name (`<model_name>.fmu`).
    pub model_name: &'static str,
    /// `modelIdentifier`: a C identifier, the binary's file name.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    /// The GUID of the committed `modelDescription/<model_name>.xml`, fixed when the binary is
    /// built (an FMU crate's build script reads it with
    /// `fmi2-export/build/committed_guid.rs`), so no instantiation hashes a description.
    /// [`crate::check_committed_model_description`] fails when it is not the GUID the
    /// variable table generates.
    pub guid: &'static str,
    /// `DefaultExperiment`.
    pub default_experiment: DefaultExperiment,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    /// The preferred communication step (s).
    pub step_size: f64,
}

/// The values of all variables, indexed by value reference; every type is held as an `f64`.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct Values(pub(crate) Vec<f64>);

impl Values {
    pub fn new(v: Vec<f64>) -> Self {
        Values(v)
    }

    #[inline]
    pub fn real(&self, vr: Vr) -> f64 {
        self.0[vr]
    }

    #[inline]
    pub fn set_real(&mut self, vr: Vr, value: f64) {
        self.0[vr] = value;
    }

    #[inline]
    pub fn integer(&self, vr: Vr) -> i32 {
        self.0[vr] as i32
    }

    #[inline]
    pub fn boolean(&self, vr: Vr) -> bool {
        self.0[vr] != 0.0
    }

    /// Three Reals at once (a vector signal, e.g. `u_x`, `u_y`, `u_z`).
    #[inline]
    pub fn real3(&self, vrs: &[Vr; 3]) -> [f64; 3] {
        [self.0[vrs[0]], self.0[vrs[1]], self.0[vrs[2]]]
    }

    #[inline]
    pub fn set_real3(&mut self, vrs: &[Vr; 3], v: [f64; 3]) {
        for (r, x) in vrs.iter().zip(v) {
            self.0[*r] = x;
        }
    }

    pub fn len(&self) -> usize {
        self.0.len()
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// What the layer tells a model about the current communication point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Point {
    /// The current time.
    pub time: Time,
    /// Whether an input was set since the last `fmi2DoStep` (or since initialization):
    /// a sampled model treats that as a new sample, whatever the values.
    pub inputs_set: bool,
}

/// Why a step was not taken.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The step cannot be completed (e.g. gimbal lock); the model's state is unchanged.
    /// Becomes `fmi2Discard`.
    Discard(String),
    /// The step is refused before anything changed (for example, its work would exceed the
    /// model's documented limit). Becomes `fmi2Error`, but the instance stays usable, as
    /// after any call refused for its arguments.
    Refused(String),
    /// The instance is unusable. Becomes `fmi2Error`.
    Error(String),
}

/// A model plugged into the FMI layer. It sees its variables through [`Values`] and the
/// handles it took from [`TableBuilder`]; it never sees C.
///
/// The instance state the layer snapshots (`fmi2GetFMUstate`, serialization) is the model
/// value itself plus the variable values, so a model keeps everything that evolves in `Self`.
pub trait Fmi2Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The handles of the model's variables, taken once from the table.
    type Vars: Send + Sync + 'static;

    fn info() -> ModelInfo;

    /// Declares every variable (in model-description order) and returns the handles.
    fn declare(table: &mut TableBuilder) -> Self::Vars;

    /// Judges parameter values that constrain each other (such as `k3 > -1/T_a`), as they would
    /// stand after a set; a refusal names the parameter and makes the set fail with nothing
    /// written. Single-value bounds are the table's business. Called only when a set touches a
    /// parameter, never in a step.
    fn check_parameters(_vars: &Self::Vars, _values: &Values) -> Result<(), String> {
        Ok(())
    }

    /// Builds the model from the parameter and input values at the start time. Called when the
    /// outputs are first needed in initialization mode and at `fmi2ExitInitializationMode`.
    /// Errors (a combination of parameters that makes no sense) name the parameter.
    fn instantiate(vars: &Self::Vars, values: &Values, start: Time) -> Result<Self, String>;

    /// Writes the outputs for the current point into `values`, from the model's state and the
    /// current inputs. Called lazily before outputs are read; must not change what a later
    /// `do_step` computes (a read is not an event). An error (outputs that cannot be computed
    /// from these inputs) makes the read fail with `fmi2Error` and the message; the instance
    /// stays usable.
    fn calculate_outputs(
        &mut self,
        vars: &Self::Vars,
        values: &mut Values,
        point: Point,
    ) -> Result<(), String>;

    /// Writes the outputs declared with [`TableBuilder::on_demand`] for the current point, as
    /// [`Self::calculate_outputs`] writes the others (the same rules; called after it for the
    /// same point), but only when a get asks for one of them: a master that never reads them
    /// never pays for them.
    fn calculate_on_demand_outputs(
        &mut self,
        _vars: &Self::Vars,
        _values: &mut Values,
        _point: Point,
    ) -> Result<(), String> {
        Ok(())
    }

    /// Advances the model from `step.start` to `step.end` with the inputs held. Every step is
    /// a communication point: a sampled model commits the inputs as they stand, whether or not
    /// they were set since the last step. Must not allocate, lock or print, and its work must
    /// be bounded (refuse a step that would exceed the bound with [`StepError::Refused`]).
    fn do_step(
        &mut self,
        vars: &Self::Vars,
        values: &mut Values,
        step: Step,
    ) -> Result<(), StepError>;

    /// Judges a state restored by `fmi2DeSerializeFMUstate`, after the layer has checked every
    /// parameter and input in `values` as a set would and the times. The model checks what only
    /// it knows: its own evolving state is finite, consistent with the parameters (buffer
    /// sizes, indices) and with the instance's time `now`, and every later call on it works.
    /// A refusal names the culprit; the restore then changes nothing.
    fn validate_restored(
        &self,
        _vars: &Self::Vars,
        _values: &Values,
        _now: Time,
    ) -> Result<(), String> {
        Ok(())
    }

    /// Whether the model asks the master to stop (`fmi2GetBooleanStatus(fmi2Terminated)`).
    fn wants_to_terminate(&self) -> bool {
        false
    }
}
