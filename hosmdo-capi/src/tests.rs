//! The Rust side of the C API's tests: bit-exactness against the core, the field names,
//! panic containment, saved state. The bad-call battery in C is `c/test_capi.c`.

use super::*;
use hosmdo_control::AttitudeController;

#[path = "../benches/support/inputs.rs"]
mod inputs;
use inputs::inputs;

/// An aligned state buffer.
#[repr(C, align(8))]
struct StateBuf([u8; HOSMDO_STATE_SIZE]);

impl StateBuf {
    fn new() -> Box<Self> {
        Box::new(StateBuf([0; HOSMDO_STATE_SIZE]))
    }
    fn ptr(&mut self) -> *mut HosmdoState {
        self.0.as_mut_ptr().cast()
    }
}

fn init(buf: &mut StateBuf, params: &HosmdoParams, delay: &mut [CommandSample]) -> HosmdoStatus {
    // SAFETY: valid buffers of the sizes passed.
    unsafe {
        hosmdo_init(
            buf.ptr(),
            HOSMDO_STATE_SIZE,
            params,
            delay.as_mut_ptr().cast(),
            size_of_val(delay),
        )
    }
}

fn bits(o: &HosmdoOutputs) -> Vec<u64> {
    let mut v: Vec<u64> = o.u.iter().chain(&o.torque).map(|x| x.to_bits()).collect();
    for a in &o.axes {
        v.extend(
            [
                a.f1_hat,
                a.f1_d1_hat,
                a.f1_d2_hat,
                a.f2_hat,
                a.f2_d1_hat,
                a.f3_hat,
                a.e1,
                a.e2,
                a.e3,
            ]
            .map(f64::to_bits),
        );
    }
    v.push(o.time.to_bits());
    v
}

#[test]
fn step_is_the_core_update_bit_for_bit_in_every_configuration() {
    for disc in [
        HOSMDO_DISCRETIZATION_IMPLICIT,
        HOSMDO_DISCRETIZATION_TAYLOR,
        HOSMDO_DISCRETIZATION_EULER,
    ] {
        for source in [HOSMDO_TORQUE_MEASURED, HOSMDO_TORQUE_VIRTUAL_SENSOR] {
            let mut p = HosmdoParams::paper();
            p.discretization = disc;
            p.torque_source = source;
            p.delay_capacity = 41;
            let core = p.to_core().unwrap();
            let mut reference = AttitudeController::new(core).unwrap();
            let mut ref_delay = vec![CommandSample::ZERO; core.delay_buffer_len()];
            let mut buf = StateBuf::new();
            let mut delay = vec![CommandSample::ZERO; 41];
            assert_eq!(init(&mut buf, &p, &mut delay), HOSMDO_OK);
            let mut out = HosmdoOutputs::default();
            for k in 0..2000 {
                let x = inputs(k);
                // The library's clock: whole nanoseconds (9 ms is 0.009, not 9 * 0.001).
                let t = (k as i64 * 1_000_000) as f64 / 1e9;
                let want = reference
                    .update(&x.to_sample(), t, 1e-3, &mut ref_delay)
                    .unwrap();
                // SAFETY: valid pointers.
                let s = unsafe { hosmdo_step(buf.ptr(), &x, 1e-3, &mut out) };
                assert_eq!(s, HOSMDO_OK);
                assert_eq!(
                    bits(&out),
                    bits(&HosmdoOutputs::from_core(&want, t)),
                    "k = {k}"
                );
            }
        }
    }
}

#[test]
fn evaluate_commit_advance_is_step() {
    let p = HosmdoParams {
        discretization: HOSMDO_DISCRETIZATION_TAYLOR,
        ..HosmdoParams::paper()
    };
    let (mut a, mut b) = (StateBuf::new(), StateBuf::new());
    assert_eq!(init(&mut a, &p, &mut []), HOSMDO_OK);
    assert_eq!(init(&mut b, &p, &mut []), HOSMDO_OK);
    let (mut oa, mut ob, mut oc) = Default::default();
    for k in 0..500 {
        let x = inputs(k);
        // SAFETY: valid pointers.
        unsafe {
            assert_eq!(hosmdo_step(a.ptr(), &x, 1e-3, &mut oa), HOSMDO_OK);
            // An evaluation of other inputs first: only the last one is committed.
            assert_eq!(hosmdo_evaluate(b.ptr(), &inputs(k + 7), &mut oc), HOSMDO_OK);
            assert_eq!(hosmdo_evaluate(b.ptr(), &x, &mut ob), HOSMDO_OK);
            assert_eq!(hosmdo_commit(b.ptr()), HOSMDO_OK);
            assert_eq!(hosmdo_commit(b.ptr()), HOSMDO_ERR_SEQUENCE);
            assert_eq!(hosmdo_evaluate(b.ptr(), &x, &mut oc), HOSMDO_ERR_SEQUENCE);
            assert_eq!(hosmdo_advance(b.ptr(), 1e-3), HOSMDO_OK);
        }
        assert_eq!(bits(&oa), bits(&ob));
    }
    assert!(saved(&mut a) == saved(&mut b), "the two states differ");
}

fn saved(buf: &mut StateBuf) -> Vec<u8> {
    let mut size = 0;
    // SAFETY: valid pointers.
    assert_eq!(
        unsafe { hosmdo_saved_size(buf.ptr(), &mut size) },
        HOSMDO_OK
    );
    let mut bytes = vec![0u8; size];
    // SAFETY: valid pointers.
    let s = unsafe { hosmdo_save(buf.ptr(), bytes.as_mut_ptr(), size, ptr::null_mut()) };
    assert_eq!(s, HOSMDO_OK);
    bytes
}

#[test]
fn every_core_parameter_name_maps_to_its_c_field() {
    // Break each f64 field in turn (NaN everywhere is invalid) and check the path named.
    let base = HosmdoParams::paper();
    let n = size_of::<HosmdoAxisParams>() / 8;
    let mut cases: Vec<(HosmdoParams, String)> = Vec::new();
    for a in 0..3 {
        for i in 0..n {
            let mut p = base;
            // SAFETY: HosmdoAxisParams is repr(C) and all f64.
            unsafe {
                (&mut p.axes[a] as *mut HosmdoAxisParams)
                    .cast::<f64>()
                    .add(i)
                    .write(f64::NAN)
            };
            let field = match i {
                0..=2 => format!("axes[{a}].k{}", i + 1),
                3..=6 => format!("axes[{a}].hosmdo1_beta[{}]", i - 3),
                7..=9 => format!("axes[{a}].hosmdo2_beta[{}]", i - 7),
                _ => format!("axes[{a}].hosmdo3_beta[{}]", i - 10),
            };
            cases.push((p, field));
        }
        let mut p = base;
        p.inertia[a] = 0.0;
        cases.push((p, format!("inertia[{a}]")));
        let mut p = base;
        p.initial_torque[a] = f64::INFINITY;
        cases.push((p, format!("initial_torque[{a}]")));
    }
    type Breaker = fn(&mut HosmdoParams);
    let scalar: [(Breaker, &str); 8] = [
        (
            |p| p.actuator_time_constant = -1.0,
            "actuator_time_constant",
        ),
        (|p| p.actuator_delay = -1.0, "actuator_delay"),
        (|p| p.command_limit = f64::NAN, "command_limit"),
        (|p| p.start_time = 2e9, "start_time"),
        (|p| p.delay_capacity = 0, "delay_capacity"),
        (|p| p.mode = 7, "mode"),
        (|p| p.torque_source = -1, "torque_source"),
        (|p| p.discretization = 3, "discretization"),
    ];
    for (f, name) in scalar {
        let mut p = base;
        f(&mut p);
        cases.push((p, name.into()));
    }
    for (p, want) in cases {
        let mut field: *const c_char = ptr::null();
        // SAFETY: valid pointers.
        let s = unsafe { hosmdo_params_validate(&p, &mut field) };
        assert_eq!(s, HOSMDO_ERR_INVALID_PARAMETER, "{want}");
        // SAFETY: a static C string.
        let got = unsafe { CStr::from_ptr(field) }.to_str().unwrap();
        assert_eq!(got, want);
    }
    let mut field: *const c_char = c"x".as_ptr();
    // SAFETY: valid pointers.
    assert_eq!(
        unsafe { hosmdo_params_validate(&base, &mut field) },
        HOSMDO_OK
    );
    assert!(field.is_null());
}

#[test]
fn a_panic_is_contained() {
    assert_eq!(guard(|| panic!("boom")), HOSMDO_ERR_INTERNAL);
    assert_eq!(guard(|| Err(HOSMDO_ERR_SEQUENCE)), HOSMDO_ERR_SEQUENCE);
}

#[test]
fn version_matches_the_package() {
    // SAFETY: a static C string.
    let v = unsafe { CStr::from_ptr(hosmdo_version()) }
        .to_str()
        .unwrap();
    assert_eq!(v, env!("CARGO_PKG_VERSION"));
    let want = format!(
        "{}.{}.{}",
        HOSMDO_VERSION_MAJOR, HOSMDO_VERSION_MINOR, HOSMDO_VERSION_PATCH
    );
    assert_eq!(v, want);
    assert_eq!(hosmdo_version_number(), 100);
}

#[test]
fn saved_state_continues_bit_for_bit_and_corruption_is_refused() {
    let p = HosmdoParams {
        torque_source: HOSMDO_TORQUE_VIRTUAL_SENSOR,
        discretization: HOSMDO_DISCRETIZATION_EULER,
        delay_capacity: 41,
        ..HosmdoParams::paper()
    };
    let mut a = StateBuf::new();
    let mut da = vec![CommandSample::ZERO; 41];
    assert_eq!(init(&mut a, &p, &mut da), HOSMDO_OK);
    let mut out = HosmdoOutputs::default();
    for k in 0..300 {
        // SAFETY: valid pointers.
        assert_eq!(
            unsafe { hosmdo_step(a.ptr(), &inputs(k), 1e-3, &mut out) },
            HOSMDO_OK
        );
    }
    // A pending evaluation is saved too.
    // SAFETY: valid pointers.
    assert_eq!(
        unsafe { hosmdo_evaluate(a.ptr(), &inputs(300), &mut out) },
        HOSMDO_OK
    );
    let mut size = 0;
    // SAFETY: valid pointers.
    assert_eq!(unsafe { hosmdo_saved_size(a.ptr(), &mut size) }, HOSMDO_OK);
    let mut bytes = vec![0u8; size];
    let mut written = 0;
    // SAFETY: valid pointers.
    unsafe {
        assert_eq!(
            hosmdo_save(a.ptr(), bytes.as_mut_ptr(), size - 1, &mut written),
            HOSMDO_ERR_BUFFER_TOO_SMALL
        );
        assert_eq!(
            hosmdo_save(a.ptr(), bytes.as_mut_ptr(), size, &mut written),
            HOSMDO_OK
        );
    }
    assert_eq!(written, size);
    let restore = |bytes: &[u8], b: &mut StateBuf, d: &mut [CommandSample]| {
        // SAFETY: valid buffers.
        unsafe {
            hosmdo_restore(
                b.ptr(),
                HOSMDO_STATE_SIZE,
                bytes.as_ptr(),
                bytes.len(),
                d.as_mut_ptr().cast(),
                size_of_val(d),
            )
        }
    };
    let mut b = StateBuf::new();
    let mut db = vec![CommandSample::ZERO; 41];
    // Every single-bit corruption is refused and leaves the target untouched.
    for i in (0..size).step_by(7) {
        let mut bad = bytes.clone();
        bad[i] ^= 0x10;
        assert_eq!(
            restore(&bad, &mut b, &mut db),
            HOSMDO_ERR_SAVED_STATE,
            "byte {i}"
        );
    }
    assert_eq!(
        restore(&bytes[..size - 1], &mut b, &mut db),
        HOSMDO_ERR_SAVED_STATE
    );
    assert!(b.0.iter().all(|&x| x == 0));
    assert_eq!(
        restore(&bytes, &mut b, &mut db[..40]),
        HOSMDO_ERR_BUFFER_TOO_SMALL
    );
    assert_eq!(restore(&bytes, &mut b, &mut db), HOSMDO_OK);
    let (mut oa, mut ob) = (HosmdoOutputs::default(), HosmdoOutputs::default());
    // SAFETY: valid pointers.
    unsafe {
        assert_eq!(hosmdo_commit(a.ptr()), HOSMDO_OK);
        assert_eq!(hosmdo_commit(b.ptr()), HOSMDO_OK);
        assert_eq!(hosmdo_advance(a.ptr(), 1e-3), HOSMDO_OK);
        assert_eq!(hosmdo_advance(b.ptr(), 1e-3), HOSMDO_OK);
        for k in 301..700 {
            assert_eq!(hosmdo_step(a.ptr(), &inputs(k), 1e-3, &mut oa), HOSMDO_OK);
            assert_eq!(hosmdo_step(b.ptr(), &inputs(k), 1e-3, &mut ob), HOSMDO_OK);
            assert_eq!(bits(&oa), bits(&ob), "k = {k}");
        }
    }
}

#[test]
fn errors_leave_the_state_unchanged() {
    let p = HosmdoParams {
        torque_source: HOSMDO_TORQUE_VIRTUAL_SENSOR,
        delay_capacity: 3,
        ..HosmdoParams::paper()
    };
    let mut a = StateBuf::new();
    let mut d = vec![CommandSample::ZERO; 3];
    assert_eq!(init(&mut a, &p, &mut d), HOSMDO_OK);
    let mut out = HosmdoOutputs::default();
    let mut k = 0;
    let status = loop {
        // SAFETY: valid pointers.
        let s = unsafe { hosmdo_step(a.ptr(), &inputs(k), 1e-3, &mut out) };
        if s != HOSMDO_OK {
            break s;
        }
        k += 1;
    };
    // t_d = 40 ms at 1 ms steps needs 41 entries: the fourth command overflows.
    assert_eq!((status, k), (HOSMDO_ERR_DELAY_LINE_FULL, 3));
    let before = a.0;
    let mut nan = inputs(k);
    nan.reference[2].d3 = f64::NAN;
    // SAFETY: valid pointers.
    unsafe {
        assert_eq!(
            hosmdo_step(a.ptr(), &inputs(k), 1e-3, &mut out),
            HOSMDO_ERR_DELAY_LINE_FULL
        );
        assert_eq!(
            hosmdo_step(a.ptr(), &nan, 1e-3, &mut out),
            HOSMDO_ERR_NON_FINITE_INPUT
        );
        assert_eq!(
            hosmdo_step(a.ptr(), &inputs(k), 0.0, &mut out),
            HOSMDO_ERR_INVALID_STEP
        );
        assert_eq!(
            hosmdo_step(a.ptr(), &inputs(k), 4e-10, &mut out),
            HOSMDO_ERR_INVALID_STEP
        );
        assert_eq!(
            hosmdo_step(a.ptr(), &inputs(k), 3e9, &mut out),
            HOSMDO_ERR_TIME_RANGE
        );
        assert_eq!(hosmdo_advance(a.ptr(), f64::NAN), HOSMDO_ERR_INVALID_STEP);
        assert_eq!(hosmdo_commit(a.ptr()), HOSMDO_ERR_SEQUENCE);
    }
    assert!(a.0 == before, "a refused call changed the state");
    // SAFETY: valid pointers.
    unsafe {
        assert_eq!(hosmdo_reset(a.ptr()), HOSMDO_OK);
        let mut t = f64::NAN;
        assert_eq!(hosmdo_time(a.ptr(), &mut t), HOSMDO_OK);
        assert_eq!(t, 0.0);
        assert_eq!(hosmdo_deinit(a.ptr()), HOSMDO_OK);
        assert_eq!(hosmdo_time(a.ptr(), &mut t), HOSMDO_ERR_NOT_INITIALIZED);
    }
}

#[test]
fn the_gain_rule_gives_the_cores_betas_and_refuses_by_status() {
    let bounds = HosmdoDerivativeBounds {
        hosmdo1: 2.0,
        hosmdo2: 95.0,
        hosmdo3: 0.5,
    };
    let core_bounds = DerivativeBounds {
        hosmdo1: 2.0,
        hosmdo2: 95.0,
        hosmdo3: 0.5,
    };
    for (rule, core_rule) in [
        (HOSMDO_GAIN_RULE_LEVANT, GainRule::Levant),
        (HOSMDO_GAIN_RULE_SCALED, GainRule::Scaled),
    ] {
        let mut p = HosmdoParams::paper();
        // SAFETY: valid pointers.
        assert_eq!(
            unsafe { hosmdo_apply_gain_rule(&mut p, 1, rule, &bounds) },
            HOSMDO_OK
        );
        let want = AxisParams::PAPER
            .with_gain_rule(core_rule, &core_bounds, 1)
            .unwrap();
        assert_eq!(p.axes[1], HosmdoAxisParams::from_core(&want));
        assert_eq!(
            p.axes[0],
            HosmdoParams::paper().axes[0],
            "other axes untouched"
        );
    }
    let paper = HosmdoParams::paper();
    let mut p = paper;
    let too_small = HosmdoDerivativeBounds {
        hosmdo3: 1e-6,
        ..bounds
    };
    // SAFETY: valid pointers, or NULL on purpose.
    unsafe {
        for (axis, rule, b) in [
            (3, HOSMDO_GAIN_RULE_LEVANT, &bounds),
            (0, 7, &bounds),
            (0, HOSMDO_GAIN_RULE_SCALED, &too_small),
        ] {
            assert_eq!(
                hosmdo_apply_gain_rule(&mut p, axis, rule, b),
                HOSMDO_ERR_INVALID_PARAMETER
            );
        }
        assert_eq!(
            hosmdo_apply_gain_rule(&mut p, 0, HOSMDO_GAIN_RULE_LEVANT, ptr::null()),
            HOSMDO_ERR_NULL_POINTER
        );
    }
    assert_eq!(p, paper, "a refused call changed the parameters");
}

/// The adaptive rule as the controller FMU's `adaptive.ssv` sets it: HOSMDO2 on Table 1's
/// shape from 0.1 up to 400, HOSMDO1 on Levant's coefficients at 2, HOSMDO3 at 0.1.
fn adaptive_params() -> HosmdoParams {
    let mut p = HosmdoParams::paper();
    for axis in &mut p.axes {
        axis.hosmdo1_beta = [3.0, 4.16, 3.06, 1.1];
        axis.k1 = 3.9;
        axis.k2 = 12.0;
    }
    let floor = HosmdoDerivativeBounds {
        hosmdo1: 2.0,
        hosmdo2: 0.1,
        hosmdo3: 0.1,
    };
    p.adaptive = HosmdoAdaptive {
        enabled: 1,
        bounds: [floor; 3],
        maxima: [HosmdoDerivativeBounds {
            hosmdo2: 400.0,
            ..floor
        }; 3],
        ..HosmdoAdaptive::off()
    };
    p
}

#[test]
fn the_adaptive_rule_is_the_cores_bit_for_bit_and_survives_a_save() {
    let p = adaptive_params();
    let core = p.to_core().unwrap();
    assert!(core.adaptation.is_some());
    // The conversion is lossless: what the library reports is what it was given.
    assert_eq!(HosmdoParams::from_core(&core, 0.0), p);
    let mut reference = AttitudeController::new(core).unwrap();
    let mut buf = StateBuf::new();
    assert_eq!(init(&mut buf, &p, &mut []), HOSMDO_OK);
    let mut out = HosmdoOutputs::default();
    let mut snapshot = None;
    for k in 0..2000 {
        let x = inputs(k);
        let t = (k as i64 * 1_000_000) as f64 / 1e9;
        let want = reference.update(&x.to_sample(), t, 1e-3, &mut []).unwrap();
        // SAFETY: valid pointers.
        assert_eq!(
            unsafe { hosmdo_step(buf.ptr(), &x, 1e-3, &mut out) },
            HOSMDO_OK
        );
        assert_eq!(
            bits(&out),
            bits(&HosmdoOutputs::from_core(&want, t)),
            "k = {k}"
        );
        if k == 999 {
            snapshot = Some(saved(&mut buf));
        }
    }
    // The synthetic inputs move HOSMDO2's bounds, so the comparison covers adapted betas.
    let used = reference
        .observer_gains(hosmdo_control::Axis::Pitch)
        .hosmdo2;
    assert_ne!(used, core.axes[1].hosmdo2, "the bound never moved");
    // A restored state continues with the adapted betas, bit for bit.
    let bytes = snapshot.unwrap();
    let mut restored = StateBuf::new();
    // SAFETY: valid buffers.
    let s = unsafe {
        hosmdo_restore(
            restored.ptr(),
            HOSMDO_STATE_SIZE,
            bytes.as_ptr(),
            bytes.len(),
            ptr::null_mut(),
            0,
        )
    };
    assert_eq!(s, HOSMDO_OK);
    let mut again = StateBuf::new();
    assert_eq!(init(&mut again, &p, &mut []), HOSMDO_OK);
    let mut other = HosmdoOutputs::default();
    for k in 0..2000 {
        // SAFETY: valid pointers.
        assert_eq!(
            unsafe { hosmdo_step(again.ptr(), &inputs(k), 1e-3, &mut other) },
            HOSMDO_OK
        );
        if k >= 1000 {
            // SAFETY: valid pointers.
            let s = unsafe { hosmdo_step(restored.ptr(), &inputs(k), 1e-3, &mut out) };
            assert_eq!(s, HOSMDO_OK);
            assert_eq!(bits(&out), bits(&other), "k = {k}");
        }
    }
}

#[test]
fn the_adaptive_fields_are_named_when_refused() {
    type Breaker = fn(&mut HosmdoAdaptive);
    let cases: [(Breaker, &str); 7] = [
        (|a| a.enabled = 2, "adaptive.enabled"),
        (|a| a.reserved = 1, "adaptive.reserved"),
        (|a| a.rate = f64::NAN, "adaptive.rate"),
        (|a| a.target = 1.0, "adaptive.target"),
        (|a| a.time_constant = 0.0, "adaptive.time_constant"),
        (
            |a| a.maxima[1].hosmdo2 = f64::INFINITY,
            "adaptive.maxima[1].hosmdo2",
        ),
        // Table 1's HOSMDO3 top beta 0.01 at L = 1e-6 leaves the beta range.
        (|a| a.bounds[2].hosmdo3 = 1e-6, "adaptive.bounds[2].hosmdo3"),
    ];
    for (f, want) in cases {
        let mut p = adaptive_params();
        f(&mut p.adaptive);
        let mut field: *const c_char = ptr::null();
        // SAFETY: valid pointers.
        let s = unsafe { hosmdo_params_validate(&p, &mut field) };
        assert_eq!(s, HOSMDO_ERR_INVALID_PARAMETER, "{want}");
        // SAFETY: a static C string.
        assert_eq!(unsafe { CStr::from_ptr(field) }.to_str().unwrap(), want);
    }
    // Off, the adaptive fields are not looked at.
    let mut p = HosmdoParams::paper();
    p.adaptive.rate = f64::NAN;
    let mut field: *const c_char = ptr::null();
    // SAFETY: valid pointers.
    assert_eq!(unsafe { hosmdo_params_validate(&p, &mut field) }, HOSMDO_OK);
}
