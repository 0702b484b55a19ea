//! Shared helpers for the import tests: finding the packaged FMUs, looking variables up by
//! name, a small co-simulation master (init + fixed-step run loop) and log capture.
//!
//! The tests never link an FMU crate: they load `target/fmu/*.fmu` (or `$FMU_DIR/*.fmu`) through
//! the `fmi` crate, exactly as a user's tool would.

// Each test file uses a different subset of these helpers.
#![allow(dead_code)]

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS};
use fmi::fmi2::schema::{Causality, Fmi2ModelDescription, ScalarVariableElement, Variability};
use fmi::traits::FmiImport as _;

/// The communication step every test uses (the FMUs' default experiment step).
pub const H: f64 = 1e-3;

const HOW_TO_BUILD: &str = "run `cargo xtask dist` in the workspace root first \
                            (or point FMU_DIR at a folder holding the .fmu files)";

/// Where the packaged FMUs are: `$FMU_DIR`, else `<workspace>/target/fmu`.
pub fn fmu_dir() -> PathBuf {
    match std::env::var_os("FMU_DIR") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu"),
    }
}

/// Every `.fmu` in [`fmu_dir`], sorted. Fails (never skips) when there is none.
pub fn all_fmu_paths() -> Vec<PathBuf> {
    let dir = fmu_dir();
    let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| {
        panic!(
            "cannot read the FMU folder {}: {e}; {HOW_TO_BUILD}",
            dir.display()
        )
    });
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    paths.sort();
    assert!(
        !paths.is_empty(),
        "no .fmu file in {}; {HOW_TO_BUILD}",
        dir.display()
    );
    paths
}

/// The path of `<model_name>.fmu`. Fails when it is missing.
pub fn fmu_path(model_name: &str) -> PathBuf {
    let p = fmu_dir().join(format!("{model_name}.fmu"));
    assert!(p.is_file(), "{} is missing; {HOW_TO_BUILD}", p.display());
    p
}

/// Runs `check` on every packaged FMU, each in its own unwind guard so that one failing FMU
/// does not hide the others; then fails listing every FMU that failed.
pub fn for_each_fmu(check: impl Fn(&Fmu)) {
    let mut failed = Vec::new();
    for path in all_fmu_paths() {
        let label = path.file_name().unwrap().to_string_lossy().into_owned();
        let outcome = catch_unwind(AssertUnwindSafe(|| check(&Fmu::load(&path))));
        match outcome {
            Ok(()) => eprintln!("{label}: ok"),
            Err(p) => failed.push(format!("{label}: {}", panic_text(p.as_ref()))),
        }
    }
    assert!(
        failed.is_empty(),
        "failed for {} FMU(s):\n  {}",
        failed.len(),
        failed.join("\n  ")
    );
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic)".into()
    }
}

/// One loaded (extracted and parsed) FMU.
pub struct Fmu {
    pub path: PathBuf,
    pub import: Fmi2Import,
}

/// A Real variable: name and value reference.
#[derive(Clone, Debug)]
pub struct Var {
    pub name: String,
    pub vr: u32,
}

impl Fmu {
    /// Extracts and parses the FMU; parsing with fmi-schema (strict) is a check of our XML.
    pub fn load(path: &Path) -> Fmu {
        let import: Fmi2Import = fmi::import::from_path(path)
            .unwrap_or_else(|e| panic!("{}: fmi::import::from_path failed: {e}", path.display()));
        Fmu {
            path: path.to_owned(),
            import,
        }
    }

    pub fn by_name(model_name: &str) -> Fmu {
        Fmu::load(&fmu_path(model_name))
    }

    pub fn md(&self) -> &Fmi2ModelDescription {
        self.import.model_description()
    }

    pub fn model_name(&self) -> &str {
        &self.md().model_name
    }

    /// The value reference of the variable called `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.md()
            .model_variable_by_name(name)
            .unwrap_or_else(|e| panic!("{}: no variable {name:?}: {e}", self.model_name()))
            .value_reference
    }

    fn real_vars(&self, causality: Causality) -> Vec<Var> {
        self.md()
            .get_model_variables()
            .filter(|v| {
                v.causality == causality && matches!(v.elem, ScalarVariableElement::Real(_))
            })
            .map(|v| Var {
                name: v.name.clone(),
                vr: v.value_reference,
            })
            .collect()
    }

    /// Every Real output, in model-description order.
    pub fn real_outputs(&self) -> Vec<Var> {
        self.real_vars(Causality::Output)
    }

    /// Every Real input, in model-description order.
    pub fn real_inputs(&self) -> Vec<Var> {
        self.real_vars(Causality::Input)
    }

    /// Instantiates for co-simulation (not visible).
    pub fn instantiate(&self, instance_name: &str, logging_on: bool) -> Sim {
        let inst = self
            .import
            .instantiate_cs(instance_name, false, logging_on)
            .unwrap_or_else(|e| panic!("{}: instantiate_cs failed: {e}", self.model_name()));
        Sim {
            inst,
            label: format!("{} ({instance_name})", self.model_name()),
            outputs: self.real_outputs().iter().map(|v| v.vr).collect(),
            inputs: Vec::new(),
            t: 0.0,
        }
    }

    /// Settings that make an instance behave differently from one at the start values:
    /// every Real input gets a distinct non-zero constant, every positive Real parameter is
    /// scaled by 1.25, and a model-specific choice where the generic one changes nothing.
    pub fn alternative_settings(&self) -> Settings {
        let mut s = Settings::default();
        for (i, v) in self.real_inputs().into_iter().enumerate() {
            s.inputs.push((v.name, 0.01 * (i + 1) as f64));
        }
        for v in self.md().get_model_variables() {
            let tunable = matches!(
                v.variability,
                Some(Variability::Fixed | Variability::Tunable)
            );
            if let (Causality::Parameter, true, ScalarVariableElement::Real(r)) =
                (&v.causality, tunable, &v.elem)
            {
                if let Some(start) = r.start.filter(|x| *x > 0.0) {
                    s.reals.push((v.name.clone(), 1.25 * start));
                }
            }
        }
        if self.model_name() == "AttitudeReference" {
            // All its Real parameters start at 0: switch to the custom profile instead.
            s.integers.push(("profile".into(), 2));
            s.reals.extend([
                ("phi.amplitude".into(), 0.1),
                ("phi.frequency".into(), 0.7),
                ("theta.offset".into(), 0.05),
                ("theta.amplitude".into(), 0.2),
                ("theta.frequency".into(), 0.5),
                ("psi.step_time".into(), 0.3),
                ("psi.step_height".into(), 0.4),
            ]);
        }
        s
    }
}

/// Values applied to an instance: parameters (by name) in Initialization Mode, inputs before
/// every step (and in Initialization Mode).
#[derive(Clone, Debug, Default)]
pub struct Settings {
    pub reals: Vec<(String, f64)>,
    pub integers: Vec<(String, i32)>,
    pub inputs: Vec<(String, f64)>,
}

/// One co-simulation instance driven by a minimal fixed-step master.
pub struct Sim {
    pub inst: InstanceCS,
    /// "<model name> (<instance name>)", for messages.
    pub label: String,
    /// The Real outputs' value references, in model-description order.
    pub outputs: Vec<u32>,
    /// Inputs set before every step: (vr, value).
    pub inputs: Vec<(u32, f64)>,
    /// The current communication point, kept to 1 ns like the FMUs keep their time.
    pub t: f64,
}

impl Sim {
    /// SetupExperiment(start 0), EnterInitializationMode, applies `settings`, ExitInitializationMode.
    pub fn init(&mut self, fmu: &Fmu, settings: &Settings, stop_time: Option<f64>) {
        self.setup(stop_time);
        self.apply(fmu, settings);
        self.exit_init();
    }

    /// SetupExperiment(start 0) and EnterInitializationMode.
    pub fn setup(&mut self, stop_time: Option<f64>) {
        let l = &self.label;
        self.inst
            .setup_experiment(None, 0.0, stop_time)
            .unwrap_or_else(|e| panic!("{l}: setup_experiment failed: {e:?}"));
        self.inst
            .enter_initialization_mode()
            .unwrap_or_else(|e| panic!("{l}: enter_initialization_mode failed: {e:?}"));
        self.t = 0.0;
    }

    /// Sets parameters and inputs by name (in Initialization Mode).
    pub fn apply(&mut self, fmu: &Fmu, settings: &Settings) {
        let l = &self.label;
        for (name, x) in &settings.reals {
            self.inst
                .set_real(&[fmu.vr(name)], &[*x])
                .unwrap_or_else(|e| panic!("{l}: set_real({name} = {x}) failed: {e:?}"));
        }
        for (name, x) in &settings.integers {
            self.inst
                .set_integer(&[fmu.vr(name)], &[*x])
                .unwrap_or_else(|e| panic!("{l}: set_integer({name} = {x}) failed: {e:?}"));
        }
        self.inputs = settings
            .inputs
            .iter()
            .map(|(name, x)| (fmu.vr(name), *x))
            .collect();
        self.set_inputs();
    }

    pub fn exit_init(&mut self) {
        let l = &self.label;
        self.inst
            .exit_initialization_mode()
            .unwrap_or_else(|e| panic!("{l}: exit_initialization_mode failed: {e:?}"));
    }

    fn set_inputs(&mut self) {
        if self.inputs.is_empty() {
            return;
        }
        let (vrs, vals): (Vec<u32>, Vec<f64>) = self.inputs.iter().copied().unzip();
        let (l, t) = (&self.label, self.t);
        self.inst
            .set_real(&vrs, &vals)
            .unwrap_or_else(|e| panic!("{l}: set_real(inputs) at t = {t} failed: {e:?}"));
    }

    /// Sets the inputs, then one DoStep of `h` from the current communication point.
    pub fn step(&mut self, h: f64) {
        self.set_inputs();
        let (l, t) = (&self.label, self.t);
        self.inst
            .do_step(t, h, true)
            .unwrap_or_else(|e| panic!("{l}: do_step(t = {t}, h = {h}) failed: {e:?}"));
        self.t = ((t + h) * 1e9).round() / 1e9;
    }

    /// Every Real output, in model-description order.
    pub fn outputs(&mut self) -> Vec<f64> {
        let mut out = vec![0.0; self.outputs.len()];
        let (l, t) = (&self.label, self.t);
        self.inst
            .get_real(&self.outputs, &mut out)
            .unwrap_or_else(|e| panic!("{l}: get_real(outputs) at t = {t} failed: {e:?}"));
        out
    }

    /// One Real value by value reference.
    pub fn real(&mut self, vr: u32) -> f64 {
        let mut out = [0.0];
        let (l, t) = (&self.label, self.t);
        self.inst
            .get_real(&[vr], &mut out)
            .unwrap_or_else(|e| panic!("{l}: get_real(vr {vr}) at t = {t} failed: {e:?}"));
        out[0]
    }

    /// `n` steps of `h`; the outputs after each step.
    pub fn run(&mut self, n: usize, h: f64) -> Vec<Vec<f64>> {
        (0..n)
            .map(|_| {
                self.step(h);
                self.outputs()
            })
            .collect()
    }

    /// Steps of `h` until the communication point is `t_end` (to 1 ns).
    pub fn run_until(&mut self, t_end: f64, h: f64) {
        while self.t < t_end - 0.5e-9 {
            self.step(h);
        }
    }
}

/// Asserts that two recorded runs are bit-identical, naming the first difference.
pub fn assert_same_run(what: &str, expected: &[Vec<f64>], actual: &[Vec<f64>], names: &[Var]) {
    assert_eq!(
        expected.len(),
        actual.len(),
        "{what}: different numbers of steps"
    );
    for (k, (e, a)) in expected.iter().zip(actual).enumerate() {
        assert_same_outputs(&format!("{what}, step {}", k + 1), e, a, names);
    }
}

/// Asserts that two output vectors are bit-identical, naming the first difference.
pub fn assert_same_outputs(what: &str, expected: &[f64], actual: &[f64], names: &[Var]) {
    assert_eq!(
        expected.len(),
        actual.len(),
        "{what}: different numbers of outputs"
    );
    for (i, (x, y)) in expected.iter().zip(actual).enumerate() {
        assert!(
            x.to_bits() == y.to_bits(),
            "{what}: output {}: expected {x:e}, got {y:e}",
            names.get(i).map_or("?", |v| v.name.as_str())
        );
    }
}

// ---- Log capture -------------------------------------------------------------------------

/// One log record as the FMU sent it (fmi-sys sets the target to the instance name).
#[derive(Clone, Debug)]
pub struct LogLine {
    pub target: String,
    pub level: log::Level,
    pub message: String,
}

static LOG_LINES: Mutex<Vec<LogLine>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }

    fn log(&self, record: &log::Record) {
        let line = LogLine {
            target: record.target().to_owned(),
            level: record.level(),
            message: record.args().to_string(),
        };
        LOG_LINES
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(line);
    }

    fn flush(&self) {}
}

static CAPTURE: Capture = Capture;

/// Installs the capturing logger (once per test binary).
pub fn capture_logs() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        log::set_logger(&CAPTURE).expect("another logger is already installed");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// The lines logged so far by the instance called `instance_name`.
pub fn log_lines(instance_name: &str) -> Vec<LogLine> {
    LOG_LINES
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .iter()
        .filter(|l| l.target == instance_name)
        .cloned()
        .collect()
}
