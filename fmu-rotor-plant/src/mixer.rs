//! X-configuration mixing (the paper's Eq. 5 with the total-thrust row) and its inverse, the
//! allocation of a collective thrust and three torques to four rotor thrusts within their limits.
//!
//! Rows of the mixing matrix `M`, columns the rotors 1..4, `a = l sqrt(2)/2`, `k = k_M / k_F`:
//!
//! ```text
//! F     = T1 + T2 + T3 + T4
//! tau_x = a (-T1 + T2 + T3 - T4)
//! tau_y = a ( T1 - T2 + T3 - T4)
//! tau_z = k ( T1 + T2 - T3 - T4)
//! ```
//!
//! The rows are orthogonal, so `M^-1 = M^T diag(1/4, 1/(4a^2), 1/(4a^2), 1/(4k^2))` exactly.
//! The yaw row is the rotors' drag reaction `k_M w^2 = k T`: rotors 1 and 2 spin about -z,
//! rotors 3 and 4 about +z ([`SPIN`]).

use nalgebra::{Matrix4, Vector4};

/// Spin direction of each rotor about body z (+1: angular momentum along +z).
pub const SPIN: [f64; 4] = [-1.0, -1.0, 1.0, 1.0];

/// Which parts of a command the allocation had to cut, in priority order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Saturation {
    /// Roll and pitch torque scaled down together (their direction kept): the rotors' thrust
    /// range is narrower than the differential thrust they need.
    pub roll_pitch: bool,
    /// The collective thrust moved to make room for roll and pitch.
    pub thrust: bool,
    /// The yaw torque scaled down to what is left.
    pub yaw: bool,
}

impl Saturation {
    pub fn any(self) -> bool {
        self.roll_pitch || self.thrust || self.yaw
    }

    /// Either flag set in `self` or `o`.
    pub fn or(self, o: Saturation) -> Saturation {
        Saturation {
            roll_pitch: self.roll_pitch || o.roll_pitch,
            thrust: self.thrust || o.thrust,
            yaw: self.yaw || o.yaw,
        }
    }
}

/// The mixer of one airframe: `M`, its inverse and the per-rotor thrust range.
#[derive(Clone, Debug, PartialEq)]
pub struct Mixer {
    mix: Matrix4<f64>,
    unmix: Matrix4<f64>,
    thrust_min: f64,
    thrust_max: f64,
}

impl Mixer {
    /// Arm length `l` (m), drag-to-thrust ratio `k = k_M / k_F` (m), rotor thrust range (N).
    /// The caller has validated `l, k > 0` and `0 <= thrust_min < thrust_max`.
    pub fn new(l: f64, k: f64, thrust_min: f64, thrust_max: f64) -> Self {
        let a = l * std::f64::consts::FRAC_1_SQRT_2;
        #[rustfmt::skip]
        let mix = Matrix4::new(
            1.0, 1.0, 1.0, 1.0,
            -a, a, a, -a,
            a, -a, a, -a,
            k, k, -k, -k,
        );
        let row_norms = Vector4::new(4.0, 4.0 * a * a, 4.0 * a * a, 4.0 * k * k);
        let unmix = mix.transpose() * Matrix4::from_diagonal(&row_norms.map(|n| 1.0 / n));
        Mixer {
            mix,
            unmix,
            thrust_min,
            thrust_max,
        }
    }

    pub fn thrust_range(&self) -> (f64, f64) {
        (self.thrust_min, self.thrust_max)
    }

    /// `[tau_x, tau_y, tau_z]` produced by rotor thrusts `t` (or their derivatives: linear).
    pub fn torque(&self, t: [f64; 4]) -> [f64; 3] {
        let w = self.mix * Vector4::from(t);
        [w[1], w[2], w[3]]
    }

    /// `[F, tau_x, tau_y, tau_z]` of rotor thrusts `t`.
    pub fn wrench(&self, t: [f64; 4]) -> [f64; 4] {
        (self.mix * Vector4::from(t)).into()
    }

    /// Rotor thrusts for collective thrust `f` and torque `tau`, within the thrust range. When
    /// the exact inverse does not fit: roll and pitch are kept first (scaled together only when
    /// no collective fits them), then the collective (moved as little as possible), and yaw gets
    /// what is left (scaled). Bounded work, no allocation.
    pub fn allocate(&self, f: f64, tau: [f64; 3]) -> ([f64; 4], Saturation) {
        let (lo, hi) = (self.thrust_min, self.thrust_max);
        let col = |v: Vector4<f64>| -> [f64; 4] { (self.unmix * v).into() };
        let exact = col(Vector4::new(f, tau[0], tau[1], tau[2]));
        if exact.iter().all(|t| (lo..=hi).contains(t)) {
            return (exact, Saturation::default());
        }
        let mut sat = Saturation::default();
        let mut roll_pitch = col(Vector4::new(0.0, tau[0], tau[1], 0.0));
        let yaw = col(Vector4::new(0.0, 0.0, 0.0, tau[2]));
        let (rp_min, rp_max) = min_max(&roll_pitch);
        if rp_max - rp_min > hi - lo {
            let scale = (hi - lo) / (rp_max - rp_min);
            roll_pitch = roll_pitch.map(|r| r * scale);
            sat.roll_pitch = true;
        }
        let (rp_min, rp_max) = min_max(&roll_pitch);
        let per_rotor = f / 4.0;
        // lo - rp_min <= hi - rp_max after the scaling above (up to rounding, hence the max).
        let collective = per_rotor.clamp(lo - rp_min, (hi - rp_max).max(lo - rp_min));
        sat.thrust = collective != per_rotor;
        let base: [f64; 4] = std::array::from_fn(|i| collective + roll_pitch[i]);
        let mut yaw_scale = 1.0f64;
        for i in 0..4 {
            let room = if yaw[i] > 0.0 {
                (hi - base[i]) / yaw[i]
            } else if yaw[i] < 0.0 {
                (lo - base[i]) / yaw[i]
            } else {
                continue;
            };
            yaw_scale = yaw_scale.min(room.max(0.0));
        }
        sat.yaw = yaw_scale < 1.0;
        let thrust = std::array::from_fn(|i| (base[i] + yaw_scale * yaw[i]).clamp(lo, hi));
        (thrust, sat)
    }
}

fn min_max(v: &[f64; 4]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper-matching airframe's numbers (presets/plant/rotor-paper.ssv).
    fn mixer() -> Mixer {
        Mixer::new(0.35, 0.025, 0.4, 18.0)
    }

    #[test]
    fn allocation_inverts_the_mixing_exactly_inside_the_limits() {
        let m = mixer();
        for (f, tau) in [
            (29.42, [0.0, 0.0, 0.0]),
            (29.42, [0.7, -0.7, 0.27]),
            (20.0, [-1.5, 0.3, -0.1]),
            (40.0, [0.01, 2.0, 0.05]),
        ] {
            let (t, sat) = m.allocate(f, tau);
            assert!(!sat.any(), "{f} {tau:?}: {sat:?}");
            let back = m.wrench(t);
            let want = [f, tau[0], tau[1], tau[2]];
            for i in 0..4 {
                assert!(
                    (back[i] - want[i]).abs() < 1e-13 * (1.0 + want[i].abs()),
                    "{back:?}"
                );
            }
            assert_eq!(m.torque(t), [back[1], back[2], back[3]]);
        }
    }

    #[test]
    fn the_yaw_row_is_the_drag_reaction_of_the_spin_directions() {
        let m = mixer();
        let t = [1.0, 2.0, 3.0, 4.0];
        let drag: f64 = (0..4).map(|i| -SPIN[i] * 0.025 * t[i]).sum();
        assert!((m.torque(t)[2] - drag).abs() < 1e-15);
    }

    #[test]
    fn roll_and_pitch_are_kept_before_yaw() {
        let m = mixer();
        let hover = 29.42;
        // Yaw alone beyond authority: roll and pitch exact, thrust exact, yaw cut.
        let (t, sat) = m.allocate(hover, [0.5, -0.3, 5.0]);
        let w = m.wrench(t);
        assert_eq!(
            sat,
            Saturation {
                yaw: true,
                ..Default::default()
            }
        );
        assert!((w[0] - hover).abs() < 1e-12 && (w[1] - 0.5).abs() < 1e-12);
        assert!((w[2] + 0.3).abs() < 1e-12 && w[3] > 0.0 && w[3] < 5.0);
        // Some rotor sits at a limit: yaw got all that was left.
        assert!(t.iter().any(|&x| x == 0.4 || x == 18.0), "{t:?}");
        // Roll and pitch beyond what any collective fits: scaled, direction kept, rotors 3 and 4
        // span the whole range, so no yaw is left.
        let (t, sat) = m.allocate(hover, [20.0, 10.0, 0.2]);
        assert!(sat.roll_pitch && sat.yaw, "{sat:?}");
        let w = m.wrench(t);
        assert!(
            (w[1] / w[2] - 2.0).abs() < 1e-12 && w[3].abs() < 1e-12,
            "{w:?}"
        );
        assert!(
            (t[2] - 18.0).abs() < 1e-12 && (t[3] - 0.4).abs() < 1e-12,
            "{t:?}"
        );
        // Roll that fits only with another collective: the thrust moves, roll stays exact.
        let (t, sat) = m.allocate(8.0, [3.0, 0.0, 0.0]);
        let w = m.wrench(t);
        assert!(sat.thrust && !sat.roll_pitch && !sat.yaw, "{sat:?}");
        assert!((w[1] - 3.0).abs() < 1e-12 && w[0] > 8.0, "{w:?}");
        assert!(t.iter().all(|&x| (0.4..=18.0).contains(&x)));
    }
}
