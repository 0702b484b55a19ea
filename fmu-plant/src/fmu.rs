//! The plant's variable table and its glue to the FMI layer. The physics is in
//! [`crate::physics`]; nothing here integrates anything.

use fmi2_export::{
    DefaultExperiment, Dependencies, Fmi2Model, ModelInfo, ParamBounds, Point, Step, StepError,
    TableBuilder, Time, Values, Vr,
};
use serde::{Deserialize, Serialize};

use crate::physics::{PlantError, PlantParams, QuadrotorPlant, DEFAULT_MAX_STEP};

const AXES: [&str; 3] = ["x", "y", "z"];

/// Handles of the plant's variables, per axis x, y, z.
pub struct Vars {
    u: [Vr; 3],
    d_tau: [Vr; 3],
    attitude: [Vr; 3],
    omega: [Vr; 3],
    tau: [Vr; 3],
    f1: [Vr; 3],
    f2: [Vr; 3],
    f3: [Vr; 3],
    f1_d1: [Vr; 3],
    f1_d2: [Vr; 3],
    f2_d1: [Vr; 3],
    j: [Vr; 3],
    t_a: Vr,
    t_d: Vr,
    attitude_0: [Vr; 3],
    omega_0: [Vr; 3],
    tau_0: [Vr; 3],
    delay_capacity: Vr,
    max_step: Vr,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PlantFmu {
    plant: QuadrotorPlant,
}

fn each(f: impl FnMut(usize) -> Vr) -> [Vr; 3] {
    let mut f = f;
    [f(0), f(1), f(2)]
}

impl Fmi2Model for PlantFmu {
    type Vars = Vars;

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "QuadrotorAttitudePlant",
            model_identifier: "quadrotor_attitude_plant",
            description: "Quadrotor attitude dynamics: ZYX Euler kinematics, rigid body with \
                          gyroscopic coupling, first-order-plus-time-delay actuator per axis",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 50.0,
                step_size: 1e-3,
            },
        }
    }

    fn declare(t: &mut TableBuilder) -> Vars {
        let u = each(|i| {
            t.real_input(
                &format!("u_{}", AXES[i]),
                "N.m",
                0.0,
                &format!("commanded torque about body {}", AXES[i]),
            )
        });
        let d_tau = each(|i| {
            t.real_input(
                &format!("d_tau_{}", AXES[i]),
                "N.m",
                0.0,
                &format!("external disturbance torque about body {}", AXES[i]),
            )
        });
        let all_d: Vec<String> = AXES.iter().map(|a| format!("d_tau_{a}")).collect();
        let all_u: Vec<String> = AXES.iter().map(|a| format!("u_{a}")).collect();
        let attitude = each(|i| {
            let n = ["phi", "theta", "psi"][i];
            t.real_output(
                n,
                "rad",
                Dependencies::None,
                &format!("Euler angle {n} (ZYX)"),
            )
        });
        let omega = each(|i| {
            t.real_output(
                &format!("omega_{}", AXES[i]),
                "rad/s",
                Dependencies::None,
                &format!("body rate about {}", AXES[i]),
            )
        });
        let tau = each(|i| {
            t.real_output(
                &format!("tau_{}", AXES[i]),
                "N.m",
                Dependencies::None,
                &format!("torque the actuator delivers about {}", AXES[i]),
            )
        });
        let f1 = each(|i| {
            t.real_output(
                &format!("f1_{}", AXES[i]),
                "rad/s",
                Dependencies::None,
                "true kinematic disturbance f1 = Theta_dot - omega",
            )
        });
        let f2 = each(|i| {
            t.real_output(
                &format!("f2_{}", AXES[i]),
                "N.m",
                Dependencies::Inputs(all_d.clone()),
                "true lumped torque disturbance f2 = -omega x (J omega) + d_tau",
            )
        });
        let f3 = each(|i| {
            t.real_output(
                &format!("f3_{}", AXES[i]),
                "N.m",
                Dependencies::Inputs(vec![format!("u_{}", AXES[i])]),
                "true actuator disturbance f3 = u(t - t_d) - u(t)",
            )
        });
        let f1_d1 = each(|i| {
            t.real_output(
                &format!("f1_d1_{}", AXES[i]),
                "rad/s2",
                Dependencies::Inputs(all_d.clone()),
                "time derivative of f1 along the vector field",
            )
        });
        let f1_d2 = each(|i| {
            let mut deps = all_u.clone();
            deps.extend(all_d.iter().cloned());
            t.real_output(
                &format!("f1_d2_{}", AXES[i]),
                "rad/s3",
                Dependencies::Inputs(deps),
                "second time derivative of f1 along the vector field (right derivative of tau)",
            )
        });
        let f2_d1 = each(|i| {
            t.real_output(
                &format!("f2_d1_{}", AXES[i]),
                "N.m/s",
                Dependencies::Inputs(all_d.clone()),
                "time derivative of f2 along the vector field",
            )
        });
        let d = PlantParams::default();
        let j_default = [d.j_x, d.j_y, d.j_z];
        let j = each(|i| {
            t.real_parameter(
                &format!("J_{}", AXES[i]),
                "kg.m2",
                j_default[i],
                ParamBounds::Positive,
                &format!("moment of inertia about body {}", AXES[i]),
            )
        });
        let t_a = t.real_parameter(
            "T_a",
            "s",
            d.t_a,
            ParamBounds::Positive,
            "actuator time constant",
        );
        let t_d = t.real_parameter(
            "t_d",
            "s",
            d.t_d,
            ParamBounds::NonNegative,
            "actuator transport delay",
        );
        let attitude_0 = each(|i| {
            let n = ["phi", "theta", "psi"][i];
            t.real_parameter(
                &format!("{n}_0"),
                "rad",
                0.0,
                ParamBounds::Any,
                &format!("initial {n}"),
            )
        });
        let omega_0 = each(|i| {
            t.real_parameter(
                &format!("omega_{}_0", AXES[i]),
                "rad/s",
                0.0,
                ParamBounds::Any,
                &format!("initial body rate about {}", AXES[i]),
            )
        });
        let tau_0 = each(|i| {
            t.real_parameter(
                &format!("tau_{}_0", AXES[i]),
                "N.m",
                0.0,
                ParamBounds::Any,
                &format!(
                    "initial actuator torque about {}; also the command history before the start",
                    AXES[i]
                ),
            )
        });
        let delay_capacity = t.integer_parameter(
            "delay_capacity",
            d.delay_capacity,
            1,
            10_000_000,
            "commands the delay line holds within the last t_d (one per communication point); \
             40001 = t_d / 1 us + 1",
        );
        let max_step = t.real_parameter(
            "max_step",
            "s",
            DEFAULT_MAX_STEP,
            ParamBounds::Positive,
            "largest RK4 sub-step inside a communication step",
        );
        Vars {
            u,
            d_tau,
            attitude,
            omega,
            tau,
            f1,
            f2,
            f3,
            f1_d1,
            f1_d2,
            f2_d1,
            j,
            t_a,
            t_d,
            attitude_0,
            omega_0,
            tau_0,
            delay_capacity,
            max_step,
        }
    }

    fn instantiate(vars: &Vars, v: &Values, start: Time) -> Result<Self, String> {
        let [j_x, j_y, j_z] = v.real3(&vars.j);
        let [phi_0, theta_0, psi_0] = v.real3(&vars.attitude_0);
        let [omega_x_0, omega_y_0, omega_z_0] = v.real3(&vars.omega_0);
        let [tau_x_0, tau_y_0, tau_z_0] = v.real3(&vars.tau_0);
        let params = PlantParams {
            j_x,
            j_y,
            j_z,
            t_a: v.real(vars.t_a),
            t_d: v.real(vars.t_d),
            phi_0,
            theta_0,
            psi_0,
            omega_x_0,
            omega_y_0,
            omega_z_0,
            tau_x_0,
            tau_y_0,
            tau_z_0,
            max_step: v.real(vars.max_step),
            delay_capacity: v.integer(vars.delay_capacity),
        };
        let plant = QuadrotorPlant::new(params, start.ticks()).map_err(|e| e.to_string())?;
        Ok(PlantFmu { plant })
    }

    fn calculate_outputs(
        &mut self,
        vars: &Vars,
        v: &mut Values,
        _point: Point,
    ) -> Result<(), String> {
        let x = *self.plant.state();
        v.set_real3(&vars.attitude, [x[0], x[1], x[2]]);
        v.set_real3(&vars.omega, [x[3], x[4], x[5]]);
        v.set_real3(&vars.tau, [x[6], x[7], x[8]]);
        let truth = self.plant.truth(v.real3(&vars.u), v.real3(&vars.d_tau));
        v.set_real3(&vars.f1, truth.f1);
        v.set_real3(&vars.f2, truth.f2);
        v.set_real3(&vars.f3, truth.f3);
        v.set_real3(&vars.f1_d1, truth.f1_d1);
        v.set_real3(&vars.f1_d2, truth.f1_d2);
        v.set_real3(&vars.f2_d1, truth.f2_d1);
        Ok(())
    }

    fn do_step(&mut self, vars: &Vars, v: &mut Values, step: Step) -> Result<(), StepError> {
        let u = v.real3(&vars.u);
        let d = v.real3(&vars.d_tau);
        let h = step.end.ticks() - step.start.ticks();
        self.plant
            .step(step.start.ticks(), h, u, d)
            .map_err(|e| match e {
                // The plant cannot go on from here, but nothing is corrupted: the state is as
                // before the step, so the master may retry with other inputs or stop.
                PlantError::GimbalLock { .. } | PlantError::NonFiniteState { .. } => {
                    StepError::Discard(e.to_string())
                }
                _ => StepError::Error(e.to_string()),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_description_is_current() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        fmi2_export::check_committed_model_description::<PlantFmu>(&root).unwrap();
    }
}
