//! `towfish-opt map`: the dynamic design map over the placement box as a table, a character
//! map, JSON or CSV.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use towfish_opt::design_map::{
    DEFAULT_GRID, DesignMap, Grid, GridError, MAX_GRID, MapError, MapGains, MapMetric, MapOptions,
    MapPoint, PointStatus, design_map, resolve_gains, status_name, validate_gains,
};
use towfish_opt::paths::OutputKind;

use super::args::{OutputArgs, ProblemArg, QuietArg, RunArgs};
use super::progress::Bar;
use super::table::Table;
use super::{CliError, Outcome, load_problem};
use towfish_opt::report::tables::Columns;

#[derive(Args, Debug)]
#[command(
    mut_arg("problem", |a| a.help(
        "Problem file (TOML) with a [tuning]; the built-in paper problem (kim2020) when omitted"
    )),
    mut_arg("seed", |a| a.help(
        "Seed of the gain tuning (with --gains tuned; default: the file's tuning.seed)"
    )),
    mut_arg("threads", |a| a.help(
        "Worker threads (default: all cores). The map is the same for any number"
    )),
    mut_arg("json", |a| a.help(
        "Print one JSON document (every point) instead of the tables and the character map"
    ))
)]
pub struct MapArgs {
    #[command(flatten)]
    problem: ProblemArg,
    /// Points per axis of the grid over the placement box (2 to 401).
    #[arg(long, default_value_t = DEFAULT_GRID, allow_negative_numbers = true, value_parser = super::whole_number::<usize, 0>)]
    grid: usize,
    /// Gains of every run: the file's [controller] ("paper"), tune-gains' answer ("tuned", the
    /// tune runs first), or "KP,KD,KI".
    #[arg(long, default_value = "tuned", value_name = "paper|tuned|KP,KD,KI")]
    gains: String,
    /// What a point shows: the worst settling time after the tuning set's steps, or the worst
    /// spectral pitch RMS in the tuning sea states (MODEL.md section 10).
    #[arg(long, value_enum, default_value_t = MetricArg::Settling)]
    metric: MetricArg,
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    progress: QuietArg,
    #[command(flatten)]
    output: OutputArgs,
    /// Also write every point as CSV to FILE (atomically).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
}

/// `--metric` as clap parses it.
#[derive(ValueEnum, Clone, Copy, Debug)]
enum MetricArg {
    Settling,
    PitchRms,
}

impl From<MetricArg> for MapMetric {
    fn from(m: MetricArg) -> Self {
        match m {
            MetricArg::Settling => MapMetric::Settling,
            MetricArg::PitchRms => MapMetric::PitchRms,
        }
    }
}

/// `--gains`: paper, tuned or three comma-separated numbers.
fn parse_gains(text: &str) -> Result<MapGains, CliError> {
    let bad = |reason: &str| CliError::BadFlag {
        flag: "--gains",
        value: text.to_string(),
        reason: reason.to_string(),
    };
    match text.trim() {
        "paper" => Ok(MapGains::Paper),
        "tuned" => Ok(MapGains::Tuned),
        list => {
            let v: Vec<f64> = list
                .split(',')
                .map(|s| s.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| bad("must be paper, tuned or KP,KD,KI (three numbers)"))?;
            match v[..] {
                [kp, kd, ki] => Ok(MapGains::Given([kp, kd, ki])),
                _ => Err(bad("must be paper, tuned or KP,KD,KI (three numbers)")),
            }
        }
    }
}

/// A grid size outside 2 to [`MAX_GRID`] given with `flag` (`--grid`, `--map-grid`).
pub fn grid_flag(flag: &'static str, n: usize) -> CliError {
    CliError::BadFlag {
        flag,
        value: n.to_string(),
        reason: format!("must be at least 2 and at most {MAX_GRID} points per axis"),
    }
}

pub fn run(a: MapArgs) -> Result<Outcome, CliError> {
    let p = load_problem(&a.problem.path)?;
    if let Some(csv) = &a.csv {
        super::refuse_overwriting_inputs(&a.problem.path, &p, "--csv", csv, OutputKind::File)?;
    }
    let gains = parse_gains(&a.gains)?;
    let spec = p.tuning.as_ref().ok_or(CliError::NoTuning)?;
    let opts = MapOptions {
        grid: a.grid,
        metric: a.metric.into(),
    };
    // Bad grids, gains, seeds and a missing sea set are refused before any tune runs.
    match Grid::new(&p.placement, opts.grid) {
        Err(GridError::Size { n }) => return Err(grid_flag("--grid", n)),
        Err(e) => return Err(MapError::from(e).into()),
        Ok(_) => {}
    }
    if let MapGains::Given(g) = gains {
        validate_gains(&g)?;
    }
    if a.run.seed.is_some() && gains != MapGains::Tuned {
        return Err(CliError::BadFlag {
            flag: "--seed",
            value: format!("{:?}", a.run.seed.unwrap_or_default()),
            reason: "seeds the tune: only with --gains tuned".into(),
        });
    }
    if let Some(csv) = &a.csv {
        let dir = csv.parent().filter(|d| !d.as_os_str().is_empty());
        if dir.is_some_and(|d| !d.is_dir()) {
            return Err(CliError::BadFlag {
                flag: "--csv",
                value: csv.display().to_string(),
                reason: "its directory does not exist".into(),
            });
        }
    }
    if opts.metric == MapMetric::PitchRms && spec.sea.is_none() {
        return Err(MapError::NoSeaSet.into());
    }
    let tune_steps = match gains {
        MapGains::Tuned => towfish_opt::tuning::tune_progress_steps(&p, spec.objective, false),
        _ => 0,
    };
    let bar = Bar::new("map", tune_steps + opts.grid as u64, a.progress.quiet);
    let offset = Offset {
        inner: &bar,
        offset: tune_steps,
    };
    let pool = super::thread_pool(a.run.threads)?;
    let map = pool.install(|| {
        let (g, source) = resolve_gains(&p, gains, a.run.seed, &bar)?;
        design_map(&p, &opts, g, source, &offset)
    })?;
    bar.0.finish_and_clear();
    if let Some(path) = &a.csv {
        towfish_opt::atomic::write_atomic(path, towfish_opt::design_map::map_csv(&map).as_bytes())
            .map_err(|source| CliError::Output {
                path: path.display().to_string(),
                source,
            })?;
    }
    super::emit(a.output.json, &map, || render(&map));
    let c = &map.counts;
    if c.ok == 0 && c.unsettled == 0 && c.failed > 0 {
        // Every point that was simulated failed: the integrator's failure, not an answer.
        return Ok(Outcome::SolverFailure);
    }
    Ok(if map.best.is_some() {
        Outcome::Ok
    } else {
        Outcome::DesignInfeasible
    })
}

/// The map's row steps after the tune's on one bar.
struct Offset<'a> {
    inner: &'a Bar,
    offset: u64,
}

impl towfish_opt::tuning::Progress for Offset<'_> {
    fn step(&self, phase: &'static str, step: u64, best: f64) {
        self.inner.step(phase, self.offset + step, best);
    }
}

/// "1.234" or the status in a cell.
fn value_cell(q: &MapPoint) -> String {
    match (q.status, q.value) {
        (PointStatus::Ok, Some(v)) => format!("{v:.3}"),
        (s, _) => status_name(s).to_string(),
    }
}

/// One character per point: 0–9 the decile of its value among the ok points' (`edges` the
/// nine inner decile edges, ascending), `·` infeasible, `u` unsettled, `h` unholdable, `!`
/// failed.
fn glyph(q: &MapPoint, edges: &[f64]) -> char {
    match (q.status, q.value) {
        (PointStatus::Ok, Some(v)) => {
            let d = edges.iter().filter(|&&e| v > e).count() as u32;
            char::from_digit(d.min(9), 10).unwrap_or('9')
        }
        (PointStatus::Unsettled, _) => 'u',
        (PointStatus::Unholdable, _) => 'h',
        (PointStatus::Failed, _) | (PointStatus::Ok, None) => '!',
        (PointStatus::Infeasible, _) => '·',
    }
}

/// The nine inner decile edges of `values` (nearest rank), ascending; empty without values.
fn decile_edges(values: &mut [f64]) -> Vec<f64> {
    values.sort_by(f64::total_cmp);
    if values.is_empty() {
        return Vec::new();
    }
    (1..10)
        .map(|k| values[(k * values.len() / 10).min(values.len() - 1)])
        .collect()
}

fn render(m: &DesignMap) -> String {
    let what = match m.metric {
        MapMetric::Settling => "worst settling time t_s [s]",
        MapMetric::PitchRms => "worst spectral pitch RMS [deg]",
    };
    let n = m.grid;
    let (r0, r1) = (m.r_cx_m[0], m.r_cx_m[n - 1]);
    let (x0, x1) = (m.x_g_m[0], m.x_g_m[n - 1]);
    let c = &m.counts;
    let mut out = format!(
        "Dynamic design map of {}: {what}, gains {} (K_p {:.4}, K_d {:.4}, K_i {:.4})\n\
         grid {n} x {n} over r_cx {r0} to {r1} m, x_g {x0} to {x1} m; {} scenarios per point ({}); {} runs\n\
         points: {} ok, {} unsettled, {} infeasible (static margin < 0), {} unholdable, {} failed\n\n",
        m.problem,
        m.gains_source,
        m.gains[0],
        m.gains[1],
        m.gains[2],
        m.scenarios.len(),
        m.scenarios.join(", "),
        m.runs,
        c.ok,
        c.unsettled,
        c.infeasible,
        c.unholdable,
        c.failed,
    );
    let mut rows = Vec::new();
    if let Some(b) = &m.best {
        rows.push(("best point", b));
    }
    rows.push(("max margin", &m.max_margin));
    let columns = Columns::<(&str, &MapPoint)>::new()
        .col("placement", |(label, _)| label.to_string())
        .col("r_cx [m]", |(_, q)| format!("{:.5}", q.r_cx_m))
        .col("x_g [m]", |(_, q)| format!("{:.5}", q.x_g_m))
        .col("margin [N·m]", |(_, q)| format!("{:.2}", q.margin_nm))
        .col(what, |(_, q)| value_cell(q))
        .col("worst in", |(_, q)| {
            q.failure
                .clone()
                .or_else(|| q.scenario.clone())
                .unwrap_or_default()
        });
    out.push_str(&Table::from_data(columns.table(rows)).render());
    let mut values: Vec<f64> = m.points.iter().filter_map(|q| q.value).collect();
    let edges = decile_edges(&mut values);
    out.push_str(&format!(
        "\nMap: rows x_g {x1} (top) to {x0} m, columns r_cx {r0} to {r1} m; 0-9 the decile of the value among the ok points"
    ));
    match (values.first(), values.last()) {
        (Some(lo), Some(hi)) => out.push_str(&format!(
            " ({lo:.3} to {hi:.3} {}; deciles {})",
            m.unit,
            edges
                .iter()
                .map(|e| format!("{e:.3}"))
                .collect::<Vec<_>>()
                .join(", ")
        )),
        _ => out.push_str(" (no point has one)"),
    }
    out.push_str("; · infeasible, u unsettled, h unholdable, ! failed\n");
    for j in (0..n).rev() {
        let line: String = (0..n)
            .map(|i| glyph(&m.points[j * n + i], &edges))
            .collect();
        out.push_str(&line);
        out.push('\n');
    }
    out
}
