//! The plant's variable table and its glue to the FMI layer. The physics is in
//! [`crate::physics`]; nothing here integrates anything.

use fmi2_export::{
    DefaultExperiment, Dependencies, Fmi2Model, ModelInfo, ParamBounds, Point, Step, StepError,
    TableBuilder, Time, Values, Vr,
};
use plant_environment::{EnvironmentVars, SensorNoise};
use serde::{Deserialize, Serialize};

use crate::physics::{
    range, PlantError, PlantParams, QuadrotorPlant, DEFAULT_MAX_STEP, MAX_SUBSTEPS_PER_STEP,
};

const AXES: [&str; 3] = ["x", "y", "z"];

/// |u|, |d_tau| <= 1e6 N.m: a thousand times the torque of the largest multirotors, and small
/// enough that with every accepted inertia the body acceleration and the truth derivatives
/// stay finite.
const INPUT_TORQUE_LIMIT: f64 = 1e6;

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
    /// `noise.*`, `gust.*`.
    environment: EnvironmentVars,
    /// The Euler angles without sensor noise, for judging the tracking.
    attitude_true: [Vr; 3],
}

#[derive(Debug, Serialize, Deserialize)]
pub struct PlantFmu {
    plant: QuadrotorPlant,
    /// Added to the measured outputs at each communication point; the truth outputs are exact.
    noise: SensorNoise,
}

impl Clone for PlantFmu {
    fn clone(&self) -> Self {
        PlantFmu {
            plant: self.plant.clone(),
            noise: self.noise,
        }
    }

    /// Forwarded so that `fmi2SetFMUstate` into an instance of the same `delay_capacity`
    /// reuses its delay line instead of allocating one.
    fn clone_from(&mut self, source: &Self) {
        self.plant.clone_from(&source.plant);
        self.noise = source.noise;
    }
}

fn each(f: impl FnMut(usize) -> Vr) -> [Vr; 3] {
    let mut f = f;
    [f(0), f(1), f(2)]
}

fn bounds((min, max): (f64, f64)) -> ParamBounds {
    ParamBounds::Range(min, max)
}

/// The plant's parameters as the variables hold them.
fn plant_params(vars: &Vars, v: &Values) -> PlantParams {
    let [j_x, j_y, j_z] = v.real3(&vars.j);
    let [phi_0, theta_0, psi_0] = v.real3(&vars.attitude_0);
    let [omega_x_0, omega_y_0, omega_z_0] = v.real3(&vars.omega_0);
    let [tau_x_0, tau_y_0, tau_z_0] = v.real3(&vars.tau_0);
    PlantParams {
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
        gust: vars.environment.gust_params(v),
    }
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
            guid: env!("FMU_GUID"),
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
                INPUT_TORQUE_LIMIT,
                &format!("commanded torque about body {}", AXES[i]),
            )
        });
        let d_tau = each(|i| {
            t.real_input(
                &format!("d_tau_{}", AXES[i]),
                "N.m",
                0.0,
                INPUT_TORQUE_LIMIT,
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
                &format!("Euler angle {n} (ZYX), measured: with noise.angle_std"),
            )
        });
        let omega = each(|i| {
            t.real_output(
                &format!("omega_{}", AXES[i]),
                "rad/s",
                Dependencies::None,
                &format!("body rate about {}, measured: with noise.rate_std", AXES[i]),
            )
        });
        let tau = each(|i| {
            t.real_output(
                &format!("tau_{}", AXES[i]),
                "N.m",
                Dependencies::None,
                &format!(
                    "torque the actuator delivers about {}, measured: with noise.torque_std",
                    AXES[i]
                ),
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
                "true lumped torque disturbance f2 = -omega x (J omega) + d_tau + gust",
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
                bounds(range::INERTIA),
                &format!("moment of inertia about body {}", AXES[i]),
            )
        });
        let t_a = t.real_parameter(
            "T_a",
            "s",
            d.t_a,
            bounds(range::TIME_CONSTANT),
            "actuator time constant",
        );
        let t_d = t.real_parameter(
            "t_d",
            "s",
            d.t_d,
            bounds(range::DELAY),
            "actuator transport delay",
        );
        let attitude_0 = each(|i| {
            let n = ["phi", "theta", "psi"][i];
            let r = [range::ANGLE, range::PITCH, range::ANGLE][i];
            t.real_parameter(
                &format!("{n}_0"),
                "rad",
                0.0,
                bounds(r),
                &format!("initial {n}"),
            )
        });
        let omega_0 = each(|i| {
            t.real_parameter(
                &format!("omega_{}_0", AXES[i]),
                "rad/s",
                0.0,
                bounds(range::RATE),
                &format!("initial body rate about {}", AXES[i]),
            )
        });
        let tau_0 = each(|i| {
            t.real_parameter(
                &format!("tau_{}_0", AXES[i]),
                "N.m",
                0.0,
                bounds(range::TORQUE),
                &format!(
                    "initial actuator torque about {}; also the command history before the start",
                    AXES[i]
                ),
            )
        });
        let delay_capacity = t.integer_parameter(
            "delay_capacity",
            d.delay_capacity,
            range::DELAY_CAPACITY.0,
            range::DELAY_CAPACITY.1,
            "commands the delay line holds within the last t_d (one per communication point); \
             40001 = t_d / 1 us + 1",
        );
        let max_step = t.real_parameter(
            "max_step",
            "s",
            DEFAULT_MAX_STEP,
            bounds(range::MAX_STEP),
            &format!(
                "largest RK4 sub-step inside a communication step; a step may take at most \
                 {MAX_SUBSTEPS_PER_STEP} sub-steps (h / max_step plus one per delay breakpoint)"
            ),
        );
        let environment = EnvironmentVars::declare(t);
        let attitude_true = each(|i| {
            let n = ["phi", "theta", "psi"][i];
            t.real_output(
                &format!("{n}_true"),
                "rad",
                Dependencies::None,
                &format!("Euler angle {n} without sensor noise (the state itself)"),
            )
        });
        // The truth outputs, which a controller in the loop never reads: computed only when
        // a get asks for one of them.
        let truth = [f1, f2, f3, f1_d1, f1_d2, f2_d1, attitude_true];
        t.on_demand(truth.as_flattened());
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
            environment,
            attitude_true,
        }
    }

    fn instantiate(vars: &Vars, v: &Values, start: Time) -> Result<Self, String> {
        let params = plant_params(vars, v);
        let plant = QuadrotorPlant::new(params, start.ticks()).map_err(|e| e.to_string())?;
        let noise =
            SensorNoise::new(vars.environment.noise_params(v)).map_err(|e| e.to_string())?;
        Ok(PlantFmu { plant, noise })
    }

    fn calculate_outputs(
        &mut self,
        vars: &Vars,
        v: &mut Values,
        point: Point,
    ) -> Result<(), String> {
        let x = *self.plant.state();
        let ticks = point.time.ticks();
        let noise = &self.noise;
        v.set_real3(&vars.attitude, noise.measured(ticks, 0, [x[0], x[1], x[2]]));
        v.set_real3(&vars.omega, noise.measured(ticks, 3, [x[3], x[4], x[5]]));
        v.set_real3(&vars.tau, noise.measured(ticks, 6, [x[6], x[7], x[8]]));
        Ok(())
    }

    fn calculate_on_demand_outputs(
        &mut self,
        vars: &Vars,
        v: &mut Values,
        _point: Point,
    ) -> Result<(), String> {
        let x = self.plant.state();
        v.set_real3(&vars.attitude_true, [x[0], x[1], x[2]]);
        let truth = self
            .plant
            .checked_truth(v.real3(&vars.u), v.real3(&vars.d_tau))
            .map_err(|e| e.to_string())?;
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
                // Judged before anything changed, on the step's size alone: the same instance
                // takes a shorter step (or a larger delay_capacity after a reset).
                PlantError::TooMuchWork { .. } | PlantError::DelayCapacityExceeded { .. } => {
                    StepError::Refused(e.to_string())
                }
                _ => StepError::Error(e.to_string()),
            })
    }

    fn validate_restored(&self, vars: &Vars, v: &Values, now: Time) -> Result<(), String> {
        if *self.noise.params() != vars.environment.noise_params(v) {
            return Err(
                "the noise state was built with other noise.* parameters than they hold".into(),
            );
        }
        self.plant
            .check_restored(&plant_params(vars, v), now.ticks())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use fmi2_export::VariableTable;

    fn setup() -> (Vars, VariableTable, Values) {
        let mut b = TableBuilder::new();
        let vars = PlantFmu::declare(&mut b);
        let table = b.finish();
        let values = Values::new(table.start_values());
        (vars, table, values)
    }

    #[test]
    fn the_table_declares_exactly_the_ranges_the_plant_accepts() {
        let (vars, table, start) = setup();
        let mut reals = 0;
        for (vr, var) in table.variables.iter().enumerate() {
            let fmi2_export::variables::VarType::Real {
                min: Some(min),
                max: Some(max),
                ..
            } = var.ty
            else {
                continue;
            };
            if var.causality != fmi2_export::variables::Causality::Parameter {
                continue;
            }
            reals += 1;
            for (value, inside) in [
                (min, true),
                (max, true),
                (min - (min.abs() * 1e-9).max(1e-12), false),
                (max + (max.abs() * 1e-9).max(1e-12), false),
            ] {
                let mut v = start.clone();
                // The band's other edge at its far end, so that only this value is judged.
                let [f_min, f_max] = vars.environment.gust_band;
                if var.name == "gust.f_min" {
                    v.set_real(f_max, plant_environment::range::GUST_F_MAX.1);
                } else if var.name == "gust.f_max" {
                    v.set_real(f_min, plant_environment::range::GUST_F_MIN.0);
                }
                v.set_real(vr, value);
                let table_says = table.check_value(var, value);
                let plant_says = PlantFmu::instantiate(&vars, &v, Time::ZERO).map(|_| ());
                assert_eq!(table_says.is_ok(), inside, "{}: {table_says:?}", var.name);
                assert_eq!(plant_says.is_ok(), inside, "{}: {plant_says:?}", var.name);
                if let Err(e) = table_says {
                    assert!(e.starts_with(&format!("{} = ", var.name)) && e.contains("range"));
                }
            }
        }
        assert_eq!(reals, 23, "every Real parameter has a range");
    }

    #[test]
    fn an_oversized_step_is_refused_and_the_instance_goes_on() {
        let (vars, _, mut v) = setup();
        let mut plant = PlantFmu::instantiate(&vars, &v, Time::ZERO).unwrap();
        let huge = Step {
            start: Time::ZERO,
            end: Time::from_seconds(1e4).unwrap(),
        };
        let Err(StepError::Refused(msg)) = plant.do_step(&vars, &mut v, huge) else {
            panic!("not refused")
        };
        assert!(
            msg.contains("10000001 RK4 sub-steps") && msg.contains("split"),
            "{msg}"
        );
        let ms = Step {
            start: Time::ZERO,
            end: Time::from_seconds(1e-3).unwrap(),
        };
        plant.do_step(&vars, &mut v, ms).unwrap();
        assert_eq!(plant.validate_restored(&vars, &v, ms.end), Ok(()));
    }

    #[test]
    fn model_description_is_current() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        fmi2_export::check_committed_model_description::<PlantFmu>(&root).unwrap();
    }
}
