//! `towfish-opt tune-gains`: robust settling-time-optimal PID gains.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use towfish_opt::atomic::write_atomic;
use towfish_opt::model::Objective;
use towfish_opt::paths::OutputKind;
use towfish_opt::problem::with_gains;
use towfish_opt::tuning::{
    GainSetLabel, GainsReport, RollTuneReport, SeaGainSet, SeaTuning, TuneError, TuneReport,
    roll_progress_steps, tune_gains,
};

use super::args::{OutputArgs, ProblemArg, QuietArg, RunArgs};
use super::progress::Bar;
use super::table::Table;
use super::{CliError, Outcome, load_problem_text};
use towfish_opt::report::tables::{self, Column, Columns};

#[derive(Args, Debug)]
#[command(mut_arg("seed", |a| a.help("Seed of the particle swarm (default: the file's tuning.seed)")))]
pub struct TuneArgs {
    #[command(flatten)]
    problem: ProblemArg,
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    progress: QuietArg,
    #[command(flatten)]
    output: OutputArgs,
    /// What the gains minimise: the worst settling time after the disturbance steps, or the
    /// worst pitch RMS in the sea states (MODEL.md section 10), which also compares the paper's,
    /// the settling-tuned and the sea-tuned gains there (default: the file's tuning.objective).
    #[arg(long, value_enum)]
    objective: Option<ObjectiveArg>,
    /// Tune the roll gains too, after the pitch gains and with them held (MODEL.md section 11;
    /// default: the file's tuning.roll). Needs elevators.lateral_offset_m > 0.
    #[arg(long)]
    roll: bool,
    /// Write a copy of the problem file with the tuned gains in [controller] to FILE.
    #[arg(long, value_name = "FILE")]
    write_gains: Option<PathBuf>,
}

/// `--objective`: [`Objective`] as clap parses it.
#[derive(ValueEnum, Clone, Copy, Debug)]
enum ObjectiveArg {
    Settling,
    Sea,
}

impl From<ObjectiveArg> for Objective {
    fn from(o: ObjectiveArg) -> Self {
        match o {
            ObjectiveArg::Settling => Objective::Settling,
            ObjectiveArg::Sea => Objective::Sea,
        }
    }
}

pub fn run(a: TuneArgs) -> Result<Outcome, CliError> {
    let (p, text) = load_problem_text(&a.problem.path)?;
    if let Some(out) = &a.write_gains {
        super::refuse_overwriting_inputs(
            &a.problem.path,
            &p,
            "--write-gains",
            out,
            OutputKind::File,
        )?;
        // The copy must be a valid problem where it is written (a relative foil table is
        // looked up from there): find out before tuning, not after.
        edited_copy(&text, &p.controller, out)?;
    }
    let spec = p.tuning.as_ref().ok_or(CliError::NoTuning)?;
    let objective = a.objective.map_or(spec.objective, Objective::from);
    if objective == Objective::Sea && spec.sea.is_none() {
        // Refused before the settling search, not after it.
        return Err(TuneError::NoSeaSet.into());
    }
    let roll = a.roll || spec.roll.enabled;
    if roll {
        // Refused before the pitch search, not after it.
        towfish_opt::tuning::roll::roll_authority(&p)?;
    }
    let steps = towfish_opt::tuning::tune_progress_steps(&p, objective, false)
        + if roll { roll_progress_steps(spec) } else { 0 };
    let progress = Bar::new("tune-gains", steps, a.progress.quiet);
    let pool = super::thread_pool(a.run.threads)?;
    let report = pool.install(|| tune_gains(&p, a.run.seed, objective, false, roll, &progress))?;
    progress.0.finish_and_clear();
    if let Some(out) = &a.write_gains {
        let t = &report.tuned;
        let tuned = towfish_opt::model::Controller {
            kp: t.kp,
            kd: t.kd,
            ki: t.ki,
            ..p.controller.clone()
        };
        let edited = edited_copy(&text, &tuned, out)?;
        write_atomic(out, edited.as_bytes()).map_err(|source| CliError::Output {
            path: out.display().to_string(),
            source,
        })?;
    }
    super::emit(a.output.json, &report, || render(&report));
    // A sea answer that misses a constraint (no gains of the box meet them all) is a negative
    // answer, like tuned gains that leave a step unsettled.
    let sea_infeasible =
        report.objective == Objective::Sea && report.sea.as_ref().is_some_and(|s| !s.feasible);
    // So are roll gains that miss a constraint or leave a roll step unsettled.
    let roll_negative = report
        .roll
        .as_ref()
        .is_some_and(|r| !r.feasible || r.tuned.worst_settling_time_s.is_none());
    Ok(
        if report.tuned.worst_settling_time_s.is_some() && !sea_infeasible && !roll_negative {
            Outcome::Ok
        } else {
            Outcome::DesignInfeasible
        },
    )
}

/// The problem text with `c`'s gains, validated as a file at `out`.
fn edited_copy(
    text: &str,
    c: &towfish_opt::model::Controller,
    out: &std::path::Path,
) -> Result<String, CliError> {
    let base = out.parent().filter(|d| !d.as_os_str().is_empty());
    with_gains(text, c.kp, c.kd, c.ki, base).map_err(|e| CliError::BadFlag {
        flag: "--write-gains",
        value: out.display().to_string(),
        reason: e,
    })
}

fn render(r: &TuneReport) -> String {
    let t = &r.tuned;
    let mut out = format!(
        "Tuned gains: K_p = {:.4}, K_d = {:.4}, K_i = {:.4} (swarm seed {}, {} scenarios, {} candidates, {} simulations)\n",
        t.kp, t.kd, t.ki, r.seed, r.scenario_count, r.evaluations, r.simulations
    );
    out.push_str(&format!(
        "worst-case settling time: tuned {}, paper ({}, {}, {}) {}\n\n",
        worst(t),
        r.paper.kp,
        r.paper.kd,
        r.paper.ki,
        worst(&r.paper)
    ));
    let table = Table::from_data(tables::tuning_table(r));
    out.push_str(&table.render());
    if let Some(sea) = &r.sea {
        out.push_str(&render_sea(sea, r.objective));
    }
    if let Some(roll) = &r.roll {
        out.push_str(&render_roll(roll));
    }
    out
}

/// The roll tune: the held pitch gains, the file's (the paper's: no roll control) and the
/// tuned roll gains, then scenario by scenario.
fn render_roll(r: &RollTuneReport) -> String {
    let steps: Vec<String> = r.disturbances_nm.iter().map(|k| format!("{k:+}")).collect();
    let (p, t) = (&r.paper, &r.tuned);
    let mut out = format!(
        "\nRoll (MODEL.md §11), tuned after the pitch gains and with them held (K_p = {:.4}, K_d = {:.4}, K_i = {:.4}):\n\
         {} roll scenarios (designs × conditions × rolling moments {} N·m × actuators), swarm seed {}, {} candidates, {} simulations\n",
        r.pitch.kp,
        r.pitch.kd,
        r.pitch.ki,
        r.scenario_count,
        steps.join(", "),
        r.seed,
        r.evaluations,
        r.simulations,
    );
    let heel = |g: &towfish_opt::tuning::RollGainsReport| {
        let fin = g.scenarios.iter().map(|s| s.final_deviation_deg.abs());
        let peak = g.scenarios.iter().map(|s| s.peak_deviation_deg);
        (fin.fold(0.0, f64::max), peak.fold(0.0, f64::max))
    };
    let (p_final, p_peak) = heel(p);
    let paper = if p.controller().is_off() {
        "paper (no roll control)".to_string()
    } else {
        format!("file's ({}, {}, {})", p.kp, p.kd, p.ki)
    };
    out.push_str(&format!(
        "{paper}: worst roll settling time {}; heel at the horizon up to {p_final:.3}°, peak {p_peak:.3}°\n",
        worst_roll(p),
    ));
    out.push_str(&format!(
        "tuned: K_pφ = {:.4}, K_dφ = {:.4}, K_iφ = {:.4}: worst roll settling time {}; least roll-mode damping ratio {} (min {})\n",
        t.kp,
        t.kd,
        t.ki,
        worst_roll(t),
        opt(r.roll_mode_damping, 3),
        r.min_damping_ratio,
    ));
    if !r.feasible {
        out.push_str(
            "INFEASIBLE: no roll gains of the box meet every constraint; the tuned gains miss least:\n",
        );
        for v in &r.violations {
            out.push_str(&format!("  {v}\n"));
        }
    }
    let unstable: Vec<&str> = t
        .scenarios
        .iter()
        .filter(|s| s.stable == Some(false))
        .map(|s| s.scenario.as_str())
        .collect();
    if !r.loop_stable && !unstable.is_empty() {
        out.push_str(&format!(
            "note: roll_loop_stable = false: {} of {} linearised loops have an unstable mode other than roll (max Re λ > 0 below)\n",
            unstable.len(),
            t.scenarios.len()
        ));
    }
    out.push('\n');
    out.push_str(&Table::from_data(tables::roll_tuning_table(r)).render());
    out
}

fn worst_roll(g: &towfish_opt::tuning::RollGainsReport) -> String {
    worst_of(g.worst_settling_time_s, g.settled, g.scenarios.len())
}

/// Sea states a table of [`render_sea`] holds (4 columns each), to stay within ~150 columns.
const SEA_STATES_PER_TABLE: usize = 3;

/// The sea comparison: the gain sets' worst cases, then their worst per sea state.
fn render_sea(s: &SeaTuning, objective: Objective) -> String {
    let lengths = if s.cable_lengths_m.windows(2).all(|w| w[0] == w[1]) {
        s.cable_lengths_m
            .first()
            .map_or(String::new(), f64::to_string)
    } else {
        join_num(&s.cable_lengths_m)
    };
    let seeds: Vec<String> = s.check_seeds.iter().map(u64::to_string).collect();
    let name = objective.name();
    let mut out = format!(
        "\nSea states (MODEL.md §10): {} sea scenarios (designs × conditions × sea states × actuators) in {}\n\
         on {lengths} m of cable ({} segments); the sea gains {} t_s ≤ {} s. Answer ({name} objective): the {name} gains (*).\n\
         θ spec: spectral pitch RMS of the linearised loop (the sea search's measure); θ time, δ rate (RMS elevator rate)\n\
         and sat. (time saturated): the time-domain check, {} s runs analysed after their first {} s, seeds {}.\n",
        s.scenario_count,
        s.sea_states.join(", "),
        s.segments,
        if s.feasible { "keep" } else { "were to keep" },
        s.max_settling_s,
        s.check_horizon_s,
        s.check_warmup_s,
        seeds.join(", "),
    );
    if let Some(t) = &s.time_domain {
        out.push_str(&super::table::wrap(&t.sentence(), 100));
        out.push('\n');
    }
    if !s.feasible {
        out.push_str("INFEASIBLE: no gains of the box meet every sea constraint; the sea gains miss least:\n");
        for v in &s.violations {
            out.push_str(&format!("  {v}\n"));
        }
    }
    let gains = || Columns::<&SeaGainSet>::new().col("gains", move |g| label(g, objective));
    let worst = gains()
        .col("K_p", |g| format!("{:.4}", g.kp))
        .col("K_d", |g| format!("{:.4}", g.kd))
        .col("K_i", |g| format!("{:.4}", g.ki))
        .col("worst t_s [s]", |g| {
            g.worst_settling_time_s
                .map_or("not settled".into(), |t| format!("{t:.3}"))
        })
        .col("worst θ spec [deg]", |g| {
            format!("{:.4}", g.worst_spectral_pitch_rms_deg)
        })
        .col("worst θ time [deg]", |g| {
            opt(g.worst_check_pitch_rms_deg, 4)
        });
    out.push_str(&Table::from_data(worst.table(&s.gain_sets)).render());
    for (chunk, names) in s.sea_states.chunks(SEA_STATES_PER_TABLE).enumerate() {
        let mut columns = gains();
        for (k, n) in names.iter().enumerate() {
            let i = chunk * SEA_STATES_PER_TABLE + k;
            columns = columns.cols(Column::group(
                [
                    format!("{n} θ spec [deg]").as_str(),
                    &format!("{n} θ time [deg]"),
                    &format!("{n} δ rate [deg/s]"),
                    &format!("{n} sat. [s]"),
                ],
                move |g: &&SeaGainSet| match g.sea_states.get(i) {
                    Some(w) => [
                        format!("{:.4}", w.spectral_pitch_rms_deg),
                        opt(w.check_pitch_rms_deg, 4),
                        opt(w.check_elevator_rate_rms_degps, 3),
                        opt(w.check_saturated_time_s, 2),
                    ],
                    None => std::array::from_fn(|_| "-".into()),
                },
            ));
        }
        out.push('\n');
        out.push_str(&Table::from_data(columns.table(&s.gain_sets)).render());
    }
    out
}

/// A gain set's label, marked when it is the answer.
fn label(g: &SeaGainSet, objective: Objective) -> String {
    if g.label == GainSetLabel::from(objective) {
        format!("{} *", g.label.as_str())
    } else {
        g.label.as_str().to_string()
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("—".into(), |x| format!("{x:.digits$}"))
}

fn join_num(v: &[f64]) -> String {
    v.iter().map(f64::to_string).collect::<Vec<_>>().join(", ")
}

fn worst(g: &GainsReport) -> String {
    worst_of(g.worst_settling_time_s, g.settled, g.scenarios.len())
}

/// The worst settling time, or how many of `n` scenarios settle.
fn worst_of(worst: Option<f64>, settled: usize, n: usize) -> String {
    match worst {
        Some(t) => format!("{t:.3} s"),
        None => format!("not settled ({settled} of {n} settle)"),
    }
}
