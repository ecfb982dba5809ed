//! Bad input through the binary: implausible files and flags, mass matrices that are not
//! positive definite after the flags' overrides, and problem files too large to read — exit 2
//! with a message naming the key or flag, nothing on stdout.

use crate::common;
use common::validation::exits_2 as bad_input;
use common::*;

#[test]
fn implausible_file_values_exit_2_naming_key_and_bound() {
    let text = kim2020_edited("speed_mps = 1.5 ", "speed_mps = 1e300 ")
        .replacen("count = 2", "count = 99999999999", 1)
        .replacen("[-0.15, 0.15]", "[-0.15, 0.15, 99.0]", 1);
    let (_d, path) = temp_problem(&text);
    bad_input(
        &["place", path.to_str().unwrap()],
        &[
            "tow.speed_mps = 1e300: must be in [0.1, 50] m/s",
            "elevators.count = 99999999999: must be in [1, 100]",
            "placement.point_x_range_m = [-0.15, 0.15, 99]: must be [lo, hi] (2 numbers), got 3",
        ],
    );
}

#[test]
fn gain_flags_share_the_files_bound() {
    for flag in ["--kp", "--kd", "--ki"] {
        bad_input(
            &[
                "simulate",
                "--scenario",
                "c_dist50",
                "--horizon",
                "10",
                flag,
                "1e12",
            ],
            &[&format!("{flag} = 1e12: must be in [0, 10000]")],
        );
    }
    bad_input(
        &["simulate", "--scenario", "c_dist50", "--xg", "1e308"],
        &["--xg = 1e308: must be in [-100, 100] m"],
    );
}

#[test]
fn xg_override_in_heave_mode_with_a_singular_mass_matrix_exits_2_naming_xg() {
    bad_input(
        &[
            "simulate",
            "--scenario",
            "c_dist50",
            "--xg",
            "2",
            "--mode",
            "heave",
        ],
        &[
            "--xg = 2: scenario c_dist50: mass matrix not positive definite in heave mode",
            "I_y - M_qdot = 453.7016",
        ],
    );
    // Held mode integrates I_y − M_q̇ alone: the same CG runs.
    let out = cli(&[
        "simulate",
        "--scenario",
        "c_dist50",
        "--xg",
        "2",
        "--horizon",
        "1",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}

#[test]
fn mode_override_names_mode_when_the_file_put_the_cg_there() {
    let text = kim2020_edited(
        "cg_x_m = 0.03\nhorizon_s = 1500.0",
        "cg_x_m = 2.0\nhorizon_s = 1500.0",
    );
    let (_d, path) = temp_problem(&text);
    bad_input(
        &[
            "simulate",
            path.to_str().unwrap(),
            "--scenario",
            "c",
            "--mode",
            "free",
        ],
        &["--mode = free: scenario c: mass matrix not positive definite in free mode"],
    );
}

#[cfg(unix)]
#[test]
fn dev_zero_as_problem_is_refused_after_16_mib() {
    bad_input(&["place", "/dev/zero"], &["/dev/zero: larger than 16 MiB"]);
}

#[test]
fn place_positions_and_simulate_disturbances_are_bounded_like_file_keys() {
    bad_input(
        &["place", "--rcx", "1e300"],
        &["--rcx = 1e300: must be in [-100, 100] m"],
    );
    bad_input(
        &["place", "--xg", "-1e5"],
        &["--xg = -100000: must be in [-100, 100] m"],
    );
    bad_input(
        &["simulate", "--scenario", "c", "--disturbance", "1e20@0"],
        &["--disturbance = 1e20@0: moment must be in [-1e15, 1e15] N·m"],
    );
    bad_input(
        &["simulate", "--scenario", "c", "--disturbance", "50@1e300"],
        &["--disturbance = 50@1e300: start must be in [0, 1e6] s"],
    );
}

#[test]
fn a_bad_tow_force_is_reported_once_on_its_own_key() {
    let text = kim2020_edited("force_forward_n = 115.0", "force_forward_n = 2e8");
    let (_d, path) = temp_problem(&text);
    let out = cli(&["place", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("tow.force_forward_n = 2e8: must be in [0, 1e8] N"),
        "{err}"
    );
    assert!(!err.contains("speed-squared"), "{err}");
}

#[test]
fn a_csv_through_a_dangling_link_lands_on_the_link_target() {
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join("out.csv");
    let target = dir.path().join("target.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let out = cli(&[
        "simulate",
        "--scenario",
        "c",
        "--horizon",
        "1",
        "--csv",
        link.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    let text = std::fs::read_to_string(&target).unwrap();
    assert!(text.starts_with("scenario,t_s,"), "{text}");
    assert_eq!(
        text.lines().count(),
        1 + 11,
        "header + 11 samples at 0.1 s over 1 s"
    );
}

#[test]
fn write_gains_checks_the_copy_where_it_will_be_read_before_tuning() {
    // A problem naming its foil table relatively; the copy must resolve it from its own place.
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/problems/foils/naca0018.csv"),
        dir.path().join("t.csv"),
    )
    .unwrap();
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/problems/kim2020-naca0018.toml"
    ))
    .unwrap()
    .replace("foil = \"naca0018\"", "foil = \"t.csv\"");
    let problem = dir.path().join("p.toml");
    std::fs::write(&problem, text).unwrap();
    // Elsewhere the copy's `t.csv` does not exist: refused at once (exit 2), nothing written.
    let other = tempfile::tempdir().unwrap();
    let away = other.path().join("tuned.toml");
    let out = cli(&[
        "tune-gains",
        problem.to_str().unwrap(),
        "--quiet",
        "--write-gains",
        away.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("cannot read"), "{}", stderr(&out));
    assert!(!away.exists());
    assert!(
        stdout(&out).is_empty(),
        "refused before tuning: {}",
        stdout(&out)
    );
    // Beside the problem it is written and is a valid problem there.
    let beside = dir.path().join("tuned.toml");
    let out = cli(&[
        "tune-gains",
        problem.to_str().unwrap(),
        "--quiet",
        "--write-gains",
        beside.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let tuned = towfish_opt::problem::load(&beside).unwrap();
    assert!(tuned.controller.kp > 3.0, "{}", tuned.controller.kp);
}
