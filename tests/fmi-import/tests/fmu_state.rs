//! FMU state through the `fmi` crate: GetFMUstate / SetFMUstate rewind an instance exactly, and
//! a serialized state restores (in the same instance and in a fresh one) to the same
//! continuation, bit for bit.

mod common;

use common::{assert_same_outputs, assert_same_run, for_each_fmu, H};
use fmi::fmi2::instance::Common as _;
use fmi::traits::FmiStatus as _;

const STEPS: usize = 500;

#[test]
fn get_set_and_serialized_state_continue_identically() {
    for_each_fmu(|fmu| {
        let cs = fmu.md().co_simulation.as_ref().unwrap();
        assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
        assert_eq!(cs.can_serialize_fmu_state, Some(true));
        let names = fmu.real_outputs();
        // Non-default settings, so that the state has something to remember.
        let settings = fmu.alternative_settings();

        let mut sim = fmu.instantiate(&format!("{}-state", fmu.model_name()), false);
        sim.init(fmu, &settings, None);
        sim.run(STEPS, H);
        let t_saved = sim.t;
        let at_save = sim.outputs();
        let state = sim.inst.get_fmu_state().expect("get_fmu_state");
        let reference = sim.run(STEPS, H);

        // Rewind with SetFMUstate.
        sim.inst.set_fmu_state(&state).ok().expect("set_fmu_state");
        sim.t = t_saved;
        assert_same_outputs(
            "outputs right after set_fmu_state",
            &at_save,
            &sim.outputs(),
            &names,
        );
        let rerun = sim.run(STEPS, H);
        assert_same_run(
            "continuation after set_fmu_state",
            &reference,
            &rerun,
            &names,
        );

        // Serialize, deserialize, set: the same continuation again.
        let bytes = sim
            .inst
            .serialize_fmu_state(&state)
            .expect("serialize_fmu_state");
        assert!(!bytes.is_empty());
        let restored = sim
            .inst
            .deserialize_fmu_state(&bytes)
            .expect("deserialize_fmu_state");
        sim.inst
            .set_fmu_state(&restored)
            .ok()
            .expect("set_fmu_state(deserialized)");
        sim.t = t_saved;
        let from_bytes = sim.run(STEPS, H);
        assert_same_run(
            "continuation after deserialize",
            &reference,
            &from_bytes,
            &names,
        );
        sim.inst.terminate().expect("terminate");

        // The bytes restore in a fresh instance that was never initialized.
        let mut fresh = fmu.instantiate(&format!("{}-state-fresh", fmu.model_name()), false);
        let restored = fresh
            .inst
            .deserialize_fmu_state(&bytes)
            .expect("deserialize_fmu_state in a fresh instance");
        fresh
            .inst
            .set_fmu_state(&restored)
            .ok()
            .expect("set_fmu_state in a fresh instance");
        fresh.t = t_saved;
        fresh.inputs = sim.inputs.clone();
        assert_same_outputs(
            "fresh instance right after set_fmu_state",
            &at_save,
            &fresh.outputs(),
            &names,
        );
        let in_fresh = fresh.run(STEPS, H);
        assert_same_run(
            "continuation in a fresh instance",
            &reference,
            &in_fresh,
            &names,
        );
        fresh.inst.terminate().expect("terminate (fresh)");
    });
}
