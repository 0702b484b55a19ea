//! The C side of the layer: handles resolved through the registry, the calling-sequence state
//! checked first (one mask per entry point, in one place), then the pointer arguments, panic
//! containment around everything (logging included), every refusal logged, and translation
//! to [`Instance`]. [`export_fmu!`](crate::export_fmu) instantiates these generic functions
//! for one model as the 34 `fmi2*` symbols.

use std::cell::{Cell, RefCell};
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

use crate::handles::{self, Owner};
use crate::instance::{
    allowed, model_magic, Failure, Instance, InstanceState, Interface, INSTANCE_MAGIC,
};
use crate::logging::{
    log_without_instance, Logger, Status, CAT_CALLS, CAT_DISCARD, CAT_ERROR, CAT_EVENTS,
    CAT_WARNING,
};
use crate::model::Fmi2Model;
use crate::resource::parse_resource_location;
use crate::state;
use crate::variables::Access;

const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// An entry point: its name (in every message) and the states it may be called in.
pub struct Entry {
    pub name: &'static str,
    pub allowed: allowed::Mask,
}

macro_rules! entries {
    ($($id:ident = $name:literal, $mask:ident;)*) => {
        /// The entry points that act on an instance, with the states the standard allows.
        pub mod entry {
            use super::{allowed, Entry};
            $(pub const $id: Entry = Entry { name: $name, allowed: allowed::$mask };)*
        }
    };
}

entries! {
    SET_DEBUG_LOGGING = "fmi2SetDebugLogging", ANY;
    SETUP_EXPERIMENT = "fmi2SetupExperiment", SETUP;
    ENTER_INITIALIZATION_MODE = "fmi2EnterInitializationMode", SETUP;
    EXIT_INITIALIZATION_MODE = "fmi2ExitInitializationMode", EXIT_INIT;
    TERMINATE = "fmi2Terminate", TERMINATE;
    RESET = "fmi2Reset", ANY;
    GET_REAL = "fmi2GetReal", GET;
    GET_INTEGER = "fmi2GetInteger", GET;
    GET_BOOLEAN = "fmi2GetBoolean", GET;
    GET_STRING = "fmi2GetString", GET;
    SET_REAL = "fmi2SetReal", SET;
    SET_INTEGER = "fmi2SetInteger", SET;
    SET_BOOLEAN = "fmi2SetBoolean", SET;
    SET_STRING = "fmi2SetString", SET;
    GET_FMU_STATE = "fmi2GetFMUstate", ANY;
    SET_FMU_STATE = "fmi2SetFMUstate", ANY;
    FREE_FMU_STATE = "fmi2FreeFMUstate", ANY;
    SERIALIZED_FMU_STATE_SIZE = "fmi2SerializedFMUstateSize", ANY;
    SERIALIZE_FMU_STATE = "fmi2SerializeFMUstate", ANY;
    DESERIALIZE_FMU_STATE = "fmi2DeSerializeFMUstate", ANY;
    GET_DIRECTIONAL_DERIVATIVE = "fmi2GetDirectionalDerivative", DIRECTIONAL;
    SET_REAL_INPUT_DERIVATIVES = "fmi2SetRealInputDerivatives", INPUT_DERIVATIVES;
    GET_REAL_OUTPUT_DERIVATIVES = "fmi2GetRealOutputDerivatives", OUTPUT_DERIVATIVES;
    DO_STEP = "fmi2DoStep", DO_STEP;
    CANCEL_STEP = "fmi2CancelStep", NONE;
    GET_STATUS = "fmi2GetStatus", STATUS;
    GET_REAL_STATUS = "fmi2GetRealStatus", STATUS;
    GET_INTEGER_STATUS = "fmi2GetIntegerStatus", STATUS;
    GET_BOOLEAN_STATUS = "fmi2GetBooleanStatus", STATUS;
    GET_STRING_STATUS = "fmi2GetStringStatus", STATUS;
}

/// A snapshot behind an `fmi2FMUstate` handle.
pub struct Snapshot<M: Fmi2Model> {
    /// The handle of the instance that made it, which frees it when it is freed itself.
    creator: usize,
    state: InstanceState<M>,
}

const SNAPSHOT_MAGIC: u64 = 0x464d_4932_534e_4150; // "FMI2SNAP"

fn instances<M: Fmi2Model>() -> Owner {
    Owner(model_magic::<M>(INSTANCE_MAGIC))
}

fn snapshots<M: Fmi2Model>() -> Owner {
    Owner(model_magic::<M>(SNAPSHOT_MAGIC))
}

// --- panics -------------------------------------------------------------------------------

thread_local! {
    /// How deep this thread is inside entry points of this layer.
    static IN_ENTRY_POINT: Cell<u32> = const { Cell::new(0) };
    /// The last panic caught inside an entry point, as the panic hook described it.
    static CAUGHT_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Installs (once) a panic hook that keeps a panic inside an entry point out of the host's
/// stderr: its description (message and location) goes into the FMU's log instead. Panics
/// elsewhere go to the hook that was there before.
fn install_panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_ENTRY_POINT.with(Cell::get) > 0 {
                let text = info.to_string().replace('\n', " ");
                CAUGHT_PANIC.with(|c| *c.borrow_mut() = Some(text));
            } else {
                previous(info);
            }
        }));
    });
}

/// Runs `f` with panics contained: a panic becomes `Err` with its description.
fn contained<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    struct Depth;
    impl Drop for Depth {
        fn drop(&mut self) {
            IN_ENTRY_POINT.with(|d| d.set(d.get() - 1));
        }
    }
    IN_ENTRY_POINT.with(|d| d.set(d.get() + 1));
    let _depth = Depth;
    catch_unwind(AssertUnwindSafe(f)).map_err(|p| {
        CAUGHT_PANIC
            .with(|c| c.borrow_mut().take())
            .unwrap_or_else(|| panic_payload(p.as_ref()))
    })
}

fn panic_payload(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_string()
    }
}

// --- the call wrapper ---------------------------------------------------------------------

/// Runs one call on an instance: the handle resolved (NULL, freed and foreign handles are
/// refused without touching memory), the state checked first, then `f`; every failure logged
/// with its reason; a panic anywhere (logging included) caught, after which the instance is in
/// the Error state.
unsafe fn call<M: Fmi2Model>(
    c: fmi2Component,
    entry: &Entry,
    f: impl FnOnce(&mut Instance<M>) -> Result<Status, Failure>,
) -> fmi2Status {
    let Some(ptr) = handles::resolve(instances::<M>(), c) else {
        // No instance, hence no logger to say so through.
        return ERROR;
    };
    let inst = ptr as *mut Instance<M>;
    let outcome = contained(|| {
        // SAFETY: the registry holds only live instances of M.
        let inst = &mut *inst;
        if inst.logger.tracing() {
            inst.logger.log(Status::Ok, CAT_CALLS, entry.name);
        }
        match inst
            .check_state(entry.name, entry.allowed)
            .and_then(|()| f(inst))
        {
            Ok(s) => s.code(),
            Err(fail) => {
                let cat = match fail.status {
                    Status::Discard => CAT_DISCARD,
                    _ => CAT_ERROR,
                };
                inst.logger.log(fail.status, cat, &fail.message);
                fail.status.code()
            }
        }
    });
    match outcome {
        Ok(code) => code,
        Err(panic) => {
            // SAFETY: as above; the panicking closure no longer holds its borrow.
            let inst = &mut *inst;
            inst.state.fsm = crate::instance::FsmState::Error;
            let _ = contained(|| {
                inst.logger.error(&format!(
                    "{}: internal error (a panic was caught at the FMI boundary: {panic}); the \
                     instance is now in the Error state",
                    entry.name
                ))
            });
            ERROR
        }
    }
}

unsafe fn in_slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn out_slice<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

fn null_arg(function: &str, what: &str, n: usize) -> Failure {
    Failure::error(format!("{function}: {what} is NULL but nvr = {n}"))
}

unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

pub fn types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr() as *const c_char
}

pub fn version() -> *const c_char {
    fmi2Version.as_ptr() as *const c_char
}

// --- instances ----------------------------------------------------------------------------

/// # Safety
/// Arguments as `fmi2Instantiate` of the FMI 2.0 standard; every pointer may be NULL.
pub unsafe fn instantiate<M: Fmi2Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    install_panic_hook();
    let name = c_str(instance_name).unwrap_or("");
    let shown = if name.trim().is_empty() { "?" } else { name };
    let refuse = |msg: &str| {
        let _ = contained(|| {
            log_without_instance(functions, shown, &format!("fmi2Instantiate: {msg}"))
        });
        std::ptr::null_mut()
    };
    let made = contained(|| {
        // Every argument is checked before anything is built.
        if functions.is_null() || (*functions).logger.is_none() {
            return Err("functions or functions->logger is NULL".to_string());
        }
        if instance_name.is_null() {
            return Err("instanceName is NULL".into());
        }
        if name.trim().is_empty() {
            return Err("instanceName is empty, blank or not UTF-8".into());
        }
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return Err(format!(
                "fmuType = {fmu_type}: {} is a co-simulation FMU only (fmi2CoSimulation = 1)",
                M::info().model_name
            ));
        }
        let interface = Interface::<M>::shared();
        match c_str(guid) {
            None => return Err("fmuGUID is NULL or not UTF-8".into()),
            Some(g) if g != interface.guid => {
                return Err(format!(
                    "Wrong GUID {g}: this binary is {} {}; the modelDescription.xml does not \
                     belong to it",
                    M::info().model_name,
                    interface.guid
                ))
            }
            Some(_) => {}
        }
        let resources = parse_resource_location(c_str(resource_location));
        let f = &*functions;
        let logger = Logger::new(f.logger, f.componentEnvironment, name, logging_on != 0);
        let inst = Box::into_raw(Box::new(Instance::from_interface(logger, interface)));
        let Some(handle) = handles::register(instances::<M>(), inst as *mut ()) else {
            drop(Box::from_raw(inst));
            return Err(format!(
                "too many live instances in this process (at most {})",
                handles::CAPACITY
            ));
        };
        let inst = &*inst;
        match resources {
            Ok(path) => inst.logger.log(
                Status::Ok,
                CAT_EVENTS,
                &format!("instantiated; resources at {path:?}"),
            ),
            // Resources are optional for these models: an odd URI is reported, not fatal.
            // A warning goes to logStatusWarning, which is reported even with logging off.
            Err(e) => inst.logger.log(
                Status::Warning,
                CAT_WARNING,
                &format!("fmi2Instantiate: fmuResourceLocation ignored: {e}"),
            ),
        }
        Ok(handle)
    });
    match made {
        Ok(Ok(handle)) => handle,
        Ok(Err(msg)) => refuse(&msg),
        Err(panic) => refuse(&format!("internal error: {panic}")),
    }
}

/// # Safety
/// `c` is anything: NULL, a live, freed or foreign handle (only a live one is acted on).
pub unsafe fn free_instance<M: Fmi2Model>(c: fmi2Component) {
    let _ = contained(|| {
        if let Some(ptr) = handles::release(instances::<M>(), c) {
            let inst = Box::from_raw(ptr as *mut Instance<M>);
            for &s in &inst.snapshots {
                if let Some(p) = handles::release(snapshots::<M>(), s as *const _) {
                    drop(Box::from_raw(p as *mut Snapshot<M>));
                }
            }
            drop(inst);
        }
    });
}

/// # Safety
/// As `fmi2SetDebugLogging`.
pub unsafe fn set_debug_logging<M: Fmi2Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = entry::SET_DEBUG_LOGGING.name;
    call::<M>(c, &entry::SET_DEBUG_LOGGING, |inst| {
        let on = on != 0;
        if n == 0 {
            inst.logger.set_all(on);
            return Ok(Status::Ok);
        }
        let cats = in_slice(categories, n).ok_or_else(|| {
            Failure::error(format!("{F}: categories is NULL but nCategories = {n}"))
        })?;
        // All names are checked before any category is switched.
        for (i, &p) in cats.iter().enumerate() {
            let name = c_str(p).ok_or_else(|| {
                Failure::error(format!("{F}: categories[{i}] is NULL or not UTF-8"))
            })?;
            if !crate::logging::CATEGORIES.iter().any(|(n, _)| *n == name) {
                return Err(Failure::error(format!(
                    "{F}: unknown log category {name:?} (declared: {})",
                    crate::logging::CATEGORIES
                        .iter()
                        .map(|(n, _)| *n)
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
        }
        for &p in cats {
            inst.logger.set_category(c_str(p).unwrap_or_default(), on);
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// As `fmi2SetupExperiment`.
pub unsafe fn setup_experiment<M: Fmi2Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    call::<M>(c, &entry::SETUP_EXPERIMENT, |inst| {
        inst.setup_experiment(start, (stop_defined != 0).then_some(stop))
    })
}

/// # Safety
/// `c` is anything (only a live handle is acted on).
pub unsafe fn enter_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, &entry::ENTER_INITIALIZATION_MODE, |i| {
        i.enter_initialization_mode()
    })
}

/// # Safety
/// `c` is anything (only a live handle is acted on).
pub unsafe fn exit_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, &entry::EXIT_INITIALIZATION_MODE, |i| {
        i.exit_initialization_mode()
    })
}

/// # Safety
/// `c` is anything (only a live handle is acted on).
pub unsafe fn terminate<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, &entry::TERMINATE, |i| i.terminate())
}

/// # Safety
/// `c` is anything (only a live handle is acted on).
pub unsafe fn reset<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, &entry::RESET, |i| i.reset())
}

// --- values -------------------------------------------------------------------------------

/// # Safety
/// As `fmi2GetReal`.
pub unsafe fn get_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let e = &entry::GET_REAL;
    call::<M>(c, e, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(e.name, "vr", nvr))?;
        let out = out_slice(value, nvr).ok_or_else(|| null_arg(e.name, "value", nvr))?;
        inst.get(e.name, Access::Real, vrs, |i, x| out[i] = x)
    })
}

/// # Safety
/// As `fmi2GetInteger`.
pub unsafe fn get_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let e = &entry::GET_INTEGER;
    call::<M>(c, e, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(e.name, "vr", nvr))?;
        let out = out_slice(value, nvr).ok_or_else(|| null_arg(e.name, "value", nvr))?;
        inst.get(e.name, Access::Integer, vrs, |i, x| {
            out[i] = x as fmi2Integer
        })
    })
}

/// # Safety
/// As `fmi2GetBoolean`. These models have no Boolean variable: every reference is refused.
pub unsafe fn get_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let e = &entry::GET_BOOLEAN;
    call::<M>(c, e, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(e.name, "vr", nvr))?;
        let _ = out_slice(value, nvr).ok_or_else(|| null_arg(e.name, "value", nvr))?;
        inst.get(e.name, Access::Boolean, vrs, |_, _| {})
    })
}

/// # Safety
/// As `fmi2GetString`. These models have no String variable: every reference is refused.
pub unsafe fn get_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let e = &entry::GET_STRING;
    call::<M>(c, e, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(e.name, "vr", nvr))?;
        let _ = out_slice(value, nvr).ok_or_else(|| null_arg(e.name, "value", nvr))?;
        inst.get(e.name, Access::String, vrs, |_, _| {})
    })
}

/// # Safety
/// As `fmi2SetReal`.
pub unsafe fn set_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    let e = &entry::SET_REAL;
    call::<M>(c, e, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(e.name, "vr", nvr))?;
        let vals = in_slice(value, nvr).ok_or_else(|| null_arg(e.name, "value", nvr))?;
        inst.set(e.name, Access::Real, vrs, |i| vals[i])
    })
}

/// # Safety
/// As `fmi2SetInteger`.
pub unsafe fn set_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    let e = &entry::SET_INTEGER;
    call::<M>(c, e, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(e.name, "vr", nvr))?;
        let vals = in_slice(value, nvr).ok_or_else(|| null_arg(e.name, "value", nvr))?;
        inst.set(e.name, Access::Integer, vrs, |i| f64::from(vals[i]))
    })
}

/// # Safety
/// As `fmi2SetBoolean`. These models have no Boolean variable: every reference is refused.
pub unsafe fn set_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    let e = &entry::SET_BOOLEAN;
    call::<M>(c, e, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(e.name, "vr", nvr))?;
        let vals = in_slice(value, nvr).ok_or_else(|| null_arg(e.name, "value", nvr))?;
        inst.set(e.name, Access::Boolean, vrs, |i| {
            f64::from(u8::from(vals[i] != 0))
        })
    })
}

/// # Safety
/// As `fmi2SetString`. These models have no String variable: every reference is refused.
pub unsafe fn set_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let e = &entry::SET_STRING;
    call::<M>(c, e, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(e.name, "vr", nvr))?;
        let _ = in_slice(value, nvr).ok_or_else(|| null_arg(e.name, "value", nvr))?;
        inst.set(e.name, Access::String, vrs, |_| 0.0)
    })
}

// --- stepping and status ------------------------------------------------------------------

/// # Safety
/// As `fmi2DoStep`.
pub unsafe fn do_step<M: Fmi2Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_state_prior: fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, &entry::DO_STEP, |inst| {
        if inst.logger.tracing() {
            inst.logger.log(
                Status::Ok,
                CAT_CALLS,
                &format!("fmi2DoStep(t = {t}, h = {h})"),
            );
        }
        inst.do_step(t, h)
    })
}

/// # Safety
/// `c` is anything (only a live handle is acted on).
pub unsafe fn cancel_step<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    // Allowed in no state: this FMU steps synchronously, so no step is ever pending.
    call::<M>(c, &entry::CANCEL_STEP, |_| Ok(Status::Ok))
}

/// # Safety
/// As `fmi2GetStatus`.
pub unsafe fn get_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_query::<M, _>(c, &entry::GET_STATUS, kind, value, |_| None)
}

/// # Safety
/// As `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is supported.
pub unsafe fn get_real_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_query::<M, _>(c, &entry::GET_REAL_STATUS, kind, value, |inst| {
        (kind == fmi2StatusKind_fmi2LastSuccessfulTime)
            .then(|| inst.state.last_successful_time.seconds())
    })
}

/// # Safety
/// As `fmi2GetIntegerStatus` (no integer status exists).
pub unsafe fn get_integer_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_query::<M, _>(c, &entry::GET_INTEGER_STATUS, kind, value, |_| None)
}

/// # Safety
/// As `fmi2GetBooleanStatus`: `fmi2Terminated` is supported.
pub unsafe fn get_boolean_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_query::<M, _>(c, &entry::GET_BOOLEAN_STATUS, kind, value, |inst| {
        (kind == fmi2StatusKind_fmi2Terminated).then(|| fmi2Boolean::from(inst.state.terminated))
    })
}

/// # Safety
/// As `fmi2GetStringStatus` (no string status exists; nothing is ever pending).
pub unsafe fn get_string_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_query::<M, _>(c, &entry::GET_STRING_STATUS, kind, value, |_| None)
}

unsafe fn status_query<M: Fmi2Model, T>(
    c: fmi2Component,
    e: &Entry,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>) -> Option<T>,
) -> fmi2Status {
    call::<M>(c, e, |inst| {
        if kind > fmi2StatusKind_fmi2Terminated {
            return Err(Failure::error(format!(
                "{}: status kind {kind} is not an fmi2StatusKind (0 .. 3)",
                e.name
            )));
        }
        if value.is_null() {
            return Err(Failure::error(format!("{}: value is NULL", e.name)));
        }
        match answer(inst) {
            Some(v) => {
                *value = v;
                Ok(Status::Ok)
            }
            None => {
                inst.logger.log(
                    Status::Discard,
                    CAT_EVENTS,
                    &format!(
                        "{}: status kind {kind} is not available (no asynchronous step)",
                        e.name
                    ),
                );
                Ok(Status::Discard)
            }
        }
    })
}

// --- FMU states ---------------------------------------------------------------------------

/// The snapshot behind a live FMU-state handle of this model, if it is one.
unsafe fn snapshot<'a, M: Fmi2Model>(s: fmi2FMUstate) -> Option<&'a mut Snapshot<M>> {
    handles::resolve(snapshots::<M>(), s).map(|p| &mut *(p as *mut Snapshot<M>))
}

/// As [`snapshot`], or the error that names the entry point.
unsafe fn live_snapshot<'a, M: Fmi2Model>(
    s: fmi2FMUstate,
    e: &Entry,
) -> Result<&'a mut Snapshot<M>, Failure> {
    snapshot::<M>(s).ok_or_else(|| {
        Failure::error(format!(
            "{}: FMUstate is NULL, freed, or not a state of this FMU",
            e.name
        ))
    })
}

/// Registers a new snapshot made by `inst` and returns its handle.
unsafe fn adopt<M: Fmi2Model>(
    inst: &mut Instance<M>,
    handle_of_inst: usize,
    state: InstanceState<M>,
    function: &str,
) -> Result<fmi2FMUstate, Failure> {
    let p = Box::into_raw(Box::new(Snapshot {
        creator: handle_of_inst,
        state,
    }));
    match handles::register(snapshots::<M>(), p as *mut ()) {
        Some(h) => {
            inst.snapshots.push(h as usize);
            Ok(h)
        }
        None => {
            drop(Box::from_raw(p));
            Err(Failure::error(format!(
                "{function}: too many live FMU states in this process (at most {}); free some \
                 with fmi2FreeFMUstate",
                handles::CAPACITY
            )))
        }
    }
}

/// # Safety
/// As `fmi2GetFMUstate`: `*s` is NULL (a new state is made) or a state of this FMU (it is
/// overwritten, reusing its memory).
pub unsafe fn get_fmu_state<M: Fmi2Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    let e = &entry::GET_FMU_STATE;
    call::<M>(c, e, |inst| {
        if s.is_null() {
            return Err(Failure::error(format!("{}: FMUstate is NULL", e.name)));
        }
        if (*s).is_null() {
            let copy = inst.snapshot().clone();
            *s = adopt(inst, c as usize, copy, e.name)?;
        } else {
            let snap = snapshot::<M>(*s).ok_or_else(|| {
                Failure::error(format!(
                    "{}: *FMUstate is neither NULL nor a live state of this FMU",
                    e.name
                ))
            })?;
            snap.state.clone_from(inst.snapshot());
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// As `fmi2SetFMUstate`.
pub unsafe fn set_fmu_state<M: Fmi2Model>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    let e = &entry::SET_FMU_STATE;
    call::<M>(c, e, |inst| {
        let snap = live_snapshot::<M>(s, e)?;
        inst.restore(&snap.state)
    })
}

/// # Safety
/// As `fmi2FreeFMUstate`; a NULL `s` or `*s` is accepted.
pub unsafe fn free_fmu_state<M: Fmi2Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    let e = &entry::FREE_FMU_STATE;
    call::<M>(c, e, |inst| {
        if s.is_null() || (*s).is_null() {
            return Ok(Status::Ok);
        }
        let p = handles::release(snapshots::<M>(), *s).ok_or_else(|| {
            Failure::error(format!(
                "{}: *FMUstate is not a live state of this FMU (freed already, or never one)",
                e.name
            ))
        })?;
        let snap = Box::from_raw(p as *mut Snapshot<M>);
        let handle = *s as usize;
        if snap.creator == c as usize {
            inst.snapshots.retain(|&h| h != handle);
        } else if let Some(creator) = handles::resolve(instances::<M>(), snap.creator as *const _) {
            // SAFETY: a live instance other than `inst`, so no second borrow of it.
            (*(creator as *mut Instance<M>))
                .snapshots
                .retain(|&h| h != handle);
        }
        drop(snap);
        *s = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// # Safety
/// As `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let e = &entry::SERIALIZED_FMU_STATE_SIZE;
    call::<M>(c, e, |inst| {
        let snap = live_snapshot::<M>(s, e)?;
        if size.is_null() {
            return Err(Failure::error(format!("{}: size is NULL", e.name)));
        }
        *size = state::serialized_size(&snap.state, inst.guid)
            .map_err(|m| Failure::error(format!("{}: {m}", e.name)))?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// As `fmi2SerializeFMUstate`: `bytes` holds `size` bytes, the size
/// `fmi2SerializedFMUstateSize` gave.
pub unsafe fn serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let e = &entry::SERIALIZE_FMU_STATE;
    call::<M>(c, e, |inst| {
        let snap = live_snapshot::<M>(s, e)?;
        let out = out_slice(bytes as *mut u8, size)
            .ok_or_else(|| Failure::error(format!("{}: serializedState is NULL", e.name)))?;
        state::serialize_into(&snap.state, inst.guid, out)
            .map_err(|m| Failure::error(format!("{}: {m}", e.name)))?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// As `fmi2DeSerializeFMUstate`: a new state is made into `*s`. The bytes are judged as
/// strictly as the calls that could have produced them (see [`Instance::validate`]).
pub unsafe fn deserialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    let e = &entry::DESERIALIZE_FMU_STATE;
    call::<M>(c, e, |inst| {
        if s.is_null() {
            return Err(Failure::error(format!("{}: FMUstate is NULL", e.name)));
        }
        let data = in_slice(bytes as *const u8, size)
            .ok_or_else(|| Failure::error(format!("{}: serializedState is NULL", e.name)))?;
        let mut st: InstanceState<M> = state::deserialize(data, inst.guid)
            .map_err(|m| Failure::error(format!("{}: {m}", e.name)))?;
        inst.validate(&st)
            .map_err(|m| Failure::error(format!("{}: the state is refused: {m}", e.name)))?;
        // Outputs are recomputed from the state, never taken from the bytes.
        st.outputs_stale = true;
        *s = adopt(inst, c as usize, st, e.name)?;
        Ok(Status::Ok)
    })
}

// --- unsupported capabilities -------------------------------------------------------------

fn unsupported(function: &str, why: &str) -> Result<Status, Failure> {
    Err(Failure::error(format!("{function}: not supported: {why}")))
}

/// # Safety
/// As `fmi2GetDirectionalDerivative` (unsupported).
pub unsafe fn get_directional_derivative<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    let e = &entry::GET_DIRECTIONAL_DERIVATIVE;
    call::<M>(c, e, |_| {
        unsupported(
            e.name,
            "this FMU provides no directional derivatives (providesDirectionalDerivative = false)",
        )
    })
}

/// # Safety
/// As `fmi2SetRealInputDerivatives` (unsupported).
pub unsafe fn set_real_input_derivatives<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    let e = &entry::SET_REAL_INPUT_DERIVATIVES;
    call::<M>(c, e, |_| {
        unsupported(
            e.name,
            "inputs are held over a step (canInterpolateInputs = false)",
        )
    })
}

/// # Safety
/// As `fmi2GetRealOutputDerivatives` (unsupported).
pub unsafe fn get_real_output_derivatives<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    let e = &entry::GET_REAL_OUTPUT_DERIVATIVES;
    call::<M>(c, e, |_| {
        unsupported(
            e.name,
            "this FMU provides no output derivatives (maxOutputDerivativeOrder = 0)",
        )
    })
}
