//! The 3-channel controller: validation, input rejection, the evaluate / commit / advance
//! contract, and a closed loop on a decoupled test plant with the paper's references.

use crate::controller::{
    AttitudeController, Axis, ControlMode, ControllerOutputs, ControllerParams, Sample,
    TorqueSource,
};
use crate::error::ControlError;
use crate::laws::AxisReference;
use crate::observer::Discretization;
use crate::virtual_sensor::CommandSample;
use std::format;
use std::println;
use std::string::String;
use std::vec;
use std::vec::Vec;

const AXES: [&str; 3] = ["roll", "pitch", "yaw"];
const DEG: f64 = core::f64::consts::PI / 180.0;

/// The paper's references: phi_d = 0, theta_d = 30 deg sin(2 pi t / 10),
/// psi_d = 10 deg sin(2 pi t / 8) (the t >= 32 s piece, used throughout here).
fn reference(t: f64) -> [AxisReference; 3] {
    let sine = |amplitude: f64, period: f64| {
        let w = 2.0 * core::f64::consts::PI / period;
        let (s, c) = (w * t).sin_cos();
        AxisReference {
            angle: amplitude * s,
            d1: amplitude * w * c,
            d2: -amplitude * w * w * s,
            d3: -amplitude * w * w * w * c,
        }
    };
    [
        AxisReference::default(),
        sine(30.0 * DEG, 10.0),
        sine(10.0 * DEG, 8.0),
    ]
}

/// Decoupled channels, Eq. (12) with f1 = 0.01 sin t, f2 = d_tau, f3 = u(t - t_d) - u(t):
/// x1' = x2 + f1, J x2' = x3 + d_tau, T_a x3' = -x3 + u(t - t_d), integrated exactly over
/// each step (t_d a whole number of steps, so the delayed command is constant on each).
struct TestPlant {
    j: [f64; 3],
    t_a: f64,
    delay_steps: usize,
    d_tau: [f64; 3],
    x: [[f64; 3]; 3],
    commands: Vec<[f64; 3]>,
}

impl TestPlant {
    fn new(params: &ControllerParams, h: f64) -> Self {
        let delay_steps = (params.actuator_delay / h).round() as usize;
        assert!((delay_steps as f64 * h - params.actuator_delay).abs() < 1e-12);
        Self {
            j: params.inertia,
            t_a: params.actuator_time_constant,
            delay_steps,
            d_tau: [0.05, -0.05, 0.05],
            x: [[0.0; 3]; 3],
            commands: Vec::new(),
        }
    }

    fn sample(&self, t: f64) -> Sample {
        Sample {
            attitude: self.x.map(|x| x[0]),
            body_rates: self.x.map(|x| x[1]),
            torque: self.x.map(|x| x[2]),
            reference: reference(t),
        }
    }

    /// Holds `u` over [t, t + h).
    fn step(&mut self, u: [f64; 3], t: f64, h: f64) {
        self.commands.push(u);
        let k = self.commands.len() - 1;
        let delayed = if k >= self.delay_steps {
            self.commands[k - self.delay_steps]
        } else {
            [0.0; 3]
        };
        let tc = self.t_a;
        let decay = -(-h / tc).exp_m1(); // 1 - e^(-h/T)
        for a in 0..3 {
            let [x1, x2, x3] = self.x[a];
            let (w, j, d) = (delayed[a], self.j[a], self.d_tau[a]);
            let x3_new = x3 + (w - x3) * decay;
            let x2_new = x2 + ((w + d) * h + (x3 - w) * tc * decay) / j;
            let x1_new = x1
                + x2 * h
                + ((w + d) * h * h / 2.0 + (x3 - w) * tc * (h - tc * decay)) / j
                + 0.01 * (t.cos() - (t + h).cos());
            self.x[a] = [x1_new, x2_new, x3_new];
        }
    }
}

struct Run {
    rms_deg: [f64; 3],
    last: ControllerOutputs,
    worst_torque_mismatch: f64,
}

fn closed_loop(params: ControllerParams, h: f64, t_end: f64, rms_from: f64) -> Run {
    let mut controller = AttitudeController::new(params).unwrap();
    let mut buffer = vec![CommandSample::ZERO; params.delay_buffer_len()];
    let mut plant = TestPlant::new(&params, h);
    let (mut sum, mut count) = ([0.0f64; 3], 0);
    let mut worst_torque_mismatch = 0.0f64;
    let mut last = ControllerOutputs::default();
    for k in 0..=(t_end / h).round() as usize {
        let t = k as f64 * h;
        let sample = plant.sample(t);
        last = controller.update(&sample, t, h, &mut buffer).unwrap();
        if t >= rms_from {
            for a in 0..3 {
                sum[a] += last.axes[a].e1 * last.axes[a].e1;
            }
            count += 1;
        }
        for a in 0..3 {
            worst_torque_mismatch =
                worst_torque_mismatch.max((last.torque[a] - sample.torque[a]).abs());
        }
        plant.step(last.u, t, h);
    }
    Run {
        rms_deg: sum.map(|s| (s / count as f64).sqrt() / DEG),
        last,
        worst_torque_mismatch,
    }
}

#[test]
fn closed_loop_tracks_with_each_scheme() {
    let h = 1e-3;
    let implicit = closed_loop(ControllerParams::default(), h, 20.0, 10.0);
    let euler = closed_loop(
        ControllerParams {
            discretization: Discretization::Euler,
            ..Default::default()
        },
        h,
        20.0,
        10.0,
    );
    let taylor = closed_loop(
        ControllerParams {
            discretization: Discretization::Taylor,
            ..Default::default()
        },
        h,
        20.0,
        10.0,
    );
    println!(
        "RMS deg at 1 ms: implicit {:?} taylor {:?} euler {:?}",
        implicit.rms_deg, taylor.rms_deg, euler.rms_deg
    );
    for a in 0..3 {
        // Decoupled channels: far below the paper's Table 2 (0.0010 .. 0.0024 deg).
        assert!(
            implicit.rms_deg[a] < 1e-4,
            "implicit {:?}",
            implicit.rms_deg
        );
        assert!(euler.rms_deg[a] < 0.05 && taylor.rms_deg[a] < 0.05);
        assert!(implicit.rms_deg[a] * 10.0 < euler.rms_deg[a].max(1e-6));
        // HOSMDO2 finds d_tau, HOSMDO1 finds f1 = 0.01 sin t.
        let out = implicit.last.axes[a];
        assert!(
            (out.f2_hat - [0.05, -0.05, 0.05][a]).abs() < 1e-4,
            "{out:?}"
        );
        assert!((out.f1_hat - 0.01 * 20f64.sin()).abs() < 1e-6, "{out:?}");
    }
}

#[test]
fn virtual_sensor_reproduces_the_actuator_and_reduced_mode_skips_hosmdo3() {
    let h = 1e-3;
    let base = ControllerParams {
        delay_capacity: 41,
        ..Default::default()
    };
    let virtual_sensor = closed_loop(
        ControllerParams {
            torque_source: TorqueSource::VirtualSensor,
            ..base
        },
        h,
        10.0,
        5.0,
    );
    // Same actuator model, integrated exactly by both: only rounding differs.
    assert!(
        virtual_sensor.worst_torque_mismatch < 1e-12,
        "{}",
        virtual_sensor.worst_torque_mismatch
    );
    assert!(
        virtual_sensor.rms_deg.iter().all(|&e| e < 1e-4),
        "{:?}",
        virtual_sensor.rms_deg
    );

    let reduced = closed_loop(
        ControllerParams {
            mode: ControlMode::Reduced,
            ..base
        },
        h,
        10.0,
        5.0,
    );
    println!(
        "RMS deg: virtual sensor {:?}, reduced {:?}",
        virtual_sensor.rms_deg, reduced.rms_deg
    );
    assert!(reduced.last.axes.iter().all(|a| a.f3_hat == 0.0));
    // Ignoring the actuator costs accuracy (the paper's Section 5.2), but stays stable at T_a = 0.1 s.
    assert!(
        reduced.rms_deg[1] > 10.0 * virtual_sensor.rms_deg[1] && reduced.rms_deg[1] < 2.0,
        "{:?}",
        reduced.rms_deg
    );
}

#[test]
fn saturation_clamps_the_command_and_feeds_it_back() {
    let params = ControllerParams {
        command_limit: 0.02,
        torque_source: TorqueSource::VirtualSensor,
        delay_capacity: 41,
        ..Default::default()
    };
    let mut controller = AttitudeController::new(params).unwrap();
    let mut buffer = vec![CommandSample::ZERO; 41];
    let mut plant = TestPlant::new(&params, 1e-3);
    let mut clamped = 0;
    for k in 0..500 {
        let t = k as f64 * 1e-3;
        let out = controller
            .update(&plant.sample(t), t, 1e-3, &mut buffer)
            .unwrap();
        for axis in Axis::ALL {
            let u = out.u[axis.index()];
            assert!(u.abs() <= 0.02);
            assert_eq!(controller.axis_state(axis).command, u);
            clamped += usize::from(u.abs() == 0.02);
        }
        // The delay line holds the saturated command.
        assert!(buffer.iter().any(|c| c.time == t && c.command == out.u));
        plant.step(out.u, t, 1e-3);
    }
    assert!(clamped > 100, "saturation never active ({clamped})");
}

fn output_bits(out: &ControllerOutputs) -> Vec<u64> {
    let mut bits: Vec<u64> = out
        .u
        .iter()
        .chain(out.torque.iter())
        .map(|v| v.to_bits())
        .collect();
    for a in &out.axes {
        bits.extend(a.to_array().map(f64::to_bits));
    }
    bits
}

fn all_variants() -> Vec<ControllerParams> {
    let mut out = Vec::new();
    for discretization in [
        Discretization::Implicit,
        Discretization::Taylor,
        Discretization::Euler,
    ] {
        for mode in [ControlMode::Proposed, ControlMode::Reduced] {
            for torque_source in [TorqueSource::Measured, TorqueSource::VirtualSensor] {
                out.push(ControllerParams {
                    discretization,
                    mode,
                    torque_source,
                    delay_capacity: 41,
                    command_limit: 0.5,
                    ..Default::default()
                });
            }
        }
    }
    out
}

#[test]
fn evaluate_is_pure_and_update_is_evaluate_commit_advance() {
    let h = 1e-3;
    for params in all_variants() {
        let mut by_update = AttitudeController::new(params).unwrap();
        let mut by_parts = by_update;
        let mut buffer_update = vec![CommandSample::ZERO; params.delay_buffer_len()];
        let mut buffer_parts = buffer_update.clone();
        let mut plant = TestPlant::new(&params, h);
        for k in 0..1500 {
            let t = k as f64 * h;
            let sample = plant.sample(t);
            // Pure: twice the same bits, and neither the controller nor the buffer moves.
            let frozen = by_parts;
            let frozen_buffer = buffer_parts.clone();
            let first = by_parts.evaluate(&sample, t, &buffer_parts).unwrap();
            let second = by_parts.evaluate(&sample, t, &buffer_parts).unwrap();
            assert_eq!(output_bits(first.outputs()), output_bits(second.outputs()));
            assert_eq!(first, second);
            assert_eq!(by_parts, frozen);
            assert_eq!(buffer_parts, frozen_buffer);
            // A different input in between (a master re-setting inputs) changes nothing either.
            let mut other = sample;
            other.attitude[1] += 0.01;
            let _ = by_parts.evaluate(&other, t, &buffer_parts).unwrap();
            assert_eq!(by_parts, frozen);

            by_parts.commit(&first, &mut buffer_parts).unwrap();
            by_parts.advance(h).unwrap();
            let out = by_update.update(&sample, t, h, &mut buffer_update).unwrap();
            assert_eq!(
                output_bits(&out),
                output_bits(first.outputs()),
                "{params:?} at {t}"
            );
            assert_eq!(by_update, by_parts);
            assert_eq!(buffer_update, buffer_parts);
            assert_eq!(output_bits(by_parts.outputs()), output_bits(&out));
            plant.step(out.u, t, h);
        }
    }
}

#[test]
fn commit_and_advance_follow_the_timing_contract() {
    let h = 1e-3;
    let params = ControllerParams {
        discretization: Discretization::Euler,
        ..Default::default()
    };
    let mut controller = AttitudeController::new(params).unwrap();
    let plant = TestPlant::new(&params, h);
    let mut sample = plant.sample(0.0);
    // Before the first commit, re-evaluating at the start time just restarts z0 = eps x.
    sample.attitude = [0.5, 0.6, 0.7];
    let _ = controller.evaluate(&sample, 0.0, &[]).unwrap();
    sample.attitude = [0.1, 0.2, 0.3];
    sample.body_rates = [0.4, -0.2, 0.1];
    let ev = controller.evaluate(&sample, 0.0, &[]).unwrap();
    assert_eq!(controller.samples_committed(), 0);
    assert_eq!(controller.last_sample_time(), None);
    controller.commit(&ev, &mut []).unwrap();
    assert_eq!(controller.axis_state(Axis::Yaw).hosmdo1.z0(), 0.3);
    assert_eq!(
        controller.axis_state(Axis::Pitch).hosmdo2.z0(),
        0.0859 * -0.2
    );
    assert_eq!(controller.axis_state(Axis::Yaw).hosmdo1.states(), &[0.0; 3]);
    // A commit is used once: committing it again (or an older one) is refused.
    assert_eq!(
        controller.commit(&ev, &mut []),
        Err(ControlError::StaleEvaluation)
    );
    // Explicit observers advance once per committed sample, never sub-stepped.
    let committed = controller;
    controller.advance(h).unwrap();
    let advanced = controller;
    controller.advance(h).unwrap();
    assert_eq!(controller, advanced);
    // sigma moved by h (g + z1 - ...) = h x2 with the held rate.
    let sigma = advanced.axis_state(Axis::Roll).hosmdo1.sigma();
    assert_eq!(sigma, h * sample.body_rates[0]);
    assert_ne!(advanced, committed);
    assert_eq!(controller.advance(0.0), Err(ControlError::InvalidStepSize));
    // Time must move forward between committed samples.
    assert_eq!(
        controller.evaluate(&sample, 0.0, &[]),
        Err(ControlError::SampleTimeNotIncreasing)
    );
    assert_eq!(
        controller.evaluate(&sample, -1.0, &[]),
        Err(ControlError::SampleTimeNotIncreasing)
    );
    assert!(controller.evaluate(&sample, h, &[]).is_ok());
    // Implicit: advance does nothing.
    let mut implicit = AttitudeController::new(ControllerParams::default()).unwrap();
    implicit.update(&sample, 0.0, h, &mut []).unwrap();
    let before = implicit;
    implicit.advance(h).unwrap();
    assert_eq!(implicit, before);
}

#[test]
fn validation_rejects_each_bad_value_by_name() {
    type Edit = fn(&mut ControllerParams, usize, f64);
    let per_axis: [(&str, Edit, &[f64]); 13] = [
        (
            "k1",
            |p, a, v| p.axes[a].feedback.k1 = v,
            &[0.0, -1.0, f64::NAN, 1e300, 1e-300],
        ),
        (
            "k2",
            |p, a, v| p.axes[a].feedback.k2 = v,
            &[0.0, f64::INFINITY],
        ),
        (
            "k3",
            |p, a, v| p.axes[a].feedback.k3 = v,
            &[-10.0, -11.0, f64::NAN, 1e10],
        ),
        (
            "hosmdo1.beta0",
            |p, a, v| p.axes[a].hosmdo1.beta0 = v,
            &[0.0, -10.0],
        ),
        (
            "hosmdo1.beta1",
            |p, a, v| p.axes[a].hosmdo1.betas[0] = v,
            &[0.0, -100.0],
        ),
        (
            "hosmdo1.beta2",
            |p, a, v| p.axes[a].hosmdo1.betas[1] = v,
            &[-100.0],
        ),
        (
            "hosmdo1.beta3",
            |p, a, v| p.axes[a].hosmdo1.betas[2] = v,
            &[-30.0, f64::NAN, 1e10, 1e-300],
        ),
        (
            "hosmdo2.beta0",
            |p, a, v| p.axes[a].hosmdo2.beta0 = v,
            &[-1.0],
        ),
        (
            "hosmdo2.beta1",
            |p, a, v| p.axes[a].hosmdo2.betas[0] = v,
            &[0.0],
        ),
        (
            "hosmdo2.beta2",
            |p, a, v| p.axes[a].hosmdo2.betas[1] = v,
            &[-0.1],
        ),
        (
            "hosmdo3.beta0",
            |p, a, v| p.axes[a].hosmdo3.beta0 = v,
            &[0.0],
        ),
        (
            "hosmdo3.beta1",
            |p, a, v| p.axes[a].hosmdo3.betas[0] = v,
            &[-0.1],
        ),
        (
            "hosmdo3.beta2",
            |p, a, v| p.axes[a].hosmdo3.betas[1] = v,
            &[-0.01],
        ),
    ];
    let check = |params: ControllerParams, expected: &str| match AttitudeController::new(params) {
        Err(
            ControlError::InvalidParameter { name, .. } | ControlError::OutOfRange { name, .. },
        ) => {
            assert_eq!(name, expected)
        }
        other => panic!("{expected}: got {other:?}"),
    };
    for (suffix, edit, values) in per_axis {
        for (a, axis) in AXES.iter().enumerate() {
            for &value in values {
                let mut params = ControllerParams::default();
                edit(&mut params, a, value);
                check(params, &format!("{axis}.{suffix}"));
            }
        }
    }
    let globals: [(&str, Edit, &[f64]); 8] = [
        (
            "J_x",
            |p, _, v| p.inertia[0] = v,
            &[0.0, -0.1, f64::NAN, 1e-300, 1e10],
        ),
        ("J_y", |p, _, v| p.inertia[1] = v, &[0.0]),
        ("J_z", |p, _, v| p.inertia[2] = v, &[f64::INFINITY]),
        (
            "T_a",
            |p, _, v| p.actuator_time_constant = v,
            &[0.0, -0.1, f64::NAN],
        ),
        (
            "t_d",
            |p, _, v| p.actuator_delay = v,
            &[-0.01, f64::INFINITY, 1e10],
        ),
        ("u_max", |p, _, v| p.command_limit = v, &[-1.0, f64::NAN]),
        (
            "tau_x_0",
            |p, _, v| p.initial_torque[0] = v,
            &[f64::NAN, 1e300],
        ),
        (
            "tau_z_0",
            |p, _, v| p.initial_torque[2] = v,
            &[f64::NEG_INFINITY],
        ),
    ];
    for (name, edit, values) in globals {
        for &value in values {
            let mut params = ControllerParams::default();
            edit(&mut params, 0, value);
            check(params, name);
        }
    }
    for delay_capacity in [0, 1_000_001] {
        check(
            ControllerParams {
                delay_capacity,
                ..Default::default()
            },
            "delay_capacity",
        );
    }
    // The edges that are allowed.
    let mut edge = ControllerParams {
        actuator_delay: 0.0,
        command_limit: 0.0,
        ..Default::default()
    };
    edge.axes[1].feedback.k3 = -9.99;
    assert!(AttitudeController::new(edge).is_ok());
    let message = format!(
        "{}",
        AttitudeController::new(ControllerParams {
            actuator_time_constant: 0.0,
            ..Default::default()
        })
        .unwrap_err()
    );
    assert_eq!(
        message,
        "invalid parameter `T_a` = 0: must be in the range 0.0001 to 10"
    );
}

#[test]
fn non_finite_samples_are_rejected_by_name() {
    let h = 1e-3;
    let mut controller = AttitudeController::new(ControllerParams::default()).unwrap();
    let plant = TestPlant::new(controller.params(), h);
    controller
        .update(&plant.sample(0.0), 0.0, h, &mut [])
        .unwrap();
    let committed = controller;
    type Poison = fn(&mut Sample, usize, f64);
    let fields: [(&str, Poison); 7] = [
        ("", |s, a, v| s.attitude[a] = v),
        ("omega", |s, a, v| s.body_rates[a] = v),
        ("tau", |s, a, v| s.torque[a] = v),
        ("ref", |s, a, v| s.reference[a].angle = v),
        ("ref_d1", |s, a, v| s.reference[a].d1 = v),
        ("ref_d2", |s, a, v| s.reference[a].d2 = v),
        ("ref_d3", |s, a, v| s.reference[a].d3 = v),
    ];
    let angle = ["phi", "theta", "psi"];
    let xyz = ["x", "y", "z"];
    for (kind, poison) in fields {
        for a in 0..3 {
            let expected: String = match kind {
                "" => angle[a].into(),
                "omega" | "tau" => format!("{kind}_{}", xyz[a]),
                _ => format!("{}_{kind}", angle[a]),
            };
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut sample = plant.sample(h);
                poison(&mut sample, a, bad);
                match controller.evaluate(&sample, h, &[]) {
                    Err(ControlError::NonFiniteInput { name }) => assert_eq!(name, expected),
                    other => panic!("{expected}: {other:?}"),
                }
                assert!(controller.update(&sample, h, h, &mut []).is_err());
                assert_eq!(controller, committed);
            }
        }
    }
    assert_eq!(
        controller.evaluate(&plant.sample(h), f64::NAN, &[]),
        Err(ControlError::SampleTimeNotIncreasing)
    );
    assert_eq!(
        controller.update(&plant.sample(h), h, f64::NAN, &mut []),
        Err(ControlError::InvalidStepSize)
    );
    // With the virtual sensor the torque inputs are ignored, NaN included.
    let params = ControllerParams {
        torque_source: TorqueSource::VirtualSensor,
        delay_capacity: 41,
        ..Default::default()
    };
    let mut virtual_sensor = AttitudeController::new(params).unwrap();
    let mut sample = plant.sample(0.0);
    sample.torque = [f64::NAN; 3];
    let mut buffer = vec![CommandSample::ZERO; 41];
    let out = virtual_sensor.update(&sample, 0.0, h, &mut buffer).unwrap();
    assert!(out.u.iter().all(|u| u.is_finite()));
    // The wrong buffer length is refused by name.
    let err = virtual_sensor.evaluate(&sample, h, &[]).unwrap_err();
    assert_eq!(
        err,
        ControlError::DelayBufferMismatch {
            expected: 41,
            actual: 0
        }
    );
    assert_eq!(err.name(), Some("delay_capacity"));
}

#[test]
fn delay_line_overflow_is_an_error_that_changes_nothing() {
    let h = 1e-3;
    // 40 ms at 1 ms needs 41 entries.
    let params = ControllerParams {
        torque_source: TorqueSource::VirtualSensor,
        delay_capacity: 30,
        ..Default::default()
    };
    assert_eq!(params.required_delay_capacity(h), Some(41));
    let mut controller = AttitudeController::new(params).unwrap();
    let mut buffer = vec![CommandSample::ZERO; 30];
    let plant = TestPlant::new(&params, h);
    let mut failed_at = None;
    for k in 0..100 {
        let t = k as f64 * h;
        let before = (controller, buffer.clone());
        match controller.update(&plant.sample(t), t, h, &mut buffer) {
            Ok(_) => {}
            Err(e) => {
                assert_eq!(e, ControlError::DelayLineFull);
                assert_eq!((controller, buffer.clone()), before);
                failed_at = Some(k);
                break;
            }
        }
    }
    assert_eq!(failed_at, Some(30));
}

#[cfg(feature = "serde")]
#[test]
fn state_round_trips_bit_exactly() {
    let h = 1e-3;
    let params = ControllerParams {
        torque_source: TorqueSource::VirtualSensor,
        delay_capacity: 41,
        ..Default::default()
    };
    let mut controller = AttitudeController::new(params).unwrap();
    let mut buffer = vec![CommandSample::ZERO; 41];
    let mut plant = TestPlant::new(&params, h);
    for k in 0..200 {
        let t = k as f64 * h;
        let out = controller
            .update(&plant.sample(t), t, h, &mut buffer)
            .unwrap();
        plant.step(out.u, t, h);
    }
    let bytes = postcard::to_allocvec(&controller).unwrap();
    let restored: AttitudeController = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(restored, controller);
    let t = 200.0 * h;
    let a = controller.evaluate(&plant.sample(t), t, &buffer).unwrap();
    let b = restored.evaluate(&plant.sample(t), t, &buffer).unwrap();
    assert_eq!(output_bits(a.outputs()), output_bits(b.outputs()));
}

/// The adaptive rule of `presets/controller/adaptive.ssv`: HOSMDO1 on Levant's coefficients at
/// L1 = 2, HOSMDO2 on Table 1's shape adapted from 0.1 to 400, HOSMDO3 on Table 1's shape at
/// 0.1; k = (3.9, 12, 10).
fn adaptive_params() -> ControllerParams {
    use crate::adaptation::{Adaptation, AdaptationLaw};
    use crate::gain_rule::{DerivativeBounds, GainRule, LEVANT_ORDER_3};
    let given = crate::controller::AxisParams {
        feedback: crate::laws::FeedbackGains {
            k1: 3.9,
            k2: 12.0,
            k3: 10.0,
        },
        hosmdo1: LEVANT_ORDER_3,
        ..crate::controller::AxisParams::PAPER
    };
    let bounds = DerivativeBounds {
        hosmdo1: 2.0,
        hosmdo2: 0.1,
        hosmdo3: 0.1,
    };
    let maxima = DerivativeBounds {
        hosmdo2: 400.0,
        ..bounds
    };
    let adaptation = Adaptation::new(
        AdaptationLaw::default(),
        &[given; 3],
        &[bounds; 3],
        &[maxima; 3],
    );
    let axis = given
        .with_gain_rule(GainRule::Adaptive, &bounds, 0)
        .unwrap();
    ControllerParams {
        axes: [axis; 3],
        adaptation: Some(adaptation),
        ..Default::default()
    }
}

/// 30 s of the decoupled plant under the adaptive rule; from 15 s a 2 Hz torque of amplitude
/// `gust` N m joins d_tau on every axis. Returns the RMS of e1 (deg) over 10-15 s and 25-30 s,
/// the pitch HOSMDO2 bound at 15 s and at 30 s, and a fingerprint of every command.
fn adaptive_run(gust: f64) -> ([f64; 3], [f64; 3], f64, f64, u64) {
    let params = adaptive_params();
    let h = 1e-3;
    let mut controller = AttitudeController::new(params).unwrap();
    let mut plant = TestPlant::new(&params, h);
    let (mut calm, mut gusty) = ([0.0f64; 3], [0.0f64; 3]);
    let (mut l_calm, mut fingerprint) = (0.0, 0u64);
    let ad = params.adaptation.unwrap();
    for k in 0..=30_000usize {
        let t = k as f64 * h;
        let w = 4.0 * core::f64::consts::PI;
        let extra = if t >= 15.0 { gust * (w * t).sin() } else { 0.0 };
        plant.d_tau = [0.05 + extra, -0.05 + extra, 0.05 + extra];
        let out = controller.update(&plant.sample(t), t, h, &mut []).unwrap();
        for a in 0..3 {
            let state = controller.axis_state(Axis::ALL[a]).adaptive;
            assert_eq!(state.bounds[0], ad.axes[a].hosmdo1.min, "HOSMDO1 is fixed");
            assert!(
                state.bounds[1] >= 0.1 && state.bounds[1] <= 400.0,
                "{state:?}"
            );
            assert_eq!(state.bounds[2], 0.1, "HOSMDO3 is fixed");
            assert!(state.switching.iter().all(|v| v.abs() <= 1.0), "{state:?}");
            let e = out.axes[a].e1 * out.axes[a].e1;
            if (10.0..15.0).contains(&t) {
                calm[a] += e;
            } else if t >= 25.0 {
                gusty[a] += e;
            }
            fingerprint = fingerprint.rotate_left(7) ^ out.u[a].to_bits();
        }
        if k == 15_000 {
            l_calm = controller.axis_state(Axis::Pitch).adaptive.bounds[1];
        }
        plant.step(out.u, t, h);
    }
    assert_eq!(controller.check_state(&params, &[]), Ok(()));
    let rms = |s: [f64; 3]| s.map(|s| (s / 5000.0).sqrt() / DEG);
    let l_gusty = controller.axis_state(Axis::Pitch).adaptive.bounds[1];
    (rms(calm), rms(gusty), l_calm, l_gusty, fingerprint)
}

#[test]
fn adaptive_bounds_rise_with_a_time_varying_torque_and_stay_low_without() {
    let (calm, gusty, l_calm, l_gusty, fingerprint) = adaptive_run(0.04);
    println!("adaptive: RMS 10-15 s {calm:?} (L2 {l_calm}), 25-30 s {gusty:?} (L2 {l_gusty})");
    // With a constant d_tau the bound sinks to its floor; a 2 Hz torque of 0.04 N m has
    // |f2''| = 0.04 (4 pi)^2 = 6.3 N m/s^2 and lifts it well above.
    assert!(l_calm < 0.2, "{l_calm}");
    assert!(l_gusty > 10.0, "{l_gusty}");
    // 7e-6 / 1.6e-5 / 1.7e-5 deg measured.
    assert!(calm.iter().all(|e| *e < 5e-5), "{calm:?}");
    // The same run with the bound frozen at its floor (the scaled rule at L2 = 0.1) follows
    // the torque 4.2-4.3 times worse (0.135 / 0.161 / 0.120 deg against 0.032 / 0.038 /
    // 0.028).
    let mut frozen = adaptive_params();
    frozen.adaptation.as_mut().unwrap().law.rate = 0.0;
    let fixed = closed_loop_with_gust(frozen, 0.04);
    for a in 0..3 {
        assert!(fixed[a] / gusty[a] > 3.5, "axis {a}: {fixed:?} / {gusty:?}");
    }
    // Deterministic to the bit.
    assert_eq!(adaptive_run(0.04).4, fingerprint);
}

/// RMS (deg) over 25-30 s of [`adaptive_run`]'s scenario for any parameters.
fn closed_loop_with_gust(params: ControllerParams, gust: f64) -> [f64; 3] {
    let h = 1e-3;
    let mut controller = AttitudeController::new(params).unwrap();
    let mut plant = TestPlant::new(&params, h);
    let mut sum = [0.0f64; 3];
    for k in 0..=30_000usize {
        let t = k as f64 * h;
        let w = 4.0 * core::f64::consts::PI;
        let extra = if t >= 15.0 { gust * (w * t).sin() } else { 0.0 };
        plant.d_tau = [0.05 + extra, -0.05 + extra, 0.05 + extra];
        let out = controller.update(&plant.sample(t), t, h, &mut []).unwrap();
        if t >= 25.0 {
            for a in 0..3 {
                sum[a] += out.axes[a].e1 * out.axes[a].e1;
            }
        }
        plant.step(out.u, t, h);
    }
    sum.map(|s| (s / 5000.0).sqrt() / DEG)
}

#[test]
fn adaptive_rule_refuses_what_it_cannot_run_and_names_corrupt_state() {
    let good = adaptive_params();
    assert_eq!(good.validate(), Ok(()));
    // Betas that are not the coefficients at the starting bound.
    let mut p = good;
    p.axes[1].hosmdo2.betas[1] *= 2.0;
    assert_eq!(p.validate().unwrap_err().name(), Some("gain_rule"));
    let mut p = good;
    p.adaptation.as_mut().unwrap().law.rate = f64::NAN;
    assert_eq!(p.validate().unwrap_err().name(), Some("adaptive.rate"));

    let h = 1e-3;
    let mut controller = AttitudeController::new(good).unwrap();
    let plant = TestPlant::new(&good, h);
    for k in 0..50 {
        let t = k as f64 * h;
        controller.update(&plant.sample(t), t, h, &mut []).unwrap();
    }
    // A non-finite input is refused and changes nothing, the adaptive state included.
    let before = controller;
    let mut bad = plant.sample(0.05);
    bad.body_rates[1] = f64::NAN;
    assert!(controller.update(&bad, 0.05, h, &mut []).is_err());
    assert_eq!(controller, before);
    // States no run produces: a bound above its ceiling, a non-finite filter, betas that are
    // not the bound's.
    type Corrupt = fn(&mut AttitudeController);
    let cases: [(Corrupt, &str); 4] = [
        (
            |c| c.adaptive_mut_for_tests(1).bounds[1] = 1e3,
            "pitch channel's adaptive",
        ),
        (
            |c| c.adaptive_mut_for_tests(2).switching[0] = f64::NAN,
            "yaw channel's adaptive",
        ),
        (
            |c| c.adaptive_mut_for_tests(0).bounds[1] *= 1.5,
            "roll observer",
        ),
        (
            |c| {
                c.params_mut_for_tests().adaptation = None;
            },
            "other parameters",
        ),
    ];
    for (corrupt, what) in cases {
        let mut c = controller;
        corrupt(&mut c);
        let ControlError::CorruptState { what: got } = c.check_state(&good, &[]).unwrap_err()
        else {
            panic!("{what}")
        };
        assert!(got.contains(what), "{what}: {got}");
    }
}
