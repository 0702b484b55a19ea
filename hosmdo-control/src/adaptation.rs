//! The adaptive gain rule (docs/equations.md, "Adapting the bounds online"): each observer's
//! bound L follows the observer's own equivalent switching value.
//!
//! In sliding, an order-n observer's top state moves as `zn' = -beta_n v`, v in [-1, 1] the
//! selected value of the set-valued sign, and `zn` follows `f^(n-1)`: so `beta_n v` is the
//! observer's running estimate of `f^(n)`, and `|v|` is how much of its top gain it uses. The
//! rule low-pass filters v (time constant `tau`) and moves L on a log scale so that `|v_bar|`
//! settles at a target `alpha`:
//!
//! ```text
//! v_bar <- v_bar + h / (tau + h) (v - v_bar)
//! L     <- clamp(L exp(gamma h (|v_bar| - alpha)), L_min, L_max)
//! beta_i = lambda_i L^((i + 1) / (n + 1))
//! ```
//!
//! A disturbance whose n-th derivative exceeds `alpha beta_n` keeps `|v_bar|` above `alpha`
//! and raises L; sensor noise makes v flip sign from sample to sample, its mean stays near 0,
//! and L sinks to `L_min`, where the observer passes the least noise. Work per observer and
//! sample: one `exp`, three or four `pow`, no loop that depends on the data.

use crate::controller::AxisParams;
use crate::error::ControlError;
use crate::gain_rule::DerivativeBounds;
use crate::observer::HosmdoGains;
use crate::range;

/// Range of the filter time constant `adaptive.time_constant` (s).
pub const TIME_CONSTANT: (f64, f64) = (1e-4, 1e3);
/// Range of the target `adaptive.target` (share of the top gain the observer should use).
pub const TARGET: (f64, f64) = (0.01, 0.99);
/// Range of the rate `adaptive.rate` (1/s: e-folds of L per second per unit of deficit).
pub const RATE: (f64, f64) = (0.0, 1e3);

/// How fast and to what the bounds adapt; shared by every adapted observer of every axis.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AdaptationLaw {
    /// tau (s), the time constant of the filter on the switching value; FMU
    /// `adaptive.time_constant`.
    pub time_constant: f64,
    /// alpha, the `|v_bar|` L settles at; FMU `adaptive.target`.
    pub target: f64,
    /// gamma (1/s), the log-rate of L at a deficit of 1; FMU `adaptive.rate`. 0 freezes L.
    pub rate: f64,
}

impl Default for AdaptationLaw {
    /// tau = 0.05 s, alpha = 0.3, gamma = 2 / s: the rule of `presets/controller/adaptive.ssv`.
    fn default() -> Self {
        AdaptationLaw {
            time_constant: 0.05,
            target: 0.3,
            rate: 2.0,
        }
    }
}

/// One adapted observer: its coefficients lambda (the betas at L = 1) and the range of L.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AdaptiveBound<const N: usize> {
    /// lambda_0 .. lambda_n.
    pub coefficients: HosmdoGains<N>,
    /// The floor and starting value of L (FMU `<axis>.hosmdoN.L`).
    pub min: f64,
    /// The ceiling of L (FMU `<axis>.hosmdoN.L_max`); equal to `min`: L is fixed.
    pub max: f64,
}

impl<const N: usize> AdaptiveBound<N> {
    /// The gains at bound `l`.
    pub fn gains(&self, l: f64) -> HosmdoGains<N> {
        self.coefficients.scaled(l)
    }

    fn check(&self, names: (&'static str, &'static str)) -> Result<(), ControlError> {
        for (name, value) in [(names.0, self.min), (names.1, self.max)] {
            if !range::contains(crate::gain_rule::BOUND, value) {
                return Err(ControlError::OutOfRange {
                    name,
                    value,
                    min: crate::gain_rule::BOUND.0,
                    max: crate::gain_rule::BOUND.1,
                });
            }
        }
        if self.max < self.min {
            return Err(ControlError::InvalidParameter {
                name: names.1,
                requirement: ">= the bound L it starts from",
            });
        }
        if self.coefficients.first_invalid().is_some() {
            return Err(ControlError::InvalidParameter {
                name: names.0,
                requirement: "with coefficients within 1e-6 to 1e6",
            });
        }
        // The betas grow with L, so both ends in range means every L between is.
        let out = self.gains(self.min).first_invalid().is_some()
            || self.gains(self.max).first_invalid().is_some();
        if out {
            return Err(ControlError::InvalidParameter {
                name: if self.gains(self.min).first_invalid().is_some() {
                    names.0
                } else {
                    names.1
                },
                requirement: "such that every adapted beta stays within 1e-6 to 1e6",
            });
        }
        Ok(())
    }
}

/// The adapted observers of one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AdaptiveAxis {
    /// HOSMDO1 (n = 3).
    pub hosmdo1: AdaptiveBound<3>,
    /// HOSMDO2 (n = 2).
    pub hosmdo2: AdaptiveBound<2>,
    /// HOSMDO3 (n = 2).
    pub hosmdo3: AdaptiveBound<2>,
}

/// Everything the adaptive rule needs: the law and, per axis, what each observer adapts.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Adaptation {
    /// tau, alpha, gamma.
    pub law: AdaptationLaw,
    /// Roll, pitch, yaw.
    pub axes: [AdaptiveAxis; 3],
}

const NAMES: [[(&str, &str); 3]; 3] = [
    [
        ("roll.hosmdo1.L", "roll.hosmdo1.L_max"),
        ("roll.hosmdo2.L", "roll.hosmdo2.L_max"),
        ("roll.hosmdo3.L", "roll.hosmdo3.L_max"),
    ],
    [
        ("pitch.hosmdo1.L", "pitch.hosmdo1.L_max"),
        ("pitch.hosmdo2.L", "pitch.hosmdo2.L_max"),
        ("pitch.hosmdo3.L", "pitch.hosmdo3.L_max"),
    ],
    [
        ("yaw.hosmdo1.L", "yaw.hosmdo1.L_max"),
        ("yaw.hosmdo2.L", "yaw.hosmdo2.L_max"),
        ("yaw.hosmdo3.L", "yaw.hosmdo3.L_max"),
    ],
];

impl Adaptation {
    /// The adaptation `gain_rule = adaptive` runs: each observer's given betas are its
    /// coefficients, its bound `L` (`bounds`) the floor and start, and `max(L, L_max)`
    /// (`maxima`) the ceiling, so an `L_max` at or below `L` fixes that observer's bound.
    pub fn new(
        law: AdaptationLaw,
        given: &[AxisParams; 3],
        bounds: &[DerivativeBounds; 3],
        maxima: &[DerivativeBounds; 3],
    ) -> Self {
        let axis = |a: usize| {
            let (p, l, m) = (&given[a], &bounds[a], &maxima[a]);
            AdaptiveAxis {
                hosmdo1: AdaptiveBound {
                    coefficients: p.hosmdo1,
                    min: l.hosmdo1,
                    max: upper(l.hosmdo1, m.hosmdo1),
                },
                hosmdo2: AdaptiveBound {
                    coefficients: p.hosmdo2,
                    min: l.hosmdo2,
                    max: upper(l.hosmdo2, m.hosmdo2),
                },
                hosmdo3: AdaptiveBound {
                    coefficients: p.hosmdo3,
                    min: l.hosmdo3,
                    max: upper(l.hosmdo3, m.hosmdo3),
                },
            }
        };
        Adaptation {
            law,
            axes: [axis(0), axis(1), axis(2)],
        }
    }

    /// Checks the law's ranges and each bound's (`L` and `L_max` in [`crate::gain_rule::BOUND`],
    /// `L_max >= L`, the betas at both ends within [`crate::range::BETA`]), naming the FMU
    /// variable.
    pub fn validate(&self) -> Result<(), ControlError> {
        let law = &self.law;
        for (name, value, r) in [
            ("adaptive.time_constant", law.time_constant, TIME_CONSTANT),
            ("adaptive.target", law.target, TARGET),
            ("adaptive.rate", law.rate, RATE),
        ] {
            if !range::contains(r, value) {
                return Err(ControlError::OutOfRange {
                    name,
                    value,
                    min: r.0,
                    max: r.1,
                });
            }
        }
        for (axis, names) in self.axes.iter().zip(NAMES) {
            axis.hosmdo1.check(names[0])?;
            axis.hosmdo2.check(names[1])?;
            axis.hosmdo3.check(names[2])?;
        }
        Ok(())
    }
}

/// `max(l, l_max)`, NaN kept (so that validation refuses it by name).
fn upper(l: f64, l_max: f64) -> f64 {
    if l_max.is_nan() || l_max > l {
        l_max
    } else {
        l
    }
}

/// The adaptive rule's state for one axis: L and the filtered switching value of each
/// observer (HOSMDO1, HOSMDO2, HOSMDO3). All zero when the rule is not adaptive.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AdaptiveState {
    /// L of each observer, within its `[min, max]`.
    pub bounds: [f64; 3],
    /// v_bar of each observer, within [-1, 1].
    pub switching: [f64; 3],
}

impl AdaptationLaw {
    /// One sample of the rule for an observer: from its bound `l` and filtered switching
    /// `v_bar`, the switching value `v` (in [-1, 1]) of the absorption just made and the
    /// interval `h` (s) since the last sample, the new `(l, v_bar)`, `l` kept in
    /// `[min, max]`. Non-finite or out-of-range arguments are refused, never propagated.
    pub fn step(
        &self,
        l: f64,
        v_bar: f64,
        v: f64,
        h: f64,
        (min, max): (f64, f64),
    ) -> Result<(f64, f64), ControlError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(ControlError::InvalidStepSize);
        }
        if !(v.is_finite() && v.abs() <= 1.0) {
            return Err(ControlError::NonFiniteInput { name: "switching" });
        }
        let state_ok = l.is_finite() && l >= min && l <= max && v_bar.is_finite();
        if !(state_ok && v_bar.abs() <= 1.0) {
            return Err(ControlError::NonFiniteResult { name: "adaptive" });
        }
        // Backward Euler of tau v_bar' = v - v_bar: a convex combination, so |v_bar| <= 1 for
        // any h.
        let weight = h / (self.time_constant + h);
        let v_bar = (v_bar + weight * (v - v_bar)).clamp(-1.0, 1.0);
        // A long gap between samples saturates at a bound; rate 0 or a deficit of 0 with an
        // infinite gamma h (NaN) leaves L where it is.
        let exponent = self.rate * h * (v_bar.abs() - self.target);
        let exponent = if exponent.is_nan() {
            0.0
        } else {
            exponent.clamp(-700.0, 700.0)
        };
        let l = (l * libm::exp(exponent)).clamp(min, max);
        Ok((l, v_bar))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gain_rule::LEVANT_ORDER_2;

    const LAW: AdaptationLaw = AdaptationLaw {
        time_constant: 0.05,
        target: 0.3,
        rate: 2.0,
    };

    #[test]
    fn a_saturated_observer_raises_l_and_a_chattering_one_lowers_it() {
        let range = (0.1, 100.0);
        // v = 1 throughout (the top gain is too small): L climbs to its ceiling and stays.
        let (mut l, mut v_bar) = (0.1, 0.0);
        for _ in 0..20_000 {
            (l, v_bar) = LAW.step(l, v_bar, 1.0, 1e-3, range).unwrap();
            assert!(l >= range.0 && l <= range.1 && v_bar.abs() <= 1.0);
        }
        assert_eq!(l, 100.0);
        // v flipping every sample (noise): v_bar stays small and L sinks to its floor.
        for k in 0..20_000 {
            let v = if k % 2 == 0 { 1.0 } else { -1.0 };
            (l, v_bar) = LAW.step(l, v_bar, v, 1e-3, range).unwrap();
            // Once the saturated past has decayed (0.5 s is ten time constants).
            assert!(k < 500 || v_bar.abs() < 0.05, "{v_bar}");
        }
        assert_eq!(l, 0.1);
        // v at the target: L does not move (to rounding).
        let (l2, _) = LAW.step(5.0, 0.3, 0.3, 1e-3, range).unwrap();
        assert!((l2 / 5.0 - 1.0).abs() < 1e-15, "{l2}");
    }

    #[test]
    fn any_accepted_arguments_keep_l_in_range_and_v_bar_in_the_unit_interval() {
        let range = (1e-6, 9e5);
        let laws = [
            LAW,
            AdaptationLaw {
                time_constant: TIME_CONSTANT.0,
                target: TARGET.0,
                rate: RATE.1,
            },
            AdaptationLaw {
                time_constant: TIME_CONSTANT.1,
                target: TARGET.1,
                rate: RATE.0,
            },
        ];
        for law in laws {
            for l in [range.0, 1.0, range.1] {
                for v_bar in [-1.0, 0.0, 1.0] {
                    for v in [-1.0, -0.5, 0.0, 1.0] {
                        for h in [1e-9, 1e-3, 1.0, 1e9, f64::MAX] {
                            let (l2, v2) = law.step(l, v_bar, v, h, range).unwrap();
                            assert!(l2 >= range.0 && l2 <= range.1, "{l2}");
                            assert!(v2.abs() <= 1.0, "{v2}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn non_finite_arguments_are_refused() {
        let r = (0.1, 10.0);
        for bad in [f64::NAN, f64::INFINITY, -f64::INFINITY] {
            assert!(LAW.step(1.0, 0.0, bad, 1e-3, r).is_err());
            assert!(LAW.step(bad, 0.0, 0.5, 1e-3, r).is_err());
            assert!(LAW.step(1.0, bad, 0.5, 1e-3, r).is_err());
            assert_eq!(
                LAW.step(1.0, 0.0, 0.5, bad, r),
                Err(ControlError::InvalidStepSize)
            );
        }
        // Out of the ranges the rule keeps: a state no step could have produced.
        assert!(LAW.step(20.0, 0.0, 0.5, 1e-3, r).is_err());
        assert!(LAW.step(1.0, 1.5, 0.5, 1e-3, r).is_err());
        assert!(LAW.step(1.0, 0.0, 1.5, 1e-3, r).is_err());
        assert!(LAW.step(1.0, 0.0, 0.5, 0.0, r).is_err());
    }

    #[test]
    fn the_rule_is_deterministic() {
        let run = || {
            let (mut l, mut v_bar) = (0.1, 0.0);
            let mut trace = [0u64; 64];
            for (k, slot) in trace.iter_mut().enumerate() {
                let v = libm::sin(k as f64 * 0.37);
                (l, v_bar) = LAW.step(l, v_bar, v, 1e-3, (0.1, 400.0)).unwrap();
                *slot = l.to_bits() ^ v_bar.to_bits().rotate_left(17);
            }
            trace
        };
        assert_eq!(run(), run());
    }

    fn bound(min: f64, max: f64) -> AdaptiveBound<2> {
        AdaptiveBound {
            coefficients: LEVANT_ORDER_2,
            min,
            max,
        }
    }

    #[test]
    fn validate_names_the_bad_parameter() {
        let axis = AdaptiveAxis {
            hosmdo1: AdaptiveBound {
                coefficients: crate::gain_rule::LEVANT_ORDER_3,
                min: 2.0,
                max: 2.0,
            },
            hosmdo2: bound(0.1, 400.0),
            hosmdo3: bound(0.1, 0.1),
        };
        let good = Adaptation {
            law: LAW,
            axes: [axis; 3],
        };
        assert_eq!(good.validate(), Ok(()));
        let mut a = good;
        a.axes[1].hosmdo2 = bound(5.0, 1.0);
        assert_eq!(
            a.validate().unwrap_err().name(),
            Some("pitch.hosmdo2.L_max")
        );
        let mut a = good;
        a.axes[2].hosmdo3 = bound(0.1, f64::NAN);
        assert_eq!(a.validate().unwrap_err().name(), Some("yaw.hosmdo3.L_max"));
        let mut a = good;
        a.axes[0].hosmdo2.coefficients = HosmdoGains::new(1.0, [1.0, 1e-6]);
        assert_eq!(a.validate().unwrap_err().name(), Some("roll.hosmdo2.L"));
        let mut a = good;
        a.law.target = 1.0;
        assert_eq!(a.validate().unwrap_err().name(), Some("adaptive.target"));
        let mut a = good;
        a.law.time_constant = f64::INFINITY;
        assert_eq!(
            a.validate().unwrap_err().name(),
            Some("adaptive.time_constant")
        );
    }
}
