//! Fixed-step integration of one smooth piece (delayed command and disturbance input constant,
//! the gust torque a smooth function of time).
//!
//! The actuator `T_a tau' = -tau + u` is linear and decoupled from the rest, so it is solved
//! exactly over each sub-step (`tau(s) = u + (tau0 - u) exp(-s / T_a)`), and classical RK4
//! integrates the attitude and rates with that exact `tau(s)` at its stage times. That is RK4 on
//! a non-autonomous ODE with a smooth known forcing, so still fourth order, but: the FOPTD step
//! response is exact to rounding whatever the sub-step, and the stiffest linear mode (1/T_a)
//! cannot make the scheme unstable when T_a is made small. An adaptive or higher-order scheme
//! buys nothing here: the pieces are short (<= one communication step) and the default
//! sub-step already sits near rounding level for this plant.

use plant_environment::Gust;

use crate::physics::{
    self, PlantError, GIMBAL_COS_MIN, GIMBAL_MAX_TURN, GIMBAL_NEAR_COS, TICKS_PER_SECOND,
};

/// What the integrator needs of the plant's parameters.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Model {
    pub j: [f64; 3],
    pub t_a: f64,
    pub max_step: f64,
}

/// What drives the body over a piece: the delayed command and the disturbance input, held,
/// and the gust, evaluated at every stage time (`None` when off: nothing is added).
pub(crate) struct Forcing<'a> {
    pub u: [f64; 3],
    pub d_tau: [f64; 3],
    pub gust: Option<&'a Gust>,
}

impl Forcing<'_> {
    /// The disturbance torque at `time_s`.
    #[inline]
    fn disturbance(&self, time_s: f64) -> [f64; 3] {
        match self.gust {
            Some(g) => {
                let gust = g.torque(time_s);
                std::array::from_fn(|i| self.d_tau[i] + gust[i])
            }
            None => self.d_tau,
        }
    }
}

/// Number of equal sub-steps of at most `max_step` for a piece of `len_s` seconds. The small
/// relative slack keeps e.g. 7 ms / 1 ms at 7 despite the rounding of 1e-3.
pub(crate) fn substeps(len_s: f64, max_step: f64) -> u64 {
    let q = len_s / max_step;
    ((q * (1.0 - 1e-12)).ceil() as u64).max(1)
}

/// Integrates `x` over `[t0, t0 + len]` (ticks, len > 0) under `forcing`. On error `x` is
/// partly advanced: the caller discards it.
pub(crate) fn integrate_piece(
    x: &mut [f64; 9],
    t0: i64,
    len: i64,
    m: &Model,
    forcing: &Forcing,
) -> Result<(), PlantError> {
    let len_s = len as f64 / TICKS_PER_SECOND as f64;
    let n = substeps(len_s, m.max_step);
    // From ticks, so that pieces of equal sub-step in ticks get bit-identical dt (a 5 ms piece
    // in 5 sub-steps and a 1 ms piece in 1 share one grid).
    let dt = (len as f64 / n as f64) / TICKS_PER_SECOND as f64;
    let g_half = -(-0.5 * dt / m.t_a).exp_m1();
    let g_full = -(-dt / m.t_a).exp_m1();
    let t0_s = physics::ticks_to_seconds(t0);
    // The stage times from the piece's start, so that a sub-step's end is the next one's start
    // to the bit and its disturbance (a gust costs one sine per component) is computed once.
    let at = |steps: f64| t0_s + steps * dt;
    let mut d_start = forcing.disturbance(t0_s);
    for i in 0..n {
        let time_s = at(i as f64);
        let d = [
            d_start,
            forcing.disturbance(at(i as f64 + 0.5)),
            forcing.disturbance(at((i + 1) as f64)),
        ];
        d_start = d[2];
        rk4_substep(x, dt, g_half, g_full, m, forcing.u, d, time_s).map_err(|e| match e {
            PlantError::NonFiniteState { time_s, .. } => PlantError::NonFiniteState {
                time_s,
                u_delayed: forcing.u,
                d_tau: forcing.d_tau,
            },
            other => other,
        })?;
    }
    Ok(())
}

/// A non-finite stage at `time_s`; [`integrate_piece`] fills in the inputs held over the piece.
fn non_finite(time_s: f64) -> PlantError {
    PlantError::NonFiniteState {
        time_s,
        u_delayed: [0.0; 3],
        d_tau: [0.0; 3],
    }
}

#[allow(clippy::too_many_arguments)]
#[inline]
fn rk4_substep(
    x: &mut [f64; 9],
    dt: f64,
    g_half: f64,
    g_full: f64,
    m: &Model,
    u: [f64; 3],
    [d0, d_mid, d_end]: [[f64; 3]; 3],
    time_s: f64,
) -> Result<(), PlantError> {
    let tau0 = [x[6], x[7], x[8]];
    let tau_mid: [f64; 3] = std::array::from_fn(|i| tau0[i] + (u[i] - tau0[i]) * g_half);
    let tau_end: [f64; 3] = std::array::from_fn(|i| tau0[i] + (u[i] - tau0[i]) * g_full);
    let y0 = [x[0], x[1], x[2], x[3], x[4], x[5]];
    // The start state passed the same checks, so its cos(theta) is away from zero.
    let sign0 = x[1].cos().signum();
    let rates = |y: &[f64; 6], tau: &[f64; 3], d: [f64; 3]| rates(y, tau, m, d, sign0, dt, time_s);

    let k1 = rates(&y0, &tau0, d0)?;
    let k2 = rates(&axpy(&y0, 0.5 * dt, &k1), &tau_mid, d_mid)?;
    let k3 = rates(&axpy(&y0, 0.5 * dt, &k2), &tau_mid, d_mid)?;
    let k4 = rates(&axpy(&y0, dt, &k3), &tau_end, d_end)?;
    let y1: [f64; 6] =
        std::array::from_fn(|i| y0[i] + dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]));
    check(&y1, sign0, time_s + dt)?;
    x[..6].copy_from_slice(&y1);
    x[6..].copy_from_slice(&tau_end);
    Ok(())
}

#[inline]
fn axpy(y: &[f64; 6], a: f64, k: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| y[i] + a * k[i])
}

/// A stage state is usable: finite, and theta neither near +-pi/2 nor across it. Returns
/// `(sin, cos)` of theta.
#[inline]
fn check(y: &[f64; 6], sign0: f64, time_s: f64) -> Result<(f64, f64), PlantError> {
    if !y.iter().all(|v| v.is_finite()) {
        return Err(non_finite(time_s));
    }
    let (st, ct) = y[1].sin_cos();
    if ct.abs() < GIMBAL_COS_MIN || ct.signum() != sign0 {
        return Err(PlantError::GimbalLock {
            time_s,
            theta: y[1],
        });
    }
    Ok((st, ct))
}

/// `[phi', theta', psi', wx', wy', wz']` at a stage, after checking the stage state and that
/// near the pole the sub-step still resolves the singular Euler rates.
#[inline]
fn rates(
    y: &[f64; 6],
    tau: &[f64; 3],
    m: &Model,
    d: [f64; 3],
    sign0: f64,
    dt: f64,
    time_s: f64,
) -> Result<[f64; 6], PlantError> {
    let sc_theta = check(y, sign0, time_s)?;
    let w = [y[3], y[4], y[5]];
    let e = physics::euler_rates_sc(y[0].sin_cos(), sc_theta, w);
    // psi' = A / cos(theta) bounds the singular part of phi' (A tan(theta)) too.
    if sc_theta.1.abs() < GIMBAL_NEAR_COS && (e[2] * dt).abs() > GIMBAL_MAX_TURN {
        return Err(PlantError::GimbalLock {
            time_s,
            theta: y[1],
        });
    }
    let a = physics::body_accel(m.j, w, *tau, d);
    let k = [e[0], e[1], e[2], a[0], a[1], a[2]];
    if !k.iter().all(|v| v.is_finite()) {
        return Err(non_finite(time_s));
    }
    Ok(k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substeps_are_the_ceiling_and_robust_to_rounding() {
        assert_eq!(substeps(7e-3, 1e-3), 7);
        assert_eq!(substeps(1e-3, 1e-3), 1);
        assert_eq!(substeps(1.0001e-3, 1e-3), 2);
        assert_eq!(substeps(1e-9, 1e-3), 1);
        assert_eq!(substeps(0.04, 1e-3), 40);
        assert_eq!(substeps(10e-3, 3e-3), 4);
    }

    #[test]
    fn rk4_is_fourth_order_on_the_rates() {
        // Error of one 10 ms piece against a 0.1 ms reference falls by ~2^4 when the sub-step
        // halves: catches a wrong stage weight or stage time (which would give order 1 to 3).
        let m = |max_step| Model {
            j: [0.1025, 0.0859, 0.115],
            t_a: 0.1,
            max_step,
        };
        let x0 = [0.3, -0.4, 0.2, 3.0, -2.0, 4.0, 0.05, -0.03, 0.02];
        let u = [0.2, -0.1, 0.15];
        let d = [0.05, -0.05, 0.05];
        let run = |max_step| {
            let mut x = x0;
            let forcing = Forcing {
                u,
                d_tau: d,
                gust: None,
            };
            integrate_piece(&mut x, 0, 100_000_000, &m(max_step), &forcing).unwrap();
            x
        };
        let reference = run(1e-5);
        let err = |x: [f64; 9]| {
            x.iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
        };
        let e1 = err(run(1e-2));
        let e2 = err(run(5e-3));
        let ratio = e1 / e2;
        assert!(
            (12.0..20.0).contains(&ratio),
            "e1 = {e1:e}, e2 = {e2:e}, ratio {ratio}"
        );
    }

    #[test]
    fn non_finite_stages_are_refused() {
        let m = Model {
            j: [0.1, 0.2, 0.3],
            t_a: 0.1,
            max_step: 1e-3,
        };
        // The gyroscopic product overflows in the first stage.
        let mut x = [0.0, 0.0, 0.0, 1e200, 1e200, 0.0, 0.0, 0.0, 0.0];
        let d = [0.0, 0.0, 1e-3];
        let forcing = Forcing {
            u: [0.5; 3],
            d_tau: d,
            gust: None,
        };
        let e = integrate_piece(&mut x, 0, 1_000_000, &m, &forcing).unwrap_err();
        assert_eq!(
            e,
            PlantError::NonFiniteState {
                time_s: 0.0,
                u_delayed: [0.5; 3],
                d_tau: d
            }
        );
    }
}
