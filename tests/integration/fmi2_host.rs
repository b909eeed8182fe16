//! The FMU in hostile hosts: a whole session on a thread with a 128 KiB stack (musl's
//! default thread stack), the cdylib loaded, run and unloaded three times with nothing left
//! allocated, and foreign pointers passed as instance or FMU state refused after reading
//! only their first bytes.

use std::ffi::{c_void, CString};
use std::ptr;

use kayak_ergometer::fmi2::*;
use kayak_ergometer::variables;

use crate::fmi2_common::{self, callbacks, resources, Log};

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Setup = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
type Unary = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
type GetReal = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Real,
) -> fmi2Status;
type SetReal = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
) -> fmi2Status;
type GetState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type SetState = unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
type StateSize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
type Serialize =
    unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
type Deserialize =
    unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;

/// The FMI functions a session uses: of this process (the rlib) or of a loaded cdylib.
struct Api {
    instantiate: Instantiate,
    setup: Setup,
    enter: Unary,
    exit: Unary,
    terminate: Unary,
    reset: Unary,
    free: Free,
    do_step: DoStep,
    get_real: GetReal,
    set_real: SetReal,
    get_state: GetState,
    set_state: SetState,
    free_state: GetState,
    state_size: StateSize,
    serialize: Serialize,
    deserialize: Deserialize,
}

fn in_process() -> Api {
    Api {
        instantiate: fmi2Instantiate,
        setup: fmi2SetupExperiment,
        enter: fmi2EnterInitializationMode,
        exit: fmi2ExitInitializationMode,
        terminate: fmi2Terminate,
        reset: fmi2Reset,
        free: fmi2FreeInstance,
        do_step: fmi2DoStep,
        get_real: fmi2GetReal,
        set_real: fmi2SetReal,
        get_state: fmi2GetFMUstate,
        set_state: fmi2SetFMUstate,
        free_state: fmi2FreeFMUstate,
        state_size: fmi2SerializedFMUstateSize,
        serialize: fmi2SerializeFMUstate,
        deserialize: fmi2DeSerializeFMUstate,
    }
}

/// A whole session: instantiate, set up, initialise (with outputs read in
/// InitializationMode), 150 steps with a tunable parameter changed on the way, FMU state
/// get/set, serialise/deserialise, reset and a second run, terminate, free. Returns the
/// trolley position at the end of the first run, and the log.
fn session(api: &Api, uri: &str) -> (f64, Vec<fmi2_common::Line>) {
    let log = Box::<Log>::default();
    let cb = callbacks(&log);
    let name = CString::new("host").unwrap();
    let guid = CString::new(variables::guid()).unwrap();
    let uri = CString::new(uri).unwrap();
    let x = [variables::by_name("trolley.position").unwrap().vr];
    let a1 = [variables::by_name("bungee.a1").unwrap().vr];
    let h = 1e-3;
    unsafe {
        let c = (api.instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            &*cb,
            fmi2False,
            fmi2True,
        );
        assert!(!c.is_null(), "{}", log.text());
        let ok = |s: fmi2Status| assert_eq!(s, fmi2OK, "{}", log.text());
        ok((api.setup)(c, fmi2True, 1e-6, 0.0, fmi2False, 0.0));
        ok((api.enter)(c));
        let mut v = [f64::NAN];
        ok((api.get_real)(c, x.as_ptr(), 1, v.as_mut_ptr()));
        assert!(v[0].is_finite());
        ok((api.exit)(c));
        let mut t = 0.0;
        for k in 0..150 {
            if k == 60 {
                ok((api.set_real)(c, a1.as_ptr(), 1, [-400.0].as_ptr()));
            }
            ok((api.do_step)(c, t, h, fmi2True));
            t += h;
        }
        let mut state: fmi2FMUstate = ptr::null_mut();
        ok((api.get_state)(c, &mut state));
        let mut size = 0usize;
        ok((api.state_size)(c, state, &mut size));
        let mut bytes = vec![0u8; size];
        ok((api.serialize)(
            c,
            state,
            bytes.as_mut_ptr() as *mut fmi2Byte,
            size,
        ));
        ok((api.get_real)(c, x.as_ptr(), 1, v.as_mut_ptr()));
        let at_150 = v[0];
        for _ in 0..20 {
            ok((api.do_step)(c, t, h, fmi2True));
            t += h;
        }
        let mut copy: fmi2FMUstate = ptr::null_mut();
        ok((api.deserialize)(
            c,
            bytes.as_ptr() as *const fmi2Byte,
            size,
            &mut copy,
        ));
        ok((api.set_state)(c, copy));
        ok((api.get_real)(c, x.as_ptr(), 1, v.as_mut_ptr()));
        assert_eq!(v[0].to_bits(), at_150.to_bits(), "restored state");
        ok((api.free_state)(c, &mut copy));
        ok((api.free_state)(c, &mut state));
        ok((api.reset)(c));
        // after a reset: a state restored into an instance without a simulation
        ok((api.deserialize)(
            c,
            bytes.as_ptr() as *const fmi2Byte,
            size,
            &mut copy,
        ));
        ok((api.set_state)(c, copy));
        ok((api.free_state)(c, &mut copy));
        ok((api.reset)(c));
        ok((api.setup)(c, fmi2False, 0.0, 0.0, fmi2True, 0.01));
        ok((api.enter)(c));
        ok((api.exit)(c));
        for k in 0..10 {
            ok((api.do_step)(c, k as f64 * h, h, fmi2True));
        }
        ok((api.terminate)(c));
        (api.free)(c);
        (at_150, log.take())
    }
}

#[test]
fn a_whole_session_runs_on_a_128_kib_stack() {
    let (_dir, uri) = resources();
    let reference = session(&in_process(), &uri).0;
    let small = std::thread::Builder::new()
        .stack_size(128 * 1024)
        .spawn(move || session(&in_process(), &uri))
        .unwrap()
        .join()
        .expect("the session on a 128 KiB stack");
    assert_eq!(small.0.to_bits(), reference.to_bits(), "same result");
    // no Rust debug formatting in the log text
    for l in &small.1 {
        for bad in ["Some(", "None", "{:?}"] {
            assert!(!l.message.contains(bad), "{}", l.message);
        }
    }
    assert!(
        small.1.iter().any(|l| l
            .message
            .contains("fmi2SetupExperiment: tolerance 0.000001")
            || l.message.contains("fmi2SetupExperiment: tolerance 1e-6")),
        "{:?}",
        small.1.iter().map(|l| &l.message).collect::<Vec<_>>()
    );
}

// ------------------------------------------------------------------- load / unload

/// The cdylib next to this test binary (cargo builds it with the tests).
fn cdylib() -> std::path::PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let name = "libkayak_ergometer.so";
    [deps.join(name), deps.parent().unwrap().join(name)]
        .into_iter()
        .find(|p| p.is_file())
        .unwrap_or_else(|| panic!("{name} not found next to {}", exe.display()))
}

struct Lib(*mut c_void);

impl Lib {
    fn open(path: &std::path::Path) -> Self {
        let p = CString::new(path.to_str().unwrap()).unwrap();
        let h = unsafe { libc::dlopen(p.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!h.is_null(), "dlopen {}", path.display());
        Self(h)
    }
    fn sym<T: Copy>(&self, name: &str) -> T {
        let n = CString::new(name).unwrap();
        let p = unsafe { libc::dlsym(self.0, n.as_ptr()) };
        assert!(!p.is_null(), "dlsym {name}");
        assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<*mut c_void>());
        unsafe { std::mem::transmute_copy(&p) }
    }
    fn api(&self) -> Api {
        Api {
            instantiate: self.sym("fmi2Instantiate"),
            setup: self.sym("fmi2SetupExperiment"),
            enter: self.sym("fmi2EnterInitializationMode"),
            exit: self.sym("fmi2ExitInitializationMode"),
            terminate: self.sym("fmi2Terminate"),
            reset: self.sym("fmi2Reset"),
            free: self.sym("fmi2FreeInstance"),
            do_step: self.sym("fmi2DoStep"),
            get_real: self.sym("fmi2GetReal"),
            set_real: self.sym("fmi2SetReal"),
            get_state: self.sym("fmi2GetFMUstate"),
            set_state: self.sym("fmi2SetFMUstate"),
            free_state: self.sym("fmi2FreeFMUstate"),
            state_size: self.sym("fmi2SerializedFMUstateSize"),
            serialize: self.sym("fmi2SerializeFMUstate"),
            deserialize: self.sym("fmi2DeSerializeFMUstate"),
        }
    }
    fn close(self) {
        assert_eq!(unsafe { libc::dlclose(self.0) }, 0);
    }
}

fn is_loaded(path: &std::path::Path) -> bool {
    let p = CString::new(path.to_str().unwrap()).unwrap();
    let h = unsafe { libc::dlopen(p.as_ptr(), libc::RTLD_NOW | libc::RTLD_NOLOAD) };
    if h.is_null() {
        false
    } else {
        unsafe { libc::dlclose(h) };
        true
    }
}

/// Bytes in use in the C heap (every arena), where the cdylib's own standard library
/// allocates (exact with glibc's thread cache off, as the parent sets it).
fn heap_in_use() -> usize {
    unsafe { libc::mallinfo2() }.uordblks
}

fn load_run_unload(lib: &std::path::Path, uri: &str) -> f64 {
    let l = Lib::open(lib);
    let x = session(&l.api(), uri).0;
    l.close();
    assert!(!is_loaded(lib), "dlclose did not unload the library");
    x
}

/// Runs only as the child process of `three_load_run_unload_cycles_leave_nothing_allocated`
/// (one thread, nothing else running).
#[test]
fn unload_child() {
    if std::env::var_os("KAYAK_UNLOAD_CHILD").is_none() {
        return;
    }
    let lib = cdylib();
    let (_dir, uri) = resources();
    let uri = CString::new(uri).unwrap().into_string().unwrap();
    // a first cycle warms up what the C library keeps for itself (dlerror buffers, ...);
    // it runs on a 128 KiB stack, so that a freshly loaded library builds its variable table
    // and GUID there too
    let x0 = {
        let (lib, uri) = (lib.clone(), uri.clone());
        std::thread::Builder::new()
            .stack_size(128 * 1024)
            .spawn(move || load_run_unload(&lib, &uri))
            .unwrap()
            .join()
            .expect("a first session of a fresh library on a 128 KiB stack")
    };
    let before = heap_in_use();
    for _ in 0..3 {
        assert_eq!(load_run_unload(&lib, &uri).to_bits(), x0.to_bits());
    }
    let after = heap_in_use();
    println!(
        "UNLOAD-LEAK {} bytes over 3 cycles",
        after as i64 - before as i64
    );
}

#[test]
fn three_load_run_unload_cycles_leave_nothing_allocated() {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "fmi2_host::unload_child",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("KAYAK_UNLOAD_CHILD", "1")
        // glibc's per-thread cache holds freed chunks that mallinfo2 counts as in use
        .env("GLIBC_TUNABLES", "glibc.malloc.tcache_count=0")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stdout}\n{stderr}");
    let leak: i64 = stdout
        .lines()
        .find_map(|l| l.split_once("UNLOAD-LEAK ").map(|(_, rest)| rest))
        .and_then(|l| l.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no measurement: {stdout}\n{stderr}"));
    println!("heap growth over three load/run/unload cycles: {leak} bytes");
    // the variable table alone is about 110 kB; allow a little for the C library
    assert!(
        leak < 16 * 1024,
        "{leak} bytes stay allocated after three cycles"
    );
}

/// Runs only as the child process of `refusals_of_a_fresh_library_run_on_a_128_kib_stack`:
/// the cdylib is loaded fresh, so its GUIDs and model descriptions are built by the refusal
/// itself, on the small stack.
#[test]
fn small_stack_refusal_child() {
    if std::env::var_os("KAYAK_SMALL_STACK_CHILD").is_none() {
        return;
    }
    let lib = cdylib();
    let (_dir, uri) = resources();
    let out = std::thread::Builder::new()
        .stack_size(128 * 1024)
        .spawn(move || {
            let l = Lib::open(&lib);
            let api = l.api();
            let log = Log::default();
            let cb = callbacks(&log);
            let name = CString::new("small").unwrap();
            let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
            let uri = CString::new(uri).unwrap();
            let c = unsafe {
                (api.instantiate)(
                    name.as_ptr(),
                    fmi2CoSimulation,
                    wrong.as_ptr(),
                    uri.as_ptr(),
                    &*cb,
                    fmi2False,
                    fmi2True,
                )
            };
            assert!(c.is_null(), "a wrong GUID is refused");
            type Instantiate3 = unsafe extern "C" fn(
                *const std::ffi::c_char,
                *const std::ffi::c_char,
                *const std::ffi::c_char,
                bool,
                bool,
                bool,
                bool,
                *const u32,
                usize,
                *mut c_void,
                Option<
                    unsafe extern "C" fn(
                        *mut c_void,
                        i32,
                        *const std::ffi::c_char,
                        *const std::ffi::c_char,
                    ),
                >,
                *mut c_void,
            ) -> *mut c_void;
            let inst3: Instantiate3 = l.sym("fmi3InstantiateCoSimulation");
            let c3 = unsafe {
                inst3(
                    name.as_ptr(),
                    wrong.as_ptr(),
                    ptr::null(),
                    false,
                    false,
                    false,
                    false,
                    ptr::null(),
                    0,
                    ptr::null_mut(),
                    None,
                    ptr::null_mut(),
                )
            };
            assert!(c3.is_null(), "a wrong instantiation token is refused");
            log.take()
                .into_iter()
                .map(|l| l.message)
                .collect::<Vec<_>>()
        })
        .unwrap()
        .join()
        .expect("the refusals on a 128 KiB stack");
    println!("SMALL-STACK-LOG {}", out.join(" | "));
}

#[test]
fn refusals_of_a_fresh_library_run_on_a_128_kib_stack() {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "fmi2_host::small_stack_refusal_child",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("KAYAK_SMALL_STACK_CHILD", "1")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    // a stack overflow ends the child with SIGSEGV (no exit status)
    assert!(out.status.success(), "{:?}\n{stdout}\n{stderr}", out.status);
    let log = stdout
        .lines()
        .find_map(|l| l.split_once("SMALL-STACK-LOG ").map(|(_, rest)| rest))
        .unwrap_or_else(|| panic!("no log: {stdout}\n{stderr}"));
    assert!(
        log.contains("fmi2Instantiate: GUID {00000000-0000-0000-0000-000000000000} does not match"),
        "{log}"
    );
    for k in [
        variables::guid_of(kayak_ergometer::coupling::ModelKind::Monolith),
        variables::guid_of(kayak_ergometer::coupling::ModelKind::Paddler),
    ] {
        assert!(log.contains(k), "the refusal names the known GUIDs: {log}");
    }
}

// ------------------------------------------------------------------- foreign pointers

/// `n` bytes at the very end of a readable page followed by an inaccessible page: reading
/// past them faults.
struct PageEnd {
    base: *mut u8,
    page: usize,
}

impl PageEnd {
    fn new() -> Self {
        let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as usize;
        let base = unsafe {
            libc::mmap(
                ptr::null_mut(),
                2 * page,
                libc::PROT_READ | libc::PROT_WRITE,
                libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
                -1,
                0,
            )
        };
        assert_ne!(base, libc::MAP_FAILED);
        let base = base as *mut u8;
        assert_eq!(
            unsafe { libc::mprotect(base.add(page) as *mut c_void, page, libc::PROT_NONE) },
            0
        );
        Self { base, page }
    }
    fn block(&self, n: usize, fill: u8) -> *mut c_void {
        unsafe {
            let p = self.base.add(self.page - n);
            ptr::write_bytes(p, fill, n);
            p as *mut c_void
        }
    }
}

impl Drop for PageEnd {
    fn drop(&mut self) {
        unsafe { libc::munmap(self.base as *mut c_void, 2 * self.page) };
    }
}

#[test]
fn a_small_foreign_block_is_refused_without_reading_past_it() {
    let pages = PageEnd::new();
    for n in [8usize, 16, 64] {
        for fill in [0u8, 0xff, 0x4b] {
            let c = pages.block(n, fill);
            unsafe {
                assert_eq!(fmi2EnterInitializationMode(c), fmi2Error);
                assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), fmi2Error);
                assert_eq!(fmi2Reset(c), fmi2Error);
                fmi2FreeInstance(c); // refused silently
            }
        }
    }
    // a small block passed as an FMU state
    let fmu = fmi2_common::Fmu::new();
    fmu.init();
    let s = pages.block(8, 0);
    unsafe {
        assert_eq!(fmi2SetFMUstate(fmu.c, s), fmi2Error);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, s, &mut size), fmi2Error);
    }
    assert!(fmu.log.contains("not an FMU state"), "{}", fmu.log.text());
}

#[test]
fn an_fmu_state_passed_as_instance_and_an_instance_as_state_are_refused() {
    let fmu = fmi2_common::Fmu::new();
    fmu.init();
    let mut state: fmi2FMUstate = ptr::null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(fmu.c, &mut state), fmi2OK);
        assert_eq!(
            fmi2DoStep(state as fmi2Component, 0.0, 1e-3, fmi2True),
            fmi2Error
        );
        assert_eq!(fmi2Terminate(state as fmi2Component), fmi2Error);
        assert_eq!(fmi2SetFMUstate(fmu.c, fmu.c as fmi2FMUstate), fmi2Error);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut state), fmi2OK);
        assert_eq!(fmu.step(0.0, 1e-3), fmi2OK, "{}", fmu.log.text());
    }
}

#[test]
fn the_tags_come_first_and_the_instance_is_small() {
    use kayak_ergometer::fmu_core::FmuState;
    use kayak_ergometer::fmu_core::Instance;
    assert_eq!(std::mem::offset_of!(Instance, magic), 0);
    assert_eq!(std::mem::offset_of!(FmuState, magic), 0);
    let size = std::mem::size_of::<Instance>();
    println!("Instance: {size} bytes");
    // the simulations are boxed (a Simulation is about 67 kB)
    assert!(size < 8 * 1024, "{size}");
}
