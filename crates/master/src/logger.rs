//! The FMU's log messages. The `fmi` crate hands the FMU's `logger` callback to the `log`
//! facade with the instance name as target; this logger keeps the last messages of every
//! instance so a failed FMI call can be reported with the FMU's own explanation (which
//! names the variable and the allowed range, CONTRACT.md "Behaviour on bad input").
//! Warnings are also echoed to stderr; errors are not (every failed call reports them in its
//! own error, and the CLI prints that as its one error line).

use std::collections::{HashMap, VecDeque};
use std::sync::{Mutex, OnceLock};

const KEEP: usize = 32;

struct Capture {
    messages: Mutex<HashMap<String, VecDeque<(log::Level, String)>>>,
}

static CAPTURE: OnceLock<&'static Capture> = OnceLock::new();

impl log::Log for Capture {
    fn enabled(&self, _m: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        // Only the FMU's callback (module path "logger" in fmi-sys); the crate's own debug
        // output is not wanted.
        if record.module_path() != Some("logger") {
            return;
        }
        let target = record.target().to_string();
        let text = record.args().to_string();
        if record.level() == log::Level::Warn {
            eprintln!("FMU {target}: {}: {text}", record.level());
        }
        if let Ok(mut m) = self.messages.lock() {
            let q = m.entry(target).or_default();
            q.push_back((record.level(), text));
            while q.len() > KEEP {
                q.pop_front();
            }
        }
    }
    fn flush(&self) {}
}

/// Install the capture logger (idempotent; keeps any logger another part installed first).
pub fn install() {
    CAPTURE.get_or_init(|| {
        let c: &'static Capture = Box::leak(Box::new(Capture {
            messages: Mutex::new(HashMap::new()),
        }));
        if log::set_logger(c).is_ok() {
            log::set_max_level(log::LevelFilter::Info);
        }
        c
    });
}

/// Take (and clear) the messages an instance logged: its errors and warnings, or, when it
/// logged none, its last two informational messages.
pub fn take(instance: &str) -> Vec<String> {
    let Some(c) = CAPTURE.get() else {
        return Vec::new();
    };
    let Ok(mut m) = c.messages.lock() else {
        return Vec::new();
    };
    let v: Vec<(log::Level, String)> = m.remove(instance).map(Vec::from).unwrap_or_default();
    let serious: Vec<String> = v
        .iter()
        .filter(|(l, _)| *l <= log::Level::Warn)
        .map(|(_, s)| s.clone())
        .collect();
    if !serious.is_empty() {
        return serious;
    }
    let k = v.len().saturating_sub(2);
    v.into_iter().skip(k).map(|(_, s)| s).collect()
}

/// Forget an instance (when it is dropped).
pub fn forget(instance: &str) {
    if let Some(c) = CAPTURE.get() {
        if let Ok(mut m) = c.messages.lock() {
            m.remove(instance);
        }
    }
}
