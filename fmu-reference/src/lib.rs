//! `AttitudeReference`: the desired attitude and its first three time derivatives, analytic,
//! as an FMI 2.0 co-simulation FMU. The trajectory lives in [`trajectory`]; this file is only
//! the variable table and the glue to the FMI layer.

pub mod trajectory;

use fmi2_export::{
    DefaultExperiment, Dependencies, EnumType, Fmi2Model, ModelInfo, ParamBounds, Point, Step,
    StepError, TableBuilder, Time, Values, Vr,
};
use serde::{Deserialize, Serialize};

use trajectory::{range, AxisProfile, Trajectory};

pub static PROFILE: EnumType = EnumType {
    name: "Profile",
    description: "Which reference trajectory is produced",
    items: &[
        ("paper", "Section 5 of the paper: theta 30 deg sin(2 pi t/10); psi 0, 5 deg from 16 s, 10 deg sin(2 pi t/8) from 32 s"),
        ("custom", "Per axis: offset + step_height for t >= step_time + amplitude sin(2 pi frequency t + phase)"),
    ],
};

const ANGLES: [&str; 3] = ["phi", "theta", "psi"];

/// Handles of the variables.
pub struct Vars {
    /// `[angle][derivative order]`
    outputs: [[Vr; 4]; 3],
    profile: Vr,
    /// `[angle]`: offset, step_time, step_height, amplitude, frequency, phase
    custom: [[Vr; 6]; 3],
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct AttitudeReference {
    trajectory: Trajectory,
}

/// The trajectory the parameters describe.
fn trajectory(vars: &Vars, v: &Values) -> Trajectory {
    match v.integer(vars.profile) {
        1 => Trajectory::Paper,
        _ => {
            let axis = |a: usize| {
                let c = &vars.custom[a];
                AxisProfile {
                    offset: v.real(c[0]),
                    step_time: v.real(c[1]),
                    step_height: v.real(c[2]),
                    amplitude: v.real(c[3]),
                    frequency: v.real(c[4]),
                    phase: v.real(c[5]),
                }
            };
            Trajectory::Custom([axis(0), axis(1), axis(2)])
        }
    }
}

impl Fmi2Model for AttitudeReference {
    type Vars = Vars;

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "AttitudeReference",
            model_identifier: "attitude_reference",
            description: "Desired quadrotor attitude (ZYX Euler angles) and its first three \
                          time derivatives, analytic",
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
        let units = ["rad", "rad/s", "rad/s2", "rad/s3"];
        let what = [
            "desired",
            "first derivative of the desired",
            "second derivative of the desired",
            "third derivative of the desired",
        ];
        let mut outputs = [[0; 4]; 3];
        for (k, (unit, w)) in units.iter().zip(what).enumerate() {
            for (a, angle) in ANGLES.iter().enumerate() {
                let name = if k == 0 {
                    format!("{angle}_ref")
                } else {
                    format!("{angle}_ref_d{k}")
                };
                outputs[a][k] =
                    t.real_output(&name, unit, Dependencies::None, &format!("{w} {angle}"));
            }
        }
        let profile = t.enum_parameter("profile", &PROFILE, "Reference trajectory");
        let mut custom = [[0; 6]; 3];
        for (a, angle) in ANGLES.iter().enumerate() {
            let fields = [
                (
                    "offset",
                    "rad",
                    range::ANGLE,
                    "custom profile: constant offset",
                ),
                (
                    "step_time",
                    "s",
                    range::TIME,
                    "custom profile: time of the step",
                ),
                (
                    "step_height",
                    "rad",
                    range::ANGLE,
                    "custom profile: height of the step",
                ),
                (
                    "amplitude",
                    "rad",
                    range::AMPLITUDE,
                    "custom profile: sine amplitude",
                ),
                (
                    "frequency",
                    "Hz",
                    range::FREQUENCY,
                    "custom profile: sine frequency",
                ),
                ("phase", "rad", range::PHASE, "custom profile: sine phase"),
            ];
            for (i, (f, unit, (min, max), desc)) in fields.into_iter().enumerate() {
                custom[a][i] = t.real_parameter(
                    &format!("{angle}.{f}"),
                    unit,
                    0.0,
                    ParamBounds::Range(min, max),
                    &format!("{desc} of {angle}"),
                );
            }
        }
        Vars {
            outputs,
            profile,
            custom,
        }
    }

    fn instantiate(vars: &Vars, v: &Values, _start: Time) -> Result<Self, String> {
        Ok(AttitudeReference {
            trajectory: trajectory(vars, v),
        })
    }

    fn calculate_outputs(
        &mut self,
        vars: &Vars,
        v: &mut Values,
        point: Point,
    ) -> Result<(), String> {
        let jets = self.trajectory.at(point.time.seconds());
        for (a, jet) in jets.iter().enumerate() {
            for (k, x) in jet.iter().enumerate() {
                v.set_real(vars.outputs[a][k], *x);
            }
        }
        Ok(())
    }

    fn do_step(&mut self, _vars: &Vars, _v: &mut Values, _step: Step) -> Result<(), StepError> {
        // Analytic in time: nothing to integrate; the outputs are evaluated at the new time.
        Ok(())
    }

    /// The only state is the trajectory, fixed by the parameters: a restored one must be theirs
    /// (bytes carrying another, e.g. frequency = 1e308, would give NaN outputs).
    fn validate_restored(&self, vars: &Vars, v: &Values, _now: Time) -> Result<(), String> {
        if self.trajectory == trajectory(vars, v) {
            Ok(())
        } else {
            Err("the restored trajectory is not the one the profile parameters describe".into())
        }
    }
}

fmi2_export::export_fmu!(AttitudeReference);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_restored_trajectory_must_be_the_parameters_one() {
        let mut b = TableBuilder::new();
        let vars = AttitudeReference::declare(&mut b);
        let table = b.finish();
        let mut v = Values::new(table.start_values());
        v.set_real(vars.profile, 2.0);
        v.set_real(vars.custom[1][4], 0.5);
        let good = AttitudeReference::instantiate(&vars, &v, Time::ZERO).unwrap();
        assert_eq!(good.validate_restored(&vars, &v, Time::ZERO), Ok(()));
        let mut bad = good.clone();
        let Trajectory::Custom(axes) = &mut bad.trajectory else {
            panic!()
        };
        axes[1].frequency = 1e308;
        let e = bad.validate_restored(&vars, &v, Time::ZERO).unwrap_err();
        assert!(e.contains("profile parameters"), "{e}");
        // And the table refuses the value a set would write.
        let var = &table.variables[vars.custom[1][4]];
        let e = table.check_value(var, 1e308).unwrap_err();
        assert_eq!(
            e,
            "theta.frequency = 1e308: must be <= 100 (range 0 to 100 Hz)"
        );
    }

    #[test]
    fn model_description_is_current() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        fmi2_export::check_committed_model_description::<AttitudeReference>(&root).unwrap();
    }
}
