//! The FMU's log messages. The `fmi` crate hands the FMU's `logger` callback to the `log`
//! facade with the instance name as target; this logger keeps the last messages of every
//! instance so a failed FMI call can be reported with the FMU's own explanation (which
//! names the variable and the allowed range, CONTRACT.md "Behaviour on bad input").
//! Warnings are also echoed to stderr, each kind once per instance (the FMU repeats a
//! warning at every step it holds, e.g. a law outside its validity range); [`warnings`]
//! gives the latest text of each kind, for summary.json. Errors are not echoed (every failed
//! call reports them in its own error, and the CLI prints that as its one error line).

use std::collections::{HashMap, VecDeque};
use std::sync::{Mutex, OnceLock};

const KEEP: usize = 32;

struct Capture {
    messages: Mutex<HashMap<String, VecDeque<(log::Level, String)>>>,
    /// Per instance: (kind, latest text) of every warning it logged, in order of first
    /// appearance.
    warned: Mutex<HashMap<String, Vec<(String, String)>>>,
}

/// What makes two warnings the same warning: the text before its first `[` (where the FMU's
/// lists of sleepers begin) with the digits left out (counts, cycles, times).
pub fn warning_kind(text: &str) -> String {
    text.split('[')
        .next()
        .unwrap_or(text)
        .chars()
        .filter(|c| !c.is_ascii_digit())
        .collect()
}

static CAPTURE: OnceLock<&'static Capture> = OnceLock::new();

impl Capture {
    /// Keep `text` as the latest warning of its kind for `instance`; whether it is the
    /// first of its kind (to be echoed).
    fn first_of_its_kind(&self, instance: &str, text: &str) -> bool {
        let Ok(mut w) = self.warned.lock() else {
            return true;
        };
        let kinds = w.entry(instance.to_string()).or_default();
        let kind = warning_kind(text);
        match kinds.iter_mut().find(|(k, _)| *k == kind) {
            Some((_, latest)) => {
                latest.clear();
                latest.push_str(text);
                false
            }
            None => {
                kinds.push((kind, text.to_string()));
                true
            }
        }
    }
}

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
        if record.level() == log::Level::Warn && self.first_of_its_kind(&target, &text) {
            eprintln!(
                "FMU {target}: {}: {text} (said once; the latest is in summary.json)",
                record.level()
            );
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
            warned: Mutex::new(HashMap::new()),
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

/// The latest text of each kind of warning an instance logged ([`warning_kind`]).
pub fn warnings(instance: &str) -> Vec<String> {
    CAPTURE
        .get()
        .and_then(|c| c.warned.lock().ok())
        .and_then(|w| {
            w.get(instance)
                .map(|v| v.iter().map(|(_, t)| t.clone()).collect())
        })
        .unwrap_or_default()
}

/// Forget an instance (when it is dropped).
pub fn forget(instance: &str) {
    if let Some(c) = CAPTURE.get() {
        if let Ok(mut m) = c.messages.lock() {
            m.remove(instance);
        }
        if let Ok(mut w) = c.warned.lock() {
            w.remove(instance);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_warning_is_echoed_once_per_kind_and_the_latest_is_kept() {
        let c = Capture {
            messages: Mutex::new(HashMap::new()),
            warned: Mutex::new(HashMap::new()),
        };
        let w = |n: usize, s: &str| {
            format!("fmi2DoStep: {n} sleeper(s) lie outside the validity range of settlement law Fröhling (see sleeper[i].outOfRange): {s}")
        };
        assert!(c.first_of_its_kind("a", &w(1, "sleeper[1]")));
        assert!(!c.first_of_its_kind("a", &w(2, "sleeper[1], sleeper[5]")));
        assert!(c.first_of_its_kind("a", "fmi2DoStep: another warning"));
        assert!(
            c.first_of_its_kind("b", &w(1, "sleeper[1]")),
            "per instance"
        );
        let kept = &c.warned.lock().unwrap()["a"];
        assert_eq!(kept.len(), 2);
        assert_eq!(kept[0].1, w(2, "sleeper[1], sleeper[5]"));
    }

    #[test]
    fn a_repeated_warning_with_other_counts_and_sleepers_is_one_kind() {
        let a = "fmi2DoStep: 86 sleeper(s) lie outside the validity range of settlement law Fröhling (see sleeper[i].outOfRange): sleeper[1], sleeper[2]";
        let b = "fmi2DoStep: 9 sleeper(s) lie outside the validity range of settlement law Fröhling (see sleeper[i].outOfRange): sleeper[7]";
        assert_eq!(warning_kind(a), warning_kind(b));
        assert_ne!(
            warning_kind(a),
            warning_kind("fmi2DoStep: the rail is rough")
        );
    }
}
