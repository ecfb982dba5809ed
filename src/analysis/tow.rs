//! `tow`: the quasi-static tow cable (MODEL.md section 9) at the envelope's speeds (or given
//! ones) and cable lengths, the cable length for a target depth, or the speed for a depth at a
//! given length; and the tow chart (depth against cable out, per speed) the report draws.

use serde::Serialize;

use crate::cable::{
    Cable, CableError, CablePoint, LengthForDepth, SpeedForDepth, TowedCable, length_for_depth,
    speed_for_depth,
};
use crate::model::ForwardForceRule;
use crate::problem::bounds::SPEED_MPS;
use crate::problem::{Problem, forward_force_at};

/// What `tow` is asked: speeds (empty: the envelope's), cable lengths (empty: the cable's
/// `length_m`) and a target depth. With a depth and no lengths the length is solved for; with
/// a depth, lengths and no speeds the speed. Asked nothing, it answers each envelope condition
/// at its own cable (its `cable_length_m` or `depth_m`, else the cable's `length_m`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TowRequest {
    pub speeds: Vec<f64>,
    pub lengths: Vec<f64>,
    pub depth: Option<f64>,
}

/// Why `tow` could not answer (the request, not the cable).
#[derive(Debug, thiserror::Error)]
pub enum TowError {
    #[error("the problem has no [cable] table: tow needs the cable (MODEL.md section 9)")]
    NoCable,
    #[error("no cable length: give --length or [cable] length_m (or --depth to solve for it)")]
    NoLength,
    #[error(
        "--speed, --length and --depth together are over-determined: give two of them (the \
         speed follows from a length and a depth)"
    )]
    OverDetermined,
    #[error("--length = {length}: is more than the winch holds ([cable] max_length_m = {max} m)")]
    BeyondWinch { length: f64, max: f64 },
    #[error(transparent)]
    Cable(#[from] CableError),
}

/// What was solved for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Solved {
    /// Speed and length given: the depth.
    Depth,
    /// Speed and depth given: the cable length.
    Length,
    /// Length and depth given: the speed.
    Speed,
}

/// How one point came out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TowStatus {
    Ok,
    /// The depth needs more cable than the winch holds (the point shows the full winch).
    BeyondMaxLength,
    /// Deeper than the length tows at the slowest speed (the point shows that speed).
    TooDeep,
    /// Shallower than the length tows at the fastest speed (the point shows that speed).
    TooShallow,
    /// The top tension exceeds the breaking load.
    Overloaded,
}

impl TowStatus {
    /// The status as `--json` and `--csv` write it (one spelling for both).
    pub fn as_str(self) -> &'static str {
        match self {
            TowStatus::Ok => "ok",
            TowStatus::BeyondMaxLength => "beyond_max_length",
            TowStatus::TooDeep => "too_deep",
            TowStatus::TooShallow => "too_shallow",
            TowStatus::Overloaded => "overloaded",
        }
    }
}

/// The cable at one speed and length, as `tow` prints it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TowPoint {
    /// Envelope conditions at this speed and tow force (empty for a speed of its own).
    pub conditions: Vec<String>,
    pub speed_mps: f64,
    pub force_forward_n: f64,
    pub force_up_n: f64,
    /// Cable out (unstretched), m.
    pub length_m: f64,
    /// Towfish below the ship's tow point, m.
    pub depth_m: f64,
    /// Ship's tow point ahead of the towfish, m.
    pub layback_m: f64,
    pub top_tension_n: f64,
    /// Cable angle above the horizontal at the ship, deg.
    pub top_angle_deg: f64,
    pub towfish_tension_n: f64,
    /// Cable angle above the horizontal at the towfish, deg.
    pub towfish_angle_deg: f64,
    /// φ_c, deg.
    pub critical_angle_deg: f64,
    /// ∫ T/EA ds, m (0 when inextensible).
    pub stretch_m: f64,
    /// Breaking load / top tension (the tension is largest at the ship: dT/ds > 0).
    pub safety_factor: Option<f64>,
    pub status: TowStatus,
    /// Why a point is not `ok`, in words.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// The cable as the report and `--json` describe it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CableSummary {
    pub diameter_m: f64,
    pub weight_in_water_npm: f64,
    pub normal_drag_coefficient: f64,
    pub tangential_drag_coefficient: f64,
    pub axial_stiffness_n: Option<f64>,
    pub length_m: Option<f64>,
    pub max_length_m: Option<f64>,
    pub breaking_load_n: Option<f64>,
}

impl CableSummary {
    pub fn of(c: &Cable) -> Self {
        Self {
            diameter_m: c.diameter,
            weight_in_water_npm: c.weight_in_water,
            normal_drag_coefficient: c.normal_drag_coefficient,
            tangential_drag_coefficient: c.tangential_drag_coefficient,
            axial_stiffness_n: c.axial_stiffness,
            length_m: c.length,
            max_length_m: c.max_length,
            breaking_load_n: c.breaking_load,
        }
    }
}

/// Everything `tow` answers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TowReport {
    pub problem: String,
    pub title: String,
    pub cable: CableSummary,
    pub solved: Solved,
    pub target_depth_m: Option<f64>,
    pub points: Vec<TowPoint>,
}

impl TowReport {
    /// Whether every point is `ok`.
    pub fn all_ok(&self) -> bool {
        self.points.iter().all(|p| p.status == TowStatus::Ok)
    }
}

/// A towing speed with the towfish force that goes with it.
#[derive(Debug, Clone, PartialEq)]
pub struct TowSpeed {
    pub conditions: Vec<String>,
    pub speed: f64,
    pub f_cx: f64,
    pub f_cz: f64,
}

impl TowSpeed {
    /// The cable of `p` towed at this speed.
    pub fn towed(&self, p: &Problem, cable: &Cable) -> TowedCable {
        TowedCable::new(cable, self.speed, p.water.density, self.f_cx, self.f_cz)
    }
}

/// The envelope's distinct (speed, tow force) pairs, slowest first, each with the conditions
/// that share it.
pub fn envelope_speeds(p: &Problem) -> Vec<TowSpeed> {
    group_conditions(p, |_| Some(0.0))
        .into_iter()
        .map(|(s, _)| s)
        .collect()
}

/// The envelope's conditions that have a cable (MODEL.md §9), grouped by speed, tow force and
/// cable length (slowest first, then shortest): what `tow` prints when asked nothing.
pub fn envelope_cables(p: &Problem) -> Vec<(TowSpeed, f64)> {
    group_conditions(p, |c| c.cable.map(|k| k.length))
}

/// The envelope's conditions with a `length(c)` (the others left out), grouped by speed, tow
/// force and that length, slowest first, then shortest.
fn group_conditions(
    p: &Problem,
    length: impl Fn(&crate::model::OperatingCondition) -> Option<f64>,
) -> Vec<(TowSpeed, f64)> {
    let mut out: Vec<(TowSpeed, f64)> = Vec::new();
    for c in &p.envelope {
        let Some(l) = length(c) else { continue };
        match out
            .iter_mut()
            .find(|(s, sl)| s.speed == c.speed && s.f_cx == c.f_cx && s.f_cz == c.f_cz && *sl == l)
        {
            Some((s, _)) => s.conditions.push(c.name.clone()),
            None => out.push((
                TowSpeed {
                    conditions: vec![c.name.clone()],
                    speed: c.speed,
                    f_cx: c.f_cx,
                    f_cz: c.f_cz,
                },
                l,
            )),
        }
    }
    out.sort_by(|a, b| a.0.speed.total_cmp(&b.0.speed).then(a.1.total_cmp(&b.1)));
    out
}

/// The towfish force at speed `u`: an envelope condition's at that speed, else
/// [`speed_by_rule`].
pub fn speed_at(p: &Problem, u: f64) -> TowSpeed {
    envelope_speeds(p)
        .into_iter()
        .find(|s| s.speed == u)
        .unwrap_or_else(|| speed_by_rule(p, u))
}

/// The towfish force at speed `u` by the tow's speed-squared rule (f_cx = f_cx,0 (u/u₀)²,
/// f_cz = f_cz,0): continuous in u, so the speed search uses it.
pub fn speed_by_rule(p: &Problem, u: f64) -> TowSpeed {
    TowSpeed {
        conditions: Vec::new(),
        speed: u,
        f_cx: forward_force_at(ForwardForceRule::SpeedSquared, &p.tow, u),
        f_cz: p.tow.f_cz,
    }
}

/// Run `tow` on a problem.
pub fn tow(p: &Problem, req: &TowRequest) -> Result<TowReport, TowError> {
    let cable = p.cable.as_ref().ok_or(TowError::NoCable)?;
    let speeds = || -> Vec<TowSpeed> {
        if req.speeds.is_empty() {
            envelope_speeds(p)
        } else {
            req.speeds.iter().map(|&u| speed_at(p, u)).collect()
        }
    };
    if let (Some(max), Some(&l)) = (
        cable.max_length,
        req.lengths.iter().find(|&&l| Some(l) > cable.max_length),
    ) {
        return Err(TowError::BeyondWinch { length: l, max });
    }
    let lengths = || -> Result<Vec<f64>, TowError> {
        if req.lengths.is_empty() {
            cable.length.map(|l| vec![l]).ok_or(TowError::NoLength)
        } else {
            Ok(req.lengths.clone())
        }
    };
    let mut points = Vec::new();
    let solved = match (req.depth, req.speeds.is_empty(), req.lengths.is_empty()) {
        (None, true, true) => {
            // The envelope as the problem gives it: each condition at its own cable length.
            let rows = envelope_cables(p);
            if rows.is_empty() {
                return Err(TowError::NoLength);
            }
            for (s, l) in rows {
                let towed = s.towed(p, cable);
                let top = towed.at_length(l)?;
                points.push(point(&s, &towed, cable, &top, TowStatus::Ok, None));
            }
            Solved::Depth
        }
        (None, ..) => {
            let lengths = lengths()?;
            let mut sorted = lengths.clone();
            sorted.sort_by(f64::total_cmp);
            for s in speeds() {
                let towed = s.towed(p, cable);
                let tops = towed.at_lengths(&sorted)?;
                for &l in &lengths {
                    let top = tops[sorted.iter().position(|&x| x == l).expect("sorted copy")];
                    points.push(point(&s, &towed, cable, &top, TowStatus::Ok, None));
                }
            }
            Solved::Depth
        }
        (Some(depth), _, true) => {
            for s in speeds() {
                let towed = s.towed(p, cable);
                let answer = length_for_depth(cable, &towed, depth)?;
                points.push(match answer {
                    LengthForDepth::Reached(top) => {
                        point(&s, &towed, cable, &top, TowStatus::Ok, None)
                    }
                    LengthForDepth::BeyondMaxLength { at_max, .. } => {
                        let why = answer.why_not(s.speed, cable.max_length.is_some());
                        let note = why.map(|w| format!("{depth} m {w}"));
                        point(&s, &towed, cable, &at_max, TowStatus::BeyondMaxLength, note)
                    }
                });
            }
            Solved::Length
        }
        (Some(depth), true, false) => {
            let (lo, hi) = (SPEED_MPS.lo, SPEED_MPS.hi);
            for l in lengths()? {
                let at = |u: f64| speed_by_rule(p, u);
                let towed_at = |u: f64| at(u).towed(p, cable);
                let answer = speed_for_depth(towed_at, l, depth, (lo, hi))?;
                let note = answer.why_not(l).map(|w| format!("{depth} m {w}"));
                let (speed, top, status) = match answer {
                    SpeedForDepth::Reached { speed, top } => (speed, top, TowStatus::Ok),
                    SpeedForDepth::TooDeep { slowest, top } => (slowest, top, TowStatus::TooDeep),
                    SpeedForDepth::TooShallow { fastest, top } => {
                        (fastest, top, TowStatus::TooShallow)
                    }
                };
                let s = at(speed);
                points.push(point(&s, &s.towed(p, cable), cable, &top, status, note));
            }
            Solved::Speed
        }
        (Some(_), false, false) => return Err(TowError::OverDetermined),
    };
    Ok(TowReport {
        problem: p.name.clone(),
        title: p.title.clone(),
        cable: CableSummary::of(cable),
        solved,
        target_depth_m: req.depth,
        points,
    })
}

/// One printed point from the cable's top at `top`.
fn point(
    s: &TowSpeed,
    towed: &TowedCable,
    cable: &Cable,
    top: &CablePoint,
    status: TowStatus,
    note: Option<String>,
) -> TowPoint {
    let bottom = towed.towfish_end();
    let safety_factor = cable.safety_factor(top.tension);
    let (status, note) = match safety_factor {
        Some(sf) if sf < 1.0 && status == TowStatus::Ok => (
            TowStatus::Overloaded,
            Some(format!(
                "top tension {:.0} N exceeds the breaking load {:.0} N",
                top.tension,
                cable.breaking_load.unwrap_or(f64::NAN)
            )),
        ),
        _ => (status, note),
    };
    TowPoint {
        conditions: s.conditions.clone(),
        speed_mps: s.speed,
        force_forward_n: s.f_cx,
        force_up_n: s.f_cz,
        length_m: top.arc_length,
        depth_m: top.depth,
        layback_m: top.layback,
        top_tension_n: top.tension,
        top_angle_deg: top.angle.to_degrees(),
        towfish_tension_n: bottom.tension,
        towfish_angle_deg: bottom.angle.to_degrees(),
        critical_angle_deg: towed.critical_angle().to_degrees(),
        stretch_m: top.stretch,
        safety_factor,
        status,
        note,
    }
}

/// The cable length for a depth at one speed: reached (m), or beyond the winch (its length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LengthForDepthAt {
    Reached(f64),
    Beyond(f64),
}

/// The cable length that tows at `depth` (m) at speed `s`.
pub fn length_for_depth_at(
    p: &Problem,
    s: &TowSpeed,
    depth: f64,
) -> Result<LengthForDepthAt, TowError> {
    let cable = p.cable.as_ref().ok_or(TowError::NoCable)?;
    Ok(match length_for_depth(cable, &s.towed(p, cable), depth)? {
        LengthForDepth::Reached(top) => LengthForDepthAt::Reached(top.arc_length),
        LengthForDepth::BeyondMaxLength { max_length, .. } => LengthForDepthAt::Beyond(max_length),
    })
}

/// One speed's curve of the tow chart: the cable's top at each length.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartCurve {
    pub speed: TowSpeed,
    pub tops: Vec<CablePoint>,
}

/// The tow chart: for each of `speeds`, the cable's top at each of `lengths` (ascending).
pub fn tow_chart(
    p: &Problem,
    cable: &Cable,
    speeds: &[TowSpeed],
    lengths: &[f64],
) -> Result<Vec<ChartCurve>, CableError> {
    speeds
        .iter()
        .map(|s| {
            Ok(ChartCurve {
                speed: s.clone(),
                tops: s.towed(p, cable).at_lengths(lengths)?,
            })
        })
        .collect()
}

/// The tow points as CSV, units in the header (conditions joined by `;`).
pub fn tow_csv(r: &TowReport) -> String {
    use std::fmt::Write;
    let mut out = String::from(
        "conditions,speed_mps,force_forward_n,force_up_n,length_m,depth_m,layback_m,\
         top_tension_n,top_angle_deg,towfish_tension_n,towfish_angle_deg,critical_angle_deg,\
         stretch_m,safety_factor,status\n",
    );
    for p in &r.points {
        let _ = writeln!(
            out,
            "{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.4},{:.6},{:.4},{:.6},{:.6},{:.6},{},{}",
            csv_field(&p.conditions.join(";")),
            p.speed_mps,
            p.force_forward_n,
            p.force_up_n,
            p.length_m,
            p.depth_m,
            p.layback_m,
            p.top_tension_n,
            p.top_angle_deg,
            p.towfish_tension_n,
            p.towfish_angle_deg,
            p.critical_angle_deg,
            p.stretch_m,
            p.safety_factor.map_or(String::new(), |s| format!("{s:.4}")),
            p.status.as_str(),
        );
    }
    out
}

/// A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}
