//! Segment inertia parameters from de Leva (1996), Table 4 (`docs/MODEL.md`, section 3
//! "Anthropometry").
//!
//! For a segment of length L (scaled from de Leva's mean length by stature / reference
//! stature unless overridden), mass fraction μ, CoM fraction κ from the first-named endpoint and
//! radii of gyration r_sag, r_trans, r_long (fractions of L):
//!   m = μ · body mass (fractions renormalised so that the 15 segments sum to 100 %),
//!   I_axis = m (r_axis L)²,
//! with the sagittal axis the anteroposterior axis (x of the segment frame), the transverse axis
//! the mediolateral axis (y) and the longitudinal axis along the segment (z). The table is the
//! copy in `de_leva_1996_table4.csv`, parsed once when a model is built.

use crate::params::AthleteParams;

/// The de Leva table as shipped with the crate.
const TABLE: &str = include_str!("de_leva_1996_table4.csv");

/// One row of de Leva's Table 4 for one sex.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeLevaRow {
    /// Mean segment length of the reference subjects [m].
    pub length: f64,
    /// Mass fraction of body mass [-].
    pub mass_fraction: f64,
    /// CoM position from the first-named endpoint, fraction of the length [-].
    pub com_fraction: f64,
    /// Radius of gyration about the sagittal (anteroposterior) axis, fraction of the length.
    pub r_sag: f64,
    /// Radius of gyration about the transverse (mediolateral) axis, fraction of the length.
    pub r_trans: f64,
    /// Radius of gyration about the longitudinal axis, fraction of the length.
    pub r_long: f64,
}

/// Reference statures of de Leva's subjects [m] (male, female).
pub const REFERENCE_STATURE: [f64; 2] = [1.741, 1.735];

/// Looks a segment up in the table (`segment` as in the CSV's first column).
pub fn de_leva(segment: &str, female: bool) -> Option<DeLevaRow> {
    let col = usize::from(female);
    for line in TABLE.lines() {
        if line.starts_with('#') || line.starts_with("segment,") || line.trim().is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split(',').collect();
        if cells.first() != Some(&segment) || cells.len() < 14 {
            continue;
        }
        let num = |k: usize| cells[k + col].trim().parse::<f64>().ok();
        return Some(DeLevaRow {
            length: num(2)? / 1000.0,
            mass_fraction: num(4)? / 100.0,
            com_fraction: num(6)? / 100.0,
            r_sag: num(8)? / 100.0,
            r_trans: num(10)? / 100.0,
            r_long: num(12)? / 100.0,
        });
    }
    None
}

/// The segments the model uses, with the table row naming each.
pub const SEGMENTS: [(&str, &str); 10] = [
    ("head", "head"),
    ("upper_trunk", "upper_trunk"),
    ("middle_trunk", "middle_trunk"),
    ("lower_trunk", "lower_trunk"),
    ("upper_arm", "upper_arm"),
    ("forearm", "forearm"),
    ("hand", "hand"),
    ("thigh", "thigh"),
    ("shank", "shank"),
    ("foot", "foot"),
];

/// Inertia parameters of one segment of one athlete.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentInertia {
    /// Segment length [m].
    pub length: f64,
    /// Mass [kg].
    pub mass: f64,
    /// CoM distance from the first-named endpoint [m].
    pub com: f64,
    /// Principal moments about the CoM [kg·m²]: sagittal (x), transverse (y), longitudinal (z).
    pub moments: [f64; 3],
}

/// Anthropometry of one athlete: the ten segment kinds (bilateral ones once).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anthropometry {
    /// Head (VERT–MIDG).
    pub head: SegmentInertia,
    /// Upper trunk (SUPR–XYPH).
    pub upper_trunk: SegmentInertia,
    /// Middle trunk (XYPH–OMPH).
    pub middle_trunk: SegmentInertia,
    /// Lower trunk = pelvis (OMPH–MIDH).
    pub lower_trunk: SegmentInertia,
    /// Upper arm (SJC–EJC), one side.
    pub upper_arm: SegmentInertia,
    /// Forearm (EJC–WJC), one side.
    pub forearm: SegmentInertia,
    /// Hand (WJC–MET3), one side.
    pub hand: SegmentInertia,
    /// Thigh (HJC–KJC), one side.
    pub thigh: SegmentInertia,
    /// Shank (KJC–LMAL), one side.
    pub shank: SegmentInertia,
    /// Foot (HEEL–TTIP), one side.
    pub foot: SegmentInertia,
}

impl Anthropometry {
    /// Scales de Leva's table to an athlete. Mass fractions are renormalised so that the
    /// segments (bilateral ones twice) sum to exactly the body mass (the female column sums to
    /// 99.99 %).
    pub fn new(a: &AthleteParams) -> Self {
        let sex = usize::from(a.female);
        let scale = a.stature / REFERENCE_STATURE[sex];
        let rows: Vec<DeLevaRow> = SEGMENTS
            .iter()
            .map(|(_, row)| de_leva(row, a.female).expect("de Leva table row missing"))
            .collect();
        // head + three trunk parts once, six limb segments twice
        let total: f64 = rows
            .iter()
            .enumerate()
            .map(|(k, r)| {
                if k < 4 {
                    r.mass_fraction
                } else {
                    2.0 * r.mass_fraction
                }
            })
            .sum();
        let overrides = a.lengths.as_array();
        let seg = |k: usize| {
            let r = rows[k];
            let length = if overrides[k] > 0.0 {
                overrides[k]
            } else {
                r.length * scale
            };
            let mass = a.mass * r.mass_fraction / total;
            let moment = |rg: f64| mass * (rg * length).powi(2);
            SegmentInertia {
                length,
                mass,
                com: r.com_fraction * length,
                moments: [moment(r.r_sag), moment(r.r_trans), moment(r.r_long)],
            }
        };
        Self {
            head: seg(0),
            upper_trunk: seg(1),
            middle_trunk: seg(2),
            lower_trunk: seg(3),
            upper_arm: seg(4),
            forearm: seg(5),
            hand: seg(6),
            thigh: seg(7),
            shank: seg(8),
            foot: seg(9),
        }
    }
}

impl Anthropometry {
    /// Arm length, upper arm + forearm + hand (SJC–EJC–WJC–MET3) [m].
    pub fn arm_length(&self) -> f64 {
        self.upper_arm.length + self.forearm.length + self.hand.length
    }
}

/// Ratio of the arm length of athlete `a` to the reference athlete's (the default athlete,
/// 1.80 m male), by which the Fourier and Table tasks' mean paddle position follows the
/// athlete (`task.followAthlete`); exactly 1 for the reference athlete.
pub fn arm_ratio(a: &AthleteParams) -> f64 {
    let reference = Anthropometry::new(&AthleteParams::default()).arm_length();
    Anthropometry::new(a).arm_length() / reference
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_rows_parse() {
        let r = de_leva("thigh", false).unwrap();
        assert!((r.length - 0.4222).abs() < 1e-12);
        assert!((r.mass_fraction - 0.1416).abs() < 1e-12);
        let r = de_leva("head", true).unwrap();
        assert!((r.mass_fraction - 0.0668).abs() < 1e-12);
        assert!(de_leva("tail", false).is_none());
    }
}
