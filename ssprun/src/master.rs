//! The fixed-step master: the exchange plan ordered from the declared output dependencies,
//! the FMU instances (through the `fmi` crate), initialization and the stepping loop.
//!
//! Everything the loop touches is sized before it starts: value buffers, the value-reference
//! arrays of every get and set call, the scratch arrays inputs are gathered into. The loop
//! itself allocates nothing, locks nothing and prints nothing (unless an FMU logs).

use std::collections::HashMap;
use std::ffi::CString;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS};
use fmi::fmi2::Fmi2Error;

use crate::error::{Error, FmuFailure};
use crate::fmu_log;
use crate::model_description::{Causality, Storage};
use crate::pacing::Pacer;
use crate::system::{System, Value, VarRef};

/// How inputs get their values at each communication point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algorithm {
    /// Outputs are read and inputs set in the order the outputs' declared dependencies
    /// require, so a direct feed-through reaches its consumer at the same point.
    GaussSeidel,
    /// Every input gets the outputs read right after the previous step.
    Jacobi,
}

/// Start, stop and communication step; `None` takes the SSD's (or the FMUs') default.
#[derive(Clone, Debug, Default)]
pub struct Settings {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
    /// The signals to record (`component.variable`); `None`: every output.
    pub signals: Option<Vec<String>>,
    /// Whether anything is recorded at all (without it only connected outputs are read).
    pub record: bool,
    /// `(component.variable, bound)`: the run stops at the first point where the variable's
    /// magnitude exceeds the bound or is not finite ([`Error::Limit`]).
    pub limits: Vec<(String, f64)>,
}

/// The communication points: t_k = t_0 + k h for k < n, t_n = the stop time exactly. When
/// the interval is no whole number of steps the last step is the remainder.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeGrid {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub steps: u64,
    last_step: f64,
}

impl TimeGrid {
    pub fn new(start: f64, stop: f64, step: f64) -> Result<TimeGrid, Error> {
        if !(step > 0.0 && step.is_finite()) {
            return Err(Error::Usage(format!(
                "the step must be positive, not {step}"
            )));
        }
        if !(stop >= start && start.is_finite() && stop.is_finite()) {
            return Err(Error::Usage(format!(
                "the stop time {stop} precedes the start time {start}"
            )));
        }
        let ratio = (stop - start) / step;
        let whole = ratio.round();
        // A ratio within rounding error of a whole number is that number: 50 / 1e-4 is
        // 500000, not 500001 steps with a sliver at the end.
        let (steps, last_step) = if (ratio - whole).abs() <= 1e-9 * whole.max(1.0) {
            (whole as u64, step)
        } else {
            let n = ratio.ceil() as u64;
            (n, stop - (start + (n - 1) as f64 * step))
        };
        Ok(TimeGrid {
            start,
            stop,
            step,
            steps,
            last_step,
        })
    }

    /// t_k.
    pub fn time(&self, k: u64) -> f64 {
        if k >= self.steps {
            self.stop
        } else {
            self.start + k as f64 * self.step
        }
    }

    /// The size of the step from t_k.
    pub fn step_size(&self, k: u64) -> f64 {
        if k + 1 == self.steps {
            self.last_step
        } else {
            self.step
        }
    }
}

/// The current values of every variable the master reads, by storage type.
#[derive(Debug, Default)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    /// `fmi2Boolean`.
    pub booleans: Vec<i32>,
}

/// Where a read variable's value is kept.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slot {
    pub storage: Storage,
    pub index: usize,
}

impl Values {
    /// The value in `slot` as f64 (Booleans as 0 or 1), for recording.
    pub fn get(&self, slot: Slot) -> f64 {
        match slot.storage {
            Storage::Real => self.reals[slot.index],
            Storage::Integer => f64::from(self.integers[slot.index]),
            Storage::Boolean => f64::from(self.booleans[slot.index]),
            Storage::String => f64::NAN,
        }
    }
}

/// Reads variables of one component and type into a contiguous range of the value buffer.
#[derive(Debug)]
struct GetBatch {
    component: usize,
    storage: Storage,
    vrs: Vec<u32>,
    start: usize,
}

/// Sets inputs of one component and type from the slots of their sources.
#[derive(Debug)]
struct SetBatch {
    component: usize,
    storage: Storage,
    vrs: Vec<u32>,
    sources: Vec<usize>,
    reals: Vec<f64>,
    integers: Vec<i32>,
}

#[derive(Debug)]
enum Action {
    Get(GetBatch),
    Set(SetBatch),
}

/// The calls of one exchange, in order.
#[derive(Debug, Default)]
struct Exchange(Vec<Action>);

/// The exchanges of both algorithms and the slot of every read variable.
#[derive(Debug)]
struct Plan {
    /// In dependency order; `Err` names the algebraic loop.
    gauss_seidel: Result<Exchange, String>,
    get_all: Exchange,
    set_all: Exchange,
    slots: HashMap<VarRef, Slot>,
    sizes: [usize; 3],
}

const STORAGES: [Storage; 3] = [Storage::Real, Storage::Integer, Storage::Boolean];

fn storage_index(s: Storage) -> usize {
    match s {
        Storage::Real => 0,
        Storage::Integer => 1,
        Storage::Boolean | Storage::String => 2,
    }
}

impl Plan {
    /// `record`: variables read at every point besides the connected outputs.
    fn build(system: &System, record: &[VarRef]) -> Plan {
        let n = system.components.len();
        let mut reads: Vec<Vec<usize>> = vec![Vec::new(); n];
        let mut add_read = |v: VarRef| {
            if !reads[v.0].contains(&v.1) {
                reads[v.0].push(v.1);
            }
        };
        for l in &system.links {
            add_read(l.from);
        }
        for &v in record {
            add_read(v);
        }
        let source_of: HashMap<VarRef, VarRef> =
            system.links.iter().map(|l| (l.to, l.from)).collect();
        // What each read variable waits for: the connected inputs it depends on directly.
        let waits: HashMap<VarRef, Vec<VarRef>> = reads
            .iter()
            .enumerate()
            .flat_map(|(c, vs)| vs.iter().map(move |&v| (c, v)))
            .map(|(c, v)| {
                let md = &system.components[c].md;
                let deps = if md.variables[v].causality == Causality::Output {
                    md.output_dependencies(v)
                } else {
                    (0..md.variables.len()).collect()
                };
                let connected = deps
                    .into_iter()
                    .map(|i| (c, i))
                    .filter(|i| source_of.contains_key(i));
                ((c, v), connected.collect())
            })
            .collect();

        // Waves: read what no unset input blocks, then set what has its source read.
        let mut read_wave: HashMap<VarRef, usize> = HashMap::new();
        let mut set_wave: HashMap<VarRef, usize> = HashMap::new();
        let all_reads: Vec<VarRef> = reads
            .iter()
            .enumerate()
            .flat_map(|(c, vs)| vs.iter().map(move |&v| (c, v)))
            .collect();
        let inputs: Vec<VarRef> = system.links.iter().map(|l| l.to).collect();
        let mut wave = 0;
        let mut stuck = false;
        while read_wave.len() < all_reads.len() || set_wave.len() < inputs.len() {
            let mut progress = false;
            for &v in &all_reads {
                if !read_wave.contains_key(&v) && waits[&v].iter().all(|i| set_wave.contains_key(i))
                {
                    read_wave.insert(v, wave);
                    progress = true;
                }
            }
            for &i in &inputs {
                if !set_wave.contains_key(&i) && read_wave.contains_key(&source_of[&i]) {
                    set_wave.insert(i, wave);
                    progress = true;
                }
            }
            if !progress {
                stuck = true;
                break;
            }
            wave += 1;
        }
        let loop_text = stuck.then(|| {
            let start = *all_reads
                .iter()
                .find(|v| !read_wave.contains_key(v))
                .expect("a blocked read");
            describe_loop(system, start, &waits, &source_of, &set_wave)
        });
        let wave_of = |v: &VarRef| if stuck { 0 } else { read_wave[v] };

        // Slots: per component and type contiguous, ordered by wave, so that every batch of
        // a wave and every component's whole set of reads is one range.
        let mut slots = HashMap::new();
        let mut sizes = [0usize; 3];
        let mut ranges: HashMap<(usize, usize), (usize, usize)> = HashMap::new();
        for (c, vs) in reads.iter().enumerate() {
            for s in STORAGES {
                let si = storage_index(s);
                let mut mine: Vec<usize> = vs
                    .iter()
                    .copied()
                    .filter(|&v| system.components[c].md.variables[v].var_type.storage() == s)
                    .collect();
                mine.sort_by_key(|&v| (wave_of(&(c, v)), v));
                let first = sizes[si];
                for v in mine {
                    slots.insert(
                        (c, v),
                        Slot {
                            storage: s,
                            index: sizes[si],
                        },
                    );
                    sizes[si] += 1;
                }
                ranges.insert((c, si), (first, sizes[si]));
            }
        }
        let vr = |v: VarRef| system.variable(v).value_reference;
        let get_batch = |c: usize, s: Storage, vars: &[usize]| -> Option<Action> {
            let first = vars.first()?;
            Some(Action::Get(GetBatch {
                component: c,
                storage: s,
                vrs: vars.iter().map(|&v| vr((c, v))).collect(),
                start: slots[&(c, *first)].index,
            }))
        };
        let set_batch = |c: usize, s: Storage, ins: &[usize]| -> Option<Action> {
            if ins.is_empty() {
                return None;
            }
            let sources: Vec<usize> = ins
                .iter()
                .map(|&i| slots[&source_of[&(c, i)]].index)
                .collect();
            let len = sources.len();
            Some(Action::Set(SetBatch {
                component: c,
                storage: s,
                vrs: ins.iter().map(|&i| vr((c, i))).collect(),
                sources,
                reals: vec![0.0; if s == Storage::Real { len } else { 0 }],
                integers: vec![0; if s == Storage::Real { 0 } else { len }],
            }))
        };
        let of_storage = |c: usize, s: Storage, v: &usize| {
            system.components[c].md.variables[*v].var_type.storage() == s
        };
        let sorted_inputs =
            |c: usize, s: Storage, filter: &dyn Fn(&VarRef) -> bool| -> Vec<usize> {
                let mut v: Vec<usize> = inputs
                    .iter()
                    .filter(|i| i.0 == c && filter(i))
                    .map(|i| i.1)
                    .filter(|i| of_storage(c, s, i))
                    .collect();
                v.sort_unstable();
                v
            };
        let gauss_seidel = match loop_text {
            Some(text) => Err(text),
            None => {
                let mut actions = Vec::new();
                for w in 0..wave {
                    for (c, vs) in reads.iter().enumerate() {
                        for s in STORAGES {
                            let mut mine: Vec<usize> = vs
                                .iter()
                                .copied()
                                .filter(|v| of_storage(c, s, v) && read_wave[&(c, *v)] == w)
                                .collect();
                            mine.sort_by_key(|&v| slots[&(c, v)].index);
                            actions.extend(get_batch(c, s, &mine));
                        }
                    }
                    for c in 0..n {
                        for s in STORAGES {
                            let ins = sorted_inputs(c, s, &|i| set_wave[i] == w);
                            actions.extend(set_batch(c, s, &ins));
                        }
                    }
                }
                Ok(Exchange(actions))
            }
        };
        let mut get_all = Vec::new();
        let mut set_all = Vec::new();
        for (c, vs) in reads.iter().enumerate() {
            for s in STORAGES {
                let mut mine: Vec<usize> =
                    vs.iter().copied().filter(|v| of_storage(c, s, v)).collect();
                mine.sort_by_key(|&v| slots[&(c, v)].index);
                get_all.extend(get_batch(c, s, &mine));
                set_all.extend(set_batch(c, s, &sorted_inputs(c, s, &|_| true)));
            }
        }
        Plan {
            gauss_seidel,
            get_all: Exchange(get_all),
            set_all: Exchange(set_all),
            slots,
            sizes,
        }
    }
}

/// The algebraic loop of the system, named in data-flow order, if it has one.
pub fn algebraic_loop(system: &System) -> Option<String> {
    Plan::build(system, &[]).gauss_seidel.err()
}

/// Names the loop through `start` in data-flow order: `a.y -> b.u -> b.z -> a.x -> a.y`.
fn describe_loop(
    system: &System,
    start: VarRef,
    waits: &HashMap<VarRef, Vec<VarRef>>,
    source_of: &HashMap<VarRef, VarRef>,
    set_wave: &HashMap<VarRef, usize>,
) -> String {
    // Follow "is waiting for" from a blocked read until a variable repeats.
    let mut path: Vec<VarRef> = Vec::new();
    let mut at = start;
    loop {
        if let Some(pos) = path.iter().position(|&v| v == at) {
            let mut cycle: Vec<VarRef> = path[pos..].to_vec();
            cycle.reverse();
            cycle.push(cycle[0]);
            let names: Vec<String> = cycle.iter().map(|&v| system.var_name(v)).collect();
            return names.join(" -> ");
        }
        path.push(at);
        // An unset input waits for its source; anything else for an unset input it reads.
        at = match source_of.get(&at) {
            Some(&src) if system.variable(at).causality == Causality::Input => src,
            _ => *waits[&at]
                .iter()
                .find(|i| !set_wave.contains_key(i))
                .expect("a blocked read waits for an unset input"),
        };
    }
}

/// A failed call inside the loop, formatted into an [`FmuFailure`] once the loop has ended.
#[derive(Clone, Copy, Debug)]
struct CallFailure {
    component: usize,
    call: &'static str,
    time: f64,
    status: &'static str,
}

fn status_name(e: &Fmi2Error) -> &'static str {
    match e {
        Fmi2Error::Discard => "fmi2Discard",
        Fmi2Error::Error => "fmi2Error",
        Fmi2Error::Fatal => "fmi2Fatal",
        _ => "an invalid status",
    }
}

impl Exchange {
    fn run(
        &mut self,
        instances: &mut [InstanceCS],
        values: &mut Values,
        time: f64,
    ) -> Result<(), CallFailure> {
        for action in &mut self.0 {
            let (component, call, result) = match action {
                Action::Get(g) => {
                    let inst = &mut instances[g.component];
                    let end = g.start + g.vrs.len();
                    let (call, r) = match g.storage {
                        Storage::Real => (
                            "fmi2GetReal",
                            inst.get_real(&g.vrs, &mut values.reals[g.start..end]),
                        ),
                        Storage::Integer => (
                            "fmi2GetInteger",
                            inst.get_integer(&g.vrs, &mut values.integers[g.start..end]),
                        ),
                        _ => (
                            "fmi2GetBoolean",
                            inst.get_boolean(&g.vrs, &mut values.booleans[g.start..end]),
                        ),
                    };
                    (g.component, call, r)
                }
                Action::Set(s) => {
                    let inst = &mut instances[s.component];
                    let (call, r) = match s.storage {
                        Storage::Real => {
                            for (x, &src) in s.reals.iter_mut().zip(&s.sources) {
                                *x = values.reals[src];
                            }
                            ("fmi2SetReal", inst.set_real(&s.vrs, &s.reals))
                        }
                        Storage::Integer => {
                            for (x, &src) in s.integers.iter_mut().zip(&s.sources) {
                                *x = values.integers[src];
                            }
                            ("fmi2SetInteger", inst.set_integer(&s.vrs, &s.integers))
                        }
                        _ => {
                            for (x, &src) in s.integers.iter_mut().zip(&s.sources) {
                                *x = values.booleans[src];
                            }
                            ("fmi2SetBoolean", inst.set_boolean(&s.vrs, &s.integers))
                        }
                    };
                    (s.component, call, r)
                }
            };
            if let Err(e) = result {
                return Err(CallFailure {
                    component,
                    call,
                    time,
                    status: status_name(&e),
                });
            }
        }
        Ok(())
    }
}

/// Receives the recorded signals at every communication point.
pub trait Recorder {
    fn row(&mut self, time: f64, values: &Values) -> std::io::Result<()>;
}

/// Records nothing (a run timed alone).
pub struct NoRecorder;

impl Recorder for NoRecorder {
    fn row(&mut self, _: f64, _: &Values) -> std::io::Result<()> {
        Ok(())
    }
}

/// A system instantiated and initialized, ready to run from t_0.
pub struct Simulation {
    // Dropped first: every instance is freed before its FMU's folder is removed.
    instances: Vec<InstanceCS>,
    system: System,
    plan: Plan,
    values: Values,
    grid: TimeGrid,
    algorithm: Algorithm,
    recorded: Vec<(String, Slot)>,
    limits: Vec<Limit>,
}

/// A magnitude bound on a read variable.
#[derive(Debug)]
struct Limit {
    name: String,
    slot: Slot,
    bound: f64,
}

impl Simulation {
    /// Checks the system, orders it, instantiates every FMU, sets the bindings and
    /// initializes (each FMU: instantiate, setup experiment, set, enter and exit
    /// initialization mode, in component order).
    pub fn new(
        system: System,
        settings: &Settings,
        algorithm: Algorithm,
    ) -> Result<Simulation, Error> {
        let blocking: Vec<String> = system
            .findings
            .iter()
            .filter(|f| f.blocking)
            .map(|f| f.to_string())
            .collect();
        if !blocking.is_empty() {
            return Err(Error::Model(blocking.join("\n")));
        }
        let grid = experiment(&system, settings)?;
        let record: Vec<VarRef> = match (&settings.signals, settings.record) {
            (_, false) => Vec::new(),
            (None, true) => system.all_outputs(),
            (Some(list), true) => {
                let mut out = Vec::new();
                for name in list {
                    let v = system
                        .find(name)
                        .map_err(|m| Error::Usage(format!("--signals: {m}")))?;
                    if system.variable(v).var_type.storage() == Storage::String {
                        return Err(Error::Usage(format!(
                            "--signals: {name} is a String, which is not recorded"
                        )));
                    }
                    out.push(v);
                }
                out
            }
        };
        let mut limited = Vec::new();
        for (name, bound) in &settings.limits {
            let v = system
                .find(name)
                .map_err(|m| Error::Usage(format!("--limit: {m}")))?;
            if system.variable(v).var_type.storage() == Storage::String {
                return Err(Error::Usage(format!(
                    "--limit: {name} is a String, which has no magnitude"
                )));
            }
            if bound.is_nan() || *bound < 0.0 {
                return Err(Error::Usage(format!(
                    "--limit {name}={bound}: the bound must be a number >= 0"
                )));
            }
            limited.push((name.clone(), v, *bound));
        }
        let reads: Vec<VarRef> = record
            .iter()
            .copied()
            .chain(limited.iter().map(|l| l.1))
            .collect();
        let plan = Plan::build(&system, &reads);
        if algorithm == Algorithm::GaussSeidel {
            if let Err(cycle) = &plan.gauss_seidel {
                return Err(Error::Model(format!(
                    "algebraic loop: {cycle} (every output on it depends directly on the input before it); \
                     --algorithm jacobi breaks it with a one-step delay"
                )));
            }
        }
        let values = Values {
            reals: vec![0.0; plan.sizes[0]],
            integers: vec![0; plan.sizes[1]],
            booleans: vec![0; plan.sizes[2]],
        };
        let recorded = record
            .iter()
            .map(|&v| (system.var_name(v), plan.slots[&v]))
            .collect();
        let limits = limited
            .into_iter()
            .map(|(name, v, bound)| Limit {
                name,
                slot: plan.slots[&v],
                bound,
            })
            .collect();
        let instances = initialize(&system, &grid)?;
        Ok(Simulation {
            instances,
            system,
            plan,
            values,
            grid,
            algorithm,
            recorded,
            limits,
        })
    }

    pub fn grid(&self) -> &TimeGrid {
        &self.grid
    }

    pub fn system(&self) -> &System {
        &self.system
    }

    /// The recorded signals (`component.variable`) and their slots, in column order.
    pub fn recorded(&self) -> &[(String, Slot)] {
        &self.recorded
    }

    pub fn component_names(&self) -> Vec<String> {
        self.system
            .components
            .iter()
            .map(|c| c.name.clone())
            .collect()
    }

    /// Runs from t_0 to the stop time: at every point t_k the exchange, a row for the
    /// recorder, then every FMU's `fmi2DoStep(t_k, h)` in component order. `pacer` paces
    /// the points and keeps the latencies; `progress` receives the number of steps done.
    pub fn run(
        &mut self,
        recorder: &mut dyn Recorder,
        mut pacer: Option<&mut Pacer>,
        progress: Option<&AtomicU64>,
    ) -> Result<(), Error> {
        if let Some(p) = pacer.as_deref_mut() {
            p.start();
        }
        let result = self.step_all(recorder, &mut pacer, progress);
        match result {
            Ok(()) => Ok(()),
            Err(StepError::Call(f)) => Err(self.failure(f)),
            Err(StepError::Record(e)) => Err(Error::Io(format!("writing the output: {e}"))),
            Err(StepError::Limit { index, value, time }) => {
                let l = &self.limits[index];
                Err(Error::Limit(format!(
                    "{} = {value} exceeds the limit {} at t = {time} s",
                    l.name, l.bound
                )))
            }
        }
    }

    fn step_all(
        &mut self,
        recorder: &mut dyn Recorder,
        pacer: &mut Option<&mut Pacer>,
        progress: Option<&AtomicU64>,
    ) -> Result<(), StepError> {
        let grid = self.grid;
        let instances = &mut self.instances;
        let values = &mut self.values;
        let plan = &mut self.plan;
        for k in 0..=grid.steps {
            let t = grid.time(k);
            let started = pacer.as_deref_mut().map(|p| p.wait_for(t - grid.start));
            match (self.algorithm, &mut plan.gauss_seidel) {
                (Algorithm::GaussSeidel, Ok(order)) => order.run(instances, values, t)?,
                // At t_0 Jacobi starts from the initial outputs, fed through in dependency
                // order when there is no loop (as libcosim's initialization leaves them).
                (Algorithm::Jacobi, Ok(order)) if k == 0 => order.run(instances, values, t)?,
                (Algorithm::Jacobi, Err(_)) if k == 0 => {
                    plan.get_all.run(instances, values, t)?;
                    plan.set_all.run(instances, values, t)?;
                    plan.get_all.run(instances, values, t)?;
                }
                _ => plan.get_all.run(instances, values, t)?,
            }
            recorder.row(t, values).map_err(StepError::Record)?;
            for (index, l) in self.limits.iter().enumerate() {
                let value = values.get(l.slot);
                // A NaN is over any bound (and an infinity over every finite one).
                if value.is_nan() || value.abs() > l.bound {
                    return Err(StepError::Limit {
                        index,
                        value,
                        time: t,
                    });
                }
            }
            if k == grid.steps {
                break;
            }
            if self.algorithm == Algorithm::Jacobi {
                plan.set_all.run(instances, values, t)?;
            }
            let h = grid.step_size(k);
            for (c, inst) in instances.iter_mut().enumerate() {
                let fmu_started = pacer.is_some().then(Instant::now);
                if let Err(e) = inst.do_step(t, h, true) {
                    return Err(StepError::Call(CallFailure {
                        component: c,
                        call: "fmi2DoStep",
                        time: t,
                        status: status_name(&e),
                    }));
                }
                if let (Some(p), Some(s)) = (pacer.as_deref_mut(), fmu_started) {
                    p.record_do_step(s);
                }
            }
            if let (Some(p), Some(s)) = (pacer.as_deref_mut(), started) {
                p.record_step(s);
            }
            if let Some(done) = progress {
                done.store(k + 1, Ordering::Relaxed);
            }
        }
        Ok(())
    }

    fn failure(&self, f: CallFailure) -> Error {
        let instance = self.system.components[f.component].name.clone();
        Error::Fmu(FmuFailure {
            last_log: fmu_log::last_message(&instance),
            instance,
            call: f.call,
            time: f.time,
            status: f.status.to_string(),
        })
    }

    /// Terminates every instance (they are freed when the simulation is dropped).
    pub fn terminate(&mut self) -> Result<(), Error> {
        for (c, inst) in self.instances.iter_mut().enumerate() {
            if let Err(e) = inst.terminate() {
                return Err(call_failure(
                    &self.system,
                    c,
                    "fmi2Terminate",
                    self.grid.stop,
                    &e,
                ));
            }
        }
        Ok(())
    }
}

enum StepError {
    Call(CallFailure),
    Record(std::io::Error),
    Limit { index: usize, value: f64, time: f64 },
}

impl From<CallFailure> for StepError {
    fn from(f: CallFailure) -> StepError {
        StepError::Call(f)
    }
}

fn call_failure(system: &System, c: usize, call: &'static str, time: f64, e: &Fmi2Error) -> Error {
    let instance = system.components[c].name.clone();
    Error::Fmu(FmuFailure {
        last_log: fmu_log::last_message(&instance),
        instance,
        call,
        time,
        status: status_name(e).to_string(),
    })
}

/// Start, stop and step: the command line, else the SSD (with the OSP base step), else the
/// first FMU's default experiment that has one.
fn experiment(system: &System, s: &Settings) -> Result<TimeGrid, Error> {
    let e = system.structure.experiment;
    let md_default = |f: fn(&crate::model_description::DefaultExperiment) -> Option<f64>| {
        system
            .components
            .iter()
            .find_map(|c| f(&c.md.default_experiment))
    };
    let start = s
        .start
        .or(e.start_time)
        .or_else(|| md_default(|d| d.start_time))
        .unwrap_or(0.0);
    let stop = s
        .stop
        .or(e.stop_time)
        .or_else(|| md_default(|d| d.stop_time))
        .ok_or_else(|| {
            Error::Usage("no stop time: give --stop (neither the SSD nor an FMU has one)".into())
        })?;
    let step = s
        .step
        .or(e.base_step)
        .or_else(|| md_default(|d| d.step_size))
        .ok_or_else(|| {
            Error::Usage("no step: give --step (neither the SSD nor an FMU has one)".into())
        })?;
    TimeGrid::new(start, stop, step)
}

/// Instantiates and initializes every component with its bindings applied.
fn initialize(system: &System, grid: &TimeGrid) -> Result<Vec<InstanceCS>, Error> {
    let mut instances = Vec::with_capacity(system.components.len());
    for (c, comp) in system.components.iter().enumerate() {
        fmu_log::clear(&comp.name);
        let mut inst = comp
            .import
            .instantiate_cs(&comp.name, false, false)
            .map_err(|e| {
                Error::Fmu(FmuFailure {
                    instance: comp.name.clone(),
                    call: "fmi2Instantiate",
                    time: grid.start,
                    status: format!("no instance ({e})"),
                    last_log: fmu_log::last_message(&comp.name),
                })
            })?;
        let fail = |call, e: Fmi2Error| call_failure(system, c, call, grid.start, &e);
        inst.setup_experiment(None, grid.start, Some(grid.stop))
            .map_err(|e| fail("fmi2SetupExperiment", e))?;
        for a in system.assignments.iter().filter(|a| a.var.0 == c) {
            let vr = [system.variable(a.var).value_reference];
            let r = match &a.value {
                Value::Real(x) => inst.set_real(&vr, &[*x]).map(|_| ()),
                Value::Integer(i) => inst.set_integer(&vr, &[*i]).map(|_| ()),
                Value::Boolean(b) => inst.set_boolean(&vr, &[i32::from(*b)]).map(|_| ()),
                Value::String(s) => {
                    let s = CString::new(s.as_str()).map_err(|_| {
                        Error::Usage(format!(
                            "{}: a String with a NUL byte",
                            system.var_name(a.var)
                        ))
                    })?;
                    inst.set_string(&vr, &[s])
                }
            };
            r.map_err(|e| {
                let mut err = fail("fmi2Set", e);
                if let Error::Fmu(f) = &mut err {
                    f.status = format!(
                        "{} for {} = {} (from {})",
                        f.status,
                        system.var_name(a.var),
                        a.value,
                        a.origin
                    );
                }
                err
            })?;
        }
        inst.enter_initialization_mode()
            .map_err(|e| fail("fmi2EnterInitializationMode", e))?;
        inst.exit_initialization_mode()
            .map_err(|e| fail("fmi2ExitInitializationMode", e))?;
        instances.push(inst);
    }
    Ok(instances)
}

#[cfg(test)]
mod tests {
    use super::TimeGrid;

    #[test]
    fn the_last_point_is_the_stop_time() {
        let g = TimeGrid::new(0.0, 50.0, 1e-4).unwrap();
        assert_eq!(g.steps, 500_000);
        assert_eq!(g.time(g.steps), 50.0);
        assert_eq!(g.step_size(g.steps - 1), 1e-4);
        let g = TimeGrid::new(0.0, 1.0, 0.3).unwrap();
        assert_eq!(g.steps, 4);
        assert_eq!(g.time(3), 0.3 * 3.0);
        assert!((g.step_size(3) - (1.0 - 0.9)).abs() < 1e-15);
        assert_eq!(g.time(4), 1.0);
        assert_eq!(TimeGrid::new(0.0, 0.0, 1e-3).unwrap().steps, 0);
    }
}
