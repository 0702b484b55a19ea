//! What a handle check costs on the hot path: `handles::resolve` of a live handle (two atomic
//! loads and compares) beside using a raw pointer as the old layer did (one load of a magic
//! number through it). Every entry point, `fmi2DoStep` and each get/set included, pays this
//! once per call.
//!
//! Run: `cargo bench -p fmi2-export --bench handles`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use fmi2_export::handles::{register, release, resolve, Owner};

const OWNER: Owner = Owner(0x5eed_1234_abcd_0001);

fn bench(c: &mut Criterion) {
    let mut object = 0x464d_4932_494e_5354u64;
    let p = &mut object as *mut u64;
    let handle = register(OWNER, p as *mut ()).expect("registry has room");
    let mut g = c.benchmark_group("handle");
    g.bench_function("resolve", |b| {
        b.iter(|| resolve(OWNER, black_box(handle)).map(|o| unsafe { *(o as *const u64) }))
    });
    g.bench_function("raw_pointer_magic", |b| {
        b.iter(|| unsafe { *black_box(p as *const u64) } == 0x464d_4932_494e_5354)
    });
    g.finish();
    release(OWNER, handle);
}

criterion_group!(benches, bench);
criterion_main!(benches);
