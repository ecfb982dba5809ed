//! Every TOML problem snippet in README.md and docs/*.md parses unchanged, and so does every
//! committed file in problems/ (issue 24: the problem-file format stays what it is).
//!
//! A fenced ```` ```toml ```` block that holds a whole problem file (a top-level `name =` and a
//! `[vehicle]` table) must be accepted by [`problem::parse_at`] as it stands, with relative foil
//! paths resolved from `problems/`. Any other block is a fragment: it must be valid TOML, and
//! added to `problems/kim2020.toml` — or to the problem its first line names as
//! `# added to problems/NAME.toml` — it must give a problem file that is accepted. "Added" merges
//! tables key by key, appends arrays of tables (`[[scenario]]`, `[[envelope]]`, …) and replaces
//! any other value.

use std::path::{Path, PathBuf};
use towfish_opt::problem;

/// One fenced TOML block: where it is and its text (indentation of the fence removed).
struct Snippet {
    origin: String,
    text: String,
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn problems_dir() -> PathBuf {
    repo().join("problems")
}

/// README.md and every Markdown file under docs/, in a fixed order.
fn documents() -> Vec<PathBuf> {
    let mut docs: Vec<PathBuf> = std::fs::read_dir(repo().join("docs"))
        .expect("docs/ exists")
        .map(|e| e.expect("docs/ entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    docs.insert(0, repo().join("README.md"));
    docs
}

/// The ```` ```toml ```` blocks of a Markdown text, each labelled `file:line` of its fence.
fn toml_blocks(label: &str, markdown: &str) -> Vec<Snippet> {
    let mut blocks = Vec::new();
    let mut open: Option<(usize, usize, String)> = None; // fence line, indent, text so far
    for (i, line) in markdown.lines().enumerate() {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        match &mut open {
            None if trimmed.trim_end() == "```toml" => open = Some((i + 1, indent, String::new())),
            None => {}
            Some((at, _, text)) if trimmed.trim_end() == "```" => {
                blocks.push(Snippet {
                    origin: format!("{label}:{at}"),
                    text: std::mem::take(text),
                });
                open = None;
            }
            Some((_, indent, text)) => {
                let cut = line
                    .char_indices()
                    .take_while(|&(k, c)| k < *indent && c == ' ')
                    .count();
                text.push_str(&line[cut..]);
                text.push('\n');
            }
        }
    }
    assert!(open.is_none(), "{label}: a ```toml block is not closed");
    blocks
}

fn all_snippets() -> Vec<Snippet> {
    documents()
        .iter()
        .flat_map(|path| {
            let text = std::fs::read_to_string(path).expect("document readable");
            let label = path
                .strip_prefix(repo())
                .unwrap_or(path)
                .display()
                .to_string();
            toml_blocks(&label, &text)
        })
        .collect()
}

/// A whole problem file: a top-level `name =` and a `[vehicle]` table.
fn is_whole_file(text: &str) -> bool {
    let lines: Vec<&str> = text.lines().map(str::trim).collect();
    let first_table = lines
        .iter()
        .position(|l| l.starts_with('['))
        .unwrap_or(lines.len());
    lines[..first_table].iter().any(|l| l.starts_with("name =")) && lines.contains(&"[vehicle]")
}

/// The problem a fragment is added to: `# added to problems/NAME.toml` on its first line, else
/// kim2020.
fn base_of(text: &str) -> PathBuf {
    let first = text.lines().next().unwrap_or_default().trim();
    match first.strip_prefix("# added to problems/") {
        Some(name) => problems_dir().join(name.trim()),
        None => problems_dir().join("kim2020.toml"),
    }
}

fn is_array_of_tables(v: &[toml::Value]) -> bool {
    !v.is_empty() && v.iter().all(toml::Value::is_table)
}

/// `add` merged into `base`: tables key by key, arrays of tables appended, the rest replaced.
fn merge(base: &mut toml::Table, add: toml::Table) {
    for (key, value) in add {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(b)), toml::Value::Table(a)) => merge(b, a),
            (Some(toml::Value::Array(b)), toml::Value::Array(a))
                if is_array_of_tables(b) && is_array_of_tables(&a) =>
            {
                b.extend(a)
            }
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

/// Checks one snippet; `Err` says why it is not accepted.
fn check(snippet: &Snippet) -> Result<(), String> {
    let dir = problems_dir();
    if is_whole_file(&snippet.text) {
        // Positions in the message are the block's lines, after "the block at FILE:LINE".
        let name = format!("the block at {}", snippet.origin);
        return problem::parse_at(&snippet.text, &name, Some(&dir))
            .map(drop)
            .map_err(|e| format!("whole problem file refused: {e}"));
    }
    let fragment: toml::Table =
        toml::from_str(&snippet.text).map_err(|e| format!("not valid TOML: {e}"))?;
    let base_path = base_of(&snippet.text);
    let base_text = std::fs::read_to_string(&base_path)
        .map_err(|e| format!("base {}: {e}", base_path.display()))?;
    let mut merged: toml::Table = toml::from_str(&base_text).expect("base problem is TOML");
    merge(&mut merged, fragment);
    let text = toml::to_string(&merged).expect("merged problem serialises");
    problem::parse_at(&text, &snippet.origin, base_path.parent())
        .map(drop)
        .map_err(|e| format!("added to {} it is refused: {e}", base_path.display()))
}

#[test]
fn every_toml_snippet_in_readme_and_docs_parses_unchanged() {
    let snippets = all_snippets();
    // docs/problem-file.md alone holds one whole file and five fragments: a lost fence (or a
    // renamed page) must not make this test pass on nothing.
    assert!(
        snippets.len() >= 6,
        "only {} ```toml blocks found in README.md and docs/*.md",
        snippets.len()
    );
    assert!(
        snippets.iter().any(|s| is_whole_file(&s.text)),
        "no whole problem file among the snippets"
    );
    let failures: Vec<String> = snippets
        .iter()
        .filter_map(|s| check(s).err().map(|why| format!("{}: {why}", s.origin)))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_committed_problem_file_parses() {
    let mut files: Vec<PathBuf> = std::fs::read_dir(problems_dir())
        .expect("problems/ exists")
        .map(|e| e.expect("problems/ entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(
        files.len() >= 2,
        "problems/ should hold kim2020 and kim2020-naca0018"
    );
    for path in &files {
        problem::load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}

/// The checker itself: a broken whole file, a fragment with an unknown key, a fragment that is
/// not TOML and a fragment whose value is out of bounds are refused; a good fragment appended as
/// a `[[scenario]]` and one naming another base are accepted.
#[test]
fn the_snippet_checker_refuses_broken_snippets() {
    let snippet = |text: &str| Snippet {
        origin: "test".into(),
        text: text.into(),
    };
    let whole = std::fs::read_to_string(problems_dir().join("kim2020.toml")).unwrap();
    assert!(check(&snippet(&whole)).is_ok());
    let broken = whole.replacen("mass_kg = 300.0", "mass_lb = 661.0", 1);
    assert!(is_whole_file(&broken));
    let why = check(&snippet(&broken)).unwrap_err();
    assert!(why.contains("mass_lb"), "{why}");

    let why = check(&snippet("[vehicle]\nmass_lb = 661.0\n")).unwrap_err();
    assert!(why.contains("mass_lb"), "{why}");
    let why = check(&snippet("[tow]\nspeed_mps = \n")).unwrap_err();
    assert!(why.starts_with("not valid TOML"), "{why}");
    let why = check(&snippet("[tow]\nspeed_mps = 1e300\n")).unwrap_err();
    assert!(why.contains("tow.speed_mps"), "{why}");

    let scenario = "[[scenario]]\nname = \"extra\"\npoint_x_m = 0.05\ncg_x_m = 0.03\n";
    assert_eq!(check(&snippet(scenario)), Ok(()));
    // A name already taken is refused: the fragment is appended, not merged into one.
    let why = check(&snippet("[[scenario]]\nname = \"c\"\n")).unwrap_err();
    assert!(why.contains("scenario"), "{why}");
    // Finite span is only valid with a foil table: accepted on the NACA 0018 problem only.
    let span = "[elevators]\naspect_ratio = 3.2\n";
    assert!(check(&snippet(span)).is_err());
    let on_naca = format!("# added to problems/kim2020-naca0018.toml\n{span}");
    assert_eq!(check(&snippet(&on_naca)), Ok(()));
}

#[test]
fn fences_are_found_with_their_indentation_removed() {
    let md = "text\n\n   ```toml\n   [tow]\n   speed_mps = 1.5\n   ```\n\n```sh\nls\n```\n";
    let blocks = toml_blocks("x.md", md);
    assert_eq!(blocks.len(), 1);
    assert_eq!(blocks[0].origin, "x.md:3");
    assert_eq!(blocks[0].text, "[tow]\nspeed_mps = 1.5\n");
    assert!(Path::new(&repo()).join("README.md").exists());
}
