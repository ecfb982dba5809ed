//! Unit conversions at the edges. Inside the crate everything is SI with angles in radians;
//! degrees appear only in problem files, reports and the CLI.

/// Degrees to radians.
pub fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Radians to degrees.
pub fn rad_to_deg(rad: f64) -> f64 {
    rad.to_degrees()
}

/// A slope given per degree (e.g. C_L,δ = 0.11 /deg) as a slope per radian.
pub fn per_deg_to_per_rad(per_deg: f64) -> f64 {
    per_deg * 180.0 / std::f64::consts::PI
}
