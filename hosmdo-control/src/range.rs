//! Inclusive ranges of the parameters, `(min, max)`: [`ControllerParams::validate`] checks them,
//! and the FMU declares the same numbers in its variable table (hence its model description).
//! Within them, and with inputs of physical size, no product of the laws or observers
//! overflows: the largest term of Eq. (30), (k1 T_a - 1) k1^2 J e1, stays below 1e17 e1.
//!
//! [`ControllerParams::validate`]: crate::ControllerParams::validate

/// `J_*` (kg m^2): a 30 g micro drone has ~1e-5, a heavy-lift octocopter ~10.
pub const INERTIA: (f64, f64) = (1e-6, 1e3);
/// `T_a` (s): a motor and propeller spin up in 10-100 ms; 0.1 ms is an ideal actuator.
pub const TIME_CONSTANT: (f64, f64) = (1e-4, 10.0);
/// `t_d` (s): ESC and bus latencies are milliseconds; 1 s covers a remote link.
pub const DELAY: (f64, f64) = (0.0, 1.0);
/// `tau_*_0` (N m): arm length times thrust of the largest multirotors, with margin.
pub const TORQUE: (f64, f64) = (-1e3, 1e3);
/// `<axis>.k1`, `<axis>.k2` (1/s): error-dynamics poles from 1e-3 to 1e4 rad/s.
pub const POLE_GAIN: (f64, f64) = (1e-3, 1e4);
/// `<axis>.k3` (1/s); also `k3 > -1/T_a` (judged with T_a), so the pole -k3 - 1/T_a is stable.
pub const K3: (f64, f64) = (-1e4, 1e4);
/// Every HOSMDO gain beta_i (Table 1 has 0.01 to 100).
pub const BETA: (f64, f64) = (1e-6, 1e6);
/// `u_max` (N m); 0 means no saturation.
pub const COMMAND_LIMIT: (f64, f64) = (0.0, 1e4);
/// `delay_capacity`: t_d = 1 s at 1 us steps; 32 MB of commands at most. It also bounds the
/// virtual sensor's work per step: it consumes at most this many commands.
pub const DELAY_CAPACITY: (usize, usize) = (1, 1_000_000);

/// Whether `v` lies in `range` (NaN does not).
pub(crate) fn contains((min, max): (f64, f64), v: f64) -> bool {
    v >= min && v <= max
}
