//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test figures`.

#[path = "../common/mod.rs"]
mod common;

mod region_map_labels;
mod structure;
