//! Nothing stays allocated after the library is unloaded. A master that loads and unloads
//! the FMU between runs (dlopen/dlclose) must not leak: the process-wide items of the FMU
//! (the variable table and the GUID) are built lazily on first use and released by a
//! destructor in `.fini_array`, which the dynamic loader runs at dlclose (and the C runtime
//! at exit, when the crate is linked into an executable). The quiet panic hook of
//! [`super::boundary`] allocates nothing.
//!
//! [`Releasable`] is the storage of such an item: lazily initialised, lock-free, and
//! releasable once no code of the library runs any more. Each item registers itself in a
//! process-wide registry when it is built, and the destructor releases what the registry
//! holds: this module knows nothing of the items (the variable tables, the GUIDs, the FMI 3.0
//! instantiation token) that use it.

use std::sync::atomic::{AtomicPtr, Ordering};
use std::sync::Mutex;

/// An item that can be released at unload (a built [`Releasable`]).
trait Release: Sync {
    /// Drops the value.
    ///
    /// # Safety
    ///
    /// As [`Releasable::release`].
    unsafe fn release_now(&self);
}

/// The built items, in the order they were built (each one registered by the call of
/// [`Releasable::get_or_init`] that built it).
static REGISTRY: Mutex<Vec<&'static dyn Release>> = Mutex::new(Vec::new());

/// Registers a freshly built item.
fn register(item: &'static dyn Release) {
    let mut r = REGISTRY.lock().unwrap_or_else(|e| e.into_inner());
    r.push(item);
}

/// A lazily built, process-wide value that can be released at unload.
pub struct Releasable<T> {
    ptr: AtomicPtr<T>,
}

impl<T> Releasable<T> {
    /// An empty slot.
    pub const fn new() -> Self {
        Self {
            ptr: AtomicPtr::new(std::ptr::null_mut()),
        }
    }

    /// The value, built by `init` on first use. Two threads racing on the first use may both
    /// build it; one value wins and the other is dropped.
    pub fn get_or_init(&'static self, init: impl FnOnce() -> T) -> &'static T {
        let mut p = self.ptr.load(Ordering::Acquire);
        if p.is_null() {
            let fresh = Box::into_raw(Box::new(init()));
            p = match self.ptr.compare_exchange(
                std::ptr::null_mut(),
                fresh,
                Ordering::AcqRel,
                Ordering::Acquire,
            ) {
                Ok(_) => {
                    register(self);
                    fresh
                }
                Err(winner) => {
                    // SAFETY: `fresh` came from Box::into_raw above and was never shared.
                    drop(unsafe { Box::from_raw(fresh) });
                    winner
                }
            };
        }
        // SAFETY: a non-null pointer in the slot is a leaked Box that stays valid until
        // `release`, which runs only when no code of the library runs any more.
        unsafe { &*p }
    }

    /// Drops the value (the next use builds it again).
    ///
    /// # Safety
    ///
    /// No reference returned by [`Releasable::get_or_init`] may be used afterwards: call it
    /// only when the library is being unloaded (or the process ends).
    pub unsafe fn release(&self) {
        let p = self.ptr.swap(std::ptr::null_mut(), Ordering::AcqRel);
        if !p.is_null() {
            drop(Box::from_raw(p));
        }
    }

    /// Whether the value is built.
    pub fn is_built(&self) -> bool {
        !self.ptr.load(Ordering::Acquire).is_null()
    }
}

impl<T> Default for Releasable<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T> Release for Releasable<T> {
    unsafe fn release_now(&self) {
        self.release();
    }
}

/// Releases the process-wide items (the library is being unloaded or the process ends).
extern "C" fn release_at_unload() {
    // nothing may unwind out of a destructor called by the C runtime
    let _ = std::panic::catch_unwind(|| {
        let items = std::mem::take(&mut *REGISTRY.lock().unwrap_or_else(|e| e.into_inner()));
        for item in items.iter().rev() {
            // SAFETY: the loader runs this when the library is unloaded (or at exit): no FMU
            // function runs any more, so no reference into an item is in use.
            unsafe { item.release_now() };
        }
        // `items` (the registry's storage) is dropped here: nothing stays allocated
    });
}

#[cfg(target_os = "linux")]
#[used]
#[link_section = ".fini_array"]
static RELEASE_AT_UNLOAD: extern "C" fn() = release_at_unload;
