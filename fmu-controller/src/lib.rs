//! `HosmdoAttitudeController`: the HOSMDO attitude controller of `hosmdo-control` as an FMI 2.0
//! co-simulation FMU. [`fmu`] is the variable table, the sampling rules and the glue to the
//! FMI layer; the control law itself lives in the `hosmdo-control` crate.

pub mod fmu;

fmi2_export::export_fmu!(fmu::ControllerFmu);
