//! # fmi2-export: the FMI 2.0 co-simulation layer, written once
//!
//! A model implements [`Fmi2Model`] (its variables, how to compute its outputs, how to advance
//! a step, all in plain Rust) and invokes [`export_fmu!`] once. The layer supplies the 34 C
//! entry points of FMI 2.0 co-simulation and everything behind them:
//!
//! * opaque handles resolved through a registry ([`handles`]), so freed, double-freed and
//!   foreign handles are refused without touching memory;
//! * the calling-sequence state checked first in every entry point, with "illegal call
//!   sequence" messages; then pointer checks on every argument;
//! * `catch_unwind` around every entry point, logging included (a panic becomes a logged
//!   `fmi2Error`, the instance moves to the Error state, the host lives on);
//! * value checks from the variable table (unknown references, wrong types, non-finite inputs
//!   and parameters, bounds, enumeration items), all-or-nothing per call;
//! * time as integer nanoseconds ([`Time`]), communication points checked with a tolerance;
//! * logging through the importer's callback, pre-formatted and `%`-escaped;
//! * FMU state snapshots and their portable serialized form ([`state`]);
//! * the model description and its GUID, generated from the same table ([`model_description`]).
//!
//! The only state shared between instances is the handle registry, touched by
//! `fmi2Instantiate`, `fmi2FreeInstance` and the FMU-state calls; every instance owns
//! everything else it uses.

pub mod ffi;
pub mod handles;
#[cfg(feature = "in-process")]
pub mod in_process;
pub mod instance;
pub mod logging;
pub mod model;
pub mod model_description;
pub mod resource;
pub mod state;
pub mod time;
pub mod variables;

#[cfg(test)]
mod tests;

pub use model::{DefaultExperiment, Fmi2Model, ModelInfo, Point, StepError, Values};
pub use time::{Step, Time, TICKS_PER_SECOND};
pub use variables::{Dependencies, EnumType, ParamBounds, TableBuilder, VariableTable, Vr};

/// The C types, for the code [`export_fmu!`] generates.
pub use fmi_sys::fmi2 as sys;

/// The model description of a model, generated from its table.
pub fn model_description<M: Fmi2Model>() -> Result<String, String> {
    let interface = instance::Interface::<M>::new();
    model_description::generate(&M::info(), &interface.table)
}

/// For each FMU crate's own test: fails when the committed `modelDescription/<name>.xml`
/// differs from what the variable table generates. With `UPDATE_MODEL_DESCRIPTION=1` in the
/// environment the file is rewritten instead.
pub fn check_committed_model_description<M: Fmi2Model>(
    workspace_root: &std::path::Path,
) -> Result<(), String> {
    let xml = model_description::<M>()?;
    let path = workspace_root
        .join("modelDescription")
        .join(format!("{}.xml", M::info().model_name));
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(&path, &xml).map_err(|e| format!("{}: {e}", path.display()))?;
        return Ok(());
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed != xml {
        return Err(format!(
            "{} differs from the model description the variable table generates; \
             run `UPDATE_MODEL_DESCRIPTION=1 cargo test -p <crate> model_description` and commit it",
            path.display()
        ));
    }
    // The description is current; the GUID built into the binary must be its GUID (a build
    // script that did not rerun, or a crate without one, would refuse every instantiation).
    let generated = model_description::guid(&M::info(), &instance::Interface::<M>::new().table)?;
    if M::info().guid != generated {
        return Err(format!(
            "the GUID built into {} is {:?}, its model description's is {generated}: the \
             crate's build.rs must read {} (include fmi2-export/build/committed_guid.rs)",
            M::info().model_name,
            M::info().guid,
            path.display()
        ));
    }
    Ok(())
}

/// Exports the 34 FMI 2.0 common and co-simulation functions for one model type. Invoke it
/// once per FMU crate (two FMU crates linked into one binary would export the same symbols).
/// Every signature is checked at compile time against `fmi-sys`'s function typedefs.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            use super::*;
            use $crate::ffi as f;
            use $crate::sys::*;
            type M = $model;

            macro_rules! checked {
                ($name:ident : $ty:ident) => {
                    const _: $ty = Some($name);
                };
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::os::raw::c_char {
                f::types_platform()
            }
            checked!(fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE);

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::os::raw::c_char {
                f::version()
            }
            checked!(fmi2GetVersion: fmi2GetVersionTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                f::set_debug_logging::<M>(c, on, n, cats)
            }
            checked!(fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                f::instantiate::<M>(name, ty, guid, res, functions, visible, logging_on)
            }
            checked!(fmi2Instantiate: fmi2InstantiateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                f::free_instance::<M>(c)
            }
            checked!(fmi2FreeInstance: fmi2FreeInstanceTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                f::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop)
            }
            checked!(fmi2SetupExperiment: fmi2SetupExperimentTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                f::enter_initialization_mode::<M>(c)
            }
            checked!(fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                f::exit_initialization_mode::<M>(c)
            }
            checked!(fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                f::terminate::<M>(c)
            }
            checked!(fmi2Terminate: fmi2TerminateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                f::reset::<M>(c)
            }
            checked!(fmi2Reset: fmi2ResetTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                f::get_real::<M>(c, vr, nvr, value)
            }
            checked!(fmi2GetReal: fmi2GetRealTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                f::get_integer::<M>(c, vr, nvr, value)
            }
            checked!(fmi2GetInteger: fmi2GetIntegerTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                f::get_boolean::<M>(c, vr, nvr, value)
            }
            checked!(fmi2GetBoolean: fmi2GetBooleanTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                f::get_string::<M>(c, vr, nvr, value)
            }
            checked!(fmi2GetString: fmi2GetStringTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                f::set_real::<M>(c, vr, nvr, value)
            }
            checked!(fmi2SetReal: fmi2SetRealTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                f::set_integer::<M>(c, vr, nvr, value)
            }
            checked!(fmi2SetInteger: fmi2SetIntegerTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                f::set_boolean::<M>(c, vr, nvr, value)
            }
            checked!(fmi2SetBoolean: fmi2SetBooleanTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                f::set_string::<M>(c, vr, nvr, value)
            }
            checked!(fmi2SetString: fmi2SetStringTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                f::get_fmu_state::<M>(c, s)
            }
            checked!(fmi2GetFMUstate: fmi2GetFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
                f::set_fmu_state::<M>(c, s)
            }
            checked!(fmi2SetFMUstate: fmi2SetFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                f::free_fmu_state::<M>(c, s)
            }
            checked!(fmi2FreeFMUstate: fmi2FreeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                f::serialized_fmu_state_size::<M>(c, s, size)
            }
            checked!(fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                f::serialize_fmu_state::<M>(c, s, bytes, size)
            }
            checked!(fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                f::deserialize_fmu_state::<M>(c, bytes, size, s)
            }
            checked!(fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                f::get_directional_derivative::<M>(c)
            }
            checked!(fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                f::set_real_input_derivatives::<M>(c)
            }
            checked!(fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                f::get_real_output_derivatives::<M>(c)
            }
            checked!(fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                f::do_step::<M>(c, t, h, no_prior)
            }
            checked!(fmi2DoStep: fmi2DoStepTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                f::cancel_step::<M>(c)
            }
            checked!(fmi2CancelStep: fmi2CancelStepTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                f::get_status::<M>(c, s, value)
            }
            checked!(fmi2GetStatus: fmi2GetStatusTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                f::get_real_status::<M>(c, s, value)
            }
            checked!(fmi2GetRealStatus: fmi2GetRealStatusTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                f::get_integer_status::<M>(c, s, value)
            }
            checked!(fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                f::get_boolean_status::<M>(c, s, value)
            }
            checked!(fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                f::get_string_status::<M>(c, s, value)
            }
            checked!(fmi2GetStringStatus: fmi2GetStringStatusTYPE);
        }
    };
}
