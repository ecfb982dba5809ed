//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test cli`.

#[path = "../common/mod.rs"]
mod common;

mod atomic;
mod paths;
mod place;
mod sea;
mod sea_tune;
mod simulate;
mod simulate_6dof;
mod statuses;
mod tow;
mod validation;
