//! Shared helpers of the in-process FMI tests: a capturing logger and a thin safe wrapper
//! that calls the exported functions through their C signatures.
#![allow(dead_code, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;

use kayak_ergometer::fmi2::*;
use kayak_ergometer::variables;

use crate::common::TempDir;

/// One captured log line: status, category, message.
#[derive(Debug, Clone)]
pub struct Line {
    pub status: c_int,
    pub category: String,
    pub message: String,
}

/// The log of one instance.
#[derive(Default, Debug)]
pub struct Log {
    pub lines: Mutex<Vec<Line>>,
}

impl Log {
    pub fn take(&self) -> Vec<Line> {
        std::mem::take(&mut *self.lines.lock().unwrap())
    }
    pub fn contains(&self, needle: &str) -> bool {
        self.lines
            .lock()
            .unwrap()
            .iter()
            .any(|l| l.message.contains(needle))
    }
    pub fn text(&self) -> String {
        self.lines
            .lock()
            .unwrap()
            .iter()
            .map(|l| format!("[{} {}] {}", l.status, l.category, l.message))
            .collect::<Vec<_>>()
            .join("\n")
    }
}

/// A logger with the non-variadic prefix of fmi2CallbackLogger. The FMU always calls the
/// logger with the format "%s" and exactly one `char*` argument, which on the C ABI of the
/// supported platforms arrives exactly like a sixth fixed argument.
unsafe extern "C" fn capture(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let log = &*(env as *const Log);
    assert_eq!(CStr::from_ptr(format).to_str().unwrap(), "%s");
    log.lines.lock().unwrap().push(Line {
        status,
        category: CStr::from_ptr(category).to_string_lossy().into_owned(),
        message: CStr::from_ptr(message).to_string_lossy().into_owned(),
    });
}

/// The capturing logger as the variadic callback type.
pub fn logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    let f: Fixed = capture;
    // SAFETY: see `capture`: the variadic call passes one pointer after the fixed arguments.
    Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(f)
    })
}

/// A resources directory with the default parameter set, removed when the guard drops.
pub fn resources() -> (TempDir, String) {
    custom_resources("resources", &kayak_ergometer::Params::default())
}

/// A resources directory with a custom parameter set (its `file://` URI), removed when the
/// guard drops.
pub fn custom_resources(tag: &str, p: &kayak_ergometer::Params) -> (TempDir, String) {
    let dir = TempDir::new(tag);
    std::fs::write(
        dir.path().join("parameters.json"),
        serde_json::to_string(p).unwrap(),
    )
    .unwrap();
    let uri = format!(
        "file://{}",
        dir.path().display().to_string().replace(' ', "%20")
    );
    (dir, uri)
}

/// An instance with its log; freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    pub callbacks: Box<fmi2CallbackFunctions>,
}

pub fn callbacks(log: &Log) -> Box<fmi2CallbackFunctions> {
    Box::new(fmi2CallbackFunctions {
        logger: logger(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    })
}

impl Fmu {
    /// Instantiates with the right GUID and the default resources.
    pub fn new() -> Self {
        // the FMU reads its resources in fmi2Instantiate: the directory may go afterwards
        let (_dir, uri) = resources();
        Self::with(Some(&uri), variables::guid(), fmi2CoSimulation, true).expect("instantiate")
    }

    /// Instantiates with the given resource URI, GUID and type; `None` if NULL came back
    /// (the log is returned in the error).
    pub fn with(
        resources: Option<&str>,
        guid: &str,
        kind: fmi2Type,
        logging_on: bool,
    ) -> Result<Self, Box<Log>> {
        let log = Box::<Log>::default();
        let cb = callbacks(&log);
        let name = CString::new("test").unwrap();
        let guid = CString::new(guid).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                res.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &*cb,
                fmi2False,
                if logging_on { fmi2True } else { fmi2False },
            )
        };
        if c.is_null() {
            Err(log)
        } else {
            Ok(Self {
                c,
                log,
                callbacks: cb,
            })
        }
    }

    /// SetupExperiment(start 0, no stop), Enter and Exit initialisation.
    pub fn init(&self) {
        assert_eq!(self.setup(None, 0.0, None), fmi2OK, "{}", self.log.text());
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, fmi2OK);
        assert_eq!(
            unsafe { fmi2ExitInitializationMode(self.c) },
            fmi2OK,
            "{}",
            self.log.text()
        );
    }

    pub fn setup(&self, tol: Option<f64>, t0: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                tol.is_some() as i32,
                tol.unwrap_or(0.0),
                t0,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut v = vec![0.0; vrs.len()];
        match unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) } {
            fmi2OK => Ok(v),
            s => Err(s),
        }
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_integer(&self, vrs: &[u32]) -> Result<Vec<i32>, fmi2Status> {
        let mut v = vec![0; vrs.len()];
        match unsafe { fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) } {
            fmi2OK => Ok(v),
            s => Err(s),
        }
    }

    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_boolean(&self, vrs: &[u32]) -> Result<Vec<i32>, fmi2Status> {
        let mut v = vec![0; vrs.len()];
        match unsafe { fmi2GetBoolean(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) } {
            fmi2OK => Ok(v),
            s => Err(s),
        }
    }

    pub fn set_boolean(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        unsafe { fmi2SetBoolean(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// Every output as f64, in table order (Integer and Boolean converted).
    pub fn all_outputs(&self) -> Vec<f64> {
        variables::outputs()
            .map(|v| match v.var_type {
                variables::VarType::Real => self.get_real(&[v.vr]).unwrap()[0],
                variables::VarType::Integer => self.get_integer(&[v.vr]).unwrap()[0] as f64,
                variables::VarType::Boolean => self.get_boolean(&[v.vr]).unwrap()[0] as f64,
                variables::VarType::String => f64::NAN,
            })
            .collect()
    }

    /// fmi2SetString of one variable.
    pub fn set_string(&self, vr: u32, value: &str) -> fmi2Status {
        let c = CString::new(value).unwrap();
        let p = c.as_ptr();
        unsafe { fmi2SetString(self.c, &vr, 1, &p) }
    }

    /// fmi2GetString of one variable (copied).
    pub fn get_string(&self, vr: u32) -> Result<String, fmi2Status> {
        let mut p: fmi2String = ptr::null();
        match unsafe { fmi2GetString(self.c, &vr, 1, &mut p) } {
            fmi2OK => Ok(unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()),
            s => Err(s),
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) },
            fmi2OK
        );
        t
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Value reference of a variable by name.
pub fn vr(name: &str) -> u32 {
    variables::by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// An instance of model `kind` of the library, with its default resources; freed on drop.
pub fn fmu_of(kind: variables::ModelKind) -> Fmu {
    let (_dir, uri) = custom_resources("resources", &variables::default_params(kind));
    Fmu::with(Some(&uri), variables::guid_of(kind), fmi2CoSimulation, true).expect("instantiate")
}

/// Value reference of a variable of model `kind` by name.
pub fn vr_of(kind: variables::ModelKind, name: &str) -> u32 {
    variables::by_name_of(kind, name)
        .unwrap_or_else(|| panic!("no variable {name} in {kind:?}"))
        .vr
}
