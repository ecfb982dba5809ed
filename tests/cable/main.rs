//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test cable`.

#[path = "../common/mod.rs"]
mod common;

mod lumped;
mod problem;
mod quasi_static;
mod tow_envelope;
