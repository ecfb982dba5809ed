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
            let cells = [
                fixed(s.t, 4),
                fixed(s.u, 9),
                fixed(s.w, 9),
                fixed(s.q.to_degrees(), 9),
                fixed(s.theta.to_degrees(), 9),
                fixed(s.delta.to_degrees(), 9),
                fixed(s.delta_cmd.to_degrees(), 9),
                fixed(s.e_i.to_degrees(), 9),
                fixed(s.disturbance, 6),
            ];
            let _ = writeln!(out, "{},{}", r.name, cells.join(","));
        }
    }
    out
}

/// `x` with `decimals` digits after the point, without the sign of a value that prints as zero
/// (`-0.000000`, from −0.0 or a tiny negative, reads as `0.000000`).
fn fixed(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => s,
    }
}

#[cfg(test)]
mod tests {
    use super::fixed;

    #[test]
    fn negative_zero_prints_without_its_sign() {
        assert_eq!(fixed(-0.0, 6), "0.000000");
        assert_eq!(fixed(-1e-9, 6), "0.000000");
        assert_eq!(fixed(-1e-3, 6), "-0.001000");
        assert_eq!(fixed(2.5, 1), "2.5");
        assert_eq!(fixed(-50.0, 6), "-50.000000");
    }
}
