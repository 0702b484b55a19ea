//! Unit tests of the layer, driven through its C entry points (`ffi`) as a master would call
//! them, with tiny models: one that integrates, one whose parameters constrain each other, one
//! that panics wherever it is told to.

use std::ffi::CString;
use std::sync::Mutex;

use fmi_sys::fmi2::*;
use serde::{Deserialize, Serialize};

use crate::ffi;
use crate::instance::{FsmState, Instance, Interface};
use crate::model::{DefaultExperiment, Fmi2Model, ModelInfo, Point, StepError, Values};
use crate::state;
use crate::time::{Step, Time};
use crate::variables::{Dependencies, EnumType, ParamBounds, TableBuilder, Vr};

const OK: fmi2Status = fmi2Status_fmi2OK;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

// --- a logger that records what each instance said ----------------------------------------

/// (instance name, message), from fmi-sys's C logger shim through the `log` crate.
static LOGS: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Recorder;

impl log::Log for Recorder {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        LOGS.lock()
            .unwrap()
            .push((r.target().to_string(), r.args().to_string()));
    }
    fn flush(&self) {}
}

fn install_recorder() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        log::set_logger(&Recorder).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
    });
}

// --- models ---------------------------------------------------------------------------------

/// x' = k u, integrated exactly; refuses to step when u > 100 (a discard) and when u < -100
/// (an error); its output is NaN when u = 13.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Integrator {
    x: f64,
    k: f64,
    steps: u32,
}

struct V {
    u: Vr,
    x: Vr,
    k: Vr,
}

static CHOICE: EnumType = EnumType {
    name: "Choice",
    description: "",
    items: &[("a", ""), ("b", "")],
};

const VR_U: u32 = 0;
const VR_X: u32 = 1;
const VR_K: u32 = 2;
const VR_CHOICE: u32 = 3;

impl Fmi2Model for Integrator {
    type Vars = V;
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Integrator",
            model_identifier: "integrator",
            description: "test",
            version: "0",
            guid: "{test-model-without-a-committed-description}",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
            },
        }
    }
    fn declare(t: &mut TableBuilder) -> V {
        let u = t.real_input("u", "N.m", 0.0, 1e6, "");
        let x = t.real_output("x", "rad", Dependencies::None, "");
        let k = t.real_parameter("k", "1/s", 1.0, ParamBounds::Range(0.5, 1e3), "");
        t.enum_parameter("choice", &CHOICE, "");
        V { u, x, k }
    }
    fn instantiate(v: &V, values: &Values, _start: Time) -> Result<Self, String> {
        Ok(Integrator {
            x: 0.0,
            k: values.real(v.k),
            steps: 0,
        })
    }
    fn calculate_outputs(&mut self, v: &V, values: &mut Values, _p: Point) -> Result<(), String> {
        let nan = if values.real(v.u) == 13.0 {
            f64::NAN
        } else {
            0.0
        };
        values.set_real(v.x, self.x + nan);
        Ok(())
    }
    fn do_step(&mut self, v: &V, values: &mut Values, step: Step) -> Result<(), StepError> {
        let u = values.real(v.u);
        if u > 100.0 {
            return Err(StepError::Discard("u too large".into()));
        }
        if u < -100.0 {
            return Err(StepError::Error("u too small".into()));
        }
        self.x += self.k * u * step.h();
        self.steps += 1;
        Ok(())
    }
    fn validate_restored(&self, v: &V, values: &Values, _: Time) -> Result<(), String> {
        if !self.x.is_finite() {
            return Err(format!("x = {} is not finite", self.x));
        }
        if self.k != values.real(v.k) {
            return Err("the model's k differs from the parameter k".into());
        }
        Ok(())
    }
}

/// A model whose parameters constrain each other: `b > a`.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Ordered;

impl Fmi2Model for Ordered {
    type Vars = (Vr, Vr);
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Ordered",
            model_identifier: "ordered",
            ..Integrator::info()
        }
    }
    fn declare(t: &mut TableBuilder) -> (Vr, Vr) {
        (
            t.real_parameter("a", "s", 1.0, ParamBounds::Any, ""),
            t.real_parameter("b", "s", 2.0, ParamBounds::Any, ""),
        )
    }
    fn check_parameters(v: &(Vr, Vr), values: &Values) -> Result<(), String> {
        if values.real(v.1) > values.real(v.0) {
            Ok(())
        } else {
            Err("b must be > a".into())
        }
    }
    fn instantiate(_: &(Vr, Vr), _: &Values, _: Time) -> Result<Self, String> {
        Ok(Ordered)
    }
    fn calculate_outputs(&mut self, _: &(Vr, Vr), _: &mut Values, _: Point) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _: &(Vr, Vr), _: &mut Values, _: Step) -> Result<(), StepError> {
        Ok(())
    }
}

/// Panics in the entry point its parameter `panic_in` names (0: nowhere).
#[derive(Clone, Debug, Deserialize)]
struct Panicky {
    panic_in: i32,
}

const IN_INSTANTIATE: i32 = 1;
const IN_OUTPUTS: i32 = 2;
const IN_STEP: i32 = 3;
const IN_CHECK: i32 = 4;
const IN_SERIALIZE: i32 = 5;
const IN_VALIDATE: i32 = 6;

impl Serialize for Panicky {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        assert!(self.panic_in != IN_SERIALIZE, "panic in serialize");
        s.serialize_i32(self.panic_in)
    }
}

impl Fmi2Model for Panicky {
    type Vars = Vr;
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Panicky",
            model_identifier: "panicky",
            ..Integrator::info()
        }
    }
    fn declare(t: &mut TableBuilder) -> Vr {
        t.real_output("y", "rad", Dependencies::None, "");
        t.integer_parameter("panic_in", 0, 0, 10, "")
    }
    fn check_parameters(v: &Vr, values: &Values) -> Result<(), String> {
        assert!(values.integer(*v) != IN_CHECK, "panic in check_parameters");
        Ok(())
    }
    fn instantiate(v: &Vr, values: &Values, _: Time) -> Result<Self, String> {
        let panic_in = values.integer(*v);
        assert!(panic_in != IN_INSTANTIATE, "panic in instantiate");
        Ok(Panicky { panic_in })
    }
    fn calculate_outputs(&mut self, _: &Vr, _: &mut Values, _: Point) -> Result<(), String> {
        assert!(self.panic_in != IN_OUTPUTS, "panic in calculate_outputs");
        Ok(())
    }
    fn do_step(&mut self, _: &Vr, _: &mut Values, _: Step) -> Result<(), StepError> {
        assert!(self.panic_in != IN_STEP, "panic in do_step");
        Ok(())
    }
    fn validate_restored(&self, _: &Vr, _: &Values, _: Time) -> Result<(), String> {
        assert!(self.panic_in != IN_VALIDATE, "panic in validate_restored");
        Ok(())
    }
}

// --- a minimal master -----------------------------------------------------------------------

/// One instance of `M` driven through the C entry points.
struct Host<M: Fmi2Model> {
    c: fmi2Component,
    name: String,
    guid: &'static str,
    _callbacks: Box<fmi2CallbackFunctions>,
    _model: std::marker::PhantomData<M>,
}

fn callbacks() -> Box<fmi2CallbackFunctions> {
    Box::new(fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    })
}

/// What instance `name` logged, in order.
fn logs_of(name: &str) -> Vec<String> {
    LOGS.lock()
        .unwrap()
        .iter()
        .filter(|(n, _)| n == name)
        .map(|(_, m)| m.clone())
        .collect()
}

impl<M: Fmi2Model> Host<M> {
    /// Instantiated (not initialized), logging off. `name` is unique per test.
    fn new(name: &str) -> Self {
        install_recorder();
        let guid = Interface::<M>::new().guid;
        let cb = callbacks();
        let c = unsafe { instantiate::<M>(name, guid, &cb, false) };
        assert!(!c.is_null(), "instantiate {name}: {:?}", logs_of(name));
        Host {
            c,
            name: name.into(),
            guid,
            _callbacks: cb,
            _model: std::marker::PhantomData,
        }
    }

    fn initialized(name: &str) -> Self {
        let h = Self::new(name);
        h.ok(unsafe { ffi::setup_experiment::<M>(h.c, 0, 0.0, 0.0, 1, 1.0) });
        h.ok(unsafe { ffi::enter_initialization_mode::<M>(h.c) });
        h.ok(unsafe { ffi::exit_initialization_mode::<M>(h.c) });
        h
    }

    fn ok(&self, status: fmi2Status) {
        assert_eq!(status, OK, "{}: {:?}", self.name, self.logs());
    }

    fn logs(&self) -> Vec<String> {
        logs_of(&self.name)
    }

    fn last_log(&self) -> String {
        self.logs().pop().unwrap_or_default()
    }

    /// The instance behind the handle, to look at its state.
    #[allow(clippy::mut_from_ref)]
    fn instance(&self) -> &mut Instance<M> {
        let owner = crate::handles::Owner(crate::instance::model_magic::<M>(
            crate::instance::INSTANCE_MAGIC,
        ));
        let p = crate::handles::resolve(owner, self.c).expect("live");
        unsafe { &mut *(p as *mut Instance<M>) }
    }

    fn set_real(&self, vr: u32, x: f64) -> fmi2Status {
        unsafe { ffi::set_real::<M>(self.c, &vr, 1, &x) }
    }

    fn set_integer(&self, vr: u32, x: i32) -> fmi2Status {
        unsafe { ffi::set_integer::<M>(self.c, &vr, 1, &x) }
    }

    fn get_real(&self, vr: u32) -> Result<f64, fmi2Status> {
        let mut x = f64::NAN;
        match unsafe { ffi::get_real::<M>(self.c, &vr, 1, &mut x) } {
            OK => Ok(x),
            s => Err(s),
        }
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { ffi::do_step::<M>(self.c, t, h, 1) }
    }

    fn time(&self) -> Time {
        self.instance().state.time
    }

    fn fsm(&self) -> FsmState {
        self.instance().state.fsm
    }

    fn serialize(&self) -> Vec<u8> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        self.ok(unsafe { ffi::get_fmu_state::<M>(self.c, &mut s) });
        let mut n = 0usize;
        self.ok(unsafe { ffi::serialized_fmu_state_size::<M>(self.c, s, &mut n) });
        let mut bytes = vec![0u8; n];
        self.ok(unsafe {
            ffi::serialize_fmu_state::<M>(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, n)
        });
        self.ok(unsafe { ffi::free_fmu_state::<M>(self.c, &mut s) });
        bytes
    }

    /// Deserializes and sets the state; the status of the first call that fails.
    fn restore_bytes(&self, bytes: &[u8]) -> fmi2Status {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = unsafe {
            ffi::deserialize_fmu_state::<M>(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        if st != OK {
            return st;
        }
        let st = unsafe { ffi::set_fmu_state::<M>(self.c, s) };
        unsafe { ffi::free_fmu_state::<M>(self.c, &mut s) };
        st
    }
}

impl<M: Fmi2Model> Drop for Host<M> {
    fn drop(&mut self) {
        unsafe { ffi::free_instance::<M>(self.c) }
    }
}

unsafe fn instantiate<M: Fmi2Model>(
    name: &str,
    guid: &str,
    cb: &fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    let name = CString::new(name).unwrap();
    let guid = CString::new(guid).unwrap();
    ffi::instantiate::<M>(
        name.as_ptr(),
        fmi2Type_fmi2CoSimulation,
        guid.as_ptr(),
        std::ptr::null(),
        cb,
        0,
        i32::from(logging_on),
    )
}

/// The serialized state with every f64 `old` in its payload replaced by `new`, checksum
/// redone: what a careful forger, not a bit flip, produces.
fn resealed(bytes: &[u8], old: f64, new: f64) -> Vec<u8> {
    let mut b = bytes.to_vec();
    let pat = old.to_le_bytes();
    let body = b.len() - 8;
    let mut found = false;
    let mut at = 0;
    while at + 8 <= body {
        if b[at..at + 8] == pat {
            b[at..at + 8].copy_from_slice(&new.to_le_bytes());
            found = true;
            at += 8;
        } else {
            at += 1;
        }
    }
    assert!(found, "{old} is in the payload");
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for x in &b[..body] {
        h ^= u64::from(*x);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    b[body..].copy_from_slice(&h.to_le_bytes());
    b
}

// --- the calling sequence -----------------------------------------------------------------

#[test]
fn calling_sequence_is_checked_first_with_the_function_named() {
    let h = Host::<Integrator>::new("seq");
    assert_eq!(h.step(0.0, 0.1), ERROR);
    assert!(
        h.last_log().contains("fmi2DoStep: illegal call sequence"),
        "{:?}",
        h.logs()
    );
    // The state is judged before the arguments: a NULL array in the wrong state is a
    // call-sequence error, not an argument error.
    let st = unsafe { ffi::get_real::<Integrator>(h.c, std::ptr::null(), 1, std::ptr::null_mut()) };
    assert_eq!(st, ERROR);
    assert!(
        h.last_log().contains("fmi2GetReal: illegal call sequence"),
        "{:?}",
        h.logs()
    );
    // Unsupported functions check the state too.
    assert_eq!(
        unsafe { ffi::get_directional_derivative::<Integrator>(h.c) },
        ERROR
    );
    assert!(
        h.last_log().contains("illegal call sequence"),
        "{:?}",
        h.logs()
    );
    assert_eq!(unsafe { ffi::cancel_step::<Integrator>(h.c) }, ERROR);
    assert!(h
        .last_log()
        .contains("fmi2CancelStep: illegal call sequence"));
    assert_eq!(
        unsafe { ffi::exit_initialization_mode::<Integrator>(h.c) },
        ERROR
    );
    h.ok(unsafe { ffi::enter_initialization_mode::<Integrator>(h.c) });
    assert_eq!(
        unsafe { ffi::setup_experiment::<Integrator>(h.c, 0, 0.0, 0.0, 0, 0.0) },
        ERROR
    );
    assert!(h.last_log().contains("fmi2SetupExperiment"));
    h.ok(unsafe { ffi::exit_initialization_mode::<Integrator>(h.c) });
    assert_eq!(h.fsm(), FsmState::StepComplete);
    assert_eq!(
        unsafe { ffi::get_directional_derivative::<Integrator>(h.c) },
        ERROR
    );
    assert!(h.last_log().contains("not supported"), "{:?}", h.logs());
    // A fixed parameter cannot be set after initialization; the refusal changes nothing.
    assert_eq!(h.set_real(VR_K, 5.0), ERROR);
    assert!(
        h.last_log().contains("k is a fixed parameter"),
        "{:?}",
        h.logs()
    );
    assert_eq!(h.fsm(), FsmState::StepComplete);
    h.ok(unsafe { ffi::terminate::<Integrator>(h.c) });
    assert_eq!(h.step(0.0, 0.1), ERROR);
    h.ok(unsafe { ffi::reset::<Integrator>(h.c) });
    assert_eq!(h.fsm(), FsmState::Instantiated);
}

#[test]
fn sets_are_checked_and_all_or_nothing() {
    let h = Host::<Integrator>::new("sets");
    let vrs = [VR_U, VR_K];
    let st = unsafe { ffi::set_real::<Integrator>(h.c, vrs.as_ptr(), 2, [1.0, 0.1].as_ptr()) };
    assert_eq!(st, ERROR);
    assert!(
        h.last_log().contains("k = 0.1: must be >= 0.5"),
        "{:?}",
        h.logs()
    );
    assert_eq!(
        h.instance().state.values.real(0),
        0.0,
        "u was not written either"
    );
    assert_eq!(h.set_real(VR_U, f64::NAN), ERROR);
    // Inputs have declared limits too: a finite but absurd value is refused by name.
    assert_eq!(h.set_real(VR_U, 1e308), ERROR);
    assert!(h.last_log().contains("u = 1e308"), "{:?}", h.logs());
    assert_eq!(h.set_real(VR_X, 1.0), ERROR, "output");
    assert_eq!(h.set_real(VR_CHOICE, 1.0), ERROR, "enum via Real");
    assert_eq!(h.set_integer(VR_CHOICE, 3), ERROR, "no item 3");
    h.ok(h.set_integer(VR_CHOICE, 2));
    assert_eq!(h.set_real(7, 1.0), ERROR);
    assert!(
        h.last_log().contains("unknown value reference 7"),
        "{:?}",
        h.logs()
    );
    // More values than the small-call buffer of old: nothing allocates, all still checked.
    let many_vrs = vec![VR_CHOICE; 100];
    let mut many = vec![1; 100];
    many[99] = 9;
    let st = unsafe { ffi::set_integer::<Integrator>(h.c, many_vrs.as_ptr(), 100, many.as_ptr()) };
    assert_eq!(st, ERROR);
    assert_eq!(h.instance().state.values.integer(VR_CHOICE as usize), 2);
    // No Boolean or String variable: every reference refused.
    let b = 1;
    assert_eq!(
        unsafe { ffi::set_boolean::<Integrator>(h.c, &VR_U, 1, &b) },
        ERROR
    );
}

#[test]
fn related_parameters_are_judged_together_before_anything_is_written() {
    let h = Host::<Ordered>::new("ordered");
    assert_eq!(h.set_real(0, 5.0), ERROR);
    let m = h.last_log();
    assert!(m.contains("b must be > a") && m.contains("a = 5"), "{m}");
    assert_eq!(h.instance().state.values.real(0), 1.0, "nothing written");
    // Both in one call: judged as they will stand, whatever their order.
    let st = unsafe { ffi::set_real::<Ordered>(h.c, [0, 1].as_ptr(), 2, [5.0, 6.0].as_ptr()) };
    h.ok(st);
    let v = &h.instance().state.values;
    assert_eq!((v.real(0), v.real(1)), (5.0, 6.0));
}

// --- handles --------------------------------------------------------------------------------

#[test]
fn freed_double_freed_and_foreign_handles_are_refused_without_touching_memory() {
    install_recorder();
    let guid = Interface::<Integrator>::new().guid;
    let cb = callbacks();
    let c = unsafe { instantiate::<Integrator>("freed", guid, &cb, false) };
    assert!(!c.is_null());
    unsafe {
        ffi::free_instance::<Integrator>(c);
        ffi::free_instance::<Integrator>(c); // harmless
        assert_eq!(ffi::terminate::<Integrator>(c), ERROR);
        assert_eq!(ffi::reset::<Integrator>(c), ERROR);
        // Pointers no registry handed out: never dereferenced.
        for foreign in [0x10usize, 0xdead_beef, usize::MAX, &cb as *const _ as usize] {
            let f = foreign as fmi2Component;
            assert_eq!(ffi::terminate::<Integrator>(f), ERROR);
            assert_eq!(ffi::do_step::<Integrator>(f, 0.0, 1.0, 1), ERROR);
            ffi::free_instance::<Integrator>(f);
        }
        ffi::free_instance::<Integrator>(std::ptr::null_mut());
        // Another model's instance is not one of ours, though the same layer made it.
        let other = Host::<Ordered>::new("other-model");
        assert_eq!(ffi::enter_initialization_mode::<Integrator>(other.c), ERROR);
        assert_eq!(other.fsm(), FsmState::Instantiated, "untouched");
    }
}

#[test]
fn a_stale_handle_does_not_drive_the_instance_made_after_it() {
    install_recorder();
    let guid = Interface::<Integrator>::new().guid;
    let cb = callbacks();
    let stale = unsafe { instantiate::<Integrator>("stale", guid, &cb, false) };
    unsafe { ffi::free_instance::<Integrator>(stale) };
    let fresh: Vec<Host<Integrator>> = (0..50).map(|i| Host::new(&format!("fresh{i}"))).collect();
    unsafe {
        assert_eq!(ffi::enter_initialization_mode::<Integrator>(stale), ERROR);
    }
    assert!(fresh.iter().all(|h| h.fsm() == FsmState::Instantiated));
}

#[test]
fn instantiate_checks_every_argument_before_building_anything() {
    install_recorder();
    let guid = Interface::<Integrator>::new().guid;
    let cb = callbacks();
    unsafe {
        for (name, why) in [("  \t", "blank"), ("", "empty")] {
            assert!(
                instantiate::<Integrator>(name, guid, &cb, false).is_null(),
                "{why}"
            );
        }
        assert!(instantiate::<Integrator>("wrong-guid", "{0}", &cb, false).is_null());
        assert!(logs_of("wrong-guid")
            .last()
            .unwrap()
            .contains("Wrong GUID {0}"));
        let name = CString::new("me").unwrap();
        let g = CString::new(guid).unwrap();
        let no_cb = ffi::instantiate::<Integrator>(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(no_cb.is_null());
        let me = ffi::instantiate::<Integrator>(
            name.as_ptr(),
            fmi2Type_fmi2ModelExchange,
            g.as_ptr(),
            std::ptr::null(),
            &*cb,
            0,
            0,
        );
        assert!(me.is_null());
    }
}

#[test]
fn fmu_states_freed_twice_or_foreign_are_refused_and_freed_with_their_instance() {
    let h = Host::<Integrator>::initialized("states");
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    h.ok(unsafe { ffi::get_fmu_state::<Integrator>(h.c, &mut s) });
    let copy = s;
    h.ok(unsafe { ffi::free_fmu_state::<Integrator>(h.c, &mut s) });
    assert!(s.is_null());
    let mut again = copy;
    assert_eq!(
        unsafe { ffi::free_fmu_state::<Integrator>(h.c, &mut again) },
        ERROR
    );
    assert_eq!(
        unsafe { ffi::set_fmu_state::<Integrator>(h.c, copy) },
        ERROR
    );
    assert!(h.last_log().contains("freed"), "{:?}", h.logs());
    let foreign = 0x10 as fmi2FMUstate;
    assert_eq!(
        unsafe { ffi::set_fmu_state::<Integrator>(h.c, foreign) },
        ERROR
    );
    let mut size = 0;
    assert_eq!(
        unsafe { ffi::serialized_fmu_state_size::<Integrator>(h.c, foreign, &mut size) },
        ERROR
    );
    // An instance handle is not a state handle.
    assert_eq!(
        unsafe { ffi::set_fmu_state::<Integrator>(h.c, h.c as fmi2FMUstate) },
        ERROR
    );
    // States still held when the instance is freed go with it.
    let other = Host::<Integrator>::initialized("states-owner");
    let mut kept: fmi2FMUstate = std::ptr::null_mut();
    other.ok(unsafe { ffi::get_fmu_state::<Integrator>(other.c, &mut kept) });
    drop(other);
    assert_eq!(
        unsafe { ffi::set_fmu_state::<Integrator>(h.c, kept) },
        ERROR
    );
}

#[test]
fn a_state_can_be_set_into_another_instance_of_the_same_fmu() {
    let a = Host::<Integrator>::initialized("clone-a");
    a.ok(a.set_real(VR_U, 2.0));
    a.ok(a.step(0.0, 0.1));
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    a.ok(unsafe { ffi::get_fmu_state::<Integrator>(a.c, &mut s) });
    let b = Host::<Integrator>::initialized("clone-b");
    b.ok(unsafe { ffi::set_fmu_state::<Integrator>(b.c, s) });
    assert_eq!(b.get_real(VR_X).unwrap(), a.get_real(VR_X).unwrap());
    // Freed by the other instance: the maker forgets it.
    let mut s2 = s;
    b.ok(unsafe { ffi::free_fmu_state::<Integrator>(b.c, &mut s2) });
    assert!(a.instance().snapshots.is_empty());
}

// --- panics ---------------------------------------------------------------------------------

#[test]
fn a_panic_in_any_model_function_becomes_a_logged_error_of_that_instance_only() {
    for (where_, name) in [
        (IN_INSTANTIATE, "instantiate"),
        (IN_OUTPUTS, "calculate_outputs"),
        (IN_STEP, "do_step"),
        (IN_CHECK, "check_parameters"),
        (IN_SERIALIZE, "serialize"),
        (IN_VALIDATE, "validate_restored"),
    ] {
        let bystander = Host::<Panicky>::initialized(&format!("bystander-{name}"));
        let h = Host::<Panicky>::new(&format!("panicky-{name}"));
        h.ok(unsafe { ffi::setup_experiment::<Panicky>(h.c, 0, 0.0, 0.0, 0, 0.0) });
        h.ok(unsafe { ffi::enter_initialization_mode::<Panicky>(h.c) });
        let status = match where_ {
            IN_CHECK => h.set_integer(1, IN_CHECK),
            _ => {
                // Set in initialization mode where a panic is not yet triggered.
                h.ok(h.set_integer(1, where_));
                match where_ {
                    IN_INSTANTIATE => unsafe { ffi::exit_initialization_mode::<Panicky>(h.c) },
                    IN_OUTPUTS => h.get_real(0).err().unwrap_or(OK),
                    _ => {
                        h.ok(unsafe { ffi::exit_initialization_mode::<Panicky>(h.c) });
                        match where_ {
                            IN_STEP => h.step(0.0, 0.1),
                            IN_SERIALIZE => {
                                let mut s: fmi2FMUstate = std::ptr::null_mut();
                                h.ok(unsafe { ffi::get_fmu_state::<Panicky>(h.c, &mut s) });
                                let mut n = 0;
                                unsafe { ffi::serialized_fmu_state_size::<Panicky>(h.c, s, &mut n) }
                            }
                            _ => {
                                // A state made while the model was sane, then judged.
                                let bytes = {
                                    let st = &h.instance().state;
                                    state::serialize(st, h.guid).unwrap()
                                };
                                h.restore_bytes(&bytes)
                            }
                        }
                    }
                }
            }
        };
        assert_eq!(status, ERROR, "{name}");
        let m = h.last_log();
        assert!(
            m.contains("internal error") && m.contains(&format!("panic in {name}")),
            "{name}: {m}"
        );
        assert!(m.contains("panicked at"), "the location is logged: {m}");
        assert_eq!(h.fsm(), FsmState::Error, "{name}");
        assert_eq!(
            bystander.fsm(),
            FsmState::StepComplete,
            "{name}: others untouched"
        );
        h.ok(unsafe { ffi::reset::<Panicky>(h.c) });
    }
}

// --- time -----------------------------------------------------------------------------------

#[test]
fn steps_are_added_in_ticks_and_never_drift_at_large_times() {
    let h = Host::<Integrator>::new("drift");
    let start = 2.7e7;
    h.ok(unsafe { ffi::setup_experiment::<Integrator>(h.c, 0, 0.0, start, 0, 0.0) });
    h.ok(unsafe { ffi::enter_initialization_mode::<Integrator>(h.c) });
    h.ok(unsafe { ffi::exit_initialization_mode::<Integrator>(h.c) });
    let mut t = start;
    let t0 = h.time().ticks();
    for k in 1..=2000 {
        h.ok(h.step(t, 1e-4));
        t += 1e-4;
        assert_eq!(h.time().ticks() - t0, k * 100_000, "step {k}");
    }
}

#[test]
fn a_step_of_one_three_hundredth_lands_within_half_a_tick_forever() {
    let h = Host::<Integrator>::new("third");
    h.ok(unsafe { ffi::setup_experiment::<Integrator>(h.c, 0, 0.0, 0.0, 1, 50.0) });
    h.ok(unsafe { ffi::enter_initialization_mode::<Integrator>(h.c) });
    h.ok(unsafe { ffi::exit_initialization_mode::<Integrator>(h.c) });
    let dt = 1.0 / 300.0;
    let mut t = 0.0;
    for k in 1..=15_000i64 {
        h.ok(h.step(t, dt));
        t += dt;
        let exact = k as f64 * 1e9 / 300.0;
        assert!((h.time().ticks() as f64 - exact).abs() <= 0.5, "step {k}");
    }
    assert_eq!(h.time(), Time(50 * 1_000_000_000));
}

#[test]
fn a_step_shorter_than_a_tick_is_accepted_and_lands_on_the_fmus_time() {
    // OMSimulator's way to a 50 s stop time: a float sum of 1 ms steps, then the rest.
    let h = Host::<Integrator>::new("sliver");
    h.ok(unsafe { ffi::setup_experiment::<Integrator>(h.c, 0, 0.0, 0.0, 1, 50.0) });
    h.ok(unsafe { ffi::enter_initialization_mode::<Integrator>(h.c) });
    h.ok(unsafe { ffi::exit_initialization_mode::<Integrator>(h.c) });
    h.ok(h.set_real(VR_U, 1.0));
    let mut t = 0.0;
    for _ in 0..50_000 {
        h.ok(h.step(t, 1e-3));
        t += 1e-3;
    }
    assert_eq!(t, 49.99999999997417, "the float sum falls short");
    let x = h.get_real(VR_X).unwrap();
    h.ok(h.step(t, 50.0 - t));
    assert_eq!(h.time(), Time(50 * 1_000_000_000));
    assert_eq!(h.get_real(VR_X).unwrap(), x, "nothing was integrated");
    // With logging on, the log says so.
    let on = 1;
    h.ok(unsafe { ffi::set_debug_logging::<Integrator>(h.c, on, 0, std::ptr::null()) });
    h.ok(h.step(50.0, 1e-12));
    assert!(h
        .logs()
        .iter()
        .any(|m| m.contains("below the time resolution")));
}

#[test]
fn bad_steps_are_refused_and_change_nothing() {
    let h = Host::<Integrator>::initialized("bad-steps");
    assert_eq!(h.step(0.5, 0.1), ERROR);
    assert!(h.last_log().contains("does not continue"), "{:?}", h.logs());
    for dt in [0.0, -0.1, f64::NAN, f64::INFINITY, 2e9] {
        assert_eq!(h.step(0.0, dt), ERROR, "h = {dt}");
    }
    assert_eq!(h.step(f64::NAN, 0.1), ERROR);
    assert_eq!(h.step(0.0, 1.5), ERROR, "past the stop time");
    assert!(
        h.last_log().contains("past the stop time"),
        "{:?}",
        h.logs()
    );
    assert_eq!(h.time(), Time::ZERO, "refused steps change nothing");
    assert_eq!(h.fsm(), FsmState::StepComplete);
    // Within rounding of the stop time: the step lands on it.
    let mut t = 0.0;
    for _ in 0..10 {
        h.ok(h.step(t, 0.1));
        t += 0.1; // 0.9999999999999999 after ten steps
    }
    assert_eq!(h.time(), Time(1_000_000_000));
}

#[test]
fn discard_and_error_follow_the_standard() {
    let h = Host::<Integrator>::initialized("discard");
    h.ok(h.set_real(VR_U, 1.0));
    h.ok(h.step(0.0, 0.1));
    h.ok(h.set_real(VR_U, 1000.0));
    assert_eq!(h.step(0.1, 0.1), DISCARD);
    assert_eq!(h.fsm(), FsmState::StepFailed);
    let mut last = 0.0;
    h.ok(unsafe {
        ffi::get_real_status::<Integrator>(h.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last)
    });
    assert_eq!(last, 0.1);
    assert_eq!(h.step(0.1, 0.1), ERROR, "no step after a discard");
    // An unknown status kind is an error, not a discard.
    assert_eq!(
        unsafe { ffi::get_real_status::<Integrator>(h.c, 7, &mut last) },
        ERROR
    );
    let j = Host::<Integrator>::initialized("error");
    j.ok(j.set_real(VR_U, -1000.0));
    assert_eq!(j.step(0.0, 0.1), ERROR);
    assert_eq!(j.fsm(), FsmState::Error);
    assert_eq!(j.set_real(VR_U, 0.0), ERROR, "unusable after Error");
    j.ok(unsafe { ffi::reset::<Integrator>(j.c) });
    assert_eq!(j.fsm(), FsmState::Instantiated);
}

#[test]
fn a_non_finite_output_is_never_handed_out_with_ok() {
    let h = Host::<Integrator>::initialized("nan-out");
    h.ok(h.set_real(VR_U, 13.0));
    let mut x = 7.0;
    assert_eq!(
        unsafe { ffi::get_real::<Integrator>(h.c, &VR_X, 1, &mut x) },
        ERROR
    );
    assert_eq!(x, 7.0, "nothing written");
    assert!(h.last_log().contains("x = NaN"), "{:?}", h.logs());
    h.ok(h.set_real(VR_U, 1.0));
    assert_eq!(h.get_real(VR_X), Ok(0.0), "usable again");
}

// --- logging --------------------------------------------------------------------------------

#[test]
fn debug_logging_with_no_category_switches_every_one_and_reset_restores_it() {
    let h = Host::<Integrator>::new("logging");
    h.ok(unsafe { ffi::set_debug_logging::<Integrator>(h.c, 1, 0, std::ptr::null()) });
    h.ok(unsafe { ffi::enter_initialization_mode::<Integrator>(h.c) });
    assert!(
        h.logs().iter().any(|m| m == "fmi2EnterInitializationMode"),
        "the call trace too"
    );
    h.ok(unsafe { ffi::reset::<Integrator>(h.c) });
    let n = h.logs().len();
    h.ok(unsafe { ffi::enter_initialization_mode::<Integrator>(h.c) });
    assert_eq!(
        h.logs().len(),
        n,
        "loggingOn was false: Reset switched logging off again"
    );
    let bad = [CString::new("logNothing").unwrap()];
    let ptrs = [bad[0].as_ptr()];
    assert_eq!(
        unsafe { ffi::set_debug_logging::<Integrator>(h.c, 1, 1, ptrs.as_ptr()) },
        ERROR
    );
    assert!(
        h.last_log().contains("unknown log category"),
        "{:?}",
        h.logs()
    );
}

// --- FMU state ------------------------------------------------------------------------------

#[test]
fn serialized_state_round_trips_bit_exactly_and_its_size_is_exact() {
    let h = Host::<Integrator>::initialized("round-trip");
    h.ok(h.set_real(VR_U, 2.0));
    h.ok(h.step(0.0, 0.1));
    let bytes = h.serialize();
    assert_eq!(
        bytes.len(),
        state::serialized_size(&h.instance().state, h.guid).unwrap()
    );
    h.ok(h.step(0.1, 0.1));
    let after_two = h.get_real(VR_X).unwrap();
    h.ok(h.restore_bytes(&bytes));
    assert_eq!(h.time(), Time(100_000_000));
    h.ok(h.step(0.1, 0.1));
    assert_eq!(
        h.get_real(VR_X).unwrap().to_bits(),
        after_two.to_bits(),
        "bit-exact replay"
    );
    // A buffer of the wrong size is refused.
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    h.ok(unsafe { ffi::get_fmu_state::<Integrator>(h.c, &mut s) });
    let mut short = vec![0u8; bytes.len() - 1];
    let st = unsafe {
        ffi::serialize_fmu_state::<Integrator>(
            h.c,
            s,
            short.as_mut_ptr() as *mut fmi2Byte,
            short.len(),
        )
    };
    assert_eq!(st, ERROR);
    assert!(h.last_log().contains("the state takes"), "{:?}", h.logs());
    // Getting into an existing state reuses it.
    let before = s;
    h.ok(unsafe { ffi::get_fmu_state::<Integrator>(h.c, &mut s) });
    assert_eq!(s, before);
    h.ok(unsafe { ffi::free_fmu_state::<Integrator>(h.c, &mut s) });
}

#[test]
fn foreign_or_damaged_bytes_are_refused_with_the_reason() {
    let h = Host::<Integrator>::initialized("damaged");
    let bytes = h.serialize();
    let refuse = |b: &[u8], why: &str| {
        let e = state::deserialize::<Integrator>(b, h.guid).unwrap_err();
        assert!(e.contains(why), "expected {why:?} in {e:?}");
    };
    let mut wrong_magic = bytes.clone();
    wrong_magic[0] ^= 1;
    refuse(&wrong_magic, "magic");
    let mut wrong_version = bytes.clone();
    wrong_version[8] = 9;
    refuse(&wrong_version, "version");
    refuse(&bytes[..bytes.len() - 3], "size");
    let mut longer = bytes.clone();
    longer.push(0);
    refuse(&longer, "size");
    let mut flipped = bytes.clone();
    let n = flipped.len();
    flipped[n - 12] ^= 0x40;
    refuse(&flipped, "checksum");
    let e = state::deserialize::<Integrator>(&bytes, "{another-guid}").unwrap_err();
    assert!(e.contains("another FMU"), "{e}");
    // A payload length near 2^64 must not overflow the size arithmetic.
    let glen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    for plen in [u64::MAX, u64::MAX - 7, 1 << 63] {
        let mut huge = bytes.clone();
        huge[16 + glen..24 + glen].copy_from_slice(&plen.to_le_bytes());
        refuse(&huge, "wrong size");
    }
    // Through the C API the refusal leaves the instance as it was.
    assert_eq!(h.restore_bytes(&wrong_magic), ERROR);
    assert_eq!(h.fsm(), FsmState::StepComplete);
}

#[test]
fn a_resealed_state_is_judged_as_strictly_as_a_set() {
    let h = Host::<Integrator>::new("resealed");
    h.ok(unsafe { ffi::setup_experiment::<Integrator>(h.c, 0, 0.0, 0.0, 0, 0.0) });
    h.ok(unsafe { ffi::enter_initialization_mode::<Integrator>(h.c) });
    h.ok(h.set_real(VR_K, 0.7654321));
    h.ok(unsafe { ffi::exit_initialization_mode::<Integrator>(h.c) });
    h.ok(h.set_real(VR_U, 0.123456789));
    h.ok(h.step(0.0, 0.1));
    let bytes = h.serialize();
    let x_before = h.get_real(VR_X).unwrap();
    // A parameter out of its bounds, a non-finite input, a model state that is not finite.
    for (old, new, names) in [
        (0.7654321, 0.1, "k = 0.1"),
        (0.123456789, f64::NAN, "u = NaN"),
        (0.123456789, f64::INFINITY, "u = inf"),
        (x_before, f64::NAN, "x = NaN"),
    ] {
        let forged = resealed(&bytes, old, new);
        assert_eq!(h.restore_bytes(&forged), ERROR, "{names}");
        let m = h.last_log();
        assert!(
            m.contains("the state is refused") && m.contains(names),
            "{names}: {m}"
        );
        assert_eq!(h.get_real(VR_X).unwrap(), x_before, "unchanged");
        assert_eq!(h.fsm(), FsmState::StepComplete, "still usable");
    }
    h.ok(h.restore_bytes(&bytes));
}

#[test]
fn states_of_the_whole_calling_sequence_restore() {
    // A state taken in each calling-sequence state restores into a fresh instance.
    let h = Host::<Integrator>::new("each-state");
    let instantiated = h.serialize();
    h.ok(unsafe { ffi::setup_experiment::<Integrator>(h.c, 0, 0.0, 0.0, 0, 0.0) });
    h.ok(unsafe { ffi::enter_initialization_mode::<Integrator>(h.c) });
    let init = h.serialize();
    h.ok(unsafe { ffi::exit_initialization_mode::<Integrator>(h.c) });
    let complete = h.serialize();
    let g = Host::<Integrator>::new("each-state-2");
    for (b, fsm) in [
        (&instantiated, FsmState::Instantiated),
        (&init, FsmState::InitializationMode),
        (&complete, FsmState::StepComplete),
    ] {
        g.ok(g.restore_bytes(b));
        assert_eq!(g.fsm(), fsm);
    }
}

// --- several instances ------------------------------------------------------------------------

#[test]
fn instances_on_two_threads_compute_what_they_compute_alone() {
    fn run(name: &str, u: f64) -> Vec<u64> {
        let h = Host::<Integrator>::initialized(name);
        h.ok(h.set_real(VR_U, u));
        let mut t = 0.0;
        (0..10)
            .map(|_| {
                h.ok(h.step(t, 0.1));
                t += 0.1;
                h.get_real(VR_X).unwrap().to_bits()
            })
            .collect()
    }
    let u = |i: usize| i as f64 + 0.5;
    let alone: Vec<Vec<u64>> = (0..16).map(|i| run(&format!("alone{i}"), u(i))).collect();
    let threads: Vec<_> = (0..2)
        .map(|t| {
            std::thread::spawn(move || {
                (0..8)
                    .map(|i| run(&format!("thread{t}-{i}"), u(t * 8 + i)))
                    .collect::<Vec<_>>()
            })
        })
        .collect();
    let together: Vec<Vec<u64>> = threads
        .into_iter()
        .flat_map(|t| t.join().unwrap())
        .collect();
    assert_eq!(alone, together);
}

#[test]
fn the_handle_registry_is_the_only_thing_instances_share() {
    // Interleaved calls on many instances: each keeps its own values.
    let hosts: Vec<Host<Integrator>> = (0..8)
        .map(|i| Host::initialized(&format!("share{i}")))
        .collect();
    for (i, h) in hosts.iter().enumerate() {
        h.ok(h.set_real(VR_U, i as f64 * 2.0));
    }
    for h in &hosts {
        h.ok(h.step(0.0, 0.1));
    }
    for (i, h) in hosts.iter().enumerate() {
        assert_eq!(h.get_real(VR_X).unwrap(), i as f64 * 2.0 * 0.1);
    }
}

/// A model with an on-demand output: `y = x`, `z = 2 x + u` on demand, counting its
/// on-demand calculations.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct OnDemand {
    x: f64,
    on_demand_calls: u32,
}

impl Fmi2Model for OnDemand {
    type Vars = (Vr, Vr, Vr);
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "OnDemand",
            model_identifier: "on_demand",
            ..Integrator::info()
        }
    }
    fn declare(t: &mut TableBuilder) -> (Vr, Vr, Vr) {
        let u = t.real_input("u", "", 0.0, 1e6, "");
        let y = t.real_output("y", "", Dependencies::None, "");
        let z = t.real_output("z", "", Dependencies::AllInputs, "");
        t.on_demand(&[z]);
        (u, y, z)
    }
    fn instantiate(_: &Self::Vars, _: &Values, _: Time) -> Result<Self, String> {
        Ok(OnDemand {
            x: 1.0,
            on_demand_calls: 0,
        })
    }
    fn calculate_outputs(
        &mut self,
        v: &Self::Vars,
        values: &mut Values,
        _: Point,
    ) -> Result<(), String> {
        values.set_real(v.1, self.x);
        Ok(())
    }
    fn calculate_on_demand_outputs(
        &mut self,
        v: &Self::Vars,
        values: &mut Values,
        _: Point,
    ) -> Result<(), String> {
        self.on_demand_calls += 1;
        values.set_real(v.2, 2.0 * self.x + values.real(v.0));
        Ok(())
    }
    fn do_step(&mut self, _: &Self::Vars, _: &mut Values, _: Step) -> Result<(), StepError> {
        self.x += 1.0;
        Ok(())
    }
}

#[test]
fn on_demand_outputs_are_calculated_when_asked_for_and_always_current() {
    let h = Host::<OnDemand>::initialized("on-demand");
    let calls = || h.instance().state.model.as_ref().unwrap().on_demand_calls;
    let (u, y, z) = (0, 1, 2);
    assert_eq!(h.get_real(y), Ok(1.0));
    assert_eq!(
        calls(),
        0,
        "a read of the other outputs does not compute them"
    );
    assert_eq!(h.get_real(z), Ok(2.0));
    assert_eq!(h.get_real(z), Ok(2.0));
    assert_eq!(calls(), 1, "computed once per point");
    h.ok(h.set_real(u, 0.5));
    assert_eq!(h.get_real(z), Ok(2.5), "a set makes them stale");
    h.ok(h.step(0.0, 0.1));
    assert_eq!(h.get_real(y), Ok(2.0));
    assert_eq!(h.get_real(z), Ok(4.5), "a step makes them stale");
    assert_eq!(calls(), 3);
    // A state read back computes them again, to the same bits.
    let mut st: crate::sys::fmi2FMUstate = std::ptr::null_mut();
    h.ok(unsafe { ffi::get_fmu_state::<OnDemand>(h.c, &mut st) });
    h.ok(h.step(0.1, 0.1));
    assert_eq!(h.get_real(z), Ok(6.5));
    h.ok(unsafe { ffi::set_fmu_state::<OnDemand>(h.c, st) });
    assert_eq!(h.get_real(z), Ok(4.5));
    h.ok(unsafe { ffi::free_fmu_state::<OnDemand>(h.c, &mut st) });
}

#[test]
fn the_packed_check_of_a_set_accepts_exactly_what_the_table_accepts() {
    static ITEMS: EnumType = EnumType {
        name: "Three",
        description: "",
        items: &[("a", ""), ("b", ""), ("c", "")],
    };
    let mut b = TableBuilder::new();
    b.real_input("u", "", 0.0, 1e6, "");
    b.real_parameter("any", "", 1.0, ParamBounds::Any, "");
    b.real_parameter("range", "", 1.0, ParamBounds::Range(0.5, 1e3), "");
    b.integer_parameter("n", 3, 1, 10, "");
    b.enum_parameter("e", &ITEMS, "");
    let t = b.finish();
    let reals = [
        0.0,
        -0.0,
        0.5,
        0.4999999999999999,
        1e3,
        1e3 + 1e-9,
        1e6,
        -1e6,
        1e6 + 1.0,
        1e308,
        f64::MAX,
        f64::MIN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        5e-324,
    ];
    let integers = [i32::MIN, -1, 0, 1, 2, 3, 4, 10, 11, i32::MAX].map(f64::from);
    for (vr, var) in t.variables.iter().enumerate() {
        let slot = t.slot(vr as u32).unwrap();
        assert!(
            slot.settable(false)
                && (slot.role == crate::variables::Role::Input) == slot.settable(true)
        );
        let values: &[f64] = if slot.access == crate::variables::Access::Real {
            &reals
        } else {
            &integers
        };
        for &x in values {
            assert_eq!(
                slot.accepts(x),
                t.check_value(var, x).is_ok(),
                "{} = {x}",
                var.name
            );
        }
    }
}
