//! The state block that lives in the caller's buffer, its clock, and the controller calls on it.

use core::ffi::c_void;
use core::mem::size_of;
use core::ptr;

use hosmdo_control::{
    AttitudeController, CommandSample, ControllerParams, Evaluation, TorqueSource,
};

use crate::{
    read_arg, status_of, CallResult, HosmdoInputs, HosmdoOutputs, HosmdoParams, HosmdoState,
    HosmdoStatus, HOSMDO_DELAY_BUFFER_ALIGN, HOSMDO_DELAY_ENTRY_SIZE, HOSMDO_ERR_BUFFER_TOO_SMALL,
    HOSMDO_ERR_DELAY_BUFFER, HOSMDO_ERR_INTERNAL, HOSMDO_ERR_INVALID_PARAMETER,
    HOSMDO_ERR_INVALID_STEP, HOSMDO_ERR_MISALIGNED, HOSMDO_ERR_NOT_INITIALIZED,
    HOSMDO_ERR_NULL_POINTER, HOSMDO_ERR_SEQUENCE, HOSMDO_ERR_TIME_RANGE, HOSMDO_STATE_ALIGN,
    HOSMDO_STATE_SIZE, MAX_SECONDS,
};

/// "HOSMDOST": an initialized state. Cleared by `hosmdo_deinit`.
const MAGIC: u64 = u64::from_le_bytes(*b"HOSMDOST");

/// Nanosecond ticks, as the FMUs keep time.
pub(crate) const TICKS_PER_SECOND: i64 = 1_000_000_000;
/// Largest |ticks|: [`MAX_SECONDS`].
pub(crate) const MAX_TICKS: i64 = 1_000_000_000 * TICKS_PER_SECOND;

/// Seconds of a tick count: the nearest double to ticks / 1e9 (the FMU's `Time::seconds`).
pub(crate) fn seconds(ticks: i64) -> f64 {
    ticks as f64 / TICKS_PER_SECOND as f64
}

/// The nearest tick to `seconds` (the FMU's `Time::from_seconds`); the caller checks range.
pub(crate) fn ticks_of(seconds: f64) -> i64 {
    (seconds * TICKS_PER_SECOND as f64).round() as i64
}

/// Everything of the state but the buffer bookkeeping: what `hosmdo_save` writes.
#[derive(Clone, Copy, serde::Serialize, serde::Deserialize)]
pub(crate) struct Core {
    pub(crate) controller: AttitudeController,
    /// t_0 as the caller gave it (s).
    pub(crate) start_time: f64,
    /// t_0 in ticks.
    pub(crate) start_ticks: i64,
    /// The current time t_k in ticks: when the next sample is taken.
    pub(crate) ticks: i64,
    /// Rounding of the step sizes to ticks, carried over (|r| <= 0.5).
    pub(crate) tick_remainder: f64,
    /// The sample at t_k was committed by `hosmdo_commit`: advance before the next one.
    pub(crate) committed: bool,
    /// The last evaluation at t_k, for `hosmdo_commit`.
    pub(crate) pending: Option<Evaluation>,
}

impl Core {
    /// Whether the clock is within range (for restored bytes).
    pub(crate) fn clock_is_valid(&self) -> bool {
        self.start_time.is_finite()
            && self.start_time.abs() <= MAX_SECONDS
            && self.start_ticks == ticks_of(self.start_time)
            && self.ticks.abs() <= MAX_TICKS
            && self.tick_remainder.abs() <= 0.5
    }
}

/// The controller state in the caller's buffer. `repr(C)` so that `magic` comes first.
#[repr(C)]
#[derive(Clone, Copy)]
pub(crate) struct Block {
    magic: u64,
    pub(crate) core: Core,
    /// The caller's delay buffer (NULL, 0 with measured torque).
    delay: *mut CommandSample,
    delay_len: usize,
}

/// Checks the state buffer's pointer, size and alignment (before it holds a state).
pub(crate) fn check_state_buffer(state: *mut HosmdoState, size: usize) -> CallResult {
    if state.is_null() {
        return Err(HOSMDO_ERR_NULL_POINTER);
    }
    if size < HOSMDO_STATE_SIZE {
        return Err(HOSMDO_ERR_BUFFER_TOO_SMALL);
    }
    if !(state as usize).is_multiple_of(HOSMDO_STATE_ALIGN) {
        return Err(HOSMDO_ERR_MISALIGNED);
    }
    Ok(())
}

/// Whether the byte ranges [a, a + a_len) and [b, b + b_len) overlap.
pub(crate) fn overlap(a: usize, a_len: usize, b: usize, b_len: usize) -> bool {
    a_len > 0 && b_len > 0 && a < b.saturating_add(b_len) && b < a.saturating_add(a_len)
}

/// The delay buffer `params` need, checked: (pointer, entries); (NULL, 0) with measured torque.
pub(crate) fn check_delay_buffer(
    state: *mut HosmdoState,
    params: &ControllerParams,
    delay: *mut c_void,
    size: usize,
) -> Result<(*mut CommandSample, usize), HosmdoStatus> {
    if params.torque_source == TorqueSource::Measured {
        return Ok((ptr::null_mut(), 0));
    }
    if delay.is_null() {
        return Err(HOSMDO_ERR_NULL_POINTER);
    }
    let entries = params.delay_buffer_len();
    let bytes = entries
        .checked_mul(HOSMDO_DELAY_ENTRY_SIZE)
        .ok_or(HOSMDO_ERR_BUFFER_TOO_SMALL)?;
    if size < bytes {
        return Err(HOSMDO_ERR_BUFFER_TOO_SMALL);
    }
    if !(delay as usize).is_multiple_of(HOSMDO_DELAY_BUFFER_ALIGN) {
        return Err(HOSMDO_ERR_MISALIGNED);
    }
    if overlap(state as usize, HOSMDO_STATE_SIZE, delay as usize, bytes) {
        return Err(HOSMDO_ERR_DELAY_BUFFER);
    }
    Ok((delay.cast(), entries))
}

/// The block in an initialized state buffer.
///
/// # Safety
/// A non-NULL, aligned `state` must point to at least `HOSMDO_STATE_SIZE` bytes that only
/// this library writes (a buffer given to `hosmdo_init`, or never initialized: the magic
/// number tells which).
pub(crate) unsafe fn block<'a>(state: *mut HosmdoState) -> Result<&'a mut Block, HosmdoStatus> {
    // SAFETY: passed on.
    unsafe { check_initialized(state) }?;
    // SAFETY: initialized by `init` or `restore`, so a valid Block.
    Ok(unsafe { &mut *state.cast::<Block>() })
}

/// [`block`], read only.
///
/// # Safety
/// As [`block`].
pub(crate) unsafe fn block_ref<'a>(state: *const HosmdoState) -> Result<&'a Block, HosmdoStatus> {
    // SAFETY: passed on.
    unsafe { check_initialized(state.cast_mut()) }?;
    // SAFETY: initialized by `init` or `restore`, so a valid Block.
    Ok(unsafe { &*state.cast::<Block>() })
}

/// # Safety
/// As [`block`].
unsafe fn check_initialized(state: *mut HosmdoState) -> CallResult {
    if state.is_null() {
        return Err(HOSMDO_ERR_NULL_POINTER);
    }
    if !(state as usize).is_multiple_of(HOSMDO_STATE_ALIGN) {
        return Err(HOSMDO_ERR_MISALIGNED);
    }
    // SAFETY: aligned and readable; a volatile read because the bytes may never have been
    // written by Rust (an uninitialized buffer is exactly what this detects).
    let magic = unsafe { ptr::read_volatile(state.cast::<u64>()) };
    if magic != MAGIC {
        return Err(HOSMDO_ERR_NOT_INITIALIZED);
    }
    Ok(())
}

/// `hosmdo_init`.
///
/// # Safety
/// The buffer contracts of `hosmdo_init`.
pub(crate) unsafe fn init(
    state: *mut HosmdoState,
    state_size: usize,
    params: *const HosmdoParams,
    delay: *mut c_void,
    delay_size: usize,
) -> CallResult {
    check_state_buffer(state, state_size)?;
    // SAFETY: read_arg checks NULL and alignment.
    let p = unsafe { read_arg(params) }?;
    let core = p.to_core().map_err(|_| HOSMDO_ERR_INVALID_PARAMETER)?;
    let (delay, delay_len) = check_delay_buffer(state, &core, delay, delay_size)?;
    let controller = AttitudeController::new(core).map_err(status_of)?;
    let start_ticks = ticks_of(p.start_time);
    let core = Core {
        controller,
        start_time: p.start_time,
        start_ticks,
        ticks: start_ticks,
        tick_remainder: 0.0,
        committed: false,
        pending: None,
    };
    let block = Block::new(core, (delay, delay_len));
    // SAFETY: checked buffers of the sizes written, not overlapping.
    unsafe { install(state, block) };
    Ok(())
}

/// Writes a block (and zeroes its delay buffer) into a checked state buffer.
///
/// # Safety
/// `state` checked by [`check_state_buffer`]; `block.delay` checked by [`check_delay_buffer`].
pub(crate) unsafe fn install(state: *mut HosmdoState, block: Block) {
    for i in 0..block.delay_len {
        // SAFETY: `delay_len` entries, checked.
        unsafe { ptr::write(block.delay.add(i), CommandSample::ZERO) };
    }
    const _: () = assert!(size_of::<Block>() <= HOSMDO_STATE_SIZE);
    // SAFETY: checked size and alignment.
    unsafe { ptr::write(state.cast::<Block>(), block) };
}

/// `hosmdo_deinit`.
///
/// # Safety
/// As [`block`].
pub(crate) unsafe fn deinit(state: *mut HosmdoState) -> CallResult {
    // SAFETY: passed on.
    let b = unsafe { block(state) }?;
    // SAFETY: a valid block; volatile so that the store is not elided.
    unsafe { ptr::write_volatile(&mut b.magic, 0) };
    Ok(())
}

impl Block {
    /// A block of `core` over a checked delay buffer.
    pub(crate) fn new(core: Core, delay: (*mut CommandSample, usize)) -> Self {
        Self {
            magic: MAGIC,
            core,
            delay: delay.0,
            delay_len: delay.1,
        }
    }

    /// The caller's delay buffer.
    pub(crate) fn delay_entries(&self) -> &[CommandSample] {
        if self.delay.is_null() {
            return &[];
        }
        // SAFETY: checked at init: `delay_len` entries, not overlapping the state, owned by
        // the library for as long as the state is used (the caller's contract).
        unsafe { core::slice::from_raw_parts(self.delay, self.delay_len) }
    }

    fn delay_entries_mut(&mut self) -> &mut [CommandSample] {
        if self.delay.is_null() {
            return &mut [];
        }
        // SAFETY: as in `delay_entries`; `&mut self` makes it the only live view.
        unsafe { core::slice::from_raw_parts_mut(self.delay, self.delay_len) }
    }

    /// The current time t_k (s).
    pub(crate) fn time(&self) -> f64 {
        seconds(self.core.ticks)
    }

    /// The end of a step of `dt` s from t_k, as the FMU computes it: (end ticks, carried
    /// remainder, the step in seconds from the whole ticks).
    fn step_to(&self, dt: f64) -> Result<(i64, f64, f64), HosmdoStatus> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(HOSMDO_ERR_INVALID_STEP);
        }
        let exact = dt * TICKS_PER_SECOND as f64 + self.core.tick_remainder;
        let ticks = exact.round();
        if ticks < 1.0 {
            return Err(HOSMDO_ERR_INVALID_STEP);
        }
        if ticks > (2 * MAX_TICKS) as f64 {
            return Err(HOSMDO_ERR_TIME_RANGE);
        }
        let end = self
            .core
            .ticks
            .checked_add(ticks as i64)
            .filter(|end| end.abs() <= MAX_TICKS)
            .ok_or(HOSMDO_ERR_TIME_RANGE)?;
        let h = (end - self.core.ticks) as f64 / TICKS_PER_SECOND as f64;
        Ok((end, exact - ticks, h))
    }

    /// `hosmdo_step`: evaluate, commit, advance, all or nothing.
    pub(crate) fn step(
        &mut self,
        inputs: &HosmdoInputs,
        dt: f64,
    ) -> Result<HosmdoOutputs, HosmdoStatus> {
        if self.core.committed {
            return Err(HOSMDO_ERR_SEQUENCE);
        }
        let (end, remainder, h) = self.step_to(dt)?;
        let t = self.time();
        let sample = inputs.to_sample();
        // On a copy, so that not even a panic half-way could leave a changed state.
        let mut controller = self.core.controller;
        let out = controller
            .update(&sample, t, h, self.delay_entries_mut())
            .map_err(status_of)?;
        self.core.controller = controller;
        self.core.ticks = end;
        self.core.tick_remainder = remainder;
        self.core.pending = None;
        Ok(HosmdoOutputs::from_core(&out, t))
    }

    /// `hosmdo_evaluate`.
    pub(crate) fn evaluate(
        &mut self,
        inputs: &HosmdoInputs,
    ) -> Result<HosmdoOutputs, HosmdoStatus> {
        if self.core.committed {
            return Err(HOSMDO_ERR_SEQUENCE);
        }
        let t = self.time();
        let e = self
            .core
            .controller
            .evaluate(&inputs.to_sample(), t, self.delay_entries())
            .map_err(status_of)?;
        self.core.pending = Some(e);
        Ok(HosmdoOutputs::from_core(e.outputs(), t))
    }

    /// `hosmdo_commit`.
    pub(crate) fn commit(&mut self) -> CallResult {
        let e = self.core.pending.ok_or(HOSMDO_ERR_SEQUENCE)?;
        let mut controller = self.core.controller;
        controller
            .commit(&e, self.delay_entries_mut())
            .map_err(status_of)?;
        self.core.controller = controller;
        self.core.pending = None;
        self.core.committed = true;
        Ok(())
    }

    /// `hosmdo_advance`.
    pub(crate) fn advance(&mut self, dt: f64) -> CallResult {
        let (end, remainder, h) = self.step_to(dt)?;
        let mut controller = self.core.controller;
        controller.advance(h).map_err(status_of)?;
        self.core.controller = controller;
        self.core.ticks = end;
        self.core.tick_remainder = remainder;
        self.core.pending = None;
        self.core.committed = false;
        Ok(())
    }

    /// `hosmdo_reset`.
    pub(crate) fn reset(&mut self) -> CallResult {
        let controller = AttitudeController::new(*self.core.controller.params())
            .map_err(|_| HOSMDO_ERR_INTERNAL)?;
        self.delay_entries_mut().fill(CommandSample::ZERO);
        self.core.controller = controller;
        self.core.ticks = self.core.start_ticks;
        self.core.tick_remainder = 0.0;
        self.core.committed = false;
        self.core.pending = None;
        Ok(())
    }

    /// `hosmdo_last_outputs`.
    pub(crate) fn last_outputs(&self) -> HosmdoOutputs {
        let t = self
            .core
            .controller
            .last_sample_time()
            .unwrap_or(seconds(self.core.start_ticks));
        HosmdoOutputs::from_core(self.core.controller.outputs(), t)
    }

    /// `hosmdo_get_params`.
    pub(crate) fn params(&self) -> HosmdoParams {
        HosmdoParams::from_core(self.core.controller.params(), self.core.start_time)
    }
}
