//! The desired attitude and its first three derivatives, analytic (no FMI here).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One angle and its derivatives: `[x, x', x'', x''']` (rad, rad/s, rad/s^2, rad/s^3).
pub type Jet = [f64; 4];

/// `a sin(w t + p)` and its first three derivatives.
fn sine(a: f64, w: f64, p: f64, t: f64) -> Jet {
    let (s, c) = (w * t + p).sin_cos();
    [a * s, a * w * c, -a * w * w * s, -a * w * w * w * c]
}

/// Inclusive ranges of the `custom` profile's parameters, `(min, max)`, declared in the variable
/// table. Within them every output is finite at any time the layer reaches (|t| <= 1e9 s): the
/// third derivative is at most amplitude (2 pi frequency)^3 = 2 pi (200 pi)^3 ~ 1.6e9 rad/s^3.
pub mod range {
    use std::f64::consts::PI;

    /// `offset`, `step_height` (rad): a full turn either way.
    pub const ANGLE: (f64, f64) = (-2.0 * PI, 2.0 * PI);
    /// `amplitude` (rad): a full turn.
    pub const AMPLITUDE: (f64, f64) = (0.0, 2.0 * PI);
    /// `frequency` (Hz): an attitude loop's bandwidth is a few Hz; 100 Hz is far beyond it.
    pub const FREQUENCY: (f64, f64) = (0.0, 100.0);
    /// `phase` (rad).
    pub const PHASE: (f64, f64) = (-2.0 * PI, 2.0 * PI);
    /// `step_time` (s): the layer's time range.
    pub const TIME: (f64, f64) = (-1e9, 1e9);
}

/// The per-axis `custom` profile: offset + a step + a sine, in absolute simulation time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AxisProfile {
    /// rad
    pub offset: f64,
    /// s
    pub step_time: f64,
    /// rad, added for t >= step_time
    pub step_height: f64,
    /// rad
    pub amplitude: f64,
    /// Hz
    pub frequency: f64,
    /// rad
    pub phase: f64,
}

impl AxisProfile {
    pub fn at(&self, t: f64) -> Jet {
        let mut j = sine(self.amplitude, 2.0 * PI * self.frequency, self.phase, t);
        j[0] += self.offset;
        // The step contributes nothing to the derivatives (it is a jump, not a ramp).
        if t >= self.step_time {
            j[0] += self.step_height;
        }
        j
    }
}

/// Which trajectory the reference produces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Trajectory {
    /// Section 5 of the paper.
    Paper,
    /// Per axis (phi, theta, psi): [`AxisProfile`].
    Custom([AxisProfile; 3]),
}

const DEG: f64 = PI / 180.0;

impl Trajectory {
    /// `[phi, theta, psi]` jets at time `t` (s).
    pub fn at(&self, t: f64) -> [Jet; 3] {
        match self {
            Trajectory::Paper => {
                let phi = [0.0; 4];
                let theta = sine(30.0 * DEG, 2.0 * PI / 10.0, 0.0, t);
                let psi = if t < 16.0 {
                    [0.0; 4]
                } else if t < 32.0 {
                    [5.0 * DEG, 0.0, 0.0, 0.0]
                } else {
                    sine(10.0 * DEG, 2.0 * PI / 8.0, 0.0, t)
                };
                [phi, theta, psi]
            }
            Trajectory::Custom(axes) => [axes[0].at(t), axes[1].at(t), axes[2].at(t)],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each derivative against a central difference of the one below it.
    fn check_derivatives(traj: &Trajectory, times: &[f64]) {
        let d = 1e-5;
        for &t in times {
            let (lo, hi, mid) = (traj.at(t - d), traj.at(t + d), traj.at(t));
            for axis in 0..3 {
                for k in 0..3 {
                    let fd = (hi[axis][k] - lo[axis][k]) / (2.0 * d);
                    let an = mid[axis][k + 1];
                    let tol = 1e-6 * (1.0 + an.abs());
                    assert!(
                        (fd - an).abs() < tol,
                        "t = {t}, axis {axis}, derivative {}: analytic {an}, finite difference {fd}",
                        k + 1
                    );
                }
            }
        }
    }

    #[test]
    fn paper_derivatives_match_finite_differences() {
        // Away from the jumps at 16 s and 32 s.
        check_derivatives(
            &Trajectory::Paper,
            &[0.3, 2.5, 7.1, 12.0, 20.0, 33.3, 41.7, 49.9],
        );
    }

    #[test]
    fn paper_values_at_known_instants() {
        let p = Trajectory::Paper;
        assert!((p.at(2.5)[1][0] - 30.0 * DEG).abs() < 1e-15);
        assert_eq!(p.at(20.0)[2], [5.0 * DEG, 0.0, 0.0, 0.0]);
        assert_eq!(p.at(15.999)[2], [0.0; 4]);
        assert!((p.at(34.0)[2][0] - 10.0 * DEG).abs() < 1e-15);
        assert_eq!(p.at(10.0)[0], [0.0; 4]);
    }

    #[test]
    fn custom_profile_combines_offset_step_and_sine() {
        let axis = AxisProfile {
            offset: 0.1,
            step_time: 1.0,
            step_height: 0.2,
            amplitude: 0.05,
            frequency: 0.5,
            phase: 0.3,
        };
        let c = Trajectory::Custom([axis, AxisProfile::default(), axis]);
        check_derivatives(&c, &[0.2, 1.7, 3.3]);
        assert!(c.at(1.0).iter().flatten().all(|x| x.is_finite()));
        let before = c.at(0.5)[0][0];
        let after = c.at(1.0)[0][0];
        let sine_only = |t: f64| 0.05 * (PI * t + 0.3).sin();
        assert!((before - (0.1 + sine_only(0.5))).abs() < 1e-15);
        assert!((after - (0.3 + sine_only(1.0))).abs() < 1e-15);
        assert_eq!(c.at(1.0)[1], [0.0; 4]);
    }

    #[test]
    fn the_extremes_of_the_ranges_give_finite_outputs_at_any_time() {
        let extreme = AxisProfile {
            offset: range::ANGLE.1,
            step_time: range::TIME.0,
            step_height: range::ANGLE.1,
            amplitude: range::AMPLITUDE.1,
            frequency: range::FREQUENCY.1,
            phase: range::PHASE.0,
        };
        let c = Trajectory::Custom([extreme; 3]);
        for t in [-1e9, -1.0, 0.0, 0.0123, 1e9] {
            let jets = c.at(t);
            assert!(
                jets.iter().flatten().all(|x| x.is_finite()),
                "t = {t}: {jets:?}"
            );
            let bound = range::AMPLITUDE.1 * (2.0 * PI * range::FREQUENCY.1).powi(3);
            assert!(jets[0][3].abs() <= bound * (1.0 + 1e-12));
        }
    }
}
