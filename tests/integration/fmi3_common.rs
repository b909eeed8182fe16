//! Shared helpers of the in-process FMI 3.0 tests: a capturing fmi3LogMessageCallback and a
//! thin safe wrapper that calls the exported fmi3* functions through their C signatures.
#![allow(dead_code, non_upper_case_globals)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;

use kayak_ergometer::description3;
use kayak_ergometer::fmi3::*;
use kayak_ergometer::variables::{self, VarType};

use crate::common::TempDir;
use crate::fmi2_common::{Line, Log};

/// The capturing fmi3LogMessageCallback: `env` is the instance's [`Log`].
unsafe extern "C" fn capture(
    env: *mut c_void,
    status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    let log = &*(env as *const Log);
    log.lines.lock().unwrap().push(Line {
        status,
        category: CStr::from_ptr(category).to_string_lossy().into_owned(),
        message: CStr::from_ptr(message).to_string_lossy().into_owned(),
    });
}

/// The capturing logger.
pub fn logger() -> fmi3LogMessageCallback {
    Some(capture)
}

/// A resources directory (a plain path, as FMI 3.0 passes it) with the default parameter
/// set, removed when the guard drops.
pub fn resources() -> (TempDir, String) {
    let dir = TempDir::new("resources3");
    std::fs::write(
        dir.path().join("parameters.json"),
        serde_json::to_string(&kayak_ergometer::Params::default()).unwrap(),
    )
    .unwrap();
    let path = format!("{}/", dir.path().display());
    (dir, path)
}

/// An FMI 3.0 instance with its log; freed on drop.
pub struct Fmu3 {
    pub c: fmi3Instance,
    pub log: Box<Log>,
}

/// What fmi3DoStep returned in its out-arguments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOut {
    pub status: fmi3Status,
    pub event_handling_needed: bool,
    pub terminate: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

impl Fmu3 {
    /// Instantiates with the right token and the default resources.
    pub fn new() -> Self {
        let (_dir, path) = resources();
        Self::with(
            Some(&path),
            description3::instantiation_token(),
            false,
            true,
        )
        .expect("instantiate")
    }

    /// Instantiates with the given resource path, token and eventModeUsed; the log comes back
    /// in the error when NULL came back.
    pub fn with(
        resources: Option<&str>,
        token: &str,
        event_mode_used: bool,
        logging_on: bool,
    ) -> Result<Self, Box<Log>> {
        let log = Box::<Log>::default();
        let name = CString::new("test3").unwrap();
        let token = CString::new(token).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                fmi3False,
                logging_on as u8,
                event_mode_used as u8,
                fmi3False,
                ptr::null(),
                0,
                &*log as *const Log as *mut c_void,
                logger(),
                None,
            )
        };
        if c.is_null() {
            Err(log)
        } else {
            Ok(Self { c, log })
        }
    }

    /// EnterInitializationMode(start 0, no stop) and ExitInitializationMode.
    pub fn init(&self) {
        assert_eq!(
            self.enter_init(None, 0.0, None),
            fmi3OK,
            "{}",
            self.log.text()
        );
        assert_eq!(
            unsafe { fmi3ExitInitializationMode(self.c) },
            fmi3OK,
            "{}",
            self.log.text()
        );
    }

    pub fn enter_init(&self, tol: Option<f64>, t0: f64, stop: Option<f64>) -> fmi3Status {
        unsafe {
            fmi3EnterInitializationMode(
                self.c,
                tol.is_some() as u8,
                tol.unwrap_or(0.0),
                t0,
                stop.is_some() as u8,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn step_out(&self, t: f64, h: f64) -> StepOut {
        let (mut e, mut term, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        let status = unsafe {
            fmi3DoStep(
                self.c, t, h, fmi3True, &mut e, &mut term, &mut early, &mut last,
            )
        };
        StepOut {
            status,
            event_handling_needed: e != 0,
            terminate: term != 0,
            early_return: early != 0,
            last_successful_time: last,
        }
    }

    pub fn step(&self, t: f64, h: f64) -> fmi3Status {
        self.step_out(t, h).status
    }

    pub fn get_f64(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi3Status> {
        let mut v = vec![0.0; vrs.len()];
        match unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) } {
            fmi3OK => Ok(v),
            s => Err(s),
        }
    }

    pub fn set_f64(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        unsafe {
            fmi3SetFloat64(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    pub fn get_i32(&self, vrs: &[u32]) -> Result<Vec<i32>, fmi3Status> {
        let mut v = vec![0; vrs.len()];
        match unsafe { fmi3GetInt32(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) } {
            fmi3OK => Ok(v),
            s => Err(s),
        }
    }

    pub fn set_i32(&self, vrs: &[u32], values: &[i32]) -> fmi3Status {
        unsafe {
            fmi3SetInt32(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    pub fn get_bool(&self, vrs: &[u32]) -> Result<Vec<bool>, fmi3Status> {
        let mut v = vec![9u8; vrs.len()];
        match unsafe { fmi3GetBoolean(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) } {
            fmi3OK => {
                assert!(v.iter().all(|b| *b <= 1), "C bool values: {v:?}");
                Ok(v.iter().map(|b| *b != 0).collect())
            }
            s => Err(s),
        }
    }

    pub fn set_bool(&self, vrs: &[u32], values: &[bool]) -> fmi3Status {
        let v: Vec<u8> = values.iter().map(|b| *b as u8).collect();
        unsafe { fmi3SetBoolean(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    }

    /// fmi3GetString of one variable (copied).
    pub fn get_string(&self, vr: u32) -> Result<String, fmi3Status> {
        let mut p: fmi3String = ptr::null();
        match unsafe { fmi3GetString(self.c, &vr, 1, &mut p, 1) } {
            fmi3OK => Ok(unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()),
            s => Err(s),
        }
    }

    /// fmi3SetString of one variable.
    pub fn set_string(&self, vr: u32, value: &str) -> fmi3Status {
        let c = CString::new(value).unwrap();
        let p = c.as_ptr();
        unsafe { fmi3SetString(self.c, &vr, 1, &p, 1) }
    }

    /// Every output as f64, in table order (Int32 and Boolean converted), each type read in
    /// one call.
    pub fn all_outputs(&self) -> Vec<f64> {
        let of = |t: VarType| -> Vec<u32> {
            variables::outputs()
                .filter(|v| v.var_type == t)
                .map(|v| v.vr)
                .collect()
        };
        let reals = self.get_f64(&of(VarType::Real)).unwrap();
        let ints = self.get_i32(&of(VarType::Integer)).unwrap();
        let bools = self.get_bool(&of(VarType::Boolean)).unwrap();
        let (mut r, mut i, mut b) = (reals.iter(), ints.iter(), bools.iter());
        variables::outputs()
            .map(|v| match v.var_type {
                VarType::Real => *r.next().unwrap(),
                VarType::Integer => *i.next().unwrap() as f64,
                VarType::Boolean => *b.next().unwrap() as u8 as f64,
                VarType::String => f64::NAN,
            })
            .collect()
    }

    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = ptr::null_mut();
        assert_eq!(unsafe { fmi3GetFMUState(self.c, &mut s) }, fmi3OK);
        assert!(!s.is_null());
        s
    }

    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { fmi3SerializedFMUStateSize(self.c, s, &mut n) },
            fmi3OK
        );
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe { fmi3SerializeFMUState(self.c, s, buf.as_mut_ptr(), n) },
            fmi3OK
        );
        buf
    }

    pub fn free_state(&self, mut s: fmi3FMUState) {
        assert_eq!(unsafe { fmi3FreeFMUState(self.c, &mut s) }, fmi3OK);
        assert!(s.is_null());
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}
