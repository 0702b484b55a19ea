//! The cost of one coupled step (1 ms) of our SSP: ssprun's stepping loop against the floor,
//! a minimal loop written by hand over the same three binaries (dlopened with `libloading`,
//! called through the `fmi-sys` types) that does only what the coupling needs: get the
//! reference and the plant, set the controller, get u, set it on the plant, step all three.
//!
//! A third loop calls the same crates directly, without FMI: the reference's trajectory, the
//! controller core's `update` and the plant's physics step, with the SSP's d_tau and the
//! defaults, so the floor over it is what FMI itself costs the whole system. Only this bench
//! sees model code (ssprun never does): the plant crate as a dev-dependency, and the
//! reference's `trajectory.rs` compiled in as a module, since a second FMU crate would bring a
//! second copy of the exported `fmi2*` symbols.
//!
//! `cargo bench -p ssprun --bench stepping` (needs `cargo xtask dist`). Loading and
//! initialization are outside the timed region in all three.

use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use criterion::Criterion;
use fmi::traits::FmiImport as _;
use fmi_sys::fmi2 as sys;
use ssprun::master::NoRecorder;
use ssprun::model_description::ModelDescription;
use ssprun::system::Value;
use ssprun::{Algorithm, Settings, Simulation, System};

/// The reference FMU's trajectory, the same source file (no FMI in it).
#[path = "../../fmu-reference/src/trajectory.rs"]
#[allow(dead_code)]
mod trajectory;

const H: f64 = 1e-3;
/// Coupled steps per benchmark iteration: long enough that the first, cache-cold steps of a
/// fresh instance do not dominate.
const STEPS: u64 = 1000;

fn ssp() -> PathBuf {
    let dir = std::env::var_os("FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu"));
    dir.join("QuadrotorAttitudeLoop.ssp")
}

/// The FMI functions the floor loop calls.
struct Api {
    _lib: libloading::Library,
    instantiate: sys::fmi2InstantiateTYPE,
    setup: sys::fmi2SetupExperimentTYPE,
    enter: sys::fmi2EnterInitializationModeTYPE,
    exit: sys::fmi2ExitInitializationModeTYPE,
    free: sys::fmi2FreeInstanceTYPE,
    get_real: sys::fmi2GetRealTYPE,
    set_real: sys::fmi2SetRealTYPE,
    do_step: sys::fmi2DoStepTYPE,
}

struct Fmu {
    api: Api,
    c: sys::fmi2Component,
    // The instance keeps a pointer to its callbacks.
    _callbacks: Box<sys::fmi2CallbackFunctions>,
}

impl Fmu {
    /// Loads the binary of an unpacked FMU and initializes one instance (no stop time) with
    /// the SSP's Real bindings (the others hold the defaults).
    unsafe fn new(dir: &Path, md: &ModelDescription, name: &str, reals: &[(u32, f64)]) -> Fmu {
        let so = dir.join(format!("binaries/linux64/{}.so", md.model_identifier));
        let lib = libloading::Library::new(&so).expect("dlopen");
        macro_rules! sym {
            ($name:literal) => {
                *lib.get(concat!($name, "\0").as_bytes()).expect($name)
            };
        }
        let api = Api {
            instantiate: sym!("fmi2Instantiate"),
            setup: sym!("fmi2SetupExperiment"),
            enter: sym!("fmi2EnterInitializationMode"),
            exit: sym!("fmi2ExitInitializationMode"),
            free: sym!("fmi2FreeInstance"),
            get_real: sym!("fmi2GetReal"),
            set_real: sym!("fmi2SetReal"),
            do_step: sym!("fmi2DoStep"),
            _lib: lib,
        };
        let name = CString::new(name).unwrap();
        let guid = CString::new(md.guid.as_str()).unwrap();
        let uri = CString::new(format!("file://{}/resources", dir.display())).unwrap();
        let callbacks = Box::new(sys::fmi2CallbackFunctions {
            logger: Some(sys::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let c = (api.instantiate.unwrap())(
            name.as_ptr(),
            sys::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &*callbacks,
            0,
            0,
        );
        assert!(!c.is_null(), "fmi2Instantiate");
        assert_eq!((api.setup.unwrap())(c, 0, 0.0, 0.0, 0, 0.0), 0);
        for (vr, x) in reals {
            assert_eq!((api.set_real.unwrap())(c, vr, 1, x), 0);
        }
        assert_eq!((api.enter.unwrap())(c), 0);
        assert_eq!((api.exit.unwrap())(c), 0);
        Fmu {
            api,
            c,
            _callbacks: callbacks,
        }
    }

    #[inline]
    unsafe fn get(&self, vrs: &[u32], out: &mut [f64]) {
        (self.api.get_real.unwrap_unchecked())(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
    }

    #[inline]
    unsafe fn set(&self, vrs: &[u32], values: &[f64]) {
        (self.api.set_real.unwrap_unchecked())(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr());
    }

    #[inline]
    unsafe fn step(&self, t: f64) {
        (self.api.do_step.unwrap_unchecked())(self.c, t, H, 1);
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { (self.api.free.unwrap())(self.c) }
    }
}

/// The hand-written Gauss-Seidel loop of the floor.
struct Floor {
    reference: Fmu,
    controller: Fmu,
    plant: Fmu,
    ref_vrs: Vec<u32>,
    meas_vrs: Vec<u32>,
    ctl_in_vrs: Vec<u32>,
    u_vrs: Vec<u32>,
    plant_u_vrs: Vec<u32>,
}

impl Floor {
    fn new(system: &System) -> Floor {
        let comp = |name: &str| &system.components[system.component_index(name).unwrap()];
        let vrs = |c: &str, names: &[String]| -> Vec<u32> {
            let md = &comp(c).md;
            names
                .iter()
                .map(|n| md.variable(n).unwrap().value_reference)
                .collect()
        };
        let links_into = |c: &str, from: &str| -> Vec<(String, String)> {
            system
                .links
                .iter()
                .filter(|l| {
                    system.components[l.to.0].name == c && system.components[l.from.0].name == from
                })
                .map(|l| {
                    (
                        system.variable(l.from).name.clone(),
                        system.variable(l.to).name.clone(),
                    )
                })
                .collect()
        };
        let ref_to_ctl = links_into("controller", "reference");
        let plant_to_ctl = links_into("controller", "plant");
        let ctl_to_plant = links_into("plant", "controller");
        let names = |pairs: &[(String, String)], end: usize| -> Vec<String> {
            pairs
                .iter()
                .map(|p| if end == 0 { p.0.clone() } else { p.1.clone() })
                .collect()
        };
        let mut ctl_in = names(&ref_to_ctl, 1);
        ctl_in.extend(names(&plant_to_ctl, 1));
        let load = |c: &str| {
            let ci = system.component_index(c).unwrap();
            let reals: Vec<(u32, f64)> = system
                .assignments
                .iter()
                .filter_map(|a| match a.value {
                    Value::Real(x) if a.var.0 == ci => {
                        Some((system.variable(a.var).value_reference, x))
                    }
                    _ => None,
                })
                .collect();
            unsafe { Fmu::new(comp(c).import.archive_path(), &comp(c).md, c, &reals) }
        };
        Floor {
            reference: load("reference"),
            controller: load("controller"),
            plant: load("plant"),
            ref_vrs: vrs("reference", &names(&ref_to_ctl, 0)),
            meas_vrs: vrs("plant", &names(&plant_to_ctl, 0)),
            ctl_in_vrs: vrs("controller", &ctl_in),
            u_vrs: vrs("controller", &names(&ctl_to_plant, 0)),
            plant_u_vrs: vrs("plant", &names(&ctl_to_plant, 1)),
        }
    }

    fn run(&mut self, steps: u64) -> Duration {
        let (nr, nm) = (self.ref_vrs.len(), self.meas_vrs.len());
        let mut ctl_in = vec![0.0; nr + nm];
        let mut u = vec![0.0; self.u_vrs.len()];
        let started = Instant::now();
        unsafe {
            for k in 0..steps {
                let t = k as f64 * H;
                self.reference.get(&self.ref_vrs, &mut ctl_in[..nr]);
                self.plant.get(&self.meas_vrs, &mut ctl_in[nr..]);
                self.controller.set(&self.ctl_in_vrs, &ctl_in);
                self.controller.get(&self.u_vrs, &mut u);
                self.plant.set(&self.plant_u_vrs, &u);
                self.reference.step(t);
                self.controller.step(t);
                self.plant.step(t);
            }
        }
        started.elapsed()
    }
}

/// The same coupling over the crates called directly.
struct Direct {
    reference: trajectory::Trajectory,
    controller: hosmdo_control::AttitudeController,
    plant: fmu_plant::physics::QuadrotorPlant,
    d_tau: [f64; 3],
}

impl Direct {
    fn new(system: &System) -> Direct {
        let ci = system.component_index("plant").unwrap();
        let bound = |name: &str| {
            system
                .assignments
                .iter()
                .find_map(|a| match a.value {
                    Value::Real(x) if a.var.0 == ci && system.variable(a.var).name == name => {
                        Some(x)
                    }
                    _ => None,
                })
                .unwrap_or(0.0)
        };
        Direct {
            reference: trajectory::Trajectory::Paper,
            controller: hosmdo_control::AttitudeController::new(Default::default()).unwrap(),
            plant: fmu_plant::physics::QuadrotorPlant::new(Default::default(), 0).unwrap(),
            d_tau: [bound("d_tau_x"), bound("d_tau_y"), bound("d_tau_z")],
        }
    }

    fn run(&mut self, steps: u64) -> Duration {
        let h_ticks = fmu_plant::physics::TICKS_PER_SECOND / 1000;
        let started = Instant::now();
        for k in 0..steps {
            let t = k as f64 * H;
            let jets = self.reference.at(t);
            let x = *self.plant.state();
            let sample = hosmdo_control::Sample {
                attitude: [x[0], x[1], x[2]],
                body_rates: [x[3], x[4], x[5]],
                torque: [x[6], x[7], x[8]],
                reference: jets.map(|j| hosmdo_control::AxisReference {
                    angle: j[0],
                    d1: j[1],
                    d2: j[2],
                    d3: j[3],
                }),
            };
            let u = self.controller.update(&sample, t, H, &mut []).unwrap().u;
            self.plant
                .step(k as i64 * h_ticks, h_ticks, u, self.d_tau)
                .unwrap();
        }
        started.elapsed()
    }
}

fn coupled_step(c: &mut Criterion) {
    let path = ssp();
    assert!(
        path.is_file(),
        "{} is missing: run `cargo xtask dist` first",
        path.display()
    );
    ssprun::fmu_log::install(true);
    let mut group = c.benchmark_group("1000 coupled steps of 1 ms");
    group.sample_size(20);
    group.bench_function("ssprun", |b| {
        b.iter_custom(|iters| {
            let system = System::load(&path, &[], &[]).unwrap();
            let settings = Settings {
                stop: Some((iters * STEPS) as f64 * H),
                step: Some(H),
                ..Settings::default()
            };
            let mut sim = Simulation::new(system, &settings, Algorithm::GaussSeidel).unwrap();
            let started = Instant::now();
            sim.run(&mut NoRecorder, None, None).unwrap();
            started.elapsed()
        })
    });
    group.bench_function("hand-written loop (floor)", |b| {
        b.iter_custom(|iters| {
            let system = System::load(&path, &[], &[]).unwrap();
            Floor::new(&system).run(iters * STEPS)
        })
    });
    group.bench_function("crates called directly", |b| {
        b.iter_custom(|iters| {
            let system = System::load(&path, &[], &[]).unwrap();
            Direct::new(&system).run(iters * STEPS)
        })
    });
    group.finish();
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    coupled_step(&mut c);
    c.final_summary();
}
