// Included by each FMU crate's build.rs (`include!("../fmi2-export/build/committed_guid.rs")`):
// reads the GUID of the committed `modelDescription/<model name>.xml` and hands it to the crate
// as the environment variable `FMU_GUID` (`guid: env!("FMU_GUID")` in its `ModelInfo`), so the
// binary knows its GUID without generating and hashing its description at run time. Cargo
// reruns the script when the file changes; the crate's `model_description` test checks that the
// GUID is the one the variable table generates.

/// The value of the `guid` attribute of `fmiModelDescription`, if the text has one.
fn guid_attribute(xml: &str) -> Option<&str> {
    let start = xml.find("<fmiModelDescription")?;
    let rest = &xml[start..];
    let end = rest.find('>')?;
    let tag = &rest[..end];
    let at = tag.find(" guid=\"")? + " guid=\"".len();
    let len = tag[at..].find('"')?;
    Some(&tag[at..at + len])
}

/// Emits `FMU_GUID` for the model named `model_name`; empty (with a warning) when its model
/// description is not committed yet: the `model_description` test then says what to run.
fn emit_committed_guid(model_name: &str) {
    let dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let path = std::path::Path::new(&dir)
        .join("../modelDescription")
        .join(format!("{model_name}.xml"));
    println!("cargo:rerun-if-changed={}", path.display());
    println!("cargo:rerun-if-changed=../fmi2-export/build/committed_guid.rs");
    let xml = std::fs::read_to_string(&path).unwrap_or_default();
    let guid = match guid_attribute(&xml) {
        Some(g) => g.to_string(),
        None => {
            println!(
                "cargo:warning={} has no GUID: run `UPDATE_MODEL_DESCRIPTION=1 cargo test -p <crate> model_description`",
                path.display()
            );
            String::new()
        }
    };
    println!("cargo:rustc-env=FMU_GUID={guid}");
}
