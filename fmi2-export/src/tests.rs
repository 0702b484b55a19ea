//! Unit tests of the layer with a tiny model: the state machine, time keeping, value rules,
//! and the serialized state's round trip and rejection.

use serde::{Deserialize, Serialize};

use crate::instance::{FsmState, Instance};
use crate::logging::{Logger, Status};
use crate::model::{DefaultExperiment, Fmi2Model, ModelInfo, Point, StepError, Values};
use crate::state;
use crate::time::{Step, Time};
use crate::variables::{Access, Dependencies, EnumType, ParamBounds, TableBuilder, Vr};

/// x' = k u, integrated exactly; refuses to step when u > 100 (a discard) and when u < -100
/// (an error).
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Integrator {
    x: f64,
    k: f64,
    steps: u32,
}

struct V {
    u: Vr,
    x: Vr,
    k: Vr,
}

static CHOICE: EnumType = EnumType {
    name: "Choice",
    description: "",
    items: &[("a", ""), ("b", "")],
};

impl Fmi2Model for Integrator {
    type Vars = V;
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Integrator",
            model_identifier: "integrator",
            description: "test",
            version: "0",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
            },
        }
    }
    fn declare(t: &mut TableBuilder) -> V {
        let u = t.real_input("u", "N.m", 0.0, "");
        let x = t.real_output("x", "rad", Dependencies::None, "");
        let k = t.real_parameter("k", "1/s", 1.0, ParamBounds::Range(1e-3, 1e3), "");
        t.enum_parameter("choice", &CHOICE, "");
        V { u, x, k }
    }
    fn instantiate(v: &V, values: &Values, _start: Time) -> Result<Self, String> {
        Ok(Integrator {
            x: 0.0,
            k: values.real(v.k),
            steps: 0,
        })
    }
    fn calculate_outputs(&mut self, v: &V, values: &mut Values, _p: Point) -> Result<(), String> {
        values.set_real(v.x, self.x);
        Ok(())
    }
    fn do_step(&mut self, v: &V, values: &mut Values, step: Step) -> Result<(), StepError> {
        let u = values.real(v.u);
        if u > 100.0 {
            return Err(StepError::Discard("u too large".into()));
        }
        if u < -100.0 {
            return Err(StepError::Error("u too small".into()));
        }
        self.x += self.k * u * step.h();
        self.steps += 1;
        Ok(())
    }
}

fn instance() -> Instance<Integrator> {
    Instance::new(Logger::new(None, std::ptr::null_mut(), "test", false))
}

fn initialized() -> Instance<Integrator> {
    let mut i = instance();
    i.setup_experiment(0.0, Some(1.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn get(i: &mut Instance<Integrator>, vr: u32) -> f64 {
    let mut out = f64::NAN;
    i.get("get", Access::Real, &[vr], |_, x| out = x).unwrap();
    out
}

#[test]
fn calling_sequence_is_enforced_with_the_function_named() {
    let mut i = instance();
    let e = i.do_step(0.0, 0.1).unwrap_err();
    assert!(
        e.message.contains("fmi2DoStep: illegal call sequence"),
        "{}",
        e.message
    );
    assert!(
        i.get("fmi2GetReal", Access::Real, &[1], |_, _| {}).is_err(),
        "no get before init"
    );
    assert!(i.exit_initialization_mode().is_err());
    i.enter_initialization_mode().unwrap();
    let e = i.setup_experiment(0.0, None).unwrap_err();
    assert!(e.message.contains("fmi2SetupExperiment"));
    i.exit_initialization_mode().unwrap();
    assert_eq!(i.state.fsm, FsmState::StepComplete);
    // A fixed parameter cannot be set after initialization; the refusal changes nothing.
    let e = i
        .set("fmi2SetReal", Access::Real, &[2], &[5.0])
        .unwrap_err();
    assert!(
        e.message.contains("k is a fixed parameter"),
        "{}",
        e.message
    );
    assert_eq!(i.state.fsm, FsmState::StepComplete);
    i.terminate().unwrap();
    assert!(i.do_step(0.0, 0.1).is_err());
    i.reset().unwrap();
    assert_eq!(i.state.fsm, FsmState::Instantiated);
}

#[test]
fn sets_are_checked_and_all_or_nothing() {
    let mut i = instance();
    let e = i
        .set("fmi2SetReal", Access::Real, &[0, 2], &[1.0, -1.0])
        .unwrap_err();
    assert!(
        e.message.contains("k = -1: must be >= 0.001"),
        "{}",
        e.message
    );
    assert_eq!(i.state.values.real(0), 0.0, "u was not written either");
    assert!(i
        .set("fmi2SetReal", Access::Real, &[0], &[f64::NAN])
        .is_err());
    assert!(
        i.set("fmi2SetReal", Access::Real, &[1], &[1.0]).is_err(),
        "output"
    );
    assert!(
        i.set("fmi2SetReal", Access::Real, &[3], &[1.0]).is_err(),
        "enum via Real"
    );
    assert!(
        i.set("fmi2SetInteger", Access::Integer, &[3], &[3.0])
            .is_err(),
        "no item 3"
    );
    assert!(i
        .set("fmi2SetInteger", Access::Integer, &[3], &[2.0])
        .is_ok());
    let e = i
        .set("fmi2SetReal", Access::Real, &[7], &[1.0])
        .unwrap_err();
    assert!(
        e.message.contains("unknown value reference 7"),
        "{}",
        e.message
    );
}

#[test]
fn steps_keep_drift_free_time_and_check_communication_points() {
    let mut i = initialized();
    i.set("s", Access::Real, &[0], &[1.0]).unwrap();
    let mut t = 0.0;
    for _ in 0..10 {
        i.do_step(t, 0.1).unwrap();
        t += 0.1; // drifts in floating point: 0.9999999999999999 after ten steps
    }
    assert_eq!(i.state.time, Time(1_000_000_000));
    assert!((get(&mut i, 1) - 1.0).abs() < 1e-15);
    let e = i.do_step(1.0, 0.1).unwrap_err();
    assert!(e.message.contains("past the stop time"), "{}", e.message);
    let mut j = initialized();
    assert!(j
        .do_step(0.5, 0.1)
        .unwrap_err()
        .message
        .contains("does not continue"));
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert!(j.do_step(0.0, h).is_err(), "h = {h}");
    }
    assert!(j.do_step(f64::NAN, 0.1).is_err());
    assert_eq!(j.state.time, Time::ZERO, "refused steps change nothing");
    assert_eq!(j.state.fsm, FsmState::StepComplete);
}

#[test]
fn discard_and_error_follow_the_standard() {
    let mut i = initialized();
    i.set("s", Access::Real, &[0], &[1.0]).unwrap();
    i.do_step(0.0, 0.1).unwrap();
    i.set("s", Access::Real, &[0], &[1000.0]).unwrap();
    assert_eq!(i.do_step(0.1, 0.1).unwrap(), Status::Discard);
    assert_eq!(i.state.fsm, FsmState::StepFailed);
    assert_eq!(i.state.last_successful_time, Time(100_000_000));
    assert!(i.do_step(0.1, 0.1).is_err(), "no step after a discard");
    let mut j = initialized();
    j.set("s", Access::Real, &[0], &[-1000.0]).unwrap();
    assert!(j.do_step(0.0, 0.1).is_err());
    assert_eq!(j.state.fsm, FsmState::Error);
    assert!(
        j.set("s", Access::Real, &[0], &[0.0]).is_err(),
        "unusable after Error"
    );
    j.reset().unwrap();
    assert_eq!(j.state.fsm, FsmState::Instantiated);
}

#[test]
fn serialized_state_round_trips_and_foreign_bytes_are_refused() {
    let mut i = initialized();
    i.set("s", Access::Real, &[0], &[2.0]).unwrap();
    i.do_step(0.0, 0.1).unwrap();
    let bytes = state::serialize(i.snapshot(), &i.guid).unwrap();
    i.do_step(0.1, 0.1).unwrap();
    let after_two = get(&mut i, 1);
    let restored: crate::instance::InstanceState<Integrator> =
        state::deserialize(&bytes, &i.guid).unwrap();
    i.restore(&restored).unwrap();
    assert_eq!(i.state.time, Time(100_000_000));
    i.do_step(0.1, 0.1).unwrap();
    assert_eq!(
        get(&mut i, 1).to_bits(),
        after_two.to_bits(),
        "bit-exact replay"
    );

    let refuse = |b: &[u8], why: &str| {
        let e = state::deserialize::<Integrator>(b, &i.guid).unwrap_err();
        assert!(e.contains(why), "expected {why:?} in {e:?}");
    };
    let mut wrong_magic = bytes.clone();
    wrong_magic[0] ^= 1;
    refuse(&wrong_magic, "magic");
    let mut wrong_version = bytes.clone();
    wrong_version[8] = 9;
    refuse(&wrong_version, "version");
    refuse(&bytes[..bytes.len() - 3], "size");
    let mut longer = bytes.clone();
    longer.push(0);
    refuse(&longer, "size");
    let mut flipped = bytes.clone();
    let n = flipped.len();
    flipped[n - 12] ^= 0x40;
    refuse(&flipped, "checksum");
    let e = state::deserialize::<Integrator>(&bytes, "{another-guid}").unwrap_err();
    assert!(e.contains("another FMU"), "{e}");
}

/// A model whose parameters constrain each other: `b > a`.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Ordered;

impl Fmi2Model for Ordered {
    type Vars = (Vr, Vr);
    fn info() -> ModelInfo {
        Integrator::info()
    }
    fn declare(t: &mut TableBuilder) -> (Vr, Vr) {
        (
            t.real_parameter("a", "s", 1.0, ParamBounds::Any, ""),
            t.real_parameter("b", "s", 2.0, ParamBounds::Any, ""),
        )
    }
    fn check_parameters(v: &(Vr, Vr), values: &Values) -> Result<(), String> {
        if values.real(v.1) > values.real(v.0) {
            Ok(())
        } else {
            Err("b must be > a".into())
        }
    }
    fn instantiate(_: &(Vr, Vr), _: &Values, _: Time) -> Result<Self, String> {
        Ok(Ordered)
    }
    fn calculate_outputs(&mut self, _: &(Vr, Vr), _: &mut Values, _: Point) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _: &(Vr, Vr), _: &mut Values, _: Step) -> Result<(), StepError> {
        Ok(())
    }
}

#[test]
fn related_parameters_are_judged_together_before_anything_is_written() {
    let mut i: Instance<Ordered> =
        Instance::new(Logger::new(None, std::ptr::null_mut(), "o", false));
    let e = i
        .set("fmi2SetReal", Access::Real, &[0], &[5.0])
        .unwrap_err();
    assert!(
        e.message.contains("b must be > a") && e.message.contains("a = 5"),
        "{}",
        e.message
    );
    assert_eq!(i.state.values.real(0), 1.0, "nothing written");
    // Both in one call: judged as they will stand, whatever their order.
    i.set("fmi2SetReal", Access::Real, &[0, 1], &[5.0, 6.0])
        .unwrap();
    assert_eq!((i.state.values.real(0), i.state.values.real(1)), (5.0, 6.0));
}
