//! The handle registry holds `CAPACITY` live objects at once and refuses the next one, which
//! `fmi2Instantiate` and `fmi2GetFMUstate` then report. Its own test binary: filling the
//! registry would starve the other tests of handles.

use fmi2_export::handles::{register, release, resolve, Owner, CAPACITY};

#[test]
fn the_registry_holds_its_capacity_and_refuses_one_more() {
    let owner = Owner(0x0123_4567_89ab_cdef);
    let mut object = 0u8;
    let p = &mut object as *mut u8 as *mut ();
    let handles: Vec<_> = (0..CAPACITY)
        .map(|i| register(owner, p).unwrap_or_else(|| panic!("refused at {i} of {CAPACITY}")))
        .collect();
    assert!(register(owner, p).is_none(), "one more than the capacity");
    assert!(handles.iter().all(|&h| resolve(owner, h) == Some(p)));
    for &h in &handles {
        assert_eq!(release(owner, h), Some(p));
    }
    let again = register(owner, p).expect("room again after the releases");
    assert!(
        handles.iter().all(|&h| resolve(owner, h).is_none()),
        "old handles stay dead"
    );
    release(owner, again);
}
