//! The virtual torque sensor: the analytic FOPTD response, exact across breakpoints that
//! fall between samples, capacity bookkeeping and overflow.

use crate::error::ControlError;
use crate::virtual_sensor::{CommandSample, VirtualTorqueSensor, DEFAULT_DELAY_CAPACITY};
use std::format;
use std::vec;
use std::vec::Vec;

const T_A: f64 = 0.1;
const T_D: f64 = 0.04;

/// Runs the sensor over samples t_k = k h with command u(t_k), and returns (t_k, tau(t_k)).
fn run(
    h: f64,
    steps: usize,
    tau_0: [f64; 3],
    capacity: usize,
    command: impl Fn(f64) -> [f64; 3],
) -> Result<Vec<(f64, [f64; 3])>, ControlError> {
    let mut sensor = VirtualTorqueSensor::new(T_A, T_D, tau_0, capacity)?;
    let mut buffer = vec![CommandSample::ZERO; capacity];
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        sensor = sensor.advanced_to(t, &buffer)?;
        out.push((t, sensor.torque()));
        sensor.push(
            &mut buffer,
            CommandSample {
                time: t,
                command: command(t),
            },
        )?;
    }
    Ok(out)
}

/// tau(t) of T_a tau' = -tau + u(t - t_d) from rest at tau_0 for a command switching to
/// `level` at `on` and back to tau_0 at `off` (the delay-plus-exponential response).
fn foptd(t: f64, tau_0: f64, level: f64, on: f64, off: f64) -> f64 {
    let rise = |s: f64| if s > 0.0 { 1.0 - (-s / T_A).exp() } else { 0.0 };
    tau_0 + (level - tau_0) * (rise(t - on - T_D) - rise(t - off - T_D))
}

#[test]
fn matches_the_analytic_step_and_pulse_response() {
    // A step at t = 0 from tau_0 = 0.2, and a pulse on [0.1, 0.3) with a step of 0.7 ms
    // (breakpoints t_i + t_d fall between samples): both exact to rounding.
    for h in [1e-3, 7e-4] {
        let step = run(h, 600, [0.2, 0.0, -1.0], 200, |_| [1.0, -0.5, 2.0]).unwrap();
        let pulse = run(h, 600, [0.0; 3], 200, |t| {
            if (0.1..0.3).contains(&t) {
                [1.0, 1.0, 1.0]
            } else {
                [0.0; 3]
            }
        })
        .unwrap();
        // The pulse's ZOH edges are the first samples at or after 0.1 and 0.3.
        let first_sample_from =
            |edge: f64| (0..).map(|k| k as f64 * h).find(|t| *t >= edge).unwrap();
        let (on, off) = (first_sample_from(0.1), first_sample_from(0.3));
        let mut worst = 0.0f64;
        for ((t, tau), (_, tau_pulse)) in step.iter().zip(pulse.iter()) {
            let expected = [
                foptd(*t, 0.2, 1.0, 0.0, f64::INFINITY),
                foptd(*t, 0.0, -0.5, 0.0, f64::INFINITY),
                foptd(*t, -1.0, 2.0, 0.0, f64::INFINITY),
            ];
            for i in 0..3 {
                worst = worst.max((tau[i] - expected[i]).abs());
            }
            worst = worst.max((tau_pulse[0] - foptd(*t, 0.0, 1.0, on, off)).abs());
            if *t <= T_D {
                // Nothing acts before t_d: the actuator rests at tau_0.
                assert_eq!(tau[0], 0.2);
            }
        }
        assert!(worst < 1e-14, "h = {h}: worst error {worst}");
        // 63 % of the step one time constant after the delay.
        let (_, tau) = step.iter().find(|(t, _)| *t >= T_D + T_A - 1e-12).unwrap();
        assert!((tau[0] - (0.2 + 0.8 * (1.0 - (-1.0f64).exp()))).abs() < 0.01);
    }
}

#[test]
fn torque_at_is_pure_and_matches_advancing() {
    let capacity = 64;
    let mut sensor = VirtualTorqueSensor::new(T_A, T_D, [0.0; 3], capacity).unwrap();
    let mut buffer = vec![CommandSample::ZERO; capacity];
    sensor = sensor.advanced_to(0.0, &buffer).unwrap();
    sensor
        .push(
            &mut buffer,
            CommandSample {
                time: 0.0,
                command: [1.0; 3],
            },
        )
        .unwrap();
    let frozen = sensor;
    let tau = sensor.torque_at(0.1, &buffer).unwrap();
    assert_eq!(sensor, frozen);
    assert_eq!(tau, sensor.advanced_to(0.1, &buffer).unwrap().torque());
    assert_eq!(sensor.torque_at(0.1, &buffer).unwrap(), tau);
    assert_eq!(
        sensor.advanced_to(-1.0, &buffer),
        Err(ControlError::SampleTimeNotIncreasing)
    );
}

#[test]
fn required_capacity_suffices_and_overflow_is_reported() {
    assert_eq!(
        VirtualTorqueSensor::required_capacity(0.04, 1e-6),
        Some(DEFAULT_DELAY_CAPACITY)
    );
    assert_eq!(VirtualTorqueSensor::required_capacity(0.04, 1e-3), Some(41));
    assert_eq!(VirtualTorqueSensor::required_capacity(0.0, 1e-3), Some(1));
    assert_eq!(VirtualTorqueSensor::required_capacity(0.04, 0.0), None);
    for h in [1e-3, 7e-4, 1e-2, 1e-6] {
        let capacity = VirtualTorqueSensor::required_capacity(T_D, h).unwrap();
        let steps = (3.0 * T_D / h) as usize;
        assert!(
            run(h, steps, [0.0; 3], capacity, |t| [t; 3]).is_ok(),
            "h = {h}"
        );
    }
    // Tight where t_d / h is not an integer: one entry less overflows.
    let capacity = VirtualTorqueSensor::required_capacity(T_D, 7e-4).unwrap();
    assert_eq!(capacity, 58);
    let result = run(7e-4, 200, [0.0; 3], capacity - 1, |_| [1.0; 3]);
    assert_eq!(result.unwrap_err(), ControlError::DelayLineFull);

    // A full line refuses the push, names delay_capacity, and changes nothing.
    let mut sensor = VirtualTorqueSensor::new(T_A, T_D, [0.0; 3], 3).unwrap();
    let mut buffer = vec![CommandSample::ZERO; 3];
    let mut error = None;
    for k in 0..10 {
        let t = k as f64 * 0.01;
        sensor = sensor.advanced_to(t, &buffer).unwrap();
        let (before, buffer_before) = (sensor, buffer.clone());
        if let Err(e) = sensor.push(
            &mut buffer,
            CommandSample {
                time: t,
                command: [1.0; 3],
            },
        ) {
            assert_eq!((sensor, buffer.clone()), (before, buffer_before));
            error = Some((k, e));
            break;
        }
    }
    let (k, e) = error.expect("no overflow");
    assert_eq!((k, e), (3, ControlError::DelayLineFull));
    assert_eq!(e.name(), Some("delay_capacity"));
    assert!(format!("{e}").contains("delay_capacity"));
}

#[test]
fn bad_buffers_and_commands_are_refused() {
    let mut sensor = VirtualTorqueSensor::new(T_A, T_D, [0.0; 3], 8).unwrap();
    let mut short = vec![CommandSample::ZERO; 7];
    assert_eq!(
        sensor.advanced_to(0.0, &short),
        Err(ControlError::DelayBufferMismatch {
            expected: 8,
            actual: 7
        })
    );
    assert!(sensor.push(&mut short, CommandSample::ZERO).is_err());
    let mut buffer = vec![CommandSample::ZERO; 8];
    let nan = CommandSample {
        time: 0.0,
        command: [f64::NAN, 0.0, 0.0],
    };
    assert_eq!(
        sensor.push(&mut buffer, nan),
        Err(ControlError::NonFiniteInput { name: "u" })
    );
    sensor
        .push(
            &mut buffer,
            CommandSample {
                time: 1.0,
                command: [1.0; 3],
            },
        )
        .unwrap();
    let earlier = CommandSample {
        time: 0.5,
        command: [1.0; 3],
    };
    assert_eq!(
        sensor.push(&mut buffer, earlier),
        Err(ControlError::CommandTimeNotIncreasing)
    );
    assert!(VirtualTorqueSensor::new(0.0, T_D, [0.0; 3], 8).is_err());
    assert!(VirtualTorqueSensor::new(T_A, -1.0, [0.0; 3], 8).is_err());
    assert!(VirtualTorqueSensor::new(T_A, T_D, [0.0; 3], 0).is_err());
    // A corrupted buffer entry is refused, not integrated.
    buffer[0].command[1] = f64::INFINITY;
    assert!(sensor.advanced_to(2.0, &buffer).is_err());
}
