//! The rotor-level plant, FMI-free: command history, allocation, rotors and rigid body.
//!
//! A communication step records the command `[F, u]` set at its start and integrates to its end,
//! stopping at every instant where the delayed command changes. Over each piece the delayed
//! command is allocated to rotor thrusts (priorities in [`crate::mixer`]), each rotor heads for
//! the state that gives its thrust, and the body follows the rotors' torque. Time is integer
//! ticks of 1 ns, so every breakpoint `t_k + t_d` is hit exactly.

use plant_environment::{Gust, SensorNoise, CHANNELS};
use serde::{Deserialize, Serialize};

use crate::body;
use crate::delay_line::{CommandHistory, Held};
use crate::error::RotorPlantError;
use crate::integrator::{self, Body};
use crate::jet::euler_derivatives;
use crate::mixer::{Mixer, Saturation};
use crate::params::{Params, Response, MAX_SUBSTEPS_PER_STEP};
use crate::rotor::Rotors;

pub const TICKS_PER_SECOND: i64 = 1_000_000_000;

#[inline]
pub fn ticks_to_seconds(t: i64) -> f64 {
    t as f64 / TICKS_PER_SECOND as f64
}

/// The true lumped disturbances of the controller's model (docs/equations.md) per axis, and
/// their derivatives along the motion, at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Truth {
    /// f1 = Theta' - w.
    pub f1: [f64; 3],
    pub f1_d1: [f64; 3],
    pub f1_d2: [f64; 3],
    /// f2 = J w' - tau: gyroscopic, spin-momentum and external torque.
    pub f2: [f64; 3],
    pub f2_d1: [f64; 3],
    /// f3 = T_a tau' + tau - u: what the FOPTD model does not explain of the delivered torque.
    pub f3: [f64; 3],
}

impl Truth {
    const NAMES: [[&'static str; 3]; 6] = [
        ["f1_x", "f1_y", "f1_z"],
        ["f1_d1_x", "f1_d1_y", "f1_d1_z"],
        ["f1_d2_x", "f1_d2_y", "f1_d2_z"],
        ["f2_x", "f2_y", "f2_z"],
        ["f2_d1_x", "f2_d1_y", "f2_d1_z"],
        ["f3_x", "f3_y", "f3_z"],
    ];

    fn first_non_finite(&self) -> Option<&'static str> {
        let all = [
            self.f1, self.f1_d1, self.f1_d2, self.f2, self.f2_d1, self.f3,
        ];
        (0..6).find_map(|k| {
            (0..3)
                .find(|&i| !all[k][i].is_finite())
                .map(|i| Self::NAMES[k][i])
        })
    }
}

/// What the master sets: torque command, collective thrust offset from hover, disturbance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    pub u: [f64; 3],
    pub thrust_offset: f64,
    pub d_tau: [f64; 3],
}

impl Inputs {
    fn check(&self) -> Result<(), RotorPlantError> {
        const U: [&str; 3] = ["u_x", "u_y", "u_z"];
        const D: [&str; 3] = ["d_tau_x", "d_tau_y", "d_tau_z"];
        let named = (0..3)
            .map(|i| (U[i], self.u[i]))
            .chain((0..3).map(|i| (D[i], self.d_tau[i])))
            .chain([("thrust_offset", self.thrust_offset)]);
        for (name, value) in named {
            if !value.is_finite() {
                return Err(RotorPlantError::NonFiniteInput { name, value });
            }
        }
        Ok(())
    }
}

/// Everything that evolves; a clone (or its serialized form) is a complete snapshot.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct RotorPlant {
    params: Params,
    t_d_ticks: i64,
    start_ticks: i64,
    time_ticks: i64,
    /// Body to inertial, `[w, x, y, z]`.
    q: [f64; 4],
    /// The Euler angles last reported, phi and psi unwrapped (see [`Self::attitude`]).
    euler: [f64; 3],
    w: [f64; 3],
    /// Rotor speeds (rad/s) or thrusts (N), after `params.response`.
    rotor: [f64; 4],
    history: CommandHistory,
    /// What the allocation cut during the last step.
    saturation: Saturation,
    /// Built from `params.noise` and `params.gust`; stateless, so only rebuilt on restore.
    noise: SensorNoise,
    gust: Gust,
}

impl Clone for RotorPlant {
    fn clone(&self) -> Self {
        RotorPlant {
            params: self.params.clone(),
            history: self.history.clone(),
            gust: self.gust.clone(),
            ..*self
        }
    }

    /// Reuses the command history's allocation.
    fn clone_from(&mut self, src: &Self) {
        self.params.clone_from(&src.params);
        self.history.clone_from(&src.history);
        self.t_d_ticks = src.t_d_ticks;
        self.start_ticks = src.start_ticks;
        self.time_ticks = src.time_ticks;
        self.q = src.q;
        self.euler = src.euler;
        self.w = src.w;
        self.rotor = src.rotor;
        self.saturation = src.saturation;
        self.noise = src.noise;
        self.gust.clone_from(&src.gust);
    }
}

impl RotorPlant {
    /// A plant at `start_ticks`, at the initial attitude and rates, the rotors settled on the
    /// allocation of `mass g` and `tau_0` (also the command history before the start).
    /// Allocates the command history, the only allocation.
    pub fn new(params: Params, start_ticks: i64) -> Result<Self, RotorPlantError> {
        params.validate()?;
        let t_d_ticks = (params.t_d * TICKS_PER_SECOND as f64).round() as i64;
        if start_ticks.checked_add(t_d_ticks).is_none()
            || start_ticks.checked_sub(t_d_ticks).is_none()
        {
            return Err(RotorPlantError::TimeOverflow {
                time_s: ticks_to_seconds(start_ticks),
            });
        }
        let rest = rest_command(&params);
        let history = CommandHistory::with_capacity(params.delay_capacity as usize, rest)
            .map_err(RotorPlantError::DelayLine)?;
        let environment =
            |e: plant_environment::EnvError| RotorPlantError::Environment(e.to_string());
        let noise = SensorNoise::new(params.noise).map_err(environment)?;
        let gust = Gust::new(params.gust).map_err(environment)?;
        let mut plant = RotorPlant {
            q: body::quaternion_of_euler(params.attitude_0),
            euler: params.attitude_0,
            w: params.omega_0,
            rotor: [0.0; 4],
            t_d_ticks,
            start_ticks,
            time_ticks: start_ticks,
            history,
            saturation: Saturation::default(),
            noise,
            gust,
            params,
        };
        let (thrust, saturation) = plant.allocate(rest);
        let rotors = Rotors::new(&plant.params);
        plant.rotor = thrust.map(|t| rotors.state_for(t));
        plant.saturation = saturation;
        Ok(plant)
    }

    fn mixer(&self) -> Mixer {
        let p = &self.params;
        let (lo, hi) = p.thrust_range();
        Mixer::new(p.arm, p.k_m / p.k_f, lo, hi)
    }

    fn allocate(&self, c: [f64; 4]) -> ([f64; 4], Saturation) {
        self.mixer().allocate(c[0], [c[1], c[2], c[3]])
    }

    fn command(&self, i: &Inputs) -> Held {
        Held {
            tick: self.time_ticks,
            command: [
                self.params.hover_thrust() + i.thrust_offset,
                i.u[0],
                i.u[1],
                i.u[2],
            ],
        }
    }

    /// Records the command of `inputs` at `t` (ticks) and integrates to `t + h`, the external
    /// torque `d_tau` plus the gust at each stage time. `h = 0` only records the command.
    /// Never allocates; on error nothing changes.
    pub fn step(&mut self, t: i64, h: i64, inputs: &Inputs) -> Result<(), RotorPlantError> {
        if t != self.time_ticks {
            return Err(RotorPlantError::TimeMismatch {
                expected_s: ticks_to_seconds(self.time_ticks),
                got_s: ticks_to_seconds(t),
            });
        }
        if h < 0 {
            return Err(RotorPlantError::NegativeStep {
                h_s: ticks_to_seconds(h),
            });
        }
        let td = self.t_d_ticks;
        let end = t
            .checked_add(h)
            .filter(|e| e.checked_add(td).is_some())
            .ok_or(RotorPlantError::TimeOverflow {
                time_s: ticks_to_seconds(t),
            })?;
        inputs.check()?;
        let pending = self.command(inputs);
        let needed = self.history.needed(t - td, &pending);
        if needed > self.history.capacity() {
            return Err(RotorPlantError::DelayCapacityExceeded {
                needed,
                capacity: self.history.capacity(),
            });
        }
        let max_step = self.params.max_step;
        let breakpoints = self.history.changes_between(t - td, end - td, &pending) as u64;
        let substeps = integrator::substeps(ticks_to_seconds(h), max_step) + breakpoints;
        if substeps > MAX_SUBSTEPS_PER_STEP {
            return Err(RotorPlantError::TooMuchWork {
                h_s: ticks_to_seconds(h),
                substeps,
                max_step,
            });
        }

        let mixer = self.mixer();
        let rotors = Rotors::new(&self.params);
        let model = integrator::Model {
            j: self.params.j,
            mixer: &mixer,
            rotors: &rotors,
        };
        let mut b = Body {
            q: self.q,
            w: self.w,
        };
        let mut rotor = self.rotor;
        let mut saturation = if h > 0 {
            Saturation::default()
        } else {
            self.saturation
        };
        let gust = &self.gust;
        let d_tau = inputs.d_tau;
        let d = |t_s: f64| -> [f64; 3] {
            if gust.is_off() {
                return d_tau;
            }
            let g = gust.torque(t_s);
            std::array::from_fn(|i| d_tau[i] + g[i])
        };
        let mut cur = t;
        while cur < end {
            let f = self.history.in_force(cur - td, &pending);
            let piece_end = match f.next_tick {
                Some(n) if n + td < end => n + td,
                _ => end,
            };
            let c = f.command;
            let (thrust, sat) = mixer.allocate(c[0], [c[1], c[2], c[3]]);
            saturation = saturation.or(sat);
            let target = thrust.map(|x| rotors.state_for(x));
            let len_s = ticks_to_seconds(piece_end - cur);
            let n = integrator::substeps(len_s, max_step);
            let t0_s = ticks_to_seconds(cur);
            integrator::integrate_piece(&mut b, &mut rotor, t0_s, len_s, n, &model, target, &d)?;
            cur = piece_end;
        }
        self.history.commit(pending, end - td);
        self.q = b.q;
        self.euler = unwrapped(body::euler_of_quaternion(b.q), self.euler);
        self.w = b.w;
        self.rotor = rotor;
        self.saturation = saturation;
        self.time_ticks = end;
        Ok(())
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn time_ticks(&self) -> i64 {
        self.time_ticks
    }

    /// The attitude quaternion `[w, x, y, z]`, body to inertial.
    pub fn quaternion(&self) -> [f64; 4] {
        self.q
    }

    /// ZYX Euler angles `[phi, theta, psi]` of the attitude, theta in [-pi/2, pi/2]. phi and
    /// psi are continuous across +-pi, as QuadrotorAttitudePlant's (each communication point
    /// takes the 2 pi multiple nearest the previous value); over the pole they turn by pi
    /// ([`body::euler_of_quaternion`]).
    pub fn attitude(&self) -> [f64; 3] {
        self.euler
    }

    pub fn omega(&self) -> [f64; 3] {
        self.w
    }

    /// Rotor speeds (rad/s).
    pub fn rotor_speeds(&self) -> [f64; 4] {
        Rotors::new(&self.params).speed_of(self.rotor)
    }

    /// Rotor thrusts (N).
    pub fn thrusts(&self) -> [f64; 4] {
        Rotors::new(&self.params).thrust_of(self.rotor)
    }

    /// The torque the rotors deliver now (Eq. 5 of their thrusts and drag).
    pub fn tau(&self) -> [f64; 3] {
        self.mixer().torque(self.thrusts())
    }

    /// `[phi, theta, psi, omega_*, tau_*]` as a sensor gives them: the state plus the sensor
    /// noise of this communication point (exactly the state when the noise is off).
    pub fn measured(&self) -> [f64; CHANNELS] {
        let (a, w, tau) = (self.attitude(), self.w, self.tau());
        let noise = self.noise.samples(self.time_ticks);
        std::array::from_fn(|i| [a, w, tau][i / 3][i % 3] + noise[i])
    }

    pub fn saturation(&self) -> Saturation {
        self.saturation
    }

    /// The truth outputs at the current time for the inputs set now (d_tau held, the gust as
    /// it goes on); refused when one is not finite (finite inputs too large for the plant).
    pub fn truth(&self, inputs: &Inputs) -> Result<Truth, RotorPlantError> {
        let p = &self.params;
        let mixer = self.mixer();
        let rotors = Rotors::new(p);
        let pending = self.command(inputs);
        let c = self
            .history
            .in_force(self.time_ticks - self.t_d_ticks, &pending)
            .command;
        let (thrust, _) = mixer.allocate(c[0], [c[1], c[2], c[3]]);
        let target = thrust.map(|x| rotors.state_for(x));
        let s = rotors.state_rates(self.rotor, target);
        let thrust = rotors.thrust(&s);
        let (tau, tau1) = (mixer.torque(thrust.value), mixer.torque(thrust.d1));
        let h = rotors.momentum(&s);
        let now_s = ticks_to_seconds(self.time_ticks);
        let (gust, gust_d1) = if self.gust.is_off() {
            ([0.0; 3], [0.0; 3])
        } else {
            (self.gust.torque(now_s), self.gust.torque_d1(now_s))
        };
        let d: [f64; 3] = std::array::from_fn(|i| inputs.d_tau[i] + gust[i]);
        let f2 = body::lumped_torque(p.j, self.w, [h[0], h[1]], d);
        let w1 = body::accel(p.j, tau, f2);
        let f2_d1 = body::lumped_torque_rate(p.j, self.w, w1, h, gust_d1);
        let w2 = body::accel(p.j, tau1, f2_d1);
        let [rate, acc, third] = euler_derivatives(self.attitude(), self.w, w1, w2);
        let truth = Truth {
            f1: std::array::from_fn(|i| rate[i] - self.w[i]),
            f1_d1: std::array::from_fn(|i| acc[i] - w1[i]),
            f1_d2: std::array::from_fn(|i| third[i] - w2[i]),
            f2,
            f2_d1,
            f3: std::array::from_fn(|i| p.t_a * tau1[i] + tau[i] - inputs.u[i]),
        };
        match truth.first_non_finite() {
            None => Ok(truth),
            Some(output) => Err(RotorPlantError::NonFiniteOutput {
                output,
                time_s: now_s,
            }),
        }
    }

    /// Whether a plant that may come from foreign bytes is one this code could have produced
    /// with `params` at `now`. The error says what is wrong.
    pub fn check_restored(&self, params: &Params, now: i64) -> Result<(), String> {
        if self.time_ticks != now {
            return Err(format!(
                "the plant state is at t = {} s, the instance at t = {} s",
                ticks_to_seconds(self.time_ticks),
                ticks_to_seconds(now)
            ));
        }
        if self.params != *params
            || *self.noise.params() != params.noise
            || *self.gust.params() != params.gust
        {
            return Err(
                "the plant state was built with other parameters than the instance holds".into(),
            );
        }
        let td = (params.t_d * TICKS_PER_SECOND as f64).round() as i64;
        let in_range =
            self.time_ticks.checked_add(td).is_some() && self.start_ticks.checked_sub(td).is_some();
        if self.t_d_ticks != td || self.time_ticks < self.start_ticks || !in_range {
            return Err("the plant's times are inconsistent (t_d, start and current time)".into());
        }
        if !self
            .q
            .iter()
            .chain(&self.w)
            .chain(&self.rotor)
            .all(|v| v.is_finite())
        {
            return Err("the plant's attitude, rates or rotor states are not finite".into());
        }
        let norm = self.q.iter().map(|c| c * c).sum::<f64>().sqrt();
        if (norm - 1.0).abs() > 1e-12 {
            return Err(format!("the attitude quaternion has norm {norm}, not 1"));
        }
        let of_euler = body::quaternion_of_euler(self.euler);
        let dot: f64 = (0..4).map(|i| of_euler[i] * self.q[i]).sum();
        if !self.euler.iter().all(|a| a.is_finite()) || (dot.abs() - 1.0).abs() > 1e-9 {
            return Err("the Euler angles do not describe the attitude quaternion".into());
        }
        let (lo, hi) = match params.response {
            Response::Speed => (params.omega_min, params.omega_max),
            Response::Thrust => params.thrust_range(),
        };
        if let Some(i) = (0..4).find(|&i| !(lo..=hi).contains(&self.rotor[i])) {
            return Err(format!(
                "rotor {} is at {} outside its range {lo} to {hi}",
                i + 1,
                self.rotor[i]
            ));
        }
        if self.history.capacity() != params.delay_capacity as usize
            || self.history.rest() != rest_command(params)
        {
            return Err(
                "the command history does not match delay_capacity, mass and tau_*_0".into(),
            );
        }
        self.history.check(self.time_ticks)
    }
}

/// `angles` with phi and psi moved by the multiple of 2 pi that brings them nearest `previous`.
fn unwrapped(angles: [f64; 3], previous: [f64; 3]) -> [f64; 3] {
    let tau = std::f64::consts::TAU;
    let near = |a: f64, p: f64| a + tau * ((p - a) / tau).round();
    [
        near(angles[0], previous[0]),
        angles[1],
        near(angles[2], previous[2]),
    ]
}

/// The command in force before the start: hover thrust and `tau_0`.
fn rest_command(p: &Params) -> [f64; 4] {
    [p.hover_thrust(), p.tau_0[0], p.tau_0[1], p.tau_0[2]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use plant_environment::{GustParams, NoiseParams};

    const MS: i64 = 1_000_000;

    fn inputs(u: [f64; 3]) -> Inputs {
        Inputs {
            u,
            thrust_offset: 0.0,
            d_tau: [0.0; 3],
        }
    }

    /// Runs `n` steps of `h` ticks with the inputs `cmd(t_s)` held over each; returns the plant.
    fn run(p: Params, h: i64, n: i64, cmd: impl Fn(f64) -> Inputs) -> RotorPlant {
        let mut plant = RotorPlant::new(p, 0).unwrap();
        for k in 0..n {
            plant.step(k * h, h, &cmd(ticks_to_seconds(k * h))).unwrap();
        }
        plant
    }

    #[test]
    fn hover_with_zero_torque_stays_level() {
        let plant = run(Params::default(), MS, 5000, |_| inputs([0.0; 3]));
        assert_eq!(plant.saturation(), Saturation::default());
        let worst = plant
            .attitude()
            .iter()
            .chain(&plant.omega())
            .chain(&plant.tau())
            .fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(worst < 1e-15, "{worst:e}");
        let hover = Params::default().hover_thrust() / 4.0;
        assert!(plant.thrusts().iter().all(|t| (t - hover).abs() < 1e-12));
    }

    #[test]
    fn a_constant_torque_arrives_after_the_delay_and_accelerates_the_body_by_tau_over_j() {
        let p = Params::default();
        let u = [0.3, 0.0, 0.0];
        let mut plant = RotorPlant::new(p.clone(), 0).unwrap();
        let mut t = 0;
        let mut step_to = |plant: &mut RotorPlant, until: i64| {
            while t < until {
                plant.step(t, MS, &inputs(u)).unwrap();
                t += MS;
            }
        };
        step_to(&mut plant, 40 * MS);
        assert_eq!(plant.tau(), [0.0; 3], "nothing before t_d");
        // The speed lag is first order with T = T_a, so the small-signal torque is the FOPTD's;
        // the square law makes the large signal differ by a few per cent at most.
        step_to(&mut plant, 140 * MS);
        let foptd = u[0] * (1.0 - (-1.0f64).exp());
        assert!(
            (plant.tau()[0] / foptd - 1.0).abs() < 0.03,
            "{:?}",
            plant.tau()
        );
        step_to(&mut plant, 1040 * MS);
        assert!(
            (plant.tau()[0] - u[0]).abs() < 1e-4 * u[0],
            "{:?}",
            plant.tau()
        );
        let w0 = plant.omega()[0];
        step_to(&mut plant, 1140 * MS);
        let accel = (plant.omega()[0] - w0) / 0.1;
        assert!((accel / (u[0] / p.j[0]) - 1.0).abs() < 1e-4, "{accel}");
        assert!(plant.omega()[1].abs() < 1e-12 && plant.omega()[2].abs() < 1e-12);
    }

    #[test]
    fn a_pure_yaw_command_turns_no_roll_or_pitch() {
        let plant = run(Params::default(), MS, 2000, |_| inputs([0.0, 0.0, 0.2]));
        let [phi, theta, psi] = plant.attitude();
        assert!(psi > 0.1, "{psi}");
        assert!(phi.abs() < 1e-15 && theta.abs() < 1e-15, "{phi} {theta}");
    }

    #[test]
    fn the_thrust_response_is_exactly_the_foptd_step() {
        let p = Params {
            response: Response::Thrust,
            ..Params::default()
        };
        let u = [0.3, -0.2, 0.1];
        for h in [MS, 7 * MS] {
            let mut plant = RotorPlant::new(p.clone(), 0).unwrap();
            let mut worst = 0.0f64;
            for k in 0..(1000 * MS / h) {
                plant.step(k * h, h, &inputs(u)).unwrap();
                let s = ticks_to_seconds((k + 1) * h) - p.t_d;
                let gain = if s > 0.0 {
                    1.0 - (-s / p.t_a).exp()
                } else {
                    0.0
                };
                for (tau, u) in plant.tau().iter().zip(u) {
                    worst = worst.max((tau - u * gain).abs());
                }
            }
            assert!(worst < 1e-14, "h = {h}: {worst:e}");
        }
    }

    #[test]
    fn saturation_keeps_roll_and_pitch_and_flags_the_yaw_cut() {
        let p = Params::default();
        let u = [0.5, -0.4, 3.0];
        let plant = run(p, MS, 1500, |_| inputs(u));
        let sat = plant.saturation();
        assert!(sat.yaw && !sat.roll_pitch && !sat.thrust, "{sat:?}");
        let tau = plant.tau();
        assert!(
            (tau[0] - u[0]).abs() < 1e-4 && (tau[1] - u[1]).abs() < 1e-4,
            "{tau:?}"
        );
        assert!(tau[2] > 0.3 && tau[2] < u[2], "{tau:?}");
        let (lo, hi) = Params::default().thrust_range();
        assert!(plant
            .thrusts()
            .iter()
            .all(|t| (lo - 1e-9..=hi + 1e-9).contains(t)));
    }

    #[test]
    fn the_quaternion_keeps_unit_norm_while_tumbling() {
        let p = Params {
            omega_0: [3.0, -5.0, 7.0],
            j_r: 1e-3,
            ..Params::default()
        };
        let plant = run(p, 7 * MS, 2000, |t| {
            inputs([0.5 * t.sin(), 0.3, -0.2 * t.cos()])
        });
        let norm = plant.quaternion().iter().map(|c| c * c).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 4.0 * f64::EPSILON, "{norm}");
    }

    #[test]
    fn pitching_through_the_vertical_is_smooth_inside_and_folded_in_the_euler_outputs() {
        // A pure pitch rate from level, no torque: q(t) = (cos(w t/2), 0, sin(w t/2), 0).
        let w = 2.0;
        let p = Params {
            omega_0: [0.0, w, 0.0],
            ..Params::default()
        };
        let mut plant = RotorPlant::new(p, 0).unwrap();
        for k in 0..1200 {
            plant.step(k * MS, MS, &inputs([0.0; 3])).unwrap();
            let a = w * ticks_to_seconds((k + 1) * MS);
            let exact = [(0.5 * a).cos(), 0.0, (0.5 * a).sin(), 0.0];
            let q = plant.quaternion();
            let err = (0..4).map(|i| (q[i] - exact[i]).abs()).fold(0.0, f64::max);
            assert!(err < 1e-12, "t = {k} ms: {err:e}");
            let [phi, theta, psi] = plant.attitude();
            if a < std::f64::consts::FRAC_PI_2 - 1e-3 {
                assert!((theta - a).abs() < 1e-9 && phi.abs() < 1e-9 && psi.abs() < 1e-9);
            } else if a > std::f64::consts::FRAC_PI_2 + 1e-3 {
                // Over the top: theta turns back and phi, psi report the half turn.
                let pi = std::f64::consts::PI;
                assert!((theta - (pi - a)).abs() < 1e-9, "{theta} at {a}");
                assert!((phi.abs() - pi).abs() < 1e-9 && (psi.abs() - pi).abs() < 1e-9);
            }
        }
        let truth = plant.truth(&inputs([0.0; 3])).unwrap();
        assert!(truth.f1.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn a_roll_past_half_a_turn_reports_a_continuous_phi() {
        let p = Params {
            omega_0: [4.0, 0.0, 0.0],
            attitude_0: [3.0, 0.0, -3.1],
            ..Params::default()
        };
        let plant = run(p, MS, 1000, |_| inputs([0.0; 3]));
        let [phi, theta, psi] = plant.attitude();
        assert!(
            (phi - 7.0).abs() < 1e-9 && theta.abs() < 1e-12,
            "{phi} {theta}"
        );
        assert!((psi + 3.1).abs() < 1e-12, "{psi}");
        let mut spoiled = plant.clone();
        spoiled.euler[0] += 0.1;
        let e = spoiled
            .check_restored(plant.params(), plant.time_ticks())
            .unwrap_err();
        assert!(e.contains("Euler"), "{e}");
    }

    #[test]
    fn the_truth_outputs_are_the_derivatives_along_the_motion() {
        // Speed response with spin inertia, unequal time constants and a gust: every term of f2
        // and of the derivative chains is active. Central differences of the outputs over +-1 ms.
        let p = Params {
            j_r: 2e-4,
            t_up: 0.05,
            t_down: 0.12,
            t_d: 0.0,
            omega_0: [0.8, -0.6, 1.1],
            attitude_0: [0.4, -0.5, 0.3],
            gust: GustParams {
                rms: [0.05, 0.03, 0.02],
                ..GustParams::default()
            },
            ..Params::default()
        };
        let i = Inputs {
            u: [0.4, -0.3, 0.1],
            thrust_offset: 2.0,
            d_tau: [0.05, -0.05, 0.05],
        };
        let mut plant = RotorPlant::new(p.clone(), 0).unwrap();
        let h = 100_000; // 0.1 ms
        let mut samples = Vec::new();
        for k in 0..3000 {
            samples.push((
                plant.attitude(),
                plant.omega(),
                plant.tau(),
                plant.truth(&i).unwrap(),
            ));
            plant.step(k * h, h, &i).unwrap();
        }
        let dt = 1e-4;
        let k = 2000;
        let (a, w, tau, tr) = samples[k];
        let euler = crate::jet::euler_rates(a[0], a[1], w);
        let j = p.j;
        for c in 0..3 {
            assert!((tr.f1[c] - (euler[c] - w[c])).abs() < 1e-14);
            let d1 = |s: &dyn Fn(usize) -> f64| (s(k + 1) - s(k - 1)) / (2.0 * dt);
            let d2 = |s: &dyn Fn(usize) -> f64| (s(k + 1) - 2.0 * s(k) + s(k - 1)) / (dt * dt);
            let f1 = |n: usize| samples[n].3.f1[c];
            let f2 = |n: usize| samples[n].3.f2[c];
            let tau_c = |n: usize| samples[n].2[c];
            let w_c = |n: usize| samples[n].1[c];
            let close = |x: f64, y: f64, tol: f64| (x - y).abs() < tol * (1.0 + y.abs());
            assert!(
                close(tr.f1_d1[c], d1(&f1), 1e-6),
                "f1_d1 {c}: {} vs {}",
                tr.f1_d1[c],
                d1(&f1)
            );
            assert!(
                close(tr.f1_d2[c], d2(&f1), 1e-4),
                "f1_d2 {c}: {} vs {}",
                tr.f1_d2[c],
                d2(&f1)
            );
            assert!(
                close(tr.f2_d1[c], d1(&f2), 1e-6),
                "f2_d1 {c}: {} vs {}",
                tr.f2_d1[c],
                d1(&f2)
            );
            // J w' = tau + f2, and f3 from the torque's own rate.
            assert!(close(j[c] * d1(&w_c), tau[c] + tr.f2[c], 1e-6), "J w' {c}");
            let f3 = p.t_a * d1(&tau_c) + tau[c] - i.u[c];
            assert!(close(tr.f3[c], f3, 1e-6), "f3 {c}: {} vs {f3}", tr.f3[c]);
        }
    }

    #[test]
    fn sensor_noise_is_seeded_and_on_the_measurements_only() {
        let noisy = |seed| Params {
            noise: NoiseParams {
                angle_std: 1e-3,
                rate_std: 1e-2,
                torque_std: 1e-3,
                seed,
            },
            ..Params::default()
        };
        let cmd = |t: f64| inputs([0.2 * t.sin(), 0.1, -0.1]);
        let clean = run(Params::default(), MS, 200, cmd);
        let a = run(noisy(4), MS, 200, cmd);
        let b = run(noisy(5), MS, 200, cmd);
        let state: Vec<f64> = [clean.attitude(), clean.omega(), clean.tau()].concat();
        assert_eq!(clean.measured().to_vec(), state, "off is exactly the state");
        assert_eq!(
            [a.attitude(), a.omega(), a.tau()].concat(),
            state,
            "noise never feeds back"
        );
        assert_eq!(
            a.measured(),
            run(noisy(4), MS, 200, cmd).measured(),
            "same seed, same run"
        );
        assert_ne!(a.measured(), b.measured());
        for (i, (m, s)) in a.measured().iter().zip(&state).enumerate() {
            let std = [1e-3, 1e-2, 1e-3][i / 3];
            assert!(m != s && (m - s).abs() < 6.0 * std, "channel {i}");
        }
    }

    #[test]
    fn runs_are_deterministic_and_a_restored_state_continues_bit_identically() {
        let p = Params {
            j_r: 1e-4,
            ..Params::default()
        };
        let cmd = |t: f64| inputs([0.4 * (3.0 * t).sin(), -0.2, 0.1 * t]);
        let a = run(p.clone(), MS, 300, cmd);
        let b = run(p.clone(), MS, 300, cmd);
        let bytes = postcard::to_allocvec(&a).unwrap();
        assert_eq!(bytes, postcard::to_allocvec(&b).unwrap());
        let mut restored: RotorPlant = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(restored.check_restored(&p, 300 * MS), Ok(()));
        let mut a = a;
        for k in 300..400 {
            let i = cmd(ticks_to_seconds(k * MS));
            a.step(k * MS, MS, &i).unwrap();
            restored.step(k * MS, MS, &i).unwrap();
        }
        assert_eq!(
            postcard::to_allocvec(&a).unwrap(),
            postcard::to_allocvec(&restored).unwrap()
        );
    }

    #[test]
    fn a_restored_state_that_no_run_could_leave_is_refused_by_name() {
        let p = Params::default();
        let good = run(p.clone(), MS, 50, |_| inputs([0.1, 0.0, 0.0]));
        let now = 50 * MS;
        type Spoil = fn(&mut RotorPlant);
        let cases: [(Spoil, &str); 4] = [
            (|s| s.q = [2.0, 0.0, 0.0, 0.0], "norm"),
            (|s| s.rotor[2] = 1e4, "rotor 3"),
            (|s| s.w[1] = f64::NAN, "not finite"),
            (|s| s.params.mass = 2.0, "other parameters"),
        ];
        for (spoil, what) in cases {
            let mut s = good.clone();
            spoil(&mut s);
            let e = s.check_restored(&p, now).unwrap_err();
            assert!(e.contains(what), "{what}: {e}");
        }
        assert!(good
            .check_restored(&p, now + 1)
            .unwrap_err()
            .contains("t = "));
    }

    #[test]
    fn parameters_that_cannot_hover_are_refused_by_name() {
        for (p, what) in [
            (
                Params {
                    mass: 20.0,
                    ..Params::default()
                },
                "mass",
            ),
            (
                Params {
                    omega_min: 700.0,
                    ..Params::default()
                },
                "rotor.omega_min",
            ),
            (
                Params {
                    k_f: 0.0,
                    ..Params::default()
                },
                "rotor.k_F",
            ),
        ] {
            let e = RotorPlant::new(p, 0).unwrap_err().to_string();
            assert!(e.contains(what), "{what}: {e}");
        }
    }
}
