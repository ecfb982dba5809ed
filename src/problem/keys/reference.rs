//! The key reference of `docs/problem-file.md`, rendered from the declarations, and the
//! names the report's inputs table gives a row of several keys.

use super::{Default, Key, Range, TABLES};
use crate::problem::bounds::{Bound, Num};

/// The line before the generated reference in `docs/problem-file.md`.
pub const REFERENCE_BEGIN: &str = "<!-- BEGIN GENERATED KEY REFERENCE -->";
/// The line after it.
pub const REFERENCE_END: &str = "<!-- END GENERATED KEY REFERENCE -->";

/// The Markdown key reference: one table per problem-file table, a row per key.
pub fn reference() -> String {
    let mut out = String::from(
        "Generated from `src/problem/keys/` (`TOWFISH_BLESS=1 cargo test --release --test problem \
         key_reference` rewrites it). Every key below is checked against its bound; a \
         value outside is bad input naming the key (exit 2).\n",
    );
    for (heading, keys) in TABLES {
        out.push_str(&format!("\n### `{heading}`\n\n"));
        out.push_str("| key | unit | default | allowed | symbol | meaning |\n");
        out.push_str("|---|---|---|---|---|---|\n");
        for k in keys.iter() {
            out.push_str(&format!(
                "| `{}` | {} | {} | {} | {} | {} |\n",
                k.leaf(),
                k.unit,
                default_text(k),
                range_text(k),
                k.symbol,
                k.doc
            ));
        }
    }
    out
}

fn default_text(k: &Key) -> String {
    let unit = |s: String| {
        if k.unit.is_empty() {
            s
        } else {
            format!("{s} {}", k.unit)
        }
    };
    match k.default {
        Default::Required => "required".into(),
        Default::Unset(meaning) => format!("unset: {meaning}"),
        Default::Real(x) => unit(Num(x).to_string()),
        Default::Int(x) => x.to_string(),
        Default::Reals(xs) => unit(format!(
            "[{}]",
            xs.iter()
                .map(|&x| Num(x).to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )),
        Default::Flag(x) => x.to_string(),
        Default::Word(w) => format!("`\"{w}\"`"),
    }
}

fn range_text(k: &Key) -> String {
    match k.range {
        Range::Real(b) => interval(&b),
        Range::Int(lo, hi) => format!("[{lo}, {hi}]"),
        Range::Any => String::new(),
        Range::Choice(words) => words
            .iter()
            .map(|w| format!("`\"{w}\"`"))
            .collect::<Vec<_>>()
            .join(", "),
    }
}

/// `[0.1, 1e7]`, `(−45, 45)`, with the bound's note.
fn interval(b: &Bound) -> String {
    let text = format!(
        "{}{}, {}{}",
        if b.lo_open { '(' } else { '[' },
        Num(b.lo),
        Num(b.hi),
        if b.hi_open { ')' } else { ']' }
    );
    if b.note.is_empty() {
        text
    } else {
        format!("{text} ({})", b.note)
    }
}

/// The name of a row that shows several keys: their common leading and trailing words once,
/// the words that differ joined by " / " (`added mass surge / heave`, `CG forward of / below
/// CB`, `weight / buoyancy`).
pub fn joined_name(keys: &[&Key]) -> String {
    if let [k] = keys {
        return k.name.to_string();
    }
    let words: Vec<Vec<&str>> = keys.iter().map(|k| k.name.split(' ').collect()).collect();
    let shortest = words.iter().map(Vec::len).min().unwrap_or(0);
    let first = &words[0];
    let mut head = 0;
    while head < shortest && words.iter().all(|w| w[head] == first[head]) {
        head += 1;
    }
    let from_end = |w: &Vec<&str>, i: usize| w[w.len() - 1 - i] == first[first.len() - 1 - i];
    let mut tail = 0;
    while head + tail < shortest && words.iter().all(|w| from_end(w, tail)) {
        tail += 1;
    }
    let middle: Vec<String> = words
        .iter()
        .map(|w| w[head..w.len() - tail].join(" "))
        .collect();
    let mut parts: Vec<String> = Vec::new();
    if head > 0 {
        parts.push(words[0][..head].join(" "));
    }
    parts.push(middle.join(" / "));
    if tail > 0 {
        parts.push(words[0][words[0].len() - tail..].join(" "));
    }
    parts.join(" ")
}
