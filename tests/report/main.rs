//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test report`.

#[path = "../common/mod.rs"]
mod common;

mod columns;
mod design;
mod design_map;
mod document_blocks;
mod figure_legibility;
mod fresh;
mod report;
mod roll;
mod sea_tuning;
mod status_names;
