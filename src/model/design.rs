/// The four placement quantities the static balance is linear in (MODEL.md section 3), m.
/// Serialized with the unit in each name (`r_cx_m`, `x_g_m`, `h_c_m`, `z_g_m`), as every other
/// JSON field.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Design {
    /// r_cx: towing point forward of CB.
    #[serde(rename = "r_cx_m")]
    pub r_cx: f64,
    /// x_g: CG forward of CB.
    #[serde(rename = "x_g_m")]
    pub x_g: f64,
    /// h_c: towing point above CB.
    #[serde(rename = "h_c_m")]
    pub h_c: f64,
    /// z_g: CG below CB.
    #[serde(rename = "z_g_m")]
    pub z_g: f64,
}
