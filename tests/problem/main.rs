//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test problem`.

#[path = "../common/mod.rs"]
mod common;

mod docs_snippets;
mod foil_lookup;
mod foil_problems;
mod foil_tables;
mod key_reference;
mod lateral;
mod requirements;
mod validation;
