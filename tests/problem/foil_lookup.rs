//! Foil table lookup (MODEL.md section 8) against interpolation done by hand from the CSV rows,
//! the inverse of C_L on its pre-stall branch, and the stall of random tables.
//!
//! The lookup at (α, Re), written out: take the blocks Re_lo ≤ Re < Re_hi that bracket Re
//! (the first/last block alone outside the table's range); in each, between the rows α_i ≤ α ≤
//! α_{i+1}, y(α) = y_i + (α − α_i)/(α_{i+1} − α_i)·(y_{i+1} − y_i); then
//! y = y_lo + w·(y_hi − y_lo) with w = (log10 Re − log10 Re_lo)/(log10 Re_hi − log10 Re_lo).
//! C_L is odd in α and C_D even, from the rows with α ≥ 0.

use crate::common;

use common::rng::SplitMix64;
use towfish_opt::foil::{FoilTable, Section};

/// One row of a block, as in the file: α deg, c_l, c_d.
type Row = (f64, f64, f64);

/// y at `x` on the row pair (x0, y0), (x1, y1).
fn lerp(x0: f64, y0: f64, x1: f64, y1: f64, x: f64) -> f64 {
    y0 + (x - x0) / (x1 - x0) * (y1 - y0)
}

/// The log10 Re blend of the two blocks' values.
fn blend(re: f64, re_lo: f64, y_lo: f64, re_hi: f64, y_hi: f64) -> f64 {
    let w = (re.log10() - re_lo.log10()) / (re_hi.log10() - re_lo.log10());
    y_lo + w * (y_hi - y_lo)
}

#[track_caller]
fn close(what: &str, got: f64, want: f64) {
    assert!(
        (got - want).abs() <= 1e-13,
        "{what}: got {got}, want {want} (diff {:e})",
        got - want
    );
}

fn naca(re: f64) -> Section {
    FoilTable::naca0018().section(re)
}

/// Two rows of one block, as in the file: (Re, [(α deg, c_l, c_d) below α, … above α]).
type Rows2 = (f64, [Row; 2]);

/// (C_L, C_D) at `a` degrees and `re` by the formula at the top of this file, from the rows
/// around `a` of the two bracketing blocks.
fn by_hand(re: f64, (re_lo, lo): Rows2, (re_hi, hi): Rows2, a: f64) -> (f64, f64) {
    let at =
        |[(a0, l0, d0), (a1, l1, d1)]: [Row; 2]| (lerp(a0, l0, a1, l1, a), lerp(a0, d0, a1, d1, a));
    let ((l_lo, d_lo), (l_hi, d_hi)) = (at(lo), at(hi));
    (
        blend(re, re_lo, l_lo, re_hi, l_hi),
        blend(re, re_lo, d_lo, re_hi, d_hi),
    )
}

/// The section's C_L and C_D at `a` degrees against `want`.
#[track_caller]
fn check(s: &Section, a: f64, (cl, cd): (f64, f64)) {
    close(
        &format!("C_L({a}°, Re {})", s.reynolds),
        s.lift(a.to_radians()),
        cl,
    );
    close(
        &format!("C_D({a}°, Re {})", s.reynolds),
        s.drag(a.to_radians()),
        cd,
    );
}

#[test]
fn lookup_between_blocks_matches_hand_interpolation() {
    // Re 1e5 between the 80 000 and 160 000 blocks, α 4.5° between the 4° and 5° rows.
    let want = by_hand(
        1e5,
        (8e4, [(4.0, 0.388, 0.0181), (5.0, 0.4753, 0.0192)]),
        (1.6e5, [(4.0, 0.4114, 0.0144), (5.0, 0.5068, 0.0153)]),
        4.5,
    );
    check(&naca(1e5), 4.5, want);
    // By hand: w = log10(1e5/8e4)/log10(2) = 0.321928; C_L = 0.43165 + w·(0.4591 − 0.43165).
    assert!((want.0 - 0.440487).abs() < 1e-6, "{want:?}");

    // Re 2.5e5 between 160 000 and 360 000, α 11.6° (rows at 11° and 12°).
    let want = by_hand(
        2.5e5,
        (1.6e5, [(11.0, 0.7852, 0.0262), (12.0, 0.7488, 0.0288)]),
        (3.6e5, [(11.0, 0.9249, 0.0213), (12.0, 0.9279, 0.0235)]),
        11.6,
    );
    check(&naca(2.5e5), 11.6, want);

    // The kim2020 speed 1.2 m/s (Re 126 050) at α 0.3° (rows 0° and 1° at 80 000 and 160 000).
    let re = 1.2 * 0.125 / 1.19e-6;
    let want = by_hand(
        re,
        (8e4, [(0.0, 0.0, 0.0162), (1.0, 0.0889, 0.0163)]),
        (1.6e5, [(0.0, 0.0, 0.0128), (1.0, 0.11, 0.0129)]),
        0.3,
    );
    check(&naca(re), 0.3, want);
}

#[test]
fn lookup_on_the_union_of_two_node_sets() {
    // The 80 000 block has rows at 12° and 14° only, the 160 000 block one at 13° as well,
    // so the section at 1e5 has a node at 13° where the 80 000 block is itself interpolated.
    let s = naca(1e5);
    let has = |deg: f64| s.alpha.iter().any(|&x| x == deg.to_radians());
    assert!(has(12.0) && has(13.0) && has(14.0));
    let lo = (8e4, [(12.0, 0.4408, 0.08), (14.0, 0.2256, 0.158)]);
    for a in [12.5, 13.0, 13.5, 13.9] {
        let hi = if a <= 13.0 {
            [(12.0, 0.7488, 0.0288), (13.0, 0.6923, 0.077)]
        } else {
            [(13.0, 0.6923, 0.077), (14.0, 0.6237, 0.158)]
        };
        check(&s, a, by_hand(1e5, lo, (1.6e5, hi), a));
    }
}

#[test]
fn lookup_clamps_below_the_first_block() {
    // Below 1e4 the 1e4 block alone:
    //   10000,4,-0.0368,0.041 10000,5,-0.0577,0.0425
    let t = FoilTable::naca0018();
    for re in [5e3, 1e4, 1.0] {
        let s = t.section(re);
        assert_eq!(s.alpha, t.blocks[0].alpha, "Re {re}");
        assert_eq!(
            (&s.cl, &s.cd),
            (&t.blocks[0].cl, &t.blocks[0].cd),
            "Re {re}"
        );
        close(
            "C_L(4.5°)",
            s.lift(4.5f64.to_radians()),
            lerp(4.0, -0.0368, 5.0, -0.0577, 4.5),
        );
        close(
            "C_D(4.5°)",
            s.drag(4.5f64.to_radians()),
            lerp(4.0, 0.041, 5.0, 0.0425, 4.5),
        );
    }
    // C_L is negative from 1° to 12° there: no stall, and the message names the Re asked for.
    let e = t.section(5e3).stall().unwrap_err();
    assert_eq!(
        e.to_string(),
        "at Re = 5000 C_L does not rise from 0 to a stall (C_L = -0.0045 at α = 1.0°)"
    );
    assert!(
        t.section(1e4)
            .stall()
            .unwrap_err()
            .to_string()
            .contains("Re = 10000 ")
    );
    // Just above 1e4 the blend with 2e4 (10000,1,-0.0045 and 20000,1,0.0607) is still negative
    // at 1°; by 1.05e4 it is +9e-5 there and falls after it: a stall at 1°.
    let cl1 = |re: f64| blend(re, 1e4, -0.0045, 2e4, 0.0607);
    assert!(cl1(1.02e4) < 0.0 && t.section(1.02e4).stall().is_err());
    let st = t.section(1.05e4).stall().unwrap();
    assert!(cl1(1.05e4) > 0.0 && st.angle == 1f64.to_radians());
    close("C_L(1°, 1.05e4)", st.lift, cl1(1.05e4));
}

#[test]
fn lookup_clamps_above_the_last_block() {
    // Above 5e6 the 5e6 block alone:
    //   5e+06,15,1.3004,0.0185 5e+06,16,1.3067,0.0203 5e+06,17,1.3038,0.0223
    let t = FoilTable::naca0018();
    let last = t.blocks.last().unwrap();
    assert_eq!(last.reynolds, 5e6);
    for re in [5e6, 1e7, 1e12] {
        let s = t.section(re);
        assert_eq!(
            (&s.alpha, &s.cl, &s.cd),
            (&last.alpha, &last.cl, &last.cd),
            "Re {re}"
        );
        close(
            "C_L(15.5°)",
            s.lift(15.5f64.to_radians()),
            lerp(15.0, 1.3004, 16.0, 1.3067, 15.5),
        );
        close(
            "C_D(15.5°)",
            s.drag(15.5f64.to_radians()),
            lerp(15.0, 0.0185, 16.0, 0.0203, 15.5),
        );
        let st = s.stall().unwrap();
        assert_eq!((st.angle, st.lift), (16f64.to_radians(), 1.3067));
    }
}

#[test]
fn lookup_at_a_block_is_the_block() {
    let t = FoilTable::naca0018();
    for b in &t.blocks {
        let s = t.section(b.reynolds);
        assert_eq!(
            (&s.alpha, &s.cl, &s.cd),
            (&b.alpha, &b.cl, &b.cd),
            "Re {}",
            b.reynolds
        );
    }
}

#[test]
fn negative_alpha_is_odd_in_lift_even_in_drag() {
    // C_L(−4.5°) = −C_L(4.5°) from the α ≥ 0 rows (the file's −4°, −5° rows agree here anyway).
    let s = naca(1e5);
    let (cl, cd) = by_hand(
        1e5,
        (8e4, [(4.0, 0.388, 0.0181), (5.0, 0.4753, 0.0192)]),
        (1.6e5, [(4.0, 0.4114, 0.0144), (5.0, 0.5068, 0.0153)]),
        4.5,
    );
    check(&s, -4.5, (-cl, cd));
    let mut rng = SplitMix64::new(0x0dd_e7e4);
    for _ in 0..2000 {
        let s = naca(rng.log_uniform(5e3, 1e7));
        let a = rng.uniform(0.0, std::f64::consts::PI);
        assert_eq!(s.lift(-a), -s.lift(a), "α {a}");
        assert_eq!(s.drag(-a), s.drag(a), "α {a}");
    }
    assert_eq!(s.lift(-0.0), 0.0);
}

/// Seeded Re in [5e4, 3e6] and α in [0, α_s]: the inverse gives α back (to 1e-12 rad), or on an
/// exact plateau of C_L its first point.
#[test]
fn angle_for_lift_round_trips() {
    let t = FoilTable::naca0018();
    let mut rng = SplitMix64::new(0xa17_1f7);
    let mut worst = 0.0f64;
    for _ in 0..5000 {
        let s = t.section(rng.log_uniform(5e4, 3e6));
        let stall = s.stall().unwrap().angle;
        let a = match rng.index(4) {
            0 => s.alpha[rng.index(s.alpha.partition_point(|&x| x <= stall))],
            _ => rng.uniform(0.0, stall),
        };
        let got = s.angle_for_lift(s.lift(a), stall).unwrap();
        if (got - a).abs() > 1e-12 {
            // Only on a plateau: the smallest α with that C_L.
            assert!(
                got < a && s.lift(got) == s.lift(a),
                "Re {}: α {a} → {got}",
                s.reynolds
            );
        } else {
            worst = worst.max((got - a).abs());
        }
    }
    println!("worst |Δα| {worst:e} rad");
}

#[test]
fn angle_for_lift_edges() {
    let s = naca(1.5 * 0.125 / 1.19e-6);
    let st = s.stall().unwrap();
    // Lift ≤ 0 is α = 0.
    for cl in [0.0, -0.0, -0.3, f64::NEG_INFINITY] {
        assert_eq!(s.angle_for_lift(cl, st.angle), Some(0.0), "{cl}");
    }
    // C_L(α_s) itself is α_s, to the bit; anything above it is out of reach.
    assert_eq!(s.angle_for_lift(st.lift, st.angle), Some(st.angle));
    assert_eq!(s.angle_for_lift(st.lift * (1.0 + 1e-12), st.angle), None);
    assert_eq!(s.angle_for_lift(2.0, st.angle), None);
    // A limit between nodes below stall (δ_max 4.5°): the same inverse up to C_L(4.5°), no more.
    let lim = 4.5f64.to_radians();
    let top = s.lift(lim);
    assert_eq!(s.angle_for_lift(top, lim), Some(lim));
    assert_eq!(s.angle_for_lift(top + 1e-9, lim), None);
    for a in [0.5f64, 2.0, 3.7, 4.2] {
        let a = a.to_radians();
        let got = s.angle_for_lift(s.lift(a), lim).unwrap();
        assert!((got - a).abs() <= 1e-12, "{a} → {got}");
    }
}

/// A CSV table from blocks of (Re, rows), with `junk` rows at α < 0 (never used).
fn csv(blocks: &[(f64, Vec<Row>)], junk: &mut SplitMix64) -> String {
    let mut text = String::from("# random table\nreynolds,alpha_deg,cl,cd\n");
    for (re, rows) in blocks {
        for k in (1..=junk.index(3)).rev() {
            let a = -(k as f64) * 2.5;
            let (cl, cd) = (junk.uniform(-2.0, 2.0), junk.uniform(0.0, 1.0));
            text += &format!("{re},{a},{cl},{cd}\n");
        }
        for (a, cl, cd) in rows {
            text += &format!("{re},{a},{cl},{cd}\n");
        }
    }
    text
}

/// Random α ≥ 0 rows from 0: C_L rising from 0 (with plateaus) to its stall node `k`, then a
/// fall and anything after; or, with `rise_to_end`, rising to the last node.
fn random_rows(rng: &mut SplitMix64, rise_to_end: bool) -> (Vec<Row>, usize) {
    let n = 3 + rng.index(25);
    let k = if rise_to_end {
        n - 1
    } else {
        1 + rng.index(n - 2)
    };
    let mut rows = vec![(0.0, 0.0, rng.uniform(0.005, 0.02))];
    let (mut a, mut cl) = (0.0, 0.0);
    for i in 1..n {
        a += [0.25, 0.5, 1.0, 2.0, 5.0][rng.index(5)];
        cl = if i == 1 {
            rng.uniform(0.01, 0.2)
        } else if i <= k {
            if rng.chance(0.3) {
                cl
            } else {
                cl + rng.uniform(1e-4, 0.2)
            }
        } else if i == k + 1 {
            cl - rng.uniform(1e-4, 0.5)
        } else {
            rng.uniform(-1.5, 1.5)
        };
        rows.push((a, cl, rng.uniform(0.005, 1.0)));
    }
    (rows, k)
}

#[test]
fn random_tables_stall_at_the_first_fall() {
    let mut rng = SplitMix64::new(0x57a11);
    for case in 0..500 {
        let (rows, k) = random_rows(&mut rng, case % 10 == 0);
        let re = rng.log_uniform(1e4, 1e7);
        let t = FoilTable::parse(&csv(&[(re, rows.clone())], &mut rng), "random.csv").unwrap();
        let s = t.section(rng.log_uniform(1e3, 1e8));
        let st = s
            .stall()
            .unwrap_or_else(|e| panic!("case {case}: {e}\n{rows:?}"));
        assert_eq!(st.angle, rows[k].0.to_radians(), "case {case}: {rows:?}");
        assert_eq!(st.lift, rows[k].1, "case {case}");
        // On a plateau ending at the stall node the inverse gives the plateau's first node.
        let first = rows.iter().position(|r| r.1 == rows[k].1).unwrap();
        assert_eq!(
            s.angle_for_lift(st.lift, st.angle),
            Some(rows[first].0.to_radians())
        );
    }
}

#[test]
fn random_tables_without_a_rise_from_zero_have_no_stall() {
    // A node in (0, α_s] with C_L ≤ 0: the first node above 0 is ≤ 0, whatever follows.
    let mut rng = SplitMix64::new(0xbad_57a1);
    for case in 0..300 {
        let (mut rows, _) = random_rows(&mut rng, false);
        rows[1].1 = if rng.chance(0.2) {
            0.0
        } else {
            -rng.uniform(1e-4, 0.3)
        };
        let re = rng.log_uniform(1e4, 1e7).round();
        let t = FoilTable::parse(&csv(&[(re, rows.clone())], &mut rng), "random.csv").unwrap();
        let e = t.section(re).stall().unwrap_err();
        assert_eq!(e.reynolds, re, "case {case}");
        assert!(
            (e.alpha_deg - rows[1].0).abs() < 1e-12,
            "case {case}: {e}\n{rows:?}"
        );
        assert_eq!(e.lift, rows[1].1, "case {case}");
        assert!(
            e.to_string()
                .starts_with(&format!("at Re = {re} C_L does not rise")),
            "{e}"
        );
    }
}

/// Two random blocks and a Re between them: the section's stall is the first fall of the
/// blend on the union of their nodes, computed here by the formula at the top of this file.
#[test]
fn random_two_block_tables_stall_on_the_union_of_nodes() {
    let mut rng = SplitMix64::new(0x2b10c);
    let at = |rows: &[Row], a: f64| {
        let i = rows.partition_point(|r| r.0 <= a).clamp(1, rows.len() - 1);
        let a = a.min(rows[rows.len() - 1].0);
        lerp(rows[i - 1].0, rows[i - 1].1, rows[i].0, rows[i].1, a)
    };
    let mut checked = 0;
    for case in 0..500 {
        let (lo, _) = random_rows(&mut rng, false);
        let (hi, _) = random_rows(&mut rng, false);
        let (re_lo, re_hi) = (rng.log_uniform(1e4, 1e5), rng.log_uniform(2e5, 1e7));
        let re = rng.log_uniform(re_lo, re_hi);
        let text = csv(&[(re_lo, lo.clone()), (re_hi, hi.clone())], &mut rng);
        let s = FoilTable::parse(&text, "random.csv").unwrap().section(re);
        let mut nodes: Vec<f64> = lo.iter().chain(&hi).map(|r| r.0).collect();
        nodes.sort_by(f64::total_cmp);
        nodes.dedup();
        let cl: Vec<f64> = nodes
            .iter()
            .map(|&a| blend(re, re_lo, at(&lo, a), re_hi, at(&hi, a)))
            .collect();
        assert_eq!(s.alpha.len(), nodes.len(), "case {case}");
        let i = (1..nodes.len())
            .find(|&i| i + 1 == nodes.len() || cl[i + 1] < cl[i])
            .unwrap();
        // Skip draws where a near-tie (1e-12) up to the first fall could go either way.
        let end = (i + 1).min(nodes.len() - 1);
        if cl[1..=end].windows(2).any(|p| (p[1] - p[0]).abs() < 1e-12)
            || cl[1..=i].iter().any(|&c| c.abs() < 1e-12)
        {
            continue;
        }
        checked += 1;
        match s.stall() {
            Ok(st) if cl[1..=i].iter().all(|&c| c > 0.0) => {
                assert_eq!(st.angle, nodes[i].to_radians(), "case {case}");
                assert!((st.lift - cl[i]).abs() < 1e-12, "case {case}");
            }
            Err(e) => {
                let j = (1..=i)
                    .find(|&j| cl[j] <= 0.0)
                    .expect("an error has a node ≤ 0");
                assert!((e.alpha_deg - nodes[j]).abs() < 1e-12, "case {case}: {e}");
            }
            Ok(st) => panic!("case {case}: stall {st:?} with C_L {cl:?}"),
        }
    }
    println!("{checked} of 500 draws checked");
    assert!(checked > 300, "{checked}");
}

/// The section's nodes are the union of the two blocks' nodes and its values the blend of the
/// blocks interpolated there, in exactly this order of operations (bit for bit).
#[test]
fn section_nodes_are_the_blend_on_the_union_bit_for_bit() {
    // The oracle is the straightforward construction (sort the union, binary-search each
    // block): a deliberate copy of src/foil's `interp`, which the merged walk must match.
    fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
        let n = xs.len();
        if x <= xs[0] {
            return ys[0];
        }
        if x >= xs[n - 1] {
            return ys[n - 1];
        }
        let i = xs.partition_point(|&a| a <= x) - 1;
        let w = (x - xs[i]) / (xs[i + 1] - xs[i]);
        ys[i] + w * (ys[i + 1] - ys[i])
    }
    let plain = FoilTable::naca0018();
    let span = plain.with_finite_span(3.2, 0.9).unwrap();
    let mut rng = SplitMix64::new(0x5ec_7104);
    for t in [&*plain, &span] {
        for _ in 0..300 {
            let re = rng.log_uniform(1.01e4, 4.9e6);
            let k = t.blocks.partition_point(|b| b.reynolds <= re);
            let (lo, hi) = (&t.blocks[k - 1], &t.blocks[k]);
            let w =
                (re.log10() - lo.reynolds.log10()) / (hi.reynolds.log10() - lo.reynolds.log10());
            let mut nodes: Vec<f64> = lo.alpha.iter().chain(&hi.alpha).copied().collect();
            nodes.sort_by(f64::total_cmp);
            nodes.dedup();
            let at = |a: f64, l: &[f64], h: &[f64]| {
                let (yl, yh) = (interp(&lo.alpha, l, a), interp(&hi.alpha, h, a));
                yl + w * (yh - yl)
            };
            let s = t.section(re);
            assert_eq!(s.alpha, nodes, "Re {re}");
            let cl: Vec<f64> = nodes.iter().map(|&a| at(a, &lo.cl, &hi.cl)).collect();
            let cd: Vec<f64> = nodes.iter().map(|&a| at(a, &lo.cd, &hi.cd)).collect();
            assert_eq!((s.cl, s.cd), (cl, cd), "Re {re}");
        }
    }
}

/// The free-mode lookup `FoilTable::coefficients` (no section built) agrees with the section
/// at the same Reynolds number, and `Section::lift_drag` is `lift` and `drag` bit for bit, on
/// seeded α and Re in and beyond the table's range (finite span too).
#[test]
fn coefficients_without_a_section_match_the_section() {
    let mut rng = SplitMix64::new(21);
    for table in [
        (*FoilTable::naca0018()).clone(),
        FoilTable::naca0018().with_finite_span(3.2, 0.9).unwrap(),
    ] {
        let mut worst: f64 = 0.0;
        for _ in 0..2000 {
            let re = 10f64.powf(rng.uniform(3.5, 7.0));
            let alpha = rng.uniform(-40.0, 40.0).to_radians();
            let s = table.section(re);
            let (cl, cd) = table.coefficients(alpha, re);
            let (sl, sd) = s.lift_drag(alpha);
            assert_eq!((sl, sd), (s.lift(alpha), s.drag(alpha)));
            worst = worst.max((cl - sl).abs()).max((cd - sd).abs());
        }
        assert!(worst < 1e-12, "{worst}");
    }
}
