//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test tuning`.

#[path = "../common/mod.rs"]
mod common;

mod pitch;
mod roll;
mod sea;
mod sea_problem;
