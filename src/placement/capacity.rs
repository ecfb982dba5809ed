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
    let mut lp = ConvexProgram::new(n);
    lp.q[nf] = 1.0;
    // The area variable is s/area (1 = the current elevators); rows divided by the capacity.
    for b in balances {
        let (a, c) = space.split(&b.coeffs);
        let k = 1.0 / b.capacity;
        let mut up: Vec<f64> = a.iter().map(|x| x * k).collect();
        up.push(-1.0);
        lp.leq(up, (-required - b.disturbance - c) * k);
        let mut down: Vec<f64> = a.iter().map(|x| -x * k).collect();
        down.push(-1.0);
        lp.leq(down, (-required + b.disturbance + c) * k);
    }
    let mut nonneg = vec![0.0; n];
    nonneg[nf] = -1.0;
    lp.leq(nonneg, 0.0);
    lp.rows.extend(space.box_rows(n));
    let sol = lp.solve(Stage::MinimumArea)?;
    let area_min = sol.z[nf].max(0.0) * area;
    let placement_area = area_min * (1.0 + AREA_SLACK);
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
