//! Bad input through the binary: implausible files and flags, mass matrices that are not
//! positive definite after the flags' overrides, and problem files too large to read — exit 2
//! with a message naming the key or flag, nothing on stdout.

mod common;
use common::*;

/// Run the binary; assert exit 2, every `needle` in stderr, no stdout.
#[track_caller]
fn bad_input(args: &[&str], needles: &[&str]) {
    let out = cli(args);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for needle in needles {
        assert!(err.contains(needle), "{args:?}: want `{needle}` in: {err}");
    }
    assert!(stdout(&out).is_empty(), "{args:?}: {}", stdout(&out));
}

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
    assert_ne!(out.status.code(), Some(2), "{}", stderr(&out));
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
