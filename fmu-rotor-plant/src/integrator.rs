//! Fixed-step integration of one piece of a step (the delayed command, hence every rotor target,
//! held): classical RK4 on the quaternion and the body rates, with the rotor states taken from
//! their exact response at the stage times ([`PieceResponse`]). The quaternion is renormalized
//! after every sub-step, so its norm stays 1 to rounding however long the run.

use crate::body;
use crate::error::RotorPlantError;
use crate::mixer::Mixer;
use crate::rotor::{PieceResponse, Rotors};

/// Attitude and body rates: the part of the state RK4 integrates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    pub q: [f64; 4],
    pub w: [f64; 3],
}

/// What a piece needs of the plant.
pub struct Model<'a> {
    pub j: [f64; 3],
    pub mixer: &'a Mixer,
    pub rotors: &'a Rotors,
}

/// Equal sub-steps of at most `max_step` for `len_s` seconds; the relative slack keeps
/// 7 ms / 1 ms at 7 despite the rounding of 1e-3.
pub fn substeps(len_s: f64, max_step: f64) -> u64 {
    (((len_s / max_step) * (1.0 - 1e-12)).ceil() as u64).max(1)
}

/// Integrates `body` and `rotor` over `len_s` seconds from `t0_s` toward the rotor `target`,
/// in `n` sub-steps, with the external torque `d(t)`. On error the state is partly advanced:
/// the caller discards it.
#[allow(clippy::too_many_arguments)]
pub fn integrate_piece(
    body: &mut Body,
    rotor: &mut [f64; 4],
    t0_s: f64,
    len_s: f64,
    n: u64,
    m: &Model,
    target: [f64; 4],
    d: &impl Fn(f64) -> [f64; 3],
) -> Result<(), RotorPlantError> {
    let dt = len_s / n as f64;
    let piece = PieceResponse::new(m.rotors, *rotor, target, dt);
    for i in 0..n {
        let t = t0_s + i as f64 * dt;
        let x_mid = piece.advance(*rotor, &piece.gain_half);
        let x_end = piece.advance(*rotor, &piece.gain_full);
        let f = |b: &Body, x: [f64; 4], t: f64| derivative(b, &piece, x, m, d(t));
        let y0 = *body;
        let k1 = f(&y0, *rotor, t);
        let k2 = f(&along(&y0, 0.5 * dt, &k1), x_mid, t + 0.5 * dt);
        let k3 = f(&along(&y0, 0.5 * dt, &k2), x_mid, t + 0.5 * dt);
        let k4 = f(&along(&y0, dt, &k3), x_end, t + dt);
        let mut y1 = y0;
        for c in 0..4 {
            y1.q[c] += dt / 6.0 * (k1.q[c] + 2.0 * (k2.q[c] + k3.q[c]) + k4.q[c]);
        }
        for c in 0..3 {
            y1.w[c] += dt / 6.0 * (k1.w[c] + 2.0 * (k2.w[c] + k3.w[c]) + k4.w[c]);
        }
        y1.q = body::normalized(y1.q);
        let finite =
            y1.q.iter()
                .chain(&y1.w)
                .chain(&x_end)
                .all(|v| v.is_finite());
        if !finite {
            return Err(RotorPlantError::NonFiniteState { time_s: t + dt });
        }
        *body = y1;
        *rotor = x_end;
    }
    Ok(())
}

/// `y + a k`, with `k` a derivative in the same layout.
#[inline]
fn along(y: &Body, a: f64, k: &Body) -> Body {
    Body {
        q: std::array::from_fn(|i| y.q[i] + a * k.q[i]),
        w: std::array::from_fn(|i| y.w[i] + a * k.w[i]),
    }
}

/// `(q', w')` at a stage with rotor states `x`.
#[inline]
fn derivative(b: &Body, piece: &PieceResponse, x: [f64; 4], m: &Model, d: [f64; 3]) -> Body {
    let s = piece.rates_at(x);
    let thrust = m.rotors.thrust(&s);
    let h = m.rotors.momentum(&s);
    let f2 = body::lumped_torque(m.j, b.w, [h[0], h[1]], d);
    Body {
        q: body::quaternion_rate(b.q, b.w),
        w: body::accel(m.j, m.mixer.torque(thrust.value), f2),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;

    #[test]
    fn substeps_are_the_ceiling_and_robust_to_rounding() {
        assert_eq!(substeps(7e-3, 1e-3), 7);
        assert_eq!(substeps(1e-3, 1e-3), 1);
        assert_eq!(substeps(1.0001e-3, 1e-3), 2);
        assert_eq!(substeps(1e-9, 1e-3), 1);
    }

    #[test]
    fn rk4_is_fourth_order_on_the_body() {
        let p = Params {
            j_r: 2e-4,
            ..Params::default()
        };
        let mixer = Mixer::new(p.arm, p.k_m / p.k_f, 0.4, 18.0);
        let rotors = Rotors::new(&p);
        let run = |max_step: f64| {
            let m = Model {
                j: p.j,
                mixer: &mixer,
                rotors: &rotors,
            };
            let mut b = Body {
                q: body::quaternion_of_euler([0.3, -0.4, 0.2]),
                w: [3.0, -2.0, 4.0],
            };
            let mut x = [400.0, 450.0, 420.0, 380.0];
            let n = substeps(0.1, max_step);
            let d = |t: f64| [0.05 * t, -0.05, 0.02];
            integrate_piece(&mut b, &mut x, 0.0, 0.1, n, &m, [430.0; 4], &d).unwrap();
            b
        };
        let reference = run(1e-5);
        let err = |b: Body| {
            b.q.iter()
                .chain(&b.w)
                .zip(reference.q.iter().chain(&reference.w))
                .map(|(a, r)| (a - r).abs())
                .fold(0.0, f64::max)
        };
        let ratio = err(run(1e-2)) / err(run(5e-3));
        assert!((12.0..20.0).contains(&ratio), "ratio {ratio}");
    }
}
