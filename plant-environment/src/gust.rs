//! A gust torque per body axis: a sum of sinusoids with seeded frequencies and phases over a
//! band, in continuous time.
//!
//! Axis `a` is `d_a(t) = sum_k A_a sin(w_ak t + p_ak)`, `k = 0 .. N-1`, with `A_a = rms_a
//! sqrt(2 / N)`. The band `[f_min, f_max]` is cut into N equal slices and component k takes a
//! seeded uniform frequency inside slice k (so the components cover the band and no two
//! coincide); its phase is seeded uniform in [0, 2 pi). Distinct frequencies make the cross
//! terms average out, so the long-run RMS is exactly `rms_a`, and every derivative is bounded:
//! `|d^(n)| <= N A_a (2 pi f_max)^n`.

use crate::counter::{self, Stream};
use crate::error::{check, EnvError};
use crate::noise::check_seed;
use crate::range;

/// The most components a gust may have: its tables are fixed arrays of this length.
pub const MAX_GUST_COMPONENTS: usize = 64;

/// `gust.*`: RMS per axis, the band, the number of components and the seed. All RMS zero is off.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct GustParams {
    /// `gust.rms_x`, `gust.rms_y`, `gust.rms_z` (N m).
    pub rms: [f64; 3],
    /// `gust.f_min` (Hz), the band's lower edge.
    pub f_min: f64,
    /// `gust.f_max` (Hz), the band's upper edge.
    pub f_max: f64,
    /// `gust.components`: sinusoids per axis, at most [`MAX_GUST_COMPONENTS`].
    pub components: i32,
    /// `gust.seed`.
    pub seed: i32,
}

impl Default for GustParams {
    /// Off; 16 components between 0.1 and 2 Hz, seed 1.
    fn default() -> Self {
        GustParams {
            rms: [0.0; 3],
            f_min: 0.1,
            f_max: 2.0,
            components: 16,
            seed: 1,
        }
    }
}

impl GustParams {
    /// Checks every parameter against its [`range`] and that the band is not empty.
    pub fn validate(&self) -> Result<(), EnvError> {
        for (name, rms) in ["gust.rms_x", "gust.rms_y", "gust.rms_z"]
            .into_iter()
            .zip(self.rms)
        {
            check(name, rms, range::GUST_RMS)?;
        }
        check("gust.f_min", self.f_min, range::GUST_F_MIN)?;
        check("gust.f_max", self.f_max, range::GUST_F_MAX)?;
        if self.f_min >= self.f_max {
            return Err(EnvError::EmptyGustBand {
                f_min: self.f_min,
                f_max: self.f_max,
            });
        }
        let (min, max) = range::GUST_COMPONENTS;
        check(
            "gust.components",
            self.components.into(),
            (min.into(), max.into()),
        )?;
        check_seed("gust.seed", self.seed)
    }
}

/// The gust torque and its first two time derivatives at one instant, per axis x, y, z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GustSample {
    /// Torque (N m).
    pub torque: [f64; 3],
    /// d torque / dt (N m/s).
    pub torque_d1: [f64; 3],
    /// d^2 torque / dt^2 (N m/s^2).
    pub torque_d2: [f64; 3],
}

/// A gust built from its parameters; evaluating it changes nothing.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "GustParams", into = "GustParams")
)]
pub struct Gust {
    params: GustParams,
    /// `A_a` (N m) per axis; 0 for an axis that is off.
    amplitude: [f64; 3],
    /// Angular frequencies `w_ak` (rad/s); entries from `components` on are unused.
    omega: [[f64; MAX_GUST_COMPONENTS]; 3],
    /// Phases `p_ak` (rad).
    phase: [[f64; MAX_GUST_COMPONENTS]; 3],
}

impl Gust {
    /// The gust of validated `params`.
    pub fn new(params: GustParams) -> Result<Self, EnvError> {
        params.validate()?;
        let n = params.components as usize;
        let slice = (params.f_max - params.f_min) / n as f64;
        let mut omega = [[0.0; MAX_GUST_COMPONENTS]; 3];
        let mut phase = [[0.0; MAX_GUST_COMPONENTS]; 3];
        for axis in 0..3 {
            for k in 0..n {
                let at = |stream| counter::bits(stream, params.seed, axis as u64, k as u64);
                // uniform_open0 is in (0, 1]: 1 - u is in [0, 1), inside slice k.
                let u = 1.0 - counter::uniform_open0(at(Stream::GustFrequency));
                let f = params.f_min + (k as f64 + u) * slice;
                omega[axis][k] = core::f64::consts::TAU * f;
                phase[axis][k] =
                    core::f64::consts::TAU * (1.0 - counter::uniform_open0(at(Stream::GustPhase)));
            }
        }
        let scale = libm::sqrt(2.0 / n as f64);
        Ok(Gust {
            params,
            amplitude: params.rms.map(|rms| rms * scale),
            omega,
            phase,
        })
    }

    /// The parameters it was built from.
    pub fn params(&self) -> &GustParams {
        &self.params
    }

    /// Whether every axis's RMS is zero: the torque and its derivatives are all exactly 0.
    pub fn is_off(&self) -> bool {
        self.amplitude == [0.0; 3]
    }

    /// The angular frequencies (rad/s) of `axis`'s components.
    pub fn angular_frequencies(&self, axis: usize) -> &[f64] {
        &self.omega[axis][..self.params.components as usize]
    }

    /// `A_a` times the sum over `axis`'s components of `term(w, w t + p)`; 0 when the axis
    /// is off.
    #[inline]
    fn sum(&self, axis: usize, t: f64, term: impl Fn(f64, f64) -> f64) -> f64 {
        let a = self.amplitude[axis];
        if a == 0.0 {
            return 0.0;
        }
        let count = self.params.components as usize;
        let mut total = 0.0;
        for k in 0..count {
            let w = self.omega[axis][k];
            total += term(w, w * t + self.phase[axis][k]);
        }
        a * total
    }

    /// The torque (N m) at `t` seconds.
    pub fn torque(&self, t: f64) -> [f64; 3] {
        core::array::from_fn(|axis| self.sum(axis, t, |_, x| libm::sin(x)))
    }

    /// d torque / dt (N m/s) at `t` seconds.
    pub fn torque_d1(&self, t: f64) -> [f64; 3] {
        core::array::from_fn(|axis| self.sum(axis, t, |w, x| w * libm::cos(x)))
    }

    /// d^2 torque / dt^2 (N m/s^2) at `t` seconds.
    pub fn torque_d2(&self, t: f64) -> [f64; 3] {
        core::array::from_fn(|axis| self.sum(axis, t, |w, x| -(w * w) * libm::sin(x)))
    }

    /// All three at `t` seconds, bit-identical to [`Self::torque`], [`Self::torque_d1`] and
    /// [`Self::torque_d2`] (the same sums in the same order), each sine and cosine computed once.
    pub fn sample(&self, t: f64) -> GustSample {
        let mut s = GustSample {
            torque: [0.0; 3],
            torque_d1: [0.0; 3],
            torque_d2: [0.0; 3],
        };
        for axis in 0..3 {
            let a = self.amplitude[axis];
            if a == 0.0 {
                continue;
            }
            let (mut d0, mut d1, mut d2) = (0.0, 0.0, 0.0);
            for k in 0..self.params.components as usize {
                let w = self.omega[axis][k];
                let x = w * t + self.phase[axis][k];
                let sin = libm::sin(x);
                d0 += sin;
                d1 += w * libm::cos(x);
                d2 += -(w * w) * sin;
            }
            s.torque[axis] = a * d0;
            s.torque_d1[axis] = a * d1;
            s.torque_d2[axis] = a * d2;
        }
        s
    }
}

impl TryFrom<GustParams> for Gust {
    type Error = EnvError;

    fn try_from(params: GustParams) -> Result<Self, EnvError> {
        Gust::new(params)
    }
}

impl From<Gust> for GustParams {
    fn from(gust: Gust) -> Self {
        gust.params
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gust(rms: [f64; 3], seed: i32) -> Gust {
        Gust::new(GustParams {
            rms,
            seed,
            ..GustParams::default()
        })
        .unwrap()
    }

    #[test]
    fn the_rms_over_a_long_window_is_the_parameter() {
        // 2000 s at 10 ms: the cross terms of neighbouring components (about 0.1 Hz apart)
        // average out to within a few percent.
        let g = gust([0.03, 0.01, 0.05], 1);
        let n = 200_000;
        let mut sum_sq = [0.0; 3];
        for k in 0..n {
            let d = g.torque(k as f64 * 0.01);
            for (sum, d) in sum_sq.iter_mut().zip(d) {
                *sum += d * d;
            }
        }
        for (a, (sum, want)) in sum_sq.into_iter().zip(g.params().rms).enumerate() {
            let rms = (sum / n as f64).sqrt();
            assert!((rms / want - 1.0).abs() < 0.03, "axis {a}: {rms} vs {want}");
        }
    }

    #[test]
    fn the_frequencies_cover_the_band_one_per_slice() {
        for seed in [1, 2, 99] {
            let g = gust([1.0; 3], seed);
            let p = *g.params();
            let slice = (p.f_max - p.f_min) / p.components as f64;
            for axis in 0..3 {
                let w = g.angular_frequencies(axis);
                assert_eq!(w.len(), 16);
                for (k, w) in w.iter().enumerate() {
                    let f = w / core::f64::consts::TAU;
                    let lo = p.f_min + k as f64 * slice;
                    assert!(
                        f >= lo && f < lo + slice,
                        "seed {seed} axis {axis} k {k}: {f}"
                    );
                }
            }
            // The axes are independent draws.
            assert_ne!(g.angular_frequencies(0), g.angular_frequencies(1));
        }
    }

    #[test]
    fn the_derivatives_are_those_of_the_torque() {
        let g = gust([0.03, 0.02, 0.01], 4);
        let h = 1e-4;
        for t in [0.0, 1.234, 45.6] {
            let s = g.sample(t);
            assert_eq!(s.torque, g.torque(t));
            assert_eq!(s.torque_d1, g.torque_d1(t));
            assert_eq!(s.torque_d2, g.torque_d2(t));
            let (d1, d2) = (s.torque_d1, s.torque_d2);
            let (p, m) = (g.torque(t + h), g.torque(t - h));
            let (p1, m1) = (g.torque_d1(t + h), g.torque_d1(t - h));
            for a in 0..3 {
                let fd1 = (p[a] - m[a]) / (2.0 * h);
                let fd2 = (p1[a] - m1[a]) / (2.0 * h);
                assert!(
                    (fd1 - d1[a]).abs() < 1e-6,
                    "t {t} axis {a}: {fd1} vs {}",
                    d1[a]
                );
                assert!(
                    (fd2 - d2[a]).abs() < 1e-5,
                    "t {t} axis {a}: {fd2} vs {}",
                    d2[a]
                );
            }
        }
    }

    #[test]
    fn the_derivatives_respect_the_band_limit() {
        let g = gust([0.03; 3], 1);
        let w_max = core::f64::consts::TAU * g.params().f_max;
        let bound = |n: i32| 16.0 * 0.03 * (2.0f64 / 16.0).sqrt() * w_max.powi(n);
        for k in 0..20_000 {
            let s = g.sample(k as f64 * 0.005);
            for a in 0..3 {
                assert!(s.torque[a].abs() <= bound(0));
                assert!(s.torque_d1[a].abs() <= bound(1));
                assert!(s.torque_d2[a].abs() <= bound(2));
            }
        }
    }

    #[test]
    fn same_seed_same_gust_other_seed_another() {
        let t = 12.5;
        assert_eq!(gust([0.03; 3], 8).sample(t), gust([0.03; 3], 8).sample(t));
        assert_ne!(gust([0.03; 3], 8).torque(t), gust([0.03; 3], 9).torque(t));
        // The RMS only scales: the shape of an axis is its seed's.
        let (a, b) = (gust([0.03; 3], 8).torque(t), gust([0.06; 3], 8).torque(t));
        assert!((b[0] - 2.0 * a[0]).abs() < 1e-15);
    }

    #[test]
    fn off_is_exactly_zero_and_the_default() {
        let off = Gust::new(GustParams::default()).unwrap();
        assert!(off.is_off());
        let s = off.sample(3.0);
        assert_eq!(
            (s.torque, s.torque_d1, s.torque_d2),
            ([0.0; 3], [0.0; 3], [0.0; 3])
        );
        let only_y = gust([0.0, 0.02, 0.0], 1).torque(3.0);
        assert!(only_y[0] == 0.0 && only_y[1] != 0.0 && only_y[2] == 0.0);
    }

    #[test]
    fn bad_parameters_are_named() {
        let d = GustParams::default();
        let name = |p: GustParams| match Gust::new(p).unwrap_err() {
            EnvError::InvalidParameter { name, .. } => name,
            EnvError::EmptyGustBand { .. } => "band",
        };
        assert_eq!(
            name(GustParams {
                rms: [0.0, -1.0, 0.0],
                ..d
            }),
            "gust.rms_y"
        );
        assert_eq!(
            name(GustParams {
                f_min: f64::NAN,
                ..d
            }),
            "gust.f_min"
        );
        assert_eq!(name(GustParams { f_max: 2e3, ..d }), "gust.f_max");
        assert_eq!(name(GustParams { f_min: 2.0, ..d }), "band");
        assert_eq!(name(GustParams { components: 0, ..d }), "gust.components");
        assert_eq!(
            name(GustParams {
                components: 65,
                ..d
            }),
            "gust.components"
        );
        assert_eq!(name(GustParams { seed: -3, ..d }), "gust.seed");
        assert!(Gust::new(GustParams {
            components: 64,
            ..d
        })
        .is_ok());
    }
}
