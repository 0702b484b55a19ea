//! The GUID of the committed model description, built into the binary (`FMU_GUID`).

include!("../fmi2-export/build/committed_guid.rs");

fn main() {
    emit_committed_guid("QuadrotorRotorPlant");
}
