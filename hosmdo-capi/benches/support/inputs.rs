//! Smooth, attitude-like inputs for the bench and the unit tests: sample k of a 1 kHz run.

use super::{HosmdoInputs, HosmdoReference};

/// Sample `k` (t = k ms).
pub fn inputs(k: usize) -> HosmdoInputs {
    let t = k as f64 * 1e-3;
    let s = (3.0 * t).sin();
    HosmdoInputs {
        attitude: [0.01 * s, 0.5 * s, -0.02 * s],
        body_rates: [0.03 * s, 1.5 * t.cos(), 0.01],
        torque: [0.001 * s, -0.002, 0.003 * s],
        reference: [HosmdoReference {
            angle: 0.52 * (0.6 * t).sin(),
            d1: 0.3 * (0.6 * t).cos(),
            d2: -0.2 * (0.6 * t).sin(),
            d3: -0.1 * (0.6 * t).cos(),
        }; 3],
    }
}
