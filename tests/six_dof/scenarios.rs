//! Six-degree-of-freedom scenarios (`mode = "6dof"`, MODEL.md section 11) in problem files: a
//! parsed scenario is the hand-built `SixDofSetup` to the bit, its keys are refused on other
//! modes and out of bounds, and kim2020's `c_roll20` answers with the step response and roll
//! mode measured here; runs are deterministic on any thread count, in order.

use crate::common;
use common::validation::{parsed, rejected_with};
use common::*;

use towfish_opt::analysis::{
    RunOptions, SIX_DOF_CSV_HEADER, SixDofRun, Stability6Summary, run_six_dof_scenario,
    run_six_dof_scenarios, six_dof_csv, six_dof_setup_of,
};
use towfish_opt::dynamics::{InitialState, MetricsSpec, SettlingStatus, SimSetup, TranslationMode};
use towfish_opt::model::{Lateral, LateralStep, RollController, SixDofSpec};
use towfish_opt::problem::{KIM2020_TOML, Problem};
use towfish_opt::six_dof::{
    LateralInitial, SixDofSetup, Wrench, analyse_stability6, simulate6, simulate6_metrics,
};

/// `p` with kim2020's lateral data as MODEL.md §11 gives it (y_e = 0.35 m, roll PID off).
fn with_lateral(mut p: Problem) -> Problem {
    p.lateral = Lateral::symmetric(&p.vehicle, &p.elevators, &p.water, p.tow.speed, 0.35);
    p
}

fn kim() -> Problem {
    with_lateral(kim2020())
}

/// kim2020 with one more scenario (`scenario[19] (lat)`, after its 19) of these keys.
fn with_scenario(keys: &str) -> String {
    format!("{KIM2020_TOML}\n[[scenario]]\nname = \"lat\"\n{keys}\n")
}

const LAT: &str = "scenario[19] (lat)";

fn opts(sample_interval: Option<f64>) -> RunOptions {
    RunOptions {
        band: 0.1_f64.to_radians(),
        sample_interval,
        integrator: Default::default(),
    }
}

/// The run `simulate` makes of c_roll20 on kim2020 with MODEL §11's lateral data.
fn c_roll20(p: &Problem) -> SixDofRun {
    run_six_dof_scenario(p, p.scenario("c_roll20").unwrap(), &opts(None)).unwrap()
}

#[test]
fn c_roll20_is_the_hand_built_setup_to_the_bit() {
    let p = kim();
    let s = p.scenario("c_roll20").expect("kim2020 has c_roll20");
    assert!(s.is_six_dof() && !s.is_pitch_plane() && s.mode() == TranslationMode::Free);
    let from_file = six_dof_setup_of(&p, s);
    let base = SimSetup::nominal(&p, p.design_at(0.05, 0.03))
        .with_mode(TranslationMode::Free)
        .with_initial(InitialState::Trim)
        .with_horizon(60.0);
    let hand = SixDofSetup::new(base, p.lateral.clone()).with_roll_moment(20.0, 1.0);
    assert_eq!(from_file, hand);
    assert_eq!(simulate6(&from_file).unwrap(), simulate6(&hand).unwrap());
}

#[test]
fn every_six_dof_key_reaches_the_setup_to_the_bit() {
    let text = with_scenario(
        "mode = \"6dof\"\npoint_x_m = 0.05\ncg_x_m = 0.03\nhorizon_s = 20.0\n\
         initial_roll_deg = 5.0\ninitial_yaw_deg = 10.0\ninitial_roll_rate_degps = 2.0\n\
         initial_yaw_rate_degps = -1.0\ninitial_sway_mps = 0.1\nroll_target_deg = 1.0\n\
         roll_kp = 2.0\nroll_kd = 0.5\nroll_ki = 1.0\n\
         roll_moments = [{ moment_nm = 20.0, start_s = 1.0 }, { moment_nm = -5.0, start_s = 4.0 }]\n\
         yaw_moments = [{ moment_nm = 3.0, start_s = 2.0 }]\n\
         side_forces = [{ force_n = -15.0, start_s = 3.0 }]",
    );
    let p = with_lateral(parsed(&text));
    let s = p.scenario("lat").unwrap();
    let step = |magnitude, start| LateralStep { magnitude, start };
    let want = SixDofSpec {
        initial_roll: 5f64.to_radians(),
        initial_yaw: 10f64.to_radians(),
        initial_roll_rate: 2f64.to_radians(),
        initial_yaw_rate: (-1f64).to_radians(),
        initial_sway: 0.1,
        roll_moments: vec![step(20.0, 1.0), step(-5.0, 4.0)],
        yaw_moments: vec![step(3.0, 2.0)],
        side_forces: vec![step(-15.0, 3.0)],
        roll_target: 1f64.to_radians(),
        roll_kp: Some(2.0),
        roll_kd: Some(0.5),
        roll_ki: Some(1.0),
    };
    assert_eq!(s.six_dof(), Some(&want));
    let from_file = six_dof_setup_of(&p, s);
    let base = SimSetup::nominal(&p, p.design_at(0.05, 0.03))
        .with_mode(TranslationMode::Free)
        .with_horizon(20.0);
    let wrench = |i: usize, v: f64| {
        let mut w = Wrench::zeros();
        w[i] = v;
        w
    };
    let mut hand = SixDofSetup::new(base, p.lateral.clone())
        .with_roll_gains(RollController {
            kp: 2.0,
            kd: 0.5,
            ki: 1.0,
        })
        .with_initial_lateral(LateralInitial {
            v: 0.1,
            p: 2f64.to_radians(),
            r: (-1f64).to_radians(),
            phi: 5f64.to_radians(),
            psi: 10f64.to_radians(),
        })
        .with_roll_moment(20.0, 1.0)
        .with_roll_moment(-5.0, 4.0)
        .with_load(wrench(5, 3.0), 2.0)
        .with_load(wrench(1, -15.0), 3.0);
    hand.roll_target = 1f64.to_radians();
    assert_eq!(from_file, hand);
    let (a, b) = (simulate6(&from_file).unwrap(), simulate6(&hand).unwrap());
    assert_eq!(a, b);
    // The loads reach the samples: K after 4 s is 20 − 5, N 3, Y −15.
    let last = a.samples.last().unwrap();
    assert_eq!(
        (last.load[3], last.load[5], last.load[1]),
        (15.0, 3.0, -15.0)
    );
    // The analysis' metrics are the library's on the same set-up.
    let run = run_six_dof_scenario(&p, s, &opts(None)).unwrap();
    let m = simulate6_metrics(
        &hand,
        &MetricsSpec {
            band: 0.1_f64.to_radians(),
            ..MetricsSpec::default()
        },
    )
    .unwrap();
    assert_eq!(run.roll.final_roll_deg, m.roll.final_angle.to_degrees());
    assert_eq!(run.roll.rms_deg, m.roll.rms_deviation.to_degrees());
    assert_eq!(
        run.final_right_elevator_deg,
        m.final_elevators[1].to_degrees()
    );
    assert_eq!((run.roll_kp, run.roll_kd, run.roll_ki), (2.0, 0.5, 1.0));
    assert_eq!(run.roll.target_deg, 1f64.to_radians().to_degrees());
}

#[test]
fn six_dof_keys_are_refused_on_other_modes_naming_the_key() {
    for (mode, key, value) in [
        ("", "initial_roll_deg", "5.0"),
        ("mode = \"free\"", "initial_yaw_deg", "5.0"),
        ("mode = \"heave\"", "initial_roll_rate_degps", "1.0"),
        ("", "initial_yaw_rate_degps", "1.0"),
        ("", "initial_sway_mps", "0.1"),
        ("", "roll_target_deg", "2.0"),
        ("", "roll_kp", "2.0"),
        ("", "roll_kd", "0.5"),
        ("", "roll_ki", "1.0"),
        ("", "roll_moments", "[{ moment_nm = 20.0, start_s = 1.0 }]"),
        ("", "yaw_moments", "[{ moment_nm = 20.0 }]"),
        ("", "side_forces", "[{ force_n = 5.0 }]"),
        (
            "mode = \"cable\"\nhorizon_s = 600.0",
            "initial_roll_deg",
            "5.0",
        ),
    ] {
        rejected_with(
            &with_scenario(&format!("{mode}\n{key} = {value}")),
            &format!("{LAT}.{key} = "),
            "only valid with mode = \"6dof\"",
        );
    }
}

#[test]
fn six_dof_values_are_checked_against_their_bounds() {
    let six = |keys: &str| with_scenario(&format!("mode = \"6dof\"\n{keys}"));
    for (keys, key, reason) in [
        (
            "initial_roll_deg = 95.0",
            "initial_roll_deg = 95",
            "must be in (-90, 90) deg",
        ),
        (
            "initial_yaw_deg = 400.0",
            "initial_yaw_deg = 400",
            "must be in [-360, 360] deg",
        ),
        (
            "initial_roll_rate_degps = 2e4",
            "initial_roll_rate_degps = 20000",
            "must be in [-10000, 10000] deg/s",
        ),
        (
            "initial_sway_mps = 60.0",
            "initial_sway_mps = 60",
            "must be in [-50, 50] m/s",
        ),
        (
            "roll_target_deg = 45.0",
            "roll_target_deg = 45",
            "must be in (-45, 45) deg",
        ),
        ("roll_kp = -1.0", "roll_kp = -1", "must be in [0, 10000]"),
        (
            "roll_moments = [{ moment_nm = 20.0, start_s = 60.0 }]",
            "roll_moments[0].start_s = 60",
            "must be in [0, horizon_s)",
        ),
        (
            "side_forces = [{ force_n = 2e8 }]",
            "side_forces[0].force_n = 2e8",
            "must be in [-1e8, 1e8] N",
        ),
        (
            "yaw_moments = [{ moment_nm = 1.0, start_s = -1.0 }]",
            "yaw_moments[0].start_s = -1",
            "must be in [0, horizon_s)",
        ),
    ] {
        rejected_with(&six(keys), &format!("{LAT}.{key}"), reason);
    }
    // An unknown key in a step table is a parse error naming it.
    let e = towfish_opt::problem::parse(
        &six("roll_moments = [{ moment_nm = 1.0, force_n = 2.0 }]"),
        "problem.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("unknown field `force_n`"), "{e}");
    // Tuning runs the pitch plane only.
    rejected_with(
        &kim2020_edited("[tuning]\n", "[tuning]\nmode = \"6dof\"\n"),
        "tuning.mode = \"6dof\"",
        "constant-tow-force modes only",
    );
}

#[test]
fn c_roll20_heels_and_rings_at_the_roll_mode() {
    let p = kim();
    let r = c_roll20(&p);
    let Stability6Summary::Linearised { stable, .. } = &r.stability else {
        panic!("c_roll20 linearises about its trim: {:?}", r.stability)
    };
    assert!(*stable);
    let mode = r.stability.roll_mode().expect("a roll mode");
    assert_close("roll ω_n", mode.natural_frequency_rad_per_s, 9.037, 1e-3);
    assert_close("roll ω_d", mode.damped_frequency_rad_per_s, 8.69, 5e-3);
    assert_close("roll ζ", mode.damping_ratio, 0.273, 1e-3);
    // The same mode as the library's linearisation of the hand-built set-up.
    let st = analyse_stability6(&six_dof_setup_of(&p, p.scenario("c_roll20").unwrap())).unwrap();
    assert_eq!(
        st.roll.unwrap().mode.natural_frequency,
        mode.natural_frequency_rad_per_s
    );
    // Without roll control only the tow's lever rights it: it overshoots to 3.3° and still
    // heels 2.5° at 60 s, outside the band.
    assert_close("final heel", r.roll.final_heel_deg, HEEL_DEG, 1e-6);
    assert_close("final roll", r.roll.final_roll_deg, HEEL_DEG, 1e-6);
    assert_close("peak", r.roll.peak_deviation_deg, PEAK_DEG, 1e-6);
    assert_eq!(r.roll.measured_from_s, 1.0);
    assert_eq!(r.roll.settling_status, SettlingStatus::NotSettled);
    assert!(r.roll.settling_time_s.is_none());
    // Both elevators follow the pitch command: the same final angle, the pitch plane's trim.
    assert_eq!(r.final_left_elevator_deg, r.final_right_elevator_deg);
    assert_eq!(r.metrics.settling_status, SettlingStatus::Settled);
    assert!(
        r.metrics.final_pitch_deg.abs() < 0.01,
        "{}",
        r.metrics.final_pitch_deg
    );
}

/// Measured: c_roll20's heel at 60 s and its peak |φ| (deg) with MODEL §11's lateral data.
const HEEL_DEG: f64 = 2.516_774_454;
const PEAK_DEG: f64 = 3.297_094_181;

#[test]
fn roll_gains_take_the_heel_out_of_c_roll20() {
    let p = kim();
    let mut s = p.scenario("c_roll20").unwrap().clone();
    let spec = s.six_dof_mut().unwrap();
    (spec.roll_kp, spec.roll_kd, spec.roll_ki) = (Some(2.0), Some(0.5), Some(1.0));
    let r = run_six_dof_scenario(&p, &s, &opts(None)).unwrap();
    assert_eq!(r.roll.settling_status, SettlingStatus::Settled);
    assert_close(
        "roll t_s",
        r.roll.settling_time_s.unwrap(),
        ROLL_SETTLING_S,
        1e-3,
    );
    assert!(r.roll.final_heel_deg < 0.1, "{}", r.roll.final_heel_deg);
    // The elevators differ by twice the roll command that holds the moment.
    assert!(r.final_left_elevator_deg - r.final_right_elevator_deg > 0.1);
}

/// Measured: c_roll20's roll settling time into 0.1° after the step with roll gains (2, 0.5,
/// 1), s.
const ROLL_SETTLING_S: f64 = 21.836_856;

#[test]
fn six_dof_runs_are_in_order_and_the_same_on_any_thread_count() {
    let p = kim();
    let c = p.scenario("c_roll20").unwrap().clone();
    let mut other = c.clone();
    other.name = "c_roll_minus10".into();
    other.horizon = 20.0;
    other.six_dof_mut().unwrap().roll_moments[0].magnitude = -10.0;
    let list = vec![other, c];
    let run = |threads| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| run_six_dof_scenarios(&p, &list, &opts(Some(0.1))))
            .into_iter()
            .map(Result::unwrap)
            .collect::<Vec<_>>()
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one, two);
    assert_eq!(one[0].header.name, "c_roll_minus10");
    assert_eq!(one[1].header.name, "c_roll20");
    assert!(one[0].roll.final_roll_deg < 0.0 && one[1].roll.final_roll_deg > 0.0);
    let csv = six_dof_csv(&one);
    assert_eq!(csv, six_dof_csv(&two));
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], SIX_DOF_CSV_HEADER);
    assert_eq!(lines.len(), 1 + 201 + 601, "header, 20 s and 60 s at 0.1 s");
    let columns = SIX_DOF_CSV_HEADER.split(',').count();
    assert_eq!(columns, 23);
    assert!(lines.iter().all(|l| l.split(',').count() == columns));
    assert!(
        lines[1].starts_with("c_roll_minus10,0.0000,"),
        "{}",
        lines[1]
    );
}
