//! The C library's part of `cargo xtask dist`: builds `hosmdo-capi` (static and shared
//! library), generates its header with cbindgen into `target/include/`, and writes the
//! archive `target/dist/hosmdo-capi-<version>-<os>-<arch>.zip` with both libraries, the
//! header, the C example and `docs/c-api.md`.
//!
//! The header must equal the committed `hosmdo-capi/include/hosmdo_capi.h` (the copy
//! reviewed in diffs); `UPDATE_HEADER=1 cargo test -p hosmdo-capi --test header` rewrites it.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use crate::{cargo_build_to_ship, read, Metadata};

const CRATE: &str = "hosmdo-capi";
const HEADER: &str = "hosmdo_capi.h";

/// Builds and packages the C library; returns the archive's path.
pub fn dist(meta: &Metadata) -> Result<PathBuf, String> {
    let status = cargo_build_to_ship(&meta.workspace_root)
        .args(["--release", "--lib", "-p", CRATE])
        .status()
        .map_err(|e| format!("cannot run cargo build: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build --release -p {CRATE} failed"));
    }
    let crate_dir = meta.workspace_root.join(CRATE);
    let header = generate_header(&crate_dir)?;
    let committed_path = crate_dir.join("include").join(HEADER);
    if read(&committed_path)? != header {
        return Err(format!(
            "{} differs from what cbindgen generates: review the API change, then run \
             UPDATE_HEADER=1 cargo test -p {CRATE} --test header",
            committed_path.display()
        ));
    }
    let include_dir = meta.target_directory.join("include");
    std::fs::create_dir_all(&include_dir).map_err(|e| format!("{}: {e}", include_dir.display()))?;
    let header_path = include_dir.join(HEADER);
    std::fs::write(&header_path, &header).map_err(|e| format!("{}: {e}", header_path.display()))?;
    println!("wrote {}", header_path.display());

    let release = meta.target_directory.join("release");
    let lib = |name: &str| -> Result<Vec<u8>, String> {
        let p = release.join(name);
        std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))
    };
    let version = env!("CARGO_PKG_VERSION");
    let name = format!(
        "hosmdo-capi-{version}-{}-{}",
        std::env::consts::OS,
        std::env::consts::ARCH
    );
    let entries: Vec<(String, Vec<u8>, u32)> = vec![
        (format!("include/{HEADER}"), header.into_bytes(), 0o644),
        (
            "lib/libhosmdo_capi.a".into(),
            lib("libhosmdo_capi.a")?,
            0o644,
        ),
        (
            "lib/libhosmdo_capi.so".into(),
            lib("libhosmdo_capi.so")?,
            0o755,
        ),
        (
            "doc/c-api.md".into(),
            read(&meta.workspace_root.join("docs").join("c-api.md"))?.into_bytes(),
            0o644,
        ),
        (
            "examples/paper_scenario.c".into(),
            read(&crate_dir.join("c").join("paper_scenario.c"))?.into_bytes(),
            0o644,
        ),
    ];
    let dist_dir = meta.target_directory.join("dist");
    std::fs::create_dir_all(&dist_dir).map_err(|e| format!("{}: {e}", dist_dir.display()))?;
    let zip_path = dist_dir.join(format!("{name}.zip"));
    write_zip(&zip_path, &name, &entries)?;
    Ok(zip_path)
}

/// The header as cbindgen generates it from the crate, configured by its `cbindgen.toml`.
fn generate_header(crate_dir: &Path) -> Result<String, String> {
    let config = cbindgen::Config::from_file(crate_dir.join("cbindgen.toml"))?;
    let bindings =
        cbindgen::generate_with_config(crate_dir, config).map_err(|e| format!("cbindgen: {e}"))?;
    let mut out = Vec::new();
    bindings.write(&mut out);
    String::from_utf8(out).map_err(|e| format!("cbindgen wrote non-UTF-8: {e}"))
}

fn write_zip(path: &Path, root: &str, entries: &[(String, Vec<u8>, u32)]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let file = std::fs::File::create(path).map_err(|e| err(&e))?;
    let mut zip = zip::ZipWriter::new(file);
    // A fixed timestamp keeps the archive reproducible.
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    for (name, data, mode) in entries {
        zip.start_file(format!("{root}/{name}"), opts.unix_permissions(*mode))
            .map_err(|e| err(&e))?;
        zip.write_all(data).map_err(|e| err(&e))?;
    }
    zip.finish().map_err(|e| err(&e))?;
    Ok(())
}
