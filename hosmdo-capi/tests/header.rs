//! The committed header `include/hosmdo_capi.h` is what cbindgen makes of the source today:
//! an API change that is not reflected there fails here, so the header is reviewed like code.
//! `UPDATE_HEADER=1 cargo test -p hosmdo-capi --test header` rewrites it.

use std::path::Path;

#[test]
fn committed_header_is_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::generate_with_config(dir, config).expect("cbindgen failed");
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    let generated = String::from_utf8(generated).expect("UTF-8 header");
    let committed_path = dir.join("include").join("hosmdo_capi.h");
    if std::env::var_os("UPDATE_HEADER").is_some() {
        std::fs::write(&committed_path, &generated).expect("write the header");
        return;
    }
    let committed = std::fs::read_to_string(&committed_path).unwrap_or_default();
    if committed != generated {
        let line = committed
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .unwrap_or_else(|| committed.lines().count().min(generated.lines().count()));
        panic!(
            "{} is not what cbindgen generates from the source (first difference at line {}).\n\
             Review the API change, then run: UPDATE_HEADER=1 cargo test -p hosmdo-capi --test header",
            committed_path.display(),
            line + 1
        );
    }
}
