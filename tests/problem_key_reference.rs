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
         `TOWFISH_BLESS=1 cargo test --release --test problem_key_reference`"
    );
}

#[test]
fn reference_lists_every_declared_key_with_its_bound_and_default() {
    let r = keys::reference();
    assert!(r.contains("| `mass_kg` | kg | required | [0.1, 1e7] | m | Mass m of the towfish. |"));
    assert!(r.contains("| `cg_x_m` | m | 0 m | [-100, 100] | x_g |"));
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
