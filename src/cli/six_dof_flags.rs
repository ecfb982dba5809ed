//! `simulate`'s flags for six-degree-of-freedom runs (MODEL.md §11): the lateral initial state,
//! the lateral load steps and the roll gains, checked and turned into [`SixDofOverrides`].

use clap::Args;
use towfish_opt::analysis::SixDofOverrides;
use towfish_opt::model::LateralStep;
use towfish_opt::problem::bounds::{self as b, Num};

use super::CliError;
use super::simulate::parse_at;

/// Flags that act on 6-DOF runs only (`--mode 6dof`, or a `mode = "6dof"` scenario).
#[derive(Args, Debug)]
pub struct SixDofFlags {
    /// 6-DOF runs: initial roll phi_0, deg (added to the initial state).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    initial_roll: Option<f64>,
    /// 6-DOF runs: initial yaw psi_0, deg.
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    initial_yaw: Option<f64>,
    /// 6-DOF runs: initial roll rate p_0, deg/s.
    #[arg(long, value_name = "DEGPS", allow_hyphen_values = true)]
    initial_roll_rate: Option<f64>,
    /// 6-DOF runs: initial yaw rate r_0, deg/s.
    #[arg(long, value_name = "DEGPS", allow_hyphen_values = true)]
    initial_yaw_rate: Option<f64>,
    /// 6-DOF runs: rolling-moment step MOMENT_NM@START_S, starboard down positive
    /// (repeatable; replaces the scenario's).
    #[arg(long = "roll-moment", value_name = "NM@S", allow_hyphen_values = true)]
    roll_moments: Vec<String>,
    /// 6-DOF runs: yawing-moment step MOMENT_NM@START_S, nose to starboard positive
    /// (repeatable; replaces the scenario's).
    #[arg(long = "yaw-moment", value_name = "NM@S", allow_hyphen_values = true)]
    yaw_moments: Vec<String>,
    /// 6-DOF runs: side-force step FORCE_N@START_S along body y, to starboard (repeatable;
    /// replaces the scenario's).
    #[arg(long = "side-force", value_name = "N@S", allow_hyphen_values = true)]
    side_forces: Vec<String>,
    /// 6-DOF runs: roll PID proportional gain K_p,phi, deg/deg.
    #[arg(long, allow_hyphen_values = true)]
    roll_kp: Option<f64>,
    /// 6-DOF runs: roll PID derivative gain K_d,phi, deg/(deg/s).
    #[arg(long, allow_hyphen_values = true)]
    roll_kd: Option<f64>,
    /// 6-DOF runs: roll PID integral gain K_i,phi, deg/(deg s).
    #[arg(long, allow_hyphen_values = true)]
    roll_ki: Option<f64>,
}

impl SixDofFlags {
    /// The flags given with their values as written, in the order above.
    pub fn given(&self) -> Vec<(&'static str, String)> {
        let num = |v: Option<f64>| v.map(|x| Num(x).to_string());
        let list = |v: &[String]| (!v.is_empty()).then(|| v.join(" "));
        let values = [
            ("--initial-roll", num(self.initial_roll)),
            ("--initial-yaw", num(self.initial_yaw)),
            ("--initial-roll-rate", num(self.initial_roll_rate)),
            ("--initial-yaw-rate", num(self.initial_yaw_rate)),
            ("--roll-moment", list(&self.roll_moments)),
            ("--yaw-moment", list(&self.yaw_moments)),
            ("--side-force", list(&self.side_forces)),
            ("--roll-kp", num(self.roll_kp)),
            ("--roll-kd", num(self.roll_kd)),
            ("--roll-ki", num(self.roll_ki)),
        ];
        values
            .into_iter()
            .filter_map(|(flag, v)| v.map(|v| (flag, v)))
            .collect()
    }

    /// The overrides, SI, each value inside the problem files' bounds (naming the flag).
    pub fn overrides(&self) -> Result<SixDofOverrides, CliError> {
        let deg =
            |flag, v, bound| super::bounded_flag(flag, v, bound).map(|v| v.map(f64::to_radians));
        let steps = |flag: &'static str, given: &[String], force: bool| {
            let (quantity, unit, bound) = if force {
                ("force", "FORCE_N", &b::SIDE_FORCE_N)
            } else {
                ("moment", "MOMENT_NM", &b::MOMENT_NM)
            };
            let list = given
                .iter()
                .map(|text| {
                    parse_at(flag, text, quantity, unit, bound)
                        .map(|(magnitude, start)| LateralStep { magnitude, start })
                })
                .collect::<Result<Vec<_>, _>>()?;
            Ok::<_, CliError>((!list.is_empty()).then_some(list))
        };
        Ok(SixDofOverrides {
            initial_roll: deg("--initial-roll", self.initial_roll, &b::ROLL_ANGLE_DEG)?,
            initial_yaw: deg("--initial-yaw", self.initial_yaw, &b::YAW_ANGLE_DEG)?,
            initial_roll_rate: deg(
                "--initial-roll-rate",
                self.initial_roll_rate,
                &b::ANGULAR_RATE_DEGPS,
            )?,
            initial_yaw_rate: deg(
                "--initial-yaw-rate",
                self.initial_yaw_rate,
                &b::ANGULAR_RATE_DEGPS,
            )?,
            roll_moments: steps("--roll-moment", &self.roll_moments, false)?,
            yaw_moments: steps("--yaw-moment", &self.yaw_moments, false)?,
            side_forces: steps("--side-force", &self.side_forces, true)?,
            roll_kp: super::bounded_flag("--roll-kp", self.roll_kp, &b::GAIN)?,
            roll_kd: super::bounded_flag("--roll-kd", self.roll_kd, &b::GAIN)?,
            roll_ki: super::bounded_flag("--roll-ki", self.roll_ki, &b::GAIN)?,
        })
    }
}
