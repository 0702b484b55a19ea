//! Shared test signals and runners.

use crate::observer::{Discretization, HosmdoGains, HosmdoObserver};

/// The synthetic disturbance f = sin t + cos(t/2) and its derivatives f^(j), j = 0..=3.
pub fn disturbance(t: f64, j: usize) -> f64 {
    match j {
        0 => t.sin() + (0.5 * t).cos(),
        1 => t.cos() - 0.5 * (0.5 * t).sin(),
        2 => -t.sin() - 0.25 * (0.5 * t).cos(),
        _ => -t.cos() + 0.125 * (0.5 * t).sin(),
    }
}

/// The known input g = 0.5 cos 3t.
pub fn known_input(t: f64) -> f64 {
    0.5 * (3.0 * t).cos()
}

/// x of eps x' = g + f, x(0) = 0.3.
pub fn measurement(eps: f64, t: f64) -> f64 {
    0.3 + ((3.0 * t).sin() / 6.0 + (1.0 - t.cos()) + 2.0 * (0.5 * t).sin()) / eps
}

/// Runs an observer on the synthetic signal with step h until `t_end` and returns the
/// largest error of each estimate over [t_from, t_end].
pub fn max_errors<const N: usize>(
    scheme: Discretization,
    eps: f64,
    gains: HosmdoGains<N>,
    h: f64,
    t_from: f64,
    t_end: f64,
) -> [f64; N] {
    let steps = (t_end / h).round() as usize;
    let mut observer = HosmdoObserver::new(eps, gains, measurement(eps, 0.0)).unwrap();
    let mut worst = [0.0f64; N];
    for k in 0..=steps {
        let t = k as f64 * h;
        let x = measurement(eps, t);
        if k > 0 {
            let mean = 0.5 * (known_input(t - h) + known_input(t));
            observer = observer.absorb(scheme, x, mean, h).unwrap();
        }
        if t >= t_from - 1e-12 {
            let estimates = observer.estimates();
            for j in 0..N {
                worst[j] = worst[j].max((estimates[j] - disturbance(t, j)).abs());
            }
        }
        observer = observer.advance(scheme, known_input(t), h).unwrap();
    }
    worst
}
