//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test six_dof`.

#[path = "../common/mod.rs"]
mod common;

mod early_end;
mod model;
mod scenarios;
