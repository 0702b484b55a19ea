//! A bare-metal-style consumer of `hosmdo-control`: no `std`, no allocator, no Rust runtime,
//! `main` called by the C start-up code. It runs the controller with the virtual sensor on a
//! delay buffer on the stack and the adaptive gain rule, and exits 0 when the commands stay
//! finite.
#![no_std]
#![no_main]

use core::panic::PanicInfo;

use hosmdo_control::{
    Adaptation, AdaptationLaw, AttitudeController, AxisParams, CommandSample, ControllerParams,
    DerivativeBounds, GainRule, Sample, TorqueSource,
};

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    // No unwinding, no printing: a flight computer would reset here.
    loop {}
}

/// The precompiled `core` of a `panic = "unwind"` toolchain names the unwinder's personality
/// routine in its unwind tables; with panic = abort nothing ever calls it.
#[no_mangle]
pub extern "C" fn rust_eh_personality() {}

#[no_mangle]
pub extern "C" fn main(_argc: i32, _argv: *const *const u8) -> i32 {
    // HOSMDO2 adapted from L = 0.1 up to 400 on Table 1's shape, the others fixed at 1.
    let floor = DerivativeBounds {
        hosmdo2: 0.1,
        ..DerivativeBounds::default()
    };
    let ceiling = DerivativeBounds {
        hosmdo2: 400.0,
        ..DerivativeBounds::default()
    };
    let given = [AxisParams::PAPER; 3];
    let Ok(axis) = AxisParams::PAPER.with_gain_rule(GainRule::Adaptive, &floor, 0) else {
        return 3;
    };
    let params = ControllerParams {
        torque_source: TorqueSource::VirtualSensor,
        delay_capacity: 41,
        axes: [axis; 3],
        adaptation: Some(Adaptation::new(
            AdaptationLaw::default(),
            &given,
            &[floor; 3],
            &[ceiling; 3],
        )),
        ..ControllerParams::default()
    };
    let Ok(mut controller) = AttitudeController::new(params) else {
        return 1;
    };
    let mut delay = [CommandSample::ZERO; 41];
    let mut sample = Sample::default();
    for k in 0..2000u32 {
        let t = f64::from(k) * 1e-3;
        sample.attitude = [0.01, -0.02, 0.03];
        sample.reference[1].angle = 0.1;
        match controller.update(&sample, t, 1e-3, &mut delay) {
            Ok(out) if out.u.iter().all(|u| u.is_finite()) => {}
            _ => return 2,
        }
    }
    0
}
