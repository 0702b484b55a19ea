//! The virtual torque sensor (paper Remark 3): the actuator model
//! `T_a tau' = -tau + u(t - t_d)` run on the controller's own (saturated) commands.
//!
//! Commands are zero-order held: `u(t) = u_i` for `t_i <= t < t_(i+1)`, and `u(t) = tau_0`
//! before the first command (the actuator at rest). The delayed input is then piecewise
//! constant with breaks at `t_i + t_d`, so the model is integrated exactly, by its
//! exponential solution on each constant piece: no step-size error at all.
//!
//! The delay line (commands not yet acting) lives in a buffer the CALLER provides and passes
//! to every call, so this core never allocates; the sensor keeps only ring indices.

use crate::error::ControlError;
use crate::range;

/// One zero-order-held 3-axis command: `command` (N m) holds from `time` (s) on.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CommandSample {
    /// When the command starts to be held (s).
    pub time: f64,
    /// The command per axis x, y, z (N m).
    pub command: [f64; 3],
}

impl CommandSample {
    /// An all-zero entry, to fill a fresh delay buffer.
    pub const ZERO: Self = Self {
        time: 0.0,
        command: [0.0; 3],
    };
}

/// `delay_capacity` of the FMUs: 40001 = t_d / 1 us + 1 for the paper's t_d = 40 ms.
pub const DEFAULT_DELAY_CAPACITY: usize = 40_001;

/// The virtual torque sensor state: `Copy`, no buffers (the delay line is the caller's).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct VirtualTorqueSensor {
    /// T_a (s).
    time_constant: f64,
    /// t_d (s).
    delay: f64,
    /// tau_0 (N m): the torque and the command history before the first command.
    initial_torque: [f64; 3],
    /// Entries the caller's buffer must have (`delay_capacity`).
    capacity: usize,
    /// `false` until the first sample time is known.
    started: bool,
    /// Time (s) `torque` refers to.
    time: f64,
    /// tau(time) per axis (N m).
    torque: [f64; 3],
    /// u(time - t_d): the command acting on the model at `time` (N m).
    acting_command: [f64; 3],
    /// Ring index of the oldest pending command.
    head: usize,
    /// Number of pending commands (pushed, not yet acting).
    len: usize,
}

impl VirtualTorqueSensor {
    /// A sensor at rest at `initial_torque` (tau_0, N m), for a delay line of `capacity`
    /// entries; every argument within its [`range`] (T_a, t_d, tau_*_0, delay_capacity).
    pub fn new(
        time_constant: f64,
        delay: f64,
        initial_torque: [f64; 3],
        capacity: usize,
    ) -> Result<Self, ControlError> {
        let out_of_range = |name, value, (min, max)| ControlError::OutOfRange {
            name,
            value,
            min,
            max,
        };
        if !range::contains(range::TIME_CONSTANT, time_constant) {
            return Err(out_of_range("T_a", time_constant, range::TIME_CONSTANT));
        }
        if !range::contains(range::DELAY, delay) {
            return Err(out_of_range("t_d", delay, range::DELAY));
        }
        const TAU_0_NAMES: [&str; 3] = ["tau_x_0", "tau_y_0", "tau_z_0"];
        for (&value, name) in initial_torque.iter().zip(TAU_0_NAMES) {
            if !range::contains(range::TORQUE, value) {
                return Err(out_of_range(name, value, range::TORQUE));
            }
        }
        let (min, max) = range::DELAY_CAPACITY;
        if !(min..=max).contains(&capacity) {
            return Err(out_of_range(
                "delay_capacity",
                capacity as f64,
                (min as f64, max as f64),
            ));
        }
        Ok(Self {
            time_constant,
            delay,
            initial_torque,
            capacity,
            started: false,
            time: 0.0,
            torque: initial_torque,
            acting_command: initial_torque,
            head: 0,
            len: 0,
        })
    }

    /// Delay-line entries needed for steps no shorter than `smallest_step` (s):
    /// `floor(t_d / smallest_step) + 1` (t_d / h commands are pending within the last t_d,
    /// plus one for the rounding of `t_i + t_d` against the sample time). 40001 for
    /// t_d = 40 ms at 1 us. `None` for a non-positive or non-finite step or an absurd count.
    pub fn required_capacity(delay: f64, smallest_step: f64) -> Option<usize> {
        if !(delay.is_finite() && delay >= 0.0 && smallest_step.is_finite() && smallest_step > 0.0)
        {
            return None;
        }
        let ratio = delay / smallest_step;
        // 0.04 / 1e-6 rounds to 39999.99..: count a ratio within rounding of an integer as it.
        let mut whole = libm::floor(ratio);
        if ratio - whole > 1.0 - 1e-9 {
            whole += 1.0;
        }
        if whole >= (usize::MAX / 2) as f64 {
            return None;
        }
        Some(whole as usize + 1)
    }

    /// T_a (s).
    pub fn time_constant(&self) -> f64 {
        self.time_constant
    }

    /// t_d (s).
    pub fn delay(&self) -> f64 {
        self.delay
    }

    /// `delay_capacity`: the length the caller's buffer must have.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Time (s) of [`Self::torque`]; meaningless before the first sample.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// tau at [`Self::time`] (N m), tau_0 before the first sample.
    pub fn torque(&self) -> [f64; 3] {
        self.torque
    }

    /// Commands pushed and not yet acting.
    pub fn pending(&self) -> usize {
        self.len
    }

    /// Index in the caller's buffer of the `i`-th pending command (0: the oldest), for a
    /// caller that stores only the pending commands and rebuilds the ring; `None` when `i` is
    /// not pending.
    pub fn pending_slot(&self, i: usize) -> Option<usize> {
        (i < self.len && self.head < self.capacity).then(|| (self.head + i) % self.capacity)
    }

    /// tau(t) (N m) without changing the sensor; `t` not before [`Self::time`].
    pub fn torque_at(&self, t: f64, buffer: &[CommandSample]) -> Result<[f64; 3], ControlError> {
        self.advanced_to(t, buffer).map(|sensor| sensor.torque)
    }

    /// The sensor moved to time `t` (s): the pending commands that start acting by `t` are
    /// consumed (the buffer is only read; the ring head moves in the returned state).
    /// The first call fixes the start time, with the actuator at rest at tau_0.
    ///
    /// Work: one exponential per pending command that starts acting, at most `delay_capacity`
    /// (<= [`range::DELAY_CAPACITY`]) per call, plus one.
    pub fn advanced_to(&self, t: f64, buffer: &[CommandSample]) -> Result<Self, ControlError> {
        self.check_buffer(buffer.len())?;
        if !t.is_finite() || (self.started && t < self.time) {
            return Err(ControlError::SampleTimeNotIncreasing);
        }
        let mut next = *self;
        if !self.started {
            next.started = true;
            next.time = t;
            return Ok(next);
        }
        let mut now = self.time;
        let mut consumed = 0;
        while consumed < self.len {
            let entry = buffer[(self.head + consumed) % self.capacity];
            if !(entry.time.is_finite() && entry.command.iter().all(|u| u.is_finite())) {
                return Err(ControlError::NonFiniteInput {
                    name: "delay_buffer",
                });
            }
            let starts_acting = entry.time + self.delay;
            if starts_acting > t {
                break;
            }
            if starts_acting > now {
                next.torque = self.relax(next.torque, next.acting_command, starts_acting - now);
                now = starts_acting;
            }
            next.acting_command = entry.command;
            consumed += 1;
        }
        next.torque = self.relax(next.torque, next.acting_command, t - now);
        if !next.torque.iter().all(|tau| tau.is_finite()) {
            return Err(ControlError::NonFiniteResult { name: "tau" });
        }
        next.time = t;
        next.head = (self.head + consumed) % self.capacity;
        next.len = self.len - consumed;
        Ok(next)
    }

    /// Appends `sample` to the delay line (it holds from `sample.time`, not before the
    /// sensor's time). Before the first sample, `sample.time` becomes the start time.
    /// A full line is [`ControlError::DelayLineFull`] and changes nothing.
    pub fn push(
        &mut self,
        buffer: &mut [CommandSample],
        sample: CommandSample,
    ) -> Result<(), ControlError> {
        self.check_buffer(buffer.len())?;
        if !(sample.time.is_finite() && sample.command.iter().all(|u| u.is_finite())) {
            return Err(ControlError::NonFiniteInput { name: "u" });
        }
        let after_last =
            self.len == 0 || sample.time >= buffer[(self.head + self.len - 1) % self.capacity].time;
        if (self.started && sample.time < self.time) || !after_last {
            return Err(ControlError::CommandTimeNotIncreasing);
        }
        if self.len == self.capacity {
            return Err(ControlError::DelayLineFull);
        }
        if !self.started {
            self.started = true;
            self.time = sample.time;
        }
        buffer[(self.head + self.len) % self.capacity] = sample;
        self.len += 1;
        Ok(())
    }

    /// Whether a sensor that may come from foreign bytes is one [`Self::new`] with these
    /// arguments, then pushes and advances, could have produced, with `buffer` its delay line:
    /// indices inside the ring, finite values, pending commands in time order. Says what is
    /// wrong.
    pub fn check_state(
        &self,
        expected: &VirtualTorqueSensor,
        buffer: &[CommandSample],
    ) -> Result<(), &'static str> {
        let same_bits =
            |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        if !same_bits(
            &[self.time_constant, self.delay],
            &[expected.time_constant, expected.delay],
        ) || !same_bits(&self.initial_torque, &expected.initial_torque)
            || self.capacity != expected.capacity
        {
            return Err("the virtual sensor was built with other parameters (T_a, t_d, tau_*_0, delay_capacity)");
        }
        if buffer.len() != self.capacity || self.head >= self.capacity || self.len > self.capacity {
            return Err("the virtual sensor's ring indices do not fit its delay line");
        }
        if !self.started && self.len > 0 {
            return Err("the virtual sensor holds commands before its start");
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&[self.time]) || !finite(&self.torque) || !finite(&self.acting_command) {
            return Err("the virtual sensor's state is not finite");
        }
        let mut last = f64::NEG_INFINITY;
        for i in 0..self.len {
            let entry = buffer[(self.head + i) % self.capacity];
            if !finite(&[entry.time]) || !finite(&entry.command) {
                return Err("the virtual sensor's delay line holds a non-finite command");
            }
            if entry.time < last {
                return Err("the virtual sensor's delay line is not in time order");
            }
            last = entry.time;
        }
        if self.started && last > self.time {
            return Err("the virtual sensor's delay line holds a command after its time");
        }
        Ok(())
    }

    /// Whether [`Self::push`] would overflow.
    pub fn is_full(&self) -> bool {
        self.len == self.capacity
    }

    /// Exact solution of `T_a tau' = -tau + w` over `dt` s with w constant.
    fn relax(&self, torque: [f64; 3], acting: [f64; 3], dt: f64) -> [f64; 3] {
        if dt <= 0.0 {
            return torque;
        }
        // 1 - exp(-dt/T_a) via expm1: exact for the tiny steps of a 1 us loop.
        let approach = -libm::expm1(-dt / self.time_constant);
        let mut out = torque;
        for ((tau, &tau_0), &w) in out.iter_mut().zip(torque.iter()).zip(acting.iter()) {
            *tau = tau_0 + (w - tau_0) * approach;
        }
        out
    }

    fn check_buffer(&self, actual: usize) -> Result<(), ControlError> {
        if actual != self.capacity || self.head >= self.capacity || self.len > self.capacity {
            return Err(ControlError::DelayBufferMismatch {
                expected: self.capacity,
                actual,
            });
        }
        Ok(())
    }
}
