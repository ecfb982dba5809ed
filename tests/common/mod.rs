//! Shared fixtures for the integration tests and benches: the paper's problem, edited copies
//! of its file, the binary, its Table 3 designs, and the reference trajectories of MODEL.md
//! ("reference/", copied to tests/data).
#![allow(dead_code)]

pub mod batch_setups;
pub mod dop853;
pub mod random_setup;
pub mod reference_solution;
pub mod rng;
pub mod svg;
pub mod tow;
pub mod validation;

use std::path::PathBuf;
use std::process::{Command, Output};

use towfish_opt::problem::{KIM2020_TOML, Problem, kim2020 as builtin_kim2020};

/// The paper's problem (built in).
pub fn kim2020() -> Problem {
    builtin_kim2020()
}

/// The paper's vehicle with the NACA 0018 foil table (problems/kim2020-naca0018.toml).
pub fn kim2020_naca0018() -> Problem {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("problems/kim2020-naca0018.toml");
    towfish_opt::problem::load(&path).expect("problems/kim2020-naca0018.toml loads")
}

/// The paper's problem file text with one substring replaced (must occur).
pub fn kim2020_edited(from: &str, to: &str) -> String {
    assert!(
        KIM2020_TOML.contains(from),
        "fixture edit: {from:?} not in kim2020.toml"
    );
    KIM2020_TOML.replacen(from, to, 1)
}

/// The paper's problem file text without its `[requirements]` (its last table) and without the
/// cable's breaking load (which only its safety-factor requirement needs): the file as it was
/// before `design`, for tests of other tables that edit it freely.
pub fn kim2020_bare() -> String {
    let cut = KIM2020_TOML
        .find("\n# What a survey towfish must achieve")
        .expect("kim2020.toml ends with [requirements]");
    let text = KIM2020_TOML[..cut].to_string() + "\n";
    let line = text
        .lines()
        .find(|l| l.starts_with("breaking_load_n ="))
        .expect("kim2020.toml has a breaking load");
    text.replacen(&format!("{line}\n"), "", 1)
}

/// [`kim2020_bare`] with one substring replaced (must occur).
pub fn bare_edited(from: &str, to: &str) -> String {
    let text = kim2020_bare();
    assert!(
        text.contains(from),
        "fixture edit: {from:?} not in kim2020.toml"
    );
    text.replacen(from, to, 1)
}

/// kim2020 without a sea set: no [[sea_state]]s, no cable scenarios, no sea keys in [tuning].
pub fn kim2020_without_sea() -> String {
    let cut = KIM2020_TOML
        .find("# Sea states at the ship")
        .expect("kim2020.toml has sea states");
    let mut text = KIM2020_TOML[..cut].to_string();
    for key in [
        "sea_states = [\"ss3\", \"ss4\"]\n",
        "max_settling_s = 5.0\n",
        "check_horizon_s = 400.0\n",
    ] {
        assert!(text.contains(key), "fixture edit: {key:?}");
        text = text.replacen(key, "", 1);
    }
    text
}

/// Write `text` to a fresh temporary file and return its directory guard and path.
pub fn temp_problem(text: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("problem.toml");
    std::fs::write(&path, text).expect("write problem");
    (dir, path)
}

/// Run the built binary.
pub fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_towfish-opt"))
        .args(args)
        .output()
        .expect("run towfish-opt")
}

/// Run `towfish-opt report PROBLEM --out OUT`.
pub fn report_into(problem: &std::path::Path, out: &std::path::Path) -> Output {
    cli(&[
        "report",
        problem.to_str().expect("utf-8 path"),
        "--out",
        out.to_str().expect("utf-8 path"),
    ])
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// |a − b| ≤ tol, with a message.
#[track_caller]
pub fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} ± {tol}"
    );
}

use towfish_opt::dynamics::{SimSetup, Trajectory};
use towfish_opt::model::{Actuator, Controller};

/// The built-in paper problem.
pub fn paper() -> Problem {
    builtin_kim2020()
}

/// Held mode, paper gains, zero initial state, 60 s at 0.01 s, at (r_cx, x_g) in m.
pub fn setup_at(r_cx: f64, x_g: f64) -> SimSetup {
    let p = paper();
    SimSetup::nominal(&p, p.design_at(r_cx, x_g))
}

/// Table 3 (c): r_cx = 0.05 m, x_g = 0.03 m.
pub fn case_c() -> SimSetup {
    setup_at(0.05, 0.03)
}

/// Table 3 (f): r_cx = 0.08 m, x_g = −0.04 m.
pub fn case_f() -> SimSetup {
    setup_at(0.08, -0.04)
}

/// MODEL.md section 7: r_cx,max at CG = CB.
pub const RCX_MAX: f64 = 0.14128;

/// The reference files of tests/data.
pub const REFERENCE_NAMES: [&str; 7] = [
    "c_dist50",
    "f_dist50",
    "a_rcxmax",
    "f_dist50_long",
    "c_dist50_heave",
    "h_free",
    "c_actuator",
];

/// The setup of each reference file (MODEL.md, end), sampled like the file.
pub fn reference_setup(name: &str) -> SimSetup {
    let s = match name {
        "c_dist50" => case_c().with_disturbance(50.0, 0.0),
        "f_dist50" => case_f().with_disturbance(50.0, 0.0),
        "a_rcxmax" => setup_at(RCX_MAX, 0.0),
        "f_dist50_long" => case_f().with_disturbance(50.0, 0.0).with_horizon(1500.0),
        "c_dist50_heave" => case_c()
            .with_disturbance(50.0, 0.0)
            .with_mode(towfish_opt::dynamics::TranslationMode::Heave),
        "h_free" => setup_at(-0.04, -0.03).with_mode(towfish_opt::dynamics::TranslationMode::Free),
        "c_actuator" => case_c()
            .with_disturbance(50.0, 5.0)
            .with_controller(Controller {
                kp: 20.0,
                kd: 6.0,
                ki: 0.5,
                anti_windup: false,
            })
            .with_actuator(Actuator {
                time_constant: Some(0.05),
                rate_limit: Some(20f64.to_radians()),
            }),
        other => panic!("no reference setup {other}"),
    };
    let interval = if name == "f_dist50_long" { 1.0 } else { 0.1 };
    s.with_output_interval(interval)
}

/// One reference row: t_s, u_mps, w_mps, q_degps, theta_deg, delta_deg.
pub type Row = [f64; 6];

/// Reads `tests/data/<name>.csv`.
pub fn reference(name: &str) -> Vec<Row> {
    let path = format!("{}/tests/data/{name}.csv", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3], v[4], v[5]]
        })
        .collect()
}

/// Largest differences against a reference at matching times:
/// (|Δu| m/s, |Δw| m/s, |Δq| deg/s, |Δθ| deg, |Δδ| deg).
pub fn max_errors(traj: &Trajectory, rows: &[Row]) -> [f64; 5] {
    assert_eq!(traj.samples.len(), rows.len(), "sample count");
    let mut e = [0.0f64; 5];
    for (s, r) in traj.samples.iter().zip(rows) {
        assert!((s.t - r[0]).abs() < 1e-9, "time {} vs {}", s.t, r[0]);
        let d = [
            s.u - r[1],
            s.w - r[2],
            s.q.to_degrees() - r[3],
            s.theta.to_degrees() - r[4],
            s.delta.to_degrees() - r[5],
        ];
        for (ei, di) in e.iter_mut().zip(d) {
            *ei = ei.max(di.abs());
        }
    }
    e
}
