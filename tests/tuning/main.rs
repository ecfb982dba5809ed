//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test tuning`.

#[path = "../common/mod.rs"]
mod common;

mod gains_report;
mod pitch;
mod roll;
mod roll_table;
mod sea;
mod sea_problem;
mod time_domain;
