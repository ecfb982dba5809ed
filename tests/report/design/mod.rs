//! `towfish-opt design`: every verdict re-evaluated on the written design with the existing
//! analyses, a requirement that cannot be met, heading stability, `--write-design` and `--json`.
//! kim2020's and kim2020-naca0018's records are the fresh reports' (`summary.json`'s `design`:
//! the report renders the design it ran), so the expensive designs run once for the binary.

mod fixtures;
mod from_record;
mod roll;
mod sea;
mod statics_tow;
mod steps;
mod unmet;
mod write_design;
