//! The environment's FMU variables, declared once for every plant (feature `fmi`), so that the
//! names, units, ranges and defaults are the same in each.

extern crate std;

use std::format;

use fmi2_export::{ParamBounds, TableBuilder, Values, Vr};

use crate::{range, GustParams, NoiseParams};

const AXES: [&str; 3] = ["x", "y", "z"];

/// Handles of the `noise.*` and `gust.*` parameters.
#[derive(Clone, Copy, Debug)]
pub struct EnvironmentVars {
    /// `noise.angle_std`, `noise.rate_std`, `noise.torque_std`.
    noise_std: [Vr; 3],
    noise_seed: Vr,
    gust_rms: [Vr; 3],
    /// `gust.f_min`, `gust.f_max`.
    pub gust_band: [Vr; 2],
    gust_components: Vr,
    gust_seed: Vr,
}

fn bounds((min, max): (f64, f64)) -> ParamBounds {
    ParamBounds::Range(min, max)
}

impl EnvironmentVars {
    /// Declares the parameters, off by default, with the ranges of [`range`].
    pub fn declare(t: &mut TableBuilder) -> Self {
        let noise = NoiseParams::default();
        let kinds = [
            ("angle", "rad", range::ANGLE_STD, "phi, theta, psi"),
            (
                "rate",
                "rad/s",
                range::RATE_STD,
                "omega_x, omega_y, omega_z",
            ),
            ("torque", "N.m", range::TORQUE_STD, "tau_x, tau_y, tau_z"),
        ];
        let noise_std = kinds.map(|(kind, unit, r, what)| {
            t.real_parameter(
                &format!("noise.{kind}_std"),
                unit,
                0.0,
                bounds(r),
                &format!(
                    "standard deviation of the Gaussian noise added to the measured {what} at \
                     each communication point (0 = off)"
                ),
            )
        });
        let noise_seed = t.integer_parameter(
            "noise.seed",
            noise.seed,
            range::SEED.0,
            range::SEED.1,
            "seed of the sensor noise: a sample depends only on it, the time and the channel",
        );
        let gust = GustParams::default();
        let gust_rms = AXES.map(|axis| {
            t.real_parameter(
                &format!("gust.rms_{axis}"),
                "N.m",
                0.0,
                bounds(range::GUST_RMS),
                &format!(
                    "RMS of the gust torque added to d_tau_{axis} inside the integrator (0 = off)"
                ),
            )
        });
        let band = [
            (
                "f_min",
                gust.f_min,
                range::GUST_F_MIN,
                "lower edge of the gust's band (below gust.f_max)",
            ),
            (
                "f_max",
                gust.f_max,
                range::GUST_F_MAX,
                "upper edge of the gust's band",
            ),
        ];
        let gust_band = band.map(|(edge, start, r, desc)| {
            t.real_parameter(&format!("gust.{edge}"), "Hz", start, bounds(r), desc)
        });
        let gust_components = t.integer_parameter(
            "gust.components",
            gust.components,
            range::GUST_COMPONENTS.0,
            range::GUST_COMPONENTS.1,
            "sinusoids per axis in the gust, one at a seeded frequency in each equal slice of \
             the band",
        );
        let gust_seed = t.integer_parameter(
            "gust.seed",
            gust.seed,
            range::SEED.0,
            range::SEED.1,
            "seed of the gust's frequencies and phases",
        );
        EnvironmentVars {
            noise_std,
            noise_seed,
            gust_rms,
            gust_band,
            gust_components,
            gust_seed,
        }
    }

    /// The sensor noise's parameters as the variables hold them.
    pub fn noise_params(&self, v: &Values) -> NoiseParams {
        let [angle_std, rate_std, torque_std] = v.real3(&self.noise_std);
        NoiseParams {
            angle_std,
            rate_std,
            torque_std,
            seed: v.integer(self.noise_seed),
        }
    }

    /// The gust's parameters as the variables hold them.
    pub fn gust_params(&self, v: &Values) -> GustParams {
        GustParams {
            rms: v.real3(&self.gust_rms),
            f_min: v.real(self.gust_band[0]),
            f_max: v.real(self.gust_band[1]),
            components: v.integer(self.gust_components),
            seed: v.integer(self.gust_seed),
        }
    }
}
