//! The error function, for the closed-form potential energy of the return cords.
//!
//! Rust's standard library has no `erf`. Two evaluations are used, each free of cancellation:
//! - |x| < 3: the everywhere-convergent series of positive terms (Abramowitz & Stegun 7.1.6)
//!   erf(x) = (2/√π) e^{−x²} Σ_{n≥0} 2ⁿ x^{2n+1} / (1·3·5···(2n+1)),
//!   accurate to a few ulp in relative terms;
//! - |x| ≥ 3: erfc(x) from its continued fraction (A&S 7.1.14), evaluated backwards with a
//!   fixed number of terms, erfc(x) = e^{−x²}/√π · 1/(x + (1/2)/(x + 1/(x + (3/2)/(x + …)))),
//!   and erf = 1 − erfc (erfc(3) ≈ 2.2e-5, so erf keeps full relative precision).

use std::f64::consts::PI;

/// Number of continued-fraction terms used for x ≥ 3 (converged to < 1e-17 relative there).
const CF_TERMS: usize = 60;

/// The error function erf(x) = (2/√π) ∫₀ˣ e^{−t²} dt, accurate to about 1e-15 relative.
pub fn erf(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    let a = x.abs();
    let r = if a < 3.0 {
        erf_series(a)
    } else {
        1.0 - erfc_cf(a)
    };
    if x < 0.0 {
        -r
    } else {
        r
    }
}

/// The complementary error function erfc(x) = 1 − erf(x), accurate in relative terms for
/// x ≥ 3 and in absolute terms (≈1e-16) elsewhere.
pub fn erfc(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    if x >= 3.0 {
        erfc_cf(x)
    } else {
        1.0 - erf(x)
    }
}

/// Series of positive terms for 0 ≤ x < 3.
fn erf_series(x: f64) -> f64 {
    let x2 = x * x;
    let mut term = 1.0;
    let mut sum = 1.0;
    let mut n = 0.0;
    // At x = 3 the terms peak near n ≈ 9 and fall below 1e-17 of the sum by n ≈ 70.
    for _ in 0..200 {
        n += 1.0;
        term *= 2.0 * x2 / (2.0 * n + 1.0);
        sum += term;
        if term <= sum * 1e-17 {
            break;
        }
    }
    2.0 / PI.sqrt() * x * (-x2).exp() * sum
}

/// Continued fraction for erfc, x ≥ 3, evaluated from the tail.
fn erfc_cf(x: f64) -> f64 {
    let mut f = x;
    for j in (1..=CF_TERMS).rev() {
        f = x + 0.5 * j as f64 / f;
    }
    (-x * x).exp() / (PI.sqrt() * f)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference values from CPython's `math.erf`/`math.erfc` (correctly rounded to ~1 ulp).
    const REF: [(f64, f64); 9] = [
        (1e-8, 1.1283791670955126e-08),
        (0.1, 0.1124629160182849),
        (0.5, 0.5204998778130465),
        (1.0, 0.8427007929497149),
        (1.5, 0.9661051464753108),
        (2.0, 0.9953222650189527),
        (2.9, 0.9999589021219005),
        (3.0, 0.9999779095030014),
        (4.5, 0.9999999998033839),
    ];

    #[test]
    fn erf_matches_reference_values() {
        for (x, want) in REF {
            let got = erf(x);
            assert!(
                ((got - want) / want).abs() < 2e-15,
                "erf({x}) = {got:e}, want {want:e}"
            );
            assert_eq!(erf(-x), -got, "erf must be odd");
        }
        assert_eq!(erf(0.0), 0.0);
        assert_eq!(erf(40.0), 1.0);
        assert!(erf(f64::NAN).is_nan());
    }

    #[test]
    fn erfc_tail_is_relatively_accurate() {
        for (x, want) in [
            (3.0, 2.2090496998585438e-05),
            (4.0, 1.541725790028002e-08),
            (6.0, 2.1519736712498916e-17),
        ] {
            let got = erfc(x);
            assert!(((got - want) / want).abs() < 1e-14, "erfc({x}) = {got:e}");
        }
    }

    #[test]
    fn erf_derivative_is_the_gaussian() {
        // d/dx erf = 2/√π e^{−x²}, checked by a central difference across both branches.
        for x in [0.3, 1.7, 2.99, 3.01, 3.5] {
            let h = 1e-5;
            let fd = (erf(x + h) - erf(x - h)) / (2.0 * h);
            let exact = 2.0 / PI.sqrt() * (-x * x).exp();
            assert!((fd - exact).abs() < 1e-10, "x = {x}: {fd} vs {exact}");
        }
    }
}
