//! # towfish-opt
//!
//! Towing-point and centre-of-gravity placement, pitch-control simulation and PID tuning for
//! towed sonar vehicles, after Kim, Park, Kim & Choi, "Feasible Positions of Towing Point and
//! Center of Gravity for Towfish Attitude Control", JOET 34(5), 2020. The physics is specified
//! in `MODEL.md` (frames, signs, equations); each equation lives in one named function that
//! cites it.
//!
//! Layers, lowest first: [`problem`] (files → validated SI [`model`]), [`statics`] (the static
//! pitching-moment balance), [`placement`] (linear programs with clarabel), [`dynamics`]
//! (closed-loop pitch simulation, metrics and stability) and [`six_dof`] above it (the seed's
//! full six-degree-of-freedom equations with left and right elevators and roll control, MODEL.md
//! §11, on the same adaptive driver), [`seakeeping`] (the towfish on the
//! dynamic cable behind a heaving ship, MODEL.md §10, on the shared slice [`rk4`]); above
//! them [`tuning`] (the gain search) and [`design_map`] (the dynamic design map: every point
//! of the placement box simulated);
//! [`paths`] keeps outputs off inputs. Beside the model, below it: [`foil`] (elevator section
//! tables, MODEL.md §8), [`cable`] (the tow cable: quasi-static, MODEL.md §9, on the shared
//! [`dopri`] step and [`roots`]; and lumped-mass, §10) and [`sea`] (JONSWAP sea states and the
//! ship's tow-point heave, MODEL.md §10). The [`dopri`] step is written once over the f64
//! [`lanes`], which also let [`dynamics`] advance a batch of runs together.

pub mod analysis;
pub mod atomic;
pub mod cable;
pub mod design;
pub mod design_map;
pub mod dopri;
pub mod dynamics;
pub mod figures;
pub mod foil;
pub mod lanes;
pub mod model;
pub mod paths;
pub mod placement;
pub mod problem;
pub mod report;
pub mod rk4;
pub mod roots;
pub mod sea;
pub mod seakeeping;
pub mod six_dof;
pub mod statics;
pub mod tuning;
pub mod units;
