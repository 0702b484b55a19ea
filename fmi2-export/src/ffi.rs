//! The C side of the layer: pointer checks, panic containment, logging of every refusal, and
//! translation to [`Instance`]. [`export_fmu!`](crate::export_fmu) instantiates these generic
//! functions for one model as the 34 `fmi2*` symbols.

use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

use crate::instance::{allowed, model_magic, Failure, Instance, InstanceState, INSTANCE_MAGIC};
use crate::logging::{
    log_without_instance, Logger, Status, CAT_CALLS, CAT_DISCARD, CAT_ERROR, CAT_EVENTS,
    CAT_WARNING,
};
use crate::model::Fmi2Model;
use crate::resource::parse_resource_location;
use crate::state;
use crate::variables::Access;

const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// A snapshot behind an `fmi2FMUstate`.
#[repr(C)]
pub struct Snapshot<M: Fmi2Model> {
    magic: u64,
    state: InstanceState<M>,
}

const SNAPSHOT_MAGIC: u64 = 0x464d_4932_534e_4150; // "FMI2SNAP"

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Resolves `c` to a live instance, or `None` for NULL or a pointer that is not one of ours
/// (the magic is per model: another FMU's instance is not one of ours).
unsafe fn instance<'a, M: Fmi2Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    let inst = c as *mut Instance<M>;
    // SAFETY: non-null; the magic is the first field of a repr(C) struct, so reading it is
    // the least we can touch to tell a live instance from a freed one.
    if (*inst).magic != model_magic::<M>(INSTANCE_MAGIC) {
        return None;
    }
    Some(&mut *inst)
}

/// Runs one call on an instance: NULL and foreign handles refused, panics caught (the
/// instance then moves to Error), every failure logged with its reason.
unsafe fn call<M: Fmi2Model>(
    c: fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Result<Status, Failure>,
) -> fmi2Status {
    let Some(inst) = instance::<M>(c) else {
        return ERROR;
    };
    if inst.logger.tracing() {
        inst.logger.log(Status::Ok, CAT_CALLS, function);
    }
    let ptr: *mut Instance<M> = inst;
    match catch_unwind(AssertUnwindSafe(|| f(&mut *ptr))) {
        Ok(Ok(s)) => s.code(),
        Ok(Err(fail)) => {
            let cat = match fail.status {
                Status::Discard => CAT_DISCARD,
                _ => CAT_ERROR,
            };
            (*ptr).logger.log(fail.status, cat, &fail.message);
            fail.status.code()
        }
        Err(p) => {
            let inst = &mut *ptr;
            let msg = inst.fail(format!(
                "{function}: internal error (a panic was caught at the FMI boundary: {}); \
                 the instance is now in the Error state",
                panic_message(p.as_ref())
            ));
            inst.logger.error(&msg.message);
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
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str(instance_name).unwrap_or("");
        let shown = if name.is_empty() { "?" } else { name };
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let f = &*functions;
        if f.logger.is_none() {
            return std::ptr::null_mut();
        }
        let refuse = |msg: String| {
            log_without_instance(functions, shown, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        if instance_name.is_null() {
            return refuse("instanceName is NULL".into());
        }
        if name.is_empty() {
            return refuse("instanceName is empty (or not UTF-8)".into());
        }
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return refuse(format!(
                "fmuType = {fmu_type}: {} is a co-simulation FMU only (fmi2CoSimulation = 1)",
                M::info().model_name
            ));
        }
        let logger = Logger::new(f.logger, f.componentEnvironment, name, logging_on != 0);
        let inst = Box::new(Instance::<M>::new(logger));
        match c_str(guid) {
            None => return refuse("fmuGUID is NULL or not UTF-8".into()),
            Some(g) if g != inst.guid => {
                return refuse(format!(
                    "Wrong GUID {g}: this binary is {} {}; the modelDescription.xml does not \
                     belong to it",
                    M::info().model_name,
                    inst.guid
                ))
            }
            Some(_) => {}
        }
        match parse_resource_location(c_str(resource_location)) {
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
        Box::into_raw(inst) as fmi2Component
    }));
    match result {
        Ok(c) => c,
        Err(p) => {
            log_without_instance(
                functions,
                "?",
                &format!(
                    "fmi2Instantiate: internal error: {}",
                    panic_message(p.as_ref())
                ),
            );
            std::ptr::null_mut()
        }
    }
}

/// # Safety
/// `c` is NULL or a component returned by `fmi2Instantiate` of this FMU.
pub unsafe fn free_instance<M: Fmi2Model>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(inst) = instance::<M>(c) {
            inst.magic = 0;
            drop(Box::from_raw(inst as *mut Instance<M>));
        }
    }));
}

/// # Safety
/// As `fmi2SetDebugLogging`.
pub unsafe fn set_debug_logging<M: Fmi2Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2SetDebugLogging", |inst| {
        inst.check_state("fmi2SetDebugLogging", allowed::ANY)?;
        let on = on != 0;
        if n == 0 {
            inst.logger.set_all(on);
            return Ok(Status::Ok);
        }
        let cats = in_slice(categories, n).ok_or_else(|| {
            Failure::error(format!(
                "fmi2SetDebugLogging: categories is NULL but nCategories = {n}"
            ))
        })?;
        let mut names = Vec::with_capacity(n);
        for (i, &p) in cats.iter().enumerate() {
            let name = c_str(p).ok_or_else(|| {
                Failure::error(format!(
                    "fmi2SetDebugLogging: categories[{i}] is NULL or not UTF-8"
                ))
            })?;
            if !crate::logging::CATEGORIES.iter().any(|(n, _)| *n == name) {
                return Err(Failure::error(format!(
                    "fmi2SetDebugLogging: unknown log category {name:?} (declared: {})",
                    crate::logging::CATEGORIES
                        .iter()
                        .map(|(n, _)| *n)
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
            names.push(name);
        }
        for name in names {
            inst.logger.set_category(name, on);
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
    call::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(start, (stop_defined != 0).then_some(stop))
    })
}

/// # Safety
/// `c` as returned by `fmi2Instantiate`, or NULL.
pub unsafe fn enter_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode()
    })
}

/// # Safety
/// `c` as returned by `fmi2Instantiate`, or NULL.
pub unsafe fn exit_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

/// # Safety
/// `c` as returned by `fmi2Instantiate`, or NULL.
pub unsafe fn terminate<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Terminate", |i| i.terminate())
}

/// # Safety
/// `c` as returned by `fmi2Instantiate`, or NULL.
pub unsafe fn reset<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Reset", |i| i.reset())
}

/// # Safety
/// As `fmi2GetReal`.
pub unsafe fn get_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetReal";
    call::<M>(c, F, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(F, "vr", nvr))?;
        let out = out_slice(value, nvr).ok_or_else(|| null_arg(F, "value", nvr))?;
        inst.get(F, Access::Real, vrs, |i, x| out[i] = x)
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
    const F: &str = "fmi2GetInteger";
    call::<M>(c, F, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(F, "vr", nvr))?;
        let out = out_slice(value, nvr).ok_or_else(|| null_arg(F, "value", nvr))?;
        inst.get(F, Access::Integer, vrs, |i, x| out[i] = x as fmi2Integer)
    })
}

/// # Safety
/// As `fmi2GetBoolean`.
pub unsafe fn get_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBoolean";
    call::<M>(c, F, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(F, "vr", nvr))?;
        let out = out_slice(value, nvr).ok_or_else(|| null_arg(F, "value", nvr))?;
        inst.get(F, Access::Boolean, vrs, |i, x| {
            out[i] = fmi2Boolean::from(x != 0.0)
        })
    })
}

/// # Safety
/// As `fmi2GetString`. These models have no String variable.
pub unsafe fn get_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetString";
    call::<M>(c, F, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(F, "vr", nvr))?;
        let _ = out_slice(value, nvr).ok_or_else(|| null_arg(F, "value", nvr))?;
        inst.get(F, Access::String, vrs, |_, _| {})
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
    const F: &str = "fmi2SetReal";
    call::<M>(c, F, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(F, "vr", nvr))?;
        let vals = in_slice(value, nvr).ok_or_else(|| null_arg(F, "value", nvr))?;
        inst.set(F, Access::Real, vrs, vals)
    })
}

/// Converts integer-like values without allocating for the common small calls.
fn with_f64s<T: Copy>(
    vals: &[T],
    conv: impl Fn(T) -> f64,
    f: impl FnOnce(&[f64]) -> Result<Status, Failure>,
) -> Result<Status, Failure> {
    const SMALL: usize = 64;
    if vals.len() <= SMALL {
        let mut buf = [0.0; SMALL];
        for (b, v) in buf.iter_mut().zip(vals) {
            *b = conv(*v);
        }
        f(&buf[..vals.len()])
    } else {
        let v: Vec<f64> = vals.iter().map(|x| conv(*x)).collect();
        f(&v)
    }
}

/// # Safety
/// As `fmi2SetInteger`.
pub unsafe fn set_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2SetInteger";
    call::<M>(c, F, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(F, "vr", nvr))?;
        let vals = in_slice(value, nvr).ok_or_else(|| null_arg(F, "value", nvr))?;
        with_f64s(vals, f64::from, |v| inst.set(F, Access::Integer, vrs, v))
    })
}

/// # Safety
/// As `fmi2SetBoolean`.
pub unsafe fn set_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2SetBoolean";
    call::<M>(c, F, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(F, "vr", nvr))?;
        let vals = in_slice(value, nvr).ok_or_else(|| null_arg(F, "value", nvr))?;
        with_f64s(
            vals,
            |b| f64::from(u8::from(b != 0)),
            |v| inst.set(F, Access::Boolean, vrs, v),
        )
    })
}

/// # Safety
/// As `fmi2SetString`. These models have no String variable.
pub unsafe fn set_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    call::<M>(c, F, |inst| {
        let vrs = in_slice(vr, nvr).ok_or_else(|| null_arg(F, "vr", nvr))?;
        let _ = in_slice(value, nvr).ok_or_else(|| null_arg(F, "value", nvr))?;
        inst.set(F, Access::String, vrs, &[])
    })
}

/// # Safety
/// As `fmi2DoStep`.
pub unsafe fn do_step<M: Fmi2Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_state_prior: fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2DoStep", |inst| {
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
/// `c` as returned by `fmi2Instantiate`, or NULL.
pub unsafe fn cancel_step<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2CancelStep", |_| {
        Err(Failure::error(
            "fmi2CancelStep: illegal call sequence: no step is pending; this FMU steps \
             synchronously (canRunAsynchronuously = false)",
        ))
    })
}

/// # Safety
/// As `fmi2GetStatus`.
pub unsafe fn get_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_query::<M, _>(c, "fmi2GetStatus", kind, value, |_| None)
}

/// # Safety
/// As `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is supported.
pub unsafe fn get_real_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_query::<M, _>(c, "fmi2GetRealStatus", kind, value, |inst| {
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
    status_query::<M, _>(c, "fmi2GetIntegerStatus", kind, value, |_| None)
}

/// # Safety
/// As `fmi2GetBooleanStatus`: `fmi2Terminated` is supported.
pub unsafe fn get_boolean_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_query::<M, _>(c, "fmi2GetBooleanStatus", kind, value, |inst| {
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
    status_query::<M, _>(c, "fmi2GetStringStatus", kind, value, |_| None)
}

unsafe fn status_query<M: Fmi2Model, T>(
    c: fmi2Component,
    function: &'static str,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>) -> Option<T>,
) -> fmi2Status {
    call::<M>(c, function, |inst| {
        inst.check_state(function, allowed::STATUS)?;
        if value.is_null() {
            return Err(Failure::error(format!("{function}: value is NULL")));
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
                        "{function}: status kind {kind} is not available (no asynchronous step)"
                    ),
                );
                Ok(Status::Discard)
            }
        }
    })
}

/// # Safety
/// As `fmi2GetFMUstate`: `*s` is NULL (a new snapshot is made) or a snapshot of this FMU.
pub unsafe fn get_fmu_state<M: Fmi2Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    call::<M>(c, F, |inst| {
        inst.check_state(F, allowed::ANY)?;
        if s.is_null() {
            return Err(Failure::error(format!("{F}: FMUstate is NULL")));
        }
        if (*s).is_null() {
            let snap = Box::new(Snapshot {
                magic: model_magic::<M>(SNAPSHOT_MAGIC),
                state: inst.snapshot().clone(),
            });
            *s = Box::into_raw(snap) as fmi2FMUstate;
        } else {
            let snap = snapshot::<M>(*s).ok_or_else(|| {
                Failure::error(format!("{F}: *FMUstate is not a state of this FMU"))
            })?;
            snap.state.clone_from(inst.snapshot());
        }
        Ok(Status::Ok)
    })
}

unsafe fn snapshot<'a, M: Fmi2Model>(s: fmi2FMUstate) -> Option<&'a mut Snapshot<M>> {
    if s.is_null() {
        return None;
    }
    let p = s as *mut Snapshot<M>;
    ((*p).magic == model_magic::<M>(SNAPSHOT_MAGIC)).then(|| &mut *p)
}

/// # Safety
/// As `fmi2SetFMUstate`.
pub unsafe fn set_fmu_state<M: Fmi2Model>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    call::<M>(c, F, |inst| {
        inst.check_state(F, allowed::ANY)?;
        let snap = snapshot::<M>(s).ok_or_else(|| {
            Failure::error(format!("{F}: FMUstate is NULL or not a state of this FMU"))
        })?;
        inst.restore(&snap.state)
    })
}

/// # Safety
/// As `fmi2FreeFMUstate`; a NULL `s` or `*s` is accepted.
pub unsafe fn free_fmu_state<M: Fmi2Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    call::<M>(c, F, |_| {
        if s.is_null() || (*s).is_null() {
            return Ok(Status::Ok);
        }
        let snap = snapshot::<M>(*s)
            .ok_or_else(|| Failure::error(format!("{F}: *FMUstate is not a state of this FMU")))?;
        snap.magic = 0;
        drop(Box::from_raw(snap as *mut Snapshot<M>));
        *s = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

fn serialized<M: Fmi2Model>(
    inst: &Instance<M>,
    s: fmi2FMUstate,
    f: &str,
) -> Result<Vec<u8>, Failure> {
    // SAFETY: the handle is checked by its magic before use.
    let snap = unsafe { snapshot::<M>(s) }.ok_or_else(|| {
        Failure::error(format!("{f}: FMUstate is NULL or not a state of this FMU"))
    })?;
    state::serialize(&snap.state, &inst.guid).map_err(|e| Failure::error(format!("{f}: {e}")))
}

/// # Safety
/// As `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    call::<M>(c, F, |inst| {
        inst.check_state(F, allowed::ANY)?;
        if size.is_null() {
            return Err(Failure::error(format!("{F}: size is NULL")));
        }
        *size = serialized(inst, s, F)?.len();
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
    const F: &str = "fmi2SerializeFMUstate";
    call::<M>(c, F, |inst| {
        inst.check_state(F, allowed::ANY)?;
        let data = serialized(inst, s, F)?;
        if data.len() != size {
            return Err(Failure::error(format!(
                "{F}: size = {size}, but the state takes {} bytes (fmi2SerializedFMUstateSize)",
                data.len()
            )));
        }
        let out = out_slice(bytes as *mut u8, size)
            .ok_or_else(|| Failure::error(format!("{F}: serializedState is NULL")))?;
        out.copy_from_slice(&data);
        Ok(Status::Ok)
    })
}

/// # Safety
/// As `fmi2DeSerializeFMUstate`: a new snapshot is allocated into `*s`.
pub unsafe fn deserialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    call::<M>(c, F, |inst| {
        inst.check_state(F, allowed::ANY)?;
        if s.is_null() {
            return Err(Failure::error(format!("{F}: FMUstate is NULL")));
        }
        let data = in_slice(bytes as *const u8, size)
            .ok_or_else(|| Failure::error(format!("{F}: serializedState is NULL")))?;
        let st: InstanceState<M> = state::deserialize(data, &inst.guid)
            .map_err(|e| Failure::error(format!("{F}: {e}")))?;
        if st.values.len() != inst.table.len() {
            return Err(Failure::error(format!(
                "{F}: the state holds {} values, this FMU has {} variables",
                st.values.len(),
                inst.table.len()
            )));
        }
        *s = Box::into_raw(Box::new(Snapshot {
            magic: model_magic::<M>(SNAPSHOT_MAGIC),
            state: st,
        })) as fmi2FMUstate;
        Ok(Status::Ok)
    })
}

fn unsupported(function: &str, why: &str) -> Result<Status, Failure> {
    Err(Failure::error(format!("{function}: not supported: {why}")))
}

/// # Safety
/// As `fmi2GetDirectionalDerivative` (unsupported).
pub unsafe fn get_directional_derivative<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2GetDirectionalDerivative", |_| {
        unsupported(
            "fmi2GetDirectionalDerivative",
            "this FMU provides no directional derivatives (providesDirectionalDerivative = false)",
        )
    })
}

/// # Safety
/// As `fmi2SetRealInputDerivatives` (unsupported).
pub unsafe fn set_real_input_derivatives<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2SetRealInputDerivatives", |_| {
        unsupported(
            "fmi2SetRealInputDerivatives",
            "inputs are held over a step (canInterpolateInputs = false)",
        )
    })
}

/// # Safety
/// As `fmi2GetRealOutputDerivatives` (unsupported).
pub unsafe fn get_real_output_derivatives<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2GetRealOutputDerivatives", |_| {
        unsupported(
            "fmi2GetRealOutputDerivatives",
            "this FMU provides no output derivatives (maxOutputDerivativeOrder = 0)",
        )
    })
}
