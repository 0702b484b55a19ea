//! AttitudeReference through the `fmi` crate: the paper's profile (Section 5 of
//! docs/equations.md), the `profile` Enumeration's refusal of a non-item, and the custom profile.

mod common;

use std::f64::consts::PI;

use common::{Fmu, Settings, H};
use fmi::fmi2::instance::Common as _;
use fmi::fmi2::Fmi2Error;

const DEG: f64 = PI / 180.0;
const TOL: f64 = 1e-12;

/// psi_d of Section 5 and its first three derivatives, written out independently.
fn paper_psi(t: f64) -> [f64; 4] {
    if t < 16.0 {
        [0.0; 4]
    } else if t < 32.0 {
        [5.0 * DEG, 0.0, 0.0, 0.0]
    } else {
        let (a, w) = (10.0 * DEG, 2.0 * PI / 8.0);
        let (s, c) = (w * t).sin_cos();
        [a * s, a * w * c, -a * w * w * s, -a * w * w * w * c]
    }
}

/// theta_d of Section 5 and its first three derivatives.
fn paper_theta(t: f64) -> [f64; 4] {
    let (a, w) = (30.0 * DEG, 2.0 * PI / 10.0);
    let (s, c) = (w * t).sin_cos();
    [a * s, a * w * c, -a * w * w * s, -a * w * w * w * c]
}

/// The values of `<angle>_ref`, `_d1`, `_d2`, `_d3`.
fn jet(fmu: &Fmu, sim: &mut common::Sim, angle: &str) -> [f64; 4] {
    let names = [
        format!("{angle}_ref"),
        format!("{angle}_ref_d1"),
        format!("{angle}_ref_d2"),
        format!("{angle}_ref_d3"),
    ];
    names.map(|n| sim.real(fmu.vr(&n)))
}

fn assert_jet(what: &str, t: f64, actual: [f64; 4], expected: [f64; 4]) {
    for (k, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!(
            (a - e).abs() <= TOL,
            "{what} derivative {k} at t = {t}: got {a:e}, expected {e:e} (difference {:e})",
            a - e
        );
    }
}

#[test]
fn paper_profile_follows_section_5() {
    let fmu = Fmu::by_name("AttitudeReference");
    let mut sim = fmu.instantiate("reference-paper", false);
    sim.setup(Some(50.0));
    let mut profile = [0];
    sim.inst
        .get_integer(&[fmu.vr("profile")], &mut profile)
        .expect("get_integer(profile)");
    assert_eq!(profile, [1], "the default profile is `paper`");
    sim.exit_init();

    sim.run_until(2.5, H);
    assert_eq!(sim.t, 2.5);
    let theta = sim.real(fmu.vr("theta_ref"));
    assert!(
        (theta - 30.0 * DEG).abs() <= TOL,
        "theta_ref(2.5 s) = {theta:e} rad, expected 30 deg = {:e} rad",
        30.0 * DEG
    );

    // Every communication point up to 34 s, phi, theta and psi against Section 5; the psi
    // pieces change at exactly 16 s and 32 s (inclusive), which the 1 ms grid hits.
    while sim.t < 34.0 - 0.5 * H {
        sim.step(H);
        let t = sim.t;
        assert_jet("phi_ref", t, jet(&fmu, &mut sim, "phi"), [0.0; 4]);
        assert_jet("theta_ref", t, jet(&fmu, &mut sim, "theta"), paper_theta(t));
        assert_jet("psi_ref", t, jet(&fmu, &mut sim, "psi"), paper_psi(t));
        if t == 20.0 {
            assert_eq!(jet(&fmu, &mut sim, "psi"), [5.0 * DEG, 0.0, 0.0, 0.0]);
        }
    }
    assert_eq!(sim.t, 34.0);
    // 34 s: psi = 10 deg sin(2 pi 34 / 8) = 10 deg sin(8.5 pi) = 10 deg, at its maximum.
    let psi = jet(&fmu, &mut sim, "psi");
    assert!(
        (psi[0] - 10.0 * DEG).abs() <= TOL,
        "psi_ref(34 s) = {:e}",
        psi[0]
    );
    assert!(psi[1].abs() <= TOL, "psi_ref_d1(34 s) = {:e}", psi[1]);
    sim.inst.terminate().expect("terminate");
}

#[test]
fn profile_refuses_a_value_that_is_no_item() {
    let fmu = Fmu::by_name("AttitudeReference");
    for bad in [3, 0, -1] {
        let mut sim = fmu.instantiate(&format!("reference-profile-{bad}"), false);
        sim.setup(None);
        let r = sim.inst.set_integer(&[fmu.vr("profile")], &[bad]);
        assert!(
            matches!(r, Err(Fmi2Error::Error)),
            "set_integer(profile = {bad}) returned {r:?}, expected Err(Error)"
        );
    }
}

#[test]
fn custom_profile_is_offset_step_and_sine() {
    let fmu = Fmu::by_name("AttitudeReference");
    let mut sim = fmu.instantiate("reference-custom", false);
    let settings = Settings {
        integers: vec![("profile".into(), 2)],
        reals: vec![
            ("theta.amplitude".into(), 0.2),
            ("theta.frequency".into(), 0.5),
        ],
        ..Settings::default()
    };
    sim.init(&fmu, &settings, None);
    sim.run_until(1.3, H);
    assert_eq!(sim.t, 1.3);
    let t = 1.3;
    // 0.2 sin(2 pi 0.5 t) = 0.2 sin(pi t), and its derivatives.
    let (s, c) = (PI * t).sin_cos();
    let expected = [
        0.2 * s,
        0.2 * PI * c,
        -0.2 * PI * PI * s,
        -0.2 * PI * PI * PI * c,
    ];
    assert_jet("theta_ref", t, jet(&fmu, &mut sim, "theta"), expected);
    // The other axes keep their custom defaults: all 0.
    assert_jet("phi_ref", t, jet(&fmu, &mut sim, "phi"), [0.0; 4]);
    assert_jet("psi_ref", t, jet(&fmu, &mut sim, "psi"), [0.0; 4]);
    sim.inst.terminate().expect("terminate");
}
