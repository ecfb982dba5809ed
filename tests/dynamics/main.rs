//! Integration tests of one area, in one binary (tests/README.md): `cargo test --release --test dynamics`.

#[path = "../common/mod.rs"]
mod common;

mod accuracy_reference;
mod batch;
mod behaviour;
mod early_end;
mod paper;
mod reference;
mod stability;
mod terms;
mod trim;
