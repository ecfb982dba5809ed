//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test placement`.

#[path = "../common/mod.rs"]
mod common;

mod conditioning;
mod design_map;
mod lp;
mod roll_statics;
mod statics_paper;
