/// The nominal tow: speed, the cable force at the towfish (constant in the earth frame) and the
/// towing point. MODEL.md section 2: f_cz is the **upward** component, h_c the height **above** CO.
#[derive(Debug, Clone, PartialEq)]
pub struct Tow {
    /// u₀, m/s.
    pub speed: f64,
    /// f_cx: forward component of the tow force, N.
    pub f_cx: f64,
    /// f_cz: upward component of the tow force, N.
    pub f_cz: f64,
    /// r_cx: towing point forward of CO, m.
    pub r_cx: f64,
    /// h_c: towing point above CO, m (r_cz = −h_c in z-down axes).
    pub h_c: f64,
}
