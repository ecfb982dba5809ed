//! A small convex program in clarabel's form, built row by row:
//!
//! minimise ½ zᵀ diag(p) z + qᵀz subject to a_i·z ≤ b_i for every row i,
//!
//! i.e. `Az + s = b, s ∈ ℝ₊ᵐ` (CRATES.md). Every LP and the second-stage QP of `place` go
//! through [`ConvexProgram::solve`], so each reports clarabel's status the same way.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};

use super::PlacementError;

/// Which program of `place` is being solved; names solver failures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    MaxMargin,
    NearestPreferred,
    MinimumArea,
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Stage::MaxMargin => "max-margin LP",
            Stage::NearestPreferred => "nearest-preferred QP",
            Stage::MinimumArea => "minimum-area LP",
        })
    }
}

/// An inequality-constrained convex quadratic program with a diagonal Hessian.
#[derive(Debug, Clone)]
pub struct ConvexProgram {
    /// Diagonal of the Hessian P (zero for an LP).
    pub p_diag: Vec<f64>,
    /// Linear cost q.
    pub q: Vec<f64>,
    /// Rows (a_i, b_i) of a_i·z ≤ b_i.
    pub rows: Vec<(Vec<f64>, f64)>,
    /// The input each row comes from (an envelope condition, the box), for messages; rows
    /// added without one are named by their index.
    pub origins: Vec<String>,
}

/// The primal solution and how clarabel got there.
#[derive(Debug, Clone)]
pub struct ConvexSolution {
    pub z: Vec<f64>,
    /// True for clarabel's `AlmostSolved` (reduced accuracy): reported, not hidden.
    pub reduced_accuracy: bool,
    /// Interior-point iterations.
    pub iterations: u32,
}

impl ConvexProgram {
    pub fn new(n: usize) -> Self {
        Self {
            p_diag: vec![0.0; n],
            q: vec![0.0; n],
            rows: Vec::new(),
            origins: Vec::new(),
        }
    }

    /// Adds the row a·z ≤ b, which comes from input `origin` (e.g. `condition slow_dist_pos`).
    pub fn leq(&mut self, a: Vec<f64>, b: f64, origin: &str) {
        debug_assert_eq!(a.len(), self.q.len());
        self.rows.push((a, b));
        self.origins.push(origin.to_string());
    }

    /// Adds the rows of the placement box.
    pub fn add_box(&mut self, rows: Vec<(Vec<f64>, f64)>) {
        for (a, b) in rows {
            self.leq(a, b, "the placement box");
        }
    }

    /// Where the problem data's magnitudes come from: the largest and the smallest nonzero
    /// entry (matrix or right-hand side) and the inputs of their rows — what a solver failure
    /// should point the user at.
    pub fn conditioning(&self) -> String {
        let mut largest = (0.0f64, 0usize);
        let mut smallest = (f64::INFINITY, 0usize);
        for (i, (a, b)) in self.rows.iter().enumerate() {
            for v in a.iter().chain(std::iter::once(b)).map(|v| v.abs()) {
                if v > largest.0 {
                    largest = (v, i);
                }
                if v > 0.0 && v < smallest.0 {
                    smallest = (v, i);
                }
            }
        }
        let name = |i: usize| {
            self.origins
                .get(i)
                .filter(|o| !o.is_empty())
                .cloned()
                .unwrap_or_else(|| format!("row {i}"))
        };
        format!(
            "its data spans {:.0} decades: largest |entry| {:.3e} from {}, smallest {:.3e} from {}",
            (largest.0 / smallest.0).log10().max(0.0),
            largest.0,
            name(largest.1),
            smallest.0,
            name(smallest.1)
        )
    }

    /// Solve with clarabel. Any status other than solved / almost solved is an error naming
    /// the stage and clarabel's status.
    pub fn solve(&self, stage: Stage) -> Result<ConvexSolution, PlacementError> {
        let n = self.q.len();
        let m = self.rows.len();
        // Each row divided by its largest entry (right-hand side included): the same
        // feasible set, well scaled whatever the magnitudes of disturbances and capacities.
        let scale: Vec<f64> = self
            .rows
            .iter()
            .map(|(a, b)| {
                1.0 / a
                    .iter()
                    .fold(b.abs(), |m, v| m.max(v.abs()))
                    .max(f64::MIN_POSITIVE)
            })
            .collect();
        let (mut ri, mut ci, mut vi) = (Vec::new(), Vec::new(), Vec::new());
        for (i, (a, _)) in self.rows.iter().enumerate() {
            for (j, &v) in a.iter().enumerate() {
                if v != 0.0 {
                    ri.push(i);
                    ci.push(j);
                    vi.push(v * scale[i]);
                }
            }
        }
        let a = CscMatrix::new_from_triplets(m, n, ri, ci, vi);
        let diag: Vec<usize> = (0..n).filter(|&j| self.p_diag[j] != 0.0).collect();
        let pv: Vec<f64> = diag.iter().map(|&j| self.p_diag[j]).collect();
        let p = CscMatrix::new_from_triplets(n, n, diag.clone(), diag, pv);
        let b: Vec<f64> = self
            .rows
            .iter()
            .zip(&scale)
            .map(|((_, b), k)| b * k)
            .collect();
        let cones = [NonnegativeConeT(m)];
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_threads(1)
            .build()
            .expect("clarabel's default settings are valid");
        let mut solver =
            DefaultSolver::new(&p, &self.q, &a, &b, &cones, settings).map_err(|e| {
                PlacementError::Setup {
                    stage,
                    message: e.to_string(),
                }
            })?;
        solver.solve();
        let sol = &solver.solution;
        match sol.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(ConvexSolution {
                z: sol.x.clone(),
                reduced_accuracy: sol.status == SolverStatus::AlmostSolved,
                iterations: sol.iterations,
            }),
            status => Err(PlacementError::Solver {
                stage,
                status: format!("{status:?}"),
                conditioning: self.conditioning(),
            }),
        }
    }
}
