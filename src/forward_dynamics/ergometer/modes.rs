//! Freewheel modes of the air brake and their switching indicators (`docs/MODEL.md`,
//! section 7 "Ergometer").
//!
//! Four modes: free (no pulley drives the shaft), right drives, left drives, shaft stopped.
//! Every transition is the zero crossing of an indicator g, written here so that the switch
//! happens when g *rises through 0* (from g < 0 to g ≥ 0):
//!
//! | mode | indicator g | switch to |
//! |---|---|---|
//! | free | φ̇_R − ω (right pulley catches the shaft) | right drives |
//! | free | φ̇_L − ω | left drives |
//! | free | −ω (the shaft speed falls through 0) | stopped |
//! | i drives | −(I29 φ̈_i − τ29(φ̇_i)) (clutch torque falls through 0) | free |
//! | i drives | −φ̇_i (the driving pulley stops; see below) | stopped |
//! | i drives | φ̇_j − φ̇_i (the other pulley overtakes) | j drives |
//! | stopped | φ̇_R (right pulley starts paying out) | right drives |
//! | stopped | φ̇_L | left drives |
//!
//! The i drives → stopped transition is not in the paper's list: with p0 < 0 a pulley that
//! decelerates a little more slowly than the coasting shaft keeps a positive clutch torque
//! down to φ̇_i = 0, and the shaft then stops with it.
//!
//! Indicators are listed in this order; when two cross at the same instant the first one
//! wins (so a pulley at rest never "overtakes" a driving pulley that stops: the shaft stops).
//!
//! An indicator only fires once it has been strictly negative ("armed"): right after a
//! switch the reverse indicator of the new mode sits at zero (exactly, or within roundoff),
//! and must first move strictly below zero before a crossing can be recognised.
//!
//! **Compliant ropes** (`rope.model` = 1) add one indicator per rope after the brake's, with
//! the stretch s_i and the tension of a taut rope τ*_i = k s_i + c ṡ_i:
//!
//! | rope | indicator g | switch to |
//! |---|---|---|
//! | taut | −τ*_i (the tension falls through 0) | slack |
//! | slack | min(k s_i, τ*_i) (stretched and pulling) | taut |
//!
//! A slack rope carries no force; a taut one carries τ*_i. Both are continuous across a rope
//! switch except τ at s = 0 with ṡ > 0, where the rope takes up the damper force c ṡ at once.

use serde::{Deserialize, Serialize};

/// Air-brake freewheel mode. The discriminants are the public `brake.mode` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[repr(u8)]
pub enum BrakeMode {
    /// No pulley drives; the shaft coasts, I29 ω̇ = τ29(ω).
    #[default]
    Free = 0,
    /// The right pulley drives the shaft: ω = φ̇_R.
    RightDrives = 1,
    /// The left pulley drives the shaft: ω = φ̇_L.
    LeftDrives = 2,
    /// The shaft is stopped: ω = 0, no brake torque.
    Stopped = 3,
}

impl BrakeMode {
    /// Public integer code (0 free, 1 right drives, 2 left drives, 3 stopped).
    pub fn code(self) -> i32 {
        self as i32
    }

    /// Mode from its public integer code.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Free),
            1 => Some(Self::RightDrives),
            2 => Some(Self::LeftDrives),
            3 => Some(Self::Stopped),
            _ => None,
        }
    }

    /// Index of the pulley that drives the shaft (`RIGHT` = 0, `LEFT` = 1), if any.
    pub fn driving_pulley(self) -> Option<usize> {
        match self {
            Self::RightDrives => Some(crate::inverse_kinematics::motion::RIGHT),
            Self::LeftDrives => Some(crate::inverse_kinematics::motion::LEFT),
            _ => None,
        }
    }

    /// The mode in which pulley `i` (0 right, 1 left) drives.
    pub fn driven_by(i: usize) -> Self {
        if i == crate::inverse_kinematics::motion::RIGHT {
            Self::RightDrives
        } else {
            Self::LeftDrives
        }
    }
}

/// Maximum number of indicators of one mode (three of the brake, one per compliant rope).
pub const MAX_INDICATORS: usize = 5;

/// What a crossing switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Switch {
    /// The freewheel mode changes to this one.
    Brake(BrakeMode),
    /// Compliant rope i (0 right, 1 left) becomes taut.
    Taut(usize),
    /// Compliant rope i becomes slack.
    Slack(usize),
    /// No switch (the filler of unused slots).
    #[default]
    None,
}

/// The switching indicators of one mode at one instant (see the module table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Indicators {
    /// Indicator values (rad/s for speed indicators, N·m for the clutch torque); only the
    /// first `len` entries are meaningful.
    pub value: [f64; MAX_INDICATORS],
    /// A magnitude of the terms each indicator is computed from (same unit), used to tell a
    /// roundoff-sized value from a genuine one.
    pub scale: [f64; MAX_INDICATORS],
    /// What happens when indicator k rises through zero.
    pub target: [Switch; MAX_INDICATORS],
    /// Number of brake indicators (3, or 2 when stopped); the rope indicators follow them.
    pub n_brake: usize,
    /// Number of indicators of the mode (brake and rope).
    pub len: usize,
}

impl Indicators {
    /// Indicators of `mode` from the pulley speeds φ̇ [rad/s], the shaft speed ω [rad/s] and
    /// the clutch torque I29 φ̈_i − τ29(φ̇_i) of the driving pulley [N·m], with `clutch_scale`
    /// a magnitude of its terms.
    pub fn new(
        mode: BrakeMode,
        pulley_speed: [f64; 2],
        shaft_speed: f64,
        clutch_torque: f64,
        clutch_scale: f64,
    ) -> Self {
        let [r, l] = pulley_speed;
        let speed_scale = 1.0 + r.abs() + l.abs() + shaft_speed.abs();
        let s = speed_scale;
        let b = |m: BrakeMode| Switch::Brake(m);
        let (value, scale, target, len): ([f64; 3], [f64; 3], [Switch; 3], usize) = match mode {
            BrakeMode::Free => (
                [r - shaft_speed, l - shaft_speed, -shaft_speed],
                [s, s, s],
                [
                    b(BrakeMode::RightDrives),
                    b(BrakeMode::LeftDrives),
                    b(BrakeMode::Stopped),
                ],
                3,
            ),
            BrakeMode::RightDrives => (
                [-clutch_torque, -r, l - r],
                [clutch_scale, s, s],
                [
                    b(BrakeMode::Free),
                    b(BrakeMode::Stopped),
                    b(BrakeMode::LeftDrives),
                ],
                3,
            ),
            BrakeMode::LeftDrives => (
                [-clutch_torque, -l, r - l],
                [clutch_scale, s, s],
                [
                    b(BrakeMode::Free),
                    b(BrakeMode::Stopped),
                    b(BrakeMode::RightDrives),
                ],
                3,
            ),
            BrakeMode::Stopped => (
                [r, l, f64::NEG_INFINITY],
                [s, s, 1.0],
                [
                    b(BrakeMode::RightDrives),
                    b(BrakeMode::LeftDrives),
                    b(BrakeMode::Stopped),
                ],
                2,
            ),
        };
        let mut g = Self {
            value: [f64::NEG_INFINITY; MAX_INDICATORS],
            scale: [1.0; MAX_INDICATORS],
            target: [Switch::None; MAX_INDICATORS],
            n_brake: len,
            len,
        };
        g.value[..3].copy_from_slice(&value);
        g.scale[..3].copy_from_slice(&scale);
        g.target[..3].copy_from_slice(&target);
        g
    }

    /// Appends the indicator of compliant rope `i` (module header): `taut` its state,
    /// `stretch` s_i [m], `candidate` τ*_i = k s_i + c ṡ_i [N], `k` the stiffness [N/m] (k s_i
    /// is the spring part of the slack indicator).
    pub fn push_rope(&mut self, i: usize, taut: bool, stretch: f64, candidate: f64, k: f64) {
        let n = self.len;
        if taut {
            self.value[n] = -candidate;
            self.target[n] = Switch::Slack(i);
        } else {
            self.value[n] = (k * stretch).min(candidate);
            self.target[n] = Switch::Taut(i);
        }
        self.scale[n] = 1.0 + candidate.abs() + (k * stretch).abs();
        self.len = n + 1;
    }

    /// Whether any indicator value is not finite (NaN).
    pub fn has_nan(&self) -> bool {
        self.value[..self.len].iter().any(|v| v.is_nan())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip() {
        for m in [
            BrakeMode::Free,
            BrakeMode::RightDrives,
            BrakeMode::LeftDrives,
            BrakeMode::Stopped,
        ] {
            assert_eq!(BrakeMode::from_code(m.code()), Some(m));
        }
        assert_eq!(BrakeMode::from_code(4), None);
        assert_eq!(BrakeMode::driven_by(0).driving_pulley(), Some(0));
        assert_eq!(BrakeMode::driven_by(1).driving_pulley(), Some(1));
    }

    #[test]
    fn indicators_rise_through_zero_at_the_switches() {
        // Free, right pulley faster than the shaft: its catch indicator is positive.
        let g = Indicators::new(BrakeMode::Free, [30.0, -5.0], 20.0, 0.0, 1.0);
        assert!(g.value[0] > 0.0 && g.value[1] < 0.0 && g.value[2] < 0.0);
        // Right drives with a positive clutch torque: no release.
        let g = Indicators::new(BrakeMode::RightDrives, [30.0, 10.0], 30.0, 0.2, 1.0);
        assert!(g.value[0] < 0.0 && g.value[1] < 0.0 && g.value[2] < 0.0);
        assert_eq!(g.target[1], Switch::Brake(BrakeMode::Stopped));
        assert_eq!(g.target[2], Switch::Brake(BrakeMode::LeftDrives));
        let g = Indicators::new(BrakeMode::Stopped, [-1.0, 2.0], 0.0, 0.0, 1.0);
        assert_eq!(g.len, 2);
        assert!(g.value[0] < 0.0 && g.value[1] > 0.0);
    }
}
