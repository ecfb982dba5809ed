//! Time series as CSV, units in the header.

use super::{ScenarioRun, SixDofRun};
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
            let _ = writeln!(out, "{},{}", r.header.name, cells.join(","));
        }
    }
    out
}

/// The CSV header of six-degree-of-freedom runs (MODEL.md section 11): scenario name, t, ν
/// (u, v, w, p, q, r), the Euler angles, both elevators, the pitch and roll commands and
/// integrals, and the load wrench (X, Y, Z, K, M, N) acting; units in the names.
pub const SIX_DOF_CSV_HEADER: &str = "scenario,t_s,u_mps,v_mps,w_mps,p_degps,q_degps,r_degps,\
phi_deg,theta_deg,psi_deg,delta_l_deg,delta_r_deg,delta_s_cmd_deg,delta_a_cmd_deg,e_theta_deg_s,\
e_phi_deg_s,load_x_n,load_y_n,load_z_n,load_k_nm,load_m_nm,load_n_nm";

/// Every stored sample of every six-degree-of-freedom run (runs without a trajectory
/// contribute nothing).
pub fn six_dof_csv(runs: &[SixDofRun]) -> String {
    let mut out = String::from(SIX_DOF_CSV_HEADER);
    out.push('\n');
    for r in runs {
        for s in r.trajectory.iter().flat_map(|t| &t.samples) {
            let deg = |x: f64| fixed(x.to_degrees(), 9);
            let mut cells = vec![fixed(s.t, 4)];
            cells.extend([s.nu[0], s.nu[1], s.nu[2]].map(|v| fixed(v, 9)));
            cells.extend([s.nu[3], s.nu[4], s.nu[5]].map(deg));
            cells.extend(s.angles.map(deg));
            cells.extend(s.delta.map(deg));
            cells.extend(s.command.map(deg));
            cells.extend(s.integrals.map(deg));
            cells.extend(s.load.map(|v| fixed(v, 6)));
            let _ = writeln!(out, "{},{}", r.header.name, cells.join(","));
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
