//! Figures as SVG text: the feasible-region map of the static balance (Kim et al. 2020, Fig. 5), pitch and
//! elevator time series (Kim et al. 2020, Figs. 6–8), tuner convergence and the elevators' foil table
//! against the paper's linear model (MODEL.md section 8), the tow chart and cable shapes
//! (MODEL.md section 9), the sea-state figures (MODEL.md section 10), the dynamic design map
//! (cells of worst settling time or pitch RMS over the placement box) and the roll response and
//! elevators of six-degree-of-freedom runs (MODEL.md section 11).
//!
//! Every figure renders to a `String` through plotters' SVG backend, needs no system fonts
//! (text is written as SVG `<text>` with a font-family name), and is deterministic: the same
//! input gives the same bytes. Each figure has a caption function for the report. The line
//! figures draw their axes with plotters but their lines, dots and legend themselves (module
//! `draw`): lines at sub-pixel precision (plotters' SVG backend rounds to whole pixels, which
//! turns a slow decay into a staircase) and the legend in a strip under the plot, where it
//! cannot cover data.

mod colour_scale;
mod convergence;
mod draw;
mod dynamic_map;
mod dynamic_map_legend;
mod error;
mod foil;
pub mod geometry;
mod labels;
pub use labels::CHAR_WIDTH_EM;
mod marching;
mod region;
mod roll;
mod sea;
mod series;
mod style;
mod time_series;
mod tow;

pub use convergence::{CONVERGENCE_X_LABEL, YScale, convergence, convergence_caption};
pub use dynamic_map::{dynamic_map, dynamic_map_caption, metric_phrase};
pub use error::FigureError;
pub use foil::{
    FoilCurves, StallMark, foil_curves, foil_figure, foil_figure_caption, foil_table_name,
    reynolds_label, speed_text,
};
pub use region::{
    RegionComparison, RegionMapOptions, nominal_index, region_is_empty, region_map,
    region_map_caption, region_map_with,
};
pub use roll::{
    ROLL_ELEVATORS_TITLE, ROLL_RESPONSE_TITLE, RollOutcome, roll_elevators, roll_elevators_caption,
    roll_response, roll_response_caption,
};
pub use sea::{cable_snapshots, pitch_rms_against_height, sea_time_series};
pub use series::{LineStyle, Series, decimate};
pub use style::{HEIGHT, WIDTH};
pub use time_series::{
    line_figure, pitch_and_elevator, pitch_and_elevator_caption, stacked, time_series,
    time_series_caption,
};
pub use tow::{
    cable_shapes, cable_shapes_caption, shape_from_ship, speed_label, tow_chart, tow_chart_caption,
};
