//! The controller step's cost through the C API (`hosmdo_step`, with its pointer, size and
//! magic checks, the panic guard and the state copy) against the core's `update()` called
//! directly from Rust, on the same inputs, in every discretization.
//!
//! `cargo bench -p hosmdo-capi --bench capi_step`

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use hosmdo_capi::*;
use hosmdo_control::AttitudeController;

#[path = "support/inputs.rs"]
mod inputs;
use inputs::inputs;

#[repr(C, align(8))]
struct StateBuf([u8; HOSMDO_STATE_SIZE]);

fn bench(c: &mut Criterion) {
    // A cycle of inputs, precomputed so that the loop measures the controller only.
    let cycle: Vec<HosmdoInputs> = (0..1000).map(inputs).collect();
    for (name, disc) in [
        ("implicit", HOSMDO_DISCRETIZATION_IMPLICIT),
        ("taylor", HOSMDO_DISCRETIZATION_TAYLOR),
        ("euler", HOSMDO_DISCRETIZATION_EULER),
    ] {
        let params = HosmdoParams {
            discretization: disc,
            ..HosmdoParams::paper()
        };
        let mut group = c.benchmark_group(format!("controller_step/{name}"));
        let mut buf = Box::new(StateBuf([0; HOSMDO_STATE_SIZE]));
        let state: *mut HosmdoState = buf.0.as_mut_ptr().cast();
        // SAFETY: an aligned buffer of HOSMDO_STATE_SIZE bytes; measured torque, no delay buffer.
        let s = unsafe { hosmdo_init(state, HOSMDO_STATE_SIZE, &params, std::ptr::null_mut(), 0) };
        assert_eq!(s, HOSMDO_OK);
        let mut out = HosmdoOutputs::default();
        let mut k = 0;
        group.bench_function("c_api_hosmdo_step", |b| {
            b.iter(|| {
                k = (k + 1) % cycle.len();
                // SAFETY: valid pointers.
                let s = unsafe { hosmdo_step(state, black_box(&cycle[k]), 1e-3, &mut out) };
                assert_eq!(s, HOSMDO_OK);
                black_box(out.u)
            })
        });
        let mut controller = AttitudeController::new(params.to_core().unwrap()).unwrap();
        let samples: Vec<_> = cycle.iter().map(|x| x.to_sample()).collect();
        let mut n: u64 = 0;
        group.bench_function("rust_update", |b| {
            b.iter(|| {
                let k = (n % 1000) as usize;
                n += 1;
                let t = n as f64 * 1e-3;
                let o = controller
                    .update(black_box(&samples[k]), t, 1e-3, &mut [])
                    .unwrap();
                black_box(o.u)
            })
        });
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
