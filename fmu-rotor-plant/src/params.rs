//! The plant's parameters, their ranges and their defaults (the paper-matching airframe of
//! `presets/plant/rotor-paper.ssv`, docs/rotor-plant.md).

use plant_environment::{GustParams, NoiseParams};
use serde::{Deserialize, Serialize};

use crate::error::RotorPlantError;

/// Standard gravity (m/s^2): the default collective thrust is `mass * G` (hover).
pub const G: f64 = 9.80665;

/// Default RK4 sub-step bound (s): the rotor lag is solved exactly, so the sub-step only has to
/// resolve the body motion, which at the paper's rates turns ~1e-3 rad per millisecond.
pub const DEFAULT_MAX_STEP: f64 = 1e-3;

/// Default `delay_capacity`: t_d / 1 us + 1 for t_d = 40 ms.
pub const DEFAULT_DELAY_CAPACITY: i32 = 40_001;

/// The most RK4 sub-steps one communication step may take (h / max_step plus one per delay
/// breakpoint); a step that needs more is refused before anything changes.
pub const MAX_SUBSTEPS_PER_STEP: u64 = 1_000_000;

/// Inclusive parameter ranges `(min, max)`, shared by the variable table and [`Params::validate`].
pub mod range {
    use std::f64::consts::{FRAC_PI_2, PI};

    // The contract's parameters accept what QuadrotorAttitudePlant accepts, but for theta_0:
    // the attitude is a quaternion, so a start at the pole is as good as any.
    pub const INERTIA: (f64, f64) = (1e-6, 1e3);
    pub const TIME_CONSTANT: (f64, f64) = (1e-4, 10.0);
    pub const DELAY: (f64, f64) = (0.0, 1.0);
    pub const ANGLE: (f64, f64) = (-PI, PI);
    pub const PITCH: (f64, f64) = (-FRAC_PI_2, FRAC_PI_2);
    pub const RATE: (f64, f64) = (-100.0, 100.0);
    pub const TORQUE: (f64, f64) = (-1e3, 1e3);
    pub const MAX_STEP: (f64, f64) = (1e-6, 1.0);
    pub const DELAY_CAPACITY: (i32, i32) = (1, 1_000_000);
    /// `mass` (kg): 10 g to a ton.
    pub const MASS: (f64, f64) = (1e-2, 1e3);
    /// `l` (m), centre to rotor axis.
    pub const ARM: (f64, f64) = (1e-3, 10.0);
    /// `rotor.k_F` (N s^2/rad^2): a Crazyflie rotor has ~1e-8, a 30" prop ~1e-3.
    pub const THRUST_COEFFICIENT: (f64, f64) = (1e-12, 1.0);
    /// `rotor.k_M` (N m s^2/rad^2).
    pub const DRAG_COEFFICIENT: (f64, f64) = (1e-15, 1.0);
    /// `rotor.T_up`, `rotor.T_down` (s).
    pub const ROTOR_TIME_CONSTANT: (f64, f64) = (1e-4, 10.0);
    /// `rotor.omega_min`, `rotor.omega_max` (rad/s): up to ~1e6 rpm.
    pub const ROTOR_SPEED: (f64, f64) = (0.0, 1e5);
    /// `rotor.J_r` (kg m^2), one rotor's spin inertia; 0 leaves out the gyroscopic terms.
    pub const ROTOR_INERTIA: (f64, f64) = (0.0, 1.0);
}

/// How a rotor follows its command.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Response {
    /// First-order rotor speed, thrust `k_F w^2`: the real motor (default).
    Speed,
    /// First-order thrust: the idealized actuator; with equal time constants `T_a` and no
    /// saturation it is exactly the FOPTD plant. The spin inertia does not act here.
    Thrust,
}

/// Every parameter, SI units, named after the FMU variables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// `J_x`, `J_y`, `J_z`.
    pub j: [f64; 3],
    /// `T_a`: the controller-side model's actuator time constant, which defines f3.
    pub t_a: f64,
    /// `t_d`: the rotors' transport delay, rounded to whole ticks.
    pub t_d: f64,
    /// `phi_0`, `theta_0`, `psi_0`.
    pub attitude_0: [f64; 3],
    /// `omega_*_0`.
    pub omega_0: [f64; 3],
    /// `tau_*_0`: with `mass g` the command the rotors start settled on (and the history).
    pub tau_0: [f64; 3],
    pub max_step: f64,
    pub delay_capacity: i32,
    pub mass: f64,
    /// `l`.
    pub arm: f64,
    /// `rotor.k_F`, `rotor.k_M`.
    pub k_f: f64,
    pub k_m: f64,
    /// `rotor.T_up`, `rotor.T_down`.
    pub t_up: f64,
    pub t_down: f64,
    /// `rotor.omega_min`, `rotor.omega_max`.
    pub omega_min: f64,
    pub omega_max: f64,
    /// `rotor.J_r`.
    pub j_r: f64,
    /// `rotor.response`.
    pub response: Response,
    /// `noise.*`: sensor noise on the measured outputs (off by default).
    pub noise: NoiseParams,
    /// `gust.*`: gust torque added to `d_tau` (off by default).
    pub gust: GustParams,
}

impl Default for Params {
    /// The paper-matching airframe (docs/rotor-plant.md): the paper's inertia, a 3 kg frame
    /// with 0.35 m arms, rotors whose speed lag and delay are the paper's T_a and t_d.
    fn default() -> Self {
        Params {
            j: [0.1025, 0.0859, 0.115],
            t_a: 0.1,
            t_d: 0.04,
            attitude_0: [0.0; 3],
            omega_0: [0.0; 3],
            tau_0: [0.0; 3],
            max_step: DEFAULT_MAX_STEP,
            delay_capacity: DEFAULT_DELAY_CAPACITY,
            mass: 3.0,
            arm: 0.35,
            k_f: 4e-5,
            k_m: 1e-6,
            t_up: 0.1,
            t_down: 0.1,
            omega_min: 100.0,
            omega_max: 670.0,
            j_r: 0.0,
            response: Response::Speed,
            noise: NoiseParams::default(),
            gust: GustParams::default(),
        }
    }
}

impl Params {
    /// The Real parameters by FMU name with their ranges, in table order.
    pub fn reals(&self) -> [(&'static str, f64, (f64, f64)); 24] {
        use range::*;
        let [jx, jy, jz] = self.j;
        let [p0, t0, s0] = self.attitude_0;
        let [wx, wy, wz] = self.omega_0;
        let [tx, ty, tz] = self.tau_0;
        [
            ("J_x", jx, INERTIA),
            ("J_y", jy, INERTIA),
            ("J_z", jz, INERTIA),
            ("T_a", self.t_a, TIME_CONSTANT),
            ("t_d", self.t_d, DELAY),
            ("phi_0", p0, ANGLE),
            ("theta_0", t0, PITCH),
            ("psi_0", s0, ANGLE),
            ("omega_x_0", wx, RATE),
            ("omega_y_0", wy, RATE),
            ("omega_z_0", wz, RATE),
            ("tau_x_0", tx, TORQUE),
            ("tau_y_0", ty, TORQUE),
            ("tau_z_0", tz, TORQUE),
            ("max_step", self.max_step, MAX_STEP),
            ("mass", self.mass, MASS),
            ("l", self.arm, ARM),
            ("rotor.k_F", self.k_f, THRUST_COEFFICIENT),
            ("rotor.k_M", self.k_m, DRAG_COEFFICIENT),
            ("rotor.T_up", self.t_up, ROTOR_TIME_CONSTANT),
            ("rotor.T_down", self.t_down, ROTOR_TIME_CONSTANT),
            ("rotor.omega_min", self.omega_min, ROTOR_SPEED),
            ("rotor.omega_max", self.omega_max, ROTOR_SPEED),
            ("rotor.J_r", self.j_r, ROTOR_INERTIA),
        ]
    }

    /// Thrust range of one rotor (N).
    pub fn thrust_range(&self) -> (f64, f64) {
        (
            self.k_f * self.omega_min * self.omega_min,
            self.k_f * self.omega_max * self.omega_max,
        )
    }

    /// Hover thrust (N).
    pub fn hover_thrust(&self) -> f64 {
        self.mass * G
    }

    /// Each value in its range, then the relations: a speed range that is one, and a frame
    /// the rotors can hold in hover (mass g / 4 strictly inside the thrust range).
    pub fn validate(&self) -> Result<(), RotorPlantError> {
        for (name, value, (min, max)) in self.reals() {
            if !(value >= min && value <= max) {
                return Err(RotorPlantError::InvalidParameter {
                    name,
                    value,
                    min,
                    max,
                });
            }
        }
        let (min, max) = range::DELAY_CAPACITY;
        if !(min..=max).contains(&self.delay_capacity) {
            return Err(RotorPlantError::InvalidParameter {
                name: "delay_capacity",
                value: self.delay_capacity.into(),
                min: min.into(),
                max: max.into(),
            });
        }
        let environment =
            |e: plant_environment::EnvError| RotorPlantError::Environment(e.to_string());
        self.noise.validate().map_err(environment)?;
        self.gust.validate().map_err(environment)?;
        if self.omega_min >= self.omega_max {
            return Err(RotorPlantError::InconsistentParameters(format!(
                "rotor.omega_min = {} rad/s is not below rotor.omega_max = {} rad/s",
                self.omega_min, self.omega_max
            )));
        }
        let (t_min, t_max) = self.thrust_range();
        let per_rotor = self.hover_thrust() / 4.0;
        if !(per_rotor > t_min && per_rotor < t_max) {
            return Err(RotorPlantError::InconsistentParameters(format!(
                "mass = {} kg needs {per_rotor} N per rotor to hover, outside the rotors' \
                 thrust range {t_min} to {t_max} N (rotor.k_F times rotor.omega_min^2 and \
                 rotor.omega_max^2)",
                self.mass
            )));
        }
        Ok(())
    }
}
