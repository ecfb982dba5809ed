//! The dynamic map's legend column, right of the plot: the colour bar of the value (its ends
//! and contour levels ticked), then one entry per kind of mark, each a
//! `<g class="legend-entry" data-mark="KIND">` (see [`super::dynamic_map`]).

use std::fmt::Write as _;

use super::colour_scale::ColourScale;
use super::draw::hex;
use super::dynamic_map::{BEST_R, CONTOUR, EDGE, level_text, metric_phrase, status_colour};
use super::region::{LEGEND_SIZE, PLOT_WIDTH, STAR, STAR_R, Stroke, esc, n, points_attr, star};
use super::style::FONT;
use crate::design_map::{DesignMap, PointStatus, status_name};

/// Colour-bar geometry: left, top, width, height, px; steps drawn.
const BAR: (f64, f64, f64, f64) = (PLOT_WIDTH as f64 + 12.0, 48.0, 16.0, 150.0);
const BAR_STEPS: usize = 40;

/// A colour-bar tick: three significant digits ("1.80", "16.7", "2.00").
fn tick_text(v: f64) -> String {
    let decimals = (2 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
    format!("{v:.decimals$}")
}

/// The legend column: the colour bar with its levels, then one entry per kind of mark.
pub(super) fn draw_legend(
    svg: &mut String,
    map: &DesignMap,
    scale: Option<ColourScale>,
    levels: &[f64],
) {
    let (bx, by, bw, bh) = BAR;
    let text = |svg: &mut String, x: f64, y: f64, s: &str| {
        let _ = writeln!(
            svg,
            "<text x=\"{}\" y=\"{}\" dy=\"0.35em\" text-anchor=\"start\" font-family=\"{FONT}\" \
             font-size=\"{LEGEND_SIZE}\" fill=\"#000000\">{}</text>",
            n(x),
            n(y),
            esc(s)
        );
    };
    svg.push_str("<g class=\"legend\">\n");
    text(
        svg,
        bx - 4.0,
        by - 16.0,
        &format!("{} [{}]", metric_phrase(map.metric), map.unit),
    );
    if let Some(s) = scale {
        let _ = writeln!(
            svg,
            "<g class=\"legend-entry\" data-mark=\"scale\" data-lo=\"{:.4}\" data-hi=\"{:.4}\">",
            s.lo, s.hi
        );
        let step = bh / BAR_STEPS as f64;
        for k in 0..BAR_STEPS {
            // Top is the largest value.
            let t = 1.0 - (k as f64 + 0.5) / BAR_STEPS as f64;
            let _ = writeln!(
                svg,
                "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>",
                n(bx),
                n(by + k as f64 * step),
                n(bw),
                n(step + 0.5),
                hex(s.colour(s.value_at(t)))
            );
        }
        let y_of = |v: f64| by + bh * (1.0 - s.fraction(v));
        // The ends, then the levels; an end's text is left out when it would touch a level's.
        // The top end reads "≥ hi" when slower points are clipped to its colour.
        let clipped = map.points.iter().filter_map(|q| q.value).any(|v| v > s.hi);
        let top = if clipped {
            format!("≥ {}", tick_text(s.hi))
        } else {
            tick_text(s.hi)
        };
        let ends = [(s.lo, tick_text(s.lo)), (s.hi, top)];
        let ticks = ends
            .into_iter()
            .chain(levels.iter().map(|&l| (l, level_text(l))));
        for (k, (v, label)) in ticks.enumerate() {
            let y = y_of(v);
            let crowded = k < 2 && levels.iter().any(|&l| (y_of(l) - y).abs() < 11.0);
            let _ = writeln!(
                svg,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#000000\" stroke-width=\"1\"/>",
                n(bx),
                n(y),
                n(bx + bw + 4.0),
                n(y)
            );
            if !crowded {
                text(svg, bx + bw + 7.0, y, &label);
            }
        }
        svg.push_str("</g>\n");
    }
    let counts = &map.counts;
    let mut y = by + bh + 24.0;
    let (x, tx) = (bx - 4.0, bx + 30.0);
    // One entry: its mark, extra attributes, text and key (drawn centred at the row's y).
    let mut entry =
        |svg: &mut String, kind: &str, extra: &str, label: &str, key: &dyn Fn(f64) -> String| {
            let _ = writeln!(
                svg,
                "<g class=\"legend-entry\" data-mark=\"{kind}\"{extra}>"
            );
            svg.push_str(&key(y));
            text(svg, tx, y, label);
            svg.push_str("</g>\n");
            y += 19.0;
        };
    let line_key = |s: Stroke| {
        move |y: f64| {
            format!(
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"{}/>\n",
                n(x),
                n(y),
                n(x + 26.0),
                n(y),
                s.attrs()
            )
        }
    };
    if !levels.is_empty() {
        let list: Vec<String> = levels.iter().map(|&l| level_text(l)).collect();
        entry(
            svg,
            "contour",
            &format!(" data-levels=\"{}\"", list.join(" ")),
            &format!("contours: {} {}", list.join(", "), map.unit),
            &line_key(Stroke::solid(CONTOUR, 1.5)),
        );
    }
    for (kind, label, dash) in [
        ("feasible-edge", "static margin = 0", (8, 5)),
        ("required-edge", "required static margin", (3, 3)),
    ] {
        let stroke = Stroke {
            dash: Some(dash),
            ..Stroke::solid(EDGE, 2.0)
        };
        entry(svg, kind, "", label, &line_key(stroke));
    }
    for (status, count) in [
        (PointStatus::Infeasible, counts.infeasible),
        (PointStatus::Unsettled, counts.unsettled),
        (PointStatus::Unholdable, counts.unholdable),
        (PointStatus::Failed, counts.failed),
    ] {
        let name = status_name(status);
        let swatch = |y: f64| {
            format!(
                "<rect x=\"{}\" y=\"{}\" width=\"26\" height=\"12\" fill=\"{}\" stroke=\"#A0A0A0\" stroke-width=\"0.5\"/>\n",
                n(x),
                n(y - 6.0),
                hex(status_colour(status))
            )
        };
        entry(
            svg,
            name,
            &format!(" data-count=\"{count}\""),
            &format!("{name}: {count} points"),
            &swatch,
        );
    }
    let star_key = |y: f64| {
        format!(
            "<polygon points=\"{}\" fill=\"{}\"/>\n",
            points_attr(&star((x + 13.0, y), STAR_R)),
            hex(STAR)
        )
    };
    entry(svg, "max-margin", "", "max-margin placement", &star_key);
    let best_key = |y: f64| {
        format!(
            "<circle cx=\"{}\" cy=\"{}\" r=\"{BEST_R}\" fill=\"#FFFFFF\" stroke=\"#000000\" stroke-width=\"2\"/>\n",
            n(x + 13.0),
            n(y)
        )
    };
    entry(svg, "best", "", "best grid point", &best_key);
    svg.push_str("</g>\n");
}
