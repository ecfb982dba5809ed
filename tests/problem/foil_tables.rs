//! The foil tables of MODEL.md section 8: the NACA 0018 figures, lookup and inverse.

use towfish_opt::foil::{FoilTable, reynolds_number};

/// (u m/s, Re, α_s deg, C_L,u, M_e,max N·m) of MODEL.md §8's table: chord 0.125 m, n = 2,
/// s = 0.025 m², l_e = 1.7 m, ρ = 1024, ν = 1.19e-6, δ_max = 30°, 2-D section.
const SECTION: [(f64, f64, f64, f64, f64); 3] = [
    (1.2, 126_050.0, 9.0, 0.7377, 46.23),
    (1.5, 157_563.0, 10.0, 0.7911, 77.47),
    (2.0, 210_084.0, 11.0, 0.8321, 144.86),
];

fn capacity(u: f64, cl: f64) -> f64 {
    2.0 * 1.7 * 0.5 * 1024.0 * 0.025 * u * u * cl
}

#[test]
fn naca0018_section_reproduces_model_section_8() {
    let t = FoilTable::naca0018();
    for (u, re_want, stall_deg, cl_want, m_want) in SECTION {
        let re = reynolds_number(u, 0.125, 1.19e-6);
        assert!((re - re_want).abs() < 1.0, "Re {re}");
        let s = t.section(re);
        let st = s.stall().unwrap();
        let du = st.angle.min(30f64.to_radians());
        let cl = s.lift(du);
        println!(
            "u {u}: alpha_s {:.4} deg, CL {cl:.5}, M {:.3}",
            st.angle.to_degrees(),
            capacity(u, cl)
        );
        assert!((st.angle.to_degrees() - stall_deg).abs() < 1e-9);
        assert!((cl - cl_want).abs() < 5e-5, "{cl}");
        // To the printed digits; at 2.0 m/s this gives 144.855 (C_L 0.83212), which MODEL.md
        // prints as 144.86 with C_L 0.8321: 0.006 N·m covers that rounding.
        assert!(
            (capacity(u, cl) - m_want).abs() <= 6e-3,
            "{}",
            capacity(u, cl)
        );
    }
}

#[test]
fn finite_span_reproduces_model_section_8() {
    let t = FoilTable::naca0018().with_finite_span(3.2, 0.9).unwrap();
    for ((u, ..), (stall_deg, m_want)) in
        SECTION
            .iter()
            .zip([(13.93, 45.49), (15.03, 76.89), (15.97, 143.68)])
    {
        let s = t.section(reynolds_number(*u, 0.125, 1.19e-6));
        let st = s.stall().unwrap();
        let cl = s.lift(st.angle.min(30f64.to_radians()));
        println!(
            "u {u}: alpha_s {:.4} deg, M {:.3}",
            st.angle.to_degrees(),
            capacity(*u, cl)
        );
        assert!((st.angle.to_degrees() - stall_deg).abs() < 5e-3);
        assert!((capacity(*u, cl) - m_want).abs() <= 5.1e-3);
    }
}

/// A good two-block table, to be broken one way at a time (line numbers: the comment is 1,
/// the header 2, rows from 3).
const GOOD: &str = "# a small table\n\
reynolds,alpha_deg,cl,cd\n\
80000,-5,-0.4753,0.0192\n\
80000,0,0,0.0162\n\
80000,5,0.4753,0.0192\n\
80000,10,0.6248,0.0288\n\
160000,0,0,0.0128\n\
160000,5,0.5068,0.0153\n\
160000,10,0.7949,0.0238\n";

/// The message of parsing `text` as `t.csv`.
#[track_caller]
fn parse_error(text: &str) -> String {
    match FoilTable::parse(text, "t.csv") {
        Ok(t) => panic!("parsed: {t:?}\n{text}"),
        Err(e) => e.to_string(),
    }
}

/// `GOOD` with line `line` (1-based) replaced by `with` (several lines, or none).
fn good_with(line: usize, with: &str) -> String {
    let mut lines: Vec<&str> = GOOD.lines().collect();
    lines.splice(line - 1..line, with.lines());
    lines.join("\n") + "\n"
}

#[test]
fn the_small_table_is_good() {
    let t = FoilTable::parse(GOOD, "t.csv").unwrap();
    assert_eq!(t.blocks.len(), 2);
    assert_eq!((t.blocks[0].line, t.blocks[1].line), (3, 7));
    assert_eq!(
        t.blocks[0].alpha,
        [0.0, 5f64.to_radians(), 10f64.to_radians()]
    );
    // Spaces around fields and in the header, CRLF ends and blank lines are fine (blank lines
    // count: the blocks now start at lines 5 and 13).
    let loose = GOOD.replace(',', " , ").replace('\n', "\r\n\r\n");
    let l = FoilTable::parse(&loose, "t.csv").unwrap();
    assert_eq!((l.blocks[0].line, l.blocks[1].line), (5, 13));
    for (a, b) in l.blocks.iter().zip(&t.blocks) {
        assert_eq!(
            (a.reynolds, &a.alpha, &a.cl, &a.cd),
            (b.reynolds, &b.alpha, &b.cl, &b.cd)
        );
    }
}

#[test]
fn bad_foil_files_name_file_line_and_reason() {
    let header = "expected the header `reynolds,alpha_deg,cl,cd`";
    let cases: Vec<(String, String)> = vec![
        // Header missing (a data row first) or wrong.
        (good_with(2, ""), format!("t.csv:2: {header}, found `80000,-5,-0.4753,0.0192`")),
        (good_with(2, "reynolds,alpha,cl,cd"), format!("t.csv:2: {header}, found `reynolds,alpha,cl,cd`")),
        (good_with(2, "re,alpha_deg,cl,cd,cm"), format!("t.csv:2: {header}, found `re,alpha_deg,cl,cd,cm`")),
        // Fields: count, numbers.
        (good_with(5, "80000,5,0.4753"), "t.csv:5: expected 4 fields, found 3".into()),
        (good_with(5, "80000,5,0.4753,0.0192,1"), "t.csv:5: expected 4 fields, found 5".into()),
        (good_with(5, "80000,5,NaN,0.0192"), "t.csv:5: cl = `NaN`: not a finite number".into()),
        (good_with(5, "80000,5,0.4753,abc"), "t.csv:5: cd = `abc`: not a finite number".into()),
        (good_with(5, "80000,inf,0.4753,0.0192"), "t.csv:5: alpha_deg = `inf`: not a finite number".into()),
        (good_with(5, "8e4x,5,0.4753,0.0192"), "t.csv:5: reynolds = `8e4x`: not a finite number".into()),
        (good_with(5, "80000,,0.4753,0.0192"), "t.csv:5: alpha_deg = ``: not a finite number".into()),
        // Ranges.
        (good_with(5, "0,5,0.4753,0.0192"), "t.csv:5: reynolds = 0: must be > 0".into()),
        (good_with(3, "-80000,-5,-0.4753,0.0192"), "t.csv:3: reynolds = -80000: must be > 0".into()),
        (good_with(6, "80000,180.5,0.6248,0.0288"), "t.csv:6: alpha_deg = 180.5: must be within [-180, 180]".into()),
        (good_with(3, "80000,-181,-0.4753,0.0192"), "t.csv:3: alpha_deg = -181: must be within [-180, 180]".into()),
        (good_with(5, "80000,5,0.4753,-0.01"), "t.csv:5: cd = -0.01: must be >= 0".into()),
        // α ascending within a block.
        (good_with(6, "80000,3,0.6248,0.0288"), "t.csv:6: alpha_deg = 3: must be above the previous row's 5 (ascending within a block)".into()),
        (good_with(6, "80000,5,0.6248,0.0288"), "t.csv:6: alpha_deg = 5: must be above the previous row's 5 (ascending within a block)".into()),
        (good_with(5, "80000,3,0.2924,0.0172\n80000,2,0.1935,0.0167"), "t.csv:6: alpha_deg = 2: must be above the previous row's 3 (ascending within a block)".into()),
        // Blocks in ascending Re.
        (GOOD.replace("160000", "40000"), "t.csv:7: reynolds = 40000: blocks must come in ascending Reynolds number (after 80000)".into()),
        (good_with(9, "160000,10,0.7949,0.0238\n80000,12,0.4408,0.08"), "t.csv:10: reynolds = 80000: blocks must come in ascending Reynolds number (after 160000)".into()),
        // Blocks too short, not reaching 0, or only below it.
        (good_with(7, "120000,0,0,0.013\n160000,0,0,0.0128"), "t.csv:7: the block at Re = 120000 has 1 row; needs at least 2".into()),
        (good_with(9, "160000,10,0.7949,0.0238\n200000,0,0,0.012"), "t.csv:10: the block at Re = 200000 has 1 row; needs at least 2".into()),
        (good_with(9, "160000,10,0.7949,0.0238\n200000,-10,-0.8,0.024\n200000,-5,-0.5,0.015"), "t.csv:10: the block at Re = 200000 has no row with alpha_deg >= 0".into()),
        (good_with(7, "160000,3,0.3088,0.0137"), "t.csv:7: the block at Re = 160000 starts at alpha_deg = 3 > 0: it must reach 0 (or below)".into()),
        (good_with(4, "").replace("80000,5,0.4753,0.0192\n80000,10,0.6248,0.0288\n", "80000,0,0,0.0162\n"), "t.csv:3: the block at Re = 80000 has a single node at alpha_deg >= 0; needs at least 2".into()),
        // Nothing to read.
        (String::new(), "t.csv:0: no data (expected `reynolds,alpha_deg,cl,cd` rows)".into()),
        ("# only a comment\n\n   \n".into(), "t.csv:0: no data (expected `reynolds,alpha_deg,cl,cd` rows)".into()),
        ("# a header alone\nreynolds,alpha_deg,cl,cd\n".into(), "t.csv:0: no data rows".into()),
    ];
    let mut wrong = Vec::new();
    for (text, want) in &cases {
        let got = parse_error(text);
        if &got != want {
            wrong.push(format!("got  {got}\nwant {want}\n{text}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn a_folding_finite_span_names_its_block() {
    // The 160 000 block's C_L drops from 0.8 at 5° to 0.1 at 6°: with A = 0.3, e = 0.9,
    // α₃ = α + (180/π)·c_l/(π e A) goes 5° + 54.04° → 6° + 6.75°, so it folds there; the
    // 80 000 block's gentle C_L does not.
    let text = GOOD.replace("160000,10,0.7949,0.0238", "160000,6,0.1,0.03");
    let text = text.replace("160000,5,0.5068", "160000,5,0.8");
    let t = FoilTable::parse(&text, "t.csv").unwrap();
    let a3 = |a: f64, cl: f64| {
        a + 180.0 / std::f64::consts::PI * cl / (std::f64::consts::PI * 0.9 * 0.3)
    };
    let e = t.with_finite_span(0.3, 0.9).unwrap_err();
    assert_eq!((e.file.as_str(), e.line), ("t.csv", 7));
    assert_eq!(
        e.to_string(),
        format!(
            "t.csv:7: the finite-span transform (A = 0.3, e = 0.9) folds the block at Re = 160000: α₃ falls from {:.3}° to {:.3}° near α = 6.0°",
            a3(5.0, 0.8),
            a3(6.0, 0.1)
        )
    );
    // A level C_L (a plateau) folds nothing; a wide enough span folds nothing.
    assert!(t.with_finite_span(30.0, 0.9).is_ok());
    let level = GOOD.replace("80000,10,0.6248", "80000,10,0.4753");
    assert!(
        FoilTable::parse(&level, "t.csv")
            .unwrap()
            .with_finite_span(0.3, 0.9)
            .is_ok()
    );
    // The built-in table does not fold at the problem's A = 3.2.
    assert!(FoilTable::naca0018().with_finite_span(3.2, 0.9).is_ok());
}

#[test]
fn a_finite_span_needs_a_positive_aspect_ratio_and_efficiency() {
    let t = FoilTable::parse(GOOD, "t.csv").unwrap();
    for (a, e) in [
        (0.0, 0.9),
        (-3.2, 0.9),
        (f64::NAN, 0.9),
        (f64::INFINITY, 0.9),
        (3.2, 0.0),
        (3.2, -0.9),
        (3.2, f64::NAN),
    ] {
        let got = t.with_finite_span(a, e);
        let err = got
            .as_ref()
            .map_err(|e| e.to_string())
            .expect_err(&format!("A = {a}, e = {e}: {got:?}"));
        assert!(
            err.starts_with("t.csv:0: the finite-span transform needs"),
            "{err}"
        );
    }
}
