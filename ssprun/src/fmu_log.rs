//! What the FMUs log. `fmi-sys` installs its C logger callback in every instance and forwards
//! each message to the `log` crate with the instance name as target; this logger keeps the
//! last message of each instance (for error reports) and echoes warnings and errors to stderr
//! when asked. FMUs log only on warnings and errors unless debug logging is on, so the
//! stepping loop takes the lock only when something went wrong.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, Once};

struct FmuLogger {
    last: Mutex<BTreeMap<String, String>>,
    echo: AtomicBool,
}

static LOGGER: FmuLogger = FmuLogger {
    last: Mutex::new(BTreeMap::new()),
    echo: AtomicBool::new(false),
};

/// fmi-sys's callback marks its records with this module path.
const FMU_RECORD: &str = "logger";

impl log::Log for FmuLogger {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }

    fn log(&self, record: &log::Record) {
        if record.module_path() != Some(FMU_RECORD) {
            return;
        }
        let message = record.args().to_string();
        if self.echo.load(Ordering::Relaxed) && record.level() <= log::Level::Warn {
            eprintln!("{} [{}]: {message}", record.target(), record.level());
        }
        if let Ok(mut last) = self.last.lock() {
            last.insert(record.target().to_string(), message);
        }
    }

    fn flush(&self) {}
}

/// Installs the logger (once per process); `echo` prints the FMUs' warnings and errors.
pub fn install(echo: bool) {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        if log::set_logger(&LOGGER).is_ok() {
            log::set_max_level(log::LevelFilter::Trace);
        }
    });
    LOGGER.echo.store(echo, Ordering::Relaxed);
}

/// The last message the instance called `instance` logged, if any.
pub fn last_message(instance: &str) -> Option<String> {
    LOGGER.last.lock().ok()?.get(instance).cloned()
}

/// Forgets what `instance` logged (before a call whose message is wanted).
pub fn clear(instance: &str) {
    if let Ok(mut last) = LOGGER.last.lock() {
        last.remove(instance);
    }
}
