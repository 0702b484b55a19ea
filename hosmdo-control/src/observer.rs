//! The high-order sliding-mode disturbance observer (HOSMDO, paper Eq. 25), one generic
//! implementation for any order n = `N`, with the three discretizations of docs/equations.md.
//!
//! The plant seen by an observer is `eps x_dot = g + f(t)`: `x` is measured, `g` known, `f`
//! unknown with a bounded n-th derivative. With `z0 = eps x` and `sigma = z0_hat - z0`:
//!
//! ```text
//! z0_hat' = g + z1_hat - beta_0 [sigma]^(n/(n+1))
//! zi_hat' = z(i+1)_hat - beta_i [sigma]^((n-i)/(n+1))     i = 1 .. n-1
//! zn_hat' = -beta_n sign(sigma)
//! ```
//!
//! `zi_hat` estimates the (i-1)-th derivative of `f`. The state keeps `sigma` (the distance
//! of `z0_hat` from the last absorbed measurement) instead of `z0_hat`: the implicit scheme's
//! sliding band `beta_n h^(n+1)` is 3e-11 at 1 ms, close to the rounding of `z0_hat` itself
//! for angles near 1 rad, whereas `sigma` stays small and keeps full relative precision.

use crate::error::ControlError;

/// How the observers are discretized (docs/equations.md, "Discretizing the observers").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Discretization {
    /// Backward Euler with the set-valued sign solved exactly, trapezoidal known input and
    /// lag-corrected outputs. The sample is absorbed at `t_k`, before the law uses it.
    #[default]
    Implicit,
    /// Livne-Levant homogeneous discrete differentiator: explicit Euler plus Taylor terms.
    Taylor,
    /// The paper's explicit Euler.
    Euler,
}

impl Discretization {
    /// `true` for the schemes that integrate over the step after the law (`Euler`, `Taylor`).
    pub fn is_explicit(self) -> bool {
        !matches!(self, Self::Implicit)
    }
}

/// Gains of an order-`N` HOSMDO, as positive magnitudes (Table 1 prints them negative; with
/// Eq. 25's sign convention that is positive feedback).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HosmdoGains<const N: usize> {
    /// beta_0, gain of the `z0` row (dimensionless in the units of `eps x`).
    pub beta0: f64,
    /// beta_1 .. beta_n; `betas[N - 1]` = beta_n must exceed the bound on `|f^(n)|`.
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub betas: [f64; N],
}

impl<const N: usize> HosmdoGains<N> {
    /// Gains from beta_0 and beta_1 .. beta_n.
    pub const fn new(beta0: f64, betas: [f64; N]) -> Self {
        Self { beta0, betas }
    }

    /// beta_i, i in 0 ..= N.
    pub fn beta(&self, i: usize) -> f64 {
        if i == 0 {
            self.beta0
        } else {
            self.betas[i - 1]
        }
    }

    /// Index i (0 ..= N) of the first beta_i outside [`crate::range::BETA`], if any.
    pub fn first_invalid(&self) -> Option<usize> {
        let valid = |b: f64| crate::range::contains(crate::range::BETA, b);
        if !valid(self.beta0) {
            return Some(0);
        }
        self.betas.iter().position(|&b| !valid(b)).map(|i| i + 1)
    }
}

/// Newton iterations of the sliding-root solve before falling back to bisection.
pub const MAX_NEWTON_ITERATIONS: u32 = 16;
/// Bisection iterations of the fallback (the bracket is a factor 2(n+1) wide around the
/// root, so 64 halvings reach full double precision for any practical order).
pub const MAX_BISECTION_ITERATIONS: u32 = 64;
/// Bound on the work of one implicit absorption: polynomial evaluations of the root solve.
pub const MAX_SOLVER_ITERATIONS: u32 = MAX_NEWTON_ITERATIONS + MAX_BISECTION_ITERATIONS;

/// What one implicit absorption produced, with diagnostics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImplicitStep<const N: usize> {
    /// The observer after absorbing the sample.
    pub observer: HosmdoObserver<N>,
    /// `true` when the step ended in exact discrete sliding (`sigma = 0`).
    pub sliding: bool,
    /// The selected value of the set-valued sign: in [-1, 1] when sliding, else +-1.
    pub switching: f64,
    /// Iterations the root solve took (0 when sliding); never above [`MAX_SOLVER_ITERATIONS`].
    pub iterations: u32,
}

/// An order-`N` HOSMDO (N >= 1). `Copy`, no buffers: snapshot it by value.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HosmdoObserver<const N: usize> {
    /// eps of `eps x_dot = g + f` (1, J in kg m^2, or T_a in s).
    epsilon: f64,
    gains: HosmdoGains<N>,
    /// x of the last absorbed sample (units of the measured quantity).
    last_measurement: f64,
    /// z0_hat - eps * last_measurement.
    sigma: f64,
    /// z1_hat .. zn_hat: estimates of f, f', .., f^(n-1) (before lag correction).
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    z: [f64; N],
    /// Step (s) of the last implicit absorption, for the lag correction; 0 when none.
    lag_step: f64,
}

impl<const N: usize> HosmdoObserver<N> {
    const ORDER_AT_LEAST_ONE: () = assert!(N >= 1, "a HOSMDO has order n >= 1");

    /// Starts an observer on its first measurement: `z0 = eps * measurement`, the rest 0.
    ///
    /// `epsilon` > 0 and finite, every gain > 0 and finite, `measurement` finite.
    pub fn new(
        epsilon: f64,
        gains: HosmdoGains<N>,
        measurement: f64,
    ) -> Result<Self, ControlError> {
        let () = Self::ORDER_AT_LEAST_ONE;
        if !(epsilon.is_finite() && epsilon > 0.0) {
            return Err(ControlError::InvalidParameter {
                name: "epsilon",
                requirement: "finite and > 0",
            });
        }
        if gains.first_invalid().is_some() {
            return Err(ControlError::InvalidParameter {
                name: "beta",
                requirement: "within 1e-6 to 1e6 (range::BETA)",
            });
        }
        if !measurement.is_finite() {
            return Err(ControlError::NonFiniteInput {
                name: "measurement",
            });
        }
        Ok(Self {
            epsilon,
            gains,
            last_measurement: measurement,
            sigma: 0.0,
            z: [0.0; N],
            lag_step: 0.0,
        })
    }

    /// Overwrites sigma, to build corrupt states in tests.
    #[cfg(test)]
    pub(crate) fn sigma_mut_for_tests(&mut self, sigma: f64) {
        self.sigma = sigma;
    }

    /// This observer with other gains, its states kept (the adaptive rule's move); gains
    /// outside [`crate::range::BETA`] are refused.
    pub fn with_gains(&self, gains: HosmdoGains<N>) -> Result<Self, ControlError> {
        if gains.first_invalid().is_some() {
            return Err(ControlError::InvalidParameter {
                name: "beta",
                requirement: "within 1e-6 to 1e6 (range::BETA)",
            });
        }
        Ok(Self { gains, ..*self })
    }

    /// eps of the observed system.
    pub fn epsilon(&self) -> f64 {
        self.epsilon
    }

    /// The gains.
    pub fn gains(&self) -> &HosmdoGains<N> {
        &self.gains
    }

    /// The last absorbed measurement x.
    pub fn last_measurement(&self) -> f64 {
        self.last_measurement
    }

    /// sigma = z0_hat - eps x (at the last absorbed sample), units of `eps x`.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// z0_hat, the estimate of `eps x`.
    pub fn z0(&self) -> f64 {
        self.epsilon * self.last_measurement + self.sigma
    }

    /// The raw states z1_hat .. zn_hat.
    pub fn states(&self) -> &[f64; N] {
        &self.z
    }

    /// Step (s) of the last implicit absorption; 0 before one (and for explicit schemes).
    pub fn lag_step(&self) -> f64 {
        self.lag_step
    }

    /// The estimates of f, f', .., f^(n-1) the law uses.
    ///
    /// After an implicit absorption in sliding, z1 is the mean of f over the step and
    /// z(i+1) the (i)-th backward difference of those means divided by h^i. Inverting
    /// `mean = (1 - e^(-hD)) / (hD) f` gives `f^(j) = h^-j (hD)^(j+1) / nabla * mean`
    /// with `hD = -ln(1 - nabla)`, i.e. f^(j) = sum_d a_(j,d) h^d z(j+1+d) where a_(j,.) are
    /// the series coefficients of M(x)^(j+1), M(x) = sum_k x^k / (k+1), truncated at the
    /// states available. For n = 3 that is docs/equations.md's
    /// `f = z1 + h/2 z2 + h^2/3 z3, f' = z2 + h z3, f'' = z3`; for n = 2 `f = z1 + h/2 z2,
    /// f' = z2`. With no lag (`lag_step = 0`) the estimates are the raw states.
    pub fn estimates(&self) -> [f64; N] {
        let h = self.lag_step;
        let mut out = [0.0; N];
        // power = M(x)^(j+1), truncated to N terms.
        let mut power = [0.0; N];
        power[0] = 1.0;
        for (j, estimate) in out.iter_mut().enumerate() {
            let mut next = [0.0; N];
            for (k, slot) in next.iter_mut().enumerate() {
                *slot = power[..=k]
                    .iter()
                    .enumerate()
                    .map(|(a, p)| p / (k - a + 1) as f64)
                    .sum();
            }
            power = next;
            let mut acc = 0.0;
            let mut h_power = 1.0;
            for (p, z) in power.iter().zip(&self.z[j..]) {
                acc += p * h_power * z;
                h_power *= h;
            }
            *estimate = acc;
        }
        out
    }

    /// Absorbs the sample `measurement` (x at t_k) under `discretization`.
    ///
    /// `Implicit`: [`Self::absorb_implicit`] with `known_input_mean` the mean of g over the
    /// last `h` seconds. `Euler`/`Taylor`: only re-references sigma to the new measurement
    /// (the states already are z(t_k) from [`Self::advance`]); `known_input_mean` and `h`
    /// are not used.
    pub fn absorb(
        &self,
        discretization: Discretization,
        measurement: f64,
        known_input_mean: f64,
        h: f64,
    ) -> Result<Self, ControlError> {
        match discretization {
            Discretization::Implicit => self
                .absorb_implicit(measurement, known_input_mean, h)
                .map(|step| step.observer),
            Discretization::Euler | Discretization::Taylor => self.resample(measurement),
        }
    }

    /// Explicit schemes at a new sample: sigma <- z0_hat - eps x_k, states unchanged.
    pub fn resample(&self, measurement: f64) -> Result<Self, ControlError> {
        if !measurement.is_finite() {
            return Err(ControlError::NonFiniteInput {
                name: "measurement",
            });
        }
        let mut next = *self;
        next.sigma = self.sigma - self.epsilon * (measurement - self.last_measurement);
        next.last_measurement = measurement;
        next.checked()
    }

    /// Backward-Euler absorption of the sample `measurement` taken `h` s (> 0) after the last
    /// one; `known_input_mean` is G, the mean of g over that interval (trapezoid).
    ///
    /// docs/equations.md: `P - y = sigma - (y_k - y_(k-1)) + h G + h z1 + .. + h^n zn`; in the
    /// band `|b| <= b_n h^(n+1)` the step ends in exact sliding, otherwise the unique root
    /// s > 0 of `s^(n+1) + b_0 h s^n + .. + b_(n-1) h^n s = |b| - b_n h^(n+1)` gives
    /// `sigma = sign(b) s^(n+1)`.
    pub fn absorb_implicit(
        &self,
        measurement: f64,
        known_input_mean: f64,
        h: f64,
    ) -> Result<ImplicitStep<N>, ControlError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(ControlError::InvalidStepSize);
        }
        if !measurement.is_finite() {
            return Err(ControlError::NonFiniteInput {
                name: "measurement",
            });
        }
        if !known_input_mean.is_finite() {
            return Err(ControlError::NonFiniteInput {
                name: "known_input",
            });
        }
        let z = &self.z;
        let betas = &self.gains.betas;
        let measured_motion = self.epsilon * (measurement - self.last_measurement);
        // h z1 + h^2 z2 + .. + h^n zn by Horner.
        let mut chain = z[N - 1];
        for i in (0..N - 1).rev() {
            chain = z[i] + h * chain;
        }
        let predicted_motion = h * (known_input_mean + chain);
        let b = self.sigma + (predicted_motion - measured_motion);
        if !b.is_finite() {
            return Err(ControlError::NonFiniteResult { name: "observer" });
        }
        let band = betas[N - 1] * pow_int(h, N + 1);
        let (switching, s, iterations) = if b.abs() <= band {
            let v = if band > 0.0 { b / band } else { 0.0 };
            (v, 0.0, 0)
        } else {
            let mut coefficients = [0.0; N];
            let mut h_power = h;
            for (j, c) in coefficients.iter_mut().enumerate() {
                *c = self.beta(j) * h_power;
                h_power *= h;
            }
            let (s, iterations) =
                sliding_root(&coefficients, b.abs() - band, MAX_NEWTON_ITERATIONS);
            (signum0(b), s, iterations)
        };

        let mut next = *self;
        next.z[N - 1] = z[N - 1] - betas[N - 1] * h * switching;
        for i in (1..N).rev() {
            next.z[i - 1] =
                z[i - 1] + h * next.z[i] - betas[i - 1] * h * switching * pow_int(s, N - i);
        }
        next.sigma = switching * pow_int(s, N + 1);
        next.last_measurement = measurement;
        next.lag_step = h;
        Ok(ImplicitStep {
            observer: next.checked()?,
            sliding: s == 0.0,
            switching,
            iterations,
        })
    }

    /// Explicit schemes: integrates Eq. (25) over `h` s (> 0) with the measurement and the
    /// known input `known_input` (g at t_k) held. `Implicit` returns the observer unchanged
    /// (it integrates when absorbing). Call it once per sample: sub-stepping with the
    /// measurement held makes the estimates worse, not better.
    pub fn advance(
        &self,
        discretization: Discretization,
        known_input: f64,
        h: f64,
    ) -> Result<Self, ControlError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(ControlError::InvalidStepSize);
        }
        if !known_input.is_finite() {
            return Err(ControlError::NonFiniteInput {
                name: "known_input",
            });
        }
        let with_taylor_terms = match discretization {
            Discretization::Implicit => return Ok(*self),
            Discretization::Euler => false,
            Discretization::Taylor => true,
        };
        let z = &self.z;
        let betas = &self.gains.betas;
        // [sigma]^((n-i)/(n+1)) = sign(sigma) r^(n-i), r = |sigma|^(1/(n+1)): one root per step.
        let root = nth_root(self.sigma.abs(), N + 1);
        let sign = signum0(self.sigma);
        let signed_power = |k: usize| sign * pow_int(root, k);
        // sum_{l=2}^{n-i} h^l / l! z_(i+l): the Taylor terms of row i (row 0 is sigma).
        let taylor = |row: usize| {
            if !with_taylor_terms {
                return 0.0;
            }
            let mut acc = 0.0;
            let mut coefficient = h;
            for l in 2..=(N - row) {
                coefficient *= h / l as f64;
                acc += coefficient * z[row + l - 1];
            }
            acc
        };

        let mut next = *self;
        next.sigma =
            self.sigma + h * (known_input + z[0] - self.gains.beta0 * signed_power(N)) + taylor(0);
        for i in 1..N {
            next.z[i - 1] = z[i - 1] + h * (z[i] - betas[i - 1] * signed_power(N - i)) + taylor(i);
        }
        next.z[N - 1] = z[N - 1] - h * betas[N - 1] * sign;
        next.lag_step = 0.0;
        next.checked()
    }

    /// beta_j for j in 0 ..= N.
    fn beta(&self, j: usize) -> f64 {
        if j == 0 {
            self.gains.beta0
        } else {
            self.gains.betas[j - 1]
        }
    }

    fn checked(self) -> Result<Self, ControlError> {
        let finite = self.sigma.is_finite()
            && self.last_measurement.is_finite()
            && self.z.iter().all(|v| v.is_finite());
        if finite {
            Ok(self)
        } else {
            Err(ControlError::NonFiniteResult { name: "observer" })
        }
    }
}

/// sign with sign(0) = 0.
pub(crate) fn signum0(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// x^k by repeated multiplication (exact for small k, identical on every platform).
fn pow_int(x: f64, k: usize) -> f64 {
    let mut acc = 1.0;
    for _ in 0..k {
        acc *= x;
    }
    acc
}

/// x^(1/k) for x >= 0, by the exact forms where they exist.
fn nth_root(x: f64, k: usize) -> f64 {
    match k {
        0 | 1 => x,
        2 => libm::sqrt(x),
        3 => libm::cbrt(x),
        4 => libm::sqrt(libm::sqrt(x)),
        6 => libm::cbrt(libm::sqrt(x)),
        8 => libm::sqrt(libm::sqrt(libm::sqrt(x))),
        _ => libm::pow(x, 1.0 / k as f64),
    }
}

/// The root s > 0 of `p(s) = s^(N+1) + a_0 s^N + a_1 s^(N-1) + .. + a_(N-1) s - c` for
/// `a_j >= 0`, `c > 0`, and the iterations used.
///
/// p is increasing and convex on s >= 0, so Newton from an upper bound decreases
/// monotonically onto the root. The bound is the smallest s at which one term alone reaches
/// c; since the largest of the N+1 terms is at least c/(N+1) at the root, the root lies in
/// [bound/(N+1), bound], and Newton needs a handful of steps. After `max_newton` steps
/// without convergence, bisection on [0, 2 bound] finishes (bounded work either way).
pub(crate) fn sliding_root<const N: usize>(a: &[f64; N], c: f64, max_newton: u32) -> (f64, u32) {
    let mut bound = nth_root(c, N + 1);
    for (j, &aj) in a.iter().enumerate() {
        if aj > 0.0 {
            let single = nth_root(c / aj, N - j);
            if single < bound {
                bound = single;
            }
        }
    }
    let eval = |s: f64| {
        // Horner for p and p' together.
        let mut p = 1.0;
        let mut dp = 0.0;
        for &aj in a.iter() {
            dp = dp * s + p;
            p = p * s + aj;
        }
        dp = dp * s + p;
        p *= s;
        (p - c, dp)
    };

    let mut s = bound;
    let mut iterations = 0;
    while iterations < max_newton {
        iterations += 1;
        let (p, dp) = eval(s);
        if p == 0.0 {
            return (s, iterations);
        }
        let next = s - p / dp;
        if !(next.is_finite() && next > 0.0) {
            break;
        }
        let converged = (next - s).abs() <= 4.0 * f64::EPSILON * s;
        s = next;
        if converged {
            return (s, iterations);
        }
    }

    let (mut low, mut high) = (0.0, 2.0 * bound);
    for _ in 0..MAX_BISECTION_ITERATIONS {
        iterations += 1;
        let mid = 0.5 * (low + high);
        if mid <= low || mid >= high {
            break;
        }
        if eval(mid).0 > 0.0 {
            high = mid;
        } else {
            low = mid;
        }
    }
    (0.5 * (low + high), iterations)
}
