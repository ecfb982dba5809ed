//! TEMPORARY (replaced by the report helper's version at merge).

use super::DesignMap;

/// The map as CSV.
pub fn map_csv(m: &DesignMap) -> String {
    let mut s = String::from("r_cx_m,x_g_m,margin_nm,status,value,scenario\n");
    for q in &m.points {
        s.push_str(&format!(
            "{},{},{},{:?},{},{}\n",
            q.r_cx_m,
            q.x_g_m,
            q.margin_nm,
            q.status,
            q.value.map_or(String::new(), |v| v.to_string()),
            q.scenario.clone().unwrap_or_default()
        ));
    }
    s
}
