//! Messages to the host's logger, filtered by the categories the host enabled.
//!
//! The C call itself lives in `ffi.rs` (as a [`Sink`]) so that this module stays safe code;
//! here is everything hosts get wrong: the message is a printf format in which `%` must be
//! `%%` and a literal `#` must be `##` (`#r12#` is a variable reference), the category is
//! never NULL, and nothing is sent for a disabled category.

use std::ffi::CString;

/// Outcome of an FMI call, in the standard's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// The log categories declared in modelDescription.xml, in declaration order.
pub const CATEGORIES: [(&str, &str); 6] = [
    ("logEvents", "Lifecycle calls and their arguments (instantiate, initialise, terminate, reset, FMU state)"),
    ("logStatusWarning", "Calls that return Warning"),
    ("logStatusDiscard", "Calls that return Discard (integration failures; the run ends at the last successful time)"),
    ("logStatusError", "Calls that return Error (wrong state, bad arguments, invalid parameters, model failures)"),
    ("logStatusFatal", "Calls that return Fatal (an internal error; the instance is unusable)"),
    ("logAll", "Everything above"),
];

const ALL: usize = 5;

fn category_of(status: Status) -> usize {
    match status {
        Status::Ok => 0,
        Status::Warning => 1,
        Status::Discard => 2,
        Status::Error => 3,
        Status::Fatal => 4,
    }
}

/// Delivers one message: (instance name, status, category, printf-safe message).
pub type Sink = Box<dyn Fn(&CString, Status, &CString, &CString)>;

pub struct Logger {
    sink: Sink,
    instance_name: CString,
    categories: Vec<CString>,
    enabled: [bool; 6],
    initial: [bool; 6],
    /// FMI 2.0's logger takes the message as a printf format (escaped); FMI 3.0's takes text.
    printf: bool,
}

/// What `loggingOn` at fmi2Instantiate enables. With logging off, problem reports (warning,
/// discard, error, fatal) stay on: otherwise a host like fmpy, which instantiates with
/// logging off, would show a failed call without its reason. fmi2SetDebugLogging can still
/// switch every category off.
fn initial_categories(logging_on: bool) -> [bool; 6] {
    if logging_on { [true; 6] } else { [false, true, true, true, true, false] }
}

/// Makes text safe as a printf format and as an FMI message: `%` -> `%%`, `#` -> `##`, no NUL
/// (would cut the C string), no trailing newline.
pub fn escape(text: &str) -> CString {
    let mut s = String::with_capacity(text.len() + 8);
    for ch in text.trim_end_matches(['\n', '\r']).chars() {
        match ch {
            '%' => s.push_str("%%"),
            '#' => s.push_str("##"),
            '\0' => s.push_str("\\0"),
            c => s.push(c),
        }
    }
    CString::new(s).unwrap_or_default()
}

impl Logger {
    /// FMI 2.0's logger: every message is escaped as a printf format.
    pub fn new(sink: Sink, instance_name: &str, logging_on: bool) -> Logger {
        let init = initial_categories(logging_on);
        Logger {
            sink,
            instance_name: CString::new(instance_name.replace('\0', "")).unwrap_or_default(),
            categories: CATEGORIES.iter().map(|(n, _)| CString::new(*n).unwrap_or_default()).collect(),
            enabled: init,
            initial: init,
            printf: true,
        }
    }

    /// FMI 3.0's logMessage: the message is text, sent as it is (without NUL bytes).
    pub fn plain(sink: Sink, instance_name: &str, logging_on: bool) -> Logger {
        Logger { printf: false, ..Logger::new(sink, instance_name, logging_on) }
    }

    fn text(&self, text: &str) -> CString {
        if self.printf {
            escape(text)
        } else {
            CString::new(text.trim_end_matches(['\n', '\r']).replace('\0', "\\0")).unwrap_or_default()
        }
    }

    pub fn log(&self, status: Status, text: &str) {
        let cat = category_of(status);
        if self.enabled[cat] || self.enabled[ALL] {
            (self.sink)(&self.instance_name, status, &self.categories[cat], &self.text(text));
        }
    }

    /// Logs regardless of the enabled categories: only for a failing fmi2Instantiate, which
    /// the standard requires to report through the logger before returning NULL.
    pub fn log_always(&self, status: Status, text: &str) {
        (self.sink)(&self.instance_name, status, &self.categories[category_of(status)], &self.text(text));
    }

    /// fmi2SetDebugLogging: no categories = all of them.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; 6];
            return Ok(());
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let known: Vec<&str> = CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(format!("unknown log category \"{c}\" (known: {})", known.join(", ")));
                }
            }
        }
        for i in idx {
            self.enabled[i] = on;
        }
        Ok(())
    }

    /// Back to what fmi2Instantiate set up (fmi2Reset).
    pub fn reset(&mut self) {
        self.enabled = self.initial;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    type Seen = Rc<RefCell<Vec<(Status, String, String)>>>;

    fn collecting(on: bool) -> (Logger, Seen) {
        let seen: Seen = Rc::default();
        let s = seen.clone();
        let sink: Sink = Box::new(move |_, st, cat, msg| {
            s.borrow_mut().push((st, cat.to_str().unwrap().into(), msg.to_str().unwrap().into()))
        });
        (Logger::new(sink, "inst", on), seen)
    }

    #[test]
    fn escapes_printf_and_variable_references() {
        assert_eq!(escape("100% #r1# done\n").to_str().unwrap(), "100%% ##r1## done");
        assert_eq!(escape("a\0b").to_str().unwrap(), "a\\0b");
    }

    #[test]
    fn categories_filter_and_never_null() {
        let (mut l, seen) = collecting(false);
        l.log(Status::Ok, "event");
        l.log(Status::Error, "bad");
        assert_eq!(seen.borrow().len(), 1);
        assert_eq!(seen.borrow()[0].1, "logStatusError");
        l.set_debug_logging(true, &["logEvents"]).unwrap();
        l.log(Status::Ok, "event");
        assert_eq!(seen.borrow()[1].1, "logEvents");
        l.set_debug_logging(false, &[]).unwrap();
        l.log(Status::Error, "bad");
        assert_eq!(seen.borrow().len(), 2);
        assert!(l.set_debug_logging(true, &["nope"]).is_err());
        l.reset();
        l.log(Status::Error, "bad");
        assert_eq!(seen.borrow().len(), 3);
    }
}
