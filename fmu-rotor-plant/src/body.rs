//! Rigid-body rotation: the attitude as a unit quaternion (body to inertial, `[w, x, y, z]`),
//! Euler's equations with the rotors' spin momentum `h` about body z:
//!
//! ```text
//! q' = q (0, w) / 2
//! J w' = tau - w x (J w + h e_z) - h' e_z + d
//! ```
//!
//! `tau` is the torque the rotors' thrusts and drag deliver (Eq. 5); the rest is the lumped
//! torque disturbance f2 of the controller's model.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// The quaternion of ZYX Euler angles, `R = Rz(psi) Ry(theta) Rx(phi)`.
pub fn quaternion_of_euler(angles: [f64; 3]) -> [f64; 4] {
    let q = UnitQuaternion::from_euler_angles(angles[0], angles[1], angles[2]);
    [q.w, q.i, q.j, q.k]
}

/// ZYX Euler angles `[phi, theta, psi]` of a unit quaternion: theta in [-pi/2, pi/2], phi and
/// psi in [-pi, pi]. At the pole itself psi is reported 0 and the turn about the vertical goes
/// to phi (nalgebra's convention).
pub fn euler_of_quaternion(q: [f64; 4]) -> [f64; 3] {
    let u = UnitQuaternion::new_unchecked(Quaternion::new(q[0], q[1], q[2], q[3]));
    let (phi, theta, psi) = u.euler_angles();
    [phi, theta, psi]
}

/// `q' = q (0, w) / 2`.
#[inline]
pub fn quaternion_rate(q: [f64; 4], w: [f64; 3]) -> [f64; 4] {
    let d = Quaternion::new(q[0], q[1], q[2], q[3]) * Quaternion::from_imag(Vector3::from(w)) * 0.5;
    [d.w, d.i, d.j, d.k]
}

/// `q / |q|`: the sub-step's rounding drift taken out.
#[inline]
pub fn normalized(q: [f64; 4]) -> [f64; 4] {
    let n = Quaternion::new(q[0], q[1], q[2], q[3]).normalize();
    [n.w, n.i, n.j, n.k]
}

/// f2 = `-w x (J w + h e_z) - h' e_z + d` with `h = [h, h']`.
#[inline]
pub fn lumped_torque(j: [f64; 3], w: [f64; 3], h: [f64; 2], d: [f64; 3]) -> [f64; 3] {
    let wv = Vector3::from(w);
    let l = Vector3::new(j[0] * w[0], j[1] * w[1], j[2] * w[2] + h[0]);
    let g = -wv.cross(&l);
    [g[0] + d[0], g[1] + d[1], g[2] - h[1] + d[2]]
}

/// df2/dt along the motion: `-w' x (J w + h e_z) - w x (J w' + h' e_z) - h'' e_z + d'`.
#[inline]
pub fn lumped_torque_rate(
    j: [f64; 3],
    w: [f64; 3],
    w1: [f64; 3],
    h: [f64; 3],
    d1: [f64; 3],
) -> [f64; 3] {
    let (wv, w1v) = (Vector3::from(w), Vector3::from(w1));
    let l = Vector3::new(j[0] * w[0], j[1] * w[1], j[2] * w[2] + h[0]);
    let l1 = Vector3::new(j[0] * w1[0], j[1] * w1[1], j[2] * w1[2] + h[1]);
    let r = -w1v.cross(&l) - wv.cross(&l1);
    [r[0] + d1[0], r[1] + d1[1], r[2] - h[2] + d1[2]]
}

/// `J^-1 (tau + f2)`.
#[inline]
pub fn accel(j: [f64; 3], tau: [f64; 3], f2: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (tau[i] + f2[i]) / j[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_angles_round_trip_through_the_quaternion() {
        for a in [[0.3, -0.4, 0.2], [-2.9, 1.2, 3.0], [0.0, -1.5, -0.7]] {
            let back = euler_of_quaternion(quaternion_of_euler(a));
            for i in 0..3 {
                assert!((back[i] - a[i]).abs() < 1e-12, "{a:?} -> {back:?}");
            }
        }
    }

    #[test]
    fn the_quaternion_rate_is_the_euler_rate_map() {
        // Theta' = E(Theta)^-1 w, differenced through the quaternion.
        let a = [0.3, -0.6, 1.1];
        let w = [0.4, -0.2, 0.7];
        let q = quaternion_of_euler(a);
        let dq = quaternion_rate(q, w);
        let h = 1e-6;
        let step =
            |s: f64| euler_of_quaternion(normalized(std::array::from_fn(|i| q[i] + s * dq[i])));
        let expected = crate::jet::euler_rates(a[0], a[1], w);
        for (i, e) in expected.iter().enumerate() {
            let fd = (step(h)[i] - step(-h)[i]) / (2.0 * h);
            assert!((fd - e).abs() < 1e-8, "{i}: {fd} vs {e}");
        }
    }

    #[test]
    fn the_spin_momentum_couples_roll_and_pitch() {
        // A spinning rotor set (h > 0) and a roll rate give a pitch torque -w x h e_z.
        let f2 = lumped_torque([1.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0], [0.0; 3]);
        assert_eq!(f2, [0.0, 2.0, 0.0]);
        let f2 = lumped_torque([1.0; 3], [0.0; 3], [2.0, 0.5], [0.0, 0.0, 0.1]);
        assert_eq!(f2, [0.0, 0.0, -0.4]);
    }
}
