//! The rotor plant's variable table and its glue to the FMI layer. The contract's variables
//! come first, with QuadrotorAttitudePlant's names, units and meanings; the rotor-level ones
//! follow. Nothing here integrates anything.

use fmi2_export::{
    DefaultExperiment, Dependencies, EnumType, Fmi2Model, ModelInfo, ParamBounds, Point, Step,
    StepError, TableBuilder, Time, Values, Vr,
};
use plant_environment::{range as env_range, GustParams, NoiseParams};
use serde::{Deserialize, Serialize};

use crate::error::RotorPlantError;
use crate::params::{range, Params, Response};
use crate::plant::{Inputs, RotorPlant};

const AXES: [&str; 3] = ["x", "y", "z"];

/// |u|, |d_tau| <= 1e6 N m, as in QuadrotorAttitudePlant.
const INPUT_TORQUE_LIMIT: f64 = 1e6;
/// |thrust_offset| <= 1e7 N: ten times the hover thrust of the heaviest accepted frame.
const INPUT_THRUST_LIMIT: f64 = 1e7;

pub static RESPONSE: EnumType = EnumType {
    name: "RotorResponse",
    description: "What follows a rotor's command with the first-order lag",
    items: &[
        ("speed", "the rotor speed; thrust k_F w^2 (the real motor)"),
        (
            "thrust",
            "the thrust itself (the idealized actuator; with T_up = T_down = T_a and no \
             saturation it is the FOPTD plant)",
        ),
    ],
};

/// Handles of the variables.
pub struct Vars {
    u: [Vr; 3],
    d_tau: [Vr; 3],
    thrust_offset: Vr,
    attitude: [Vr; 3],
    omega: [Vr; 3],
    tau: [Vr; 3],
    f1: [Vr; 3],
    f2: [Vr; 3],
    f3: [Vr; 3],
    f1_d1: [Vr; 3],
    f1_d2: [Vr; 3],
    f2_d1: [Vr; 3],
    /// The Euler angles without sensor noise.
    attitude_true: [Vr; 3],
    rotor_speed: [Vr; 4],
    rotor_thrust: [Vr; 4],
    saturated: [Vr; 3],
    reals: Vec<Vr>,
    delay_capacity: Vr,
    response: Vr,
    /// `noise.angle_std`, `noise.rate_std`, `noise.torque_std`, `noise.seed`.
    noise: [Vr; 4],
    /// `gust.rms_x` .. `gust.rms_z`, `gust.f_min`, `gust.f_max`, `gust.components`, `gust.seed`.
    gust: [Vr; 7],
}

#[derive(Debug, Serialize, Deserialize)]
pub struct RotorPlantFmu {
    plant: RotorPlant,
}

impl Clone for RotorPlantFmu {
    fn clone(&self) -> Self {
        RotorPlantFmu {
            plant: self.plant.clone(),
        }
    }

    /// Forwarded so that restoring a state reuses the command history.
    fn clone_from(&mut self, src: &Self) {
        self.plant.clone_from(&src.plant);
    }
}

fn each3(mut f: impl FnMut(&str) -> Vr) -> [Vr; 3] {
    [f("x"), f("y"), f("z")]
}

fn params(vars: &Vars, v: &Values) -> Params {
    let r: Vec<f64> = vars.reals.iter().map(|&vr| v.real(vr)).collect();
    Params {
        j: [r[0], r[1], r[2]],
        t_a: r[3],
        t_d: r[4],
        attitude_0: [r[5], r[6], r[7]],
        omega_0: [r[8], r[9], r[10]],
        tau_0: [r[11], r[12], r[13]],
        max_step: r[14],
        mass: r[15],
        arm: r[16],
        k_f: r[17],
        k_m: r[18],
        t_up: r[19],
        t_down: r[20],
        omega_min: r[21],
        omega_max: r[22],
        j_r: r[23],
        delay_capacity: v.integer(vars.delay_capacity),
        response: match v.integer(vars.response) {
            2 => Response::Thrust,
            _ => Response::Speed,
        },
        noise: NoiseParams {
            angle_std: v.real(vars.noise[0]),
            rate_std: v.real(vars.noise[1]),
            torque_std: v.real(vars.noise[2]),
            seed: v.integer(vars.noise[3]),
        },
        gust: GustParams {
            rms: [
                v.real(vars.gust[0]),
                v.real(vars.gust[1]),
                v.real(vars.gust[2]),
            ],
            f_min: v.real(vars.gust[3]),
            f_max: v.real(vars.gust[4]),
            components: v.integer(vars.gust[5]),
            seed: v.integer(vars.gust[6]),
        },
    }
}

fn inputs(vars: &Vars, v: &Values) -> Inputs {
    Inputs {
        u: v.real3(&vars.u),
        thrust_offset: v.real(vars.thrust_offset),
        d_tau: v.real3(&vars.d_tau),
    }
}

/// Units and descriptions of the Real parameters, in [`Params::reals`] order.
const REAL_PARAMETERS: [(&str, &str); 24] = [
    ("kg.m2", "moment of inertia about body x"),
    ("kg.m2", "moment of inertia about body y"),
    ("kg.m2", "moment of inertia about body z"),
    (
        "s",
        "time constant of the controller's FOPTD actuator model; only defines f3",
    ),
    ("s", "transport delay of the rotor commands"),
    ("rad", "initial phi"),
    ("rad", "initial theta"),
    ("rad", "initial psi"),
    ("rad/s", "initial body rate about x"),
    ("rad/s", "initial body rate about y"),
    ("rad/s", "initial body rate about z"),
    (
        "N.m",
        "torque the rotors start settled on about x; also the command history before the start",
    ),
    (
        "N.m",
        "torque the rotors start settled on about y; also the command history before the start",
    ),
    (
        "N.m",
        "torque the rotors start settled on about z; also the command history before the start",
    ),
    ("s", "largest RK4 sub-step inside a communication step"),
    (
        "kg",
        "mass; the collective thrust is mass * g + thrust_offset",
    ),
    ("m", "arm length, centre to rotor axis (X configuration)"),
    (
        "N.s2/rad2",
        "rotor thrust coefficient: thrust = k_F w^2 (w in rad/s)",
    ),
    (
        "N.m.s2/rad2",
        "rotor drag coefficient: drag torque = k_M w^2",
    ),
    ("s", "rotor time constant when speeding up"),
    ("s", "rotor time constant when slowing down"),
    ("rad/s", "lowest rotor speed (idle)"),
    ("rad/s", "highest rotor speed"),
    (
        "kg.m2",
        "spin inertia of one rotor (gyroscopic and reaction torques; 0 = none)",
    ),
];

/// The `noise.*` and `gust.*` parameters, with plant-environment's ranges.
fn declare_environment(t: &mut TableBuilder, d: &Params) -> ([Vr; 4], [Vr; 7]) {
    let real = |t: &mut TableBuilder, name: &str, unit, start, (lo, hi), desc: &str| {
        t.real_parameter(name, unit, start, ParamBounds::Range(lo, hi), desc)
    };
    let seed = |t: &mut TableBuilder, name: &str, start, desc: &str| {
        t.integer_parameter(name, start, env_range::SEED.0, env_range::SEED.1, desc)
    };
    let n = &d.noise;
    let noise = [
        real(
            t,
            "noise.angle_std",
            "rad",
            n.angle_std,
            env_range::ANGLE_STD,
            "standard deviation of the Gaussian noise on phi, theta, psi (0 = off)",
        ),
        real(
            t,
            "noise.rate_std",
            "rad/s",
            n.rate_std,
            env_range::RATE_STD,
            "standard deviation of the Gaussian noise on omega_x, omega_y, omega_z (0 = off)",
        ),
        real(
            t,
            "noise.torque_std",
            "N.m",
            n.torque_std,
            env_range::TORQUE_STD,
            "standard deviation of the Gaussian noise on tau_x, tau_y, tau_z (0 = off)",
        ),
        seed(t, "noise.seed", n.seed, "seed of the sensor noise"),
    ];
    let g = &d.gust;
    let rms = |t: &mut TableBuilder, axis: usize| {
        let a = AXES[axis];
        real(
            t,
            &format!("gust.rms_{a}"),
            "N.m",
            g.rms[axis],
            env_range::GUST_RMS,
            &format!("RMS of the gust torque about body {a}, added to d_tau_{a} (0 = off)"),
        )
    };
    let gust = [
        rms(t, 0),
        rms(t, 1),
        rms(t, 2),
        real(
            t,
            "gust.f_min",
            "Hz",
            g.f_min,
            env_range::GUST_F_MIN,
            "lower edge of the gust's band",
        ),
        real(
            t,
            "gust.f_max",
            "Hz",
            g.f_max,
            env_range::GUST_F_MAX,
            "upper edge of the gust's band",
        ),
        t.integer_parameter(
            "gust.components",
            g.components,
            env_range::GUST_COMPONENTS.0,
            env_range::GUST_COMPONENTS.1,
            "sinusoids per axis in the gust",
        ),
        seed(
            t,
            "gust.seed",
            g.seed,
            "seed of the gust's frequencies and phases",
        ),
    ];
    (noise, gust)
}

impl Fmi2Model for RotorPlantFmu {
    type Vars = Vars;

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "QuadrotorRotorPlant",
            model_identifier: "quadrotor_rotor_plant",
            description: "Quadrotor attitude dynamics at rotor level: X mixing with saturation \
                          priorities, four lagged and delayed rotors, rigid body as a unit \
                          quaternion; the QuadrotorAttitudePlant contract",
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
        let u = each3(|a| {
            t.real_input(
                &format!("u_{a}"),
                "N.m",
                0.0,
                INPUT_TORQUE_LIMIT,
                &format!("commanded torque about body {a}, held over the step"),
            )
        });
        let d_tau = each3(|a| {
            t.real_input(
                &format!("d_tau_{a}"),
                "N.m",
                0.0,
                INPUT_TORQUE_LIMIT,
                &format!("external disturbance torque about body {a}"),
            )
        });
        let thrust_offset = t.real_input(
            "thrust_offset",
            "N",
            0.0,
            INPUT_THRUST_LIMIT,
            "collective thrust command above the hover thrust mass * g",
        );
        let all_u: Vec<String> = AXES.iter().map(|a| format!("u_{a}")).collect();
        let mut commands = all_u.clone();
        commands.push("thrust_offset".into());
        let mut all = commands.clone();
        all.extend(AXES.iter().map(|a| format!("d_tau_{a}")));
        let state = |t: &mut TableBuilder, name: &str, unit: &'static str, desc: &str| {
            t.real_output(name, unit, Dependencies::None, desc)
        };
        let attitude = [
            state(
                t,
                "phi",
                "rad",
                "Euler angle phi (ZYX), measured: with noise.angle_std",
            ),
            state(
                t,
                "theta",
                "rad",
                "Euler angle theta (ZYX) in [-90, 90] deg, measured: with noise.angle_std",
            ),
            state(
                t,
                "psi",
                "rad",
                "Euler angle psi (ZYX), measured: with noise.angle_std",
            ),
        ];
        let omega = each3(|a| {
            state(
                t,
                &format!("omega_{a}"),
                "rad/s",
                &format!("body rate about {a}, measured: with noise.rate_std"),
            )
        });
        let tau = each3(|a| {
            state(
                t,
                &format!("tau_{a}"),
                "N.m",
                &format!("torque the rotors deliver about {a} (thrust moments and drag), measured: with noise.torque_std"),
            )
        });
        let f1 = each3(|a| {
            state(
                t,
                &format!("f1_{a}"),
                "rad/s",
                "true kinematic disturbance f1 = Theta_dot - omega",
            )
        });
        // With t_d = 0 or J_r > 0 the rotor rates, hence these, see the command set now: the
        // dependencies are the superset over all parameter values.
        let truth =
            |t: &mut TableBuilder, name: String, unit: &'static str, deps: &[String], d: &str| {
                t.real_output(&name, unit, Dependencies::Inputs(deps.to_vec()), d)
            };
        let f2 = each3(|a| {
            truth(
                t,
                format!("f2_{a}"),
                "N.m",
                &all,
                "true lumped torque f2 = J omega_dot - tau: -omega x (J omega + h e_z) - h_dot e_z + d_tau",
            )
        });
        let f3 = each3(|a| {
            truth(
                t,
                format!("f3_{a}"),
                "N.m",
                &commands,
                "true actuator disturbance f3 = T_a tau_dot + tau - u",
            )
        });
        let f1_d1 = each3(|a| {
            truth(
                t,
                format!("f1_d1_{a}"),
                "rad/s2",
                &all,
                "time derivative of f1",
            )
        });
        let f1_d2 = each3(|a| {
            truth(
                t,
                format!("f1_d2_{a}"),
                "rad/s3",
                &all,
                "second time derivative of f1 (right derivative of the rotor states)",
            )
        });
        let f2_d1 = each3(|a| {
            truth(
                t,
                format!("f2_d1_{a}"),
                "N.m/s",
                &all,
                "time derivative of f2, d_tau held",
            )
        });
        let attitude_true = ["phi", "theta", "psi"].map(|n| {
            state(
                t,
                &format!("{n}_true"),
                "rad",
                &format!("Euler angle {n} without sensor noise: what tracking is judged on"),
            )
        });
        let rotor_speed = std::array::from_fn(|i| {
            state(
                t,
                &format!("rotor.omega_{}", i + 1),
                "rad/s",
                &format!("speed of rotor {}", i + 1),
            )
        });
        let rotor_thrust = std::array::from_fn(|i| {
            state(
                t,
                &format!("rotor.thrust_{}", i + 1),
                "N",
                &format!("thrust of rotor {}", i + 1),
            )
        });
        let saturated = [
            ("roll_pitch", "roll and pitch torque scaled down"),
            (
                "thrust",
                "collective thrust moved to make room for roll and pitch",
            ),
            ("yaw", "yaw torque scaled down"),
        ]
        .map(|(n, d)| {
            state(
                t,
                &format!("saturated.{n}"),
                "",
                &format!("1 when, during the last step, the allocation had the {d}; else 0"),
            )
        });
        let d = Params::default();
        let reals = d
            .reals()
            .iter()
            .zip(REAL_PARAMETERS)
            .map(|(&(name, start, (min, max)), (unit, desc))| {
                t.real_parameter(name, unit, start, ParamBounds::Range(min, max), desc)
            })
            .collect();
        let delay_capacity = t.integer_parameter(
            "delay_capacity",
            d.delay_capacity,
            range::DELAY_CAPACITY.0,
            range::DELAY_CAPACITY.1,
            "commands the delay line holds within the last t_d (one per communication point); \
             40001 = t_d / 1 us + 1",
        );
        let response = t.enum_parameter("rotor.response", &RESPONSE, "what the rotor lag acts on");
        let (noise, gust) = declare_environment(t, &d);
        // The truth and the rotors' state, which a controller in the loop never reads:
        // computed only when a get asks for one of them.
        for vrs in [f1, f2, f3, f1_d1, f1_d2, f2_d1, attitude_true, saturated] {
            t.on_demand(&vrs);
        }
        t.on_demand(&rotor_speed);
        t.on_demand(&rotor_thrust);
        Vars {
            u,
            d_tau,
            thrust_offset,
            attitude,
            omega,
            tau,
            f1,
            f2,
            f3,
            f1_d1,
            f1_d2,
            f2_d1,
            attitude_true,
            rotor_speed,
            rotor_thrust,
            saturated,
            reals,
            delay_capacity,
            response,
            noise,
            gust,
        }
    }

    fn instantiate(vars: &Vars, v: &Values, start: Time) -> Result<Self, String> {
        let plant = RotorPlant::new(params(vars, v), start.ticks()).map_err(|e| e.to_string())?;
        Ok(RotorPlantFmu { plant })
    }

    fn calculate_outputs(
        &mut self,
        vars: &Vars,
        v: &mut Values,
        _point: Point,
    ) -> Result<(), String> {
        let p = &self.plant;
        let m = p.measured();
        v.set_real3(&vars.attitude, [m[0], m[1], m[2]]);
        v.set_real3(&vars.omega, [m[3], m[4], m[5]]);
        v.set_real3(&vars.tau, [m[6], m[7], m[8]]);
        Ok(())
    }

    fn calculate_on_demand_outputs(
        &mut self,
        vars: &Vars,
        v: &mut Values,
        _point: Point,
    ) -> Result<(), String> {
        let p = &self.plant;
        v.set_real3(&vars.attitude_true, p.attitude());
        let i = inputs(vars, v);
        let truth = p.truth(&i).map_err(|e| e.to_string())?;
        v.set_real3(&vars.f1, truth.f1);
        v.set_real3(&vars.f2, truth.f2);
        v.set_real3(&vars.f3, truth.f3);
        v.set_real3(&vars.f1_d1, truth.f1_d1);
        v.set_real3(&vars.f1_d2, truth.f1_d2);
        v.set_real3(&vars.f2_d1, truth.f2_d1);
        for (k, (s, t)) in p.rotor_speeds().into_iter().zip(p.thrusts()).enumerate() {
            v.set_real(vars.rotor_speed[k], s);
            v.set_real(vars.rotor_thrust[k], t);
        }
        let sat = p.saturation();
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        v.set_real3(
            &vars.saturated,
            [flag(sat.roll_pitch), flag(sat.thrust), flag(sat.yaw)],
        );
        Ok(())
    }

    fn do_step(&mut self, vars: &Vars, v: &mut Values, step: Step) -> Result<(), StepError> {
        let i = inputs(vars, v);
        let h = step.end.ticks() - step.start.ticks();
        self.plant
            .step(step.start.ticks(), h, &i)
            .map_err(|e| match e {
                // Nothing changed: the master may retry with other inputs or stop.
                RotorPlantError::NonFiniteState { .. } => StepError::Discard(e.to_string()),
                RotorPlantError::TooMuchWork { .. }
                | RotorPlantError::DelayCapacityExceeded { .. } => {
                    StepError::Refused(e.to_string())
                }
                _ => StepError::Error(e.to_string()),
            })
    }

    fn validate_restored(&self, vars: &Vars, v: &Values, now: Time) -> Result<(), String> {
        self.plant.check_restored(&params(vars, v), now.ticks())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::params::{DEFAULT_MAX_STEP, MAX_SUBSTEPS_PER_STEP};
    use fmi2_export::VariableTable;

    fn setup() -> (Vars, VariableTable, Values) {
        let mut b = TableBuilder::new();
        let vars = RotorPlantFmu::declare(&mut b);
        let table = b.finish();
        let values = Values::new(table.start_values());
        (vars, table, values)
    }

    #[test]
    fn the_contract_variables_are_there_with_their_units_and_no_feedthrough() {
        let (_, table, _) = setup();
        for name in ["phi", "theta", "psi", "omega_x", "tau_z", "f1_y"] {
            let var = table.get(table.vr_of(name).unwrap()).unwrap();
            assert_eq!(var.dependencies, Dependencies::None, "{name}");
        }
        for (name, unit) in [
            ("u_x", "N.m"),
            ("d_tau_y", "N.m"),
            ("f1_d2_z", "rad/s3"),
            ("f2_d1_x", "N.m/s"),
            ("J_y", "kg.m2"),
            ("t_d", "s"),
        ] {
            let var = table.get(table.vr_of(name).unwrap()).unwrap();
            assert_eq!(var.unit(), Some(unit), "{name}");
        }
    }

    #[test]
    fn every_parameter_reaches_the_plant_under_its_own_name() {
        // Distinct values everywhere, so two swapped handles cannot pass.
        let want = Params {
            j: [0.11, 0.12, 0.13],
            t_a: 0.09,
            t_d: 0.03,
            attitude_0: [0.1, 0.2, 0.3],
            omega_0: [0.4, 0.5, 0.6],
            tau_0: [0.01, 0.02, 0.03],
            max_step: 5e-4,
            delay_capacity: 777,
            mass: 2.9,
            arm: 0.34,
            k_f: 4.1e-5,
            k_m: 1.1e-6,
            t_up: 0.08,
            t_down: 0.12,
            omega_min: 90.0,
            omega_max: 680.0,
            j_r: 1e-5,
            response: Response::Thrust,
            noise: NoiseParams {
                angle_std: 1e-3,
                rate_std: 2e-3,
                torque_std: 3e-3,
                seed: 4,
            },
            gust: GustParams {
                rms: [0.01, 0.02, 0.03],
                f_min: 0.2,
                f_max: 3.0,
                components: 9,
                seed: 5,
            },
        };
        let (vars, table, mut v) = setup();
        let mut set =
            |name: &str, value: f64| v.set_real(table.vr_of(name).unwrap() as usize, value);
        for (name, value, _) in want.reals() {
            set(name, value);
        }
        let n = &want.noise;
        let g = &want.gust;
        for (name, value) in [
            ("delay_capacity", 777.0),
            ("rotor.response", 2.0),
            ("noise.angle_std", n.angle_std),
            ("noise.rate_std", n.rate_std),
            ("noise.torque_std", n.torque_std),
            ("noise.seed", 4.0),
            ("gust.rms_x", g.rms[0]),
            ("gust.rms_y", g.rms[1]),
            ("gust.rms_z", g.rms[2]),
            ("gust.f_min", g.f_min),
            ("gust.f_max", g.f_max),
            ("gust.components", 9.0),
            ("gust.seed", 5.0),
        ] {
            set(name, value);
        }
        assert_eq!(params(&vars, &v), want);
    }

    #[test]
    fn a_value_outside_a_declared_range_is_refused_by_the_plant_too() {
        let (vars, table, start) = setup();
        for (name, _, (min, max)) in Params::default().reals() {
            let vr = table.vr_of(name).unwrap();
            let var = table.get(vr).unwrap();
            for bad in [
                min - (min.abs() * 1e-9).max(1e-12),
                max + (max.abs() * 1e-9).max(1e-12),
            ] {
                assert!(table.check_value(var, bad).is_err(), "{name} = {bad}");
                let mut v = start.clone();
                v.set_real(vr as usize, bad);
                let e = RotorPlantFmu::instantiate(&vars, &v, Time::ZERO).unwrap_err();
                assert!(e.contains(name), "{name}: {e}");
            }
        }
    }

    #[test]
    fn an_oversized_step_is_refused_and_the_instance_goes_on() {
        let (vars, _, mut v) = setup();
        let mut plant = RotorPlantFmu::instantiate(&vars, &v, Time::ZERO).unwrap();
        let huge = Step {
            start: Time::ZERO,
            end: Time::from_seconds(1e4).unwrap(),
        };
        let Err(StepError::Refused(msg)) = plant.do_step(&vars, &mut v, huge) else {
            panic!("not refused")
        };
        assert!(msg.contains(&MAX_SUBSTEPS_PER_STEP.to_string()), "{msg}");
        let ms = Step {
            start: Time::ZERO,
            end: Time::from_seconds(DEFAULT_MAX_STEP).unwrap(),
        };
        plant.do_step(&vars, &mut v, ms).unwrap();
        assert_eq!(plant.validate_restored(&vars, &v, ms.end), Ok(()));
    }

    #[test]
    fn model_description_is_current() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        fmi2_export::check_committed_model_description::<RotorPlantFmu>(&root).unwrap();
    }
}
