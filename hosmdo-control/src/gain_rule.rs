//! Observer gains from a bound on the disturbance's derivative (docs/equations.md, "Gain design
//! beyond Table 1"): an order-n observer whose disturbance has `|f^(n)| <= L` takes
//! `beta_i = lambda_i L^((i + 1) / (n + 1))`, i = 0 .. n. A larger L follows faster
//! disturbances and passes more measurement noise.

use crate::controller::AxisParams;
use crate::error::ControlError;
use crate::observer::HosmdoGains;

/// How each observer's betas are chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum GainRule {
    /// The betas as given (Table 1 by default).
    #[default]
    Table,
    /// Levant's coefficients ([`LEVANT_ORDER_3`], [`LEVANT_ORDER_2`]) scaled by each
    /// observer's bound; the given betas are not used.
    Levant,
    /// The given betas as the coefficients, scaled by each observer's bound: bound 1 keeps
    /// them, so the default is Table 1.
    Scaled,
    /// As `Scaled` at the start; then each bound moves online between its L and its L_max
    /// ([`crate::adaptation`]). The betas this rule returns are those at the starting bounds.
    Adaptive,
}

/// Levant's coefficients lambda_0 .. lambda_3 for an order-3 observer (HOSMDO1).
pub const LEVANT_ORDER_3: HosmdoGains<3> = HosmdoGains::new(3.0, [4.16, 3.06, 1.1]);
/// Levant's coefficients lambda_0 .. lambda_2 for an order-2 observer (HOSMDO2, HOSMDO3).
pub const LEVANT_ORDER_2: HosmdoGains<2> = HosmdoGains::new(2.0, [2.12, 1.1]);

/// Range of every bound L, so that with Levant's coefficients (the largest is 4.16 L^(1/2),
/// or 1.1 L at the top) every beta stays inside [`crate::range::BETA`].
pub const BOUND: (f64, f64) = (1e-6, 9e5);

/// The bound L of each observer of one axis: HOSMDO1 on |f1'''| (rad/s^4), HOSMDO2 on |f2''|
/// and HOSMDO3 on |f3''| (N m/s^2). FMU `<axis>.hosmdo1.L` ...
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DerivativeBounds {
    /// `<axis>.hosmdo1.L`.
    pub hosmdo1: f64,
    /// `<axis>.hosmdo2.L`.
    pub hosmdo2: f64,
    /// `<axis>.hosmdo3.L`.
    pub hosmdo3: f64,
}

impl Default for DerivativeBounds {
    /// 1 for each: with [`GainRule::Scaled`] the given betas unchanged.
    fn default() -> Self {
        DerivativeBounds {
            hosmdo1: 1.0,
            hosmdo2: 1.0,
            hosmdo3: 1.0,
        }
    }
}

const BOUND_NAMES: [[&str; 3]; 3] = [
    ["roll.hosmdo1.L", "roll.hosmdo2.L", "roll.hosmdo3.L"],
    ["pitch.hosmdo1.L", "pitch.hosmdo2.L", "pitch.hosmdo3.L"],
    ["yaw.hosmdo1.L", "yaw.hosmdo2.L", "yaw.hosmdo3.L"],
];

impl<const N: usize> HosmdoGains<N> {
    /// These gains as the coefficients lambda_i of an observer whose disturbance has
    /// `|f^(N)| <= bound`: `beta_i = lambda_i bound^((i + 1) / (N + 1))`.
    pub fn scaled(&self, bound: f64) -> Self {
        let exponent = |i: usize| (i + 1) as f64 / (N + 1) as f64;
        HosmdoGains::new(
            self.beta0 * libm::pow(bound, exponent(0)),
            core::array::from_fn(|i| self.betas[i] * libm::pow(bound, exponent(i + 1))),
        )
    }
}

impl AxisParams {
    /// These parameters with the betas `rule` chooses for the bounds of `axis` (0 roll,
    /// 1 pitch, 2 yaw; it only names the bounds in errors). Refuses a bound outside [`BOUND`]
    /// and, with [`GainRule::Scaled`], a result outside [`crate::range::BETA`], naming the
    /// bound.
    pub fn with_gain_rule(
        &self,
        rule: GainRule,
        bounds: &DerivativeBounds,
        axis: usize,
    ) -> Result<AxisParams, ControlError> {
        let names = BOUND_NAMES[axis.min(2)];
        let values = [bounds.hosmdo1, bounds.hosmdo2, bounds.hosmdo3];
        for (name, value) in names.into_iter().zip(values) {
            if !crate::range::contains(BOUND, value) {
                return Err(ControlError::OutOfRange {
                    name,
                    value,
                    min: BOUND.0,
                    max: BOUND.1,
                });
            }
        }
        let (h1, h2, h3) = match rule {
            GainRule::Table => return Ok(*self),
            GainRule::Levant => (LEVANT_ORDER_3, LEVANT_ORDER_2, LEVANT_ORDER_2),
            GainRule::Scaled | GainRule::Adaptive => (self.hosmdo1, self.hosmdo2, self.hosmdo3),
        };
        let ruled = AxisParams {
            feedback: self.feedback,
            hosmdo1: h1.scaled(bounds.hosmdo1),
            hosmdo2: h2.scaled(bounds.hosmdo2),
            hosmdo3: h3.scaled(bounds.hosmdo3),
        };
        let out_of_range = [
            ruled.hosmdo1.first_invalid().is_some(),
            ruled.hosmdo2.first_invalid().is_some(),
            ruled.hosmdo3.first_invalid().is_some(),
        ];
        match out_of_range.iter().position(|&bad| bad) {
            Some(observer) => Err(ControlError::InvalidParameter {
                name: names[observer],
                requirement: "such that every scaled beta stays within 1e-6 to 1e6",
            }),
            None => Ok(ruled),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bounds(l1: f64, l2: f64, l3: f64) -> DerivativeBounds {
        DerivativeBounds {
            hosmdo1: l1,
            hosmdo2: l2,
            hosmdo3: l3,
        }
    }

    #[test]
    fn levant_betas_follow_the_formula() {
        let (l1, l2, l3) = (2.0, 0.1, 50.0);
        let p = AxisParams::PAPER
            .with_gain_rule(GainRule::Levant, &bounds(l1, l2, l3), 0)
            .unwrap();
        let lambda3 = [3.0, 4.16, 3.06, 1.1];
        let lambda2 = [2.0, 2.12, 1.1];
        for (i, lambda) in lambda3.into_iter().enumerate() {
            let expect = lambda * f64::powf(l1, (i + 1) as f64 / 4.0);
            assert!((p.hosmdo1.beta(i) / expect - 1.0).abs() < 1e-15, "beta{i}");
        }
        for (i, lambda) in lambda2.into_iter().enumerate() {
            for (gains, l) in [(p.hosmdo2, l2), (p.hosmdo3, l3)] {
                let expect = lambda * f64::powf(l, (i + 1) as f64 / 3.0);
                assert!((gains.beta(i) / expect - 1.0).abs() < 1e-15, "beta{i}");
            }
        }
        // Top gains: 1.1 L, the bound times Levant's margin.
        assert!((p.hosmdo2.beta(2) - 0.11).abs() < 1e-15);
        assert_eq!(p.feedback, AxisParams::PAPER.feedback);
    }

    #[test]
    fn table_keeps_the_betas_and_scaled_at_one_is_the_table() {
        let b = bounds(3.0, 4.0, 5.0);
        let table = AxisParams::PAPER.with_gain_rule(GainRule::Table, &b, 1);
        assert_eq!(table, Ok(AxisParams::PAPER));
        let one = DerivativeBounds::default();
        let scaled = AxisParams::PAPER.with_gain_rule(GainRule::Scaled, &one, 1);
        assert_eq!(scaled, Ok(AxisParams::PAPER));
        // Scaling by 100 multiplies the top gain by 100 and beta0 by 100^(1/3).
        let p = AxisParams::PAPER
            .with_gain_rule(GainRule::Scaled, &bounds(1.0, 1.0, 100.0), 2)
            .unwrap();
        assert!((p.hosmdo3.beta(2) - 1.0).abs() < 1e-14);
        assert!((p.hosmdo3.beta(0) - f64::cbrt(100.0)).abs() < 1e-14);
        assert_eq!(p.hosmdo1, AxisParams::PAPER.hosmdo1);
    }

    #[test]
    fn every_accepted_bound_gives_betas_in_range_with_levant() {
        for l in [BOUND.0, 1.0, BOUND.1] {
            let p = AxisParams::PAPER.with_gain_rule(GainRule::Levant, &bounds(l, l, l), 0);
            assert!(p.is_ok(), "L = {l}: {p:?}");
        }
    }

    #[test]
    fn bad_bounds_are_named() {
        let e = AxisParams::PAPER
            .with_gain_rule(GainRule::Table, &bounds(1.0, f64::NAN, 1.0), 1)
            .unwrap_err();
        assert_eq!(e.name(), Some("pitch.hosmdo2.L"));
        let e = AxisParams::PAPER
            .with_gain_rule(GainRule::Levant, &bounds(1.0, 1.0, 1e7), 2)
            .unwrap_err();
        assert_eq!(e.name(), Some("yaw.hosmdo3.L"));
        // Table 1's HOSMDO3 top gain 0.01 scaled by 1e-6 leaves the beta range.
        let e = AxisParams::PAPER
            .with_gain_rule(GainRule::Scaled, &bounds(1.0, 1.0, 1e-6), 0)
            .unwrap_err();
        assert_eq!(e.name(), Some("roll.hosmdo3.L"));
    }
}
