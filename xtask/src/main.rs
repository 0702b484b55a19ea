//! `cargo xtask dist`: builds every FMU crate of the workspace in release mode and writes
//! `target/fmu/<ModelName>.fmu` for each, then the system file `target/fmu/QuadrotorAttitudeLoop.ssp`
//! (ssp.rs), then the C library `hosmdo-capi`: `target/include/hosmdo_capi.h` and the archive
//! `target/dist/hosmdo-capi-*.zip` (capi.rs).
//!
//! `cargo xtask dist --debug` does the same with a debug build (overflow checks and debug
//! assertions on) into `target/fmu-debug/`, so the bad-call tests can run where arithmetic
//! overflow panics instead of wrapping (`FMU_DIR=target/fmu-debug pytest ...`).
//!
//! An FMU crate is any workspace package with `[package.metadata.fmu] model-name = "..."`;
//! its model description is `modelDescription/<ModelName>.xml` (generated from the crate's
//! variable table and checked by the crate's own test), its documentation fragment
//! `<crate>/doc/equations.html`. A new FMU crate needs nothing here.
//!
//! A plant crate that also declares `plant-loop = "<SystemName>"` gets its own closed loop,
//! `target/fmu/<SystemName>.ssp`: the system file above with that plant swapped in by
//! `scripts/swap_plant.py`, the tool users run on their own plants (docs/plant-contract.md).

mod capi;
mod docs;
mod md;
mod ssp;

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use serde::Deserialize;

#[derive(Deserialize)]
struct Metadata {
    packages: Vec<Package>,
    workspace_root: PathBuf,
    target_directory: PathBuf,
}

#[derive(Deserialize)]
struct Package {
    name: String,
    manifest_path: PathBuf,
    #[serde(default)]
    metadata: Option<serde_json::Value>,
}

/// Which cargo profile the FMU binaries come from.
#[derive(Clone, Copy)]
enum Profile {
    Release,
    Debug,
}

impl Profile {
    /// The folder under the target directory where cargo puts this profile's artifacts.
    fn target_subdir(self) -> &'static str {
        match self {
            Profile::Release => "release",
            Profile::Debug => "debug",
        }
    }

    /// Where the packaged FMUs go.
    fn out_subdir(self) -> &'static str {
        match self {
            Profile::Release => "fmu",
            Profile::Debug => "fmu-debug",
        }
    }
}

/// One FMU to package.
struct FmuCrate {
    package: String,
    model_name: String,
    dir: PathBuf,
    /// The system file of the closed loop around this plant, if it declares one.
    plant_loop: Option<String>,
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("dist") if args.len() == 1 => dist(Profile::Release),
        Some("dist") if args.len() == 2 && args[1] == "--debug" => dist(Profile::Debug),
        _ => {
            eprintln!(
                "usage: cargo xtask dist [--debug]\n\n  dist           build the FMU crates (release) and write target/fmu/<ModelName>.fmu\n  dist --debug   the same from a debug build (overflow checks on), into target/fmu-debug/"
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

/// `cargo build` for what we ship (the release FMUs, the C library): dependencies' panic
/// locations embed their source paths under the cargo home (`/home/me/.cargo/registry/src/..`),
/// and the workspace's own could embed the checkout's; both are remapped so that no binary we
/// ship names a folder of the machine that built it. Debug builds keep real paths for debugging.
/// RUSTFLAGS overrides `build.rustflags` from cargo's configuration, so flags set there are
/// not seen by these builds; flags set in RUSTFLAGS are kept.
fn cargo_build_to_ship(workspace_root: &Path) -> Command {
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")));
    let mut flags = std::env::var("RUSTFLAGS").unwrap_or_default();
    if let Some(home) = cargo_home {
        flags.push_str(&format!(" --remap-path-prefix={}=/cargo", home.display()));
    }
    flags.push_str(&format!(
        " --remap-path-prefix={}=.",
        workspace_root.display()
    ));
    let mut build = cargo();
    build.env_remove("CARGO_ENCODED_RUSTFLAGS");
    build.env("RUSTFLAGS", flags.trim());
    build.arg("build");
    build
}

fn metadata() -> Result<Metadata, String> {
    let out = cargo()
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .output()
        .map_err(|e| format!("cannot run cargo metadata: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    serde_json::from_slice(&out.stdout).map_err(|e| format!("cannot read cargo metadata: {e}"))
}

fn fmu_crates(meta: &Metadata) -> Vec<FmuCrate> {
    let mut v: Vec<FmuCrate> = meta
        .packages
        .iter()
        .filter_map(|p| {
            let fmu = p.metadata.as_ref()?.get("fmu")?;
            Some(FmuCrate {
                package: p.name.clone(),
                model_name: fmu.get("model-name")?.as_str()?.to_string(),
                dir: p.manifest_path.parent()?.to_path_buf(),
                plant_loop: fmu
                    .get("plant-loop")
                    .and_then(|v| v.as_str())
                    .map(str::to_string),
            })
        })
        .collect();
    v.sort_by(|a, b| a.model_name.cmp(&b.model_name));
    v
}

fn dist(profile: Profile) -> Result<(), String> {
    let meta = metadata()?;
    let crates = fmu_crates(&meta);
    if crates.is_empty() {
        return Err("no workspace package declares [package.metadata.fmu] model-name".into());
    }
    let mut build = match profile {
        Profile::Release => cargo_build_to_ship(&meta.workspace_root),
        Profile::Debug => {
            let mut build = cargo();
            build.arg("build");
            build
        }
    };
    build.arg("--lib");
    if let Profile::Release = profile {
        build.arg("--release");
    }
    for c in &crates {
        build.args(["-p", &c.package]);
    }
    let status = build
        .status()
        .map_err(|e| format!("cannot run cargo build: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build ({}) failed", profile.target_subdir()));
    }
    let out_dir = meta.target_directory.join(profile.out_subdir());
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    for c in &crates {
        let fmu = package(&meta, c, profile, &out_dir)?;
        println!("wrote {}", fmu.display());
    }
    let packaged: Vec<&str> = crates.iter().map(|c| c.model_name.as_str()).collect();
    let ssp = ssp::write(&meta.workspace_root, &out_dir, &packaged)?;
    println!("wrote {}", ssp.display());
    for c in &crates {
        if let Some(name) = &c.plant_loop {
            let plant_ssp = swap_plant(
                &meta,
                &out_dir.join(format!("{}.fmu", c.model_name)),
                &ssp,
                name,
            )?;
            println!("wrote {}", plant_ssp.display());
        }
    }
    let capi = capi::dist(&meta)?;
    println!("wrote {}", capi.display());
    Ok(())
}

/// `<out_dir>/<name>.ssp`: `base` with `plant` swapped in by scripts/swap_plant.py (python3).
fn swap_plant(meta: &Metadata, plant: &Path, base: &Path, name: &str) -> Result<PathBuf, String> {
    let out = base.with_file_name(format!("{name}.ssp"));
    let script = meta.workspace_root.join("scripts").join("swap_plant.py");
    let run = Command::new("python3")
        .arg(&script)
        .arg(plant)
        .arg(&out)
        .arg("--base")
        .arg(base)
        .output()
        .map_err(|e| format!("cannot run python3 {}: {e}", script.display()))?;
    if !run.status.success() {
        return Err(format!(
            "{} {}: {}",
            script.display(),
            plant.display(),
            String::from_utf8_lossy(&run.stderr).trim()
        ));
    }
    Ok(out)
}

fn read(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn package(
    meta: &Metadata,
    c: &FmuCrate,
    profile: Profile,
    out_dir: &Path,
) -> Result<PathBuf, String> {
    let xml_path = meta
        .workspace_root
        .join("modelDescription")
        .join(format!("{}.xml", c.model_name));
    let xml = read(&xml_path)?;
    let md = md::parse(&xml).map_err(|e| format!("{}: {e}", xml_path.display()))?;
    if md.model_name != c.model_name {
        return Err(format!(
            "{}: modelName is {}, but {} declares {}",
            xml_path.display(),
            md.model_name,
            c.package,
            c.model_name
        ));
    }
    let id = &md.co_simulation.model_identifier;
    let lib = meta
        .target_directory
        .join(profile.target_subdir())
        .join(format!("lib{}.so", c.package.replace('-', "_")));
    let binary = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    let equations = read(&c.dir.join("doc").join("equations.html")).unwrap_or_default();
    let html = docs::index_html(&md, &equations);

    let fmu_path = out_dir.join(format!("{}.fmu", c.model_name));
    let file =
        std::fs::File::create(&fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    // A fixed timestamp and fixed permissions keep the archive reproducible.
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{id}.so"), &binary),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    for (name, data) in entries {
        let o = if name.ends_with(".so") {
            opts.unix_permissions(0o755)
        } else {
            opts
        };
        zip.start_file(name.as_str(), o)
            .map_err(|e| format!("{}: {e}", fmu_path.display()))?;
        zip.write_all(data)
            .map_err(|e| format!("{}: {e}", fmu_path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", fmu_path.display()))?;
    Ok(fmu_path)
}
