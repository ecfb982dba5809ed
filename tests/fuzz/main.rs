//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test fuzz`.

#[path = "../common/mod.rs"]
mod common;
mod mutations;

mod problems;
