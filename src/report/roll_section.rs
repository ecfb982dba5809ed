//! The text, tables and figures of the report's "Roll" section, laid out from a
//! [`RollReport`] (module [`super::roll`], which runs it).

use std::fmt::Write;

use super::ReportError;
use super::document::Document;
use super::fmt::{f, ts};
use super::roll::{HEADING, ReserveRow, RollCase, RollModeSummary, RollReport};
use super::tables::Columns;
use crate::figures::{
    RollOutcome, roll_elevators, roll_elevators_caption, roll_response, roll_response_caption,
};
use crate::six_dof::Sample6;

/// Below this damping ratio the conclusion calls a roll mode barely damped.
const LIGHT_DAMPING: f64 = 0.05;

/// "(2, 0.5, 1)": each gain to 4 decimals, trailing zeros dropped.
fn gains_text(g: &[f64; 3]) -> String {
    let one = |x: f64| {
        let s = format!("{x:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    format!("({}, {}, {})", one(g[0]), one(g[1]), one(g[2]))
}

/// The section: the set-up, K_φ, the two tables, the figures, the reserve and a conclusion.
pub fn roll_section(doc: &mut Document, r: &RollReport) -> Result<(), ReportError> {
    doc.heading(1, HEADING);
    let d = &r.design;
    doc.para(format!(
        "The towfish in six degrees of freedom (MODEL.md §11) at the {} placement (r_cx {} mm, x_g {} mm) and \
         the `{}` condition, with the {} pitch gains {} and the file's actuator: from trim, a {} N·m rolling-moment step \
         (starboard down; the first of `[tuning] roll_disturbances_nm`) at t = {} s, {} s in all. Settling: into |φ| ≤ {}° for the rest of the run, from the step.",
        r.configuration,
        f(d.r_cx * 1e3, 1),
        f(d.x_g * 1e3, 1),
        r.condition,
        r.configuration,
        gains_text(&r.pitch_gains),
        f(r.roll_moment_nm, 0),
        f(r.step_start_s, 0),
        f(r.horizon_s, 0),
        f(r.band_deg, 2),
    ));
    let k = r.stiffness_nm_per_rad;
    doc.para(format!(
        "Roll stiffness K_φ = z_g W + h_c f_cz = {} N·m/rad (z_g {} m, h_c {} m: the towing point above CB \
         pulling up acts as a pendulum){}.",
        f(k, 1),
        f(d.z_g, 3),
        f(d.h_c, 3),
        if k > 0.0 {
            format!(
                ": statically the {} N·m step heels the towfish by {}°",
                f(r.roll_moment_nm, 0),
                f((r.roll_moment_nm / k).to_degrees(), 3)
            )
        } else {
            ": nothing rights the towfish in roll".into()
        }
    ));
    doc.para(if !r.roll_authority {
        format!(
            "The elevators sit on the centreline (y_e = 0, `[elevators] lateral_offset_m`): a difference between δ_l \
             and δ_r makes no rolling moment, so they have **no roll authority** and only the paper's case (a) is shown{}.",
            if r.gains_not_run {
                " (the roll gains given are not run)"
            } else {
                ""
            }
        )
    } else {
        format!(
            "The elevators sit y_e = {} m either side of the centreline, so a difference between them rolls the towfish: \
             a roll PID δ_a = K_pφ(φ_d − φ) − K_dφ p + K_iφ ∫(φ_d − φ) dt sets them apart, δ_r = sat(δ_s + δ_a), \
             δ_l = sat(δ_s − δ_a). Case (a) has no roll control (the paper's: roll gains 0, both elevators follow the pitch command). {}",
            f(r.elevator_offset_m, 3),
            match r.cases.get(1) {
                Some(b) => format!("Case {} has the roll gains {}.", b.label, gains_text(&b.roll_gains)),
                None => "The design has no roll control: only case (a) is shown.".into(),
            }
        )
    });
    match &r.not_simulated {
        Some(why) => doc.para(format!("**Not simulated.** {why}.")),
        None => cases_part(doc, r)?,
    }
    reserve_part(doc, r);
    if r.not_simulated.is_none() {
        doc.para(conclusion(r));
    }
    Ok(())
}

/// The two tables and the two figures.
fn cases_part(doc: &mut Document, r: &RollReport) -> Result<(), ReportError> {
    let mode = |cell: fn(&RollModeSummary) -> f64| {
        move |c: &&RollCase| c.roll_mode.map_or("-".into(), |m| f(cell(&m), 3))
    };
    doc.table(
        Columns::<&RollCase>::new()
            .col("case", |c| c.label.clone())
            .col("roll gains (K_pφ, K_dφ, K_iφ)", |c| {
                gains_text(&c.roll_gains)
            })
            .col("roll ω_n [rad/s]", mode(|m| m.natural_frequency_radps))
            .col("ζ", mode(|m| m.damping_ratio))
            .col("ω_d [rad/s]", mode(|m| m.damped_frequency_radps))
            .col("max Re λ [1/s]", |c| f(c.max_real_per_s, 4))
            .col("stable", |c| if c.stable { "yes" } else { "no" }.into())
            .table(&r.cases),
    );
    doc.table(
        Columns::<&RollCase>::new()
            .col("case", |c| c.label.clone())
            .col("peak φ [deg]", |c| f(c.peak_heel_deg, 3))
            .col("final φ [deg]", |c| f(c.final_heel_deg, 3))
            .col("t_s [s]", |c| ts(c.settling_time_s))
            .col("RMS φ [deg]", |c| f(c.rms_heel_deg, 3))
            .col("max |δ_l − δ_r| [deg]", |c| {
                f(c.max_elevator_split_deg, 3)
            })
            .table(&r.cases),
    );
    let runs: Vec<(&str, &[Sample6])> = r
        .cases
        .iter()
        .map(|c| (c.label.as_str(), &c.samples[..]))
        .collect();
    let labels: Vec<&str> = runs.iter().map(|(l, _)| *l).collect();
    doc.figure(
        "roll_response.svg",
        roll_response(&runs)?,
        roll_response_caption(
            &r.cases
                .iter()
                .map(|c| RollOutcome {
                    label: &c.label,
                    final_heel_deg: c.final_heel_deg,
                    settled: c.settling_time_s.is_some(),
                    band_deg: r.band_deg,
                })
                .collect::<Vec<_>>(),
        ),
    );
    doc.figure(
        "roll_elevators.svg",
        roll_elevators(&runs)?,
        roll_elevators_caption(&labels),
    );
    Ok(())
}

/// "a" or "a–b" when they differ at `decimals`.
fn span(lo: f64, hi: f64, decimals: usize) -> String {
    let (a, b) = (f(lo, decimals), f(hi, decimals));
    if a == b { a } else { format!("{a}–{b}") }
}

/// The pitch capacity given up to the roll reserve, per condition.
fn reserve_part(doc: &mut Document, r: &RollReport) {
    let res = &r.reserve;
    let given: Vec<f64> = res.conditions.iter().map(|c| c.given_up_nm).collect();
    let share: Vec<f64> = res
        .conditions
        .iter()
        .map(|c| {
            if c.capacity_nm > 0.0 {
                100.0 * c.given_up_nm / c.capacity_nm
            } else {
                0.0
            }
        })
        .collect();
    let lo_hi = |v: &[f64]| {
        v.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(*x), hi.max(*x))
            })
    };
    let (g, s) = (lo_hi(&given), lo_hi(&share));
    let cost = format!(
        "{} N·m of pitch capacity per condition ({} %)",
        span(g.0, g.1, 1),
        span(s.0, s.1, 1)
    );
    doc.para(if res.reserve_deg > 0.0 {
        format!(
            "Each elevator keeps δ_a,res = {}° for roll (`[placement] roll_reserve_deg`), so the pitch capacity is \
             computed at δ_u − δ_a,res: the reserve gives up {cost}.",
            f(res.reserve_deg, 2)
        )
    } else {
        format!(
            "The problem keeps no roll reserve (δ_a,res = 0, the paper's case): each elevator's whole usable \
             deflection goes to pitch. A {}° reserve would give up {cost}.",
            f(res.shown_deg, 0)
        )
    });
    doc.table(
        Columns::<(&ReserveRow, &f64)>::new()
            .col("condition", |(c, _)| c.condition.clone())
            .col("M_e,max [N·m]", |(c, _)| f(c.capacity_nm, 3))
            .col("given up [N·m]", |(c, _)| f(c.given_up_nm, 3))
            .col("left for pitch [N·m]", |(c, _)| {
                f(c.capacity_nm - c.given_up_nm, 3)
            })
            .col("given up [%]", |(_, pct)| f(**pct, 1))
            .table(res.conditions.iter().zip(&share)),
    );
}

/// The section's conclusion from its numbers.
fn conclusion(r: &RollReport) -> String {
    let mut text = String::from("**Conclusion.**");
    if let Some(a) = r.cases.first() {
        let _ = write!(
            text,
            " Without roll control the heel peaks at {}° and is {}° at the end of the run (RMS {}°): only the \
             roll stiffness holds the {} N·m moment.",
            f(a.peak_heel_deg, 2),
            f(a.final_heel_deg, 2),
            f(a.rms_heel_deg, 2),
            f(r.roll_moment_nm, 0)
        );
        if let Some(m) = a.roll_mode.filter(|m| m.damping_ratio < LIGHT_DAMPING) {
            let _ = write!(
                text,
                " Its roll mode is barely damped (ζ = {} at {} rad/s): the towfish keeps rocking.",
                f(m.damping_ratio, 3),
                f(m.natural_frequency_radps, 3)
            );
        }
    }
    match r.cases.get(1) {
        Some(b) => {
            let _ = match b.settling_time_s {
                Some(t) => write!(
                    text,
                    " With roll gains {} the heel returns within ±{}° in {} s after the step (peak {}°, final {}°), \
                     the elevators at most {}° apart.",
                    gains_text(&b.roll_gains),
                    f(r.band_deg, 2),
                    f(t, 2),
                    f(b.peak_heel_deg, 2),
                    f(b.final_heel_deg, 3),
                    f(b.max_elevator_split_deg, 2)
                ),
                None => write!(
                    text,
                    " With roll gains {} the heel does not settle within ±{}° in {} s (final {}°).",
                    gains_text(&b.roll_gains),
                    f(r.band_deg, 2),
                    f(r.horizon_s, 0),
                    f(b.final_heel_deg, 3)
                ),
            };
        }
        None if !r.roll_authority => {
            text.push_str(" The elevators cannot change that: they have no roll authority.");
        }
        None => text.push_str(" No roll gains were run against it."),
    }
    for c in r.cases.iter().filter(|c| !c.stable) {
        let _ = write!(
            text,
            " The linearised loop of {} has an unstable mode, though (max Re λ = {} 1/s, e-folding in {} s){}.",
            c.label,
            f(c.max_real_per_s, 4),
            f(1.0 / c.max_real_per_s, 0),
            if 1.0 / c.max_real_per_s > r.horizon_s {
                ": slower than this run shows"
            } else {
                ""
            }
        );
    }
    text
}
