//! The control laws of one channel (docs/equations.md): the proposed law (Eq. 30, corrected) and
//! the reduced law (Eq. 41). Pure arithmetic: the caller checks finiteness.
//!
//! Channel form (Eq. 12): `x1' = x2 + f1`, `J x2' = x3 + f2`, `T_a x3' = -x3 + u + f3`.

/// Feedback gains k1, k2, k3 (1/s) of one channel.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FeedbackGains {
    /// k1 > 0 (1/s).
    pub k1: f64,
    /// k2 > 0 (1/s).
    pub k2: f64,
    /// k3 > -1/T_a (1/s); unused by the reduced law.
    pub k3: f64,
}

/// The desired angle of one channel and its first three time derivatives.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AxisReference {
    /// x1d (rad).
    pub angle: f64,
    /// x1d' (rad/s).
    pub d1: f64,
    /// x1d'' (rad/s^2).
    pub d2: f64,
    /// x1d''' (rad/s^3).
    pub d3: f64,
}

/// The measured (or virtually sensed) state of one channel.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ChannelState {
    /// x1: Euler angle (rad).
    pub angle: f64,
    /// x2: body rate (rad/s).
    pub rate: f64,
    /// x3: actuator torque (N m).
    pub torque: f64,
}

/// Lumped disturbances and derivatives of one channel (estimates or, in tests, the truth).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DisturbanceEstimates {
    /// f1 (rad/s).
    pub f1: f64,
    /// f1' (rad/s^2).
    pub f1_d1: f64,
    /// f1'' (rad/s^3).
    pub f1_d2: f64,
    /// f2 (N m).
    pub f2: f64,
    /// f2' (N m/s).
    pub f2_d1: f64,
    /// f3 (N m).
    pub f3: f64,
}

/// What a law returns: the command and the tracking errors of Eq. (14).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LawOutput {
    /// u (N m), before any saturation.
    pub command: f64,
    /// e1 = x1d - x1 (rad).
    pub e1: f64,
    /// e2 = x2d - x2 (rad/s).
    pub e2: f64,
    /// e3 = x3d - x3 (N m); for the reduced law x3d = u.
    pub e3: f64,
}

/// The proposed law (Eq. 30 as corrected in docs/equations.md). With exact disturbances the
/// error dynamics are `e' = A1 e`, A1 upper triangular with diagonal (-k1, -k2, -k3 - 1/T_a).
///
/// `inertia` J (kg m^2), `time_constant` T_a (s).
pub fn proposed_law(
    gains: &FeedbackGains,
    inertia: f64,
    time_constant: f64,
    reference: &AxisReference,
    state: &ChannelState,
    estimates: &DisturbanceEstimates,
) -> LawOutput {
    let FeedbackGains { k1, k2, k3 } = *gains;
    let j = inertia;
    let t_a = time_constant;
    let e1 = reference.angle - state.angle;
    let x2d = k1 * e1 + reference.d1 - estimates.f1;
    let e2 = x2d - state.rate;
    let x3d = -k1 * k1 * j * e1 + (k1 + k2) * j * e2 + j * reference.d2
        - estimates.f2
        - j * estimates.f1_d1;
    let e3 = x3d - state.torque;
    let command = (k1 * t_a - 1.0) * k1 * k1 * j * e1
        - (k1 * k1 + k1 * k2 + k2 * k2) * t_a * j * e2
        + (k1 + k2) * j * e2
        + (k1 + k2 + k3) * t_a * e3
        + j * reference.d2
        + t_a * j * reference.d3
        - estimates.f2
        - estimates.f3
        - j * estimates.f1_d1
        - t_a * estimates.f2_d1
        - t_a * j * estimates.f1_d2;
    LawOutput {
        command,
        e1,
        e2,
        e3,
    }
}

/// The reduced law (Eq. 41): the same design with the actuator ignored (x3 = u), so
/// `x3d = u` and `e3 = u - x3`. Uses f1, f1' and f2 only.
pub fn reduced_law(
    gains: &FeedbackGains,
    inertia: f64,
    reference: &AxisReference,
    state: &ChannelState,
    estimates: &DisturbanceEstimates,
) -> LawOutput {
    let FeedbackGains { k1, k2, .. } = *gains;
    let j = inertia;
    let e1 = reference.angle - state.angle;
    let x2d = k1 * e1 + reference.d1 - estimates.f1;
    let e2 = x2d - state.rate;
    let command = -k1 * k1 * j * e1 + (k1 + k2) * j * e2 + j * reference.d2
        - estimates.f2
        - j * estimates.f1_d1;
    LawOutput {
        command,
        e1,
        e2,
        e3: command - state.torque,
    }
}
