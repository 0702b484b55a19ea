//! The `ssprun` command: `run`, `info` and `check` an SSP (docs/ssprun.md).

use std::io::{BufWriter, IsTerminal as _};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use clap::{Parser, Subcommand, ValueEnum};

use ssprun::csv::CsvRecorder;
use ssprun::master::{NoRecorder, Recorder};
use ssprun::npy::NpyRecorder;
use ssprun::pacing::Pacer;
use ssprun::{check, fmu_log, info, Algorithm, Error, Settings, Simulation, System};

/// Exit code of `check` when it finds something.
const FINDINGS: u8 = 1;

#[derive(Parser)]
#[command(
    name = "ssprun",
    version,
    about = "Run, describe and check SSP co-simulations of FMI 2.0 FMUs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the system with a fixed communication step.
    Run(RunArgs),
    /// Print the components, their variables, the connections and the parameter sets.
    Info {
        /// An .ssp archive or a bare .ssd file.
        file: PathBuf,
    },
    /// Report every defect, one per line; exit code 1 when there is any.
    Check {
        /// An .ssp archive or a bare .ssd file.
        file: PathBuf,
    },
}

#[derive(clap::Args)]
struct RunArgs {
    /// An .ssp archive or a bare .ssd file.
    file: PathBuf,
    /// Communication step (s); default: the SSD's osp:FixedStepAlgorithm baseStepSize.
    #[arg(long)]
    step: Option<f64>,
    /// Stop time (s); default: the SSD's DefaultExperiment.
    #[arg(long)]
    stop: Option<f64>,
    /// Start time (s); default: the SSD's DefaultExperiment, else 0.
    #[arg(long)]
    start: Option<f64>,
    #[arg(long, value_enum, default_value = "gauss-seidel")]
    algorithm: AlgorithmArg,
    /// Extra parameter set applied after the SSP's: FILE (names COMPONENT.VARIABLE) or
    /// COMPONENT=FILE (names as in that component's FMU); repeatable.
    #[arg(long = "ssv", value_name = "[COMPONENT=]FILE")]
    ssv: Vec<String>,
    /// Override a binding: COMPONENT.VARIABLE=VALUE, Enumerations by item name; repeatable.
    #[arg(long = "set", value_name = "C.V=VALUE")]
    set: Vec<String>,
    /// Write the recorded signals here: CSV, or a NumPy structured array if the name ends in
    /// .npy (nothing is written without it).
    #[arg(long, value_name = "FILE.csv|FILE.npy")]
    output: Option<PathBuf>,
    /// Comma-separated COMPONENT.VARIABLE list to record; default: every output.
    #[arg(long, value_delimiter = ',', value_name = "LIST")]
    signals: Option<Vec<String>>,
    /// Stop the run (exit code 6) at the first point where |COMPONENT.VARIABLE| exceeds BOUND
    /// or is not finite; repeatable.
    #[arg(long = "limit", value_name = "C.V=BOUND")]
    limit: Vec<String>,
    /// Pace the communication points against the wall clock, FACTOR times real time (default 1).
    #[arg(long, value_name = "FACTOR", num_args = 0..=1, default_missing_value = "1")]
    realtime: Option<f64>,
    /// Print nothing but errors.
    #[arg(long)]
    quiet: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum AlgorithmArg {
    GaussSeidel,
    Jacobi,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let outcome = match cli.command {
        Command::Run(args) => run(args),
        Command::Info { file } => {
            fmu_log::install(false);
            System::load(&file, &[], &[]).map(|s| {
                print!("{}", info::describe(&s));
                ExitCode::SUCCESS
            })
        }
        Command::Check { file } => {
            fmu_log::install(false);
            System::load(&file, &[], &[]).map(|s| {
                let findings = check::check(&s);
                for f in &findings {
                    println!("{f}");
                }
                if findings.is_empty() {
                    println!("{}: no findings", file.display());
                    ExitCode::SUCCESS
                } else {
                    ExitCode::from(FINDINGS)
                }
            })
        }
    };
    outcome.unwrap_or_else(|e| {
        eprintln!("ssprun: {e}");
        ExitCode::from(e.exit_code() as u8)
    })
}

fn run(args: RunArgs) -> Result<ExitCode, Error> {
    fmu_log::install(!args.quiet);
    let loading = Instant::now();
    let system = System::load(&args.file, &args.ssv, &args.set)?;
    if !args.quiet {
        for f in system.findings.iter().filter(|f| !f.blocking) {
            eprintln!("ssprun: warning: {f}");
        }
    }
    let settings = Settings {
        start: args.start,
        stop: args.stop,
        step: args.step,
        signals: args.signals.clone(),
        record: args.output.is_some(),
        limits: args
            .limit
            .iter()
            .map(|l| parse_limit(l))
            .collect::<Result<_, _>>()?,
    };
    let algorithm = match args.algorithm {
        AlgorithmArg::GaussSeidel => Algorithm::GaussSeidel,
        AlgorithmArg::Jacobi => Algorithm::Jacobi,
    };
    let mut sim = Simulation::new(system, &settings, algorithm)?;
    let grid = *sim.grid();
    let mut output = match &args.output {
        Some(path) => {
            let file = std::fs::File::create(path)
                .map_err(|e| Error::Io(format!("{}: {e}", path.display())))?;
            let out = BufWriter::with_capacity(1 << 20, file);
            let npy = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("npy"));
            let rec = if npy {
                NpyRecorder::new(out, sim.recorded()).map(Output::Npy)
            } else {
                CsvRecorder::new(out, sim.recorded()).map(Output::Csv)
            };
            Some(rec.map_err(|e| Error::Io(format!("{}: {e}", path.display())))?)
        }
        None => None,
    };
    let mut pacer = args
        .realtime
        .map(|factor| Pacer::new(factor, grid.steps as usize, sim.component_names().len()));
    if let Some(f) = args.realtime {
        if !(f > 0.0 && f.is_finite()) {
            return Err(Error::Usage(format!(
                "--realtime {f}: the factor must be positive"
            )));
        }
    }
    let loaded = loading.elapsed();

    let stepping = Instant::now();
    let done = AtomicU64::new(0);
    let finished = AtomicBool::new(false);
    let show_progress = !args.quiet && std::io::stderr().is_terminal();
    let outcome = std::thread::scope(|scope| {
        if show_progress {
            scope.spawn(|| progress_bar(grid.steps, &done, &finished));
        }
        let recorder: &mut dyn Recorder = match output.as_mut() {
            Some(Output::Csv(r)) => r,
            Some(Output::Npy(r)) => r,
            None => &mut NoRecorder,
        };
        let r = sim.run(recorder, pacer.as_mut(), Some(&done));
        finished.store(true, Ordering::Relaxed);
        r
    });
    let stepped = stepping.elapsed();
    // Whatever happened, the rows written so far reach the file.
    let flushed = output.map(Output::finish).transpose();
    outcome?;
    flushed.map_err(|e| Error::Io(format!("writing the output: {e}")))?;
    sim.terminate()?;
    if !args.quiet {
        eprintln!(
            "ssprun: {} steps of {} s, {} to {} s: loading {:.3} s, stepping {:.3} s ({:.2} us per step)",
            grid.steps,
            grid.step,
            grid.start,
            grid.stop,
            loaded.as_secs_f64(),
            stepped.as_secs_f64(),
            stepped.as_secs_f64() * 1e6 / grid.steps.max(1) as f64
        );
    }
    if let Some(p) = &pacer {
        print!("{}", p.report(&sim.component_names()));
    }
    Ok(ExitCode::SUCCESS)
}

type File = BufWriter<std::fs::File>;

/// Where the recorded signals go.
enum Output {
    Csv(CsvRecorder<File>),
    Npy(NpyRecorder<File>),
}

impl Output {
    fn finish(self) -> std::io::Result<()> {
        match self {
            Output::Csv(r) => r.finish().map(drop),
            Output::Npy(r) => r.finish().map(drop),
        }
    }
}

/// `C.V=BOUND` of `--limit`.
fn parse_limit(text: &str) -> Result<(String, f64), Error> {
    let usage = || Error::Usage(format!("--limit {text}: expected COMPONENT.VARIABLE=BOUND"));
    let (name, bound) = text.rsplit_once('=').ok_or_else(usage)?;
    let bound: f64 = bound.trim().parse().map_err(|_| usage())?;
    Ok((name.trim().to_string(), bound))
}

/// A bar on stderr, shown once a run has lasted a second; the loop only stores a counter.
fn progress_bar(steps: u64, done: &AtomicU64, finished: &AtomicBool) {
    let begin = Instant::now();
    let mut bar: Option<indicatif::ProgressBar> = None;
    while !finished.load(Ordering::Relaxed) {
        std::thread::sleep(Duration::from_millis(100));
        if bar.is_none() && begin.elapsed() > Duration::from_secs(1) {
            let b = indicatif::ProgressBar::new(steps);
            if let Ok(style) =
                indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {eta} left")
            {
                b.set_style(style);
            }
            bar = Some(b);
        }
        if let Some(b) = &bar {
            b.set_position(done.load(Ordering::Relaxed));
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
}
