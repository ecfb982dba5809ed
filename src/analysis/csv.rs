//! Time series as CSV, units in the header.

use super::ScenarioRun;
use std::fmt::Write;

/// The CSV header: scenario name, then t and the states, units in the names.
pub const CSV_HEADER: &str =
    "scenario,t_s,u_mps,w_mps,q_degps,theta_deg,delta_deg,delta_cmd_deg,e_i_deg_s,disturbance_nm";

/// Every stored sample of every run (runs without a trajectory contribute nothing).
pub fn trajectories_csv(runs: &[ScenarioRun]) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for r in runs {
        for s in r.trajectory.iter().flat_map(|t| &t.samples) {
            let _ = writeln!(
                out,
                "{},{:.4},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.9},{:.6}",
                r.name,
                s.t,
                s.u,
                s.w,
                s.q.to_degrees(),
                s.theta.to_degrees(),
                s.delta.to_degrees(),
                s.delta_cmd.to_degrees(),
                s.e_i.to_degrees(),
                s.disturbance
            );
        }
    }
    out
}
