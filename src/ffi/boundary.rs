//! The panic boundary of the C ABI.
//!
//! Every exported function runs its body through [`guard`]: `std::panic::catch_unwind`, and
//! on a panic the panic message (with its source location) comes back as an `Err` for the
//! caller to send to the FMU's logger; the instance is then poisoned (state Fatal).
//!
//! Nothing is printed to stderr: the default panic hook would print, so on first use a
//! process-wide hook is installed once (`std::sync::Once`) that *chains* to the hook that was
//! in place before it. The new hook consults a thread-local flag set only while an FMU
//! function body runs on that thread: inside the boundary it records the message in a
//! thread-local slot (no output); anywhere else it calls the previous hook, so the host's
//! own panics are reported exactly as before. This hook is the only process-global state the
//! FMU installs; it allocates nothing (see [`install_hook`]). If the host replaces the hook later, an FMU panic is still caught (never
//! unwinds into C) but may then be printed by the host's hook.

use std::any::Any;
use std::cell::{Cell, RefCell};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Mutex, Once};

use super::stack;

thread_local! {
    /// True while an FMU function body runs on this thread.
    static INSIDE: Cell<bool> = const { Cell::new(false) };
    /// Message of the last panic caught inside the boundary on this thread.
    static LAST: RefCell<Option<String>> = const { RefCell::new(None) };
}

static HOOK: Once = Once::new();

type Hook = Box<dyn Fn(&std::panic::PanicHookInfo<'_>) + Sync + Send + 'static>;

/// The hook that was in place before ours (called for panics outside the boundary).
static PREVIOUS: Mutex<Option<Hook>> = Mutex::new(None);

/// Installs the chaining, quiet-inside-the-boundary panic hook (once per process).
///
/// Nothing is allocated: the hook is a closure without captures (a zero-sized box), and the
/// previous hook is kept in a static (the default hook, which is what a cdylib's own
/// standard library has, is zero-sized too). So nothing is left behind at dlclose.
pub fn install_hook() {
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        if let Ok(mut p) = PREVIOUS.lock() {
            *p = Some(previous);
        }
        std::panic::set_hook(Box::new(|info| {
            let inside = INSIDE.try_with(|f| f.get()).unwrap_or(false);
            if inside {
                let msg = info.to_string();
                let _ = LAST.try_with(|l| {
                    if let Ok(mut l) = l.try_borrow_mut() {
                        *l = Some(msg);
                    }
                });
            } else if let Ok(p) = PREVIOUS.lock() {
                if let Some(previous) = p.as_ref() {
                    previous(info);
                }
            }
        }));
    });
}

/// The message carried by a panic payload (`&str` or `String`), or a placeholder.
pub fn payload_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic with a non-string payload".to_string()
    }
}

/// Runs `f` behind `catch_unwind`; a panic becomes `Err(message)` (with the source location
/// when the quiet hook saw it), and nothing is printed. `f` gets at least [`stack::CALL`]
/// bytes of stack: on a host thread with less left it runs on the helper thread.
pub fn guard<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    guard_with(stack::CALL, f)
}

/// [`guard`] for a body that needs `need` bytes of stack as a whole (the instantiation
/// functions, whose refusals build the model descriptions to name the models they know).
pub fn guard_with<R>(need: usize, f: impl FnOnce() -> R) -> Result<R, String> {
    catch(|| stack::with_stack_here(need, f))
}

/// The panic boundary itself, on the calling thread whatever its stack (the helper thread's
/// body runs behind it).
pub(super) fn catch<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    install_hook();
    let was_inside = INSIDE.with(|i| i.replace(true));
    let result = catch_unwind(AssertUnwindSafe(f));
    INSIDE.with(|i| i.set(was_inside));
    result.map_err(|payload| {
        let seen = LAST.with(|l| l.borrow_mut().take());
        let msg = seen.unwrap_or_else(|| payload_message(payload.as_ref()));
        // Dropping a payload can itself panic (a payload with a panicking Drop): contain it.
        let _ = catch_unwind(AssertUnwindSafe(move || drop(payload)));
        msg
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_an_error_with_its_message() {
        let r: Result<(), String> = guard(|| panic!("boom {}", 42));
        let msg = r.unwrap_err();
        assert!(msg.contains("boom 42"), "{msg}");
        assert!(msg.contains("boundary.rs"), "{msg}");
        assert_eq!(guard(|| 7), Ok(7));
    }

    #[test]
    fn nested_guards_restore_the_flag() {
        let r = guard(|| guard(|| panic!("inner")).unwrap_err());
        assert!(r.unwrap().contains("inner"));
        assert!(!INSIDE.with(|i| i.get()));
    }
}
