//! Time derivatives of the Euler-angle kinematics by truncated Taylor series ("jets").
//!
//! The truth outputs need Theta'' and Theta''' along the trajectory. Rather than differentiate the
//! ZYX kinematics by hand, the same kinematic function is evaluated on second-order Taylor
//! polynomials in time: feeding `Theta + Theta' e + Theta''/2 e^2` and `w + w' e + w''/2 e^2`
//! returns `Theta' + Theta'' e + Theta'''/2 e^2`. One formula, so the derivatives cannot drift
//! from the kinematics they differentiate.

use std::ops::{Add, Mul, Neg, Sub};

/// A quantity and its first two time derivatives, stored as Taylor coefficients
/// `[x, x', x''/2]`; arithmetic truncates after the second order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet([f64; 3]);

impl Jet {
    /// From a value and its first and second derivatives.
    pub fn new(value: f64, d1: f64, d2: f64) -> Self {
        Jet([value, d1, 0.5 * d2])
    }

    pub fn value(self) -> f64 {
        self.0[0]
    }

    pub fn d1(self) -> f64 {
        self.0[1]
    }

    pub fn d2(self) -> f64 {
        2.0 * self.0[2]
    }
}

impl Add for Jet {
    type Output = Jet;
    fn add(self, o: Jet) -> Jet {
        Jet(std::array::from_fn(|i| self.0[i] + o.0[i]))
    }
}

impl Sub for Jet {
    type Output = Jet;
    fn sub(self, o: Jet) -> Jet {
        Jet(std::array::from_fn(|i| self.0[i] - o.0[i]))
    }
}

impl Neg for Jet {
    type Output = Jet;
    fn neg(self) -> Jet {
        Jet(self.0.map(|c| -c))
    }
}

impl Mul for Jet {
    type Output = Jet;
    fn mul(self, o: Jet) -> Jet {
        let (a, b) = (self.0, o.0);
        Jet([
            a[0] * b[0],
            a[0] * b[1] + a[1] * b[0],
            a[0] * b[2] + a[1] * b[1] + a[2] * b[0],
        ])
    }
}

/// What the kinematics need of a number: ring operations, division and `sin_cos`.
pub trait Scalar: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> {
    fn div(self, o: Self) -> Self;
    fn sin_cos(self) -> (Self, Self);
}

impl Scalar for f64 {
    #[inline]
    fn div(self, o: f64) -> f64 {
        self / o
    }
    #[inline]
    fn sin_cos(self) -> (f64, f64) {
        f64::sin_cos(self)
    }
}

impl Scalar for Jet {
    fn div(self, o: Jet) -> Jet {
        // q = a / b solves a = q b order by order.
        let (a, b) = (self.0, o.0);
        let q0 = a[0] / b[0];
        let q1 = (a[1] - q0 * b[1]) / b[0];
        let q2 = (a[2] - q0 * b[2] - q1 * b[1]) / b[0];
        Jet([q0, q1, q2])
    }

    fn sin_cos(self) -> (Jet, Jet) {
        // sin(x0 + d) = sin x0 + cos x0 d - sin x0 d^2 / 2 with d = x1 e + x2 e^2.
        let [x0, x1, x2] = self.0;
        let (s, c) = x0.sin_cos();
        let half_sq = 0.5 * x1 * x1;
        (
            Jet([s, c * x1, c * x2 - s * half_sq]),
            Jet([c, -s * x1, -s * x2 - c * half_sq]),
        )
    }
}

/// ZYX Euler-angle rates `[phi', theta', psi']` for body rates `w` (docs/equations.md, Eq. 1 with
/// the corrected theta row); singular at cos(theta) = 0.
pub fn euler_rates<S: Scalar>(phi: S, theta: S, w: [S; 3]) -> [S; 3] {
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let a = w[1] * sp + w[2] * cp;
    [w[0] + (a * st).div(ct), w[1] * cp - w[2] * sp, a.div(ct)]
}

/// `Theta'`, `Theta''`, `Theta'''` at attitude `theta` for body rates `w` and their first two
/// derivatives `w1`, `w2`.
pub fn euler_derivatives(
    theta: [f64; 3],
    w: [f64; 3],
    w1: [f64; 3],
    w2: [f64; 3],
) -> [[f64; 3]; 3] {
    let rate = euler_rates(theta[0], theta[1], w);
    // The e-coefficient of the output needs only the e-coefficients of the inputs, so a first
    // pass with Theta'' unknown (0) yields Theta''; the second pass then yields Theta'''.
    let jets = |acc: [f64; 3], w2: [f64; 3]| {
        let a: [Jet; 3] = std::array::from_fn(|i| Jet::new(theta[i], rate[i], acc[i]));
        let b: [Jet; 3] = std::array::from_fn(|i| Jet::new(w[i], w1[i], w2[i]));
        euler_rates(a[0], a[1], b)
    };
    let accel = jets([0.0; 3], [0.0; 3]).map(Jet::d1);
    let third = jets(accel, w2).map(Jet::d2);
    [rate, accel, third]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jet_arithmetic_matches_the_derivatives_of_known_functions() {
        // x(t) = t^2 + 3t + 1 at t = 0.5: x = 2.75, x' = 4, x'' = 2.
        let x = Jet::new(2.75, 4.0, 2.0);
        let (s, c) = x.sin_cos();
        let (s0, c0) = 2.75f64.sin_cos();
        assert!((s.d1() - c0 * 4.0).abs() < 1e-14);
        assert!((s.d2() - (c0 * 2.0 - s0 * 16.0)).abs() < 1e-13);
        assert!((c.d2() - (-s0 * 2.0 - c0 * 16.0)).abs() < 1e-13);
        // y = x / (x + 1) = 1 - 1/(x + 1): y' = x' / (x+1)^2, y'' = x'' / (x+1)^2 - 2 x'^2 / (x+1)^3.
        let q = x.div(x + Jet::new(1.0, 0.0, 0.0));
        let y = 3.75;
        let d1 = 4.0 / (y * y);
        let d2 = 2.0 / (y * y) - 2.0 * 16.0 / (y * y * y);
        assert!((q.d1() - d1).abs() < 1e-14, "{}", q.d1());
        assert!((q.d2() - d2).abs() < 1e-14, "{}", q.d2());
    }

    #[test]
    fn jets_give_the_total_time_derivative_of_the_kinematics_along_a_path() {
        // Any smooth path Theta(t), w(t) in closed form: the jet evaluation must return the
        // first and second derivatives of t -> euler_rates(Theta(t), w(t)).
        let theta_of = |t: f64| [0.2 + 0.1 * t, 0.7 - 0.2 * t * t, -0.3 + t];
        let w_of = |t: f64| [0.3 + 0.2 * t, -0.4 * t * t, 0.5 * (1.3 * t).sin()];
        let rates_of = |t: f64| euler_rates(theta_of(t)[0], theta_of(t)[1], w_of(t));
        let t = 0.4;
        let th = theta_of(t);
        let (th1, th2) = ([0.1, -0.4 * t, 1.0], [0.0, -0.4, 0.0]);
        let (w, w1, w2) = (
            w_of(t),
            [0.2, -0.8 * t, 0.65 * (1.3 * t).cos()],
            [0.0, -0.8, -0.845 * (1.3 * t).sin()],
        );
        let a: [Jet; 3] = std::array::from_fn(|i| Jet::new(th[i], th1[i], th2[i]));
        let b: [Jet; 3] = std::array::from_fn(|i| Jet::new(w[i], w1[i], w2[i]));
        let out = euler_rates(a[0], a[1], b);
        let h = 1e-4;
        for (i, o) in out.iter().enumerate() {
            let (p, m, c) = (rates_of(t + h)[i], rates_of(t - h)[i], rates_of(t)[i]);
            let fd1 = (p - m) / (2.0 * h);
            let fd2 = (p - 2.0 * c + m) / (h * h);
            assert_eq!(o.value(), c);
            assert!((o.d1() - fd1).abs() < 1e-7, "{i}: {} vs {fd1}", o.d1());
            assert!((o.d2() - fd2).abs() < 1e-5, "{i}: {} vs {fd2}", o.d2());
        }
    }
}
