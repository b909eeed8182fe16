//! Small host stacks. Some hosts call the FMU on threads with little stack (musl's default
//! thread stack is 128 KiB). The instance, its simulations and the FMU states live on the
//! heap, and the FMI layer copies nothing large by value; but the physics itself needs more
//! stack than that in two places (measured, release build): building a `Simulation`
//! (`Simulation::new`, about 245 KB in the cdylib and up to 400 KB in other builds, mostly the
//! inverse-kinematics and inverse-dynamics frames of the first evaluation) and
//! `Simulation::restore` (about 135 KB, because it contains an inlined `Simulation::new`). A
//! step needs 88 KB in the cdylib and up to 256 KB in other builds (see [`STEP`]).
//!
//! Instantiation needs [`BUILD`] as a whole: its refusals (a wrong GUID or token) build the
//! model descriptions of every model to name their GUIDs. Every other exported function asks
//! for [`CALL`] before it starts (through the panic boundary).
//!
//! [`with_stack`] runs such a call inline when the calling thread has enough stack left, and
//! otherwise on a helper thread with a large stack that it waits for (so the call stays
//! synchronous, as the standard requires). On an ordinary thread (8 MiB main thread, 2 MiB
//! Rust threads, 1 MiB Windows threads) nothing changes and nothing is allocated.
//!
//! The stack left is known on Linux (glibc's `pthread_getattr_np`), macOS
//! (`pthread_get_stackaddr_np`) and Windows (`GetCurrentThreadStackLimits`); the helper is a
//! POSIX thread on Linux and macOS and a std thread on Windows.

use std::cell::Cell;
use std::panic::resume_unwind;

use super::boundary;

/// Stack that `Simulation::new` and `Simulation::restore` may use. Measured on threads of
/// chosen stack sizes in a release binary linking the crate: `new` fails at 300 KiB and runs at
/// 400 KiB; the inlining differs between builds, so the bound keeps a factor of 2.5.
pub const BUILD: usize = 1024 * 1024;
/// Stack that one `Simulation::step` or `Simulation::set_params` may use. Measured the same
/// way: 300 steps of the default run fail at 200 KiB and run at 256 KiB (in the cdylib a
/// painted stack showed 88 KB, so the need depends on the build's inlining); the bound keeps a
/// margin over the larger figure. A `set_params` that changes the tasks re-solves the
/// whole-cycle motion and rebuilds the cache; a painted stack showed 81 KiB for it (and 42 KiB
/// for 2 000 steps, 220 KiB for a `Simulation::new` with its homotopy) in a release binary.
/// A thread with less stack left runs the step on the helper.
pub const STEP: usize = 384 * 1024;
/// Stack that any exported function may use before it reaches one of the calls above (copying
/// arguments, checking the state machine, formatting a log line, reading and writing values).
/// Every function body of the two C layers runs behind [`boundary::guard`], which asks for this
/// much; a host thread with less stack left than that (a 64 KiB thread, or a 128 KiB one deep
/// in the host's own frames) runs the whole call on the helper.
pub const CALL: usize = 48 * 1024;
/// Stack of the helper thread.
const HELPER: usize = 4 * 1024 * 1024;

thread_local! {
    /// Lowest usable stack address of this thread: 0 not yet asked, `usize::MAX` unknown.
    /// Asked once per thread: glibc's pthread_getattr_np allocates, and for the main thread
    /// reads /proc/self/maps, which must not happen on every step. (A plain `Cell` without
    /// a destructor: nothing is registered that would keep the library from unloading.)
    static STACK_LOW: Cell<usize> = const { Cell::new(0) };
}

/// The lowest usable stack address of the calling thread (above its guard page): glibc's
/// `pthread_getattr_np` on Linux.
#[cfg(target_os = "linux")]
fn query_stack_low() -> Option<usize> {
    // SAFETY: pthread_getattr_np fills `attr` for the calling thread; the attribute object
    // is destroyed after use, and only plain integers are read from it.
    unsafe {
        let mut attr: libc::pthread_attr_t = std::mem::zeroed();
        if libc::pthread_getattr_np(libc::pthread_self(), &mut attr) != 0 {
            return None;
        }
        let mut addr: *mut libc::c_void = std::ptr::null_mut();
        let mut size: libc::size_t = 0;
        let mut guard: libc::size_t = 0;
        let ok = libc::pthread_attr_getstack(&attr, &mut addr, &mut size) == 0;
        let _ = libc::pthread_attr_getguardsize(&attr, &mut guard);
        libc::pthread_attr_destroy(&mut attr);
        // the stack grows down from addr + size to addr (the guard page is counted inside
        // for threads that glibc created)
        ok.then_some(addr as usize + guard)
    }
}

/// The lowest usable stack address of the calling thread: on macOS the thread's stack top
/// (`pthread_get_stackaddr_np`, the highest address) less its size, above one guard page.
#[cfg(target_vendor = "apple")]
fn query_stack_low() -> Option<usize> {
    // SAFETY: both functions only read the calling thread's own descriptor.
    let (top, size) = unsafe {
        let me = libc::pthread_self();
        (
            libc::pthread_get_stackaddr_np(me) as usize,
            libc::pthread_get_stacksize_np(me),
        )
    };
    (top > size && size > 0).then(|| top - size + 16 * 1024)
}

/// The lowest usable stack address of the calling thread: on Windows the reserved stack's
/// low limit (`GetCurrentThreadStackLimits`, Windows 8 and later) above the guard pages
/// and the stack guarantee of the overflow handler (16 KiB kept free).
#[cfg(windows)]
fn query_stack_low() -> Option<usize> {
    #[link(name = "kernel32")]
    extern "system" {
        fn GetCurrentThreadStackLimits(low: *mut usize, high: *mut usize);
    }
    let (mut low, mut high) = (0usize, 0usize);
    // SAFETY: the function writes the calling thread's two stack limits into the pointers.
    unsafe { GetCurrentThreadStackLimits(&mut low, &mut high) };
    (high > low && low > 0).then_some(low + 16 * 1024)
}

/// Other platforms: not known (every call runs inline).
#[cfg(not(any(target_os = "linux", target_vendor = "apple", windows)))]
fn query_stack_low() -> Option<usize> {
    None
}

/// Bytes of stack left below the caller's frame on this thread, when the platform tells.
pub fn remaining() -> Option<usize> {
    let marker = 0u8;
    let here = std::ptr::addr_of!(marker) as usize;
    let low = STACK_LOW
        .try_with(|c| {
            if c.get() == 0 {
                c.set(query_stack_low().unwrap_or(usize::MAX));
            }
            c.get()
        })
        .ok()?;
    (low != usize::MAX).then(|| here.saturating_sub(low))
}

#[inline(never)]
fn inline<R>(f: impl FnOnce() -> R) -> R {
    f()
}

/// A call handed to the helper thread, and its result.
struct Job<F, R> {
    f: Option<F>,
    result: Option<Result<R, String>>,
}

/// Body of the helper thread: runs the job inside the panic boundary (nothing unwinds out
/// of this C-ABI function; a panic comes back as its message).
#[cfg(unix)]
extern "C" fn run_job<F: FnOnce() -> R, R>(job: *mut libc::c_void) -> *mut libc::c_void {
    // SAFETY: `job` is the `Job<F, R>` of `with_stack`, which waits for this thread to end
    // before it touches the job again.
    let job = unsafe { &mut *(job as *mut Job<F, R>) };
    if let Some(f) = job.f.take() {
        job.result = Some(boundary::catch(f));
    }
    std::ptr::null_mut()
}

/// Runs the job on a new POSIX thread with a HELPER-sized stack and waits for it; false if
/// no thread could be started (the job is then untouched).
#[cfg(unix)]
fn run_on_helper<F: FnOnce() -> R, R>(job: &mut Job<F, R>) -> bool {
    // Plain pthreads, not std::thread: std would register a thread-local destructor on the
    // calling (host) thread, which keeps glibc from unloading the library at dlclose.
    // SAFETY: the attribute object is initialised before use and destroyed after; the
    // thread receives a pointer to `job`, which outlives it because pthread_join waits for
    // the thread to end before this function returns.
    unsafe {
        let mut attr: libc::pthread_attr_t = std::mem::zeroed();
        if libc::pthread_attr_init(&mut attr) != 0 {
            return false;
        }
        let mut ok = libc::pthread_attr_setstacksize(&mut attr, HELPER) == 0;
        let mut thread: libc::pthread_t = std::mem::zeroed();
        if ok {
            ok = libc::pthread_create(
                &mut thread,
                &attr,
                run_job::<F, R>,
                job as *mut Job<F, R> as *mut libc::c_void,
            ) == 0;
        }
        libc::pthread_attr_destroy(&mut attr);
        if ok {
            libc::pthread_join(thread, std::ptr::null_mut());
        }
        ok
    }
}

/// Runs the job on a scoped std thread with a HELPER-sized stack and waits for it; false if
/// no thread could be started (the job is then untouched). Windows unloads a DLL whatever
/// thread-local destructors are registered, so std's threads serve there.
#[cfg(not(unix))]
fn run_on_helper<F: FnOnce() -> R + Send, R: Send>(job: &mut Job<F, R>) -> bool {
    std::thread::scope(|s| {
        let started = std::thread::Builder::new()
            .stack_size(HELPER)
            .spawn_scoped(s, || {
                if let Some(f) = job.f.take() {
                    job.result = Some(boundary::catch(f));
                }
            });
        // the body catches every panic, so join returns Ok
        started.map(|h| h.join().is_ok()).unwrap_or(false)
    })
}

/// Runs `f`, which needs up to `need` bytes of stack: inline if the thread has that much
/// left, otherwise on a helper thread with a 4 MiB stack, waiting for it (a panic of `f` is
/// carried back and resumed here, inside the caller's panic boundary). If no thread can be
/// started, `f` runs inline.
pub fn with_stack<R: Send>(need: usize, f: impl FnOnce() -> R + Send) -> R {
    if remaining().is_none_or(|r| r >= need) {
        return inline(f);
    }
    let mut job = Job {
        f: Some(f),
        result: None,
    };
    if !run_on_helper(&mut job) {
        if let Some(f) = job.f.take() {
            return inline(f);
        }
    }
    match job.result {
        Some(Ok(v)) => v,
        Some(Err(msg)) => resume_unwind(Box::new(msg)),
        None => resume_unwind(Box::new(String::from(
            "the helper thread did not run its job",
        ))),
    }
}

/// A value moved to the helper thread and back although its type is not `Send` (raw
/// pointers of the C arguments, the host's callbacks).
struct Carried<T>(T);

// SAFETY: a `Carried` value is only moved between the calling thread and the helper of one
// `with_stack` call. The calling thread is blocked in pthread_join for the whole time the helper
// holds it (pthread_create and pthread_join order every access), so the value is never used
// by two threads at once; nothing in it is bound to the identity of a thread (no lock guard,
// no thread-local reference).
unsafe impl<T> Send for Carried<T> {}

impl<T> Carried<T> {
    fn into_inner(self) -> T {
        self.0
    }
}

/// [`with_stack`] for a call whose closure or result is not `Send`: the C layers' function
/// bodies, which hold the host's raw pointers and callbacks. See [`Carried`] for why moving
/// them to the helper and back is sound.
pub fn with_stack_here<R>(need: usize, f: impl FnOnce() -> R) -> R {
    let f = Carried(f);
    with_stack(need, move || Carried(f.into_inner()())).into_inner()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_remaining_stack_is_known_and_a_small_thread_uses_the_helper() {
        let main = remaining().expect("remaining stack");
        assert!(main > 16 * 1024, "{main}");
        let h = std::thread::Builder::new()
            .stack_size(128 * 1024)
            .spawn(|| {
                let left = remaining().unwrap();
                assert!(left < 128 * 1024 && left > 64 * 1024, "{left}");
                let outer = std::thread::current().id();
                let (id, deep) = with_stack(BUILD, || {
                    (std::thread::current().id(), remaining().unwrap())
                });
                assert_ne!(id, outer, "ran on the helper");
                assert!(deep > BUILD, "{deep}");
                let id = with_stack(16 * 1024, || std::thread::current().id());
                assert_eq!(id, outer, "ran inline");
                let r = boundary::guard(|| with_stack(BUILD, || panic!("helper panic")));
                assert!(r.unwrap_err().contains("helper panic"));
            })
            .unwrap();
        h.join().unwrap();
    }
}
