//! Shared helpers of the integration tests.
#![allow(dead_code)]

use kayak_ergometer::algorithms::VecQ;
use kayak_ergometer::model::NQ;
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
