//! `design --write-design`: the problem file with the recommended configuration as its own.

use super::{DesignError, DesignRecord};

/// The problem-file text `text` with the placement, elevator and fin areas, gains and roll
/// gains of `record` written in (comments and layout kept; parsed and validated again, as a
/// file in `base`).
pub fn written_design(
    text: &str,
    record: &DesignRecord,
    base: Option<&std::path::Path>,
) -> Result<String, DesignError> {
    let c = &record.configuration;
    let mut edits: Vec<(&str, &str, Option<f64>)> = vec![
        ("tow", "point_x_m", Some(c.point_x_m)),
        ("tow", "point_height_m", Some(c.point_height_m)),
        ("vehicle", "cg_x_m", Some(c.cg_x_m)),
        ("vehicle", "cg_z_m", Some(c.cg_z_m)),
        ("controller", "kp", Some(c.gains.kp)),
        ("controller", "kd", Some(c.gains.kd)),
        ("controller", "ki", Some(c.gains.ki)),
    ];
    if c.elevator_area_m2 != c.file_elevator_area_m2 {
        edits.push(("elevators", "area_m2", Some(c.elevator_area_m2)));
        // The fins' default follows the elevators' area: written so it stays as designed.
        edits.push(("fins", "area_m2", Some(c.fin_area_m2)));
    }
    // No roll control: the roll gains' keys removed (their default, 0, is none).
    let roll = c.roll_gains;
    edits.extend([
        ("controller", "roll_kp", roll.map(|g| g.kp)),
        ("controller", "roll_kd", roll.map(|g| g.kd)),
        ("controller", "roll_ki", roll.map(|g| g.ki)),
    ]);
    crate::problem::with_values(text, &edits, base).map_err(DesignError::Edit)
}
