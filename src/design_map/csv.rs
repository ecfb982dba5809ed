//! The map as CSV: one row per grid point, in grid order (x_g outer, r_cx inner).

use std::fmt::Write as _;

use super::{DesignMap, PointStatus};

/// The CSV header.
pub const CSV_HEADER: &str = "r_cx_m,x_g_m,margin_nm,status,value,scenario";

/// A status as written in the CSV, the figure and JSON (`ok`, `unsettled`, ...).
pub fn status_name(s: PointStatus) -> &'static str {
    match s {
        PointStatus::Ok => "ok",
        PointStatus::Unsettled => "unsettled",
        PointStatus::Infeasible => "infeasible",
        PointStatus::Unholdable => "unholdable",
        PointStatus::Failed => "failed",
    }
}

/// A field quoted when it holds a comma, a quote or a line break (RFC 4180).
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The map's points as CSV: [`CSV_HEADER`], then r_cx and x_g (m, 6 decimals), the worst static
/// margin (N·m, 3 decimals), the status, the value (s or deg, 4 decimals; empty unless ok) and
/// the scenario (of the worst value, or the one that did not settle / cannot be held; empty
/// when none).
pub fn map_csv(map: &DesignMap) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for q in &map.points {
        let _ = writeln!(
            out,
            "{:.6},{:.6},{:.3},{},{},{}",
            q.r_cx_m,
            q.x_g_m,
            q.margin_nm,
            status_name(q.status),
            q.value.map_or_else(String::new, |v| format!("{v:.4}")),
            field(q.scenario.as_deref().unwrap_or(""))
        );
    }
    out
}
