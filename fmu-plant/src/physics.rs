//! The quadrotor attitude plant, FMI-free: ZYX Euler kinematics, rigid-body rotation with a
//! diagonal inertia, and a first-order-plus-time-delay actuator per axis (docs/equations.md, "Plant").
//!
//! State `x = [phi, theta, psi, wx, wy, wz, tau_x, tau_y, tau_z]` (rad, rad/s, N m). Time is
//! integer ticks of 1 ns so that every delay breakpoint `t_k + t_d` is hit exactly; seconds are
//! used only inside the physics.

use std::fmt;

use plant_environment::{EnvError, Gust, GustParams, GustSample};
use serde::{Deserialize, Serialize};

use crate::delay_line::{ActuatorDelayLine, Command};
use crate::integrator;

/// Ticks per second of the plant's time.
pub const TICKS_PER_SECOND: i64 = 1_000_000_000;

/// Default RK sub-step bound (s). Against the same plant at 1e-5 s over 10 s of open-loop
/// flight (`default_max_step_is_accurate`), the attitude error is ~6e-14 rad (the reference's own
/// rounding floor) at 1, 7 and 10 ms communication steps; even 10 ms sub-steps stay below 5e-10.
/// 1 ms keeps a wide margin for faster motion and smaller T_a, tightens the gimbal-lock turn
/// check, costs ~4000 field evaluations per simulated second, and divides every whole-millisecond
/// step and the paper's t_d, so common step sizes share one sub-step grid.
pub const DEFAULT_MAX_STEP: f64 = 1e-3;

/// Default `delay_capacity`: t_d / 1 us + 1 for the paper's t_d = 40 ms.
pub const DEFAULT_DELAY_CAPACITY: i32 = 40_001;

/// Gimbal lock, hard bound on |cos(theta)|: below it 1/cos(theta) exceeds 1e6 and the Euler
/// angles stop meaning anything; above it tan and sec are finite and accurate to ~1e-10 relative.
/// A sub-step whose stages cross theta = +-pi/2 (cos changes sign) is refused as well, since a
/// stage can jump over any bound.
pub const GIMBAL_COS_MIN: f64 = 1e-6;

/// Near the pole (|cos(theta)| below this, |theta| > 84.3 deg) a step is also refused as gimbal
/// lock when the singular Euler rate `(wy sin(phi) + wz cos(phi)) / cos(theta)` would turn an
/// angle by more than [`GIMBAL_MAX_TURN`] in one sub-step. A body passing near (not through) the
/// pole swings phi and psi at ~|w| / |cos(theta)|: the fixed bound alone would integrate that
/// silently wrong (at 1 ms sub-steps and |cos(theta)| = 1e-3 that is ~1 rad per sub-step).
pub const GIMBAL_NEAR_COS: f64 = 0.1;

/// Largest Euler-angle turn (rad) per sub-step allowed near the pole: RK4's phase error is then
/// below ~3e-9 rad per sub-step (0.05^5 / 120). Away from the pole a quadrotor turns ~1e-3 rad
/// per 1 ms sub-step.
pub const GIMBAL_MAX_TURN: f64 = 0.05;

/// Inclusive ranges of the parameters, `(min, max)`. The variable table (hence the model
/// description and the FMI set checks) and [`PlantParams::validate`] use these same numbers, so a
/// value the XML allows is accepted and every later call on it works: no product of the rates,
/// inertias and torques in these ranges overflows, and every t + t_d stays far inside the tick
/// range.
pub mod range {
    use std::f64::consts::{FRAC_PI_2, PI};

    /// `J_*` (kg m^2): a 30 g micro drone has ~1e-5, a heavy-lift octocopter ~10.
    pub const INERTIA: (f64, f64) = (1e-6, 1e3);
    /// `T_a` (s): a motor and propeller spin up in 10-100 ms; 0.1 ms is an ideal actuator.
    pub const TIME_CONSTANT: (f64, f64) = (1e-4, 10.0);
    /// `t_d` (s): ESC and bus latencies are milliseconds; 1 s covers a remote link.
    pub const DELAY: (f64, f64) = (0.0, 1.0);
    /// `phi_0`, `psi_0` (rad): the Euler angles' own range.
    pub const ANGLE: (f64, f64) = (-PI, PI);
    /// `theta_0` (rad): up to 1e-5 rad from +-90 deg, so |cos(theta_0)| >= 1e-5 stays ten
    /// times clear of the gimbal-lock bound [`super::GIMBAL_COS_MIN`] (a start nearer the pole
    /// could not take a single step).
    pub const PITCH: (f64, f64) = (-(FRAC_PI_2 - 1e-5), FRAC_PI_2 - 1e-5);
    /// `omega_*_0` (rad/s): gyros saturate at ~35 rad/s (2000 deg/s); a flip peaks near 20.
    pub const RATE: (f64, f64) = (-100.0, 100.0);
    /// `tau_*_0` (N m): arm length times thrust of the largest multirotors, with margin.
    pub const TORQUE: (f64, f64) = (-1e3, 1e3);
    /// `max_step` (s): below 1 us rounding dominates; above 1 s RK4 says nothing about attitude.
    pub const MAX_STEP: (f64, f64) = (1e-6, 1.0);
    /// `delay_capacity`: t_d = 1 s at 1 us steps; 32 MB of commands at most.
    pub const DELAY_CAPACITY: (i32, i32) = (1, 1_000_000);
}

/// The most integration sub-steps one communication step may take: `ceil(h / max_step)` plus
/// one for every delay breakpoint inside the step (each starts a new piece). About 0.1 s of
/// work on a 2019 laptop core; a step that needs more is refused before anything changes.
pub const MAX_SUBSTEPS_PER_STEP: u64 = 1_000_000;

/// Largest |seconds| [`seconds_to_ticks`] converts: every sum of two such times stays far inside
/// the i64 tick range.
const MAX_TICK_SECONDS: f64 = 1e9;

/// Seconds of a tick count (nearest double to ticks / 1e9).
#[inline]
pub fn ticks_to_seconds(t: i64) -> f64 {
    t as f64 / TICKS_PER_SECOND as f64
}

/// Nearest tick to `seconds`; `None` when not finite or |seconds| > 1e9 (about 31 years), which
/// keeps every sum of two times far inside the i64 tick range.
pub fn seconds_to_ticks(seconds: f64) -> Option<i64> {
    if !seconds.is_finite() || seconds.abs() > MAX_TICK_SECONDS {
        return None;
    }
    Some((seconds * TICKS_PER_SECOND as f64).round() as i64)
}

/// The FMU's parameters, SI units, named after the FMU variables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantParams {
    /// `J_x`, `J_y`, `J_z` (kg m^2), principal moments of inertia.
    pub j_x: f64,
    pub j_y: f64,
    pub j_z: f64,
    /// `T_a` (s), actuator time constant.
    pub t_a: f64,
    /// `t_d` (s), actuator transport delay; used rounded to whole ticks (1 ns).
    pub t_d: f64,
    /// `phi_0`, `theta_0`, `psi_0` (rad).
    pub phi_0: f64,
    pub theta_0: f64,
    pub psi_0: f64,
    /// `omega_x_0`, `omega_y_0`, `omega_z_0` (rad/s).
    pub omega_x_0: f64,
    pub omega_y_0: f64,
    pub omega_z_0: f64,
    /// `tau_x_0`, `tau_y_0`, `tau_z_0` (N m): initial torque, and the command history before the
    /// start (the actuator at rest).
    pub tau_x_0: f64,
    pub tau_y_0: f64,
    pub tau_z_0: f64,
    /// `max_step` (s): bound on the RK sub-step. Keep it well below `T_a` (say T_a / 20) when
    /// T_a is made small: the actuator is solved exactly, but its transient feeds the rates.
    pub max_step: f64,
    /// `delay_capacity`: how many commands the delay line holds within the last t_d.
    pub delay_capacity: i32,
    /// `gust.*`: the gust torque added to `d_tau` inside the integrator (off by default).
    pub gust: GustParams,
}

impl Default for PlantParams {
    /// The paper's plant (Section 5), at rest.
    fn default() -> Self {
        PlantParams {
            j_x: 0.1025,
            j_y: 0.0859,
            j_z: 0.115,
            t_a: 0.1,
            t_d: 0.04,
            phi_0: 0.0,
            theta_0: 0.0,
            psi_0: 0.0,
            omega_x_0: 0.0,
            omega_y_0: 0.0,
            omega_z_0: 0.0,
            tau_x_0: 0.0,
            tau_y_0: 0.0,
            tau_z_0: 0.0,
            max_step: DEFAULT_MAX_STEP,
            delay_capacity: DEFAULT_DELAY_CAPACITY,
            gust: GustParams::default(),
        }
    }
}

impl PlantParams {
    /// `[J_x, J_y, J_z]`.
    pub fn inertia(&self) -> [f64; 3] {
        [self.j_x, self.j_y, self.j_z]
    }

    /// `[tau_x_0, tau_y_0, tau_z_0]`.
    pub fn tau_0(&self) -> [f64; 3] {
        [self.tau_x_0, self.tau_y_0, self.tau_z_0]
    }

    /// The initial state vector.
    pub fn initial_state(&self) -> [f64; 9] {
        [
            self.phi_0,
            self.theta_0,
            self.psi_0,
            self.omega_x_0,
            self.omega_y_0,
            self.omega_z_0,
            self.tau_x_0,
            self.tau_y_0,
            self.tau_z_0,
        ]
    }

    /// t_d in ticks (rounded to 1 ns).
    pub fn t_d_ticks(&self) -> i64 {
        seconds_to_ticks(self.t_d).unwrap_or(0)
    }

    /// The Real parameters by FMU name, with their ranges.
    fn fields(&self) -> [(&'static str, f64, (f64, f64)); 15] {
        [
            ("J_x", self.j_x, range::INERTIA),
            ("J_y", self.j_y, range::INERTIA),
            ("J_z", self.j_z, range::INERTIA),
            ("T_a", self.t_a, range::TIME_CONSTANT),
            ("t_d", self.t_d, range::DELAY),
            ("phi_0", self.phi_0, range::ANGLE),
            ("theta_0", self.theta_0, range::PITCH),
            ("psi_0", self.psi_0, range::ANGLE),
            ("omega_x_0", self.omega_x_0, range::RATE),
            ("omega_y_0", self.omega_y_0, range::RATE),
            ("omega_z_0", self.omega_z_0, range::RATE),
            ("tau_x_0", self.tau_x_0, range::TORQUE),
            ("tau_y_0", self.tau_y_0, range::TORQUE),
            ("tau_z_0", self.tau_z_0, range::TORQUE),
            ("max_step", self.max_step, range::MAX_STEP),
        ]
    }

    /// Checks every parameter against its [`range`]; the error names the first offending FMU
    /// parameter.
    pub fn validate(&self) -> Result<(), PlantError> {
        for (name, value, (min, max)) in self.fields() {
            // NaN fails both comparisons, so it is refused too.
            if !(value >= min && value <= max) {
                return Err(PlantError::InvalidParameter {
                    name,
                    value,
                    min,
                    max,
                });
            }
        }
        let (min, max) = range::DELAY_CAPACITY;
        if !(min..=max).contains(&self.delay_capacity) {
            return Err(PlantError::InvalidParameter {
                name: "delay_capacity",
                value: self.delay_capacity.into(),
                min: min.into(),
                max: max.into(),
            });
        }
        self.gust.validate().map_err(PlantError::Environment)
    }
}

/// Why the plant refused to be built or to take a step. A refused step changes nothing.
#[derive(Clone, Debug, PartialEq)]
pub enum PlantError {
    /// A parameter outside its inclusive range `min ..= max`; `name` is the FMU parameter.
    InvalidParameter {
        name: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
    /// The delay line cannot be allocated.
    DelayLineAllocation { capacity: usize },
    /// The step needs more commands within the last t_d than `delay_capacity` holds.
    DelayCapacityExceeded {
        capacity: usize,
        needed: usize,
        time_s: f64,
        t_d: f64,
    },
    /// theta at or too near +-90 deg: [`GIMBAL_COS_MIN`], a crossing, or [`GIMBAL_MAX_TURN`].
    GimbalLock { time_s: f64, theta: f64 },
    /// The integration produced a non-finite value: inputs too large for the rigid-body
    /// equations, or rates too large for the sub-step.
    NonFiniteState {
        time_s: f64,
        /// The delayed command u(t - t_d) and the disturbance held over the piece (N m).
        u_delayed: [f64; 3],
        d_tau: [f64; 3],
    },
    /// A truth output is not finite for the current inputs (finite, but too large).
    NonFiniteOutput {
        output: &'static str,
        value: f64,
        cause: &'static str,
        time_s: f64,
    },
    /// The step would take more than [`MAX_SUBSTEPS_PER_STEP`] sub-steps.
    TooMuchWork {
        h_s: f64,
        substeps: u64,
        breakpoints: usize,
        max_step: f64,
    },
    /// An input (`u_*`, `d_tau_*`) is not finite.
    NonFiniteInput { name: &'static str, value: f64 },
    /// The step does not start at the plant's current time.
    TimeMismatch { expected_s: f64, got_s: f64 },
    /// Negative step size.
    NegativeStep { h_s: f64 },
    /// t + h (+ t_d) leaves the tick range.
    TimeOverflow { time_s: f64 },
    /// A `gust.*` parameter is refused.
    Environment(EnvError),
}

impl fmt::Display for PlantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlantError::InvalidParameter {
                name,
                value,
                min,
                max,
            } => {
                write!(
                    f,
                    "parameter {name} = {value} is outside its range {min} to {max}"
                )
            }
            PlantError::DelayLineAllocation { capacity } => write!(
                f,
                "cannot allocate the actuator delay line for delay_capacity = {capacity} \
                 ({} bytes); lower delay_capacity",
                capacity.saturating_mul(std::mem::size_of::<Command>())
            ),
            PlantError::DelayCapacityExceeded {
                capacity,
                needed,
                time_s,
                t_d,
            } => write!(
                f,
                "the step at t = {time_s} s needs {needed} torque commands within the last \
                 t_d = {t_d} s (one per communication point, plus the one in force), but \
                 delay_capacity = {capacity}; raise delay_capacity to at least {needed} or use \
                 larger communication steps"
            ),
            PlantError::GimbalLock { time_s, theta } => write!(
                f,
                "gimbal lock at t = {time_s} s: theta = {theta} rad ({} deg) is at or too near \
                 +-90 deg, where the ZYX Euler-angle kinematics are singular (theta crossed \
                 +-90 deg, |cos(theta)| < {GIMBAL_COS_MIN}, or roll/yaw angle rates of order \
                 |omega| / |cos(theta)| turn more than {GIMBAL_MAX_TURN} rad per sub-step of \
                 max_step); the plant cannot continue (a smaller max_step passes closer)",
                theta.to_degrees()
            ),
            PlantError::NonFiniteState {
                time_s,
                u_delayed,
                d_tau,
            } => write!(
                f,
                "the step was not taken: the plant state would become non-finite at t = {time_s} s \
                 with the delayed command u(t - t_d) = {u_delayed:?} N m and d_tau = {d_tau:?} N m \
                 held (torques this large overflow the rigid-body equations, or the body rates \
                 are too large for max_step)"
            ),
            PlantError::NonFiniteOutput {
                output,
                value,
                cause,
                time_s,
            } => write!(
                f,
                "{output} = {value} at t = {time_s} s: {cause}; the inputs are finite but too \
                 large for the plant"
            ),
            PlantError::TooMuchWork {
                h_s,
                substeps,
                breakpoints,
                max_step,
            } => write!(
                f,
                "the step of h = {h_s} s needs {substeps} RK4 sub-steps (h / max_step with \
                 max_step = {max_step} s, plus {breakpoints} delay breakpoints), more than the \
                 {MAX_SUBSTEPS_PER_STEP} a step may take; split it into steps of at most {} s, \
                 or raise max_step",
                (MAX_SUBSTEPS_PER_STEP as f64 - *breakpoints as f64).max(1.0) * max_step
            ),
            PlantError::NonFiniteInput { name, value } => {
                write!(
                    f,
                    "input {name} = {value} is not finite; the step was not taken"
                )
            }
            PlantError::TimeMismatch { expected_s, got_s } => write!(
                f,
                "the step starts at t = {got_s} s but the plant is at t = {expected_s} s"
            ),
            PlantError::NegativeStep { h_s } => {
                write!(f, "communication step size h = {h_s} s is negative")
            }
            PlantError::TimeOverflow { time_s } => {
                write!(
                    f,
                    "time t = {time_s} s (plus t_d) is beyond the plant's time range"
                )
            }
            PlantError::Environment(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PlantError {}

/// The true lumped disturbances of docs/equations.md per axis (x, y, z) and their derivatives along
/// the plant's vector field, at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Truth {
    /// f1 = Theta_dot - w (rad/s).
    pub f1: [f64; 3],
    /// d f1 / dt (rad/s^2).
    pub f1_d1: [f64; 3],
    /// d^2 f1 / dt^2 (rad/s^3), with the right derivative of tau.
    pub f1_d2: [f64; 3],
    /// f2 = -w x (J w) + d_tau + gust (N m).
    pub f2: [f64; 3],
    /// d f2 / dt (N m/s), d_tau held (the gust's derivative included).
    pub f2_d1: [f64; 3],
    /// f3 = u(t - t_d) - u(t) (N m).
    pub f3: [f64; 3],
}

/// ZYX Euler-angle rates `[phi_dot, theta_dot, psi_dot]` for body rates `w`; singular at
/// cos(theta) = 0 (callers check).
#[inline]
pub fn euler_rates(phi: f64, theta: f64, w: [f64; 3]) -> [f64; 3] {
    euler_rates_sc(phi.sin_cos(), theta.sin_cos(), w)
}

/// [`euler_rates`] from `(sin, cos)` of phi and theta.
#[inline]
pub(crate) fn euler_rates_sc((sp, cp): (f64, f64), (st, ct): (f64, f64), w: [f64; 3]) -> [f64; 3] {
    let a = w[1] * sp + w[2] * cp;
    [w[0] + a * st / ct, w[1] * cp - w[2] * sp, a / ct]
}

/// `-w x (J w)` for J = diag(j).
#[inline]
pub fn gyroscopic(j: [f64; 3], w: [f64; 3]) -> [f64; 3] {
    [
        (j[1] - j[2]) * w[1] * w[2],
        (j[2] - j[0]) * w[2] * w[0],
        (j[0] - j[1]) * w[0] * w[1],
    ]
}

/// Body angular acceleration `J^-1 (-w x J w + tau + d)`.
#[inline]
pub fn body_accel(j: [f64; 3], w: [f64; 3], tau: [f64; 3], d: [f64; 3]) -> [f64; 3] {
    let g = gyroscopic(j, w);
    [
        (g[0] + tau[0] + d[0]) / j[0],
        (g[1] + tau[1] + d[1]) / j[1],
        (g[2] + tau[2] + d[2]) / j[2],
    ]
}

/// [`Truth`] at state `x`: `u_del` is the delayed command in force just after the instant (it
/// sets the right derivative of tau), `u_now` the command set at the instant, `d_tau` held, and
/// `gust` the gust torque at the instant with its derivative (`None` when off, so that the
/// numbers are exactly those without a gust).
///
/// Derivation (s = sin, c = cos; A = wy s(phi) + wz c(phi), B = wy c(phi) - wz s(phi) = theta_dot,
/// T = tan(theta), S = sec(theta), so T' = S^2 B, S' = S T B):
///   f1 = (A T, B - wy, A S - wz);  phi' = wx + A T;
///   A' = D + phi' B,  B' = C - phi' A,  with C = wy' c - wz' s, D = wy' s + wz' c;
///   A'' = wy'' s + wz'' c + phi' C + phi'' B + phi' B',  B'' = wy'' c - wz'' s - phi' D - phi'' A - phi' A';
///   phi'' = wx' + A' T + A T';  T'' = 2 S^2 T B^2 + S^2 B';  S'' = S T^2 B^2 + S^3 B^2 + S T B';
///   f1'  = (A' T + A T', B' - wy', A' S + A S' - wz');
///   f1'' = (A'' T + 2 A' T' + A T'', B'' - wy'', A'' S + 2 A' S' + A S'' - wz'');
///   w' = J^-1 (g(w) + tau + d), w'' = J^-1 (g'(w, w') + tau' + d'), tau' = (u_del - tau) / T_a;
///   f2 = g(w) + d, f2' = g'(w, w') + d' with g_x' = (Jy - Jz)(wy' wz + wy wz') etc.;
///   d = d_tau + gust, d' = gust' (d_tau is held).
pub fn truth_at(
    x: &[f64; 9],
    j: [f64; 3],
    t_a: f64,
    u_del: [f64; 3],
    u_now: [f64; 3],
    d_tau: [f64; 3],
    gust: Option<&GustSample>,
) -> Truth {
    let w = [x[3], x[4], x[5]];
    let tau = [x[6], x[7], x[8]];
    let (sp, cp) = x[0].sin_cos();
    let (st, ct) = x[1].sin_cos();
    let t = st / ct;
    let s = 1.0 / ct;

    let d = match gust {
        Some(g) => std::array::from_fn(|i| d_tau[i] + g.torque[i]),
        None => d_tau,
    };
    let g = gyroscopic(j, w);
    let w1 = body_accel(j, w, tau, d);
    let tau1: [f64; 3] = std::array::from_fn(|i| (u_del[i] - tau[i]) / t_a);
    let gyro1 = [
        (j[1] - j[2]) * (w1[1] * w[2] + w[1] * w1[2]),
        (j[2] - j[0]) * (w1[2] * w[0] + w[2] * w1[0]),
        (j[0] - j[1]) * (w1[0] * w[1] + w[0] * w1[1]),
    ];
    // f2' = g'(w, w') + d'.
    let g1 = match gust {
        Some(g) => std::array::from_fn(|i| gyro1[i] + g.torque_d1[i]),
        None => gyro1,
    };
    let w2: [f64; 3] = std::array::from_fn(|i| (g1[i] + tau1[i]) / j[i]);

    let a = w[1] * sp + w[2] * cp;
    let b = w[1] * cp - w[2] * sp;
    let phi1 = w[0] + a * t;
    let c = w1[1] * cp - w1[2] * sp;
    let dd = w1[1] * sp + w1[2] * cp;
    let a1 = dd + phi1 * b;
    let b1 = c - phi1 * a;
    let t1 = s * s * b;
    let s1 = s * t * b;
    let phi2 = w1[0] + a1 * t + a * t1;
    let a2 = w2[1] * sp + w2[2] * cp + phi1 * c + phi2 * b + phi1 * b1;
    let b2 = w2[1] * cp - w2[2] * sp - phi1 * dd - phi2 * a - phi1 * a1;
    let t2 = 2.0 * s * s * t * b * b + s * s * b1;
    let s2 = s * t * t * b * b + s * s * s * b * b + s * t * b1;

    Truth {
        f1: [a * t, b - w[1], a * s - w[2]],
        f1_d1: [a1 * t + a * t1, b1 - w1[1], a1 * s + a * s1 - w1[2]],
        f1_d2: [
            a2 * t + 2.0 * a1 * t1 + a * t2,
            b2 - w2[1],
            a2 * s + 2.0 * a1 * s1 + a * s2 - w2[2],
        ],
        f2: [g[0] + d[0], g[1] + d[1], g[2] + d[2]],
        f2_d1: g1,
        f3: std::array::from_fn(|i| u_del[i] - u_now[i]),
    }
}

impl Truth {
    /// The outputs in FMU order with their names: f1, f2, f3, f1_d1, f1_d2, f2_d1, axes x y z.
    fn named(&self) -> [(&'static [&'static str; 3], &[f64; 3]); 6] {
        [
            (&["f1_x", "f1_y", "f1_z"], &self.f1),
            (&["f2_x", "f2_y", "f2_z"], &self.f2),
            (&["f3_x", "f3_y", "f3_z"], &self.f3),
            (&["f1_d1_x", "f1_d1_y", "f1_d1_z"], &self.f1_d1),
            (&["f1_d2_x", "f1_d2_y", "f1_d2_z"], &self.f1_d2),
            (&["f2_d1_x", "f2_d1_y", "f2_d1_z"], &self.f2_d1),
        ]
    }

    /// The first output that is not finite, by name.
    fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        self.named().into_iter().find_map(|(names, v)| {
            (0..3)
                .find(|&i| !v[i].is_finite())
                .map(|i| (names[i], v[i]))
        })
    }
}

/// The plant: state, time and the actuator's command history. Everything that evolves is in
/// here, so a clone (or its serialized form) is a complete snapshot.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct QuadrotorPlant {
    params: PlantParams,
    /// t_d in ticks, fixed at construction.
    t_d_ticks: i64,
    start_ticks: i64,
    time_ticks: i64,
    x: [f64; 9],
    delay: ActuatorDelayLine,
    /// Built from `params.gust`; serialized as those parameters.
    gust: Gust,
}

impl Clone for QuadrotorPlant {
    fn clone(&self) -> Self {
        QuadrotorPlant {
            params: self.params.clone(),
            t_d_ticks: self.t_d_ticks,
            start_ticks: self.start_ticks,
            time_ticks: self.time_ticks,
            x: self.x,
            delay: self.delay.clone(),
            gust: self.gust.clone(),
        }
    }

    /// Reuses the delay line's allocation: restoring a snapshot into a plant of the same
    /// `delay_capacity` allocates nothing.
    fn clone_from(&mut self, source: &Self) {
        self.params.clone_from(&source.params);
        self.t_d_ticks = source.t_d_ticks;
        self.start_ticks = source.start_ticks;
        self.time_ticks = source.time_ticks;
        self.x = source.x;
        self.delay.clone_from(&source.delay);
        self.gust.clone_from(&source.gust);
    }
}

impl QuadrotorPlant {
    /// A plant at `start_ticks` in the parameters' initial state. Validates the parameters and
    /// allocates the delay line (the only allocation).
    pub fn new(params: PlantParams, start_ticks: i64) -> Result<Self, PlantError> {
        params.validate()?;
        let t_d_ticks = params.t_d_ticks();
        // Time only grows from here, so these bound every t - t_d and t + t_d of the run.
        if start_ticks.checked_add(t_d_ticks).is_none()
            || start_ticks.checked_sub(t_d_ticks).is_none()
        {
            return Err(PlantError::TimeOverflow {
                time_s: ticks_to_seconds(start_ticks),
            });
        }
        let delay = ActuatorDelayLine::new(params.delay_capacity as usize, params.tau_0())?;
        let gust = Gust::new(params.gust).map_err(PlantError::Environment)?;
        Ok(QuadrotorPlant {
            gust,
            x: params.initial_state(),
            params,
            t_d_ticks,
            start_ticks,
            time_ticks: start_ticks,
            delay,
        })
    }

    /// Records command `u` (N m, held from `t` on) at `t` (ticks) and integrates the state
    /// exactly to `t + h`, stopping at every instant where the delayed command changes;
    /// `d_tau` is held over the step, the gust (if on) is added at every stage time. `h = 0` only records `u`; a command recorded again at the
    /// same tick replaces the earlier one. Never allocates. On error nothing changes.
    pub fn step(&mut self, t: i64, h: i64, u: [f64; 3], d_tau: [f64; 3]) -> Result<(), PlantError> {
        if t != self.time_ticks {
            return Err(PlantError::TimeMismatch {
                expected_s: ticks_to_seconds(self.time_ticks),
                got_s: ticks_to_seconds(t),
            });
        }
        if h < 0 {
            return Err(PlantError::NegativeStep {
                h_s: ticks_to_seconds(h),
            });
        }
        let end = match t.checked_add(h) {
            Some(e) if e.checked_add(self.t_d_ticks).is_some() => e,
            _ => {
                return Err(PlantError::TimeOverflow {
                    time_s: ticks_to_seconds(t),
                })
            }
        };
        const U_NAMES: [&str; 3] = ["u_x", "u_y", "u_z"];
        const D_NAMES: [&str; 3] = ["d_tau_x", "d_tau_y", "d_tau_z"];
        for i in 0..3 {
            if !u[i].is_finite() {
                return Err(PlantError::NonFiniteInput {
                    name: U_NAMES[i],
                    value: u[i],
                });
            }
            if !d_tau[i].is_finite() {
                return Err(PlantError::NonFiniteInput {
                    name: D_NAMES[i],
                    value: d_tau[i],
                });
            }
        }

        let td = self.t_d_ticks;
        let pending = Command { tick: t, u };
        let needed = self.delay.needed(t - td, &pending);
        if needed > self.delay.capacity() {
            return Err(PlantError::DelayCapacityExceeded {
                capacity: self.delay.capacity(),
                needed,
                time_s: ticks_to_seconds(t),
                t_d: self.params.t_d,
            });
        }

        // Bounded work: each piece takes ceil(len / max_step) sub-steps, so the step takes at most
        // ceil(h / max_step) plus one per breakpoint.
        let max_step = self.params.max_step;
        let breakpoints = self.delay.changes_between(t - td, end - td, &pending);
        let substeps =
            integrator::substeps(ticks_to_seconds(h), max_step).saturating_add(breakpoints as u64);
        if substeps > MAX_SUBSTEPS_PER_STEP {
            return Err(PlantError::TooMuchWork {
                h_s: ticks_to_seconds(h),
                substeps,
                breakpoints,
                max_step,
            });
        }

        let model = integrator::Model {
            j: self.params.inertia(),
            t_a: self.params.t_a,
            max_step,
        };
        let mut x = self.x;
        let mut cur = t;
        while cur < end {
            let f = self.delay.in_force(cur - td, &pending);
            // next_tick > cur - td, so the piece has positive length.
            let piece_end = match f.next_tick {
                Some(n) if n + td < end => n + td,
                _ => end,
            };
            let forcing = integrator::Forcing {
                u: f.u,
                d_tau,
                gust: (!self.gust.is_off()).then_some(&self.gust),
            };
            integrator::integrate_piece(&mut x, cur, piece_end - cur, &model, &forcing)?;
            cur = piece_end;
        }

        self.delay.commit(pending, end - td);
        self.x = x;
        self.time_ticks = end;
        Ok(())
    }

    /// The state `[phi, theta, psi, wx, wy, wz, tau_x, tau_y, tau_z]`.
    pub fn state(&self) -> &[f64; 9] {
        &self.x
    }

    /// Current time in ticks.
    pub fn time_ticks(&self) -> i64 {
        self.time_ticks
    }

    /// Current time in seconds.
    pub fn time_s(&self) -> f64 {
        ticks_to_seconds(self.time_ticks)
    }

    /// Start time in ticks.
    pub fn start_ticks(&self) -> i64 {
        self.start_ticks
    }

    pub fn params(&self) -> &PlantParams {
        &self.params
    }

    pub fn delay_line(&self) -> &ActuatorDelayLine {
        &self.delay
    }

    /// u(t - t_d) at the current time t, right-continuous; `u_now` is the command being set at
    /// t (it is the delayed one when t_d = 0).
    pub fn delayed_command(&self, u_now: [f64; 3]) -> [f64; 3] {
        let pending = Command {
            tick: self.time_ticks,
            u: u_now,
        };
        self.delay
            .in_force(self.time_ticks - self.t_d_ticks, &pending)
            .u
    }

    /// [`Self::truth`], refused when an output is not finite: inputs that are finite but so
    /// large that the derivative chain overflows. The error names the output and the cause.
    pub fn checked_truth(&self, u_now: [f64; 3], d_tau: [f64; 3]) -> Result<Truth, PlantError> {
        let truth = self.truth(u_now, d_tau);
        let Some((output, value)) = truth.first_non_finite() else {
            return Ok(truth);
        };
        let u_del = self.delayed_command(u_now);
        let finite = |v: [f64; 3]| v.iter().all(|x| x.is_finite());
        let tau = [self.x[6], self.x[7], self.x[8]];
        let w = [self.x[3], self.x[4], self.x[5]];
        let j = self.params.inertia();
        let cause = if !finite(std::array::from_fn(|i| d_tau[i] + tau[i])) {
            "d_tau plus the actuator torque overflows"
        } else if !finite(body_accel(j, w, tau, d_tau)) {
            "the body acceleration (tau + d_tau - omega x J omega) / J overflows: d_tau is too large"
        } else if !finite(std::array::from_fn(|i| u_del[i] - u_now[i])) {
            "f3 = u(t - t_d) - u overflows: the commands are too large"
        } else if !finite(std::array::from_fn(|i| {
            (u_del[i] - tau[i]) / self.params.t_a
        })) {
            "the actuator rate (u(t - t_d) - tau) / T_a overflows: the delayed command is too large"
        } else {
            "the derivatives of the body acceleration overflow: d_tau or u is too large"
        };
        Err(PlantError::NonFiniteOutput {
            output,
            value,
            cause,
            time_s: self.time_s(),
        })
    }

    /// Whether a plant that may come from foreign bytes is one this code could have produced
    /// with `params`: the same parameters, times in order and in range, a finite state clear of
    /// gimbal lock, and a consistent delay line. The error says what is wrong.
    pub fn check_restored(&self, params: &PlantParams, now_ticks: i64) -> Result<(), String> {
        if self.time_ticks != now_ticks {
            return Err(format!(
                "the plant state is at t = {} s, the instance at t = {} s",
                self.time_ticks as f64 / TICKS_PER_SECOND as f64,
                now_ticks as f64 / TICKS_PER_SECOND as f64
            ));
        }
        if self.params != *params {
            let differs = self
                .params
                .fields()
                .into_iter()
                .zip(params.fields())
                .find(|(a, b)| a.1.to_bits() != b.1.to_bits())
                .map_or(
                    if self.params.delay_capacity != params.delay_capacity {
                        "delay_capacity"
                    } else {
                        "gust.*"
                    },
                    |(a, _)| a.0,
                );
            return Err(format!(
                "the plant state was built with another {differs} than the parameter holds"
            ));
        }
        let td = params.t_d_ticks();
        let in_range =
            self.time_ticks.checked_add(td).is_some() && self.start_ticks.checked_sub(td).is_some();
        if self.t_d_ticks != td || self.time_ticks < self.start_ticks || !in_range {
            return Err("the plant's times are inconsistent (t_d, start and current time)".into());
        }
        if let Some(i) = self.x.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "the plant's state {} is not finite",
                [
                    "phi", "theta", "psi", "omega_x", "omega_y", "omega_z", "tau_x", "tau_y",
                    "tau_z"
                ][i]
            ));
        }
        if self.x[1].cos().abs() < GIMBAL_COS_MIN {
            return Err(format!("theta = {} rad is at gimbal lock", self.x[1]));
        }
        if *self.gust.params() != params.gust {
            return Err("the gust does not match the gust.* parameters".into());
        }
        if self.delay.capacity() != params.delay_capacity as usize
            || self.delay.initial() != params.tau_0()
        {
            return Err("the delay line does not match delay_capacity and tau_*_0".into());
        }
        self.delay.check(self.time_ticks)
    }

    /// The true lumped disturbances at the current time, for command `u_now` set now and
    /// disturbance `d_tau` (held from now on).
    pub fn truth(&self, u_now: [f64; 3], d_tau: [f64; 3]) -> Truth {
        let u_del = self.delayed_command(u_now);
        let gust = (!self.gust.is_off()).then(|| self.gust.sample(self.time_s()));
        truth_at(
            &self.x,
            self.params.inertia(),
            self.params.t_a,
            u_del,
            u_now,
            d_tau,
            gust.as_ref(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MS: i64 = 1_000_000;

    fn max_diff(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    /// Runs `steps` communication steps of `h` ticks from `start`, the command and disturbance
    /// `cmd(t)` sampled at each communication point and held. Returns (tick, state) at every
    /// point, the start included.
    fn run(
        p: &PlantParams,
        start: i64,
        h: i64,
        steps: usize,
        cmd: impl Fn(f64) -> ([f64; 3], [f64; 3]),
    ) -> Vec<(i64, [f64; 9])> {
        let mut plant = QuadrotorPlant::new(p.clone(), start).unwrap();
        let mut out = vec![(start, *plant.state())];
        for k in 0..steps {
            let t = start + k as i64 * h;
            let (u, d) = cmd(ticks_to_seconds(t));
            plant.step(t, h, u, d).unwrap();
            out.push((t + h, *plant.state()));
        }
        out
    }

    /// Body-to-inertial rotation R = Rz(psi) Ry(theta) Rx(phi).
    fn rot(phi: f64, theta: f64, psi: f64) -> [[f64; 3]; 3] {
        let (sf, cf) = phi.sin_cos();
        let (st, ct) = theta.sin_cos();
        let (ss, cs) = psi.sin_cos();
        [
            [cs * ct, cs * st * sf - ss * cf, cs * st * cf + ss * sf],
            [ss * ct, ss * st * sf + cs * cf, ss * st * cf - cs * sf],
            [-st, ct * sf, ct * cf],
        ]
    }

    fn mat_vec(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
    }

    fn norm(v: [f64; 3]) -> f64 {
        (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
    }

    #[test]
    fn torque_free_spin_conserves_momentum_and_energy() {
        // Near the major axis (J_z largest), so the nutation keeps theta small.
        let p = PlantParams {
            omega_x_0: 0.6,
            omega_y_0: -0.4,
            omega_z_0: 2.0,
            ..PlantParams::default()
        };
        let j = p.inertia();
        let moments = |x: &[f64; 9]| {
            let jw = [j[0] * x[3], j[1] * x[4], j[2] * x[5]];
            let energy = 0.5 * (x[3] * jw[0] + x[4] * jw[1] + x[5] * jw[2]);
            (norm(jw), energy, mat_vec(&rot(x[0], x[1], x[2]), jw))
        };
        for h in [MS, 7 * MS] {
            let traj = run(&p, 0, h, (10 * TICKS_PER_SECOND / h) as usize, |_| {
                ([0.0; 3], [0.0; 3])
            });
            let (l0, e0, li0) = moments(&traj[0].1);
            let (mut dl, mut de, mut dli, mut max_theta, mut max_wx) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for (_, x) in &traj {
                let (l, e, li) = moments(x);
                dl = f64::max(dl, (l - l0).abs() / l0);
                de = f64::max(de, (e - e0).abs() / e0);
                dli = f64::max(dli, max_diff(&li, &li0) / l0);
                max_theta = f64::max(max_theta, x[1].abs());
                max_wx = f64::max(max_wx, x[3].abs());
            }
            println!(
                "h = {h}: |Jw| {dl:e}, energy {de:e}, inertial L {dli:e}, max |theta| {max_theta}"
            );
            assert!(
                max_wx > 0.3 && traj.last().unwrap().1[2] > 10.0,
                "the body really tumbles"
            );
            assert!(
                dl < 1e-10 && de < 1e-10,
                "|Jw| drift {dl:e}, energy drift {de:e}"
            );
            // The inertial vector also checks the kinematics and the sign of the gyroscopic
            // term, which the two body-frame invariants cannot see.
            assert!(dli < 1e-9, "inertial angular momentum drift {dli:e}");
        }
    }

    #[test]
    fn constant_command_follows_the_foptd_step_response() {
        let u = [0.03, 0.01, -0.015];
        let start = 250 * MS; // a non-zero start: the delay counts from it
        for t_d in [0.04, 0.0333, 0.0] {
            let p = PlantParams {
                t_d,
                tau_x_0: 0.01,
                tau_y_0: -0.02,
                tau_z_0: 0.005,
                ..PlantParams::default()
            };
            let tau0 = p.tau_0();
            for h in [MS, 7 * MS] {
                let traj = run(&p, start, h, (TICKS_PER_SECOND / h) as usize, |_| {
                    (u, [0.0; 3])
                });
                let mut worst = 0.0;
                for (tick, x) in &traj {
                    let s = ticks_to_seconds(*tick - start) - t_d;
                    let expect: [f64; 3] = std::array::from_fn(|i| {
                        if s < 0.0 {
                            tau0[i]
                        } else {
                            u[i] + (tau0[i] - u[i]) * (-s / p.t_a).exp()
                        }
                    });
                    worst = f64::max(worst, max_diff(&x[6..], &expect));
                }
                println!("t_d = {t_d}, h = {h}: max |tau - FOPTD| = {worst:e}");
                assert!(worst < 1e-14, "t_d = {t_d}, h = {h}: {worst:e}");
            }
        }
    }

    #[test]
    fn kinematics_at_known_attitudes() {
        let w = [0.1, 0.2, 0.3];
        assert_eq!(euler_rates(0.0, 0.0, w), w);
        // phi = 30 deg, theta = 45 deg, by hand: tan = 1, sec = sqrt 2, sin/cos(phi) = 1/2, sqrt3/2.
        let s3 = 3f64.sqrt();
        let r = euler_rates(std::f64::consts::PI / 6.0, std::f64::consts::PI / 4.0, w);
        let expect = [
            0.1 + 0.1 + 0.15 * s3,
            0.1 * s3 - 0.15,
            (0.1 + 0.15 * s3) * 2f64.sqrt(),
        ];
        assert!(max_diff(&r, &expect) < 1e-15, "{r:?} vs {expect:?}");
        // The theta row has cos(phi), not the paper's misprinted cos(theta).
        let r = euler_rates(0.0, 0.7, [0.0, 1.0, 0.0]);
        assert_eq!(r[1], 1.0);
    }

    #[test]
    fn kinematics_agree_with_the_rotation_matrix() {
        // R_dot = R [w]x for body rates, checked by central differences of R along Theta_dot.
        let cases = [
            ([0.3, -0.4, 0.2], [0.5, -0.3, 0.8]),
            ([-1.2, 1.3, 2.5], [-0.7, 0.2, 0.4]),
            ([2.8, -0.9, -3.0], [0.1, 1.5, -0.6]),
        ];
        for (a, w) in cases {
            let e = euler_rates(a[0], a[1], w);
            let eps = 1e-6;
            let rp = rot(a[0] + eps * e[0], a[1] + eps * e[1], a[2] + eps * e[2]);
            let rm = rot(a[0] - eps * e[0], a[1] - eps * e[1], a[2] - eps * e[2]);
            let r = rot(a[0], a[1], a[2]);
            let skew = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
            for i in 0..3 {
                for k in 0..3 {
                    let fd = (rp[i][k] - rm[i][k]) / (2.0 * eps);
                    let exact: f64 = (0..3).map(|m| r[i][m] * skew[m][k]).sum();
                    assert!(
                        (fd - exact).abs() < 1e-8,
                        "{a:?} {w:?} [{i}][{k}]: {fd} vs {exact}"
                    );
                }
            }
        }
    }

    #[test]
    fn gyroscopic_term_by_hand() {
        // -w x (J w) for J = diag(1, 2, 3), w = (1, 2, 3): w x Jw = (2*9-3*4, 3*1-1*9, 1*4-2*1).
        let g = gyroscopic([1.0, 2.0, 3.0], [1.0, 2.0, 3.0]);
        assert_eq!(g, [-6.0, 6.0, -2.0]);
    }

    /// A finely integrated trajectory and the truth at each point, with a constant command.
    fn truth_trajectory(
        t_d: f64,
        gust: GustParams,
        delta: i64,
        steps: usize,
    ) -> (PlantParams, Vec<[f64; 9]>, Vec<Truth>) {
        let p = PlantParams {
            t_d,
            gust,
            phi_0: 0.3,
            theta_0: -0.4,
            psi_0: 0.2,
            omega_x_0: 0.5,
            omega_y_0: -0.3,
            omega_z_0: 0.8,
            tau_x_0: 0.01,
            tau_y_0: 0.02,
            tau_z_0: -0.01,
            max_step: 2e-5,
            ..PlantParams::default()
        };
        let (u, d) = ([0.05, -0.04, 0.03], [0.02, -0.01, 0.015]);
        let mut plant = QuadrotorPlant::new(p.clone(), 0).unwrap();
        let (mut xs, mut ts) = (vec![], vec![]);
        for k in 0..=steps {
            xs.push(*plant.state());
            ts.push(plant.truth(u, d));
            if k < steps {
                plant.step(k as i64 * delta, delta, u, d).unwrap();
            }
        }
        (p, xs, ts)
    }

    /// Richardson-extrapolated central difference (O(delta^4)) of `f` at index k.
    fn rich(f: &dyn Fn(usize) -> f64, k: usize, delta: f64) -> f64 {
        let d1 = (f(k + 1) - f(k - 1)) / (2.0 * delta);
        let d2 = (f(k + 2) - f(k - 2)) / (4.0 * delta);
        (4.0 * d1 - d2) / 3.0
    }

    #[test]
    fn true_disturbances_match_finite_differences() {
        let delta = MS;
        let dt = ticks_to_seconds(delta);
        // The gust's smooth torque enters f2 and, through its derivative, f2_d1 and f1_d2.
        let gust = GustParams {
            rms: [0.03, 0.02, 0.04],
            ..GustParams::default()
        };
        for (t_d, gust) in [
            (0.0, GustParams::default()),
            (0.04, GustParams::default()),
            (0.04, gust),
        ] {
            let (p, xs, ts) = truth_trajectory(t_d, gust, delta, 400);
            let j = p.inertia();
            // Past the kink of tau at t_d (and 2 delta of stencil).
            let first = ((t_d / dt) as usize) + 3;
            let (mut e_f1, mut e_f2, mut e_f1d1, mut e_f1d2, mut e_f2d1) =
                (0.0, 0.0, 0.0, 0.0, 0.0);
            let mut scale = [0.0f64; 5];
            for k in first..xs.len() - 2 {
                for i in 0..3 {
                    // f1 = Theta_dot - w and f2 = J w_dot - tau, from the states alone.
                    let f1 = rich(&|m| xs[m][i], k, dt) - xs[k][3 + i];
                    let f2 = j[i] * rich(&|m| xs[m][3 + i], k, dt) - xs[k][6 + i];
                    let f1d1 = rich(&|m| ts[m].f1[i], k, dt);
                    let f1d2 = rich(&|m| ts[m].f1_d1[i], k, dt);
                    let f2d1 = rich(&|m| ts[m].f2[i], k, dt);
                    e_f1 = f64::max(e_f1, (f1 - ts[k].f1[i]).abs());
                    e_f2 = f64::max(e_f2, (f2 - ts[k].f2[i]).abs());
                    e_f1d1 = f64::max(e_f1d1, (f1d1 - ts[k].f1_d1[i]).abs());
                    e_f1d2 = f64::max(e_f1d2, (f1d2 - ts[k].f1_d2[i]).abs());
                    e_f2d1 = f64::max(e_f2d1, (f2d1 - ts[k].f2_d1[i]).abs());
                    let t = &ts[k];
                    for (s, v) in scale
                        .iter_mut()
                        .zip([t.f1[i], t.f2[i], t.f1_d1[i], t.f1_d2[i], t.f2_d1[i]])
                    {
                        *s = s.max(v.abs());
                    }
                }
            }
            println!(
                "t_d = {t_d}, gust {:?}: errors f1 {e_f1:e}, f2 {e_f2:e}, f1_d1 {e_f1d1:e}, f1_d2 {e_f1d2:e}, \
                 f2_d1 {e_f2d1:e}; magnitudes {scale:?}",
                gust.rms
            );
            assert!(
                scale.iter().all(|s| *s > 1e-3),
                "a non-trivial trajectory: {scale:?}"
            );
            for (e, s, name) in [
                (e_f1, scale[0], "f1"),
                (e_f2, scale[1], "f2"),
                (e_f1d1, scale[2], "f1_d1"),
                (e_f1d2, scale[3], "f1_d2"),
                (e_f2d1, scale[4], "f2_d1"),
            ] {
                assert!(
                    e < 1e-8 * s.max(1.0),
                    "{name}: error {e:e} at magnitude {s:e}"
                );
            }
            // f3 = u(t - t_d) - u(t): the rest torque before t_d, then zero.
            let u = [0.05, -0.04, 0.03];
            for (k, t) in ts.iter().enumerate() {
                let before = (k as f64) * dt < t_d - 1e-12;
                let expect: [f64; 3] =
                    std::array::from_fn(|i| if before { p.tau_0()[i] - u[i] } else { 0.0 });
                assert_eq!(t.f3, expect, "f3 at step {k}");
            }
        }
    }

    #[test]
    fn truth_uses_the_right_derivative_of_tau() {
        // At a point where the delayed command changes, f1_d2 is the one-sided derivative
        // forward in time (second-order forward difference of f1_d1 along the trajectory).
        let u1 = [0.05, -0.04, 0.03];
        let u2 = [-0.2, 0.25, -0.15];
        let d = [0.02, -0.01, 0.015];
        let delta = MS / 10;
        let dt = ticks_to_seconds(delta);
        for t_d in [0.0, 0.04] {
            let p = PlantParams {
                t_d,
                theta_0: -0.4,
                omega_x_0: 0.5,
                omega_y_0: -0.3,
                omega_z_0: 0.8,
                max_step: 1e-5,
                ..PlantParams::default()
            };
            let switch = 100 * MS;
            let at = switch + p.t_d_ticks();
            let mut plant = QuadrotorPlant::new(p, 0).unwrap();
            let cmd = |t: i64| if t < switch { u1 } else { u2 };
            while plant.time_ticks() < at {
                let t = plant.time_ticks();
                plant.step(t, delta, cmd(t), d).unwrap();
            }
            let here = plant.truth(u2, d);
            let mut f1d1 = vec![here.f1_d1];
            for _ in 0..2 {
                let t = plant.time_ticks();
                plant.step(t, delta, cmd(t), d).unwrap();
                f1d1.push(plant.truth(u2, d).f1_d1);
            }
            for (i, exact) in here.f1_d2.iter().enumerate() {
                let fwd = (-3.0 * f1d1[0][i] + 4.0 * f1d1[1][i] - f1d1[2][i]) / (2.0 * dt);
                let err = (fwd - exact).abs();
                assert!(
                    err < 1e-5 * exact.abs().max(1.0),
                    "t_d = {t_d}, axis {i}: {err:e}"
                );
            }
            if t_d == 0.0 {
                // The command set now drives the right derivative when there is no delay.
                let other = plant.truth(u1, d);
                let again = plant.truth(u2, d);
                assert!(max_diff(&other.f1_d2, &again.f1_d2) > 1.0);
                assert_eq!(again.f3, [0.0; 3]);
            }
        }
    }

    /// A command piecewise constant on a 7 ms grid, with a disturbance that is too.
    fn seven_ms_grid(t: f64) -> ([f64; 3], [f64; 3]) {
        let k = ((t * 1e3 + 1e-6) / 7.0).floor();
        (
            [
                0.02 * (0.9 * k).sin(),
                -0.03 * (0.37 * k).cos(),
                0.01 * (1.3 * k + 0.5).sin(),
            ],
            [0.004 * (0.2 * k).cos(), -0.002, 0.003 * (0.5 * k).sin()],
        )
    }

    #[test]
    fn one_and_seven_ms_steps_see_the_same_physics() {
        for max_step in [DEFAULT_MAX_STEP, 0.3e-3] {
            let p = PlantParams {
                max_step,
                phi_0: 0.1,
                omega_z_0: 0.3,
                ..PlantParams::default()
            };
            let a = run(&p, 0, MS, 7 * 430, seven_ms_grid);
            let b = run(&p, 0, 7 * MS, 430, seven_ms_grid);
            let mut worst = 0.0;
            for (k, (tick, x)) in b.iter().enumerate() {
                assert_eq!(a[7 * k].0, *tick);
                worst = f64::max(worst, max_diff(&a[7 * k].1, x));
            }
            let span = max_diff(&b[0].1, &b.last().unwrap().1);
            println!("max_step {max_step}: max |x_1ms - x_7ms| = {worst:e} (motion {span})");
            assert!(span > 0.05, "the command moves the plant");
            assert!(worst < 1e-12, "max_step {max_step}: {worst:e}");
        }
    }

    /// Open-loop command and disturbance for the accuracy check.
    fn smooth_input(t: f64) -> ([f64; 3], [f64; 3]) {
        (
            [
                0.02 * (2.0 * t).cos(),
                0.015 * (3.0 * t + 0.3).cos(),
                0.01 * (1.3 * t).cos(),
            ],
            [
                0.004 * (5.0 * t).sin(),
                -0.003 * (4.0 * t).cos(),
                0.002 * (7.0 * t).sin(),
            ],
        )
    }

    #[test]
    fn default_max_step_is_accurate() {
        let p = PlantParams {
            omega_z_0: 0.05,
            ..PlantParams::default()
        };
        let fine = PlantParams {
            max_step: 1e-5,
            ..p.clone()
        };
        for h in [MS, 10 * MS, 7 * MS] {
            let steps = (10 * TICKS_PER_SECOND / h) as usize;
            let a = run(&p, 0, h, steps, smooth_input);
            let r = run(&fine, 0, h, steps, smooth_input);
            let mut worst = 0.0;
            let mut max_angle = 0.0;
            for ((_, x), (_, y)) in a.iter().zip(&r) {
                worst = f64::max(worst, max_diff(&x[..3], &y[..3]));
                max_angle = f64::max(max_angle, x[1].abs().max(x[0].abs()));
            }
            println!(
                "h = {h} ticks: max attitude error {worst:e} rad (max |phi|,|theta| {max_angle})"
            );
            assert!(max_angle > 0.05 && max_angle < 1.0, "{max_angle}");
            assert!(worst < 1e-7, "h = {h}: {worst:e}");
        }
    }

    #[test]
    fn delay_capacity_matches_the_interface_count_and_overflow_names_it() {
        // 1 us steps and t_d = 40 ms need exactly t_d / 1 us + 1 = 40001 entries (docs/interface.md).
        let us = 1_000;
        let p = PlantParams::default();
        let mut ok = QuadrotorPlant::new(p.clone(), 0).unwrap();
        let mut short = QuadrotorPlant::new(
            PlantParams {
                delay_capacity: 40_000,
                ..p
            },
            0,
        )
        .unwrap();
        let u = |k: i64| [1e-3 * (k as f64 * 1e-3).sin(), 0.0, -1e-3];
        for k in 0..40_050 {
            ok.step(k * us, us, u(k), [0.0; 3]).unwrap();
            assert!(ok.delay_line().len() <= 40_001);
            if k < 40_000 {
                short.step(k * us, us, u(k), [0.0; 3]).unwrap();
            }
        }
        assert_eq!(
            ok.delay_line().len(),
            40_001 - 1,
            "after a step one slot is free for the next"
        );
        let before = short.clone();
        let e = short
            .step(40_000 * us, us, u(40_000), [0.0; 3])
            .unwrap_err();
        assert!(
            matches!(
                e,
                PlantError::DelayCapacityExceeded {
                    capacity: 40_000,
                    needed: 40_001,
                    ..
                }
            ),
            "{e:?}"
        );
        let msg = e.to_string();
        assert!(
            msg.contains("delay_capacity = 40000") && msg.contains("40001"),
            "{msg}"
        );
        assert_eq!(short, before, "a refused step changes nothing");
    }

    #[test]
    fn small_delay_lines_with_variable_steps_match_a_large_one() {
        // Steps of 1 to 3.6 ms against t_d = 40 ms need at most 42 entries; the ring wraps
        // hundreds of times and must give bit-identical results to a roomy line.
        let p = PlantParams {
            omega_x_0: 0.2,
            ..PlantParams::default()
        };
        let mut small = QuadrotorPlant::new(
            PlantParams {
                delay_capacity: 42,
                ..p.clone()
            },
            0,
        )
        .unwrap();
        let mut big = QuadrotorPlant::new(
            PlantParams {
                delay_capacity: 100_000,
                ..p
            },
            0,
        )
        .unwrap();
        let sizes = [MS, 3 * MS, 2 * MS, 1_234_567, MS, 3_600_000, 1_700_001];
        let mut t = 0;
        for k in 0..2000 {
            let h = sizes[k % sizes.len()];
            let (u, d) = smooth_input(ticks_to_seconds(t));
            small.step(t, h, u, d).unwrap();
            big.step(t, h, u, d).unwrap();
            assert_eq!(small.state(), big.state());
            t += h;
        }
        assert_eq!(
            small.delayed_command([0.0; 3]),
            big.delayed_command([0.0; 3])
        );
        assert_eq!(
            small.truth([0.1; 3], [0.0; 3]),
            big.truth([0.1; 3], [0.0; 3])
        );
        // One millisecond step fewer than t_d / h + 1 entries fails.
        let mut tight = QuadrotorPlant::new(
            PlantParams {
                delay_capacity: 40,
                ..PlantParams::default()
            },
            0,
        )
        .unwrap();
        let err = (0..100)
            .try_for_each(|k| tight.step(k * MS, MS, [0.01; 3], [0.0; 3]))
            .unwrap_err();
        assert!(
            matches!(err, PlantError::DelayCapacityExceeded { needed: 41, .. }),
            "{err:?}"
        );
        assert_eq!(tight.time_ticks(), 40 * MS);
    }

    #[test]
    fn without_delay_one_slot_is_enough_and_the_command_acts_at_once() {
        let p = PlantParams {
            t_d: 0.0,
            delay_capacity: 1,
            ..PlantParams::default()
        };
        let mut plant = QuadrotorPlant::new(p, 0).unwrap();
        assert_eq!(plant.delayed_command([0.3, 0.2, 0.1]), [0.3, 0.2, 0.1]);
        for k in 0..50 {
            plant
                .step(k * MS, MS, [0.01 * k as f64, 0.0, 0.0], [0.0; 3])
                .unwrap();
        }
        assert_eq!(plant.delay_line().len(), 1);
    }

    #[test]
    fn history_before_the_start_is_the_rest_torque() {
        let p = PlantParams {
            tau_x_0: 0.2,
            tau_y_0: -0.1,
            tau_z_0: 0.05,
            ..PlantParams::default()
        };
        let mut plant = QuadrotorPlant::new(p.clone(), 5 * MS).unwrap();
        assert_eq!(plant.delayed_command([9.0; 3]), p.tau_0());
        let t0 = plant.truth([9.0; 3], [0.0; 3]);
        assert_eq!(t0.f3, [0.2 - 9.0, -0.1 - 9.0, 0.05 - 9.0]);
        for k in 0..39 {
            plant.step(5 * MS + k * MS, MS, [9.0; 3], [0.0; 3]).unwrap();
            assert_eq!(
                &plant.state()[6..],
                &p.tau_0(),
                "the actuator rests until t_d"
            );
        }
        assert_eq!(plant.delayed_command([0.0; 3]), p.tau_0());
        plant.step(44 * MS, MS, [9.0; 3], [0.0; 3]).unwrap();
        assert_eq!(
            plant.delayed_command([0.0; 3]),
            [9.0; 3],
            "start + t_d: the first command"
        );
    }

    #[test]
    fn a_zero_step_records_a_command_that_a_later_one_replaces() {
        let p = PlantParams::default();
        let mut a = QuadrotorPlant::new(p.clone(), 0).unwrap();
        let mut b = QuadrotorPlant::new(p, 0).unwrap();
        a.step(0, 0, [1.0; 3], [0.0; 3]).unwrap();
        a.step(0, 0, [2.0; 3], [0.0; 3]).unwrap();
        assert_eq!(a.delay_line().len(), 1);
        for k in 0..60 {
            let u = [0.01, -0.02 * k as f64, 0.0];
            a.step(k * MS, MS, u, [0.0; 3]).unwrap();
            b.step(k * MS, MS, u, [0.0; 3]).unwrap();
        }
        assert_eq!(a, b);
    }

    #[test]
    fn gimbal_lock_is_refused_without_nan_and_leaves_the_plant_unchanged() {
        // A large pitch command drives theta to +90 deg.
        let cases = [
            // With a little yaw rate: the body passes near the pole and phi, psi whirl.
            PlantParams {
                theta_0: 1.2,
                omega_y_0: 3.0,
                omega_z_0: 0.05,
                phi_0: 0.01,
                ..PlantParams::default()
            },
            // Pure pitch: no term is singular, but theta would cross 90 deg.
            PlantParams {
                theta_0: 1.5,
                omega_y_0: 3.0,
                ..PlantParams::default()
            },
        ];
        for p in cases {
            let mut plant = QuadrotorPlant::new(p, 0).unwrap();
            let mut k = 0;
            let err = loop {
                let before = plant.clone();
                match plant.step(k * 7 * MS, 7 * MS, [0.0, 2.0, 0.0], [0.0; 3]) {
                    Ok(()) => {
                        assert!(plant.state().iter().all(|v| v.is_finite()));
                        assert!(plant.state()[1] < std::f64::consts::FRAC_PI_2);
                    }
                    Err(e) => {
                        assert_eq!(plant, before, "a refused step changes nothing");
                        break e;
                    }
                }
                k += 1;
                assert!(k < 1000, "never refused");
            };
            let PlantError::GimbalLock { time_s, theta } = err else {
                panic!("{err:?}")
            };
            assert!((theta - std::f64::consts::FRAC_PI_2).abs() < 0.1, "{theta}");
            assert!(
                time_s >= ticks_to_seconds(k * 7 * MS)
                    && time_s < ticks_to_seconds((k + 1) * 7 * MS)
            );
            assert!(err.to_string().contains("gimbal lock"), "{err}");
            let t = plant.truth([0.0; 3], [0.0; 3]);
            assert!(t.f1_d2.iter().all(|v| v.is_finite()));
        }
    }

    #[test]
    fn runaway_rates_are_refused_not_integrated_into_infinity() {
        let mut plant = QuadrotorPlant::new(
            PlantParams {
                t_d: 0.0,
                ..PlantParams::default()
            },
            0,
        )
        .unwrap();
        let mut k = 0;
        let err = loop {
            let before = plant.clone();
            if let Err(e) = plant.step(k * MS, MS, [1e300, 1e300, 0.0], [0.0; 3]) {
                assert_eq!(plant, before);
                break e;
            }
            assert!(plant.state().iter().all(|v| v.is_finite()));
            k += 1;
            assert!(k < 1000);
        };
        // Whichever check trips first; what matters is that nothing non-finite gets out.
        assert!(
            matches!(
                err,
                PlantError::NonFiniteState { .. } | PlantError::GimbalLock { .. }
            ),
            "{err:?}"
        );
    }

    #[test]
    fn parameters_and_inputs_are_checked_by_name() {
        type Edit = fn(&mut PlantParams);
        let cases: [(&str, Edit); 12] = [
            ("J_x", |p| p.j_x = 0.0),
            ("J_y", |p| p.j_y = -1.0),
            ("J_z", |p| p.j_z = f64::NAN),
            ("T_a", |p| p.t_a = 0.0),
            ("t_d", |p| p.t_d = -1e-3),
            ("t_d", |p| p.t_d = f64::INFINITY),
            ("max_step", |p| p.max_step = 0.0),
            ("delay_capacity", |p| p.delay_capacity = 0),
            ("phi_0", |p| p.phi_0 = f64::NAN),
            ("omega_y_0", |p| p.omega_y_0 = f64::INFINITY),
            ("tau_z_0", |p| p.tau_z_0 = f64::NEG_INFINITY),
            ("theta_0", |p| p.theta_0 = std::f64::consts::FRAC_PI_2),
        ];
        for (name, edit) in cases {
            let mut p = PlantParams::default();
            edit(&mut p);
            let e = QuadrotorPlant::new(p, 0).unwrap_err();
            assert!(
                matches!(e, PlantError::InvalidParameter { name: n, .. } if n == name),
                "{e:?}"
            );
            assert!(e.to_string().contains(name), "{e}");
        }
        let mut plant = QuadrotorPlant::new(PlantParams::default(), 0).unwrap();
        let before = plant.clone();
        let e = plant
            .step(0, MS, [0.0, f64::NAN, 0.0], [0.0; 3])
            .unwrap_err();
        assert!(e.to_string().contains("u_y"), "{e}");
        let e = plant
            .step(0, MS, [0.0; 3], [0.0, 0.0, f64::INFINITY])
            .unwrap_err();
        assert!(e.to_string().contains("d_tau_z"), "{e}");
        assert!(matches!(
            plant.step(MS, MS, [0.0; 3], [0.0; 3]),
            Err(PlantError::TimeMismatch { .. })
        ));
        assert!(matches!(
            plant.step(0, -1, [0.0; 3], [0.0; 3]),
            Err(PlantError::NegativeStep { .. })
        ));
        assert!(matches!(
            plant.step(0, i64::MAX, [0.0; 3], [0.0; 3]),
            Err(PlantError::TimeOverflow { .. })
        ));
        assert_eq!(plant, before);
    }

    #[test]
    fn a_clone_is_a_complete_snapshot() {
        fn serde_able<T: Serialize + serde::de::DeserializeOwned + Clone>() {}
        serde_able::<QuadrotorPlant>();
        serde_able::<PlantParams>();
        serde_able::<Truth>();
        let p = PlantParams::default();
        let mut a = QuadrotorPlant::new(p, 0).unwrap();
        for k in 0..30 {
            let (u, d) = smooth_input(k as f64 * 7e-3);
            a.step(k * 7 * MS, 7 * MS, u, d).unwrap();
        }
        let mut b = a.clone();
        for k in 30..60 {
            let (u, d) = smooth_input(k as f64 * 7e-3);
            a.step(k * 7 * MS, 7 * MS, u, d).unwrap();
            b.step(k * 7 * MS, 7 * MS, u, d).unwrap();
        }
        assert_eq!(a, b);
    }

    #[test]
    fn a_step_whose_work_exceeds_the_limit_is_refused_with_the_limit() {
        let mut plant = QuadrotorPlant::new(PlantParams::default(), 0).unwrap();
        // 1000 s at the default 1 ms: 1e6 sub-steps plus the pending command's breakpoint at
        // t_d, one more than the limit. (1e4 s used to take 1 s of CPU.)
        let before = plant.clone();
        for h_s in [1000, 10_000] {
            let e = plant
                .step(0, h_s * TICKS_PER_SECOND, [0.01; 3], [0.0; 3])
                .unwrap_err();
            assert!(matches!(e, PlantError::TooMuchWork { .. }), "{e:?}");
            let msg = e.to_string();
            assert!(
                msg.contains("1000000 a step may take") && msg.contains("split it"),
                "{msg}"
            );
        }
        let e = plant
            .step(0, 1000 * TICKS_PER_SECOND, [0.01; 3], [0.0; 3])
            .unwrap_err();
        assert_eq!(
            e,
            PlantError::TooMuchWork {
                h_s: 1000.0,
                substeps: 1_000_001,
                breakpoints: 1,
                max_step: 1e-3
            }
        );
        assert_eq!(plant, before, "a refused step changes nothing");
        // 100 s is 1e5 sub-steps: taken.
        plant
            .step(0, 100 * TICKS_PER_SECOND, [0.0; 3], [0.0; 3])
            .unwrap();
        assert_eq!(plant.time_ticks(), 100 * TICKS_PER_SECOND);
    }

    #[test]
    fn delay_breakpoints_count_towards_the_work_of_a_step() {
        // 40000 steps of 1 us fill the last t_d = 40 ms with commands: a following long step
        // meets each of them (39999 stored, the pending one) as a breakpoint.
        let us = 1_000;
        let p = PlantParams {
            max_step: 1e-6,
            ..PlantParams::default()
        };
        let mut plant = QuadrotorPlant::new(p, 0).unwrap();
        for k in 0..40_000 {
            plant
                .step(k * us, us, [1e-3 * (k % 7) as f64; 3], [0.0; 3])
                .unwrap();
        }
        let t = 40_000 * us;
        let e = plant.step(t, 970 * MS, [0.0; 3], [0.0; 3]).unwrap_err();
        assert_eq!(
            e,
            PlantError::TooMuchWork {
                h_s: 0.97,
                substeps: 970_000 + 40_000,
                breakpoints: 40_000,
                max_step: 1e-6
            }
        );
        // The message says how long a step may be: (1e6 - 40000) sub-steps of 1 us.
        assert!(e.to_string().contains("at most 0.96 s"), "{e}");
    }

    #[test]
    fn huge_finite_inputs_give_an_error_naming_the_output_not_a_nan() {
        let mut plant = QuadrotorPlant::new(PlantParams::default(), 0).unwrap();
        plant.step(0, MS, [0.01; 3], [0.0; 3]).unwrap();
        let before = plant.clone();
        let d = [1e308, 0.0, 0.0];
        let e = plant.step(MS, MS, [0.0; 3], d).unwrap_err();
        assert!(
            matches!(e, PlantError::NonFiniteState { d_tau, .. } if d_tau == d),
            "{e:?}"
        );
        assert!(e.to_string().contains("d_tau = [1e308, 0.0, 0.0]"), "{e}");
        assert_eq!(plant, before);
        let e = plant.checked_truth([0.0; 3], d).unwrap_err();
        let PlantError::NonFiniteOutput { output, cause, .. } = e else {
            panic!("{e:?}")
        };
        assert_eq!(output, "f1_d2_x");
        assert!(
            cause.contains("body acceleration") && cause.contains("d_tau"),
            "{cause}"
        );
        // Without delay a huge command drives the actuator rate, hence f1'', to infinity.
        let instant = QuadrotorPlant::new(
            PlantParams {
                t_d: 0.0,
                ..PlantParams::default()
            },
            0,
        )
        .unwrap();
        let e = instant.checked_truth([1e308; 3], [0.0; 3]).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.starts_with("f1_d2_x = NaN at t = 0 s: the actuator rate"),
            "{msg}"
        );
        // Sane inputs: the same truth as the unchecked one.
        assert_eq!(
            plant.checked_truth([0.1; 3], [0.05; 3]).unwrap(),
            plant.truth([0.1; 3], [0.05; 3])
        );
    }

    #[test]
    fn every_accepted_parameter_value_leaves_the_plant_working() {
        // Each parameter at its bounds, and hostile values: validate() refuses them or the
        // plant builds, steps and gives finite truth outputs with sane inputs.
        let hostile = [1e10, 1e300, -1e300, 1e-300, -1e-300, 0.0];
        let base = PlantParams::default();
        for (i, (name, _, (min, max))) in base.fields().into_iter().enumerate() {
            for value in hostile.into_iter().chain([min, max]) {
                let mut p = base.clone();
                set_field(&mut p, i, value);
                let accepted = (min..=max).contains(&value);
                match QuadrotorPlant::new(p.clone(), 0) {
                    Err(e) => {
                        assert!(!accepted, "{name} = {value} refused: {e}");
                        assert!(e.to_string().contains(name), "{e}");
                    }
                    Ok(mut plant) => {
                        assert!(accepted, "{name} = {value} accepted outside {min}..={max}");
                        for k in 0..3 {
                            let t = plant.truth([0.02; 3], [0.05; 3]);
                            assert!(plant.checked_truth([0.02; 3], [0.05; 3]).is_ok(), "{t:?}");
                            // Near the gimbal bound a refusal as gimbal lock (a Discard) is
                            // allowed; nothing else is.
                            match plant.step(k * MS, MS, [0.02; 3], [0.05; 3]) {
                                Ok(()) => {}
                                Err(PlantError::GimbalLock { .. }) => break,
                                Err(e) => panic!("{name} = {value}: {e}"),
                            }
                        }
                    }
                }
            }
        }
    }

    /// Sets the `i`-th of [`PlantParams::fields`].
    fn set_field(p: &mut PlantParams, i: usize, v: f64) {
        let f = [
            &mut p.j_x,
            &mut p.j_y,
            &mut p.j_z,
            &mut p.t_a,
            &mut p.t_d,
            &mut p.phi_0,
            &mut p.theta_0,
            &mut p.psi_0,
            &mut p.omega_x_0,
            &mut p.omega_y_0,
            &mut p.omega_z_0,
            &mut p.tau_x_0,
            &mut p.tau_y_0,
            &mut p.tau_z_0,
            &mut p.max_step,
        ];
        *f.into_iter().nth(i).unwrap() = v;
    }

    #[test]
    fn a_restored_plant_is_checked_against_its_parameters() {
        let p = PlantParams::default();
        let mut plant = QuadrotorPlant::new(p.clone(), 0).unwrap();
        for k in 0..50 {
            plant.step(k * MS, MS, [0.01; 3], [0.0; 3]).unwrap();
        }
        assert_eq!(plant.check_restored(&p, 50 * MS), Ok(()));
        let e = plant.check_restored(&p, 49 * MS).unwrap_err();
        assert!(e.contains("the instance at t = 0.049 s"), "{e}");
        type Edit = fn(&mut QuadrotorPlant);
        let cases: [(Edit, &str); 6] = [
            (|q| q.x[4] = f64::NAN, "omega_y is not finite"),
            (|q| q.x[1] = std::f64::consts::FRAC_PI_2, "gimbal lock"),
            (|q| q.params.j_x = 0.2, "another J_x"),
            (|q| q.time_ticks = -1, "times are inconsistent"),
            (|q| q.t_d_ticks = 7, "times are inconsistent"),
            (|q| q.time_ticks = 3 * MS, "recorded after the plant's time"),
        ];
        for (edit, what) in cases {
            let mut q = plant.clone();
            edit(&mut q);
            let e = q.check_restored(&p, q.time_ticks).unwrap_err();
            assert!(e.contains(what), "{what}: {e}");
        }
        let other = PlantParams {
            delay_capacity: 50,
            ..p.clone()
        };
        let e = plant.check_restored(&other, 50 * MS).unwrap_err();
        assert!(e.contains("delay_capacity"), "{e}");
    }
}
