//! A convex program that clarabel cannot solve says which inputs set its data's extreme
//! magnitudes (issue 13: "an LP that still fails says which inputs made it ill-conditioned").

use towfish_opt::placement::{ConvexProgram, PlacementError, Stage};

#[test]
fn conditioning_names_the_rows_with_the_largest_and_smallest_data() {
    let mut lp = ConvexProgram::new(2);
    lp.q = vec![-1.0, 0.0];
    lp.leq(vec![1.0, 2e12], 5.0, "condition storm");
    lp.leq(vec![1e-3, 0.0], 1.0, "condition calm");
    lp.add_box(vec![(vec![-1.0, 0.0], 1.0), (vec![0.0, 1.0], 1.0)]);
    let text = lp.conditioning();
    assert_eq!(
        text,
        "its data spans 15 decades: largest |entry| 2.000e12 from condition storm, smallest 1.000e-3 from condition calm"
    );
}

#[test]
fn a_solver_failure_carries_the_conditioning() {
    // max z₀ with no upper bound on z₀: clarabel reports the LP unbounded (dual infeasible).
    let mut lp = ConvexProgram::new(1);
    lp.q = vec![-1.0];
    lp.leq(vec![-1.0], 0.0, "condition open");
    match lp.solve(Stage::MaxMargin) {
        Err(e @ PlacementError::Solver { .. }) => {
            let msg = e.to_string();
            assert!(
                msg.starts_with("max-margin LP: clarabel ended with status DualInfeasible"),
                "{msg}"
            );
            assert!(msg.contains("from condition open"), "{msg}");
        }
        other => panic!("expected a solver error, got {other:?}"),
    }
}
