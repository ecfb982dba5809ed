//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test sea`.

#[path = "../common/mod.rs"]
mod common;

mod condensed;
mod linear;
mod problem;
mod runs;
mod states;
mod statistics;
