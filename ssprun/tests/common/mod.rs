//! Shared helpers: where the packaged SSP is, unpacked copies of it to break, the binary.

#![allow(dead_code)] // each test file uses its own subset

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The SSP `cargo xtask dist` writes (or the one in `$FMU_DIR`).
pub fn ssp_path() -> PathBuf {
    let dir = match std::env::var_os("FMU_DIR") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu"),
    };
    let p = dir.join("QuadrotorAttitudeLoop.ssp");
    assert!(
        p.is_file(),
        "{} is missing: run `cargo xtask dist` first",
        p.display()
    );
    p
}

/// The SSP unpacked into `dir`; returns the path of its bare `SystemStructure.ssd`.
pub fn unpack(dir: &Path) -> PathBuf {
    let file = std::fs::File::open(ssp_path()).unwrap();
    zip::ZipArchive::new(file).unwrap().extract(dir).unwrap();
    dir.join("SystemStructure.ssd")
}

/// Replaces `from` by `to` in a text file, failing when `from` is not there.
pub fn edit(path: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.contains(from), "{} has no {from:?}", path.display());
    std::fs::write(path, text.replacen(from, to, 1)).unwrap();
}

/// Rewrites `entry` inside the zip archive at `path` with `change` applied to its text.
pub fn edit_in_zip(path: &Path, entry: &str, change: impl Fn(&str) -> String) {
    let mut zin = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut files = Vec::new();
    for i in 0..zin.len() {
        let mut f = zin.by_index(i).unwrap();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        if f.name() == entry {
            bytes = change(std::str::from_utf8(&bytes).unwrap()).into_bytes();
        }
        files.push((f.name().to_string(), f.is_dir(), bytes));
    }
    let mut zout = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    for (name, is_dir, bytes) in files {
        if is_dir {
            zout.add_directory(name, options).unwrap();
        } else {
            zout.start_file(name, options).unwrap();
            zout.write_all(&bytes).unwrap();
        }
    }
    zout.finish().unwrap();
}

/// Runs `ssprun ARGS` and returns its output.
pub fn ssprun(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ssprun"))
        .args(args)
        .output()
        .expect("ssprun runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
