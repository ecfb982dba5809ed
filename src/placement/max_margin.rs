//! Max-margin placement: choose the free placement quantities inside their box to maximise the
//! worst-case elevator moment margin over every operating condition (MODEL.md section 3),
//!
//! ```text
//! stage 1 (LP):  max t  s.t.  t ≤ M_e,max,k − (a_k·d + M_d,k),  t ≤ M_e,max,k + (a_k·d + M_d,k),
//!                             d ∈ box,
//! ```
//!
//! then, because the optimum is usually a whole segment, stage 2 (QP) makes it unique:
//!
//! ```text
//!                min Σ_i ((d_i − p_i)/w_i)²  s.t.  every margin ≥ min(t₂, m₁ − δ),  d ∈ box,
//! ```
//!
//! the point nearest the preferred design p (distances scaled by the box widths w) among those
//! keeping the target t₂ = t* − tol (raised to the required margin when t* reaches it). m₁ is
//! the stage-1 point's own worst-case margin and δ the solver's accuracy (a fraction of the
//! [`moment_scale`], widened tenfold only while clarabel cannot solve the QP): the feasible set
//! always holds the stage-1 point strictly inside, so the QP is solvable however thin the set
//! of near-optimal points, and with tol = 0 the answer is the nearest point of the optimal face
//! to within δ.

use super::PlacementError;
use super::convex::{ConvexProgram, Stage};
use super::space::DesignSpace;
use crate::model::Design;
use crate::statics::Balance;

/// A condition "binds" when its margin at the stage-1 optimum is no more than this fraction of
/// the largest capacity above the optimum t*: it is one of the conditions that hold the
/// worst-case margin down.
pub const BINDING_TOL_REL: f64 = 1e-6;

/// The second stage's first widening δ below the stage-1 point's margin, as a fraction of the
/// [`moment_scale`] (capacity, disturbance plus trim moment, a free quantity's swing over the
/// box) — the solver's accuracy, since clarabel's accuracy scales with the largest number in
/// the data (0.7 µN·m for the paper's vehicle).
pub const MIN_STAGE2_TOL_REL: f64 = 1e-9;

/// The widest δ the second stage tries when clarabel cannot solve a thinner QP (a fraction of
/// the moment scale; 7 mN·m for the paper's vehicle).
pub const MAX_STAGE2_TOL_REL: f64 = 1e-5;

/// Whether an envelope can be held, and with the required margin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PlacementStatus {
    /// Every condition keeps at least the required margin.
    Feasible,
    /// Every condition can be held, but not all with the required margin.
    BelowRequiredMargin,
    /// No point of the box holds every condition (the best worst-case margin is negative).
    Infeasible,
}

/// One condition's margin at a design.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConditionMargin {
    pub condition: String,
    /// M_e,max − |M_trim + M_d|, N·m.
    pub margin_nm: f64,
    /// The margin as elevator deflection left, deg.
    pub margin_deg: f64,
    /// δ_trim, deg.
    pub trim_elevator_deg: f64,
    /// Active at the stage-1 optimum: this condition limits the worst-case margin.
    pub binding: bool,
    /// The best margin this condition alone could have anywhere in the box, N·m.
    pub best_alone_nm: f64,
}

/// The answer of [`max_margin`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MaxMarginResult {
    pub status: PlacementStatus,
    /// The reported (second-stage) design.
    pub design: Design,
    /// Stage-1 optimum t*: the best worst-case margin over the box, N·m.
    pub best_margin_nm: f64,
    /// Worst-case margin at the reported design, N·m (≥ t* − tol).
    pub worst_margin_nm: f64,
    /// Smallest margin in degrees over the conditions at the reported design, deg.
    pub worst_margin_deg: f64,
    /// Conditions active at the stage-1 optimum (they limit the worst-case margin).
    pub binding: Vec<String>,
    /// Conditions that alone cannot reach the failed threshold (0 N·m when infeasible, the
    /// required margin when below it) anywhere in the box.
    pub unmeetable: Vec<String>,
    pub margins: Vec<ConditionMargin>,
    /// Some clarabel solve ended `AlmostSolved` (reduced accuracy).
    pub reduced_accuracy: bool,
}

/// Stage 1 alone: the best worst-case margin t* and a point that reaches it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorstCaseOptimum {
    /// t*, N·m.
    pub best_margin: f64,
    /// clarabel's point (one of the optimal face's).
    pub design: Design,
    pub reduced_accuracy: bool,
}

/// Stage 1, the LP: max t s.t. t ≤ M_e,max,k ∓ (a_k·d + M_d,k) for every condition, d in the box.
pub fn worst_case_lp(
    balances: &[Balance],
    space: &DesignSpace,
) -> Result<WorstCaseOptimum, PlacementError> {
    if balances.is_empty() {
        return Err(PlacementError::EmptyEnvelope);
    }
    let nf = space.free.len();
    let n = nf + 1;
    // The margin variable is t = scale·τ, scale the largest moment in play, so that τ is O(1)
    // however large the capacities or disturbances (rows are normalised by the solver wrapper).
    let scale = moment_scale(balances, space);
    let mut lp = ConvexProgram::new(n);
    lp.q[nf] = -1.0;
    for b in balances {
        let (a, c) = space.split(&b.coeffs);
        let origin = format!("condition {}", b.name);
        let mut up = a.clone();
        up.push(scale);
        lp.leq(up, b.capacity - b.disturbance - c, &origin);
        let mut down: Vec<f64> = a.iter().map(|x| -x).collect();
        down.push(scale);
        lp.leq(down, b.capacity + b.disturbance + c, &origin);
    }
    lp.add_box(space.box_rows(n));
    let s1 = lp.solve(Stage::MaxMargin)?;
    Ok(WorstCaseOptimum {
        best_margin: s1.z[nf] * scale,
        design: space.design(&s1.z[..nf]),
        reduced_accuracy: s1.reduced_accuracy,
    })
}

/// Maximise the worst-case margin of `balances` over `space`, then pick the point nearest
/// `preferred` within `tolerance` N·m of the best; judge it against `required` N·m.
pub fn max_margin(
    balances: &[Balance],
    space: &DesignSpace,
    preferred: &Design,
    tolerance: f64,
    required: f64,
) -> Result<MaxMarginResult, PlacementError> {
    if balances.is_empty() {
        return Err(PlacementError::EmptyEnvelope);
    }
    let nf = space.free.len();
    let stage1 = worst_case_lp(balances, space)?;
    let t_star = stage1.best_margin;
    let mut reduced = stage1.reduced_accuracy;

    let stage1 = clamp_to_box(space, stage1.design);
    let design = if nf == 0 {
        stage1
    } else {
        let wanted = stage2_target(t_star, tolerance, required);
        let (design, s2_reduced) = nearest_preferred(balances, space, preferred, &stage1, wanted)?;
        reduced |= s2_reduced;
        design
    };
    Ok(judge(
        balances, space, &stage1, design, t_star, required, reduced,
    ))
}

/// The margin the second stage keeps: the best margin less the tolerance, raised to the
/// required margin when the best reaches it, N·m.
pub fn stage2_target(best: f64, tolerance: f64, required: f64) -> f64 {
    if best >= required {
        (best - tolerance).max(required)
    } else {
        best - tolerance
    }
}

/// Stage 2: the point nearest `preferred` whose every margin is at least `wanted`, widened
/// only as far as the solver needs. The QP's floor is min(`wanted`, m₁ − δ), m₁ the stage-1
/// point's own worst-case margin, so the feasible set always holds that point strictly inside
/// (a floor above the true optimum would leave it empty). δ starts at [`MIN_STAGE2_TOL_REL`]
/// × the moment scale and grows tenfold, up to [`MAX_STAGE2_TOL_REL`], while clarabel cannot
/// solve the QP or its point misses the floor by more than δ; a point that still misses it at
/// the widest δ is flagged as reduced accuracy. Returns the point and whether it is flagged.
fn nearest_preferred(
    balances: &[Balance],
    space: &DesignSpace,
    preferred: &Design,
    stage1: &Design,
    wanted: f64,
) -> Result<(Design, bool), PlacementError> {
    let scale = moment_scale(balances, space);
    let at_stage1 = worst_margin(balances, stage1);
    let mut rel = MIN_STAGE2_TOL_REL;
    loop {
        let delta = rel * scale;
        let floor = wanted.min(at_stage1 - delta);
        let last = rel * 10.0 > MAX_STAGE2_TOL_REL * (1.0 + 1e-9);
        match nearest_preferred_qp(balances, space, preferred, floor) {
            Ok(s2) => {
                let d = clamp_to_box(space, space.design(&s2.z));
                let misses = worst_margin(balances, &d) < floor - delta;
                if !misses || last {
                    return Ok((d, s2.reduced_accuracy || misses));
                }
            }
            Err(e) if last => return Err(e),
            Err(_) => {}
        }
        rel *= 10.0;
    }
}

/// min Σ (y_k − p_k)² over normalised coordinates y s.t. every margin ≥ `floor`, y in the box.
fn nearest_preferred_qp(
    balances: &[Balance],
    space: &DesignSpace,
    preferred: &Design,
    floor: f64,
) -> Result<super::ConvexSolution, PlacementError> {
    let nf = space.free.len();
    let mut qp = ConvexProgram::new(nf);
    for (k, y) in space.normalised(preferred).into_iter().enumerate() {
        qp.p_diag[k] = 2.0;
        qp.q[k] = -2.0 * y;
    }
    for b in balances {
        let (a, c) = space.split(&b.coeffs);
        let origin = format!("condition {}", b.name);
        qp.leq(a.clone(), b.capacity - b.disturbance - c - floor, &origin);
        qp.leq(
            a.iter().map(|x| -x).collect(),
            b.capacity + b.disturbance + c - floor,
            &origin,
        );
    }
    qp.add_box(space.box_rows(nf));
    qp.solve(Stage::NearestPreferred)
}

/// The smallest margin over the conditions at a design, N·m.
fn worst_margin(balances: &[Balance], d: &Design) -> f64 {
    balances
        .iter()
        .map(|b| b.margin(d))
        .fold(f64::INFINITY, f64::min)
}

/// The largest moment in play over the box: capacity, disturbance plus fixed trim moment, or
/// a free quantity's full swing, N·m. Scales the margin variable and the second-stage
/// tolerance.
pub fn moment_scale(balances: &[Balance], space: &DesignSpace) -> f64 {
    balances
        .iter()
        .map(|b| {
            let (a, c) = space.split(&b.coeffs);
            a.iter()
                .fold(b.capacity.max((b.disturbance + c).abs()), |m, x| {
                    m.max(x.abs())
                })
        })
        .fold(0.0, f64::max)
}

/// Interior-point solutions can sit a hair outside the box; put them back on it.
fn clamp_to_box(space: &DesignSpace, mut d: Design) -> Design {
    for (var, r) in &space.free {
        let v = var.get(&d).clamp(r.lo, r.hi);
        var.set(&mut d, v);
    }
    d
}

/// Margins, binding set, status and unmeetable conditions at a design.
fn judge(
    balances: &[Balance],
    space: &DesignSpace,
    stage1: &Design,
    design: Design,
    t_star: f64,
    required: f64,
    reduced: bool,
) -> MaxMarginResult {
    let status = if t_star < 0.0 {
        PlacementStatus::Infeasible
    } else if t_star < required {
        PlacementStatus::BelowRequiredMargin
    } else {
        PlacementStatus::Feasible
    };
    let threshold = match status {
        PlacementStatus::Infeasible => 0.0,
        _ => required,
    };
    let binding_tol = BINDING_TOL_REL * balances.iter().map(|b| b.capacity).fold(0.0, f64::max);
    let margins: Vec<ConditionMargin> = balances
        .iter()
        .map(|b| {
            let m = b.margin(&design);
            ConditionMargin {
                condition: b.name.clone(),
                margin_nm: m,
                margin_deg: b.margin_angle(&design).to_degrees(),
                trim_elevator_deg: b.trim_elevator_angle(&design).to_degrees(),
                binding: b.margin(stage1) <= t_star + binding_tol,
                best_alone_nm: best_alone(b, space),
            }
        })
        .collect();
    let worst_margin_nm = margins
        .iter()
        .map(|m| m.margin_nm)
        .fold(f64::INFINITY, f64::min);
    let worst_margin_deg = margins
        .iter()
        .map(|m| m.margin_deg)
        .fold(f64::INFINITY, f64::min);
    MaxMarginResult {
        status,
        design,
        best_margin_nm: t_star,
        worst_margin_nm,
        worst_margin_deg,
        binding: margins
            .iter()
            .filter(|m| m.binding)
            .map(|m| m.condition.clone())
            .collect(),
        unmeetable: if status == PlacementStatus::Feasible {
            Vec::new()
        } else {
            margins
                .iter()
                .filter(|m| m.best_alone_nm < threshold)
                .map(|m| m.condition.clone())
                .collect()
        },
        margins,
        reduced_accuracy: reduced,
    }
}

/// max over the box of M_e,max − |a·d + M_d| = M_e,max − min over the box of |a·d + M_d|,
/// exactly, by interval arithmetic.
pub fn best_alone(b: &Balance, space: &DesignSpace) -> f64 {
    let r = space.range_of(&b.coeffs, b.disturbance);
    let closest = if r.lo <= 0.0 && 0.0 <= r.hi {
        0.0
    } else {
        r.lo.abs().min(r.hi.abs())
    };
    b.capacity - closest
}
