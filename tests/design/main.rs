//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test design`.
//! `towfish-opt design`: every verdict re-evaluated on the written design with the existing
//! analyses, a requirement that cannot be met, heading stability, `--write-design` and `--json`.

#[path = "../common/mod.rs"]
mod common;

mod fixtures;
mod roll;
mod sea;
mod statics_tow;
mod steps;
mod unmet;
mod write_design;
