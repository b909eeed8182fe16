//! Nothing stays allocated after the library is unloaded. A master that loads and unloads
//! the FMU between runs (dlopen/dlclose, LoadLibrary/FreeLibrary) must not leak: the
//! process-wide items of the FMU (the variable table and the GUID) are built lazily on first
//! use and released by a destructor that the platform's loader runs at unload:
//!
//! - Linux: a function in `.fini_array`, run at dlclose (and by the C runtime at exit, when
//!   the crate is linked into an executable);
//! - Windows: a TLS callback (a function in `.CRT$XLB`, which the loader calls with the same
//!   notifications as `DllMain`, without the DLL exporting anything), released on
//!   `DLL_PROCESS_DETACH` at `FreeLibrary`; at process exit (the reserved argument not NULL)
//!   nothing is released, as Microsoft's DllMain guidance asks;
//! - macOS: an initialiser in `__DATA,__mod_init_func` registers the destructor with
//!   `__cxa_atexit` for this image (`__dso_handle`), as C++ static destructors are, which
//!   dyld runs at dlclose of the image and libSystem at exit.
//!
//! The release takes the registry's lock with `try_lock`: a thread that died holding it (at
//! process exit) leaves the items to the operating system instead of a deadlock. The quiet
//! panic hook of [`super::boundary`] allocates nothing.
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
        let mut registry = match REGISTRY.try_lock() {
            Ok(r) => r,
            Err(std::sync::TryLockError::Poisoned(e)) => e.into_inner(),
            Err(std::sync::TryLockError::WouldBlock) => return,
        };
        let items = std::mem::take(&mut *registry);
        drop(registry);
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

/// The TLS callback of the DLL: `reason` 0 is `DLL_PROCESS_DETACH`, and `reserved` is NULL
/// when the DLL is unloaded by `FreeLibrary` (not NULL at process exit).
#[cfg(windows)]
unsafe extern "system" fn on_dll_notification(
    _module: *mut std::ffi::c_void,
    reason: u32,
    reserved: *mut std::ffi::c_void,
) {
    const DLL_PROCESS_DETACH: u32 = 0;
    if reason == DLL_PROCESS_DETACH && reserved.is_null() {
        release_at_unload();
    }
}

#[cfg(windows)]
#[used]
#[link_section = ".CRT$XLB"]
static RELEASE_AT_UNLOAD: unsafe extern "system" fn(
    *mut std::ffi::c_void,
    u32,
    *mut std::ffi::c_void,
) = on_dll_notification;

#[cfg(target_vendor = "apple")]
mod apple {
    extern "C" {
        /// The Mach-O header of this image, defined by the linker.
        static __dso_handle: u8;
        fn __cxa_atexit(
            f: extern "C" fn(*mut std::ffi::c_void),
            arg: *mut std::ffi::c_void,
            dso: *const u8,
        ) -> i32;
    }

    extern "C" fn release(_: *mut std::ffi::c_void) {
        super::release_at_unload();
    }

    /// Run by dyld when the image is loaded: registers the release for this image.
    extern "C" fn register_release() {
        // SAFETY: `__dso_handle` is this image's header; `release` is a function of the
        // image, which dyld calls at dlclose before it unmaps the image.
        unsafe {
            __cxa_atexit(
                release,
                std::ptr::null_mut(),
                std::ptr::addr_of!(__dso_handle),
            );
        }
    }

    #[used]
    #[link_section = "__DATA,__mod_init_func"]
    static REGISTER_RELEASE: extern "C" fn() = register_release;
}
