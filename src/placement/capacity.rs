//! Elevator capacity: the smallest elevator area s (each elevator, at the given δ_max) for which
//! some placement in the box keeps a required margin M_req at every condition. Capacity is
//! linear in s (M_e,max,k = κ_k s, MODEL.md section 3), so this is the LP
//!
//! ```text
//!   min s  s.t.  κ_k s − (a_k·d + M_d,k) ≥ M_req,  κ_k s + (a_k·d + M_d,k) ≥ M_req,
//!                s ≥ 0,  d ∈ box.
//! ```
//!
//! With every placement quantity fixed it answers the same question for a given placement.

use super::PlacementError;
use super::convex::{ConvexProgram, Stage};
use super::max_margin::{MaxMarginResult, max_margin};
use super::space::DesignSpace;
use crate::model::Design;
use crate::statics::Balance;

/// Relative slack added to the minimum area before placing (0.01 %).
pub const AREA_SLACK: f64 = 1e-4;

/// The answer of [`minimum_area`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AreaResult {
    /// Smallest area of one elevator, m².
    pub area_m2: f64,
    /// That area over the current one.
    pub area_ratio: f64,
    /// The area the placement is computed for: `area_m2` × (1 + [`AREA_SLACK`]), so that the
    /// placement keeps the required margin to the solvers' accuracy, m².
    pub placement_area_m2: f64,
    /// The placement that holds the margin with that area: the max-margin placement of the
    /// resized elevators, second stage as in [`max_margin`] (so unique).
    pub placement: MaxMarginResult,
}

/// Smallest elevator area keeping `required` N·m at every condition, for elevators whose
/// current area is `area` m² (the balances' capacities are for that area).
pub fn minimum_area(
    balances: &[Balance],
    area: f64,
    space: &DesignSpace,
    preferred: &Design,
    tolerance: f64,
    required: f64,
) -> Result<AreaResult, PlacementError> {
    if balances.is_empty() {
        return Err(PlacementError::EmptyEnvelope);
    }
    let nf = space.free.len();
    let n = nf + 1;
    // The area variable is σ with s = area·scale·σ: `scale` bounds the answer (every placement
    // in the box needs at most that many times the current area), so σ ∈ [0, 1] whatever the
    // magnitudes. Rows are normalised by the solver wrapper.
    let scale = balances
        .iter()
        .map(|b| {
            let r = space.range_of(&b.coeffs, b.disturbance);
            (required + r.lo.abs().max(r.hi.abs())) / b.capacity
        })
        .fold(f64::MIN_POSITIVE, f64::max);
    let mut lp = ConvexProgram::new(n);
    lp.q[nf] = 1.0;
    for b in balances {
        let (a, c) = space.split(&b.coeffs);
        let origin = format!("condition {}", b.name);
        let kappa = b.capacity * scale;
        let mut up = a.clone();
        up.push(-kappa);
        lp.leq(up, -required - b.disturbance - c, &origin);
        let mut down: Vec<f64> = a.iter().map(|x| -x).collect();
        down.push(-kappa);
        lp.leq(down, -required + b.disturbance + c, &origin);
    }
    let mut nonneg = vec![0.0; n];
    nonneg[nf] = -1.0;
    lp.leq(nonneg, 0.0, "the area (>= 0)");
    lp.add_box(space.box_rows(n));
    let sol = lp.solve(Stage::MinimumArea)?;
    let area_min = sol.z[nf].max(0.0) * scale * area;
    // (A zero minimum — the required margin is 0 and a zero-moment point is in the box — is
    // placed with a token area so that margins in degrees stay defined.)
    let placement_area = area_min.max(1e-9 * area) * (1.0 + AREA_SLACK);
    let resized: Vec<Balance> = balances
        .iter()
        .map(|b| b.with_area_factor(placement_area / area))
        .collect();
    let mut placement = max_margin(&resized, space, preferred, tolerance, required)?;
    placement.reduced_accuracy |= sol.reduced_accuracy;
    Ok(AreaResult {
        area_m2: area_min,
        area_ratio: area_min / area,
        placement_area_m2: placement_area,
        placement,
    })
}
