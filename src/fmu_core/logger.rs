//! The logger of an instance: the debug-logging settings (categories, on/off) and the
//! importer's callback behind a [`LogSink`] that each FMI layer provides.

use std::ffi::{CStr, CString};
use std::fmt;

use super::{Dialect, Status};
use crate::variables::LOG_CATEGORIES;

/// Log categories, indices into [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// `logEvents`.
    Events = 0,
    /// `logStatusWarning`.
    Warning = 1,
    /// `logStatusError`.
    Error = 2,
    /// `logAll`.
    All = 3,
}

const CATEGORY_CSTR: [&CStr; 4] = [
    c"logEvents",
    c"logStatusWarning",
    c"logStatusError",
    c"logAll",
];

impl Category {
    /// The category's name as in the modelDescription's LogCategories.
    pub fn name(self) -> &'static CStr {
        CATEGORY_CSTR[self as usize]
    }
}

/// Where the messages of an instance go: the importer's callback, called the way its
/// standard says (FMI 2.0's variadic `fmi2CallbackLogger` with `"%s"`, FMI 3.0's
/// `fmi3LogMessageCallback`).
pub trait LogSink {
    /// Whether there is a callback at all.
    fn present(&self) -> bool;
    /// Passes one message (no NUL inside) to the callback.
    fn emit(&self, status: Status, category: Category, message: &CStr);
}

/// The logger of an instance: the master's callback and the debug-logging settings.
///
/// A message is passed to the callback when its status is Error or Fatal (errors are
/// always reported, as the standards allow), or when logging is on and its category is
/// enabled (`logAll` is the category of the call trace; naming it in SetDebugLogging
/// switches every category). The text is formatted only then: nothing is allocated for a
/// message that is not emitted.
pub struct Logger {
    sink: Box<dyn LogSink>,
    /// How the messages name states and types (the words of the layer's standard).
    pub dialect: &'static Dialect,
    /// `loggingOn` of the instantiation (restored by Reset).
    initial_on: bool,
    on: bool,
    enabled: [bool; 4],
}

impl Logger {
    /// A logger with the layer's sink and words.
    pub fn new(sink: Box<dyn LogSink>, dialect: &'static Dialect, logging_on: bool) -> Self {
        Self {
            sink,
            dialect,
            initial_on: logging_on,
            on: logging_on,
            enabled: [true; 4],
        }
    }

    /// Whether a message of this status and category would be emitted.
    pub fn enabled(&self, status: Status, cat: Category) -> bool {
        self.sink.present() && (status >= Status::Error || (self.on && self.enabled[cat as usize]))
    }

    /// Emits a message (if enabled) through the sink.
    pub fn log(&self, status: Status, cat: Category, args: fmt::Arguments<'_>) {
        if !self.enabled(status, cat) {
            return;
        }
        let text = fmt::format(args).replace('\0', " ");
        let Ok(msg) = CString::new(text) else {
            return;
        };
        self.sink.emit(status, cat, &msg);
    }

    /// Logs an error (always emitted when there is a logger).
    pub fn error(&self, args: fmt::Arguments<'_>) {
        self.log(Status::Error, Category::Error, args);
    }

    /// Logs a warning under `logStatusWarning`.
    pub fn warning(&self, args: fmt::Arguments<'_>) {
        self.log(Status::Warning, Category::Warning, args);
    }
    /// SetDebugLogging: with no categories (or with `logAll`) `on` applies to all;
    /// otherwise to the listed ones (and logging is on while any category is). Unknown names are refused and nothing
    /// is changed.
    pub fn set_debug_logging<'a>(
        &mut self,
        on: bool,
        categories: impl Iterator<Item = Option<&'a str>>,
    ) -> Result<(), String> {
        let mut enabled = self.enabled;
        let mut any = false;
        for c in categories {
            any = true;
            let Some(c) = c else {
                return Err("a category name is NULL or not UTF-8".into());
            };
            match LOG_CATEGORIES.iter().position(|(n, _)| *n == c) {
                Some(i) if i == Category::All as usize => enabled = [on; 4],
                Some(i) => enabled[i] = on,
                None => return Err(format!("unknown log category \"{c}\"")),
            }
        }
        if any {
            self.enabled = enabled;
            self.on = enabled.iter().any(|e| *e);
        } else {
            self.enabled = [on; 4];
            self.on = on;
        }
        Ok(())
    }

    /// Back to the settings of the instantiation.
    pub fn reset(&mut self) {
        self.on = self.initial_on;
        self.enabled = [true; 4];
    }
}
