//! Shared helpers of the integration tests.
#![allow(dead_code)]

use kayak_ergometer::multibody::model::NQ;
use kayak_ergometer::multibody::VecQ;
use kayak_ergometer::params::Params;

/// A small deterministic generator (xorshift64*), so the tests need no extra crate.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed.max(1))
    }
    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next_f64()
    }
    /// A random pose inside the joint ranges (q26 random on the rail).
    pub fn pose(&mut self, p: &Params) -> VecQ {
        let mut q = VecQ::zeros();
        q[0] = self.uniform(0.0, 1.2);
        for k in 1..NQ {
            let r = p.ik.ranges[k - 1];
            q[k] = self.uniform(r.min, r.max);
        }
        q
    }
    pub fn vector(&mut self, scale: f64) -> VecQ {
        VecQ::from_fn(|_, _| self.uniform(-scale, scale))
    }
}

/// A fresh directory under the system temporary directory (`$TMPDIR`), removed with its
/// contents when the guard is dropped, also when the test fails (the drop runs while the
/// panic unwinds).
pub struct TempDir(std::path::PathBuf);

impl TempDir {
    pub fn new(tag: &str) -> Self {
        use std::sync::atomic::{AtomicU64, Ordering};
        static SERIAL: AtomicU64 = AtomicU64::new(0);
        let tag: String = tag
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == ' ' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        loop {
            let n = SERIAL.fetch_add(1, Ordering::Relaxed);
            let dir =
                std::env::temp_dir().join(format!("kayak_test_{tag}_{}_{n}", std::process::id()));
            match std::fs::create_dir(&dir) {
                Ok(()) => return Self(dir),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => panic!("cannot create {}: {e}", dir.display()),
            }
        }
    }
    pub fn path(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn a_temp_dir_is_removed_also_when_the_test_panics() {
    let kept = std::panic::catch_unwind(|| {
        let d = TempDir::new("guard");
        std::fs::write(d.path().join("f"), "x").unwrap();
        let p = d.path().to_path_buf();
        assert!(p.join("f").is_file());
        std::panic::panic_any(p);
    })
    .unwrap_err();
    let p = kept.downcast::<std::path::PathBuf>().unwrap();
    assert!(!p.exists(), "{} left behind", p.display());
}

/// The default pose's contact geometry in W [m]: the seat point and the two ankle joint
/// centres (trolley at 0.35 m), for the contact-solver tests.
pub fn contact_points() -> (nalgebra::Vector3<f64>, [nalgebra::Vector3<f64>; 2]) {
    use nalgebra::Vector3;
    (
        Vector3::new(0.35, 0.0, -0.08),
        [
            Vector3::new(1.07, -0.12, -0.12),
            Vector3::new(1.07, 0.12, -0.12),
        ],
    )
}
