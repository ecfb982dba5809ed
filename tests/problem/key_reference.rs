//! The key reference in docs/problem-file.md is the one the declarations in
//! src/problem/keys/ render, and the names those declarations give the report's rows.

use towfish_opt::problem::keys::{self, REFERENCE_BEGIN, REFERENCE_END, joined_name};

const DOC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/problem-file.md");

#[test]
fn problem_file_reference_matches_the_key_declarations() {
    let text = std::fs::read_to_string(DOC).expect("docs/problem-file.md exists");
    let begin = text.find(REFERENCE_BEGIN).expect("the BEGIN marker") + REFERENCE_BEGIN.len();
    let end = text.find(REFERENCE_END).expect("the END marker");
    assert!(begin <= end, "the markers are in order");
    let generated = format!("\n{}\n", keys::reference());
    if text[begin..end] == generated {
        return;
    }
    if std::env::var_os("TOWFISH_BLESS").is_some() {
        let fresh = format!("{}{generated}{}", &text[..begin], &text[end..]);
        std::fs::write(DOC, fresh).expect("docs/problem-file.md is writable");
        return;
    }
    panic!(
        "docs/problem-file.md is stale; run \
         `TOWFISH_BLESS=1 cargo test --release --test problem key_reference`"
    );
}

#[test]
fn reference_lists_every_declared_key_with_its_bound_and_default() {
    let r = keys::reference();
    assert!(r.contains("| `mass_kg` | kg | required | [0.1, 1e7] | m | Mass m of the towfish. |"));
    assert!(r.contains("| `cg_x_m` | m | 0 m | [-100, 100] | x_g |"));
    assert!(r.contains("| `segments` |  | 40 | [2, 1000] |  | Cable run only: "));
    assert!(r.contains("| `amplitude_m` | m | required | [0, 30] |  |"));
    let rows = r.lines().filter(|l| l.starts_with("| `")).count();
    let declared: usize = keys::TABLES.iter().map(|(_, k)| k.len()).sum();
    assert_eq!(rows, declared);
}

#[test]
fn every_key_path_is_unique_and_lies_in_its_table() {
    let mut seen = std::collections::HashSet::new();
    for (heading, table) in keys::TABLES {
        let name = heading.trim_matches(|c| c == '[' || c == ']');
        for k in table.iter() {
            assert!(seen.insert(k.path), "{} declared twice", k.path);
            assert!(
                k.path.starts_with(&format!("{name}.")),
                "{} under {heading}",
                k.path
            );
            assert!(!k.doc.is_empty(), "{} has a doc line", k.path);
        }
    }
}

#[test]
fn a_row_of_several_keys_names_the_common_words_once() {
    use keys::vehicle as v;
    assert_eq!(
        joined_name(&[&v::ADDED_MASS_SURGE_KG, &v::ADDED_MASS_HEAVE_KG]),
        "added mass surge / heave"
    );
    assert_eq!(
        joined_name(&[&v::CG_X_M, &v::CG_Z_M]),
        "CG forward of / below CB"
    );
    assert_eq!(
        joined_name(&[&v::WEIGHT_N, &v::BUOYANCY_N]),
        "weight / buoyancy"
    );
    assert_eq!(joined_name(&[&v::MASS_KG]), "mass");
}

/// The fields serde accepts in `table` of kim2020.toml: an unknown key there is refused with
/// the list of the expected ones.
fn fields_of(table: &str) -> Vec<String> {
    let text = towfish_opt::problem::KIM2020_TOML;
    let header = format!("\n[{table}]");
    let line_end = |at: usize| at + text[at..].find('\n').map_or(text.len() - at, |e| e + 1);
    let text = if let Some((parent, _)) = table.trim_matches(['[', ']']).split_once('.') {
        // A sub-table (`[scenario.heave]`, `[[scenario.disturbances]]`): in a fresh entry of
        // its parent array of tables.
        format!("{text}\n[[{parent}]]\nname = \"zz\"\n[{table}]\nzz_unknown = 1\n")
    } else if let Some(at) = text
        .find(&format!("{header}\n"))
        .or(text.find(&format!("{header} ")))
    {
        let at = line_end(at + 1);
        format!("{}zz_unknown = 1\n{}", &text[..at], &text[at..])
    } else if table.starts_with('[') {
        format!("{text}\n[{table}]\nname = \"zz\"\nzz_unknown = 1\n")
    } else {
        format!("{text}\n[{table}]\nzz_unknown = 1\n")
    };
    let err = towfish_opt::problem::parse(&text, "probe.toml")
        .expect_err("an unknown key is refused")
        .to_string();
    let expected = err
        .split_once(", expected ")
        .map(|(_, rest)| rest.split(" (at key").next().unwrap_or(rest))
        .unwrap_or_else(|| panic!("[{table}]: no list of fields in {err:?}"));
    // `a`, `b` or `c`: every other piece between backticks is a field.
    expected
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// Keys that are not numbers (names, strings, lists of names, sub-tables), so not declared.
const NOT_NUMERIC: &[&str] = &[
    "name",
    "foil",
    "force_forward_rule",
    "rao",
    "points",
    "conditions",
    "actuator",
    "mode",
    "objective",
    "sea_states",
    "description",
    "condition",
    "initial",
    "figures",
    "sea_state",
    "heave",
    "disturbances",
    "roll_moments",
    "yaw_moments",
    "side_forces",
];

#[test]
fn every_numeric_field_of_each_table_is_declared_and_every_declared_key_is_a_field() {
    for (heading, table) in keys::TABLES {
        let name = heading.trim_matches(|c| c == '[' || c == ']');
        let probe = if heading.starts_with("[[") {
            format!("[{name}]")
        } else {
            name.to_string()
        };
        let fields = fields_of(&probe);
        let declared: Vec<&str> = table.iter().map(|k| k.leaf()).collect();
        for f in &fields {
            assert!(
                declared.contains(&f.as_str()) || NOT_NUMERIC.contains(&f.as_str()),
                "{heading} {f} is a field with no declaration in src/problem/keys/"
            );
        }
        for k in declared {
            assert!(
                fields.iter().any(|f| f == k),
                "{heading} {k} is declared but not a field ({fields:?})"
            );
        }
    }
}
