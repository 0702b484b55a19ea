//! Crate tests (std allowed here). Each asserts a number with a tolerance that a wrong
//! equation, sign or step would break.

// Channel and matrix loops index several 3-arrays at once; the index is the clearer form.
#![allow(clippy::needless_range_loop)]

mod controller_tests;
mod law_tests;
mod observer_tests;
mod sensor_tests;
mod support;
