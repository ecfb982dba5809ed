/// The four placement quantities the static balance is linear in (MODEL.md section 3), m.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Design {
    /// r_cx: towing point forward of CB.
    pub r_cx: f64,
    /// x_g: CG forward of CB.
    pub x_g: f64,
    /// h_c: towing point above CB.
    pub h_c: f64,
    /// z_g: CG below CB.
    pub z_g: f64,
}
