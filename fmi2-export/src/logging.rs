//! Logging through the importer's callback: pre-formatted messages (no varargs), `%` escaped,
//! the component environment passed back on every call, categories as declared.

use std::ffi::CString;

use fmi_sys::fmi2;

/// The log categories declared in every model description, with what they switch on.
pub const CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusWarning",
        "Warnings (always reported, whatever the debug logging setting)",
    ),
    (
        "logStatusDiscard",
        "Steps that could not be completed (always reported)",
    ),
    (
        "logStatusError",
        "Errors, with the reason (always reported)",
    ),
    ("logStatusFatal", "Fatal errors (always reported)"),
    ("logEvents", "Initialization, steps that end early, resets"),
    ("logAll", "Everything above and below"),
    (
        "logCalls",
        "A trace of every FMI call (on with loggingOn or with every category, or by name)",
    ),
];

/// Bit for each category of [`CATEGORIES`], by position.
const fn bit(i: usize) -> u32 {
    1 << i
}

pub const CAT_WARNING: usize = 0;
pub const CAT_DISCARD: usize = 1;
pub const CAT_ERROR: usize = 2;
pub const CAT_EVENTS: usize = 4;
pub const CAT_ALL: usize = 5;
pub const CAT_CALLS: usize = 6;

/// FMI status codes as Rust values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(u32)]
pub enum Status {
    Ok = fmi2::fmi2Status_fmi2OK,
    Warning = fmi2::fmi2Status_fmi2Warning,
    Discard = fmi2::fmi2Status_fmi2Discard,
    Error = fmi2::fmi2Status_fmi2Error,
    Fatal = fmi2::fmi2Status_fmi2Fatal,
}

impl Status {
    pub fn code(self) -> fmi2::fmi2Status {
        self as fmi2::fmi2Status
    }
}

/// The importer's logger, copied by value at instantiation.
pub struct Logger {
    callback: fmi2::fmi2CallbackLogger,
    env: fmi2::fmi2ComponentEnvironment,
    instance_name: CString,
    /// Categories switched on by `fmi2SetDebugLogging` (bit i = CATEGORIES[i]).
    enabled: u32,
    /// `loggingOn` of `fmi2Instantiate`, which `fmi2Reset` returns to.
    logging_on: bool,
}

impl Logger {
    pub fn new(
        callback: fmi2::fmi2CallbackLogger,
        env: fmi2::fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let mut l = Logger {
            callback,
            env,
            instance_name: sanitize(instance_name),
            enabled: 0,
            logging_on,
        };
        l.set_all(logging_on);
        l
    }

    /// Switches every category on or off, as `fmi2SetDebugLogging` with no category names does.
    pub fn set_all(&mut self, on: bool) {
        self.enabled = if on { bit(CATEGORIES.len()) - 1 } else { 0 };
    }

    /// Back to what `loggingOn` asked for at instantiation.
    pub fn restore_initial_setting(&mut self) {
        self.set_all(self.logging_on);
    }

    /// Switches one category by name; `false` if the name is not declared.
    pub fn set_category(&mut self, name: &str, on: bool) -> bool {
        match CATEGORIES.iter().position(|(n, _)| *n == name) {
            Some(i) => {
                if on {
                    self.enabled |= bit(i);
                } else {
                    self.enabled &= !bit(i);
                }
                true
            }
            None => false,
        }
    }

    #[inline]
    pub fn is_on(&self, cat: usize) -> bool {
        self.enabled & bit(cat) != 0 || (cat != CAT_CALLS && self.enabled & bit(CAT_ALL) != 0)
    }

    /// Whether the call trace is on: checked before formatting anything, so a step with
    /// logging off does no I/O and no formatting.
    #[inline]
    pub fn tracing(&self) -> bool {
        self.enabled & bit(CAT_CALLS) != 0
    }

    /// Logs a message in a category. Errors, warnings and discards are always
    /// passed on (a silent error gives the user nothing); other categories only when on.
    pub fn log(&self, status: Status, cat: usize, msg: &str) {
        let always = matches!(cat, CAT_ERROR | CAT_WARNING | CAT_DISCARD);
        if !always && !self.is_on(cat) {
            return;
        }
        let Some(cb) = self.callback else { return };
        let category = sanitize(CATEGORIES[cat].0);
        // The logger is printf-like: escape '%' so the message is printed verbatim.
        let message = sanitize(&msg.replace('%', "%%"));
        // SAFETY: the callback was supplied by the importer for exactly this use; every string
        // passed is NUL-terminated and lives until the call returns.
        unsafe {
            cb(
                self.env,
                self.instance_name.as_ptr(),
                status.code(),
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }

    pub fn error(&self, msg: &str) {
        self.log(Status::Error, CAT_ERROR, msg);
    }
}

/// A C string from any text: interior NULs would truncate or break it, so they become spaces.
pub fn sanitize(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// Logs through a bare callback before an instance exists (`fmi2Instantiate` failures).
///
/// # Safety
/// `functions` is NULL or points to a valid `fmi2CallbackFunctions`.
pub unsafe fn log_without_instance(
    functions: *const fmi2::fmi2CallbackFunctions,
    instance_name: &str,
    msg: &str,
) {
    if functions.is_null() {
        return;
    }
    // SAFETY: checked non-null; the importer passes a valid struct or NULL.
    let f = &*functions;
    let l = Logger::new(f.logger, f.componentEnvironment, instance_name, false);
    l.error(msg);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_switch_by_name_and_all() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", false);
        assert!(!l.is_on(CAT_EVENTS));
        l.set_all(true);
        assert!(
            (0..CATEGORIES.len()).all(|c| l.is_on(c)),
            "every category, the call trace included"
        );
        l.set_all(false);
        assert!(l.set_category("logCalls", true));
        assert!(l.tracing() && !l.is_on(CAT_EVENTS));
        assert!(!l.set_category("logNothing", true));
        l.restore_initial_setting();
        assert!(!l.is_on(CAT_EVENTS) && !l.tracing(), "loggingOn was false");
        assert_eq!(sanitize("a\0b").to_str().unwrap(), "a b");
    }
}
