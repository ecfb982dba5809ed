use super::Balance;
use crate::model::Design;

/// The eight cases of Kim et al. 2020, Fig. 3, as MODEL.md section 4 reads them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Case {
    A,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
    /// Towing point and CG both over CB: on the (a)/(b) boundary.
    Origin,
}

impl Case {
    pub fn letter(self) -> &'static str {
        match self {
            Case::A => "a",
            Case::B => "b",
            Case::C => "c",
            Case::D => "d",
            Case::E => "e",
            Case::F => "f",
            Case::G => "g",
            Case::H => "h",
            Case::Origin => "-",
        }
    }
}

/// Case of a point (MODEL.md section 4): (a) x_g = 0, r_cx > 0; (b) x_g = 0, r_cx < 0;
/// x_g > 0: (c) r_cx > x_g, (d) 0 ≤ r_cx ≤ x_g, (e) r_cx < 0;
/// x_g < 0: (f) r_cx > 0, (g) x_g ≤ r_cx ≤ 0, (h) r_cx < x_g.
pub fn case_of(r_cx: f64, x_g: f64) -> Case {
    if x_g == 0.0 {
        match r_cx.partial_cmp(&0.0) {
            Some(std::cmp::Ordering::Greater) => Case::A,
            Some(std::cmp::Ordering::Less) => Case::B,
            _ => Case::Origin,
        }
    } else if x_g > 0.0 {
        if r_cx > x_g {
            Case::C
        } else if r_cx >= 0.0 {
            Case::D
        } else {
            Case::E
        }
    } else if r_cx > 0.0 {
        Case::F
    } else if r_cx >= x_g {
        Case::G
    } else {
        Case::H
    }
}

/// One row of the case table: a point under one operating condition.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseRow {
    /// M_trim(θ_d), N·m.
    pub trim_moment: f64,
    /// δ_trim, rad; beyond ±δ_max when the condition cannot be held.
    pub trim_elevator_angle: f64,
    /// Elevator moment margin, N·m (negative: cannot be held).
    pub margin: f64,
    /// Margin as deflection left, rad.
    pub margin_angle: f64,
}

/// Evaluate a design under every balance, in order (MODEL.md sections 3–4).
pub fn case_table(design: &Design, balances: &[Balance]) -> Vec<CaseRow> {
    balances
        .iter()
        .map(|b| CaseRow {
            trim_moment: b.trim_moment(design),
            trim_elevator_angle: b.trim_elevator_angle(design),
            margin: b.margin(design),
            margin_angle: b.margin_angle(design),
        })
        .collect()
}
