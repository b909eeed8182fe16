//! Step 3 of the paper: the forward dynamics of the ergometer, the trolley surge q26 and the
//! air-brake shaft q29 driven by the prescribed paddler motion (the paper's section 5;
//! `docs/MODEL.md`, sections 7 "Ergometer" and 8 "Integrator").
//!
//! - [`ergometer`]: bungee λ1(q26) (eq. 4), ropes and pulleys (eqs. 10–12), return cords
//!   τE(N) (eq. 8), air brake τ29(ω) (eq. 9), the four freewheel modes with their switching
//!   indicators, tensions τ_i = O_i + P_i q̈26 (eqs. 13–14) and the trolley and shaft
//!   equations (eqs. 15–17).
//! - [`integrator`]: the hybrid integrator: embedded Runge–Kutta steps of y′ = f(t, y, mode)
//!   with every mode switch located inside the step by root finding on its indicator, the
//!   switch applied, and the integration restarted.

pub mod ergometer;
pub mod integrator;
