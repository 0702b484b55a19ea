//! The four rotors: a first-order response of each rotor's state (speed or thrust, see
//! [`Response`]) toward its target, with a spin-up and a spin-down time constant, thrust
//! `k_F w^2`, drag torque `k_M w^2` (in the mixer's yaw row) and the spin momentum.
//!
//! A target is constant between two delay breakpoints, so each rotor moves monotonically toward
//! it and the time constant does not change inside a piece: the response is solved exactly,
//! `x(s) = x_c + (x0 - x_c) exp(-s / T)`, never integrated.

use crate::mixer::SPIN;
use crate::params::{Params, Response};

/// A quantity of each rotor and its first two time derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rates {
    pub value: [f64; 4],
    pub d1: [f64; 4],
    pub d2: [f64; 4],
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotors {
    pub response: Response,
    pub k_f: f64,
    pub j_r: f64,
    pub t_up: f64,
    pub t_down: f64,
    pub omega_min: f64,
    pub omega_max: f64,
}

impl Rotors {
    pub fn new(p: &Params) -> Self {
        Rotors {
            response: p.response,
            k_f: p.k_f,
            j_r: p.j_r,
            t_up: p.t_up,
            t_down: p.t_down,
            omega_min: p.omega_min,
            omega_max: p.omega_max,
        }
    }

    /// The rotor state that produces `thrust` (allocated, so within the thrust range).
    pub fn state_for(&self, thrust: f64) -> f64 {
        match self.response {
            Response::Speed => (thrust / self.k_f)
                .sqrt()
                .clamp(self.omega_min, self.omega_max),
            Response::Thrust => thrust,
        }
    }

    /// The time constant of each rotor at `x` heading for `target`.
    #[inline]
    pub fn time_constants(&self, x: [f64; 4], target: [f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| {
            if target[i] > x[i] {
                self.t_up
            } else {
                self.t_down
            }
        })
    }

    /// The rotor states and their right derivatives at `x` with `target` held.
    pub fn state_rates(&self, x: [f64; 4], target: [f64; 4]) -> Rates {
        rates(x, target, &self.time_constants(x, target))
    }

    /// Thrusts (N) of rotor states `x`.
    pub fn thrust_of(&self, x: [f64; 4]) -> [f64; 4] {
        match self.response {
            Response::Speed => x.map(|w| self.k_f * w * w),
            Response::Thrust => x,
        }
    }

    /// Speeds (rad/s) of rotor states `x`.
    pub fn speed_of(&self, x: [f64; 4]) -> [f64; 4] {
        match self.response {
            Response::Speed => x,
            Response::Thrust => x.map(|t| (t / self.k_f).sqrt()),
        }
    }

    /// Thrusts and their derivatives from the rotor states' ([`Self::state_rates`]).
    pub fn thrust(&self, s: &Rates) -> Rates {
        match self.response {
            Response::Thrust => *s,
            Response::Speed => {
                let k = self.k_f;
                Rates {
                    value: self.thrust_of(s.value),
                    d1: std::array::from_fn(|i| 2.0 * k * s.value[i] * s.d1[i]),
                    d2: std::array::from_fn(|i| {
                        2.0 * k * (s.d1[i] * s.d1[i] + s.value[i] * s.d2[i])
                    }),
                }
            }
        }
    }

    /// Spin momentum about body z `h = J_r sum(spin_i w_i)` and its first two derivatives.
    pub fn momentum(&self, s: &Rates) -> [f64; 3] {
        if self.response == Response::Thrust || self.j_r == 0.0 {
            return [0.0; 3];
        }
        let sum = |v: &[f64; 4]| self.j_r * (0..4).map(|i| SPIN[i] * v[i]).sum::<f64>();
        [sum(&s.value), sum(&s.d1), sum(&s.d2)]
    }
}

/// One rotor's exact response over sub-steps of one piece: the gains `1 - exp(-dt / T)` at half
/// and full sub-step, fixed per piece because the direction (hence T) is.
#[derive(Clone, Copy, Debug)]
pub struct PieceResponse {
    pub target: [f64; 4],
    pub tc: [f64; 4],
    pub gain_half: [f64; 4],
    pub gain_full: [f64; 4],
}

impl PieceResponse {
    pub fn new(rotors: &Rotors, x0: [f64; 4], target: [f64; 4], dt: f64) -> Self {
        let tc = rotors.time_constants(x0, target);
        PieceResponse {
            target,
            tc,
            gain_half: tc.map(|t| -(-0.5 * dt / t).exp_m1()),
            gain_full: tc.map(|t| -(-dt / t).exp_m1()),
        }
    }

    /// States after a gain from `x0`.
    #[inline]
    pub fn advance(&self, x0: [f64; 4], gain: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| x0[i] + (self.target[i] - x0[i]) * gain[i])
    }

    /// States and derivatives at `x`, on this piece's time constants.
    #[inline]
    pub fn rates_at(&self, x: [f64; 4]) -> Rates {
        rates(x, self.target, &self.tc)
    }
}

/// `x' = (target - x) / T`, `x'' = -x' / T`.
#[inline]
fn rates(x: [f64; 4], target: [f64; 4], tc: &[f64; 4]) -> Rates {
    let d1: [f64; 4] = std::array::from_fn(|i| (target[i] - x[i]) / tc[i]);
    Rates {
        value: x,
        d1,
        d2: std::array::from_fn(|i| -d1[i] / tc[i]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spin_up_and_spin_down_follow_their_own_time_constants() {
        let p = Params {
            t_up: 0.02,
            t_down: 0.05,
            ..Params::default()
        };
        let r = Rotors::new(&p);
        let x0 = [400.0, 400.0, 400.0, 400.0];
        let target = [500.0, 300.0, 400.0, 450.0];
        let piece = PieceResponse::new(&r, x0, target, 0.01);
        let x = piece.advance(x0, &piece.gain_full);
        let e = |t: f64| (-0.01 / t).exp();
        assert!((x[0] - (500.0 - 100.0 * e(0.02))).abs() < 1e-12);
        assert!((x[1] - (300.0 + 100.0 * e(0.05))).abs() < 1e-12);
        assert_eq!(x[2], 400.0);
        let rates = r.state_rates(x0, target);
        assert_eq!(rates.d1[0], 100.0 / 0.02);
        assert_eq!(rates.d1[1], -100.0 / 0.05);
        assert_eq!(rates.d2[1], 100.0 / 0.05 / 0.05);
    }

    #[test]
    fn thrust_derivatives_follow_the_square_law() {
        let r = Rotors::new(&Params::default());
        let s = Rates {
            value: [430.0; 4],
            d1: [50.0, -20.0, 0.0, 10.0],
            d2: [-500.0, 200.0, 0.0, -100.0],
        };
        let t = r.thrust(&s);
        // T(t) = k w(t)^2 along w(t) = w + w' t + w'' t^2 / 2, differenced.
        let h = 1e-5;
        for i in 0..4 {
            let w = |t: f64| s.value[i] + s.d1[i] * t + 0.5 * s.d2[i] * t * t;
            let thrust = |t: f64| r.k_f * w(t) * w(t);
            let fd1 = (thrust(h) - thrust(-h)) / (2.0 * h);
            let fd2 = (thrust(h) - 2.0 * thrust(0.0) + thrust(-h)) / (h * h);
            assert!((t.d1[i] - fd1).abs() < 1e-9, "{i}");
            assert!((t.d2[i] - fd2).abs() < 1e-4 * (1.0 + fd2.abs()), "{i}");
        }
    }
}
