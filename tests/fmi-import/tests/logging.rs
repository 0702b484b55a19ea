//! The FMUs explain refused calls through the logger callback. fmi-sys forwards each callback
//! to the `log` crate with target = instance name; a capturing `log::Log` collects them.

mod common;

use common::{capture_logs, for_each_fmu, log_lines, Fmu, LogLine, Settings, H};
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi2::Fmi2Error;

/// The error-level lines of an instance, for assertions and messages.
fn errors(instance: &str) -> Vec<LogLine> {
    log_lines(instance)
        .into_iter()
        .filter(|l| l.level == log::Level::Error)
        .collect()
}

/// Asserts that one error line of `instance` contains every word of `words`.
fn assert_logged(instance: &str, words: &[&str]) {
    let lines = errors(instance);
    assert!(
        lines
            .iter()
            .any(|l| words.iter().all(|w| l.message.contains(w))),
        "{instance}: no error line containing {words:?}; error lines: {:#?}",
        lines.iter().map(|l| &l.message).collect::<Vec<_>>()
    );
}

#[test]
fn set_real_on_an_output_is_refused_and_explained() {
    capture_logs();
    for_each_fmu(|fmu| {
        let output = &fmu.real_outputs()[0];
        let name = format!("{}-log-set-output", fmu.model_name());
        let mut sim = fmu.instantiate(&name, true);
        sim.init(fmu, &Settings::default(), None);
        sim.step(H);
        assert!(
            errors(&name).is_empty(),
            "error lines before any refused call"
        );
        let r = sim.inst.set_real(&[output.vr], &[1.0]);
        assert!(
            matches!(r, Err(Fmi2Error::Error)),
            "set_real({}) returned {r:?}, expected Err(Error)",
            output.name
        );
        assert_logged(&name, &["fmi2SetReal", &output.name, "output"]);
    });
}

#[test]
fn do_step_with_a_negative_step_is_refused_and_explained() {
    capture_logs();
    for_each_fmu(|fmu| {
        let name = format!("{}-log-negative-step", fmu.model_name());
        let mut sim = fmu.instantiate(&name, true);
        sim.init(fmu, &Settings::default(), None);
        let r = sim.inst.do_step(0.0, -1.0, true);
        assert!(
            matches!(r, Err(Fmi2Error::Error)),
            "do_step(0, -1) returned {r:?}, expected Err(Error)"
        );
        assert_logged(&name, &["fmi2DoStep", "communicationStepSize", "-1"]);
    });
}

/// The model descriptions declare `logStatusError` as "always reported, whatever the debug
/// logging setting": an instance created with loggingOn = false still explains its errors.
#[test]
fn errors_are_logged_even_with_logging_off() {
    capture_logs();
    for_each_fmu(|fmu| {
        let name = format!("{}-log-off", fmu.model_name());
        let mut sim = fmu.instantiate(&name, false);
        sim.init(fmu, &Settings::default(), None);
        assert!(
            log_lines(&name).is_empty(),
            "lines logged with logging off before any error: {:#?}",
            log_lines(&name)
        );
        let r = sim.inst.do_step(0.0, -1.0, true);
        assert!(
            matches!(r, Err(Fmi2Error::Error)),
            "do_step(0, -1) returned {r:?}"
        );
        assert_logged(&name, &["fmi2DoStep", "communicationStepSize"]);
    });
}

#[test]
fn refused_profile_lists_the_items() {
    capture_logs();
    let fmu = Fmu::by_name("AttitudeReference");
    let name = "reference-log-profile";
    let mut sim = fmu.instantiate(name, true);
    sim.setup(None);
    let r = sim.inst.set_integer(&[fmu.vr("profile")], &[3]);
    assert!(
        matches!(r, Err(Fmi2Error::Error)),
        "set_integer(profile = 3) returned {r:?}"
    );
    assert_logged(name, &["profile", "3", "paper", "custom"]);
}
