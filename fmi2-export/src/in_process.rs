//! Drives a model in-process through the same C entry code its exported `fmi2*` symbols run
//! (pointer checks, panic containment, state machine, value checks), for benchmarks that want
//! the real per-call cost without loading a shared library. Tests of the FMU as a user sees it
//! load the packaged `.fmu` instead.

use std::ffi::CString;

use fmi_sys::fmi2::{
    fmi2CallbackFunctions, fmi2Component, fmi2Status, fmi2Status_fmi2OK, fmi2Type_fmi2CoSimulation,
    fmi2ValueReference,
};

use crate::ffi;
use crate::instance::Interface;
use crate::model::Fmi2Model;
use crate::variables::VariableTable;

/// One initialized instance of `M`, freed on drop.
pub struct InProcess<M: Fmi2Model> {
    c: fmi2Component,
    table: VariableTable,
    // The layer copies the callbacks, but keep them alive with the instance all the same.
    _callbacks: Box<fmi2CallbackFunctions>,
    _model: std::marker::PhantomData<M>,
}

/// Panics with the function's name unless the status is fmi2OK.
pub fn check(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2OK, "{what} returned status {status}");
}

impl<M: Fmi2Model> InProcess<M> {
    /// Instantiates (logging off, fmi-sys's C logger shim as the callback), sets up from t = 0
    /// without a stop time, applies the Real and Integer start values given by name, and
    /// leaves initialization mode.
    pub fn new(reals: &[(&str, f64)], integers: &[(&str, i32)]) -> Self {
        let Interface { table, guid, .. } = Interface::<M>::new();
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let name = CString::new(M::info().model_identifier).expect("identifier has no NUL");
        let guid = CString::new(guid).expect("GUID has no NUL");
        // SAFETY: every pointer is valid for the call; the callbacks outlive the instance.
        let c = unsafe {
            ffi::instantiate::<M>(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        let me = InProcess {
            c,
            table,
            _callbacks: callbacks,
            _model: std::marker::PhantomData,
        };
        // SAFETY: a live instance; each array holds the count passed.
        unsafe {
            check(
                ffi::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
                "fmi2SetupExperiment",
            );
            check(
                ffi::enter_initialization_mode::<M>(c),
                "fmi2EnterInitializationMode",
            );
            for (n, v) in reals {
                check(
                    ffi::set_real::<M>(c, &me.vr(n), 1, v),
                    &format!("fmi2SetReal({n})"),
                );
            }
            for (n, v) in integers {
                check(
                    ffi::set_integer::<M>(c, &me.vr(n), 1, v),
                    &format!("fmi2SetInteger({n})"),
                );
            }
            check(
                ffi::exit_initialization_mode::<M>(c),
                "fmi2ExitInitializationMode",
            );
        }
        me
    }

    /// The value reference of a variable; panics naming an unknown one.
    pub fn vr(&self, name: &str) -> fmi2ValueReference {
        self.table
            .vr_of(name)
            .unwrap_or_else(|| panic!("{} has no variable {name}", M::info().model_name))
    }

    /// Value references of several variables.
    pub fn vrs<const N: usize>(&self, names: [&str; N]) -> [fmi2ValueReference; N] {
        names.map(|n| self.vr(n))
    }

    pub fn set_real(&mut self, vrs: &[fmi2ValueReference], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: a live instance; both arrays hold vrs.len() elements.
        unsafe { ffi::set_real::<M>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_real(&mut self, vrs: &[fmi2ValueReference], out: &mut [f64]) -> fmi2Status {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: a live instance; both arrays hold vrs.len() elements.
        unsafe { ffi::get_real::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { ffi::do_step::<M>(self.c, t, h, 1) }
    }
}

impl<M: Fmi2Model> Drop for InProcess<M> {
    fn drop(&mut self) {
        // SAFETY: the instance came from ffi::instantiate and is freed once.
        unsafe {
            ffi::terminate::<M>(self.c);
            ffi::free_instance::<M>(self.c);
        }
    }
}

/// A global allocator that counts the allocations of each thread, for tests that check a path
/// allocates nothing (other test threads allocate as they please):
/// `#[global_allocator] static GLOBAL: CountingAllocator = CountingAllocator;`, then compare
/// [`allocations`] before and after.
pub struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// Allocations (and reallocations) this thread made through [`CountingAllocator`].
pub fn allocations() -> u64 {
    ALLOCATIONS.with(|n| n.get())
}

// SAFETY: forwards to the system allocator; the thread-local counter neither allocates nor
// panics (const-initialized, no destructor).
unsafe impl std::alloc::GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        std::alloc::System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        std::alloc::System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        std::alloc::System.realloc(ptr, layout, new_size)
    }
}
