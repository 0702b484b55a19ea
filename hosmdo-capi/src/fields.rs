//! Which field of [`crate::HosmdoParams`] a core error names: the core speaks in FMU
//! variable names (`roll.k1`), C callers in struct paths (`axes[0].k1`).

use core::ffi::CStr;

/// Core parameter name -> path of the field in `hosmdo_params_t`.
const FIELDS: [(&str, &CStr); 70] = [
    ("J_x", c"inertia[0]"),
    ("J_y", c"inertia[1]"),
    ("J_z", c"inertia[2]"),
    ("T_a", c"actuator_time_constant"),
    ("t_d", c"actuator_delay"),
    ("u_max", c"command_limit"),
    ("tau_x_0", c"initial_torque[0]"),
    ("tau_y_0", c"initial_torque[1]"),
    ("tau_z_0", c"initial_torque[2]"),
    ("delay_capacity", c"delay_capacity"),
    ("roll.k1", c"axes[0].k1"),
    ("roll.k2", c"axes[0].k2"),
    ("roll.k3", c"axes[0].k3"),
    ("roll.hosmdo1.beta0", c"axes[0].hosmdo1_beta[0]"),
    ("roll.hosmdo1.beta1", c"axes[0].hosmdo1_beta[1]"),
    ("roll.hosmdo1.beta2", c"axes[0].hosmdo1_beta[2]"),
    ("roll.hosmdo1.beta3", c"axes[0].hosmdo1_beta[3]"),
    ("roll.hosmdo2.beta0", c"axes[0].hosmdo2_beta[0]"),
    ("roll.hosmdo2.beta1", c"axes[0].hosmdo2_beta[1]"),
    ("roll.hosmdo2.beta2", c"axes[0].hosmdo2_beta[2]"),
    ("roll.hosmdo3.beta0", c"axes[0].hosmdo3_beta[0]"),
    ("roll.hosmdo3.beta1", c"axes[0].hosmdo3_beta[1]"),
    ("roll.hosmdo3.beta2", c"axes[0].hosmdo3_beta[2]"),
    ("pitch.k1", c"axes[1].k1"),
    ("pitch.k2", c"axes[1].k2"),
    ("pitch.k3", c"axes[1].k3"),
    ("pitch.hosmdo1.beta0", c"axes[1].hosmdo1_beta[0]"),
    ("pitch.hosmdo1.beta1", c"axes[1].hosmdo1_beta[1]"),
    ("pitch.hosmdo1.beta2", c"axes[1].hosmdo1_beta[2]"),
    ("pitch.hosmdo1.beta3", c"axes[1].hosmdo1_beta[3]"),
    ("pitch.hosmdo2.beta0", c"axes[1].hosmdo2_beta[0]"),
    ("pitch.hosmdo2.beta1", c"axes[1].hosmdo2_beta[1]"),
    ("pitch.hosmdo2.beta2", c"axes[1].hosmdo2_beta[2]"),
    ("pitch.hosmdo3.beta0", c"axes[1].hosmdo3_beta[0]"),
    ("pitch.hosmdo3.beta1", c"axes[1].hosmdo3_beta[1]"),
    ("pitch.hosmdo3.beta2", c"axes[1].hosmdo3_beta[2]"),
    ("yaw.k1", c"axes[2].k1"),
    ("yaw.k2", c"axes[2].k2"),
    ("yaw.k3", c"axes[2].k3"),
    ("yaw.hosmdo1.beta0", c"axes[2].hosmdo1_beta[0]"),
    ("yaw.hosmdo1.beta1", c"axes[2].hosmdo1_beta[1]"),
    ("yaw.hosmdo1.beta2", c"axes[2].hosmdo1_beta[2]"),
    ("yaw.hosmdo1.beta3", c"axes[2].hosmdo1_beta[3]"),
    ("yaw.hosmdo2.beta0", c"axes[2].hosmdo2_beta[0]"),
    ("yaw.hosmdo2.beta1", c"axes[2].hosmdo2_beta[1]"),
    ("yaw.hosmdo2.beta2", c"axes[2].hosmdo2_beta[2]"),
    ("yaw.hosmdo3.beta0", c"axes[2].hosmdo3_beta[0]"),
    ("yaw.hosmdo3.beta1", c"axes[2].hosmdo3_beta[1]"),
    ("yaw.hosmdo3.beta2", c"axes[2].hosmdo3_beta[2]"),
    ("adaptive.time_constant", c"adaptive.time_constant"),
    ("adaptive.target", c"adaptive.target"),
    ("adaptive.rate", c"adaptive.rate"),
    ("roll.hosmdo1.L", c"adaptive.bounds[0].hosmdo1"),
    ("roll.hosmdo1.L_max", c"adaptive.maxima[0].hosmdo1"),
    ("roll.hosmdo2.L", c"adaptive.bounds[0].hosmdo2"),
    ("roll.hosmdo2.L_max", c"adaptive.maxima[0].hosmdo2"),
    ("roll.hosmdo3.L", c"adaptive.bounds[0].hosmdo3"),
    ("roll.hosmdo3.L_max", c"adaptive.maxima[0].hosmdo3"),
    ("pitch.hosmdo1.L", c"adaptive.bounds[1].hosmdo1"),
    ("pitch.hosmdo1.L_max", c"adaptive.maxima[1].hosmdo1"),
    ("pitch.hosmdo2.L", c"adaptive.bounds[1].hosmdo2"),
    ("pitch.hosmdo2.L_max", c"adaptive.maxima[1].hosmdo2"),
    ("pitch.hosmdo3.L", c"adaptive.bounds[1].hosmdo3"),
    ("pitch.hosmdo3.L_max", c"adaptive.maxima[1].hosmdo3"),
    ("yaw.hosmdo1.L", c"adaptive.bounds[2].hosmdo1"),
    ("yaw.hosmdo1.L_max", c"adaptive.maxima[2].hosmdo1"),
    ("yaw.hosmdo2.L", c"adaptive.bounds[2].hosmdo2"),
    ("yaw.hosmdo2.L_max", c"adaptive.maxima[2].hosmdo2"),
    ("yaw.hosmdo3.L", c"adaptive.bounds[2].hosmdo3"),
    ("yaw.hosmdo3.L_max", c"adaptive.maxima[2].hosmdo3"),
];

/// The C path of the field a core parameter name refers to (`"params"` if unknown, which a
/// test rules out for every name the core uses).
pub(crate) fn c_field(core_name: &str) -> &'static CStr {
    FIELDS
        .iter()
        .find(|(name, _)| *name == core_name)
        .map_or(c"params", |(_, path)| path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_paths_distinct() {
        for (i, (a, pa)) in FIELDS.iter().enumerate() {
            for (b, pb) in &FIELDS[i + 1..] {
                assert_ne!(a, b);
                assert_ne!(pa, pb);
            }
        }
    }
}
